//! [`SimError`], the crate's one error.

use flexhub_beam::SceneError;
use flexhub_rapier::rapier::prelude::RigidBodyHandle;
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

/// `message` with every body and beam handle of the scene written as the
/// scene's name for it (`` `hub` `` for `RigidBodyHandle(Index { .. })`):
/// the one place where the plugin's handles become the user's names, for
/// step errors, warnings and the errors of attaching a beam. A handle the
/// scene has no name for (an unnamed MJCF body) is left as it is.
pub(crate) fn name_handles(
    message: &str,
    bodies: &[(String, RigidBodyHandle)],
    beams: &[(String, FlexBodyHandle)],
) -> String {
    // (a handle's Debug text is closed by its brackets, so `index: 1`
    // never matches inside `index: 11`)
    let mut out = message.to_string();
    for (name, handle) in bodies {
        out = out.replace(&format!("{handle:?}"), &format!("`{name}`"));
    }
    for (name, handle) in beams {
        out = out.replace(&format!("{handle:?}"), &format!("`{name}`"));
    }
    out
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
