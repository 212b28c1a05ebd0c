//! The checks that make misuse loud: the attachment axis of a dynamic
//! host, the beams stepped in lock-step with rapier, and the beams'
//! small-deflection range (warnings, strict mode).

use super::{FlexBodyError, FlexBodyHandle};
use crate::convert::{iso, vec_in};
use crate::rapier::dynamics::{ImpulseJointHandle, LockedAxes, RigidBody, RigidBodyHandle, RigidBodyType};
use crate::rapier::math::{Pose, Real, Vector};
use nalgebra::Vector3;

/// Default small-deflection limit of `|tip transverse deflection| / length`
/// (theory page, "Large deflection"): the deflection `d/l` at which the
/// measured error law `e / l <= C (d/l)^3` ([`DEFLECTION_ERROR_CONSTANT`]
/// `C` = 0.8) reaches [`DEFLECTION_ERROR_LEVEL`] (1e-3 of the length),
/// `(1e-3 / 0.8)^(1/3) = 0.108`, rounded down to one digit. At the limit
/// the tip is off by at most `8e-4 l` (0.8 % of its deflection); past
/// it the error grows as the cube (measured `6.1e-3 l` at `d/l = 0.2`,
/// `1.9e-2 l` at 0.3).
pub const DEFLECTION_LIMIT: f64 = 0.1;

/// `C` of the measured small-deflection error law `e / l <= C (d/l)^3`
/// of a hooked (Linear or Stiffened) beam: `e` its static tip error
/// against the geometrically exact beam, `d/l` its tip deflection over
/// length. The model keeps the deflection to second order, so the first
/// term it drops is of relative size `theta^2` in the tip slope `theta ~
/// d/l`. Measured (`tests/deflection_range.rs`, the Kane blade drooping
/// under gravity): `e / (d/l)^3` = 0.80 at rest for `d/l` = 0.02-0.1
/// (0.71 at 0.3), 0.16-0.23 spinning at 6 rad/s; `C` is the upper end.
pub const DEFLECTION_ERROR_CONSTANT: f64 = 0.8;

/// The tip error over length, `e / l`, that [`DEFLECTION_LIMIT`] allows
/// under the law of [`DEFLECTION_ERROR_CONSTANT`].
pub const DEFLECTION_ERROR_LEVEL: f64 = 1e-3;

/// Tip deflection over length past which a beam is refused on any host,
/// even outside strict mode: a tip displaced sideways by more than the
/// beam's length is no deflected inextensible beam at all (on a dynamic
/// host that state would also feed back into rapier's bodies; on a
/// prescribed one its numbers would mean nothing). flexhub-beam's
/// [`flexhub_beam::DEFLECTION_HARD_LIMIT`], the spin-up drivers' limit.
pub use flexhub_beam::DEFLECTION_HARD_LIMIT;

/// Something the last [`FlexBodySet::step`](crate::FlexBodySet::step) wants
/// the user to know ([`FlexBodySet::warnings`](crate::FlexBodySet::warnings)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum FlexBodyWarning {
    /// A beam's tip deflection over its length exceeds the small-deflection
    /// limit ([`FlexBodySet::set_deflection_limit`](crate::FlexBodySet::set_deflection_limit)):
    /// its results are outside the model's range.
    LargeDeflection {
        /// The beam.
        beam: FlexBodyHandle,
        /// `|tip transverse deflection| / length` \[-\].
        ratio: f64,
        /// The limit \[-\].
        limit: f64,
    },
    /// A joint motor on a spin-axis host's revolute joint that the coupled
    /// step does not fold in (to a dynamic body, or a second motor on the
    /// host: theory page, "Joint motors", M4-M7),
    /// so that rapier applies it after the coupled step, and whose explicit
    /// gain per step `G / J_N` passes [`MOTOR_GAIN_LIMIT`](crate::flex_body::MOTOR_GAIN_LIMIT) = 2, where the
    /// linear analysis has the hub rate alternate from step to step
    /// (theory page, "Joint motors"); seen by
    /// [`FlexBodySet::step_world`](crate::FlexBodySet::step_world), an error
    /// ([`FlexBodyError::MotorGainTooHigh`](crate::FlexBodyError::MotorGainTooHigh)) in strict mode.
    MotorGainTooHigh {
        /// The host.
        body: RigidBodyHandle,
        /// The joint.
        joint: ImpulseJointHandle,
        /// The motor's explicit gain per step, `G / J_N` \[-\].
        gain: f64,
        /// The step \[s\].
        dt: f64,
        /// The longest step with the gain within the limit \[s\].
        limit_dt: f64,
    },
}

impl FlexBodyWarning {
    /// The error strict mode makes of the warning.
    pub(super) fn into_error(self) -> FlexBodyError {
        match self {
            FlexBodyWarning::LargeDeflection { beam, ratio, limit } => {
                FlexBodyError::LargeDeflection { beam, ratio, limit }
            }
            FlexBodyWarning::MotorGainTooHigh { body, joint, gain, dt, limit_dt } => {
                FlexBodyError::MotorGainTooHigh { body, joint, gain, dt, limit_dt }
            }
        }
    }
}

