//! Invariant: no public entry point of the beam crate panics, loops
//! without bound or returns NaN, whatever numbers it is fed. Every input
//! (builder parameters, `ModalBasis::new`, `FlexBeam::from_basis`,
//! `set_state`, the base motion of `step`/`step_with`, `modal_eigen`,
//! scene text, `spinup`) is drawn from adversarial values (NaN, +-inf,
//! +-0, subnormals, +-1e300, f64::MAX) mixed with sensible ones; each call
//! either returns a typed error naming the bad parameter, or succeeds with
//! finite outputs. A failed step leaves the state as it was. Seeded
//! proptest, bounded case counts (CI-sized).

use flexhub_beam::ParamError;
use flexhub_beam::{
    modal_eigen, spinup, BaseMotion, Basis, BeamError, BeamParameters, FlexBeam, FlexBeamBuilder, Integrator,
    ModalBasis, ModalRequest, Model, Plane, Scene, SceneBeam, SceneError, SceneSpinup,
};
use flexhub_test_support::{config, mixed, toml_literal};
use nalgebra::{DVector, Vector3};
use proptest::prelude::*;

/// The error is one of the crate's typed refusals (never an `Io` or `Scene`
/// error for a non-file call).
fn typed(e: &BeamError) -> bool {
    matches!(
        e,
        BeamError::InvalidParameter(_)
            | BeamError::InvalidCount { .. }
            | BeamError::Singular { .. }
            | BeamError::StateOverflow { .. }
            | BeamError::Exact(_)
            | BeamError::LinearDivergence { .. }
    )
}

/// A parameter error names one of `names` and carries the offending value.
fn names_one_of(e: &BeamError, names: &[&str]) -> bool {
    match e {
        BeamError::InvalidParameter(ParamError { name, .. }) | BeamError::InvalidCount { name, .. } => {
            names.contains(name)
        }
        _ => true,
    }
}

fn finite_beam(beam: &FlexBeam) -> bool {
    let s = beam.state();
    let r = beam.reaction();
    s.q.iter().chain(s.v.iter()).chain(s.a.iter()).all(|x| x.is_finite())
        && beam.tip_deflection().iter().all(|x| x.is_finite())
        && r.force.iter().chain(r.torque.iter()).all(|x| x.is_finite())
}

fn motion() -> impl Strategy<Value = BaseMotion> {
    let v =
        || (mixed(-5.0..5.0), mixed(-5.0..5.0), mixed(-5.0..5.0)).prop_map(|(a, b, c)| Vector3::new(a, b, c));
    (v(), v(), v(), v()).prop_map(|(w, wd, a, g)| BaseMotion {
        angular_velocity: w,
        angular_acceleration: wd,
        linear_acceleration: a,
        gravity: g,
    })
}

fn kane(modes: usize) -> FlexBeamBuilder {
    FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(modes)
}

