//! The hook: flexible modal beams ([`flexhub_beam::FlexBeam`]) attached to
//! rapier rigid bodies, stepped together with rapier's pipeline.
//!
//! ```no_run
//! use flexhub_beam::FlexBeamBuilder;
//! use flexhub_rapier::hook::FlexBeamSet;
//! use flexhub_rapier::rapier::prelude::*;
//! let mut world = PhysicsWorld::new();
//! let hub = world.insert_body(RigidBodyBuilder::dynamic().enabled_rotations(false, false, true).lock_translations());
//! world.insert_collider(ColliderBuilder::ball(0.5).density(100.0), Some(hub));
//! let mut beams = FlexBeamSet::new();
//! let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build()?;
//! let handle = beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders)?;
//! for _ in 0..60 {
//!     beams.step_world(&mut world)?; // = beams.step(dt, gravity, &mut bodies) + world.step()
//! }
//! let tip = beams[handle].centreline(&world.bodies, 2)?[1];
//! # let _ = tip;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Call [`FlexBeamSet::step`] once per frame *before* rapier's step (after
//! setting kinematic targets), with the same `dt`; [`FlexBeamSet::step_world`]
//! does both for a [`PhysicsWorld`].
//!
//! ## Frames
//!
//! A beam is attached at a local `frame` of its host body: the beam's base
//! frame of [`flexhub_beam`] (clamp at `(R, 0, 0)`, beam along `+x`,
//! in-plane deflection `+y`, out-of-plane `+z`). **For a dynamic host the
//! base `z` axis must be the hub's rotation axis** (the revolute joint's
//! axis) and the frame origin should lie on it: that axis is the one whose
//! rotation is solved together with the modes.
//!
//! ## Prescribed hubs (kinematic or fixed host)
//!
//! The beam is one-way coupled: its base motion is read from the body and
//! the beam is advanced by its own integrator ([`flexhub_beam::Integrator`]);
//! kinematic bodies take no force. By default the motion is the body's
//! step-average angular and origin velocity (from `position` and
//! `next_position` for a position-based kinematic body, else from its
//! velocities), the angular and origin accelerations are backward
//! differences of those, gravity is rotated into the base frame. With
//! [`FlexBeamSet::prescribe`] the beam instead follows a user function
//! `t -> BaseMotion` sampled exactly where the integrator needs it, which
//! makes the hooked beam *identical* to the standalone
//! [`FlexBeam::step_with`] with the same `Omega(t)` (the body only carries
//! the pose for rendering; keep it on the same `theta(t)`).
//!
//! ## Free hubs (dynamic host): the conservative two-way coupling
//!
//! **Rigid part.** The undeformed beam's mass, first and second moments
//! are folded into the host as rapier *additional mass properties* (the
//! user's own additional mass properties are kept and added to), so rapier
//! integrates the rigid hub + rigid beam exactly as one body, with its own
//! joints, motors and contacts. Only the *elastic* part is the hook's.
//!
//! **Elastic part, spin axis.** Let `Omega` be the host's rate about the
//! axis `a` (base `z`), `J` the host's moment of inertia about that axis
//! (rigid beam included) and `q = [q_y; q_z]` the modes. To second order
//! in `q` (the floating-frame kinetic energy of [`flexhub_beam`] with
//! `omega = Omega e_z`, `r = (X - s, v, w)`, and
//! `Omega^2 int X s dm = 1/2 Omega^2 q^T G_W q`) the Lagrangian is
//!
//! ```text
//! L = 1/2 J Omega^2 + 1/2 Omega^2 q^T A q + Omega c^T q' + 1/2 q'^T M q' - 1/2 q^T K q + f^T q      (H1)
//! A = diag(M - G_W, -G_W)   (Stiffened; diag(M, 0) Linear)     c = [p1; 0]
//! K = diag(K_y + f_x G_A, K_z + f_x G_A)   f = [f_y p0; f_z p0],   f = g - a_O in base components
//! ```
//!
//! Its `q` equation is exactly the beam crate's (K4) for `omega = Omega e_z`
//! (`M q_y'' + (K_y + Omega^2 G_W - Omega^2 M) q_y = f_y p0 - Omega' p1`).
//! The hub angle `theta` is *cyclic* (absent gravity, which the base-frame
//! `f` rotates), so its conjugate momentum, the total angular momentum
//! about `a`,
//!
//! ```text
//! P = J Omega + sum_beams g,     g = Omega q^T A q + c^T q'      p = dL/dq' = M q' + Omega c    (H2, H3)
//! ```
//!
//! is conserved. We discretise (H1) with the *variational midpoint rule*
//! (`L_d = h L(theta_{k+1/2}', q_bar, (q_{k+1} - q_k)/h)`, `Omega_bar = (theta_{k+1} - theta_k)/h`,
//! `q_bar = (q_k + q_{k+1})/2`). The discrete Noether theorem gives, for
//! the cyclic `theta`, `P(Omega_bar_k, q_bar_k, v_bar_k) = P_{k-1/2}` *exactly*
//! -- which is the equation we solve. The discrete Euler-Lagrange
//! equations of `q` read, for a trial `Omega_bar`,
//!
//! ```text
//! (2/h M + h/2 (K - Omega_bar^2 A)) q_bar = p_k + 2/h M q_k - Omega_bar c + h/2 f                    (H4)
//! p_{k+1} = p_k + h (Omega_bar^2 A - K) q_bar + h f,    q_{k+1} = 2 q_bar - q_k                        (H5)
//! ```
//!
//! so each beam's `q_bar(Omega_bar)` is one linear solve and the hub rate
//! is the root of the scalar equation
//!
//! ```text
//! J (Omega_bar - Omega_rapier) + sum_b s_b [g_b(s_b Omega_bar) - g_b,prev - h tau_b(q_bar)] = 0
//! tau = -f_x p0 . q_y - 1/2 f_y (q_y^T G_A q_y + q_z^T G_A q_z)                                   (H7)
//! ```
//!
//! (`s_b = +-1` for beams whose `z` is anti-parallel to `a`). `tau` is
//! `dL/dtheta`: with gravity (or an accelerating origin) `theta` is not
//! cyclic, because the base-frame loads `f` turn with the hub
//! (`df/dtheta = (f_y, -f_x, 0)`); it is the torque of `f` on the
//! *deflected* mass, which rapier (holding the undeformed beam) does not
//! apply. It is evaluated at the step's `q_bar` with `f` from the step's
//! start. The equation is solved by Newton's method with the analytic
//! derivative (`dq_bar/dOmega = S^{-1}(-c + h Omega A q_bar)`) to `16 eps`
//! relative. `Omega_rapier` is what rapier holds after its last
//! step, so `J Omega_rapier + sum g_prev` is the total momentum *including*
//! whatever torques rapier applied (motors, joints, contacts, user torques):
//! those change `P` by exactly their impulse, nothing else does. The
//! solution is written back to the body (`omega += (Omega_bar - Omega_rapier) a`,
//! `v_com += (Omega_bar - Omega_rapier) a x (c - o)`, which changes the
//! body's angular momentum about the axis through the frame origin `o` by
//! exactly `J (Omega_bar - Omega_rapier)`), and rapier then moves the body with it.
//!
//! *Why it conserves momentum and does not gain energy.* Momentum: above,
//! exact up to the Newton tolerance and the `f32` storage of rapier's
//! velocity (one rounding of `Omega` per step: a random walk of
//! `~ sqrt(N) eps_32`). Energy: (H1) is autonomous and the variational
//! midpoint rule is symplectic and symmetric, so the energy
//!
//! ```text
//! E = 1/2 J Omega_bar^2 + sum_b [1/2 Omega_bar^2 q^T A q + Omega_bar c^T v_bar + 1/2 v_bar^T M v_bar + 1/2 q^T K q - f^T q]   (H6)
//! ```
//!
//! has no secular drift; for the linear part (constant `Omega`) the scheme
//! *is* the implicit midpoint rule, which conserves it exactly and is
//! A-stable: modes far above the step's resolution (`omega h >> 1` at
//! `dt = 1/60`) keep their small amplitude instead of blowing up. The only
//! energy error is the `O(h^2)` bounded oscillation of the weakly
//! nonlinear coupling terms. The naive alternative -- applying the beam's
//! reaction torque from the last step as an explicit torque -- is a
//! non-symmetric splitting of the `J`-`c` exchange, which pumps energy and
//! is unstable when `c^T M^{-1} c` (at most `int X^2 dm`, Bessel) is
//! comparable to the hub's inertia. Here the stiffness of that exchange
//! never limits the step: the Newton derivative `J + sum dg/dOmega` stays
//! at least `J - c^T M^{-1} c >= J_hub > 0`.
//!
//! **Elastic part, other directions.** The elastic linear momentum
//! `R (S' + omega x S)` (`S = (0, p0 . q_y, p0 . q_z)`) and the components of
//! the elastic angular momentum `R (dJ omega + int r x r' dm)` normal to `a`
//! are exchanged with the body as impulses (`-` their change over the
//! step, at the frame origin), so the total linear momentum and those
//! angular momentum components are conserved too to the model's first
//! order. The host's rotation-rate components *normal to* `a` are not fed
//! into the modal equations of a dynamic host (the hook is built for hubs
//! on a revolute joint or spinning about `a`); gravity and the frame
//! origin's acceleration are (`f`, backward differences of the origin
//! velocity).
//!
//! The beam's own [`flexhub_beam::Integrator`] is used for prescribed hubs
//! only; dynamic hosts always use the scheme above.
//!
//! ## Limits (rapier behaviours met while testing)
//!
//! * **Gyroscopic forces** are on by default in rapier 0.36 and are not
//!   momentum-conserving in `f32`: a body spinning about a principal axis
//!   with no torque drifts by ~1e-6 relative *per step* (measured), i.e.
//!   ~1e-3 over 10 s. Disable them on spinning hubs
//!   (`RigidBodyBuilder::gyroscopic_forces_enabled(false)`); the hook does
//!   not change the user's setting.
//! * **Locked translations lock the centre of mass**, so a hub with one
//!   beam (centre of mass off the axis) and `lock_translations()` spins
//!   about its centre of mass, not about the frame origin the coupling
//!   assumes, and blows up. Put such hubs on a revolute joint (or balance
//!   them, e.g. a two-blade rotor).
//! * **Hub torques.** A torque about the axis that the hook can read
//!   before rapier's step (user torque, and the torque about the frame
//!   origin of user forces and gravity at the centre of mass) is put into
//!   the coupled step's momentum balance and subtracted again from the
//!   rate written back, so that the hub moves with the coupled rate when
//!   rapier re-applies it. rapier spreads a pure torque's rate change over
//!   its `N` solver substeps, so the hub advances by
//!   `h (rate + (N + 1)/(2N) dOmega)`: the pre-compensation uses that
//!   share and carries the rest into the next step's balance
//!   ([`FlexBeamSet::set_solver_substeps`]); for forces at the centre of
//!   mass of a jointed hub the full change is subtracted (measured: this
//!   keeps rapier's own energy behaviour of a swinging arm). Momentum
//!   stays exact: each step's balance starts from what rapier holds.
//!   Measured at `dt = 1/60` (`tests/hook_servo.rs`; rotor hub 5.2 kg m^2,
//!   blades 20.8 kg m^2): an undamped user spring servo is stable up to
//!   `k = 3.5e3 N m/rad` (1.3e4 at 120 Hz, 4.0e4 at 240 Hz, i.e. an
//!   explicit `omega h` limit), with damping 10-300 N m s/rad up to `1e4`.
//! * **Joint motors act after the coupled step.** The hook cannot read a
//!   motor's torque (nor contact impulses): it reaches the beam one step
//!   late, through the next balance (momentum still exact). That lag is
//!   not conservative for a position servo: measured on the arm of
//!   `examples/hook_arm.rs` (link 7 kg m^2, beam 10 kg m^2, `dt = 1/60`)
//!   a rapier position motor is stable only with damping 1e2-4e2 N m s/rad
//!   up to `k = 2e3 N m/rad` and with 1e2 up to `k = 1e4`, and not at
//!   `k = 4e4` nor undamped. A stiff servo should be written as a user
//!   torque (`RigidBody::add_torque` before the hook's step, as in
//!   `tests/hook_servo.rs`); folding rapier's motor law into the implicit
//!   solve is not done.
//! * A revolute joint's axis is rapier's local `AngX` whatever the axis
//!   given to `RevoluteJointBuilder::new`: set motors on `JointAxis::AngX`.
//! * The clamp offset along the beam is the beam's `hub_radius`, not the
//!   frame: keep the frame origin on the rotation axis.
//! * **Long runs of an unbalanced hub on a revolute joint** (the
//!   benchmark's scene: one beam, no torque) are not stable: the rate
//!   drifts (2.0 to 1.28 rad/s over 4e5 steps at 60 Hz, about 2 h of game
//!   time) and then wanders through zero; the Newton step then fails
//!   (`NoConvergence`, near 6e5 steps). The code before the allocation-free
//!   rewrite wanders the same way (1.32 to 0.50 to 2.02 rad/s between 5e5
//!   and 7e5 steps). A balanced rotor (`tests/hook_free_hub.rs`) does not.
//!   Presumably the joint's reaction impulses, which the hook cannot read
//!   (the class of the joint motors above); not investigated further.
//! * **Denormals in rapier's f32 solver.** A hub whose centre of mass is
//!   off the joint axis (one beam folded in) makes rapier's own step about
//!   1.5x slower in wall time for ~10 % more instructions (denormal f32
//!   operands in the joint solve: with the CPU's flush-to-zero /
//!   denormals-are-zero flags set the difference vanishes; measured with
//!   `examples/hook_cost.rs`, modes `bare` and `folded`).
//!
//! ## Cost
//!
//! A step allocates nothing (scratch is sized at attach time; the LU
//! fallback of `hook/coupled.rs` excepted). Measured with callgrind on
//! the scene of `benches/hook.rs` (`examples/hook_cost.rs`, one 4-mode
//! beam on a 1-body hub): rapier's bare step 35.1k instructions; the
//! hook's step 13.6k alone, 18k in the running coupled scene (two Newton
//! trials: each factors two `n x n` step matrices and solves four
//! systems), of which 4.8k is the beam's acceleration and reaction
//! refresh ([`FlexBeam::set_state_from`]). The whole hooked step is
//! 56.2k, 1.6x the bare one. The arithmetic alone (trials, update,
//! refresh, about 2000 flops at `n = 4`) puts the hook's floor at several
//! thousand instructions, i.e. well above 10 % of rapier's step for a
//! 1-body scene; the ratio falls with the size of the rapier scene.

