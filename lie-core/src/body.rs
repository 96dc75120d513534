//! Rigid bodies in the plane: closed-form masses of an elliptic cylinder, in the body frame and the
//! basis order (Ω, V_x, V_y) of se(2).

/// An elliptic cylinder with semi-axes `a` (along the body's x-axis) and `b`, in a fluid of
/// density `fluid_density`, made of a material of density `body_density`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    /// Semi-axis along the body x-axis.
    pub a: f64,
    /// Semi-axis along the body y-axis.
    pub b: f64,
    /// Density of the fluid.
    pub fluid_density: f64,
    /// Density of the body (equal to the fluid's for neutral buoyancy).
    pub body_density: f64,
}

impl Ellipse {
    /// A neutrally buoyant elliptic cylinder.
    pub fn neutrally_buoyant(a: f64, b: f64, density: f64) -> Ellipse {
        Ellipse {
            a,
            b,
            fluid_density: density,
            body_density: density,
        }
    }

    /// The area πab.
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.a * self.b
    }

    /// The fluid's added-mass tensor (Lamb): diag(ρπ(a² − b²)²/8, ρπb², ρπa²).
    pub fn added_mass(&self) -> [[f64; 3]; 3] {
        let pi = std::f64::consts::PI;
        let (a, b, r) = (self.a, self.b, self.fluid_density);
        let d = a * a - b * b;
        [
            [r * pi * d * d / 8.0, 0.0, 0.0],
            [0.0, r * pi * b * b, 0.0],
            [0.0, 0.0, r * pi * a * a],
        ]
    }

    /// The body's own mass matrix: diag(m(a² + b²)/4, m, m) with m = ρ_body πab.
    pub fn body_mass(&self) -> [[f64; 3]; 3] {
        let m = self.body_density * self.area();
        let i = m * (self.a * self.a + self.b * self.b) / 4.0;
        [[i, 0.0, 0.0], [0.0, m, 0.0], [0.0, 0.0, m]]
    }

    /// `M = M_body + M_fluid`.
    pub fn mass_matrix(&self) -> [[f64; 3]; 3] {
        let (f, b) = (self.added_mass(), self.body_mass());
        std::array::from_fn(|i| std::array::from_fn(|j| f[i][j] + b[i][j]))
    }
}
