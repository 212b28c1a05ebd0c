//! The scene file as written: one serde table per TOML table, each value
//! with its place in the text (`toml::Spanned`), so that a refused value
//! is reported at its line and column ([`SceneError`]).

use flexhub_beam::{BeamTable, SceneError};
use flexhub_check::ParamError;
use serde::Deserialize;
use toml::Spanned;

/// A scene file: `[world]`, an optional `[mjcf]` rigid part, `[[body]]`,
/// `[[joint]]` and `[[beam]]` entries (crate docs give the format).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// `[world]`: gravity, step, end time.
    #[serde(default)]
    pub world: WorldTable,
    /// `[mjcf]`: the rigid part from an MJCF file.
    #[serde(default)]
    pub mjcf: Option<MjcfTable>,
    /// `[[body]]` entries.
    #[serde(default, rename = "body")]
    pub bodies: Vec<BodyTable>,
    /// `[[joint]]` entries.
    #[serde(default, rename = "joint")]
    pub joints: Vec<JointTable>,
    /// `[[beam]]` entries.
    #[serde(default, rename = "beam")]
    pub beams: Vec<BeamEntry>,
}

/// `[world]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldTable {
    /// `gravity = [x, y, z]` \[m/s^2\] (default rapier's `(0, -9.81, 0)`, or
    /// the MJCF file's `<option gravity>`).
    pub gravity: Option<Spanned<[f64; 3]>>,
    /// `dt` \[s\]: must divide the 0.01 s output interval (default 0.005).
    pub dt: Option<Spanned<f64>>,
    /// `t_end` \[s\] (default 1).
    pub t_end: Option<Spanned<f64>>,
}

/// `[mjcf]`: rigid bodies, joints and actuators from an MJCF file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MjcfTable {
    /// `file`: path relative to the scene file.
    pub file: Spanned<String>,
    /// `fixed_root`: the root bodies of the kinematic trees are fixed (default true).
    #[serde(default)]
    pub fixed_root: Option<bool>,
    /// `gyroscopic`: rapier's gyroscopic forces on the file's bodies (default true).
    #[serde(default)]
    pub gyroscopic: Option<bool>,
    /// `[[mjcf.motor]]`: motors on the file's joints, by joint name.
    #[serde(default)]
    pub motor: Vec<MotorTable>,
}

/// The type of a rigid body.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyKind {
    /// Moved by forces, joints and contacts (rapier's dynamic body).
    #[default]
    Dynamic,
    /// Moves with its given velocities, takes no force (velocity-based kinematic).
    Kinematic,
    /// Never moves.
    Fixed,
}

/// The collision shape of a rigid body (also its mass distribution).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    /// `radius`.
    Ball,
    /// `half_extents`.
    Cuboid,
    /// `radius`, `half_height`, axis `y` of the body.
    Cylinder,
    /// `radius`, `half_height` (of the segment), axis `y` of the body.
    Capsule,
}

/// `[[body]]`: a rigid body with one collider.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyTable {
    /// `name` (unique; the CSV's `NAME.x`, ...).
    pub name: Spanned<String>,
    /// `type`: `dynamic` (default), `kinematic`, `fixed`.
    #[serde(default, rename = "type")]
    pub kind: BodyKind,
    /// `shape`: `ball`, `cuboid`, `cylinder`, `capsule` (none: a body without collider).
    pub shape: Option<ShapeKind>,
    /// `radius` \[m\].
    pub radius: Option<Spanned<f64>>,
    /// `half_height` \[m\].
    pub half_height: Option<Spanned<f64>>,
    /// `half_extents = [x, y, z]` \[m\].
    pub half_extents: Option<Spanned<[f64; 3]>>,
    /// `density` \[kg/m^3\] (exclusive with `mass`).
    pub density: Option<Spanned<f64>>,
    /// `mass` \[kg\] (exclusive with `density`).
    pub mass: Option<Spanned<f64>>,
    /// `position = [x, y, z]` \[m\] (world).
    pub position: Option<Spanned<[f64; 3]>>,
    /// `rotation = [x, y, z]`: rotation vector, axis times angle \[rad\] (world).
    pub rotation: Option<Spanned<[f64; 3]>>,
    /// `linvel = [x, y, z]` \[m/s\] (world, of the centre of mass).
    pub linvel: Option<Spanned<[f64; 3]>>,
    /// `angvel = [x, y, z]` \[rad/s\] (world).
    pub angvel: Option<Spanned<[f64; 3]>>,
    /// `gyroscopic`: rapier's gyroscopic forces (default true).
    pub gyroscopic: Option<bool>,
}

