//! Lie–Poisson tensors on g*, with magnetic terms whose coefficients may be parameters.
//!
//! Coordinates on g* are `μ_0, …, μ_{n-1}` (dual to the basis), parameters `p_0, …` (for instance
//! the circulation Γ) and, for equations written in the gradient, the components
//! `∂H/∂μ_j`, named after the basis. Every polynomial in this module lives in the variable layout
//! of [`Coordinates`]: `μ` first, then the parameters, then the gradient components.
//!
//! The minus tensor is `Λ_ij(μ) = −Σ_k c_ij^k μ_k`, the plus tensor its negative, and a magnetic
//! term `B` (an antisymmetric form whose values are affine in the parameters) adds `−B_ij`.

use std::fmt;

use crate::cocycle::{check_cocycle, TwoForm};
use crate::linalg::SparseVec;
use crate::poly::{Monomial, Polynomial, Symbols};
use crate::{Algebra, ParametricAlgebra, Rational};

/// Which Lie–Poisson bracket: `{F, G}(μ) = ∓⟨μ, [δF/δμ, δG/δμ]⟩`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sign {
    /// The minus bracket (the default, right-invariant reduction): `Λ_ij = −Σ_k c_ij^k μ_k`.
    Minus,
    /// The plus bracket: `Λ_ij = +Σ_k c_ij^k μ_k`.
    Plus,
}

/// The names of the variables of a Poisson tensor's polynomials, and their layout.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Coordinates {
    /// The dual coordinates `μ_i` (for se(2): `Pi, Px, Py`).
    pub dual: Vec<String>,
    /// The parameters (for circulation: `Gamma`).
    pub parameters: Vec<String>,
    /// The gradient components `∂H/∂μ_j`, named after the basis (for se(2): `Omega, Vx, Vy`).
    pub gradient: Vec<String>,
}

impl Coordinates {
    /// The variable index of the dual coordinate `μ_i`.
    pub fn mu(&self, i: usize) -> usize {
        i
    }

    /// The variable index of parameter `r`.
    pub fn param(&self, r: usize) -> usize {
        self.dual.len() + r
    }

    /// The variable index of the gradient component `∂H/∂μ_j`.
    pub fn grad(&self, j: usize) -> usize {
        self.dual.len() + self.parameters.len() + j
    }

    /// The names of all variables, in layout order, for printing.
    pub fn symbols(&self) -> Symbols {
        Symbols::new(
            self.dual
                .iter()
                .chain(&self.parameters)
                .chain(&self.gradient)
                .cloned(),
        )
    }
}

/// A magnetic term `B = Σ_r p_r C_r + C_0 + Σ_m p^m C_m`: one two-form per parameter, a constant
/// one, and one for each other monomial in the parameters that a value takes (`Gamma/m`,
/// `rho*Gamma`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Magnetic {
    /// `C_r` for each parameter `p_r`, in parameter order.
    pub per_parameter: Vec<TwoForm>,
    /// The constant part `C_0`.
    pub constant: TwoForm,
    /// `(p^m, C_m)` for the monomials in the parameters that are neither 1 nor a single
    /// parameter (variable `r` of a monomial is parameter `r`; exponents may be negative), in
    /// increasing monomial order, each form non-zero.
    pub monomials: Vec<(Monomial, TwoForm)>,
}

impl Magnetic {
    /// `B_ij` as a polynomial in the parameters (layout of [`Coordinates`]).
    fn entry(&self, coords: &Coordinates, i: usize, j: usize) -> Polynomial {
        let mut p = Polynomial::constant(self.constant.get(i, j));
        for (r, form) in self.per_parameter.iter().enumerate() {
            let c = form.get(i, j);
            if !c.is_zero() {
                p.add_term(Monomial::var(coords.param(r)), &c);
            }
        }
        for (m, form) in &self.monomials {
            let c = form.get(i, j);
            if !c.is_zero() {
                let m =
                    Monomial::from_pairs(m.factors().iter().map(|(r, e)| (coords.param(*r), *e)));
                p.add_term(m, &c);
            }
        }
        p
    }

    /// `B_ij` at parameter values, in floating point; `None` when a value is missing.
    pub fn eval_f64(&self, i: usize, j: usize, params: &[f64]) -> Option<f64> {
        let mut p = Polynomial::zero();
        for (coef, form) in self.parts() {
            p.add_scaled(&form.get(i, j), &coef);
        }
        p.eval_f64(params)
    }

