//! From the validated tables to rapier: bodies and their colliders,
//! joints and motors, the MJCF rigid part, and the hooked beams.

use crate::assembly::check_assembled;
use crate::error::{name_handles, HandleNames};
use crate::mjcf_check::check_mjcf;
use crate::tables::{checked, finite3, finite3_or, refused};
use crate::tables::{
    BasisWord, BeamEntry, BodyKind, BodyTable, DampingValue, JointKind, JointTable, ModelWord,
};
use crate::tables::{MjcfTable, MotorTable, ShapeKind};
use ::nalgebra::{Rotation3, UnitQuaternion, Vector3};
use flexhub_beam::toml_location::line_col;
use flexhub_beam::{Basis, FlexBeamBuilder, Integrator, Model, SceneError, SectionBuilder};
use flexhub_check::{finite, non_negative, positive};
use flexhub_exact::SectionBeam;
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::convert::vec_in;
use flexhub_rapier::rapier::prelude::*;
use flexhub_rapier::{FlexBodyHandle, FlexBodySet};
use rapier3d_mjcf::{MjcfLoaderOptions, MjcfRobot};
use std::collections::HashMap;
use std::path::Path;
use toml::Spanned;

/// Named rigid bodies, in the order the CSV lists them.
pub(crate) type Names = Vec<(String, RigidBodyHandle)>;

fn v3(a: [f64; 3]) -> Vector {
    Vector::new(a[0] as Real, a[1] as Real, a[2] as Real)
}

fn name_taken(text: &str, names: &Names, name: &Spanned<String>, field: &str) -> Result<(), SceneError> {
    if names.iter().any(|(n, _)| n == name.get_ref()) {
        return Err(refused(text, field, name, format!("a body named `{}` exists already", name.get_ref())));
    }
    Ok(())
}

/// The handle of the body called `name`, or a located error.
fn lookup(
    text: &str,
    names: &Names,
    name: &Spanned<String>,
    field: &str,
) -> Result<RigidBodyHandle, SceneError> {
    names.iter().find(|(n, _)| n == name.get_ref()).map(|(_, h)| *h).ok_or_else(|| {
        let known: Vec<&str> = names.iter().map(|(n, _)| n.as_str()).collect();
        refused(
            text,
            field,
            name,
            format!("no body named `{}` (bodies: {})", name.get_ref(), known.join(", ")),
        )
    })
}

/// Loads the MJCF rigid part into `world`; returns its named bodies, its
/// joints by name, and its gravity.
pub(crate) fn insert_mjcf(
    text: &str,
    base: &Path,
    table: &MjcfTable,
    world: &mut PhysicsWorld,
) -> Result<(Names, HashMap<String, ImpulseJointHandle>, Vector), SceneError> {
    let path = base.join(table.file.get_ref());
    if let Ok(xml) = std::fs::read_to_string(&path) {
        let folder = path.parent().unwrap_or(base);
        check_mjcf(&xml, &path, folder).map_err(|m| refused(text, "mjcf.file", &table.file, m))?;
    }
    let options = MjcfLoaderOptions {
        make_roots_fixed: table.fixed_root.unwrap_or(true),
        rigid_body_blueprint: RigidBodyBuilder::dynamic()
            .gyroscopic_forces_enabled(table.gyroscopic.unwrap_or(true))
            .can_sleep(false),
        ..Default::default()
    };
    let (robot, _) = MjcfRobot::from_file(&path, options).map_err(|e| {
        refused(text, "mjcf.file", &table.file, format!("cannot load `{}`: {e:#}", path.display()))
    })?;
    let gravity = robot.gravity;
    // (an intermediate body of a multi-joint MJCF body is massless by design)
    let body_names: Vec<(Option<String>, bool)> =
        robot.bodies.iter().map(|b| (b.name.clone(), b.is_intermediate)).collect();
    let mut joint_names: Vec<(usize, String)> =
        robot.joint_name_to_idx.iter().map(|(n, &i)| (i, n.clone())).collect();
    joint_names.sort();
    let handles =
        robot.insert_using_impulse_joints(&mut world.bodies, &mut world.colliders, &mut world.impulse_joints);
    let mut names = Names::new();
    for (k, ((name, intermediate), handle)) in body_names.into_iter().zip(&handles.bodies).enumerate().skip(1)
    {
        let Some(h) = handle else { continue };
        let rb = &mut world.bodies[h.body];
        rb.wake_up(true);
        // (rapier moves a dynamic body of zero mass by no force at all;
        // its mass is the colliders' once recomputed, as its step would)
        rb.recompute_mass_properties_from_colliders(&world.colliders);
        let mass = rb.mass();
        if rb.is_dynamic() && !intermediate && (mass.is_nan() || mass <= 0.0) {
            let which = name
                .as_ref()
                .map_or(format!("the unnamed body {k} (in file order)"), |n| format!("body `{n}`"));
            let message =
                format!("{}: {which} has no mass (its geoms and <inertial> give {mass} kg)", path.display());
            return Err(refused(text, "mjcf.file", &table.file, message));
        }
        if let Some(name) = name {
            names.push((name, h.body));
        }
    }
    let joints =
        joint_names.into_iter().filter_map(|(i, n)| handles.joints.get(i).map(|j| (n, j.joint))).collect();
    Ok((names, joints, gravity))
}