/// The type of a joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    /// No relative motion.
    Fixed,
    /// One rotation about `axis`.
    Revolute,
    /// Three rotations about the anchor.
    Spherical,
}

/// `[[joint]]`: an impulse joint between two named bodies.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointTable {
    /// `type`: `fixed`, `revolute`, `spherical`.
    #[serde(rename = "type")]
    pub kind: JointKind,
    /// `body1`: name of the first body.
    pub body1: Spanned<String>,
    /// `body2`: name of the second body.
    pub body2: Spanned<String>,
    /// `anchor1 = [x, y, z]` \[m\], in `body1`'s frame (default origin).
    pub anchor1: Option<Spanned<[f64; 3]>>,
    /// `anchor2 = [x, y, z]` \[m\], in `body2`'s frame (default origin).
    pub anchor2: Option<Spanned<[f64; 3]>>,
    /// `axis = [x, y, z]`: the revolute axis, in both bodies' frames.
    pub axis: Option<Spanned<[f64; 3]>>,
    /// `limits = [min, max]` \[rad\] (revolute).
    pub limits: Option<Spanned<[f64; 2]>>,
    /// `motor = { ... }` (revolute).
    pub motor: Option<Spanned<MotorTable>>,
    /// `contacts`: whether the two bodies' colliders touch each other
    /// (default true, rapier's; false for links whose shapes meet at the
    /// joint, as robot formats do).
    pub contacts: Option<bool>,
}

/// A joint motor: a velocity target, or a position target with a stiffness.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorTable {
    /// `joint`: the MJCF joint's name (`[[mjcf.motor]]` only).
    pub joint: Option<Spanned<String>>,
    /// `target_velocity` \[rad/s\].
    pub target_velocity: Option<Spanned<f64>>,
    /// `target_position` \[rad\].
    pub target_position: Option<Spanned<f64>>,
    /// `stiffness` \[1/s^2\] (position target; rapier's acceleration-based motor).
    pub stiffness: Option<Spanned<f64>>,
    /// `damping` \[1/s\]: the velocity gain of rapier's acceleration-based motor (required).
    pub damping: Option<Spanned<f64>>,
    /// `max_torque` \[N m\] (default unbounded).
    pub max_torque: Option<Spanned<f64>>,
}

/// A beam's `damping`: a ratio, or a preset's name.
#[derive(Debug, Clone)]
pub enum DampingValue {
    /// A modal damping ratio \[-\].
    Ratio(f64),
    /// A preset: `"game"` ([`flexhub_beam::GAME_DAMPING_RATIO`]).
    Preset(String),
}

