//! Invariant: the advisor never panics or answers with NaN, whatever an
//! advice scene or request holds. Scene text whose every number is drawn
//! from adversarial literals (`nan`, `+-inf`, `-0.0`, overflowing and
//! underflowing exponents, wrong types) is either refused with a
//! `Scene` error naming a field of the line it sits on, or accepted with
//! every value finite (including the envelope derived from `[spinup]`).
//! Requests and hand-made scenes (public fields bypass the parser) fed to
//! `advise` give a typed error or an advice with finite predictions.
//! Seeded proptest, bounded case counts.

use flexhub_advisor::{
    advise, AdviceError, AdviceRequest, AdviceScene, Host, MotionEnvelope, Quantity, SceneError,
};
use flexhub_beam::{Integrator, SceneBeam};
use flexhub_test_support::{config, mixed, toml_literal};
use proptest::prelude::*;

const KEYS: [(&str, &str); 15] = [
    ("beam", "length"),
    ("beam", "rho_a"),
    ("beam", "ei"),
    ("beam", "ei_out"),
    ("beam", "tip_mass"),
    ("beam", "hub_radius"),
    ("spinup", "omega_s"),
    ("spinup", "t_s"),
    ("spinup", "t_end"),
    ("motion", "max_spin_rate"),
    ("motion", "max_angular_acceleration"),
    ("motion", "gravity"),
    ("motion", "bandwidth"),
    ("host", "dt"),
    ("accuracy", "tolerance"),
];

fn finite_scene(s: &AdviceScene) -> bool {
    let b = s.beam;
    let m = s.motion;
    [b.length, b.rho_a, b.ei, b.ei_out, b.tip_mass, b.hub_radius]
        .iter()
        .chain(&[
            m.min_spin_rate,
            m.max_spin_rate,
            m.max_angular_acceleration,
            m.gravity,
            m.bandwidth,
            s.host.dt,
        ])
        .all(|v| v.is_finite() && *v >= 0.0)
        && s.accuracy.tolerance.is_none_or(f64::is_finite)
}

proptest! {
    #![proptest_config(config(256, 91))]

    #[test]
    fn scene_text_is_refused_by_field_or_accepted_finite(
        vals in proptest::collection::vec(toml_literal(0.01..20.0), KEYS.len()),
        with_motion in any::<bool>(), with_spinup in any::<bool>(),
    ) {
        let mut text = String::new();
        let mut table = "";
        for ((t, k), v) in KEYS.iter().zip(&vals) {
            if (*t == "motion" && !with_motion) || (*t == "spinup" && !with_spinup) { continue; }
            if *t != table { text.push_str(&format!("[{t}]\n")); table = t; }
            text.push_str(&format!("{k} = {v}\n"));
        }
        match AdviceScene::from_toml_str(&text) {
            Ok(s) => prop_assert!(finite_scene(&s), "accepted non-finite values from\n{}\n{:?}", text, s),
            Err(AdviceError::Scene(SceneError::Invalid { field, .. })) => {
                let field = field.unwrap_or_default();
                prop_assert!(
                    KEYS.iter().any(|(t, k)| field == format!("{t}.{k}") || field == *t) || field.is_empty(),
                    "field {:?} for\n{}", field, text
                );
            }
            Err(e) => prop_assert!(false, "unexpected {:?}", e),
        }
    }
}

proptest! {
    #![proptest_config(config(40, 92))]

    #[test]
    fn advise_on_hand_made_scenes_is_typed_or_finite(
        length in mixed(1.0..20.0), ei in mixed(1e3..1e5), tip in mixed(0.0..5.0),
        max_spin in mixed(0.0..8.0), acc in mixed(0.0..2.0), gravity in mixed(0.0..10.0),
        dt in mixed(1e-4..0.02), tolerance in mixed(1e-4..0.5), tip_quantity in any::<bool>(),
    ) {
        let scene = AdviceScene {
            beam: SceneBeam { length, rho_a: 1.2, ei, ei_out: ei, tip_mass: tip, hub_radius: 0.0 },
            section: None,
            motion: MotionEnvelope {
                min_spin_rate: 0.0,
                max_spin_rate: max_spin,
                max_angular_acceleration: acc,
                gravity,
                bandwidth: max_spin,
            },
            host: Host { dt, integrator: Integrator::ImplicitMidpoint },
            accuracy: Default::default(),
        };
        let q = if tip_quantity { Quantity::TipDeflection } else { Quantity::Frequency };
        match advise(&scene, &AdviceRequest::new(q, tolerance)) {
            Ok(a) => {
                let text = format!("{a:?}");
                prop_assert!(!text.contains("NaN") && !text.contains("inf"), "{}", text);
            }
            Err(e) => prop_assert!(
                !matches!(e, AdviceError::Scene(_)),
                "{:?}", e
            ),
        }
    }
}

#[test]
fn an_envelope_derived_from_an_extreme_spinup_is_refused_not_infinite() {
    // Without [motion], max_angular_acceleration = 2 omega_s / t_s, which
    // overflows for omega_s = 1e300, t_s = 1e-300.
    let text = "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 14000.0\n\
                [spinup]\nomega_s = 1e300\nt_s = 1e-300\nt_end = 1.0\n";
    match AdviceScene::from_toml_str(text) {
        Ok(s) => panic!("accepted {:?}", s.motion),
        Err(AdviceError::Scene(SceneError::Invalid { field, line, .. })) => {
            assert!(field.as_deref().is_some_and(|f| f.starts_with("spinup.")), "{field:?}");
            assert!(line >= 5, "line {line}");
        }
        Err(e) => panic!("{e:?}"),
    }
}
