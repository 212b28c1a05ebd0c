//! The coupled step of a free host (theory page, "Free hosts", F1-F7):
//! the host's whole velocity (angular about every axis, linear) and every
//! beam's modes solved together on the discrete balance of the total
//! linear and angular momentum, then written back to rapier.

use super::dynamic_step::{check_rate, HostStep};
use super::free_coupling::{ElasticMidpoint, FreeMotion};
use super::set::{slot, slot_mut, Host, Slot};
use super::{FlexBodyError, FlexBodyHandle, StepRate};
use crate::convert::{iso, vec_in, vec_out, world_inertia};
use crate::rapier::dynamics::{RigidBody, RigidBodyHandle};
use flexhub_beam::{BaseMotion, ParamError};
use nalgebra::{Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};

/// How a dynamic host's motion is coupled to its beams' modes
/// ([`FlexBodySet::set_host_coupling`](crate::FlexBodySet::set_host_coupling)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum HostCoupling {
    /// [`HostCoupling::Free`] for a host with no joint and no locked axis
    /// when stepped by [`FlexBodySet::step_world`](crate::FlexBodySet::step_world)
    /// (which sees the joints), [`HostCoupling::SpinAxis`] otherwise.
    #[default]
    Auto,
    /// The rate about the beams' shared frame `z` is solved with the
    /// modes under the host's whole motion; the elastic linear momentum is
    /// exchanged as an impulse (a hub on a revolute joint or with its other
    /// rotations locked: theory page, H1-H10). On a host jointed only to
    /// free dynamic bodies (a rotor on a free nacelle), stepped by
    /// [`FlexBodySet::step_world`](crate::FlexBodySet::step_world), the
    /// elastic linear and normal angular momenta are exchanged implicitly
    /// with the composite those bodies form (H11).
    SpinAxis,
    /// The host's whole motion is solved with the modes on the balance of
    /// its total linear and angular momentum (a free-floating host: no
    /// joint; theory page, F1-F7). rapier's gyroscopic forces are switched
    /// off on the host: the balance integrates its rotation.
    Free,
}

/// What every trial of one step shares.
struct Geometry {
    h: f64,
    g: Vector3<f64>,
    substeps: usize,
    rotation: UnitQuaternion<f64>,
    com: Vector3<f64>,
    local_com: Vector3<f64>,
    inertia: Matrix3<f64>,
    mass: f64,
}

/// Rotation by half of what rapier's step turns a body spinning at `w`:
/// rapier's `N` substeps each turn it by `2 atan(|w| h / (2 N))` about `w`.
pub(super) fn half_turn(w: &Vector3<f64>, h: f64, substeps: usize) -> UnitQuaternion<f64> {
    let rate = w.norm();
    if rate == 0.0 {
        return UnitQuaternion::identity();
    }
    let n = substeps as f64;
    UnitQuaternion::from_scaled_axis(w * (n * (rate * h / (2.0 * n)).atan() / rate))
}

/// Rigid angular momentum about the world origin at the step's midpoint
/// configuration: `Rot(w, phi/2) I(R_k) w + m c_k x v` (F5).
fn rigid_angular(geo: &Geometry, w: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    half_turn(w, geo.h, geo.substeps) * (geo.inertia * w) + geo.com.cross(v) * geo.mass
}

