//! What the user asks: the quantity, its tolerance, and what may be used.

use crate::scene::AdviceScene;
use crate::AdviceError;
use flexhub_beam::{Plane, SceneError};
use flexhub_check::{finite, ParamError, Reason};

/// The quantity whose error the tolerance bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// Relative error of the first `modes` bending frequencies, in every
    /// plane of interest, at every spin in the scene's range, as the host
    /// will see them (modal truncation and the integrator's phase error).
    Frequency,
    /// Error of the tip deflection under the envelope's quasi-static loads
    /// (largest angular acceleration, gravity) at every spin in range,
    /// relative to the beam length, plus the integrator's phase error on
    /// the dynamic part (see [`crate::predict`]).
    TipDeflection,
}

flexhub_check::from_words! {
    Quantity, "quantity":
    ["freq", "frequency"] => Quantity::Frequency,
    ["tip", "tip-deflection"] => Quantity::TipDeflection,
}

/// Bending planes of interest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PlaneSet {
    /// In-plane (chordwise) only.
    InPlane,
    /// Out-of-plane (flapwise) only.
    OutOfPlane,
    /// Both (the default).
    #[default]
    Both,
}

impl PlaneSet {
    /// The planes, in-plane first.
    #[must_use]
    pub fn planes(self) -> &'static [Plane] {
        match self {
            PlaneSet::InPlane => &[Plane::InPlane],
            PlaneSet::OutOfPlane => &[Plane::OutOfPlane],
            PlaneSet::Both => &[Plane::InPlane, Plane::OutOfPlane],
        }
    }
}

impl std::str::FromStr for PlaneSet {
    type Err = String;
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        // One plane is spelled as a `Plane` is.
        match (text, text.parse::<Plane>()) {
            ("both", _) => Ok(PlaneSet::Both),
            (_, Ok(Plane::InPlane)) => Ok(PlaneSet::InPlane),
            (_, Ok(Plane::OutOfPlane)) => Ok(PlaneSet::OutOfPlane),
            (other, Err(_)) => Err(format!("unknown planes `{other}` (expected `in`, `out` or `both`)")),
        }
    }
}

/// Model families the advisor may choose from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Allowed {
    /// A rigid beam (no beam degree of freedom).
    pub rigid: bool,
    /// [`flexhub_beam::Model::Linear`] (static basis).
    pub linear: bool,
    /// [`flexhub_beam::Model::Stiffened`].
    pub stiffened: bool,
    /// May the Stiffened model use a [`flexhub_beam::Basis::Rotating`] basis.
    pub rotating_basis: bool,
    /// [`flexhub_beam::Model::SecondOrder`] (static and, if allowed,
    /// enriched basis; implicit-midpoint hosts only).
    pub second_order: bool,
    /// May the Stiffened and SecondOrder models use the
    /// [`flexhub_beam::Basis::Enriched`] basis.
    pub enriched_basis: bool,
}

impl Default for Allowed {
    fn default() -> Self {
        Self {
            rigid: true,
            linear: true,
            stiffened: true,
            rotating_basis: true,
            second_order: true,
            enriched_basis: true,
        }
    }
}

impl Allowed {
    /// Nothing allowed (the start of a `models = [...]` list).
    #[must_use]
    pub fn none() -> Self {
        Self {
            rigid: false,
            linear: false,
            stiffened: false,
            rotating_basis: false,
            second_order: false,
            enriched_basis: false,
        }
    }

    /// Is any model allowed at all.
    #[must_use]
    pub fn any_model(&self) -> bool {
        self.rigid || self.linear || self.stiffened || self.second_order
    }
}

/// Largest number of frequencies a request may ask to be accurate.
pub const MAX_MODES_OF_INTEREST: usize = 4;

/// An advice request.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct AdviceRequest {
    /// Relative tolerance in `(0, 1)`.
    pub tolerance: f64,
    /// Quantity of interest.
    pub quantity: Quantity,
    /// Number of frequencies that must meet the tolerance (`1..=4`, [`Quantity::Frequency`]).
    pub modes: usize,
    /// Bending planes of interest.
    pub planes: PlaneSet,
    /// Allowed model families.
    pub allowed: Allowed,
}

impl AdviceRequest {
    /// A request for `quantity` to `tolerance`, first frequency, both
    /// planes, every model allowed.
    #[must_use]
    pub fn new(quantity: Quantity, tolerance: f64) -> Self {
        Self { tolerance, quantity, modes: 1, planes: PlaneSet::Both, allowed: Allowed::default() }
    }

    /// Checks the request.
    ///
    /// # Errors
    /// [`AdviceError::InvalidParameter`] for a tolerance that is NaN, not
    /// in `(0, 1)`, or `modes` outside `1..=4`; [`AdviceError::Contradiction`]
    /// when no model is allowed.
    pub fn validate(&self) -> Result<(), AdviceError> {
        check_tolerance(self.tolerance)?;
        if self.modes == 0 || self.modes > MAX_MODES_OF_INTEREST {
            return Err(ParamError::rule("modes", self.modes as f64, "must be in 1..=4").into());
        }
        if !self.allowed.any_model() {
            return Err(AdviceError::Contradiction { message: "no model allowed".into() });
        }
        Ok(())
    }
}

/// A tolerance must be a number in `(0, 1)`.
pub(crate) fn check_tolerance(value: f64) -> Result<f64, ParamError> {
    if finite("tolerance", value)? <= 0.0 {
        return Err(ParamError { name: "tolerance", value, reason: Reason::NotPositive });
    }
    if value >= 1.0 {
        return Err(ParamError::rule("tolerance", value, "is relative and must be below 1"));
    }
    Ok(value)
}

impl AdviceScene {
    /// The request the scene's `[accuracy]` describes, with `tolerance` and
    /// `quantity` overriding it (the CLI's `--tolerance`, `--quantity`).
    ///
    /// # Errors
    /// [`AdviceError::Scene`] (field `accuracy.tolerance`) if neither the
    /// scene nor the override gives a tolerance; as [`AdviceRequest::validate`].
    pub fn request(
        &self,
        tolerance: Option<f64>,
        quantity: Option<Quantity>,
    ) -> Result<AdviceRequest, AdviceError> {
        let a = &self.accuracy;
        let missing = || {
            SceneError::field("accuracy.tolerance", "no tolerance: give [accuracy] tolerance or --tolerance")
        };
        let tolerance = tolerance.or(a.tolerance).ok_or_else(missing)?;
        let req = AdviceRequest {
            tolerance,
            quantity: quantity.or(a.quantity).unwrap_or(Quantity::Frequency),
            modes: a.modes,
            planes: a.planes,
            allowed: a.allowed,
        };
        req.validate()?;
        Ok(req)
    }
}
