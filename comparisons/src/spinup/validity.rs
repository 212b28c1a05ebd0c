//! Regions of validity (issue 16 item 5): the hierarchy's rungs on the
//! drooping blade and where each model's error stays below each level, in
//! deflection over length, in `eta` and in the time step.
//!
//! The scenes are the Kane spin-up under gravity `gamma g` along the spin
//! axis (normal to the plane of rotation, `models/drooping_blade.toml` at
//! `gamma = 1`), released straight and at rest: the blade droops while it
//! spins up, and the droop couples into the plane of rotation. With
//! `gamma = 0` they are the Kane case of [`super::hierarchy`], whose rows
//! are reused. The truth at each scene is the reference beam's in-plane and
//! out-of-plane peaks, Richardson-extrapolated in elements (doubling, at 1
//! ms, order measured) plus the step correction (halving steps at the
//! coarsest mesh), with the extrapolations' own error estimates
//! ([`richardson`]). A setting's error bound is the larger over the two
//! peaks of `|peak - truth| / |truth|` plus the truth's relative error
//! estimate. The deflection of a scene is the larger truth peak over the
//! length, and `eta = Omega_s sqrt(rhoA l^4 / EI)`.

use super::converged::{richardson, ConvergedRow, Limit};
use super::hierarchy::{cost_cell, Costs, HierarchyRow, LEVELS};
use super::{peak, ConvergenceRow, OMEGA_S};
use crate::cells::{Num, Value};
use crate::common::{progress, sci};
use crate::families::{fmt_dt, Family, FamilyError, ModalBeam, ReferenceFamily};
use crate::output::{md_row, Report};
use crate::{ReportError, ReportOptions};
use flexhub_beam::{Basis, Model, Scene, SpinUpRow};
use rayon::prelude::*;
use serde::Serialize;

/// Gravity along the spin axis, as multiples of [`G`].
pub const GRAVITY_SCALES: [f64; 3] = [0.1, 0.3, 1.0];
/// Standard gravity \[m/s^2\].
pub const G: f64 = 9.81;
/// The knobs cell of a scene's truth row.
pub(super) const TRUTH_KNOBS: &str = "reference: elements extrapolated plus the step correction";

/// The modal settings run on the drooping scenes: settings of the
/// hierarchy (same labels and knobs, so its timings are theirs).
pub(super) fn rungs() -> Vec<Box<dyn Family>> {
    let modal = |model, n, basis| Box::new(ModalBeam::new(model, n).basis(basis)) as Box<dyn Family>;
    vec![
        modal(Model::Linear, 4, Basis::Static),
        modal(Model::Stiffened, 4, Basis::Static),
        modal(Model::Stiffened, 8, Basis::Static),
        modal(Model::Stiffened, 8, Basis::Enriched),
        modal(Model::SecondOrder, 4, Basis::Static),
        modal(Model::SecondOrder, 8, Basis::Static),
        modal(Model::SecondOrder, 4, Basis::Enriched),
        modal(Model::SecondOrder, 8, Basis::Enriched),
    ]
}

/// The reference runs of the truth: elements doubling at 1 ms, then
/// the step halving at the coarsest mesh (the middle step is 1 ms).
pub(super) fn reference_runs(quick: bool) -> (Vec<ReferenceFamily>, Vec<ReferenceFamily>) {
    let ns: [usize; 3] = if quick { [4, 8, 16] } else { [8, 16, 32] };
    let space = ns.iter().map(|&elements| ReferenceFamily { elements, dt: 1e-3 }).collect();
    let time = [2e-3, 1e-3, 5e-4].iter().map(|&dt| ReferenceFamily { elements: ns[0], dt }).collect();
    (space, time)
}

/// The scene at gravity scale `gamma` and final spin `omega_s`.
fn scene(base: &Scene, gamma: f64, omega_s: f64) -> Scene {
    let mut s = base.with_omega_s(omega_s);
    s.spinup.gravity = [0.0, 0.0, -gamma * G];
    s
}

/// `(in-plane, out-of-plane)` peaks of a run: the signed values of largest magnitude.
fn peaks(rows: &[SpinUpRow], length: f64) -> (f64, f64) {
    let droop =
        rows.iter().map(|r| r.tip_outofplane).fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a });
    (peak(rows, length).value, droop)
}

/// One run's outcome: its two peaks, or why it failed.
type Outcome = Result<(f64, f64), FamilyError>;

