//! Drawing a Campbell diagram (`flexhub campbell --svg`, the report's
//! Campbell section); the diagram itself is `flexhub_beam::campbell`'s,
//! re-exported here.

use crate::plot::{campbell_svg, Series};
use crate::ReportError;
pub use flexhub_beam::campbell::*;
use std::path::Path;

/// Draws `diagram` with the `nP` lines and the crossings' table to `path`
/// (SVG).
///
/// # Errors
/// [`ReportError::Plot`] when plotters fails.
pub fn svg(diagram: &Campbell, path: &Path, title: &str, crossings: &[Crossing]) -> Result<(), ReportError> {
    let curves: Vec<Series> = diagram
        .curves
        .iter()
        .map(|c| Series {
            label: format!("{} {}", c.plane, c.mode),
            points: diagram.rpm.iter().copied().zip(c.hz.iter().copied()).collect(),
            scatter: false,
        })
        .collect();
    let top = diagram.rpm.last().copied().unwrap_or(0.0);
    let lines: Vec<Series> = (1..=HARMONICS)
        .map(|n| Series {
            label: format!("{n}P"),
            points: vec![(0.0, 0.0), (top, n as f64 * top / 60.0)],
            scatter: false,
        })
        .collect();
    let table: Vec<String> = crossings
        .iter()
        .map(|c| format!("{} {} x {}P: {:.4} rpm, {:.4} Hz", c.plane, c.mode, c.harmonic, c.rpm, c.freq_hz))
        .collect();
    campbell_svg(path, title, &curves, &lines, &table)
}
