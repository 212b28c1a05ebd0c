//! Section 3: the Kane-Ryan-Banerjee spin-up (`models/kane.toml`) at
//! `Omega_s` = 4, 6, 10 rad/s: tip deflection against time, the peak
//! deflection table, its convergence in each knob, and each family's
//! converged peak against the reference beam ([`converged`]).

mod animation;
mod converged;
mod extremes;
mod hierarchy;
mod validity;

use crate::cells::{Num, Value};
use crate::common::{progress, sci};
use crate::families::{fmt_dt, kane_scene, settings, Description, Family, FamilyError};
use crate::output::{md_row, Report};
use crate::plot::{lines, Scale, Series};
use crate::{ReportError, ReportOptions};
use flexhub_beam::{Scene, SpinUpRow};
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;

/// Final spin rates of the manoeuvre \[rad/s\].
pub const OMEGA_S: [f64; 3] = [4.0, 6.0, 10.0];

/// Peak of a run: the row of largest `|tip_inplane|`, and whether it left
/// the range where a small-deflection model means anything (`|tip| > l`).
#[derive(Debug, Clone, Copy)]
struct Peak {
    value: f64,
    time: f64,
    end: f64,
    exceeds_length_at: Option<f64>,
}

fn peak(rows: &[SpinUpRow], length: f64) -> Peak {
    let mut best = rows[0];
    for r in rows {
        if r.tip_inplane.abs() > best.tip_inplane.abs() {
            best = *r;
        }
    }
    Peak {
        value: best.tip_inplane,
        time: best.t,
        end: rows[rows.len() - 1].tip_inplane,
        exceeds_length_at: rows.iter().find(|r| r.tip_inplane.abs() > length).map(|r| r.t),
    }
}

/// One sample of a spin-up curve (`spinup_tip.csv`).
#[derive(Serialize)]
struct TipRow {
    omega_s: Num,
    family: &'static str,
    setting: String,
    knobs: String,
    t: Num,
    tip_inplane: Num,
    tip_axial: Num,
}

/// The peak of one spin-up curve, or why it failed (`spinup_peaks.csv`).
#[derive(Serialize)]
struct PeakRow {
    omega_s: Num,
    family: &'static str,
    setting: String,
    knobs: String,
    /// The peak, or `error`.
    peak_tip: Value,
    t_peak: Value,
    tip_t_end: Value,
    /// The first time `|tip| > l`, `never`, or the error's text.
    exceeds_length_at: Value,
}

/// One point of a convergence study (`spinup_convergence.csv`).
#[derive(Serialize)]
struct ConvergenceRow {
    omega_s: Num,
    knob: &'static str,
    family: &'static str,
    setting: String,
    knobs: String,
    /// The peak, or `error`.
    peak_tip: Value,
    /// Difference to the previous, coarser setting.
    change: Value,
    /// Ratio of successive changes.
    ratio: Value,
    /// The knob's value as the README shows it.
    #[serde(skip)]
    value: String,
    /// The setting's time step \[s\] (the step studies' knob).
    #[serde(skip)]
    dt: f64,
}

type Run = Result<Vec<SpinUpRow>, FamilyError>;

/// Every run of the section: per `OMEGA_S`, the curves, then each study's settings.
struct Runs<'a> {
    curves: &'a [Box<dyn Family>],
    studies: &'a [(&'static str, Vec<Box<dyn Family>>)],
    runs: Vec<Run>,
}

impl Runs<'_> {
    fn per_omega(&self) -> usize {
        self.curves.len() + self.studies.iter().map(|(_, l)| l.len()).sum::<usize>()
    }

    fn run(&self, w: usize, j: usize) -> &Run {
        &self.runs[w * self.per_omega() + j]
    }
}

