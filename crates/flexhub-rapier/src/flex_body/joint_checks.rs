//! What [`FlexBodySet::step_world`](crate::FlexBodySet::step_world) checks
//! of a spin-axis host's impulse joints before the step (it is the one
//! call that sees them): no joint that welds the host, every beam's frame
//! `z` along the axis of a revolute joint of its host, and the explicit gain of that joint's
//! motor within the coupled step's stability bound (theory page, "Joint
//! motors", M3) when the coupled step does not fold the motor in
//! ([`super::motor`], M4-M7). Multibody joints are not read.

use super::checks::AXIS_TOLERANCE;
use super::motor::{coefficients, drives, folded_joint};
use super::set::{slot, Host, Slot};
use super::FlexBodySet;
use super::{FlexBody, FlexBodyError, FlexBodyHandle, FlexBodyWarning};
use crate::convert::{iso, vec_in, world_inertia};
use crate::rapier::dynamics::{
    ImpulseJoint, ImpulseJointHandle, ImpulseJointSet, JointAxesMask, JointMotor, RigidBody, RigidBodyHandle,
    RigidBodySet,
};
use crate::rapier::pipeline::PhysicsWorld;
use nalgebra::{Isometry3, Vector3};
use std::collections::HashMap;

/// The largest explicit motor gain per step, `G / J_N` (theory page,
/// "Joint motors"): past it the step-to-step alternating error of the hub
/// rate grows by `|1 - G / J_N| > 1` per step.
pub const MOTOR_GAIN_LIMIT: f64 = 2.0;

/// Which of `joint`'s three rotations are free (not locked).
fn free_rotations(joint: &ImpulseJoint) -> Vec3Mask {
    [JointAxesMask::ANG_X, JointAxesMask::ANG_Y, JointAxesMask::ANG_Z]
        .map(|m| !joint.data.locked_axes.contains(m))
}

/// The host's free rotation axis of `joint` (world, unit) when the joint
/// leaves exactly one rotation free (a revolute joint), else `None`.
fn revolute_axis(joint: &ImpulseJoint, on_body1: bool, rb: &RigidBody) -> Option<(usize, Vector3<f64>)> {
    let data = &joint.data;
    let free = free_rotations(joint);
    if free.iter().filter(|&&f| f).count() != 1 {
        return None;
    }
    let k = free.iter().position(|&f| f)?;
    let frame = if on_body1 { &data.local_frame1 } else { &data.local_frame2 };
    let local = iso(frame).rotation * Vector3::ith(k, 1.0);
    Some((k, iso(rb.position()).rotation * local))
}

type Vec3Mask = [bool; 3];

impl FlexBodySet {
    /// What [`FlexBodySet::step_world`] checks of the joints before each
    /// step, on demand (a scene loader calls it once its joints are in, so
    /// that a frame the coupled step cannot honour is refused before the
    /// first step): for every dynamic spin-axis host, no enabled impulse
    /// joint that locks all its rotations ([`FlexBodyError::HostWelded`]);
    /// for each of its enabled revolute impulse joints, every beam's frame `z` along the
    /// joint's free axis ([`FlexBodyError::FrameOffJointAxis`]) and its
    /// origin on the axis line ([`FlexBodyError::OriginOffJointAxis`]);
    /// a motor on that axis that the step does not fold in (theory page,
    /// "Joint motors": to a dynamic body, or a second motor on the host) whose explicit gain per step passes
    /// [`MOTOR_GAIN_LIMIT`] at the world's `dt` is returned as a warning
    /// (an error in strict mode).
    ///
    /// # Errors
    /// The first of those found.
    pub fn check_joints(&self, world: &PhysicsWorld) -> Result<Vec<FlexBodyWarning>, FlexBodyError> {
        let substeps = match world.integration_parameters.num_solver_iterations {
            0 => 4,
            n => n,
        };
        let dt = f64::from(world.integration_parameters.dt);
        check_hosts(world, &self.hosts, &self.slots, (dt, substeps), self.strict)
    }
}

/// [`check_joints`] for every dynamic spin-axis host: the motor warnings,
/// or the first error (in `strict` mode a motor warning is one).
pub(super) fn check_hosts(
    world: &PhysicsWorld,
    hosts: &HashMap<RigidBodyHandle, Host>,
    slots: &[Slot],
    step: (f64, usize),
    strict: bool,
) -> Result<Vec<FlexBodyWarning>, FlexBodyError> {
    let mut motors = Vec::new();
    for (&body, host) in hosts {
        let Some(rb) = world.bodies.get(body) else { continue };
        if rb.is_dynamic() && !host.is_free(rb) {
            if let Some(warning) =
                check_joints(&world.bodies, &world.impulse_joints, body, host, slots, step)?
            {
                if strict {
                    return Err(warning.into_error());
                }
                motors.push(warning);
            }
        }
    }
    Ok(motors)
}

