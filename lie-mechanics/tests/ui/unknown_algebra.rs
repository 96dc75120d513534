extern crate lie_mechanics as lie;
lie::spec! {
    system Bad on Se2 {
        hamiltonian kinetic;
    }
}

fn main() {}
