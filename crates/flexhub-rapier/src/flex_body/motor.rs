//! A spin-axis host's joint motor folded into the coupled spin balance
//! (theory page, "Joint motors", M4-M7): rapier's own motor law, solved
//! with the hub rate instead of after the coupled step.
//!
//! [`FlexBodySet::step_world`](crate::FlexBodySet::step_world) reads the
//! motor ([`fold_motors`]), the coupled step solves its impulse with the
//! rate ([`MotorLaw`], in the balance of `dynamic_step`), and the motor
//! is switched off for rapier's step and restored right after
//! ([`FoldedMotor::switch_off`], [`FoldedMotor::restore`]), so that it
//! acts once, implicitly.

use super::set::{Host, Slot};
use crate::convert::{iso, vec_in, vec_out};
use crate::rapier::dynamics::{
    ImpulseJoint, ImpulseJointHandle, ImpulseJointSet, JointAxesMask, JointMotor, MotorModel, RigidBody,
    RigidBodyHandle, RigidBodySet,
};
use crate::rapier::pipeline::PhysicsWorld;
use nalgebra::Vector3;
use std::collections::HashMap;

/// The motor's impulse as a function of the trial hub rate `w` (M6):
/// `lambda(w) = at_cur + slope (w - omega_cur)`, clamped to `+-limit`,
/// along the joint axis; the host takes `-along lambda` about its axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct MotorLaw {
    /// The impulse at the rate rapier holds \[kg m^2/s\].
    pub(super) at_cur: f64,
    /// `d lambda / d w` below the bound \[kg m^2\].
    pub(super) slope: f64,
    /// `sigma (n . a)`: the host's axial impulse is `-along lambda`.
    pub(super) along: f64,
    /// The largest impulse, `max_force h` \[kg m^2/s\].
    pub(super) limit: f64,
}

impl MotorLaw {
    /// The impulse at the trial rate `w`, held at its bound `limit` (M7),
    /// and its derivative in `w` (zero at the bound).
    pub(super) fn impulse(&self, w: f64, omega_cur: f64) -> (f64, f64) {
        let lambda = self.at_cur + self.slope * (w - omega_cur);
        if lambda.abs() > self.limit {
            (self.limit.copysign(lambda), 0.0)
        } else {
            (lambda, self.slope)
        }
    }
}

/// The motor of a host's revolute joint that the coupled step takes (M4-M7).
#[derive(Debug, Clone, Copy)]
pub(super) struct FoldedMotor {
    joint: ImpulseJointHandle,
    /// The joint axis' index among the joint's degrees of freedom (3 + k).
    dof: usize,
    /// The law the step solves.
    pub(super) law: MotorLaw,
    /// The impulse the step solved (set by the step) \[kg m^2/s\].
    pub(super) impulse: Option<f64>,
    /// The motor as the user set it, restored after rapier's step.
    saved: (JointAxesMask, JointMotor),
}

/// The bit of a joint's angular degree of freedom `k`.
fn angular_mask(k: usize) -> JointAxesMask {
    [JointAxesMask::ANG_X, JointAxesMask::ANG_Y, JointAxesMask::ANG_Z][k]
}

/// The free rotation `k` of `joint` if it leaves exactly one free and
/// drives it with a motor that acts (stiffness or damping, a positive
/// force bound): the motor the fold can take.
pub(super) fn driven_axis(joint: &ImpulseJoint) -> Option<usize> {
    let data = &joint.data;
    let free: Vec3Mask = [0, 1, 2].map(|k| !data.locked_axes.contains(angular_mask(k)));
    if !data.is_enabled() || free.iter().filter(|&&f| f).count() != 1 {
        return None;
    }
    let k = free.iter().position(|&f| f)?;
    let motor = &data.motors[3 + k];
    (data.motor_axes.contains(angular_mask(k)) && drives(motor) && motor.max_force > 0.0).then_some(k)
}

/// Whether a motor drives its axis (rather than lock it): stiffness or
/// damping, or zero gains with a target velocity, which rapier solves as a
/// rigid row ([`coefficients`]: no compliance), a rigid speed drive. Zero
/// gains and no target velocity lock the joint
/// ([`FlexBodyError::MotorLocksJoint`](crate::FlexBodyError::MotorLocksJoint)).
pub(super) fn drives(motor: &JointMotor) -> bool {
    motor.stiffness > 0.0 || motor.damping > 0.0 || motor.target_vel != 0.0
}

