//! Campbell diagrams of a beam with a section table: the exact flap and
//! edge frequencies over a range of rotor speeds, the `nP` excitation
//! lines (`n` times the rotor speed) and their crossings. Used by `flexhub
//! campbell` and by the report's Campbell section.
//!
//! A crossing of mode `k` with `nP` is a root of `g(rpm) = f_k(rpm) - n
//! rpm / 60` (`f` in Hz). It is bracketed by a sign change of `g` between
//! two consecutive speeds of the diagram and polished by Brent-Dekker
//! ([`flexhub_exact::roots::brent`]) on the exact solver to [`RPM_TOL`]: a
//! crossing between two speeds where `g` changes sign twice (a tangency)
//! is not seen, so the speed grid sets the resolution of the search, not
//! of its answers.

use crate::plot::{campbell_svg, Series};
use crate::ReportError;
use flexhub_exact::{ExactError, Plane, SectionBeam};
use serde::Serialize;
use std::path::Path;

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

fn spin(rpm: f64) -> Result<f64, ExactError> {
    Ok(flexhub_check::non_negative("rpm", rpm)? * std::f64::consts::TAU / 60.0)
}

fn plane_of(name: &str) -> Plane {
    PLANES.iter().find(|(_, n)| *n == name).map_or(Plane::InPlane, |(p, _)| *p)
}

impl Campbell {
    /// The first `modes` flap and edge frequencies of `beam` at each of
    /// `rpm` (ascending, >= 0).
    ///
    /// # Errors
    /// A negative or non-finite speed, speeds not ascending, or the exact
    /// solver's error.
    pub fn new(beam: &SectionBeam, rpm: &[f64], modes: usize) -> Result<Self, ExactError> {
        if let Some(w) = rpm.windows(2).find(|w| w[1] <= w[0]) {
            return Err(flexhub_check::ParamError::rule("rpm", w[1], "rotor speeds must ascend").into());
        }
        let mut curves: Vec<Curve> = PLANES
            .iter()
            .flat_map(|&(_, plane)| (1..=modes).map(move |mode| Curve { plane, mode, hz: vec![] }))
            .collect();
        for &r in rpm {
            let omega = spin(r)?;
            for (p, &(plane, _)) in PLANES.iter().enumerate() {
                for (k, hz) in beam.frequencies_hz(plane, omega, modes)?.into_iter().enumerate() {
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
    /// The exact solver's error while polishing, or a bracket Brent cannot
    /// close ([`ExactError::RootSearch`]).
    pub fn crossings(&self, beam: &SectionBeam) -> Result<Vec<Crossing>, ExactError> {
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
                        let hz = beam.frequencies_hz(plane, spin(r).ok()?, c.mode).ok()?;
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

    /// Draws the diagram with the `nP` lines and the crossings' table to
    /// `path` (SVG).
    ///
    /// # Errors
    /// [`ReportError::Plot`] when plotters fails.
    pub fn svg(&self, path: &Path, title: &str, crossings: &[Crossing]) -> Result<(), ReportError> {
        let curves: Vec<Series> = self
            .curves
            .iter()
            .map(|c| Series {
                label: format!("{} {}", c.plane, c.mode),
                points: self.rpm.iter().copied().zip(c.hz.iter().copied()).collect(),
                scatter: false,
            })
            .collect();
        let top = self.rpm.last().copied().unwrap_or(0.0);
        let lines: Vec<Series> = (1..=HARMONICS)
            .map(|n| Series {
                label: format!("{n}P"),
                points: vec![(0.0, 0.0), (top, n as f64 * top / 60.0)],
                scatter: false,
            })
            .collect();
        let table: Vec<String> = crossings
            .iter()
            .map(|c| {
                format!("{} {} x {}P: {:.4} rpm, {:.4} Hz", c.plane, c.mode, c.harmonic, c.rpm, c.freq_hz)
            })
            .collect();
        campbell_svg(path, title, &curves, &lines, &table)
    }
}
