//! The JSON documents of the analyses, as serialisable types (feature `serde`): the fields of an
//! exactly judged point (`lie stability --format json`), of a point found in floating point, the
//! equilibria on a leaf (`lie equilibria --format json`) and a branch of equilibria (`lie continue
//! --format json`). The `lie` command writes them in its one-line layout; the Python package reads
//! the same documents, so the keys are one set.

use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

use crate::stability::{Extremum, Found, NumericStability, OnLeaf, Stability};
use crate::{Coordinates, Polynomial, Rational};

/// The version of the JSON documents (`format_version`).
pub const JSON_FORMAT_VERSION: u32 = 1;

/// A JSON object whose keys keep the order they are given in.
#[derive(Clone, Debug, Default)]
pub struct Ordered<V>(pub Vec<(String, V)>);

impl<V: Serialize> Serialize for Ordered<V> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

/// Exact numbers as JSON strings (`"1/2"`).
fn strings(v: &[Rational]) -> Vec<String> {
    v.iter().map(Rational::to_string).collect()
}

/// The energy–Casimir test of a point.
#[derive(Clone, Debug, Serialize)]
pub struct EnergyCasimirFields {
    /// The multipliers λ of ∇H + Σ λ ∇C = 0, exactly, where they are determined.
    pub multipliers: Option<Vec<String>>,
    /// How many multipliers the equations leave free.
    pub free_multipliers: usize,
    /// The dimension of the space the second variation is restricted to.
    pub space_dimension: usize,
    /// True when the test was made on H² (H's first variation not zero on the leaf).
    pub energy_squared: bool,
    /// The definiteness of the second variation there.
    pub second_variation: &'static str,
}

/// The higher-order test of a point.
#[derive(Clone, Debug, Serialize)]
pub struct HigherOrderFields {
    /// The order of the first non-zero terms.
    pub order: u32,
    /// `minimum`, `maximum`, `saddle` or `undecided`.
    pub extremum: &'static str,
}

/// One point judged exactly: the fields of `lie stability`'s document after the system, and of
/// each exact point of `lie equilibria`.
#[derive(Clone, Debug, Serialize)]
pub struct StabilityFields<'a> {
    /// The point, exactly.
    pub point: Vec<String>,
    /// Always true here.
    pub exact: bool,
    /// `exact`.
    pub method: &'static str,
    /// Whether the point is an equilibrium.
    pub equilibrium: bool,
    /// The equations' values at the point.
    pub residual: Vec<String>,
    /// The data's relative rounding, where the data were rounded.
    pub data_rounding: Option<String>,
    /// The bound each residual is judged against, where the data were rounded.
    pub residual_tolerance: Option<Vec<String>>,
    /// The dimension of the symplectic leaf through the point.
    pub leaf_dimension: usize,
    /// The rank of the Poisson tensor at a generic point.
    pub generic_rank: usize,
    /// True when the leaf is smaller than a generic one.
    pub singular: bool,
    /// The linearization's characteristic polynomial on the leaf, in `lambda_`.
    pub characteristic_polynomial: Option<String>,
    /// Whether the linearization is semisimple.
    pub semisimple: Option<bool>,
    /// The eigenvalues as `[re, im]` pairs (absent beyond the range of f64).
    pub eigenvalues: Option<Vec<[f64; 2]>>,
    /// The largest real part.
    pub growth: Option<f64>,
    /// The energy–Casimir test.
    pub energy_casimir: Option<EnergyCasimirFields>,
    /// The higher-order test.
    pub higher_order: Option<HigherOrderFields>,
    /// The verdict.
    pub verdict: &'static str,
    /// Why.
    pub reason: &'a str,
}

