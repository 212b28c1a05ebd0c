//! Properties over random points of the validated range (eta in [0, 1000],
//! alpha in [0, 10], mu in [0, 100]), with a fixed seed so runs are
//! reproducible:
//!
//! * the seed's periodicity claim: `lambda^2 < 0`, i.e. `omega_in^2 > 0`,
//!   i.e. `s > eta^2` for every mode (stiffening beats softening);
//! * stiffening: omega rises with eta and with alpha (Hellmann-Feynman:
//!   `ds/d(eta^2) = int g phi'^2 / m > 0`, `ds/d alpha = eta^2 int
//!   (1 - xi + mu) phi'^2 / m > 0`);
//! * mode shapes are normalised (`max |phi| = 1`, `phi(1) > 0`) and mode k
//!   has k - 1 interior sign changes (oscillation property);
//! * no panic and no NaN: every answer is finite, or a typed error.
//!
//! Case counts are small because one solve costs up to seconds at
//! eta ~ 1000 with large alpha and mu.

// Index loops mirror the mode-by-mode formulas they check.
#![allow(clippy::needless_range_loop)]

use flexhub_exact::{frequencies, mode_shape, ExactError, Plane, Problem, Spectrum};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

fn runner(cases: u32, seed: u64) -> TestRunner {
    TestRunner::new(Config { max_shrink_iters: 8, ..flexhub_test_support::config(cases, seed) })
}

/// Solves, accepting the crate's typed `AccuracyLost` (a known gap at
/// large eta with alpha ~ 0 and mu > 0, reported separately) as "no
/// answer"; anything else that is not a finite, ascending spectrum fails.
fn solve(p: &Problem, modes: usize) -> Result<Option<Spectrum>, TestCaseError> {
    match frequencies(p, modes) {
        Ok(sp) => {
            for k in 0..modes {
                prop_assert!(sp.omega[k].is_finite() && sp.omega[k] > 0.0, "omega {:?} at {p:?}", sp.omega);
                prop_assert!(sp.s[k].is_finite() && sp.error_estimate[k].is_finite());
                if k > 0 {
                    prop_assert!(sp.s[k] > sp.s[k - 1], "not ascending at {p:?}");
                }
            }
            Ok(Some(sp))
        }
        Err(ExactError::AccuracyLost { .. }) => {
            println!("skipped (AccuracyLost): {p:?}");
            Ok(None)
        }
        Err(e) => Err(TestCaseError::fail(format!("{e} at {p:?}"))),
    }
}

/// Relative accuracy claimed by the crate; differences must exceed twice it.
const CLAIMED: f64 = 1e-10;

/// The first two out-of-plane frequencies at `hi = (eta, alpha, mu)` lie
/// above those at `lo` by more than twice the claimed accuracy (points
/// where either solve has no answer are skipped, see [`solve`]).
fn assert_rises(lo: (f64, f64, f64), hi: (f64, f64, f64)) -> Result<(), TestCaseError> {
    let at = |(eta, alpha, mu)| solve(&Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap(), 2);
    if let (Some(lo), Some(hi)) = (at(lo)?, at(hi)?) {
        for k in 0..2 {
            prop_assert!(
                hi.omega[k] > lo.omega[k] * (1.0 + 2.0 * CLAIMED),
                "mode {}: {} -> {}",
                k + 1,
                lo.omega[k],
                hi.omega[k]
            );
        }
    }
    Ok(())
}

#[test]
fn periodicity_in_plane_frequencies_are_real() {
    runner(8, 0x5eed_0001)
        .run(&(0.0..=1000.0f64, 0.0..=10.0f64, 0.0..=100.0f64), |(eta, alpha, mu)| {
            let p = Problem::new(Plane::InPlane, eta, alpha, mu).unwrap();
            if let Some(sp) = solve(&p, 2)? {
                for k in 0..2 {
                    // omega_in > 0 and s - eta^2 = omega_in^2 > 0.
                    prop_assert!(
                        sp.omega[k] > 0.0 && sp.s[k] > eta * eta,
                        "mode {} at {p:?}: {:?}",
                        k + 1,
                        sp
                    );
                }
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn frequencies_rise_with_eta() {
    runner(5, 0x5eed_0002)
        .run(&(0.0..=900.0f64, 0.0..=10.0f64, 0.0..=100.0f64), |(eta, alpha, mu)| {
            // Step large enough that the rise (>= ~ 2 eta d eta int g phi'^2 / m s)
            // dwarfs the 1e-10 accuracy.
            let d = 1.0 + 0.05 * eta;
            assert_rises((eta, alpha, mu), (eta + d, alpha, mu))
        })
        .unwrap();
}

#[test]
fn frequencies_rise_with_alpha_when_rotating() {
    runner(5, 0x5eed_0003)
        .run(&(1.0..=1000.0f64, 0.0..=9.5f64, 0.0..=100.0f64), |(eta, alpha, mu)| {
            assert_rises((eta, alpha, mu), (eta, alpha + 0.5, mu))
        })
        .unwrap();
}

#[test]
fn shapes_are_normalised_with_k_minus_1_nodes() {
    runner(6, 0x5eed_0004)
        .run(&(0.0..=1000.0f64, 0.0..=10.0f64, 0.0..=100.0f64, 1usize..=10), |(eta, alpha, mu, k)| {
            let p = Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap();
            let shape = match mode_shape(&p, k) {
                Ok(s) => s,
                Err(ExactError::AccuracyLost { .. }) => {
                    println!("skipped (AccuracyLost): {p:?} mode {k}");
                    return Ok(());
                }
                Err(e) => return Err(TestCaseError::fail(format!("{e} at {p:?}"))),
            };
            // Dense samples: never above 1; the best one refined by Newton on
            // phi' = 0 reaches 1 to 1e-9 (sample spacing 1/8000 alone would
            // leave |phi''| dx^2 / 8 ~ 1e-6 for mode 10).
            let n = 8000;
            let mut best = (0.0, 0.0_f64);
            let mut last_sign = 0.0_f64;
            let mut changes = 0;
            for i in 0..=n {
                let x = i as f64 / n as f64;
                let v = shape.phi(x);
                prop_assert!(v.is_finite());
                prop_assert!(v.abs() <= 1.0 + 1e-9, "|phi({x})| = {}", v.abs());
                if v.abs() > best.1 {
                    best = (x, v.abs());
                }
                // Ignore near-zero samples at the clamp (phi ~ xi^2 there).
                if v.abs() > 1e-9 {
                    if last_sign != 0.0 && v.signum() != last_sign {
                        changes += 1;
                    }
                    last_sign = v.signum();
                }
            }
            let mut x = best.0;
            if x < 1.0 {
                for _ in 0..30 {
                    let y = shape.eval(x);
                    if y[2] == 0.0 {
                        break;
                    }
                    x = (x - y[1] / y[2]).clamp(0.0, 1.0);
                }
            }
            let peak = best.1.max(shape.phi(x).abs());
            prop_assert!((peak - 1.0).abs() <= 1e-9, "max |phi| = {peak} at {p:?} mode {k}");
            prop_assert!(shape.phi(1.0) > 0.0);
            prop_assert_eq!(changes, k - 1, "sign changes of mode {} at {:?}", k, p);
            Ok(())
        })
        .unwrap();
}
