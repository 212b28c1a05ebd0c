//! Invariant: the advisor's decisions follow the physics -- a beam that
//! hardly spins needs no stiffening (the Linear model's error is the
//! missing `eta^2` stiffening, seed eq. 8); past the first frequency the
//! Linear in-plane model diverges (seed section 1: `omega_1(0)^2 - Omega^2 < 0`),
//! so it is never picked, and if it is the only model allowed the advisor
//! refuses; a tolerance no model reaches is refused with the best attempt.

use flexhub_advisor::{advise, AdviceError, AdviceRequest, AdviceScene, Allowed, Choice, PlaneSet, Quantity};
use flexhub_beam::{BaseMotion, Basis, Model, Plane};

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
    r.allowed = Allowed { linear: true, ..Allowed::none() };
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
    assert!(a.dynamic_modes(Plane::InPlane).contains(&1));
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

/// The Kane spin-up (models/kane.toml: 0 -> 6 rad/s in 15 s) as a tip scene.
fn kane() -> AdviceScene {
    AdviceScene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).unwrap()
}

#[test]
fn below_the_stiffened_floor_the_ladder_climbs_to_second_order() {
    // Stiffened drops terms whose quasi-static effect on the Kane tip is
    // ~9e-5 of the length (predicted; the reference-measured peak gap is
    // 6.2e-5): a 1e-5 tolerance needs SecondOrder, 1e-3 does not.
    let s = kane();
    let a = advise(&s, &AdviceRequest::new(Quantity::TipDeflection, 1e-5)).unwrap();
    assert_eq!(a.choice.model(), Some(Model::SecondOrder), "{a}");
    let stiffened: Vec<_> =
        a.candidates.iter().filter(|c| c.choice.model() == Some(Model::Stiffened)).collect();
    assert!(!stiffened.is_empty());
    for c in &stiffened {
        assert!(c.predicted_error > 1e-5 && c.model_floor > 1e-5, "{}: {c:?}", c.choice);
    }
    // The floor of SecondOrder is the next order: (delta/l)^2 ~ 4e-3 of Stiffened's.
    let floor = |m| a.candidates.iter().find(|c| c.choice.model() == Some(m)).unwrap().model_floor;
    let ratio = floor(Model::SecondOrder) / floor(Model::Stiffened);
    assert!((1e-3..1e-2).contains(&ratio), "floor ratio {ratio}");
    assert!(
        a.reference_cost_ns > a.predicted_cost_ns
            && a.reasons.iter().any(|r| r.contains("not offered for real time"))
    );
    let beam = a.build_beam().unwrap().unwrap();
    assert_eq!(beam.model(), Model::SecondOrder);
    // Without SecondOrder the tolerance is refused, the floor named.
    let mut r = AdviceRequest::new(Quantity::TipDeflection, 1e-5);
    r.allowed.second_order = false;
    match advise(&s, &r) {
        Err(AdviceError::NoModelMeetsTolerance { reason, .. }) => {
            assert!(reason.contains("model (dropped terms)"), "{reason}")
        }
        other => panic!("expected NoModelMeetsTolerance, got {other:?}"),
    }
    let a = advise(&s, &AdviceRequest::new(Quantity::TipDeflection, 1e-3)).unwrap();
    assert_ne!(a.choice.model(), Some(Model::SecondOrder), "{a}");
}

#[test]
fn the_stiffened_floor_grows_like_the_deflection_cubed() {
    // (F1) starts at second order in the load: e_S ~ (delta/l)^3. Doubling
    // a small Euler load (a stiff beam, delta/l ~ 1e-3) multiplies it by
    // 2^3 = 8, up to the next order's relative (delta/l)^2 ~ 1e-5; and
    // SecondOrder's (F2) by 2^5 = 32.
    let floors = |acc: f64| {
        let s = AdviceScene::from_toml_str(&format!(
            "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 1400000.0\n\
             [motion]\nmax_spin_rate = 6.0\nmax_angular_acceleration = {acc}\n"
        ))
        .unwrap();
        let a = advise(&s, &AdviceRequest::new(Quantity::TipDeflection, 0.5)).unwrap();
        let floor = |m| a.candidates.iter().find(|c| c.choice.model() == Some(m)).unwrap().model_floor;
        (floor(Model::Stiffened), floor(Model::SecondOrder))
    };
    let (s1, t1) = floors(0.8);
    let (s2, t2) = floors(1.6);
    assert!(s1 > 0.0 && t1 > 0.0);
    assert!((s2 / s1 / 8.0 - 1.0).abs() < 1e-2, "Stiffened floor ratio {}", s2 / s1);
    assert!((t2 / t1 / 32.0 - 1.0).abs() < 1e-2, "SecondOrder floor ratio {}", t2 / t1);
}