    /// True when the term vanishes.
    pub fn is_zero(&self) -> bool {
        self.constant.is_zero()
            && self.per_parameter.iter().all(TwoForm::is_zero)
            && self.monomials.iter().all(|(_, f)| f.is_zero())
    }

    /// Every part with its coefficient as a polynomial in the parameters (variable `r` is
    /// parameter `r`): `(p_r, C_r)`, `(1, C_0)`, `(p^m, C_m)`, the zero ones left out.
    pub fn parts(&self) -> Vec<(Polynomial, &TwoForm)> {
        let mut out: Vec<(Polynomial, &TwoForm)> = Vec::new();
        for (r, f) in self.per_parameter.iter().enumerate() {
            out.push((Polynomial::var(r), f));
        }
        out.push((Polynomial::constant(Rational::ONE), &self.constant));
        for (m, f) in &self.monomials {
            out.push((Polynomial::term(Rational::ONE, m.clone()), f));
        }
        out.retain(|(_, f)| !f.is_zero());
        out
    }
}

/// A failing component of the Jacobi identity of a Poisson tensor.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SchoutenFailure {
    /// The three coordinates `(i, j, k)`, `i < j < k`, by name.
    pub triple: [String; 3],
    /// `Σ_l (Λ_il ∂_l Λ_jk + Λ_jl ∂_l Λ_ki + Λ_kl ∂_l Λ_ij)`, printed.
    pub residual: String,
}

impl fmt::Display for SchoutenFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = &self.triple;
        write!(
            f,
            "the Poisson tensor fails the Jacobi identity: [Λ, Λ] at ({a}, {b}, {c}) is {} (it must be 0)",
            self.residual
        )
    }
}

/// The bracket a Poisson tensor is the Lie–Poisson tensor of.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Structure {
    /// An algebra with rational structure constants.
    Constant(Algebra),
    /// A family with parameters in its structure constants (the first parameters of the layout).
    Family(ParametricAlgebra),
}

/// A Poisson tensor on g*: the Lie–Poisson tensor of an algebra (or of a family with parameters
/// in its structure constants), with an optional magnetic term.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PoissonTensor {
    structure: Structure,
    sign: Sign,
    coords: Coordinates,
    magnetic: Magnetic,
}

/// Why a Poisson tensor could not be built: data whose sizes do not fit the algebra.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PoissonError {
    /// A list has the wrong length or a form the wrong dimension.
    Shape {
        /// What was given (`the dual coordinate names`, `the magnetic forms`, ..).
        what: &'static str,
        /// The size the algebra or the parameters require.
        expected: usize,
        /// The size given.
        found: usize,
    },
    /// The parameters of a magnetic term on a family must begin with the family's own.
    FamilyParameters {
        /// The family's parameters, which must come first.
        family: Vec<String>,
        /// The parameters given.
        given: Vec<String>,
    },
}

impl fmt::Display for PoissonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PoissonError::Shape {
                what,
                expected,
                found,
            } => write!(
                f,
                "{what}: {found} given, but {expected} are needed (one per basis element or parameter)"
            ),
            PoissonError::FamilyParameters { family, given } => write!(
                f,
                "the parameters {} must begin with the algebra's own, {}",
                given.join(", "),
                family.join(", ")
            ),
        }
    }
}

impl std::error::Error for PoissonError {}

impl PoissonTensor {
    /// The Lie–Poisson tensor of `algebra` with the given sign and dual coordinate names (one per
    /// basis element). The gradient components are named after the basis.
    pub fn lie_poisson(
        algebra: &Algebra,
        sign: Sign,
        dual: Vec<String>,
    ) -> Result<PoissonTensor, PoissonError> {
        let n = algebra.dim();
        if dual.len() != n {
            return Err(PoissonError::Shape {
                what: "the dual coordinate names",
                expected: n,
                found: dual.len(),
            });
        }
        Ok(PoissonTensor {
            coords: Coordinates {
                dual,
                parameters: Vec::new(),
                gradient: algebra.names().to_vec(),
            },
            structure: Structure::Constant(algebra.clone()),
            sign,
            magnetic: Magnetic {
                per_parameter: Vec::new(),
                constant: TwoForm::zero(n),
                monomials: Vec::new(),
            },
        })
    }

