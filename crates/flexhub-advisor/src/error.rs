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
         in-plane frequency sqrt(omega_1(0)^2 - Omega^2) vanishes at Omega = {spin_onset:.4} rad/s \
         (eta = {eta_onset:.4}); allow the Stiffened model"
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
    #[error("no allowed model meets the tolerance {tolerance:e}: the best is {best_model} at a predicted {best_error:.3e} ({reason})")]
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

#[cfg(test)]
mod tests {
    use super::*;

    /// U6 (issue 14, L5): the refusal printed `predicted 5.0053675056408356e-2`.
    #[test]
    fn computed_values_are_printed_to_their_digits() {
        let e = AdviceError::NoModelMeetsTolerance {
            tolerance: 1e-3,
            best_error: 5.0053675056408356e-2,
            best_model: "Stiffened, n = 8".into(),
            reason: "modal truncation".into(),
        };
        assert!(
            e.to_string()
                .contains("the tolerance 1e-3: the best is Stiffened, n = 8 at a predicted 5.005e-2"),
            "{e}"
        );
        let e = AdviceError::LinearDiverges {
            spin_max: 6.0,
            spin_onset: 3.8002519347382446,
            eta_onset: 3.5160150213481126,
        };
        assert!(
            e.to_string().contains("up to 6 rad/s")
                && e.to_string().contains("Omega = 3.8003 rad/s (eta = 3.5160)"),
            "{e}"
        );
    }
}
