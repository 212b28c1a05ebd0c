//! What a rapier chain is made of, before rapier sees it: the hub and the
//! jointed links, each with its merged mass, its place in the straight
//! chain and its hinge. Built either directly from a [`ChainSpec`] or from
//! a parsed MJCF model (bodies without a joint welded into their parent);
//! [`crate::RapierChain`] turns either into a multibody the same way.

use flexhub_chain::mjcf::{representable, Joint, JointKind, MjcfModel};
use flexhub_chain::{ChainError, ChainSpec, Inertial, ParamError};

use crate::RapierChainError;

/// One body that gets its own rapier rigid body and multibody joint.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct JointedBody {
    /// Name (for errors).
    pub name: String,
    /// Index of the parent in [`Assembly::bodies`]; `None` for the hub
    /// (jointed to the fixed ground).
    pub parent: Option<usize>,
    /// Body origin in the world, straight chain \[m\].
    pub world: [f64; 3],
    /// Mass properties in the body frame, welded children merged in;
    /// `None` for a massless body.
    pub mass: Option<Inertial>,
    /// Joint anchor in the parent's frame (the world's for the hub) \[m\].
    pub anchor_parent: [f64; 3],
    /// The hinge, as MJCF describes it (its `pos` is the anchor in the body's frame).
    pub joint: Joint,
}

/// A hinge about `axis` at the body's origin with the spring `stiffness`.
fn hinge(axis: [f64; 3], stiffness: f64) -> Joint {
    Joint {
        name: String::new(),
        kind: JointKind::Hinge,
        pos: [0.0; 3],
        axis,
        stiffness,
        springref: 0.0,
        damping: 0.0,
        armature: 0.0,
    }
}

/// The hub (first) and the links, parents before children, and where the tip is.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Assembly {
    /// Jointed bodies, the hub first.
    pub bodies: Vec<JointedBody>,
    /// The tip as (body index, position in that body), if marked.
    pub tip: Option<(usize, [f64; 3])>,
}

/// The hub's mass properties in a chain built from a spec: the hub's motion
/// is prescribed (a kinematic joint), so they never enter the links' dynamics.
const HUB_MASS: Inertial = Inertial { pos: [0.0; 3], mass: 1.0, diaginertia: [1.0; 3] };

/// Largest hub radius and tip mass of a chain \[m, kg\]: far past any rotor
/// (the exact solver validates `alpha <= 10`, `mu <= 100`), and small
/// enough that rapier's `f32` positions, masses and rates, and their
/// squares, stay finite.
pub const MAX_RATIO: f64 = 1e6;
/// The rule broken by a ratio above [`MAX_RATIO`].
pub(crate) const ABSURD_RATIO: &str = "absurdly large (more than 1e6): the f32 chain cannot represent it";

impl Assembly {
    /// The chain of `spec`: the hub on a `z` hinge at the origin, then one
    /// body per jointed segment ([`ChainSpec::segments`]); the cell-midpoint
    /// stub is welded to the hub.
    pub(crate) fn from_spec(spec: &ChainSpec) -> Result<Self, RapierChainError> {
        spec.validate()?;
        check_f32(spec)?;
        let axis = spec.hinge_axis();
        let mut hub = JointedBody {
            name: "hub".into(),
            parent: None,
            world: [0.0; 3],
            mass: Some(HUB_MASS),
            anchor_parent: [0.0; 3],
            joint: hinge([0.0, 0.0, 1.0], 0.0),
        };
        // Where the next segment starts, in the world and in the frame of
        // the body it hangs from.
        let mut world = spec.hub_radius;
        let mut in_parent = spec.hub_radius;
        let mut bodies = Vec::with_capacity(spec.links + 1);
        let mut tip_x = 0.0;
        for (j, seg) in spec.segments().iter().enumerate() {
            let Some(stiffness) = seg.stiffness else {
                // The welded stub: its mass joins the hub, the next link hangs further out.
                let stub = Inertial { pos: [seg.inertial.pos[0] + world, 0.0, 0.0], ..seg.inertial };
                hub.mass = hub.mass.map(|m| m.combine(stub));
                world += seg.length;
                in_parent += seg.length;
                continue;
            };
            bodies.push(JointedBody {
                name: format!("link{j}"),
                parent: Some(bodies.len()),
                world: [world, 0.0, 0.0],
                mass: Some(seg.inertial),
                anchor_parent: [in_parent, 0.0, 0.0],
                joint: hinge(axis, stiffness),
            });
            world += seg.length;
            in_parent = seg.length;
            tip_x = seg.length;
        }
        bodies.insert(0, hub);
        let tip = Some((bodies.len() - 1, [tip_x, 0.0, 0.0]));
        Ok(Self { bodies, tip })
    }

