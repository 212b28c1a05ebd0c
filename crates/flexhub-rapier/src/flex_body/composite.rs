//! The composite of a jointed spin-axis host (theory page, H11, H14): the
//! host and every dynamic body connected to it through enabled impulse
//! joints, each joint's locked axes holding between its bodies, and what
//! the members' joints to fixed or kinematic bodies lock held against the
//! ground. Its mobility (the velocity change of every member that an
//! impulse on the host gives) is what the implicit exchange of the beams'
//! elastic momenta uses.

use super::dynamic_step::{residual, world_angular, Balance, Trials};
use super::set::{slot_mut, Slot};
use super::{FlexBodyError, FlexBodyHandle};
use crate::convert::{iso, vec_in, vec_out, world_inertia};
use crate::rapier::dynamics::{ImpulseJoint, ImpulseJointSet, RigidBody, RigidBodyHandle, RigidBodySet};
use nalgebra::{Matrix6, UnitQuaternion, Vector3, Vector6};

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

/// The most bodies (the host and its members) a composite takes: its
/// mobility is formed densely, `6 n` square (H14); a larger connected set
/// keeps the explicit exchange.
pub(super) const MAX_COMPOSITE_BODIES: usize = 8;

/// A member of a composite other than the host: its body and its twist
/// change (velocity of its centre, angular velocity) per wrench on the host
/// (force, moment about the host's centre), the locks holding (H14).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Member {
    /// The member's rigid body.
    pub body: RigidBodyHandle,
    /// Its block of the locked mobility against the host's.
    response: Matrix6<f64>,
}

/// Mass and the host's mobility in a composite body (world, f64): the
/// host's twist change per wrench on it, every joint of the connected
/// set of dynamic bodies and their joints to the ground holding (H14).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Mobility {
    /// Total mass \[kg\].
    pub mass: f64,
    /// Centre of mass (world) \[m\].
    pub com: Vector3<f64>,
    /// The host's centre (world) \[m\].
    centre: Vector3<f64>,
    /// The host's spin axis (world, unit).
    axis: Vector3<f64>,
    /// The change of the host's twist (velocity of its centre, angular
    /// velocity) per wrench on it (force, moment about its centre): the
    /// host's block of the locked mobility (H14).
    pub host: Matrix6<f64>,
}

/// The wrench (force, moment about `about`) of a linear impulse `j` at
/// `at` and an angular impulse `k`.
fn wrench((j, at): (&Vector3<f64>, &Vector3<f64>), k: &Vector3<f64>, about: &Vector3<f64>) -> Vector6<f64> {
    let m = (at - about).cross(j) + k;
    Vector6::new(j.x, j.y, j.z, m.x, m.y, m.z)
}

/// A twist's velocity and angular velocity.
fn split(d: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (Vector3::new(d[0], d[1], d[2]), Vector3::new(d[3], d[4], d[5]))
}

impl Mobility {
    /// The host's twist change (velocity of its centre, angular velocity)
    /// for a linear impulse `j` at `at` and an angular impulse `k` on it
    /// (world), the composite answering (H14).
    fn host_change(&self, (j, at): (&Vector3<f64>, &Vector3<f64>), k: &Vector3<f64>) -> Vector6<f64> {
        self.host * wrench((j, at), k, &self.centre)
    }

    /// The host's rate change about its axis for the exchange `ex`, `a . dw_h`
    /// (H13, H14) \[rad/s\].
    pub(super) fn spin_rate(&self, ex: &Exchange) -> f64 {
        let (_, dw) = split(&self.host_change((&ex.linear, &ex.point), &ex.angular));
        self.axis.dot(&dw)
    }

