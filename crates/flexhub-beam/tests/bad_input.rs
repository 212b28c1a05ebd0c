//! Invariant: every user-fed value is validated: a non-finite,
//! non-positive length, density or stiffness, a negative tip mass or hub
//! radius, zero modes, a non-positive time step or malformed scene TOML
//! yields a typed error naming the parameter (and, for scenes, the line
//! and field), never a panic; and over wide valid parameter ranges the
//! model produces finite numbers.

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

use flexhub_beam::ParamError;
use flexhub_beam::{
    modal_eigen, spinup, BaseMotion, BeamError, FlexBeamBuilder, ModalRequest, Model, Plane, Scene,
    SceneError,
};
use proptest::prelude::*;

fn name_of(e: BeamError) -> &'static str {
    match e {
        BeamError::InvalidParameter(ParamError { name, .. }) | BeamError::InvalidCount { name, .. } => name,
        other => panic!("unexpected error {other:?}"),
    }
}

#[test]
fn builder_names_the_bad_parameter() {
    let ok = || FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(2);
    for (b, name) in [
        (FlexBeamBuilder::new(f64::NAN, 1.2, 14000.0), "length"),
        (FlexBeamBuilder::new(0.0, 1.2, 14000.0), "length"),
        (FlexBeamBuilder::new(10.0, -1.0, 14000.0), "rho_a"),
        (FlexBeamBuilder::new(10.0, 1.2, f64::INFINITY), "ei"),
        (ok().ei_out(0.0), "ei_out"),
        (ok().tip_mass(-1.0), "tip_mass"),
        (ok().hub_radius(f64::NAN), "hub_radius"),
        (ok().modes(0), "modes"),
        (ok().integrator(flexhub_beam::Integrator::GeneralizedAlpha { rho_inf: 1.5 }), "rho_inf"),
    ] {
        assert_eq!(name_of(b.build().unwrap_err()), name);
    }
    let mut beam = ok().build().unwrap();
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(name_of(beam.step(dt, &BaseMotion::default()).unwrap_err()), "dt");
    }
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).unwrap();
    assert_eq!(name_of(spinup(&scene, Model::Linear, 0.0, 1.0, 2).unwrap_err()), "dt");
    assert_eq!(name_of(spinup(&scene, Model::Linear, 0.01, 1.0, 0).unwrap_err()), "modes");
    let mut r = ModalRequest::new(Plane::InPlane, -1.0);
    assert_eq!(name_of(modal_eigen(&r).unwrap_err()), "eta");
    r.eta = 1.0;
    r.modes = 5;
    assert_eq!(name_of(modal_eigen(&r).unwrap_err()), "modes");
}

/// The SecondOrder model steps with the implicit midpoint rule only:
/// generalized-alpha is refused at build and, switched to later, at the
/// step (state untouched); a step its Newton solve cannot finish is a
/// typed error with the state rolled back.
#[test]
fn second_order_refuses_what_it_cannot_step() {
    let game = flexhub_beam::Integrator::game();
    let so = || FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(3).model(Model::SecondOrder);
    assert_eq!(name_of(so().integrator(game).build().unwrap_err()), "rho_inf");
    let mut beam = so().build().unwrap();
    beam.set_integrator(game).unwrap();
    let before = beam.state().clone();
    assert_eq!(name_of(beam.step(1e-3, &BaseMotion::spin_z(1.0, 0.0)).unwrap_err()), "rho_inf");
    assert_eq!(beam.state(), &before);
    // A deflection of twice the length (slope ~ 3): no inextensible beam
    // has it, refused by name with the state untouched.
    let mut beam = so().build().unwrap();
    let mut q = nalgebra::DVector::zeros(6);
    q[0] = 20.0;
    let motion = BaseMotion::spin_z(100.0, 50.0);
    let before = beam.state().clone();
    let err = beam.set_state(0.0, q.clone(), nalgebra::DVector::zeros(6), &motion).unwrap_err();
    assert_eq!(name_of(err.clone()), "q");
    assert!(err.to_string().contains("vertical tangent"), "{err}");
    assert_eq!(beam.state(), &before);
    // A deflection of 0.6 lengths (slope ~ 0.9) at 100 rad/s, one step of
    // 1 s: far outside the model, the Newton solve diverges.
    q[0] = 6.0;
    beam.set_state(0.0, q, nalgebra::DVector::zeros(6), &motion).unwrap();
    let before = beam.state().clone();
    match beam.step(1.0, &motion).unwrap_err() {
        BeamError::NoConvergence { iterations, .. } => {
            assert_eq!(iterations, flexhub_beam::SECOND_ORDER_MAX_ITERATIONS)
        }
        BeamError::Singular { .. } => {}
        other => panic!("unexpected {other:?}"),
    }
    assert_eq!(beam.state(), &before);
    assert_eq!("second-order".parse::<Model>(), Ok(Model::SecondOrder));
    assert_eq!("nonlinear".parse::<Model>(), Ok(Model::SecondOrder));
}

