//! The coupled step of a dynamic host (theory page, H1-H10): the hub
//! rate about the shared spin axis and every beam's modes solved together
//! by Newton's method on the discrete momentum balance about the axis, the
//! rate written back to rapier, the normal momenta exchanged as impulses.
//! Each beam's modes take the free step's discrete Euler-Lagrange
//! equations (F2, F3 of [`super::free_coupling`]) under the host's whole
//! motion: the trial spin rate about the axis plus the tilt rates, gravity
//! and the frame origin's velocity change, extrapolated to the step (H8).

use super::checks::AXIS_TOLERANCE;
use super::composite::{Exchange, Mobility};
use super::free_coupling::{ElasticMidpoint, FreeMotion};
use super::motor::MotorLaw;
use super::set::{slot, slot_mut, Host, Slot};
use super::{FlexBodyError, StepRate};
use crate::convert::{iso, vec_in, vec_out, world_inertia};
use crate::rapier::dynamics::{RigidBody, RigidBodyHandle};
use crate::rapier::math::Vector;
use flexhub_beam::ParamError;
use flexhub_beam::{BaseMotion, FlexBeam};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

#[cfg(test)]
mod tests;

/// What a beam's last spin-axis step read from rapier and gave the beam,
/// for the next step's extrapolation (H8), world components.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct SpinHistory {
    /// The host's angular velocity rapier held at the step's start \[rad/s\].
    omega: Vector3<f64>,
    /// The frame origin's velocity rapier held at the step's start \[m/s\].
    origin_velocity: Vector3<f64>,
    /// The frame origin's velocity the beam was given for the step (H8) \[m/s\].
    pub(super) origin_given: Vector3<f64>,
    /// The beam's `z` (world) at the step's predicted midpoint, the
    /// direction of its spin momentum (H11).
    pub(super) axis: Vector3<f64>,
    /// The difference of the last two origin velocities rapier held, over
    /// the step (the acceleration half a step before the last step's
    /// midpoint); zero at the first step \[m/s^2\].
    origin_acceleration: Vector3<f64>,
}

/// Per-beam quantities of one coupled step (kept in the beam: no per-step allocation).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct StepWork {
    /// `+1` if the beam's `z` is along the host's coupled axis, `-1` if anti-parallel.
    pub(super) sign: f64,
    /// World rotation of the base frame at the step's predicted midpoint (H8).
    pub(super) mid: UnitQuaternion<f64>,
    /// The step's motion in base components (H8), the angular velocity that of the last trial.
    pub(super) motion: FreeMotion,
    /// Torque about the base `z` of the origin impulse at the step's start,
    /// over `h`: `(S_k x (-dV))_z / h` (H9) \[N m\].
    pub(super) node_torque: f64,
    /// The elastic momenta of the last trial (F4).
    pub(super) last: ElasticMidpoint,
    /// What this step read and gave, for the next (once the step is done).
    pub(super) now: SpinHistory,
    /// The last spin-axis step's [`SpinHistory`] (`None` after a free step or at the first step).
    pub(super) history: Option<SpinHistory>,
    /// The frame origin at the step's start (world) \[m\].
    pub(super) origin: Vector3<f64>,
    /// The composite's response to the exchange that the last trials saw
    /// (H11): origin jump and rate (base), origin velocity (world).
    pub(super) exchange_response: (Vector3<f64>, Vector3<f64>, Vector3<f64>),
}

impl StepWork {
    /// Forgets the last step's velocities: the next step starts from rapier's (H8).
    pub(super) fn forget(&mut self) {
        self.history = None;
    }
}

/// A dynamic host's pose, centre of mass, linear and angular velocity
/// (world) and mass, f64.
pub(super) type HostState = (Isometry3<f64>, Vector3<f64>, Vector3<f64>, Vector3<f64>, f64);

/// What both dynamic-host steps ([`step_dynamic`], the free host's
/// `step_free`) are given: read and checked once by the set's step, which
/// has already refused a step too long for any of the host's beams.
#[derive(Debug, Clone, Copy)]
pub(super) struct HostStep {
    /// The host.
    pub body: RigidBodyHandle,
    /// rapier's substeps per step.
    pub substeps: usize,
    /// The step \[s\].
    pub h: f64,
    /// Gravity (world) \[m/s^2\].
    pub g: Vector3<f64>,
    /// The host's state at the step's start.
    pub state: HostState,
}

