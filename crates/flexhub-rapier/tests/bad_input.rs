//! Invariant: every user-fed number is checked before a world is built.
//! Zero links, NaN/infinite/negative `eta`, `alpha`, `mu`, non-positive time
//! steps and impossible mode counts give typed `InvalidParameter` errors
//! naming the field; malformed or unsupported MJCF gives `Xml` / `Mjcf`.

use flexhub_rapier::{
    chain_frequencies, ChainSpec, PhysicalChain, Plane, RapierChain, RapierError, SimSettings,
};

fn name_of(e: RapierError) -> &'static str {
    match e {
        RapierError::InvalidParameter { name, .. } => name,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn spec_fields_are_validated() {
    assert_eq!(name_of(ChainSpec::new(0, Plane::InPlane, 1.0, 0.0, 0.0).unwrap_err()), "links");
    assert_eq!(name_of(ChainSpec::new(4, Plane::InPlane, f64::NAN, 0.0, 0.0).unwrap_err()), "eta");
    assert_eq!(name_of(ChainSpec::new(4, Plane::InPlane, -1.0, 0.0, 0.0).unwrap_err()), "eta");
    assert_eq!(name_of(ChainSpec::new(4, Plane::InPlane, 1.0, f64::INFINITY, 0.0).unwrap_err()), "alpha");
    assert_eq!(name_of(ChainSpec::new(4, Plane::OutOfPlane, 1.0, 0.0, -0.5).unwrap_err()), "mu");
    assert_eq!(
        name_of(PhysicalChain::new(4, Plane::InPlane, 0.0, 1.0, 1.0, 0.0, 0.0).unwrap_err()),
        "length"
    );
    assert_eq!(name_of(PhysicalChain::new(4, Plane::InPlane, 1.0, 1.0, -2.0, 0.0, 0.0).unwrap_err()), "ei");
}

#[test]
fn settings_and_modes_are_validated() {
    let spec = ChainSpec::new(4, Plane::InPlane, 1.0, 0.0, 0.0).unwrap();
    let mut s = SimSettings::default();
    s.dt = 0.0;
    assert_eq!(name_of(chain_frequencies(&spec, 1, &s).unwrap_err()), "dt");
    s.dt = f64::NAN;
    assert_eq!(name_of(chain_frequencies(&spec, 1, &s).unwrap_err()), "dt");
    let s = SimSettings::default();
    assert_eq!(name_of(chain_frequencies(&spec, 0, &s).unwrap_err()), "modes");
    assert_eq!(name_of(chain_frequencies(&spec, 5, &s).unwrap_err()), "modes");
    // A public field edited after construction is caught too.
    let mut bad = spec;
    bad.links = 0;
    assert_eq!(name_of(chain_frequencies(&bad, 1, &s).unwrap_err()), "links");
}

#[test]
fn bad_mjcf_is_a_typed_error() {
    assert!(matches!(RapierChain::from_mjcf("<mujoco><worldbody>"), Err(RapierError::Xml(_))));
    assert!(matches!(RapierChain::from_mjcf("<robot/>"), Err(RapierError::Mjcf { .. })));
    let no_hub_joint = r#"<mujoco><worldbody><body name="hub"/></worldbody></mujoco>"#;
    assert!(matches!(RapierChain::from_mjcf(no_hub_joint), Err(RapierError::Mjcf { .. })));
    let massless = r#"<mujoco><worldbody><body name="hub"><joint axis="0 0 1"/>
        <body name="a" pos="1 0 0"><joint axis="0 0 1" stiffness="1"/></body></body></worldbody></mujoco>"#;
    assert!(matches!(RapierChain::from_mjcf(massless), Err(RapierError::Mjcf { .. })));
    let bad_number =
        r#"<mujoco><worldbody><body name="hub" pos="0 x 0"><joint/></body></worldbody></mujoco>"#;
    assert!(matches!(RapierChain::from_mjcf(bad_number), Err(RapierError::Mjcf { .. })));
}