impl<'a> StabilityFields<'a> {
    /// The fields of the analysis `r` of the point `mu`.
    pub fn of(mu: &[Rational], r: &'a Stability) -> Self {
        let a = &r.analysis;
        StabilityFields {
            point: strings(mu),
            exact: true,
            method: "exact",
            equilibrium: a.is_equilibrium(),
            residual: strings(&a.residual),
            data_rounding: a.rounding.as_ref().map(Rational::to_string),
            residual_tolerance: a.rounding.as_ref().map(|_| strings(&a.residual_tolerance)),
            leaf_dimension: a.leaf_dimension,
            generic_rank: a.generic_rank,
            singular: a.is_singular(),
            characteristic_polynomial: a
                .spectrum
                .as_ref()
                .map(|s| s.characteristic.display_sympy("lambda_")),
            semisimple: a.spectrum.as_ref().map(|s| s.semisimple),
            eigenvalues: (!r.beyond_f64)
                .then(|| r.eigenvalues.iter().map(|&(re, im)| [re, im]).collect()),
            growth: (!r.beyond_f64).then(|| r.growth()),
            energy_casimir: a.energy_casimir.as_ref().map(|e| EnergyCasimirFields {
                multipliers: e.multipliers.as_ref().map(|m| strings(m)),
                free_multipliers: e.free,
                space_dimension: e.space_dimension,
                energy_squared: e.energy_squared,
                second_variation: e.second_variation.as_str(),
            }),
            higher_order: a.higher_order.as_ref().map(|h| HigherOrderFields {
                order: h.order,
                extremum: match h.extremum {
                    Extremum::Minimum => "minimum",
                    Extremum::Maximum => "maximum",
                    Extremum::Saddle => "saddle",
                    Extremum::Undecided => "undecided",
                },
            }),
            verdict: r.verdict.as_str(),
            reason: &a.reason,
        }
    }
}

/// `lie stability --format json`: the system's name, then the point's fields.
#[derive(Clone, Debug, Serialize)]
pub struct StabilityDocument<'a> {
    /// [`JSON_FORMAT_VERSION`].
    pub format_version: u32,
    /// The system's name.
    pub system: &'a str,
    /// The point's fields.
    #[serde(flatten)]
    pub point: StabilityFields<'a>,
}

impl<'a> StabilityDocument<'a> {
    /// The document of the analysis `r` of the point `mu` of system `system`.
    pub fn of(system: &'a str, mu: &[Rational], r: &'a Stability) -> Self {
        StabilityDocument {
            format_version: JSON_FORMAT_VERSION,
            system,
            point: StabilityFields::of(mu, r),
        }
    }
}

/// The numeric test of a point found only in floating point.
#[derive(Clone, Debug, Serialize)]
pub struct NumericSecondVariation {
    /// The multipliers, in floating point.
    pub multipliers: Vec<f64>,
    /// The definiteness of the second variation, in floating point.
    pub second_variation: &'static str,
}

/// One point found only numerically.
#[derive(Clone, Debug, Serialize)]
pub struct NumericFields {
    /// The point.
    pub point: Vec<f64>,
    /// Always false here.
    pub exact: bool,
    /// `numeric`.
    pub method: &'static str,
    /// Always true (the search keeps equilibria).
    pub equilibrium: bool,
    /// The residual's norm.
    pub residual: f64,
    /// The dimension of the leaf.
    pub leaf_dimension: usize,
    /// The eigenvalues on the leaf as `[re, im]` pairs.
    pub eigenvalues: Vec<[f64; 2]>,
    /// The energy–Casimir test in floating point.
    pub energy_casimir: NumericSecondVariation,
    /// The verdict.
    pub verdict: &'static str,
}

impl NumericFields {
    /// The fields of the point `mu` judged in floating point.
    pub fn of(mu: &[f64], r: &NumericStability) -> Self {
        NumericFields {
            point: mu.to_vec(),
            exact: false,
            method: "numeric",
            equilibrium: true,
            residual: r.residual,
            leaf_dimension: r.leaf_dimension,
            eigenvalues: r.eigenvalues.iter().map(|&(a, b)| [a, b]).collect(),
            energy_casimir: NumericSecondVariation {
                multipliers: r.multipliers.clone(),
                second_variation: r.second_variation.as_str(),
            },
            verdict: r.verdict.as_str(),
        }
    }
}

