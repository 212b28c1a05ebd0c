//! The composite body of a jointed spin-axis host (theory page, H11): the
//! host and the dynamic bodies jointed to it move as one rigid body for
//! translations and for rotations normal to the spin axis, the host's own
//! spin about the axis free, and what those bodies' joints to fixed or
//! kinematic bodies lock is locked for the composite too. Its mobility
//! (the velocity change that an impulse gives) is what the implicit
//! exchange of the beams' elastic linear momentum and normal angular
//! momentum uses.

use super::dynamic_step::{residual, world_angular, Balance, Trials};
use super::set::{slot_mut, Slot};
use super::{FlexBodyError, FlexBodyHandle};
use crate::convert::{iso, vec_in, vec_out, world_inertia};
use crate::rapier::dynamics::{ImpulseJoint, ImpulseJointSet, RigidBody, RigidBodyHandle, RigidBodySet};
use nalgebra::{Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};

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

/// Mass, centre of mass and mobility of a composite body (world, f64),
/// the host's spin about its joint's axis free, the locks of the members'
/// joints to the ground holding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Mobility {
    /// Total mass \[kg\].
    pub mass: f64,
    /// Centre of mass (world) \[m\].
    pub com: Vector3<f64>,
    /// The change of the composite's twist (velocity of `com`, angular
    /// velocity) per impulse (force, moment about `com`), the joints to
    /// fixed and kinematic bodies holding (H11').
    pub twist: Matrix6<f64>,
    /// The host's spin change per twist change, `-b^T / J_s` (H11'): an
    /// impulse with no moment about the spin axis leaves the host's
    /// momentum about it unchanged.
    spin: Vector6<f64>,
    /// The host centre's velocity and the host's angular velocity per unit
    /// of its spin about its joint's axis, `(a x (c_h - o), a)` (world).
    spin_motion: (Vector3<f64>, Vector3<f64>),
    /// A point `o` of the spin axis and `1 / J_s` (0 if `J_s` is 0): an
    /// impulse's moment about the axis goes to the host's spin (H11''').
    spin_axis: (Vector3<f64>, f64),
}

impl Mobility {
    /// The composite's twist change `dx` (velocity of `com`, angular
    /// velocity) and the host's spin change `ds` for a linear impulse `j` at
    /// `at` and an angular impulse `k` on the host (world): the solve of
    /// `[[M_x, b], [b^T, J_s]] (dx, ds) = (f, f_s)`, `f_s` the impulse's
    /// moment about the spin axis, by the Schur complement,
    /// `dx = W' (f - b f_s / J_s)`, `ds = (f_s - b^T dx) / J_s` (H11''').
    /// The exchange's angular impulse is normal to the step's midpoint
    /// axis, not to this one, so `f_s` is not 0: it turns the host's spin
    /// (was: the Schur complement alone, which gave it to the members).
    fn twist_change(&self, (j, at): (&Vector3<f64>, &Vector3<f64>), k: &Vector3<f64>) -> (Vector6<f64>, f64) {
        let m = (at - self.com).cross(j) + k;
        let (o, inv_j_s) = self.spin_axis;
        let f_s = if inv_j_s > 0.0 { self.spin_motion.1.dot(&((at - o).cross(j) + k)) } else { 0.0 };
        let d = self.twist * (Vector6::new(j.x, j.y, j.z, m.x, m.y, m.z) + self.spin * f_s);
        (d, self.spin.dot(&d) + f_s * inv_j_s)
    }

    /// The host's rate change about its axis for the exchange `ex`: the
    /// composite's turn about it and the host's spin, `a . dw + ds` (H13) \[rad/s\].
    pub(super) fn spin_rate(&self, ex: &Exchange) -> f64 {
        let (d, ds) = self.twist_change((&ex.linear, &ex.point), &ex.angular);
        self.spin_motion.1.dot(&Vector3::new(d[3], d[4], d[5])) + ds
    }

    /// The host's rate change about its axis that the beams' trials take
    /// for the exchange `ex` (H13'): [`Mobility::spin_rate`] less the spin
    /// that the part of `ex`'s angular impulse normal to the balance's
    /// midpoint axis `axis` gives through its moment about this axis
    /// (H11'''). The balance counts that part as normal momentum: with it
    /// the trials' rate would break the balance along `axis` at its
    /// solution. The host is still given it ([`Mobility::member_change`]).
    pub(super) fn trial_spin_rate(&self, ex: &Exchange, axis: &Vector3<f64>) -> f64 {
        let a = self.spin_motion.1;
        let normal = ex.angular - axis * axis.dot(&ex.angular);
        self.spin_rate(&Exchange { angular: ex.angular - a * a.dot(&normal), ..*ex })
    }

