//! The crate's error type.

use flexhub_chain::ChainError;

/// Everything that can go wrong building or running a rapier chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RapierChainError {
    /// A numeric input is out of its domain (NaN, infinite, negative, zero...).
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// The field or argument name.
        name: &'static str,
        /// The offending value (as `f64`; counts are converted).
        value: f64,
        /// What the domain is.
        reason: &'static str,
    },
    /// The MJCF text is not well-formed XML.
    #[error("MJCF is not well-formed XML: {0}")]
    Xml(String),
    /// The MJCF is well-formed but uses something outside the supported subset,
    /// or misses something the chain needs.
    #[error("MJCF {element}: {reason}")]
    Mjcf {
        /// The element (and attribute) at fault, e.g. `body/@pos`.
        element: String,
        /// What is wrong.
        reason: String,
    },
    /// rapier refused a joint (e.g. it would close a kinematic loop).
    #[error("rapier rejected the joint into body `{body}`")]
    JointRejected {
        /// The MJCF body name (or index) of the child.
        body: String,
    },
    /// The simulated response could not be turned into frequencies.
    #[error("frequency estimation failed: {0}")]
    Estimation(&'static str),
    /// The simulation produced non-finite values.
    #[error("simulation diverged at t = {t}")]
    Diverged {
        /// Time at which a non-finite state appeared \[s or nondimensional\].
        t: f64,
    },
}

/// The description's errors keep their kind (a bad parameter stays
/// [`RapierChainError::InvalidParameter`], and so on).
impl From<ChainError> for RapierChainError {
    fn from(e: ChainError) -> Self {
        match e {
            ChainError::InvalidParameter { name, value, reason } => {
                Self::InvalidParameter { name, value, reason }
            }
            ChainError::Xml(m) => Self::Xml(m),
            ChainError::Mjcf { element, reason } => Self::Mjcf { element, reason },
            ChainError::Estimation(m) => Self::Estimation(m),
            // `ChainError` is non-exhaustive: a future kind is reported by its text.
            other => Self::Mjcf { element: "chain".into(), reason: other.to_string() },
        }
    }
}

/// A parameter refused by a shared check (`flexhub_check`: the spin
/// profile, the spin-up clock) is [`RapierChainError::InvalidParameter`].
impl From<flexhub_beam::ParamError> for RapierChainError {
    fn from(e: flexhub_beam::ParamError) -> Self {
        use flexhub_beam::Reason;
        let reason = match e.reason {
            Reason::NotANumber => "must be a number",
            Reason::NotFinite => "must be finite",
            Reason::Negative => "must not be negative",
            Reason::NotPositive => "must be positive",
            Reason::Rule(rule) => rule,
            // `Reason` is non-exhaustive; a range or a future rule.
            _ => "out of its domain",
        };
        Self::InvalidParameter { name: e.name, value: e.value, reason }
    }
}
