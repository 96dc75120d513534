//! A vector field compiled at run time from exact [`Equations`], for systems that were not declared
//! with the macro (the `lie simulate` command): one flat program per quantity, evaluated in
//! floating point with no allocation.

use std::fmt;

use crate::VectorField;
use lie_core::{Equations, Hamiltonian, Polynomial};

/// Polynomials in the point `x` (μ, then for a kinetic Hamiltonian ∂H/∂μ, then ones) lowered to
/// one flat program: for each output its constant, its terms `c·x_k·x_l` of degree at most 2 as
/// triples (a linear term's second factor is the slot `one`, which holds 1; every term of a
/// quadratic Hamiltonian's equations, and of a kinetic one's in μ and ∂H/∂μ, is one of these), and
/// any other term (degree 3 or more, or a negative exponent) as a coefficient and a run of
/// factors. The parameters' values are in the coefficients, each rounded once from its exact
/// value. Nothing is allocated to evaluate it.
#[derive(Clone, Debug, Default)]
struct Flat {
    /// Each output's constant and the ranges of its terms, read together.
    spans: Vec<Span>,
    quadratic: Vec<(f64, u32, u32)>,
    /// Whether a term reads the slot of ones.
    uses_one: bool,
    coefficients: Vec<f64>,
    /// The first factor of each other term, then the end.
    terms: Vec<u32>,
    /// `(variable, exponent)`, the variable an index of `x`.
    factors: Vec<(u32, i32)>,
}

/// One output of a [`Flat`] program: its constant, and where its quadratic and other terms are.
#[derive(Clone, Copy, Debug, Default)]
struct Span {
    constant: f64,
    quadratic: (u32, u32),
    other: (u32, u32),
}

impl Flat {
    /// The program of `polys`, polynomials in the point (see [`at_point`]) whose slot `one`
    /// holds 1.
    fn of(polys: &[Polynomial], one: usize) -> Flat {
        let one = one as u32;
        let mut f = Flat {
            terms: vec![0],
            ..Flat::default()
        };
        for p in polys {
            let start = (f.quadratic.len(), f.coefficients.len());
            let mut constant = 0.0;
            for (m, c) in p.terms() {
                let c = c.to_f64();
                match *m.factors() {
                    [] => constant = c,
                    [(k, 1)] => {
                        f.quadratic.push((c, k as u32, one));
                        f.uses_one = true;
                    }
                    [(k, 2)] => f.quadratic.push((c, k as u32, k as u32)),
                    [(k, 1), (l, 1)] => f.quadratic.push((c, k as u32, l as u32)),
                    _ => {
                        f.coefficients.push(c);
                        for &(v, e) in m.factors() {
                            let var = v as u32;
                            if (1..=4).contains(&e) {
                                f.factors.extend(std::iter::repeat_n((var, 1), e as usize));
                            } else {
                                f.factors.push((var, e));
                            }
                        }
                        f.terms.push(f.factors.len() as u32);
                    }
                }
            }
            f.spans.push(Span {
                constant,
                quadratic: (start.0 as u32, f.quadratic.len() as u32),
                other: (start.1 as u32, f.coefficients.len() as u32),
            });
        }
        f
    }

    /// Every output at the point `x`, into `out` (one per output). A program of quadratic terms
    /// alone takes a loop of its own.
    #[inline]
    fn eval_into(&self, x: &[f64], out: &mut [f64]) {
        if self.coefficients.is_empty() {
            for (w, span) in out.iter_mut().zip(&self.spans) {
                let (a, b) = span.quadratic;
                let mut s = span.constant;
                for &(c, k, l) in &self.quadratic[a as usize..b as usize] {
                    s += c * x[k as usize] * x[l as usize];
                }
                *w = s;
            }
        } else {
            for (o, w) in out.iter_mut().enumerate() {
                *w = self.eval(o, x);
            }
        }
    }

    /// Output `i` at the point `x`.
    #[inline]
    fn eval(&self, i: usize, x: &[f64]) -> f64 {
        let span = &self.spans[i];
        let mut s = span.constant;
        let (a, b) = span.quadratic;
        for &(c, k, l) in &self.quadratic[a as usize..b as usize] {
            s += c * x[k as usize] * x[l as usize];
        }
        if span.other.0 != span.other.1 {
            s += self.other_terms(span.other, x);
        }
        s
    }

    /// The terms of degree 3 or more or with a negative exponent in `range`, at `x`.
    fn other_terms(&self, range: (u32, u32), x: &[f64]) -> f64 {
        let mut s = 0.0;
        for t in range.0 as usize..range.1 as usize {
            let mut p = self.coefficients[t];
            let factors = &self.factors[self.terms[t] as usize..self.terms[t + 1] as usize];
            for &(v, e) in factors {
                let x = x[v as usize];
                p *= if e == 1 { x } else { x.powi(e) };
            }
            s += p;
        }
        s
    }

    /// Whether output `i` is the zero polynomial.
    fn is_zero(&self, i: usize) -> bool {
        let span = &self.spans[i];
        span.constant == 0.0 && span.quadratic.0 == span.quadratic.1 && span.other.0 == span.other.1
    }
}

