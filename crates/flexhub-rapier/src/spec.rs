//! The chain's parameters and their validation.

use crate::RapierError;
pub use flexhub_exact::Plane;

/// Where the joint springs sit along the beam (see the crate docs for the
/// derivation; both schemes converge as `1/N^2`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Discretisation {
    /// `N` equal links of length `h = l/N`; hinges at the link ends
    /// `x_j = j h` (`j = 0..N`), the root hinge on the hub rim. Each hinge
    /// carries the bending stiffness of its tributary length: `EI/h` between
    /// links, `2 EI/h` at the root (tributary length `h/2`, the clamp side
    /// being rigid).
    #[default]
    RootSpring,
    /// Hinges at the mid-points `x_j = (j + 1/2) h` of `N` cells, all of
    /// stiffness `EI/h`: a rigid stub of length `h/2` welded to the hub,
    /// `N - 1` links of length `h` and a free half link of length `h/2`
    /// at the tip (the "half-length first segment" scheme).
    MidPoint,
}

/// A rotating cantilever discretised into rigid links (nondimensional:
/// `l = 1`, `rhoA = 1`, `EI = 1`, so `Omega = eta` and times are `tau`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct ChainSpec {
    /// Number of hinged links `N >= 1`.
    pub links: usize,
    /// Bending plane: in-plane (hinges parallel to the spin axis) or
    /// out-of-plane (hinges perpendicular to spin axis and beam).
    pub plane: Plane,
    /// Nondimensional spin rate `eta = Omega sqrt(rhoA l^4 / EI)`, `>= 0`.
    pub eta: f64,
    /// Hub radius over beam length `alpha = R/l`, `>= 0`.
    pub alpha: f64,
    /// Tip mass over beam mass `mu = M/(rhoA l)`, `>= 0`.
    pub mu: f64,
    /// Spring placement scheme.
    pub discretisation: Discretisation,
}

impl ChainSpec {
    /// A validated spec with the default discretisation.
    ///
    /// # Errors
    /// [`RapierError::InvalidParameter`] for `links == 0` or more than
    /// [`MAX_LINKS`], or a non-finite, negative or absurd (above
    /// [`MAX_RATIO`]) `eta`, `alpha`, `mu`.
    pub fn new(links: usize, plane: Plane, eta: f64, alpha: f64, mu: f64) -> Result<Self, RapierError> {
        let spec = Self { links, plane, eta, alpha, mu, discretisation: Discretisation::default() };
        spec.validate()?;
        Ok(spec)
    }

    /// The same spec with another discretisation.
    #[must_use]
    pub fn with_discretisation(mut self, discretisation: Discretisation) -> Self {
        self.discretisation = discretisation;
        self
    }

    /// Checks every field (public fields may have been edited after `new`).
    ///
    /// # Errors
    /// See [`ChainSpec::new`].
    pub fn validate(&self) -> Result<(), RapierError> {
        if self.links == 0 {
            return Err(RapierError::InvalidParameter {
                name: "links",
                value: 0.0,
                reason: "a chain needs at least one link",
            });
        }
        if self.links > MAX_LINKS {
            return Err(RapierError::InvalidParameter {
                name: "links",
                value: self.links as f64,
                reason: "more links than the supported maximum (2000)",
            });
        }
        if self.discretisation == Discretisation::MidPoint && self.links < 2 {
            return Err(RapierError::InvalidParameter {
                name: "links",
                value: self.links as f64,
                reason: "the mid-point scheme needs at least two hinges",
            });
        }
        for (name, value) in [("eta", self.eta), ("alpha", self.alpha), ("mu", self.mu)] {
            non_negative(name, value)?;
            if value > MAX_RATIO {
                return Err(RapierError::InvalidParameter {
                    name,
                    value,
                    reason: "absurdly large (more than 1e6): the f32 chain cannot represent it",
                });
            }
        }
        Ok(())
    }
}

/// Largest `eta`, `alpha` and `mu` of a [`ChainSpec`] \[-\]: far past any
/// rotor (the exact solver validates 1000, 10 and 100), and small enough
/// that rapier's `f32` positions, masses and rates, and their squares, stay
/// finite.
pub const MAX_RATIO: f64 = 1e6;

/// Largest supported number of links.
pub const MAX_LINKS: usize = 2000;

/// `Ok` for a finite value `>= 0`.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), RapierError> {
    if !value.is_finite() {
        return Err(RapierError::InvalidParameter { name, value, reason: "must be finite" });
    }
    if value < 0.0 {
        return Err(RapierError::InvalidParameter { name, value, reason: "must be >= 0" });
    }
    Ok(())
}

/// `Ok` for a finite value `> 0`.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), RapierError> {
    non_negative(name, value)?;
    if value == 0.0 {
        return Err(RapierError::InvalidParameter { name, value, reason: "must be > 0" });
    }
    Ok(())
}