/// Checks `host`'s beams against its enabled impulse joints (module docs):
/// [`FlexBodyError::HostWelded`] for a joint that locks every rotation of
/// the host; [`FlexBodyError::FrameOffJointAxis`] for a frame whose `z` is not along
/// a revolute joint's axis; [`FlexBodyWarning::MotorGainTooHigh`] (the
/// first) for a motor on that axis whose explicit gain passes [`MOTOR_GAIN_LIMIT`].
pub(super) fn check_joints(
    bodies: &RigidBodySet,
    joints: &ImpulseJointSet,
    body: RigidBodyHandle,
    host: &Host,
    slots: &[Slot],
    (h, substeps): (f64, usize),
) -> Result<Option<FlexBodyWarning>, FlexBodyError> {
    let Some(rb) = bodies.get(body) else { return Ok(None) };
    let mut warning = None;
    let pose = iso(rb.position());
    // (the motor the coupled step folds in is implicit: no gain bound)
    let folded = folded_joint(bodies, joints, body);
    for (b1, b2, handle, joint) in joints.attached_joints(body) {
        if b1 == b2 || !joint.data.is_enabled() {
            continue;
        }
        if free_rotations(joint).iter().all(|&f| !f) {
            if let Some(&beam) = host.beams.first() {
                return Err(FlexBodyError::HostWelded { beam, body, joint: handle });
            }
        }
        let Some((k, axis)) = revolute_axis(joint, b1 == body, rb) else { continue };
        if let (true, Some(&beam)) = (motor_locks(joint, k), host.beams.first()) {
            return Err(FlexBodyError::MotorLocksJoint { beam, body, joint: handle });
        }
        let local = if b1 == body { &joint.data.local_frame1 } else { &joint.data.local_frame2 };
        let anchor = (pose * iso(local)).translation.vector;
        for &beam in &host.beams {
            let Some(b) = slot(slots, beam) else { continue };
            let z = (pose * b.frame).rotation * Vector3::z();
            let cos = z.dot(&axis);
            if cos.abs() < 1.0 - AXIS_TOLERANCE {
                return Err(FlexBodyError::FrameOffJointAxis {
                    beam,
                    body,
                    joint: handle,
                    cos: cos.abs(),
                    frame_z: [z.x, z.y, z.z],
                    joint_axis: [axis.x, axis.y, axis.z],
                });
            }
            check_origin(b, (beam, body, handle), &(pose * b.frame).translation.vector, (&anchor, &axis))?;
        }
        let other = bodies.get(if b1 == body { b2 } else { b1 });
        if folded == Some(handle) {
            continue;
        }
        if let Err((gain, limit_dt)) =
            check_motor(joint, k, (rb, &pose, &axis), other, host, slots, (h, substeps))
        {
            warning = warning.or(Some(FlexBodyWarning::MotorGainTooHigh {
                body,
                joint: handle,
                gain,
                dt: h,
                limit_dt,
            }));
        }
    }
    Ok(warning)
}

/// [`FlexBodyError::OriginOffJointAxis`] for a beam whose frame origin `o`
/// (world) lies farther from the joint's axis line (through `anchor`
/// along the unit `axis`) than the axis check allows the tip to move: the
/// angle `sqrt(2 AXIS_TOLERANCE)` times the beam's reach.
fn check_origin(
    b: &FlexBody,
    (beam, body, joint): (FlexBodyHandle, RigidBodyHandle, ImpulseJointHandle),
    o: &Vector3<f64>,
    (anchor, axis): (&Vector3<f64>, &Vector3<f64>),
) -> Result<(), FlexBodyError> {
    let r = o - anchor;
    let distance = (r - axis * axis.dot(&r)).norm();
    let p = b.beam.parameters();
    let tolerance = (2.0 * AXIS_TOLERANCE).sqrt() * (p.hub_radius + p.length);
    if distance <= tolerance {
        return Ok(());
    }
    Err(FlexBodyError::OriginOffJointAxis {
        beam,
        body,
        joint,
        distance,
        tolerance,
        joint_axis: [axis.x, axis.y, axis.z],
    })
}

