//! The chain description and its validation.

use crate::ChainError;
use flexhub_check::{check_all, positive, ParamError, Rule};
use flexhub_exact::{Section as SectionTable, SectionBeam};
use std::sync::Arc;

/// The rule broken by a derived mass, inertia, spring or time step that is
/// not a finite positive number.
pub(crate) const DERIVED_OVERFLOW: &str =
    "derived value overflows or underflows f64 (a parameter of absurd magnitude)";
pub use flexhub_exact::Plane;

/// Where the joint springs sit along the beam (see the crate docs for the
/// derivation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum Discretisation {
    /// `N` equal links of length `h = l/N`; hinges at the link ends
    /// `x_j = j h` (`j = 0..N`), the root hinge on the hub rim. Each hinge
    /// carries the bending stiffness of its tributary length: `EI/h` between
    /// links, `2 EI/h` at the root (tributary length `h/2`, the clamp side
    /// being rigid). Converges as `1/N^2`, from below.
    #[default]
    RootSpring,
    /// Hinges at the mid-points `x_j = (j + 1/2) h` of `N` cells, all of
    /// stiffness `EI/h`: a rigid stub of length `h/2` welded to the hub,
    /// `N - 1` links of length `h` and a free half link of length `h/2`
    /// at the tip (the "half-length first segment" scheme). Converges as
    /// `1/N^2` with about half the error of [`Discretisation::RootSpring`]
    /// and the opposite sign.
    CellMidpoint,
    /// `N` equal links like [`Discretisation::RootSpring`] but every hinge,
    /// the root one included, `EI/h`: the root is under-stiffened by a
    /// factor 2 on a length `h/2`, so it converges only as `1/N`; kept to
    /// show the difference.
    UniformSprings,
}

impl Discretisation {
    /// The scheme's name as written in generated files and reports.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Discretisation::RootSpring => "root-spring",
            Discretisation::CellMidpoint => "cell-midpoint",
            Discretisation::UniformSprings => "uniform-springs",
        }
    }
}

/// How a link's rotary inertia is modelled (its mass `rhoA h` sits at the
/// link's centre either way).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Section {
    /// A solid circular cylinder of radius `radius` \[m\]:
    /// `I_axis = m r^2 / 2`, `I_transverse = m (3 r^2 + h^2) / 12`. The
    /// `r^2` parts are a true (tiny) rotary inertia, nondimensionally
    /// `(r/l)^2 / 4 = 2.5e-7` at the default `r = 1e-3 l`.
    Cylinder {
        /// Section radius `r` \[m\].
        radius: f64,
    },
    /// A line of mass: `I_transverse = m h^2 / 12`, and about its own axis
    /// [`AXIAL_INERTIA_FRACTION`] of that (a line has none; an engine
    /// wants a positive definite tensor, and the axial moment only enters
    /// through gyroscopic products in out-of-plane motion, as `1e-4` of a
    /// term that is itself `O(h^2)`). The rapier chains of the report use it.
    Line,
}

/// Fraction of a link's transverse moment `m h^2/12` given to its inertia
/// about its own long axis under [`Section::Line`].
pub const AXIAL_INERTIA_FRACTION: f64 = 1e-4;

/// Largest supported number of links (an engine may allow fewer: MuJoCo
/// 2.2.2 nests at most 95).
pub const MAX_LINKS: usize = 2000;