mod coupled;
mod drivers;
mod impulse;
mod render;

pub use drivers::{hook_frequencies, hook_spinup, spinup_angle, HookFrequencies};
pub use render::BEAM_DEBUG_COLOR;

use crate::rapier::dynamics::{
    RigidBody, RigidBodyAdditionalMassProps, RigidBodyHandle, RigidBodySet, RigidBodyType,
};
use crate::rapier::geometry::ColliderSet;
use crate::rapier::math::{Pose, Real, Vector};
use crate::rapier::parry::mass_properties::MassProperties;
use crate::rapier::pipeline::PhysicsWorld;
use coupled::{Loads, SpinCoupling};
use flexhub_beam::{BaseMotion, BeamError, FlexBeam};
use nalgebra::{DVector, Isometry3, Matrix3, Quaternion, Translation3, UnitQuaternion, Vector3};
use std::collections::HashMap;
use thiserror::Error;

/// Everything that can go wrong when attaching or stepping hooked beams.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum HookError {
    /// The rigid body is not (or no longer) in the `RigidBodySet`.
    #[error("rigid body {body:?} is not in the rigid-body set")]
    MissingBody {
        /// The handle that was asked for.
        body: RigidBodyHandle,
    },
    /// The beam handle is not (or no longer) in the set.
    #[error("beam {0:?} is not in the beam set")]
    MissingBeam(FlexBeamHandle),
    /// The attachment frame has a NaN or infinite entry, or a zero rotation quaternion.
    #[error("attachment frame `{name}` = {value} is not finite (or the rotation is degenerate)")]
    NonFiniteFrame {
        /// Which component (`translation.x`, `rotation.w`, `rotation.norm`, ...).
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A dynamic host without mass (no collider with density, no
    /// additional mass): a free hub must have inertia of its own.
    #[error("dynamic host {body:?} has mass {mass} before the beam is folded in: a free hub needs mass")]
    ZeroMassHost {
        /// The host.
        body: RigidBodyHandle,
        /// Its mass \[kg\].
        mass: f64,
    },
    /// The host uses `set_additional_mass` (mass only): the hook needs to
    /// add full mass properties; use `set_additional_mass_properties`.
    #[error("host {body:?} has an additional mass without inertia; use additional mass properties")]
    AdditionalMassOnly {
        /// The host.
        body: RigidBodyHandle,
    },
    /// Beams on one dynamic host must share the spin axis (base `z`, up to sign).
    #[error("beam frames on dynamic host {body:?} have non-parallel z axes (|cos| = {cos}); the coupled axis must be shared")]
    NonParallelAxes {
        /// The host.
        body: RigidBodyHandle,
        /// `|a_1 . a_2|`.
        cos: f64,
    },
    /// A prescribed motion was given for a beam on a dynamic host (whose
    /// motion is the coupled solution, not prescribed).
    #[error("beam {0:?} is on a dynamic host: its base motion cannot be prescribed")]
    PrescribedOnDynamic(FlexBeamHandle),
    /// A step size, gravity or body state is NaN or infinite, or `dt <= 0`.
    #[error("invalid `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Which quantity.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// Why.
        reason: &'static str,
    },
    /// A step matrix is singular.
    #[error("singular matrix: {what}")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },
    /// The Newton iteration of the coupled spin step did not converge.
    #[error("coupled spin step of host {body:?} did not converge (last correction {correction} rad/s)")]
    NoConvergence {
        /// The host.
        body: RigidBodyHandle,
        /// Last Newton correction \[rad/s\].
        correction: f64,
    },
    /// The beam itself refused (bad step, overflow).
    #[error("beam: {0}")]
    Beam(#[from] BeamError),
}

/// Handle of a beam in a [`FlexBeamSet`] (`Copy`, generational like rapier's handles).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FlexBeamHandle {
    index: u32,
    generation: u32,
}