type Vec3Mask = [bool; 3];

/// The joint whose motor the fold takes for `body`: the first of its
/// enabled impulse joints ([`ImpulseJointSet::attached_joints`]' order)
/// with a motor on its one free rotation ([`driven_axis`]) to a body that
/// is not dynamic (fixed or kinematic: it takes the joint's reaction, the
/// force that moves the host's centre included). Other motors on the host
/// stay rapier's (explicit, `check_joints`' gain bound).
pub(super) fn folded_joint(
    bodies: &RigidBodySet,
    joints: &ImpulseJointSet,
    body: RigidBodyHandle,
) -> Option<ImpulseJointHandle> {
    joints.attached_joints(body).find_map(|(b1, b2, handle, joint)| {
        let k = driven_axis(joint).filter(|_| b1 != b2)?;
        let other = if joint.body1() == body { joint.body2() } else { joint.body1() };
        if bodies.get(other)?.is_dynamic() {
            return None;
        }
        row_inertia(bodies, (b1, b2), &axis_of(bodies, joint, b1, k)?).map(|_| handle)
    })
}

/// The smallest share `A` of the start rate's error the fold's law leaves
/// after a step on the rigid row (M5): a motor whose rigid map has
/// `A <= MAP_FLOOR` (rapier's substeps remove the whole error, or reverse
/// it by `|A|`) is taken as the law with `A = MAP_FLOOR` (its `D` at most
/// `1e6 J_row`), which leaves the rigid rate off rapier's by at most
/// `(|A| + MAP_FLOOR) |u_0 - v_eff|`.
pub(super) const MAP_FLOOR: f64 = 1e-6;

/// The world axis of the joint's free rotation `k` (frame 1's).
fn axis_of(
    bodies: &RigidBodySet,
    joint: &ImpulseJoint,
    b1: RigidBodyHandle,
    k: usize,
) -> Option<Vector3<f64>> {
    let p1 = iso(bodies.get(b1)?.position()) * iso(&joint.data.local_frame1);
    Some(p1.rotation * Vector3::ith(k, 1.0))
}

/// `n . I^-1 n` of a dynamic body (rapier's effective world inverse inertia), 0 otherwise.
fn mobility(rb: &RigidBody, n: &Vector3<f64>) -> f64 {
    if !rb.is_dynamic() {
        return 0.0;
    }
    let v = vec_out(n);
    f64::from(v.dot(rb.mass_properties().effective_world_inv_inertia * v))
}

/// The inertia rapier's motor row sees, `1 / (n . I1^-1 n + n . I2^-1 n)`.
fn row_inertia(
    bodies: &RigidBodySet,
    (b1, b2): (RigidBodyHandle, RigidBodyHandle),
    n: &Vector3<f64>,
) -> Option<f64> {
    let m = mobility(bodies.get(b1)?, n) + mobility(bodies.get(b2)?, n);
    (m > 0.0 && m.is_finite()).then(|| 1.0 / m)
}

/// rapier's motor on a rigid row of inertia `row` over one step of `h` in
/// `substeps` (M4): the end relative rate `u_N = A u_0 + B` for the start
/// rate `u_0`, the joint angle's distance to the target `d0` (wrapped, at
/// the step's start). Each substep of `h_s` solves the soft row once,
/// removing the fraction `f` of its error `e = u - v_t + erp d`, then
/// moves the angle by `h_s u` (the stabilisation pass after it leaves a
/// lone soft row at its fixed point).
pub(super) fn rapier_map(motor: &JointMotor, row: f64, d0: f64, (h, substeps): (f64, usize)) -> (f64, f64) {
    let n = substeps.max(1);
    let hs = h / n as f64;
    let v_t = f64::from(motor.target_vel);
    let (erp, f) = coefficients(motor, row, hs);
    // u = a_u u_0 + b_u, d = a_d u_0 + b_d
    let (mut a_u, mut b_u, mut a_d, mut b_d) = (1.0, 0.0, 0.0, d0);
    for _ in 0..n {
        let (e_a, e_b) = (a_u + erp * a_d, b_u - v_t + erp * b_d);
        a_u -= f * e_a;
        b_u -= f * e_b;
        a_d += hs * a_u;
        b_d += hs * b_u;
    }
    (a_u, b_u)
}

