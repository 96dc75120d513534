//! `lie_mechanics._native`: the PyO3 layer of the Python package over the `lie-mechanics`
//! facade. Every computation is the facade's; this layer reads Python's arguments (numbers as
//! the command's one number syntax), hands back what the commands print (documents as JSON
//! text, numbers exactly as strings), and raises `LieError` with the command's messages. The
//! Python package (`lie_mechanics/__init__.py`) turns those into SymPy expressions, `Fraction`s
//! and NumPy arrays.

use std::ops::ControlFlow;

use lie::dynamics::simulate::{
    DynField, Mass, Method, Sample, Simulation, Sink, Start, Trajectory, Warning,
};
use lie::exact::read::read_number;
use lie::spec_file::{Model, SystemModel};
use lie::{Hamiltonian, Matrix, Rational};
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyDict, PyList};

mod analysis;

pyo3::create_exception!(
    lie_mechanics,
    LieError,
    PyException,
    "What the toolkit refused, with the command's message; a spec error also carries `file`, \
     `line`, `column` (from 1) and `errors`, a list of `(line, column, message)`."
);

/// A `LieError` with `message`.
pub(crate) fn error(message: impl Into<String>) -> PyErr {
    LieError::new_err(message.into())
}

/// A spec file, checked: its algebras, families and systems.
#[pyclass(frozen, module = "lie_mechanics._native")]
pub struct Spec {
    pub(crate) model: Model,
}

/// Reads spec text; `file` names it in the messages.
#[pyfunction]
fn load(py: Python<'_>, text: &str, file: &str) -> PyResult<Spec> {
    match lie::spec_file::load(text) {
        Ok(model) => Ok(Spec { model }),
        Err(e) => {
            let mut report = String::new();
            for d in e.errors() {
                report.push_str(&lie::spec_file::diag::render(file, text, d));
            }
            let n = e.errors().len();
            report.push_str(&format!(
                "{n} error{} in {file}",
                if n == 1 { "" } else { "s" }
            ));
            let err = error(report);
            let value = err.value(py);
            let first = e.errors().first().map(|d| d.location);
            value.setattr("file", file)?;
            value.setattr("line", first.map(|l| l.line))?;
            value.setattr("column", first.map(|l| l.column + 1))?;
            let all: Vec<(u32, u32, String)> = e
                .errors()
                .iter()
                .map(|d| (d.location.line, d.location.column + 1, d.message.clone()))
                .collect();
            value.setattr("errors", all)?;
            Err(err)
        }
    }
}

/// The integration method named `name`.
fn method_named(name: &str) -> PyResult<Method> {
    Ok(match name {
        "rk4" => Method::Rk4,
        "dopri" => Method::Dopri,
        "dop853" => Method::Dop853,
        "midpoint" => Method::Midpoint,
        "splitting" => Method::Splitting,
        m => {
            return Err(error(format!(
                "method `{m}` is not one of rk4, dopri, dop853, midpoint, splitting"
            )))
        }
    })
}

/// A time or step in the command's number syntax, as f64; `what` names it in the message.
fn read_time(what: &str, v: &str) -> PyResult<f64> {
    lie::exact::read::read_f64(v).map_err(|e| error(format!("{what}: {e}")))
}

/// Exact numbers from the command's number syntax (`1.5`, `3/2`, `2e-3`), `what` naming them.
pub(crate) fn exact(what: &str, values: &[String]) -> PyResult<Vec<Rational>> {
    values
        .iter()
        .map(|v| read_number(v).map_err(|e| error(format!("{what}: {e}"))))
        .collect()
}

/// The parameter values of `names` from `(name, value)` pairs, exactly; each given once.
pub(crate) fn exact_params(
    given: &[(String, String)],
    names: &[String],
) -> PyResult<Vec<Rational>> {
    for (k, (n, _)) in given.iter().enumerate() {
        if !names.contains(n) {
            return Err(error(format!(
                "`{n}` is not a parameter; the parameters are {}",
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            )));
        }
        if given[..k].iter().any(|(m, _)| m == n) {
            return Err(error(format!(
                "the parameter {n} is given twice; give it once"
            )));
        }
    }
    names
        .iter()
        .map(|n| match given.iter().find(|(m, _)| m == n) {
            Some((_, v)) => read_number(v).map_err(|e| error(format!("params[{n:?}]: {e}"))),
            None => Err(error(format!(
                "give the parameter {n} in params, like params={{\"{n}\": 1}}"
            ))),
        })
        .collect()
}