impl FlexBeamHandle {
    /// `(index, generation)` of the handle.
    #[must_use]
    pub fn into_raw_parts(self) -> (u32, u32) {
        (self.index, self.generation)
    }
}

/// A motion function for [`FlexBeamSet::prescribe`]: time \[s\] -> base motion (base-frame components).
pub type MotionFn = Box<dyn Fn(f64) -> BaseMotion + Send + Sync>;

/// A beam attached to a rigid body.
pub struct HookedBeam {
    beam: FlexBeam,
    body: RigidBodyHandle,
    frame_pose: Pose,
    /// Base frame relative to the body, f64.
    frame: Isometry3<f64>,
    prescribed: Option<MotionFn>,
    coupling: SpinCoupling,
    shapes: render::ShapeTable,
    /// Conjugate modal momentum `p` (H2), 2n \[kg m/s\].
    p: DVector<f64>,
    /// Elastic spin momentum `g` of the last step about the beam's own `+z` (H3) \[kg m^2/s\].
    spin_momentum: f64,
    /// Elastic energy of the last step (H6) \[J\].
    elastic_energy: f64,
    /// Elastic linear momentum, world \[kg m/s\].
    linear_momentum: Vector3<f64>,
    /// Elastic angular momentum normal to the spin axis, world \[kg m^2/s\].
    normal_momentum: Vector3<f64>,
    /// Step-average angular velocity (world) and frame-origin velocity (world) of the last step.
    last_rates: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Per-step quantities of the coupled step of a dynamic host.
    work: StepWork,
}