const GOOD: &str =
    "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 14000.0\n\n[spinup]\nomega_s = 6.0\nt_s = 15.0\nt_end = 20.0\n";

fn scene_err(text: &str) -> (usize, Option<String>) {
    match Scene::from_toml_str(text).unwrap_err() {
        BeamError::Scene(SceneError::Invalid { line, field, .. }) => (line, field),
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn scene_gravity_is_read_and_checked_in_place() {
    let with = |g: &str| format!("{GOOD}gravity = {g}\n");
    let line = with("[0.0, 0.0, -9.81]").lines().count();
    let scene = Scene::from_toml_str(&with("[0.0, 0.0, -9.81]")).unwrap();
    assert_eq!(scene.spinup.gravity, [0.0, 0.0, -9.81]);
    assert!(scene.spinup.has_gravity() && !Scene::from_toml_str(GOOD).unwrap().spinup.has_gravity());
    // A non-finite component, and a vector of the wrong length: located.
    assert_eq!(scene_err(&with("[0.0, nan, -9.81]")), (line, Some("spinup.gravity".into())));
    assert_eq!(scene_err(&with("[0.0, -9.81]")).0, line);
}

#[test]
fn scene_errors_carry_line_and_field() {
    assert!(Scene::from_toml_str(GOOD).is_ok());
    // Negative value on line 3.
    assert_eq!(scene_err(&GOOD.replace("rho_a = 1.2", "rho_a = -1.2")), (3, Some("beam.rho_a".into())));
    // Wrong type on line 4.
    assert_eq!(scene_err(&GOOD.replace("ei = 14000.0", "ei = \"stiff\"")), (4, Some("beam.ei".into())));
    // Syntax error on line 7.
    assert_eq!(scene_err(&GOOD.replace("omega_s = 6.0", "omega_s = = 6")).0, 7);
    // Unknown field on line 2.
    let (line, field) = scene_err(&GOOD.replace("length = 10.0", "lenght = 10.0"));
    assert_eq!(line, 2);
    assert_eq!(field.as_deref(), Some("beam.lenght"));
    // Missing field.
    let (_, field) = scene_err(&GOOD.replace("t_s = 15.0\n", ""));
    assert!(field.unwrap().ends_with("t_s"));
    // Unreadable file.
    assert!(matches!(
        Scene::from_path("/nonexistent/scene.toml"),
        Err(BeamError::Scene(SceneError::Io { .. }))
    ));
}

proptest! {
    #![proptest_config(flexhub_test_support::config(48, 3))]

    #[test]
    fn any_number_fed_to_the_builder_is_an_error_or_a_finite_beam(
        length in prop_oneof![Just(f64::NAN), Just(-1.0), Just(0.0), 0.1f64..100.0],
        rho_a in prop_oneof![Just(f64::INFINITY), Just(-0.5), 0.01f64..100.0],
        ei in prop_oneof![Just(0.0), 1.0f64..1e6],
        tip in prop_oneof![Just(-1.0), 0.0f64..50.0],
        hub in 0.0f64..5.0,
        n in 0usize..5,
    ) {
        match FlexBeamBuilder::new(length, rho_a, ei).tip_mass(tip).hub_radius(hub).modes(n).build() {
            Err(e) => {
                let typed = matches!(e, BeamError::InvalidParameter(_) | BeamError::InvalidCount { .. });
                prop_assert!(typed, "unexpected error {:?}", e);
            }
            Ok(mut beam) => {
                let w = 0.5 * (ei / (rho_a * length.powi(4))).sqrt();
                beam.step(1.0 / 60.0, &BaseMotion::spin_z(w, 0.3 * w)).unwrap();
                let tip = beam.tip_deflection();
                prop_assert!(tip.iter().all(|x| x.is_finite()));
                let r = beam.reaction();
                prop_assert!(r.force.iter().chain(r.torque.iter()).all(|x| x.is_finite()));
            }
        }
    }

    #[test]
    fn modal_eigen_is_finite_over_the_parameter_range(
        eta in 0.0f64..60.0, alpha in 0.0f64..5.0, mu in 0.0f64..5.0, n in 1usize..7,
        linear in any::<bool>(), inplane in any::<bool>(),
    ) {
        let mut r = ModalRequest::new(if inplane { Plane::InPlane } else { Plane::OutOfPlane }, eta);
        r.model = if linear { Model::Linear } else { Model::Stiffened };
        r.n = n; r.modes = n; r.alpha = alpha; r.mu = mu;
        let e = modal_eigen(&r).unwrap();
        prop_assert!(e.iter().all(|m| m.omega.is_finite() && m.sigma.is_finite() && m.sigma >= 0.0));
        if !linear { prop_assert!(e.iter().all(|m| m.sigma == 0.0)); }
    }

    #[test]
    fn scene_parsing_never_panics(text in "[a-z_\\[\\]=. 0-9\"\n-]{0,120}") {
        let _ = Scene::from_toml_str(&text);
    }
}
