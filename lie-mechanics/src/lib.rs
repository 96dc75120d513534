//! `lie-mechanics`: geometric mechanics on Lie algebras.
//!
//! Declare a finite-dimensional real Lie algebra by its structure constants; check it (Jacobi,
//! cocycle conditions) with errors that say exactly what is wrong; compute its structure, its second
//! cohomology and its central extensions, all in exact rational arithmetic; derive Lie–Poisson
//! equations and Casimirs; integrate them numerically.
//!
//! This crate is the facade: it re-exports the exact layer (`lie-core`), the numeric layer
//! (`lie-dynamics`), the bodies (`lie-bodies`, feature `bodies`), the spec-file parser
//! (`lie-spec`, feature `spec-files`) and the [`spec!`] macro, so a user depends on this crate
//! alone. Depend on it under the name `lie`:
//!
//! ```toml
//! [dependencies]
//! lie = { package = "lie-mechanics", version = "0.1" }
//! ```
//!
//! The examples below are written as a user's code is, with the crate renamed to `lie`.
//!
#![doc = include_str!("../tour.md")]
#![warn(missing_docs)]

/// The exact layer whole (`lie-core`): every number a [`Rational`], every module at its own path
/// (`lie::exact::linalg`, `lie::exact::render`, `lie::exact::stability`, …). The common names are
/// also at the crate's root and in [`prelude`].
pub use lie_core as exact;
/// The numeric layer whole (`lie-dynamics`): compiled fields, integrators, Lie groups, numeric
/// equilibria and eigenvalues (`lie::dynamics::integrate`, `lie::dynamics::groups`, …).
pub use lie_dynamics as dynamics;
/// The linear algebra of the numeric layer, at the version this crate uses.
pub use nalgebra;

pub use lie_core::render;
pub use lie_core::{
    casimir_generators, check_cocycle, chevalley, coboundary, coboundary_potential, families,
    format_dual, grading, is_identifier, linalg, monomial_count, pair_index, pairs, primitive,
    two_forms_at, upoly, Algebra, AlgebraBuilder, AlgebraError, AlgebraErrors, CasimirError,
    CentralExtension, CentralValue, Cocycle, CocycleError, Conserved, Coordinates, DeclaredAlgebra,
    Equations, ExtensionError, Grading, Hamiltonian, InvariantCount, JacobiFailure, Located,
    Magnetic, MassError, Matrix, Monomial, PairOrigins, ParametricAlgebra, ParametricVec,
    ParseRationalError, PoissonError, PoissonTensor, PolyDisplay, Polynomial, Rational,
    SchoutenFailure, SecondCohomology, Sign, SparseVec, SpecialValue, Symbols, TwoForm, UPoly,
    MAX_CASIMIRS, MAX_CASIMIR_MONOMIALS, MAX_CASIMIR_UNKNOWNS, MAX_EXACT_WORK, MAX_RATE_WORK,
};

/// The names most programs use: `use lie::prelude::*;`.
pub mod prelude {
    pub use lie_core::{
        families, Algebra, CentralExtension, Cocycle, Equations, Hamiltonian, Matrix,
        PoissonTensor, Polynomial, Rational, SecondCohomology, TwoForm,
    };
    pub use lie_dynamics::integrate::{dopri, midpoint_step, rk4_step};
    pub use lie_dynamics::VectorField;
}

/// Rigid bodies in planar potential flow: added masses from closed forms, conformal maps and the
/// panel method (`lie-bodies`; feature `bodies`).
#[cfg(feature = "bodies")]
pub use lie_bodies as body;
pub use lie_dynamics::{field, groups, integrate, numeric};
pub use lie_dynamics::{numeric_rank, AffineCoadjoint, VectorField};