impl std::fmt::Debug for HookedBeam {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HookedBeam")
            .field("body", &self.body)
            .field("frame", &self.frame)
            .field("modes", &self.beam.modes())
            .field("prescribed", &self.prescribed.is_some())
            .field("spin_momentum", &self.spin_momentum)
            .field("elastic_energy", &self.elastic_energy)
            .finish_non_exhaustive()
    }
}

impl HookedBeam {
    /// The beam (its state, tip deflection, reaction).
    #[must_use]
    pub fn beam(&self) -> &FlexBeam {
        &self.beam
    }
    /// The host body.
    #[must_use]
    pub fn body(&self) -> RigidBodyHandle {
        self.body
    }
    /// The attachment frame (base frame in body-local coordinates).
    #[must_use]
    pub fn frame(&self) -> &Pose {
        &self.frame_pose
    }
    /// Elastic angular momentum about the beam's base `+z` at the last
    /// step's midpoint, `g = Omega q^T A q + c^T v_bar` (H3) \[kg m^2/s\]
    /// (dynamic hosts; 0 before the first step).
    #[must_use]
    pub fn spin_momentum(&self) -> f64 {
        self.spin_momentum
    }
    /// Elastic energy of the last step, the `sum_b` part of (H6) \[J\] (dynamic hosts).
    #[must_use]
    pub fn elastic_energy(&self) -> f64 {
        self.elastic_energy
    }
    /// World pose of the beam's base frame.
    ///
    /// # Errors
    /// [`HookError::MissingBody`] if the host is gone.
    pub fn base_pose(&self, bodies: &RigidBodySet) -> Result<Isometry3<f64>, HookError> {
        let rb = bodies.get(self.body).ok_or(HookError::MissingBody { body: self.body })?;
        Ok(iso(rb.position()) * self.frame)
    }
    /// `points >= 2` points along the deformed centreline, root to tip,
    /// in world coordinates (see [`render`](self) notes: shapes of the
    /// first `min(n, 10)` modes).
    ///
    /// # Errors
    /// [`HookError::MissingBody`] if the host is gone.
    pub fn centreline(&self, bodies: &RigidBodySet, points: usize) -> Result<Vec<Vector>, HookError> {
        let pose = self.base_pose(bodies)?;
        Ok(self
            .shapes
            .centreline(&self.beam, points.max(2))
            .into_iter()
            .map(|p| vec_out(&(pose * p).coords))
            .collect())
    }
    /// Points along the deformed centreline in the beam's base frame, f64 \[m\].
    #[must_use]
    pub fn centreline_local(&self, points: usize) -> Vec<nalgebra::Point3<f64>> {
        self.shapes.centreline(&self.beam, points.max(2))
    }
    /// Number of modes the renderer draws (the first `min(n, 10)` whose
    /// shapes it could rebuild).
    #[must_use]
    pub fn rendered_modes(&self) -> usize {
        self.shapes.len()
    }
}

