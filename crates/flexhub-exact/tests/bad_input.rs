//! Invalid questions get typed errors, never a panic or a silent answer:
//! the model is only validated for eta in [0, 1000], alpha in [0, 10],
//! mu in [0, 100] and modes 1..=10, and NaN, infinities and negative
//! values have no physical meaning (eta is a rotation rate magnitude,
//! alpha a length ratio, mu a mass ratio). Exact checks, no tolerance.

// Index loops mirror the mode-by-mode formulas they check.
#![allow(clippy::needless_range_loop)]

use flexhub_exact::{
    frequencies, mac, mode_shape, ExactError, ParamError, Plane, Problem, MAX_ALPHA, MAX_ETA, MAX_MODES,
    MAX_MU,
};

fn bad_values(max: f64) -> Vec<f64> {
    vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1e-300, -1.0, max * (1.0 + 1e-15), max + 1.0, 1e300]
}

fn assert_names(result: Result<Problem, ExactError>, want: &str, value: f64) {
    match result {
        Err(ExactError::InvalidParameter(ParamError { name, value: got, .. })) => {
            assert_eq!(name, want, "value {value}");
            assert!(got.to_bits() == value.to_bits() || (got.is_nan() && value.is_nan()));
        }
        other => panic!("{want} = {value}: expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn problem_new_rejects_each_bad_parameter_by_name() {
    for plane in [Plane::OutOfPlane, Plane::InPlane] {
        for v in bad_values(MAX_ETA) {
            assert_names(Problem::new(plane, v, 0.0, 0.0), "eta", v);
        }
        for v in bad_values(MAX_ALPHA) {
            assert_names(Problem::new(plane, 1.0, v, 0.0), "alpha", v);
        }
        for v in bad_values(MAX_MU) {
            assert_names(Problem::new(plane, 1.0, 0.0, v), "mu", v);
        }
    }
}

#[test]
fn the_range_ends_themselves_are_accepted() {
    for (eta, alpha, mu) in [(0.0, 0.0, 0.0), (MAX_ETA, MAX_ALPHA, MAX_MU), (-0.0, -0.0, -0.0)] {
        assert!(Problem::new(Plane::OutOfPlane, eta, alpha, mu).is_ok(), "{eta} {alpha} {mu}");
    }
}

#[test]
fn mode_numbers_outside_one_to_ten_are_invalid_modes() {
    let p = Problem::new(Plane::OutOfPlane, 1.0, 0.0, 0.0).unwrap();
    for bad in [0, MAX_MODES + 1, 1000] {
        assert!(
            matches!(frequencies(&p, bad), Err(ExactError::InvalidMode { mode, .. }) if mode == bad),
            "frequencies({bad})"
        );
        assert!(
            matches!(mode_shape(&p, bad), Err(ExactError::InvalidMode { mode, .. }) if mode == bad),
            "mode_shape({bad})"
        );
        assert!(
            matches!(mac(&p, bad), Err(ExactError::InvalidMode { mode, .. }) if mode == bad),
            "mac({bad})"
        );
    }
    assert_eq!(frequencies(&p, MAX_MODES).unwrap().omega.len(), MAX_MODES);
}

#[test]
fn error_messages_name_the_parameter() {
    let e = Problem::new(Plane::OutOfPlane, f64::NAN, 0.0, 0.0).unwrap_err();
    assert!(e.to_string().contains("eta"), "{e}");
    let e = Problem::new(Plane::OutOfPlane, 1.0, 0.0, 101.0).unwrap_err();
    assert!(e.to_string().contains("mu") && e.to_string().contains("0..=100 "), "{e}");
    // The range itself is named (U3's L6).
    let e = Problem::new(Plane::OutOfPlane, 2000.0, 0.0, 0.0).unwrap_err();
    assert!(e.to_string().contains("0..=1000 "), "{e}");
    let e = Problem::new(Plane::OutOfPlane, 1.0, 11.0, 0.0).unwrap_err();
    assert!(e.to_string().contains("0..=10 "), "{e}");
}

/// `[section]` with both a file and arrays says "not both"; a missing
/// array is named (U3's L2).
#[test]
fn section_scene_errors_name_what_is_wrong() {
    let dir = std::path::Path::new(".");
    let beam = "[beam]\nlength = 1.0\n\n[section]\n";
    let both = format!("{beam}file = \"x.csv\"\nstation = [0.0, 1.0]\nmass = [1.0, 1.0]\n");
    let e = flexhub_exact::SectionBeam::from_toml_str(&both, dir).unwrap_err().to_string();
    assert!(e.contains("not both") && e.contains("`station`"), "{e}");
    let missing = format!("{beam}station = [0.0, 1.0]\nmass = [1.0, 1.0]\nedge = [1.0, 1.0]\n");
    let e = flexhub_exact::SectionBeam::from_toml_str(&missing, dir).unwrap_err().to_string();
    assert!(e.contains("`flap` missing"), "{e}");
}
