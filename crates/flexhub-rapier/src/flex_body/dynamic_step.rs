//! The coupled step of a dynamic host (theory page, H1-H7): the hub rate
//! about the shared spin axis and every beam's modes solved together by
//! Newton's method on the discrete momentum balance, the rate written
//! back to rapier, the normal momenta exchanged as impulses.

use super::checks::AXIS_TOLERANCE;
use super::set::{slot, slot_mut, Host, Slot};
use super::spin_coupling::Loads;
use super::FlexBodyError;
use crate::convert::{iso, vec_in, vec_out, world_inertia};
use crate::rapier::dynamics::{RigidBody, RigidBodyHandle};
use crate::rapier::math::Vector;
use flexhub_beam::ParamError;
use flexhub_beam::{BaseMotion, FlexBeam};
use nalgebra::{Isometry3, Vector3};

/// Per-beam quantities of one coupled step (kept in the beam: no per-step allocation).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct StepWork {
    /// `+1` if the beam's `z` is along the host's coupled axis, `-1` if anti-parallel.
    sign: f64,
    /// Base-frame specific loads of the step.
    loads: Loads,
    /// World pose of the base frame at the step's start.
    base: Isometry3<f64>,
    /// World velocity of the frame origin at the step's start \[m/s\].
    origin_velocity: Vector3<f64>,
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
    check_rate(body, h, omega_cur, "hub rate")?;
    // The torque about the axis that rapier is about to apply in its own
    // step and that the hook can read (user torque and force, gravity on
    // the folded body): taken into this step's balance and pre-compensated
    // in the rate written back (module docs, "Limits").
    let force = vec_in(rb.user_force()) + g * (mass * f64::from(rb.gravity_scale()));
    // (pure torque, torque of the forces at the centre of mass)
    let (torque_user, torque_force) = (a.dot(&vec_in(rb.user_torque())), a.dot(&(c - o).cross(&force)));
    let torque = torque_user + torque_force;
    // Per-beam setup: sign, loads, previous momentum, rate-independent parts of (H4).
    let mut previous = 0.0;
    // The beams' rigid inertia about the axis (folded into `j`).
    let mut rigid_beams = 0.0;
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let base = pose * b.frame;
        let cos = (base.rotation * Vector3::z()).dot(&a);
        if b.free_ready {
            // The host took the free step before: its conjugate momentum (H2) afresh.
            let st = b.beam.state();
            let w_b = omega.dot(&(base.rotation * Vector3::z()));
            b.p = b.coupling.momentum_of(w_b, &st.v);
            b.spin_momentum = b.coupling.spin_momentum_of(w_b, &st.q, &st.v);
            b.free_ready = false;
        }
        if cos.abs() < 1.0 - AXIS_TOLERANCE {
            return Err(FlexBodyError::NonParallelAxes { body, cos: cos.abs() });
        }
        let origin = base.translation.vector;
        let origin_velocity = v_c + omega.cross(&(origin - c));
        let a_o = b.last_rates.map_or_else(Vector3::zeros, |(_, vo)| (origin_velocity - vo) / h);
        let f = base.rotation.inverse() * (g - a_o);
        previous += cos.signum() * b.spin_momentum;
        rigid_beams += rigid_axial_inertia(&b.beam, &base, &a, &o);
        let loads = Loads { axial: f.x, y: f.y, z: f.z };
        b.work = StepWork { sign: cos.signum(), loads, base, origin_velocity };
        b.coupling.prepare(h, &loads, &b.beam.state().q, &b.p);
    }
    let balance = Balance { j, omega_cur, previous, carry: host.carry, torque };
    let w = solve_rate(slots, handles, body, &balance, h)?;
    check_rate(body, h, w, "coupled hub rate")?;
    check_inertia(slots, handles, body, (j, j - rigid_beams), &a)?;
    // Write the coupled rate back to rapier, less the rate change its step
    // will add for `torque`, so that the hub moves with the coupled rate.
    let dw = w - omega_cur;
    let new_omega = omega + a * dw;
    // A Linear beam refuses a diverging motion as on a prescribed host.
    for &handle in handles {
        let b = slot(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let r_inv = b.work.base.rotation.inverse();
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
    let dw_body = dw - (share * torque_user + torque_force) * h / j;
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
    let (impulse, angular_impulse) = advance_beams(slots, handles, h, g, &a, &new_omega)?;
    if impulse.norm_squared() > 0.0 {
        rb.apply_impulse_at_point(vec_out(&impulse), vec_out(&o), true);
    }
    if angular_impulse.norm_squared() > 0.0 {
        rb.apply_torque_impulse(vec_out(&angular_impulse), true);
    }
    Ok(())
}

/// The momentum balance about the coupled axis that the hub rate solves (H7).
#[derive(Debug, Clone, Copy)]
struct Balance {
    /// Host inertia about the axis, rigid beams included \[kg m^2\].
    j: f64,
    /// The rate rapier holds \[rad/s\].
    omega_cur: f64,
    /// The beams' elastic spin momenta of the last step, `sum s_b g_b,prev` \[kg m^2/s\].
    previous: f64,
    /// The host's carried momentum ([`Host::carry`]) \[kg m^2/s\].
    carry: f64,
    /// The readable torque about the axis rapier is about to apply \[N m\].
    torque: f64,
}

/// Newton on `Omega_bar` for `balance` (H7); the beams' trials are left at the solution.
fn solve_rate(
    slots: &mut [Slot],
    handles: &[super::FlexBodyHandle],
    body: RigidBodyHandle,
    balance: &Balance,
    h: f64,
) -> Result<f64, FlexBodyError> {
    let Balance { j, omega_cur, previous, carry, torque } = *balance;
    // Newton on Omega_bar, to round-off: the residual is a sum of terms
    // of size |P|, so it is resolved to ~eps |P| / (dF/dOmega). The last
    // correction is applied to the trials to first order
    // (`SpinCoupling::shift`, error O(correction^2)) instead of solving
    // again, once it is round-off sized, or once Newton's own error
    // estimate `|F''| correction^2 / (2 |F'|)` for the step after it (`F''`
    // by the secant of the last two derivatives) is below the tolerance.
    let mut w = omega_cur;
    let mut correction = f64::INFINITY;
    let mut previous_slope: Option<(f64, f64)> = None;
    let mut converged = false;
    for _ in 0..NEWTON_ITERATIONS {
        let (mut f, mut df) = (j * (w - omega_cur) - previous - carry - h * torque, j);
        let mut size = (j * w).abs() + (j * omega_cur).abs() + previous.abs();
        for &handle in handles {
            let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
            let sign = b.work.sign;
            let t = b.coupling.trial(h, sign * w, &b.beam.state().q)?;
            f += sign * (t.momentum - h * t.torque);
            df += t.d_momentum - h * t.d_torque;
            size += t.momentum.abs() + (h * t.torque).abs();
        }
        let last = correction;
        correction = -f / df;
        let next = w + correction;
        if !next.is_finite() {
            break;
        }
        let tol = NEWTON_TOLERANCE * (next.abs() + size / df.abs());
        let predicted = previous_slope.map_or(f64::INFINITY, |(w0, df0)| {
            let curvature = (df - df0) / (w - w0);
            0.5 * (curvature / df).abs() * correction * correction
        });
        previous_slope = Some((w, df));
        // Converged, or stagnating at round-off.
        converged = correction.abs() <= tol
            || predicted <= tol
            || (correction.abs() <= 64.0 * tol && correction.abs() >= 0.5 * last.abs());
        if converged {
            for &handle in handles {
                let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
                b.coupling.shift(b.work.sign * correction);
            }
        }
        w = next;
        if converged {
            break;
        }
    }
    if !converged || !w.is_finite() {
        return Err(FlexBodyError::NoConvergence { body, correction });
    }
    Ok(w)
}

/// Advances every beam of the host to the solved rate (H5) and returns the
/// impulses (linear at the frame origin, angular) that exchange the change
/// of their elastic momenta normal to the axis `a` with the host.
fn advance_beams(
    slots: &mut [Slot],
    handles: &[super::FlexBodyHandle],
    h: f64,
    g: Vector3<f64>,
    a: &Vector3<f64>,
    new_omega: &Vector3<f64>,
) -> Result<(Vector3<f64>, Vector3<f64>), FlexBodyError> {
    // Advance the beams and exchange the normal momenta.
    let (mut impulse, mut angular_impulse) = (Vector3::zeros(), Vector3::zeros());
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let wk = b.work;
        let time = b.beam.state().time + h;
        let energy = b.coupling.advance(h, &wk.loads, &b.beam.state().q, &mut b.p);
        let r_inv = wk.base.rotation.inverse();
        let omega_b = r_inv * new_omega;
        let motion = BaseMotion { angular_velocity: omega_b, gravity: r_inv * g, ..BaseMotion::default() };
        let (q_next, v_next) = b.coupling.next_state();
        b.beam.set_state_from(time, q_next, v_next, &motion)?;
        b.spin_momentum = b.coupling.trial_momentum();
        b.elastic_energy = energy;
        let m = b.beam.elastic_momenta(&omega_b);
        let (lin, ang) = (wk.base.rotation * m.linear, wk.base.rotation * m.angular);
        let ang_normal = ang - a * ang.dot(a);
        impulse -= lin - b.linear_momentum;
        angular_impulse -= ang_normal - b.normal_momentum;
        b.linear_momentum = lin;
        b.normal_momentum = ang_normal;
        b.last_rates = Some((*new_omega, wk.origin_velocity));
    }
    Ok((impulse, angular_impulse))
}

/// The largest `rate * dt` the coupled step takes (theory page, "Step
/// length"): the implicit midpoint rule advances a mode of frequency `w`
/// by `2 atan(w h / 2)` per step, a quarter period at `w h = 2` (its
/// frequency then off by 21 %); and at `|Omega| h < 2` the in-plane step
/// matrix `(2/h - h Omega^2 / 2) M + ...` of the Linear model stays
/// positive definite and the loads sampled at the step's start turn by
/// less than 2 rad in the base frame.
pub(super) const MAX_RATE_STEP: f64 = 2.0;
/// Newton tolerance on the hub rate, relative to `|Omega| + |P| / J`.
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
        check_rate(body, h, b.beam.lowest_frequency(), "the beam's lowest bending frequency")?;
    }
    Ok(())
}

/// Refuses `|rate| h > MAX_RATE_STEP`.
pub(super) fn check_rate(
    body: RigidBodyHandle,
    h: f64,
    rate: f64,
    what: &'static str,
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
        inertia += slot(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?.coupling.spin_inertia();
    }
    if inertia < host.max(0.0) {
        return Err(FlexBodyError::InertiaNotPhysical { body, inertia, host, axis: [a.x, a.y, a.z] });
    }
    Ok(())
}