/// Equilibria and their stability: the exact analysis of a point (residual, the leaf's tangent
/// space, the restricted linearization, the energy–Casimir test) and, with the eigenvalues of
/// the linearization, one verdict (`stability::stability`); the equilibria on a level set of the
/// Casimirs (`stability::equilibria_on_level`).
///
/// On a system declared with [`spec!`]: the intermediate axis of a free rigid body is unstable.
///
/// ```
/// # extern crate lie_mechanics as lie;
/// lie::spec! {
///     algebra So3 = so(3) { dual m1, m2, m3; }
///     system Body on So3 { hamiltonian 1/2*m1^2 + 1/4*m2^2 + 1/6*m3^2; }
/// }
/// use lie::stability::{stability, Verdict};
/// use lie::Rational;
/// let at = [Rational::ZERO, Rational::ONE, Rational::ZERO];
/// let casimirs = Body::casimirs(2).unwrap();
/// let r = stability(&Body::tensor(), &Body::equations(), &casimirs, &[], &at, &[]).unwrap();
/// assert_eq!(r.verdict, Verdict::Unstable);
/// // Growth rate √((1/I1 − 1/I2)(1/I2 − 1/I3))·|m| = √(1/12).
/// assert!((r.eigenvalues[0].0 - (1.0f64 / 12.0).sqrt()).abs() < 1e-12);
/// // Decided from the exact characteristic polynomial on the leaf, λ² − 1/12.
/// let p = &r.analysis.spectrum.as_ref().unwrap().characteristic;
/// assert_eq!(p.display_in("lambda"), "lambda^2 - 1/12");
/// // A first integral beside the Casimirs: m3 for a symmetric body (I1 = I2) is checked to
/// // Poisson-commute with H; for this body it does not, and is refused.
/// let m3 = lie::Polynomial::var(2);
/// let e = stability(&Body::tensor(), &Body::equations(), &casimirs, &[m3], &at, &[]);
/// assert!(matches!(e, Err(lie::stability::StabilityError::NotConserved { .. })));
/// ```
///
/// A branch of equilibria and where its verdict changes: the sleeping Lagrange top followed
/// through its spin M3 (a coordinate: the level of M·Γ is freed), its Hamiltonian–Hopf point at
/// M3 = 2√(I1 m g l) = 2, the root of the factor `4·I1·m·g·l − L²` that
/// [`point_conditions_with`](stability::point_conditions_with) gives.
///
/// ```
/// # extern crate lie_mechanics as lie;
/// lie::spec! {
///     algebra Se3 = semidirect(so(3), standard) {
///         basis e1, e2, e3, f1, f2, f3;
///         dual M1, M2, M3, G1, G2, G3;
///     }
///     system Top on Se3 { hamiltonian 1/2*M1^2 + 1/2*M2^2 + M3^2 + mgl*G3; }
/// }
/// use lie::stability::{follow, Kind, Request, Vary};
/// let branch = follow(&Request {
///     tensor: &Top::tensor(),
///     eq: &Top::equations(),
///     casimirs: &Top::casimirs(2).unwrap(),
///     params: vec![1.0],
///     mu0: vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
///     vary: Vary::Coordinate(2),
///     to: 3.0,
///     steps: 40,
/// })
/// .unwrap();
/// assert!(branch.complete);
/// let hh: Vec<f64> = branch
///     .bifurcations
///     .iter()
///     .filter(|b| b.kind == Kind::HamiltonianHopf)
///     .map(|b| b.value)
///     .collect();
/// assert_eq!(hh.len(), 1);
/// assert!((hh[0] - 2.0).abs() < 1e-10);
/// ```
pub mod stability {
    /// Stability conditions in closed form at a point written in names: the equilibrium
    /// conditions, the leaf's characteristic polynomial, the spectral condition.
    pub use lie_core::conditions::{
        characteristic_polynomial, point_conditions, point_conditions_casimirs,
        point_conditions_with, Condition, ConditionsError, EnergyCasimirConditions,
        PointConditions, Relation,
    };
    /// The exact analysis of a point, which decides without floating point where it can.
    pub use lie_core::stability::{
        analyse, analyse_within, check_conserved, definiteness, flat_of_equilibria,
        line_of_equilibria, with_parameters, Definiteness, EnergyCasimir, Extremum, HigherOrder,
        PointAnalysis, Spectrum, StabilityError, Verdict, HIGHER_ORDER, MAX_HIGHER_ORDER_LEAF,
    };
    /// Branches of equilibria through a parameter or a coordinate, and where their verdict
    /// changes.
    pub use lie_dynamics::continuation::{
        branch_casimirs, exact_value, exact_values, follow, Bifurcation, Branch, BranchPoint,
        ContinuationError, ExactRoot, ExactValue, Kind, Request, Vary, WrittenValue, MAX_POINTS,
        RESOLUTION,
    };
    /// Equilibria on a level set of the Casimirs, found numerically and verified.
    pub use lie_dynamics::equilibria::{
        equilibria_and_families, equilibria_on_leaf, equilibria_on_level, Equilibria,
        EquilibriaError, Family, Found, Leaf, NumericStability, OnLeaf, OnLeafError, STARTS,
    };
    /// The verdict with the eigenvalues: [`analyse`]'s exact analysis and the roots of its
    /// characteristic polynomial (or of a rounded matrix's).
    pub use lie_dynamics::stability::{
        eigenvalues, polynomial_roots, stability, stability_within, Stability, GROWTH_TOLERANCE,
    };

