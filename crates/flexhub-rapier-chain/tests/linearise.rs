//! Invariant: the linearised step map's frequencies are a property of the
//! chain, not of the linearisation: changing the perturbation (`1e-3` to
//! `3e-3` rad) or the span (mode 1 turning 0.5 or 1 rad) moves no
//! identified frequency by more than `2e-5` (relative), on the case where
//! f32 round-off is worst (N = 20 in-plane, `alpha = mu = 1`, `eta = 10`:
//! hub-frame round-off lines at multiples of `2 eta`, one 1.5 % above mode
//! 2, which biased the old free-vibration fit by `2.2e-3`). The error model
//! (`linearise`'s docs): f32 round-off enters the map as `~1 / eps`
//! (measured: at `eps = 1e-4` mode 2 moved by `4e-4` between spans), the
//! cubic terms as `eps^2` (`-0.3 eps^2` on this mode 2); `1e-3..3e-3` sits
//! between the two. The cross-engine tests allow twice this (`4e-5`). Each mode's MAC against
//! the exact shape stays above 0.99.

use flexhub_chain::{ChainSpec, Plane, Section};
use flexhub_rapier_chain::{chain_modes, LinearSettings};

#[test]
fn frequencies_do_not_depend_on_the_linearisation() {
    let spec = ChainSpec::nondimensional(Plane::InPlane, 20, 1.0, 1.0).unwrap().with_section(Section::Line);
    let mut runs = Vec::new();
    for perturbation in [1e-3, 3e-3] {
        for phase in [0.5, 1.0] {
            let mut s = LinearSettings::default();
            s.perturbation = perturbation;
            s.phase = phase;
            let m = chain_modes(&spec, 10.0, 2, &s).expect("modes identified");
            eprintln!("eps {perturbation:e} phase {phase}: {:?}", m.modes);
            assert!(m.modes.iter().all(|m| m.mac > 0.99), "{m:?}");
            runs.push(m.modes);
        }
    }
    for k in 0..2 {
        let w: Vec<f64> = runs.iter().map(|r| r[k].omega).collect();
        let (lo, hi) = w.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        eprintln!("mode {}: spread {:.2e}", k + 1, hi / lo - 1.0);
        assert!(hi / lo - 1.0 <= 2e-5, "mode {}: {w:?}", k + 1);
    }
}
