//! The chain's own linearised equations (`flexhub_chain::steady_spin_squares`,
//! derived from the segments without any engine) against rapier's step map
//! of the same chain: two independent routes to the same frequencies. The
//! bound is rapier's time error, `|s| / omega - 1 = (omega dt)^2 (1/24 -
//! f/4)` with `f` in `[0, 1]` (crate docs), so at most `5/24 (omega dt)^2`,
//! plus the linearisation's `4e-5` allowed between engines (`linearise.rs`).

use flexhub_chain::{steady_spin_squares, ChainSpec, Plane, Section};
use flexhub_rapier_chain::{chain_modes, LinearSettings};

#[test]
fn rapier_integrates_the_chains_own_equations() {
    let mut settings = LinearSettings::default();
    settings.dt = 1e-4;
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for &(eta, alpha, mu) in &[(0.0, 0.0, 0.0), (10.0, 0.5, 0.5), (100.0, 10.0, 1.0)] {
            let spec = ChainSpec::nondimensional(plane, 8, alpha, mu).unwrap().with_section(Section::Line);
            let lambda = steady_spin_squares(&spec, eta).unwrap();
            let m = chain_modes(&spec, eta, 2, &settings).expect("modes identified");
            for (k, mode) in m.modes.iter().enumerate() {
                let own = lambda[k].sqrt();
                let bound = 5.0 / 24.0 * (own * settings.dt).powi(2) + 4e-5;
                let rel = mode.omega / own - 1.0;
                eprintln!(
                    "{plane:?} eta {eta} alpha {alpha} mu {mu} mode {}: {rel:e} (bound {bound:e})",
                    k + 1
                );
                assert!(
                    rel.abs() <= bound,
                    "{plane:?} eta {eta} alpha {alpha} mu {mu} mode {}: rapier {} vs own {own} ({rel:e} > {bound:e})",
                    k + 1,
                    mode.omega
                );
            }
        }
    }
}
