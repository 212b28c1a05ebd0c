//! The crate's frequencies agree with an independent method: the
//! Rayleigh-Ritz / h-p finite-element solution of the variational form of
//! the same eigenproblem (`tests/support`), which shares no code with the
//! series, compound or shape modules. Both planes are checked: out-of-plane
//! directly in `s = omega_out^2`, in-plane through the independently
//! assembled shifted stiffness `K - eta^2 M` (so the plane identity is not
//! assumed on the Ritz side).
//!
//! Tolerance: the issue asks that the series be confirmed to `<= 1e-8`
//! relative on every frequency. The Ritz side is converged by raising the
//! degree `p` on a fixed boundary-layer mesh until the first ten
//! eigenvalues change by `< 1e-12` relative between levels (nested spaces,
//! exponential convergence: the change bounds the error of the coarser
//! level, so the finer one is well below it); its rounding floor is
//! `~ 1e-13` (Cholesky of the stiffness; the wanted modes are the largest
//! eigenvalues of the reduced matrix). So a disagreement above `1e-8`
//! cannot come from the reference and is an error of the crate.
//!
//! The grid covers the corners and the inside of eta in [0, 1000], alpha
//! in [0, 10], mu in [0, 100], modes 1..=10, both sides of the crate's
//! Series -> Compound switch, chosen to keep this file under 60 s (the
//! crate itself needs up to ~13 s for ten modes at eta = 1000 with
//! alpha = 10, mu = 100; the reference needs < 0.3 s per point).
//! Heavy tip masses at large eta, where the crate escalates to
//! double-double in-plane, have their own test in both planes.

// Index loops mirror the mode-by-mode formulas they check.
#![allow(clippy::needless_range_loop)]

mod support;

use flexhub_exact::{frequencies, Method, Plane, Problem};
use support::{fem_adaptive, rel, ritz_adaptive, Beam};

/// Agreement required by the issue.
const AGREE: f64 = 1e-8;
/// Convergence tolerance of the adaptive reference (relative change of the
/// eigenvalues between successive degrees).
const REF_TOL: f64 = 1e-12;
/// Highest degree the reference may use.
const P_MAX: usize = 40;

/// Worst relative disagreement over modes 1..=modes in both planes, and
/// the degree the reference needed.
fn worst_disagreement(eta: f64, alpha: f64, mu: f64, modes: usize) -> (f64, f64, usize) {
    let beam = Beam::new(eta, alpha, mu);
    let problem = Problem::new(Plane::OutOfPlane, eta, alpha, mu).expect("in range");
    let exact = frequencies(&problem, modes).unwrap_or_else(|e| panic!("crate failed at {beam:?}: {e}"));
    let out = fem_adaptive(&beam, Plane::OutOfPlane, modes, REF_TOL, P_MAX);
    let inp = fem_adaptive(&beam, Plane::InPlane, modes, REF_TOL, P_MAX);
    assert!(
        out.converged && inp.converged,
        "reference not converged at {beam:?}: {} {}",
        out.last_change,
        inp.last_change
    );
    let mut worst_out = 0.0_f64;
    let mut worst_in = 0.0_f64;
    for k in 0..modes {
        worst_out = worst_out.max(rel(out.solution.lambda[k].sqrt(), exact.omega[k]));
        // In-plane frequency from the crate's shared eigenvalue; the crate
        // forms s = omega_in^2 + eta^2, so s - eta^2 recovers omega_in^2
        // to eps * s, i.e. <= 2e-13 relative over the range.
        let w_exact = (exact.s[k] - eta * eta).sqrt();
        worst_in = worst_in.max(rel(inp.solution.lambda[k].sqrt(), w_exact));
    }
    (worst_out, worst_in, out.solution.mesh.p.max(inp.solution.mesh.p))
}