    /// The composite's velocity change at the point `x` and its angular
    /// velocity change for a linear impulse `j` at `at` and an angular
    /// impulse `k` (world) \[m/s, rad/s\].
    pub(super) fn response(
        &self,
        (j, at): (&Vector3<f64>, &Vector3<f64>),
        k: &Vector3<f64>,
        x: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let (d, _) = self.twist_change((j, at), k);
        let (dv, dw) = (Vector3::new(d[0], d[1], d[2]), Vector3::new(d[3], d[4], d[5]));
        (dv + dw.cross(&(x - self.com)), dw)
    }

    /// The velocity change of a member's centre `centre` and its angular
    /// velocity change for the exchange `ex` (H11''): the composite's
    /// rigid response, plus for the host its spin change about its axis
    /// \[m/s, rad/s\].
    pub(super) fn member_change(
        &self,
        ex: &Exchange,
        centre: &Vector3<f64>,
        is_host: bool,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let (d, ds) = self.twist_change((&ex.linear, &ex.point), &ex.angular);
        let (dv, dw) = (Vector3::new(d[0], d[1], d[2]), Vector3::new(d[3], d[4], d[5]));
        let (v, w) = (dv + dw.cross(&(centre - self.com)), dw);
        if is_host {
            (v + self.spin_motion.0 * ds, w + self.spin_motion.1 * ds)
        } else {
            (v, w)
        }
    }

    /// Locks the twist component `g . (v, w) = 0` (H11'): the projection
    /// `W - W g (W g)^T / (g^T W g)` of the mobility `W`, which keeps the
    /// locks applied before (a lock already implied is skipped).
    fn lock(&mut self, g: &Vector6<f64>) {
        let wg = self.twist * g;
        let d = g.dot(&wg);
        let scale = self.twist.trace() * g.norm_squared();
        if d > 1e-12 * scale {
            self.twist -= wg * wg.transpose() / d;
        }
    }
}

/// The composite of `host` (spin axis `a`, world) and the dynamic bodies
/// jointed to it by impulse joints, when that set is closed: every joint
/// of every member other than the host joins two members or a member to
/// a fixed or kinematic body (whose locked axes then lock the composite,
/// H11'), and every body jointed to the host is dynamic. `None` otherwise
/// (the host jointed to a fixed or kinematic body: the ground takes what
/// the joint carries; a longer chain of dynamic bodies, whose articulated
/// inertia this does not form; a member or the host with locked axes,
/// which this does not lock; the host alone). `members` is set to the
/// members other than the host (a scratch the caller keeps: no
/// allocation once it has the capacity).
pub(super) fn composite(
    bodies: &RigidBodySet,
    joints: &ImpulseJointSet,
    host: RigidBodyHandle,
    (a, o): (&Vector3<f64>, &Vector3<f64>),
    members: &mut Vec<RigidBodyHandle>,
) -> Option<Mobility> {
    members.clear();
    let rb = bodies.get(host)?;
    if !rb.locked_axes().is_empty() {
        return None;
    }
    let neighbour =
        |(b1, b2, _, _): (RigidBodyHandle, RigidBodyHandle, _, _)| if b1 == host { b2 } else { b1 };
    let is_member = |b: RigidBodyHandle| b == host || joints.attached_joints(host).any(|j| neighbour(j) == b);
    // (a body jointed to the host twice counts once)
    let first_time = |i: usize, other: RigidBodyHandle| {
        other != host && !joints.attached_joints(host).take(i).any(|j| neighbour(j) == other)
    };
    let grounded = |b: RigidBodyHandle| bodies.get(b).is_some_and(|body| !body.is_dynamic());
    let (mut mass, mut moment) = (0.0, Vector3::zeros());
    let mut add = |body: &RigidBody| {
        let m = f64::from(body.mass());
        mass += m;
        moment += vec_in(body.center_of_mass()) * m;
    };
    add(rb);
    for (i, joint) in joints.attached_joints(host).enumerate() {
        let other = neighbour(joint);
        if !first_time(i, other) {
            continue;
        }
        let body = bodies.get(other)?;
        if !body.is_dynamic()
            || !body.locked_axes().is_empty()
            || joints
                .attached_joints(other)
                .any(|(b1, b2, _, _)| !((is_member(b1) || grounded(b1)) && (is_member(b2) || grounded(b2))))
        {
            return None;
        }
        add(body);
        members.push(other);
    }
    if members.is_empty() || mass <= 0.0 {
        return None;
    }
    let com = moment / mass;
    let parallel = |body: &RigidBody| {
        let d = vec_in(body.center_of_mass()) - com;
        world_inertia(body)
            + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * f64::from(body.mass())
    };
    let mut inertia = parallel(rb);
    for &other in members.iter() {
        inertia += parallel(bodies.get(other)?);
    }
    // The host's spin `s` about the axis `a` through `o` is free: with the
    // composite's twist `x = (v, w)` (at `com`) the host's centre moves with
    // `v + w x (c - com) + s a x (c - o)` and it turns with `w + s a`, so
    // the mass matrix of `(x, s)` is `[[M_x, b], [b^T, J_s]]`, and an
    // impulse with no moment about the spin axis (the exchange's) sees the
    // Schur complement `M_x - b b^T / J_s` (H11).
    let (c, m_host) = (vec_in(rb.center_of_mass()), f64::from(rb.mass()));
    let i_host = world_inertia(rb);
    let r = a.cross(&(c - o));
    let lin = r * m_host;
    let ang = (c - com).cross(&lin) + i_host * a;
    let b = Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z);
    let j_s = a.dot(&(i_host * a)) + m_host * r.norm_squared();
    let mut mass_matrix = Matrix6::zeros();
    mass_matrix.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * mass));
    mass_matrix.fixed_view_mut::<3, 3>(3, 3).copy_from(&((inertia + inertia.transpose()) * 0.5));
    let (spin, inv_j_s) = if j_s > 0.0 {
        mass_matrix -= b * b.transpose() / j_s;
        (-b / j_s, 1.0 / j_s)
    } else {
        (Vector6::zeros(), 0.0)
    };
    let twist = mass_matrix.try_inverse()?;
    let twist = (twist + twist.transpose()) * 0.5;
    let mut mobility = Mobility { mass, com, twist, spin, spin_motion: (r, *a), spin_axis: (*o, inv_j_s) };
    // The members' joints to the ground lock the composite (H11').
    for &other in members.iter() {
        let body = bodies.get(other)?;
        for (b1, b2, _, j) in joints.attached_joints(other) {
            match (b1 == other && grounded(b2), b2 == other && grounded(b1)) {
                (true, _) => lock_joint(&mut mobility, j, true, body),
                (_, true) => lock_joint(&mut mobility, j, false, body),
                _ => {}
            }
        }
    }
    Some(mobility)
}

