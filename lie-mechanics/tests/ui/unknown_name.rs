extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis Omega, Vx, Vy;
        [Omega, Vx] = Vz;
    }
}

fn main() {}
