//! Section 4: speed against accuracy at `eta = 10`, in-plane: for every
//! knob setting, the error of the simulated `omega_1`, `omega_2` against
//! the exact ones, and the CPU time per simulated second; the Pareto front.
//!
//! Errors are deterministic (`speed_accuracy.csv`); timings are not and
//! live only in `timing_speed*.csv` and the README text. The section
//! measures ([`measure`]), then renders the Pareto fronts ([`pareto`]) and
//! the headline against the link chains ([`headline`]).

mod advisor_cost;
mod headline;
mod measure;
mod pareto;

use crate::output::Report;
use crate::{ReportError, ReportOptions};
use measure::Speed;
use std::fmt::Write as _;

/// The test point: in-plane, `eta = 10`, `alpha = mu = 0`.
const ETA: f64 = 10.0;
/// Accuracy target of the headline \[-\].
const TARGET: f64 = 1e-3;

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let sp = Speed::measure(options)?;
    report.rows("speed_accuracy.csv", &sp.accuracy_rows())?;
    report.rows("timing_speed.csv", &sp.timing_rows())?;
    let fronts = pareto::Fronts::of(&sp);
    report.rows("timing_speed_pareto.csv", &fronts.rows(&sp))?;
    fronts.plots(report, &sp)?;
    let mut md = sp.intro(options);
    let flexhub = headline::Flexhub {
        static_basis: sp.cheapest(&|i| sp.is_modal(i) && sp.is_static(i)),
        rotating: sp.cheapest(&|i| sp.is_modal(i) && !sp.is_static(i)),
    };
    let describe = |i: usize| sp.describe(i);
    let _ = writeln!(
        md,
        "**Cheapest modal-beam setting with <= {} % error on both omega_1 and omega_2**, in the rotating basis \
         (built from the exact modes at eta = {ETA}): {}; in the static basis (no knowledge of the spin rate): \
         {}.\n",
        100.0 * TARGET,
        flexhub.rotating.map_or("none in the grid".into(), describe),
        flexhub.static_basis.map_or("none in the grid".into(), describe)
    );
    md.push_str(&headline::write(report, &sp, flexhub)?);
    md.push_str(&advisor_cost::write(report, &sp)?);
    md.push_str(&fronts.tables(&sp));
    md.push_str(&sp.spread_text());
    report.md(&md);
    Ok(())
}

/// The `integrator=` value of a knob string.
fn integrator_of(knobs: &str) -> String {
    knobs.split(';').find_map(|kv| kv.strip_prefix("integrator=")).unwrap_or("").to_string()
}

/// `links=` value of a knob string.
fn links_of(knobs: &str) -> Option<usize> {
    knobs.split(';').find_map(|kv| kv.strip_prefix("links=")).and_then(|v| v.parse().ok())
}

/// A knob string without its `links=` entry: the settings of one N-sequence.
fn without_links(knobs: &str) -> String {
    knobs.split(';').filter(|kv| !kv.starts_with("links=")).collect::<Vec<_>>().join(";")
}

/// The points `(cost, worst error)` of the settings `idx` that have both, by cost.
fn cost_curve(sp: &Speed, idx: impl Iterator<Item = usize>) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = idx
        .filter_map(|i| Some((sp.cost[i]?.median, sp.acc[i].worst())))
        .filter(|p| p.1.is_finite())
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts
}
