//! The headline: CPU time to reach [`TARGET`] on `omega_1` and
//! `omega_2`, cheapest MuJoCo chain / cheapest rapier chain / hooked beam /
//! flexhub, with the extrapolation for a family that does not reach it in
//! the grid (`timing_headline.csv`, `speed_chains.svg`).

use super::measure::{Accuracy, Speed};
use super::pareto::front_of;
use super::{cost_curve, links_of, without_links, TARGET};
use crate::cells::{Num, Value};
use crate::common::{sci, Timing};
use crate::families::Family;
use crate::output::Report;
use crate::plot::{Series, ERROR_VS_COST};
use crate::ReportError;
use serde::Serialize;
use std::fmt::Write as _;

/// The families of the headline, in its order; the last is flexhub's.
const FAMILIES: [&str; 4] = ["MuJoCo chain", "rapier chain", "rapier-hooked beam", "modal beam"];

/// Where an N-sequence would reach the target, from its two finest members.
struct Extrapolation {
    /// The sequence (family and knobs without N).
    group: String,
    /// The two finest N measured.
    n: [usize; 2],
    /// Observed orders p of the error of omega_1, omega_2 (e ~ N^-p).
    order: [f64; 2],
    /// N where max(|err_1|, |err_2|) = TARGET.
    n_target: f64,
    /// Observed cost exponent q (cost ~ N^q) and the cost extrapolated to `n_target`.
    cost_exponent: f64,
    cost: f64,
}

/// The N-sequences (`links=` settings of `family`, grouped by their other
/// knobs) with an error and a cost, each as `(n, index)` pairs.
fn sequences(
    grid: &[Box<dyn Family>],
    acc: &[Accuracy],
    cost: &[Option<Timing>],
    family: &str,
) -> Vec<(String, Vec<(usize, usize)>)> {
    let mut groups: Vec<(String, Vec<(usize, usize)>)> = Vec::new();
    for (i, s) in grid.iter().enumerate() {
        if s.family() != family || !acc[i].worst().is_finite() || cost[i].is_none() {
            continue;
        }
        let Some(n) = links_of(&s.knobs()) else { continue };
        let g = without_links(&s.knobs());
        match groups.iter_mut().find(|x| x.0 == g) {
            Some(x) => x.1.push((n, i)),
            None => groups.push((g, vec![(n, i)])),
        }
    }
    groups
}

/// The cheapest extrapolation of `family`'s N-sequences to [`TARGET`].
fn extrapolate(sp: &Speed, family: &str) -> Option<Extrapolation> {
    let (acc, cost) = (&sp.acc, &sp.cost);
    sequences(&sp.grid, acc, cost, family)
        .into_iter()
        .filter_map(|(group, mut members)| {
            members.sort_unstable();
            let [(n1, i1), (n2, i2)] = members.get(members.len().checked_sub(2)?..)?.try_into().ok()?;
            let ratio = n2 as f64 / n1 as f64;
            let order = [0, 1].map(|k| (acc[i1].err[k].abs() / acc[i2].err[k].abs()).ln() / ratio.ln());
            let n_target = (0..2)
                .map(|k| n2 as f64 * (acc[i2].err[k].abs() / TARGET).max(1.0).powf(1.0 / order[k]))
                .fold(0.0, f64::max);
            let (c1, c2) = (cost[i1]?.median, cost[i2]?.median);
            let q = (c2 / c1).ln() / ratio.ln();
            let c = c2 * (n_target / n2 as f64).powf(q);
            (order.iter().all(|p| p.is_finite() && *p > 0.0) && c.is_finite()).then_some(Extrapolation {
                group,
                n: [n1, n2],
                order,
                n_target,
                cost_exponent: q,
                cost: c,
            })
        })
        .min_by(|a, b| a.cost.total_cmp(&b.cost))
}

/// One family's line of the headline.
enum Line {
    /// Its cheapest setting within the target, and its cost over flexhub's.
    Measured { setting: usize, ratio: f64 },
    /// Extrapolated along its cheapest N-sequence.
    Extrapolated { x: Extrapolation, ratio: f64 },
    /// Nothing reaches the target and there is no N-sequence.
    NoSequence,
    /// No flexhub setting reaches the target: nothing to compare with.
    NoBase,
}

/// One family of the headline (`timing_headline.csv`).
#[derive(Serialize)]
struct HeadlineRow {
    family: &'static str,
    status: &'static str,
    setting: String,
    knobs: String,
    cpu_s_per_sim_s_median: Num,
    cpu_s_per_sim_s_min: Value,
    cpu_s_per_sim_s_max: Value,
    rel_err_omega1: Num,
    rel_err_omega2: Num,
    ratio_to_flexhub: Num,
}