/// One setting on one drooping scene (`validity_droop.csv`); the truth's
/// rows have setting `truth` and its error estimate as the bound.
#[derive(Serialize)]
struct DroopRow {
    gravity: Num,
    omega_s: Num,
    setting: String,
    knobs: String,
    peak_inplane: Value,
    peak_outofplane: Value,
    error_bound: Value,
    d_over_l: Value,
}

/// A peak's error bound against its truth: `|peak - truth| / |truth|`
/// plus the truth's relative error estimate.
pub(super) fn bound(truth: &Limit, peak: f64) -> f64 {
    (peak - truth.value).abs() / truth.value.abs() + truth.error / truth.value.abs()
}

/// The truth at one scene: both peaks with their absolute error estimates.
#[derive(Clone, Copy)]
struct Truth {
    inplane: Limit,
    outofplane: Limit,
}

impl Truth {
    fn bound(&self, (v, w): (f64, f64)) -> f64 {
        bound(&self.inplane, v).max(bound(&self.outofplane, w))
    }

    fn d_over_l(&self, length: f64) -> f64 {
        self.inplane.value.abs().max(self.outofplane.value.abs()) / length
    }
}

/// The truth of one peak from the reference runs of a scene (`space`
/// then `time`, as [`reference_runs`]): the elements' Richardson limit plus
/// the step correction, with the sum of both error estimates; `None` when
/// a run failed or a sequence does not converge.
pub(super) fn truth_of(space: &[Option<f64>], time: &[Option<f64>]) -> Option<Limit> {
    let all = |runs: &[Option<f64>]| runs.iter().copied().collect::<Option<Vec<f64>>>();
    let (s, t) = (richardson(&all(space)?)?, richardson(&all(time)?)?);
    // The step study's 1 ms point is the space study's coarsest.
    let at = space[0]?;
    Some(Limit { value: s.value + t.value - at, error: s.error + t.error, order: s.order })
}

/// Both peaks' truths ([`truth_of`]) from a scene's reference runs.
fn truth(space: &[Outcome], time: &[Outcome]) -> Option<Truth> {
    let pick = |runs: &[Outcome], f: fn(&(f64, f64)) -> f64| -> Vec<Option<f64>> {
        runs.iter().map(|r| r.as_ref().ok().map(f)).collect()
    };
    let one = |f: fn(&(f64, f64)) -> f64| truth_of(&pick(space, f), &pick(time, f));
    Some(Truth { inplane: one(|p| p.0)?, outofplane: one(|p| p.1)? })
}

/// Every setting's error on every drooping scene, the truth's rows among them.
struct Droop {
    rows: Vec<DroopRow>,
    /// `(gravity, omega_s, setting label, knobs, d/l, error bound)` of every modal setting and rigid.
    points: Vec<(f64, f64, String, String, f64, Option<f64>)>,
}