/// A beam on a hub, discretised as a chain of rigid links; physical SI
/// units (the nondimensional chain has `l = rhoA = EI = 1`, so times are
/// the seed's `tau` and a spin rate is `eta`).
///
/// A beam whose section varies along the span carries its
/// [`flexhub_exact::Section`] table in [`ChainSpec::table`]
/// ([`ChainSpec::from_section_beam`]); `rho_a` and `ei` are then the
/// table's root values (the scales of [`flexhub_exact::SectionProblem`])
/// and every link gets its own mass, inertia and spring from the table
/// ([`ChainSpec::segments`]).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ChainSpec {
    /// Bending plane: in-plane (hinges parallel to the spin axis `z`) or
    /// out-of-plane (hinges along `y`, perpendicular to spin axis and beam).
    pub plane: Plane,
    /// Number of cells `N`, `1..=MAX_LINKS` (`2..` for
    /// [`Discretisation::CellMidpoint`]).
    pub links: usize,
    /// Beam length `l` \[m\].
    pub length: f64,
    /// Mass per length `rhoA` \[kg/m\] (with a [`ChainSpec::table`]: its
    /// root value).
    pub rho_a: f64,
    /// Bending stiffness `EI` \[N m^2\] (with a [`ChainSpec::table`]: its
    /// root value in the chain's plane).
    pub ei: f64,
    /// Hub radius `R` \[m\].
    pub hub_radius: f64,
    /// Tip mass `M` \[kg\].
    pub tip_mass: f64,
    /// Rotary-inertia model of the links.
    pub section: Section,
    /// Spring placement.
    pub discretisation: Discretisation,
    /// The section table of a non-uniform beam (stations as fractions of
    /// `length`; the column of `plane` for the springs), or `None` for the
    /// uniform beam of `rho_a`, `ei`.
    pub table: Option<Arc<SectionTable>>,
}

impl ChainSpec {
    /// Nondimensional chain: `l = rhoA = EI = 1`, hub radius `alpha`, tip
    /// mass `mu`.
    ///
    /// # Errors
    /// See [`ChainSpec::validate`].
    pub fn nondimensional(plane: Plane, links: usize, alpha: f64, mu: f64) -> Result<Self, ChainError> {
        Self::physical(plane, links, 1.0, 1.0, 1.0, alpha, mu)
    }

    /// Physical chain of length `length` \[m\], `rho_a` \[kg/m\], `ei`
    /// \[N m^2\], hub radius \[m\], tip mass \[kg\]; the default
    /// discretisation ([`Discretisation::RootSpring`]) and section (a
    /// cylinder of radius `1e-3 l`).
    ///
    /// # Errors
    /// See [`ChainSpec::validate`].
    pub fn physical(
        plane: Plane,
        links: usize,
        length: f64,
        rho_a: f64,
        ei: f64,
        hub_radius: f64,
        tip_mass: f64,
    ) -> Result<Self, ChainError> {
        let spec = Self {
            plane,
            links,
            length,
            rho_a,
            ei,
            hub_radius,
            tip_mass,
            section: Section::Cylinder { radius: 1e-3 * length },
            discretisation: Discretisation::RootSpring,
            table: None,
        };
        spec.validate()?;
        Ok(spec)
    }

    /// The Kane, Ryan & Banerjee (1987) spin-up beam: `l = 10 m`,
    /// `rhoA = 1.2 kg/m`, `EI = 14000 N m^2`, hub radius 0, no tip mass,
    /// in-plane.
    ///
    /// # Errors
    /// See [`ChainSpec::validate`].
    pub fn kane(links: usize) -> Result<Self, ChainError> {
        Self::physical(Plane::InPlane, links, 10.0, 1.2, 14_000.0, 0.0, 0.0)
    }

    /// The chain of `links` links of a beam with a section table, bending
    /// in `plane`: `rho_a`, `ei` are the table's root values, and a table
    /// that is uniform gives exactly the uniform chain ([`ChainSpec::table`]
    /// is then `None`, so its segments and MJCF are byte for byte those of
    /// [`ChainSpec::physical`]).
    ///
    /// ```
    /// use flexhub_chain::{ChainSpec, Plane};
    /// use flexhub_exact::{Section, SectionBeam};
    /// let taper = Section::new(vec![0.0, 1.0], vec![2.0, 1.0], vec![8.0, 1.0], vec![8.0, 1.0])?;
    /// let beam = SectionBeam::new(taper, 1.0, 0.0, 0.0)?;
    /// let spec = ChainSpec::from_section_beam(Plane::InPlane, 10, &beam)?;
    /// let m: Vec<f64> = spec.segments().iter().map(|s| s.inertial.mass).collect();
    /// assert!((m.iter().sum::<f64>() - 1.5).abs() < 1e-14 && m[0] > m[9]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// See [`ChainSpec::validate`].
    pub fn from_section_beam(plane: Plane, links: usize, beam: &SectionBeam) -> Result<Self, ChainError> {
        let table = beam.section();
        let mut spec = Self::physical(
            plane,
            links,
            beam.length(),
            table.mass()[0],
            table.stiffness(plane)[0],
            beam.hub_radius(),
            beam.tip_mass(),
        )?;
        if !table.is_uniform() {
            spec.table = Some(Arc::new(table.clone()));
            spec.validate()?;
        }
        Ok(spec)
    }

