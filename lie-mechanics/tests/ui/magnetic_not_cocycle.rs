extern crate lie_mechanics as lie;
lie::spec! {
    algebra G {
        basis Omega, Vx, Vy, t;
        [Omega, Vx] = Vy;
        [Omega, Vy] = -Vx;
    }
    system Bad on G {
        magnetic (Vx, t) = k;
        hamiltonian kinetic;
    }
}

fn main() {}
