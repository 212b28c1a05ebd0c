//! The modal beam on the NREL 5 MW blade's section table (section 6): each
//! model's (Linear, Stiffened; the table's own static basis, n = 4 and 8) error in every
//! mode against the exact solver at 0 rpm and the rated 12.1 rpm
//! (`campbell_nrel5mw_models.csv`), and the thread CPU cost of building
//! the beam from the table and of one eigen-analysis (both planes at one
//! speed) beside the exact solver's (`timing_campbell_models.csv`, timed
//! by [`time_steps`]).

use crate::campbell::{CampbellModel, Solver, PLANES};
use crate::cells::Num;
use crate::common::{time_steps, Timing};
use crate::families::FamilyResult;
use crate::output::{num, Report};
use crate::ReportError;
use flexhub_beam::{BaseMotion, Model, SectionBuilder};
use serde::Serialize;
use std::fmt::Write as _;

/// Modes compared per plane.
const MODES: usize = 3;
/// Rotor speeds compared \[rpm\]: at rest and the blade's rated speed.
const SPEEDS: [f64; 2] = [0.0, 12.1];
/// Modal models and basis sizes compared.
const SETTINGS: [(Model, &str, usize); 4] = [
    (Model::Linear, "linear", 4),
    (Model::Linear, "linear", 8),
    (Model::Stiffened, "stiffened", 4),
    (Model::Stiffened, "stiffened", 8),
];

/// One mode of one model at one speed.
#[derive(Serialize)]
struct ErrorRow {
    model: &'static str,
    n: usize,
    rpm: Num,
    plane: &'static str,
    mode: usize,
    exact_hz: Num,
    model_hz: Num,
    rel_error: Num,
}

/// The cost of one model (`timing_campbell_models.csv`).
#[derive(Serialize)]
struct CostRow {
    model: &'static str,
    n: usize,
    build_us_median: Num,
    eigen_us_median: Num,
    eigen_us_min: Num,
    eigen_us_max: Num,
}

fn rad_per_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0
}

/// Thread CPU seconds per call of `f` (quick: shorter repetitions).
fn timed(report: &Report, f: &mut dyn FnMut() -> FamilyResult<()>) -> Result<Timing, ReportError> {
    let (min_seconds, reps) = if report.quick { (0.005, 3) } else { (0.05, 7) };
    Ok(time_steps(f, 1, min_seconds, reps)?.0)
}

/// Writes both CSVs and returns the section's paragraph and table.
pub(crate) fn write(report: &Report, exact: &Solver<'_>) -> Result<String, ReportError> {
    let beam = exact.beam();
    let mut errors = Vec::new();
    let mut costs = Vec::new();
    let mut worst: Vec<(&str, usize, f64, f64)> = Vec::new();
    for &(model, name, n) in &SETTINGS {
        let solver = Solver::new(beam, CampbellModel::Modal { model, n })?;
        let mut row_worst = [0.0_f64; 2];
        for (s, &rpm) in SPEEDS.iter().enumerate() {
            for &(plane, plane_name) in &PLANES {
                let want = exact.hz(plane, rad_per_s(rpm), MODES)?;
                let got = solver.hz(plane, rad_per_s(rpm), MODES)?;
                for (k, (w, g)) in want.iter().zip(&got).enumerate() {
                    let e = g / w - 1.0;
                    row_worst[s] = row_worst[s].max(e.abs());
                    errors.push(ErrorRow {
                        model: name,
                        n,
                        rpm: Num(rpm),
                        plane: plane_name,
                        mode: k + 1,
                        exact_hz: Num(*w),
                        model_hz: Num(*g),
                        rel_error: Num(e),
                    });
                }
            }
        }
        worst.push((name, n, row_worst[0], row_worst[1]));
        let build = timed(report, &mut || {
            SectionBuilder::new(beam).modes(n).model(model).build().map(|_| ()).map_err(Into::into)
        })?;
        let built = SectionBuilder::new(beam).modes(n).model(model).build()?;
        let motion = BaseMotion::spin_z(rad_per_s(SPEEDS[1]), 0.0);
        let eigen = timed(report, &mut || {
            for &(plane, _) in &PLANES {
                built.plane_eigenvalues(plane, &motion)?;
            }
            Ok(())
        })?;
        costs.push(CostRow {
            model: name,
            n,
            build_us_median: Num(1e6 * build.median),
            eigen_us_median: Num(1e6 * eigen.median),
            eigen_us_min: Num(1e6 * eigen.min),
            eigen_us_max: Num(1e6 * eigen.max),
        });
    }
    let omega = rad_per_s(SPEEDS[1]);
    let exact_cost = timed(report, &mut || {
        for &(plane, _) in &PLANES {
            beam.frequencies_hz(plane, omega, MODES)?;
        }
        Ok(())
    })?;
    costs.push(CostRow {
        model: "exact",
        n: 0,
        build_us_median: Num(0.0),
        eigen_us_median: Num(1e6 * exact_cost.median),
        eigen_us_min: Num(1e6 * exact_cost.min),
        eigen_us_max: Num(1e6 * exact_cost.max),
    });
    report.rows("campbell_nrel5mw_models.csv", &errors)?;
    report.rows("timing_campbell_models.csv", &costs)?;
    Ok(paragraph(&worst, &costs))
}

/// The section's text: what was compared, the worst error per setting,
/// the costs, and which setting errs least (computed).
fn paragraph(worst: &[(&str, usize, f64, f64)], costs: &[CostRow]) -> String {
    let mut md = String::from(
        "### The modal beam on the blade's table\n\n\
         The modal beam built from the same table (`flexhub_beam::SectionBuilder`: the matrices integrated from \
         the table piece by piece between its stations, on the table's own static modes), each \
         mode's relative error against the exact frequencies above at 0 and 12.1 rpm (rated) in \
         `campbell_nrel5mw_models.csv`; the thread CPU time of building the beam from the table and of one \
         eigen-analysis (both planes, one speed; the exact solver: modes 1-3 of both planes) in \
         `timing_campbell_models.csv`. The static basis is the table's own non-rotating modes, from a \
         Rayleigh-Ritz model on piecewise polynomials over the table's pieces (frequencies from above; \
         flexhub-beam's `section` docs). Flap and edge differ along this blade, so an n-mode basis holds the \
         first n/2 modes of each plane: at n = 4 mode 3 of each plane is far off (the worst errors below). \
         Building it is the dearer part: dense eigen-solves of the table's 288-function model. \
         Command: `flexhub campbell models/nrel5mw_blade.toml --rpm 0:12.1:2 --modes 3 --model stiffened --n 8`.\n\n\
         | model | n | worst error, 0 rpm | worst error, 12.1 rpm | build [us] | eigen-analysis [us] |\n\
         |---|---|---|---|---|---|\n",
    );
    for ((name, n, at_rest, rated), c) in worst.iter().zip(costs) {
        let (b, e) = (c.build_us_median.0, c.eigen_us_median.0);
        let _ =
            writeln!(md, "| {name} | {n} | {} | {} | {} | {} |", num(*at_rest), num(*rated), num(b), num(e));
    }
    if let Some(c) = costs.last() {
        let e = c.eigen_us_median.0;
        let _ = writeln!(md, "| exact | | 0 | 0 | | {} |", num(e));
    }
    if let Some(best) = worst.iter().min_by(|a, b| a.3.total_cmp(&b.3)) {
        let _ = writeln!(
            md,
            "\nAt rated speed the smallest worst-mode error among these settings is {}'s with n = {}: {}.",
            best.0,
            best.1,
            num(best.3)
        );
    }
    md.push('\n');
    md
}
