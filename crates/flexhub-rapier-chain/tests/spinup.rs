//! Invariant: during Kane's spin-up (L = 10 m, rhoA = 1.2 kg/m,
//! EI = 14000 N m^2, T_s = 15 s) the hub follows the prescribed angle, the
//! in-plane tip lags the spin (negative deflection while accelerating,
//! quasi-static value `-(rhoA Omega_dot L^4 / 8 EI) * (11/15)` order of
//! magnitude: the inertial load of the Euler force), and once the spin is
//! steady the deflection stays bounded (no spurious growth: the
//! centrifugally stiffened beam is stable).

use flexhub_chain::{ChainSpec, Section};
use flexhub_rapier_chain::{spinup, SpinProfile};

#[test]
fn kane_spinup_lags_and_stays_bounded() {
    let chain = ChainSpec::kane(10).unwrap().with_section(Section::Line);
    let spin = SpinProfile::KaneSpinUp { omega_s: 4.0, t_s: 15.0 };
    let s = spinup(&chain, &spin, 2e-3, 20.0).unwrap();
    assert_eq!(s.len(), 2001, "a row every 0.01 s from 0 to 20 s");
    // Mid-spin-up the hub acceleration peaks: Omega_dot = 2 Omega_s / T_s at t = T_s/2.
    let mid = s.iter().position(|r| r.t >= 7.5).unwrap();
    let omega_dot = 2.0 * 4.0 / 15.0;
    // Uniform load q = rhoA Omega_dot x (linear in x): static tip deflection
    // of a cantilever under a triangular load q0 x / L is 11 q0 L^4 / (120 EI).
    let quasi_static = 11.0 * 1.2 * omega_dot * 10.0 * 10.0f64.powi(4) / (120.0 * 14_000.0);
    let y = s[mid].tip_inplane;
    assert!(y < 0.0, "tip lags: {y}");
    // Centrifugal stiffening and dynamics change it by a factor O(1).
    assert!(y.abs() > 0.2 * quasi_static && y.abs() < 2.0 * quasi_static, "{y} vs {quasi_static}");
    let late = s.iter().filter(|r| r.t > 15.0).map(|r| r.tip_inplane.abs()).fold(0.0, f64::max);
    assert!(late < 2.0 * quasi_static, "bounded after spin-up: {late}");
}