/// One `[[body]]`: the body and its collider.
pub(crate) fn insert_body(
    text: &str,
    b: &BodyTable,
    names: &mut Names,
    world: &mut PhysicsWorld,
) -> Result<(), SceneError> {
    name_taken(text, names, &b.name, "body.name")?;
    let position = finite3_or(text, &b.position, "body.position", [0.0; 3])?;
    let rotation = finite3_or(text, &b.rotation, "body.rotation", [0.0; 3])?;
    let builder = match b.kind {
        BodyKind::Dynamic => RigidBodyBuilder::dynamic(),
        BodyKind::Kinematic => RigidBodyBuilder::kinematic_velocity_based(),
        BodyKind::Fixed => RigidBodyBuilder::fixed(),
    };
    let builder = builder
        .pose(Pose::new(v3(position), v3(rotation)))
        .linvel(v3(finite3_or(text, &b.linvel, "body.linvel", [0.0; 3])?))
        .angvel(v3(finite3_or(text, &b.angvel, "body.angvel", [0.0; 3])?))
        .gyroscopic_forces_enabled(b.gyroscopic.unwrap_or(true))
        .can_sleep(false);
    let collider = collider_of(text, b)?;
    if collider.is_none() && b.kind == BodyKind::Dynamic {
        return Err(refused(
            text,
            "body.shape",
            &b.name,
            "a dynamic body needs a `shape` (its mass and inertia)",
        ));
    }
    let handle = world.insert_body(builder);
    if let Some(c) = collider {
        world.insert_collider(c, Some(handle));
    }
    names.push((b.name.get_ref().clone(), handle));
    Ok(())
}