#[test]
fn second_order_is_not_offered_to_generalized_alpha_hosts() {
    let mut s = kane();
    s.host.integrator = flexhub_beam::Integrator::game();
    let mut r = AdviceRequest::new(Quantity::TipDeflection, 1e-3);
    r.allowed.enriched_basis = false;
    let a = advise(&s, &r).unwrap();
    assert!(a.candidates.iter().all(|c| c.choice.model() != Some(Model::SecondOrder)));
    assert!(a.candidates.iter().all(|c| c.choice.basis() != Some(Basis::Enriched)));
    assert!(a.reasons.iter().any(|l| l.contains("midpoint rule only")));
}

#[test]
fn the_enriched_basis_is_predicted_on_its_own_basis_per_n() {
    // eta = 10, mu = 1: the enriched basis converges where the static one
    // does not (issue 16 item 3: n = 8 within 1e-5; static 1.8e-3). Each
    // n's prediction is the beam built for that n (not a truncation of the
    // 8-function one): checked against its own eigenvalues and flexhub-exact.
    let t = (1.2e4_f64 / 14000.0).sqrt();
    let omega = 10.0 / t;
    let s = AdviceScene::from_toml_str(&format!(
        "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 14000.0\ntip_mass = 12.0\n\
         [motion]\nmin_spin_rate = {omega}\nmax_spin_rate = {omega}\nmax_angular_acceleration = 0.0\n"
    ))
    .unwrap();
    let mut r = AdviceRequest::new(Quantity::Frequency, 1e-3);
    r.planes = PlaneSet::InPlane;
    r.allowed.rotating_basis = false;
    let a = advise(&s, &r).unwrap();
    let find = |basis, n| {
        a.candidates
            .iter()
            .find(|c| c.choice == Choice::Stiffened { n, basis })
            .unwrap_or_else(|| panic!("{basis:?} {n}"))
    };
    assert!(find(Basis::Enriched, 8).modal_error.abs() < 1e-5, "{:?}", find(Basis::Enriched, 8));
    assert!(find(Basis::Static, 8).modal_error.abs() > 1e-3);
    let problem = flexhub_exact::Problem::new(Plane::InPlane, omega * t, 0.0, 1.0).unwrap();
    let exact = flexhub_exact::frequencies(&problem, 1).unwrap().omega[0] / t;
    for n in [2, 4, 6] {
        let c = find(Basis::Enriched, n);
        let beam = flexhub_advisor::builder_for(&c.choice, &s.beam, &s.host).unwrap().build().unwrap();
        let sv = beam.plane_eigenvalues(Plane::InPlane, &BaseMotion::spin_z(omega, 0.0)).unwrap();
        let own = sv[0].sqrt() / exact - 1.0;
        // Same computation, same numbers: to round-off of the eigen-solve.
        assert!((c.modal_error - own).abs() <= 1e-9, "n = {n}: {} vs {own}", c.modal_error);
    }
}

/// Peak tip \[m\] of `setting` at `omega_s` in the committed report's Kane hierarchy.
fn hierarchy_peak(omega_s: f64, setting: &str) -> f64 {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../comparisons/report/hierarchy_kane.csv");
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .find(|f| (f[0].parse::<f64>().unwrap() - omega_s).abs() < 1e-9 && f[2] == setting)
        .unwrap_or_else(|| panic!("{setting} at {omega_s}"))[4]
        .parse()
        .unwrap()
}