/// The exact mass matrix of `mass` (the diagonal or all entries row by row).
fn exact_mass(values: &[String], n: usize) -> PyResult<Matrix> {
    let v = exact("mass", values)?;
    Matrix::square_from_entries(&v, n).ok_or_else(|| {
        error(format!(
            "mass has {} values; give the {n} diagonal entries or all {} entries row by row",
            v.len(),
            n * n
        ))
    })
}

impl Spec {
    /// The system `name` (an algebra's name gives its plain system), with the kinetic
    /// Hamiltonian made a polynomial by `mass` where one is given.
    pub(crate) fn system_model(
        &self,
        name: &str,
        mass: Option<&[String]>,
    ) -> PyResult<SystemModel> {
        let mut s = self.model.system(name).ok_or_else(|| {
            let mut known: Vec<&str> = self.model.systems.iter().map(|s| s.name.as_str()).collect();
            known.extend(self.model.algebras.iter().map(|a| a.name.as_str()));
            known.extend(self.model.families.iter().map(|a| a.name.as_str()));
            error(format!(
                "no system or algebra named `{name}`; the spec declares {}",
                known.join(", ")
            ))
        })?;
        if let Some(m) = mass {
            if !matches!(s.hamiltonian, Hamiltonian::Kinetic) {
                return Err(error(format!(
                    "`{}` has a polynomial Hamiltonian; mass applies to `hamiltonian kinetic` only",
                    s.name
                )));
            }
            let n = s.tensor.dim();
            let h = Hamiltonian::kinetic_polynomial(&exact_mass(m, n)?, n)
                .map_err(|e| error(format!("`{}`: {e}", s.name)))?;
            s.hamiltonian = Hamiltonian::Polynomial(h);
        }
        Ok(s)
    }

    fn algebra_model(&self, name: &str) -> PyResult<&lie::spec_file::AlgebraModel> {
        self.model.algebra(name).ok_or_else(|| {
            if self.model.family(name).is_some() {
                error(format!(
                    "`{name}` has parameters in its brackets; declare the algebra with the values substituted"
                ))
            } else {
                error(format!(
                    "no algebra named `{name}`; the spec declares {}",
                    self.model.algebras.iter().map(|a| a.name.as_str()).collect::<Vec<_>>().join(", ")
                ))
            }
        })
    }
}

#[pymethods]
impl Spec {
    /// The names of the algebras, then of the algebras with parameters in their brackets.
    fn algebra_names(&self) -> Vec<String> {
        let a = self.model.algebras.iter().map(|a| a.name.clone());
        a.chain(self.model.families.iter().map(|f| f.name.clone()))
            .collect()
    }

    /// The names of the systems a command takes when none is named: the declared ones, or in a
    /// file of algebras alone, each algebra's plain system.
    fn system_names(&self) -> Vec<String> {
        self.model
            .default_systems()
            .into_iter()
            .map(|s| s.name)
            .collect()
    }

    /// `(dimension, basis, dual coordinates, parameters)` of an algebra or family.
    #[allow(clippy::type_complexity)]
    fn algebra_info(&self, name: &str) -> PyResult<(usize, Vec<String>, Vec<String>, Vec<String>)> {
        if let Some(f) = self.model.family(name) {
            return Ok((
                f.family.dim(),
                f.family.names().to_vec(),
                f.dual.clone(),
                f.family.parameters().to_vec(),
            ));
        }
        let a = self.algebra_model(name)?;
        Ok((
            a.algebra.dim(),
            a.algebra.names().to_vec(),
            a.dual.clone(),
            Vec::new(),
        ))
    }

