//! Invariant: every user-fed number is checked before a world is built.
//! Zero links, NaN/infinite/negative `eta`, hub radius, tip mass,
//! non-positive lengths or time steps, values outside rapier's `f32` range
//! and impossible mode counts give typed `InvalidParameter` errors naming
//! the field; malformed or unsupported MJCF gives `Xml` / `Mjcf`.

use flexhub_chain::{ChainError, ChainSpec, ParamError, Plane, Section};
use flexhub_rapier_chain::{chain_frequencies, LinearSettings, RapierChain, RapierChainError};

fn name_of(e: impl Into<RapierChainError>) -> &'static str {
    match e.into() {
        RapierChainError::InvalidParameter(ParamError { name, .. }) => name,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

fn nd(plane: Plane, links: usize, alpha: f64, mu: f64) -> Result<ChainSpec, ChainError> {
    ChainSpec::nondimensional(plane, links, alpha, mu).map(|s| s.with_section(Section::Line))
}

#[test]
fn spec_fields_are_validated() {
    assert_eq!(name_of(nd(Plane::InPlane, 0, 0.0, 0.0).unwrap_err()), "links");
    assert_eq!(name_of(nd(Plane::InPlane, 4, f64::INFINITY, 0.0).unwrap_err()), "hub_radius");
    assert_eq!(name_of(nd(Plane::OutOfPlane, 4, 0.0, -0.5).unwrap_err()), "tip_mass");
    let phys = |length, ei| ChainSpec::physical(Plane::InPlane, 4, length, 1.0, ei, 0.0, 0.0);
    assert_eq!(name_of(phys(0.0, 1.0).unwrap_err()), "length");
    assert_eq!(name_of(phys(1.0, -2.0).unwrap_err()), "ei");
    // Valid in f64, beyond rapier's f32 chain.
    let huge = nd(Plane::InPlane, 4, 2e6, 0.0).unwrap();
    assert_eq!(name_of(RapierChain::from_spec(&huge).err().unwrap()), "hub_radius");
}

#[test]
fn settings_and_modes_are_validated() {
    let spec = nd(Plane::InPlane, 4, 0.0, 0.0).unwrap();
    let mut s = LinearSettings::default();
    s.dt = 0.0;
    assert_eq!(name_of(chain_frequencies(&spec, 1.0, 1, &s).unwrap_err()), "dt");
    s.dt = f64::NAN;
    assert_eq!(name_of(chain_frequencies(&spec, 1.0, 1, &s).unwrap_err()), "dt");
    let s = LinearSettings::default();
    assert_eq!(name_of(chain_frequencies(&spec, f64::NAN, 1, &s).unwrap_err()), "eta");
    assert_eq!(name_of(chain_frequencies(&spec, -1.0, 1, &s).unwrap_err()), "eta");
    assert_eq!(name_of(chain_frequencies(&spec, 1.0, 0, &s).unwrap_err()), "modes");
    assert_eq!(name_of(chain_frequencies(&spec, 1.0, 5, &s).unwrap_err()), "modes");
    // A public field edited after construction is caught too.
    let mut bad = spec;
    bad.links = 0;
    assert_eq!(name_of(chain_frequencies(&bad, 1.0, 1, &s).unwrap_err()), "links");
}

#[test]
fn bad_mjcf_is_a_typed_error() {
    assert!(matches!(
        RapierChain::from_mjcf("<mujoco><worldbody>"),
        Err(RapierChainError::Chain(ChainError::Xml(_)))
    ));
    assert!(matches!(
        RapierChain::from_mjcf("<robot/>"),
        Err(RapierChainError::Chain(ChainError::Mjcf { .. }))
    ));
    let no_hub_joint = r#"<mujoco><worldbody><body name="hub"/></worldbody></mujoco>"#;
    assert!(matches!(
        RapierChain::from_mjcf(no_hub_joint),
        Err(RapierChainError::Chain(ChainError::Mjcf { .. }))
    ));
    let massless = r#"<mujoco><worldbody><body name="hub"><joint axis="0 0 1"/>
        <body name="a" pos="1 0 0"><joint axis="0 0 1" stiffness="1"/></body></body></worldbody></mujoco>"#;
    assert!(matches!(
        RapierChain::from_mjcf(massless),
        Err(RapierChainError::Chain(ChainError::Mjcf { .. }))
    ));
    let bad_number =
        r#"<mujoco><worldbody><body name="hub" pos="0 x 0"><joint/></body></worldbody></mujoco>"#;
    assert!(matches!(
        RapierChain::from_mjcf(bad_number),
        Err(RapierChainError::Chain(ChainError::Mjcf { .. }))
    ));
}
