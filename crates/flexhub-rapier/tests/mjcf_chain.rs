//! Invariant: the MJCF reader recovers exactly the chain the generator wrote
//! (same masses, stiffnesses, geometry: total beam mass `rhoA l`, hinge
//! stiffness `EI/h` with `2 EI/h` at the root), tolerates what MuJoCo files
//! carry besides (options, defaults, actuators, geoms), and a chain built
//! from it holds the prescribed hub angle to round-off while the straight
//! radial chain stays an equilibrium at constant spin.

use flexhub_rapier::mjcf::JointKind;
use flexhub_rapier::{ConstantSpin, MjcfModel, PhysicalChain, Plane, RapierChain};

#[test]
fn generator_round_trip() {
    let chain = PhysicalChain::new(5, Plane::OutOfPlane, 2.0, 3.0, 7.0, 0.5, 0.25).unwrap();
    let m = MjcfModel::parse(&chain.to_mjcf()).unwrap();
    let links: Vec<_> = m.bodies.iter().filter(|b| b.name.starts_with("link")).collect();
    assert_eq!(links.len(), 5);
    let total: f64 = links.iter().map(|b| b.inertial.unwrap().mass).sum();
    assert!((total - 6.0).abs() < 1e-12);
    let h = 0.4;
    for (j, b) in links.iter().enumerate() {
        let joint = &b.joints[0];
        assert_eq!(joint.kind, JointKind::Hinge);
        assert_eq!(joint.axis, [0.0, 1.0, 0.0]);
        let k = if j == 0 { 2.0 * 7.0 / h } else { 7.0 / h };
        assert!((joint.stiffness / k - 1.0).abs() < 1e-12);
        assert!((b.pos[0] - if j == 0 { 0.5 } else { h }).abs() < 1e-12);
    }
    let tip = m.body("tip").unwrap();
    assert!((m.bodies[tip].inertial.unwrap().mass - 0.25).abs() < 1e-15);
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
    let spin = ConstantSpin(3.0);
    c.set_hub_rate(3.0);
    let dt = 1e-3;
    for _ in 0..1000 {
        c.step(dt, &spin).unwrap();
    }
    #[allow(clippy::useless_conversion)] // `Real` is f32 or f64 by feature.
    let eps = f64::from(flexhub_rapier::rapier::math::Real::EPSILON);
    // The angle is snapped to the exact value after every step.
    assert!((c.hub_angle() - 3.0 * c.time()).abs() <= 8.0 * eps * 3.0 * c.time());
    // Straight radial chain is an equilibrium: no lateral drift beyond round-off.
    let tip = c.tip_in_hub_frame();
    assert!((tip[0] - 1.1).abs() < 1e3 * eps, "{tip:?}");
    assert!(tip[1].abs() < 1e3 * eps && tip[2].abs() < 1e3 * eps, "{tip:?}");
}
