//! The crate's one error type.

use flexhub_check::ParamError;
use thiserror::Error;

/// Everything that can go wrong when reading a scene or advising on it.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum AdviceError {
    /// A scene file could not be read, is malformed, misses a field, has an
    /// unknown field, a wrong type, an invalid value or a contradiction
    /// (flexhub-beam's scene error, shared by both scene parsers).
    #[error(transparent)]
    Scene(#[from] flexhub_beam::SceneError),
    /// A request or scene parameter is NaN, infinite or out of range.
    #[error(transparent)]
    InvalidParameter(#[from] ParamError),
    /// Two values of a scene or request contradict each other
    /// (`min_spin_rate > max_spin_rate`, a `[spinup]` faster than `[motion]`, ...).
    #[error("contradictory scene: {message}")]
    Contradiction {
        /// Which values and why.
        message: String,
    },
    /// Only the Linear model was allowed, and its in-plane first mode
    /// diverges inside the scene's spin range (seed, section 1).
    #[error(
        "the Linear model diverges in-plane: the scene spins up to {spin_max} rad/s but Linear's first \
         in-plane frequency sqrt(omega_1(0)^2 - Omega^2) vanishes at Omega = {spin_onset} rad/s \
         (eta = {eta_onset}); allow the Stiffened model"
    )]
    LinearDiverges {
        /// The scene's largest spin rate \[rad/s\].
        spin_max: f64,
        /// Divergence onset `Omega* = omega_1(0)` \[rad/s\].
        spin_onset: f64,
        /// The onset as the nondimensional `eta* = omega_1(0)` (in-plane `EI`) \[-\].
        eta_onset: f64,
    },
    /// No allowed model meets the tolerance.
    #[error("no allowed model meets the tolerance {tolerance:e}: the best is {best_model} at a predicted {best_error:e} ({reason})")]
    NoModelMeetsTolerance {
        /// The requested tolerance.
        tolerance: f64,
        /// Smallest predicted error of any allowed candidate.
        best_error: f64,
        /// That candidate.
        best_model: String,
        /// What limits it (modal truncation, time step, ...).
        reason: String,
    },
    /// The scene has a section table and the request needs what a table
    /// does not have (the polynomial basis, which is for a finite EA:
    /// [`crate::section`]).
    #[error("section table: {what}")]
    SectionUnsupported {
        /// What was asked for, and why a table cannot have it.
        what: String,
    },
    /// The beam crate refused (basis construction, singular matrix).
    #[error("beam model: {0}")]
    Beam(#[from] flexhub_beam::BeamError),
    /// The exact solver refused.
    #[error("exact solver: {0}")]
    Exact(#[from] flexhub_exact::ExactError),
    /// The validation's reference beam refused or failed (a Newton solve).
    #[error("reference beam: {0}")]
    Reference(#[from] flexhub_reference::ReferenceError),
}