/// Runs every drooping scene (in parallel, in order) and forms the rows.
fn measure(base: &Scene, options: &ReportOptions) -> Droop {
    let settings = rungs();
    let (space, time) = reference_runs(options.quick);
    let mut jobs: Vec<(f64, f64, &dyn Family)> = Vec::new();
    for &gamma in &GRAVITY_SCALES {
        for &w in &OMEGA_S {
            jobs.extend(settings.iter().map(|s| (gamma, w, s.as_ref())));
            jobs.extend(space.iter().chain(&time).map(|s| (gamma, w, s as &dyn Family)));
        }
    }
    let length = base.beam.length;
    let bar = progress(options, jobs.len(), "3 drooping blade runs");
    let runs: Vec<Outcome> = jobs
        .par_iter()
        .map(|&(gamma, w, f)| {
            let r = f.spinup(&scene(base, gamma, w)).map(|rows| peaks(&rows, length));
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    let (mut rows, mut points) = (Vec::new(), Vec::new());
    let per_scene = settings.len() + space.len() + time.len();
    for (k, chunk) in runs.chunks(per_scene).enumerate() {
        let (gamma, w) = (jobs[k * per_scene].0, jobs[k * per_scene].1);
        let (modal, refs) = chunk.split_at(settings.len());
        let truth = truth(&refs[..space.len()], &refs[space.len()..]);
        let d = truth.map(|t| t.d_over_l(length));
        let row = |setting: String, knobs: String, p: Option<(f64, f64)>, bound: Option<f64>| DroopRow {
            gravity: Num(gamma * G),
            omega_s: Num(w),
            setting,
            knobs,
            peak_inplane: Value::or(p.map(|p| p.0), "error"),
            peak_outofplane: Value::or(p.map(|p| p.1), "error"),
            error_bound: Value::or_na(bound),
            d_over_l: Value::or_na(d),
        };
        let t = truth.map(|t| (t.inplane.value, t.outofplane.value));
        let rel = truth.map(|t| {
            (t.inplane.error / t.inplane.value.abs()).max(t.outofplane.error / t.outofplane.value.abs())
        });
        rows.push(row("truth".into(), TRUTH_KNOBS.into(), t, rel));
        for (f, r) in space.iter().chain(&time).zip(refs) {
            rows.push(row(f.label(), f.knobs(), r.as_ref().ok().copied(), None));
        }
        let rigid = truth.map(|t| t.bound((0.0, 0.0)));
        rows.push(row("rigid".into(), String::new(), Some((0.0, 0.0)), rigid));
        points.push((gamma, w, "rigid".into(), String::new(), d.unwrap_or(f64::NAN), rigid));
        for (f, r) in settings.iter().zip(modal) {
            let p = r.as_ref().ok().copied();
            let bound = truth.zip(p).map(|(t, p)| t.bound(p));
            rows.push(row(f.label(), f.knobs(), p, bound));
            points.push((gamma, w, f.label(), f.knobs(), d.unwrap_or(f64::NAN), bound));
        }
    }
    Droop { rows, points }
}

/// One region (`validity_regions.csv`): for a setting and a level, the
/// largest deflection over length at one `Omega_s` (`axis = d/l`), or the
/// largest step of a step study at every `Omega_s` (`axis = dt`).
#[derive(Serialize)]
struct RegionRow {
    setting: String,
    knobs: String,
    level: Num,
    axis: &'static str,
    omega_s: Value,
    eta: Value,
    /// The largest value of the axis up to which every point is below the
    /// level, `none` when the smallest one is not.
    largest: Value,
}

/// The largest `d/l` up to which every point of `points` (`(d/l, error)`)
/// is at or below `level`; `None` when the smallest one is not.
fn largest_below(points: &mut [(f64, Option<f64>)], level: f64) -> Option<f64> {
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points.iter().take_while(|p| p.1.is_some_and(|e| e <= level)).last().map(|p| p.0)
}

/// The regions in `d/l` per setting, level and `Omega_s`, from the
/// drooping scenes and the Kane case (`gamma = 0`, the hierarchy's rows).
fn deflection_regions(
    droop: &Droop,
    kane: &[HierarchyRow],
    limits: &[ConvergedRow],
    base: &Scene,
) -> Vec<RegionRow> {
    let time_scale = (base.beam.rho_a * base.beam.length.powi(4) / base.beam.ei).sqrt();
    let mut names: Vec<(String, String)> = Vec::new();
    for p in &droop.points {
        if !names.iter().any(|n| n.0 == p.2 && n.1 == p.3) {
            names.push((p.2.clone(), p.3.clone()));
        }
    }
    let mut out = Vec::new();
    for (setting, knobs) in &names {
        for level in LEVELS {
            for &w in &OMEGA_S {
                let mut pts: Vec<(f64, Option<f64>)> = droop
                    .points
                    .iter()
                    .filter(|p| p.1 == w && &p.2 == setting && &p.3 == knobs)
                    .map(|p| (p.4, p.5))
                    .collect();
                let kane_truth = limits
                    .iter()
                    .find(|r| r.omega_s.0 == w && r.family == "reference beam")
                    .and_then(|r| r.peak_tip.num());
                let kane_err = kane
                    .iter()
                    .find(|r| r.omega_s.0 == w && &r.setting == setting && &r.knobs == knobs)
                    .and_then(|r| r.error_bound.num());
                if let Some(t) = kane_truth {
                    pts.push((t.abs() / base.beam.length, kane_err));
                }
                out.push(RegionRow {
                    setting: setting.clone(),
                    knobs: knobs.clone(),
                    level: Num(level),
                    axis: "d/l",
                    omega_s: Value::Num(w),
                    eta: Value::Num(w * time_scale),
                    largest: Value::or(largest_below(&mut pts, level), "none"),
                });
            }
        }
    }
    out
}

/// The step studies of the Kane case and the model they step.
const STEP_STUDIES: [&str; 4] = ["dt", "dt (second order)", "dt (hooked)", "dt (reference)"];

/// The regions in `dt`: per step study and level, the largest step whose
/// Kane peak error bound (as the hierarchy's) stays below the level at
/// every `Omega_s`.
fn step_regions(conv: &[ConvergenceRow], limits: &[ConvergedRow]) -> Vec<RegionRow> {
    let truth = |w: f64| {
        let r = limits.iter().find(|r| r.omega_s.0 == w && r.family == "reference beam")?;
        Some((r.peak_tip.num()?, r.error_estimate.num()?))
    };
    let mut out = Vec::new();
    for knob in STEP_STUDIES {
        let study: Vec<&ConvergenceRow> = conv.iter().filter(|r| r.knob == knob).collect();
        let Some(first) = study.first() else { continue };
        for level in LEVELS {
            let mut pts: Vec<(f64, Option<f64>)> = Vec::new();
            for r in study.iter().filter(|r| r.omega_s.0 == OMEGA_S[0]) {
                let worst = OMEGA_S.iter().try_fold(0.0_f64, |acc, &w| {
                    let (t, e) = truth(w)?;
                    let p = study.iter().find(|c| c.omega_s.0 == w && c.knobs == r.knobs)?.peak_tip.num()?;
                    Some(acc.max((p - t).abs() / t.abs() + e / t.abs()))
                });
                pts.push((r.dt, worst));
            }
            let largest = largest_below(&mut pts, level);
            out.push(RegionRow {
                setting: format!("{} ({knob})", first.setting),
                knobs: first.knobs.clone(),
                level: Num(level),
                axis: "dt",
                omega_s: Value::Text("all".into()),
                eta: Value::Text("all".into()),
                largest: Value::or(largest, "none"),
            });
        }
    }
    out
}

/// The drooping blade's table (gravity 1 g): every setting's error bound
/// at each `Omega_s` and its cost from the hierarchy's timings.
fn droop_table(droop: &Droop, costs: &Costs) -> String {
    let mut md = String::from(
        "| setting | err Omega_s = 4 | err 6 | err 10 | d/l (truth) at 4 / 6 / 10 | CPU s / sim s (hierarchy) |\n|---|---|---|---|---|---|\n",
    );
    let at_one_g: Vec<_> = droop.points.iter().filter(|p| p.0 == 1.0).collect();
    let mut names: Vec<(&str, &str)> = Vec::new();
    for p in &at_one_g {
        if !names.iter().any(|n| n.0 == p.2 && n.1 == p.3) {
            names.push((&p.2, &p.3));
        }
    }
    for (setting, knobs) in names {
        let mine = |w: f64| at_one_g.iter().find(|p| p.1 == w && p.2 == setting && p.3 == knobs);
        let errs: Vec<String> =
            OMEGA_S.iter().map(|&w| mine(w).and_then(|p| p.5).map_or("n/a".into(), sci)).collect();
        let d: Vec<String> =
            OMEGA_S.iter().map(|&w| mine(w).map_or("n/a".into(), |p| format!("{:.3}", p.4))).collect();
        let cost = cost_cell(costs, setting, knobs);
        let mut cells = vec![setting.to_string()];
        cells.extend(errs);
        cells.push(d.join(" / "));
        cells.push(cost);
        md_row(&mut md, &cells);
    }
    md
}

/// The regions in Markdown: per setting, its largest `d/l` at each
/// `Omega_s` for each level; then the step studies' largest `dt`.
fn region_tables(regions: &[RegionRow]) -> String {
    let eta = |w: f64| {
        regions
            .iter()
            .find(|r| r.axis == "d/l" && r.omega_s.num() == Some(w))
            .and_then(|r| r.eta.num())
            .map_or("n/a".into(), |e| format!("{e:.2}"))
    };
    let etas: Vec<String> = OMEGA_S.iter().map(|&w| eta(w)).collect();
    let mut md = format!(
        "Largest d/l at Omega_s = 4 / 6 / 10 rad/s (eta = {}):\n\n\
         | setting | below 1e-2 | below 1e-3 | below 1e-4 |\n|---|---|---|---|\n",
        etas.join(" / ")
    );
    let cell = |v: &Value| v.num().map_or("none".into(), |x| format!("{x:.3}"));
    let mut seen: Vec<(&str, &str)> = Vec::new();
    for r in regions.iter().filter(|r| r.axis == "d/l") {
        if seen.iter().any(|s| s.0 == r.setting && s.1 == r.knobs) {
            continue;
        }
        seen.push((&r.setting, &r.knobs));
        let mut cells = vec![r.setting.clone()];
        for level in LEVELS {
            let at: Vec<String> = OMEGA_S
                .iter()
                .map(|&w| {
                    regions
                        .iter()
                        .find(|x| {
                            x.axis == "d/l"
                                && x.level.0 == level
                                && x.setting == r.setting
                                && x.knobs == r.knobs
                                && x.omega_s.num() == Some(w)
                        })
                        .map_or("n/a".into(), |x| cell(&x.largest))
                })
                .collect();
            cells.push(at.join(" / "));
        }
        md_row(&mut md, &cells);
    }
    md.push_str("\n| step study | largest dt below 1e-2 | below 1e-3 | below 1e-4 |\n|---|---|---|---|\n");
    let mut studies: Vec<&str> = Vec::new();
    for r in regions.iter().filter(|r| r.axis == "dt") {
        if !studies.contains(&r.setting.as_str()) {
            studies.push(&r.setting);
        }
    }
    for s in studies {
        let mut cells = vec![s.to_string()];
        for level in LEVELS {
            let v = regions.iter().find(|r| r.axis == "dt" && r.setting == s && r.level.0 == level);
            cells.push(v.map_or("n/a".into(), |r| r.largest.num().map_or("none".into(), fmt_dt)));
        }
        md_row(&mut md, &cells);
    }
    md
}

/// Runs the drooping scenes, writes `validity_droop.csv` and
/// `validity_regions.csv`, and returns the text.
///
/// # Errors
/// A CSV could not be written.
pub(super) fn write(
    report: &Report,
    base: &Scene,
    options: &ReportOptions,
    kane: &[HierarchyRow],
    conv: &[ConvergenceRow],
    limits: &[ConvergedRow],
    costs: &Costs,
) -> Result<String, ReportError> {
    let droop = measure(base, options);
    let mut regions = deflection_regions(&droop, kane, limits, base);
    regions.extend(step_regions(conv, limits));
    report.rows("validity_droop.csv", &droop.rows)?;
    report.rows("validity_regions.csv", &regions)?;
    let (space, time) = reference_runs(options.quick);
    let names = |v: &[ReferenceFamily]| {
        v.iter().map(|f| format!("{} at {}", f.label(), fmt_dt(f.dt))).collect::<Vec<_>>().join(", ")
    };
    let mut md = format!(
        "**The drooping blade and the regions of validity** (`validity_droop.csv`, `validity_regions.csv`; \
         `models/drooping_blade.toml` at 1 g): the same spin-ups under gravity `gamma g` along the spin axis, \
         gamma = {}, g = {G} m/s^2, released straight and at rest, so the blade droops while it spins up and \
         the droop couples into the plane of rotation. Truth: the reference beam's in-plane and out-of-plane \
         peaks, Richardson in elements ({}) plus the step correction ({}), each with its error estimate. A \
         setting's error bound is the larger over both peaks of `|peak - truth| / |truth|` plus the truth's \
         relative error estimate; d/l is the larger truth peak over the length. The costs are the hierarchy \
         table's (the same settings at constant spin without gravity: a step's cost depends on the model and \
         n; the Newton iterations of the second-order model under a large droop are not timed here). \
         At 1 g:\n\n",
        GRAVITY_SCALES.map(|g| g.to_string()).join(", "),
        names(&space),
        names(&time),
    );
    md.push_str(&droop_table(&droop, costs));
    md.push_str(
        "\n**Regions of validity**, computed from the drooping scenes and the Kane case above (gamma = 0): for \
         each setting and level, the largest d/l up to which every scene at that Omega_s has its error bound \
         below the level (`none`: not even the smallest); then, for each step study of the Kane case, the \
         largest step whose error bound stays below the level at all three rates (it includes the setting's \
         own model and basis error at n = 4).\n\n",
    );
    md.push_str(&region_tables(&regions));
    md.push('\n');
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_region_ends_at_the_first_point_above_the_level() {
        let mut pts = vec![(0.2, Some(5e-3)), (0.04, Some(1e-4)), (0.1, Some(2e-3)), (0.06, Some(5e-4))];
        assert_eq!(largest_below(&mut pts, 1e-3), Some(0.06));
        assert_eq!(largest_below(&mut pts, 1e-2), Some(0.2));
        assert_eq!(largest_below(&mut pts, 1e-5), None);
        // A failed run (no error) ends the region too.
        let mut gap = vec![(0.01, Some(1e-6)), (0.02, None), (0.03, Some(1e-6))];
        assert_eq!(largest_below(&mut gap, 1e-3), Some(0.01));
    }

    #[test]
    fn the_bound_is_the_worse_of_both_peaks_plus_the_truths_error() {
        let lim = |value, error| Limit { value, error, order: None };
        let t = Truth { inplane: lim(-1.0, 1e-4), outofplane: lim(-2.0, 0.0) };
        assert!((t.bound((-1.001, -2.0)) - 1.1e-3).abs() < 1e-12);
        assert!((t.bound((-1.0, -2.01)) - 5e-3).abs() < 1e-12);
        assert!((t.d_over_l(10.0) - 0.2).abs() < 1e-15);
    }
}
