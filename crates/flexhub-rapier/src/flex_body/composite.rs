//! The composite body of a jointed spin-axis host (theory page, H11): the
//! host and the dynamic bodies jointed to it move as one rigid body for
//! translations and for rotations normal to the spin axis, the host's own
//! spin about the axis free. Its mobility (the velocity change that an
//! impulse gives) is what the implicit exchange of the beams' elastic
//! linear momentum and normal angular momentum uses.

use super::dynamic_step::{solve_rate, Balance};
use super::set::{slot_mut, Slot};
use super::{FlexBodyError, FlexBodyHandle};
use crate::convert::{vec_in, world_inertia};
use crate::rapier::dynamics::{ImpulseJointSet, RigidBody, RigidBodyHandle, RigidBodySet};
use nalgebra::{Matrix3, Vector3, Vector6};

/// The last implicit exchange of a host (H11), world components.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Exchange {
    /// Linear impulse on the host \[N s\].
    pub linear: Vector3<f64>,
    /// Its point of application (the frame origin) \[m\].
    pub point: Vector3<f64>,
    /// Angular impulse on the host, normal to the spin axis \[N m s\].
    pub angular: Vector3<f64>,
}

/// Mass, centre of mass and inverse rotational inertia of a composite body
/// (world, f64), the host's spin about the axis removed from the inertia.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Mobility {
    /// Total mass \[kg\].
    pub mass: f64,
    /// Centre of mass (world) \[m\].
    pub com: Vector3<f64>,
    /// Inverse of the inertia about `com` for the composite's rotation \[1/(kg m^2)\].
    pub inv_inertia: Matrix3<f64>,
}

impl Mobility {
    /// The composite's velocity change at the point `x` and its angular
    /// velocity change for a linear impulse `j` at `at` and an angular
    /// impulse `k` (world) \[m/s, rad/s\].
    pub(super) fn response(
        &self,
        (j, at): (&Vector3<f64>, &Vector3<f64>),
        k: &Vector3<f64>,
        x: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let dw = self.inv_inertia * ((at - self.com).cross(j) + k);
        (j / self.mass + dw.cross(&(x - self.com)), dw)
    }
}

/// The composite of `host` (spin axis `a`, world) and the dynamic bodies
/// jointed to it by impulse joints, when that set is closed: every joint
/// of every member joins two members, and every member is dynamic. `None`
/// otherwise (a member fixed or kinematic: the ground takes what the joint
/// carries; a longer chain, whose articulated inertia this does not
/// form; the host alone). Allocation-free.
pub(super) fn composite(
    bodies: &RigidBodySet,
    joints: &ImpulseJointSet,
    host: RigidBodyHandle,
    a: &Vector3<f64>,
) -> Option<Mobility> {
    let rb = bodies.get(host)?;
    let neighbour =
        |(b1, b2, _, _): (RigidBodyHandle, RigidBodyHandle, _, _)| if b1 == host { b2 } else { b1 };
    let is_member = |b: RigidBodyHandle| b == host || joints.attached_joints(host).any(|j| neighbour(j) == b);
    let mut members = 0usize;
    let (mut mass, mut moment) = (0.0, Vector3::zeros());
    let mut add = |body: &RigidBody| {
        let m = f64::from(body.mass());
        mass += m;
        moment += vec_in(body.center_of_mass()) * m;
    };
    add(rb);
    for (i, joint) in joints.attached_joints(host).enumerate() {
        let other = neighbour(joint);
        // (a body jointed to the host twice counts once)
        if joints.attached_joints(host).take(i).any(|j| neighbour(j) == other) || other == host {
            continue;
        }
        let body = bodies.get(other)?;
        if !body.is_dynamic()
            || joints.attached_joints(other).any(|(b1, b2, _, _)| !(is_member(b1) && is_member(b2)))
        {
            return None;
        }
        add(body);
        members += 1;
    }
    if members == 0 || mass <= 0.0 {
        return None;
    }
    let com = moment / mass;
    let parallel = |body: &RigidBody| {
        let d = vec_in(body.center_of_mass()) - com;
        world_inertia(body)
            + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * f64::from(body.mass())
    };
    let mut inertia = parallel(rb);
    for (i, joint) in joints.attached_joints(host).enumerate() {
        let other = neighbour(joint);
        if joints.attached_joints(host).take(i).any(|j| neighbour(j) == other) || other == host {
            continue;
        }
        inertia += parallel(bodies.get(other)?);
    }
    // The host's spin about `a` is free: the Schur complement of its spin
    // in the inertia of (composite rotation, host spin), `I - u u^T / (a . u)`
    // with `u = I_host a`.
    let u = world_inertia(rb) * a;
    let spin = a.dot(&u);
    if spin > 0.0 {
        inertia -= u * u.transpose() / spin;
    }
    let inv_inertia = ((inertia + inertia.transpose()) * 0.5).try_inverse()?;
    Some(Mobility { mass, com, inv_inertia })
}