    /// The verdict `lie check` prints on an item.
    fn verdict(&self, name: &str) -> PyResult<String> {
        use lie::spec_file::verdict::{algebra_verdict, family_verdict, system_verdict};
        if let Some(a) = self.model.algebra(name) {
            return Ok(algebra_verdict(a));
        }
        if let Some(f) = self.model.family(name) {
            return Ok(family_verdict(f));
        }
        Ok(system_verdict(&self.system_model(name, None)?))
    }

    /// The non-zero brackets `[a, b] = Σ c·e` with `a` before `b`: `(a, b, e, c)`, `c` exact.
    fn structure(&self, name: &str) -> PyResult<Vec<(String, String, String, String)>> {
        let a = &self.algebra_model(name)?.algebra;
        let names = a.names();
        let mut out = Vec::new();
        for (i, j, terms) in a.nonzero_brackets() {
            for (k, c) in terms {
                out.push((
                    names[i].clone(),
                    names[j].clone(),
                    names[*k].clone(),
                    c.to_string(),
                ));
            }
        }
        Ok(out)
    }

    /// `(dim H², dim Z², dim B², basis)`, each basis cocycle a list of `(a, b, value)`.
    #[allow(clippy::type_complexity)]
    fn cohomology(
        &self,
        py: Python<'_>,
        name: &str,
    ) -> PyResult<(usize, usize, usize, Vec<Vec<(String, String, String)>>)> {
        let a = self.algebra_model(name)?;
        let h = py
            .detach(|| a.algebra.second_cohomology_within(lie::MAX_EXACT_WORK))
            .map_err(|_| {
                error(format!(
                    "the second cohomology of `{name}` would take more than {} word operations of exact elimination; declare the algebra in a basis with shorter coefficients",
                    lie::MAX_EXACT_WORK
                ))
            })?;
        let names = a.algebra.names();
        let basis = h
            .basis
            .iter()
            .map(|c| {
                c.values()
                    .map(|(i, j, v)| (names[i].clone(), names[j].clone(), v.to_string()))
                    .collect()
            })
            .collect();
        Ok((h.dim(), h.dim_cocycles, h.dim_coboundaries, basis))
    }

    /// The system's object of `lie derive --format json` (equations, magnetic part,
    /// Hamiltonian, symbols), as JSON text.
    #[pyo3(signature = (name, mass=None))]
    fn document(&self, name: &str, mass: Option<Vec<String>>) -> PyResult<String> {
        let s = self.system_model(name, mass.as_deref())?;
        Ok(s.equations().render(&s.name, lie::render::Format::Json))
    }

    /// The system's equations in LaTeX, as `lie derive --format latex` writes them.
    #[pyo3(signature = (name, mass=None))]
    fn latex(&self, name: &str, mass: Option<Vec<String>>) -> PyResult<String> {
        let s = self.system_model(name, mass.as_deref())?;
        Ok(s.equations().render(&s.name, lie::render::Format::Latex))
    }

    /// `(casimirs, generators)` up to `degree` in SymPy's syntax, at the parameter values given
    /// (the tensor taken at them first) or generically.
    #[pyo3(signature = (name, degree, params=None))]
    fn casimirs(
        &self,
        py: Python<'_>,
        name: &str,
        degree: u32,
        params: Option<Vec<(String, String)>>,
    ) -> PyResult<(Vec<String>, Vec<String>)> {
        let s = self.system_model(name, None)?;
        let coords = s.tensor.coordinates().clone();
        let p = params
            .as_ref()
            .map(|p| exact_params(p, &coords.parameters))
            .transpose()?;
        let all = py
            .detach(|| match &p {
                Some(p) => s.casimirs_at(p, degree),
                None => s
                    .tensor
                    .casimirs(degree)
                    .map_err(|e| format!("in `{}`: {e}", s.name)),
            })
            .map_err(error)?;
        let gens = lie::casimir_generators(&all, &coords, degree);
        let v = lie::render::styled_vars(&coords, lie::render::Style::Sympy);
        let show =
            |p: &lie::Polynomial| lie::render::render_polynomial(p, lie::render::Style::Sympy, &v);
        Ok((
            all.iter().map(show).collect(),
            gens.iter().map(show).collect(),
        ))
    }