#[derive(Debug, Clone, Default)]
struct Host {
    /// The user's own additional mass properties, restored on removal.
    user_additional: MassProperties,
    beams: Vec<FlexBeamHandle>,
    /// Axial momentum taken into the last coupled step that rapier's
    /// rate does not hold yet (pre-compensated torque impulse, see
    /// `step_dynamic`) \[kg m^2/s\].
    carry: f64,
}

#[derive(Debug)]
enum Slot {
    Occupied { generation: u32, beam: Box<HookedBeam> },
    Free { generation: u32 },
}

/// The set that owns hooked beams (rapier-style: insert returns a `Copy` handle).
#[derive(Debug, Default)]
pub struct FlexBeamSet {
    slots: Vec<Slot>,
    free: Vec<u32>,
    hosts: HashMap<RigidBodyHandle, Host>,
    len: usize,
    /// rapier's solver substeps per step (`num_solver_iterations`); 0 = rapier's default, 4.
    substeps: usize,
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

fn additional_of(rb: &RigidBody, body: RigidBodyHandle) -> Result<MassProperties, HookError> {
    match rb.mass_properties().additional_local_mprops.as_deref() {
        None => Ok(MassProperties::default()),
        Some(RigidBodyAdditionalMassProps::MassProps(p)) => Ok(*p),
        Some(RigidBodyAdditionalMassProps::Mass(m)) if *m == 0.0 => Ok(MassProperties::default()),
        Some(RigidBodyAdditionalMassProps::Mass(_)) => Err(HookError::AdditionalMassOnly { body }),
    }
}

impl FlexBeamSet {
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
    /// the body. The beam's current deflection state is kept.
    ///
    /// # Errors
    /// [`HookError::MissingBody`], [`HookError::NonFiniteFrame`],
    /// [`HookError::ZeroMassHost`] (dynamic host without mass of its own),
    /// [`HookError::AdditionalMassOnly`], [`HookError::NonParallelAxes`]
    /// (dynamic host whose beams' `z` axes differ), [`HookError::Singular`].
    pub fn insert(
        &mut self,
        beam: FlexBeam,
        body: RigidBodyHandle,
        frame: Pose,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
    ) -> Result<FlexBeamHandle, HookError> {
        let frame64 = checked_frame(&frame)?;
        let rb = bodies.get_mut(body).ok_or(HookError::MissingBody { body })?;
        let dynamic = rb.is_dynamic();
        let omega_w = vec_in(rb.angvel());
        if let Some(bad) = omega_w.iter().find(|x| !x.is_finite()).filter(|_| dynamic) {
            return Err(HookError::InvalidParameter {
                name: "host angular velocity",
                value: *bad,
                reason: "a dynamic host's angular velocity must be finite",
            });
        }
        let first = !self.hosts.contains_key(&body);
        if first {
            rb.recompute_mass_properties_from_colliders(colliders);
            let user_additional = additional_of(rb, body)?;
            let mass = f64::from(rb.mass());
            if dynamic && !(mass > 0.0 && mass.is_finite()) {
                return Err(HookError::ZeroMassHost { body, mass });
            }
            self.hosts.insert(body, Host { user_additional, beams: Vec::new(), carry: 0.0 });
        } else if dynamic {
            if let Some(&other) = self.hosts[&body].beams.first() {
                let a = self.get(other).map(|b| b.frame.rotation * Vector3::z()).unwrap_or_else(Vector3::z);
                let cos = (frame64.rotation * Vector3::z()).dot(&a).abs();
                if cos < 1.0 - AXIS_TOLERANCE {
                    return Err(HookError::NonParallelAxes { body, cos });
                }
            }
        }
        let coupling = SpinCoupling::new(&beam)?;
        let shapes = render::ShapeTable::new(&beam);
        // Initial conjugate momentum from the beam's state and the host's
        // spin (dynamic hosts; unused for prescribed ones).
        let w_b =
            if dynamic { omega_w.dot(&(rb_rotation(rb) * frame64.rotation * Vector3::z())) } else { 0.0 };
        let st = beam.state();
        let p = coupling.momentum_of(w_b, &st.v);
        let spin_momentum = coupling.spin_momentum_of(w_b, &st.q, &st.v);
        let elastic_energy = coupling.energy_of(w_b, &st.q, &st.v);
        let hooked = HookedBeam {
            beam,
            body,
            frame_pose: frame,
            frame: frame64,
            prescribed: None,
            coupling,
            shapes,
            p,
            spin_momentum,
            elastic_energy,
            linear_momentum: Vector3::zeros(),
            normal_momentum: Vector3::zeros(),
            last_rates: None,
            work: StepWork::default(),
        };
        let handle = match self.free.pop() {
            Some(index) => {
                let generation = match self.slots[index as usize] {
                    Slot::Free { generation } => generation,
                    Slot::Occupied { .. } => unreachable!("free list holds occupied slot"),
                };
                self.slots[index as usize] = Slot::Occupied { generation, beam: Box::new(hooked) };
                FlexBeamHandle { index, generation }
            }
            None => {
                let index = u32::try_from(self.slots.len()).expect("more than u32::MAX beams");
                self.slots.push(Slot::Occupied { generation: 0, beam: Box::new(hooked) });
                FlexBeamHandle { index, generation: 0 }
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
        handle: FlexBeamHandle,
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

    /// Sets the host's additional mass properties to the user's own plus
    /// every attached beam's rigid properties.
    fn refold(&self, body: RigidBodyHandle, bodies: &mut RigidBodySet, colliders: &ColliderSet) {
        let (Some(host), Some(rb)) = (self.hosts.get(&body), bodies.get_mut(body)) else { return };
        let mut total = host.user_additional;
        for &h in &host.beams {
            if let Some(b) = self.get(h) {
                total += rigid_mass_properties(&b.beam).transform_by(&b.frame_pose);
            }
        }
        rb.set_additional_mass_properties(total, true);
        rb.recompute_mass_properties_from_colliders(colliders);
    }

    /// The beam of `handle`.
    #[must_use]
    pub fn get(&self, handle: FlexBeamHandle) -> Option<&HookedBeam> {
        slot(&self.slots, handle)
    }

    fn get_mut(&mut self, handle: FlexBeamHandle) -> Option<&mut HookedBeam> {
        slot_mut(&mut self.slots, handle)
    }

    /// Iterates over `(handle, beam)`.
    pub fn iter(&self) -> impl Iterator<Item = (FlexBeamHandle, &HookedBeam)> {
        self.slots.iter().enumerate().filter_map(|(i, s)| match s {
            Slot::Occupied { generation, beam } => {
                Some((FlexBeamHandle { index: i as u32, generation: *generation }, &**beam))
            }
            Slot::Free { .. } => None,
        })
    }

    /// Handles of the beams attached to `body`.
    #[must_use]
    pub fn beams_on(&self, body: RigidBodyHandle) -> &[FlexBeamHandle] {
        self.hosts.get(&body).map_or(&[], |h| &h.beams)
    }

    /// Makes the beam follow `motion(t)` (base-frame components, `t` the
    /// beam's own clock) instead of the motion read from its kinematic or
    /// fixed host: the beam then steps exactly like
    /// [`FlexBeam::step_with`] with the same function.
    ///
    /// # Errors
    /// [`HookError::MissingBeam`], [`HookError::PrescribedOnDynamic`].
    pub fn prescribe(
        &mut self,
        handle: FlexBeamHandle,
        bodies: &RigidBodySet,
        motion: impl Fn(f64) -> BaseMotion + Send + Sync + 'static,
    ) -> Result<(), HookError> {
        let b = self.get_mut(handle).ok_or(HookError::MissingBeam(handle))?;
        let rb = bodies.get(b.body).ok_or(HookError::MissingBody { body: b.body })?;
        if rb.is_dynamic() {
            return Err(HookError::PrescribedOnDynamic(handle));
        }
        b.prescribed = Some(Box::new(motion));
        Ok(())
    }

    /// Re-anchors a beam's clock (keeps `q`, `v`): for drivers that
    /// compute `t = k h` instead of summing steps.
    ///
    /// # Errors
    /// [`HookError::MissingBeam`]; [`HookError::Beam`] for a non-finite time.
    pub fn set_time(&mut self, handle: FlexBeamHandle, time: f64) -> Result<(), HookError> {
        let b = self.get_mut(handle).ok_or(HookError::MissingBeam(handle))?;
        let st = b.beam.state().clone();
        let motion = b.prescribed.as_ref().map_or_else(BaseMotion::default, |f| f(time));
        b.beam.set_state(time, st.q, st.v, &motion)?;
        Ok(())
    }

    /// Total angular momentum of `body` and its beams about the coupled
    /// axis through the first beam's frame origin (rigid part from rapier,
    /// elastic part (H3) from the last step) \[kg m^2/s\]; `None` if the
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
        Some(kin + host.beams.iter().filter_map(|&h| self.get(h)).map(|b| b.elastic_energy).sum::<f64>())
    }

    /// Tells the set how many solver substeps rapier runs per step
    /// (`IntegrationParameters::num_solver_iterations`; 0, the initial
    /// value, means rapier's default, 4): the coupled step pre-compensates
    /// the hub rate for the share of a user torque that rapier's substeps
    /// apply before the hub moves (module docs, "Limits").
    /// [`FlexBeamSet::step_world`] reads it from the world; call this when
    /// stepping with [`FlexBeamSet::step`] and non-default iterations.
    pub fn set_solver_substeps(&mut self, substeps: usize) {
        self.substeps = substeps;
    }

    /// Convenience: [`FlexBeamSet::step`] with the world's `dt` and
    /// gravity (and solver substeps), then `world.step()`.
    ///
    /// # Errors
    /// As [`FlexBeamSet::step`] (rapier is not stepped on error).
    pub fn step_world(&mut self, world: &mut PhysicsWorld) -> Result<(), HookError> {
        self.substeps = world.integration_parameters.num_solver_iterations;
        self.step(f64::from(world.integration_parameters.dt), world.gravity, &mut world.bodies)?;
        world.step();
        Ok(())
    }

    /// Advances every beam by `dt` \[s\] and couples it to its host (module
    /// docs). Call right before rapier's step with the same `dt` (given in
    /// f64 here so that prescribed beams step exactly like the standalone
    /// beam; rapier's own `dt` is `Real`).
    ///
    /// # Errors
    /// [`HookError::InvalidParameter`] for a bad `dt` or gravity or a
    /// non-finite host state, [`HookError::MissingBody`] if a host was
    /// removed from `bodies`, [`HookError::NonParallelAxes`],
    /// [`HookError::NoConvergence`], beam errors.
    pub fn step(&mut self, dt: f64, gravity: Vector, bodies: &mut RigidBodySet) -> Result<(), HookError> {
        let h = dt;
        // dt^2 and 1/dt^2 must be normal numbers (the step matrices scale with both).
        if !(h.is_finite() && h > 0.0 && (h * h).is_normal() && (1.0 / (h * h)).is_normal() && h <= MAX_STEP)
        {
            return Err(HookError::InvalidParameter {
                name: "dt",
                value: h,
                reason:
                    "must be positive, at most MAX_STEP = 1000 s, with dt^2 neither under- nor overflowing",
            });
        }
        let g = vec_in(gravity);
        if let Some(bad) = g.iter().find(|x| !x.is_finite()) {
            return Err(HookError::InvalidParameter {
                name: "gravity",
                value: *bad,
                reason: "must be finite",
            });
        }
        // Disjoint borrows: the host table is read while the beams are stepped.
        let substeps = if self.substeps == 0 { 4 } else { self.substeps };
        let Self { slots, hosts, .. } = self;
        for (&body, host) in hosts.iter_mut() {
            let rb = bodies.get_mut(body).ok_or(HookError::MissingBody { body })?;
            if rb.is_dynamic() {
                step_dynamic(slots, body, host, substeps, rb, h, g)?;
            } else {
                for &handle in &host.beams {
                    let b = slot_mut(slots, handle).ok_or(HookError::MissingBeam(handle))?;
                    b.step_prescribed(rb, h, g)?;
                }
            }
        }
        Ok(())
    }
}

/// Longest step [`FlexBeamSet::step`] takes \[s\]: no game or robot steps
/// this long, and past it the host's `f32` velocities and positions can
/// overflow within one step.
pub const MAX_STEP: f64 = 1e3;

/// The beam of `handle` in `slots`.
fn slot(slots: &[Slot], handle: FlexBeamHandle) -> Option<&HookedBeam> {
    match slots.get(handle.index as usize)? {
        Slot::Occupied { generation, beam } if *generation == handle.generation => Some(beam),
        _ => None,
    }
}

fn slot_mut(slots: &mut [Slot], handle: FlexBeamHandle) -> Option<&mut HookedBeam> {
    match slots.get_mut(handle.index as usize)? {
        Slot::Occupied { generation, beam } if *generation == handle.generation => Some(beam),
        _ => None,
    }
}

/// Per-beam quantities of one coupled step (kept in the beam: no per-step allocation).
#[derive(Debug, Clone, Copy, Default)]
struct StepWork {
    /// `+1` if the beam's `z` is along the host's coupled axis, `-1` if anti-parallel.
    sign: f64,
    /// Base-frame specific loads of the step.
    loads: Loads,
    /// World pose of the base frame at the step's start.
    base: Isometry3<f64>,
    /// World velocity of the frame origin at the step's start \[m/s\].
    origin_velocity: Vector3<f64>,
}

/// The coupled spin step of one dynamic host (module docs, H1-H6).
fn step_dynamic(
    slots: &mut [Slot],
    body: RigidBodyHandle,
    host: &mut Host,
    substeps: usize,
    rb: &mut RigidBody,
    h: f64,
    g: Vector3<f64>,
) -> Result<(), HookError> {
    let pose = iso(rb.position());
    let (c, v_c, omega) = (vec_in(rb.center_of_mass()), vec_in(rb.linvel()), vec_in(rb.angvel()));
    let mass = f64::from(rb.mass());
    if !(c.iter().chain(v_c.iter()).chain(omega.iter()).all(|x| x.is_finite()) && mass.is_finite()) {
        return Err(HookError::InvalidParameter {
            name: "host state",
            value: f64::NAN,
            reason: "position, velocity and mass must be finite",
        });
    }
    let handles = &host.beams[..];
    let Some(&first) = handles.first() else { return Ok(()) };
    let base0 = pose * slot(slots, first).ok_or(HookError::MissingBeam(first))?.frame;
    let a = base0.rotation * Vector3::z();
    let o = base0.translation.vector;
    let ic = world_inertia(rb);
    let j = a.dot(&(ic * a)) + mass * a.cross(&(c - o)).norm_squared();
    let omega_cur = omega.dot(&a);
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
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(HookError::MissingBeam(handle))?;
        let base = pose * b.frame;
        let cos = (base.rotation * Vector3::z()).dot(&a);
        if cos.abs() < 1.0 - AXIS_TOLERANCE {
            return Err(HookError::NonParallelAxes { body, cos: cos.abs() });
        }
        let origin = base.translation.vector;
        let origin_velocity = v_c + omega.cross(&(origin - c));
        let a_o = b.last_rates.map_or_else(Vector3::zeros, |(_, vo)| (origin_velocity - vo) / h);
        let f = base.rotation.inverse() * (g - a_o);
        previous += cos.signum() * b.spin_momentum;
        let loads = Loads { axial: f.x, y: f.y, z: f.z };
        b.work = StepWork { sign: cos.signum(), loads, base, origin_velocity };
        b.coupling.prepare(h, &loads, &b.beam.state().q, &b.p);
    }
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
        let (mut f, mut df) = (j * (w - omega_cur) - previous - host.carry - h * torque, j);
        let mut size = (j * w).abs() + (j * omega_cur).abs() + previous.abs();
        for &handle in handles {
            let b = slot_mut(slots, handle).ok_or(HookError::MissingBeam(handle))?;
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
                let b = slot_mut(slots, handle).ok_or(HookError::MissingBeam(handle))?;
                b.coupling.shift(b.work.sign * correction);
            }
        }
        w = next;
        if converged {
            break;
        }
    }
    if !converged || !w.is_finite() {
        return Err(HookError::NoConvergence { body, correction });
    }
    // Write the coupled rate back to rapier, less the rate change its step
    // will add for `torque`, so that the hub moves with the coupled rate.
    let dw = w - omega_cur;
    let new_omega = omega + a * dw;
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
        return Err(HookError::InvalidParameter {
            name: "dt",
            value: h,
            reason: "the coupled host velocity overflows rapier's floating-point type",
        });
    }
    host.carry = (share - 1.0) * h * torque_user;
    rb.set_angvel(angvel, true);
    rb.set_linvel(linvel, true);
    // Advance the beams and exchange the normal momenta.
    let (mut impulse, mut angular_impulse) = (Vector3::zeros(), Vector3::zeros());
    for &handle in handles {
        let b = slot_mut(slots, handle).ok_or(HookError::MissingBeam(handle))?;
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
        let (lin, ang) = b.elastic_momenta(&wk.base, &omega_b);
        let ang_normal = ang - a * ang.dot(&a);
        impulse -= lin - b.linear_momentum;
        angular_impulse -= ang_normal - b.normal_momentum;
        b.linear_momentum = lin;
        b.normal_momentum = ang_normal;
        b.last_rates = Some((new_omega, wk.origin_velocity));
    }
    if impulse.norm_squared() > 0.0 {
        rb.apply_impulse_at_point(vec_out(&impulse), vec_out(&o), true);
    }
    if angular_impulse.norm_squared() > 0.0 {
        rb.apply_torque_impulse(vec_out(&angular_impulse), true);
    }
    Ok(())
}