/// Iterations of the exchange's fixed point before [`FlexBodyError::NoConvergence`].
const EXCHANGE_ITERATIONS: usize = 60;
/// Tolerance of the exchange's fixed point, relative to the size of the momenta it balances.
const EXCHANGE_TOLERANCE: f64 = 1e-12;

/// The spin-axis balance (H7, H10) solved with the implicit exchange of
/// the beams' elastic linear momentum and normal angular momentum with
/// the composite `mobility` (H11): the beams' trials see the composite's
/// response to this step's exchange, and the exchange is the change of
/// their midpoint momenta. A fixed point over [`solve_rate`]: its gain is
/// the beams' share of the composite's mobility (below 1). Returns the
/// rate and the exchange, whose impulses are exactly the negated change
/// of the beams' momenta at the last trials (the beams' `linear_momentum`
/// and `normal_momentum` are set to them).
pub(super) fn solve_exchanged(
    slots: &mut [Slot],
    handles: &[FlexBodyHandle],
    (body, mobility, last): (RigidBodyHandle, &Mobility, Exchange),
    balance: &Balance,
    h: f64,
    (a, point): (&Vector3<f64>, Vector3<f64>),
) -> Result<(f64, Exchange), FlexBodyError> {
    let normal = |v: Vector3<f64>| v - a * a.dot(&v);
    // The motion each beam is given before this step's exchange: the
    // extrapolation (H8) less the composite's predicted response to the
    // last exchange, which rapier's velocities hold once (H11).
    let (mut p_prev, mut l_prev) = (Vector3::zeros(), Vector3::zeros());
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        p_prev += b.linear_momentum;
        // (the balance exchanges the spin momenta along this step's axes:
        // what the last step's held along its own is exchanged here)
        let z_prev = b.work.history.map_or(b.work.now.axis, |last| last.axis);
        l_prev += b.normal_momentum + (z_prev - b.work.now.axis) * b.spin_momentum;
        let wk = &mut b.work;
        if wk.history.is_some() {
            let (dv, dw) = mobility.response((&last.linear, &last.point), &last.angular, &wk.origin);
            let inv = wk.mid.inverse();
            wk.motion.origin_jump -= inv * dv;
            wk.motion.omega -= inv * normal(dw);
            wk.now.origin_given -= dv;
        }
    }
    let mut ex = Exchange { point, ..last };
    let mut change = f64::INFINITY;
    let mut previous: Option<(Vector6<f64>, Vector6<f64>)> = None;
    for _ in 0..EXCHANGE_ITERATIONS {
        // The beams' motion with the composite's response to `ex`.
        for &handle in handles {
            let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
            let (dv, dw) = mobility.response((&ex.linear, &ex.point), &ex.angular, &b.work.origin);
            let inv = b.work.mid.inverse();
            let (jump, omega) = (inv * dv, inv * normal(dw));
            let q = &b.beam.state().q;
            let wk = &mut b.work;
            wk.motion.origin_jump += jump;
            wk.motion.omega += omega;
            wk.now.origin_given += dv;
            b.free.fix_node(h, wk.motion.omega.x, q, &b.p);
            wk.node_torque = b.free.transverse_moment(q).cross(&(-wk.motion.origin_jump)).z / h;
            // (taken off again below, once the trials have been solved)
            wk.exchange_response = (jump, omega, dv);
        }
        let w = solve_rate(slots, handles, body, balance, h)?;
        let (mut p_new, mut l_new, mut size) = (Vector3::zeros(), Vector3::zeros(), 0.0);
        for &handle in handles {
            let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
            let wk = &b.work;
            let (lin, first) = (wk.mid * wk.last.linear, wk.mid * wk.last.first_moment);
            // (all but the spin momentum along the beam's z, which the balance exchanges)
            let full = wk.mid * wk.last.angular + first.cross(&wk.now.origin_given);
            let ang = full - wk.now.axis * wk.last.angular.z;
            b.linear_momentum = lin;
            b.normal_momentum = ang;
            p_new += lin;
            l_new += ang;
            // (and their round-off through v_bar, ElasticMidpoint::roundoff)
            size += lin.norm() + ang.norm() + wk.last.roundoff.0 + wk.last.roundoff.1;
        }
        let next = Exchange { linear: -(p_new - p_prev), point, angular: -(l_new - l_prev) };
        let last_change = change;
        change = (next.linear - ex.linear).norm() + (next.angular - ex.angular).norm();
        let tol = EXCHANGE_TOLERANCE * (size + p_prev.norm() + l_prev.norm());
        if change <= tol || (change <= 1e3 * tol && change >= 0.5 * last_change) {
            return Ok((w, next));
        }
        for &handle in handles {
            let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
            let wk = &mut b.work;
            let (jump, omega, dv) = wk.exchange_response;
            wk.motion.origin_jump -= jump;
            wk.motion.omega -= omega;
            wk.now.origin_given -= dv;
        }
        // Anderson's acceleration of depth 1 (the map is near linear, its
        // gain up to the beams' share of the composite's inertia).
        let x = pack(&ex);
        let fx = pack(&next) - x;
        let mut x_next = x + fx;
        if let Some((x_last, f_last)) = previous {
            let df: Vector6<f64> = fx - f_last;
            let d2 = df.norm_squared();
            if d2 > 0.0 {
                let gamma = fx.dot(&df) / d2;
                x_next -= (x - x_last + df) * gamma;
            }
        }
        previous = Some((x, fx));
        ex = Exchange {
            linear: Vector3::new(x_next[0], x_next[1], x_next[2]),
            point,
            angular: Vector3::new(x_next[3], x_next[4], x_next[5]),
        };
    }
    Err(FlexBodyError::NoConvergence { body, correction: change })
}