    /// The Lie–Poisson tensor of a family with parameters in its structure constants: its
    /// entries are polynomials in the dual coordinates and the family's parameters, which are the
    /// first parameters of the layout (a magnetic term may add more).
    pub fn lie_poisson_family(
        family: &ParametricAlgebra,
        sign: Sign,
        dual: Vec<String>,
    ) -> Result<PoissonTensor, PoissonError> {
        let n = family.dim();
        if dual.len() != n {
            return Err(PoissonError::Shape {
                what: "the dual coordinate names",
                expected: n,
                found: dual.len(),
            });
        }
        let r = family.parameters().len();
        Ok(PoissonTensor {
            coords: Coordinates {
                dual,
                parameters: family.parameters().to_vec(),
                gradient: family.names().to_vec(),
            },
            structure: Structure::Family(family.clone()),
            sign,
            magnetic: Magnetic {
                per_parameter: vec![TwoForm::zero(n); r],
                constant: TwoForm::zero(n),
                monomials: Vec::new(),
            },
        })
    }

    /// The tensor with parameter `r` set to 0: the magnetic term loses its part in `p_r`, and a
    /// family's structure constants are taken at `p_r = 0` (the parameter stays in the layout).
    /// It is Poisson when `self` is: the other parts are unchanged cocycles, and a family is a
    /// Lie algebra at every value. `None` when `r` stands in a denominator of the structure
    /// constants (0 is not a value there) or is out of range.
    pub fn with_parameter_zero(&self, r: usize) -> Option<PoissonTensor> {
        self.with_parameter(r, &Rational::ZERO)
    }

    /// The tensor with parameter `r` set to `value`: the magnetic term's part in `p_r` joins the
    /// others with the value in its coefficient, and a family's structure constants are taken at
    /// `p_r = value` (the parameter stays in the layout, unused). It is Poisson when `self` is.
    /// `None` when `r` is out of range, or `value` is 0 and `r` stands in a denominator.
    pub fn with_parameter(&self, r: usize, value: &Rational) -> Option<PoissonTensor> {
        let n = self.dim();
        let mut t = self.clone();
        let own = std::mem::replace(t.magnetic.per_parameter.get_mut(r)?, TwoForm::zero(n));
        t.magnetic.constant = t.magnetic.constant.add_scaled(value, &own);
        let mut rest = Vec::new();
        for (m, f) in std::mem::take(&mut t.magnetic.monomials) {
            let e = m.exponent(r);
            if e == 0 {
                rest.push((m, f));
                continue;
            }
            let x = if e < 0 { value.recip()? } else { value.clone() };
            let c = x.pow(e.unsigned_abs());
            let m = Monomial::from_pairs(m.factors().iter().copied().filter(|(v, _)| *v != r));
            match *m.factors() {
                [] => t.magnetic.constant = t.magnetic.constant.add_scaled(&c, &f),
                [(q, 1)] => {
                    let p = &mut t.magnetic.per_parameter[q];
                    *p = p.add_scaled(&c, &f);
                }
                _ => rest.push((m, TwoForm::zero(n).add_scaled(&c, &f))),
            }
        }
        let mut t = t.with_magnetic_monomials(rest).ok()?;
        if let Structure::Family(f) = &self.structure {
            if r < f.parameters().len() {
                t.structure = Structure::Family(f.with_value(r, value)?);
            }
        }
        Some(t)
    }

