//! Free vibration through the hook at constant spin: the frequencies
//! estimated from the simulated response of a beam on a spinning
//! kinematic hub equal the beam model's eigenvalues, and show the
//! stiffening (omega_1 at eta = 10 above omega_1 at eta = 0).
//!
//! At constant spin the hooked beam is a linear time-invariant system
//! integrated by the implicit midpoint rule, whose dispersion the
//! estimator inverts exactly; what is left is the zero-crossing
//! interpolation error of a sampled sinusoid at 64 samples per period,
//! `(omega h)^3 / 24` per crossing at most (`2 pi / 64`: 4e-5 of a period),
//! averaged over 64 crossings spanning 32 periods: below 4e-5 / 32 ~ 1.2e-6
//! relative; we allow 2e-6.
use flexhub_beam::{FlexBeamBuilder, Plane};
use flexhub_comparisons::families::hooked::experiments::hook_frequencies;

#[test]
fn hooked_free_vibration_recovers_the_modal_frequencies() {
    let builder = FlexBeamBuilder::new(1.0, 1.0, 1.0).modes(6);
    let mut first = Vec::new();
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for eta in [0.0, 5.0, 10.0] {
            let f = hook_frequencies(builder, plane, eta, 3).unwrap();
            for (k, (w, m)) in f.omega.iter().zip(&f.model_omega).enumerate() {
                let rel = (w - m).abs() / m;
                println!("{plane:?} eta {eta:>4}: mode {} omega {w:.7} (model {m:.7}, rel {rel:.1e})", k + 1);
                assert!(rel <= 2e-6, "{plane:?} eta {eta} mode {}: {rel:e}", k + 1);
            }
            first.push((plane, eta, f.omega[0]));
        }
    }
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let w = |e: f64| first.iter().find(|(p, eta, _)| *p == plane && *eta == e).unwrap().2;
        assert!(w(10.0) > w(0.0), "{plane:?}: no stiffening");
    }
}