fn collider_of(text: &str, b: &BodyTable) -> Result<Option<ColliderBuilder>, SceneError> {
    let Some(shape) = b.shape else {
        return match (&b.density, &b.mass) {
            (Some(d), _) => Err(refused(text, "body.density", d, "a density needs a `shape`")),
            (_, Some(m)) => Err(refused(text, "body.mass", m, "a mass needs a `shape`")),
            _ => Ok(None),
        };
    };
    let need = |x: &Option<Spanned<f64>>, field: &'static str| -> Result<Real, SceneError> {
        match x {
            Some(x) => Ok(checked(text, x, positive, field)? as Real),
            None => Err(refused(text, field, &b.name, format!("shape `{shape:?}` needs `{}`", &field[5..]))),
        }
    };
    let builder = match shape {
        ShapeKind::Ball => ColliderBuilder::ball(need(&b.radius, "body.radius")?),
        ShapeKind::Cylinder => ColliderBuilder::cylinder(
            need(&b.half_height, "body.half_height")?,
            need(&b.radius, "body.radius")?,
        ),
        ShapeKind::Capsule => ColliderBuilder::capsule_y(
            need(&b.half_height, "body.half_height")?,
            need(&b.radius, "body.radius")?,
        ),
        ShapeKind::Cuboid => {
            let h = b.half_extents.as_ref().ok_or_else(|| {
                refused(text, "body.half_extents", &b.name, "shape `cuboid` needs `half_extents`")
            })?;
            let e = finite3(text, h, "body.half_extents")?;
            if e.iter().any(|&x| x <= 0.0) {
                return Err(refused(text, "body.half_extents", h, "every half extent must be positive"));
            }
            ColliderBuilder::cuboid(e[0] as Real, e[1] as Real, e[2] as Real)
        }
    };
    Ok(Some(match (&b.density, &b.mass) {
        (Some(_), Some(m)) => {
            return Err(refused(text, "body.mass", m, "give `density` or `mass`, not both"))
        }
        (Some(d), None) => builder.density(checked(text, d, positive, "body.density")? as Real),
        (None, Some(m)) => builder.mass(checked(text, m, positive, "body.mass")? as Real),
        (None, None) => builder,
    }))
}

/// One `[[joint]]`.
pub(crate) fn insert_joint(
    text: &str,
    j: &JointTable,
    names: &Names,
    world: &mut PhysicsWorld,
) -> Result<ImpulseJointHandle, SceneError> {
    let b1 = lookup(text, names, &j.body1, "joint.body1")?;
    let b2 = lookup(text, names, &j.body2, "joint.body2")?;
    let a1 = v3(finite3_or(text, &j.anchor1, "joint.anchor1", [0.0; 3])?);
    let a2 = v3(finite3_or(text, &j.anchor2, "joint.anchor2", [0.0; 3])?);
    if j.kind != JointKind::Revolute {
        let extra = [
            ("joint.axis", j.axis.as_ref().map(Spanned::span)),
            ("joint.limits", j.limits.as_ref().map(Spanned::span)),
            ("joint.motor", j.motor.as_ref().map(Spanned::span)),
        ];
        if let Some((field, Some(span))) = extra.into_iter().find(|(_, s)| s.is_some()) {
            return Err(SceneError::at(
                text,
                field,
                span,
                format!("only a revolute joint takes `{}`", &field[6..]),
            ));
        }
    }
    let mut joint: GenericJoint = match j.kind {
        JointKind::Fixed => FixedJointBuilder::new().local_anchor1(a1).local_anchor2(a2).build().into(),
        JointKind::Spherical => {
            SphericalJointBuilder::new().local_anchor1(a1).local_anchor2(a2).build().into()
        }
        JointKind::Revolute => {
            let axis = j
                .axis
                .as_ref()
                .ok_or_else(|| refused(text, "joint.axis", &j.body2, "a revolute joint needs `axis`"))?;
            let a = finite3(text, axis, "joint.axis")?;
            if a.iter().all(|&x| x == 0.0) {
                return Err(refused(text, "joint.axis", axis, "the axis must not be zero"));
            }
            let mut r = RevoluteJointBuilder::new(v3(a).normalize()).local_anchor1(a1).local_anchor2(a2);
            if let Some(l) = &j.limits {
                let [lo, hi] = *l.get_ref();
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    return Err(refused(text, "joint.limits", l, "limits must be finite with min < max"));
                }
                r = r.limits([lo as Real, hi as Real]);
            }
            r.build().into()
        }
    };
    if let Some(m) = &j.motor {
        if m.get_ref().joint.is_some() {
            return Err(refused(
                text,
                "joint.motor.joint",
                m,
                "`joint` names an MJCF joint ([[mjcf.motor]] only)",
            ));
        }
        apply_motor(text, m.get_ref(), (m.span(), MotorAt::Joint), &mut joint)?;
    }
    if let Some(contacts) = j.contacts {
        joint.contacts_enabled = contacts;
    }
    check_assembled(text, j, world, (b1, b2), (vec_in(a1), vec_in(a2)))?;
    Ok(world.insert_impulse_joint(b1, b2, joint))
}