/// The [`HostState`] of `rb`.
///
/// # Errors
/// [`FlexBodyError::InvalidParameter`] if any is not finite.
pub(super) fn host_state(rb: &RigidBody) -> Result<HostState, FlexBodyError> {
    let pose = iso(rb.position());
    let (c, v, w) = (vec_in(rb.center_of_mass()), vec_in(rb.linvel()), vec_in(rb.angvel()));
    let mass = f64::from(rb.mass());
    if !(c.iter().chain(v.iter()).chain(w.iter()).all(|x| x.is_finite()) && mass.is_finite()) {
        return Err(FlexBodyError::InvalidParameter(ParamError::rule(
            "host state",
            f64::NAN,
            "position, velocity and mass must be finite",
        )));
    }
    Ok((pose, c, v, w, mass))
}

/// The coupled spin step of one dynamic host (module docs, H1-H6).
pub(super) fn step_dynamic(
    slots: &mut [Slot],
    host: &mut Host,
    rb: &mut RigidBody,
    step: &HostStep,
) -> Result<(), FlexBodyError> {
    let HostStep { body, substeps, h, g, state: (pose, c, v_c, omega, mass) } = *step;
    let handles = &host.beams[..];
    let Some(&first) = handles.first() else { return Ok(()) };
    let base0 = pose * slot(slots, first).ok_or(FlexBodyError::MissingBeam(first))?.frame;
    let a = base0.rotation * Vector3::z();
    let o = base0.translation.vector;
    let ic = world_inertia(rb);
    let j = a.dot(&(ic * a)) + mass * a.cross(&(c - o)).norm_squared();
    let omega_cur = omega.dot(&a);
    check_rate(body, h, omega_cur, StepRate::HubRate)?;
    // The torque about the axis that rapier is about to apply in its own
    // step and that the hook can read (user torque and force, gravity on
    // the folded body): taken into this step's balance and pre-compensated
    // in the rate written back (module docs, "Limits").
    let force = vec_in(rb.user_force()) + g * (mass * f64::from(rb.gravity_scale()));
    // (pure torque, torque of the forces at the centre of mass)
    let (torque_user, torque_force) = (a.dot(&vec_in(rb.user_torque())), a.dot(&(c - o).cross(&force)));
    let torque = torque_user + torque_force;
    // Per-beam setup: sign, the step's motion (H8), previous momentum.
    let mut previous = 0.0;
    // The beams' rigid inertia about the axis (folded into `j`).
    let mut rigid_beams = 0.0;
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let base = pose * b.frame;
        let cos = (base.rotation * Vector3::z()).dot(&a);
        if cos.abs() < 1.0 - AXIS_TOLERANCE {
            return Err(FlexBodyError::NonParallelAxes { body, cos: cos.abs() });
        }
        // (the lever at the last step's midpoint, where rapier's velocity is)
        let lever = UnitQuaternion::from_scaled_axis(omega * (-0.5 * h)) * (base.translation.vector - c);
        let origin_velocity = v_c + omega.cross(&lever);
        prepare_beam(b, (&base, cos.signum()), (&omega, &origin_velocity), h, &g);
        previous += cos.signum() * b.spin_momentum;
        rigid_beams += rigid_axial_inertia(&b.beam, &base, &a, &o);
    }
    // Newton's first rate: rapier's plus the last step's coupled change
    // (its residual then starts near the solution's, one trial fewer).
    let first_beam = slot(slots, first).ok_or(FlexBodyError::MissingBeam(first))?;
    let start = match (first_beam.work.history, first_beam.last_rates) {
        (Some(last), Some((solved, _))) => omega_cur + a.dot(&(solved - last.omega)),
        _ => omega_cur,
    };
    let start = if (start * h).abs() <= MAX_RATE_STEP { start } else { omega_cur };
    let motor = host.motor.map(|m| m.law);
    // (on its own the host's balance is solved without the motor's bound
    // and again with the impulse held there if it passes it, M7; a
    // composite's exchange is solved once, with the bound in the balance)
    let alone = host.mobility.is_none();
    let unbounded = motor.map(|m| if alone { MotorLaw { limit: f64::INFINITY, ..m } } else { m });
    let mut balance = Balance {
        j,
        host: j - rigid_beams,
        omega_cur,
        previous,
        carry: host.carry,
        torque,
        axis: None,
        start,
        motor: unbounded,
    };
    let (mut w, given) =
        solve_balance(slots, (handles, body), (host.mobility, &mut host.exchange), &balance, (h, &a, o))?;
    if let Some(m) = motor.filter(|_| alone) {
        let raw = m.at_cur + m.slope * (w - omega_cur);
        if raw.abs() > m.limit {
            balance.motor = Some(MotorLaw { at_cur: m.limit.copysign(raw), slope: 0.0, ..m });
            (w, _) = solve_balance(
                slots,
                (handles, body),
                (host.mobility, &mut host.exchange),
                &balance,
                (h, &a, o),
            )?;
        }
    }
    if let (Some(folded), Some(law)) = (&mut host.motor, motor) {
        folded.impulse = Some(law.impulse(w, omega_cur).0);
    }
    let exchanged = host.mobility.is_some();
    check_rate(body, h, w, StepRate::CoupledHubRate)?;
    check_inertia(slots, handles, body, (j, j - rigid_beams), &a)?;
    if !exchanged {
        check_effective_inertia(slots, handles, body, j - rigid_beams, &a, false)?;
    }
    // Write the coupled rate back to rapier, less the rate change its step
    // will add for `torque`, so that the hub moves with the coupled rate.
    let dw = w - omega_cur;
    let new_omega = omega + a * dw;
    // A Linear beam refuses a diverging motion as on a prescribed host.
    for &handle in handles {
        let b = slot(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let r_inv = b.work.mid.inverse();
        let motion =
            BaseMotion { angular_velocity: r_inv * new_omega, gravity: r_inv * g, ..BaseMotion::default() };
        b.beam.check_linear_divergence(&motion)?;
    }
    // rapier adds a pure torque's rate change over its `N` substeps, so
    // the hub advances by `h (rate + (N + 1) / (2 N) dOmega)`:
    // pre-compensate by that share, so that it moves with the coupled
    // rate, and carry the rest of the impulse (which rapier's rate will
    // then hold in excess) into the next step's balance. Forces at the
    // centre of mass (gravity) reach a jointed hub's rotation through the
    // joint solve; measured, the full pre-compensation keeps rapier's own
    // energy behaviour there, the substep share does not (tests/hook_servo.rs).
    let share = (substeps as f64 + 1.0) / (2.0 * substeps as f64);
    // (a composite's exchange gives the host `given` of it, and the spin
    // of its normal impulse's moment about `a` on top: H13, H13')
    let dw_body = dw - given - (share * torque_user + torque_force) * h / j;
    let (angvel, linvel) = (vec_out(&(omega + a * dw_body)), vec_out(&(v_c + a.cross(&(c - o)) * dw_body)));
    let finite = |v: &Vector| v.x.is_finite() && v.y.is_finite() && v.z.is_finite();
    if !(finite(&angvel) && finite(&linvel)) {
        // Nothing has been changed yet: refuse rather than hand rapier an infinity.
        return Err(FlexBodyError::InvalidParameter(ParamError::rule(
            "dt",
            h,
            "the coupled host velocity overflows rapier's floating-point type",
        )));
    }
    host.carry = (share - 1.0) * h * torque_user;
    rb.set_angvel(angvel, true);
    rb.set_linvel(linvel, true);
    let impulse = advance_beams(slots, handles, h, g, (&a, exchanged), &new_omega)?;
    // (a composite's exchange, solved with the step, is given to all its
    // members by the set: `composite::give_exchange`, H11'')
    if !exchanged && impulse.norm_squared() > 0.0 {
        rb.apply_impulse_at_point(vec_out(&impulse), vec_out(&o), true);
    }
    Ok(())
}

