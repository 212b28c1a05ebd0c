//! Time-step stability limits (`flexhub_mujoco::stability`).
//!
//! Tolerance for the measured-versus-analytic check, derived in the
//! module docs: the analytic limit uses the infinite chain's band edge
//! (zig-zag mode) plus the root tension's geometric stiffness, both upper
//! bounds on the finite chain's highest frequency, so the ratio
//! measured / analytic is at least 1. The finite chain's highest mode sits a quantised wavenumber
//! `e ~ pi / N` below the band edge, where `omega / omega_zz = 1 - e^2 / 2`,
//! so at rest measured / analytic <= 1 + pi^2 / (2 N^2). Under spin the
//! highest mode does not feel the full root tension everywhere, so the
//! upper bound additionally allows the whole tension correction
//! `omega_spin / omega_rest` of the estimate.
//! Measured (README): 1.0386 at N = 10 (bound 1.049), 1.0108 at N = 20
//! (bound 1.012).

use std::f64::consts::PI;

use flexhub_exact::Plane;
use flexhub_mujoco::engine::Integrator;
use flexhub_mujoco::stability::{omega_max_spinning, stability_analysis, step_map_radius, RADIUS_TOL};
use flexhub_mujoco::{
    chain_frequencies, spinup, stability_limit, ChainModel, ChainSpec, Method, MujocoError, SpinProfile,
};

fn nd(n: usize) -> ChainModel {
    ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, n, 0.0, 0.0).unwrap()).unwrap()
}

#[test]
fn measured_limit_matches_the_analytic_estimate() {
    for n in [10, 20] {
        let spec = nd(n);
        for eta in [0.0, 10.0] {
            let spin = omega_max_spinning(&spec, eta) / omega_max_spinning(&spec, 0.0);
            let upper = (1.0 + PI * PI / (2.0 * (n * n) as f64)) * spin;
            let integrators: &[Integrator] = if eta == 0.0 {
                &[Integrator::Euler, Integrator::Implicit, Integrator::Rk4]
            } else {
                &[Integrator::Euler, Integrator::Implicit]
            };
            for &integ in integrators {
                let s = stability_analysis(&spec, eta, integ, RADIUS_TOL).unwrap();
                let ratio = s.dt / s.dt_analytic;
                assert!((1.0..=upper).contains(&ratio), "N {n} eta {eta} {integ:?}: ratio {ratio} > {upper}");
                // The simulated cross-check: bounded just below, not above.
                assert!(s.growth_below <= 100.0 && s.unstable_above, "{s:?}");
            }
        }
    }
}

#[test]
fn implicit_equals_euler_for_the_undamped_chain() {
    // 2.2.2's implicit integrator only treats velocity-dependent forces
    // implicitly; the chain has none that matter, so its limit is Euler's.
    let spec = nd(10);
    let e = stability_limit(&spec, 10.0, Integrator::Euler).unwrap();
    let i = stability_limit(&spec, 10.0, Integrator::Implicit).unwrap();
    assert!((e / i - 1.0).abs() < 2e-4, "{e} {i}");
}

#[test]
fn twice_the_limit_is_a_typed_error() {
    // Nondimensional chain at constant spin, free vibration: MuJoCo's
    // reset must surface as Unstable, never as frequencies.
    let spec = nd(10);
    let dt = stability_limit(&spec, 5.0, Integrator::Euler).unwrap();
    let big = spec.with_timestep(2.0 * dt).unwrap();
    assert!(matches!(
        chain_frequencies(&big, 5.0, 2, Method::Fit { duration: 5.0 }),
        Err(MujocoError::Unstable { .. })
    ));
    // The Kane spin-up chain (eta = 6 rad/s times its time scale).
    let kane = ChainModel::new(ChainSpec::kane(10).unwrap()).unwrap();
    let eta = 6.0 * kane.time_scale();
    let dt = stability_limit(&kane, eta, Integrator::Euler).unwrap();
    let big = kane.clone().with_timestep(2.0 * dt).unwrap();
    match spinup(&big, &SpinProfile::KANE, 20.0) {
        Err(MujocoError::Unstable { .. }) => {}
        other => panic!("expected Unstable at twice the limit, got {:?}", other.map(|r| r.len())),
    }
    // ... while at 0.9 of it the same run completes.
    let ok = kane.with_timestep(0.9 * dt).unwrap();
    assert!(spinup(&ok, &SpinProfile::KANE, 20.0).is_ok());
}

#[test]
fn rk4_spin_growth_is_first_order_in_dt() {
    // MuJoCo 2.2.2's RK4 under spin: rho - 1 ~ C dt^2 (a spurious growth
    // rate proportional to dt), not a step-size threshold. Halving dt must
    // quarter rho - 1 (window 3..5 for the observed exponent 2 +- 0.3).
    let spec = nd(10).with_integrator(Integrator::Rk4);
    let e = 2.0 / omega_max_spinning(&spec, 10.0);
    let r1 = step_map_radius(&spec.clone().with_timestep(0.2 * e).unwrap(), 10.0).unwrap() - 1.0;
    let r2 = step_map_radius(&spec.clone().with_timestep(0.1 * e).unwrap(), 10.0).unwrap() - 1.0;
    assert!(r2 > 10.0 * RADIUS_TOL, "{r1} {r2}");
    assert!((3.0..5.0).contains(&(r1 / r2)), "{r1} {r2}");
    // Consequence: the strict RK4 limit under spin is far below Euler's,
    // and below the crate's default dt (a quarter of Euler's estimate).
    let rk4 = stability_limit(&spec, 10.0, Integrator::Rk4).unwrap();
    assert!(rk4 < 0.05 * stability_limit(&spec, 10.0, Integrator::Euler).unwrap(), "{rk4}");
    assert!(rk4 < spec.default_timestep());
}

#[test]
fn bad_stability_inputs_are_typed_errors() {
    let spec = nd(10);
    for eta in [f64::NAN, -1.0, f64::INFINITY] {
        assert!(matches!(
            stability_limit(&spec, eta, Integrator::Euler),
            Err(MujocoError::InvalidParameter(_))
        ));
    }
    for tol in [0.0, -1.0, f64::NAN, 2.0] {
        assert!(matches!(
            stability_analysis(&spec, 0.0, Integrator::Euler, tol),
            Err(MujocoError::InvalidParameter(_))
        ));
    }
}