    /// The chain of a parsed MJCF model: the single top-level body is the
    /// hub, whose one hinge is the spin joint; every descendant with one
    /// hinge is a link; a descendant without joints is welded to its parent
    /// (mass merged); the tip is the site `tip`.
    pub(crate) fn from_model(model: &MjcfModel) -> Result<Self, RapierChainError> {
        let tops = model.bodies.iter().filter(|b| b.parent.is_none()).count();
        if tops != 1 {
            return Err(mjcf_err(
                "worldbody",
                format!("expected exactly one top-level body (the hub), found {tops}"),
            ));
        }
        let nb = model.bodies.len();
        // owner[i]: the jointed body that body i is welded into; offset[i]: body i's
        // origin in the owner's frame; world[i]: body i's origin in the world;
        // index[i]: the owner's place in `bodies`.
        let mut owner = vec![0usize; nb];
        let mut offset = vec![[0.0f64; 3]; nb];
        let mut world = vec![[0.0f64; 3]; nb];
        let mut index = vec![0usize; nb];
        let mut bodies: Vec<JointedBody> = Vec::new();
        for (i, b) in model.bodies.iter().enumerate() {
            let hinges = b.joints.iter().filter(|j| j.kind == JointKind::Hinge).count();
            if hinges != b.joints.len() || hinges > 1 {
                return Err(mjcf_err(
                    &format!("body `{}`/joint", b.name),
                    "each body needs at most one joint, of type hinge".into(),
                ));
            }
            match b.parent {
                None if hinges != 1 => {
                    return Err(mjcf_err(
                        &format!("body `{}`", b.name),
                        "the hub needs one hinge (the spin joint)".into(),
                    ));
                }
                None => world[i] = b.pos,
                Some(p) => world[i] = [0, 1, 2].map(|k| world[p][k] + b.pos[k]),
            }
            if hinges == 1 {
                owner[i] = i;
                index[i] = bodies.len();
                let j = &b.joints[0];
                let (parent, anchor_parent) = match b.parent {
                    None => (None, [0, 1, 2].map(|k| world[i][k] + j.pos[k])),
                    Some(p) => (Some(index[owner[p]]), [0, 1, 2].map(|k| offset[p][k] + b.pos[k] + j.pos[k])),
                };
                bodies.push(JointedBody {
                    name: b.name.clone(),
                    parent,
                    world: world[i],
                    mass: None,
                    anchor_parent,
                    joint: j.clone(),
                });
            } else {
                let p = b.parent.expect("a top-level body has a hinge");
                owner[i] = owner[p];
                offset[i] = [0, 1, 2].map(|k| offset[p][k] + b.pos[k]);
            }
            if let Some(m) = b.inertial {
                let shifted = Inertial { pos: [0, 1, 2].map(|k| m.pos[k] + offset[i][k]), ..m };
                let acc = &mut bodies[index[owner[i]]].mass;
                *acc = Some(acc.map_or(shifted, |a| a.combine(shifted)));
            }
        }
        let tip = model.site("tip").map(|(b, p)| (index[owner[b]], [0, 1, 2].map(|k| offset[b][k] + p[k])));
        Ok(Self { bodies, tip })
    }
}

fn mjcf_err(element: &str, reason: String) -> RapierChainError {
    RapierChainError::Chain(ChainError::Mjcf { element: element.to_owned(), reason })
}

/// Every number the chain of `spec` gives rapier must be representable in
/// `f32` and squarable ([`flexhub_chain::mjcf::REPRESENTABLE`]).
fn check_f32(spec: &ChainSpec) -> Result<(), RapierChainError> {
    let bad = |name: &'static str, value: f64| {
        RapierChainError::from(ParamError::rule(
            name,
            value,
            "gives a chain value outside rapier's f32 range (0 or 1e-18 ..= 1e18)",
        ))
    };
    for (name, value) in [("hub_radius", spec.hub_radius), ("tip_mass", spec.tip_mass)] {
        if value > MAX_RATIO {
            return Err(ParamError::rule(name, value, ABSURD_RATIO).into());
        }
        if !representable(value) {
            return Err(bad(name, value));
        }
    }
    for seg in spec.segments() {
        let len = seg.length;
        if !(representable(len) && representable(0.01 * spec.length)) {
            return Err(bad("length", spec.length));
        }
        let m = seg.inertial;
        if !(representable(m.mass) && m.diaginertia.iter().all(|i| representable(*i))) {
            return Err(bad("rho_a", spec.rho_a));
        }
        if seg.stiffness.is_some_and(|k| !representable(k)) {
            return Err(bad("ei", spec.ei));
        }
    }
    Ok(())
}