    /// The relative rounding of a planar body's mass matrix computed in floating point, for
    /// [`stability_within`]: 2⁻⁵⁰ for the f64 arithmetic, plus the panel method's error estimate
    /// relative to the largest entry where the added mass came from panels.
    #[cfg(feature = "bodies")]
    pub fn mass_rounding(masses: &lie_bodies::BodyMasses) -> crate::Rational {
        let total = masses.total();
        let largest = total.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()));
        let estimate = masses.error.map_or(0.0, |e| {
            e.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs())) / largest.max(f64::MIN_POSITIVE)
        });
        let base = crate::Rational::from(2).pow(50).recip().expect("non-zero");
        match crate::Rational::from_f64(estimate) {
            Some(r) if r > crate::Rational::ZERO => &base + &r,
            _ => base,
        }
    }
}
/// The spec language at run time: parse and check spec text into a `Model` (`lie-spec`; feature
/// `spec-files`).
#[cfg(feature = "spec-files")]
pub use lie_spec as spec_file;

#[cfg(feature = "serde")]
pub mod documents;

/// Declares Lie algebras, central extensions and Lie–Poisson systems in the spec language,
/// checked at compile time: every item of the spec language, with doc comments and
/// `pub`/`pub(crate)`. Generated code names paths through this crate, under whatever name your
/// Cargo.toml gives it (`lie = { package = "lie-mechanics", .. }` makes it `lie::spec!`).
///
/// The full example:
///
/// ```
/// # extern crate lie_mechanics as lie;
/// lie::spec! {
///     /// se(2), the rigid motions of the plane.
///     pub algebra Se2 {
///         basis Omega, Vx, Vy;
///         dual Pi, Px, Py;
///         [Omega, Vx] = Vy;
///         [Omega, Vy] = -Vx;
///     }
///
///     /// The planar rigid body with circulation Γ.
///     pub system Circulation on Se2 {
///         magnetic (Vx, Vy) = Gamma;
///         hamiltonian kinetic;
///     }
/// }
///
/// // An algebra is a zero-sized type with exact data and a fast bracket.
/// assert_eq!(Se2::DIM, 3);
/// assert_eq!(Se2.bracket(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
/// assert_eq!(Se2::algebra(), lie::families::se2().renamed(["Omega", "Vx", "Vy"]).unwrap());
///
/// // A system carries its parameters (and, for a kinetic Hamiltonian, the mass matrix).
/// let body = Circulation::new(1.0, [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]).unwrap();
/// let mu = [0.1, 0.2, 0.3];
/// let f = body.rhs(&mu);
/// // Π̇ = Px Vy − Py Vx with V = M⁻¹P.
/// assert!((f[0] - (0.2 * 0.3 / 3.0 - 0.3 * 0.2 / 2.0)).abs() < 1e-15);
/// assert_eq!(Circulation::equations().to_text().lines().next(), Some("Pi' = Px*Vy - Py*Vx"));
/// ```
///
/// Under another name the macro works the same, since generated code names paths through the
/// crate's own `$crate`:
///
/// ```
/// # extern crate lie_mechanics as mech;
/// mech::spec! {
///     /// The two-dimensional non-abelian algebra.
///     algebra Aff { basis x, y; [x, y] = y; }
/// }
/// assert_eq!(Aff::DIM, 2);
/// assert_eq!(Aff::algebra().derived_algebra().len(), 1);
/// ```
///
/// A wrong declaration is a compile error at the offending token, saying what would be right:
///
/// ```compile_fail
/// # extern crate lie_mechanics as lie;
/// lie::spec! {
///     algebra Bad {
///         basis a, b, c;
///         [a, b] = c;
///         [b, c] = b; // the Jacobi identity fails for (a, b, c)
///     }
/// }
/// ```
#[macro_export]
macro_rules! spec {
    ($($tokens:tt)*) => {
        $crate::__private::spec_impl! { $crate; $($tokens)* }
    };
}

/// Paths that generated code names; not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use lie_core;
    pub use lie_dynamics;
    pub use lie_macros::spec_impl;
    pub use nalgebra;
}