impl std::ops::Index<FlexBeamHandle> for FlexBeamSet {
    type Output = HookedBeam;
    /// # Panics
    /// If the handle is not in the set.
    fn index(&self, handle: FlexBeamHandle) -> &HookedBeam {
        self.get(handle).expect("FlexBeamHandle not in the set")
    }
}

impl HookedBeam {
    /// One step of a beam on a kinematic or fixed host (module docs).
    fn step_prescribed(&mut self, rb: &RigidBody, h: f64, g: Vector3<f64>) -> Result<(), HookError> {
        let now = iso(rb.position()) * self.frame;
        let (omega_w, origin_velocity) = if rb.body_type() == RigidBodyType::KinematicPositionBased {
            let next = iso(rb.next_position()) * self.frame;
            let rel = next.rotation * now.rotation.inverse();
            (rel.scaled_axis() / h, (next.translation.vector - now.translation.vector) / h)
        } else {
            let c = vec_in(rb.center_of_mass());
            let w = vec_in(rb.angvel());
            (w, vec_in(rb.linvel()) + w.cross(&(now.translation.vector - c)))
        };
        if !(omega_w.iter().chain(origin_velocity.iter()).all(|x| x.is_finite())) {
            return Err(HookError::InvalidParameter {
                name: "host motion",
                value: f64::NAN,
                reason: "kinematic pose or velocity is not finite",
            });
        }
        match &self.prescribed {
            Some(f) => self.beam.step_with(h, f)?,
            None => {
                let (dw, a_o) = self.last_rates.map_or((Vector3::zeros(), Vector3::zeros()), |(w0, v0)| {
                    ((omega_w - w0) / h, (origin_velocity - v0) / h)
                });
                let r = now.rotation.inverse();
                let motion = BaseMotion {
                    angular_velocity: r * omega_w,
                    angular_acceleration: r * dw,
                    linear_acceleration: r * a_o,
                    gravity: r * g,
                };
                self.beam.step(h, &motion)?;
            }
        }
        self.last_rates = Some((omega_w, origin_velocity));
        Ok(())
    }

