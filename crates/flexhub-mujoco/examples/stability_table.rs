//! Stability-limit table for the README: largest stable dt (nondimensional,
//! units of sqrt(rhoA l^4 / EI)) of the in-plane chain at constant spin,
//! N = 10, 20, 50, 95, eta = 0 and 10, Euler / RK4 / implicit, by the
//! strict criterion (rho <= 1 + 1e-6) and the blow-up boundary
//! (rho <= 1 + 1e-2), with the analytic estimate and the simulated
//! cross-check.
//!
//! `cargo run --release -p flexhub-mujoco --example stability_table [N...]`

use flexhub_mujoco::stability::{stability_analysis, BLOWUP_TOL, RADIUS_TOL};

mod support;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    support::print_header(&[
        "N",
        "eta",
        "integrator",
        "dt strict",
        "dt blow-up",
        "dt analytic",
        "strict/analytic",
        "blow-up/analytic",
        "growth at 0.99 strict",
        "fails at 1.01 strict",
    ]);
    for n in support::link_counts()? {
        for eta in [0.0, 10.0] {
            for integ in support::INTEGRATORS {
                let spec = support::chain(n)?;
                let strict = stability_analysis(&spec, eta, integ, RADIUS_TOL)?;
                let loose = stability_analysis(&spec, eta, integ, BLOWUP_TOL)?;
                println!(
                    "| {n} | {eta} | {integ:?} | {:.5e} | {:.5e} | {:.5e} | {:.4} | {:.4} | {:.2} | {} |",
                    strict.dt,
                    loose.dt,
                    strict.dt_analytic,
                    strict.dt / strict.dt_analytic,
                    loose.dt / loose.dt_analytic,
                    strict.growth_below,
                    strict.unstable_above
                );
            }
        }
    }
    Ok(())
}