/// The motor check of [`check_joints`]: `Err((gain, dt limit))` when the
/// motor on the free axis `k` has an explicit gain `G / J_N` above
/// [`MOTOR_GAIN_LIMIT`] (theory page, "Joint motors").
/// Whether the enabled motor on the joint's free rotation `k` has zero
/// stiffness, zero damping and a zero target velocity (and a positive
/// force bound): rapier's motor row then takes the inverse of its zero
/// coefficients as 0, i.e. no compliance, and holds the joint's rate at
/// the target velocity, zero: a rigid lock (`MotorModel::combine_coefficients`,
/// rapier 0.36). (With a target velocity it is a rigid speed drive instead:
/// folded when the joint's other body is fixed or kinematic, M4-M7;
/// otherwise checked as an explicit motor, whose gain `J / J_N` no step
/// lowers.)
fn motor_locks(joint: &ImpulseJoint, k: usize) -> bool {
    let data = &joint.data;
    let mask = [JointAxesMask::ANG_X, JointAxesMask::ANG_Y, JointAxesMask::ANG_Z][k];
    let motor = &data.motors[3 + k];
    data.motor_axes.contains(mask)
        && motor.stiffness == 0.0
        && motor.damping == 0.0
        && motor.target_vel == 0.0
        && motor.max_force > 0.0
}

fn check_motor(
    joint: &ImpulseJoint,
    k: usize,
    (rb, pose, a): (&RigidBody, &Isometry3<f64>, &Vector3<f64>),
    other: Option<&RigidBody>,
    host: &Host,
    slots: &[Slot],
    (h, substeps): (f64, usize),
) -> Result<(), (f64, f64)> {
    let data = &joint.data;
    let mask = [JointAxesMask::ANG_X, JointAxesMask::ANG_Y, JointAxesMask::ANG_Z][k];
    let motor = &data.motors[3 + k];
    if !data.motor_axes.contains(mask) || !drives(motor) || motor.max_force <= 0.0 {
        return Ok(());
    }
    let Some(&first) = host.beams.first() else { return Ok(()) };
    let Some(b0) = slot(slots, first) else { return Ok(()) };
    let o = (pose * b0.frame).translation.vector;
    // The inertia rapier's motor row sees about the joint axis (the rigid
    // beams folded in), the other body's in series when it is dynamic.
    let axial = |body: &RigidBody| {
        let c = vec_in(body.center_of_mass());
        a.dot(&(world_inertia(body) * a)) + f64::from(body.mass()) * a.cross(&(c - o)).norm_squared()
    };
    let j = axial(rb);
    let j_motor = match other {
        Some(o) if o.is_dynamic() && axial(o) > 0.0 => 1.0 / (1.0 / j + 1.0 / axial(o)),
        _ => j,
    };
    let fast = fast_inertia(j, host, slots);
    let gain = |h: f64| motor_gain(motor, j_motor, (h, substeps)) / fast;
    let g = gain(h);
    if g <= MOTOR_GAIN_LIMIT {
        return Ok(());
    }
    // The longest step within the limit (the gain grows with h): bisection.
    let (mut lo, mut hi) = (0.0, h);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if gain(mid) > MOTOR_GAIN_LIMIT {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Err((g, lo))
}

/// The angular-momentum impulse rapier's motor applies per unit rate
/// error in one step, `G` \[kg m^2\]: its soft velocity row, solved once
/// in each of the `N` substeps of `h / N`, removes the fraction `f` of the
/// error ([`coefficients`]: `s / (1 + s)` acceleration-based, `s / (s + J)`
/// force-based, `s = h_s (h_s k + c)`; 1 for zero gains, a rigid row);
/// over the step `1 - (1 - f)^N` of it, on the inertia `J` the row sees.
fn motor_gain(motor: &JointMotor, j: f64, (h, substeps): (f64, usize)) -> f64 {
    let n = substeps.max(1);
    let f = coefficients(motor, j, h / n as f64).1;
    j * (1.0 - (1.0 - f).powi(n as i32))
}

/// The inertia the coupled step gives a step-to-step alternating impulse
/// about the axis, `J_N = J - sum_b p1^T M^{-1} p1` \[kg m^2\]: for a
/// motion alternating every step the midpoint deflection
/// `q_bar = (q_k + q_k+1)/2` is zero, so stiffness and damping drop out
/// of (H4, H5), the conjugate momentum stays put and the modes answer the
/// hub's rate as free masses, `M v_bar = -Omega_bar c`. What is left is
/// the host's own inertia plus the part of the rigid beams' that the
/// retained modes do not represent (at least the host's own, Bessel).
pub(super) fn fast_inertia(j: f64, host: &Host, slots: &[Slot]) -> f64 {
    let mut fast = j;
    for &handle in &host.beams {
        let Some(b) = slot(slots, handle) else { continue };
        let (p1, m_inv) = (&b.beam.matrices().load_moment, b.beam.mass_inverse());
        for r in 0..p1.len() {
            for c in 0..p1.len() {
                fast -= p1[r] * m_inv[(r, c)] * p1[c];
            }
        }
    }
    fast
}
