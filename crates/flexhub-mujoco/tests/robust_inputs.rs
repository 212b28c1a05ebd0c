//! Invariant: the MJCF generator never writes a number MuJoCo cannot
//! read, and a generated model never panics or yields NaN when loaded and
//! stepped. Every public field of `ChainModel` (and the constructors'
//! arguments) is drawn from adversarial values (NaN, +-inf, +-0,
//! subnormals, +-1e300) mixed with sensible ones: `to_mjcf` either
//! refuses with a typed error naming a field, or writes finite numbers
//! only; such a model loads or is refused by MuJoCo with a typed error,
//! and 20 steps end in finite positions or a typed `Unstable` /
//! `NonFinite` error
//! (MuJoCo's own warnings). Seeded proptest, 192 cases.

use flexhub_chain::Section;
use flexhub_exact::Plane;
use flexhub_mujoco::engine::{Data, Model};
use flexhub_mujoco::ParamError;
use flexhub_mujoco::{ChainModel, ChainSpec, MujocoError};
use flexhub_test_support::{adversarial, config};
use proptest::prelude::*;

/// Sane values twice as often as adversarial ones (a model must load to be stepped).
fn mixed(sane: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    prop_oneof![2 => sane, 1 => adversarial()]
}

const FIELDS: [&str; 11] = [
    "links",
    "length",
    "rho_a",
    "ei",
    "hub_radius",
    "tip_mass",
    "section_radius",
    "armature_ratio",
    "gravity",
    "timestep",
    "eta",
];

/// Derived quantities the validation names when they overflow.
const DERIVED: [&str; 7] = [
    "link mass",
    "beam mass",
    "link inertia",
    "axial inertia",
    "hub armature",
    "joint stiffness",
    "omega_max",
];

proptest! {
    #![proptest_config(config(192, 111))]

    #[test]
    fn generated_models_are_finite_and_load_or_are_refused(
        links in 0usize..6, length in mixed(0.5..20.0), rho_a in mixed(0.1..5.0), ei in mixed(10.0..1e5),
        hub in mixed(0.0..2.0), tip in mixed(0.0..2.0), section in mixed(1e-4..1e-2),
        armature in mixed(1.0..1e9), g in mixed(-10.0..10.0), dt in mixed(1e-5..1e-3),
        inplane in any::<bool>(),
    ) {
        let plane = if inplane { Plane::InPlane } else { Plane::OutOfPlane };
        let spec = match ChainSpec::physical(plane, links, length, rho_a, ei, hub, tip).map_err(MujocoError::from).and_then(ChainModel::new) {
            Ok(s) => s,
            Err(e) => {
                let ok = match &e {
                    MujocoError::InvalidParameter(ParamError { name, .. }) => FIELDS.contains(name) || DERIVED.iter().any(|d| name.starts_with(d)),
                    MujocoError::TooManyLinks { .. } => true,
                    _ => false,
                };
                prop_assert!(ok, "{:?}", e);
                return Ok(());
            }
        };
        let mut spec = spec;
        spec.chain.section = Section::Cylinder { radius: section };
        spec.options.armature_ratio = armature;
        spec.options.gravity = [0.0, g, 0.0];
        spec.options.timestep = dt;
        let xml = match spec.to_mjcf() {
            Ok(x) => x,
            Err(e) => {
                prop_assert!(matches!(e, MujocoError::InvalidParameter(_)), "{:?}", e);
                return Ok(());
            }
        };
        let lower = xml.to_lowercase();
        prop_assert!(!lower.contains("nan") && !lower.contains("inf"), "{}", xml);
        let model = match Model::from_xml_str(&xml) {
            Ok(m) => m,
            Err(e) => {
                // A typed refusal (MuJoCo's compiler message), not a crash.
                prop_assert!(matches!(e, MujocoError::Load { .. } | MujocoError::InvalidParameter(_)), "{:?}", e);
                return Ok(());
            }
        };
        let mut data = Data::new(&model);
        for _ in 0..20 {
            match data.step() {
                Ok(()) => prop_assert!(data.qpos().iter().all(|x| x.is_finite())),
                Err(e) => {
                    prop_assert!(matches!(e, MujocoError::Unstable { .. } | MujocoError::NonFinite { .. }), "{:?}", e);
                    break;
                }
            }
        }
    }
}
