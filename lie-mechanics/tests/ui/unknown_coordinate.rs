extern crate lie_mechanics as lie;
lie::spec! {
    algebra So3 {
        basis e1, e2, e3;
        dual m1, m2, m3;
        [e1, e2] = e3;
        [e2, e3] = e1;
        [e3, e1] = e2;
    }
    system Bad on So3 {
        hamiltonian 1/2*m1^2 + 1/2*e2^2;
    }
}

fn main() {}