    /// A run of the system: `(columns, rows, data, warnings)` with `data` the rows' values, row
    /// by row, as native-endian f64 bytes. Runs with the interpreter released.
    #[pyo3(signature = (name, mu0, t_end, dt, method, params, mass=None, body=None, every=1, atol=1e-10, rtol=1e-10, pose=true))]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        mu0: Vec<String>,
        t_end: String,
        dt: String,
        method: &str,
        params: Vec<(String, String)>,
        mass: Option<Vec<String>>,
        body: Option<Vec<String>>,
        every: usize,
        atol: f64,
        rtol: f64,
        pose: bool,
    ) -> PyResult<(
        Vec<String>,
        usize,
        Bound<'py, PyByteArray>,
        Bound<'py, PyList>,
    )> {
        let o = self.request(name, &mu0, &params, mass, body)?;
        let o = Simulation {
            t_end: read_time("t_end", &t_end)?,
            dt: read_time("dt", &dt)?,
            method: method_named(method)?,
            every: every.max(1),
            tol: (atol, rtol),
            pose,
            ..o
        };
        let mut sink = Rows::default();
        let layout = py
            .detach(|| o.run_into(&mut sink))
            .map_err(|e| error(e.to_string()))?;
        let columns = layout.columns();
        let warnings = PyList::empty(py);
        for w in &sink.warnings {
            warnings.append(w.to_string())?;
        }
        let bytes: Vec<u8> = sink.values.iter().flat_map(|x| x.to_ne_bytes()).collect();
        Ok((columns, sink.rows, PyByteArray::new(py, &bytes), warnings))
    }

    /// `lie section`: the crossings of the level `level` (`EXPR=VALUE`) by the run from `mu0`
    /// to `t_end` (adaptive Dormand–Prince at `atol`, `rtol`, steps of at most `dt`) in
    /// `direction` (`up`, `down`, `both`): the number of crossings and their `t, μ` rows as one
    /// flat buffer of f64.
    #[pyo3(signature = (name, mu0, level, t_end, dt, direction, params, mass=None, body=None, atol=1e-12, rtol=1e-12))]
    #[allow(clippy::too_many_arguments)]
    fn section<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        mu0: Vec<String>,
        level: &str,
        t_end: String,
        dt: Option<String>,
        direction: &str,
        params: Vec<(String, String)>,
        mass: Option<Vec<String>>,
        body: Option<Vec<String>>,
        atol: f64,
        rtol: f64,
    ) -> PyResult<(usize, Bound<'py, PyByteArray>)> {
        use lie::dynamics::simulate::Direction;
        let o = self.request(name, &mu0, &params, mass, body)?;
        let direction = match direction {
            "up" => Direction::Up,
            "down" => Direction::Down,
            "both" => Direction::Both,
            d => {
                return Err(error(format!(
                    "direction `{d}` is not one of up, down, both"
                )))
            }
        };
        let t_end = read_time("t_end", &t_end)?;
        if dt.is_none() && !(t_end.is_finite() && t_end > 0.0) {
            return Err(error(format!(
                "t_end must be a positive number, got {t_end}"
            )));
        }
        let dt = match dt {
            Some(dt) => read_time("dt", &dt)?,
            None => t_end / 100.0,
        };
        let g =
            lie::spec_file::parse_level(level, o.tensor.coordinates(), "where").map_err(error)?;
        let o = Simulation {
            t_end,
            dt,
            method: Method::Dopri,
            tol: (atol, rtol),
            pose: false,
            ..o
        };
        let crossings = py
            .detach(|| o.section(&g, direction))
            .map_err(|e| error(e.to_string()))?;
        let bytes: Vec<u8> = crossings
            .iter()
            .flat_map(|c| std::iter::once(c.t).chain(c.point.iter().copied()))
            .flat_map(f64::to_ne_bytes)
            .collect();
        Ok((crossings.len(), PyByteArray::new(py, &bytes)))
    }

    /// `lie lyapunov`: the largest Lyapunov exponent of the run from `mu0` to `t_end` by
    /// Benettin's method, renormalized every `interval`: the times of the renormalizations and
    /// the estimate at each.
    #[pyo3(signature = (name, mu0, t_end, interval, method, dt, params, mass=None, body=None, atol=1e-10, rtol=1e-10))]
    #[allow(clippy::too_many_arguments)]
    fn lyapunov(
        &self,
        py: Python<'_>,
        name: &str,
        mu0: Vec<String>,
        t_end: String,
        interval: String,
        method: &str,
        dt: Option<String>,
        params: Vec<(String, String)>,
        mass: Option<Vec<String>>,
        body: Option<Vec<String>>,
        atol: f64,
        rtol: f64,
    ) -> PyResult<(Vec<f64>, Vec<f64>)> {
        let o = self.request(name, &mu0, &params, mass, body)?;
        // The implicit methods are the library's to refuse (their tangent equation would need
        // the field's second derivatives).
        let method = method_named(method)?;
        let interval = read_time("interval", &interval)?;
        if !(interval.is_finite() && interval > 0.0) {
            return Err(error(format!(
                "interval must be a positive number, got {interval}"
            )));
        }
        let adaptive = matches!(method, Method::Dopri | Method::Dop853);
        let dt = match dt {
            Some(dt) => read_time("dt", &dt)?,
            None if adaptive => interval,
            None => interval / 100.0,
        };
        let o = Simulation {
            t_end: read_time("t_end", &t_end)?,
            dt,
            method,
            tol: (atol, rtol),
            pose: false,
            ..o
        };
        let l = py
            .detach(|| o.lyapunov(interval))
            .map_err(|e| error(e.to_string()))?;
        Ok((l.times, l.estimates))
    }

    /// `lie simulate --ensemble`: the run from each of `starts` (an initial momentum each, and
    /// parameter values of its own in `start_params` where given), the system derived and
    /// compiled once and the runs on every core; each run as [`Spec::simulate`] gives it.
    #[pyo3(signature = (name, starts, start_params, t_end, dt, method, params, mass, body, every, atol, rtol, pose))]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn ensemble<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        starts: Vec<Vec<String>>,
        start_params: Option<Vec<Vec<(String, String)>>>,
        t_end: String,
        dt: String,
        method: &str,
        params: Vec<(String, String)>,
        mass: Option<Vec<String>>,
        body: Option<Vec<String>>,
        every: usize,
        atol: f64,
        rtol: f64,
        pose: bool,
    ) -> PyResult<(
        Vec<String>,
        Vec<(usize, Bound<'py, PyByteArray>, Bound<'py, PyList>)>,
    )> {
        let o = self.request(name, &[], &params, mass, body)?;
        let o = Simulation {
            t_end: read_time("t_end", &t_end)?,
            dt: read_time("dt", &dt)?,
            method: method_named(method)?,
            every: every.max(1),
            tol: (atol, rtol),
            pose,
            ..o
        };
        if let Some(p) = &start_params {
            if p.len() != starts.len() {
                return Err(error(format!(
                    "start_params has {} entries for {} starts; give one per start",
                    p.len(),
                    starts.len()
                )));
            }
        }
        let names = &o.tensor.coordinates().parameters;
        let starts: Vec<Start> = starts
            .iter()
            .enumerate()
            .map(|(k, mu)| {
                let mu0 = mu
                    .iter()
                    .enumerate()
                    .map(|(i, v)| read_time(&format!("starts[{k}][{i}]"), v))
                    .collect::<PyResult<Vec<f64>>>()?;
                let own = start_params.as_ref().map_or(&[][..], |p| &p[k][..]);
                let params = own
                    .iter()
                    .map(|(n, v)| {
                        if !names.contains(n) {
                            return Err(error(format!(
                                "start_params[{k}]: `{n}` is not a parameter; the parameters are {}",
                                names.join(", ")
                            )));
                        }
                        Ok((n.clone(), read_time(&format!("start_params[{k}][{n:?}]"), v)?))
                    })
                    .collect::<PyResult<Vec<_>>>()?;
                Ok(Start { mu0, params })
            })
            .collect::<PyResult<_>>()?;
        o.check_ensemble_rows(starts.len())
            .map_err(|e| error(e.to_string()))?;
        let runs = py.detach(|| o.run_ensemble_of(&starts));
        let mut columns = Vec::new();
        let mut out = Vec::with_capacity(runs.len());
        for (k, r) in runs.into_iter().enumerate() {
            let (t, warnings) = r.map_err(|e| error(format!("run {k}: {e}")))?;
            columns = t.columns();
            let values: Vec<u8> = t
                .samples
                .iter()
                .flat_map(|s| t.row(s))
                .flat_map(f64::to_ne_bytes)
                .collect();
            let w = PyList::empty(py);
            for x in &warnings {
                w.append(x.to_string())?;
            }
            out.push((t.samples.len(), PyByteArray::new(py, &values), w));
        }
        Ok((columns, out))
    }

    /// The system's vector field compiled at `params` (and `mass`), for SciPy's `solve_ivp`.
    #[pyo3(signature = (name, params, mass=None, body=None))]
    fn rhs(
        &self,
        name: &str,
        params: Vec<(String, String)>,
        mass: Option<Vec<String>>,
        body: Option<Vec<String>>,
    ) -> PyResult<Rhs> {
        let o = self.request(name, &[], &params, mass, body)?;
        let field = o.field().map_err(|e| error(e.to_string()))?;
        Ok(Rhs {
            field,
            coordinates: o.tensor.coordinates().dual.clone(),
        })
    }

    /// The exact analysis of a point, as `lie stability --format json`'s fields: JSON text.
    #[pyo3(signature = (name, at, params, conserved, degree, mass=None, body=None))]
    #[allow(clippy::too_many_arguments)]
    fn stability(
        &self,
        py: Python<'_>,
        name: &str,
        at: Vec<String>,
        params: Vec<(String, String)>,
        conserved: Vec<String>,
        degree: u32,
        mass: Option<Vec<String>>,
        body: Option<(String, Vec<f64>)>,
    ) -> PyResult<String> {
        let (mass, rounding) = body_mass(py, mass, body)?;
        let s = self.system_model(name, mass.as_deref())?;
        analysis::stability(py, &s, &at, &params, &conserved, degree, rounding.as_ref())
    }

    /// The equilibria on a leaf, as `lie equilibria --format json` writes them: JSON text.
    #[pyo3(signature = (name, at, casimir, params, degree, mass=None, body=None))]
    #[allow(clippy::too_many_arguments)]
    fn equilibria(
        &self,
        py: Python<'_>,
        name: &str,
        at: Option<Vec<String>>,
        casimir: Option<Vec<String>>,
        params: Vec<(String, String)>,
        degree: u32,
        mass: Option<Vec<String>>,
        body: Option<(String, Vec<f64>)>,
    ) -> PyResult<String> {
        let (mass, _) = body_mass(py, mass, body)?;
        let s = self.system_model(name, mass.as_deref())?;
        analysis::equilibria(py, &s, at.as_deref(), casimir.as_deref(), &params, degree)
    }

    /// The branch of equilibria from `at` varying `vary` (a parameter, starting at its value in
    /// `params`, or a coordinate, starting at its value in `at`) to `to` in about `steps` steps,
    /// as `lie continue --format json` writes it: JSON text.
    #[pyo3(signature = (name, at, vary, to, steps, params, mass=None))]
    #[allow(clippy::too_many_arguments)]
    fn branch(
        &self,
        py: Python<'_>,
        name: &str,
        at: Vec<String>,
        vary: &str,
        to: String,
        steps: usize,
        params: Vec<(String, String)>,
        mass: Option<Vec<String>>,
    ) -> PyResult<String> {
        let s = self.system_model(name, mass.as_deref())?;
        analysis::branch(py, &s, &at, vary, &to, steps, &params)
    }
}

