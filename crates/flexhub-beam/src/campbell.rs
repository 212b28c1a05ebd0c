//! Campbell diagrams of a beam with a section table: the flap and edge
//! frequencies over a range of rotor speeds, exact or of a modal beam
//! ([`CampbellModel`]), the `nP` excitation lines (`n` times the rotor
//! speed) and their crossings: the data of `flexhub campbell` and of the
//! report's Campbell section (which draws them, `flexhub-comparisons`).
//!
//! ```
//! use flexhub_beam::campbell::{Campbell, CampbellModel, Solver};
//! let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
//! let blade = flexhub_beam::scene::section_of(&dir.join("nrel5mw_blade.toml"))?;
//! let exact = Solver::new(&blade, CampbellModel::Exact)?;
//! let diagram = Campbell::new(&exact, &[0.0, 6.0, 12.1], 2)?;
//! let flap1 = &diagram.curves[0]; // flap modes first, then edge
//! assert_eq!((flap1.plane, flap1.mode), ("flap", 1));
//! assert!(flap1.hz[2] > flap1.hz[0]); // stiffened by the spin
//! let crossings = diagram.crossings(&exact)?; // where a mode meets 1P..6P
//! assert!(crossings.iter().all(|c| c.rpm > 0.0 && c.rpm < 12.1));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A crossing of mode `k` with `nP` is a root of `g(rpm) = f_k(rpm) - n
//! rpm / 60` (`f` in Hz). It is bracketed by a sign change of `g` between
//! two consecutive speeds of the diagram and polished by Brent-Dekker
//! ([`flexhub_exact::roots::brent`]) on the same model to [`RPM_TOL`]: a
//! crossing between two speeds where `g` changes sign twice (a tangency)
//! is not seen, so the speed grid sets the resolution of the search, not
//! of its answers.

use crate::{BaseMotion, BeamError, FlexBeam, Model, SectionBuilder};
use flexhub_exact::{ExactError, Plane, SectionBeam};
use serde::Serialize;

/// The two bending planes and their names: `flap` = out of the plane of
/// rotation, `edge` = in it.
pub const PLANES: [(Plane, &str); 2] = [(Plane::OutOfPlane, "flap"), (Plane::InPlane, "edge")];

/// Highest excitation harmonic drawn and searched (`1P` to `6P`).
pub const HARMONICS: usize = 6;

/// Absolute tolerance of a crossing's rotor speed \[rpm\].
pub const RPM_TOL: f64 = 1e-9;

/// One frequency curve: plane name, mode, frequency \[Hz\] per speed.
#[derive(Debug, Clone)]
pub struct Curve {
    /// `flap` or `edge`.
    pub plane: &'static str,
    /// Mode number, from 1.
    pub mode: usize,
    /// Frequency at each speed of [`Campbell::rpm`] \[Hz\].
    pub hz: Vec<f64>,
}

/// A Campbell diagram.
#[derive(Debug, Clone)]
pub struct Campbell {
    /// Rotor speeds \[rpm\], ascending.
    pub rpm: Vec<f64>,
    /// Flap modes `1..=modes`, then edge modes.
    pub curves: Vec<Curve>,
}

/// Where a frequency meets a multiple of the rotor speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Crossing {
    /// `flap` or `edge`.
    pub plane: &'static str,
    /// Mode number.
    pub mode: usize,
    /// The harmonic `n` of `nP`.
    pub harmonic: usize,
    /// Rotor speed of the crossing \[rpm\].
    pub rpm: f64,
    /// Frequency there, `n rpm / 60` \[Hz\].
    pub freq_hz: f64,
}

/// Which model gives a diagram's frequencies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CampbellModel {
    /// The exact solver of the table (`flexhub-exact`).
    #[default]
    Exact,
    /// The modal beam of the table ([`SectionBuilder`]: the table's own
    /// static modes) with `n` modes, shared by the planes (each holds `n/2`
    /// when the table's planes differ, [`Solver::modes_held`]).
    Modal {
        /// [`Model::Linear`] or [`Model::Stiffened`].
        model: Model,
        /// Assumed modes (both planes).
        n: usize,
    },
}

/// The frequencies of one [`CampbellModel`] of a beam (a modal beam is built once).
#[derive(Debug)]
pub struct Solver<'a> {
    beam: &'a SectionBeam,
    modal: Option<FlexBeam>,
}

impl<'a> Solver<'a> {
    /// The solver of `model` for `beam`.
    ///
    /// # Errors
    /// What [`SectionBuilder::build`] refuses.
    pub fn new(beam: &'a SectionBeam, model: CampbellModel) -> Result<Self, BeamError> {
        let modal = match model {
            CampbellModel::Exact => None,
            CampbellModel::Modal { model, n } => {
                Some(SectionBuilder::new(beam).modes(n).model(model).build()?)
            }
        };
        Ok(Self { beam, modal })
    }

    /// The beam.
    #[must_use]
    pub fn beam(&self) -> &SectionBeam {
        self.beam
    }

