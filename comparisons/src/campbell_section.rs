//! Section 6: the Campbell diagram of the NREL 5 MW blade
//! (`models/nrel5mw_blade.toml`), exact, with its `nP` crossings, and the
//! modal beam's error and cost on it (`campbell_models.rs`).

use crate::campbell::{Campbell, CampbellModel, Solver};
use crate::cells::Num;
use crate::output::{md_row, num, Report};
use crate::ReportError;
use flexhub_exact::SectionBeam;
use serde::Serialize;
use std::fmt::Write as _;

/// The blade's scene, beside the other models of the workspace.
const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/nrel5mw_blade.toml");

/// One point of the diagram (`campbell_nrel5mw.csv`).
#[derive(Serialize)]
struct PointRow {
    rpm: Num,
    plane: &'static str,
    mode: usize,
    freq_hz: Num,
}

/// One crossing (`campbell_nrel5mw_crossings.csv`).
#[derive(Serialize)]
struct CrossingRow {
    plane: &'static str,
    mode: usize,
    harmonic: usize,
    rpm: Num,
    freq_hz: Num,
}

pub fn write(report: &mut Report) -> Result<(), ReportError> {
    let beam = SectionBeam::from_file(SCENE.as_ref())?;
    let speeds: Vec<f64> = (0..=20).map(f64::from).collect();
    let exact = Solver::new(&beam, CampbellModel::Exact)?;
    let diagram = Campbell::new(&exact, &speeds, 3)?;
    let crossings = diagram.crossings(&exact)?;
    let mut points = Vec::new();
    for (i, &rpm) in diagram.rpm.iter().enumerate() {
        for c in &diagram.curves {
            points.push(PointRow { rpm: Num(rpm), plane: c.plane, mode: c.mode, freq_hz: Num(c.hz[i]) });
        }
    }
    report.rows("campbell_nrel5mw.csv", &points)?;
    let rows: Vec<CrossingRow> = crossings
        .iter()
        .map(|c| CrossingRow {
            plane: c.plane,
            mode: c.mode,
            harmonic: c.harmonic,
            rpm: Num(c.rpm),
            freq_hz: Num(c.freq_hz),
        })
        .collect();
    report.rows("campbell_nrel5mw_crossings.csv", &rows)?;
    let svg = "campbell_nrel5mw.svg";
    crate::campbell::svg(
        &diagram,
        &report.path(svg),
        "NREL 5 MW blade: exact flap and edge frequencies, 1P-6P",
        &crossings,
    )?;
    let mut md = String::from("## 6. Campbell diagram of the NREL 5 MW blade\n\n");
    let _ = writeln!(
        md,
        "The blade of `models/nrel5mw_blade.toml` (61.5 m, hub radius 1.5 m, the 49 stations of its ElastoDyn \
         table; flap and edge as uncoupled principal directions, structural twist ignored), exact frequencies \
         (`flexhub-exact`, compound-matrix stepping over the table) of modes 1-3 in each plane at 0-20 rpm, and \
         every crossing with 1P-6P (a sign change of `f_k - n rpm/60` between two of the 21 speeds, polished by \
         Brent on the exact solver to 1e-9 rpm). Command: `flexhub campbell models/nrel5mw_blade.toml --rpm \
         0:20:21 --svg FILE --crossings FILE` (`--model linear|stiffened --n N` for the modal beam's).\n"
    );
    md.push_str("| plane | mode | harmonic | rpm | Hz |\n|---|---|---|---|---|\n");
    for c in &crossings {
        let harmonic = format!("{}P", c.harmonic);
        md_row(&mut md, &[c.plane.to_string(), c.mode.to_string(), harmonic, num(c.rpm), num(c.freq_hz)]);
    }
    if crossings.is_empty() {
        md.push_str("| none | | | | |\n");
    }
    let _ = writeln!(md, "\n![Campbell diagram]({svg})\n");
    md.push_str(&crate::campbell_models::write(report, &exact)?);
    report.md(&md);
    Ok(())
}