    /// The tensor at the parameter values `values` (`values[r]` for parameter `r`, as many as
    /// the tensor has): every parameter set ([`PoissonTensor::with_parameter`]), a family's
    /// structure constants become those of the algebra at these values, and the layout of
    /// [`Coordinates`] is kept, so polynomials of the tensor's and of `self`'s read alike; a
    /// Casimir search on it counts the degree in the coordinates alone. `None` when the number
    /// of values is not the number of parameters or a parameter in a denominator is 0.
    ///
    /// ```
    /// use lie_core::{ParametricAlgebra, Polynomial, PoissonTensor, Rational, Sign};
    /// // [e1, e2] = e3, [e2, e3] = e1, [e3, e1] = eps e2: so(3) at eps = 1.
    /// let one = |k| vec![(k, Polynomial::constant(Rational::ONE))];
    /// let g = ParametricAlgebra::from_brackets(
    ///     ["e1", "e2", "e3"].map(String::from).to_vec(),
    ///     vec!["eps".to_string()],
    ///     vec![(0, 1, one(2)), (1, 2, one(0)), (2, 0, vec![(1, Polynomial::var(0))])],
    /// )
    /// .unwrap();
    /// let names = vec!["m1".to_string(), "m2".into(), "m3".into()];
    /// let t = PoissonTensor::lie_poisson_family(&g, Sign::Minus, names).unwrap();
    /// // Its Casimir m1² + eps m2² + m3² has degree 3 in the family's layout …
    /// assert!(t.casimirs(2).unwrap().is_empty());
    /// let generic = t.casimirs(3).unwrap();
    /// let symbols = t.coordinates().symbols();
    /// assert_eq!(generic[0].display(&symbols).to_string(), "m2^2*eps + m1^2 + m3^2");
    /// // … and is m1² + m2² + m3² at eps = 1.
    /// let so3 = t.at_parameters(&[Rational::ONE]).unwrap();
    /// let c = so3.casimirs(2).unwrap();
    /// assert_eq!(c.len(), 1);
    /// assert_eq!(c[0].display(&symbols).to_string(), "m1^2 + m2^2 + m3^2");
    /// assert!(so3.algebra().is_some());
    /// ```
    pub fn at_parameters(&self, values: &[Rational]) -> Option<PoissonTensor> {
        if values.len() != self.coords.parameters.len() {
            return None;
        }
        let mut t = self.clone();
        for (r, v) in values.iter().enumerate() {
            t = t.with_parameter(r, v)?;
        }
        if let Structure::Family(f) = &self.structure {
            t.structure = Structure::Constant(f.at(&values[..f.parameters().len()])?);
        }
        Some(t)
    }

    /// Adds the magnetic term `B = Σ_r p_r C_r + C_0` with the named parameters. The tensor is
    /// Poisson for every value of the parameters exactly when each form is a 2-cocycle; that is not
    /// required here, so that [`PoissonTensor::check_jacobi`] can report what fails. There must
    /// be one form per parameter, each on the algebra's dimension; on a family, the parameters
    /// begin with the family's own.
    pub fn with_magnetic(
        mut self,
        parameters: Vec<String>,
        per_parameter: Vec<TwoForm>,
        constant: TwoForm,
    ) -> Result<PoissonTensor, PoissonError> {
        let n = self.dim();
        if let Structure::Family(f) = &self.structure {
            if !parameters.starts_with(f.parameters()) {
                return Err(PoissonError::FamilyParameters {
                    family: f.parameters().to_vec(),
                    given: parameters,
                });
            }
        }
        if per_parameter.len() != parameters.len() {
            return Err(PoissonError::Shape {
                what: "the magnetic forms",
                expected: parameters.len(),
                found: per_parameter.len(),
            });
        }
        if let Some(f) = per_parameter
            .iter()
            .chain([&constant])
            .find(|f| f.dim() != n)
        {
            return Err(PoissonError::Shape {
                what: "the dimension of a magnetic form",
                expected: n,
                found: f.dim(),
            });
        }
        self.coords.parameters = parameters;
        self.magnetic = Magnetic {
            per_parameter,
            constant,
            monomials: Vec::new(),
        };
        Ok(self)
    }

    /// Adds to the magnetic term the parts `p^m C_m` for monomials in the parameters that are
    /// neither 1 nor a single parameter (`Gamma/m`: the monomial `Gamma·m⁻¹`; variable `r` is
    /// parameter `r`). Each form must be on the algebra's dimension and each variable a
    /// parameter; parts on the same monomial are added.
    pub fn with_magnetic_monomials(
        mut self,
        monomials: Vec<(Monomial, TwoForm)>,
    ) -> Result<PoissonTensor, PoissonError> {
        let n = self.dim();
        let r = self.coords.parameters.len();
        let mut merged: std::collections::BTreeMap<Monomial, TwoForm> = Default::default();
        for (m, f) in self.magnetic.monomials.drain(..).chain(monomials) {
            if f.dim() != n {
                return Err(PoissonError::Shape {
                    what: "the dimension of a magnetic form",
                    expected: n,
                    found: f.dim(),
                });
            }
            if let Some(v) = m.factors().iter().map(|(v, _)| *v).find(|v| *v >= r) {
                return Err(PoissonError::Shape {
                    what: "a parameter of a magnetic monomial",
                    expected: r,
                    found: v + 1,
                });
            }
            let e = merged.entry(m).or_insert_with(|| TwoForm::zero(n));
            *e = e.add_scaled(&Rational::ONE, &f);
        }
        self.magnetic.monomials = merged.into_iter().filter(|(_, f)| !f.is_zero()).collect();
        Ok(self)
    }