impl Line {
    fn of(sp: &Speed, family: &str, flexhub: Option<usize>) -> Self {
        let Some(base) = flexhub.and_then(|i| sp.cost[i]) else { return Self::NoBase };
        let best =
            if family == "modal beam" { flexhub } else { sp.cheapest(&|i| sp.grid[i].family() == family) };
        match best {
            Some(i) => Self::Measured { setting: i, ratio: sp.median(i) / base.median },
            None => extrapolate(sp, family)
                .map_or(Self::NoSequence, |x| Self::Extrapolated { ratio: x.cost / base.median, x }),
        }
    }

    fn ratio(&self) -> Option<f64> {
        match self {
            Self::Measured { ratio, .. } | Self::Extrapolated { ratio, .. } => Some(*ratio),
            Self::NoSequence | Self::NoBase => None,
        }
    }

    fn row(&self, sp: &Speed, family: &'static str) -> Option<HeadlineRow> {
        match self {
            &Self::Measured { setting: i, ratio } => {
                let c = sp.cost[i].unwrap_or(Timing::NONE);
                Some(HeadlineRow {
                    family,
                    status: "measured",
                    setting: sp.grid[i].label(),
                    knobs: sp.grid[i].knobs(),
                    cpu_s_per_sim_s_median: Num(c.median),
                    cpu_s_per_sim_s_min: Value::Num(c.min),
                    cpu_s_per_sim_s_max: Value::Num(c.max),
                    rel_err_omega1: Num(sp.acc[i].err[0]),
                    rel_err_omega2: Num(sp.acc[i].err[1]),
                    ratio_to_flexhub: Num(ratio),
                })
            }
            Self::Extrapolated { x, ratio } => Some(HeadlineRow {
                family,
                status: "extrapolated",
                setting: x.group.clone(),
                knobs: format!(
                    "N={:.1};p1={:.3};p2={:.3};q={:.3}",
                    x.n_target, x.order[0], x.order[1], x.cost_exponent
                ),
                cpu_s_per_sim_s_median: Num(x.cost),
                cpu_s_per_sim_s_min: Value::or_na(None),
                cpu_s_per_sim_s_max: Value::or_na(None),
                rel_err_omega1: Num(TARGET),
                rel_err_omega2: Num(TARGET),
                ratio_to_flexhub: Num(*ratio),
            }),
            Self::NoSequence | Self::NoBase => None,
        }
    }

    /// The table row, and the note below the table (extrapolations only).
    fn text(&self, sp: &Speed, family: &str, base: Timing) -> (String, String) {
        let shown = if family == "modal beam" { "flexhub (modal beam)" } else { family };
        match self {
            &Self::Measured { setting: i, ratio } => {
                let c = sp.cost[i].unwrap_or(Timing::NONE);
                let row = format!(
                    "| {shown} | {} | {} | {} | {} - {} | {} | {} | {ratio:.3} | {:.3} - {:.3} |\n",
                    sp.grid[i].label(),
                    links_of(&sp.grid[i].knobs()).map_or("-".into(), |n| n.to_string()),
                    sci(c.median),
                    sci(c.min),
                    sci(c.max),
                    sci(sp.acc[i].err[0]),
                    sci(sp.acc[i].err[1]),
                    c.min / base.max,
                    c.max / base.min
                );
                (row, String::new())
            }
            Self::Extrapolated { x, ratio } => {
                let row = format!(
                    "| {shown} | none in the grid; extrapolated ({}) | {:.0} | {} (extrapolated) | | | | {ratio:.3} | |\n",
                    x.group,
                    x.n_target,
                    sci(x.cost),
                );
                (row, extrapolation_note(shown, family, x))
            }
            Self::NoSequence => (
                format!("| {shown} | none in the grid, no N-sequence to extrapolate | | | | | | | |\n"),
                String::new(),
            ),
            Self::NoBase => (
                format!("| {shown} | n/a (no flexhub setting reaches the target) | | | | | | | |\n"),
                String::new(),
            ),
        }
    }
}

/// How an extrapolation was made, for the note below the table.
fn extrapolation_note(shown: &str, family: &str, x: &Extrapolation) -> String {
    let limit = if family == "MuJoCo chain" && x.n_target > flexhub_mujoco::MAX_LINKS as f64 {
        format!(
            " — beyond MuJoCo 2.2.2's nesting limit of {} links, so not reachable at all",
            flexhub_mujoco::MAX_LINKS
        )
    } else {
        String::new()
    };
    format!(
        "* {shown}: no setting tried reaches {} %. From the two finest chains of the sequence `{}` \
         (N = {} and {}), the observed orders of the omega_1 and omega_2 errors are p = {:.2} and \
         {:.2} (the 1/N^2 of the discretisation); extrapolating e(N) = e({}) ({}/N)^p, the target \
         needs N = {:.0}{limit}; the step cost grows as N^{:.2} between the two (per simulated \
         second), giving {} CPU s per simulated second there.\n",
        100.0 * TARGET,
        x.group,
        x.n[0],
        x.n[1],
        x.order[0],
        x.order[1],
        x.n[1],
        x.n[1],
        x.n_target,
        x.cost_exponent,
        sci(x.cost)
    )
}