/// An exchange's impulses as one vector.
fn pack(ex: &Exchange) -> Vector6<f64> {
    Vector6::new(ex.linear.x, ex.linear.y, ex.linear.z, ex.angular.x, ex.angular.y, ex.angular.z)
}

#[cfg(test)]
mod tests {
    use super::composite;
    use crate::rapier::prelude::{
        MassProperties, PhysicsWorld, RevoluteJointBuilder, RigidBodyBuilder, RigidBodyHandle, Vector,
    };
    use nalgebra::Vector3;

    /// A world with a free 512 kg cube (its inertia 54.6 kg m^2 about each
    /// axis) and a 100 kg disc-like hub above it on a revolute joint about
    /// world `y` (`(fixed_base)`: the cube fixed instead).
    fn rotor(fixed_base: bool) -> (PhysicsWorld, RigidBodyHandle, RigidBodyHandle) {
        let mut world = PhysicsWorld::new();
        let cube = if fixed_base { RigidBodyBuilder::fixed() } else { RigidBodyBuilder::dynamic() };
        let nacelle = world.insert_body(cube.additional_mass_properties(MassProperties::new(
            Vector::ZERO,
            512.0,
            Vector::splat(512.0 * 0.8 * 0.8 / 6.0),
        )));
        let hub = world.insert_body(
            RigidBodyBuilder::dynamic().translation(Vector::new(0.0, 0.6, 0.0)).additional_mass_properties(
                MassProperties::new(Vector::ZERO, 100.0, Vector::new(2.0, 4.0, 2.0)),
            ),
        );
        world.insert_impulse_joint(
            nacelle,
            hub,
            RevoluteJointBuilder::new(Vector::Y).local_anchor1(Vector::new(0.0, 0.6, 0.0)),
        );
        // (rapier forms the bodies' mass properties in its step; nothing moves)
        world.gravity = Vector::ZERO;
        world.step();
        (world, nacelle, hub)
    }

