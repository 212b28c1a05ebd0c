//! Flexible bodies: modal beams ([`flexhub_beam::FlexBeam`]) attached to
//! rapier rigid bodies ([`FlexBody`], owned by a [`FlexBodySet`], named by
//! a `Copy` [`FlexBodyHandle`]), stepped together with rapier's pipeline.
//!
//! A beam on a kinematic hub that spins up to 2 rad/s (the beam lags
//! behind the accelerating hub); the crate docs attach two blades to a
//! free (dynamic) hub:
//!
//! ```
//! use flexhub_beam::FlexBeamBuilder;
//! use flexhub_rapier::flex_body::FlexBodySet;
//! use flexhub_rapier::rapier::prelude::*;
//! let mut world = PhysicsWorld::new(); // gravity -9.81 along y, dt = 1/60
//! let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
//! let mut bodies = FlexBodySet::new();
//! let beam = FlexBeamBuilder::new(5.0, 2.0, 4.0e4).modes(3).build()?;
//! // The beam's base z (its spin axis) along world y, its length along x.
//! let frame = Pose::from_rotation(Rotation::from_rotation_x(-std::f32::consts::FRAC_PI_2));
//! let blade = bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?;
//! let mut angle = 0.0;
//! for k in 1..=60 {
//!     angle += 2.0 * (k as f32 / 60.0) / 60.0; // rate up to 2 rad/s about y, times dt
//!     world.bodies[hub].set_next_kinematic_rotation(Rotation::from_rotation_y(angle));
//!     bodies.step_world(&mut world)?; // = bodies.step(dt, gravity, &mut world.bodies) + world.step()
//! }
//! let [_, lag, droop] = bodies[blade].beam().tip_deflection();
//! assert!(lag < 0.0 && droop < 0.0); // behind the hub, and down under gravity
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Stepping
//!
//! [`FlexBodySet::step_world`] is the one call per frame (after setting
//! kinematic targets and user forces): the beams' step with the world's
//! `dt` and gravity, then rapier's, so neither can be forgotten, doubled
//! or given another `dt` (the beams' `dt` *is* rapier's). Both halves of
//! a misuse are caught exactly, from the host's state bit for bit (no
//! tolerance, so no false alarm from joints, motors or contacts): each
//! step records the pose and velocities it leaves, and the next refuses
//! ([`FlexBodyError::StepOrder`]) a host that was to move but is still,
//! bit for bit, where the last step left it (the beams stepped twice), and
//! `step_world` refuses a host that moved since its own rapier step
//! (rapier stepped without the beams). The low-level [`FlexBodySet::step`]
//! (for a rapier pipeline driven by hand) must come right before
//! rapier's step, once per rapier step, with rapier's `dt`: there a
//! forgotten beam step and a `dt` other than rapier's cannot be seen
//! from the bodies (rapier keeps no step counter) and are the caller's to
//! get right. After moving a host by hand (`set_position`), call
//! [`FlexBodySet::forget_step_history`].
//!
//! ## Range and warnings
//!
//! The beam model keeps the deflection to second order. After each step
//! [`FlexBodySet::warnings`] lists the beams whose tip deflection over
//! length exceeds [`FlexBodySet::deflection_limit`] (default
//! [`DEFLECTION_LIMIT`] = 0.1, from the error law measured there); with
//! [`FlexBodySet::set_strict`] the step returns
//! [`FlexBodyError::LargeDeflection`] instead. Far past the range, a
//! dynamic host's step refuses a spin-axis inertia below the host's own
//! and a free host's inertia that is not positive definite
//! ([`FlexBodyError::InertiaNotPhysical`], theory page), a spin-axis
//! host's effective inertia (its beams' modes free to move) that the
//! foreshortening of drooping beams heavy against it takes below zero
//! ([`FlexBodyError::EffectiveInertiaNotPhysical`], at any deflection),
//! and, in any mode,
//! a beam whose tip is displaced sideways by more than its length
//! ([`DEFLECTION_HARD_LIMIT`]).
//!
//! ## Frames
//!
//! A beam is attached at a local `frame` of its host body: the beam's base
//! frame of [`flexhub_beam`] (clamp at `(R, 0, 0)`, beam along `+x`,
//! in-plane deflection `+y`, out-of-plane `+z`). [`frame_about`] builds it
//! from the hub's axis and the blade's direction (Y-up and Z-up rotors
//! alike), [`rotor_frames`] a rotor's evenly spaced blades.
//!
//! How a **dynamic** host's motion reaches the modes is its
//! [`HostCoupling`] ([`FlexBodySet::set_host_coupling`]):
//!
//! * [`HostCoupling::Free`] (chosen by [`HostCoupling::Auto`] in
//!   [`FlexBodySet::step_world`] for a host with no joint and no locked
//!   axis): every component of the host's motion drives the modes (angular
//!   velocity and acceleration about all axes, the frame origin's
//!   acceleration, gravity), beams may sit at frames of any orientation,
//!   and the host's whole velocity is solved with the modes on the balance
//!   of the total linear and angular momentum (theory page, "Free hosts").
//!   rapier's gyroscopic forces are switched off on such a host (the
//!   balance integrates its rotation).
//! * [`HostCoupling::SpinAxis`] (the `Auto` choice for a jointed host, a
//!   host with a locked axis, and in the low-level [`FlexBodySet::step`],
//!   which cannot see joints): **the base `z` axis must be the hub's
//!   rotation axis** (the revolute joint's axis) and the frame origin
//!   should lie on it; that rate is solved with the modes under the
//!   host's whole motion (tilt rates, gravity, the origin's acceleration,
//!   extrapolated from rapier's last two states), the elastic linear
//!   momentum is exchanged as an impulse and the elastic angular momentum
//!   normal to the axis is left to the joint (theory page, H1-H10). A frame whose `z` has a
//!   component along a world axis about which the host's rotation is
//!   locked (`enabled_rotations`, `lock_rotations`) is refused at
//!   insertion ([`FlexBodyError::AxisNotFree`]), and so is a rotation
//!   quaternion that is not a unit one ([`FlexBodyError::NonUnitRotation`]);
//!   a host with locked translations whose centre of mass (beams folded
//!   in) is off the beams' axis is refused at every step
//!   ([`FlexBodyError::LockedOffAxis`]), as is a host removed from rapier
//!   with beams still attached ([`FlexBodyError::HostRemoved`]); a joint's axis cannot be
//!   seen at insertion: [`FlexBodySet::step_world`] refuses, at every
//!   step (and [`FlexBodySet::check_joints`] on demand), a beam on a host
//!   welded by a joint that locks all its rotations ([`FlexBodyError::HostWelded`]) or by a motor
//!   with zero gains and no target velocity, which rapier solves as a lock ([`FlexBodyError::MotorLocksJoint`]), a beam whose
//!   frame `z` is not along the free axis of a revolute impulse joint of
//!   its host ([`FlexBodyError::FrameOffJointAxis`]) or whose origin is
//!   off that axis ([`FlexBodyError::OriginOffJointAxis`]). It folds the
//!   host's joint motor to a fixed or kinematic body into the coupled step
//!   (implicit, no step limit; theory page, "Joint motors", M4-M7) and
//!   warns about a motor on such a joint that it does not fold (to a
//!   dynamic body, or a second one on the host) whose explicit gain per step
//!   passes [`MOTOR_GAIN_LIMIT`] ([`FlexBodyWarning::MotorGainTooHigh`], an
//!   error in strict mode: the hub rate alternates every step). The
//!   low-level [`FlexBodySet::step`] cannot see joints: it neither folds
//!   motors (rapier applies them after the coupled step) nor checks.
//!
//! On a dynamic host the step must resolve the beams' lowest bending
//! mode and the hub's turn: `omega_1 dt <= 2` and `|Omega| dt <= 2`
//! ([`FlexBodyError::StepTooLong`]; theory page, "Step length"). The
//! beam's modal damping ([`flexhub_beam::damping`]) acts on every host;
//! its [`flexhub_beam::Integrator`] on prescribed hosts and on free ones
//! (a generalized-alpha beam's modes take Chung and Hulbert's step inside
//! the free host's momentum balance, which conserves the momenta as with
//! the midpoint rule; theory page, "The game integrator on a free host")
//! and on hosts stepped on their spin axis (jointed, locked axes, or the
//! low-level [`FlexBodySet::step`] under [`HostCoupling::Auto`]), whose
//! balance about the axis, alone or with a composite's exchange, is
//! solved with Chung and Hulbert's trials (theory page, "The game
//! integrator on a spin axis", G6-G7).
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
//! [`FlexBodySet::prescribe`] the beam instead follows a user function
//! `t -> BaseMotion` sampled exactly where the integrator needs it, which
//! makes the hooked beam *identical* to the standalone
//! [`FlexBeam::step_with`](flexhub_beam::FlexBeam::step_with) with the same `Omega(t)` (the body only carries
//! the pose for rendering; keep it on the same `theta(t)`).
//!
//!
//! ## Free hubs (dynamic host)
//!
//! The rigid beam is folded into the host's mass properties (dynamic
//! hosts only, which keep their motion: the velocity of each of their
//! points, so rapier's centre-of-mass `linvel` follows the moved centre; a kinematic or fixed host keeps its own, so a beam never
//! moves the point a velocity-based kinematic host turns about; a host
//! whose body type changes under its beams is refused,
//! [`FlexBodyError::HostTypeChanged`]). On a spin-axis host the elastic
//! part about the spin axis (base `z`) is solved together with the hub's
//! rate by a variational midpoint step that conserves the angular
//! momentum about that axis (less the torques of the loads and tilt on
//! the deflection) and has no secular energy drift; the elastic linear
//! momentum is exchanged as an impulse. On a free host the same
//! midpoint rule runs on all `2n` modes under the host's whole motion and
//! the host's velocity solves the balance of its total momenta, which are
//! conserved to the Newton tolerance. The derivations (H1-H10, F1-F7),
//! the rapier behaviours met while testing (gyroscopic forces, locked
//! translations, joint motors) and the cost are on the [`theory`] page.

mod body;
mod checks;
mod composite;
mod dynamic_step;
mod elimination;
mod error;
mod frame;
mod free_coupling;
mod free_step;
mod handle;
mod impulse;
mod joint_checks;
mod motor;
mod prescribed_step;
mod render;
mod rounding;
mod set;

#[doc = include_str!("theory.md")]
pub mod theory {}

pub use body::{FlexBody, MotionFn};
pub use checks::{
    FlexBodyWarning, DEFLECTION_ERROR_CONSTANT, DEFLECTION_ERROR_LEVEL, DEFLECTION_HARD_LIMIT,
    DEFLECTION_LIMIT,
};
pub use error::{FlexBodyError, StepRate};
pub use frame::{frame_about, rotor_frames};
pub use free_step::HostCoupling;
pub use handle::FlexBodyHandle;
pub use joint_checks::MOTOR_GAIN_LIMIT;
pub use render::BEAM_DEBUG_COLOR;
pub use rounding::{storage_drift_bound, DriftBound, MotionScales};
pub use set::{FlexBodySet, MAX_STEP};