/// The balance solved for the hub rate, with the composite's exchange
/// when the host is part of one (H11) and without otherwise; and the
/// rate change about the axis that the trials take of the exchange (H13,
/// H13': `composite::give_exchange` gives the host that and the spin of
/// the normal impulse's moment about `a`, the write-back the rest).
fn solve_balance(
    slots: &mut [Slot],
    (handles, body): (&[super::FlexBodyHandle], RigidBodyHandle),
    (mobility, exchange): (Option<Mobility>, &mut Exchange),
    balance: &Balance,
    (h, a, o): (f64, &Vector3<f64>, Vector3<f64>),
) -> Result<(f64, f64), FlexBodyError> {
    match mobility {
        Some(mobility) => {
            let (w, solved, given) = super::composite::solve_exchanged(
                slots,
                handles,
                (body, &mobility, *exchange),
                balance,
                h,
                (a, o),
            )?;
            *exchange = solved;
            Ok((w, given))
        }
        None => {
            *exchange = Exchange::default();
            let w = solve_rate(slots, handles, body, balance, h).map_err(|e| match e {
                // (a balance that did not converge at an effective inertia
                // past the physical range: that cause, at the node's deflection)
                FlexBodyError::NoConvergence { .. } => {
                    check_effective_inertia(slots, handles, body, balance.host, a, true).err().unwrap_or(e)
                }
                e => e,
            })?;
            Ok((w, 0.0))
        }
    }
}