/// One trial of every beam at the host velocity `(w, v)`: the summed
/// elastic `(angular about the world origin less h tau_g, linear)` momenta (F6).
fn evaluate(
    slots: &mut [Slot],
    handles: &[FlexBodyHandle],
    geo: &Geometry,
    w: &Vector3<f64>,
    v: &Vector3<f64>,
) -> Result<(Vector3<f64>, Vector3<f64>), FlexBodyError> {
    let h = geo.h;
    let r_mid = half_turn(w, h, geo.substeps) * geo.rotation;
    let c_mid = geo.com + v * (0.5 * h);
    let (mut ang, mut lin) = (Vector3::zeros(), Vector3::zeros());
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let base = r_mid * b.frame.rotation;
        let o_mid = c_mid + r_mid * (b.frame.translation.vector - geo.local_com);
        let v_o = v + w.cross(&(o_mid - c_mid));
        let jump = b.last_rates.map_or_else(Vector3::zeros, |(_, vo)| v_o - vo);
        let a_o = jump / h;
        let inv = base.inverse();
        // The jump is an impulse at the node `k`: in the node's base
        // components, not the midpoint's (F3; half a step of turn on it
        // pumped energy into a tumbling host).
        let node = (geo.rotation * b.frame.rotation).inverse();
        let motion = FreeMotion {
            omega: inv * w,
            axial_load: (inv * (geo.g - a_o)).x,
            gravity: inv * geo.g,
            origin_velocity: inv * v_o,
            origin_jump: node * jump,
        };
        let e = b.free.trial(h, &motion, &b.beam.state().q, &b.p)?;
        let (p_w, l_w) = world_momenta(&e, &base, &o_mid);
        lin += p_w;
        ang += l_w - h * (base * e.first_moment).cross(&geo.g);
        b.free_step = FreeStepWork {
            base,
            origin: o_mid,
            origin_velocity: v_o,
            acceleration: a_o,
            momenta: (p_w, l_w),
            inertia: e.inertia,
            first_moment: e.first_moment,
        };
    }
    Ok((ang, lin))
}

/// Elastic momenta in world components, the angular one about the world origin.
fn world_momenta(
    e: &ElasticMidpoint,
    base: &UnitQuaternion<f64>,
    origin: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let p = base * e.linear;
    (p, base * e.angular + origin.cross(&p))
}

/// Per-beam results of the last trial of a free step.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct FreeStepWork {
    base: UnitQuaternion<f64>,
    origin: Vector3<f64>,
    origin_velocity: Vector3<f64>,
    acceleration: Vector3<f64>,
    /// `(linear, angular about the world origin)` elastic momenta \[kg m/s, kg m^2/s\].
    pub(super) momenta: (Vector3<f64>, Vector3<f64>),
    /// [`ElasticMidpoint::inertia`] (base frame, about the origin) \[kg m^2\].
    inertia: Matrix3<f64>,
    /// [`ElasticMidpoint::first_moment`] (base frame) \[kg m\].
    first_moment: Vector3<f64>,
}

/// Newton iterations before [`FlexBodyError::NoConvergence`].
const ITERATIONS: usize = 30;
/// Tolerance on the host velocity, relative to its scale.
const TOLERANCE: f64 = 16.0 * f64::EPSILON;
/// A correction of a full Newton step (fresh Jacobian) that no longer
/// halves while below this is round-off, and the iterate is accepted:
/// there the step's quadratic error, `size^2 <= 1e-18`, is far below the
/// residual's floor, which is set by the beams' elastic force sums (up to
/// `1e-12` of the host velocity's scale measured on a 0.04 kg free ball
/// carrying a 10 m blade, `tests/hook_free_light.rs`) that the scale does
/// not see.
pub(super) const ROUND_OFF_FLOOR: f64 = 1e-9;