    /// How many modes of `plane` the model is built to hold: every mode for
    /// the exact solver, [`FlexBeam::modes_held`] for a modal beam (half of
    /// `n` per plane when the table's planes differ).
    #[must_use]
    pub fn modes_held(&self, plane: Plane) -> usize {
        self.modal.as_ref().map_or(usize::MAX, |b| b.modes_held(plane))
    }

    /// The first `modes` frequencies in `plane` at the spin `omega` \[rad/s\],
    /// in Hz (rotating frame).
    ///
    /// # Errors
    /// The exact solver's error; for a modal beam, [`BeamError::InvalidCount`]
    /// for more modes than it has and [`BeamError::LinearDivergence`] where a
    /// mode has no frequency (the Linear model's in-plane divergence).
    pub fn hz(&self, plane: Plane, omega: f64, modes: usize) -> Result<Vec<f64>, BeamError> {
        let Some(beam) = &self.modal else { return Ok(self.beam.frequencies_hz(plane, omega, modes)?) };
        if modes > beam.modes() {
            return Err(BeamError::InvalidCount {
                name: "modes",
                value: modes,
                reason: "more than the basis has",
            });
        }
        let s = beam.plane_eigenvalues(plane, &BaseMotion::spin_z(omega, 0.0))?;
        s.into_iter()
            .take(modes)
            .map(|s| {
                if s >= 0.0 {
                    Ok(s.sqrt() / std::f64::consts::TAU)
                } else {
                    Err(BeamError::LinearDivergence { eigenvalue: s, time: 0.0 })
                }
            })
            .collect()
    }
}

fn spin(rpm: f64) -> Result<f64, ExactError> {
    Ok(flexhub_check::non_negative("rpm", rpm)? * std::f64::consts::TAU / 60.0)
}

fn plane_of(name: &str) -> Plane {
    PLANES.iter().find(|(_, n)| *n == name).map_or(Plane::InPlane, |(p, _)| *p)
}

impl Campbell {
    /// The first `modes` flap and edge frequencies of the solver's model
    /// at each of `rpm` (ascending, >= 0).
    ///
    /// # Errors
    /// A negative or non-finite speed, speeds not ascending, or the
    /// model's error ([`Solver::hz`]).
    pub fn new(solver: &Solver<'_>, rpm: &[f64], modes: usize) -> Result<Self, BeamError> {
        if let Some(w) = rpm.windows(2).find(|w| w[1] <= w[0]) {
            return Err(ExactError::from(flexhub_check::ParamError::rule(
                "rpm",
                w[1],
                "rotor speeds must ascend",
            ))
            .into());
        }
        let mut curves: Vec<Curve> = PLANES
            .iter()
            .flat_map(|&(_, plane)| (1..=modes).map(move |mode| Curve { plane, mode, hz: vec![] }))
            .collect();
        for &r in rpm {
            let omega = spin(r)?;
            for (p, &(plane, _)) in PLANES.iter().enumerate() {
                for (k, hz) in solver.hz(plane, omega, modes)?.into_iter().enumerate() {
                    curves[p * modes + k].hz.push(hz);
                }
            }
        }
        Ok(Self { rpm: rpm.to_vec(), curves })
    }

    /// Every crossing of a curve with `1P..=6P` inside the speed range,
    /// ordered by plane, mode, harmonic and speed (module docs).
    ///
    /// # Errors
    /// A bracket Brent cannot close ([`ExactError::RootSearch`]; the
    /// model's errors while polishing end the search there).
    pub fn crossings(&self, solver: &Solver<'_>) -> Result<Vec<Crossing>, ExactError> {
        let mut out = Vec::new();
        for c in &self.curves {
            let plane = plane_of(c.plane);
            for n in 1..=HARMONICS {
                let line = |r: f64| n as f64 * r / 60.0;
                let g: Vec<f64> = self.rpm.iter().zip(&c.hz).map(|(&r, &f)| f - line(r)).collect();
                for i in 1..self.rpm.len() {
                    if g[i - 1].signum() == g[i].signum() && g[i] != 0.0 {
                        continue;
                    }
                    let f = |r: f64| {
                        let hz = solver.hz(plane, spin(r).ok()?, c.mode).ok()?;
                        Some(hz[c.mode - 1] - line(r))
                    };
                    let r = flexhub_exact::roots::brent(
                        f,
                        |_| RPM_TOL / 2.0,
                        (self.rpm[i - 1], g[i - 1]),
                        (self.rpm[i], g[i]),
                    )
                    .ok_or(ExactError::RootSearch {
                        mode: c.mode,
                        eta: self.rpm[i],
                        reason: format!("the {n}P crossing of {} mode {} did not converge", c.plane, c.mode),
                    })?;
                    out.push(Crossing {
                        plane: c.plane,
                        mode: c.mode,
                        harmonic: n,
                        rpm: r,
                        freq_hz: line(r),
                    });
                }
            }
        }
        Ok(out)
    }
}
