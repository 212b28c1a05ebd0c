//! Invariant: a chain built from an MJCF file is the chain of the
//! description it was written from (same links, same motion), the reader
//! tolerates what MuJoCo files carry besides (options, defaults, actuators,
//! geoms), and a chain built from such a file holds the prescribed hub
//! angle to round-off while the straight radial chain stays an equilibrium
//! at constant spin.

use flexhub_chain::{ChainSpec, Discretisation, MjcfOptions, Plane, Section};
use flexhub_rapier_chain::{RapierChain, SpinProfile};

/// The chain built from a spec and the chain built from the spec's MJCF
/// hold the same links: bit-identical masses, inertias and positions (the
/// writer's decimals round-trip), hence the same motion; only the hub's own
/// mass differs (the file's is the beam's, the direct build's 1), which a
/// prescribed hub never feels, so the tips agree to f32 round-off
/// (`1e3 eps` of the beam length after 500 steps).
#[test]
fn spec_and_its_mjcf_build_the_same_chain() {
    for d in [Discretisation::RootSpring, Discretisation::CellMidpoint] {
        let spec = ChainSpec::physical(Plane::OutOfPlane, 5, 2.0, 3.0, 7.0, 0.5, 0.25)
            .unwrap()
            .with_section(Section::Line)
            .with_discretisation(d);
        let mut direct = RapierChain::from_spec(&spec).unwrap();
        let mut file =
            RapierChain::from_mjcf(&spec.to_mjcf(&MjcfOptions::for_chain(&spec)).unwrap()).unwrap();
        assert_eq!(direct.num_links(), file.num_links());
        for (a, b) in direct.links().iter().zip(file.links()) {
            let (ra, rb) = (&direct.world.bodies[*a], &file.world.bodies[*b]);
            assert_eq!(ra.mass_properties().local_mprops, rb.mass_properties().local_mprops, "{d:?}");
            assert_eq!(ra.translation(), rb.translation(), "{d:?}");
        }
        assert_eq!(direct.tip_world(), file.tip_world());
        let spin = SpinProfile::Constant { omega: 3.0 };
        for c in [&mut direct, &mut file] {
            c.set_hub_rate(3.0);
            c.set_hinge_velocities(&[1e-2; 5]);
            for _ in 0..500 {
                c.step(1e-3, &spin).unwrap();
            }
        }
        #[allow(clippy::useless_conversion)] // `Real` is f32 or f64 by feature.
        let eps = f64::from(flexhub_rapier_chain::rapier::math::Real::EPSILON);
        let (p, q) = (direct.tip_in_hub_frame(), file.tip_in_hub_frame());
        for k in 0..3 {
            assert!((p[k] - q[k]).abs() <= 1e3 * eps * 2.0, "{d:?}: {p:?} vs {q:?}");
        }
    }
}

#[test]
fn tolerant_reader_and_prescribed_hub() {
    // Hand-written, MuJoCo-style: extras everywhere, masses from geoms.
    let xml = r#"
<mujoco model="hand">
  <compiler angle="degree"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default><joint damping="3"/></default>
  <worldbody>
    <light pos="0 0 3"/>
    <body name="hub">
      <joint name="spin" type="hinge" axis="0 0 1"/>
      <geom type="cylinder" size="0.1 0.05" mass="2"/>
      <body name="a" pos="0.1 0 0">
        <joint type="hinge" axis="0 0 1" stiffness="20" springref="0" armature="0"/>
        <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.01" mass="0.5"/>
        <body name="b" pos="0.5 0 0">
          <joint type="hinge" axis="0 0 1" stiffness="10"/>
          <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.01" mass="0.5"/>
          <site name="tip" pos="0.5 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator><velocity joint="spin" kv="100"/></actuator>
</mujoco>"#;
    let mut c = RapierChain::from_mjcf(xml).unwrap();
    assert_eq!(c.num_links(), 2);
    let spin = SpinProfile::Constant { omega: 3.0 };
    c.set_hub_rate(3.0);
    let dt = 1e-3;
    for _ in 0..1000 {
        c.step(dt, &spin).unwrap();
    }
    #[allow(clippy::useless_conversion)] // `Real` is f32 or f64 by feature.
    let eps = f64::from(flexhub_rapier_chain::rapier::math::Real::EPSILON);
    // The angle is snapped to the exact value after every step.
    assert!((c.hub_angle() - 3.0 * c.time()).abs() <= 8.0 * eps * 3.0 * c.time());
    // Straight radial chain is an equilibrium: no lateral drift beyond round-off.
    let tip = c.tip_in_hub_frame();
    assert!((tip[0] - 1.1).abs() < 1e3 * eps, "{tip:?}");
    assert!(tip[1].abs() < 1e3 * eps && tip[2].abs() < 1e3 * eps, "{tip:?}");
}
