//! The set that owns the flexible bodies: attaching, detaching, folding
//! the rigid beams into their hosts' mass properties, and the step.

use super::checks::{check_axis_free, check_locked_centre, StepStamp, AXIS_TOLERANCE};
use super::composite::{composite, give_exchange, Exchange, Member, Mobility};
use super::dynamic_step::{check_step_length, host_state, HostStep, StepWork};
use super::free_coupling::{FreeCoupling, FreeMotion};
use super::free_step::{FreeStepWork, HostCoupling};
use super::joint_checks::check_hosts;
use super::motor::{fold_motors, FoldedMotor};
use super::{FlexBody, FlexBodyError, FlexBodyHandle, FlexBodyWarning};
use crate::convert::{iso, rb_rotation, vec_in, vec_out, world_inertia};
use crate::rapier::dynamics::{
    RigidBody, RigidBodyAdditionalMassProps, RigidBodyHandle, RigidBodySet, RigidBodyType,
};
use crate::rapier::geometry::ColliderSet;
use crate::rapier::math::{Pose, Real, Vector};
use crate::rapier::parry::mass_properties::MassProperties;
use crate::rapier::pipeline::PhysicsWorld;
use flexhub_beam::ParamError;
use flexhub_beam::{BaseMotion, FlexBeam};
use nalgebra::{DVector, Isometry3, Vector3};
use std::collections::HashMap;

/// The beams of one host body.
#[derive(Debug, Clone)]
pub(super) struct Host {
    /// The user's own additional mass properties, restored on removal.
    user_additional: MassProperties,
    pub(super) beams: Vec<FlexBodyHandle>,
    /// Axial momentum taken into the last coupled step that rapier's
    /// rate does not hold yet (pre-compensated torque impulse, see
    /// `step_dynamic`) \[kg m^2/s\].
    pub(super) carry: f64,
    /// What the beams' last step saw of the host (`checks`).
    pub(super) stamp: Option<StepStamp>,
    /// The host's body type when its first beam was attached: the rigid
    /// beams are folded into dynamic hosts only, so a later change is refused.
    pub(super) body_type: RigidBodyType,
    /// The user's choice of coupling ([`FlexBodySet::set_host_coupling`]).
    pub(super) coupling: HostCoupling,
    /// Whether the host has a joint: known while [`FlexBodySet::step_world`] steps.
    pub(super) jointed: Option<bool>,
    /// The composite the host's joints make it part of (H11, H11'): known while
    /// [`FlexBodySet::step_world`] steps, `None` otherwise.
    pub(super) mobility: Option<Mobility>,
    /// The composite's members other than the host (a scratch `composite` sets).
    pub(super) members: Vec<Member>,
    /// The last implicit exchange (H11): linear impulse, its point, angular impulse (world).
    pub(super) exchange: Exchange,
    /// `dt` of the last free step (its midpoint configuration, F5).
    pub(super) free_h: Option<f64>,
    /// As `carry`, for a free host's angular momentum \[kg m^2/s\].
    pub(super) carry_free: Vector3<f64>,
    /// A free host's centre of mass at the last solved velocity less rapier's (`free_step`) \[m\].
    pub(super) path_shift: Vector3<f64>,
    /// The joint motor the coupled step folds in (theory page, M4-M7): known while
    /// [`FlexBodySet::step_world`] steps, `None` otherwise.
    pub(super) motor: Option<FoldedMotor>,
}

impl Host {
    /// Whether the host can only take the spin-axis step (its beams must
    /// then share the frame `z`): chosen so, or with a locked axis. A
    /// free host takes frames of any orientation.
    fn spin_axis_only(&self, rb: &RigidBody) -> bool {
        self.coupling == HostCoupling::SpinAxis || !rb.locked_axes().is_empty()
    }

    /// Whether the host takes the free step (F1-F7) rather than the spin-axis one (H1-H10).
    pub(super) fn is_free(&self, rb: &RigidBody) -> bool {
        match self.coupling {
            HostCoupling::Free => true,
            HostCoupling::SpinAxis => false,
            _ => self.jointed == Some(false) && rb.locked_axes().is_empty(),
        }
    }
}