    flexhub_check::setters! {
        /// The same chain with another discretisation.
        #[must_use]
        with_discretisation: Discretisation => discretisation;
        /// The same chain with another section.
        #[must_use]
        with_section: Section => section;
    }

    /// Cell length `h = l / N` \[m\].
    #[must_use]
    pub fn link_length(&self) -> f64 {
        self.length / self.links as f64
    }

    /// Time scale `sqrt(rhoA l^4 / EI)` \[s\]: physical time = `tau` times it.
    #[must_use]
    pub fn time_scale(&self) -> f64 {
        (self.rho_a * self.length.powi(4) / self.ei).sqrt()
    }

    /// Rigid beam's inertia about the spin axis,
    /// `J = rhoA ((R + l)^3 - R^3) / 3 + M (R + l)^2` \[kg m^2\].
    /// With a table, `int rhoA (R + x)^2 dx + M (R + l)^2`.
    #[must_use]
    pub fn axial_inertia(&self) -> f64 {
        let (r, l) = (self.hub_radius, self.length);
        let tip = self.tip_mass * (r + l).powi(2);
        match &self.table {
            None => self.rho_a * ((r + l).powi(3) - r.powi(3)) / 3.0 + tip,
            Some(t) => {
                let rod = crate::segments::moments(t, 0.0, 1.0, -r / l);
                rod[2] * l.powi(3) + tip
            }
        }
    }

    /// Mass of the beam without the tip mass, `int rhoA dx` \[kg\].
    #[must_use]
    pub fn beam_mass(&self) -> f64 {
        match &self.table {
            None => self.rho_a * self.length,
            Some(t) => crate::segments::moments(t, 0.0, 1.0, 0.0)[0] * self.length,
        }
    }

    /// Estimated highest chain frequency \[rad/s\]: the zig-zag mode of
    /// links turning alternately about their centres,
    /// `omega_max^2 = 4 (EI/h) / (rhoA h^3 / 12) = 48 EI / (rhoA h^4)`
    /// (with a table: the largest `EI / rhoA` of its stations).
    #[must_use]
    pub fn omega_max_estimate(&self) -> f64 {
        let h = self.link_length();
        match &self.table {
            None => (48.0 * self.ei / (self.rho_a * h.powi(4))).sqrt(),
            Some(t) => {
                let e = t.stiffness(self.plane).iter().zip(t.mass());
                let ratio = e.map(|(e, m)| e / m).fold(0.0, f64::max);
                (48.0 * ratio / h.powi(4)).sqrt()
            }
        }
    }

    /// Hinge axis in the hub frame (spin about `z`, beam along `x`).
    #[must_use]
    pub fn hinge_axis(&self) -> [f64; 3] {
        match self.plane {
            Plane::InPlane => [0.0, 0.0, 1.0],
            Plane::OutOfPlane => [0.0, 1.0, 0.0],
        }
    }

