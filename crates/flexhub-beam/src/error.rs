//! The crate's one error type.

use flexhub_check::ParamError;
use thiserror::Error;

/// Everything that can go wrong when building, analysing or driving a beam.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum BeamError {
    /// A physical or numerical parameter is NaN, infinite, negative or zero
    /// where that is not allowed.
    #[error(transparent)]
    InvalidParameter(#[from] ParamError),
    /// A count (`modes`, `n`) that must be at least one, or is too large.
    #[error("invalid count `{name}` = {value}: {reason}")]
    InvalidCount {
        /// Parameter name (`modes`, `n`).
        name: &'static str,
        /// The rejected value.
        value: usize,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// A scene file could not be read, or holds an invalid value.
    #[error(transparent)]
    Scene(#[from] crate::SceneError),
    /// The exact solver (building a basis) or the section-table reader
    /// refused; its own message.
    #[error(transparent)]
    Exact(#[from] flexhub_exact::ExactError),
    /// The [`crate::Model::Linear`] model was asked to step under a base
    /// motion that makes it diverge (its rotating-frame stiffness has a
    /// negative eigenvalue that no gyroscopic coupling can stabilise), and
    /// the beam was not built with
    /// [`crate::FlexBeamBuilder::allow_divergence`].
    #[error(
        "the Linear model diverges under this base motion (lowest rotating-frame stiffness eigenvalue \
         {eigenvalue:e} 1/s^2 < 0 at t = {time}); use Model::Stiffened, or opt in with allow_divergence(true)"
    )]
    LinearDivergence {
        /// The most negative eigenvalue of the mass-normalised rotating-frame stiffness \[1/s^2\].
        eigenvalue: f64,
        /// Time of the refused step's start \[s\].
        time: f64,
    },
    /// A matrix that must be positive definite (the modal mass) or
    /// non-singular (a step's iteration matrix) is not.
    #[error("singular or indefinite matrix: {what}")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },
    /// A step left the representable range: a coordinate or rate above
    /// `1e100` in magnitude, or NaN (a diverging model, e.g. Linear past
    /// its divergence speed, or an unstable step). The state is rolled
    /// back to the step's start.
    #[error(
        "the state overflowed (|q| or |v| above 1e100, or NaN) in the step from t = {time} s: \
         the model diverges or the step is unstable"
    )]
    StateOverflow {
        /// Start of the failed step \[s\].
        time: f64,
    },
    /// The Newton solve of a [`crate::Model::SecondOrder`] step did not
    /// converge (a deflection or step too large for the iteration; the
    /// state is rolled back: retry with a smaller step).
    #[error(
        "the SecondOrder step did not converge in {iterations} Newton iterations (last increment {increment:e} m); use a smaller dt"
    )]
    NoConvergence {
        /// Iterations taken.
        iterations: usize,
        /// Max-norm of the last Newton increment \[m\].
        increment: f64,
    },
    /// The tip is displaced sideways by more than [`crate::DEFLECTION_HARD_LIMIT`]
    /// times the beam's length: no deflected inextensible beam is (a
    /// model or a step driven far outside its range, e.g. a spin-up past
    /// its validated spin).
    #[error(
        "at t = {time} s the tip deflection / length is {ratio}, past {limit}: no inextensible beam \
         deflects so far; the model is outside its range (reduce the spin, load or step)"
    )]
    DeflectionOutOfRange {
        /// Time of the state \[s\].
        time: f64,
        /// `|tip transverse deflection| / length` \[-\].
        ratio: f64,
        /// [`crate::DEFLECTION_HARD_LIMIT`].
        limit: f64,
    },
    /// A feature that a beam built from a section table does not support
    /// ([`crate::section`]).
    #[error("not available for a beam with a section table: {what}")]
    SectionUnsupported {
        /// What was asked for.
        what: &'static str,
    },
    /// The beam's shape functions, rebuilt for its centreline, do not
    /// reproduce its matrices' tip values (a broken basis; never expected).
    #[error("the rebuilt shape of mode {mode} does not match the beam's matrices")]
    ShapeMismatch {
        /// The 1-based mode.
        mode: usize,
    },
}

/// Checks a time step: finite, positive, and with `dt^2` and `1 / dt^2`
/// representable as normal numbers (`1.5e-154 < dt < 1.3e154` s), since the
/// step matrices scale with `dt^2` and the rate updates with `1 / dt`.
pub(crate) fn step_size(name: &'static str, value: f64) -> Result<f64, ParamError> {
    let sq = flexhub_check::positive(name, value)? * value;
    if sq.is_normal() && (1.0 / sq).is_normal() {
        Ok(value)
    } else {
        Err(ParamError::rule(name, value, "dt^2 under- or overflows"))
    }
}
