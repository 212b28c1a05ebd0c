//! The plugin's error type.

use super::FlexBodyHandle;
use crate::rapier::dynamics::{ImpulseJointHandle, RigidBodyHandle, RigidBodyType};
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
    /// The attachment frame's rotation quaternion is not a unit one (glam's
    /// `is_normalized`: `|q|^2` within `2e-4` of 1). A scaled quaternion
    /// would scale the beam's folded inertia by `|q|^4` (a new user's
    /// `(0, 0, 0, 2)` gave 16 times the rotor's inertia and no error).
    #[error(
        "the attachment frame's rotation quaternion has norm {norm}, not 1: normalise it \
         (Rotation::normalize) or build the frame with frame_about / rotor_frames"
    )]
    NonUnitRotation {
        /// `|q|`.
        norm: f64,
    },
    /// A host was removed from the `RigidBodySet` while beams are still
    /// attached to it: [`FlexBodySet::step_world`](crate::FlexBodySet::step_world)
    /// refuses every step until they are removed.
    #[error(
        "rigid body {body:?} was removed from the rigid-body set with {beams} beam(s) still attached: \
         remove them with FlexBodySet::remove (FlexBodySet::beams_on lists them), before or after \
         removing the body; nothing is stepped until then"
    )]
    HostRemoved {
        /// The removed host.
        body: RigidBodyHandle,
        /// How many beams are still attached to it.
        beams: usize,
    },
    /// A dynamic spin-axis host whose translations are locked (normal to
    /// its beams' frame `z`) while its centre of mass, the beams' rigid
    /// mass folded in, is off that axis (one blade, unequal blades). rapier
    /// turns a body about its centre of mass and the locks hold that centre
    /// still, while the coupled step turns the host and its beams about
    /// the frame's `z`: the two disagree by the offset every step (a new
    /// user's one-blade hub blew up in 6 steps). Checked before every step,
    /// so blades inserted one by one are judged as a set.
    #[error(
        "host {body:?} has locked translations, but its centre of mass (beams folded in) is {offset} m off \
         the beams' spin axis: rapier turns it about that centre while the coupled step turns it about the \
         axis; put the host on a revolute joint (to a fixed body) along the axis instead of locking its \
         translations, or balance its beams"
    )]
    LockedOffAxis {
        /// The host.
        body: RigidBodyHandle,
        /// Distance of the centre of mass from the axis \[m\].
        offset: f64,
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
    /// The beam's model is not supported by the hook (the rapier hook
    /// advances the modes itself, with the first-order Linear and
    /// Stiffened equations; [`flexhub_beam::Model::SecondOrder`] is refused).
    #[error("the rapier hook does not support the {model:?} model (use Model::Stiffened or Model::Linear)")]
    UnsupportedModel {
        /// The refused model.
        model: flexhub_beam::Model,
    },
    /// A step matrix is singular.
    #[error("singular matrix: {what}")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },
    /// The iteration of a coupled step (the spin-axis step's Newton on the
    /// hub rate, the free step's on the host's velocities, the composite's
    /// exchange) did not reach its round-off tolerance within its budget:
    /// the step lies outside what the coupling solves (in practice a beam
    /// far outside its small-deflection range, a host light against its
    /// beams, or too long a step).
    #[error(
        "the coupled step of host {body:?} did not converge: its iteration stopped at a last correction of \
         {correction:.3e} (rad/s on a spin-axis host, relative on a free host or a composite's exchange), \
         above its round-off tolerance; the step is outside what the coupling solves: usually a beam far \
         outside its small-deflection range (see the deflection warnings), a host light against its beams, or \
         too long a step"
    )]
    NoConvergence {
        /// The host.
        body: RigidBodyHandle,
        /// The last correction: \[rad/s\] (spin-axis step), relative
        /// (free step, composite exchange).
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
    /// A beam's frame `z` (the axis the coupled step spins it about) has
    /// a component along a world axis about which the dynamic host's
    /// rotation is locked (`enabled_rotations`, `lock_rotations`).
    #[error(
        "the frame's z axis (world {axis:?}) is not a free rotation axis of dynamic host {body:?} \
         (rotations locked about world x, y, z: {locked:?}): the coupled step spins the beam about \
         its frame's z, so build the frame with z along the host's free axis (frame_about(axis, \
         radial, origin) builds it; a host with every rotation locked is better a fixed or \
         kinematic body)"
    )]
    AxisNotFree {
        /// The host.
        body: RigidBodyHandle,
        /// The frame's `z` in world coordinates.
        axis: [f64; 3],
        /// Which world rotation axes are locked.
        locked: [bool; 3],
    },
    /// The step is longer than the coupled step of a dynamic host allows:
    /// `rate * dt <= 2` for the beams' lowest bending frequency and the
    /// hub's rate (theory page, "Step length").
    #[error(
        "dt = {dt} s is too long for the coupled step of host {body:?}: {what} ({rate} rad/s) needs \
         rate * dt <= 2, i.e. dt <= {limit} s; step with a smaller dt (or several sub-steps per frame)"
    )]
    StepTooLong {
        /// The host.
        body: RigidBodyHandle,
        /// The refused step \[s\].
        dt: f64,
        /// The longest step allowed \[s\].
        limit: f64,
        /// The rate that sets the limit \[rad/s\].
        rate: f64,
        /// Which rate.
        what: StepRate,
    },
    /// The beams and rapier were not stepped in lock-step: the beams
    /// twice with no rapier step in between, or rapier without the beams
    /// between two [`FlexBodySet::step_world`](crate::FlexBodySet::step_world) calls (module docs, "Stepping").
    #[error(
        "host {body:?}: {what}; step the beams exactly once per rapier step, with rapier's dt \
         (FlexBodySet::step_world does both); after moving a host by hand call \
         FlexBodySet::forget_step_history"
    )]
    StepOrder {
        /// The host.
        body: RigidBodyHandle,
        /// What was seen.
        what: &'static str,
    },
    /// The inertia of the second-order model (host plus its beams) fell
    /// below a bound the real deformed beams can never cross: on a
    /// spin-axis host ([`HostCoupling::SpinAxis`](crate::flex_body::HostCoupling::SpinAxis)) its inertia about the
    /// axis, `J + sum q^T A q`, below the host's own; on a free host
    /// ([`HostCoupling::Free`](crate::flex_body::HostCoupling::Free)) its smallest principal inertia about the
    /// centre of mass, below zero. The deflection is far outside the
    /// small-deflection range (theory page, "Large deflection").
    #[error(
        "the inertia of host {body:?} and its beams about the world axis {axis:?} in the small-deflection \
         model fell to {inertia} kg m^2, below {host} kg m^2, which the deformed beams cannot do: the beams \
         deflect far outside the model's range; stiffen or shorten them, make the host heavier, or switch \
         gravity off"
    )]
    InertiaNotPhysical {
        /// The host.
        body: RigidBodyHandle,
        /// The model's inertia about `axis` \[kg m^2\].
        inertia: f64,
        /// The bound: the host's own inertia about the spin axis, beams
        /// excluded (spin-axis step), or 0 (free step) \[kg m^2\].
        host: f64,
        /// The axis (world, unit): the spin axis, or the free host's
        /// principal axis of the smallest inertia.
        axis: [f64; 3],
    },
    /// On a spin-axis host ([`HostCoupling::SpinAxis`](crate::flex_body::HostCoupling::SpinAxis)): the effective
    /// inertia of the second-order model about the axis, the host's
    /// inertia with its beams' modes free to move,
    /// `J - sum p1^T M^-1 p1 + sum q^T A q`, is not positive, and the beams' share of it
    /// (`sum int X^2 dm - p1^T M^-1 p1 + q^T A q`) is negative, which real
    /// deformed beams cannot give (Bessel): the beams' foreshortening
    /// `-q^T G_W q` outweighs the inertia their modes leave and the host's
    /// own, and the spin runs away (theory page, "Large deflection"). In
    /// practice a drooping beam heavy against a light host, at a
    /// deflection well inside the small-deflection range.
    #[error(
        "the effective inertia of host {body:?} about its spin axis {axis:?} (its inertia with the beams' \
         modes free to move) fell to {inertia:.4e} kg m^2: the second-order model's foreshortening of the \
         deflected beams gives them a share of {share:.4e} kg m^2, which deformed beams cannot have (theirs \
         is >= 0), and it outweighs the host's own inertia ({host:.4e} kg m^2, rapier's less the rigid \
         beams'), so that the spin runs away; the beams are too heavy for this host at this deflection: make \
         the host heavier about the axis, or the beams lighter, stiffer or less loaded"
    )]
    EffectiveInertiaNotPhysical {
        /// The host.
        body: RigidBodyHandle,
        /// The model's effective inertia about the axis \[kg m^2\].
        inertia: f64,
        /// The beams' share of it \[kg m^2\].
        share: f64,
        /// The host's own inertia about the axis, beams excluded \[kg m^2\].
        host: f64,
        /// The spin axis (world, unit).
        axis: [f64; 3],
    },
    /// In strict mode ([`FlexBodySet::set_strict`](crate::FlexBodySet::set_strict)): a beam's tip deflection
    /// over its length exceeds the small-deflection limit (the step has
    /// been taken; [`FlexBodyWarning::LargeDeflection`](crate::flex_body::FlexBodyWarning::LargeDeflection) otherwise);
    /// in any mode, a beam on any host past
    /// [`DEFLECTION_HARD_LIMIT`](crate::flex_body::DEFLECTION_HARD_LIMIT).
    #[error("beam {beam:?}: tip deflection / length = {ratio} exceeds {}", deflection_limit(*.limit))]
    LargeDeflection {
        /// The beam.
        beam: FlexBodyHandle,
        /// `|tip transverse deflection| / length` \[-\].
        ratio: f64,
        /// The limit ([`FlexBodySet::deflection_limit`](crate::FlexBodySet::deflection_limit)).
        limit: f64,
    },
    /// The host's body type changed since its first beam was attached:
    /// the rigid beams' mass is folded into dynamic hosts only and the
    /// step differs per type, so the set cannot follow the change.
    #[error(
        "host {body:?} changed from {was:?} to {now:?} since its beams were attached: remove its beams \
         (FlexBodySet::remove) before changing the body type and insert them again after"
    )]
    HostTypeChanged {
        /// The host.
        body: RigidBodyHandle,
        /// Its type when the first beam was attached.
        was: RigidBodyType,
        /// Its type now.
        now: RigidBodyType,
    },
    /// A beam's spin-axis host is held by an impulse joint that locks all
    /// three of its rotations (a fixed joint, a weld): the coupled step
    /// turns the host with its beams about their frame `z`, which the
    /// joint does not let it do, and the joint's impulses then fight the
    /// step every step (the coupled rate it reports grows as `1 / dt`).
    /// A welded body moves as the body it is welded to: hook the beam to
    /// that body ([`FlexBodySet::step_world`](crate::FlexBodySet::step_world) checks every step,
    /// [`FlexBodySet::check_joints`](crate::FlexBodySet::check_joints) on demand).
    #[error(
        "beam {beam:?} on host {body:?}: joint {joint:?} locks every rotation of the host (a fixed joint), but \
         the coupled step turns the host with its beams about the beam's frame z; a welded body moves as the \
         body it is welded to, so attach the beam to that body (its frame given in that body's frame)"
    )]
    HostWelded {
        /// The beam.
        beam: FlexBodyHandle,
        /// The host.
        body: RigidBodyHandle,
        /// The joint.
        joint: ImpulseJointHandle,
    },
    /// A spin-axis host, or a dynamic body connected to it through impulse
    /// joints, is a link of a rapier multibody: the composite whose
    /// mobility the coupled step exchanges the beams' momenta with (theory
    /// page, H14) is formed from impulse joints only, so it would miss the
    /// multibody's joints.
    #[error(
        "host {body:?}: the body {link:?} of the set of dynamic bodies jointed to it is a link of a rapier \
         multibody, whose joints the coupled step does not read (it exchanges the beams' momenta with the \
         composite of impulse joints, theory page H14); joint that chain with impulse joints"
    )]
    MultibodyHost {
        /// The host.
        body: RigidBodyHandle,
        /// The multibody link.
        link: RigidBodyHandle,
    },
    /// A beam's host is jointed by a revolute joint whose enabled motor has
    /// zero stiffness, zero damping and a zero target velocity: rapier
    /// solves such a motor as a rigid lock of the joint (it takes the inverse of the zero
    /// coefficients as 0), so the host is welded as by a fixed joint
    /// ([`FlexBodyError::HostWelded`]) and blew up the same way (a new
    /// user's "motor off", `motor_position(target, 0.0, 0.0)`).
    #[error(
        "beam {beam:?} on host {body:?}: the motor of joint {joint:?} has zero stiffness and zero damping, \
         which rapier solves as a rigid lock of the joint, so the host is welded; to free the joint remove \
         its motor (set_motor_max_force(JointAxis::AngX, 0.0)) rather than zero its gains, or give it damping"
    )]
    MotorLocksJoint {
        /// The first beam on the host.
        beam: FlexBodyHandle,
        /// The host.
        body: RigidBodyHandle,
        /// The joint.
        joint: ImpulseJointHandle,
    },
    /// A beam's frame `z` is not along the free axis of a revolute joint
    /// of its spin-axis host, which is the axis the coupled step turns the
    /// beam about ([`FlexBodySet::step_world`](crate::FlexBodySet::step_world) checks every step).
    #[error(
        "beam {beam:?} on host {body:?}: its frame z {frame_z:?} (world) is not along the axis {joint_axis:?} of \
         revolute joint {joint:?} (|cos| = {cos}); the coupled step turns the beam about its frame z, so build \
         the frame with z along the joint axis (flex_body::frame_about(joint axis, blade direction, origin))"
    )]
    FrameOffJointAxis {
        /// The beam.
        beam: FlexBodyHandle,
        /// The host.
        body: RigidBodyHandle,
        /// The joint.
        joint: ImpulseJointHandle,
        /// `|z . axis|`.
        cos: f64,
        /// The frame's `z` (world).
        frame_z: [f64; 3],
        /// The joint's free axis (world).
        joint_axis: [f64; 3],
    },
    /// A beam's frame origin is off the axis line of a revolute joint of
    /// its spin-axis host: the coupled step turns the beam about the axis
    /// through its frame origin (its balance is the angular momentum
    /// about that line, theory page, H7), so the model cannot honour the
    /// offset ([`FlexBodySet::step_world`](crate::FlexBodySet::step_world) checks every step,
    /// [`FlexBodySet::check_joints`](crate::FlexBodySet::check_joints) on demand). The tolerance
    /// is the axis check's: the tip moves by `sqrt(2e-6)` of the beam's
    /// reach (`hub_radius + length`) within it.
    #[error(
        "beam {beam:?} on host {body:?}: its frame origin is {distance} m off the axis of revolute joint \
         {joint:?} (along {joint_axis:?}, through its anchor; tolerance {tolerance} m); the coupled step \
         turns the beam about the axis through its frame origin, so put the origin on the joint axis and \
         give the clamp's distance from the axis as the beam's hub_radius"
    )]
    OriginOffJointAxis {
        /// The beam.
        beam: FlexBodyHandle,
        /// The host.
        body: RigidBodyHandle,
        /// The joint.
        joint: ImpulseJointHandle,
        /// The frame origin's distance from the axis line \[m\].
        distance: f64,
        /// The largest distance accepted \[m\].
        tolerance: f64,
        /// The joint's free axis (world).
        joint_axis: [f64; 3],
    },
    /// In strict mode ([`FlexBodySet::set_strict`](crate::FlexBodySet::set_strict)): a joint motor on a
    /// spin-axis host's revolute joint that the coupled step does not fold
    /// in (to a dynamic body, or a second motor on the host: theory page,
    /// "Joint motors", M4-M7)
    /// acts after the coupled step, as an
    /// explicit damper on the hub's rate, with a gain per step `G / J_N`
    /// above [`MOTOR_GAIN_LIMIT`](crate::flex_body::MOTOR_GAIN_LIMIT) = 2, where the linear analysis has the hub
    /// rate alternate from step to step (theory page, "Joint motors");
    /// [`FlexBodyWarning::MotorGainTooHigh`](crate::flex_body::FlexBodyWarning::MotorGainTooHigh) otherwise.
    #[error(
        "joint {joint:?}'s motor on host {body:?}, not folded into the coupled step (its other body is dynamic, or the host has a folded one), \
         has an explicit gain {gain} per step at dt = {dt} s, above the \
         stability limit 2 of the linear analysis (the hub rate alternates every step past it): rapier applies it after the coupled step, \
         sized for the whole rigid rotor, while the beams' modes leave a step-to-step change of the rate to the \
         hub's own inertia; lower the motor's damping and stiffness by a factor of at least {gain}/2 or step \
         with dt <= {limit_dt} s (0 for a motor of zero stiffness and damping, a rigid row at any step: give it \
         damping)"
    )]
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
    /// The axis or radial direction given to [`frame_about`](crate::flex_body::frame_about)
    /// is zero, not finite, or (radial) parallel to the axis.
    #[error("frame_about: {what}")]
    DegenerateFrame {
        /// What is wrong.
        what: &'static str,
    },
    /// The beam itself refused (bad step, overflow, shape functions that
    /// do not reproduce its matrices).
    #[error("beam: {0}")]
    Beam(#[from] BeamError),
}

