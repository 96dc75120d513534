extern crate lie_mechanics as lie;
lie::spec! {
    algebra type {
        basis a, b;
        [a, b] = b;
    }
}

fn main() {}