    /// Elastic linear momentum `R (S' + omega x S)` and angular momentum
    /// `R (dJ omega + int r x r' dm)` about the frame origin, world, from
    /// the node state (first order in `q`, [`flexhub_beam::coupling`]).
    fn elastic_momenta(&self, base: &Isometry3<f64>, omega_b: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let n = self.beam.modes();
        let st = self.beam.state();
        let (p0, p1) = (self.coupling.p0(), self.coupling.p1());
        let d = |x: &DVector<f64>, v: &DVector<f64>, off: usize| x.dot(&v.rows(off, n));
        let s = Vector3::new(0.0, d(p0, &st.q, 0), d(p0, &st.q, n));
        let sd = Vector3::new(0.0, d(p0, &st.v, 0), d(p0, &st.v, n));
        let (py, pz) = (d(p1, &st.q, 0), d(p1, &st.q, n));
        let dj = Matrix3::new(0.0, -py, -pz, -py, 0.0, 0.0, -pz, 0.0, 0.0);
        let hr = Vector3::new(0.0, -d(p1, &st.v, n), d(p1, &st.v, 0));
        (base.rotation * (sd + omega_b.cross(&s)), base.rotation * (dj * omega_b + hr))
    }
}

/// Beams whose `z` axes deviate by more than this from the host's coupled
/// axis (`1 - |cos|`) are rejected (about 0.08 degrees; f32 frames are
/// exact to ~1e-7).
const AXIS_TOLERANCE: f64 = 1e-6;
/// Newton tolerance on the hub rate, relative to `|Omega| + |P| / J`.
const NEWTON_TOLERANCE: f64 = 16.0 * f64::EPSILON;
/// Newton iterations before [`HookError::NoConvergence`].
const NEWTON_ITERATIONS: usize = 30;