/// rapier's soft-row coefficients of one substep of `hs` (M4): the angle
/// gain `erp = k / (h_s k + c)` \[1/s\] and the fraction `f` of the error
/// one solve removes, `s / (1 + s)` (acceleration-based) or `s / (s + J)`
/// (force-based, `J` the row's inertia), `s = h_s (h_s k + c)`, written as
/// rapier computes them (`MotorModel::combine_coefficients`, rapier 0.36):
/// `f = 1 / (1 + cfm)` with `cfm = inv(s)` (force-based `J inv(s)`) and
/// `inv(x) = 0` for `|x| <= 1e-20`. So zero gains leave no compliance,
/// `f = 1`: a rigid row (a speed drive to the target velocity), not the
/// limit `f -> 0` of small gains.
pub(super) fn coefficients(motor: &JointMotor, row: f64, hs: f64) -> (f64, f64) {
    let (k, c) = (f64::from(motor.stiffness), f64::from(motor.damping));
    let inv = |x: f64| if x.abs() <= 1e-20 { 0.0 } else { 1.0 / x };
    let cfm = inv(hs * (hs * k + c));
    let f = match motor.model {
        MotorModel::AccelerationBased => 1.0 / (1.0 + cfm),
        MotorModel::ForceBased => 1.0 / (1.0 + row * cfm),
    };
    (k * inv(hs * k + c), f)
}

/// The joint angle about its free axis `k` as rapier's motor row reads it
/// (`2 asin` of the relative rotation's component, frame 1 to frame 2),
/// less the motor's target, wrapped to the shorter way.
fn angle_to_target(
    bodies: &RigidBodySet,
    joint: &ImpulseJoint,
    (b1, b2): (RigidBodyHandle, RigidBodyHandle),
    k: usize,
) -> Option<f64> {
    let q1 = (iso(bodies.get(b1)?.position()) * iso(&joint.data.local_frame1)).rotation;
    let q2 = (iso(bodies.get(b2)?.position()) * iso(&joint.data.local_frame2)).rotation;
    let err = q1.inverse() * q2;
    let sign = q1.coords.dot(&q2.coords).signum();
    let angle = 2.0 * (sign * err.imag()[k]).clamp(-1.0, 1.0).asin();
    let d = angle - f64::from(joint.data.motors[3 + k].target_pos);
    let tau = std::f64::consts::TAU;
    let other = d - d.signum() * tau;
    Some(if d.abs() < other.abs() { d } else { other })
}

impl FoldedMotor {
    /// The fold of `joint`'s motor on its free axis `k` for the host `body`
    /// with the spin axis `a` (world) (M6).
    fn of(
        bodies: &RigidBodySet,
        (handle, joint, k): (ImpulseJointHandle, &ImpulseJoint, usize),
        body: RigidBodyHandle,
        a: &Vector3<f64>,
        step: (f64, usize),
    ) -> Option<Self> {
        let (b1, b2) = (joint.body1(), joint.body2());
        let (sigma, other) = if b2 == body { (1.0, b1) } else { (-1.0, b2) };
        let n = axis_of(bodies, joint, b1, k)?;
        let row = row_inertia(bodies, (b1, b2), &n)?;
        let motor = &joint.data.motors[3 + k];
        let d0 = if motor.stiffness > 0.0 { angle_to_target(bodies, joint, (b1, b2), k)? } else { 0.0 };
        let (map_a, map_b) = rapier_map(motor, row, d0, step);
        // lambda = D (u - v_eff) reproduces u_N on the rigid row (M5)
        let floor = map_a.max(MAP_FLOOR);
        let d = row * (1.0 - floor) / floor;
        let v_eff = map_b / (1.0 - map_a);

        let (host, rb_other) = (bodies.get(body)?, bodies.get(other)?);
        // the other body answers the impulse as rapier's row has it
        let d_other = d / (1.0 + d * mobility(rb_other, &n));
        let u_cur = sigma * n.dot(&(vec_in(host.angvel()) - vec_in(rb_other.angvel())));
        let along = sigma * n.dot(a);
        let law = MotorLaw {
            at_cur: d_other * (u_cur - v_eff),
            slope: d_other * along,
            along,
            limit: f64::from(motor.max_force) * step.0,
        };
        let saved = (joint.data.motor_axes, *motor);
        Some(Self { joint: handle, dof: 3 + k, law, impulse: None, saved })
    }

