//! Invariant: the MJCF reader recovers exactly the chain the writer wrote:
//! every segment's mass, centre of mass, principal inertia and hinge
//! stiffness bit for bit (the writer's numbers are shortest round-trip
//! decimals), the geometry (hub radius, link lengths, the tip site) and the
//! totals (beam plus tip mass, `2 EI/h` at the root and `EI/h` between
//! links), for every discretisation scheme and both sections.

use flexhub_chain::mjcf::JointKind;
use flexhub_chain::{ChainSpec, Discretisation, MjcfModel, MjcfOptions, Plane, Section};

fn round_trip(spec: &ChainSpec) {
    let xml = spec.to_mjcf(&MjcfOptions::for_chain(spec)).unwrap();
    let m = MjcfModel::parse(&xml).unwrap();
    let segments = spec.segments();
    let links: Vec<_> = m.bodies.iter().filter(|b| b.name.starts_with("link")).collect();
    assert_eq!(links.len(), segments.len());
    let mut pos = spec.hub_radius;
    for (b, seg) in links.iter().zip(&segments) {
        assert_eq!(b.inertial.unwrap(), seg.inertial, "{}", b.name);
        assert_eq!(b.pos, [pos, 0.0, 0.0], "{}", b.name);
        match seg.stiffness {
            None => assert!(b.joints.is_empty()),
            Some(k) => {
                let joint = &b.joints[0];
                assert_eq!(joint.kind, JointKind::Hinge);
                assert_eq!(joint.axis, spec.hinge_axis());
                assert_eq!(joint.stiffness, k);
            }
        }
        pos = seg.length;
    }
    let (tip_body, tip) = m.site("tip").unwrap();
    assert_eq!(m.bodies[tip_body].name, links.last().unwrap().name);
    assert_eq!(tip, [pos, 0.0, 0.0]);
}

#[test]
fn writer_and_reader_agree_bit_for_bit() {
    let base = ChainSpec::physical(Plane::OutOfPlane, 5, 2.0, 3.0, 7.0, 0.5, 0.25).unwrap();
    for d in [Discretisation::RootSpring, Discretisation::CellMidpoint, Discretisation::UniformSprings] {
        for section in [Section::Line, Section::Cylinder { radius: 0.01 }] {
            round_trip(&base.clone().with_discretisation(d).with_section(section));
        }
    }
    round_trip(&ChainSpec::kane(20).unwrap());
}

#[test]
fn totals() {
    let spec = ChainSpec::physical(Plane::OutOfPlane, 5, 2.0, 3.0, 7.0, 0.5, 0.25).unwrap();
    let m = MjcfModel::parse(&spec.to_mjcf(&MjcfOptions::for_chain(&spec)).unwrap()).unwrap();
    let links: Vec<_> = m.bodies.iter().filter(|b| b.name.starts_with("link")).collect();
    let total: f64 = links.iter().map(|b| b.inertial.unwrap().mass).sum();
    assert!((total - 6.25).abs() < 1e-12, "beam 6 plus tip 0.25: {total}");
    let h = 0.4;
    for (j, b) in links.iter().enumerate() {
        let k = if j == 0 { 2.0 * 7.0 / h } else { 7.0 / h };
        assert!((b.joints[0].stiffness / k - 1.0).abs() < 1e-12);
    }
}
