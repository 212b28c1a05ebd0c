//! The Kane, Ryan & Banerjee (1987) spin-up (l = 10 m, rhoA = 1.2 kg/m,
//! EI = 14000 N m^2, Omega_s = 6 rad/s, T_s = 15 s) on the MuJoCo chain:
//! the hub follows the prescribed angle to the bound the servo design
//! gives, the peak in-plane tip lag converges in N at second order and in
//! dt at first order (semi-implicit Euler), and a run with a step past the
//! stability limit is reported as an error rather than as numbers from
//! MuJoCo's silently reset state.
//!
//! Tracking bound (see `drive`): semi-implicit Euler's velocity lives half a
//! step ahead of its position, so the rate error is dt max|dOmega/dt| / 2,
//! and the servo (w_c = 0.1/dt, critically damped) turns that into a steady
//! angle error dt max|dOmega/dt| (2 / w_c) / 2 = 10 dt^2 max|dOmega/dt|.
//! 5 % slack covers the O(1/armature_ratio) beam reaction.

use flexhub_mujoco::{spinup, spinup_tracked, ChainModel, ChainSpec, MujocoError, SpinProfile};

const T_END: f64 = 20.0;

/// Kane chain at `frac` times the default step (the spin-up rounds it down
/// to a divisor of the output interval, so rows fall on the same times for
/// every N).
fn kane(n: usize, frac: f64) -> ChainModel {
    let s = ChainModel::new(ChainSpec::kane(n).unwrap()).unwrap();
    s.clone().with_timestep(frac * s.options.timestep).unwrap()
}

fn peak_lag(spec: &ChainModel) -> f64 {
    let rows = spinup(spec, &SpinProfile::KANE, T_END).unwrap();
    rows.iter().map(|r| r.tip_inplane).fold(f64::INFINITY, f64::min)
}

#[test]
fn hub_tracks_the_prescription() {
    let spec = kane(16, 1.0);
    let (rows, tracking) = spinup_tracked(&spec, &SpinProfile::KANE, T_END).unwrap();
    let acc_max = 2.0 * 6.0 / 15.0;
    // The step actually taken: the default rounded down to a divisor of 0.01 s.
    let dt = flexhub_beam::SpinUpClock::new(spec.options.timestep, T_END).unwrap().h;
    assert!(tracking.rate <= 1.05 * 0.5 * dt * acc_max, "{tracking:?}");
    assert!(tracking.angle <= 1.05 * 10.0 * dt * dt * acc_max, "{tracking:?}");
    assert_eq!(rows.len(), 2001);
}

#[test]
fn peak_lag_converges_in_links() {
    let u: Vec<f64> = [8, 16, 32].iter().map(|&n| peak_lag(&kane(n, 1.0))).collect();
    // The beam lags behind the spin-up by about half a metre (quasi-static
    // estimate 11 q0 l^4 / (120 EI) = 0.63 m without stiffening).
    assert!((-0.7..-0.4).contains(&u[2]), "{u:?}");
    let p = ((u[0] - u[1]) / (u[1] - u[2])).log2();
    assert!((1.7..2.3).contains(&p), "order in N {p}, {u:?}");
}

#[test]
fn peak_lag_converges_in_dt() {
    let u: Vec<f64> = [1.0, 0.5, 0.25].iter().map(|&f| peak_lag(&kane(12, f))).collect();
    let p = ((u[0] - u[1]) / (u[1] - u[2])).log2();
    assert!((0.7..1.3).contains(&p) || (u[0] - u[2]).abs() < 1e-9, "order in dt {p}, {u:?}");
}

#[test]
fn blow_up_is_an_error() {
    let spec = ChainModel::new(ChainSpec::kane(20).unwrap()).unwrap();
    let big = spec.clone().with_timestep(20.0 * spec.options.timestep).unwrap();
    assert!(matches!(spinup(&big, &SpinProfile::KANE, T_END), Err(MujocoError::Unstable { .. })));
}