/// A point of `lie equilibria`'s document: judged exactly or numerically.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum PointFields<'a> {
    /// Verified and judged exactly.
    Exact(StabilityFields<'a>),
    /// Found and judged in floating point.
    Numeric(NumericFields),
}

/// A flat family of equilibria: a line, a plane, ….
#[derive(Clone, Debug, Serialize)]
pub struct LineFields<'a> {
    /// Its dimension: 1 for a line, 2 for a plane, ….
    pub dimension: usize,
    /// A point of the family, exactly (its point nearest the origin).
    pub point: Vec<String>,
    /// Its first direction, exactly (a line's direction).
    pub tangent: Vec<String>,
    /// All its directions, exactly, as many as its dimension.
    pub tangents: Vec<Vec<String>>,
    /// The analysis at that point.
    pub at_point: StabilityFields<'a>,
}

/// The leaf: its generating Casimirs (SymPy's syntax) and their values.
#[derive(Clone, Debug, Serialize)]
pub struct LeafFields {
    /// The generating Casimirs.
    pub casimirs: Vec<String>,
    /// Their values, exactly.
    pub values: Vec<String>,
}

/// `lie equilibria --format json`.
#[derive(Clone, Debug, Serialize)]
pub struct EquilibriaDocument<'a> {
    /// [`JSON_FORMAT_VERSION`].
    pub format_version: u32,
    /// The system's name.
    pub system: &'a str,
    /// The leaf searched.
    pub leaf: LeafFields,
    /// Each coordinate's name in the strings, and what it is.
    pub symbols: Ordered<&'static str>,
    /// `exact` when every point found was verified exactly, else `numeric`.
    pub method: &'static str,
    /// The points.
    pub equilibria: Vec<PointFields<'a>>,
    /// The flat families of equilibria (lines, planes, …).
    pub families: Vec<LineFields<'a>>,
}

impl<'a> EquilibriaDocument<'a> {
    /// The document of what the search on the leaf of the generating Casimirs `gens` found.
    pub fn of(system: &'a str, coords: &Coordinates, gens: &[Polynomial], on: &'a OnLeaf) -> Self {
        let v = crate::render::styled_vars(coords, crate::render::Style::Sympy);
        EquilibriaDocument {
            format_version: JSON_FORMAT_VERSION,
            system,
            leaf: LeafFields {
                casimirs: gens
                    .iter()
                    .map(|c| crate::render::render_polynomial(c, crate::render::Style::Sympy, &v))
                    .collect(),
                values: strings(&on.levels),
            },
            symbols: Ordered(
                crate::render::symbol_kinds(coords)
                    .into_iter()
                    .take(coords.dual.len())
                    .collect(),
            ),
            method: if on.exact { "exact" } else { "numeric" },
            equilibria: on
                .found
                .points
                .iter()
                .map(|p| match p {
                    Found::Exact(mu, r) => PointFields::Exact(StabilityFields::of(mu, r)),
                    Found::Numeric(mu, r) => PointFields::Numeric(NumericFields::of(mu, r)),
                })
                .collect(),
            families: on
                .found
                .families
                .iter()
                .map(|l| LineFields {
                    dimension: l.tangents.len(),
                    point: strings(&l.point),
                    tangent: strings(&l.tangents[0]),
                    tangents: l.tangents.iter().map(|d| strings(d)).collect(),
                    at_point: StabilityFields::of(&l.point, &l.stability),
                })
                .collect(),
        }
    }
}

/// A point of a branch in [`BranchDocument`].
#[derive(Clone, Debug, Serialize)]
pub struct BranchPointFields<'a> {
    /// The varied quantity's value.
    pub value: f64,
    /// The equilibrium.
    pub point: &'a [f64],
    /// Its verdict.
    pub verdict: &'static str,
    /// The eigenvalues on the leaf, `[re, im]`.
    pub eigenvalues: Vec<[f64; 2]>,
}