fn vec_in(v: Vector) -> Vector3<f64> {
    Vector3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

fn vec_out(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as Real, v.y as Real, v.z as Real)
}

fn rb_rotation(rb: &RigidBody) -> UnitQuaternion<f64> {
    iso(rb.position()).rotation
}

/// rapier pose -> nalgebra f64 isometry (quaternion renormalised in f64).
fn iso(p: &Pose) -> Isometry3<f64> {
    let q = p.rotation;
    let rot = UnitQuaternion::from_quaternion(Quaternion::new(
        f64::from(q.w),
        f64::from(q.x),
        f64::from(q.y),
        f64::from(q.z),
    ));
    Isometry3::from_parts(Translation3::from(vec_in(p.translation)), rot)
}

/// Validates a user frame.
fn checked_frame(p: &Pose) -> Result<Isometry3<f64>, HookError> {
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
            return Err(HookError::NonFiniteFrame { name, value: f64::from(value) });
        }
    }
    let norm = f64::from(q.length());
    if norm.is_nan() || norm <= 1e-6 {
        return Err(HookError::NonFiniteFrame { name: "rotation.norm", value: norm });
    }
    Ok(iso(p))
}

/// World inertia tensor about the centre of mass, f64 \[kg m^2\].
fn world_inertia(rb: &RigidBody) -> Matrix3<f64> {
    let local = rb.mass_properties().local_mprops.reconstruct_inertia_matrix();
    let m = Matrix3::from_fn(|i, k| f64::from(local.col(k)[i]));
    let r = rb_rotation(rb).to_rotation_matrix();
    r.matrix() * m * r.matrix().transpose()
}