impl Spec {
    /// The simulation request for a system: its start, parameters and mass read as the command
    /// reads them (f64 values from the one number syntax).
    fn request(
        &self,
        name: &str,
        mu0: &[String],
        params: &[(String, String)],
        mass: Option<Vec<String>>,
        body: Option<Vec<String>>,
    ) -> PyResult<Simulation> {
        let s = self.system_model(name, None)?;
        let f = |what: String, v: &str| {
            lie::exact::read::read_f64(v).map_err(|e| error(format!("{what}: {e}")))
        };
        let mu0 = mu0
            .iter()
            .enumerate()
            .map(|(i, v)| f(format!("mu0[{i}]"), v))
            .collect::<PyResult<Vec<f64>>>()?;
        let params = params
            .iter()
            .map(|(n, v)| Ok((n.clone(), f(format!("params[{n:?}]"), v)?)))
            .collect::<PyResult<Vec<_>>>()?;
        let values = |what: &str, v: Vec<String>| {
            v.iter()
                .enumerate()
                .map(|(i, x)| f(format!("{what}[{i}]"), x))
                .collect::<PyResult<Vec<f64>>>()
        };
        let mass = match (mass, body) {
            (Some(_), Some(_)) => return Err(error("give mass or body, not both")),
            (Some(m), None) => Mass::Values(values("mass", m)?),
            (None, Some(b)) => Mass::Body(values("body", b)?),
            (None, None) => Mass::None,
        };
        Ok(Simulation {
            mu0,
            params,
            mass,
            ..Simulation::new(s.name.clone(), s.tensor.clone(), s.hamiltonian.clone())
        })
    }
}