/// One beam's motion for the step (H8): the host's angular velocity and
/// the frame origin's velocity rapier holds (`omega`, `v_o`, world),
/// extrapolated linearly from the last step's to the step to come (the
/// velocity rapier's step will move the body with), in the base
/// components of the predicted midpoint; the origin's velocity change as
/// an impulse at the step's start (H9). A beam whose last step was a free
/// one, or its first, starts from rapier's velocities.
fn prepare_beam(
    b: &mut super::FlexBody,
    (base, sign): (&Isometry3<f64>, f64),
    (omega, v_o): (&Vector3<f64>, &Vector3<f64>),
    h: f64,
    g: &Vector3<f64>,
) {
    let history = if b.free_ready { None } else { b.work.history };
    // a_O at the step's midpoint, extrapolated from the last two
    // differences of the origin's velocity (at the last node and the one
    // before): the axial load of the Stiffened model (H8).
    let (omega_pred, v_pred, jump, a_now, a_mid) = match history {
        Some(last) => {
            let v_pred = 2.0 * v_o - last.origin_velocity;
            let a_now = (v_o - last.origin_velocity) / h;
            let a_mid = if last.origin_acceleration == Vector3::zeros() {
                a_now
            } else {
                2.5 * a_now - 1.5 * last.origin_acceleration
            };
            (2.0 * omega - last.omega, v_pred, v_pred - last.origin_given, a_now, a_mid)
        }
        None => (*omega, *v_o, Vector3::zeros(), Vector3::zeros(), Vector3::zeros()),
    };
    let mid = UnitQuaternion::from_scaled_axis(omega_pred * (0.5 * h)) * base.rotation;
    let inv = mid.inverse();
    let (gravity, jump_b) = (inv * g, inv * jump);
    let motion = FreeMotion {
        omega: inv * omega_pred,
        axial_load: gravity.x - (inv * a_mid).x,
        gravity,
        origin_velocity: Vector3::zeros(),
        origin_jump: jump_b,
    };
    let st = b.beam.state();
    if b.free_ready || history.is_none() {
        // The host took the free step before, or this is the beam's first
        // step: the conjugate momentum (F2) of its node state afresh (and
        // a generalized-alpha history from it, G1).
        b.free.restart();
        let node = FreeMotion { origin_jump: Vector3::zeros(), ..motion };
        b.free.momentum_of(&node, &st.q, &st.v, &mut b.p);
        b.spin_momentum = b.free.node_momenta(&node, &st.q, &st.v).angular.z;
        b.free_ready = false;
    }
    // (the trials of the step differ in the spin rate alone)
    b.free.fix_node(h, motion.omega.x, &st.q, &b.p);
    let node_torque = b.free.transverse_moment(&st.q).cross(&(-jump_b)).z / h;
    let now = SpinHistory {
        omega: *omega,
        origin_velocity: *v_o,
        origin_given: v_pred,
        origin_acceleration: a_now,
        axis: mid * Vector3::z(),
    };
    let last = ElasticMidpoint::default();
    let origin = base.translation.vector;
    b.work = StepWork { sign, mid, motion, node_torque, last, now, history, origin, ..StepWork::default() };
}

