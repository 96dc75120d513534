extern crate lie_mechanics as lie;
lie::spec! {
    algebra T {
        basis a, b, c, d;
        [a, b] = c;
    }
    algebra Bad = extend T {
        central z;
        cocycle (c, d) = 1;
    }
}

fn main() {}