/// The coupled step of a free host (module docs; theory page F1-F7).
pub(super) fn step_free(
    slots: &mut [Slot],
    host: &mut Host,
    rb: &mut RigidBody,
    step: &HostStep,
) -> Result<(), FlexBodyError> {
    let HostStep { body, substeps, h, g, state: (pose, c, v, w, mass) } = *step;
    let handles = &host.beams[..];
    check_rate(body, h, w.norm(), StepRate::HostAngularVelocity)?;
    if rb.gyroscopic_forces_enabled() {
        rb.enable_gyroscopic_forces(false);
    }
    // Where the centre of mass would be had rapier moved it at the last
    // solved velocity: its substeps add the readable force's impulse while
    // they move it, `(1 - share) h^2 F / m` short of that. The balance's
    // moments `c x P` use this point throughout, so that the path's offset
    // is no spurious torque (F5).
    let c = c + host.path_shift;
    let geo = Geometry {
        h,
        g,
        substeps,
        rotation: pose.rotation,
        com: c,
        local_com: vec_in(rb.mass_properties().local_mprops.local_com),
        inertia: world_inertia(rb),
        mass,
    };
    // The momenta this step starts from: rapier's (at the last step's
    // midpoint configuration) plus the beams' of the last step (F5).
    let back = host.free_h.map_or_else(UnitQuaternion::identity, |hp| half_turn(&w, hp, substeps).inverse());
    let mut l_start = back * (geo.inertia * w) + c.cross(&v) * mass - host.carry_free;
    let mut p_start = v * mass;
    // Readable loads rapier applies in its step (user force and torque, gravity).
    let force = vec_in(rb.user_force()) + g * (mass * f64::from(rb.gravity_scale()));
    let torque = vec_in(rb.user_torque());
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        if !b.free_ready {
            // The rates' changes at the start (readable force; torque and gyroscopic).
            let alpha = geo.inertia.try_inverse().unwrap_or_else(Matrix3::zeros)
                * (torque - w.cross(&(geo.inertia * w)));
            init_beam(b, &geo, &w, &v, (&(force / mass), &alpha));
        }
        p_start += b.free_step.momenta.0;
        l_start += b.free_step.momenta.1;
    }
    // (the force acts at the centre of mass: its moment about the origin too)
    let (l_target, p_target) = (l_start + (torque + c.cross(&force)) * h, p_start + force * h);
    let (w_new, v_new) =
        solve(slots, handles, body, &geo, (w, v + force * (h / mass)), (l_target, p_target))?;
    check_inertia(slots, handles, body, &geo, &v_new)?;
    check_rate(body, h, w_new.norm(), StepRate::CoupledHostAngularVelocity)?;
    // Written back less what rapier's step adds for the readable loads
    // (the torque's substep share, module docs "Limits"; the force in full).
    let share = (substeps as f64 + 1.0) / (2.0 * substeps as f64);
    let inv_inertia = geo.inertia.try_inverse().unwrap_or_else(Matrix3::zeros);
    let (angvel, linvel) = (w_new - inv_inertia * (torque * (share * h)), v_new - force * (h / mass));
    if !(angvel.iter().chain(linvel.iter()).all(|x| x.is_finite())) {
        return Err(FlexBodyError::InvalidParameter(ParamError::rule(
            "dt",
            h,
            "the coupled host velocity is not finite",
        )));
    }
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let inv = b.free_step.base.inverse();
        let motion = BaseMotion { angular_velocity: inv * w_new, gravity: inv * g, ..BaseMotion::default() };
        b.beam.check_linear_divergence(&motion)?;
    }
    host.carry_free = torque * ((share - 1.0) * h);
    host.path_shift = force * ((1.0 - share) * h * h / mass);
    host.free_h = Some(h);
    rb.set_angvel(vec_out(&angvel), true);
    rb.set_linvel(vec_out(&linvel), true);
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        advance_beam(b, h, g, &w_new)?;
    }
    Ok(())
}

