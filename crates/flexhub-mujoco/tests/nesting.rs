//! MuJoCo 2.2.2 reads MJCF with tinyxml2, whose element-depth limit (100)
//! allows 96 nested bodies under `<mujoco><worldbody>`. A chain is the hub
//! plus N links, so N = MAX_LINKS = 95 must load (with a tip mass too, which
//! is merged into the last link and costs no depth), N = 96 must be refused
//! by the generator with a typed error, and a body tree one level too deep
//! must surface MuJoCo's own parser message rather than crash.

use flexhub_exact::Plane;
use flexhub_mujoco::engine::Model;
use flexhub_mujoco::{ChainModel, ChainSpec, MujocoError, MAX_LINKS};

fn nested_bodies(depth: usize) -> String {
    let mut s = String::from("<mujoco><worldbody>");
    for _ in 0..depth {
        s.push_str(
            "<body pos=\"0.1 0 0\"><joint type=\"hinge\" axis=\"0 0 1\"/>\
             <inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/>",
        );
    }
    s.push_str(&"</body>".repeat(depth));
    s.push_str("</worldbody></mujoco>");
    s
}

#[test]
fn largest_chain_loads() {
    for mu in [0.0, 0.5] {
        let spec =
            ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, MAX_LINKS, 0.2, mu).unwrap()).unwrap();
        let model = Model::from_xml_str(&spec.to_mjcf().unwrap()).unwrap();
        assert_eq!(model.nv(), MAX_LINKS + 1);
    }
}

#[test]
fn one_more_link_is_a_typed_error() {
    let err = ChainSpec::nondimensional(Plane::OutOfPlane, MAX_LINKS + 1, 0.0, 0.0)
        .map_err(MujocoError::from)
        .and_then(ChainModel::new)
        .unwrap_err();
    assert!(
        matches!(err, MujocoError::TooManyLinks { links, max } if links == MAX_LINKS + 1 && max == MAX_LINKS)
    );
}

#[test]
fn parser_limit_is_where_documented() {
    assert!(Model::from_xml_str(&nested_bodies(MAX_LINKS + 1)).is_ok());
    match Model::from_xml_str(&nested_bodies(MAX_LINKS + 2)) {
        Err(MujocoError::Load { message }) => assert!(message.contains("nesting is too deep"), "{message}"),
        other => panic!("expected a load error, got {other:?}"),
    }
}

#[test]
fn malformed_model_reports_mujoco_text() {
    match Model::from_xml_str("<mujoco><worldbody><frobnicate/></worldbody></mujoco>") {
        Err(MujocoError::Load { message }) => assert!(message.contains("frobnicate"), "{message}"),
        other => panic!("expected a load error, got {other:?}"),
    }
}