impl<'de> Deserialize<'de> for DampingValue {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = DampingValue;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(
                    "a modal damping ratio (a number: 0.05 is 5 % of critical) or the preset \"game\"",
                )
            }
            fn visit_f64<E>(self, v: f64) -> Result<DampingValue, E> {
                Ok(DampingValue::Ratio(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<DampingValue, E> {
                Ok(DampingValue::Ratio(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<DampingValue, E> {
                Ok(DampingValue::Ratio(v as f64))
            }
            fn visit_str<E>(self, v: &str) -> Result<DampingValue, E> {
                Ok(DampingValue::Preset(v.to_string()))
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// The beam model's word in a scene.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelWord {
    /// `flexhub_beam::Model::Stiffened` (default).
    #[default]
    Stiffened,
    /// `flexhub_beam::Model::Linear`.
    Linear,
}

/// The assumed modes' word in a scene.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BasisWord {
    /// Non-rotating cantilever modes (default).
    #[default]
    Static,
    /// Exact modes at the spin rate `design_rate`.
    Rotating,
    /// Static modes with their centrifugal static corrections
    /// ([`flexhub_beam::Basis::Enriched`]): spin-agnostic, fast at high spin.
    Enriched,
}

/// `[[beam]]`: a hooked beam, its attachment and model; its physical
/// properties are the `[beam.properties]` sub-table, the beam's own
/// [`BeamTable`], or, for a beam whose section varies, a section-table
/// scene file (`section`, read by [`flexhub_exact::SectionBeam::from_file`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamEntry {
    /// `name` (unique; the CSV's `NAME.tip_axial`, ...).
    pub name: Spanned<String>,
    /// `host`: the name of the body it is clamped to (`[[body]]` or MJCF body).
    pub host: Spanned<String>,
    /// `origin = [x, y, z]` \[m\]: the clamp's centre, in the host's frame (default origin).
    pub origin: Option<Spanned<[f64; 3]>>,
    /// `axis = [x, y, z]`: the beam's base `z` in the host's frame (a rotor's spin axis).
    pub axis: Spanned<[f64; 3]>,
    /// `direction = [x, y, z]`: along the beam (base `x`), in the host's
    /// frame; its part along `axis` is removed.
    pub direction: Spanned<[f64; 3]>,
    /// `modes` per plane (default 4).
    pub modes: Option<Spanned<i64>>,
    /// `model`: `stiffened` (default) or `linear`.
    #[serde(default)]
    pub model: ModelWord,
    /// `basis`: `static` (default), `rotating` or `enriched`.
    #[serde(default)]
    pub basis: BasisWord,
    /// `design_rate` \[rad/s\]: the spin rate of a rotating basis.
    pub design_rate: Option<Spanned<f64>>,
    /// `damping`: modal damping ratio of every mode (default 0), or
    /// `"game"` for [`flexhub_beam::GAME_DAMPING_RATIO`].
    pub damping: Option<Spanned<DampingValue>>,
    /// `integrator`: `"midpoint"` (default, [`flexhub_beam::Integrator::ImplicitMidpoint`])
    /// or `"game"` ([`flexhub_beam::Integrator::game`]: generalized-alpha,
    /// numerically dissipative at high frequency).
    pub integrator: Option<Spanned<String>>,
    /// `rho_inf` in `[0, 1]`: the game integrator's spectral radius at
    /// infinite frequency (default 0.6; 1 dissipates nothing).
    pub rho_inf: Option<Spanned<f64>>,
    /// `collider_radius` \[m\]: capsules of this radius on the deformed
    /// centreline collide with rapier's colliders (none: no contact).
    pub collider_radius: Option<Spanned<f64>>,
    /// `[beam.properties]`: length, rho_a, ei, ei_out, tip_mass, hub_radius
    /// (exactly one of `properties` and `section`).
    pub properties: Option<Spanned<BeamTable>>,
    /// `section = "FILE"`: a section-table scene (`[beam]` length, hub
    /// radius, tip mass and a `[section]` table or an ElastoDyn blade
    /// file), relative to this scene's folder; the beam is then built by
    /// [`flexhub_beam::SectionBuilder`] (static basis, Linear or Stiffened).
    pub section: Option<Spanned<String>>,
}

/// The located error of a refused value at `span`.
pub(crate) fn refused<T>(text: &str, field: &str, at: &Spanned<T>, message: impl ToString) -> SceneError {
    SceneError::at(text, field, at.span(), message)
}

/// The value of a checked number, or its located error.
pub(crate) fn checked(
    text: &str,
    at: &Spanned<f64>,
    check: fn(&'static str, f64) -> Result<f64, ParamError>,
    field: &'static str,
) -> Result<f64, SceneError> {
    check(field, *at.get_ref()).map_err(|e| refused(text, field, at, e))
}

/// A checked vector with all components finite, or its located error.
pub(crate) fn finite3(
    text: &str,
    at: &Spanned<[f64; 3]>,
    field: &'static str,
) -> Result<[f64; 3], SceneError> {
    let v = *at.get_ref();
    flexhub_check::all_finite(field, v.iter()).map_err(|e| refused(text, field, at, e))?;
    Ok(v)
}

/// An optional vector, checked, or `default`.
pub(crate) fn finite3_or(
    text: &str,
    at: &Option<Spanned<[f64; 3]>>,
    field: &'static str,
    default: [f64; 3],
) -> Result<[f64; 3], SceneError> {
    at.as_ref().map_or(Ok(default), |a| finite3(text, a, field))
}
