//! The crate's one error type.

use crate::engine::Warning;

/// Everything that can go wrong between a chain description and a number.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MujocoError {
    /// A user-supplied parameter is out of its domain.
    #[error(transparent)]
    InvalidParameter(#[from] flexhub_check::ParamError),
    /// More links than MuJoCo 2.2.2's MJCF parser can nest.
    #[error("{links} links exceed MuJoCo 2.2.2's MJCF body-nesting limit ({max} links per chain)")]
    TooManyLinks {
        /// Requested number of links.
        links: usize,
        /// Largest chain this crate generates for 2.2.2.
        max: usize,
    },
    /// MuJoCo refused the model; `message` is MuJoCo's own error buffer.
    #[error("MuJoCo could not load the model: {message}")]
    Load {
        /// Text of MuJoCo's error buffer.
        message: String,
    },
    /// A name looked up in the model does not exist.
    #[error("no {kind} named {name:?} in the model")]
    UnknownName {
        /// Object kind ("body", "joint", "site").
        kind: &'static str,
        /// The name looked up.
        name: String,
    },
    /// MuJoCo raised a warning during a step. For the `Bad*` warnings MuJoCo
    /// has already *reset* the state; the run is void and no number from
    /// it is reported.
    #[error(
        "MuJoCo warning {warning:?} at step {step} (t = {time}); the simulation state is not trustworthy"
    )]
    Unstable {
        /// Which of MuJoCo's warning counters increased.
        warning: Warning,
        /// Index of the step (counted by this crate's [`crate::engine::Data`]) that raised it.
        step: u64,
        /// Simulation time at the start of the call that raised it \[s\].
        time: f64,
    },
    /// A step left a non-finite position, velocity or time in the state
    /// without MuJoCo raising a warning (e.g. an absurd time step).
    #[error("the state became non-finite at step {step} (t = {time}); the simulation blew up")]
    NonFinite {
        /// Index of the step that produced it.
        step: u64,
        /// Simulation time at the start of that call \[s\].
        time: f64,
    },
    /// The discrete transition matrix has an eigenvalue outside the unit
    /// circle: the chosen integrator and time step amplify some mode.
    #[error("linearised step map is unstable: spectral radius {spectral_radius} > 1 (dt = {dt})")]
    UnstableStepMap {
        /// Largest eigenvalue modulus of the chain block of `A`.
        spectral_radius: f64,
        /// Time step \[s\].
        dt: f64,
    },
    /// The stability bisection found no bracket: no stable step down to
    /// `1e-3`, or no unstable one up to `1e3`, times the analytic estimate.
    #[error("no {integrator:?} stability limit bracketed (gave up at dt = {dt})")]
    NoStabilityLimit {
        /// Integrator.
        integrator: crate::engine::Integrator,
        /// Last time step tried \[s\].
        dt: f64,
    },
    /// The simulated run just below the spectral-radius limit did not stay
    /// bounded (or MuJoCo warned: `growth` infinite).
    #[error("simulated run at dt = {dt} below the stability limit grew by {growth}")]
    StabilityCrossCheck {
        /// Time step of the run \[s\].
        dt: f64,
        /// Joint-angle growth, last quarter over first quarter.
        growth: f64,
    },
    /// The eigenvalue iteration on the step map did not converge (seen for
    /// absurdly small time steps, whose map is the identity to round-off).
    #[error("eigenvalues of the {size}x{size} step map did not converge")]
    EigenSolver {
        /// Matrix size.
        size: usize,
    },
    /// Fewer oscillatory modes were found than requested.
    #[error("found only {found} of {wanted} requested modes ({method})")]
    MissingModes {
        /// Modes found.
        found: usize,
        /// Modes requested.
        wanted: usize,
        /// Which method ran out.
        method: &'static str,
    },
    /// The chain description or its MJCF was refused for another reason
    /// than a bad parameter (which is [`MujocoError::InvalidParameter`]).
    #[error(transparent)]
    Chain(flexhub_chain::ChainError),
    /// Reading a model file failed.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The OS error.
        #[source]
        source: std::io::Error,
    },
}

/// A bad parameter of the description stays [`MujocoError::InvalidParameter`],
/// a step map's unconverged eigen-solve [`MujocoError::EigenSolver`].
impl From<flexhub_chain::ChainError> for MujocoError {
    fn from(e: flexhub_chain::ChainError) -> Self {
        match e {
            flexhub_chain::ChainError::InvalidParameter(p) => Self::InvalidParameter(p),
            flexhub_chain::ChainError::EigenSolver { size } => Self::EigenSolver { size },
            other => Self::Chain(other),
        }
    }
}