/// The limit a [`FlexBodyError::LargeDeflection`] passed, in words: the
/// hard limit of every host, or the small-deflection limit of strict mode.
fn deflection_limit(limit: f64) -> String {
    if limit == crate::flex_body::DEFLECTION_HARD_LIMIT {
        format!("the hard limit {limit} of every host (the beam is far outside its model's range)")
    } else {
        format!("the small-deflection limit {limit} (strict mode)")
    }
}

/// The rate that sets a [`FlexBodyError::StepTooLong`] limit; its
/// `Display` is the words the error prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepRate {
    /// The lowest bending frequency of a beam on the host.
    LowestBendingFrequency,
    /// A spin-axis host's rate at the start of the step.
    HubRate,
    /// A spin-axis host's rate at the end of the coupled step (beams
    /// included): on a host jointed to a dynamic body, the one a chain's
    /// growth runs into.
    CoupledHubRate,
    /// A free host's angular velocity at the start of the step.
    HostAngularVelocity,
    /// A free host's angular velocity at the end of the coupled step.
    CoupledHostAngularVelocity,
}

impl std::fmt::Display for StepRate {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            StepRate::LowestBendingFrequency => "the beam's lowest bending frequency",
            StepRate::HubRate => "hub rate",
            StepRate::CoupledHubRate => "coupled hub rate",
            StepRate::HostAngularVelocity => "host angular velocity",
            StepRate::CoupledHostAngularVelocity => "coupled host angular velocity",
        })
    }
}
