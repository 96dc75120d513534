extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis e1, e2, e1;
    }
}

fn main() {}