/// A slot of the set's generational arena.
#[derive(Debug)]
pub(super) enum Slot {
    Occupied { generation: u32, beam: Box<FlexBody> },
    Free { generation: u32 },
}

/// The set that owns hooked beams (rapier-style: insert returns a `Copy` handle).
#[derive(Debug, Default)]
pub struct FlexBodySet {
    pub(super) slots: Vec<Slot>,
    free: Vec<u32>,
    pub(super) hosts: HashMap<RigidBodyHandle, Host>,
    len: usize,
    /// rapier's solver substeps per step (`num_solver_iterations`); 0 = rapier's default, 4.
    pub(super) substeps: usize,
    /// The small-deflection limit; `None` = [`DEFLECTION_LIMIT`].
    pub(super) deflection_limit: Option<f64>,
    /// Large deflections are errors instead of warnings.
    pub(super) strict: bool,
    /// Warnings of the last step.
    pub(super) warnings: Vec<FlexBodyWarning>,
}

/// Rigid mass properties of an undeformed beam in its base frame.
fn rigid_mass_properties(beam: &FlexBeam) -> MassProperties {
    let m = beam.matrices();
    let mass = m.total_mass;
    let xc = m.first_moment / mass;
    let i_perp = m.second_moment - mass * xc * xc;
    MassProperties::new(
        Vector::new(xc as Real, 0.0, 0.0),
        mass as Real,
        Vector::new(0.0, i_perp as Real, i_perp as Real),
    )
}

fn additional_of(rb: &RigidBody, body: RigidBodyHandle) -> Result<MassProperties, FlexBodyError> {
    match rb.mass_properties().additional_local_mprops.as_deref() {
        None => Ok(MassProperties::default()),
        Some(RigidBodyAdditionalMassProps::MassProps(p)) => Ok(*p),
        Some(RigidBodyAdditionalMassProps::Mass(m)) if *m == 0.0 => Ok(MassProperties::default()),
        Some(RigidBodyAdditionalMassProps::Mass(_)) => Err(FlexBodyError::AdditionalMassOnly { body }),
    }
}

impl FlexBodySet {
    /// Forgets every beam's record of the last spin-axis step's velocities
    /// (the extrapolation of H8 then restarts from rapier's).
    pub(super) fn forget_motion_history(&mut self) {
        for slot in &mut self.slots {
            if let Slot::Occupied { beam, .. } = slot {
                beam.work.forget();
            }
        }
    }