/// The rows of a run, kept flat.
#[derive(Default)]
struct Rows {
    values: Vec<f64>,
    rows: usize,
    warnings: Vec<Warning>,
}

impl Sink for Rows {
    fn start(&mut self, _: &Trajectory) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
    fn sample(&mut self, layout: &Trajectory, s: &Sample) -> ControlFlow<()> {
        self.values.extend(layout.row(s));
        self.rows += 1;
        ControlFlow::Continue(())
    }
    fn warning(&mut self, warning: &Warning) {
        self.warnings.push(warning.clone());
    }
}

/// A system's vector field compiled at parameter values: `f(t, y)` returns `dy/dt`.
#[pyclass(frozen, module = "lie_mechanics._native")]
pub struct Rhs {
    field: DynField,
    coordinates: Vec<String>,
}

#[pymethods]
impl Rhs {
    /// `dy/dt` at `y` (a sequence of the system's dimension) as a list; `t` is not read (the
    /// field is autonomous), as `solve_ivp` passes it.
    fn __call__(&self, t: f64, y: Vec<f64>) -> PyResult<Vec<f64>> {
        let _ = t;
        self.check(&y)?;
        let mut out = vec![0.0; y.len()];
        self.field.rhs(&y, &mut out);
        Ok(out)
    }