    /// The host's rate change about its axis that the beams' trials take
    /// for the exchange `ex` (H13'): [`Mobility::spin_rate`] less the spin
    /// that the part of `ex`'s angular impulse normal to the balance's
    /// midpoint axis `axis` gives through its moment about this axis
    /// (H11'''). The balance counts that part as normal momentum: with it
    /// the trials' rate would break the balance along `axis` at its
    /// solution. The host is still given it ([`Mobility::member_change`]).
    pub(super) fn trial_spin_rate(&self, ex: &Exchange, axis: &Vector3<f64>) -> f64 {
        let a = self.axis;
        let normal = ex.angular - axis * axis.dot(&ex.angular);
        self.spin_rate(&Exchange { angular: ex.angular - a * a.dot(&normal), ..*ex })
    }

    /// The host's velocity change at the point `x` (on its spin axis: the
    /// frame origin of a beam) and its angular velocity change for a
    /// linear impulse `j` at `at` and an angular impulse `k` (world)
    /// \[m/s, rad/s\]; the beams take the part of the latter normal to the
    /// axis, the balance the rest ([`Mobility::spin_rate`]).
    pub(super) fn response(
        &self,
        (j, at): (&Vector3<f64>, &Vector3<f64>),
        k: &Vector3<f64>,
        x: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let (dv, dw) = split(&self.host_change((j, at), k));
        (dv + dw.cross(&(x - self.centre)), dw)
    }

    /// The velocity change of the host's centre (`member` `None`) or of a
    /// member's centre, and its angular velocity change, for the exchange
    /// `ex` (H11'', H14) \[m/s, rad/s\].
    pub(super) fn member_change(
        &self,
        ex: &Exchange,
        member: Option<&Member>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let f = wrench((&ex.linear, &ex.point), &ex.angular, &self.centre);
        split(&(member.map_or(self.host, |m| m.response) * f))
    }
}

/// The largest number of twist components of a composite, `6 n`.
const MAX_TWISTS: usize = 6 * MAX_COMPOSITE_BODIES;

/// The mobility of a composite's twists `x` (6 per body, the velocity of
/// its centre and its angular velocity), `n6` square, row-major, dense (H14).
struct Twists {
    n6: usize,
    w: Vec<f64>,
}

impl Twists {
    /// The 6 x 6 block of body `i`'s twist per body `j`'s wrench.
    fn block(&self, i: usize, j: usize) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| self.w[(6 * i + r) * self.n6 + 6 * j + c])
    }

    /// Locks `g . x = 0` (H11', H14): `W - (W g) (W g)^T / (g^T W g)`, a
    /// lock that earlier ones imply (`g^T W g = 0`) skipped. `g` is given
    /// by its blocks on at most two bodies (`(index, 6 entries)`).
    fn lock(&mut self, g: &[(usize, Vector6<f64>)]) {
        let n6 = self.n6;
        let mut wg = [0.0; MAX_TWISTS];
        for (out, row) in wg[..n6].iter_mut().zip(self.w.chunks_exact(n6)) {
            *out = g
                .iter()
                .map(|(i, gi)| gi.iter().zip(&row[6 * i..6 * i + 6]).map(|(x, y)| x * y).sum::<f64>())
                .sum();
        }
        let d: f64 = g
            .iter()
            .map(|(i, gi)| gi.iter().zip(&wg[6 * i..6 * i + 6]).map(|(x, y)| x * y).sum::<f64>())
            .sum();
        let trace: f64 = (0..n6).map(|r| self.w[r * n6 + r]).sum();
        let scale = trace * g.iter().map(|(_, gi)| gi.norm_squared()).sum::<f64>();
        if d > 1e-12 * scale {
            for (row, &f) in self.w.chunks_exact_mut(n6).zip(&wg[..n6]) {
                let f = f / d;
                for (x, y) in row.iter_mut().zip(&wg[..n6]) {
                    *x -= f * y;
                }
            }
        }
    }
}

