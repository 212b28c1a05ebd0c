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

/// The clock every timing of the report is read from
/// ([`crate::common::time_steps`]), as `timing_headline.csv` names it.
pub const CLOCK: &str = "thread CPU";

/// What one line of the headline shows.
#[derive(Debug, Clone, Copy)]
enum Pick {
    /// A link-chain family's cheapest setting within the target (or its
    /// extrapolation along an N-sequence).
    Chain(&'static str),
    /// flexhub's cheapest standalone modal beam within the target in one
    /// basis (`static_basis`: the spin-agnostic one; else the rotating
    /// basis built from the exact modes at the test's eta).
    Modal { static_basis: bool },
    /// The modal beam through the rapier plugin with exactly the settings
    /// of the `Modal` line of the same basis.
    Hooked { static_basis: bool },
}

/// The headline's lines, in order, with the names they are printed under.
/// Ratios are to the rotating basis' line (the last) and, in the ratio
/// sentence, also to the static basis' line.
const LINES: [(Pick, &str); 6] = [
    (Pick::Chain("MuJoCo chain"), "MuJoCo chain"),
    (Pick::Chain("rapier chain"), "rapier chain"),
    (Pick::Hooked { static_basis: true }, "rapier-hooked beam, static basis"),
    (Pick::Modal { static_basis: true }, "modal beam, static basis"),
    (Pick::Hooked { static_basis: false }, "rapier-hooked beam, rotating basis"),
    (Pick::Modal { static_basis: false }, "modal beam, rotating basis"),
];

/// flexhub's settings the headline compares with: its cheapest
/// standalone modal beam within the target in the static and in the
/// rotating basis.
#[derive(Debug, Clone, Copy)]
pub(super) struct Flexhub {
    /// Static basis (no knowledge of the spin rate).
    pub static_basis: Option<usize>,
    /// Rotating basis designed at the test's eta (the ratios' base).
    pub rotating: Option<usize>,
}

impl Flexhub {
    fn of(self, static_basis: bool) -> Option<usize> {
        if static_basis {
            self.static_basis
        } else {
            self.rotating
        }
    }
}

/// The hooked setting with exactly the knobs of standalone setting `i`.
fn hooked_twin(sp: &Speed, i: usize) -> Option<usize> {
    let knobs = format!("{};host=", sp.grid[i].knobs());
    (0..sp.grid.len())
        .find(|&j| sp.grid[j].family() == "rapier-hooked beam" && sp.grid[j].knobs().starts_with(&knobs))
}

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
    /// No flexhub setting of this basis (or no hooked twin of it) in the grid.
    NoSetting,
    /// No flexhub setting reaches the target: nothing to compare with.
    NoBase,
}

/// One family of the headline (`timing_headline.csv`).
#[derive(Serialize)]
struct HeadlineRow {
    family: &'static str,
    /// The clock of the timings ([`CLOCK`]).
    clock: &'static str,
    status: &'static str,
    setting: String,
    knobs: String,
    cpu_s_per_sim_s_median: Num,
    cpu_s_per_sim_s_min: Value,
    cpu_s_per_sim_s_max: Value,
    /// `(max - min) / median` over the repetitions.
    spread: Value,
    rel_err_omega1: Num,
    rel_err_omega2: Num,
    /// Cost over the rotating basis' line.
    ratio_to_flexhub: Num,
    /// Cost over the static basis' line.
    ratio_to_flexhub_static: Num,
}

impl Line {
    fn of(sp: &Speed, pick: Pick, flexhub: Flexhub) -> Self {
        let Some(base) = flexhub.rotating.and_then(|i| sp.cost[i]) else { return Self::NoBase };
        let measured = |i: usize| Self::Measured { setting: i, ratio: sp.median(i) / base.median };
        match pick {
            Pick::Modal { static_basis } => flexhub.of(static_basis).map_or(Self::NoSetting, measured),
            Pick::Hooked { static_basis } => {
                flexhub.of(static_basis).and_then(|i| hooked_twin(sp, i)).map_or(Self::NoSetting, measured)
            }
            Pick::Chain(family) => match sp.cheapest(&|i| sp.grid[i].family() == family) {
                Some(i) => measured(i),
                None => extrapolate(sp, family)
                    .map_or(Self::NoSequence, |x| Self::Extrapolated { ratio: x.cost / base.median, x }),
            },
        }
    }