/// Gives every member of the composite, the host and `members` (as
/// [`composite`] set them), its share of the composite's rigid response
/// to the exchange `ex` (H11''): its velocity change
/// ([`Mobility::member_change`]), the impulse `m_k dv_k` at its centre and
/// `I_k dw_k` about it in rapier's mass and world inertia. The joints
/// between members then carry nothing of it, and the ground joints take
/// what their locks hold (their reactions, which the locked mobility
/// eliminated): rapier's step has no impulse to pass along the chain.
///
/// # Errors
/// [`FlexBodyError::MissingBody`] if a member is no longer in `bodies`.
pub(super) fn give_exchange(
    bodies: &mut RigidBodySet,
    (host, members): (RigidBodyHandle, &[RigidBodyHandle]),
    mobility: &Mobility,
    ex: &Exchange,
) -> Result<(), FlexBodyError> {
    let give = |rb: &mut RigidBody, is_host: bool| {
        let (dv, dw) = mobility.member_change(ex, &vec_in(rb.center_of_mass()), is_host);
        rb.set_linvel(vec_out(&(vec_in(rb.linvel()) + dv)), true);
        rb.set_angvel(vec_out(&(vec_in(rb.angvel()) + dw)), true);
    };
    give(bodies.get_mut(host).ok_or(FlexBodyError::MissingBody { body: host })?, true);
    for &body in members {
        give(bodies.get_mut(body).ok_or(FlexBodyError::MissingBody { body })?, false);
    }
    Ok(())
}

/// Locks in `mobility` the axes that `joint` locks between the member
/// `body` (its first body if `on_body1`) and the ground: a locked linear
/// axis `e` at the joint's anchor `s`, `e . (v + w x (s - c)) = 0`; a
/// locked angular axis `e`, `e . w = 0` (H11').
fn lock_joint(mobility: &mut Mobility, joint: &ImpulseJoint, on_body1: bool, body: &RigidBody) {
    let data = &joint.data;
    if !data.is_enabled() {
        return;
    }
    let frame = iso(body.position()) * iso(if on_body1 { &data.local_frame1 } else { &data.local_frame2 });
    let s = frame.translation.vector - mobility.com;
    let bits = data.locked_axes.bits();
    for k in 0..6 {
        if bits & (1 << k) == 0 {
            continue;
        }
        let e = frame.rotation * Vector3::ith(k % 3, 1.0);
        let g = if k < 3 {
            let m = s.cross(&e);
            Vector6::new(e.x, e.y, e.z, m.x, m.y, m.z)
        } else {
            Vector6::new(0.0, 0.0, 0.0, e.x, e.y, e.z)
        };
        mobility.lock(&g);
    }
}

/// Iterations of the exchange's fixed point before [`FlexBodyError::NoConvergence`].
const EXCHANGE_ITERATIONS: usize = 60;
/// Tolerance of the exchange's fixed point, relative to the size of the momenta it balances.
const EXCHANGE_TOLERANCE: f64 = 1e-12;

