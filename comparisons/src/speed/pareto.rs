//! The Pareto fronts of section 4 on (cost, worst error): their rows,
//! plots and tables.

use super::measure::Speed;
use super::{cost_curve, integrator_of};
use crate::cells::{Num, SettingCells};
use crate::common::sci;
use crate::families::fmt_dt;
use crate::output::Report;
use crate::plot::{Series, ERROR_VS_COST};
use crate::ReportError;
use serde::Serialize;
use std::fmt::Write as _;

/// One setting on a front (`timing_speed_pareto.csv`).
#[derive(Serialize)]
struct ParetoRow {
    front: &'static str,
    setting: SettingCells,
    cpu_s_per_sim_s_median: Num,
    rel_err_omega1: Num,
    rel_err_omega2: Num,
}

/// The front of every setting and that of the static basis, cheapest first.
pub(super) struct Fronts {
    all: Vec<usize>,
    static_basis: Vec<usize>,
}

/// The points that beat every cheaper one by more than 1 % in error, of
/// `points` sorted by cost (then error).
pub(super) fn front_of<T: Copy>(points: impl Iterator<Item = T>, error: impl Fn(T) -> f64) -> Vec<T> {
    let mut best = f64::INFINITY;
    points
        .filter(|&p| {
            let keep = error(p) < 0.99 * best;
            if keep {
                best = error(p);
            }
            keep
        })
        .collect()
}

impl Fronts {
    /// The fronts of the timed settings with both errors.
    pub fn of(sp: &Speed) -> Self {
        let mut cand: Vec<usize> =
            (0..sp.grid.len()).filter(|&i| sp.cost[i].is_some() && sp.acc[i].worst().is_finite()).collect();
        cand.sort_by(|&a, &b| {
            let (ca, cb) = (sp.cost[a].map_or(0.0, |c| c.median), sp.cost[b].map_or(0.0, |c| c.median));
            ca.total_cmp(&cb).then(sp.acc[a].worst().total_cmp(&sp.acc[b].worst()))
        });
        let worst = |i: usize| sp.acc[i].worst();
        Self {
            all: front_of(cand.iter().copied(), worst),
            static_basis: front_of(cand.iter().copied().filter(|&i| sp.is_static(i)), worst),
        }
    }

    /// `timing_speed_pareto.csv`.
    pub fn rows(&self, sp: &Speed) -> Vec<impl Serialize> {
        [("all", &self.all), ("static basis", &self.static_basis)]
            .into_iter()
            .flat_map(|(front, f)| {
                f.iter().map(move |&i| ParetoRow {
                    front,
                    setting: SettingCells::of(sp.grid[i].as_ref()),
                    cpu_s_per_sim_s_median: Num(sp.median(i)),
                    rel_err_omega1: Num(sp.acc[i].err[0]),
                    rel_err_omega2: Num(sp.acc[i].err[1]),
                })
            })
            .collect()
    }

    /// Worst error against cost, one curve per (setting label, integrator)
    /// tracing dt, and the front; one plot per integrator.
    pub fn plots(&self, report: &Report, sp: &Speed) -> Result<(), ReportError> {
        let mut groups: Vec<(String, String, Vec<usize>)> = Vec::new();
        for (i, s) in sp.grid.iter().enumerate() {
            let (label, integ) = (s.label(), integrator_of(&s.knobs()));
            match groups.iter_mut().find(|g| g.0 == label && g.1 == integ) {
                Some(g) => g.2.push(i),
                None => groups.push((label, integ, vec![i])),
            }
        }
        let front = Series {
            label: "Pareto front".into(),
            points: self.all.iter().map(|&i| (sp.median(i), sp.acc[i].worst())).collect(),
            scatter: false,
        };
        for (file, title, pick) in [
            ("speed_midpoint.svg", "implicit midpoint", "midpoint"),
            ("speed_genalpha.svg", "generalized-alpha (rho_inf = 0.6)", "gen-alpha"),
        ] {
            let mut series: Vec<Series> = groups
                .iter()
                .filter(|(_, integ, _)| integ.starts_with(pick))
                .map(|(label, _, idx)| Series {
                    label: label.clone(),
                    points: cost_curve(sp, idx.iter().copied()),
                    scatter: false,
                })
                .filter(|s| !s.points.is_empty())
                .collect();
            series.push(Series { label: front.label.clone(), points: front.points.clone(), scatter: false });
            let title =
                format!("eta = 10 in-plane, {title}: error vs cost (each curve: dt from 1/60 to 1e-4)");
            ERROR_VS_COST.draw(&report.path(file), &title, &series)?;
        }
        Ok(())
    }

    /// The two front tables in Markdown.
    pub fn tables(&self, sp: &Speed) -> String {
        let mut md = String::new();
        for (title, f) in [
            ("**Pareto front** (`timing_speed_pareto.csv`; each setting is cheaper than every more accurate one)", &self.all),
            ("**Pareto front of the static basis** (the basis that knows nothing of the spin rate)", &self.static_basis),
        ] {
            let _ = writeln!(md, "{title}:\n");
            md.push_str("| setting | integrator | dt | CPU s / sim s | spread | err omega_1 | err omega_2 |\n|---|---|---|---|---|---|---|\n");
            for &i in f {
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {} | {:.0} % | {} | {} |",
                    sp.grid[i].label(),
                    integrator_of(&sp.grid[i].knobs()),
                    fmt_dt(sp.grid[i].dt()),
                    sci(sp.median(i)),
                    100.0 * sp.cost[i].map_or(f64::NAN, |c| c.spread()),
                    sci(sp.acc[i].err[0]),
                    sci(sp.acc[i].err[1])
                );
            }
            md.push('\n');
        }
        md
    }
}