#[test]
fn the_floors_bound_and_estimate_the_kane_hierarchy() {
    // The report's Kane spin-ups (T_s = 15 s) against the converged
    // reference: Stiffened's measured floor (n = 12, converged in n) is
    // below the predicted quasi-static floor (F1 evaluates the envelope's
    // largest Euler load at every spin, the spin-up applies it at one, so
    // F1 is an upper estimate; measured 1.2, 1.4, 2.2 times the truth at
    // 4, 6, 10 rad/s: the envelope's deflection at rest over the spin-up's
    // peak is 1.05, 1.10, 1.22 there, and the floor grows like its cube).
    // The upper limit 4 only checks that it stays an estimate of the
    // floor's size (a factor 4 in a cubic floor is 1.6 in deflection).
    // SecondOrder's measured (n = 12) is at most (F2): since the model keeps
    // the exact inextensible kinematics (session 12), (F2), the sixth order
    // of the truncation it made before, is an upper estimate of its floor
    // (floor.rs; measured 1.5, 3.9 and 14 times at 4, 6, 10 rad/s: the
    // advisor is then conservative for SecondOrder, never optimistic).
    for omega_s in [4.0, 6.0, 10.0] {
        let s = AdviceScene::from_toml_str(&format!(
            "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 14000.0\n\
             [motion]\nmax_spin_rate = {omega_s}\nmax_angular_acceleration = {}\nbandwidth = {}\n",
            2.0 * omega_s / 15.0,
            2.0 * std::f64::consts::PI / 15.0
        ))
        .unwrap();
        let a = advise(&s, &AdviceRequest::new(Quantity::TipDeflection, 0.5)).unwrap();
        let floor = |m| a.candidates.iter().find(|c| c.choice.model() == Some(m)).unwrap().model_floor;
        let truth = hierarchy_peak(omega_s, "reference N=64");
        let stiffened = (hierarchy_peak(omega_s, "Stiffened static n=12") - truth).abs() / 10.0;
        let second = (hierarchy_peak(omega_s, "SecondOrder static n=12") - truth).abs() / 10.0;
        let (rs, r2) = (floor(Model::Stiffened) / stiffened, floor(Model::SecondOrder) / second);
        println!("Omega_s {omega_s}: Stiffened floor {:.3e} vs {stiffened:.3e} ({rs:.2}), SecondOrder {:.3e} vs {second:.3e} ({r2:.2})", floor(Model::Stiffened), floor(Model::SecondOrder));
        assert!((1.0..=4.0).contains(&rs), "Omega_s {omega_s}: Stiffened predicted/measured {rs}");
        assert!(r2 >= 1.0, "Omega_s {omega_s}: SecondOrder predicted/measured {r2}");
    }
}

#[test]
fn a_scene_may_restrict_the_ladder_to_second_order_on_the_static_basis() {
    let s = AdviceScene::from_toml_str(
        "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 14000.0\n[spinup]\nomega_s = 6.0\nt_s = 15.0\nt_end = 20.0\n\
         [accuracy]\nquantity = \"tip\"\ntolerance = 1e-3\nmodels = [\"second-order\"]\nenriched_basis = false\n",
    )
    .unwrap();
    let r = s.request(None, None).unwrap();
    assert_eq!(r.allowed, Allowed { second_order: true, rotating_basis: true, ..Allowed::none() });
    let a = advise(&s, &r).unwrap();
    assert!(matches!(a.choice, Choice::SecondOrder { basis: Basis::Static, .. }), "{a}");
    assert!(a
        .candidates
        .iter()
        .all(|c| matches!(c.choice, Choice::SecondOrder { basis: Basis::Static, .. })));
}

#[test]
fn the_drooping_blade_released_straight_is_refused_its_steady_droop_needs_second_order_tight() {
    // models/drooping_blade.toml: the Kane spin-up under 1 g along the spin
    // axis, released straight: a step load whose transient (up to twice the
    // static droop) the advisor does not predict. Measured by a new user
    // against the reference (session 12): its picks at 1e-2 to 2e-4 missed
    // by 3-12 times. Refused, located at the gravity.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/drooping_blade.toml");
    let text = std::fs::read_to_string(path).unwrap();
    match AdviceScene::from_toml_str(&text) {
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.contains("spinup.gravity") && msg.contains("[motion] gravity"), "{msg}");
            assert!(msg.contains("line 20"), "located at the gravity's line: {msg}");
        }
        Ok(s) => panic!("the released blade was advised: {s:?}"),
    }
    // In the plane of rotation: refused whatever [motion] says.
    let inplane = text.replace("gravity = [0.0, 0.0, -9.81]", "gravity = [0.0, -9.81, 0.0]")
        + "\n[motion]\nmax_spin_rate = 6.0\nmax_angular_acceleration = 0.8\ngravity = 9.81\n";
    let e = AdviceScene::from_toml_str(&inplane).unwrap_err().to_string();
    assert!(e.contains("plane of rotation"), "{e}");
    // The steady droop stated as the envelope (`[motion] gravity`): a static
    // droop of ~10 % of the length; Stiffened's floor there is ~3e-3 of the
    // length, so a tight tip tolerance needs the second-order model.
    let steady =
        text.clone() + "\n[motion]\nmax_spin_rate = 6.0\nmax_angular_acceleration = 0.8\ngravity = 9.81\n";
    let s = AdviceScene::from_toml_str(&steady).unwrap();
    assert!((s.motion.gravity - 9.81).abs() < 1e-12, "{}", s.motion.gravity);
    let a = advise(&s, &AdviceRequest::new(Quantity::TipDeflection, 2e-4)).unwrap();
    assert_eq!(a.choice.model(), Some(Model::SecondOrder), "{a}");
    let floor = a.candidates.iter().find(|c| c.choice.model() == Some(Model::Stiffened)).unwrap().model_floor;
    assert!(floor > 1e-3, "Stiffened floor {floor}");
}
