extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis a, b, c;
        [a, b] = c;
        [b, c] = b;
    }
}

fn main() {}