/// A bifurcation in [`BranchDocument`].
#[derive(Clone, Debug, Serialize)]
pub struct BifurcationFields<'a> {
    /// Where it was located.
    pub value: f64,
    /// The value exactly, in SymPy's syntax, where the branch's point does not move.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exact: Option<&'a str>,
    /// The factor of the conditions it is a root of, in SymPy's syntax.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub factor: Option<&'a str>,
    /// Its kind.
    pub kind: &'static str,
    /// The equilibrium there.
    pub point: &'a [f64],
}

/// Two consecutive points of a branch between which the integer invariants or the verdict
/// change and the change could not be located, in [`BranchDocument`].
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Unlocated {
    /// The varied quantity's value at the first.
    pub from: f64,
    /// At the second.
    pub to: f64,
}

/// `lie continue --format json`.
#[derive(Clone, Debug, Serialize)]
pub struct BranchDocument<'a> {
    /// [`JSON_FORMAT_VERSION`].
    pub format_version: u32,
    /// The system's name.
    pub system: &'a str,
    /// The varied parameter or coordinate.
    pub parameter: &'a str,
    /// Whether the branch reached the end of its range.
    pub complete: bool,
    /// Whether the branch closed on itself (its last point is its first).
    pub closed: bool,
    /// Where a denominator of the equations vanishes, if the branch stopped before it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub undefined_at: Option<f64>,
    /// The consecutive points between which a change could not be located.
    pub unlocated: Vec<Unlocated>,
    /// Where the branch stops because its eigenvalues are not resolved in floating point.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unresolved_at: Option<f64>,
    /// The search's resolution ([`crate::stability::RESOLUTION`]): the fraction of the largest
    /// spectral radius below which an eigenvalue's motion in one step is not bounded further.
    pub resolution: f64,
    /// The points.
    pub branch: Vec<BranchPointFields<'a>>,
    /// The bifurcations.
    pub bifurcations: Vec<BifurcationFields<'a>>,
    /// The names the exact values' strings use, and what each is.
    #[serde(skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub symbols: std::collections::BTreeMap<&'a str, &'static str>,
}

impl<'a> BranchDocument<'a> {
    /// The document of the branch `b` in `parameter` (a parameter when `is_parameter`, else a
    /// coordinate), with the exact value of each bifurcation where there is one.
    pub fn of(
        system: &'a str,
        parameter: &'a str,
        is_parameter: bool,
        b: &'a crate::stability::Branch,
        exact: &'a [Option<crate::stability::WrittenValue>],
    ) -> Self {
        let kind = if is_parameter {
            "parameter"
        } else {
            "coordinate"
        };
        BranchDocument {
            format_version: JSON_FORMAT_VERSION,
            system,
            parameter,
            complete: b.complete,
            closed: b.closed,
            undefined_at: b.undefined,
            unlocated: b
                .unlocated
                .iter()
                .map(|&(from, to)| Unlocated { from, to })
                .collect(),
            resolution: crate::stability::RESOLUTION,
            unresolved_at: b.unresolved,
            branch: b
                .points
                .iter()
                .map(|p| BranchPointFields {
                    value: p.value,
                    point: &p.point,
                    verdict: p.verdict.as_str(),
                    eigenvalues: p.eigenvalues.iter().map(|(a, b)| [*a, *b]).collect(),
                })
                .collect(),
            bifurcations: b
                .bifurcations
                .iter()
                .zip(exact)
                .map(|(f, e)| BifurcationFields {
                    value: f.value,
                    exact: e.as_ref().map(|e| e.sympy.as_str()),
                    factor: e.as_ref().map(|e| e.factor_sympy.as_str()),
                    kind: f.kind.as_str(),
                    point: &f.point,
                })
                .collect(),
            symbols: exact
                .iter()
                .flatten()
                .map(|e| (e.symbol.as_str(), kind))
                .collect(),
        }
    }
}
