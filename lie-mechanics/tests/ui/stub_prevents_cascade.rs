extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis a, b, c;
        [a, b] = c;
        [b, c] = b;
    }
}

fn main() {
    // Bad still names a type, so the only error is the one in the declaration.
    let _ = Bad;
}