#[test]
fn fem_confirms_the_crate_over_the_parameter_range() {
    // (eta, alpha, mu): corners, interior, the series/compound switch.
    let grid: &[(f64, f64, f64)] = &[
        // eta = 0: closed-form regime, tip mass from none to the maximum.
        (0.0, 0.0, 0.0),
        (0.0, 10.0, 100.0),
        (0.0, 0.0, 100.0),
        // Series regime and the Series -> Compound switch (eta 6.3..9 for
        // alpha = mu = 0, see `series_switch_eta`).
        (0.3, 0.0, 0.0),
        (0.7, 0.3, 0.05),
        (1.0, 0.0, 0.0),
        (2.0, 10.0, 0.0),
        (3.0, 1.0, 1.0),
        (5.0, 10.0, 0.0),
        (6.0, 0.0, 0.0),
        (6.9, 0.0, 0.0),
        (8.0, 0.0, 100.0),
        (9.0, 0.0, 0.0),
        (9.5, 5.0, 20.0),
        (10.0, 0.0, 0.0),
        (12.0, 2.0, 0.5),
        // Around the f64 limit of the plain series (eta ~ 25).
        (20.0, 0.0, 0.0),
        (24.0, 0.1, 50.0),
        (25.0, 10.0, 10.0),
        (26.0, 0.0, 1.0),
        (30.0, 0.5, 0.0),
        // Large eta: boundary layers at clamp and tip.
        (50.0, 5.0, 1.0),
        (100.0, 0.0, 0.0),
        (100.0, 10.0, 0.0),
        (100.0, 10.0, 100.0),
        (250.0, 1.0, 0.0),
        (300.0, 1.0, 1.0),
        (300.0, 10.0, 100.0),
        (500.0, 0.2, 0.0),
        (700.0, 4.0, 0.3),
        (1000.0, 0.0, 0.0),
        (1000.0, 3.0, 0.0),
        (1000.0, 10.0, 1.0),
        (1000.0, 1.0, 100.0),
        (1000.0, 10.0, 100.0),
    ];
    let mut worst = 0.0_f64;
    for &(eta, alpha, mu) in grid {
        let (o, i, p) = worst_disagreement(eta, alpha, mu, 10);
        println!("eta {eta:7} alpha {alpha:5} mu {mu:6}: out {o:.2e} in {i:.2e} (p = {p})");
        assert!(
            o <= AGREE && i <= AGREE,
            "disagreement at eta {eta} alpha {alpha} mu {mu}: out {o:e}, in {i:e}"
        );
        worst = worst.max(o).max(i);
    }
    println!("worst relative disagreement: {worst:.2e}");
}

#[test]
fn global_ritz_confirms_the_crate_where_one_element_suffices() {
    // The single-element (global Legendre) Ritz basis converges to 1e-12
    // with N <= 60 functions up to eta ~ 100 for alpha = mu = 0 (see the
    // table); here small eta, where it needs no mesh at all.
    for &(eta, alpha, mu) in &[(0.0, 0.0, 0.0), (2.0, 0.5, 0.5), (10.0, 0.0, 0.0), (20.0, 1.0, 0.2)] {
        let beam = Beam::new(eta, alpha, mu);
        let r = ritz_adaptive(&beam, Plane::OutOfPlane, 10, REF_TOL, 80);
        assert!(r.converged, "global Ritz not converged at {beam:?}");
        let exact = frequencies(&Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap(), 10).unwrap();
        for k in 0..10 {
            let d = rel(r.solution.lambda[k].sqrt(), exact.omega[k]);
            assert!(d <= AGREE, "mode {} at {beam:?}: {d:e}", k + 1);
        }
    }
}

#[test]
fn heavy_tip_mass_at_large_eta_agrees_in_both_planes() {
    // These points once returned AccuracyLost in-plane: with a heavy tip
    // mass the free-end linear form cancels (terms ~ mu eta^2 = 1e8 times
    // D) and omega_in^2 = s - eta^2 is a small difference; the crate now
    // escalates to double-double there. Both planes are solved by the
    // crate separately and compared with the reference's own in-plane
    // stiffness K - eta^2 M, whose assembly rounds at eps * eta^2 / omega_in^2
    // <= 1e-12 relative here, far inside the 1e-8 agreement.
    let points = [
        (30.0, 0.0, 100.0),
        (300.0, 0.0, 1.0),
        (300.0, 0.0, 100.0),
        (1000.0, 0.0, 0.1),
        (1000.0, 0.0, 100.0),
    ];
    for &(eta, alpha, mu) in &points {
        let beam = Beam::new(eta, alpha, mu);
        for plane in [Plane::OutOfPlane, Plane::InPlane] {
            let crate_omega = frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), 10)
                .unwrap_or_else(|e| panic!("crate failed at {beam:?} {plane:?}: {e}"))
                .omega;
            let r = fem_adaptive(&beam, plane, 10, REF_TOL, P_MAX);
            assert!(r.converged, "reference not converged at {beam:?} {plane:?}");
            for k in 0..10 {
                let d = rel(r.solution.lambda[k].sqrt(), crate_omega[k]);
                assert!(d <= AGREE, "{beam:?} {plane:?} mode {}: {d:e}", k + 1);
            }
        }
    }
}