/// Runs every curve and study setting at every `Omega_s`, in parallel, in
/// order; a setting listed twice (a curve that is also a study point) runs once.
fn measure<'a>(
    base: &Scene,
    curves: &'a [Box<dyn Family>],
    studies: &'a [(&'static str, Vec<Box<dyn Family>>)],
    options: &ReportOptions,
) -> Runs<'a> {
    let mut jobs: Vec<(usize, &dyn Family)> = Vec::new();
    for w in 0..OMEGA_S.len() {
        jobs.extend(curves.iter().map(|c| (w, c.as_ref())));
        for (_, list) in studies {
            jobs.extend(list.iter().map(|s| (w, s.as_ref())));
        }
    }
    let key = |&(w, f): &(usize, &dyn Family)| format!("{w}|{}|{}", f.family(), f.knobs());
    let mut unique: Vec<usize> = Vec::new();
    let slot: Vec<usize> = jobs
        .iter()
        .enumerate()
        .map(|(j, job)| match unique.iter().position(|&u| key(&jobs[u]) == key(job)) {
            Some(p) => p,
            None => {
                unique.push(j);
                unique.len() - 1
            }
        })
        .collect();
    let bar = progress(options, unique.len(), "3 spin-up runs");
    let computed: Vec<Run> = unique
        .par_iter()
        .map(|&j| {
            let (w, f) = jobs[j];
            let r = f.spinup(&base.with_omega_s(OMEGA_S[w]));
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    Runs { curves, studies, runs: slot.iter().map(|&u| computed[u].clone()).collect() }
}

/// The curves' samples and peaks, in order.
fn curve_rows(runs: &Runs<'_>, length: f64) -> (Vec<TipRow>, Vec<PeakRow>) {
    let (mut tips, mut peaks) = (Vec::new(), Vec::new());
    for (w, &omega_s) in OMEGA_S.iter().enumerate() {
        for (j, c) in runs.curves.iter().enumerate() {
            let Description { family, label: setting, knobs, .. } = c.describe();
            let row = |peak_tip, t_peak, tip_t_end, exceeds_length_at| PeakRow {
                omega_s: Num(omega_s),
                family,
                setting: setting.clone(),
                knobs: knobs.clone(),
                peak_tip,
                t_peak,
                tip_t_end,
                exceeds_length_at,
            };
            match runs.run(w, j) {
                Ok(rows) => {
                    tips.extend(rows.iter().map(|r| TipRow {
                        omega_s: Num(omega_s),
                        family,
                        setting: setting.clone(),
                        knobs: knobs.clone(),
                        t: Num(r.t),
                        tip_inplane: Num(r.tip_inplane),
                        tip_axial: Num(r.tip_axial),
                    }));
                    let pk = peak(rows, length);
                    peaks.push(row(
                        Value::Num(pk.value),
                        Value::Num(pk.time),
                        Value::Num(pk.end),
                        Value::or(pk.exceeds_length_at, "never"),
                    ));
                }
                Err(e) => peaks.push(row(
                    Value::Text("error".into()),
                    Value::or_na(None),
                    Value::or_na(None),
                    Value::Text(e.to_string()),
                )),
            }
        }
    }
    (tips, peaks)
}

/// The convergence studies: per knob, per `Omega_s`, coarse to fine.
fn convergence_rows(runs: &Runs<'_>, length: f64) -> Vec<ConvergenceRow> {
    let mut rows = Vec::new();
    let mut offset = runs.curves.len();
    for (knob, list) in runs.studies {
        for (w, &omega_s) in OMEGA_S.iter().enumerate() {
            let (mut prev, mut prev_change): (Option<f64>, Option<f64>) = (None, None);
            for (j, s) in list.iter().enumerate() {
                let (peak_v, change, ratio) = match runs.run(w, offset + j) {
                    Ok(r) => {
                        let p = peak(r, length).value;
                        let change = prev.map(|q| p - q);
                        let ratio = match (prev_change, change) {
                            (Some(a), Some(b)) if b != 0.0 => Some(a / b),
                            _ => None,
                        };
                        (prev, prev_change) = (Some(p), change);
                        (Some(p), change, ratio)
                    }
                    Err(_) => (None, None, None),
                };
                rows.push(ConvergenceRow {
                    omega_s: Num(omega_s),
                    knob,
                    family: s.family(),
                    setting: s.label(),
                    knobs: s.knobs(),
                    peak_tip: Value::or(peak_v, "error"),
                    change: Value::or_na(change),
                    ratio: Value::or_na(ratio),
                    value: if knob.starts_with("dt") { fmt_dt(s.dt()) } else { s.label() },
                    dt: s.dt(),
                });
            }
        }
        offset += list.len();
    }
    rows
}

fn intro(base: &Scene, options: &ReportOptions) -> String {
    let length = base.beam.length;
    format!(
        "## 3. The Kane-Ryan-Banerjee spin-up\n\n\
         Scene `models/kane.toml` (l = {} m, rhoA = {} kg/m, EI = {} N m^2, no tip mass, no hub; first \
         non-rotating frequency {:.4} rad/s), spin-up `Omega(t) = (Omega_s/T_s)(t - (T_s/2 pi) sin(2 pi t/T_s))` \
         for t < T_s = {} s, then constant, to t = {} s, for Omega_s = 4, 6, 10 rad/s — all three above the first \
         frequency, where the conventional model diverges. Tip deflection in the direction of rotation \
         (negative: a lag), sampled every 0.01 s. Command: `flexhub report{}` (section 3); one run: \
         `flexhub spinup --model stiffened --omega-s 6 --modes 4 --dt 0.001`. Link chains: the MuJoCo 2.2.2 \
         chain (`flexhub_mujoco::spinup`: hub on a servo with a 1e8 armature, semi-implicit Euler at {} of \
         its stability limit 2/omega_max, rounded down to a divisor of 0.01 s) and the rapier chain \
         (`flexhub_rapier_chain::spinup`: kinematic hub joint, implicit springs, f32, dt = {} s), both with 32 links \
         on the curves; the rapier-hooked beam (`families::hooked::experiments::hook_spinup`: Stiffened, n = 4, 1 ms, on \
         a position-based kinematic rapier hub prescribed the same Omega(t); it must match the standalone \
         beam to round-off). Data: `spinup_tip.csv`, `spinup_peaks.csv`, `spinup_convergence.csv`.\n\n",
        base.beam.length,
        base.beam.rho_a,
        base.beam.ei,
        3.516015268500152 * (base.beam.ei / (base.beam.rho_a * length.powi(4))).sqrt(),
        base.spinup.t_s,
        base.spinup.t_end,
        if options.quick { " --quick" } else { "" },
        settings::MUJOCO_SPINUP_LIMIT,
        settings::RAPIER_DT
    )
}

/// The peak table in Markdown.
fn peak_table(peaks: &[PeakRow], length: f64) -> String {
    let mut md = String::from(
        "| Omega_s [rad/s] | setting | peak tip [m] | at t [s] | tip at t_end [m] | verdict |\n|---|---|---|---|---|---|\n",
    );
    for p in peaks {
        let omega_s = p.omega_s.0;
        let label = &p.setting;
        match (p.peak_tip.num(), &p.exceeds_length_at) {
            (Some(value), at) => {
                let verdict = match at.num() {
                    Some(t) => format!("diverged: |tip| > l = {length} m from t = {t:.2} s"),
                    None => "bounded".into(),
                };
                let _ = writeln!(
                    md,
                    "| {omega_s} | {label} | {} | {:.2} | {} | {verdict} |",
                    sig(value),
                    p.t_peak.num().unwrap_or(f64::NAN),
                    sig(p.tip_t_end.num().unwrap_or(f64::NAN))
                );
            }
            (None, Value::Text(e)) => {
                let _ = writeln!(md, "| {omega_s} | {label} | error: {e} | | | |");
            }
            (None, Value::Num(_)) => {}
        }
    }
    md
}

/// The curve plots (one per `Omega_s`, clipped at three times the Stiffened
/// peak) and the log plot of every curve; returns the README's image line.
fn curve_plots(
    report: &Report,
    tips: &[TipRow],
    peaks: &[PeakRow],
    length: f64,
) -> Result<String, ReportError> {
    let mut log_series = Vec::new();
    let mut images = String::new();
    for &omega_s in &OMEGA_S {
        let at = |p: &PeakRow| p.omega_s.0 == omega_s;
        let bound = peaks
            .iter()
            .filter(|p| at(p) && p.setting.starts_with("Stiffened"))
            .filter_map(|p| p.peak_tip.num())
            .fold(0.0_f64, |b, v| b.max(v.abs()));
        let clip = if bound > 0.0 { 3.0 * bound } else { length };
        let mut series = Vec::new();
        let mut curves: Vec<(&str, Vec<(f64, f64)>)> = Vec::new();
        for p in peaks.iter().filter(|p| at(p) && p.peak_tip.num().is_some()) {
            let rows: Vec<&TipRow> = tips
                .iter()
                .filter(|r| r.omega_s.0 == omega_s && r.knobs == p.knobs && r.family == p.family)
                .collect();
            let left = rows.iter().find(|r| r.tip_inplane.0.abs() > clip).map(|r| r.t.0);
            let points: Vec<(f64, f64)> = rows
                .iter()
                .take_while(|r| r.tip_inplane.0.abs() <= clip)
                .map(|r| (r.t.0, r.tip_inplane.0))
                .collect();
            let label = match left {
                Some(t) => format!("{} (off the plot from t = {t:.2} s)", p.setting),
                None => p.setting.clone(),
            };
            curves.push((&p.setting, points.clone()));
            series.push(Series { label, points, scatter: false });
            log_series.push(Series {
                label: format!("{}, Omega_s = {omega_s}", p.setting),
                points: rows.iter().map(|r| (r.t.0, r.tip_inplane.0.abs())).collect(),
                scatter: false,
            });
        }
        let file = format!("spinup_tip_Os{omega_s}.svg");
        let title = format!("Kane spin-up, Omega_s = {omega_s} rad/s: in-plane tip deflection");
        time_plot(report, &file, &title, ("tip deflection [m]", Scale::Linear), &series)?;
        let _ = write!(images, "![spin-up Omega_s = {omega_s}]({file}) ");
        if let Some(diff) = difference_plot(report, omega_s, &curves)? {
            let _ = write!(images, "![difference to Stiffened, Omega_s = {omega_s}]({diff}) ");
        }
    }
    let title = "Kane spin-up: |tip deflection|, log scale";
    time_plot(report, "spinup_tip_log.svg", title, ("|tip deflection| [m]", Scale::Log), &log_series)?;
    Ok(format!("\n{images}![spin-up, log scale](spinup_tip_log.svg)\n"))
}

/// The curves lie on top of each other at plot scale: each curve minus
/// the first Stiffened one, at the times both have (within the clip),
/// drawn to `spinup_diff_Os{omega_s}.svg`; `None` without a Stiffened curve.
fn difference_plot(
    report: &Report,
    omega_s: f64,
    curves: &[(&str, Vec<(f64, f64)>)],
) -> Result<Option<String>, ReportError> {
    let Some((reference, base)) = curves.iter().find(|c| c.0.starts_with("Stiffened")) else {
        return Ok(None);
    };
    let at = |t: f64| base.iter().find(|p| (p.0 - t).abs() <= 1e-9 * t.abs().max(1.0)).map(|p| p.1);
    let series: Vec<Series> = curves
        .iter()
        .filter(|c| c.0 != *reference)
        .map(|(label, points)| Series {
            label: format!("{label} - {reference}"),
            points: points.iter().filter_map(|&(t, y)| Some((t, y - at(t)?))).collect(),
            scatter: false,
        })
        .collect();
    let file = format!("spinup_diff_Os{omega_s}.svg");
    let title = format!("Kane spin-up, Omega_s = {omega_s} rad/s: tip deflection minus {reference}'s");
    time_plot(report, &file, &title, ("difference [m]", Scale::Linear), &series)?;
    Ok(Some(file))
}

/// A plot against time, `t [s]` on a linear axis, into `file` of the report.
fn time_plot(
    report: &Report,
    file: &str,
    title: &str,
    y: (&str, Scale),
    series: &[Series],
) -> Result<(), ReportError> {
    lines(&report.path(file), title, ("t [s]", Scale::Linear), y, series)
}

/// The convergence table in Markdown.
fn convergence_table(rows: &[ConvergenceRow]) -> String {
    let mut md = format!(
        "**Convergence of the peak** (`spinup_convergence.csv`): peak in-plane tip deflection per knob: for \
         the Stiffened modal beam n and dt, all else at n = 4, dt = 1 ms (the driver rounds dt down to a \
         divisor of the 0.01 s output interval) and the same dt sequence for the beam through the rapier \
         hook; for the chains the number of links N (MuJoCo at {} of the \
         Euler limit, rapier at {} s). `change` is the difference to the previous, coarser setting; `ratio` is \
         the ratio of successive changes (4 for a second-order scheme in dt, or in 1/N for the chains).\n\n",
        settings::MUJOCO_SPINUP_LIMIT,
        settings::RAPIER_DT
    );
    md.push_str("| Omega_s | knob | setting | peak tip [m] | change | ratio |\n|---|---|---|---|---|---|\n");
    for r in rows {
        md_row(
            &mut md,
            &[
                r.omega_s.0.to_string(),
                r.knob.to_string(),
                r.value.clone(),
                r.peak_tip.num().map_or("error".into(), |p| format!("{p:.8}")),
                r.change.num().map_or(String::new(), sci),
                r.ratio.num().map_or(String::new(), |r| format!("{r:.2}")),
            ],
        );
    }
    md.push('\n');
    md
}

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let base = kane_scene()?;
    let length = base.beam.length;
    let curves = settings::spinup_curves();
    let studies = settings::spinup_convergence(options.quick);
    let runs = measure(&base, &curves, &studies, options);
    let (tips, peaks) = curve_rows(&runs, length);
    let conv = convergence_rows(&runs, length);
    let mut md = intro(&base, options);
    md.push_str(&peak_table(&peaks, length));
    let images = curve_plots(report, &tips, &peaks, length)?;
    let _ = writeln!(md, "{images}");
    md.push_str(&animation::write(report, &base)?);
    report.rows("spinup_tip.csv", &tips)?;
    report.rows("spinup_peaks.csv", &peaks)?;
    md.push_str(&convergence_table(&conv));
    let limits = converged::converged_rows(&conv, &OMEGA_S);
    md.push_str(&converged::converged_text(&limits));
    let ladder = hierarchy::rows(&curves, &studies, &peaks, &conv, &limits);
    let (text, costs) = hierarchy::write(report, &base, &curves, &studies, &ladder, options.quick)?;
    md.push_str(&text);
    md.push_str(&validity::write(report, &base, options, &ladder, &conv, &limits, &costs)?);
    md.push_str(&extremes::write(report, &base, options, &costs)?);
    report.md(&md);
    report.rows("spinup_convergence.csv", &conv)?;
    report.rows("spinup_converged.csv", &limits)?;
    Ok(())
}

/// Six significant digits, scientific past 1e4.
fn sig(x: f64) -> String {
    if x.abs() >= 1e4 {
        format!("{x:.5e}")
    } else {
        format!("{x:.6}")
    }
}