    fn ratio(&self) -> Option<f64> {
        match self {
            Self::Measured { ratio, .. } | Self::Extrapolated { ratio, .. } => Some(*ratio),
            Self::NoSequence | Self::NoSetting | Self::NoBase => None,
        }
    }

    /// The CSV row; `to_static` converts a ratio to the rotating basis'
    /// line into one to the static basis' line.
    fn row(&self, sp: &Speed, family: &'static str, to_static: f64) -> Option<HeadlineRow> {
        match self {
            &Self::Measured { setting: i, ratio } => {
                let c = sp.cost[i].unwrap_or(Timing::NONE);
                Some(HeadlineRow {
                    family,
                    clock: CLOCK,
                    status: "measured",
                    setting: sp.grid[i].label(),
                    knobs: sp.grid[i].knobs(),
                    cpu_s_per_sim_s_median: Num(c.median),
                    cpu_s_per_sim_s_min: Value::Num(c.min),
                    cpu_s_per_sim_s_max: Value::Num(c.max),
                    spread: Value::Num(c.spread()),
                    rel_err_omega1: Num(sp.acc[i].err[0]),
                    rel_err_omega2: Num(sp.acc[i].err[1]),
                    ratio_to_flexhub: Num(ratio),
                    ratio_to_flexhub_static: Num(ratio * to_static),
                })
            }
            Self::Extrapolated { x, ratio } => Some(HeadlineRow {
                family,
                clock: CLOCK,
                status: "extrapolated",
                setting: x.group.clone(),
                knobs: format!(
                    "N={:.1};p1={:.3};p2={:.3};q={:.3}",
                    x.n_target, x.order[0], x.order[1], x.cost_exponent
                ),
                cpu_s_per_sim_s_median: Num(x.cost),
                cpu_s_per_sim_s_min: Value::or_na(None),
                cpu_s_per_sim_s_max: Value::or_na(None),
                spread: Value::or_na(None),
                rel_err_omega1: Num(TARGET),
                rel_err_omega2: Num(TARGET),
                ratio_to_flexhub: Num(*ratio),
                ratio_to_flexhub_static: Num(ratio * to_static),
            }),
            Self::NoSequence | Self::NoSetting | Self::NoBase => None,
        }
    }

    /// The table row, and the note below the table (extrapolations only).
    fn text(&self, sp: &Speed, shown: &str, base: Timing) -> (String, String) {
        match self {
            &Self::Measured { setting: i, ratio } => {
                let c = sp.cost[i].unwrap_or(Timing::NONE);
                let row = format!(
                    "| {shown} | {} | {} | {} | {} - {} | {:.0} % | {} | {} | {ratio:.3} | {:.3} - {:.3} |\n",
                    sp.grid[i].label(),
                    links_of(&sp.grid[i].knobs()).map_or("-".into(), |n| n.to_string()),
                    sci(c.median),
                    sci(c.min),
                    sci(c.max),
                    100.0 * c.spread(),
                    sci(sp.acc[i].err[0]),
                    sci(sp.acc[i].err[1]),
                    c.min / base.max,
                    c.max / base.min
                );
                (row, String::new())
            }
            Self::Extrapolated { x, ratio } => {
                let row = format!(
                    "| {shown} | none in the grid; extrapolated ({}) | {:.0} | {} (extrapolated) | | | | | {ratio:.3} | |\n",
                    x.group,
                    x.n_target,
                    sci(x.cost),
                );
                (row, extrapolation_note(shown, x))
            }
            Self::NoSequence => (
                format!("| {shown} | none in the grid, no N-sequence to extrapolate | | | | | | | | |\n"),
                String::new(),
            ),
            Self::NoBase => (
                format!("| {shown} | n/a (no rotating-basis setting reaches the target) | | | | | | | | |\n"),
                String::new(),
            ),
            Self::NoSetting => (
                format!("| {shown} | none in the grid reaches the target | | | | | | | | |\n"),
                String::new(),
            ),
        }
    }
}