    /// Switches the motor off for rapier's step (the joint's other body is
    /// fixed or kinematic: the reaction is its own).
    pub(super) fn switch_off(&self, world: &mut PhysicsWorld) {
        if self.impulse.is_none() {
            return;
        }
        if let Some(joint) = world.impulse_joints.get_mut(self.joint, false) {
            joint.data.motor_axes.remove(angular_mask(self.dof - 3));
        }
    }

    /// Puts the motor back exactly as the user set it.
    pub(super) fn restore(&self, world: &mut PhysicsWorld) {
        if self.impulse.is_none() {
            return;
        }
        if let Some(joint) = world.impulse_joints.get_mut(self.joint, false) {
            joint.data.motor_axes = self.saved.0;
            joint.data.motors[self.dof] = self.saved.1;
        }
    }
}

/// Reads the motor each dynamic spin-axis host's step folds (its first
/// [`folded_joint`]) into [`Host::motor`], with the host's first beam's
/// axis.
pub(super) fn fold_motors(
    world: &PhysicsWorld,
    hosts: &mut HashMap<RigidBodyHandle, Host>,
    slots: &[Slot],
    step: (f64, usize),
) {
    for (&body, host) in hosts.iter_mut() {
        host.motor = None;
        let Some(rb) = world.bodies.get(body) else { continue };
        if !rb.is_dynamic() || host.is_free(rb) {
            continue;
        }
        let Some(b) = host.beams.first().and_then(|&h| super::set::slot(slots, h)) else { continue };
        let a = (iso(rb.position()) * b.frame).rotation * Vector3::z();
        let Some(handle) = folded_joint(&world.bodies, &world.impulse_joints, body) else { continue };
        let Some(joint) = world.impulse_joints.get(handle) else { continue };
        let Some(k) = driven_axis(joint) else { continue };
        host.motor = FoldedMotor::of(&world.bodies, (handle, joint, k), body, &a, step);
    }
}

#[cfg(test)]
mod tests {
    //! The fold's law against rapier's own motor on a rigid hub (M5): one
    //! rapier step of a ball on a revolute joint with the motor, against
    //! the rate the law gives the rigid balance `J (w - w_0) = -along lambda(w)`
    //! with `J` the row's inertia.
    use super::*;
    use crate::rapier::prelude::*;

    const DT: f64 = 1.0 / 60.0;
    const SUBSTEPS: usize = 4;

    /// (hub rate after rapier's step, the law's rate, the bound of their
    /// difference) for a hub started at `w0` about world z, the other body
    /// fixed or a free ball (`dynamic`), the hub the joint's body 2 or 1
    /// (`hub_second`), turned by `angle` about z at the start. The bound: rapier's `f32` (64 roundings of the
    /// largest rate) and, for a position motor, its linearised rotation,
    /// which turns by `2 atan(h_s u / 2)` per substep instead of `h_s u`
    /// (off by at most `(h_s u)^3 / 12`), each reaching the rate through
    /// `erp f` in that substep and the later ones.
    fn rates(
        joint: RevoluteJointBuilder,
        w0: Real,
        dynamic: bool,
        hub_second: bool,
        angle: Real,
    ) -> (f64, f64, f64) {
        // (the balls overlap: no contact between them)
        let joint = joint.contacts_enabled(false);
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = DT as Real;
        let other = if dynamic { RigidBodyBuilder::dynamic() } else { RigidBodyBuilder::fixed() };
        let other = world.insert_body(other.gyroscopic_forces_enabled(false));
        world.insert_collider(ColliderBuilder::ball(0.5).density(50.0), Some(other));
        let hub = world.insert_body(
            RigidBodyBuilder::dynamic()
                .angvel(Vector::new(0.0, 0.0, w0))
                .rotation(Vector::new(0.0, 0.0, angle))
                .gyroscopic_forces_enabled(false),
        );
        world.insert_collider(ColliderBuilder::ball(0.3).density(100.0), Some(hub));
        let handle = if hub_second {
            world.insert_impulse_joint(other, hub, joint)
        } else {
            world.insert_impulse_joint(hub, other, joint)
        };
        let j = world.impulse_joints.get(handle).expect("joint");
        let k = driven_axis(j).expect("a motor");
        let a = super::Vector3::z();
        let fold = FoldedMotor::of(&world.bodies, (handle, j, k), hub, &a, (DT, SUBSTEPS)).expect("folded");
        let rb = &world.bodies[hub];
        let inertia = 1.0 / mobility(rb, &a);
        let law = fold.law;
        let w_cur = f64::from(w0);
        // the rigid balance, linear below the bound; at it, the bound's impulse
        let mut w = w_cur - law.along * law.at_cur / (inertia + law.along * law.slope);
        let (lambda, slope) = law.impulse(w, w_cur);
        if slope == 0.0 {
            w = w_cur - law.along * lambda / inertia;
        }
        let motor = world.impulse_joints.get(handle).expect("joint").data.motors[3 + k];
        let hs = DT / SUBSTEPS as f64;
        let row = 1.0 / (mobility(rb, &a) + mobility(&world.bodies[other], &a));
        let (erp, f) = coefficients(&motor, row, hs);
        let (map_a, _) = rapier_map(&motor, row, 0.0, (DT, SUBSTEPS));
        world.step();
        let rapier = f64::from(world.bodies[hub].angvel().z);
        let u = rapier.abs().max(w.abs()).max(w_cur.abs()) + law_rate_of(&world, other);
        let n = SUBSTEPS as f64;
        // (a law at the floor: off rapier's by (floor - A) |u_0 - v_eff|, with
        // u_0 - v_eff = (u_0 - u_N) / (1 - A) on the rigid row)
        let floor = (MAP_FLOOR - map_a).max(0.0) * (w_cur - rapier).abs() / (1.0 - map_a);
        let bound = 64.0 * f64::from(Real::EPSILON) * u
            + n * (n + 1.0) / 2.0 * erp * f * (hs * u).powi(3) / 12.0
            + floor;
        (rapier, w, bound)
    }

