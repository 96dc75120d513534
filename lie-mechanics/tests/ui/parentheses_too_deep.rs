extern crate lie_mechanics as lie;
// Parentheses nested 65 deep in a macro's Hamiltonian: the same limit as in a spec file.
lie::spec! {
    algebra X {
        basis a, b;
        [a, b] = b;
    }
    system S on X {
        hamiltonian (((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((mu_a)))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))));
    }
}

fn main() {}