/// Each chain N-sequence, error against cost, and the static basis' front.
fn plot(report: &Report, sp: &Speed) -> Result<(), ReportError> {
    let mut series: Vec<Series> = Vec::new();
    let mut seen: Vec<String> = Vec::new();
    for s in sp.grid.iter().filter(|s| s.family().ends_with("chain")) {
        let g = format!("{}: {}", s.family(), without_links(&s.knobs()));
        if seen.contains(&g) {
            continue;
        }
        seen.push(g.clone());
        let same = |j: &usize| {
            sp.grid[*j].family() == s.family()
                && without_links(&sp.grid[*j].knobs()) == without_links(&s.knobs())
        };
        series.push(Series { label: g, points: cost_curve(sp, (0..sp.grid.len()).filter(same)) });
    }
    let modal_static = cost_curve(sp, (0..sp.grid.len()).filter(|&i| sp.is_modal(i) && sp.is_static(i)));
    let front = front_of(modal_static.into_iter(), |p| p.1);
    series.push(Series { label: "modal beam, static basis: Pareto front".into(), points: front });
    let title = "eta = 10 in-plane, link chains: error vs cost (each curve: links N)";
    ERROR_VS_COST.draw(&report.path("speed_chains.svg"), title, &series)
}

/// Writes `timing_headline.csv` and `speed_chains.svg`; returns the
/// headline's Markdown (`flexhub_any`, `flexhub_static`: flexhub's cheapest
/// setting within the target, and its cheapest in the static basis).
pub(super) fn write(
    report: &Report,
    sp: &Speed,
    flexhub_any: Option<usize>,
    flexhub_static: Option<usize>,
) -> Result<String, ReportError> {
    plot(report, sp)?;
    let lines = FAMILIES.map(|family| Line::of(sp, family, flexhub_any));
    let rows: Vec<HeadlineRow> = lines.iter().zip(FAMILIES).filter_map(|(l, f)| l.row(sp, f)).collect();
    report.rows("timing_headline.csv", &rows)?;
    let mut md = format!(
        "**Headline: CPU time to reach <= {} % error on omega_1 and omega_2** (eta = 10, in-plane; CPU seconds \
         per simulated second of the cheapest setting that reaches it; all measured in this run; {}):\n\n",
        100.0 * TARGET,
        sp.machine
    );
    md.push_str("| family | cheapest setting | N | CPU s / sim s (median) | min - max over reps | err omega_1 | err omega_2 | ratio to flexhub (median) | ratio range |\n|---|---|---|---|---|---|---|---|---|\n");
    let base = flexhub_any.and_then(|i| sp.cost[i]).unwrap_or(Timing::NONE);
    let mut notes = String::new();
    for (line, family) in lines.iter().zip(FAMILIES) {
        let (row, note) = line.text(sp, family, base);
        md.push_str(&row);
        notes.push_str(&note);
    }
    let _ = writeln!(md, "\n{notes}");
    let ratios: Vec<f64> = lines.iter().filter_map(Line::ratio).collect();
    if let [mujoco, rapier, hooked, _] = ratios[..] {
        md.push_str(&ratio_text([mujoco, rapier, hooked], sp, flexhub_any, flexhub_static));
    }
    md.push_str("![link chains: error vs cost](speed_chains.svg)\n\n");
    Ok(md)
}

/// The ratio sentence: the three others' cost over flexhub's.
fn ratio_text(
    ratios: [f64; 3],
    sp: &Speed,
    flexhub_any: Option<usize>,
    flexhub_static: Option<usize>,
) -> String {
    let rt = |x: f64| if x >= 100.0 { format!("{x:.0}") } else { format!("{x:.3}") };
    let against_static =
        match (flexhub_static, flexhub_static.and_then(|i| sp.cost[i]), flexhub_any.and_then(|i| sp.cost[i]))
        {
            (Some(i), Some(bs), Some(b)) => {
                let [m, r, h] = ratios.map(|x| rt(x * b.median / bs.median));
                format!(
                " Against flexhub's cheapest static-basis setting ({}, which needs no knowledge of the spin \
                 rate): {m} : {r} : {h} : 1.",
                sp.grid[i].label()
            )
            }
            _ => String::new(),
        };
    format!(
        "**Ratio MuJoCo chain : rapier chain : flexhub beam through the rapier hook : flexhub = {} : {} : {} : 1** \
         (CPU time per simulated second at <= {} % on both frequencies; flexhub = {}).{against_static}\n\n",
        rt(ratios[0]),
        rt(ratios[1]),
        rt(ratios[2]),
        100.0 * TARGET,
        flexhub_any.map_or(String::new(), |i| sp.grid[i].label()),
    )
}