impl std::fmt::Display for FlexBodyWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlexBodyWarning::LargeDeflection { beam, ratio, limit } => write!(
                f,
                "beam {beam:?}: tip deflection / length = {ratio:.3} exceeds the small-deflection limit \
                 {limit} (results outside the model's range)"
            ),
            FlexBodyWarning::MotorGainTooHigh { .. } => write!(f, "{}", self.into_error()),
        }
    }
}

/// Tolerance on `1 - |cos|` between axes (about 0.08 degrees; f32
/// frames are exact to ~1e-7).
pub(super) const AXIS_TOLERANCE: f64 = 1e-6;

/// Refuses a frame whose `z` (world `axis`) has a component along a
/// world axis about which the dynamic host's rotation is locked: larger
/// than `sqrt(2 AXIS_TOLERANCE)`, the sine of the axis tolerance.
pub(super) fn check_axis_free(
    rb: &RigidBody,
    body: RigidBodyHandle,
    axis: &Vector3<f64>,
) -> Result<(), FlexBodyError> {
    let flags = rb.locked_axes();
    let locked =
        [LockedAxes::ROTATION_LOCKED_X, LockedAxes::ROTATION_LOCKED_Y, LockedAxes::ROTATION_LOCKED_Z]
            .map(|f| flags.contains(f));
    let along_locked: f64 = (0..3).filter(|&k| locked[k]).map(|k| axis[k] * axis[k]).sum();
    if along_locked.sqrt() > (2.0 * AXIS_TOLERANCE).sqrt() {
        return Err(FlexBodyError::AxisNotFree { body, axis: [axis.x, axis.y, axis.z], locked });
    }
    Ok(())
}

/// Refuses a dynamic host whose translations are locked along a
/// direction normal to its beams' spin axis (`base`: the first beam's
/// frame in world) while its centre of mass is off that axis
/// ([`FlexBodyError::LockedOffAxis`]). Tolerance: rapier folds and
/// stores the centre in `f32`, each part's centre rounded to `eps_32 / 2`
/// of its distance from the body's origin, so `8 eps_32` times `scale`,
/// the sum of those distances (the caller's), bounds a balanced rotor's
/// computed offset.
pub(super) fn check_locked_centre(
    rb: &RigidBody,
    body: RigidBodyHandle,
    base: &nalgebra::Isometry3<f64>,
    scale: f64,
) -> Result<(), FlexBodyError> {
    let flags = rb.locked_axes();
    let a = base.rotation * Vector3::z();
    let locked_normal = [
        LockedAxes::TRANSLATION_LOCKED_X,
        LockedAxes::TRANSLATION_LOCKED_Y,
        LockedAxes::TRANSLATION_LOCKED_Z,
    ]
    .iter()
    .enumerate()
    .any(|(k, f)| flags.contains(*f) && (1.0 - a[k] * a[k]) > 2.0 * AXIS_TOLERANCE);
    if !locked_normal {
        return Ok(());
    }
    let d = vec_in(rb.center_of_mass()) - base.translation.vector;
    let offset = (d - a * d.dot(&a)).norm();
    if offset > 8.0 * f64::from(Real::EPSILON) * scale {
        return Err(FlexBodyError::LockedOffAxis { body, offset });
    }
    Ok(())
}

/// What the beams' last step saw of a host, to tell at the next step
/// whether rapier stepped in between (exactly: a rapier step moves a
/// moving host's pose, and nothing but a step or the user's hand does).
#[derive(Debug, Clone, Copy)]
pub(super) struct StepStamp {
    /// Pose and velocities at the end of the beams' step (rapier's own values).
    pose: Pose,
    angvel: Vector,
    linvel: Vector,
    /// The host was to move by more than the pose's resolution in the next rapier step.
    moving: bool,
    /// The pose right after [`FlexBodySet::step_world`](crate::FlexBodySet::step_world)'s rapier step.
    after_world: Option<Pose>,
}

/// Bitwise-equal poses (rapier's `Real` values).
fn same_pose(a: &Pose, b: &Pose) -> bool {
    a.translation == b.translation && a.rotation == b.rotation
}

impl StepStamp {
    /// The stamp of a host after the beams' step of `dt`: moving if it
    /// turns by more than 64 `Real` epsilons or shifts by more than 64
    /// epsilons of its position (plus 1 m) in one step of `dt`.
    pub(super) fn of(rb: &RigidBody, dt: f64) -> Self {
        let eps = 64.0 * f64::from(Real::EPSILON);
        let now = iso(rb.position());
        let (turn, shift) = if rb.body_type() == RigidBodyType::KinematicPositionBased {
            let next = iso(rb.next_position());
            (
                (next.rotation * now.rotation.inverse()).angle(),
                (next.translation.vector - now.translation.vector).norm(),
            )
        } else {
            (vec_in(rb.angvel()).norm() * dt, vec_in(rb.linvel()).norm() * dt)
        };
        let moving = !rb.is_fixed() && (turn > eps || shift > eps * (1.0 + now.translation.vector.norm()));
        Self { pose: *rb.position(), angvel: rb.angvel(), linvel: rb.linvel(), moving, after_world: None }
    }

