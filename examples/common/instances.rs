//! The six instances declared with `lie::spec!`: se(2), the oscillator algebra, the rigid body
//! with circulation, the free rigid body on so(3), a charged particle in a magnetic field (and h3,
//! its Kaluza–Klein algebra), and Kirchhoff's equations on se(3). Shared by `examples/systems.rs`
//! and `tests/instances.rs`.

lie::spec! {
    /// se(2), the rigid motions of the plane, in the paper's basis (matse).
    pub algebra Se2 {
        basis Omega, Vx, Vy;
        dual Pi, Px, Py;
        [Omega, Vx] = Vy;
        [Omega, Vy] = -Vx;
    }

    /// The oscillator algebra: se(2) centrally extended by Vx* ∧ Vy*.
    pub algebra Osc = extend Se2 {
        central A;
        dual p;
        cocycle (Vx, Vy) = 1;
    }

    /// The geodesic flow on the oscillator group (the paper's eomosc).
    pub system OscGeodesic on Osc {
        hamiltonian kinetic;
    }

    /// The planar rigid body with circulation: the Chaplygin–Lamb equations, with the
    /// Kutta–Zhukowski force as the magnetic term.
    pub system Circulation on Se2 {
        bracket minus;
        magnetic (Vx, Vy) = Gamma;
        hamiltonian kinetic;
    }

    /// Kirchhoff's equations in the plane: the same body without circulation.
    pub system Kirchhoff2 on Se2 {
        hamiltonian kinetic;
    }

    /// so(3), the infinitesimal rotations: [e1, e2] = e3 and cyclic.
    pub algebra So3 {
        basis e1, e2, e3;
        dual m1, m2, m3;
        [e1, e2] = e3;
        [e2, e3] = e1;
        [e3, e1] = e2;
    }

    /// The free rigid body: Euler's equations ṁ = m × ω with ω = I⁻¹ m.
    pub system RigidBody on So3 {
        hamiltonian kinetic;
    }

    /// The Heisenberg algebra h3, the Kaluza–Klein algebra of a charged particle in the plane.
    pub algebra H3 {
        basis X, Y, Z;
        dual px, py, e;
        [X, Y] = Z;
    }

    /// The translations of the plane.
    pub algebra R2 {
        basis X, Y;
        dual px, py;
    }

    /// A charged particle in a constant magnetic field: the Lorentz force as a magnetic term on
    /// ℝ² ({px, py} = −B in the minus-bracket convention).
    pub system Charged on R2 {
        magnetic (X, Y) = B;
        hamiltonian 1/2*px^2 + 1/2*py^2;
    }

    /// The same particle as a geodesic flow on the Heisenberg group: the charge is the central
    /// coordinate e.
    pub system ChargedKaluzaKlein on H3 {
        hamiltonian 1/2*px^2 + 1/2*py^2 + 1/2*e^2;
    }

    /// se(3): rotations e1, e2, e3 and translations t1, t2, t3 of space.
    pub algebra Se3 {
        basis e1, e2, e3, t1, t2, t3;
        dual Pi1, Pi2, Pi3, P1, P2, P3;
        [e1, e2] = e3;
        [e2, e3] = e1;
        [e3, e1] = e2;
        [e1, t2] = t3;
        [e1, t3] = -t2;
        [e2, t3] = t1;
        [e2, t1] = -t3;
        [e3, t1] = t2;
        [e3, t2] = -t1;
    }

    /// Kirchhoff's equations for a rigid body in a 3-D ideal fluid: Π̇ = Π × Ω + P × V, Ṗ = P × Ω.
    pub system Kirchhoff on Se3 {
        hamiltonian kinetic;
    }
}