/// Refuses a solution whose rotational inertia of host plus beams about
/// the centre of mass (rapier's, the undeformed beams folded in, plus
/// every beam's [`ElasticMidpoint::inertia`] and the moment of its
/// elastic first moment `S` about the centre, `2 (d . S) 1 - d S^T - S d^T`
/// with `d` the frame origin less the centre) at the solution's midpoint
/// is not positive definite: any real body's inertia is (theory page,
/// "Large deflection").
fn check_inertia(
    slots: &[Slot],
    handles: &[FlexBodyHandle],
    body: RigidBodyHandle,
    geo: &Geometry,
    v: &Vector3<f64>,
) -> Result<(), FlexBodyError> {
    let c_mid = geo.com + v * (0.5 * geo.h);
    let mut total = geo.inertia;
    for &handle in handles {
        let work = slot(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?.free_step;
        let r = work.base.to_rotation_matrix();
        let (s, d) = (work.base * work.first_moment, work.origin - c_mid);
        total += r * work.inertia * r.transpose() + Matrix3::identity() * (2.0 * d.dot(&s))
            - (d * s.transpose() + s * d.transpose());
    }
    let eigen = ((total + total.transpose()) * 0.5).symmetric_eigen();
    let k = eigen.eigenvalues.imin();
    let inertia = eigen.eigenvalues[k];
    if inertia.is_nan() || inertia <= 0.0 {
        let axis = eigen.eigenvectors.column(k);
        return Err(FlexBodyError::InertiaNotPhysical {
            body,
            inertia,
            host: 0.0,
            axis: [axis[0], axis[1], axis[2]],
        });
    }
    Ok(())
}

/// A beam's first free step: its conjugate momentum (F2) and its elastic
/// momenta at the current state, so that the first balance holds them.
fn init_beam(
    b: &mut super::FlexBody,
    geo: &Geometry,
    w: &Vector3<f64>,
    v: &Vector3<f64>,
    (accel, alpha): (&Vector3<f64>, &Vector3<f64>),
) {
    let base = geo.rotation * b.frame.rotation;
    let origin = geo.com + geo.rotation * (b.frame.translation.vector - geo.local_com);
    let v_o = v + w.cross(&(origin - geo.com));
    let inv = base.inverse();
    let gravity = inv * geo.g;
    let motion = FreeMotion {
        omega: inv * w,
        axial_load: gravity.x,
        gravity,
        origin_velocity: inv * v_o,
        origin_jump: Vector3::zeros(),
    };
    let st = b.beam.state();
    b.free.restart();
    b.free.momentum_of(&motion, &st.q, &st.v, &mut b.p);
    // rapier's velocity is the one of the step to come, so the first jump
    // of the origin's velocity spans a whole step from it while the beam's
    // state is at the node, half a step in: the node momentum holds the
    // other half, `p0 h/2 a_O` (F3), with `a_O` the readable force's and
    // the centripetal acceleration (else a falling beam starts with a kick).
    let a_o = inv * (accel + w.cross(&w.cross(&(origin - geo.com))));
    b.free.add_origin_impulse(&(a_o * (-0.5 * geo.h)), &mut b.p);
    b.free.add_rate_change(&((inv * alpha) * (0.5 * geo.h)), &mut b.p);
    let e = b.free.node_momenta(&motion, &st.q, &st.v);
    let momenta = world_momenta(&e, &base, &origin);
    b.free_step = FreeStepWork {
        base,
        origin,
        origin_velocity: v_o,
        acceleration: Vector3::zeros(),
        momenta,
        ..FreeStepWork::default()
    };
    b.free_ready = true;
    // The first step's change of the origin's velocity is from now.
    b.last_rates = b.last_rates.or(Some((*w, v_o)));
}

/// The Jacobian of the momentum balance at `(w, v)` (F7), factored: the
/// rigid part analytic, the beams' part by forward differences.
fn jacobian(
    slots: &mut [Slot],
    handles: &[FlexBodyHandle],
    geo: &Geometry,
    (w, v): (Vector3<f64>, Vector3<f64>),
) -> Result<nalgebra::LU<f64, nalgebra::U6, nalgebra::U6>, FlexBodyError> {
    let m = geo.mass;
    let mut jac = Matrix6::zeros();
    let rigid =
        geo.inertia + (w.cross_matrix() * geo.inertia - (geo.inertia * w).cross_matrix()) * (0.5 * geo.h);
    jac.fixed_view_mut::<3, 3>(0, 0).copy_from(&rigid);
    jac.fixed_view_mut::<3, 3>(0, 3).copy_from(&(geo.com.cross_matrix() * m));
    jac.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Matrix3::identity() * m));
    let (l0, p0) = evaluate(slots, handles, geo, &w, &v)?;
    for k in 0..6 {
        let (mut wk, mut vk) = (w, v);
        let delta = if k < 3 {
            let d = 1e-6 * (w.norm() + 1.0);
            wk[k] += d;
            d
        } else {
            let d = 1e-6 * (v.norm() + 1.0);
            vk[k - 3] += d;
            d
        };
        let (lk, pk) = evaluate(slots, handles, geo, &wk, &vk)?;
        let mut col = jac.column_mut(k);
        for i in 0..3 {
            col[i] += (lk[i] - l0[i]) / delta;
            col[3 + i] += (pk[i] - p0[i]) / delta;
        }
    }
    Ok(jac.lu())
}