proptest! {
    #![proptest_config(config(96, 81))]

    #[test]
    fn builder_is_an_error_naming_the_parameter_or_a_finite_beam(
        length in mixed(0.1..50.0), rho_a in mixed(0.01..50.0), ei in mixed(1.0..1e6),
        ei_out in mixed(1.0..1e6), tip in mixed(0.0..20.0), hub in mixed(0.0..20.0),
        omega_design in mixed(0.0..10.0), rotating in any::<bool>(), n in 0usize..6,
        rho_inf in mixed(0.0..1.0), game in any::<bool>(),
    ) {
        let mut b = FlexBeamBuilder::new(length, rho_a, ei)
            .ei_out(ei_out).tip_mass(tip).hub_radius(hub).modes(n);
        if rotating { b = b.rotating_basis_at(omega_design); }
        if game { b = b.integrator(Integrator::GeneralizedAlpha { rho_inf }); }
        match b.build() {
            Err(e) => {
                prop_assert!(typed(&e), "{:?}", e);
                let names = ["length", "rho_a", "ei", "ei_out", "tip_mass", "hub_radius", "modes",
                    "omega_design", "design_eta", "rho_inf", "alpha", "mu", "eta"];
                prop_assert!(names_one_of(&e, &names), "{:?}", e);
            }
            Ok(mut beam) => {
                prop_assert!(finite_beam(&beam));
                let w = 0.5 * (ei / (rho_a * length.powi(4))).sqrt();
                match beam.step(1.0 / 60.0, &BaseMotion::spin_z(w, 0.3 * w)) {
                    Ok(()) => prop_assert!(finite_beam(&beam)),
                    Err(e) => prop_assert!(typed(&e), "{:?}", e),
                }
            }
        }
    }

    #[test]
    fn from_basis_validates_what_the_builder_validates(
        length in mixed(0.1..50.0), rho_a in mixed(0.01..50.0), ei in mixed(1.0..1e6),
        ei_out in mixed(1.0..1e6), tip_mass in mixed(0.0..20.0), hub_radius in mixed(0.0..20.0),
        alpha in mixed(0.0..5.0), mu in mixed(0.0..5.0), n in 0usize..5,
    ) {
        let basis = match ModalBasis::new(Basis::Static, n, alpha, mu) {
            Err(e) => {
                prop_assert!(names_one_of(&e, &["modes", "alpha", "mu", "design_eta"]), "{:?}", e);
                return Ok(());
            }
            Ok(b) => b,
        };
        let p = BeamParameters { length, rho_a, ei, ei_out, tip_mass, hub_radius };
        match FlexBeam::from_basis(p, &basis, Model::Stiffened, Integrator::ImplicitMidpoint) {
            Err(e) => prop_assert!(typed(&e), "{:?}", e),
            Ok(beam) => {
                prop_assert!(p.validate().is_ok());
                prop_assert!(finite_beam(&beam));
            }
        }
    }

    #[test]
    fn any_base_motion_steps_to_a_finite_state_or_is_refused_untouched(
        m in motion(), dt in mixed(1e-6..0.1), linear in any::<bool>(), game in any::<bool>(),
        with in any::<bool>(), q0 in -0.1f64..0.1,
    ) {
        let model = if linear { Model::Linear } else { Model::Stiffened };
        let integrator = if game { Integrator::game() } else { Integrator::ImplicitMidpoint };
        let mut beam = kane(3).model(model).integrator(integrator).build().unwrap();
        let mut q = DVector::zeros(6);
        q[0] = q0;
        beam.set_state(0.0, q, DVector::zeros(6), &BaseMotion::default()).unwrap();
        let before = beam.state().clone();
        let result = if with { beam.step_with(dt, |_| m) } else { beam.step(dt, &m) };
        match result {
            Ok(()) => prop_assert!(finite_beam(&beam)),
            Err(e) => {
                prop_assert!(typed(&e), "{:?}", e);
                let names = ["dt", "angular_velocity", "angular_acceleration", "linear_acceleration", "gravity"];
                prop_assert!(names_one_of(&e, &names), "{:?}", e);
                prop_assert_eq!(beam.state(), &before, "a refused step changed the state");
                prop_assert!(finite_beam(&beam));
            }
        }
        prop_assert!(beam.jacobi_energy(&BaseMotion::default()).is_finite());
    }

    #[test]
    fn set_state_rejects_non_finite_entries_and_times(
        x in mixed(-1.0..1.0), t in mixed(0.0..10.0), len in 0usize..9,
    ) {
        let mut beam = kane(3).build().unwrap();
        let mut q = DVector::zeros(len);
        if len > 0 { q[len - 1] = x; }
        match beam.set_state(t, q, DVector::zeros(len), &BaseMotion::default()) {
            Ok(()) => prop_assert!(len == 6 && x.is_finite() && t.is_finite()),
            Err(e) => prop_assert!(names_one_of(&e, &["q", "v", "time"]), "{:?}", e),
        }
        prop_assert!(finite_beam(&beam));
        // State vectors of absurd magnitude are accepted but never give NaN:
        // the next step refuses with an overflow error instead.
        if len == 6 && x.is_finite() && t.is_finite() {
            match beam.step(1e-3, &BaseMotion::spin_z(1.0, 0.0)) {
                Ok(()) => prop_assert!(finite_beam(&beam)),
                Err(e) => prop_assert!(matches!(e, BeamError::StateOverflow { .. }), "{:?}", e),
            }
        }
    }

    #[test]
    fn modal_eigen_is_typed_or_finite(
        eta in mixed(0.0..100.0), alpha in mixed(0.0..10.0), mu in mixed(0.0..100.0),
        n in 0usize..6, modes in 0usize..7, linear in any::<bool>(),
    ) {
        let mut r = ModalRequest::new(Plane::InPlane, eta);
        r.alpha = alpha;
        r.mu = mu;
        r.n = n;
        r.modes = modes;
        r.model = if linear { Model::Linear } else { Model::Stiffened };
        match modal_eigen(&r) {
            Ok(e) => prop_assert!(e.iter().all(|m| m.omega.is_finite() && m.sigma.is_finite())),
            Err(e) => {
                prop_assert!(typed(&e), "{:?}", e);
                prop_assert!(names_one_of(&e, &["eta", "alpha", "mu", "modes", "tip_mass", "hub_radius"]), "{:?}", e);
            }
        }
    }
}