/// How an extrapolation was made, for the note below the table.
fn extrapolation_note(shown: &str, x: &Extrapolation) -> String {
    let limit = if shown == "MuJoCo chain" && x.n_target > flexhub_mujoco::MAX_LINKS as f64 {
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
        series.push(Series {
            label: g,
            points: cost_curve(sp, (0..sp.grid.len()).filter(same)),
            scatter: false,
        });
    }
    let modal_static = cost_curve(sp, (0..sp.grid.len()).filter(|&i| sp.is_modal(i) && sp.is_static(i)));
    let front = front_of(modal_static.into_iter(), |p| p.1);
    series.push(Series {
        label: "modal beam, static basis: Pareto front".into(),
        points: front,
        scatter: false,
    });
    let title = "eta = 10 in-plane, link chains: error vs cost (each curve: links N)";
    ERROR_VS_COST.draw(&report.path("speed_chains.svg"), title, &series)
}

/// Writes `timing_headline.csv` and `speed_chains.svg`; returns the
/// headline's Markdown.
pub(super) fn write(report: &Report, sp: &Speed, flexhub: Flexhub) -> Result<String, ReportError> {
    plot(report, sp)?;
    let lines = LINES.map(|(pick, _)| Line::of(sp, pick, flexhub));
    let cost = |i: Option<usize>| i.and_then(|i| sp.cost[i]).map_or(f64::NAN, |c| c.median);
    let to_static = cost(flexhub.rotating) / cost(flexhub.static_basis);
    let rows: Vec<HeadlineRow> =
        lines.iter().zip(LINES).filter_map(|(l, (_, name))| l.row(sp, name, to_static)).collect();
    report.rows("timing_headline.csv", &rows)?;
    let mut md = format!(
        "**Headline: CPU time to reach <= {} % error on omega_1 and omega_2** (eta = 10, in-plane; thread CPU \
         seconds per simulated second of the cheapest setting that reaches it; all measured in this run; {}). \
         The rotating basis is built from the exact modes at this very eta (exact in space by construction: \
         what a basis tuned to the spin rate can do); the static basis uses the non-rotating modes and knows \
         nothing of the spin rate; each rapier-hooked line runs exactly the settings of the standalone line \
         below it through the plugin on a kinematic hub:\n\n",
        100.0 * TARGET,
        sp.machine
    );
    md.push_str("| family | cheapest setting | N | CPU s / sim s (median) | min - max over reps | spread | err omega_1 | err omega_2 | ratio to rotating basis (median) | ratio range |\n|---|---|---|---|---|---|---|---|---|---|\n");
    let base = flexhub.rotating.and_then(|i| sp.cost[i]).unwrap_or(Timing::NONE);
    let mut notes = String::new();
    for (line, (_, name)) in lines.iter().zip(LINES) {
        let (row, note) = line.text(sp, name, base);
        md.push_str(&row);
        notes.push_str(&note);
    }
    let _ = writeln!(md, "\n{notes}");
    md.push_str(&ratio_text(&lines, to_static));
    md.push_str("![link chains: error vs cost](speed_chains.svg)\n\n");
    Ok(md)
}

/// The ratio sentences: every line's cost over the rotating basis' line
/// and over the static basis' line (`to_static` converts the first into
/// the second).
fn ratio_text(lines: &[Line; 6], to_static: f64) -> String {
    let rt = |x: f64| if x >= 100.0 { format!("{x:.0}") } else { format!("{x:.3}") };
    let names: Vec<&str> = LINES.iter().map(|(_, name)| *name).collect();
    let ratios: Option<Vec<f64>> = lines.iter().map(Line::ratio).collect();
    let Some(ratios) = ratios else {
        return "Not every line has a cost in this run: no ratio sentence.\n\n".into();
    };
    let join = |f: f64| ratios.iter().map(|r| rt(r * f)).collect::<Vec<_>>().join(" : ");
    format!(
        "**Cost ratios** (CPU time per simulated second at <= {} % on both frequencies), {}:\n\n\
         * to the rotating basis: {}\n* to the static basis: {}\n\n",
        100.0 * TARGET,
        names.join(" : "),
        join(1.0),
        join(to_static),
    )
}