/// The momentum balance about the coupled axis that the hub rate solves (H7).
#[derive(Debug, Clone, Copy)]
pub(super) struct Balance {
    /// Host inertia about the axis, rigid beams included \[kg m^2\].
    j: f64,
    /// The host's own inertia about the axis, rigid beams excluded \[kg m^2\].
    host: f64,
    /// The rate rapier holds \[rad/s\].
    pub(super) omega_cur: f64,
    /// The beams' elastic spin momenta of the last step, `sum s_b g_b,prev`
    /// (with [`Balance::axis`]: their whole elastic angular momentum of
    /// the last step along it) \[kg m^2/s\].
    previous: f64,
    /// The host's carried momentum ([`Host::carry`]) \[kg m^2/s\].
    carry: f64,
    /// The readable torque about the axis rapier is about to apply \[N m\].
    torque: f64,
    /// The host's axis at the step's predicted midpoint (world) when the
    /// balance takes the beams' whole elastic angular momentum along it
    /// (the composite's exchange, H11): then each trial's term is that
    /// component of its world momentum ([`world_angular`]) and the axis's
    /// turn needs no `Omega x L` torque. `None`: the spin momenta `L_z`
    /// with that torque (H10).
    axis: Option<Vector3<f64>>,
    /// Newton's first rate \[rad/s\].
    start: f64,
    /// The folded joint motor's impulse (M6), solved with the rate.
    motor: Option<MotorLaw>,
}

impl Balance {
    /// The balance that takes the beams' whole elastic angular momentum
    /// along `axis` (H11): `turned` is what the last step's momenta have
    /// along it beyond their spin momenta `sum s_b g_b,prev`.
    pub(super) fn along(&self, axis: Vector3<f64>, turned: f64) -> Self {
        Self { previous: self.previous + turned, axis: Some(axis), ..*self }
    }

    /// The rate change the host alone takes of the carried momentum and
    /// the readable torque, `(carry + h tau) / J` (H13): rapier applies
    /// that torque itself, to the host.
    pub(super) fn host_alone(&self, h: f64) -> f64 {
        (self.carry + h * self.torque) / self.j
    }

    /// What the balance's residual `f` at the rate `w` leaves of the
    /// impulse about the axis for the exchange: `J (w - Omega_rapier) -
    /// carry - h tau - f`, the beams' momenta along the axis (last step's
    /// less this trial's) plus their torques `h s_b tau_b` (H13).
    pub(super) fn exchanged(&self, w: f64, f: f64, h: f64) -> f64 {
        self.j * (w - self.omega_cur) - self.carry - h * self.torque - f
    }
}

/// A beam's elastic angular momentum (F4) about its frame origin at the
/// trial `e`, world components: the base-frame momentum at the predicted
/// midpoint plus `S x V_O` with the origin velocity given for the step (H11).
pub(super) fn world_angular(wk: &StepWork, e: &ElasticMidpoint) -> Vector3<f64> {
    wk.mid * e.angular + (wk.mid * e.first_moment).cross(&wk.now.origin_given)
}

/// Which trials [`residual`] takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Trials {
    /// Each beam's step matrix factored afresh, and the residual's
    /// derivative in the rate from those factors (Newton's first rate).
    FreshWithSlope,
    /// Refined from the last fresh trial's factors (the midpoint rule,
    /// `free_coupling/refine.rs`: the motion differs from that trial's in
    /// `w_z` alone), no derivative.
    Near,
    /// Factored afresh, no derivative (the composite's exchange, H13:
    /// its motion differs in more than `w_z`, and its Newton differences
    /// whole trials).
    Fresh,
}