    /// An empty set.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of beams.
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// True if the set holds no beam.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Attaches `beam` to `body` at the body-local `frame` (the beam's base
    /// frame, module docs) and folds the rigid beam's mass properties into
    /// the body; a dynamic body keeps its motion (its centre-of-mass
    /// velocity is set for the moved centre: theory page, "Limits"). The
    /// beam's current deflection state is kept.
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBody`], [`FlexBodyError::NonFiniteFrame`],
    /// [`FlexBodyError::NonUnitRotation`], [`FlexBodyError::ZeroMassHost`] (dynamic host without mass of its own),
    /// [`FlexBodyError::AdditionalMassOnly`], [`FlexBodyError::NonParallelAxes`]
    /// (beams' `z` axes differ on a dynamic host with a locked axis or set to
    /// [`HostCoupling::SpinAxis`]; on a jointed host with
    /// [`HostCoupling::Auto`] the step refuses them), [`FlexBodyError::AxisNotFree`]
    /// (dynamic host whose rotation is locked about a world axis along
    /// which the frame's `z` has a component), [`FlexBodyError::Singular`],
    /// [`FlexBodyError::UnsupportedModel`] (a [`flexhub_beam::Model::SecondOrder`] beam).
    pub fn insert(
        &mut self,
        beam: FlexBeam,
        body: RigidBodyHandle,
        frame: Pose,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
    ) -> Result<FlexBodyHandle, FlexBodyError> {
        if beam.model() == flexhub_beam::Model::SecondOrder {
            return Err(FlexBodyError::UnsupportedModel { model: beam.model() });
        }
        let frame64 = checked_frame(&frame)?;
        let rb = bodies.get_mut(body).ok_or(FlexBodyError::MissingBody { body })?;
        let dynamic = rb.is_dynamic();
        let omega_w = vec_in(rb.angvel());
        if let Some(bad) = omega_w.iter().find(|x| !x.is_finite()).filter(|_| dynamic) {
            return Err(FlexBodyError::InvalidParameter(ParamError::rule(
                "host angular velocity",
                *bad,
                "a dynamic host's angular velocity must be finite",
            )));
        }
        if dynamic {
            check_axis_free(rb, body, &(rb_rotation(rb) * frame64.rotation * Vector3::z()))?;
        }
        let first = !self.hosts.contains_key(&body);
        if first {
            rb.recompute_mass_properties_from_colliders(colliders);
            let user_additional = additional_of(rb, body)?;
            let mass = f64::from(rb.mass());
            if dynamic && !(mass > 0.0 && mass.is_finite()) {
                return Err(FlexBodyError::ZeroMassHost { body, mass });
            }
            let host = Host {
                user_additional,
                beams: Vec::new(),
                carry: 0.0,
                stamp: None,
                body_type: rb.body_type(),
                coupling: HostCoupling::Auto,
                jointed: None,
                mobility: None,
                members: Vec::new(),
                exchange: Exchange::default(),
                free_h: None,
                carry_free: Vector3::zeros(),
                path_shift: Vector3::zeros(),
                motor: None,
            };
            self.hosts.insert(body, host);
        } else if dynamic && self.hosts[&body].spin_axis_only(rb) {
            if let Some(&other) = self.hosts[&body].beams.first() {
                let a = self.get(other).map(|b| b.frame.rotation * Vector3::z()).unwrap_or_else(Vector3::z);
                let cos = (frame64.rotation * Vector3::z()).dot(&a).abs();
                if cos < 1.0 - AXIS_TOLERANCE {
                    return Err(FlexBodyError::NonParallelAxes { body, cos });
                }
            }
        }
        let mut free = FreeCoupling::new(&beam);
        // Initial conjugate momentum (F2) from the beam's state and the
        // host's angular velocity (dynamic hosts; unused for prescribed
        // ones); the first step takes it afresh at the host's velocity then.
        let omega_b =
            if dynamic { (rb_rotation(rb) * frame64.rotation).inverse() * omega_w } else { Vector3::zeros() };
        let st = beam.state();
        let motion = FreeMotion { omega: omega_b, ..FreeMotion::default() };
        let mut p = DVector::zeros(st.q.len());
        free.momentum_of(&motion, &st.q, &st.v, &mut p);
        let spin_momentum = free.node_momenta(&motion, &st.q, &st.v).angular.z;
        let elastic_energy = free.node_energy(&motion, &st.q, &st.v);
        let hooked = FlexBody {
            beam,
            body,
            frame_pose: frame,
            frame: frame64,
            prescribed: None,
            centreline: std::sync::Mutex::new(None),
            p,
            spin_momentum,
            elastic_energy,
            linear_momentum: Vector3::zeros(),
            normal_momentum: Vector3::zeros(),
            last_rates: None,
            work: StepWork::default(),
            free,
            free_ready: false,
            free_step: FreeStepWork::default(),
        };
        let handle = match self.free.pop() {
            Some(index) => {
                let generation = match self.slots[index as usize] {
                    Slot::Free { generation } => generation,
                    Slot::Occupied { .. } => unreachable!("free list holds occupied slot"),
                };
                self.slots[index as usize] = Slot::Occupied { generation, beam: Box::new(hooked) };
                FlexBodyHandle { index, generation }
            }
            None => {
                let index = u32::try_from(self.slots.len()).expect("more than u32::MAX beams");
                self.slots.push(Slot::Occupied { generation: 0, beam: Box::new(hooked) });
                FlexBodyHandle { index, generation: 0 }
            }
        };
        self.len += 1;
        self.hosts.get_mut(&body).expect("host inserted above").beams.push(handle);
        self.refold(body, bodies, colliders);
        Ok(handle)
    }

    /// Detaches a beam, restoring the host's mass properties (the host's
    /// own plus the remaining beams').
    pub fn remove(
        &mut self,
        handle: FlexBodyHandle,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
    ) -> Option<FlexBeam> {
        self.get(handle)?;
        let slot = std::mem::replace(
            &mut self.slots[handle.index as usize],
            Slot::Free { generation: handle.generation.wrapping_add(1) },
        );
        self.free.push(handle.index);
        self.len -= 1;
        let Slot::Occupied { beam, .. } = slot else { unreachable!("checked by get") };
        let body = beam.body;
        if let Some(host) = self.hosts.get_mut(&body) {
            host.beams.retain(|&h| h != handle);
        }
        self.refold(body, bodies, colliders);
        if self.hosts.get(&body).is_some_and(|h| h.beams.is_empty()) {
            self.hosts.remove(&body);
        }
        Some(beam.beam)
    }

    /// Sets a dynamic host's additional mass properties to the user's own
    /// plus every attached beam's rigid properties. Kinematic and fixed
    /// hosts keep their own: their motion is the user's, and rapier turns
    /// a velocity-based kinematic body about its centre of mass, which the
    /// beams' mass would move off the body's own (issue 14).
    ///
    /// A dynamic host keeps its motion: rapier's `linvel` is the velocity
    /// of the centre of mass, which the fold moves (one beam, or blades
    /// that do not balance), so it is set to the velocity the host's
    /// rigid motion gives the new centre, `v + omega x (c_new - c_old)`.
    /// Every point of the host then moves as before, the attached rigid
    /// beam with it, as its undeformed initial state says. Without this a
    /// one-blade hub given only `angvel` turned about its old centre,
    /// off its joint: the joint's first impulse took 13 % of the energy
    /// at `dt = 1e-4`, and the coupled step turned that jump into noise
    /// at `dt = 5e-3` (issue 14, the scene README's example: the energy
    /// 867 -> 1593 J in 1 s).
    fn refold(&self, body: RigidBodyHandle, bodies: &mut RigidBodySet, colliders: &ColliderSet) {
        let (Some(host), Some(rb)) = (self.hosts.get(&body), bodies.get_mut(body)) else { return };
        let mut total = host.user_additional;
        for &h in host.beams.iter().filter(|_| host.body_type == RigidBodyType::Dynamic) {
            if let Some(b) = self.get(h) {
                total += rigid_mass_properties(&b.beam).transform_by(&b.frame_pose);
            }
        }
        let old_centre = rb.center_of_mass();
        rb.set_additional_mass_properties(total, true);
        rb.recompute_mass_properties_from_colliders(colliders);
        if host.body_type == RigidBodyType::Dynamic {
            let shift = vec_in(rb.center_of_mass()) - vec_in(old_centre);
            let v = vec_in(rb.linvel()) + vec_in(rb.angvel()).cross(&shift);
            rb.set_linvel(vec_out(&v), false);
        }
    }

    /// The beam of `handle`.
    #[must_use]
    pub fn get(&self, handle: FlexBodyHandle) -> Option<&FlexBody> {
        slot(&self.slots, handle)
    }

    pub(super) fn get_mut(&mut self, handle: FlexBodyHandle) -> Option<&mut FlexBody> {
        slot_mut(&mut self.slots, handle)
    }

    /// Iterates over `(handle, beam)`.
    pub fn iter(&self) -> impl Iterator<Item = (FlexBodyHandle, &FlexBody)> {
        self.slots.iter().enumerate().filter_map(|(i, s)| match s {
            Slot::Occupied { generation, beam } => {
                Some((FlexBodyHandle { index: i as u32, generation: *generation }, &**beam))
            }
            Slot::Free { .. } => None,
        })
    }

    /// Handles of the beams attached to `body`.
    #[must_use]
    pub fn beams_on(&self, body: RigidBodyHandle) -> &[FlexBodyHandle] {
        self.hosts.get(&body).map_or(&[], |h| &h.beams)
    }

    /// Makes the beam follow `motion(t)` (base-frame components, `t` the
    /// beam's own clock) instead of the motion read from its kinematic or
    /// fixed host: the beam then steps exactly like
    /// [`FlexBeam::step_with`] with the same function.
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBeam`], [`FlexBodyError::PrescribedOnDynamic`].
    pub fn prescribe(
        &mut self,
        handle: FlexBodyHandle,
        bodies: &RigidBodySet,
        motion: impl Fn(f64) -> BaseMotion + Send + Sync + 'static,
    ) -> Result<(), FlexBodyError> {
        let b = self.get_mut(handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let rb = bodies.get(b.body).ok_or(FlexBodyError::MissingBody { body: b.body })?;
        if rb.is_dynamic() {
            return Err(FlexBodyError::PrescribedOnDynamic(handle));
        }
        b.prescribed = Some(Box::new(motion));
        Ok(())
    }

    /// Re-anchors a beam's clock (keeps `q`, `v`): for drivers that
    /// compute `t = k h` instead of summing steps.
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBeam`]; [`FlexBodyError::Beam`] for a non-finite time.
    pub fn set_time(&mut self, handle: FlexBodyHandle, time: f64) -> Result<(), FlexBodyError> {
        let b = self.get_mut(handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let st = b.beam.state().clone();
        let motion = b.prescribed.as_ref().map_or_else(BaseMotion::default, |f| f(time));
        b.beam.set_state(time, st.q, st.v, &motion)?;
        Ok(())
    }

    /// Total angular momentum of `body` and its beams about the coupled
    /// axis through the first beam's frame origin (rigid part from rapier,
    /// elastic part (F4, H10) from the last step) \[kg m^2/s\]; `None` if the
    /// body carries no beam or is gone.
    #[must_use]
    pub fn axial_momentum(&self, body: RigidBodyHandle, bodies: &RigidBodySet) -> Option<f64> {
        let host = self.hosts.get(&body)?;
        let rb = bodies.get(body)?;
        let first = self.get(*host.beams.first()?)?;
        let pose = iso(rb.position());
        let base = pose * first.frame;
        let a = base.rotation * Vector3::z();
        let o = base.translation.vector;
        let (c, v, w) = (vec_in(rb.center_of_mass()), vec_in(rb.linvel()), vec_in(rb.angvel()));
        let ic = world_inertia(rb);
        let rigid = a.dot(&(ic * w + (c - o).cross(&v) * f64::from(rb.mass())));
        let elastic: f64 = host
            .beams
            .iter()
            .filter_map(|&h| self.get(h))
            .map(|b| {
                (pose * b.frame).rotation.transform_vector(&Vector3::z()).dot(&a).signum() * b.spin_momentum
            })
            .sum();
        Some(rigid + elastic)
    }

    /// Energy of `body` and its beams: rapier's kinetic energy of the
    /// rigid body (beams folded in) plus the elastic energies (H6) of the
    /// last step \[J\].
    #[must_use]
    pub fn energy(&self, body: RigidBodyHandle, bodies: &RigidBodySet) -> Option<f64> {
        let host = self.hosts.get(&body)?;
        let rb = bodies.get(body)?;
        let (v, w) = (vec_in(rb.linvel()), vec_in(rb.angvel()));
        let kin = 0.5 * f64::from(rb.mass()) * v.norm_squared() + 0.5 * w.dot(&(world_inertia(rb) * w));
        Some(kin + host.beams.iter().filter_map(|&h| self.get(h)).map(FlexBody::elastic_energy).sum::<f64>())
    }

    /// Tells the set how many solver substeps rapier runs per step
    /// (`IntegrationParameters::num_solver_iterations`; 0, the initial
    /// value, means rapier's default, 4): the coupled step pre-compensates
    /// the hub rate for the share of a user torque that rapier's substeps
    /// apply before the hub moves (module docs, "Limits").
    /// [`FlexBodySet::step_world`] reads it from the world; call this when
    /// stepping with [`FlexBodySet::step`] and non-default iterations.
    pub fn set_solver_substeps(&mut self, substeps: usize) {
        self.substeps = substeps;
    }

    /// The one call per frame: [`FlexBodySet::step`] with the world's `dt`
    /// and gravity (and solver substeps), then `world.step()`. It also reads
    /// the joints: a spin-axis host jointed only to dynamic bodies (free,
    /// jointed to one another, to the ground) exchanges its beams' momenta
    /// with the composite they form, the articulated response of the whole
    /// connected set (theory page, H11, H11', H14). A host that
    /// moved since the last call's rapier step (rapier stepped without the
    /// beams) is refused with [`FlexBodyError::StepOrder`] (module docs,
    /// "Stepping").
    ///
    /// Before the step it checks each spin-axis host's revolute impulse
    /// joints ([`FlexBodySet::check_joints`]): no joint welding it, every beam's frame `z` along
    /// the joint's axis and its origin on it, and a motor it does not fold in within [`MOTOR_GAIN_LIMIT`](crate::flex_body::MOTOR_GAIN_LIMIT) (theory page, "Joint
    /// motors"; else a warning, [`FlexBodyWarning::MotorGainTooHigh`]). The
    /// host's (first) joint motor to a fixed or kinematic body is folded
    /// into the coupled step: its impulse is solved with the hub rate, and
    /// the motor is switched off for rapier's step and put back exactly
    /// after it (M4-M7).
    ///
    /// # Errors
    /// As [`FlexBodySet::step`]; [`FlexBodyError::StepOrder`],
    /// [`FlexBodyError::HostWelded`], [`FlexBodyError::MotorLocksJoint`], [`FlexBodyError::FrameOffJointAxis`], [`FlexBodyError::OriginOffJointAxis`],
    /// [`FlexBodyError::MotorGainTooHigh`] (strict mode), [`FlexBodyError::MultibodyHost`] (a spin-axis
    /// host or a dynamic body jointed to it is a multibody link). rapier is not stepped on error.
    pub fn step_world(&mut self, world: &mut PhysicsWorld) -> Result<(), FlexBodyError> {
        for (&body, host) in &self.hosts {
            let rb =
                world.bodies.get(body).ok_or(FlexBodyError::HostRemoved { body, beams: host.beams.len() })?;
            if let Some(stamp) = &host.stamp {
                stamp.check_untouched(rb, body)?;
            }
        }
        self.substeps = world.integration_parameters.num_solver_iterations;
        let substeps = if self.substeps == 0 { 4 } else { self.substeps };
        let dt = f64::from(world.integration_parameters.dt);
        let strict = self.strict;
        let Self { hosts, slots, .. } = &mut *self;
        // The beams' frames and the motors against the host's joints (module docs).
        let motors = check_hosts(world, hosts, slots, (dt, substeps), strict)?;
        let mut refused = None;
        for (&body, host) in hosts.iter_mut() {
            let jointed = world.impulse_joints.attached_joints(body).next().is_some()
                || world.multibody_joints.rigid_body_link(body).is_some();
            host.jointed = Some(jointed);
            host.mobility = None;
            let spin_axis = !host.is_free(&world.bodies[body]);
            if let (true, Some(b)) = (spin_axis, host.beams.first().and_then(|&h| slot(slots, h))) {
                let base = iso(world.bodies[body].position()) * b.frame;
                let a = base.rotation * Vector3::z();
                let multibody = |b| world.multibody_joints.rigid_body_link(b).is_some();
                match composite(
                    &world.bodies,
                    &world.impulse_joints,
                    multibody,
                    (body, &a),
                    &mut host.members,
                ) {
                    Ok(mobility) => host.mobility = mobility,
                    Err(e) => {
                        refused = Some(e);
                        break;
                    }
                }
            }
        }
        if let Some(e) = refused {
            // (nothing stepped: the hosts as a step without the world sees them)
            for host in hosts.values_mut() {
                host.jointed = None;
                host.mobility = None;
            }
            return Err(e);
        }
        // The motor each host's step folds in (theory page, "Joint motors").
        fold_motors(world, hosts, slots, (dt, substeps));
        let stepped = self.step(f64::from(world.integration_parameters.dt), world.gravity, &mut world.bodies);
        for host in self.hosts.values_mut() {
            host.jointed = None;
            host.mobility = None;
            if stepped.is_err() {
                host.motor = None;
            }
        }
        stepped?;
        self.warnings.extend(motors);
        // The folded motors' reactions, and the motors off for rapier's
        // step only (nothing fallible until they are back).
        for motor in self.hosts.values().filter_map(|h| h.motor.as_ref()) {
            motor.switch_off(world);
        }
        world.step();
        for host in self.hosts.values_mut() {
            if let Some(motor) = host.motor.take() {
                motor.restore(world);
            }
        }
        for (&body, host) in &mut self.hosts {
            if let (Some(stamp), Some(rb)) = (&mut host.stamp, world.bodies.get(body)) {
                stamp.after_world(rb);
            }
        }
        Ok(())
    }

    /// Advances every beam by `dt` \[s\] and couples it to its host (module
    /// docs). The low-level half of [`FlexBodySet::step_world`]: call it
    /// right before rapier's step, once per rapier step, with rapier's `dt`
    /// (given in f64 here so that prescribed beams step exactly like the
    /// standalone beam; rapier's own `dt` is `Real`). A second call with
    /// no rapier step in between is refused ([`FlexBodyError::StepOrder`],
    /// module docs, "Stepping"). After the step, [`FlexBodySet::warnings`] lists the
    /// beams outside the small-deflection range.
    ///
    /// # Errors
    /// [`FlexBodyError::InvalidParameter`] for a bad `dt` or gravity or a
    /// non-finite host state, [`FlexBodyError::HostRemoved`] if a host was
    /// removed from `bodies` with beams still attached, [`FlexBodyError::LockedOffAxis`],
    /// [`FlexBodyError::StepOrder`], [`FlexBodyError::NonParallelAxes`],
    /// [`FlexBodyError::StepTooLong`], [`FlexBodyError::InertiaNotPhysical`],
    /// [`FlexBodyError::EffectiveInertiaNotPhysical`],
    /// [`FlexBodyError::NoConvergence`] (dynamic hosts),
    /// [`FlexBodyError::LargeDeflection`] (strict mode, after the step),
    /// beam errors ([`flexhub_beam::BeamError::LinearDivergence`] on any host).
    pub fn step(&mut self, dt: f64, gravity: Vector, bodies: &mut RigidBodySet) -> Result<(), FlexBodyError> {
        let h = dt;
        // dt^2 and 1/dt^2 must be normal numbers (the step matrices scale with both).
        if !(h.is_finite() && h > 0.0 && (h * h).is_normal() && (1.0 / (h * h)).is_normal() && h <= MAX_STEP)
        {
            return Err(FlexBodyError::InvalidParameter(ParamError::rule(
                "dt",
                h,
                "must be positive, at most MAX_STEP = 1000 s, with dt^2 neither under- nor overflowing",
            )));
        }
        let g = vec_in(gravity);
        flexhub_check::all_finite("gravity", g.iter())?;
        // Disjoint borrows: the host table is read while the beams are stepped.
        let substeps = if self.substeps == 0 { 4 } else { self.substeps };
        // Lock-step with rapier, checked for every host before any is stepped.
        for (&body, host) in &self.hosts {
            let rb = bodies.get(body).ok_or(FlexBodyError::HostRemoved { body, beams: host.beams.len() })?;
            if rb.body_type() != host.body_type {
                return Err(FlexBodyError::HostTypeChanged {
                    body,
                    was: host.body_type,
                    now: rb.body_type(),
                });
            }
            if let Some(stamp) = &host.stamp {
                stamp.check_repeat(rb, body)?;
            }
            if let (true, Some(first)) =
                (rb.is_dynamic(), host.beams.first().and_then(|&h| slot(&self.slots, h)))
            {
                // (the parts' distances from the body's origin: the fold's round-off scale)
                let own = vec_in(rb.center_of_mass()) - vec_in(rb.translation());
                let scale = own.norm()
                    + host
                        .beams
                        .iter()
                        .filter_map(|&h| slot(&self.slots, h))
                        .map(FlexBody::reach)
                        .sum::<f64>();
                check_locked_centre(rb, body, &(iso(rb.position()) * first.frame), scale)?;
            }
        }
        let Self { slots, hosts, .. } = self;
        for (&body, host) in hosts.iter_mut() {
            let rb = bodies.get_mut(body).ok_or(FlexBodyError::MissingBody { body })?;
            if rb.is_dynamic() && !host.beams.is_empty() {
                check_step_length(slots, &host.beams, body, h)?;
                let step = HostStep { body, substeps, h, g, state: host_state(rb)? };
                if host.is_free(rb) {
                    super::free_step::step_free(slots, host, rb, &step)?;
                } else {
                    super::dynamic_step::step_dynamic(slots, host, rb, &step)?;
                    if let Some(mobility) = &host.mobility {
                        give_exchange(bodies, (body, &host.members), mobility, &host.exchange)?;
                    }
                }
            } else if !rb.is_dynamic() {
                for &handle in &host.beams {
                    let b = slot_mut(slots, handle).ok_or(FlexBodyError::MissingBeam(handle))?;
                    b.step_prescribed(rb, h, g)?;
                }
            }
            let rb = bodies.get(body).ok_or(FlexBodyError::MissingBody { body })?;
            host.stamp = Some(StepStamp::of(rb, h));
        }
        self.check_deflections()
    }
}

/// Longest step [`FlexBodySet::step`] takes \[s\]: no game or robot steps
/// this long, and past it the host's `f32` velocities and positions can
/// overflow within one step.
pub const MAX_STEP: f64 = 1e3;

/// The beam of `handle` in `slots`.
pub(super) fn slot(slots: &[Slot], handle: FlexBodyHandle) -> Option<&FlexBody> {
    match slots.get(handle.index as usize)? {
        Slot::Occupied { generation, beam } if *generation == handle.generation => Some(beam),
        _ => None,
    }
}

pub(super) fn slot_mut(slots: &mut [Slot], handle: FlexBodyHandle) -> Option<&mut FlexBody> {
    match slots.get_mut(handle.index as usize)? {
        Slot::Occupied { generation, beam } if *generation == handle.generation => Some(beam),
        _ => None,
    }
}

impl std::ops::Index<FlexBodyHandle> for FlexBodySet {
    type Output = FlexBody;
    /// # Panics
    /// If the handle is not in the set.
    fn index(&self, handle: FlexBodyHandle) -> &FlexBody {
        self.get(handle).expect("FlexBodyHandle not in the set")
    }
}

/// Validates a user frame.
fn checked_frame(p: &Pose) -> Result<Isometry3<f64>, FlexBodyError> {
    let (t, q) = (p.translation, p.rotation);
    let parts = [
        ("translation.x", t.x),
        ("translation.y", t.y),
        ("translation.z", t.z),
        ("rotation.x", q.x),
        ("rotation.y", q.y),
        ("rotation.z", q.z),
        ("rotation.w", q.w),
    ];
    for (name, value) in parts {
        if !value.is_finite() {
            return Err(FlexBodyError::NonFiniteFrame { name, value: f64::from(value) });
        }
    }
    let norm = f64::from(q.length());
    if norm.is_nan() || norm <= 1e-6 {
        return Err(FlexBodyError::NonFiniteFrame { name: "rotation.norm", value: norm });
    }
    if !q.is_normalized() {
        return Err(FlexBodyError::NonUnitRotation { norm });
    }
    Ok(iso(p))
}
