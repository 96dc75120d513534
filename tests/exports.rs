//! Exports that run as they are: the SymPy module is integrated by SciPy and compared with `lie
//! simulate`; the LaTeX document is compiled where a TeX engine is installed; JSON is one
//! document. A test that needs a tool says so, and passes, where the tool is missing.

use std::io::Write;
use std::process::{Command, Stdio};

fn lie(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_lie"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Runs `script` with python3; `None` (after saying why) when python3, SymPy or SciPy is missing.
fn python(script: &str) -> Option<String> {
    let probe = Command::new("python3")
        .args(["-c", "import sympy, scipy"])
        .output();
    match probe {
        Ok(o) if o.status.success() => {}
        _ => {
            eprintln!(
                "skipped: python3 with sympy and scipy is not installed \
                 (pip install -r tests/requirements.txt)"
            );
            return None;
        }
    }
    let mut child = Command::new("python3")
        .arg("-")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(script.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "python failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    Some(String::from_utf8(out.stdout).unwrap())
}

/// The last row of `lie simulate` (dopri, tight tolerances) without the time column.
fn simulated_end(args: &[&str]) -> Vec<f64> {
    let mut all = vec![
        "simulate", "--method", "dopri", "--atol", "1e-12", "--rtol", "1e-12", "--format", "csv",
    ];
    all.extend_from_slice(args);
    let (code, out, err) = lie(&all);
    assert_eq!(code, 0, "{err}");
    let last = out.lines().last().unwrap();
    last.split(',')
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect()
}

/// Integrates the module's `rhs` with `solve_ivp` (DOP853, tight tolerances) from `mu0` with
/// `params` (in the order of `parameters`) to `t_end`; prints the end state. A kinetic system's
/// velocities are solved from M V = μ numerically at each evaluation, as its module says.
fn integrate_module(module: &str, mu0: &str, params: &str, t_end: f64) -> Option<Vec<f64>> {
    let script = format!(
        "{module}\n\
import numpy as np\n\
from sympy import lambdify\n\
from scipy.integrate import solve_ivp\n\
p = [{params}]\n\
assert len(p) == len(parameters), (len(p), parameters)\n\
vel = globals().get('velocities', [])\n\
f = lambdify(coordinates + vel + parameters, rhs, 'math')\n\
M = np.array(lambdify(parameters, mass, 'numpy')(*p), dtype=float) if vel else None\n\
fun = (lambda t, y: f(*y, *np.linalg.solve(M, y), *p)) if vel else (lambda t, y: f(*y, *p))\n\
sol = solve_ivp(fun, (0.0, {t_end}), [{mu0}], method='DOP853', rtol=1e-12, atol=1e-12)\n\
assert sol.success, sol.message\n\
print(','.join(repr(float(x)) for x in sol.y[:, -1]))\n"
    );
    let out = python(&script)?;
    Some(out.trim().split(',').map(|x| x.parse().unwrap()).collect())
}

#[test]
fn the_sympy_module_of_the_circulation_system_integrates_with_scipy() {
    // Symbolic mass matrix: its six entries follow Γ in `parameters`.
    let (code, module, err) = lie(&[
        "derive",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--format",
        "sympy",
    ]);
    assert_eq!(code, 0, "{err}");
    let Some(end) = integrate_module(&module, "0.2, 1.0, 0.3", "1.0, 2.0, 0, 0, 3.0, 0, 1.5", 5.0)
    else {
        return;
    };
    let want = simulated_end(&[
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--mu0",
        "0.2,1.0,0.3",
        "--t-end",
        "5",
        "--dt",
        "5",
        "--param",
        "Gamma=1",
        "--mass",
        "2,3,1.5",
    ]);
    for i in 0..3 {
        assert!((end[i] - want[i]).abs() < 1e-8, "{end:?} vs {want:?}");
    }
    // With --mass the module's equations are expanded in the coordinates: the same ODE.
    let (code, module, err) = lie(&[
        "derive",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--mass",
        "2,3,1.5",
        "--format",
        "sympy",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(!module.contains("mass"), "{module}");
    let end = integrate_module(&module, "0.2, 1.0, 0.3", "1.0", 5.0).unwrap();
    for i in 0..3 {
        assert!((end[i] - want[i]).abs() < 1e-8, "{end:?} vs {want:?}");
    }
}

#[test]
fn the_sympy_module_of_the_heavy_top_takes_its_moments_of_inertia() {
    let (code, module, err) = lie(&[
        "derive",
        "examples/specs/heavy_top.lie",
        "--format",
        "sympy",
    ]);
    assert_eq!(code, 0, "{err}");
    // Parameters in the order of the spec: I1, I2, I3, m, g, l.
    let Some(end) = integrate_module(
        &module,
        "1.0, 0.5, 2.0, 0.0, 0.6, 0.8",
        "1.0, 2.0, 3.0, 1.0, 9.8, 0.1",
        2.0,
    ) else {
        return;
    };
    let want = simulated_end(&[
        "examples/specs/heavy_top.lie",
        "--system",
        "HeavyTop",
        "--mu0",
        "1,0.5,2,0,0.6,0.8",
        "--t-end",
        "2",
        "--dt",
        "2",
        "--param",
        "I1=1",
        "--param",
        "I2=2",
        "--param",
        "I3=3",
        "--param",
        "m=1",
        "--param",
        "g=9.8",
        "--param",
        "l=0.1",
    ]);
    for i in 0..6 {
        assert!((end[i] - want[i]).abs() < 1e-8, "{end:?} vs {want:?}");
    }
}

#[test]
fn names_that_python_or_the_module_use_are_escaped() {
    let text = "algebra A { basis e1, e2, e3; dual lambda, H, rhs; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }
                system S on A { hamiltonian 1/2*lambda^2 + 1/2*H^2/Rational + rhs; }";
    let dir = std::env::temp_dir().join(format!("lie-exports-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("names.lie");
    std::fs::write(&path, text).unwrap();
    let (code, module, err) = lie(&["derive", path.to_str().unwrap(), "--format", "sympy"]);
    assert_eq!(code, 0, "{err}");
    let script = format!(
        "{module}\nprint([str(c) for c in coordinates], [str(p) for p in parameters], len(rhs), str(H))\n"
    );
    if let Some(out) = python(&script) {
        assert_eq!(
            out.trim(),
            "['lambda', 'H', 'rhs'] ['Rational'] 3 H**2/(2*Rational) + lambda**2/2 + rhs"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn json_is_one_document_with_a_format_version() {
    // One system, or several, in one document.
    let (code, out, err) = lie(&["derive", "examples/specs/osc.lie", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
    assert_eq!(v["format_version"], 1);
    assert_eq!(v["systems"].as_array().unwrap().len(), 1, "{out}");
    let (code, out, err) = lie(&["derive", "examples/specs/h3.lie", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
    assert!(!v["systems"].as_array().unwrap().is_empty(), "{out}");
    let (code, out, _) = lie(&[
        "casimirs",
        "examples/specs/osc.lie",
        "--degree",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
    assert_eq!(v["format_version"], 1);
    let (code, out, _) = lie(&["cohomology", "examples/specs/osc.lie", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
    assert_eq!(v["algebras"].as_array().unwrap().len(), 2);
}

#[test]
fn the_latex_document_compiles_where_a_tex_engine_is_installed() {
    let (code, doc, err) = lie(&[
        "derive",
        "examples/specs/heavy_top.lie",
        "--format",
        "latex",
        "--standalone",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(doc.starts_with("\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n"));
    assert!(doc.ends_with("\\end{document}\n"));
    // Each system titled, with its Hamiltonian (the heavy top's, in the document's own names).
    assert!(
        doc.contains("\\section*{$\\mathrm{HeavyTop}$}\n\\[ H = "),
        "{doc}"
    );
    assert!(doc.contains("G_{3} m g l"), "{doc}");
    let engine = ["pdflatex", "lualatex", "xelatex"].into_iter().find(|e| {
        Command::new(e)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    });
    let Some(engine) = engine else {
        eprintln!("skipped: no TeX engine (pdflatex, lualatex, xelatex) is installed");
        return;
    };
    let dir = std::env::temp_dir().join(format!("lie-latex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("eq.tex"), &doc).unwrap();
    let out = Command::new(engine)
        .args(["-interaction=nonstopmode", "-halt-on-error", "eq.tex"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Coordinates named like the builtins the module calls (`dict`, `zip`, `list`), and a magnetic
/// parameter named like a mass entry (`mass_11`): the module binds other Python names, keeps the
/// declared symbol names, and the mass entry gets a symbol of its own, so the physics is the
/// declared one and `lambdify` takes every argument.
#[test]
fn builtins_and_mass_entries_do_not_capture_user_names() {
    let text = "algebra Se2 { basis Omega, Vx, Vy; dual dict, zip, list; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
                system C on Se2 { bracket minus; magnetic (Vx, Vy) = mass_11; hamiltonian kinetic; }";
    let dir = std::env::temp_dir().join(format!("lie-exports-b-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("names.lie");
    std::fs::write(&path, text).unwrap();
    let (code, module, err) = lie(&["derive", path.to_str().unwrap(), "--format", "sympy"]);
    assert_eq!(code, 0, "{err}");
    let script = format!(
        "{module}
import sympy
names = [str(p) for p in parameters]
assert len(set(names)) == len(names), names
f = sympy.lambdify(coordinates + velocities + parameters, rhs)
# Γ = 2, M = diag(1, 2, 4): dPx/dt = Py Ω − Γ Vy at μ = (1, 0, 4), V = M⁻¹ μ = (1, 0, 1): 4 − 2.
print([str(c) for c in coordinates], names[0], f(1, 0, 4, 1, 0, 1, 2, 1, 0, 0, 2, 0, 4))
V = velocity_solution()
g = sympy.lambdify(coordinates + parameters, [e.xreplace(V) for e in rhs])
print(g(1, 0, 4, 2, 1, 0, 0, 2, 0, 4), H.xreplace(V).subs(dict(zip(parameters, [2, 1, 0, 0, 2, 0, 4]))).subs(dict(zip(coordinates, [1, 0, 4]))))
"
    );
    if let Some(out) = python(&script) {
        assert_eq!(
            out.trim(),
            "['dict', 'zip', 'list'] mass_11 [0, 2, 0]\n[0.0, 2.0, 0.0] 5/2"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A kinetic system of dimension 6 (Kirchhoff's se(3) with a full symmetric mass matrix): the
/// module inverts nothing on import (it took seconds to import at 5, beyond ten at 6), and its
/// equations in the velocities, with V solved numerically, equal at a point the equations that
/// `lie derive --mass` expands exactly in the coordinates (and its `momenta` give μ back, its H is
/// ½ μ·V).
#[test]
fn a_kinetic_module_solves_no_mass_matrix_on_import() {
    let dir = std::env::temp_dir().join(format!("lie-exports-k6-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("k6.lie");
    std::fs::write(
        &path,
        "algebra Se3 = semidirect(so(3), standard) { basis e1, e2, e3, f1, f2, f3; dual M1, M2, M3, P1, P2, P3; }\n\
         system K on Se3 { hamiltonian kinetic; }\n",
    )
    .unwrap();
    let path = path.to_str().unwrap();
    let (code, module, err) = lie(&["derive", path, "--format", "sympy"]);
    assert_eq!(code, 0, "{err}");
    assert!(!module.contains(".inv(") && !module.contains("LUsolve(Matrix(coordinates))\nH"));
    // A symmetric positive definite mass matrix with every entry nonzero: A Aᵀ + 6 I.
    let a = |i: usize, j: usize| ((i + 1) * (j + 2) % 7 + 1) as i64;
    let m: Vec<i64> = (0..36)
        .map(|k| (0..6).map(|l| a(k / 6, l) * a(k % 6, l)).sum::<i64>() + 6 * i64::from(k % 7 == 0))
        .collect();
    let entries: Vec<String> = m.iter().map(|x| x.to_string()).collect();
    let (code, expanded, err) = lie(&[
        "derive",
        path,
        "--mass",
        &entries.join(","),
        "--format",
        "sympy",
    ]);
    assert_eq!(code, 0, "{err}");
    let script = format!(
        r#"
import numpy as np
import sympy
ns, ex = {{}}, {{}}
exec({module:?}, ns)
exec({expanded:?}, ex)
c, v, p = ns["coordinates"], ns["velocities"], ns["parameters"]
assert len(c) == len(v) == 6 and len(p) == 21 and ex["parameters"] == [], (c, v, p)
M = np.array({m:?}, dtype=float).reshape(6, 6)
values = [M[i, j] for i in range(6) for j in range(i, 6)]
mu = np.array([0.3, -1.2, 0.7, 2.0, -0.4, 1.1])
assert np.allclose(np.array(sympy.lambdify(p, ns["mass"])(*values), dtype=float), M)
V = np.linalg.solve(M, mu)
numeric = np.array(sympy.lambdify(c + v + p, ns["rhs"])(*mu, *V, *values))
closed = np.array(sympy.lambdify(ex["coordinates"], ex["rhs"])(*mu))
print(np.max(np.abs(numeric - closed)) < 1e-12 * np.max(np.abs(closed)),
      abs(sympy.lambdify(c + v, ns["H"])(*mu, *V) - sympy.lambdify(c, ex["H"])(*mu)) < 1e-12,
      np.allclose(sympy.lambdify(v + p, ns["momenta"])(*V, *values), mu, rtol=1e-12, atol=0))
"#
    );
    if let Some(out) = python(&script) {
        assert_eq!(out.trim(), "True True True");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Julia: coordinates named like the functions the file calls (`collect`, `Symmetric`, `dot`)
/// become other locals, a parameter named like a mass entry keeps its name while the entry takes
/// another, and a collision of two systems' functions is called a Julia function.
#[test]
fn julia_names_do_not_capture_what_the_file_calls() {
    let text = "algebra Se2 { basis Omega, Vx, Vy; dual collect, Symmetric, dot; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
                system C on Se2 { bracket minus; magnetic (Vx, Vy) = mass_1_1; hamiltonian kinetic; }
                system c on Se2 { bracket minus; hamiltonian kinetic; }";
    let dir = std::env::temp_dir().join(format!("lie-exports-j-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("names.lie");
    std::fs::write(&path, text).unwrap();
    let file = path.to_str().unwrap();
    let (code, module, err) = lie(&["derive", file, "--system", "C", "--format", "julia"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        module.contains("    collect_, Symmetric_, dot_ = u\n"),
        "{module}"
    );
    assert!(
        module.contains("velocity = Symmetric(mass) \\ collect(u)"),
        "{module}"
    );
    assert!(
        module.contains("du[2] = dot_*Omega - mass_1_1*Vy"),
        "{module}"
    );
    assert!(module.contains("mass = [mass_1_1_ "), "{module}");
    let (code, _, err) = lie(&["derive", file, "--format", "julia"]);
    assert_eq!(code, 1);
    assert!(
        err.contains("would both be the Julia function `c_rhs!`"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Names beyond ASCII (α, ℏ, µ, 𝐱, ж) and a word (`eps`): the standalone LaTeX document is ASCII,
/// with their commands (`\mu`, `\mathbf{x}`, `\mathrm{eps}`), and compiles where a TeX engine is
/// installed.
#[test]
fn latex_with_names_beyond_ascii_compiles() {
    let text = "algebra G { basis α, β, ℏ; dual µ, 𝐱, ж; [α, β] = ℏ; [β, ℏ] = α; [ℏ, α] = β; }
                system S on G { hamiltonian 1/2*µ^2 + 1/4*𝐱^2 + 1/6*ж^2 + eps*µ; }";
    let dir = std::env::temp_dir().join(format!("lie-latex-u-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("greek.lie");
    std::fs::write(&path, text).unwrap();
    let (code, doc, err) = lie(&[
        "derive",
        path.to_str().unwrap(),
        "--format",
        "latex",
        "--standalone",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(doc.is_ascii(), "{doc}");
    assert!(
        doc.contains("\\dot{{\\mu}}") && doc.contains("{\\mathbf{x}}"),
        "{doc}"
    );
    assert!(doc.contains("\\mathrm{eps}"), "{doc}");
    let engine = ["pdflatex", "lualatex", "xelatex"].into_iter().find(|e| {
        Command::new(e)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    });
    if let Some(engine) = engine {
        std::fs::write(dir.join("eq.tex"), &doc).unwrap();
        let out = Command::new(engine)
            .args(["-interaction=nonstopmode", "-halt-on-error", "eq.tex"])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stdout)
        );
    } else {
        eprintln!("skipped: no TeX engine (pdflatex, lualatex, xelatex) is installed");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_json_of_a_kinetic_system_maps_back_to_the_momenta() {
    // A parameter named `I` (SymPy's imaginary unit if a consumer sympifies blindly) on a kinetic
    // system, whose equations are in the velocities.
    let dir = std::env::temp_dir().join(format!("lie-json-symbols-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("s.lie");
    std::fs::write(
        &spec,
        "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }\n\
         system S on Se2 { magnetic (Vx, Vy) = I; hamiltonian kinetic; }\n",
    )
    .unwrap();
    let spec = spec.to_str().unwrap();
    let (code, json, err) = lie(&["derive", spec, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let s = &v["systems"][0];
    assert_eq!(s["symbols"]["I"], "parameter");
    assert_eq!(s["symbols"]["Vx"], "velocity");
    assert_eq!(s["symbols"]["mass_12"], "mass entry");
    assert_eq!(s["hamiltonian"], "1/2*(Pi*Omega + Px*Vx + Py*Vy)");
    let (code, module, err) = lie(&["derive", spec, "--format", "sympy"]);
    assert_eq!(code, 0, "{err}");
    // The second way: the JSON's equations in V, with V solved from its momenta μ = M V, equal
    // the SymPy module's closed equations in μ (whose velocities are M⁻¹ μ), and so does H.
    let script = format!(
        r#"
import json
import sympy
from sympy import Symbol, sympify, simplify
s = json.loads({json:?})["systems"][0]
loc = {{k: Symbol(k) for k in s["symbols"]}}
S = lambda e: sympify(e, locals=loc)
assert not any(S(e).has(sympy.I) for e in s["equations"].values())
V = [loc[g] for g in s["gradient"]]
sol = sympy.solve([S(s["momenta"][c]) - loc[c] for c in s["coordinates"]], V, dict=True)[0]
eqs = [S(s["equations"][c]).subs(sol) for c in s["coordinates"]]
H = S(s["hamiltonian"]).subs(sol)
ns = {{}}
exec({module:?}, ns)
byname = {{str(x): x for x in ns["coordinates"] + ns["parameters"]}}
to_mod = {{loc[k]: byname[k] for k in loc if k in byname}}
closed = ns["velocity_solution"]()
diff = [simplify(e.subs(to_mod, simultaneous=True) - r.xreplace(closed)) for e, r in zip(eqs, ns["rhs"])]
print(diff, simplify(H.subs(to_mod, simultaneous=True) - ns["H"].xreplace(closed)))
"#
    );
    if let Some(out) = python(&script) {
        assert_eq!(out.trim(), "[0, 0, 0] 0");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_sympy_module_of_several_systems_keeps_each_in_its_namespace() {
    // Two systems on one algebra (the same coordinates), one named like a Python builtin.
    let dir = std::env::temp_dir().join(format!("lie-sympy-systems-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("two.lie");
    std::fs::write(
        &spec,
        "algebra So3 { basis e1, e2, e3; dual m1, m2, m3; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }\n\
         system RigidBody on So3 { hamiltonian 1/2*m1^2/a + 1/4*m2^2 + 1/6*m3^2; }\n\
         system list on So3 { hamiltonian kinetic; }\n",
    )
    .unwrap();
    let spec = spec.to_str().unwrap();
    let (code, both, err) = lie(&["derive", spec, "--format", "sympy"]);
    assert_eq!(code, 0, "{err}");
    let one = |name: &str| {
        let (code, m, err) = lie(&["derive", spec, "--system", name, "--format", "sympy"]);
        assert_eq!(code, 0, "{err}");
        m
    };
    // The second way: each namespace's H and right-hand side equal those of the module of that
    // system alone.
    let script = format!(
        r#"
from sympy import simplify
ns = {{}}
exec({both:?}, ns)
out = [sorted(ns["systems"])]
for name, text in [("RigidBody", {rb:?}), ("list", {ls:?})]:
    alone = {{}}
    exec(text, alone)
    s = ns["systems"][name]
    out.append([simplify(x - y) for x, y in zip(s.rhs, alone["rhs"])] + [simplify(s.H - alone["H"])])
print(out)
"#,
        rb = one("RigidBody"),
        ls = one("list")
    );
    if let Some(out) = python(&script) {
        assert_eq!(
            out.trim(),
            "[['RigidBody', 'list'], [0, 0, 0, 0], [0, 0, 0, 0]]"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Every name in the strings of `lie casimirs` and `lie equilibria` JSON is a key of its
/// `"symbols"`, with its kind, for names that are Python keywords or SymPy's constants
/// (`lambda`, `I`, `E`): a consumer sympifies with those symbols and meets no other name.
#[test]
fn the_casimir_and_equilibrium_documents_name_their_symbols() {
    let dir = std::env::temp_dir().join(format!("lie-json-kinds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("s.lie");
    std::fs::write(
        &spec,
        "algebra So3 { basis e1, e2, e3; dual lambda, I, E; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }\n\
         system S on So3 { magnetic (e1, e2) = 0; hamiltonian 1/2*lambda^2/pi + 1/4*I^2 + 1/6*E^2; }\n",
    )
    .unwrap();
    let spec = spec.to_str().unwrap();
    let identifiers = |s: &str| -> Vec<String> {
        s.split(|c: char| !(c.is_alphanumeric() || c == '_'))
            .filter(|w| w.chars().next().is_some_and(|c| c.is_alphabetic()))
            .map(String::from)
            .collect()
    };
    let (code, json, err) = lie(&[
        "casimirs", spec, "--system", "S", "--degree", "2", "--format", "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let s = &v["systems"][0];
    let symbols = s["symbols"].as_object().unwrap();
    assert_eq!(symbols.len(), 4, "{symbols:?}");
    assert_eq!(symbols.values().filter(|k| *k == "coordinate").count(), 3);
    assert_eq!(symbols.values().filter(|k| *k == "parameter").count(), 1);
    let casimirs = s["casimirs"].as_array().unwrap();
    assert_eq!(casimirs.len(), 1);
    for c in casimirs {
        for w in identifiers(c.as_str().unwrap()) {
            assert!(
                symbols.contains_key(&w),
                "`{w}` of {c} is not in {symbols:?}"
            );
        }
    }
    let (code, json, err) = lie(&[
        "equilibria",
        spec,
        "--system",
        "S",
        "--at",
        "1,1,1",
        "--param",
        "pi=1",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let symbols = v["symbols"].as_object().unwrap();
    assert_eq!(symbols.len(), 3, "{symbols:?}");
    let leaf = v["leaf"]["casimirs"].as_array().unwrap();
    assert_eq!(leaf.len(), 1);
    for w in identifiers(leaf[0].as_str().unwrap()) {
        assert!(
            symbols.contains_key(&w),
            "`{w}` of {leaf:?} is not in {symbols:?}"
        );
    }
    // Second way: SymPy reads the Casimir with the document's symbols as its names, as the
    // sphere of the three coordinates (none read as SymPy's I or E, no keyword in the way).
    let script = format!(
        r#"
import json
from sympy import Symbol, sympify, expand
d = json.loads({json:?})
loc = {{k: Symbol(k) for k in d["symbols"]}}
c = sympify(d["leaf"]["casimirs"][0], locals=loc)
x, y, z = (loc[k] for k in list(d["symbols"])[:3])
print(expand(c - (x**2 + y**2 + z**2)), sorted(str(s) for s in c.free_symbols))
"#
    );
    if let Some(out) = python(&script) {
        assert_eq!(out.trim(), "0 ['E', 'I', 'lambda_']");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// `lie section`: the free rigid body's upward crossings of m2 = 0 (moments 1, 2, 3, from
/// (0.3, 1, 0.2), t ≤ 100) at the event times of SciPy's DOP853 at 10⁻¹³ to 10⁻⁷ (where SciPy is
/// installed), each crossing on the level set, on the body's Casimir sphere; JSON carries the same.
#[test]
fn the_section_of_the_rigid_body_is_at_scipys_event_times() {
    let dir = std::env::temp_dir().join(format!("lie-section-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("body.lie");
    std::fs::write(
        &spec,
        "algebra So3 { basis e1, e2, e3; dual m1, m2, m3; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }\n\
         system Body on So3 { hamiltonian 1/2*m1^2/a + 1/2*m2^2/b + 1/2*m3^2/c; }\n",
    )
    .unwrap();
    let args = |format: &str| {
        vec![
            "section".to_string(),
            spec.to_str().unwrap().to_string(),
            "--system".into(),
            "Body".into(),
            "--param".into(),
            "a=1".into(),
            "--param".into(),
            "b=2".into(),
            "--param".into(),
            "c=3".into(),
            "--mu0".into(),
            "0.3,1,0.2".into(),
            "--where".into(),
            "m2=0".into(),
            "--direction".into(),
            "up".into(),
            "--t-end".into(),
            "100".into(),
            "--format".into(),
            format.into(),
        ]
    };
    let csv_args = args("csv");
    let (code, csv, err) = lie(&csv_args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(code, 0, "{err}");
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 4, "{csv}");
    for r in &rows {
        assert!(r[2].abs() < 1e-12, "{r:?}");
        let sphere = r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
        assert!((sphere - (0.09 + 1.0 + 0.04)).abs() < 1e-10, "{r:?}");
    }
    let json_args = args("json");
    let (code, json, err) = lie(&json_args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["system"], "Body");
    assert_eq!(v["where"], "m2=0");
    let crossings = v["crossings"].as_array().unwrap();
    assert_eq!(crossings.len(), rows.len());
    for (c, r) in crossings.iter().zip(&rows) {
        assert_eq!(c["t"].as_f64().unwrap(), r[0]);
        assert_eq!(c["point"][0].as_f64().unwrap(), r[1]);
    }
    // Second way: SciPy's event location on its own integration of Euler's equations.
    let script = r#"
from scipy.integrate import solve_ivp
a, b, c = 1, 2, 3
def f(t, m):
    m1, m2, m3 = m
    return [m2*m3*(1/c - 1/b), m3*m1*(1/a - 1/c), m1*m2*(1/b - 1/a)]
ev = lambda t, m: m[1]
ev.direction = 1
sol = solve_ivp(f, (0, 100), [0.3, 1, 0.2], method="DOP853", rtol=1e-13, atol=1e-13, events=ev)
print(" ".join(repr(float(t)) for t in sol.t_events[0]))
"#;
    if let Some(out) = python(script) {
        let theirs: Vec<f64> = out.split_whitespace().map(|v| v.parse().unwrap()).collect();
        assert_eq!(theirs.len(), rows.len(), "{out}");
        for (t, r) in theirs.iter().zip(&rows) {
            assert!((t - r[0]).abs() < 1e-7, "SciPy {t} against {}", r[0]);
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// The stability document's characteristic polynomial is SymPy's to read (in `lambda_`, with
/// `**`): its roots, found exactly by SymPy, are the document's eigenvalues with their
/// multiplicities (the heavy top upright, a double pair; where SymPy is installed).
#[test]
fn the_characteristic_polynomial_reads_back_as_the_eigenvalues() {
    let (code, json, err) = lie(&[
        "stability",
        "examples/specs/heavy_top.lie",
        "--system",
        "HeavyTop",
        "--at",
        "0,0,3,0,0,1",
        "--param",
        "I1=1",
        "--param",
        "I2=1",
        "--param",
        "I3=2",
        "--param",
        "m=1",
        "--param",
        "g=1",
        "--param",
        "l=1",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let p = v["characteristic_polynomial"].as_str().unwrap();
    assert!(p.contains("lambda_**"), "{p}");
    let script = format!(
        r#"
import json
from sympy import Symbol, sympify, Poly
d = json.loads({json:?})
x = Symbol("lambda_")
p = Poly(sympify(d["characteristic_polynomial"], locals={{"lambda_": x}}), x)
key = lambda z: (round(z.real, 9), round(z.imag, 9))
roots = sorted((complex(r.evalf(30)) for r in p.all_roots()), key=key)
ours = sorted((complex(a, b) for a, b in d["eigenvalues"]), key=key)
print(len(roots) == len(ours), max(abs(a - b) for a, b in zip(roots, ours)) < 1e-12)
"#
    );
    if let Some(out) = python(&script) {
        assert_eq!(out.trim(), "True True");
    }
}

/// `lie stability` at a point written in names: SymPy reads the JSON's spectral condition, and
/// it is true and false where the sleeping top (I3 = 1/2, g = l = 1) is stable and not: at
/// L = 2.1 and not 1.9 with I1 = I2 = 1 and m = 1, at 1.9 with I1 = I2 = 1/2, not at 2.1 with
/// m = 3/2; for the pure rotations of a body with circulation (I = 1, m1 = 2, m2 = 4), false
/// exactly inside the band Γ/4 < w < Γ/2 for Γ = 1 and 2 (where SymPy is installed).
#[test]
fn the_stability_conditions_are_sympys_to_evaluate() {
    let top = |extra: &[&str]| {
        let mut args = vec![
            "stability",
            "examples/specs/heavy_top.lie",
            "--system",
            "HeavyTop",
            "--at",
            "0,0,L,0,0,1",
            "--format",
            "json",
        ];
        args.extend(extra);
        let (code, json, err) = lie(&args);
        assert_eq!(code, 0, "{err}");
        json
    };
    let free = top(&[]);
    let lagrange = top(&["--param", "I2=I1"]);
    let v: serde_json::Value = serde_json::from_str(&lagrange).unwrap();
    let spectral = v["conditions"]["spectral"].as_str().unwrap();
    assert!(spectral.contains("4*I1*m*g*l - L**2 <= 0"), "{spectral}");
    assert_eq!(v["conditions"]["equilibrium"], serde_json::json!([]));
    assert_eq!(v["symbols"]["L"], "point name");
    assert_eq!(v["symbols"]["I1"], "parameter");
    let spec = "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
system Body on Se2 { bracket minus; magnetic (Vx, Vy) = Gamma; hamiltonian 1/2*Pi^2/I + 1/2*Px^2/m1 + 1/2*Py^2/m2; }";
    let dir = std::env::temp_dir().join(format!("lie-conditions-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("body.lie");
    std::fs::write(&file, spec).unwrap();
    let (code, rotations, err) = lie(&[
        "stability",
        file.to_str().unwrap(),
        "--system",
        "Body",
        "--at",
        "w,0,0",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    std::fs::remove_dir_all(&dir).ok();
    let script = format!(
        r#"
import json
from sympy import Rational, Symbol, sympify
def condition(doc):
    d = json.loads(doc)
    names = {{n: Symbol(n) for n in d["symbols"]}}
    return sympify(d["conditions"]["spectral"], locals=names), names
R = Rational
out = []
for doc, case in (({free:?}, "free"), ({lagrange:?}, "lagrange")):
    c, s = condition(doc)
    def at(L, I, m):
        v = {{"L": L, "I1": I, "I3": R(1, 2), "m": m, "g": 1, "l": 1}}
        if case == "free":
            v["I2"] = I
        return bool(c.subs({{s[k]: x for k, x in v.items() if k in s}}))
    out.append([at(R(21, 10), 1, 1), at(R(19, 10), 1, 1), at(R(19, 10), R(1, 2), 1),
                at(R(21, 10), 1, R(3, 2))])
c, s = condition({rotations:?})
for G in (1, 2):
    ok = True
    for k in range(0, 41):
        w = R(k, 40) * G
        inside = R(G, 4) < w < R(G, 2)
        v = {{"Gamma": G, "I": 1, "m1": 2, "m2": 4, "w": w}}
        ok = ok and bool(c.subs({{s[n]: x for n, x in v.items()}})) == (not inside)
    out.append(ok)
# The energy-Casimir condition: definite exactly outside the closed band (strictly).
e = sympify(json.loads({rotations:?})["conditions"]["energy_casimir"], locals=s)
for G in (1, 2):
    ok = True
    for k in range(0, 41):
        w = R(k, 40) * G
        outside = w < R(G, 4) or w > R(G, 2)
        v = {{"Gamma": G, "I": 1, "m1": 2, "m2": 4, "w": w}}
        ok = ok and bool(e.subs({{s[n]: x for n, x in v.items()}})) == outside
    out.append(ok)
# An exact quadratic value of `lie continue` reads as its number.
out.append(sympify("(-8 + (432)**(1/2))/(46)").equals((-4 + 6 * sympify("sqrt(3)")) / 23))
print(out)
"#
    );
    if let Some(out) = python(&script) {
        assert_eq!(
            out.trim(),
            "[[True, False, True, False], [True, False, True, False], True, True, True, True, True]"
        );
    }
}

/// The README's LaTeX example is what `lie derive --format latex` prints for the circulation
/// system, Greek names as LaTeX's letters.
#[test]
fn the_readmes_latex_example_is_the_commands_output() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let open = readme.find("```latex\n").expect("the README shows LaTeX") + "```latex\n".len();
    let close = readme[open..].find("```").unwrap();
    let (code, out, err) = lie(&[
        "derive",
        "examples/specs/circulation.lie",
        "--format",
        "latex",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(&readme[open..open + close], out);
    assert!(
        out.contains("\\Gamma V_{y}") && out.contains("\\dot{\\Pi}"),
        "{out}"
    );
}