proptest! {
    #![proptest_config(config(128, 82))]

    #[test]
    fn scene_values_are_checked_by_field(
        vals in proptest::collection::vec(toml_literal(0.01..100.0), 9),
    ) {
        let keys = ["length", "rho_a", "ei", "ei_out", "tip_mass", "hub_radius", "omega_s", "t_s", "t_end"];
        let mut text = String::from("[beam]\n");
        for (i, (k, v)) in keys.iter().zip(&vals).enumerate() {
            if i == 6 { text.push_str("[spinup]\n"); }
            text.push_str(&format!("{k} = {v}\n"));
        }
        match Scene::from_toml_str(&text) {
            Ok(s) => {
                let b = s.beam;
                prop_assert!([b.length, b.rho_a, b.ei, b.ei_out].iter().all(|v| v.is_finite() && *v > 0.0));
                prop_assert!([b.tip_mass, b.hub_radius].iter().all(|v| v.is_finite() && *v >= 0.0));
                prop_assert!(s.spinup.omega_s.is_finite() && s.spinup.t_s > 0.0 && s.spinup.t_end >= 0.0);
            }
            Err(BeamError::Scene(SceneError::Invalid { line, field, .. })) => {
                // The first bad value is reported on its own line, by its dotted name.
                prop_assert!(line >= 2, "line {} for\n{}", line, text);
                let field = field.unwrap_or_default();
                prop_assert!(keys.iter().any(|k| field.ends_with(k)), "field {:?} for\n{}", field, text);
            }
            Err(e) => prop_assert!(false, "unexpected {:?}", e),
        }
    }

    #[test]
    fn spinup_of_a_hand_made_scene_is_typed_or_finite(
        omega_s in mixed(0.0..8.0), t_s in mixed(0.5..20.0), dt in mixed(1e-3..0.05),
        t_end in mixed(0.0..0.3), modes in 0usize..4, linear in any::<bool>(),
    ) {
        // Scene fields are public: a hand-made scene bypasses the parser.
        let scene = Scene {
            beam: SceneBeam { length: 10.0, rho_a: 1.2, ei: 14000.0, ei_out: 14000.0, tip_mass: 0.0, hub_radius: 0.0 },
            spinup: SceneSpinup { omega_s, t_s, t_end, gravity: [0.0; 3] },
        };
        let model = if linear { Model::Linear } else { Model::Stiffened };
        match spinup(&scene, model, dt, t_end, modes) {
            Ok(rows) => prop_assert!(rows.iter().all(|r| r.t.is_finite() && r.tip_inplane.is_finite() && r.tip_axial.is_finite())),
            Err(e) => {
                prop_assert!(typed(&e), "{:?}", e);
                prop_assert!(names_one_of(&e, &["dt", "t_end", "omega_s", "t_s", "modes"]), "{:?}", e);
            }
        }
    }
}

#[test]
fn absurdly_long_spinups_are_refused_not_run() {
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).unwrap();
    for (dt, t_end, name) in
        [(1e-300, 1.0, "dt"), (5e-324, 1.0, "dt"), (0.01, 1e300, "t_end"), (0.01, 1e12, "t_end")]
    {
        match spinup(&scene, Model::Stiffened, dt, t_end, 2) {
            Err(BeamError::InvalidParameter(ParamError { name: got, .. })) => {
                assert_eq!(got, name, "dt {dt} t_end {t_end}")
            }
            other => panic!("dt {dt} t_end {t_end}: {other:?}"),
        }
    }
}

#[test]
fn a_step_that_overflows_leaves_the_state_as_it_was() {
    // A Linear beam opted into divergence, far past it: the state grows
    // until f64 overflows; the failing step is refused and rolled back.
    // At Omega = 10 rad/s (omega_1 = 3.8 rad/s) the midpoint rule
    // amplifies the diverging mode by (1 + lambda h/2)/(1 - lambda h/2),
    // about 3 per step of 0.1 s: f64 overflows within ~700 steps.
    let omega = 10.0;
    let mut beam = kane(2).model(Model::Linear).allow_divergence(true).build().unwrap();
    let m = BaseMotion::spin_z(omega, 0.0);
    let mut q = DVector::zeros(4);
    q[0] = 1e-3;
    beam.set_state(0.0, q, DVector::zeros(4), &m).unwrap();
    let mut refused = None;
    for k in 0..10_000 {
        let before = beam.state().clone();
        if let Err(e) = beam.step(0.1, &m) {
            assert!(matches!(e, BeamError::StateOverflow { time } if time == before.time), "{e:?}");
            assert_eq!(beam.state(), &before);
            refused = Some(k);
            break;
        }
        assert!(finite_beam(&beam));
    }
    assert!(refused.is_some(), "the overflow was never reported");
}