/// The composite of `host` (spin axis `a`, world): the host and every
/// dynamic body connected to it through enabled impulse joints (at most
/// [`MAX_COMPOSITE_BODIES`]), its mobility the constrained inverse of the
/// bodies' block-diagonal mass matrix under every such joint's locked axes,
/// between members and to fixed or kinematic bodies (H14). `None`
/// otherwise: the host jointed to a fixed or kinematic body (the ground
/// takes what the joint carries), the host alone, a member or the host
/// with locked axes or no positive mass and inertia, a larger set.
/// `members` is set to the members other than the host (a scratch the
/// caller keeps).
///
/// # Errors
/// [`FlexBodyError::MultibodyHost`] if the host or a body of its
/// connected set is a multibody link (`multibody`), whose joints the
/// mobility would miss.
pub(super) fn composite(
    bodies: &RigidBodySet,
    joints: &ImpulseJointSet,
    multibody: impl Fn(RigidBodyHandle) -> bool,
    (host, a): (RigidBodyHandle, &Vector3<f64>),
    members: &mut Vec<Member>,
) -> Result<Option<Mobility>, FlexBodyError> {
    members.clear();
    let mut set: [Option<RigidBodyHandle>; MAX_COMPOSITE_BODIES] = [None; MAX_COMPOSITE_BODIES];
    // (the set, breadth first from the host, and its mobility)
    let mobility = connected(bodies, joints, &multibody, (host, a), (&mut set, members));
    match set.iter().flatten().chain(members.iter().map(|m| &m.body)).find(|&&b| multibody(b)) {
        Some(&link) => {
            members.clear();
            Err(FlexBodyError::MultibodyHost { body: host, link })
        }
        None => Ok(mobility),
    }
}

/// [`composite`]'s set and mobility; `set` keeps the bodies reached (the
/// host first) when it stops early.
fn connected(
    bodies: &RigidBodySet,
    joints: &ImpulseJointSet,
    multibody: &impl Fn(RigidBodyHandle) -> bool,
    (host, a): (RigidBodyHandle, &Vector3<f64>),
    (set, members): (&mut [Option<RigidBodyHandle>; MAX_COMPOSITE_BODIES], &mut Vec<Member>),
) -> Option<Mobility> {
    let rb = bodies.get(host)?;
    let usable = |body: &RigidBody| body.is_dynamic() && body.locked_axes().is_empty() && body.mass() > 0.0;
    set[0] = Some(host);
    if !usable(rb) || multibody(host) {
        return None;
    }
    let grounded = |b: RigidBodyHandle| bodies.get(b).is_some_and(|body| !body.is_dynamic());
    // The connected set, breadth first from the host (index 0).
    let mut n = 1;
    let index = |set: &[Option<RigidBodyHandle>], b: RigidBodyHandle| set.iter().position(|&s| s == Some(b));
    let mut next = 0;
    while next < n {
        let body = set[next]?;
        for (b1, b2, _, _) in joints.attached_enabled_joints(body) {
            let other = if b1 == body { b2 } else { b1 };
            if grounded(other) {
                if body == host {
                    return None;
                }
                continue;
            }
            if index(&set[..], other).is_some() {
                continue;
            }
            let o = bodies.get(other)?;
            if multibody(other) && n < MAX_COMPOSITE_BODIES {
                set[n] = Some(other);
                return None;
            }
            if !usable(o) || n == MAX_COMPOSITE_BODIES {
                return None;
            }
            set[n] = Some(other);
            n += 1;
        }
        next += 1;
    }
    if n == 1 {
        return None;
    }
    // The block-diagonal inverse mass matrix of the twists (each body's
    // velocity of its centre and angular velocity).
    let n6 = 6 * n;
    let mut w = Twists { n6, w: vec![0.0; n6 * n6] };
    let (mut mass, mut moment) = (0.0, Vector3::zeros());
    let mut centres = [Vector3::zeros(); MAX_COMPOSITE_BODIES];
    for i in 0..n {
        let body = bodies.get(set[i]?)?;
        let m = f64::from(body.mass());
        let inertia = world_inertia(body);
        let inv = ((inertia + inertia.transpose()) * 0.5).try_inverse()?;
        centres[i] = vec_in(body.center_of_mass());
        mass += m;
        moment += centres[i] * m;
        for r in 0..3 {
            w.w[(6 * i + r) * n6 + 6 * i + r] = 1.0 / m;
            for c in 0..3 {
                w.w[(6 * i + 3 + r) * n6 + 6 * i + 3 + c] = 0.5 * (inv[(r, c)] + inv[(c, r)]);
            }
        }
    }
    // Every joint's locks (H14): those between members once (from the
    // side of its first body), those to the ground from the member's.
    for i in 0..n {
        let handle = set[i]?;
        let body = bodies.get(handle)?;
        for (b1, b2, _, joint) in joints.attached_enabled_joints(handle) {
            let (on_body1, other) = if b1 == handle { (true, b2) } else { (false, b1) };
            let j = index(&set[..n], other);
            if j.is_some() && !on_body1 {
                continue;
            }
            lock_joint(&mut w, joint, (body, on_body1), (i, j), &centres);
        }
    }
    let host_block = w.block(0, 0);
    for (i, body) in set.iter().enumerate().take(n).skip(1) {
        // (the mobility is symmetric: the block's mean with its mirror's)
        let response = (w.block(i, 0) + w.block(0, i).transpose()) * 0.5;
        members.push(Member { body: (*body)?, response });
    }
    let host = (host_block + host_block.transpose()) * 0.5;
    Some(Mobility { mass, com: moment / mass, centre: centres[0], axis: *a, host })
}

