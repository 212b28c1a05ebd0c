//! Mode shapes by continuous orthonormalisation (Godunov-Conte) of the two
//! clamp solutions, stepped with the same local Frobenius expansions as
//! [`crate::compound`].
//!
//! Forward pass: the 4x2 basis `Q_i` of clamp solutions is advanced one
//! step by Taylor series of `y' = A(xi) y` and re-orthonormalised
//! (`Z = Q_{i+1} R_{i+1}`, Gram-Schmidt twice). At `xi = 1` the free-end
//! conditions `phi''(1) = 0`, `B[phi] = 0` fix the combination `c_N`; the
//! backward pass `c_i = R_{i+1}^{-1} c_{i+1}` recovers it at every step,
//! and `y_i = Q_i c_i` is the mode's state `(phi, phi', phi'', phi''')` at
//! the step points. Between step points the local Taylor series of `y` is
//! summed. The backward pass is stable because `R^{-1}` damps exactly the
//! direction that grew in the forward pass.
//!
//! Shapes are normalised to `max |phi| = 1` on `[0, 1]` (located by Newton
//! refinement of `phi' = 0` near the best sample) with `phi(1) > 0`.

use crate::compound::{root_bound, step_count, LocalCoefficients};
use crate::problem::check_mode;
use crate::quadrature::GaussLegendre;
use crate::{frequencies, ExactError, Problem};

/// Target for `rho * h` of one step of the 4-dimensional system.
const RHO_H: f64 = 1.5;
/// Fewest steps, so that nodes are always resolved by the step points.
const MIN_STEPS: usize = 64;

/// A mode shape of the seed model, evaluable anywhere on `[0, 1]`.
#[derive(Debug, Clone)]
pub struct ModeShape {
    /// The problem it belongs to.
    pub problem: Problem,
    /// Mode number, 1-based.
    pub mode: usize,
    /// Nondimensional frequency in the problem's plane.
    pub omega: f64,
    /// Shared eigenvalue `s` (`omega_out^2`).
    pub s: f64,
    h: f64,
    /// Normalised `(phi, phi', phi'', phi''')` at the step points.
    states: Vec<[f64; 4]>,
}

/// Advances `y` by `t` from a point with local coefficients `lc`.
fn taylor(y: &[f64; 4], s: f64, lc: &LocalCoefficients, t: f64) -> [f64; 4] {
    // Scaled coefficients n_k = y_k t^k; their sum is y(x0 + t).
    let mut hist: [[f64; 4]; 3] = [[0.0; 4]; 3];
    hist[0] = *y;
    let mut total = *y;
    let scale = y.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let (c1, c2) = (lc.c1, lc.c2);
    let mut quiet = 0;
    for k in 0..400usize {
        let n0 = hist[k % 3];
        let n1 = if k >= 1 { hist[(k + 2) % 3] } else { [0.0; 4] };
        let n2 = if k >= 2 { hist[(k + 1) % 3] } else { [0.0; 4] };
        let c1y1 = c1[0] * n0[1] + c1[1] * t * n1[1];
        let c2y2 = c2[0] * n0[2] + c2[1] * t * n1[2] + c2[2] * t * t * n2[2];
        let f = t / (k as f64 + 1.0);
        let next = [f * n0[1], f * n0[2], f * n0[3], f * (s * n0[0] + c1y1 + c2y2)];
        let mut big = 0.0_f64;
        for i in 0..4 {
            total[i] += next[i];
            big = big.max(next[i].abs());
        }
        hist[(k + 1) % 3] = next;
        let tot = total.iter().fold(scale, |a, v| a.max(v.abs()));
        if big <= 1e-18 * tot {
            quiet += 1;
            if quiet >= 3 {
                break;
            }
        } else {
            quiet = 0;
        }
    }
    total
}