/// `p` (in the layout of the equations' coordinates: μ, parameters, gradient) at the exact
/// parameter values `params`, in the point's variables: μ_i is `i`, ∂H/∂μ_j is `n + j`. `None`
/// when a parameter in a denominator is 0.
fn at_point(p: &Polynomial, n: usize, params: &[lie_core::Rational]) -> Option<Polynomial> {
    let mut q = p.clone();
    for (r, v) in params.iter().enumerate() {
        if q.variables().contains(&(n + r)) {
            q = q.with_value(n + r, v)?;
        }
    }
    let k = params.len();
    Some(q.map_vars(|v| if v < n { v } else { v - k }))
}

/// Why a run-time field could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum FieldError {
    /// The equations have another dimension than the field.
    Dimension {
        /// The field's dimension.
        expected: usize,
        /// The equations' dimension.
        found: usize,
    },
    /// Parameter values of the wrong number.
    Parameters {
        /// How many the system has.
        expected: usize,
        /// How many were given.
        found: usize,
    },
    /// A kinetic Hamiltonian needs a mass matrix.
    MissingMass,
    /// The mass matrix was refused.
    Mass(crate::numeric::MassMatrixError),
    /// A coefficient of the equations or the Hamiltonian is beyond the range of `f64`.
    BeyondF64,
    /// A parameter was given a value that is not a finite number.
    NotFinite {
        /// The parameter's name.
        parameter: String,
    },
    /// A parameter that stands in a denominator of the equations (of the Hamiltonian, a
    /// family's brackets or the magnetic term) was given the value 0.
    ZeroDenominator {
        /// The parameter's name.
        parameter: String,
    },
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FieldError::Dimension { expected, found } => {
                write!(
                    f,
                    "the equations have dimension {found}, expected {expected}"
                )
            }
            FieldError::Parameters { expected, found } => write!(
                f,
                "the system has {expected} parameter(s) but {found} value(s) were given"
            ),
            FieldError::MissingMass => write!(
                f,
                "a kinetic Hamiltonian needs a mass matrix (H = ½ μᵀ M⁻¹ μ)"
            ),
            FieldError::Mass(e) => write!(f, "{e}"),
            FieldError::NotFinite { parameter } => write!(
                f,
                "the parameter {parameter} must be a finite number"
            ),
            FieldError::ZeroDenominator { parameter } => write!(
                f,
                "the parameter {parameter} stands in a denominator of the equations, so it must not be 0"
            ),
            FieldError::BeyondF64 => write!(
                f,
                "a coefficient of the equations or the Hamiltonian is beyond the range of floating point (about 1.8e308), which the numeric code computes in; scale the system"
            ),
        }
    }
}

impl std::error::Error for FieldError {}

/// The vector field of exact equations with numeric parameters (and a mass matrix for a kinetic
/// Hamiltonian), with its exact Jacobian, each lowered once to a flat program with the parameters'
/// values in its coefficients (rounded once each, from the exact coefficient at the values).
#[derive(Clone, Debug)]
pub struct CompiledField<const N: usize> {
    params: Vec<f64>,
    minv: Option<[[f64; N]; N]>,
    rhs: Flat,
    /// `∂f_i/∂μ_k` directly (output `i·N + k`), and `∂f_i/∂g_j` (kinetic case).
    d_mu: Flat,
    d_grad: Flat,
    energy: Flat,
    grad_poly: Flat,
    kinetic: bool,
}