/// Newton on the host velocity `(w, v)` for the momentum balance
/// `(L, P)(w, v) = targets` (F7): the Jacobian of the first iterate is
/// kept while the corrections contract at least fourfold (chord Newton),
/// and computed afresh at the current iterate when they do not (on a
/// light host the beams' coupling terms, which grow with the rate, are
/// most of the Jacobian: the chord step from rest then overshoots).
fn solve(
    slots: &mut [Slot],
    handles: &[FlexBodyHandle],
    body: RigidBodyHandle,
    geo: &Geometry,
    (mut w, mut v): (Vector3<f64>, Vector3<f64>),
    (l_target, p_target): (Vector3<f64>, Vector3<f64>),
) -> Result<(Vector3<f64>, Vector3<f64>), FlexBodyError> {
    let m = geo.mass;
    let mut lu = jacobian(slots, handles, geo, (w, v))?;
    let mut fresh = true;
    let trace = geo.inertia.trace() / 3.0;
    let mut last = f64::INFINITY;
    for _ in 0..ITERATIONS {
        let (l_el, p_el) = evaluate(slots, handles, geo, &w, &v)?;
        let rl = rigid_angular(geo, &w, &v) + l_el - l_target;
        let rp = v * m + p_el - p_target;
        let r = Vector6::new(rl.x, rl.y, rl.z, rp.x, rp.y, rp.z);
        let Some(dx) = lu.solve(&r) else { break };
        let (dw, dv) = (-Vector3::new(dx[0], dx[1], dx[2]), -Vector3::new(dx[3], dx[4], dx[5]));
        // One velocity scale for both parts (`ell` the radius of gyration):
        // the residual's round-off floor from the terms it sums.
        let ell = (trace * 3.0 / m).sqrt();
        let scale = v.norm()
            + w.norm() * ell
            + (p_target.norm() + p_el.norm()) / m
            + (l_target.norm() + rigid_angular(geo, &w, &v).norm() + l_el.norm()) / (m * ell);
        let size = (dw.norm() * ell).max(dv.norm()) / scale.max(f64::MIN_POSITIVE);
        if !size.is_finite() {
            break;
        }
        let stalled = size > 0.5 * last;
        if size > 0.25 * last && !fresh && size > TOLERANCE {
            // Not contracting: a fresh Jacobian here, and the step again.
            lu = jacobian(slots, handles, geo, (w, v))?;
            fresh = true;
            continue;
        }
        w += dw;
        v += dv;
        // Converged, or a Newton step on a Jacobian of (within round-off)
        // this iterate stalled at round-off.
        if size <= TOLERANCE || (stalled && fresh && size <= ROUND_OFF_FLOOR) {
            return Ok((w, v));
        }
        // The Jacobian stays that of the iterate while the steps are round-off.
        fresh &= size <= ROUND_OFF_FLOOR;
        last = size;
    }
    Err(FlexBodyError::NoConvergence { body, correction: last })
}

