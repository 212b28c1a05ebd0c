//! Settings of the penalty contact.

use crate::flex_body::FlexBodyError;
use flexhub_beam::ParamError;

/// Settings of the penalty contact (module docs, C1-C2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct FlexContactSettings {
    /// Penalty stiffness per contact \[N/m\]; `None` (default): from the
    /// effective mass, `kappa^2 m_eff / (dt^2 N)` (C2).
    pub stiffness: Option<f64>,
    /// `kappa = omega_c dt` of the automatic stiffness, in `(0, 2)` (default 1).
    pub frequency_ratio: f64,
    /// Damping as a fraction `zeta` of the contact's critical damping, `>= 0` (default 0.3).
    pub damping_ratio: f64,
}

impl Default for FlexContactSettings {
    fn default() -> Self {
        Self { stiffness: None, frequency_ratio: 1.0, damping_ratio: 0.3 }
    }
}

impl FlexContactSettings {
    /// A fixed penalty stiffness \[N/m\] per contact.
    #[must_use]
    pub fn with_stiffness(mut self, k: f64) -> Self {
        self.stiffness = Some(k);
        self
    }
    flexhub_check::setters! {
        /// The frequency ratio `kappa` of the automatic stiffness.
        #[must_use]
        with_frequency_ratio: f64 => frequency_ratio;
        /// The damping ratio `zeta`.
        #[must_use]
        with_damping_ratio: f64 => damping_ratio;
    }

    pub(super) fn validate(&self) -> Result<(), FlexBodyError> {
        if let Some(k) = self.stiffness {
            flexhub_check::positive("stiffness", k)?;
        }
        let kappa = self.frequency_ratio;
        if !(kappa > 0.0 && kappa < 2.0) {
            return Err(FlexBodyError::InvalidParameter(ParamError::rule(
                "frequency_ratio",
                kappa,
                "must be in (0, 2) (symplectic Euler is unstable at 2)",
            )));
        }
        flexhub_check::non_negative("damping_ratio", self.damping_ratio)?;
        Ok(())
    }
}