/// The spin-axis balance (H7, H10) solved with the implicit exchange of
/// the beams' elastic momenta with the composite `mobility` (H11,
/// H13): the beams' trials see the composite's response to this
/// step's exchange, whose angular impulse includes the moment about the
/// axis (the balance's: the trials' rate is rapier's plus its response to
/// the exchange about the balance's axis, [`Mobility::trial_spin_rate`],
/// plus what the host alone takes, [`Balance::host_alone`]), and the
/// exchange is the negated change of their midpoint momenta. Newton's
/// method on the six impulses (a fixed point's gain, the beams' share of
/// the mobility, passes 1 on a light link). Returns the rate, the exchange,
/// which with the rate are exactly the negated change of the beams'
/// momenta at the last trials (the beams' `linear_momentum` and
/// `normal_momentum` are set to them), and the trials' rate change of the
/// exchange (the write-back leaves it to `give_exchange`, H13').
pub(super) fn solve_exchanged(
    slots: &mut [Slot],
    handles: &[FlexBodyHandle],
    (body, mobility, last): (RigidBodyHandle, &Mobility, Exchange),
    balance: &Balance,
    h: f64,
    (a, point): (&Vector3<f64>, Vector3<f64>),
) -> Result<(f64, Exchange, f64), FlexBodyError> {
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
    // The balance takes the whole exchange along the host's axis at the
    // midpoint, implicitly: the last step's momenta along it (the spin
    // momenta and what the axis's turn brings of the normal ones), and each
    // trial's whole momentum along it. The angular impulse is the rest,
    // normal to it; together they are the negated change of the beams'
    // momenta (theory page, H11).
    let axis = match handles.first().and_then(|&h| super::set::slot(slots, h)) {
        Some(b) => b.work.now.axis * b.work.sign,
        None => return Ok((balance.omega_cur, last, mobility.spin_rate(&last))),
    };
    let balance = &balance.along(axis, axis.dot(&l_prev));
    let sums = Sums { p_prev, l_prev, axis, point, normal: *a };
    // Newton on the exchange (H13): the residual `g(x) = next(x) - x`
    // of the impulses `x` (linear, angular with its moment about the axis),
    // its Jacobian by forward differences at the first iterate, then
    // Broyden's update. A fixed point's gain is the beams' share of the
    // mobility, which passes 1 on a light link (its axial share: the modes
    // take up most of the rigid beam's inertia about the joint while the
    // link's articulated inertia is below it); Newton's does not need it.
    let mut ex = Exchange { point, angular: last.angular, ..last };
    let (mut next, mut w, mut size) = exchange_trial(slots, handles, (mobility, &ex), balance, h, &sums)?;
    let mut change = f64::INFINITY;
    let mut jacobian: Option<Matrix6<f64>> = None;
    let mut step_taken: Option<(Vector6<f64>, Vector6<f64>)> = None;
    for _ in 0..EXCHANGE_ITERATIONS {
        let g = pack(&next) - pack(&ex);
        let last_change = change;
        change = (next.linear - ex.linear).norm() + (next.angular - ex.angular).norm();
        let tol = EXCHANGE_TOLERANCE * (size + p_prev.norm() + l_prev.norm());
        if change <= tol || (change <= 1e3 * tol && change >= 0.5 * last_change) {
            return Ok((w, next, mobility.trial_spin_rate(&next, &axis)));
        }
        undo_response(slots, handles)?;
        let jac = match (jacobian, step_taken) {
            (Some(jac), Some((dx, dg))) => {
                // Broyden's ("good") update along the last step.
                let d2 = dx.norm_squared();
                if d2 > 0.0 {
                    jac + (dg - jac * dx) * dx.transpose() / d2
                } else {
                    jac
                }
            }
            _ => {
                // Forward differences: the trials are nearly linear in the
                // base motion, the step a small share of the momenta's size.
                let delta = 1e-6 * (size + p_prev.norm() + l_prev.norm() + g.norm()).max(1e-12);
                let mut jac = Matrix6::zeros();
                let x = pack(&ex);
                for i in 0..6 {
                    let mut xi = x;
                    xi[i] += delta;
                    let probe = unpack(&xi, point);
                    let (n_i, _, _) = exchange_trial(slots, handles, (mobility, &probe), balance, h, &sums)?;
                    undo_response(slots, handles)?;
                    jac.set_column(i, &((pack(&n_i) - xi - g) / delta));
                }
                jac
            }
        };
        jacobian = Some(jac);
        let Some(dx) = jac.lu().solve(&(-g)) else {
            break;
        };
        let x_next = pack(&ex) + dx;
        ex = unpack(&x_next, point);
        (next, w, size) = exchange_trial(slots, handles, (mobility, &ex), balance, h, &sums)?;
        let g_next = pack(&next) - x_next;
        step_taken = Some((dx, g_next - g));
    }
    Err(FlexBodyError::NoConvergence { body, correction: change })
}

/// The momenta of the last step that [`exchange_trial`] balances, with
/// the midpoint axis `axis` the balance takes (signed as the first
/// beam's), the exchange's point and the host's axis at the step's start.
struct Sums {
    p_prev: Vector3<f64>,
    l_prev: Vector3<f64>,
    axis: Vector3<f64>,
    point: Vector3<f64>,
    normal: Vector3<f64>,
}