/// The full agreement table of the report (slow: run with
/// `cargo test -p flexhub-exact --test independent -- --ignored --nocapture`).
#[test]
#[ignore = "slow report: prints the agreement table"]
fn agreement_table() {
    let etas = [0.0, 1.0, 5.0, 10.0, 20.0, 25.0, 30.0, 50.0, 100.0, 300.0, 1000.0];
    let alphas = [0.0, 1.0, 10.0];
    let mus = [0.0, 0.1, 1.0, 100.0];
    println!("| eta | alpha | mu | crate methods S/C | crate est. | FEM p (dofs) | out-of-plane | in-plane | global Ritz N | Ritz vs crate | t crate | t FEM |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut worst = (0.0_f64, String::new());
    for &eta in &etas {
        for &alpha in &alphas {
            for &mu in &mus {
                let beam = Beam::new(eta, alpha, mu);
                let problem = Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap();
                let t0 = std::time::Instant::now();
                let exact = frequencies(&problem, 10);
                let t_crate = t0.elapsed().as_secs_f64();
                let t1 = std::time::Instant::now();
                let out = fem_adaptive(&beam, Plane::OutOfPlane, 10, REF_TOL, P_MAX);
                let inp = fem_adaptive(&beam, Plane::InPlane, 10, REF_TOL, P_MAX);
                let t_fem = t1.elapsed().as_secs_f64();
                let ritz = ritz_adaptive(&beam, Plane::OutOfPlane, 10, REF_TOL, 161);
                let ritz_n = if ritz.converged {
                    format!("{}", ritz.solution.mesh.p - 1)
                } else {
                    format!("no ({:.0e} at 160)", ritz.last_change)
                };
                let fem_p = format!(
                    "{} ({}){}",
                    out.solution.mesh.p,
                    out.solution.mesh.dofs(),
                    if out.converged && inp.converged { "" } else { " NC" }
                );
                match exact {
                    Ok(sp) => {
                        let s_count = sp.method.iter().filter(|m| **m == Method::Series).count();
                        let est = sp.error_estimate.iter().fold(0.0_f64, |a, b| a.max(*b));
                        let mut wo = 0.0_f64;
                        let mut wi = 0.0_f64;
                        let mut wr = 0.0_f64;
                        for k in 0..10 {
                            wo = wo.max(rel(out.solution.lambda[k].sqrt(), sp.omega[k]));
                            wi = wi.max(rel(inp.solution.lambda[k].sqrt(), (sp.s[k] - eta * eta).sqrt()));
                            wr = wr.max(rel(ritz.solution.lambda[k].sqrt(), sp.omega[k]));
                        }
                        if wo.max(wi) > worst.0 {
                            worst = (wo.max(wi), format!("eta {eta} alpha {alpha} mu {mu}"));
                        }
                        println!(
                            "| {eta} | {alpha} | {mu} | {s_count}/{} | {est:.0e} | {fem_p} | {wo:.1e} | {wi:.1e} | {ritz_n} | {wr:.1e} | {t_crate:.3} | {t_fem:.3} |",
                            10 - s_count
                        );
                    }
                    Err(e) => println!("| {eta} | {alpha} | {mu} | error: {e} | | {fem_p} | | | {ritz_n} | | {t_crate:.3} | {t_fem:.3} |"),
                }
            }
        }
    }
    println!("worst: {:.2e} at {}", worst.0, worst.1);
}

/// The eta at which the crate switches from the series to the compound
/// method, per mode (alpha = mu = 0), by a scan in steps of 0.01 up to the
/// crate's series limit: first eta using Compound, last eta using Series.
#[test]
#[ignore = "report: prints the Series -> Compound switch"]
fn series_switch_eta() {
    let mut first_compound = [None; 5];
    let mut last_series = [None; 5];
    for i in 0..=2600 {
        let eta = i as f64 * 0.01;
        let sp = frequencies(&Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0).unwrap(), 5).unwrap();
        for k in 0..5 {
            match sp.method[k] {
                Method::Compound if first_compound[k].is_none() => first_compound[k] = Some(eta),
                Method::Series => last_series[k] = Some(eta),
                _ => {}
            }
        }
    }
    for k in 0..5 {
        println!(
            "mode {}: first Compound at eta = {:?}, last Series at eta = {:?}",
            k + 1,
            first_compound[k],
            last_series[k]
        );
    }
}

/// Reference frequencies (h-p FEM, converged to 1e-12) at the grid points
/// where the crate returns `AccuracyLost`, for whoever fixes it.
#[test]
#[ignore = "report: prints reference values where the crate gives up"]
fn reference_values_where_the_crate_gives_up() {
    for &(eta, mu) in &[
        (30.0, 100.0),
        (50.0, 100.0),
        (100.0, 100.0),
        (300.0, 1.0),
        (300.0, 100.0),
        (1000.0, 0.1),
        (1000.0, 1.0),
        (1000.0, 100.0),
    ] {
        let p = Problem::new(Plane::OutOfPlane, eta, 0.0, mu).unwrap();
        let crate_says = match frequencies(&p, 10) {
            Ok(_) => "ok".to_string(),
            Err(e) => e.to_string(),
        };
        let r = fem_adaptive(&Beam::new(eta, 0.0, mu), Plane::OutOfPlane, 10, REF_TOL, P_MAX);
        let w: Vec<String> = r.solution.lambda.iter().map(|l| format!("{:.13}", l.sqrt())).collect();
        println!(
            "eta {eta} alpha 0 mu {mu}: crate: {crate_says}; FEM omega_out (p = {}): {}",
            r.solution.mesh.p,
            w.join(", ")
        );
    }
}