/// Where a motor table is written: a `[[joint]]`'s `motor` or a
/// `[[mjcf.motor]]`; its fields' paths in the scene.
#[derive(Clone, Copy)]
pub(crate) enum MotorAt {
    /// `[[joint]] motor = { .. }`.
    Joint,
    /// `[[mjcf.motor]]`.
    Mjcf,
}

impl MotorAt {
    /// The scene path of the motor's field `key`.
    ///
    /// # Panics
    /// For a key a motor table does not have (a bug of this file).
    fn field(self, key: &str) -> &'static str {
        match (self, key) {
            (Self::Joint, "target_velocity") => "joint.motor.target_velocity",
            (Self::Joint, "target_position") => "joint.motor.target_position",
            (Self::Joint, "stiffness") => "joint.motor.stiffness",
            (Self::Joint, "damping") => "joint.motor.damping",
            (Self::Joint, "max_torque") => "joint.motor.max_torque",
            (Self::Mjcf, "target_velocity") => "mjcf.motor.target_velocity",
            (Self::Mjcf, "target_position") => "mjcf.motor.target_position",
            (Self::Mjcf, "stiffness") => "mjcf.motor.stiffness",
            (Self::Mjcf, "damping") => "mjcf.motor.damping",
            (Self::Mjcf, "max_torque") => "mjcf.motor.max_torque",
            _ => unreachable!("a motor table has no field `{key}`"),
        }
    }
}

/// Sets a motor on the joint's rotation about its axis (rapier's `AngX`);
/// `at` is where the motor is written (for errors about it as a whole),
/// `table` the table it is written in (for its fields' paths).
pub(crate) fn apply_motor(
    text: &str,
    m: &MotorTable,
    (at, table): (std::ops::Range<usize>, MotorAt),
    joint: &mut GenericJoint,
) -> Result<(), SceneError> {
    let f = |key| table.field(key);
    let opt = |x: &Option<Spanned<f64>>, check: fn(&'static str, f64) -> _, field| {
        x.as_ref().map(|x| checked(text, x, check, field)).transpose()
    };
    let velocity = opt(&m.target_velocity, finite, f("target_velocity"))?;
    let position = opt(&m.target_position, finite, f("target_position"))?;
    let stiffness = opt(&m.stiffness, non_negative, f("stiffness"))?;
    let damping = opt(&m.damping, non_negative, f("damping"))?;
    let max = opt(&m.max_torque, positive, f("max_torque"))?;
    if velocity.is_none() && position.is_none() {
        return Err(SceneError::at(
            text,
            f("target_velocity"),
            at,
            "a motor needs `target_velocity` or `target_position`",
        ));
    }
    if position.is_some() && stiffness.is_none() {
        return Err(SceneError::at(text, f("stiffness"), at.clone(), "a position target needs `stiffness`"));
    }
    let Some(damping) = damping else {
        return Err(SceneError::at(text, f("damping"), at, "a motor needs `damping` (its velocity gain)"));
    };
    if damping == 0.0 && stiffness.unwrap_or(0.0) == 0.0 && velocity.unwrap_or(0.0) == 0.0 {
        // (rapier takes the inverse of zero gains as 0: no compliance, a
        // rigid row; with a target velocity a rigid speed drive, which the
        // plugin folds into the coupled step)
        return Err(SceneError::at(
            text,
            f("damping"),
            at,
            "a motor with zero `stiffness`, zero `damping` and no `target_velocity` is a rigid lock of the \
             joint in rapier; leave out the `motor` table for a free joint",
        ));
    }
    let r = |x: Option<f64>| x.unwrap_or(0.0) as Real;
    joint.set_motor(JointAxis::AngX, r(position), r(velocity), r(stiffness), damping as Real);
    if let Some(max) = max {
        joint.set_motor_max_force(JointAxis::AngX, max as Real);
    }
    Ok(())
}