    /// The Jacobian `∂f_i/∂y_k` at `y`, row by row, as a flat list of `n²` values.
    fn jacobian_flat(&self, t: f64, y: Vec<f64>) -> PyResult<Vec<f64>> {
        let _ = t;
        self.check(&y)?;
        let mut out = vec![0.0; y.len() * y.len()];
        self.field.jacobian(&y, &mut out);
        Ok(out)
    }

    /// The names of the coordinates, in the order of `y`.
    #[getter]
    fn coordinates(&self) -> Vec<String> {
        self.coordinates.clone()
    }
}

impl Rhs {
    fn check(&self, y: &[f64]) -> PyResult<()> {
        if y.len() == self.field.dim() {
            Ok(())
        } else {
            Err(error(format!(
                "y has {} values; the system has {} coordinates ({})",
                y.len(),
                self.field.dim(),
                self.coordinates.join(", ")
            )))
        }
    }
}

/// The mass matrix's entries (each the shortest decimal of its f64, read exactly, as the
/// command reads a body's masses) and their relative rounding, from `mass` or a body `(kind,
/// values)` in a fluid and of a density of 1.
#[allow(clippy::type_complexity)]
fn body_mass(
    py: Python<'_>,
    mass: Option<Vec<String>>,
    body: Option<(String, Vec<f64>)>,
) -> PyResult<(Option<Vec<String>>, Option<Rational>)> {
    let Some((kind, values)) = body else {
        return Ok((mass, None));
    };
    if mass.is_some() {
        return Err(error("give mass or body, not both"));
    }
    let shape = shape_of(&kind, &values)?;
    let m = py
        .detach(|| shape.masses(1.0, 1.0))
        .map_err(|e| error(e.to_string()))?;
    let entries = m.total().iter().flatten().map(|x| format!("{x}")).collect();
    Ok((Some(entries), Some(lie::stability::mass_rounding(&m))))
}