/// One evaluation of the exchange's map (H13): every beam's motion
/// given the composite's response to `ex` (its origin's velocity change
/// and tilt rates; the host's rate about its axis `w`, rapier's plus the
/// spin response plus what the host alone takes of the carried and
/// readable torques), its trial at `w`, and the exchange those trials
/// make: the negated change of the beams' momenta, the part along the
/// axis included (less the balance's torques `h s_b tau_b`, plus the
/// last step's momenta along this axis). Returns it, `w` and the size of
/// the momenta; the beams keep the motion and the trial (undone by
/// [`undo_response`]).
fn exchange_trial(
    slots: &mut [Slot],
    handles: &[FlexBodyHandle],
    (mobility, ex): (&Mobility, &Exchange),
    balance: &Balance,
    h: f64,
    sums: &Sums,
) -> Result<(Exchange, f64, f64), FlexBodyError> {
    let a = sums.normal;
    let normal = |v: Vector3<f64>| v - a * a.dot(&v);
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
        wk.exchange_response = (jump, omega, dv);
    }
    let w = balance.omega_cur + mobility.trial_spin_rate(ex, &sums.axis) + balance.host_alone(h);
    // (a fresh trial: the motion differs from the last factorisation's in
    // more than `w_z`, which the refined trials of `solve_rate` assume;
    // no rate derivative: Newton here differences whole trials)
    let (f, balance_size, _) = residual(slots, handles, balance, h, (w, Trials::Fresh))?;
    let axial = balance.exchanged(w, f, h);
    let (mut p_new, mut l_new, mut size) = (Vector3::zeros(), Vector3::zeros(), balance_size);
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let wk = &b.work;
        let lin = wk.mid * wk.last.linear;
        // All but the spin momentum along the beam's z, which the balance
        // exchanges; that one is held along the axis turned by this step's
        // rotation, as rapier turns the hub's spin momentum in its step
        // (theory page, H11''''): the angular impulse takes the turn of
        // this trial's spin momentum, not the last step's.
        let full = world_angular(wk, &wk.last);
        let turned = UnitQuaternion::from_scaled_axis(wk.mid * wk.motion.omega * h) * wk.now.axis;
        let ang = full - wk.now.axis * wk.last.angular.z + (turned - wk.now.axis) * wk.last.angular.z;
        b.linear_momentum = lin;
        b.normal_momentum = ang;
        p_new += lin;
        l_new += ang;
        // (and their round-off through v_bar, ElasticMidpoint::roundoff)
        size += lin.norm() + ang.norm() + wk.last.roundoff.0 + wk.last.roundoff.1;
    }
    let rest = sums.l_prev - l_new;
    let next = Exchange {
        linear: -(p_new - sums.p_prev),
        point: sums.point,
        angular: rest - sums.axis * sums.axis.dot(&rest) + sums.axis * axial,
    };
    Ok((next, w, size))
}

/// Takes off every beam's motion the composite's response to the last
/// evaluated exchange (what [`exchange_trial`] added).
fn undo_response(slots: &mut [Slot], handles: &[FlexBodyHandle]) -> Result<(), FlexBodyError> {
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let wk = &mut b.work;
        let (jump, omega, dv) = wk.exchange_response;
        wk.motion.origin_jump -= jump;
        wk.motion.omega -= omega;
        wk.now.origin_given -= dv;
        wk.exchange_response = Default::default();
    }
    Ok(())
}

/// The exchange of the impulses `x` (linear, angular) at `point`.
fn unpack(x: &Vector6<f64>, point: Vector3<f64>) -> Exchange {
    Exchange { linear: Vector3::new(x[0], x[1], x[2]), point, angular: Vector3::new(x[3], x[4], x[5]) }
}

/// An exchange's impulses as one vector.
fn pack(ex: &Exchange) -> Vector6<f64> {
    Vector6::new(ex.linear.x, ex.linear.y, ex.linear.z, ex.angular.x, ex.angular.y, ex.angular.z)
}

#[cfg(test)]
mod tests {
    use super::{composite, give_exchange, Exchange, Mobility};
    use crate::convert::{vec_in, world_inertia};
    use crate::rapier::prelude::{
        MassProperties, PhysicsWorld, Real, RevoluteJointBuilder, RigidBodyBuilder, RigidBodyHandle, Vector,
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
        let o = Vector3::new(0.0, 0.6, 0.0);
        let mob = composite(&world.bodies, &world.impulse_joints, hub, (&a, &o), &mut Vec::new())
            .expect("a composite");
        assert!((mob.mass - 612.0).abs() < 1e-9 * 612.0, "{}", mob.mass);
        let com = 0.6 * 100.0 / 612.0;
        assert!((mob.com - Vector3::new(0.0, com, 0.0)).norm() < 1e-6, "{:?}", mob.com);
        // About the axis the hub spins freely: the nacelle's own inertia.
        // About a normal axis: both bodies, with their parallel-axis terms.
        let inertia = mob.twist.fixed_view::<3, 3>(3, 3).into_owned().try_inverse().expect("invertible");
        let cube = 512.0 * 0.8 * 0.8 / 6.0;
        let normal = cube + 2.0 + 512.0 * com * com + 100.0 * (0.6 - com) * (0.6 - com);
        assert!((inertia[(1, 1)] - cube).abs() < 1e-5 * cube, "{}", inertia[(1, 1)]);
        assert!((inertia[(0, 0)] - normal).abs() < 1e-5 * normal, "{}", inertia[(0, 0)]);
    }