/// Locks in the mobility `w` the axes that `joint` locks, in the frame
/// of `body` (its first body if `on_body1`), between the bodies `(i, j)`
/// (`i` that body, `j` the other or `None` for the ground; centres
/// `centres`): a locked linear axis `e` at the anchor `s` asks the
/// relative velocity there, `e . (v_j + w_j x (s - c_j) - v_i - w_i x (s - c_i)) = 0`,
/// a locked angular axis `e . (w_j - w_i) = 0` (H14).
fn lock_joint(
    w: &mut Twists,
    joint: &ImpulseJoint,
    (body, on_body1): (&RigidBody, bool),
    (i, j): (usize, Option<usize>),
    centres: &[Vector3<f64>],
) {
    let data = &joint.data;
    let frame = iso(body.position()) * iso(if on_body1 { &data.local_frame1 } else { &data.local_frame2 });
    let s = frame.translation.vector;
    let bits = data.locked_axes.bits();
    let row = |k: usize, c: &Vector3<f64>, e: &Vector3<f64>| {
        let ang = if k < 3 { (s - c).cross(e) } else { *e };
        let lin = if k < 3 { *e } else { Vector3::zeros() };
        Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    };
    for k in 0..6 {
        if bits & (1 << k) == 0 {
            continue;
        }
        let e = frame.rotation * Vector3::ith(k % 3, 1.0);
        match j {
            Some(j) => w.lock(&[(i, -row(k, &centres[i], &e)), (j, row(k, &centres[j], &e))]),
            None => w.lock(&[(i, row(k, &centres[i], &e))]),
        }
    }
}