    /// The algebra; `None` for the tensor of a family with parameters in its structure
    /// constants ([`PoissonTensor::family`]).
    pub fn algebra(&self) -> Option<&Algebra> {
        match &self.structure {
            Structure::Constant(a) => Some(a),
            Structure::Family(_) => None,
        }
    }

    /// The family, for the tensor of an algebra with parameters in its structure constants.
    pub fn family(&self) -> Option<&ParametricAlgebra> {
        match &self.structure {
            Structure::Constant(_) => None,
            Structure::Family(f) => Some(f),
        }
    }

    /// The basis names of the algebra (or family).
    pub fn basis(&self) -> &[String] {
        match &self.structure {
            Structure::Constant(a) => a.names(),
            Structure::Family(f) => f.names(),
        }
    }

    /// The sign of the bracket.
    pub fn sign(&self) -> Sign {
        self.sign
    }

    /// The variable names and layout.
    pub fn coordinates(&self) -> &Coordinates {
        &self.coords
    }

    /// The magnetic term.
    pub fn magnetic(&self) -> &Magnetic {
        &self.magnetic
    }

    /// The dimension of g*.
    pub fn dim(&self) -> usize {
        self.basis().len()
    }

    /// The Lie–Poisson part `∓Σ_k c_ij^k μ_k` of `Λ_ij` (for a family, the constants are
    /// polynomials in its parameters).
    pub fn lie_poisson_entry(&self, i: usize, j: usize) -> Polynomial {
        let s = match self.sign {
            Sign::Minus => Rational::from(-1),
            Sign::Plus => Rational::ONE,
        };
        let mut p = Polynomial::zero();
        match &self.structure {
            Structure::Constant(a) => {
                for (k, c) in a.bracket_basis(i, j) {
                    p.add_term(Monomial::var(self.coords.mu(*k)), &(&s * c));
                }
            }
            Structure::Family(f) => {
                for (k, c) in f.bracket_basis(i, j) {
                    let c = c.map_vars(|r| self.coords.param(r)).scale(&s);
                    p.add_product(&c, &Polynomial::var(self.coords.mu(*k)));
                }
            }
        }
        p
    }

    /// The magnetic part `−B_ij` of `Λ_ij`.
    pub fn magnetic_entry(&self, i: usize, j: usize) -> Polynomial {
        -self.magnetic.entry(&self.coords, i, j)
    }

    /// `Λ_ij(μ)`, a polynomial in the dual coordinates and the parameters.
    pub fn entry(&self, i: usize, j: usize) -> Polynomial {
        &self.lie_poisson_entry(i, j) + &self.magnetic_entry(i, j)
    }

    /// The whole matrix `Λ(μ)`.
    pub fn matrix(&self) -> Vec<Vec<Polynomial>> {
        let n = self.dim();
        (0..n)
            .map(|i| (0..n).map(|j| self.entry(i, j)).collect())
            .collect()
    }

    /// `Λ(μ)` at a point, with parameter values, in floating point; `None` when a length is wrong.
    pub fn eval_f64(&self, mu: &[f64], params: &[f64]) -> Option<Vec<Vec<f64>>> {
        let n = self.dim();
        if mu.len() != n || params.len() != self.coords.parameters.len() {
            return None;
        }
        let mut point = mu.to_vec();
        point.extend_from_slice(params);
        point.extend(std::iter::repeat_n(0.0, n));
        (0..n)
            .map(|i| (0..n).map(|j| self.entry(i, j).eval_f64(&point)).collect())
            .collect()
    }

