//! The Dormand–Prince 8(5,3) pair of Hairer, Nørsett and Wanner (DOP853, *Solving Ordinary
//! Differential Equations I*, §II.10): twelve stages, the last taken at the solution ("first
//! same as last"), an eighth-order solution and an error estimate combining the fifth- and
//! third-order embedded solutions. The coefficients are the published ones, as SciPy's
//! `solve_ivp(method="DOP853")` carries them, rounded to f64.

use crate::VectorField;

/// One step from the first stage `k[0] = f(y)`: the eighth-order solution, the two error
/// vectors (fifth- and third-order differences, without the factor h) and `f` at the solution.
#[allow(clippy::excessive_precision, clippy::type_complexity)]
pub(crate) fn stages<const N: usize, F: VectorField<N>>(
    f: &F,
    y: &[f64; N],
    h: f64,
    k0: [f64; N],
) -> ([f64; N], [f64; N], [f64; N], [f64; N]) {
    let mut k = [[0.0; N]; 12];
    k[0] = k0;
    // Stages 2 to 12: k[s] = f(y + h Σ_r A[s][r] k[r]) (zero coefficients left out).
    let ys: [f64; N] = std::array::from_fn(|i| y[i] + h * (0.05260015195876773 * k[0][i]));
    k[1] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h * (0.0197250569845379 * k[0][i] + 0.0591751709536137 * k[1][i])
    });
    k[2] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h * (0.02958758547680685 * k[0][i] + 0.08876275643042054 * k[2][i])
    });
    k[3] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (0.2413651341592667 * k[0][i] - 0.8845494793282861 * k[2][i]
                + 0.924834003261792 * k[3][i])
    });
    k[4] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (0.037037037037037035 * k[0][i]
                + 0.17082860872947386 * k[3][i]
                + 0.12546768756682242 * k[4][i])
    });
    k[5] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (0.037109375 * k[0][i]
                + 0.17025221101954405 * k[3][i]
                + 0.06021653898045596 * k[4][i]
                - 0.017578125 * k[5][i])
    });
    k[6] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (0.03709200011850479 * k[0][i]
                + 0.17038392571223998 * k[3][i]
                + 0.10726203044637328 * k[4][i]
                - 0.015319437748624402 * k[5][i]
                + 0.008273789163814023 * k[6][i])
    });
    k[7] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (0.6241109587160757 * k[0][i]
                - 3.3608926294469414 * k[3][i]
                - 0.868219346841726 * k[4][i]
                + 27.59209969944671 * k[5][i]
                + 20.154067550477894 * k[6][i]
                - 43.48988418106996 * k[7][i])
    });
    k[8] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (0.47766253643826434 * k[0][i]
                - 2.4881146199716677 * k[3][i]
                - 0.590290826836843 * k[4][i]
                + 21.230051448181193 * k[5][i]
                + 15.279233632882423 * k[6][i]
                - 33.28821096898486 * k[7][i]
                - 0.020331201708508627 * k[8][i])
    });
    k[9] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (-0.9371424300859873 * k[0][i]
                + 5.186372428844064 * k[3][i]
                + 1.0914373489967295 * k[4][i]
                - 8.149787010746927 * k[5][i]
                - 18.52006565999696 * k[6][i]
                + 22.739487099350505 * k[7][i]
                + 2.4936055526796523 * k[8][i]
                - 3.0467644718982196 * k[9][i])
    });
    k[10] = f.rhs(&ys);
    let ys: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (2.273310147516538 * k[0][i]
                - 10.53449546673725 * k[3][i]
                - 2.0008720582248625 * k[4][i]
                - 17.9589318631188 * k[5][i]
                + 27.94888452941996 * k[6][i]
                - 2.8589982771350235 * k[7][i]
                - 8.87285693353063 * k[8][i]
                + 12.360567175794303 * k[9][i]
                + 0.6433927460157636 * k[10][i])
    });
    k[11] = f.rhs(&ys);
    let y8: [f64; N] = std::array::from_fn(|i| {
        y[i] + h
            * (0.054293734116568765 * k[0][i]
                + 4.450312892752409 * k[5][i]
                + 1.8915178993145003 * k[6][i]
                - 5.801203960010585 * k[7][i]
                + 0.3111643669578199 * k[8][i]
                - 0.1521609496625161 * k[9][i]
                + 0.20136540080403034 * k[10][i]
                + 0.04471061572777259 * k[11][i])
    });
    let err5: [f64; N] = std::array::from_fn(|i| {
        0.01312004499419488 * k[0][i] - 1.2251564463762044 * k[5][i] - 0.4957589496572502 * k[6][i]
            + 1.6643771824549864 * k[7][i]
            - 0.35032884874997366 * k[8][i]
            + 0.3341791187130175 * k[9][i]
            + 0.08192320648511571 * k[10][i]
            - 0.022355307863886294 * k[11][i]
    });
    let err3: [f64; N] = std::array::from_fn(|i| {
        -0.18980075407240762 * k[0][i] + 4.450312892752409 * k[5][i] + 1.8915178993145003 * k[6][i]
            - 5.801203960010585 * k[7][i]
            - 0.4226823213237919 * k[8][i]
            - 0.1521609496625161 * k[9][i]
            + 0.20136540080403034 * k[10][i]
            + 0.02265179219836082 * k[11][i]
    });
    let last = f.rhs(&y8);
    (y8, err5, err3, last)
}

/// The error of a DOP853 step of size `h` from `y` to `y8`, in units of the tolerance
/// `atol + rtol·max(|y|, |y8|)`, as Hairer's code measures it (root-mean-square norms of the
/// scaled estimates, `|h| ‖e₅‖² / √((‖e₅‖² + ‖e₃‖²/100) n)`): the step is kept at most 1.
pub(crate) fn error<const N: usize>(
    y: &[f64; N],
    y8: &[f64; N],
    (err5, err3): (&[f64; N], &[f64; N]),
    h: f64,
    (atol, rtol): (f64, f64),
) -> f64 {
    let (mut e5, mut e3) = (0.0, 0.0);
    for i in 0..N {
        let scale = atol + rtol * y[i].abs().max(y8[i].abs());
        e5 += (err5[i] / scale).powi(2);
        e3 += (err3[i] / scale).powi(2);
    }
    if e5 == 0.0 && e3 == 0.0 {
        return 0.0;
    }
    h.abs() * e5 / ((e5 + 0.01 * e3) * N as f64).sqrt()
}

/// The factor by which the controller scales the step after an error `e`: `0.9 e^(-1/8)`
/// within [0.2, 10].
pub(crate) fn factor(e: f64) -> f64 {
    if e == 0.0 {
        10.0
    } else if e.is_finite() {
        (0.9 * e.powf(-0.125)).clamp(0.2, 10.0)
    } else {
        0.2
    }
}