/// The shape `kind` with its numbers `values`, as `lie body` reads them.
fn shape_of(kind: &str, values: &[f64]) -> PyResult<lie::body::Shape> {
    use lie::body::Shape;
    let want = |n: usize, what: &str| -> PyResult<()> {
        if values.len() == n {
            Ok(())
        } else {
            Err(error(format!(
                "body `{kind}` takes {n} number(s) ({what}), got {}",
                values.len()
            )))
        }
    };
    Ok(match kind {
        "circle" => {
            want(1, "r")?;
            Shape::Circle { r: values[0] }
        }
        "ellipse" => {
            want(2, "a, b")?;
            Shape::Ellipse {
                a: values[0],
                b: values[1],
            }
        }
        "plate" => {
            want(1, "c")?;
            Shape::Plate { c: values[0] }
        }
        "joukowski" => {
            want(2, "epsilon, delta")?;
            Shape::Joukowski {
                epsilon: values[0],
                delta: values[1],
            }
        }
        "karman-trefftz" | "karman_trefftz" => {
            want(3, "epsilon, delta, tau")?;
            Shape::KarmanTrefftz {
                epsilon: values[0],
                delta: values[1],
                tau: values[2],
            }
        }
        "polygon" => {
            if values.len() < 6 || values.len() % 2 != 0 {
                return Err(error(format!(
                    "body `polygon` takes the points' x, y in turn (at least three points), got {} number(s)",
                    values.len()
                )));
            }
            Shape::Polygon(values.chunks(2).map(|p| [p[0], p[1]]).collect())
        }
        k => {
            return Err(error(format!(
            "body `{k}` is not one of circle, ellipse, plate, joukowski, karman-trefftz, polygon"
        )))
        }
    })
}

/// The masses of a planar body: `(added, body, total, conformal_centre, area, mass, inertia,
/// method, error)`, matrices row by row in the basis (Ω, Vx, Vy).
#[pyfunction]
#[pyo3(signature = (kind, values, rho=1.0, body_density=None))]
#[allow(clippy::type_complexity)]
fn body<'py>(
    py: Python<'py>,
    kind: &str,
    values: Vec<f64>,
    rho: f64,
    body_density: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let shape = shape_of(kind, &values)?;
    let m = py
        .detach(|| shape.masses(rho, body_density.unwrap_or(rho)))
        .map_err(|e| error(e.to_string()))?;
    let rows = |a: &[[f64; 3]; 3]| a.iter().map(|r| r.to_vec()).collect::<Vec<_>>();
    let d = PyDict::new(py);
    d.set_item("added_mass", rows(&m.added))?;
    d.set_item("body_mass", rows(&m.body))?;
    d.set_item("mass_matrix", rows(&m.total()))?;
    d.set_item("conformal_centre", m.conformal_centre.to_vec())?;
    d.set_item("area", m.area)?;
    d.set_item("mass", m.mass)?;
    d.set_item("inertia", m.inertia)?;
    d.set_item("method", &m.method)?;
    d.set_item("error", m.error.as_ref().map(rows))?;
    Ok(d)
}

/// One number in the command's syntax, rounded once to the nearest f64 (`what` names it in the
/// message of a refusal).
#[pyfunction]
fn read_f64(text: &str, what: &str) -> PyResult<f64> {
    lie::exact::read::read_f64(text).map_err(|e| error(format!("{what}: {e}")))
}

/// The module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("LieError", m.py().get_type::<LieError>())?;
    m.add("MAX_SPEC_BYTES", lie::spec_file::MAX_SPEC_BYTES)?;
    m.add_class::<Spec>()?;
    m.add_class::<Rhs>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(body, m)?)?;
    m.add_function(wrap_pyfunction!(read_f64, m)?)?;
    Ok(())
}