/// One trial of every beam at the hub rate `w` (F2 under the motion of
/// H8 with the base `z` rate `s_b w`): the residual of the balance (H7,
/// H10), the size of its terms, and (with [`Trials::FreshWithSlope`]) its derivative in `w`
/// from the trials' factors ([`FreeCoupling::spin_slope`](super::free_coupling::FreeCoupling::spin_slope); else NaN):
/// the trials' motion depends on `w` through `w_z = s_b w` alone.
pub(super) fn residual(
    slots: &mut [Slot],
    handles: &[super::FlexBodyHandle],
    balance: &Balance,
    h: f64,
    (w, trials): (f64, Trials),
) -> Result<(f64, f64, f64), FlexBodyError> {
    let slope = trials == Trials::FreshWithSlope;
    let Balance { j, omega_cur, previous, carry, torque, axis, motor, .. } = *balance;
    let mut f = j * (w - omega_cur) - previous - carry - h * torque;
    let mut size = (j * w).abs() + (j * omega_cur).abs() + previous.abs();
    let mut df = if slope { j } else { f64::NAN };
    if let Some(m) = motor {
        // (the host takes -along lambda: M6; held at its bound, M7)
        let (lambda, d_lambda) = m.impulse(w, omega_cur);
        (f, size, df) = (f + m.along * lambda, size + lambda.abs(), df + m.along * d_lambda);
    }
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let wk = &mut b.work;
        wk.motion.omega.z = wk.sign * w;
        // (the first trial factors the step matrix, the later ones refine
        // from its factors; a generalized-alpha trial is solved afresh)
        let e = b.free.spin_trial(h, &wk.motion, (&b.beam.state().q, &b.p), trials != Trials::Near)?;
        wk.last = e;
        // tau = (S x f - Omega x L)_z + the origin impulse's torque   (H10)
        let m = &wk.motion;
        let load = Vector3::new(m.axial_load, m.gravity.y, m.gravity.z);
        let (momentum, tau) = match axis {
            // (the whole momentum along the axis: its turn is in `previous`, H11)
            Some(axis) => {
                let tau = e.first_moment.cross(&load).z + wk.node_torque;
                let momentum = axis.dot(&world_angular(wk, &e));
                f += momentum - wk.sign * h * tau;
                if slope {
                    // d/dw at w_z = s_b w: s_b times the w_z derivative of
                    // world_angular along the axis, and of s_b h tau.
                    let d = b.free.spin_slope(h);
                    let moved = ElasticMidpoint { angular: d.angular, first_moment: d.first_moment, ..e };
                    df += wk.sign * axis.dot(&world_angular(wk, &moved)) - h * d.first_moment.cross(&load).z;
                }
                (momentum, tau)
            }
            None => {
                let tau = e.first_moment.cross(&load).z - m.omega.cross(&e.angular).z + wk.node_torque;
                f += wk.sign * (e.angular.z - h * tau);
                if slope {
                    // d/dw of s_b (L_z - h tau) at w_z = s_b w is its w_z
                    // derivative (s_b^2 = 1); Omega_x, Omega_y and the loads are held.
                    let d = b.free.spin_slope(h);
                    let d_tau =
                        d.first_moment.cross(&load).z - (m.omega.x * d.angular.y - m.omega.y * d.angular.x);
                    df += d.angular.z - h * d_tau;
                }
                (e.angular.z, tau)
            }
        };
        // (the trial's round-off through v_bar, in L_z and in h Omega x L)
        let (_, roundoff) = e.roundoff;
        size += momentum.abs() + (h * tau).abs() + roundoff * (1.0 + h * m.omega.norm());
    }
    Ok((f, size, df))
}