    #[test]
    fn the_composite_of_a_hub_on_a_free_nacelle_has_their_mass_and_the_nacelles_spin_inertia() {
        let (world, _, hub) = rotor(false);
        let a = Vector3::y();
        let mob = composite(&world.bodies, &world.impulse_joints, hub, &a).expect("a composite");
        assert!((mob.mass - 612.0).abs() < 1e-9 * 612.0, "{}", mob.mass);
        let com = 0.6 * 100.0 / 612.0;
        assert!((mob.com - Vector3::new(0.0, com, 0.0)).norm() < 1e-6, "{:?}", mob.com);
        // About the axis the hub spins freely: the nacelle's own inertia.
        // About a normal axis: both bodies, with their parallel-axis terms.
        let inertia = mob.inv_inertia.try_inverse().expect("invertible");
        let cube = 512.0 * 0.8 * 0.8 / 6.0;
        let normal = cube + 2.0 + 512.0 * com * com + 100.0 * (0.6 - com) * (0.6 - com);
        assert!((inertia[(1, 1)] - cube).abs() < 1e-5 * cube, "{}", inertia[(1, 1)]);
        assert!((inertia[(0, 0)] - normal).abs() < 1e-5 * normal, "{}", inertia[(0, 0)]);
    }

    #[test]
    fn a_hub_jointed_to_a_fixed_body_or_to_nothing_has_no_composite() {
        let (world, _, hub) = rotor(true);
        assert!(composite(&world.bodies, &world.impulse_joints, hub, &Vector3::y()).is_none());
        let mut world = PhysicsWorld::new();
        let lone = world.insert_body(RigidBodyBuilder::dynamic());
        world.step();
        assert!(composite(&world.bodies, &world.impulse_joints, lone, &Vector3::y()).is_none());
        // A hub at the end of an arm pinned to the ground (the elbow of
        // models/scenes/robot_arm.toml): a chain, exchanged explicitly
        // (theory page, "The explicit exchange on a chain"); the same arm
        // unpinned makes a composite.
        for pinned in [true, false] {
            let mut world = PhysicsWorld::new();
            let base = world.insert_body(RigidBodyBuilder::fixed());
            let body = |x: f32| {
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(x, 0.0, 0.0))
                    .additional_mass_properties(MassProperties::new(Vector::ZERO, 6.0, Vector::splat(0.5)))
            };
            let (arm, hub) = (world.insert_body(body(0.5)), world.insert_body(body(1.0)));
            let half = Vector::new(0.5, 0.0, 0.0);
            if pinned {
                world.insert_impulse_joint(
                    base,
                    arm,
                    RevoluteJointBuilder::new(Vector::Z).local_anchor2(-half),
                );
            }
            world.insert_impulse_joint(arm, hub, RevoluteJointBuilder::new(Vector::Z).local_anchor1(half));
            world.step();
            let mob = composite(&world.bodies, &world.impulse_joints, hub, &Vector3::z());
            assert_eq!(mob.is_none(), pinned, "pinned {pinned}");
        }
    }
}
