extern crate lie_mechanics as lie;
lie::spec! {
    algebra Se2 {
        basis Omega, Vx, Vy;
        [Omega, Vx] = Vy;
        [Omega, Vy] = -Vx;
    }
    system Body on Se2 {
        magnetic (Vx, Vy) = mass;
        hamiltonian kinetic;
    }
}

fn main() {}