/// Gives every member of the composite, the host and `members` (as
/// [`composite`] set them), its share of the composite's response to the
/// exchange `ex` (H11'', H14): its velocity change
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
    (host, members): (RigidBodyHandle, &[Member]),
    mobility: &Mobility,
    ex: &Exchange,
) -> Result<(), FlexBodyError> {
    let give = |rb: &mut RigidBody, member: Option<&Member>| {
        let (dv, dw) = mobility.member_change(ex, member);
        rb.set_linvel(vec_out(&(vec_in(rb.linvel()) + dv)), true);
        rb.set_angvel(vec_out(&(vec_in(rb.angvel()) + dw)), true);
    };
    give(bodies.get_mut(host).ok_or(FlexBodyError::MissingBody { body: host })?, None);
    for member in members {
        let body = member.body;
        give(bodies.get_mut(body).ok_or(FlexBodyError::MissingBody { body })?, Some(member));
    }
    Ok(())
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
    use super::{composite, give_exchange, Exchange, FlexBodyError, Member, Mobility};
    use crate::convert::{vec_in, world_inertia};
    use crate::rapier::prelude::{
        MassProperties, PhysicsWorld, Real, RevoluteJointBuilder, RigidBodyBuilder, RigidBodyHandle, Vector,
    };
    use nalgebra::{DMatrix, DVector, Vector3};

    /// The composite of `hub` with the spin axis `a` and no multibody joint.
    fn composite_of(
        world: &PhysicsWorld,
        hub: RigidBodyHandle,
        a: &Vector3<f64>,
        members: &mut Vec<Member>,
    ) -> Option<Mobility> {
        composite(&world.bodies, &world.impulse_joints, |_| false, (hub, a), members).expect("no multibody")
    }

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
    fn the_composite_of_a_hub_on_a_free_nacelle_has_their_mass_and_spins_the_hub_alone_about_its_axis() {
        let (world, _, hub) = rotor(false);
        let a = Vector3::y();
        let mut members = Vec::new();
        let mob = composite_of(&world, hub, &a, &mut members).expect("a composite");
        assert!((mob.mass - 612.0).abs() < 1e-9 * 612.0, "{}", mob.mass);
        let com = 0.6 * 100.0 / 612.0;
        assert!((mob.com - Vector3::new(0.0, com, 0.0)).norm() < 1e-6, "{:?}", mob.com);
        // About the axis the hub spins on its own inertia (4), the nacelle
        // still (the joint passes no moment about it). About a normal axis
        // both turn together, with their parallel-axis terms.
        let o = Vector3::new(0.0, 0.6, 0.0);
        let spin = Exchange { linear: Vector3::zeros(), point: o, angular: a * 0.7 };
        let (_, dw) = mob.member_change(&spin, None);
        assert!((dw - a * 0.7 / 4.0).norm() < 1e-6 * 0.7 / 4.0, "{dw:?}");
        let (dv, dw) = mob.member_change(&spin, Some(&members[0]));
        assert!(dv.norm() + dw.norm() < 1e-9, "the nacelle moves: {dv:?} {dw:?}");
        let cube = 512.0 * 0.8 * 0.8 / 6.0;
        let normal = cube + 2.0 + 512.0 * com * com + 100.0 * (0.6 - com) * (0.6 - com);
        // (a moment alone turns the composite about its centre of mass)
        let tilt = Exchange { linear: Vector3::zeros(), point: o, angular: Vector3::x() * 0.7 };
        for member in [None, Some(&members[0])] {
            let (_, dw) = mob.member_change(&tilt, member);
            assert!((dw - Vector3::x() * 0.7 / normal).norm() < 1e-5 * 0.7 / normal, "{dw:?}");
        }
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
        composite_of(&world, hub, &Vector3::z(), &mut Vec::new()).expect("a composite")
    }

    /// The members' impulses for `ex` (H11''), `m_k dv_k` at each centre
    /// and `I_k dw_k` in rapier's mass and world inertia: their sum, their
    /// moment about `about`, and the host's moment about its axis `(a, o)`.
    fn impulses(
        world: &PhysicsWorld,
        mob: &Mobility,
        ex: &Exchange,
        (host, members): (RigidBodyHandle, &[Member]),
        about: &Vector3<f64>,
        (a, o): (&Vector3<f64>, &Vector3<f64>),
    ) -> (Vector3<f64>, Vector3<f64>, f64) {
        let (mut linear, mut moment, mut axial) = (Vector3::zeros(), Vector3::zeros(), 0.0);
        for (body, member) in [(host, None)].into_iter().chain(members.iter().map(|m| (m.body, Some(m)))) {
            let is_host = member.is_none();
            let rb = &world.bodies[body];
            let c = vec_in(rb.center_of_mass());
            let (dv, dw) = mob.member_change(ex, member);
            let (p, l) = (dv * f64::from(rb.mass()), world_inertia(rb) * dw);
            linear += p;
            moment += (c - about).cross(&p) + l;
            if is_host {
                axial = a.dot(&((c - o).cross(&p) + l));
            }
        }
        (linear, moment, axial)
    }

    /// `64 eps cond(M)`, `M` the block-diagonal mass matrix of the
    /// composite's bodies: the round-off of the members' impulses `M W' f`
    /// through the locked mobility `W'` (of the size of `M^-1`), relative.
    fn roundoff(world: &PhysicsWorld, bodies: &[RigidBodyHandle]) -> f64 {
        let (mut large, mut small) = (0.0_f64, f64::INFINITY);
        for &b in bodies {
            let rb = &world.bodies[b];
            let eig = world_inertia(rb).symmetric_eigenvalues();
            for x in [f64::from(rb.mass()), eig.max(), eig.min()] {
                large = large.max(x);
                small = small.min(x);
            }
        }
        64.0 * f64::EPSILON * large / small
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
            let mob = composite_of(&world, hub, &a, &mut members).expect("a composite");
            assert_eq!(members.len(), 1);
            let bodies = [hub, members[0].body];
            // No moment about the spin axis, and one (the exchange's `K` is
            // normal to the midpoint axis, not to this one: H11''').
            for along in [0.0, 0.3] {
                let angular = k + a * along;
                let ex = Exchange { linear: Vector3::new(0.3, -0.7, 0.2), point: o, angular };
                let (linear, moment, axial) =
                    impulses(&world, &mob, &ex, (hub, &members), &mob.com, (&a, &o));
                let wrench = (o - mob.com).cross(&ex.linear) + ex.angular;
                let tol = roundoff(&world, &bodies) * (ex.linear.norm() + wrench.norm());
                assert!((linear - ex.linear).norm() < tol, "{linear:?} against {:?} ({tol:e})", ex.linear);
                assert!((moment - wrench).norm() < tol, "{moment:?} against {wrench:?} ({tol:e})");
                // The host's momentum about its axis takes the exchange's moment about it.
                assert!((axial - along).abs() < tol, "{axial:e} against {along}");
            }
            let ex = Exchange { linear: Vector3::new(0.3, -0.7, 0.2), point: o, angular: k };
            // rapier's bodies (at rest) get these velocity changes, to f32.
            give_exchange(&mut world.bodies, (hub, &members), &mob, &ex).expect("members in the set");
            for (body, member) in [(hub, None), (members[0].body, Some(&members[0]))] {
                let rb = &world.bodies[body];
                let (dv, dw) = mob.member_change(&ex, member);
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
        let mob = composite_of(&world, hub, &a, &mut Vec::new()).expect("a composite");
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
        let mob = composite_of(&world, hub, &a, &mut members).expect("a composite");
        assert_eq!(members.len(), 1);
        assert_eq!(members[0].body, arm);
        let ex = Exchange {
            linear: Vector3::new(0.3, -0.7, 0.2),
            point: o,
            angular: Vector3::new(0.5, -0.4, 0.0),
        };
        // The arm turns about the shoulder's axis alone (f32 frames).
        let c = vec_in(world.bodies[arm].center_of_mass());
        let (dv, dw) = mob.member_change(&ex, Some(&members[0]));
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
            // (the hub's own turn: about its axis alone; struck through its
            // centre, e = 0, it does not turn at all)
            assert!(dw.xy().norm() < 1e-9 / i_s, "e = {e}: {dw:?}");
            if e == 0.0 {
                assert!(dw.z.abs() < 1e-6 / i_s, "e = {e}: {dw:?}");
            }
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

    /// A planar chain along world `x` of three links on revolute joints
    /// about world `z` (lengths 1, 0.8, 0.6 m; 5, 4, 3 kg; each centre at
    /// `d_i` out from its joint, own inertias 0.4, 0.25, 0.1 kg m^2 about
    /// `z`), the first pinned to a fixed base at the origin if `grounded`
    /// (else free); the links' handles.
    fn chain3(grounded: bool) -> (PhysicsWorld, [RigidBodyHandle; 3]) {
        let mut world = PhysicsWorld::new();
        let base = world.insert_body(RigidBodyBuilder::fixed());
        let (lengths, masses, inertias) = ([1.0, 0.8, 0.6], [5.0, 4.0, 3.0], [0.4, 0.25, 0.1]);
        let mut links = Vec::new();
        let mut x = 0.0;
        for k in 0..3 {
            let d = CHAIN3_D[k];
            let link = world.insert_body(
                RigidBodyBuilder::dynamic().translation(Vector::new(x, 0.0, 0.0)).additional_mass_properties(
                    MassProperties::new(
                        Vector::new(d, 0.0, 0.0),
                        masses[k],
                        Vector::new(0.05, inertias[k], inertias[k]),
                    ),
                ),
            );
            if k > 0 {
                let anchor = Vector::new(lengths[k - 1], 0.0, 0.0);
                world.insert_impulse_joint(
                    links[k - 1],
                    link,
                    RevoluteJointBuilder::new(Vector::Z).local_anchor1(anchor),
                );
            } else if grounded {
                world.insert_impulse_joint(base, link, RevoluteJointBuilder::new(Vector::Z));
            }
            links.push(link);
            x += lengths[k];
        }
        world.gravity = Vector::ZERO;
        world.step();
        (world, [links[0], links[1], links[2]])
    }

    /// The centres' offsets from their joints in [`chain3`] \[m\].
    const CHAIN3_D: [Real; 3] = [0.5, 0.3, 0.45];

    #[test]
    fn on_a_grounded_three_link_chain_an_impulse_on_the_last_link_meets_the_chains_mass_matrix() {
        // H14: the pinned planar chain's absolute angles `theta_i` (along
        // `x`) give link `i`'s centre the velocity `sum_j A_ij theta_j'`
        // along `y`, `A_ij = L_j` (j < i), `d_i` (j = i), and the mass
        // matrix `M = sum_i m_i A_i A_i^T + diag(I_i)`. A moment `tau` about
        // `z` on link 3 is the generalised impulse `(0, 0, tau)`; a force
        // `F` along `y` at link 3's joint is `F (L_1, L_2, 0)`. Each link's
        // rate changes by `M^-1 Q`, the joint point's velocity by
        // `(L_1, L_2, 0) . M^-1 Q`.
        let (world, links) = chain3(true);
        let mut members = Vec::new();
        let mob = composite_of(&world, links[2], &Vector3::z(), &mut members).expect("a composite");
        assert_eq!(members.len(), 2);
        let (l, m, i) = ([1.0, 0.8, 0.6], [5.0, 4.0, 3.0], [0.4, 0.25, 0.1]);
        let d = CHAIN3_D.map(f64::from);
        let mut mass = DMatrix::<f64>::zeros(3, 3);
        for k in 0..3 {
            let a = DVector::from_fn(3, |j, _| {
                if j < k {
                    l[j]
                } else if j == k {
                    d[k]
                } else {
                    0.0
                }
            });
            mass += &a * a.transpose() * m[k];
            mass[(k, k)] += i[k];
        }
        let inverse = mass.try_inverse().expect("positive definite");
        let joint = Vector3::new(1.8, 0.0, 0.0);
        let cases = [
            (Vector3::zeros(), Vector3::z() * 0.7, DVector::from_vec(vec![0.0, 0.0, 0.7])),
            (Vector3::y() * 0.4, Vector3::zeros(), DVector::from_vec(vec![0.4 * l[0], 0.4 * l[1], 0.0])),
        ];
        for (j, k, q) in cases {
            let rates = &inverse * q;
            let ex = Exchange { linear: j, point: joint, angular: k };
            let scale = rates.norm();
            assert!(
                (mob.spin_rate(&ex) - rates[2]).abs() < 1e-6 * scale,
                "{} against {}",
                mob.spin_rate(&ex),
                rates[2]
            );
            for member in &members {
                let rate = if member.body == links[0] { rates[0] } else { rates[1] };
                let (_, dw) = mob.member_change(&ex, Some(member));
                assert!((dw - Vector3::z() * rate).norm() < 1e-6 * scale, "{dw:?} against {rate}");
            }
            let (dv, _) = mob.response((&j, &joint), &k, &joint);
            let at_joint = l[0] * rates[0] + l[1] * rates[1];
            assert!((dv - Vector3::y() * at_joint).norm() < 1e-6 * scale, "{dv:?} against {at_joint}");
        }
    }

    #[test]
    fn on_a_free_three_link_chain_the_members_impulses_are_the_exchange() {
        // No ground joint: the three links' impulses sum to the exchange's
        // linear impulse and moment (the joints' reactions cancel), and the
        // host's momentum about its axis takes the exchange's moment about it.
        let (mut world, links) = chain3(false);
        let (a, o) = (Vector3::z(), Vector3::new(1.8, 0.0, 0.0));
        let mut members = Vec::new();
        let mob = composite_of(&world, links[2], &a, &mut members).expect("a composite");
        assert_eq!(members.len(), 2);
        for along in [0.0, 0.3] {
            let ex = Exchange {
                linear: Vector3::new(0.3, -0.7, 0.2),
                point: o,
                angular: Vector3::new(0.5, -0.4, along),
            };
            let (linear, moment, _) = impulses(&world, &mob, &ex, (links[2], &members), &mob.com, (&a, &o));
            let wrench = (o - mob.com).cross(&ex.linear) + ex.angular;
            let tol = roundoff(&world, &links) * (ex.linear.norm() + wrench.norm());
            assert!((linear - ex.linear).norm() < tol, "{linear:?} against {:?} ({tol:e})", ex.linear);
            assert!((moment - wrench).norm() < tol, "{moment:?} against {wrench:?} ({tol:e})");
        }
        // (rapier's bodies take the changes, as on the two-body composites)
        let ex = Exchange { linear: Vector3::y(), point: o, angular: Vector3::z() };
        give_exchange(&mut world.bodies, (links[2], &members), &mob, &ex).expect("members in the set");
        assert!(world.bodies[links[0]].angvel().z.abs() > 0.0, "the first link recoils");
    }

    #[test]
    fn a_chain_with_a_multibody_member_is_refused_and_one_with_too_many_bodies_has_no_composite() {
        let (world, links) = chain3(true);
        let mut members = Vec::new();
        let refused = composite(
            &world.bodies,
            &world.impulse_joints,
            |b| b == links[0],
            (links[2], &Vector3::z()),
            &mut members,
        );
        match refused {
            Err(FlexBodyError::MultibodyHost { body, link }) => {
                assert_eq!((body, link), (links[2], links[0]))
            }
            other => panic!("a member on a multibody joint: {other:?}"),
        }
        assert!(members.is_empty());
        // (the host itself)
        let refused = composite(
            &world.bodies,
            &world.impulse_joints,
            |b| b == links[2],
            (links[2], &Vector3::z()),
            &mut members,
        );
        assert!(matches!(refused, Err(FlexBodyError::MultibodyHost { .. })), "{refused:?}");
        // MAX_COMPOSITE_BODIES + 1 free bodies in a row
        let mut world = PhysicsWorld::new();
        let mut last = None;
        for k in 0..=super::MAX_COMPOSITE_BODIES {
            let body = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(k as Real, 0.0, 0.0))
                    .additional_mass_properties(MassProperties::new(Vector::ZERO, 1.0, Vector::splat(0.1))),
            );
            if let Some(prev) = last {
                world.insert_impulse_joint(
                    prev,
                    body,
                    RevoluteJointBuilder::new(Vector::Z).local_anchor1(Vector::new(1.0, 0.0, 0.0)),
                );
            }
            last = Some(body);
        }
        world.gravity = Vector::ZERO;
        world.step();
        assert!(composite_of(&world, last.expect("bodies"), &Vector3::z(), &mut Vec::new()).is_none());
    }

    #[test]
    fn a_hub_jointed_to_a_fixed_body_or_to_nothing_has_no_composite() {
        let (world, _, hub) = rotor(true);
        let none = |w: &PhysicsWorld, b| composite_of(w, b, &Vector3::y(), &mut Vec::new()).is_none();
        assert!(none(&world, hub));
        let mut world = PhysicsWorld::new();
        let lone = world.insert_body(RigidBodyBuilder::dynamic());
        world.step();
        assert!(none(&world, lone));
    }
}