    /// The Poisson bracket `{F, G} = ∇Fᵀ Λ ∇G` of two polynomials in the layout's variables
    /// (derivatives are taken in the dual coordinates).
    pub fn bracket(&self, f: &Polynomial, g: &Polynomial) -> Polynomial {
        let n = self.dim();
        let df: Vec<Polynomial> = (0..n).map(|i| f.derivative(self.coords.mu(i))).collect();
        let dg: Vec<Polynomial> = (0..n).map(|i| g.derivative(self.coords.mu(i))).collect();
        let mut s = Polynomial::zero();
        for (i, fi) in df.iter().enumerate() {
            if fi.is_zero() {
                continue;
            }
            for (j, gj) in dg.iter().enumerate() {
                if gj.is_zero() || i == j {
                    continue;
                }
                let l = self.entry(i, j);
                if !l.is_zero() {
                    s = &s + &(&(fi * &l) * gj);
                }
            }
        }
        s
    }

    /// The Jacobi identity of the tensor, checked symbolically as the vanishing of the Schouten
    /// bracket `[Λ, Λ]`: every component `(i, j, k)`, `i < j < k`, of
    /// `Σ_l (Λ_il ∂_l Λ_jk + Λ_jl ∂_l Λ_ki + Λ_kl ∂_l Λ_ij)` must be zero. Returns the failing
    /// components; for a magnetic term that is not a cocycle they name where it fails.
    pub fn check_jacobi(&self) -> Vec<SchoutenFailure> {
        let n = self.dim();
        let lam = self.matrix();
        let dl: Vec<Vec<Vec<Polynomial>>> = (0..n)
            .map(|l| {
                (0..n)
                    .map(|i| {
                        (0..n)
                            .map(|j| lam[i][j].derivative(self.coords.mu(l)))
                            .collect()
                    })
                    .collect()
            })
            .collect();
        let names = self.coords.symbols();
        let mut fails = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let mut s = Polynomial::zero();
                    for l in 0..n {
                        for (a, b, c) in [(i, j, k), (j, k, i), (k, i, j)] {
                            if !lam[a][l].is_zero() && !dl[l][b][c].is_zero() {
                                s = &s + &(&lam[a][l] * &dl[l][b][c]);
                            }
                        }
                    }
                    if !s.is_zero() {
                        fails.push(SchoutenFailure {
                            triple: [
                                self.coords.dual[i].clone(),
                                self.coords.dual[j].clone(),
                                self.coords.dual[k].clone(),
                            ],
                            residual: s.display(&names).to_string(),
                        });
                    }
                }
            }
        }
        fails
    }

    /// The central extension that carries the magnetic term as central coordinates: one central
    /// element per parameter and, when the constant part is non-zero, one more whose coordinate is
    /// fixed at 1. The magnetic tensor is the Lie–Poisson tensor of this extension restricted to the
    /// hyperplane where the central coordinates equal the parameters. `None` when a form is not a
    /// cocycle (then no such extension exists), for a family (whose brackets are not rational),
    /// and for a magnetic term with parts in products or quotients of parameters.
    pub fn central_extension(&self) -> Option<(Algebra, Vec<CentralValue>)> {
        let algebra = self.algebra()?;
        if !self.magnetic.monomials.is_empty() {
            return None;
        }
        let mut names = Vec::new();
        let mut forms = Vec::new();
        let mut values = Vec::new();
        let taken = |s: &str| algebra.names().iter().any(|n| n == s);
        let fresh = |base: &str| {
            let mut s = format!("z_{base}");
            while taken(&s) {
                s.push('_');
            }
            s
        };
        // Sign: the extension's minus tensor has −C_ij z, and −B_ij = −Σ p_r C_r − C_0.
        let sign = match self.sign {
            Sign::Minus => Rational::ONE,
            Sign::Plus => Rational::from(-1),
        };
        for (r, f) in self.magnetic.per_parameter.iter().enumerate() {
            if f.is_zero() {
                continue;
            }
            names.push(fresh(&self.coords.parameters[r]));
            forms.push(TwoForm::zero(f.dim()).add_scaled(&sign, f));
            values.push(CentralValue::Parameter(r));
        }
        if !self.magnetic.constant.is_zero() {
            names.push(fresh("one"));
            forms.push(TwoForm::zero(self.dim()).add_scaled(&sign, &self.magnetic.constant));
            values.push(CentralValue::One);
        }
        for f in &forms {
            if !check_cocycle(algebra, f).ok()?.is_empty() {
                return None;
            }
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let ext = algebra.central_extension(&refs, &forms).ok()?;
        Some((ext.algebra, values))
    }
}

