//! Invariant: the advisor's decisions follow the physics -- a beam that
//! hardly spins needs no stiffening (the Linear model's error is the
//! missing `eta^2` stiffening, seed eq. 8); past the first frequency the
//! Linear in-plane model diverges (seed section 1: `omega_1(0)^2 - Omega^2 < 0`),
//! so it is never picked, and if it is the only model allowed the advisor
//! refuses; a tolerance no model reaches is refused with the best attempt.

use flexhub_advisor::{advise, AdviceError, AdviceRequest, AdviceScene, Allowed, Choice, PlaneSet, Quantity};
use flexhub_beam::{Basis, Model};

/// kane.toml's beam (omega_1(0) = 3.7977 rad/s) with a spin envelope.
fn scene(max_spin: f64, dt: f64) -> AdviceScene {
    AdviceScene::from_toml_str(&format!(
        "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 14000.0\n\
         [motion]\nmax_spin_rate = {max_spin}\nmax_angular_acceleration = {}\n\
         [host]\ndt = {dt}\n",
        0.2 * max_spin
    ))
    .expect("valid scene")
}

#[test]
fn near_zero_spin_needs_no_stiffening() {
    for q in [Quantity::Frequency, Quantity::TipDeflection] {
        for tol in [1e-2, 1e-4] {
            let a = advise(&scene(0.005, 1e-4), &AdviceRequest::new(q, tol)).unwrap();
            assert!(matches!(a.choice, Choice::Rigid | Choice::Linear { .. }), "{q:?} {tol}: {}", a.choice);
        }
    }
}

#[test]
fn past_the_first_frequency_linear_is_never_picked_in_plane() {
    for spin in [3.8, 4.5, 6.0, 20.0] {
        for planes in [PlaneSet::InPlane, PlaneSet::Both] {
            for tol in [1e-1, 1e-3] {
                let mut r = AdviceRequest::new(Quantity::Frequency, tol);
                r.planes = planes;
                let a = advise(&scene(spin, 1e-4), &r).unwrap();
                assert_eq!(a.choice.model(), Some(Model::Stiffened), "{spin} {planes:?}: {}", a.choice);
                assert!(a.reasons.iter().any(|l| l.contains("diverges")));
            }
        }
    }
}

#[test]
fn linear_only_past_onset_is_refused() {
    let mut r = AdviceRequest::new(Quantity::Frequency, 1e-2);
    r.allowed = Allowed { rigid: false, linear: true, stiffened: false, rotating_basis: false };
    match advise(&scene(6.0, 1e-3), &r) {
        Err(AdviceError::LinearDiverges { spin_onset, spin_max, .. }) => {
            assert!((spin_onset - 3.7977).abs() < 1e-3 && spin_max == 6.0);
        }
        other => panic!("expected LinearDiverges, got {other:?}"),
    }
    // Below onset Linear alone is fine if accurate enough.
    assert!(matches!(advise(&scene(0.05, 1e-4), &r).unwrap().choice, Choice::Linear { .. }));
}

#[test]
fn unreachable_tolerance_is_refused_with_the_best_attempt() {
    // At a game step the first mode's midpoint phase error alone is (w h)^2 / 12 > 1e-5.
    match advise(&scene(6.0, 1.0 / 60.0), &AdviceRequest::new(Quantity::Frequency, 1e-5)) {
        Err(AdviceError::NoModelMeetsTolerance { best_error, reason, .. }) => {
            assert!(best_error > 1e-5);
            assert!(reason.contains("time step"), "{reason}");
        }
        other => panic!("expected NoModelMeetsTolerance, got {other:?}"),
    }
}

#[test]
fn kane_scene_gets_a_reasoned_choice_and_a_buildable_beam() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml");
    let s = AdviceScene::from_path(path).unwrap();
    assert_eq!(s.motion.max_spin_rate, 6.0);
    let r = s.request(Some(1e-3), None).unwrap();
    let a = advise(&s, &r).unwrap();
    assert!(a.predicted_error <= 1e-3 && a.predicted_cost_ns > 0.0);
    assert!(a.reasons.len() >= 5, "{a}");
    let beam = a.build_beam().unwrap().expect("not rigid");
    assert_eq!(beam.modes(), a.choice.modes());
    assert_eq!(beam.model(), Model::Stiffened);
    assert_eq!(Some(beam.basis()), a.choice.basis());
    println!("{a}");
}

#[test]
fn quasi_static_modes_are_the_fast_ones() {
    // A game step cannot resolve the higher modes of a model.
    let s = scene(2.0, 1.0 / 60.0);
    let mut r = AdviceRequest::new(Quantity::Frequency, 1e-3);
    r.allowed.rotating_basis = false;
    let a = advise(&s, &r).unwrap();
    assert_eq!(a.choice.basis(), Some(Basis::Static));
    // Mode 1 (of interest) is dynamic; a mode is quasi-static only when its
    // midpoint phase error (w h)^2 / 12 exceeds the tolerance.
    assert!(a.dynamic_modes(flexhub_beam::Plane::InPlane).contains(&1));
    for m in &a.modes {
        if m.role == flexhub_advisor::Role::QuasiStatic {
            assert!(m.index > 1 && m.omega_dt * m.omega_dt / 12.0 > 0.9e-3, "{m:?}");
        }
    }
}

#[test]
fn example_scenes_advise() {
    for (name, expect_rotating) in [("advise_game.toml", false), ("advise_turbine.toml", true)] {
        let path = format!("{}/../../models/{name}", env!("CARGO_MANIFEST_DIR"));
        let s = AdviceScene::from_path(&path).unwrap();
        let a = advise(&s, &s.request(None, None).unwrap()).unwrap();
        println!("== {name}\n{a}");
        assert!(a.predicted_error <= a.request.tolerance);
        if expect_rotating {
            assert!(matches!(a.choice.basis(), Some(Basis::Rotating { .. })), "{}", a.choice);
        }
    }
}