/// Advances one beam to the solved host velocity (F3) and records its
/// momenta, energy and the origin's velocity for the next step.
fn advance_beam(
    b: &mut super::FlexBody,
    h: f64,
    g: Vector3<f64>,
    w: &Vector3<f64>,
) -> Result<(), FlexBodyError> {
    let work = b.free_step;
    let time = b.beam.state().time + h;
    b.free.advance(h, &b.beam.state().q, &mut b.p);
    let energy = b.free.end_energy();
    let inv = work.base.inverse();
    let omega_b = inv * w;
    let previous = b.last_rates.map_or(omega_b, |(w0, _)| inv * w0);
    let motion = BaseMotion {
        angular_velocity: omega_b,
        angular_acceleration: (omega_b - previous) / h,
        linear_acceleration: inv * work.acceleration,
        gravity: inv * g,
    };
    let (q_next, v_next) = b.free.next_state();
    b.beam.set_state_from(time, q_next, v_next, &motion)?;
    b.elastic_energy = energy;
    b.free.forget_midpoint();
    let axis = work.base * Vector3::z();
    b.spin_momentum = axis.dot(&(work.momenta.1 - work.origin.cross(&work.momenta.0)));
    b.last_rates = Some((*w, work.origin_velocity));
    Ok(())
}

impl super::FlexBodySet {
    /// Chooses how `body`'s motion is coupled to its beams (default
    /// [`HostCoupling::Auto`]); kept until its last beam is removed.
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBody`] if no beam is attached to `body`.
    pub fn set_host_coupling(
        &mut self,
        body: RigidBodyHandle,
        coupling: HostCoupling,
    ) -> Result<(), FlexBodyError> {
        let host = self.hosts.get_mut(&body).ok_or(FlexBodyError::MissingBody { body })?;
        host.coupling = coupling;
        Ok(())
    }

    /// The coupling chosen for `body` ([`super::FlexBodySet::set_host_coupling`]);
    /// `None` if no beam is attached to it.
    #[must_use]
    pub fn host_coupling(&self, body: RigidBodyHandle) -> Option<HostCoupling> {
        self.hosts.get(&body).map(|h| h.coupling)
    }

    /// Total linear momentum \[kg m/s\] and angular momentum about the
    /// world origin \[kg m^2/s\] of `body` and its beams, world components:
    /// rapier's rigid body (the undeformed beams folded in) plus the beams'
    /// elastic momenta ([`FlexBody::elastic_momenta`](crate::FlexBody::elastic_momenta) on a free host; on a
    /// spin-axis host the axial momentum (H3) and the exchanged ones of the
    /// last step, so only the axial component about the axis is the
    /// conserved one there).
    /// On a free host the rigid part is taken at the last step's midpoint
    /// configuration (`Rot(omega, -phi/2) I omega`, theory page F5): the
    /// quantity the free step conserves exactly. `None` if the body carries
    /// no beam or is gone.
    #[must_use]
    pub fn momentum(
        &self,
        body: RigidBodyHandle,
        bodies: &crate::rapier::dynamics::RigidBodySet,
    ) -> Option<(Vector3<f64>, Vector3<f64>)> {
        let host = self.hosts.get(&body)?;
        let rb = bodies.get(body)?;
        let (c, v, w) =
            (vec_in(rb.center_of_mass()) + host.path_shift, vec_in(rb.linvel()), vec_in(rb.angvel()));
        let mass = f64::from(rb.mass());
        let substeps = if self.substeps == 0 { 4 } else { self.substeps };
        let back =
            host.free_h.map_or_else(UnitQuaternion::identity, |hp| half_turn(&w, hp, substeps).inverse());
        let (mut p, mut l) =
            (v * mass, back * (world_inertia(rb) * w) + c.cross(&v) * mass - host.carry_free);
        let pose = iso(rb.position());
        for b in host.beams.iter().filter_map(|&h| self.get(h)) {
            let (pe, le) = if b.free_ready {
                b.elastic_momenta()
            } else {
                // Spin-axis step: the axial part (H3) about the beam's z and
                // the exchanged ones, about the frame origin.
                let base = pose * b.frame;
                let o = base.translation.vector;
                let axial = base.rotation * Vector3::z() * b.spin_momentum;
                (b.linear_momentum, b.normal_momentum + axial + o.cross(&b.linear_momentum))
            };
            p += pe;
            l += le;
        }
        Some((p, l))
    }
}
