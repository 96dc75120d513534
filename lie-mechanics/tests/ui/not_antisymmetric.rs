extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis a, b;
        [a, b] = a;
        [b, a] = a;
    }
}

fn main() {}