/// Newton on `Omega_bar` for `balance` (H7); the beams' trials are left at the solution.
/// The first trial factors each beam's step matrix; the later ones refine
/// from those factors (`free_coupling/refine.rs`, R1-R3).
///
/// The derivative is the balance's at the first rate, from the first
/// trials' factors (theory page, "Cost"; for the composite's balance
/// along its axis, H11, too), kept while it works (a chord method): the residual is smooth in the rate and its derivative
/// `J + sum dg/dOmega >= J_hub > 0` (theory page), so each correction is
/// about the last's square in units of the rate's curvature; where the
/// corrections stop contracting fourfold the secant of the last two
/// iterates replaces it. The solve stops when the correction is below
/// the round-off of the balance (its terms and the trials' round-off
/// through `v_bar`, theory page, "Round-off of a trial"), at a rate whose
/// trials the beams hold.
pub(super) fn solve_rate(
    slots: &mut [Slot],
    handles: &[super::FlexBodyHandle],
    body: RigidBodyHandle,
    balance: &Balance,
    h: f64,
) -> Result<f64, FlexBodyError> {
    let mut w = balance.start;
    let (mut f, mut size, mut slope) = residual(slots, handles, balance, h, (w, Trials::FreshWithSlope))?;
    let mut correction = f64::INFINITY;
    for _ in 0..NEWTON_ITERATIONS {
        // (a slope <= 0 is an inertia past the physical range: Newton
        // goes on, and the caller's check refuses such a solution)
        if !(slope.is_finite() && slope != 0.0) {
            break;
        }
        let last = correction;
        correction = -f / slope;
        let tol = NEWTON_TOLERANCE * (w.abs() + size / slope.abs());
        // Converged, or stagnating at round-off.
        if correction.abs() <= tol || (correction.abs() <= 64.0 * tol && correction.abs() >= 0.5 * last.abs())
        {
            return Ok(w);
        }
        if !(w + correction).is_finite() {
            break;
        }
        let f_last = f;
        w += correction;
        (f, size, _) = residual(slots, handles, balance, h, (w, Trials::Near))?;
        // Far from the first rate (a strongly nonlinear balance: large
        // deflections, a light hub) the chord stops contracting
        // fourfold: the secant of the last two iterates instead.
        if correction.abs() > 0.25 * last.abs() && correction.abs() > 64.0 * tol {
            slope = (f - f_last) / correction;
        }
    }
    Err(FlexBodyError::NoConvergence { body, correction })
}

/// Advances every beam of the host to the solved rate (F3) and returns the
/// impulse at the frame origin that exchanges the change of their elastic
/// linear momenta with the host.
fn advance_beams(
    slots: &mut [Slot],
    handles: &[super::FlexBodyHandle],
    h: f64,
    g: Vector3<f64>,
    (a, exchanged): (&Vector3<f64>, bool),
    new_omega: &Vector3<f64>,
) -> Result<Vector3<f64>, FlexBodyError> {
    let mut impulse = Vector3::zeros();
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let wk = b.work;
        let time = b.beam.state().time + h;
        b.free.advance(h, &b.beam.state().q, &mut b.p);
        let r_inv = wk.mid.inverse();
        let omega_b = r_inv * new_omega;
        let motion = BaseMotion { angular_velocity: omega_b, gravity: r_inv * g, ..BaseMotion::default() };
        let (q_next, v_next) = b.free.next_state();
        b.beam.set_state_from(time, q_next, v_next, &motion)?;
        b.spin_momentum = wk.last.angular.z;
        // (H6 at the midpoint: computed when read, FlexBody::elastic_energy)
        b.free.keep_midpoint();
        b.last_rates = Some((*new_omega, wk.now.origin_given));
        b.work.history = Some(wk.now);
        if exchanged {
            // (the momenta were exchanged by the step's solve, H11)
            continue;
        }
        let lin = wk.mid * b.beam.elastic_momenta(&omega_b).linear;
        impulse -= lin - b.linear_momentum;
        b.linear_momentum = lin;
        // The elastic angular momentum normal to the axis (F4), not
        // exchanged (theory page, "Tilt"): kept for the host's momenta.
        let ang = wk.mid * wk.last.angular;
        b.normal_momentum = ang - a * ang.dot(a);
    }
    Ok(impulse)
}

/// The largest `rate * dt` the coupled step takes (theory page, "Step
/// length"): the implicit midpoint rule advances a mode of frequency `w`
/// by `2 atan(w h / 2)` per step, a quarter period at `w h = 2` (its
/// frequency then off by 21 %); and at `|Omega| h < 2` the in-plane step
/// matrix `(2/h - h Omega^2 / 2) M + ...` of the Linear model stays
/// positive definite and the loads sampled at the step's start turn by
/// less than 2 rad in the base frame.
pub(super) const MAX_RATE_STEP: f64 = 2.0;
/// Newton tolerance on the hub rate, relative to `|Omega| + size / J`
/// (`size` the balance's terms and the trials' round-off scales).
const NEWTON_TOLERANCE: f64 = 16.0 * f64::EPSILON;
/// Newton iterations before [`FlexBodyError::NoConvergence`].
const NEWTON_ITERATIONS: usize = 30;