/// The beam's base frame in its host's frame: `z` along `axis`, `x` along
/// `direction` less its part along `axis`. A `direction` along a non-zero
/// `axis` leaves `x` undefined; which of the two is wrong is known only
/// against the host's joints (U6, issue 14, L2: an `axis` turned onto the
/// `direction` was blamed on the direction), so the frame is then built
/// with some `x` normal to `axis` and the direction's error returned
/// beside it, for the caller to give once the joints are checked.
fn frame_of(text: &str, e: &BeamEntry) -> Result<(Pose, Option<SceneError>), SceneError> {
    let origin = finite3_or(text, &e.origin, "beam.origin", [0.0; 3])?;
    let z = Vector3::from(finite3(text, &e.axis, "beam.axis")?);
    let d = Vector3::from(finite3(text, &e.direction, "beam.direction")?);
    let z = z
        .try_normalize(1e-12)
        .ok_or_else(|| refused(text, "beam.axis", &e.axis, "the axis must not be zero"))?;
    if d.iter().all(|&x| x == 0.0) {
        return Err(refused(text, "beam.direction", &e.direction, "the direction must not be zero"));
    }
    let (x, along) = match (d - z * z.dot(&d)).try_normalize(1e-9 * d.norm()) {
        Some(x) => (x, None),
        None => {
            let axis_line = line_col(text, e.axis.span().start).0;
            let message = format!(
                "the direction {:?} is along the axis {:?} (`axis`, line {axis_line}): the beam lies along \
                 `direction`, normal to its `axis` (the spin axis)",
                e.direction.get_ref(),
                e.axis.get_ref()
            );
            let x = z
                .cross(&Vector3::x())
                .try_normalize(1e-6)
                .unwrap_or_else(|| z.cross(&Vector3::y()).normalize());
            (x, Some(refused(text, "beam.direction", &e.direction, message)))
        }
    };
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, z.cross(&x), z]));
    let rot = Rotation::from_xyzw(q.i as Real, q.j as Real, q.k as Real, q.w as Real);
    Ok((Pose::from_parts(v3(origin), rot), along))
}

/// A warning for a `[[beam]]` whose `direction` has a part along its
/// `axis` beyond the axis check's tolerance (`|cos| > 1e-6`, the
/// plugin's `AXIS_TOLERANCE`): [`frame_of`] removes it, so a coned blade
/// (precone) is laid flat in the plane normal to the axis.
pub(crate) fn skew_warning(e: &BeamEntry) -> Option<String> {
    let (z, d) = (Vector3::from(*e.axis.get_ref()), Vector3::from(*e.direction.get_ref()));
    let cos = z.dot(&d) / (z.norm() * d.norm());
    (cos.abs() > 1e-6).then(|| {
        format!(
            "{}: `direction` is {:.3} deg off the plane normal to `axis`; its part along `axis` was removed \
             (the beam lies in that plane: a precone is not modelled)",
            e.name.get_ref(),
            cos.asin().to_degrees()
        )
    })
}

/// The located beam error of a `[[beam]]` entry whose properties (or
/// section) or model the beam refuses: a refused count of modes at
/// `modes`, else at the properties.
fn beam_error(text: &str, e: &BeamEntry, error: &flexhub_beam::BeamError) -> SceneError {
    if let (flexhub_beam::BeamError::InvalidCount { name: "modes", .. }, Some(n)) = (error, &e.modes) {
        return refused(text, "beam.modes", n, error);
    }
    match (&e.properties, &e.section) {
        (Some(p), _) => refused(text, "beam.properties", p, error),
        (None, Some(s)) => refused(text, "beam.section", s, error),
        (None, None) => refused(text, "beam.name", &e.name, error),
    }
}

