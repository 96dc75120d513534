extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis a, b;
        [a, b] = 0.5*a;
    }
}

fn main() {}