    /// Notes the host's pose after `step_world`'s rapier step.
    pub(super) fn after_world(&mut self, rb: &RigidBody) {
        self.after_world = Some(*rb.position());
    }

    /// Refuses a beams' step with no rapier step since the last one: a
    /// moving host whose pose and velocities are still, bit for bit, those
    /// the last beams' step left.
    pub(super) fn check_repeat(&self, rb: &RigidBody, body: RigidBodyHandle) -> Result<(), FlexBodyError> {
        if self.moving
            && same_pose(rb.position(), &self.pose)
            && rb.angvel() == self.angvel
            && rb.linvel() == self.linvel
        {
            return Err(FlexBodyError::StepOrder {
                body,
                what: "the beams were stepped again with no rapier step in between",
            });
        }
        Ok(())
    }

    /// Refuses a [`FlexBodySet::step_world`](crate::FlexBodySet::step_world) after the host moved since the
    /// last one's rapier step (rapier stepped without the beams, or the
    /// host was moved by hand).
    pub(super) fn check_untouched(&self, rb: &RigidBody, body: RigidBodyHandle) -> Result<(), FlexBodyError> {
        match &self.after_world {
            Some(p) if !same_pose(rb.position(), p) => Err(FlexBodyError::StepOrder {
                body,
                what: "the host moved since the last step_world: rapier was stepped without the beams",
            }),
            _ => Ok(()),
        }
    }
}

impl crate::FlexBodySet {
    /// Warnings of the last [`FlexBodySet::step`](crate::FlexBodySet::step)
    /// (empty when none): beams whose tip deflection over length exceeds
    /// [`FlexBodySet::deflection_limit`](crate::FlexBodySet::deflection_limit).
    #[must_use]
    pub fn warnings(&self) -> &[FlexBodyWarning] {
        &self.warnings
    }

    /// The small-deflection limit of `|tip transverse deflection| / length`
    /// (default [`DEFLECTION_LIMIT`]).
    #[must_use]
    pub fn deflection_limit(&self) -> f64 {
        self.deflection_limit.unwrap_or(DEFLECTION_LIMIT)
    }

    /// Sets the small-deflection limit (module docs of `DEFLECTION_LIMIT`
    /// for the default's derivation).
    ///
    /// # Errors
    /// [`FlexBodyError::InvalidParameter`] unless `limit` is finite and positive.
    pub fn set_deflection_limit(&mut self, limit: f64) -> Result<(), FlexBodyError> {
        self.deflection_limit = Some(flexhub_check::positive("deflection limit", limit)?);
        Ok(())
    }

    /// Strict mode: a beam past the small-deflection limit makes the
    /// step return [`FlexBodyError::LargeDeflection`] (after the step)
    /// instead of a warning, and a joint motor not folded into the coupled step past
    /// [`MOTOR_GAIN_LIMIT`](crate::flex_body::MOTOR_GAIN_LIMIT) makes
    /// [`FlexBodySet::step_world`](crate::FlexBodySet::step_world) return [`FlexBodyError::MotorGainTooHigh`]
    /// (before the step) (default `false`).
    pub fn set_strict(&mut self, strict: bool) {
        self.strict = strict;
    }

    /// Forgets what the last step saw of every host: call after moving a
    /// host by hand (`set_position`), or before stepping the beams again
    /// after stepping rapier alone on purpose, so that the next step does
    /// not report [`FlexBodyError::StepOrder`]; a spin-axis host's next
    /// step then also takes rapier's velocities as they are instead of
    /// extrapolating them from the last step's (theory page, H8).
    pub fn forget_step_history(&mut self) {
        for host in self.hosts.values_mut() {
            host.stamp = None;
        }
        self.forget_motion_history();
    }

    /// Lists the beams past the deflection limit in [`FlexBodySet::warnings`](crate::FlexBodySet::warnings);
    /// in strict mode the first is an error, and so is, in any mode, a
    /// beam past [`DEFLECTION_HARD_LIMIT`].
    pub(super) fn check_deflections(&mut self) -> Result<(), FlexBodyError> {
        let limit = self.deflection_limit();
        let mut found = std::mem::take(&mut self.warnings);
        found.clear();
        let mut hard = None;
        for (beam, b) in self.iter() {
            let [_, v, w] = b.beam().tip_deflection();
            let ratio = v.hypot(w) / b.beam().parameters().length;
            if ratio > limit {
                found.push(FlexBodyWarning::LargeDeflection { beam, ratio, limit });
            }
            if hard.is_none() && (ratio.is_nan() || ratio > DEFLECTION_HARD_LIMIT) {
                hard = Some(FlexBodyError::LargeDeflection { beam, ratio, limit: DEFLECTION_HARD_LIMIT });
            }
        }
        self.warnings = found;
        if let Some(e) = hard {
            return Err(e);
        }
        match self.warnings.first() {
            Some(&FlexBodyWarning::LargeDeflection { beam, ratio, limit }) if self.strict => {
                Err(FlexBodyError::LargeDeflection { beam, ratio, limit })
            }
            _ => Ok(()),
        }
    }
}
