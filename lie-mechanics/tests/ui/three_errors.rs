extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis a, b, c;
        [a, q] = b;
        [c, c] = a;
        [b, c] = w;
    }
}

fn main() {}
