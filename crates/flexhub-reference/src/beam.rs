//! [`ReferenceBeam`]: the physical beam (the workspace's one
//! [`BeamParameters`]), its mesh and its axial stiffness, checked once.

use crate::ReferenceError;
use flexhub_beam::BeamParameters;
use flexhub_check::{all_finite, in_range, ParamError};

/// Elements of the mesh unless asked otherwise.
pub const DEFAULT_ELEMENTS: usize = 16;

/// Most elements a mesh may have (the band solver is O(elements); the
/// modal eigen-analysis is dense, O(elements^3)).
pub const MAX_ELEMENTS: usize = 256;

/// Default `K = EA l^2 / EI`: the inextensible limit to about `1e-7`
/// relative (the axial strain under the Kane beam's centrifugal load at
/// `Omega = 6 rad/s` is `1.5e-6` at this `K`; its effect on the
/// frequencies falls like `1 / K`, measured in `tests/modal_vs_exact.rs`
/// and `tests/axial_shift.rs`: in-plane at eta = 10 it is
/// `-9.8e-4 / (K / 1e5)` relative).
pub const DEFAULT_EA_RATIO: f64 = 1e7;

/// Default `GJ / max(EI_flap, EI_edge)` of a beam with two bending
/// stiffnesses (theory T3b): the torsional stiffness that holds the
/// section's twist near zero. Its effect falls like `1 / ratio`
/// (measured in `tests/anisotropic.rs`).
pub const DEFAULT_GJ_RATIO: f64 = 1e4;

/// Smallest and largest `GJ / max(EI)` accepted.
pub const GJ_RATIO_RANGE: (f64, f64) = (1e-2, 1e8);

/// Smallest and largest `K = EA l^2 / EI` accepted.
pub const EA_RATIO_RANGE: (f64, f64) = (1e2, 1e12);

/// Largest `K N^2` accepted (`N` elements): the stiffest axial modes over
/// the softest bending ones scale like `K N^2`, and round-off in `f64`
/// (`2.2e-16 K N^2`) must stay below `1e-3`. Measured: the in-plane
/// eigen-analysis at eta = 10 fails (a spurious `omega = 0`) at
/// `K N^2 = 4e13` and `1e14` and is right at `1e13` and below.
pub const MAX_EA_RATIO_TIMES_ELEMENTS_SQUARED: f64 = 4.5e12;

/// The geometrically exact beam: a [`BeamParameters`] (length, `rhoA`,
/// `EI`, tip mass, hub radius), a mesh of `elements` ANCF cable elements,
/// the axial stiffness as `ea_ratio = EA l^2 / EI`, and gravity.
///
/// ```
/// use flexhub_beam::Scene;
/// use flexhub_reference::ReferenceBeam;
///
/// let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))?;
/// let beam = ReferenceBeam::new(scene.beam).elements(4);
/// let rows = beam.spinup(&scene.profile(), 1e-3, 0.5)?;
/// assert_eq!(rows.len(), 51);
/// // Spinning up from rest, the tip lags behind the hub.
/// assert!(rows[50].tip_inplane < 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceBeam {
    /// The physical beam: `ei` bends it in the plane of rotation (edge),
    /// `ei_out` out of it (flap); when they differ it bends on a section
    /// frame (theory T3b).
    pub beam: BeamParameters,
    /// Number of equal elements.
    pub elements: usize,
    /// `K = EA l^2 / EI` \[-\].
    pub ea_ratio: f64,
    /// Acceleration of gravity in the inertial (hub) frame, whose `z` axis
    /// is the spin axis \[m/s^2\].
    pub gravity: [f64; 3],
    /// `GJ / max(EI_flap, EI_edge)` when `ei != ei_out` (theory T3b; unused
    /// by an isotropic beam, which has no twist to hold).
    pub gj_ratio: f64,
}

impl ReferenceBeam {
    /// The beam with [`DEFAULT_ELEMENTS`], [`DEFAULT_EA_RATIO`] and no gravity.
    #[must_use]
    pub fn new(beam: BeamParameters) -> Self {
        Self {
            beam,
            elements: DEFAULT_ELEMENTS,
            ea_ratio: DEFAULT_EA_RATIO,
            gravity: [0.0; 3],
            gj_ratio: DEFAULT_GJ_RATIO,
        }
    }

    flexhub_check::setters! {
        /// Sets the number of elements.
        #[must_use]
        elements: usize => elements;
        /// Sets `K = EA l^2 / EI`.
        #[must_use]
        ea_ratio: f64 => ea_ratio;
        /// Sets gravity \[m/s^2\] in the inertial frame.
        #[must_use]
        gravity: [f64; 3] => gravity;
        /// Sets `GJ / max(EI_flap, EI_edge)` (theory T3b).
        #[must_use]
        gj_ratio: f64 => gj_ratio;
    }

    /// Axial stiffness `EA = K EI / l^2` \[N\].
    #[must_use]
    pub fn ea(&self) -> f64 {
        self.ea_ratio * self.beam.ei / (self.beam.length * self.beam.length)
    }

    /// Checks everything: the beam ([`BeamParameters::validate`]),
    /// `1 <= elements <=` [`MAX_ELEMENTS`], `ea_ratio` in
    /// [`EA_RATIO_RANGE`], `gj_ratio` in [`GJ_RATIO_RANGE`], finite gravity.
    ///
    /// # Errors
    /// [`ReferenceError::InvalidParameter`] or [`ReferenceError::InvalidCount`].
    pub fn validate(&self) -> Result<(), ReferenceError> {
        self.beam.validate()?;
        if self.elements == 0 || self.elements > MAX_ELEMENTS {
            return Err(ReferenceError::InvalidCount {
                name: "elements",
                value: self.elements,
                reason: "must be between 1 and 256",
            });
        }
        in_range("ea_ratio", self.ea_ratio, EA_RATIO_RANGE.0, EA_RATIO_RANGE.1)?;
        in_range("gj_ratio", self.gj_ratio, GJ_RATIO_RANGE.0, GJ_RATIO_RANGE.1)?;
        let n = self.elements as f64;
        if self.ea_ratio * n * n > MAX_EA_RATIO_TIMES_ELEMENTS_SQUARED {
            return Err(ParamError::rule(
                "ea_ratio",
                self.ea_ratio,
                "times elements^2 must be at most 4.5e12 (past it round-off swamps the bending modes)",
            )
            .into());
        }
        all_finite("gravity", &self.gravity)?;
        Ok(())
    }
}
