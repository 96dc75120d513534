lie::spec! {}

lie::spec! {
    // a comment is not an item
}

fn main() {}
