lie::spec! {
    algebra type {
        basis a, b;
        [a, b] = b;
    }
}

fn main() {}