/// Refuses a step longer than [`MAX_RATE_STEP`] over the lowest bending
/// frequency of any beam on the host.
pub(super) fn check_step_length(
    slots: &[Slot],
    handles: &[super::FlexBodyHandle],
    body: RigidBodyHandle,
    h: f64,
) -> Result<(), FlexBodyError> {
    for &handle in handles {
        let b = slot(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        check_rate(body, h, b.beam.lowest_frequency(), StepRate::LowestBendingFrequency)?;
    }
    Ok(())
}

/// Refuses `|rate| h > MAX_RATE_STEP`.
pub(super) fn check_rate(
    body: RigidBodyHandle,
    h: f64,
    rate: f64,
    what: StepRate,
) -> Result<(), FlexBodyError> {
    if rate.abs() * h > MAX_RATE_STEP {
        return Err(FlexBodyError::StepTooLong {
            body,
            dt: h,
            limit: MAX_RATE_STEP / rate.abs(),
            rate,
            what,
        });
    }
    Ok(())
}

/// The undeformed beam's inertia about the axis `a` through `o` (world),
/// `I_zz,c + m |a x (c - o)|^2` with its centre of mass `c` on the base `x` \[kg m^2\].
fn rigid_axial_inertia(beam: &FlexBeam, base: &Isometry3<f64>, a: &Vector3<f64>, o: &Vector3<f64>) -> f64 {
    let m = beam.matrices();
    let xc = m.first_moment / m.total_mass;
    let c = base * nalgebra::Point3::new(xc, 0.0, 0.0);
    (m.second_moment - m.total_mass * xc * xc) + m.total_mass * a.cross(&(c.coords - o)).norm_squared()
}

/// Refuses a solution whose spin-axis inertia `J + sum q_bar^T A q_bar`
/// (H2) is below the host's own, `J - sum J_rigid`: the real deformed
/// beams only add `int ((X - s)^2 + v^2) dm >= 0` to it.
fn check_inertia(
    slots: &[Slot],
    handles: &[super::FlexBodyHandle],
    body: RigidBodyHandle,
    (j, host): (f64, f64),
    a: &Vector3<f64>,
) -> Result<(), FlexBodyError> {
    let mut inertia = j;
    for &handle in handles {
        // q_bar^T A q_bar: the z-z entry of the elastic inertia (F4)
        inertia += slot(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?.work.last.inertia[(2, 2)];
    }
    if inertia < host.max(0.0) {
        return Err(FlexBodyError::InertiaNotPhysical { body, inertia, host, axis: [a.x, a.y, a.z] });
    }
    Ok(())
}

/// Refuses an effective spin inertia `J_eff = J_host + sum_b share_b`,
/// `share_b = int X^2 dm - p1^T M^-1 p1 + q^T A q` (the balance's slope
/// for a slow step, theory page, "Large deflection"), that is not
/// positive with a negative share: there the spin runs away, and a real
/// deformed beam's share, `int R^2 dm - c^T M^-1 c`, is `>= 0` (Bessel, `R`
/// its points' distance from the axis, `c` its modes' coupling to the
/// turn) while the model's `q^T A q` holds the foreshortening `-q^T G_W q`
/// without its change of `c`. Each share is taken about the beam's own
/// origin (`int X^2 dm`; the same as on the axis for a beam whose origin is
/// on it). `q` the last trial's `q_bar`, or (`node`) the step's start.
fn check_effective_inertia(
    slots: &[Slot],
    handles: &[super::FlexBodyHandle],
    body: RigidBodyHandle,
    host: f64,
    a: &Vector3<f64>,
    node: bool,
) -> Result<(), FlexBodyError> {
    let mut share = 0.0;
    for &handle in handles {
        let b = slot(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let elastic =
            if node { b.free.spin_inertia_of(&b.beam.state().q) } else { b.work.last.inertia[(2, 2)] };
        share += b.free.unheld_inertia() + elastic;
    }
    let inertia = host + share;
    if share < 0.0 && inertia <= 0.0 {
        return Err(FlexBodyError::EffectiveInertiaNotPhysical {
            body,
            inertia,
            share,
            host,
            axis: [a.x, a.y, a.z],
        });
    }
    Ok(())
}
