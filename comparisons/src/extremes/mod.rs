//! Section 5: stability at the extremes. Every setting of
//! [`crate::families::settings::extremes`] on `eta` in {0, 1e-6, 1, 10, 100, 1000},
//! `mu` in {0, 1, 100}, `alpha` in {0, 10}, `dt` from 1e-5 s to 1/60 s:
//! stable / diverged / error, the frequency error against the exact
//! solution, and the cost; plus three cases beyond the exact solver's
//! validated range. The section measures every run ([`grid`]), writes its
//! rows ([`rows`]) and explains them ([`text`]).

mod grid;
mod rows;
mod text;

use crate::families::{FamilyResult, Measured, Mode};
use crate::output::Report;
use crate::{ReportError, ReportOptions};
use grid::Extremes;

/// The verdict on one run.
#[derive(Debug, Clone, PartialEq)]
enum Verdict {
    Stable,
    /// Grows, as the model's own eigen-analysis says it must.
    DivergedPhysical,
    /// Grows although the semi-discrete model is stable.
    DivergedNumerical,
    Error(String),
}

impl Verdict {
    fn name(&self) -> &'static str {
        match self {
            Verdict::Stable => "stable",
            Verdict::DivergedPhysical => "diverged (model)",
            Verdict::DivergedNumerical => "diverged (numerical)",
            Verdict::Error(_) => "error",
        }
    }

    fn diverged(&self) -> bool {
        matches!(self, Verdict::DivergedPhysical | Verdict::DivergedNumerical)
    }
}

fn verdict(sim: &[FamilyResult<Measured>; 2], eigen: &FamilyResult<Vec<Mode>>, time_scale: f64) -> Verdict {
    let mut grows = false;
    for m in sim {
        match m {
            Err(e) => return Verdict::Error(e.to_string()),
            Ok(m) => grows |= m.grows(time_scale),
        }
    }
    let model_grows = eigen.as_ref().is_ok_and(|v| v.iter().any(|m| m.sigma > 0.0));
    match (grows, model_grows) {
        (false, _) => Verdict::Stable,
        (true, true) => Verdict::DivergedPhysical,
        (true, false) => Verdict::DivergedNumerical,
    }
}

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let ex = Extremes::measure(options)?;
    let (timings, cost_md) = ex.timing_rows();
    report.rows("timing_extremes.csv", &timings)?;
    report.rows("extremes.csv", &ex.run_rows())?;
    let (out_of_range, oor_md) = rows::out_of_range();
    report.rows("extremes_out_of_range.csv", &out_of_range)?;
    let mut md = ex.intro();
    md.push_str(&ex.model_table());
    md.push_str(&ex.chain_table());
    md.push_str(&ex.what_fails(&oor_md, &cost_md));
    report.md(&md);
    Ok(())
}
