extern crate lie_mechanics as lie;
lie::spec! {
    algebra Bad {
        basis Omega, Vx, Vy;
        dual Pi, Px;
        [Omega, Vx] = Vy;
        [Omega, Vy] = -Vx;
    }
}

fn main() {}