    /// A hub (40 kg, 1.25 kg m^2 about world `z` at its centre, which is
    /// `e` off its joint's axis along the arm) on a revolute joint about
    /// world `z` at the end of a 6 kg, 1 m arm, pinned to a fixed base by a
    /// revolute joint about world `z` at the origin if `shoulder` (else
    /// free); the arm's and the hub's handles.
    fn arm_world(e: Real, shoulder: bool) -> (PhysicsWorld, RigidBodyHandle, RigidBodyHandle) {
        let mut world = PhysicsWorld::new();
        let base = world.insert_body(RigidBodyBuilder::fixed());
        let arm = world.insert_body(
            RigidBodyBuilder::dynamic().translation(Vector::new(0.5, 0.0, 0.0)).additional_mass_properties(
                MassProperties::new(Vector::ZERO, 6.0, Vector::new(0.01, 0.5, 0.5)),
            ),
        );
        let hub = world.insert_body(
            RigidBodyBuilder::dynamic().translation(Vector::new(1.0, 0.0, 0.0)).additional_mass_properties(
                MassProperties::new(Vector::new(e, 0.0, 0.0), 40.0, Vector::new(0.7, 0.7, 1.25)),
            ),
        );
        if shoulder {
            world.insert_impulse_joint(
                base,
                arm,
                RevoluteJointBuilder::new(Vector::Z).local_anchor2(Vector::new(-0.5, 0.0, 0.0)),
            );
        }
        world.insert_impulse_joint(
            arm,
            hub,
            RevoluteJointBuilder::new(Vector::Z).local_anchor1(Vector::new(0.5, 0.0, 0.0)),
        );
        world.gravity = Vector::ZERO;
        world.step();
        (world, arm, hub)
    }

    /// The composite of [`arm_world`]'s pinned arm about the hub's joint axis.
    fn pinned_arm(e: Real) -> Mobility {
        let (world, _, hub) = arm_world(e, true);
        let (a, o) = (Vector3::z(), Vector3::x());
        composite(&world.bodies, &world.impulse_joints, hub, (&a, &o), &mut Vec::new()).expect("a composite")
    }

    /// The members' impulses for `ex` (H11''), `m_k dv_k` at each centre
    /// and `I_k dw_k` in rapier's mass and world inertia: their sum, their
    /// moment about `about`, and the host's moment about its axis `(a, o)`.
    fn impulses(
        world: &PhysicsWorld,
        mob: &Mobility,
        ex: &Exchange,
        (host, members): (RigidBodyHandle, &[RigidBodyHandle]),
        about: &Vector3<f64>,
        (a, o): (&Vector3<f64>, &Vector3<f64>),
    ) -> (Vector3<f64>, Vector3<f64>, f64) {
        let (mut linear, mut moment, mut axial) = (Vector3::zeros(), Vector3::zeros(), 0.0);
        for (body, is_host) in [(host, true)].into_iter().chain(members.iter().map(|&m| (m, false))) {
            let rb = &world.bodies[body];
            let c = vec_in(rb.center_of_mass());
            let (dv, dw) = mob.member_change(ex, &c, is_host);
            let (p, l) = (dv * f64::from(rb.mass()), world_inertia(rb) * dw);
            linear += p;
            moment += (c - about).cross(&p) + l;
            if is_host {
                axial = a.dot(&((c - o).cross(&p) + l));
            }
        }
        (linear, moment, axial)
    }

    /// `64 eps cond(W)`: the round-off of the members' impulses through
    /// the mobility `W` and its inverse, relative.
    fn roundoff(mob: &Mobility) -> f64 {
        let inverse = mob.twist.try_inverse().expect("invertible");
        64.0 * f64::EPSILON * mob.twist.norm() * inverse.norm()
    }

