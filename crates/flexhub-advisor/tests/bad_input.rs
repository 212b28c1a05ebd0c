//! Invariant: a scene or request that is malformed, incomplete,
//! contradictory or out of range is refused with a typed error that names
//! the field (and, for a file, the line), never a panic or a silent default.

use flexhub_advisor::ParamError;
use flexhub_advisor::{advise, AdviceError, AdviceRequest, AdviceScene, Quantity, SceneError};
use proptest::prelude::*;

const BEAM: &str = "[beam]\nlength = 10.0\nrho_a = 1.2\nei = 14000.0\n";
const MOTION: &str = "[motion]\nmax_spin_rate = 6.0\nmax_angular_acceleration = 0.8\n";

fn field_of(text: &str) -> Option<String> {
    match AdviceScene::from_toml_str(text) {
        Err(AdviceError::Scene(SceneError::Invalid { field, .. })) => field,
        other => panic!("expected a scene error for\n{text}\ngot {other:?}"),
    }
}

#[test]
fn missing_fields_are_named() {
    assert_eq!(field_of(&format!("[beam]\nrho_a = 1.2\nei = 1.0\n{MOTION}")).as_deref(), Some("beam.length"));
    assert_eq!(field_of(BEAM).as_deref(), Some("motion"));
    assert_eq!(
        field_of(&format!("{BEAM}[motion]\nmax_angular_acceleration = 1.0\n")).as_deref(),
        Some("motion.max_spin_rate")
    );
    assert_eq!(field_of(&format!("{BEAM}{MOTION}[host]\ndtt = 0.1\n")).as_deref(), Some("host.dtt"));
}

#[test]
fn invalid_values_carry_line_and_field() {
    let text = format!("{BEAM}{MOTION}[host]\ndt = -0.01\n");
    match AdviceScene::from_toml_str(&text) {
        Err(AdviceError::Scene(SceneError::Invalid { line, field, .. })) => {
            assert_eq!(line, 9);
            assert_eq!(field.as_deref(), Some("host.dt"));
        }
        other => panic!("{other:?}"),
    }
    let accuracy = |line: &str| format!("{BEAM}{MOTION}[accuracy]\n{line}\n");
    let motion =
        |spin: &str| format!("{BEAM}[motion]\nmax_spin_rate = {spin}\nmax_angular_acceleration = 1.0\n");
    let cases = [
        (accuracy("tolerance = nan"), "accuracy.tolerance"),
        (accuracy("tolerance = 0.0"), "accuracy.tolerance"),
        (accuracy("tolerance = 2.0"), "accuracy.tolerance"),
        (accuracy("quantity = \"speed\""), "accuracy.quantity"),
        (accuracy("modes = 0"), "accuracy.modes"),
        (format!("[beam]\nlength = nan\nrho_a = 1.2\nei = 1.0\n{MOTION}"), "beam.length"),
        (motion("inf"), "motion.max_spin_rate"),
        (motion("\"fast\""), "motion.max_spin_rate"),
    ];
    for (text, field) in &cases {
        assert_eq!(field_of(text).as_deref(), Some(*field), "{text}");
    }
}

#[test]
fn contradictions_are_refused() {
    let msg = |text: String| match AdviceScene::from_toml_str(&text) {
        Err(AdviceError::Scene(SceneError::Invalid { message, field, .. })) => {
            (field.unwrap_or_default(), message)
        }
        other => panic!("{other:?}"),
    };
    let (f, m) = msg(format!(
        "{BEAM}[motion]\nmin_spin_rate = 7.0\nmax_spin_rate = 6.0\nmax_angular_acceleration = 1.0\n"
    ));
    assert_eq!(f, "motion.min_spin_rate");
    assert!(m.contains("contradictory"), "{m}");
    let (f, _) = msg(format!("{BEAM}[spinup]\nomega_s = 8.0\nt_s = 15.0\nt_end = 20.0\n{MOTION}"));
    assert_eq!(f, "spinup.omega_s");
    let (f, _) = msg(format!("{BEAM}[spinup]\nomega_s = 6.0\nt_s = 1.0\nt_end = 20.0\n{MOTION}"));
    assert_eq!(f, "motion.max_angular_acceleration");
    let (f, _) = msg(format!("{BEAM}{MOTION}[host]\nintegrator = \"midpoint\"\nrho_inf = 0.5\n"));
    assert_eq!(f, "host.rho_inf");
    let (f, _) = msg(format!("{BEAM}{MOTION}[accuracy]\nmodels = []\n"));
    assert_eq!(f, "accuracy.models");
}

#[test]
fn a_tolerance_is_required_somewhere() {
    let s = AdviceScene::from_toml_str(&format!("{BEAM}{MOTION}")).unwrap();
    assert!(
        matches!(s.request(None, None), Err(AdviceError::Scene(SceneError::Invalid { field: Some(f), .. })) if f == "accuracy.tolerance")
    );
    assert!(s.request(Some(1e-3), None).is_ok());
    let s = AdviceScene::from_toml_str(&format!(
        "{BEAM}{MOTION}[accuracy]\ntolerance = 1e-2\nquantity = \"tip\"\n"
    ))
    .unwrap();
    let r = s.request(None, None).unwrap();
    assert_eq!((r.tolerance, r.quantity), (1e-2, Quantity::TipDeflection));
    assert_eq!(s.request(Some(1e-4), Some(Quantity::Frequency)).unwrap().tolerance, 1e-4);
}

#[test]
fn missing_file_is_an_io_error() {
    assert!(matches!(
        AdviceScene::from_path("/nonexistent/scene.toml"),
        Err(AdviceError::Scene(SceneError::Io { .. }))
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn bad_tolerances_are_typed_errors(t in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(0.0), -1e3..0.0f64, 1.0..1e3f64]) {
        let s = AdviceScene::from_toml_str(&format!("{BEAM}{MOTION}")).unwrap();
        let r = AdviceRequest::new(Quantity::Frequency, t);
        let refused = matches!(advise(&s, &r), Err(AdviceError::InvalidParameter(ParamError { name: "tolerance", .. })));
        prop_assert!(refused);
        let refused = matches!(s.request(Some(t), None), Err(AdviceError::InvalidParameter(ParamError { name: "tolerance", .. })));
        prop_assert!(refused);
    }
}