/// The model settings of a `[[beam]]`, for either builder.
struct Settings {
    modes: usize,
    model: Model,
    basis: Option<Basis>,
    design_rate: Option<f64>,
    damping: Option<f64>,
    integrator: Integrator,
}

/// The integrator of a `[[beam]]`: `integrator` and `rho_inf` (module
/// docs of the format, the crate's README).
fn integrator(text: &str, e: &BeamEntry) -> Result<Integrator, SceneError> {
    let game = "`rho_inf` is the game integrator's: it needs `integrator = \"game\"`";
    let word = e.integrator.as_ref().map(|w| (w, w.get_ref().as_str()));
    match (word, &e.rho_inf) {
        (None | Some((_, "midpoint")), None) => Ok(Integrator::ImplicitMidpoint),
        (None | Some((_, "midpoint")), Some(r)) => Err(refused(text, "beam.rho_inf", r, game)),
        (Some((_, "game")), None) => Ok(Integrator::game()),
        (Some((_, "game")), Some(r)) => {
            let rho_inf = flexhub_check::in_range("beam.rho_inf", *r.get_ref(), 0.0, 1.0)
                .map_err(|err| refused(text, "beam.rho_inf", r, err))?;
            Ok(Integrator::GeneralizedAlpha { rho_inf })
        }
        (Some((w, other)), _) => Err(refused(
            text,
            "beam.integrator",
            w,
            format!(
                "unknown integrator `{other}`: \"midpoint\" (the default) or \"game\" \
                 (generalized-alpha, dissipative at high frequency; `rho_inf`, default 0.6)"
            ),
        )),
    }
}

fn settings(text: &str, e: &BeamEntry) -> Result<Settings, SceneError> {
    let modes = match &e.modes {
        Some(n) => usize::try_from(*n.get_ref())
            .ok()
            .filter(|&n| n >= 1)
            .ok_or_else(|| refused(text, "beam.modes", n, "must be a positive whole number"))?,
        None => 4,
    };
    let model = match e.model {
        ModelWord::Stiffened => Model::Stiffened,
        ModelWord::Linear => Model::Linear,
    };
    let (basis, design_rate) = match (e.basis, &e.design_rate) {
        (BasisWord::Rotating, Some(rate)) => {
            (None, Some(checked(text, rate, non_negative, "beam.design_rate")?))
        }
        (BasisWord::Rotating, None) => {
            return Err(refused(text, "beam.design_rate", &e.name, "a rotating basis needs `design_rate`"))
        }
        (BasisWord::Static | BasisWord::Enriched, Some(rate)) => {
            return Err(refused(text, "beam.design_rate", rate, "`design_rate` needs `basis = \"rotating\"`"))
        }
        (BasisWord::Enriched, None) => (Some(Basis::Enriched), None),
        (BasisWord::Static, None) => (None, None),
    };
    let damping = match &e.damping {
        None => None,
        Some(z) => Some(match z.get_ref() {
            DampingValue::Ratio(r) => {
                non_negative("beam.damping", *r).map_err(|err| refused(text, "beam.damping", z, err))?
            }
            DampingValue::Preset(p) if p == "game" => flexhub_beam::GAME_DAMPING_RATIO,
            DampingValue::Preset(p) => {
                return Err(refused(
                    text,
                    "beam.damping",
                    z,
                    format!("unknown damping preset `{p}`: a ratio (0.05 is 5 % of critical) or \"game\""),
                ))
            }
        }),
    };
    Ok(Settings { modes, model, basis, design_rate, damping, integrator: integrator(text, e)? })
}

/// The built beam set to `integrator` (either builder's).
fn with_integrator(
    beam: Result<flexhub_beam::FlexBeam, flexhub_beam::BeamError>,
    integrator: Integrator,
) -> Result<flexhub_beam::FlexBeam, flexhub_beam::BeamError> {
    let mut beam = beam?;
    beam.set_integrator(integrator)?;
    Ok(beam)
}

