//! Brent-Dekker root finding (zeroin), the one root finder of the
//! workspace (re-exported as [`crate::roots::brent`]).

/// Brent-Dekker root finding (zeroin) on a bracket `[a, b]` whose values
/// `fa`, `fb` have opposite signs (or one is zero), until the bracket is
/// no wider than `2 tol(root)`.
///
/// Written here rather than taken from the `roots` crate: its Brent
/// evaluates `f` twice per iteration and lacks Dekker's minimum step, so a
/// one-sided convergence ends in ~40 bisections; each evaluation here costs
/// a whole integration of the beam. `None` if `f` fails or 200 iterations
/// do not converge. Public for the other root searches of the workspace
/// (a Campbell diagram's crossings), so that there is one root finder.
pub fn brent(
    f: impl FnMut(f64) -> Option<f64>,
    tol_at: impl Fn(f64) -> f64,
    a: (f64, f64),
    b: (f64, f64),
) -> Option<f64> {
    brent_accepting(f, tol_at, |_| -1.0, a, b)
}

/// [`brent`] that also stops, without evaluating it, at the next iterate
/// `b + d` once an interpolation step `d` from the last iterate `b` is no
/// longer than `accept_at(b)` and the previous iterate lies within `1e-3`
/// of `b` (relative): the step then is a local secant or inverse quadratic
/// correction, and the superlinear convergence of the interpolation makes
/// the error of `b + d` far below `|d|` (the error of `b`). The root
/// polish uses it with `accept_at` at its accuracy target, which saves the
/// final evaluation that only shrinks the bracket to a few ulps.
pub(crate) fn brent_accepting(
    mut f: impl FnMut(f64) -> Option<f64>,
    tol_at: impl Fn(f64) -> f64,
    accept_at: impl Fn(f64) -> f64,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
) -> Option<f64> {
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if (fa > 0.0) == (fb > 0.0) || !(fa.is_finite() && fb.is_finite()) {
        return None;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = tol_at(b);
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Some(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Secant (two points) or inverse quadratic interpolation.
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * m * s, 1.0 - s)
            } else {
                let q = fa / fc;
                let r = fb / fc;
                (s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0)), (q - 1.0) * (r - 1.0) * (s - 1.0))
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < 3.0 * m * q - (tol * q).abs() && p < (0.5 * e * q).abs() {
                e = d;
                d = p / q;
                if d.abs() <= accept_at(b) && (a - b).abs() <= 1e-3 * b.abs() {
                    return Some(b + d);
                }
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
        if !fb.is_finite() {
            return None;
        }
    }
    None
}