    /// The other body's rate about z after the step (it moves the relative rate).
    fn law_rate_of(world: &PhysicsWorld, other: RigidBodyHandle) -> f64 {
        f64::from(world.bodies[other].angvel().z).abs()
    }

    #[test]
    fn the_law_gives_rapiers_own_motor_on_a_rigid_hub() {
        let builders = [
            RevoluteJointBuilder::new(Vector::Z).motor_velocity(6.0, 2.0),
            RevoluteJointBuilder::new(Vector::Z).motor_velocity(-3.0, 400.0),
            RevoluteJointBuilder::new(Vector::Z).motor_position(0.3, 200.0, 30.0),
            RevoluteJointBuilder::new(Vector::Z).motor(1.0, 0.2, 2.0e3, 4.0e2),
            RevoluteJointBuilder::new(Vector::Z)
                .motor_velocity(6.0, 50.0)
                .motor_model(MotorModel::ForceBased),
            RevoluteJointBuilder::new(Vector::Z)
                .motor_position(-0.5, 1.0e3, 10.0)
                .motor_model(MotorModel::ForceBased),
            // rapier's substeps reverse the rate's error (A = -5.3e-4: the
            // servo of tests/hook_servo.rs' scan at d = 1e3)
            RevoluteJointBuilder::new(Vector::Z).motor_position(0.3, 2.0e3, 1.0e3),
            // saturated in every substep
            RevoluteJointBuilder::new(Vector::Z).motor_velocity(6.0, 50.0).motor_max_force(1.0),
            // zero gains: rapier's rigid row, a speed drive (A = 0, taken at the floor)
            RevoluteJointBuilder::new(Vector::Z).motor_velocity(6.0, 0.0),
            RevoluteJointBuilder::new(Vector::Z)
                .motor_velocity(-2.0, 0.0)
                .motor_model(MotorModel::ForceBased),
        ];
        for (i, joint) in builders.into_iter().enumerate() {
            let cases = [(false, true), (false, false), (true, true), (true, false)];
            // (the hub started turned by 0 and 0.2 rad: the joint angle's sign)
            for ((dynamic, hub_second), angle) in cases.into_iter().flat_map(|c| [(c, 0.0), (c, 0.2)]) {
                let (rapier, law, bound) = rates(joint, 1.0, dynamic, hub_second, angle);
                let what = format!(
                    "motor {i}, other body dynamic {dynamic}, hub second {hub_second}, angle {angle}"
                );
                assert!((rapier - law).abs() <= bound, "{what}: rapier {rapier}, law {law}, bound {bound}");
            }
        }
    }
}
