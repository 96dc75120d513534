//! The generated right-hand side of the circulation system against a hand-written Chaplygin–Lamb
//! right-hand side and against a generic loop over the structure constants.
//!
//! `cargo bench --bench rhs` runs the criterion group, then prints the three timings side by side
//! (nanoseconds per evaluation over a chain of dependent evaluations) and their ratios.

use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;

lie::spec! {
    algebra Se2 {
        basis Omega, Vx, Vy;
        dual Pi, Px, Py;
        [Omega, Vx] = Vy;
        [Omega, Vy] = -Vx;
    }
    system Circulation on Se2 {
        magnetic (Vx, Vy) = Gamma;
        hamiltonian kinetic;
    }
}

const MASS: [[f64; 3]; 3] = [[0.9, 0.1, 0.05], [0.1, 2.0, 0.2], [0.05, 0.2, 3.5]];

/// Chaplygin–Lamb by hand: (Ω, V) = M⁻¹ (Π, P); Π̇ = Px Vy − Py Vx, Ṗ = P × Ω b₃ + Γ b₃ × V.
struct Hand {
    minv: [[f64; 3]; 3],
    gamma: f64,
}

impl Hand {
    #[inline]
    fn rhs(&self, mu: &[f64; 3]) -> [f64; 3] {
        let m = &self.minv;
        let om = m[0][0] * mu[0] + m[0][1] * mu[1] + m[0][2] * mu[2];
        let vx = m[1][0] * mu[0] + m[1][1] * mu[1] + m[1][2] * mu[2];
        let vy = m[2][0] * mu[0] + m[2][1] * mu[1] + m[2][2] * mu[2];
        [
            mu[1] * vy - mu[2] * vx,
            mu[2] * om - self.gamma * vy,
            -mu[1] * om + self.gamma * vx,
        ]
    }
}

/// The generic way: Λ_ij = −Σ_k c_ij^k μ_k − Γ C_ij from dense arrays, μ̇ = Λ M⁻¹ μ by loops.
struct Generic {
    c: [[[f64; 3]; 3]; 3],
    cocycle: [[f64; 3]; 3],
    minv: [[f64; 3]; 3],
    gamma: f64,
}

#[allow(clippy::needless_range_loop)] // the generic loop is the point of comparison
impl Generic {
    fn new(minv: [[f64; 3]; 3], gamma: f64) -> Generic {
        let a = <Se2 as lie::DeclaredAlgebra>::algebra();
        let mut c = [[[0.0; 3]; 3]; 3];
        for (i, ci) in c.iter_mut().enumerate() {
            for (j, cij) in ci.iter_mut().enumerate() {
                for (k, x) in cij.iter_mut().enumerate() {
                    *x = a.structure_constant(i, j, k).to_f64();
                }
            }
        }
        let mut cocycle = [[0.0; 3]; 3];
        cocycle[1][2] = 1.0;
        cocycle[2][1] = -1.0;
        Generic {
            c,
            cocycle,
            minv,
            gamma,
        }
    }

    #[inline]
    fn rhs(&self, mu: &[f64; 3]) -> [f64; 3] {
        let mut g = [0.0; 3];
        for (j, gj) in g.iter_mut().enumerate() {
            for k in 0..3 {
                *gj += self.minv[j][k] * mu[k];
            }
        }
        let mut out = [0.0; 3];
        for (i, o) in out.iter_mut().enumerate() {
            for j in 0..3 {
                let mut l = -self.gamma * self.cocycle[i][j];
                for k in 0..3 {
                    l -= self.c[i][j][k] * mu[k];
                }
                *o += l * g[j];
            }
        }
        out
    }
}

fn chain(f: impl Fn(&[f64; 3]) -> [f64; 3], n: usize) -> f64 {
    let mut mu = [0.1, 1.0, -0.3];
    let start = Instant::now();
    for _ in 0..n {
        let d = f(black_box(&mu));
        // A dependent chain: each evaluation needs the last one.
        mu = [
            mu[0] + 1e-9 * d[0],
            mu[1] + 1e-9 * d[1],
            mu[2] + 1e-9 * d[2],
        ];
    }
    black_box(mu);
    start.elapsed().as_secs_f64() * 1e9 / n as f64
}

fn main() {
    let generated = Circulation::new(1.0, MASS).expect("positive definite");
    let minv = lie::numeric::spd_inverse(&MASS).expect("positive definite");
    let hand = Hand { minv, gamma: 1.0 };
    let generic = Generic::new(minv, 1.0);
    let mu = [0.1, 1.0, -0.3];
    // The three agree before anything is timed.
    for (a, b) in generated.rhs(&mu).iter().zip(hand.rhs(&mu)) {
        assert!((a - b).abs() < 1e-14);
    }
    for (a, b) in generated.rhs(&mu).iter().zip(generic.rhs(&mu)) {
        assert!((a - b).abs() < 1e-14);
    }

    let mut c = Criterion::default().configure_from_args();
    let mut g = c.benchmark_group("circulation_rhs");
    g.bench_function("generated", |b| b.iter(|| generated.rhs(black_box(&mu))));
    g.bench_function("hand_written", |b| b.iter(|| hand.rhs(black_box(&mu))));
    g.bench_function("generic_loop", |b| b.iter(|| generic.rhs(black_box(&mu))));
    g.finish();
    c.final_summary();

    let n = 20_000_000;
    let mut best = [f64::INFINITY; 3];
    for _ in 0..5 {
        best[0] = best[0].min(chain(|m| generated.rhs(m), n));
        best[1] = best[1].min(chain(|m| hand.rhs(m), n));
        best[2] = best[2].min(chain(|m| generic.rhs(m), n));
    }
    println!("\ncirculation rhs, ns per evaluation (best of 5 chains of {n}):");
    println!(
        "  {:<14} {:>8} {:>8} {:>12}",
        "", "generated", "hand", "generic loop"
    );
    println!(
        "  {:<14} {:>8.2} {:>8.2} {:>12.2}",
        "ns/eval", best[0], best[1], best[2]
    );
    println!(
        "  generated / hand = {:.3}, generic loop / generated = {:.2}",
        best[0] / best[1],
        best[2] / best[0]
    );
}
