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
//! Call [`FlexBodySet::step`] once per frame *before* rapier's step (after
//! setting kinematic targets), with the same `dt`; [`FlexBodySet::step_world`]
//! does both for a [`PhysicsWorld`](crate::rapier::pipeline::PhysicsWorld).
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
//! [`FlexBodySet::prescribe`] the beam instead follows a user function
//! `t -> BaseMotion` sampled exactly where the integrator needs it, which
//! makes the hooked beam *identical* to the standalone
//! [`FlexBeam::step_with`](flexhub_beam::FlexBeam::step_with) with the same `Omega(t)` (the body only carries
//! the pose for rendering; keep it on the same `theta(t)`).
//!
//!
//! ## Free hubs (dynamic host)
//!
//! The rigid beam is folded into the host's mass properties; the elastic
//! part about the spin axis (base `z`) is solved together with the hub's
//! rate by a variational midpoint step that conserves the angular
//! momentum about that axis and has no secular energy drift; the other
//! elastic momenta are exchanged as impulses. The derivation (H1-H7),
//! the rapier behaviours met while testing (gyroscopic forces, locked
//! translations, joint motors) and the cost are on the [`theory`] page.

mod body;
mod dynamic_step;
mod error;
mod handle;
mod impulse;
mod prescribed_step;
mod render;
mod set;
mod spin_coupling;

#[doc = include_str!("theory.md")]
pub mod theory {}

pub use body::{FlexBody, MotionFn};
pub use error::FlexBodyError;
pub use handle::FlexBodyHandle;
pub use render::BEAM_DEBUG_COLOR;
pub use set::{FlexBodySet, MAX_STEP};
