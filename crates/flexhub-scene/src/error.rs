//! [`SimError`], the crate's one error.

use flexhub_beam::{BeamError, SceneError};
use flexhub_rapier::rapier::prelude::{ImpulseJointHandle, RigidBodyHandle};
use flexhub_rapier::{FlexBodyError, FlexBodyHandle};
use thiserror::Error;

/// What loading or running a scene can fail with.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SimError {
    /// The scene file cannot be read or holds what the loader refuses
    /// (line, column and field in the [`SceneError`]; `path` when read from a file).
    #[error("{}{source}", path.as_ref().map_or(String::new(), |p| format!("{p}: ")))]
    Scene {
        /// The scene file, when the scene came from one.
        path: Option<String>,
        /// The located error.
        #[source]
        source: SceneError,
    },
    /// A step failed (the plugin's typed error), at simulated time `time`.
    #[error("step at t = {time} s: {message}")]
    Step {
        /// Simulated time of the failed step's start \[s\].
        time: f64,
        /// The plugin's error.
        #[source]
        source: FlexBodyError,
        /// `source`'s message with the scene's names for the handles it
        /// holds (`` `hub` `` for the host `RigidBodyHandle(Index { .. })`).
        message: String,
    },
    /// A run option (`--dt`, `--t-end`) is out of its domain.
    #[error("invalid option `--{name}`: {message}")]
    Option {
        /// The option's name.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The row consumer failed (e.g. writing the CSV).
    #[error("cannot write a row: {0}")]
    Output(String),
}

/// The scene's names for the plugin's handles: bodies and beams by their
/// `name`, joints by what the scene calls them (an MJCF joint's name; a
/// `[[joint]]` by its bodies, `` between `ground` and `hub` ``).
#[derive(Debug, Clone, Copy)]
pub(crate) struct HandleNames<'a> {
    pub bodies: &'a [(String, RigidBodyHandle)],
    pub beams: &'a [(String, FlexBodyHandle)],
    pub joints: &'a [(String, ImpulseJointHandle)],
}

/// How a `[[joint]]` of `body1` and `body2` is named in messages.
pub(crate) fn joint_name(body1: &str, body2: &str) -> String {
    format!("between `{body1}` and `{body2}`")
}

/// `message` with every body, beam and joint handle of the scene written
/// as the scene's name for it (`` `hub` `` for `RigidBodyHandle(Index { .. })`):
/// the one place where the plugin's handles become the user's names, for
/// step errors, warnings and the errors of attaching a beam. A handle the
/// scene has no name for (an unnamed MJCF body) is left as it is.
pub(crate) fn name_handles(message: &str, names: HandleNames<'_>) -> String {
    // (a handle's Debug text is closed by its brackets, so `index: 1`
    // never matches inside `index: 11`)
    let mut out = message.to_string();
    for (name, handle) in names.bodies {
        out = out.replace(&format!("{handle:?}"), &format!("`{name}`"));
    }
    for (name, handle) in names.beams {
        out = out.replace(&format!("{handle:?}"), &format!("`{name}`"));
    }
    for (name, handle) in names.joints {
        out = out.replace(&format!("{handle:?}"), name);
    }
    out
}

/// The scene's wording of a frame the coupled step cannot honour
/// ([`FlexBodyError::FrameOffJointAxis`], [`FlexBodyError::OriginOffJointAxis`],
/// [`FlexBodyError::HostWelded`]): the beam's scene field to change (`axis`,
/// `origin`, `host`) and the message;
/// `None` for other errors.
pub(crate) fn frame_error(err: &FlexBodyError, names: HandleNames<'_>) -> Option<(&'static str, String)> {
    let named = |m: String| name_handles(&m, names);
    let fmt = |v: &[f64; 3]| format!("[{:.6}, {:.6}, {:.6}]", v[0], v[1], v[2]);
    match err {
        FlexBodyError::FrameOffJointAxis { beam, body, joint, cos, frame_z, joint_axis } => Some((
            "axis",
            named(format!(
                "beam {beam:?}: its `axis` ({} in the world) is not along the axis {} of the revolute joint \
                 {joint:?} (|cos| = {cos:.6}); the beam turns with its host {body:?} about its `axis`, so set \
                 `axis` of beam {beam:?} to the joint's axis (in the host's frame)",
                fmt(frame_z),
                fmt(joint_axis)
            )),
        )),
        FlexBodyError::OriginOffJointAxis { beam, body, joint, distance, tolerance, joint_axis, .. } => Some((
            "origin",
            named(format!(
                "beam {beam:?}: its `origin` is {distance:.6} m off the axis of the revolute joint {joint:?} \
                 (along {} in the world, through the joint's anchor; tolerance {tolerance:.3e} m); the beam \
                 turns with its host {body:?} about the axis through its `origin`, so put `origin` of beam \
                 {beam:?} on the joint's axis and give the clamp's distance from the axis as `hub_radius`",
                fmt(joint_axis)
            )),
        )),
        FlexBodyError::HostWelded { beam, body, joint } => Some((
            "host",
            named(format!(
                "beam {beam:?}: its host {body:?} is welded by the fixed joint {joint:?}, which locks every \
                 rotation of {body:?}, but the beam turns with its host about its `axis`; a welded body moves \
                 as the body it is welded to, so set `host` of beam {beam:?} to that body (and give `origin`, \
                 `axis` and `direction` in its frame)"
            )),
        )),
        FlexBodyError::MotorLocksJoint { beam, body, joint } => Some((
            "host",
            named(format!(
                "beam {beam:?}: the motor of joint {joint:?} on its host {body:?} has zero stiffness and zero \
                 damping, which rapier solves as a rigid lock of the joint, so {body:?} is welded; to free \
                 the joint leave out the joint's `motor` table rather than zero its gains, or give it damping"
            )),
        )),
        _ => None,
    }
}

/// The scene's wording of a step error: a frame the coupled step cannot
/// honour as [`frame_error`] says it, a diverging Linear model in the
/// scene's words (`linear` names the scene's Linear beams), anything else
/// with its handles named ([`name_handles`]).
pub(crate) fn step_message(err: &FlexBodyError, names: HandleNames<'_>, linear: &[&str]) -> String {
    if let Some((_, message)) = frame_error(err, names) {
        return message;
    }
    if let FlexBodyError::Beam(BeamError::LinearDivergence { eigenvalue, .. }) = err {
        let which = match linear {
            [one] => format!("beam `{one}`"),
            many => format!(
                "one of the beams {}",
                many.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
            ),
        };
        return format!(
            "{which} with `model = \"linear\"` diverges under its host's motion (lowest rotating-frame \
             stiffness eigenvalue {eigenvalue:.3e} 1/s^2 < 0): the Linear model has no centrifugal stiffening, \
             so past its first in-plane frequency it has no stable state; use `model = \"stiffened\"` (the \
             default)"
        );
    }
    name_handles(&err.to_string(), names)
}

impl From<SceneError> for SimError {
    fn from(source: SceneError) -> Self {
        Self::Scene { path: None, source }
    }
}

impl SimError {
    /// The same error, naming the scene file it came from.
    #[must_use]
    pub fn in_file(self, path: &std::path::Path) -> Self {
        match self {
            Self::Scene { path: None, source } => {
                Self::Scene { path: Some(path.display().to_string()), source }
            }
            other => other,
        }
    }
}