/// What a central coordinate of [`PoissonTensor::central_extension`] stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CentralValue {
    /// The parameter with this index.
    Parameter(usize),
    /// The constant 1.
    One,
}

/// Monomials of total degree `1..=d` in `n` variables, in the canonical monomial order.
pub(crate) fn monomials_up_to(n: usize, d: u32) -> Vec<Monomial> {
    let mut out = Vec::new();
    fn rec(
        start: usize,
        n: usize,
        left: u32,
        cur: &mut Vec<(usize, u32)>,
        out: &mut Vec<Monomial>,
    ) {
        if !cur.is_empty() {
            out.push(Monomial::from_pairs(
                cur.iter().map(|(v, e)| (*v, *e as i32)),
            ));
        }
        if left == 0 {
            return;
        }
        for v in start..n {
            for e in 1..=left {
                cur.push((v, e));
                rec(v + 1, n, left - e, cur, out);
                cur.pop();
            }
        }
    }
    rec(0, n, d, &mut Vec::new(), &mut out);
    out.sort();
    out
}

/// Count of monomials of degree `1..=d` in `n` variables: `C(n + d, d) − 1`, or `None` on
/// overflow.
pub fn monomial_count(n: usize, d: u32) -> Option<u128> {
    let mut c: u128 = 1;
    for k in 1..=d as u128 {
        c = c.checked_mul(n as u128 + k)? / k;
    }
    Some(c - 1)
}

/// The kernel of the Casimir equations `Σ_i ∂_i C Λ_ij = 0` (every `j`) on the unknown
/// coefficients of the monomials `monos` (`lams[i][j]` is `Λ_ij`): one vector per free column, in
/// the columns of `monos`.
pub(crate) fn casimir_block(monos: &[&Monomial], lams: &[Vec<Polynomial>]) -> Vec<SparseVec> {
    // Entries keyed by row (j, monomial of the product), with their column (unknown monomial);
    // the kernel does not depend on the order of the rows, only on their entries.
    let mut entries: Vec<((usize, Monomial), usize, Rational)> = Vec::new();
    for (col, m) in monos.iter().enumerate() {
        let mp = Polynomial::term(Rational::ONE, (*m).clone());
        // Only the variables of the monomial have a non-zero derivative.
        for &(i, _) in m.factors() {
            let Some(row) = lams.get(i) else { continue };
            let di = mp.derivative(i);
            if di.is_zero() {
                continue;
            }
            for (j, l) in row.iter().enumerate() {
                if l.is_zero() {
                    continue;
                }
                for (mono, c) in (&di * l).terms() {
                    entries.push(((j, mono.clone()), col, c.clone()));
                }
            }
        }
    }
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    let mut rows: Vec<SparseVec> = Vec::new();
    let mut at = 0;
    while at < entries.len() {
        let len = entries[at..].partition_point(|e| e.0 == entries[at].0);
        let r = crate::linalg::canonicalize(
            entries[at..at + len]
                .iter_mut()
                .map(|e| (e.1, std::mem::take(&mut e.2)))
                .collect(),
        );
        if !r.is_empty() {
            rows.push(r);
        }
        at += len;
    }
    crate::linalg::kernel_of_rows(monos.len(), &rows)
}

/// The polynomials `C` of degree `1..=d` in the variables `0..n` with `Σ_i ∂_i C Λ_ij = 0` for
/// every `j`, where `lam(i, j)` gives `Λ_ij`: one system with every monomial an unknown, the
/// reference the graded search of [`crate::casimirs`] (the same system split by weight) is tested
/// against.
#[cfg(test)]
pub(crate) fn casimir_kernel(
    n: usize,
    d: u32,
    lam: &dyn Fn(usize, usize) -> Polynomial,
) -> Vec<Polynomial> {
    let monos = monomials_up_to(n, d);
    let lams: Vec<Vec<Polynomial>> = (0..n)
        .map(|i| (0..n).map(|j| lam(i, j)).collect())
        .collect();
    let all: Vec<&Monomial> = monos.iter().collect();
    casimir_block(&all, &lams)
        .into_iter()
        .map(|v| Polynomial::from_terms(v.into_iter().map(|(c, x)| (monos[c].clone(), x))))
        .collect()
}
