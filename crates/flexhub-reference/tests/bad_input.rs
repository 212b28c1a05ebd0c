//! Invariant: every user-fed value of the reference beam is checked: a
//! bad beam parameter, element count, `ea_ratio`, gravity, time step, end
//! time, spin profile or nondimensional problem yields a typed error
//! naming it (`ParamError` from flexhub-check, or `InvalidCount`), never a
//! panic; an absurd but valid request (an extensible beam spun far past
//! its axial limit, a huge time step) ends in a typed Newton error, never
//! in NaN rows.

use flexhub_beam::{BeamParameters, SpinProfile};
use flexhub_exact::{Plane, Problem};
use flexhub_reference::{modal, ReferenceBeam, ReferenceError};
use flexhub_test_support::{bad_positive, config};
use proptest::prelude::*;

fn kane() -> BeamParameters {
    BeamParameters { length: 10.0, rho_a: 1.2, ei: 14000.0, ei_out: 14000.0, tip_mass: 0.0, hub_radius: 0.0 }
}

fn name_of(e: ReferenceError) -> &'static str {
    match e {
        ReferenceError::InvalidParameter(p) => p.name,
        ReferenceError::InvalidCount { name, .. } => name,
        ReferenceError::Problem(flexhub_exact::ExactError::InvalidParameter(p)) => p.name,
        other => panic!("unexpected error {other:?}"),
    }
}

#[test]
fn each_bad_value_is_named() {
    let ok = ReferenceBeam::new(kane()).elements(2);
    let p = SpinProfile::KANE;
    let spin = |b: ReferenceBeam| b.spinup(&p, 1e-3, 0.02).unwrap_err();
    assert_eq!(name_of(spin(ok.elements(0))), "elements");
    assert_eq!(name_of(spin(ok.elements(257))), "elements");
    assert_eq!(name_of(spin(ok.ea_ratio(f64::NAN))), "ea_ratio");
    assert_eq!(name_of(spin(ok.ea_ratio(1.0))), "ea_ratio");
    assert_eq!(name_of(spin(ok.elements(256).ea_ratio(1e12))), "ea_ratio");
    assert_eq!(name_of(spin(ok.gravity([0.0, f64::INFINITY, 0.0]))), "gravity");
    let mut b = kane();
    b.tip_mass = -1.0;
    assert_eq!(name_of(spin(ReferenceBeam::new(b))), "tip_mass");
    assert_eq!(name_of(spin(ok.gj_ratio(0.0))), "gj_ratio");
    assert_eq!(name_of(spin(ok.gj_ratio(f64::NAN))), "gj_ratio");
    assert_eq!(name_of(ok.spinup(&p, 0.0, 1.0).unwrap_err()), "dt");
    assert_eq!(name_of(ok.spinup(&p, 1e-3, -1.0).unwrap_err()), "t_end");
    let bad_profile = SpinProfile::KaneSpinUp { omega_s: f64::NAN, t_s: 15.0 };
    assert_eq!(name_of(ok.spinup(&bad_profile, 1e-3, 1.0).unwrap_err()), "omega_s");
    let nan_user = SpinProfile::user(|_| 0.0, |t| if t > 0.005 { f64::NAN } else { 0.0 }, |_| 0.0);
    assert_eq!(name_of(ok.spinup(&nan_user, 1e-3, 0.02).unwrap_err()), "omega");
    let problem = Problem { plane: Plane::InPlane, eta: -1.0, alpha: 0.0, mu: 0.0 };
    assert_eq!(name_of(modal(&problem, 4, 1e7, 2).unwrap_err()), "eta");
    let problem = Problem::new(Plane::InPlane, 1.0, 0.0, 0.0).expect("problem");
    assert_eq!(name_of(modal(&problem, 4, 1e7, 0).unwrap_err()), "modes");
    assert_eq!(name_of(modal(&problem, 4, 1e7, 9).unwrap_err()), "modes");
}

#[test]
fn absurd_requests_end_in_typed_errors() {
    // EA l^2/EI = 100 spun at eta = 1000: no steady state near the straight beam.
    let problem = Problem::new(Plane::InPlane, 1000.0, 0.0, 0.0).expect("problem");
    match modal(&problem, 4, 100.0, 2) {
        Err(ReferenceError::NoConvergence { .. } | ReferenceError::Singular { .. }) => {}
        Ok(m) => assert!(m.iter().all(|m| m.omega.is_finite() && m.sigma.is_finite()), "{m:?}"),
        Err(e) => panic!("unexpected {e:?}"),
    }
    // A hub spun up to 1e4 rad/s in 0.1 s with 10 ms steps.
    let wild = SpinProfile::KaneSpinUp { omega_s: 1e4, t_s: 0.1 };
    let beam = ReferenceBeam::new(kane()).elements(2).ea_ratio(100.0);
    match beam.spinup(&wild, 0.01, 0.5) {
        Err(ReferenceError::NoConvergence { .. } | ReferenceError::Singular { .. }) => {}
        Ok(rows) => assert!(rows.iter().all(|r| r.tip_inplane.is_finite() && r.tip_axial.is_finite())),
        Err(e) => panic!("unexpected {e:?}"),
    }
}

proptest! {
    #![proptest_config(config(48, 16))]

    #[test]
    fn bad_beam_numbers_are_refused(bad in bad_positive(), which in 0..3usize) {
        let mut b = kane();
        let name = ["length", "rho_a", "ei"][which];
        match which {
            0 => b.length = bad,
            1 => b.rho_a = bad,
            _ => { b.ei = bad; b.ei_out = bad; }
        }
        let e = ReferenceBeam::new(b).elements(2).spinup(&SpinProfile::KANE, 1e-3, 0.01).unwrap_err();
        prop_assert_eq!(name_of(e), name);
    }

    #[test]
    fn bad_ea_ratio_and_dt_are_refused(bad in bad_positive()) {
        let b = ReferenceBeam::new(kane()).elements(2);
        prop_assert_eq!(name_of(b.ea_ratio(bad).spinup(&SpinProfile::KANE, 1e-3, 0.01).unwrap_err()), "ea_ratio");
        prop_assert_eq!(name_of(b.spinup(&SpinProfile::KANE, bad, 0.01).unwrap_err()), "dt");
    }
}