impl<const N: usize> CompiledField<N> {
    /// Compiles `eq` with parameter values `params` and, for a kinetic Hamiltonian, the mass matrix.
    pub fn new(
        eq: &Equations,
        params: &[f64],
        mass: Option<&[[f64; N]; N]>,
    ) -> Result<CompiledField<N>, FieldError> {
        if eq.len() != N {
            return Err(FieldError::Dimension {
                expected: N,
                found: eq.len(),
            });
        }
        let c = eq.coordinates();
        if params.len() != c.parameters.len() {
            return Err(FieldError::Parameters {
                expected: c.parameters.len(),
                found: params.len(),
            });
        }
        if !eq.fits_f64() {
            return Err(FieldError::BeyondF64);
        }
        let zero = |r: usize| FieldError::ZeroDenominator {
            parameter: c.parameters[r].clone(),
        };
        for r in eq.denominator_parameters() {
            if params[r] == 0.0 {
                return Err(zero(r));
            }
        }
        let exact: Vec<lie_core::Rational> = params
            .iter()
            .enumerate()
            .map(|(r, v)| {
                lie_core::Rational::from_f64(*v).ok_or_else(|| FieldError::NotFinite {
                    parameter: c.parameters[r].clone(),
                })
            })
            .collect::<Result<_, _>>()?;
        let kinetic = matches!(eq.hamiltonian(), Hamiltonian::Kinetic);
        let minv = if kinetic {
            let m = mass.ok_or(FieldError::MissingMass)?;
            Some(crate::numeric::spd_inverse(m).map_err(FieldError::Mass)?)
        } else {
            None
        };
        // A parameter in a denominator is non-zero (checked above), so every substitution holds.
        let fixed = |p: &Polynomial| {
            at_point(p, N, &exact).ok_or_else(|| {
                let r = (0..params.len()).find(|r| params[*r] == 0.0).unwrap_or(0);
                zero(r)
            })
        };
        let rhs: Vec<Polynomial> = (0..N)
            .map(|i| fixed(&eq.rhs(i)))
            .collect::<Result<_, _>>()?;
        // The slot of ones: after μ, or after μ and the gradient in the kinetic case.
        let one = if kinetic { 2 * N } else { N };
        let derivatives = |var: &dyn Fn(usize) -> usize| -> Flat {
            let d: Vec<Polynomial> = rhs
                .iter()
                .flat_map(|f| (0..N).map(|k| f.derivative(var(k))))
                .collect();
            Flat::of(&d, one)
        };
        let energy = match eq.hamiltonian() {
            Hamiltonian::Kinetic => Flat::of(&[Polynomial::zero()], one),
            Hamiltonian::Polynomial(h) => Flat::of(&[fixed(h)?], one),
        };
        let grad: Vec<Polynomial> = (0..N)
            .map(|j| fixed(eq.gradient(j)))
            .collect::<Result<_, _>>()?;
        Ok(CompiledField {
            params: params.to_vec(),
            minv,
            d_mu: derivatives(&|k| k),
            d_grad: derivatives(&|j| N + j),
            rhs: Flat::of(&rhs, one),
            energy,
            grad_poly: Flat::of(&grad, one),
            kinetic,
        })
    }

    /// The gradient `∂H/∂μ` (`M⁻¹ μ` in the kinetic case).
    pub fn gradient(&self, mu: &[f64; N]) -> [f64; N] {
        match &self.minv {
            Some(mi) => std::array::from_fn(|j| (0..N).map(|k| mi[j][k] * mu[k]).sum()),
            None => {
                let x = [*mu, [1.0; N]];
                let x = x.as_flattened();
                std::array::from_fn(|j| self.grad_poly.eval(j, x))
            }
        }
    }

    /// The energy `H(μ)`.
    pub fn energy(&self, mu: &[f64; N]) -> f64 {
        if self.kinetic {
            let g = self.gradient(mu);
            0.5 * (0..N).map(|i| mu[i] * g[i]).sum::<f64>()
        } else {
            self.energy.eval(0, [*mu, [1.0; N]].as_flattened())
        }
    }

    /// The parameter values.
    pub fn params(&self) -> &[f64] {
        &self.params
    }

    /// The point of the programs in the kinetic case: μ, the gradient `M⁻¹ μ`, ones.
    #[inline]
    fn kinetic_point(mu: &[f64; N], minv: &[[f64; N]; N]) -> [[f64; N]; 3] {
        [
            *mu,
            std::array::from_fn(|j| (0..N).map(|k| minv[j][k] * mu[k]).sum()),
            [1.0; N],
        ]
    }

    /// The point in the layout of the equations' coordinates: μ, parameters, gradient.
    pub fn layout_point(&self, mu: &[f64; N]) -> Vec<f64> {
        let g = match &self.minv {
            Some(mi) => Self::kinetic_point(mu, mi)[1],
            None => [0.0; N],
        };
        let mut x = Vec::with_capacity(2 * N + self.params.len());
        x.extend_from_slice(mu);
        x.extend_from_slice(&self.params);
        x.extend_from_slice(&g);
        x
    }
}

impl<const N: usize> VectorField<N> for CompiledField<N> {
    #[inline]
    fn rhs(&self, mu: &[f64; N]) -> [f64; N] {
        let (kinetic, plain);
        let x: &[f64] = match &self.minv {
            Some(mi) => {
                kinetic = Self::kinetic_point(mu, mi);
                kinetic.as_flattened()
            }
            None if self.rhs.uses_one => {
                plain = [*mu, [1.0; N]];
                plain.as_flattened()
            }
            None => mu,
        };
        let mut out = [0.0; N];
        self.rhs.eval_into(x, &mut out);
        out
    }

    fn jacobian(&self, mu: &[f64; N]) -> [[f64; N]; N] {
        let kinetic;
        let plain;
        let x: &[f64] = match &self.minv {
            Some(mi) => {
                kinetic = Self::kinetic_point(mu, mi);
                kinetic.as_flattened()
            }
            None => {
                plain = [*mu, [1.0; N]];
                plain.as_flattened()
            }
        };
        std::array::from_fn(|i| {
            std::array::from_fn(|k| {
                let mut s = self.d_mu.eval(i * N + k, x);
                if let Some(mi) = &self.minv {
                    for (j, row) in mi.iter().enumerate() {
                        if !self.d_grad.is_zero(i * N + j) {
                            s += self.d_grad.eval(i * N + j, x) * row[k];
                        }
                    }
                }
                s
            })
        })
    }
}
