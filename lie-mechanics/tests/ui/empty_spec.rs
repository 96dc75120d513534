extern crate lie_mechanics as lie;
lie::spec! {}

lie::spec! {
    // a comment is not an item
}

fn main() {}
