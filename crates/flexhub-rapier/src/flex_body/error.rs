//! The plugin's error type.

use super::FlexBodyHandle;
use crate::rapier::dynamics::RigidBodyHandle;
use flexhub_beam::{BeamError, ParamError};
use thiserror::Error;

/// Everything that can go wrong attaching, stepping, rendering or
/// colliding flexible bodies (the plugin's one error type).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum FlexBodyError {
    /// The rigid body is not (or no longer) in the `RigidBodySet`.
    #[error("rigid body {body:?} is not in the rigid-body set")]
    MissingBody {
        /// The handle that was asked for.
        body: RigidBodyHandle,
    },
    /// The beam handle is not (or no longer) in the set.
    #[error("beam {0:?} is not in the beam set")]
    MissingBeam(FlexBodyHandle),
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
    PrescribedOnDynamic(FlexBodyHandle),
    /// A step size, gravity, setting or body state is NaN or infinite,
    /// or out of its domain (`dt <= 0`, ...).
    #[error(transparent)]
    InvalidParameter(#[from] ParamError),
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
    /// A count is out of its domain (contact segments).
    #[error("invalid count `{name}` = {value}: {reason}")]
    InvalidCount {
        /// Which count.
        name: &'static str,
        /// The rejected value.
        value: usize,
        /// The domain.
        reason: &'static str,
    },
    /// The beam already has collision shapes in the contact set.
    #[error("beam {0:?} already has collision shapes")]
    AlreadyAttached(FlexBodyHandle),
    /// The beam itself refused (bad step, overflow, shape functions that
    /// do not reproduce its matrices).
    #[error("beam: {0}")]
    Beam(#[from] BeamError),
}