/// The beam of a `[[beam]]` entry: from `[beam.properties]`, or from the
/// section-table scene `section` names (relative to `base`).
fn build_beam(text: &str, base: &Path, e: &BeamEntry) -> Result<flexhub_beam::FlexBeam, SceneError> {
    let s = settings(text, e)?;
    match (&e.properties, &e.section) {
        (Some(p), None) => {
            let props = p.get_ref().to_beam(text).map_err(|err| match err {
                SceneError::Invalid { file, line, column, field, message } => SceneError::Invalid {
                    file,
                    line,
                    column,
                    field: field.map(|f| f.replacen("beam.", "beam.properties.", 1)),
                    message,
                },
                other => other,
            })?;
            let mut builder: FlexBeamBuilder = props.builder().modes(s.modes).model(s.model);
            if let Some(b) = s.basis {
                builder = builder.basis(b);
            }
            if let Some(w) = s.design_rate {
                builder = builder.rotating_basis_at(w);
            }
            if let Some(z) = s.damping {
                builder = builder.damping(z);
            }
            with_integrator(builder.build(), s.integrator).map_err(|err| beam_error(text, e, &err))
        }
        (None, Some(file)) => {
            let path = base.join(file.get_ref());
            let link =
                SectionBeam::from_file(&path).map_err(|err| refused(text, "beam.section", file, err))?;
            let mut builder = SectionBuilder::new(&link).modes(s.modes).model(s.model);
            if let Some(b) = s.basis {
                builder = builder.basis(b);
            }
            if let Some(w) = s.design_rate {
                builder = builder.rotating_basis_at(w);
            }
            if let Some(z) = s.damping {
                builder = builder.damping(z);
            }
            with_integrator(builder.build(), s.integrator).map_err(|err| beam_error(text, e, &err))
        }
        (Some(_), Some(file)) => {
            Err(refused(text, "beam.section", file, "give either `section` or `[beam.properties]`, not both"))
        }
        (None, None) => {
            Err(refused(text, "beam.name", &e.name, "a beam needs `[beam.properties]` or `section`"))
        }
    }
}

/// One `[[beam]]`: builds the beam, hooks it to its host, and gives it
/// capsules when it has a `collider_radius`; with the error of a
/// `direction` along its `axis` ([`frame_of`]) to give after the joints'
/// check.
pub(crate) fn insert_beam(
    text: &str,
    base: &Path,
    e: &BeamEntry,
    names: &Names,
    world: &mut PhysicsWorld,
    beams: &mut FlexBodySet,
    contacts: &mut Option<FlexContactSet>,
) -> Result<(FlexBodyHandle, Option<SceneError>), SceneError> {
    let host = lookup(text, names, &e.host, "beam.host")?;
    let (frame, along) = frame_of(text, e)?;
    let beam = build_beam(text, base, e)?;
    let handle = beams.insert(beam, host, frame, &mut world.bodies, &world.colliders).map_err(|err| {
        let named = HandleNames { bodies: names, beams: &[], joints: &[] };
        refused(text, "beam.host", &e.host, name_handles(&err.to_string(), named))
    })?;
    if let Some(r) = &e.collider_radius {
        let radius = checked(text, r, positive, "beam.collider_radius")?;
        let set = match contacts {
            Some(set) => set,
            None => contacts.insert(
                FlexContactSet::new(FlexContactSettings::default())
                    .map_err(|err| refused(text, "beam.collider_radius", r, err))?,
            ),
        };
        let named = [(e.name.get_ref().clone(), handle)];
        set.insert(beams, &world.bodies, handle, FlexBodyShape::new(radius)).map_err(|err| {
            let named = HandleNames { bodies: names, beams: &named, joints: &[] };
            refused(text, "beam.collider_radius", r, name_handles(&err.to_string(), named))
        })?;
    }
    Ok((handle, along))
}