    /// Checks every field (public fields may have been edited after
    /// construction).
    ///
    /// # Errors
    /// [`ChainError::InvalidParameter`] for `links` outside
    /// `1..=`[`MAX_LINKS`] (or below 2 for the cell-midpoint scheme), a
    /// non-finite or non-positive length, `rhoA`, `EI` or section radius, a
    /// negative or non-finite hub radius or tip mass, or values whose
    /// derived masses, inertias or springs overflow or underflow `f64` (the
    /// error names the derived quantity).
    pub fn validate(&self) -> Result<(), ChainError> {
        if self.links == 0 {
            return Err(ParamError::rule("links", 0.0, "a chain needs at least one link").into());
        }
        if self.links > MAX_LINKS {
            return Err(ParamError::rule(
                "links",
                self.links as f64,
                "more links than the supported maximum (2000)",
            )
            .into());
        }
        if self.discretisation == Discretisation::CellMidpoint && self.links < 2 {
            return Err(ParamError::rule(
                "links",
                self.links as f64,
                "the cell-midpoint scheme needs at least two hinges",
            )
            .into());
        }
        check_all(&[
            ("length", self.length, Rule::Positive),
            ("rho_a", self.rho_a, Rule::Positive),
            ("ei", self.ei, Rule::Positive),
            ("hub_radius", self.hub_radius, Rule::NonNegative),
            ("tip_mass", self.tip_mass, Rule::NonNegative),
        ])?;
        if let Section::Cylinder { radius } = self.section {
            positive("section_radius", radius)?;
        }
        // Every number a model holds must be finite: absurd magnitudes
        // overflow the derived masses, inertias and springs.
        let h = self.link_length();
        let m = self.rho_a * h;
        let derived = [
            ("link mass rho_a l / N", m),
            ("beam mass rho_a l", self.rho_a * self.length),
            ("link inertia", self.section_inertia(h)[1]),
            ("axial inertia J", self.axial_inertia()),
            ("joint stiffness EI N / l", 2.0 * self.ei / h),
            ("omega_max", self.omega_max_estimate()),
        ];
        for (name, v) in derived {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError::rule(name, v, DERIVED_OVERFLOW).into());
            }
        }
        if self.table.is_some() {
            for seg in self.segments() {
                let m = seg.inertial;
                let values = [m.mass, m.diaginertia[0], m.diaginertia[1], seg.stiffness.unwrap_or(1.0)];
                if let Some(&v) = values.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
                    return Err(ParamError::rule(
                        "link mass, inertia or spring from the table",
                        v,
                        DERIVED_OVERFLOW,
                    )
                    .into());
                }
            }
        }
        Ok(())
    }

    /// Principal moments `[axial, transverse, transverse]` \[kg m^2\] of a
    /// link of length `len` (mass `rhoA len`) about its centre.
    #[must_use]
    pub fn section_inertia(&self, len: f64) -> [f64; 3] {
        let m = self.rho_a * len;
        match self.section {
            Section::Cylinder { radius: r } => {
                let t = m * (3.0 * r * r + len * len) / 12.0;
                [m * r * r / 2.0, t, t]
            }
            Section::Line => {
                let t = m * len * len / 12.0;
                [AXIAL_INERTIA_FRACTION * t, t, t]
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_input() {
        let bad = [
            ChainSpec::nondimensional(Plane::InPlane, 0, 0.0, 0.0),
            ChainSpec::nondimensional(Plane::InPlane, MAX_LINKS + 1, 0.0, 0.0),
            ChainSpec::nondimensional(Plane::InPlane, 10, f64::NAN, 0.0),
            ChainSpec::nondimensional(Plane::InPlane, 10, -1.0, 0.0),
            ChainSpec::nondimensional(Plane::InPlane, 10, 0.0, -0.1),
            ChainSpec::nondimensional(Plane::InPlane, 10, 0.0, f64::INFINITY),
            ChainSpec::physical(Plane::InPlane, 10, -1.0, 1.0, 1.0, 0.0, 0.0),
            ChainSpec::physical(Plane::InPlane, 10, 1.0, 0.0, 1.0, 0.0, 0.0),
            ChainSpec::physical(Plane::InPlane, 10, 1.0, 1.0, f64::NAN, 0.0, 0.0),
        ];
        for b in bad {
            assert!(b.is_err(), "{b:?}");
        }
        let one = ChainSpec::nondimensional(Plane::InPlane, 1, 0.0, 0.0).unwrap();
        assert!(one.with_discretisation(Discretisation::CellMidpoint).validate().is_err());
    }
}