    #[test]
    fn the_members_impulses_are_the_exchange_on_a_composite_with_no_ground_joint() {
        // A hub on a free nacelle (spin axis y, centre on it) and a hub on a
        // free arm (spin axis z, its centre 0.1 m off it).
        let (rotor, _, rotor_hub) = rotor(false);
        let (arm, _, arm_hub) = arm_world(0.1, false);
        let cases = [
            (rotor, rotor_hub, Vector3::y(), Vector3::new(0.0, 0.6, 0.0), Vector3::new(0.5, 0.0, -0.4)),
            (arm, arm_hub, Vector3::z(), Vector3::x(), Vector3::new(0.5, -0.4, 0.0)),
        ];
        for (mut world, hub, a, o, k) in cases {
            let mut members = Vec::new();
            let mob = composite(&world.bodies, &world.impulse_joints, hub, (&a, &o), &mut members)
                .expect("a composite");
            assert_eq!(members.len(), 1);
            // No moment about the spin axis, and one (the exchange's `K` is
            // normal to the midpoint axis, not to this one: H11''').
            for along in [0.0, 0.3] {
                let angular = k + a * along;
                let ex = Exchange { linear: Vector3::new(0.3, -0.7, 0.2), point: o, angular };
                let (linear, moment, axial) =
                    impulses(&world, &mob, &ex, (hub, &members), &mob.com, (&a, &o));
                let wrench = (o - mob.com).cross(&ex.linear) + ex.angular;
                let tol = roundoff(&mob) * (ex.linear.norm() + wrench.norm());
                assert!((linear - ex.linear).norm() < tol, "{linear:?} against {:?} ({tol:e})", ex.linear);
                assert!((moment - wrench).norm() < tol, "{moment:?} against {wrench:?} ({tol:e})");
                // The host's momentum about its axis takes the exchange's moment about it.
                assert!((axial - along).abs() < tol, "{axial:e} against {along}");
            }
            let ex = Exchange { linear: Vector3::new(0.3, -0.7, 0.2), point: o, angular: k };
            // rapier's bodies (at rest) get these velocity changes, to f32.
            give_exchange(&mut world.bodies, (hub, &members), &mob, &ex).expect("members in the set");
            for (body, is_host) in [(hub, true), (members[0], false)] {
                let rb = &world.bodies[body];
                let (dv, dw) = mob.member_change(&ex, &vec_in(rb.center_of_mass()), is_host);
                let given = (vec_in(rb.linvel()) - dv).norm() + (vec_in(rb.angvel()) - dw).norm();
                assert!(given <= f64::from(Real::EPSILON) * (dv.norm() + dw.norm()), "{given:e}");
            }
        }
    }

    #[test]
    fn the_trials_rate_leaves_out_the_spin_of_the_normal_impulses_moment_about_the_start_axis() {
        // H13': the hub on the free nacelle (its centre on the axis `y`), the
        // balance's midpoint axis `z` tilted 0.05 rad off `a` about `x`.
        let (world, _, hub) = rotor(false);
        let (a, o) = (Vector3::y(), Vector3::new(0.0, 0.6, 0.0));
        let mob = composite(&world.bodies, &world.impulse_joints, hub, (&a, &o), &mut Vec::new())
            .expect("a composite");
        let z = Vector3::new(0.0, 0.05f64.cos(), 0.05f64.sin());
        // An impulse normal to z has a moment about a, which the host's spin takes ...
        let k_n = Vector3::new(0.0, -0.05f64.sin(), 0.05f64.cos()) * 2.0;
        let normal = Exchange { linear: Vector3::zeros(), point: o, angular: k_n };
        let spin = mob.spin_rate(&normal);
        let j_s = 4.0; // the hub's inertia about its axis (`rotor`)
        assert!((spin - a.dot(&k_n) / j_s).abs() < 1e-6 * spin.abs(), "{spin} against {}", a.dot(&k_n) / j_s);
        // ... and the trials do not: the rest of it turns neither the hub about a.
        let trial = mob.trial_spin_rate(&normal, &z);
        assert!(trial.abs() < 1e-6 * spin.abs(), "{trial:e} against {spin:e}");
        // Along z the trials take it whole; with z = a nothing is left out.
        let along = Exchange { angular: z * 0.7, ..normal };
        let whole = Exchange { angular: z * 0.7 + k_n, ..normal };
        let tol = 1e-9 * mob.spin_rate(&along).abs();
        assert!((mob.trial_spin_rate(&whole, &z) - mob.spin_rate(&along)).abs() < tol);
        let planar = Exchange { angular: Vector3::new(0.5, 0.7, -0.4), ..normal };
        assert_eq!(mob.trial_spin_rate(&planar, &a), mob.spin_rate(&planar));
    }

