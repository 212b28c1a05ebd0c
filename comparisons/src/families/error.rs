//! [`FamilyError`]: why a setting could not answer one of the
//! [`Family`](super::Family) questions.
//!
//! The sections print the error's text in place of the number (a CSV cell,
//! a table row), so an engine's error keeps its own words
//! (`#[error(transparent)]`).

use std::sync::Arc;
use thiserror::Error;

/// What a setting answers: `T`, or why it cannot.
pub type FamilyResult<T> = Result<T, FamilyError>;

/// Why a setting could not answer: an engine's error, or a question the
/// setting cannot answer.
#[derive(Debug, Clone, Error)]
#[non_exhaustive]
pub enum FamilyError {
    /// The modal beam (`flexhub-beam`).
    #[error(transparent)]
    Beam(#[from] flexhub_beam::BeamError),
    /// The engine-independent chain description or its estimator (`flexhub-chain`).
    #[error(transparent)]
    Chain(#[from] flexhub_chain::ChainError),
    /// The exact solver (`flexhub-exact`).
    #[error(transparent)]
    Exact(#[from] flexhub_exact::ExactError),
    /// The rapier link chain (`flexhub-rapier-chain`).
    #[error(transparent)]
    RapierChain(#[from] flexhub_rapier_chain::RapierChainError),
    /// The geometrically exact reference beam (`flexhub-reference`).
    #[error(transparent)]
    Reference(#[from] flexhub_reference::ReferenceError),
    /// The beam hooked on a rapier body (`flexhub-rapier`).
    #[error(transparent)]
    FlexBody(#[from] flexhub_rapier::flex_body::FlexBodyError),
    /// The MuJoCo chain (`flexhub-mujoco`); shared, because MuJoCo's error
    /// (it may hold an I/O error) cannot be cloned and a cached answer is
    /// handed out more than once.
    #[error(transparent)]
    Mujoco(#[from] Arc<flexhub_mujoco::MujocoError>),
    /// The setting does not answer this question (the sentence says why;
    /// e.g. a planar chain asked for a spin-up under gravity, [`no_gravity`]).
    #[error("{0}")]
    Unsupported(&'static str),
    /// A mode the setting does not have.
    #[error("mode {mode} needs n >= {mode}")]
    NoSuchMode {
        /// The mode asked for (1-based).
        mode: usize,
    },
    /// A MuJoCo step map with fewer oscillatory modes than asked for.
    #[error("the step map has {found} oscillatory modes, not {mode}")]
    StepMapModes {
        /// Oscillatory modes of the step map.
        found: usize,
        /// The mode asked for (1-based).
        mode: usize,
    },
    /// The one-step map of a free vibration could not be fitted.
    #[error("free vibration: one-step map not identifiable")]
    NotIdentifiable,
    /// A linearisation that needs more steps than allowed.
    #[error(
        "a linearisation (4 N K steps) needs {steps} steps at this dt, more than the {max_steps} allowed"
    )]
    LinearisationTooLong {
        /// Steps it needs.
        steps: usize,
        /// Steps allowed.
        max_steps: usize,
    },
}

impl From<flexhub_mujoco::MujocoError> for FamilyError {
    fn from(e: flexhub_mujoco::MujocoError) -> Self {
        Self::Mujoco(Arc::new(e))
    }
}

/// Refuses a spin-up `scene` with gravity for a setting that cannot model
/// it (`why`), instead of running it without.
///
/// # Errors
/// [`FamilyError::Unsupported`] with `why` when the scene has gravity.
pub fn no_gravity(scene: &flexhub_beam::Scene, why: &'static str) -> FamilyResult<()> {
    if scene.spinup.has_gravity() {
        return Err(FamilyError::Unsupported(why));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_texts_are_the_former_ones() {
        let long = FamilyError::LinearisationTooLong { steps: 120, max_steps: 100 };
        assert_eq!(
            long.to_string(),
            "a linearisation (4 N K steps) needs 120 steps at this dt, more than the 100 allowed"
        );
        let e = flexhub_mujoco::MujocoError::Load { message: "bad".into() };
        let text = e.to_string();
        assert_eq!(FamilyError::from(e).to_string(), text);
    }
}
