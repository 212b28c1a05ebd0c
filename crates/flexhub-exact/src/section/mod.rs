//! Beams whose section varies along the span: the section table
//! ([`Section`]), its readers (CSV, OpenFAST ElastoDyn), the physical beam
//! with its scene format ([`SectionBeam`]).

mod read;
mod scene;
mod table;

pub use read::elastodyn_adjustments;
pub use scene::{read_section_file, scene_notes, OTHER_COMMANDS_TABLES};
pub use table::Section;

use crate::nonuniform::{self, SectionProblem, SectionSpectrum};
use crate::{ExactError, Plane};

/// A cantilever with a section table, clamped to the rim of a hub and
/// carrying a tip mass: the physical data of a rotor blade or a robot link.
///
/// ```
/// use flexhub_exact::{Plane, Section, SectionBeam};
/// // A link tapering linearly from 2 kg/m, 800 N m^2 to 1 kg/m, 100 N m^2.
/// let section = Section::new(vec![0.0, 1.0], vec![2.0, 1.0], vec![800.0, 100.0], vec![800.0, 100.0])?;
/// let link = SectionBeam::new(section, 1.0, 0.1, 0.0)?;
/// let hz = link.frequencies_hz(Plane::OutOfPlane, 5.0, 3)?;
/// assert!(hz[0] > 0.0 && hz[0] < hz[1] && hz[1] < hz[2]);
/// # Ok::<(), flexhub_exact::ExactError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SectionBeam {
    section: Section,
    length: f64,
    hub_radius: f64,
    tip_mass: f64,
}

/// A finite, non-negative value (and, if `positive`, not zero).
fn check(name: &'static str, value: f64, positive: bool) -> Result<(), ExactError> {
    if positive {
        flexhub_check::positive(name, value)?;
    } else {
        flexhub_check::non_negative(name, value)?;
    }
    Ok(())
}

impl SectionBeam {
    /// A beam of flexible `length` \[m\] whose root is `hub_radius` \[m\]
    /// from the rotation axis, with a point mass `tip_mass` \[kg\] at its tip.
    ///
    /// # Errors
    /// [`ExactError::InvalidParameter`] for a length that is not positive,
    /// or a hub radius or tip mass that is negative or not finite.
    pub fn new(section: Section, length: f64, hub_radius: f64, tip_mass: f64) -> Result<Self, ExactError> {
        check("length", length, true)?;
        check("hub_radius", hub_radius, false)?;
        check("tip_mass", tip_mass, false)?;
        Ok(Self { section, length, hub_radius, tip_mass })
    }

    /// The section table.
    #[must_use]
    pub fn section(&self) -> &Section {
        &self.section
    }

    /// Flexible length \[m\].
    #[must_use]
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Distance of the root from the rotation axis \[m\].
    #[must_use]
    pub fn hub_radius(&self) -> f64 {
        self.hub_radius
    }

    /// Tip mass \[kg\].
    #[must_use]
    pub fn tip_mass(&self) -> f64 {
        self.tip_mass
    }

    /// Angular frequency of the nondimensional `omega = 1` in `plane`:
    /// `sqrt(EI_0 / (rhoA_0 l^4))` with the root's values \[rad/s\].
    #[must_use]
    pub fn frequency_scale(&self, plane: Plane) -> f64 {
        let (m0, e0) = (self.section.mass()[0], self.section.stiffness(plane)[0]);
        (e0 / (m0 * self.length.powi(4))).sqrt()
    }

    /// The nondimensional problem in `plane` at spin rate `spin` \[rad/s\]
    /// (see [`SectionProblem`] for the scaling).
    ///
    /// # Errors
    /// [`ExactError::InvalidParameter`] for a negative or non-finite spin
    /// rate, or groups outside the validated range.
    pub fn problem(&self, plane: Plane, spin: f64) -> Result<SectionProblem, ExactError> {
        check("spin", spin, false)?;
        self.problem_at_eta(plane, spin / self.frequency_scale(plane))
    }

    /// The nondimensional problem in `plane` at the nondimensional spin
    /// `eta` (root values, see [`SectionProblem`]).
    ///
    /// # Errors
    /// [`ExactError::InvalidParameter`] for groups outside the validated
    /// range.
    pub fn problem_at_eta(&self, plane: Plane, eta: f64) -> Result<SectionProblem, ExactError> {
        let m0 = self.section.mass()[0];
        let alpha = self.hub_radius / self.length;
        let mu = self.tip_mass / (m0 * self.length);
        SectionProblem::new(plane, eta, alpha, mu, &self.section)
    }

    /// The first `modes` natural frequencies in `plane` at spin rate
    /// `spin` \[rad/s\], in Hz.
    ///
    /// # Errors
    /// As [`SectionBeam::problem`] and [`nonuniform::frequencies`].
    pub fn frequencies_hz(&self, plane: Plane, spin: f64, modes: usize) -> Result<Vec<f64>, ExactError> {
        let spectrum = self.spectrum(plane, spin, modes)?;
        let scale = self.frequency_scale(plane) / std::f64::consts::TAU;
        Ok(spectrum.omega.iter().map(|w| w * scale).collect())
    }

    /// The nondimensional spectrum in `plane` at spin rate `spin` \[rad/s\].
    ///
    /// # Errors
    /// As [`SectionBeam::problem`] and [`nonuniform::frequencies`].
    pub fn spectrum(&self, plane: Plane, spin: f64, modes: usize) -> Result<SectionSpectrum, ExactError> {
        nonuniform::frequencies(&self.problem(plane, spin)?, modes)
    }
}