fn dot(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Un-normalised mode state at the step points for eigenvalue `s`.
/// Number of equal steps the shape of eigenvalue `s` of `problem` is
/// integrated in ([`mode_shape`]): `max(64, rate / 1.5)` with the
/// compound solver's bound `rate = eta sqrt(g(0)) + (eta^2 (1 +
/// alpha))^(1/3) + s^(1/4)` on the local growth of the solutions. Each
/// step carries one relative rounding of the state into `phi`, `phi'`,
/// `phi''`, so `steps EPSILON` is the shapes' own rounding (what a
/// tolerance on integrals of them counts).
#[must_use]
pub fn shape_steps(problem: &Problem, s: f64) -> usize {
    step_count(root_bound(problem, s), RHO_H).max(MIN_STEPS)
}

fn clamp_solution(problem: &Problem, s: f64) -> (f64, Vec<[f64; 4]>) {
    let steps = shape_steps(problem, s);
    let h = 1.0 / steps as f64;
    let mut q = vec![[[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]];
    let mut r: Vec<[f64; 3]> = Vec::with_capacity(steps);
    for i in 0..steps {
        let lc = LocalCoefficients::at(problem, i as f64 * h);
        let [a, b] = q[i];
        let z1 = taylor(&a, s, &lc, h);
        let mut z2 = taylor(&b, s, &lc, h);
        let r11 = dot(&z1, &z1).sqrt();
        let q1 = z1.map(|v| v / r11);
        let mut r12 = 0.0;
        for _ in 0..2 {
            let p = dot(&q1, &z2);
            r12 += p;
            for j in 0..4 {
                z2[j] -= p * q1[j];
            }
        }
        let r22 = dot(&z2, &z2).sqrt();
        let q2 = z2.map(|v| v / r22);
        q.push([q1, q2]);
        r.push([r11, r12, r22]);
    }
    // Free-end conditions on the final basis.
    let ct = problem.mu * (1.0 + problem.alpha) * problem.eta * problem.eta;
    let bc = |y: &[f64; 4]| y[3] - ct * y[1] + problem.mu * s * y[0];
    let [qa, qb] = q[steps];
    let rows = [[qa[2], qb[2]], [bc(&qa), bc(&qb)]];
    let n0 = rows[0][0].hypot(rows[0][1]);
    let n1 = rows[1][0].hypot(rows[1][1]);
    let row = if n0 >= n1 { rows[0] } else { rows[1] };
    let mut c = [-row[1], row[0]];
    let mut states = vec![[0.0; 4]; steps + 1];
    for i in (0..=steps).rev() {
        let [qa, qb] = q[i];
        for j in 0..4 {
            states[i][j] = qa[j] * c[0] + qb[j] * c[1];
        }
        if i > 0 {
            let [r11, r12, r22] = r[i - 1];
            let c1 = c[1] / r22;
            let c0 = (c[0] - r12 * c1) / r11;
            c = [c0, c1];
            // Keep the scale bounded; the shape is renormalised later.
            let n = c[0].hypot(c[1]);
            if !(1e-100..=1e100).contains(&n) {
                for st in states.iter_mut().skip(i) {
                    for v in st.iter_mut() {
                        *v /= n;
                    }
                }
                c = [c[0] / n, c[1] / n];
            }
        }
    }
    (h, states)
}

/// Number of sign changes of `phi` at the step points of the shape solver,
/// ignoring samples below `1e-9 max |phi|`; `None` if the solution is not
/// finite.
pub(crate) fn node_count(problem: &Problem, s: f64) -> Option<usize> {
    let (_, states) = clamp_solution(problem, s);
    let big = states.iter().fold(0.0_f64, |a, y| a.max(y[0].abs()));
    if !(big.is_finite() && big > 0.0) {
        return None;
    }
    let mut last = 0.0_f64;
    let mut count = 0;
    for y in &states {
        if y[0].abs() <= 1e-9 * big {
            continue;
        }
        if last != 0.0 && last.signum() != y[0].signum() {
            count += 1;
        }
        last = y[0];
    }
    Some(count)
}

impl ModeShape {
    fn from_eigenvalue(problem: &Problem, mode: usize, s: f64) -> Result<Self, ExactError> {
        let (h, states) = clamp_solution(problem, s);
        let mut shape = Self { problem: *problem, mode, omega: problem.omega_from_s(s), s, h, states };
        // Locate max |phi|: best of 4 samples per step, then Newton on phi'.
        let n = shape.states.len() - 1;
        let mut best = (1.0, shape.raw(1.0)[0].abs());
        for i in 0..n * 4 {
            let x = i as f64 * h / 4.0;
            let v = shape.raw(x)[0].abs();
            if v > best.1 {
                best = (x, v);
            }
        }
        let (mut x, mut peak) = best;
        if x < 1.0 {
            let (lo, hi) = ((x - h).max(0.0), (x + h).min(1.0));
            for _ in 0..20 {
                let y = shape.raw(x);
                if y[2] == 0.0 {
                    break;
                }
                let nx = (x - y[1] / y[2]).clamp(lo, hi);
                if (nx - x).abs() <= 1e-15 {
                    break;
                }
                x = nx;
            }
            peak = peak.max(shape.raw(x)[0].abs());
        }
        let tip = shape.raw(1.0);
        let sign = if tip[0] != 0.0 { tip[0].signum() } else { tip[1].signum() };
        let scale = sign / peak;
        if !scale.is_finite() || scale == 0.0 {
            return Err(ExactError::RootSearch {
                mode,
                eta: problem.eta,
                reason: "mode shape vanished or overflowed".into(),
            });
        }
        for y in &mut shape.states {
            for v in y.iter_mut() {
                *v *= scale;
            }
        }
        Ok(shape)
    }

    fn raw(&self, xi: f64) -> [f64; 4] {
        let n = self.states.len() - 1;
        let i = ((xi / self.h).floor() as usize).min(n - 1);
        let x0 = i as f64 * self.h;
        let t = xi - x0;
        if t == 0.0 {
            return self.states[i];
        }
        taylor(&self.states[i], self.s, &LocalCoefficients::at(&self.problem, x0), t)
    }

    /// `(phi, phi', phi'', phi''')` at `xi`, derivatives with respect to `xi`.
    ///
    /// `xi` is clamped to `[0, 1]`; NaN gives NaN.
    #[must_use]
    pub fn eval(&self, xi: f64) -> [f64; 4] {
        if xi.is_nan() {
            return [f64::NAN; 4];
        }
        self.raw(xi.clamp(0.0, 1.0))
    }

    /// `phi(xi)`.
    #[must_use]
    pub fn phi(&self, xi: f64) -> f64 {
        self.eval(xi)[0]
    }

    /// `phi` on a grid.
    #[must_use]
    pub fn sample(&self, xi: &[f64]) -> Vec<f64> {
        xi.iter().map(|&x| self.phi(x)).collect()
    }
}

/// Mode shape `mode` (1-based) of `problem`.
///
/// # Errors
/// As [`frequencies`], plus [`ExactError::InvalidMode`] for `mode = 0`.
pub fn mode_shape(problem: &Problem, mode: usize) -> Result<ModeShape, ExactError> {
    check_mode(mode)?;
    let spectrum = frequencies(problem, mode)?;
    ModeShape::from_eigenvalue(problem, mode, spectrum.s[mode - 1])
}

/// The seed's MAC-type comparison of two shapes on `[0, 1]`:
/// `(int phi_a phi_b)^2 / (int phi_a^2 int phi_b^2)`, by 16-panel
/// 12-point Gauss-Legendre quadrature (exact to round-off for these
/// smooth shapes).
#[must_use]
pub fn mac_between(a: &ModeShape, b: &ModeShape) -> f64 {
    let q = GaussLegendre::new(12);
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    q.composite(16, |x, w| {
        let (pa, pb) = (a.phi(x), b.phi(x));
        ab += w * pa * pb;
        aa += w * pa * pa;
        bb += w * pb * pb;
    });
    ab * ab / (aa * bb)
}

/// MAC of mode `mode` of `problem` against the same mode without rotation
/// (same plane, `alpha` and `mu`, `eta = 0`): how far rotation changed it.
///
/// # Errors
/// As [`mode_shape`].
pub fn mac(problem: &Problem, mode: usize) -> Result<f64, ExactError> {
    let spinning = mode_shape(problem, mode)?;
    let still = mode_shape(&Problem { eta: 0.0, ..*problem }, mode)?;
    Ok(mac_between(&spinning, &still))
}
