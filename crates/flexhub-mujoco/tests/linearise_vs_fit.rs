//! The two MuJoCo frequency methods measure the same discrete step map and
//! must agree: eigenvalues of mjd_transitionFD at steady spin, and the
//! spectral peaks of a simulated free vibration. With semi-implicit Euler
//! both are converted by the exact dispersion relation w = (2/dt) sin(theta/2),
//! so the result does not depend on dt (checked against dt/2 and RK4).
//!
//! Tolerances: the fit's record of T = 80 time units has bin width
//! 2 pi / T; golden-section refinement of the Hann-windowed DTFT locates
//! an isolated line far better than a bin, the bias being leakage from the
//! nearest other line (at least 40 bins away here, Hann sidelobes there
//! below 1e-5 of that line), so 1e-3 bin is a safe bound. The linearisation
//! itself carries finite-difference noise of about u / (eps theta) relative
//! (u = 1.1e-16, eps = 1e-6, theta = w dt >= 3e-4), i.e. < 1e-6.

use std::f64::consts::PI;

use flexhub_exact::Plane;
use flexhub_mujoco::engine::Integrator;
use flexhub_mujoco::{chain_frequencies, ChainModel, ChainSpec, Method, MujocoError};

const MODES: usize = 3;

#[test]
fn fit_agrees_with_linearisation() {
    let Method::Fit { duration } = Method::FIT else { unreachable!() };
    let bin = 2.0 * PI / duration;
    let cases = [
        (Plane::InPlane, 0.0, 0.0, 0.0),
        (Plane::InPlane, 5.0, 0.0, 0.0),
        (Plane::InPlane, 10.0, 0.0, 0.0),
        (Plane::OutOfPlane, 5.0, 0.0, 0.0),
        (Plane::OutOfPlane, 10.0, 0.0, 0.0),
        (Plane::OutOfPlane, 5.0, 0.5, 0.5),
    ];
    for (plane, eta, alpha, mu) in cases {
        let spec = ChainModel::new(ChainSpec::nondimensional(plane, 10, alpha, mu).unwrap()).unwrap();
        let lin = chain_frequencies(&spec, eta, MODES, Method::Linearise).unwrap();
        let fit = chain_frequencies(&spec, eta, MODES, Method::FIT).unwrap();
        for k in 0..MODES {
            assert!(
                (lin[k] - fit[k]).abs() < 1e-3 * bin,
                "{plane:?} eta {eta} mode {}: linearised {} fitted {}",
                k + 1,
                lin[k],
                fit[k]
            );
        }
    }
}

#[test]
fn euler_dispersion_removes_the_time_step() {
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let spec = ChainModel::new(ChainSpec::nondimensional(plane, 20, 0.0, 0.0).unwrap()).unwrap();
        let dt = spec.options.timestep;
        let w = chain_frequencies(&spec, 10.0, MODES, Method::Linearise).unwrap();
        let half =
            chain_frequencies(&spec.clone().with_timestep(dt / 2.0).unwrap(), 10.0, MODES, Method::Linearise)
                .unwrap();
        for k in 0..MODES {
            assert!((w[k] / half[k] - 1.0).abs() < 1e-6, "{plane:?} mode {}: {} vs {}", k + 1, w[k], half[k]);
        }
        // RK4's phase error (w dt)^4 / 120 is < 1e-13 for these modes. At
        // eta = 10 MuJoCo 2.2.2's RK4 amplifies mid-range chain modes (about
        // 5e-5 per step near 1000 rad/s, see `rk4_amplifies_under_spin`), so
        // compare at rest.
        let w0 = chain_frequencies(&spec, 0.0, MODES, Method::Linearise).unwrap();
        let rk4 =
            chain_frequencies(&spec.with_integrator(Integrator::Rk4), 0.0, MODES, Method::Linearise).unwrap();
        for k in 0..MODES {
            assert!((w0[k] / rk4[k] - 1.0).abs() < 1e-6, "{plane:?} mode {}: {} vs {}", k + 1, w0[k], rk4[k]);
        }
    }
}

#[test]
fn too_large_a_step_is_an_error() {
    // Semi-implicit Euler is stable for w_max dt < 2; the default dt is a
    // quarter of that, so 10x the default must be refused, not reported.
    let spec = ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, 20, 0.0, 0.0).unwrap()).unwrap();
    let big = spec.clone().with_timestep(10.0 * spec.options.timestep).unwrap();
    assert!(matches!(
        chain_frequencies(&big, 5.0, MODES, Method::Linearise),
        Err(MujocoError::UnstableStepMap { .. })
    ));
    assert!(matches!(
        chain_frequencies(&big, 5.0, MODES, Method::Fit { duration: 5.0 }),
        Err(MujocoError::Unstable { .. })
    ));
}

#[test]
fn rk4_amplifies_under_spin() {
    // A stability finding, pinned so that a change is noticed: at the
    // default dt (a quarter of Euler's limit) RK4 is stable at rest but its
    // step map has spectral radius above 1 at eta = 10, and the error says so.
    let spec = ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, 20, 0.0, 0.0).unwrap())
        .unwrap()
        .with_integrator(Integrator::Rk4);
    assert!(chain_frequencies(&spec, 0.0, MODES, Method::Linearise).is_ok());
    match chain_frequencies(&spec, 10.0, MODES, Method::Linearise) {
        Err(MujocoError::UnstableStepMap { spectral_radius, .. }) => assert!(spectral_radius > 1.0 + 1e-5),
        other => panic!("expected an unstable RK4 map, got {other:?}"),
    }
}

/// The linearised modes are identified by shape, by the rapier chain's rule
/// (`flexhub_chain::BeamReference`, the one place): on uniform chains in
/// both planes, in every spring scheme (the cell-midpoint one with its
/// welded stub), still and spinning, with and without hub radius and tip
/// mass, mode `k` is the eigenvector whose MAC against exact mode `k` in
/// the beam's mass metric is at least `MAC_MIN` (a chain's mode is the
/// beam's to `O(N^-2)`, its MAC to `1 - O(N^-4)`; the frequency-order
/// fallback, where the rule's separation test fails, would report `mac`
/// 0), and the frequencies come out ascending, as `chain_frequencies`
/// returns them.
#[test]
fn linearised_modes_are_identified_by_shape() {
    use flexhub_chain::modes::MAC_MIN;
    use flexhub_mujoco::{chain_modes, Discretisation};
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for scheme in
            [Discretisation::RootSpring, Discretisation::CellMidpoint, Discretisation::UniformSprings]
        {
            for (eta, alpha, mu) in [(0.0, 0.0, 0.0), (10.0, 0.0, 0.0), (5.0, 0.5, 0.5)] {
                let chain =
                    ChainSpec::nondimensional(plane, 12, alpha, mu).unwrap().with_discretisation(scheme);
                let spec = ChainModel::new(chain).unwrap();
                let modes = chain_modes(&spec, eta, MODES).unwrap();
                let w = chain_frequencies(&spec, eta, MODES, Method::Linearise).unwrap();
                for (k, m) in modes.iter().enumerate() {
                    let case = format!("{plane:?} {scheme:?} eta {eta} alpha {alpha} mu {mu} mode {}", k + 1);
                    println!("{case}: MAC {:.8}, omega {:.6}", m.mac, m.omega);
                    assert_eq!(m.mode, k + 1, "{case}");
                    assert!(m.mac >= MAC_MIN, "{case}: MAC {}", m.mac);
                    assert_eq!(m.omega, w[k], "{case}");
                    assert!(k == 0 || m.omega > modes[k - 1].omega, "{case}: not ascending");
                }
            }
        }
    }
}
