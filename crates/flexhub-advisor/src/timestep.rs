//! The integrator's error on an undamped mode: the discrete frequency.
//!
//! * Implicit midpoint: one step is the Cayley transform of the mode's
//!   rotation, advancing the phase by `2 atan(w h / 2)`, so the discrete
//!   frequency is `w_h = (2/h) atan(w h / 2) = w (1 - (w h)^2 / 12 + ...)`
//!   (beam crate, `integrate` module docs; README "Time integration":
//!   measured 1.464e-4 vs (w h)^2/12 = 1.465e-4).
//! * Generalized-alpha (Chung & Hulbert 1993): the phase per step of the
//!   principal root of the 3 x 3 amplification matrix of `(q, v, a)` for
//!   `q'' + w^2 q = 0`, built here from the same update formulas as the
//!   beam crate's step; leading term `w (1 - c (w h)^2)` with `c` depending
//!   on `rho_inf`.
//!
//! [`phase_error`] is `w_h / w - 1` (negative: the discrete mode lags).
//! A mode whose principal roots are real (no oscillation left at that
//! `w h`) has an infinite error: the integrator does not resolve it.

use flexhub_beam::Integrator;

/// Discrete frequency `w_h` \[rad/s\] of an undamped mode of frequency
/// `omega` \[rad/s\] stepped at `h` \[s\]; `None` if the scheme has no
/// oscillating principal root there.
#[must_use]
pub fn discrete_frequency(integrator: Integrator, omega: f64, h: f64) -> Option<f64> {
    match integrator {
        Integrator::GeneralizedAlpha { rho_inf } => generalized_alpha(rho_inf, omega, h),
        // Implicit midpoint (and any future scheme defaults to it).
        _ => Some(2.0 * (0.5 * omega * h).atan() / h),
    }
}

/// Relative frequency error `w_h / w - 1` of the integrator (infinite if unresolved).
#[must_use]
pub fn phase_error(integrator: Integrator, omega: f64, h: f64) -> f64 {
    if omega <= 0.0 {
        return 0.0;
    }
    discrete_frequency(integrator, omega, h).map_or(f64::INFINITY, |w| w / omega - 1.0)
}

/// Chung & Hulbert's scheme on `q'' + w^2 q = 0`, the beam crate's update:
/// `(1 - am) a1 + am a0 + w^2 [q0 + (1 - af)(h v0 + h^2 ((1/2 - beta) a0 + beta a1))] = 0`,
/// `q1 = q0 + h v0 + h^2 ((1/2 - beta) a0 + beta a1)`, `v1 = v0 + h ((1 - gamma) a0 + gamma a1)`.
fn generalized_alpha(rho: f64, omega: f64, h: f64) -> Option<f64> {
    let am = (2.0 * rho - 1.0) / (rho + 1.0);
    let af = rho / (rho + 1.0);
    let gamma = 0.5 - am + af;
    let beta = 0.25 * (1.0 - am + af) * (1.0 - am + af);
    let w2 = omega * omega;
    let step = |q0: f64, v0: f64, a0: f64| {
        let a1 = -(am * a0 + w2 * (q0 + (1.0 - af) * (h * v0 + h * h * (0.5 - beta) * a0)))
            / ((1.0 - am) + w2 * (1.0 - af) * beta * h * h);
        let q1 = q0 + h * v0 + h * h * ((0.5 - beta) * a0 + beta * a1);
        let v1 = v0 + h * ((1.0 - gamma) * a0 + gamma * a1);
        [q1, v1, a1]
    };
    let mut amp = nalgebra::Matrix3::<f64>::zeros();
    for (c, unit) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].iter().enumerate() {
        let col = step(unit[0], unit[1], unit[2]);
        for r in 0..3 {
            amp[(r, c)] = col[r];
        }
    }
    amp.complex_eigenvalues()
        .iter()
        .filter(|z| z.im > 1e-14 * z.norm().max(1e-300))
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .map(|z| z.im.atan2(z.re) / h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn midpoint_phase_error_is_wh_squared_over_12() {
        let (w, h) = (4.1925, 0.01);
        let e = phase_error(Integrator::ImplicitMidpoint, w, h);
        let lead = (w * h) * (w * h) / 12.0;
        assert!((-e / lead - 1.0).abs() < 1e-3, "{e} vs {lead}");
    }

    #[test]
    fn generalized_alpha_without_damping_is_the_trapezoidal_rule() {
        // rho_inf = 1: trapezoidal rule, same phase as the midpoint rule for a linear mode.
        for wh in [0.01, 0.1, 1.0] {
            let a = discrete_frequency(Integrator::GeneralizedAlpha { rho_inf: 1.0 }, wh, 1.0).unwrap();
            let b = discrete_frequency(Integrator::ImplicitMidpoint, wh, 1.0).unwrap();
            assert!((a / b - 1.0).abs() < 1e-10, "wh {wh}: {a} vs {b}");
        }
        // Damped variant: second order, lags.
        let e1 = phase_error(Integrator::game(), 1.0, 0.01);
        let e2 = phase_error(Integrator::game(), 1.0, 0.005);
        assert!(e1 < 0.0 && (e1 / e2 - 4.0).abs() < 0.05, "{e1} {e2}");
    }
}