    #[test]
    fn on_a_pinned_arm_the_members_impulses_keep_the_shoulder_still_and_its_axial_momentum() {
        let (world, arm, hub) = arm_world(0.1, true);
        let (a, o) = (Vector3::z(), Vector3::x());
        let mut members = Vec::new();
        let mob = composite(&world.bodies, &world.impulse_joints, hub, (&a, &o), &mut members)
            .expect("a composite");
        assert_eq!(members, [arm]);
        let ex = Exchange {
            linear: Vector3::new(0.3, -0.7, 0.2),
            point: o,
            angular: Vector3::new(0.5, -0.4, 0.0),
        };
        // The arm turns about the shoulder's axis alone (f32 frames).
        let c = vec_in(world.bodies[arm].center_of_mass());
        let (dv, dw) = mob.member_change(&ex, &c, false);
        let scale = dv.norm() + dw.norm();
        assert!((dv + dw.cross(&-c)).norm() < 1e-6 * scale, "the shoulder moves: {dv:?} {dw:?}");
        assert!(dw.xy().norm() < 1e-6 * scale, "the arm tilts: {dw:?}");
        // The shoulder's reaction has no moment about its axis: the
        // impulses have the exchange's moment about it.
        let (_, moment, axial) = impulses(&world, &mob, &ex, (hub, &members), &Vector3::zeros(), (&a, &o));
        let wrench = o.cross(&ex.linear) + ex.angular;
        let tol = 1e-6 * (ex.linear.norm() + wrench.norm());
        assert!((moment.z - wrench.z).abs() < tol, "{} against {}", moment.z, wrench.z);
        assert!(axial.abs() < tol, "{axial:e}");
    }

    #[test]
    fn a_hub_on_an_arm_pinned_to_the_ground_moves_only_about_the_shoulder() {
        let elbow = Vector3::x();
        for e in [0.0, 0.1] {
            let mob = pinned_arm(e as Real);
            assert!((mob.mass - 46.0).abs() < 1e-9, "{}", mob.mass);
            // The elbow moves about the shoulder (r = 1 m) against the arm's
            // inertia there and the hub's effective mass at its pin, free to
            // turn about it (struck at `e` off its centre, normal to `e`):
            // `1 / (1 / m + e^2 / I)`.
            let hub = 1.0 / (1.0 / 40.0 + e * e / 1.25);
            let i_s = 0.5 + 6.0 * 0.25 + hub;
            let (dv, dw) = mob.response((&Vector3::y(), &elbow), &Vector3::zeros(), &elbow);
            assert!((dv - Vector3::y() / i_s).norm() < 1e-6 / i_s, "e = {e}: {dv:?} against {}", 1.0 / i_s);
            assert!((dw - Vector3::z() / i_s).norm() < 1e-6 / i_s, "e = {e}: {dw:?}");
            // Along the arm, out of the plane, or tilting: the shoulder holds.
            for (j, k) in [
                (Vector3::x(), Vector3::zeros()),
                (Vector3::z(), Vector3::zeros()),
                (Vector3::zeros(), Vector3::x()),
            ] {
                let (dv, dw) = mob.response((&j, &elbow), &k, &elbow);
                assert!(dv.norm() < 1e-9 && dw.norm() < 1e-9, "e = {e}, {j:?} {k:?}: {dv:?} {dw:?}");
            }
        }
    }

    #[test]
    fn a_moment_about_the_hubs_axis_meets_the_articulated_inertia_of_the_pinned_arm() {
        // H13: an impulse `tau` about the elbow's axis on the hub (the
        // balance's) turns the hub against the arm recoiling about the
        // shoulder. With the shoulder angle `phi` and the hub's angle `psi`
        // (its centre `e` out along the arm) the kinetic energy is
        // `1/2 I_a phi'^2 + 1/2 m (phi' + e psi')^2 + 1/2 I_h psi'^2`,
        // `I_a = 2.0` the arm's about the shoulder, and the impulse is the
        // generalised impulse `(0, tau)`: the hub's rate changes by
        // `tau / J_art`, `J_art = (I_a (m e^2 + I_h) + m I_h) / (I_a + m)`,
        // not by `tau / J_s` (`J_s = m e^2 + I_h`, the arm held).
        for e in [0.0_f64, 0.1] {
            let mob = pinned_arm(e as Real);
            let (m, i_h, i_a) = (40.0, 1.25, 2.0);
            let j_art = (i_a * (m * e * e + i_h) + m * i_h) / (i_a + m);
            let ex = Exchange { linear: Vector3::zeros(), point: Vector3::x(), angular: Vector3::z() * 0.7 };
            let rate = mob.spin_rate(&ex);
            assert!(
                (rate - 0.7 / j_art).abs() < 1e-6 * rate.abs(),
                "e = {e}: {rate} against {}",
                0.7 / j_art
            );
            if e > 0.0 {
                let j_s = m * e * e + i_h;
                assert!((rate - 0.7 / j_s).abs() > 0.1 * rate.abs(), "e = {e}: the arm held");
            }
        }
    }

    #[test]
    fn a_hub_jointed_to_a_fixed_body_or_to_nothing_has_no_composite() {
        let (world, _, hub) = rotor(true);
        let none = |w: &PhysicsWorld, b| {
            composite(&w.bodies, &w.impulse_joints, b, (&Vector3::y(), &Vector3::zeros()), &mut Vec::new())
                .is_none()
        };
        assert!(none(&world, hub));
        let mut world = PhysicsWorld::new();
        let lone = world.insert_body(RigidBodyBuilder::dynamic());
        world.step();
        assert!(none(&world, lone));
    }
}
