lie::spec! {
    system Bad on Se2 {
        hamiltonian kinetic;
    }
}

fn main() {}
