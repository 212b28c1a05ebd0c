//! The CLI's word-valued options: one clap `ValueEnum` per option, each
//! converted to the library type it names.

use crate::cli::CliError;
use clap::ValueEnum;

/// `--plane`: the bending plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlaneArg {
    /// In the plane of rotation (chordwise).
    #[value(alias = "inplane", alias = "in-plane")]
    In,
    /// Out of the plane of rotation (flapwise).
    #[value(alias = "outofplane", alias = "out-of-plane")]
    Out,
}

impl From<PlaneArg> for flexhub_exact::Plane {
    fn from(p: PlaneArg) -> Self {
        match p {
            PlaneArg::In => Self::InPlane,
            PlaneArg::Out => Self::OutOfPlane,
        }
    }
}

/// `modal --model`: the modal beam model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// Conventional floating frame (diverges in-plane above the first frequency).
    Linear,
    /// With the geometric (centrifugal) stiffness.
    Stiffened,
    /// Stiffened plus the exact inextensible kinematics from the second
    /// order in the deflection on (linearised about the straight beam it is
    /// the Stiffened model: same frequencies).
    #[value(alias = "nonlinear")]
    SecondOrder,
    /// The geometrically exact reference beam (`--elements`, `--ea-ratio`),
    /// linearised about the steady spin.
    Reference,
}

impl ModelArg {
    /// The modal beam's model, `None` for the reference beam.
    pub fn beam_model(self) -> Option<flexhub_beam::Model> {
        match self {
            Self::Linear => Some(flexhub_beam::Model::Linear),
            Self::Stiffened => Some(flexhub_beam::Model::Stiffened),
            Self::SecondOrder => Some(flexhub_beam::Model::SecondOrder),
            Self::Reference => None,
        }
    }
}

/// `modal --basis`: the assumed modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BasisArg {
    /// Non-rotating cantilever modes.
    Static,
    /// Exact modes at `--design-eta`.
    Rotating,
    /// Static modes with their centrifugal static corrections (spin-agnostic).
    Enriched,
    /// Clamped polynomials of degree <= n + 1, with no built-in free-end condition: the
    /// basis for `second-order --ea-ratio`, whose stretched bending law has `v''(1) != 0`
    /// (the other bases converge only algebraically there).
    Polynomial,
}

impl BasisArg {
    /// The library's basis; a rotating one designed at `design_eta`, or at
    /// `default_eta` when none is given (`--design-eta` is refused with any
    /// other basis).
    ///
    /// # Errors
    /// [`CliError::Argument`] for `--design-eta` beside a basis that is not
    /// rotating, or above 1000 ([`flexhub_exact::MAX_ETA`]); a negative or NaN one
    /// is refused by the basis' construction.
    pub fn basis(self, design_eta: Option<f64>, default_eta: f64) -> Result<flexhub_beam::Basis, CliError> {
        use flexhub_beam::Basis;
        if self != Self::Rotating {
            crate::commands::only_with(
                "design-eta",
                design_eta.is_some(),
                "linear, stiffened or second-order and --basis rotating",
            )?;
        }
        if let Some(eta) = design_eta.filter(|&e| e > flexhub_exact::MAX_ETA) {
            return Err(CliError::Argument {
                name: "design-eta",
                reason: format!("{eta} is above 1000, the range of --eta and of the exact shapes"),
            });
        }
        Ok(match self {
            Self::Static => Basis::Static,
            Self::Rotating => Basis::Rotating { design_eta: design_eta.unwrap_or(default_eta) },
            Self::Enriched => Basis::Enriched,
            Self::Polynomial => Basis::Polynomial,
        })
    }
}

/// `chain --engine`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EngineArg {
    /// MuJoCo 2.2.2.
    Mujoco,
    /// rapier3d multibody chain.
    Rapier,
}

/// `chain --method`: how a chain's frequencies are measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// MuJoCo: eigenvalues of `mjd_transitionFD` about steady spin.
    #[value(alias = "linearize")]
    Linearise,
    /// Spectrum of a simulated free vibration.
    Fit,
}

/// `spinup --model`: which model runs the spin-up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SpinupModelArg {
    /// Modal beam, Linear model.
    Linear,
    /// Modal beam, Stiffened model.
    Stiffened,
    /// Modal beam, second-order model (foreshortening, its Coriolis force
    /// and inertia, the deflection-dependent axial load).
    #[value(alias = "nonlinear")]
    SecondOrder,
    /// MuJoCo 2.2 link chain (`--links`).
    #[value(alias = "mujoco-chain")]
    Mujoco,
    /// rapier multibody chain (`--links`).
    RapierChain,
    /// The Stiffened modal beam hooked onto a kinematic rapier hub.
    RapierHook,
    /// The geometrically exact reference beam (`--elements`, `--ea-ratio`).
    Reference,
}

/// `advise --quantity`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum QuantityArg {
    /// Natural frequencies.
    #[value(alias = "frequency")]
    Freq,
    /// Tip deflection.
    #[value(alias = "tip-deflection")]
    Tip,
}

impl From<QuantityArg> for flexhub_advisor::Quantity {
    fn from(q: QuantityArg) -> Self {
        match q {
            QuantityArg::Freq => Self::Frequency,
            QuantityArg::Tip => Self::TipDeflection,
        }
    }
}
