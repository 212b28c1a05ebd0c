//! The problem statement: bending plane and the three nondimensional groups.

use crate::{ExactError, ParamError};

/// Largest rotation parameter `eta` the solver validates.
pub const MAX_ETA: f64 = 1000.0;
/// Largest hub-radius ratio `alpha = R/l` the solver validates.
pub const MAX_ALPHA: f64 = 10.0;
/// Largest tip-mass ratio `mu = M/(rhoA l)` the solver validates.
pub const MAX_MU: f64 = 100.0;
/// Largest mode number the solver validates.
pub const MAX_MODES: usize = 10;

/// Bending plane of the cantilever relative to the plane of rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Plane {
    /// Chordwise bending in the plane of rotation: has the centrifugal
    /// softening terms `-rhoA Omega^2 u` (seed eq. 8) and `M Omega^2 u(l)`
    /// (seed eq. 9d).
    InPlane,
    /// Flapwise bending out of the plane of rotation: no softening terms.
    OutOfPlane,
}

impl Plane {
    /// Maps the eigenvalue `s` of the shared problem to `omega` in this plane.
    ///
    /// In-plane `s = eta^2 + omega^2`, out-of-plane `s = omega^2`.
    #[must_use]
    pub fn omega_from_s(self, s: f64, eta: f64) -> f64 {
        match self {
            Plane::InPlane => (s - eta * eta).max(0.0).sqrt(),
            Plane::OutOfPlane => s.sqrt(),
        }
    }

    /// Inverse of [`Plane::omega_from_s`].
    #[must_use]
    pub fn s_from_omega(self, omega: f64, eta: f64) -> f64 {
        match self {
            Plane::InPlane => omega * omega + eta * eta,
            Plane::OutOfPlane => omega * omega,
        }
    }
}

flexhub_check::from_words! {
    Plane, "plane":
    ["in", "inplane", "in-plane"] => Plane::InPlane,
    ["out", "outofplane", "out-of-plane"] => Plane::OutOfPlane,
}

/// A validated instance of the seed model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    /// Bending plane.
    pub plane: Plane,
    /// Rotation parameter `eta = Omega sqrt(rhoA l^4 / EI)` [-].
    pub eta: f64,
    /// Hub radius over beam length `alpha = R/l` [-].
    pub alpha: f64,
    /// Tip mass over beam mass `mu = M/(rhoA l)` [-].
    pub mu: f64,
}

/// Seed model parameters: finite, not negative, and at most `max`
/// (the validated range of the solver).
pub(crate) fn check(name: &'static str, value: f64, max: f64) -> Result<(), ExactError> {
    if flexhub_check::non_negative(name, value)? > max {
        let rule = match name {
            "eta" => "is outside the validated range 0..=1000 of the exact solver",
            "alpha" => "is outside the validated range 0..=10 of the exact solver",
            "mu" => "is outside the validated range 0..=100 of the exact solver",
            _ => "is outside the validated range of the exact solver",
        };
        return Err(ParamError::rule(name, value, rule).into());
    }
    Ok(())
}

impl Problem {
    /// Validates `eta` in `[0, 1000]`, `alpha` in `[0, 10]`, `mu` in `[0, 100]`.
    ///
    /// # Errors
    /// [`ExactError::InvalidParameter`] naming the first bad parameter.
    pub fn new(plane: Plane, eta: f64, alpha: f64, mu: f64) -> Result<Self, ExactError> {
        let problem = Self { plane, eta, alpha, mu };
        problem.validate()?;
        Ok(problem)
    }

    /// The checks of [`Problem::new`] on an existing value (the fields are
    /// public, so a problem may be built by hand; every solver entry point
    /// calls this first).
    ///
    /// # Errors
    /// [`ExactError::InvalidParameter`] naming the first bad parameter.
    pub fn validate(&self) -> Result<(), ExactError> {
        check("eta", self.eta, MAX_ETA)?;
        check("alpha", self.alpha, MAX_ALPHA)?;
        check("mu", self.mu, MAX_MU)
    }

    /// The same problem in the other bending plane.
    #[must_use]
    pub fn with_plane(self, plane: Plane) -> Self {
        Self { plane, ..self }
    }

    /// Centrifugal tension profile `g(xi)`, seed eq. (6) made nondimensional.
    #[must_use]
    pub fn g(&self, xi: f64) -> f64 {
        self.alpha * (1.0 - xi) + 0.5 * (1.0 - xi * xi) + self.mu * (1.0 + self.alpha)
    }

    /// `eps = alpha + 1/2 + mu (1 + alpha) = g(0)`, the seed's constant in eq. (22).
    #[must_use]
    pub fn epsilon(&self) -> f64 {
        self.alpha + 0.5 + self.mu * (1.0 + self.alpha)
    }

    /// Width `1 / (eta sqrt(g(0)))` of the boundary layer the centrifugal
    /// tension makes in the modes at the clamp (where `phi''` decays like
    /// `exp(-xi / width)`); the layer at the free end, under a tension
    /// `eta^2 g(1) <= eta^2 g(0)`, is no thinner. Infinite at `eta = 0`.
    #[must_use]
    pub fn layer_width(&self) -> f64 {
        1.0 / (self.eta * self.epsilon().sqrt())
    }

    /// Eigenvalue `s` of the shared problem for a frequency in this plane.
    #[must_use]
    pub fn s_from_omega(&self, omega: f64) -> f64 {
        self.plane.s_from_omega(omega, self.eta)
    }

    /// Frequency in this plane for an eigenvalue `s`.
    #[must_use]
    pub fn omega_from_s(&self, s: f64) -> f64 {
        self.plane.omega_from_s(s, self.eta)
    }
}

/// Checks a 1-based mode number against [`MAX_MODES`].
pub(crate) fn check_mode(mode: usize) -> Result<(), ExactError> {
    if mode == 0 || mode > MAX_MODES {
        Err(ExactError::InvalidMode { mode, max: MAX_MODES })
    } else {
        Ok(())
    }
}
