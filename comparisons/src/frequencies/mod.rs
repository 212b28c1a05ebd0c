//! Section 2: `omega_1`, `omega_2` against `eta`, in-plane and
//! out-of-plane, every frequency-capable setting against flexhub-exact;
//! relative errors on log axes; the Linear model's divergence marked.

use crate::cells::{Num, SettingCells, Value};
use crate::common::{progress, rel_err, sci};
use crate::families::{
    kane_scene, settings, Family, FamilyError, FamilyResult, Measured, Mode, ModeQuery, SpinCase, GROWTH_TOL,
};
use crate::output::Report;
use crate::plot::{Axes, Scale, Series};
use crate::{ReportError, ReportOptions};
use flexhub_beam::Scene;
use flexhub_exact::{frequencies, Plane, Problem};
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;

pub mod band;

/// The `(alpha, mu)` cases: the seed's base case and one with a hub and a tip mass.
const CASES: [(f64, f64); 2] = [(0.0, 0.0), (1.0, 0.5)];
const PLANES: [Plane; 2] = [Plane::InPlane, Plane::OutOfPlane];
/// Relative errors below this (round-off) are drawn at it on the log plots.
const ERROR_FLOOR: f64 = 1e-12;
/// The horizontal axis of the plots.
const ETA_AXIS: (&str, Scale) = ("eta", Scale::Linear);
/// Eta at which the summary tables are read.
const ETA_TABLE: f64 = 10.0;

fn plane_name(p: Plane) -> &'static str {
    match p {
        Plane::InPlane => "in-plane",
        Plane::OutOfPlane => "out-of-plane",
    }
}

fn plane_tag(p: Plane) -> &'static str {
    match p {
        Plane::InPlane => "in",
        Plane::OutOfPlane => "out",
    }
}

/// Exact `omega_1, omega_2` on the grid.
fn exact_sweep(plane: Plane, alpha: f64, mu: f64, etas: &[f64]) -> Result<Vec<[f64; 2]>, ReportError> {
    etas.par_iter()
        .map(|&eta| {
            let s = frequencies(&Problem::new(plane, eta, alpha, mu)?, 2)?;
            Ok([s.omega[0], s.omega[1]])
        })
        .collect()
}

/// The `eta` where mode 1 of `setting` starts to grow, by bisection
/// between `lo` (stable) and `hi` (growing), to 1e-11.
fn onset(setting: &dyn Family, plane: Plane, alpha: f64, mu: f64, mut lo: f64, mut hi: f64) -> f64 {
    let grows = |eta: f64| {
        let query = ModeQuery { plane, alpha, mu, modes: 1 };
        setting.frequencies_at(&query, eta).is_ok_and(|m| m[0].sigma > 0.0)
    };
    while hi - lo > 1e-11 * hi.max(1.0) {
        let mid = 0.5 * (lo + hi);
        if grows(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// One setting's sweep: per eta, per mode, the mode (None if missing).
type Sweep = Vec<[Option<Mode>; 2]>;

fn as_sweep(res: Vec<FamilyResult<Vec<Mode>>>) -> (Sweep, Option<FamilyError>) {
    let mut first_err = None;
    let sweep = res
        .into_iter()
        .map(|r| match r {
            Ok(m) => [m.first().copied(), m.get(1).copied()],
            Err(e) => {
                first_err.get_or_insert(e);
                [None, None]
            }
        })
        .collect();
    (sweep, first_err)
}

/// The columns naming a case of the section: `alpha`, `mu`, `plane`.
#[derive(Serialize)]
struct CaseCells {
    alpha: Num,
    mu: Num,
    plane: &'static str,
    #[serde(skip)]
    plane_name: &'static str,
}

impl CaseCells {
    fn of(c: usize, p: usize) -> Self {
        let plane = PLANES[p];
        Self {
            alpha: Num(CASES[c].0),
            mu: Num(CASES[c].1),
            plane: plane_tag(plane),
            plane_name: plane_name(plane),
        }
    }

    /// The first columns of a Markdown table row: case, plane, setting.
    fn lead(&self, setting: &SettingCells) -> String {
        format!("| {}, {} | {} | {} |", self.alpha.0, self.mu.0, self.plane_name, setting.setting)
    }
}

/// One point of one setting's sweep (`beam_frequencies.csv`).
#[derive(Serialize)]
struct PointRow {
    case: CaseCells,
    setting: SettingCells,
    eta: Num,
    mode: usize,
    omega: Value,
    sigma: Value,
    exact: Num,
    rel_err: Num,
}

/// One setting's errors at `ETA_TABLE` (`beam_frequency_errors.csv`).
#[derive(Serialize)]
struct ErrorRow {
    case: CaseCells,
    setting: SettingCells,
    eta: Num,
    rel_err_omega1: Num,
    rel_err_omega2: Num,
    sigma1: Num,
    /// Observed order from n = 4 to 8 (N to 2N for the chains).
    order_n4_n8: Value,
}

/// Where a setting's mode 1 starts to grow (`beam_divergence_onset.csv`).
#[derive(Serialize)]
struct OnsetRow {
    case: CaseCells,
    setting: SettingCells,
    onset_eta: Num,
    exact_omega1_at_eta0: Num,
    difference: Num,
    /// Growth rate `sigma T` of mode 1 simulated at [`CONFIRM_BELOW`] and
    /// [`CONFIRM_ABOVE`] times the onset (time domain, the setting's own
    /// free vibration; nondimensional).
    sim_sigma_below: Num,
    sim_sigma_above: Num,
    /// `confirmed` when the simulation is bounded below and grows above
    /// ([`Measured::grows`]), else `NOT confirmed`.
    time_domain: &'static str,
}

/// Where a claimed onset is checked in the time domain, as fractions of it.
const CONFIRM_BELOW: f64 = 0.9;
/// See [`CONFIRM_BELOW`].
const CONFIRM_ABOVE: f64 = 1.1;

/// Mode 1 of `setting` simulated at `eta` (its free vibration; `None` on error).
fn simulate_mode1(
    scene: &Scene,
    setting: &dyn Family,
    (plane, alpha, mu): (Plane, f64, f64),
    eta: f64,
) -> Option<Measured> {
    let case = SpinCase::nondimensional(scene, plane, eta, alpha, mu);
    setting.free_vibration(&case, 1, TIME_DOMAIN_STEPS).ok()
}

/// Step cap of an onset's time-domain check.
const TIME_DOMAIN_STEPS: usize = 200_000;

/// Every sweep of the section: the exact reference and each setting's, per
/// `(case, plane)`.
struct Sweeps {
    etas: Vec<f64>,
    settings: Vec<Box<dyn Family>>,
    /// Per `(case, plane)`: exact `omega_1, omega_2` per eta.
    exact: Vec<Vec<[f64; 2]>>,
    /// Per `(case, plane, setting)`, in that order.
    sweeps: Vec<(Sweep, Option<FamilyError>)>,
}

impl Sweeps {
    fn exact(&self, c: usize, p: usize) -> &[[f64; 2]] {
        &self.exact[c * PLANES.len() + p]
    }

    fn sweep(&self, c: usize, p: usize, s: usize) -> &(Sweep, Option<FamilyError>) {
        &self.sweeps[(c * PLANES.len() + p) * self.settings.len() + s]
    }

    /// Every `(case, plane, setting)` in the order of `sweeps`.
    fn jobs(&self) -> Vec<(usize, usize, usize)> {
        let n_set = self.settings.len();
        (0..CASES.len())
            .flat_map(|c| (0..PLANES.len()).flat_map(move |p| (0..n_set).map(move |s| (c, p, s))))
            .collect()
    }
}

/// Every setting on every `(case, plane)`, in parallel, collected in order.
fn measure(options: &ReportOptions) -> Result<Sweeps, ReportError> {
    let n_eta = if options.quick { 11 } else { 41 };
    let etas: Vec<f64> = (0..n_eta).map(|i| 20.0 * i as f64 / (n_eta - 1) as f64).collect();
    let settings = settings::frequency_sweep(options.quick);
    let mut exact = Vec::new();
    for &(alpha, mu) in &CASES {
        for plane in PLANES {
            exact.push(exact_sweep(plane, alpha, mu, &etas)?);
        }
    }
    let mut all = Sweeps { etas, settings, exact, sweeps: Vec::new() };
    let jobs = all.jobs();
    let bar = progress(options, jobs.len(), "2 frequencies vs eta");
    all.sweeps = jobs
        .par_iter()
        .map(|&(c, p, s)| {
            let (alpha, mu) = CASES[c];
            let query = ModeQuery { plane: PLANES[p], alpha, mu, modes: 2 };
            let r = as_sweep(all.settings[s].frequencies(&query, &all.etas));
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    Ok(all)
}

/// Every point of every sweep.
fn point_rows(all: &Sweeps) -> Vec<PointRow> {
    let mut rows = Vec::new();
    for (c, p, s) in all.jobs() {
        let ex = all.exact(c, p);
        for (i, &eta) in all.etas.iter().enumerate() {
            for (k, &m) in all.sweep(c, p, s).0[i].iter().enumerate() {
                rows.push(PointRow {
                    case: CaseCells::of(c, p),
                    setting: SettingCells::of(all.settings[s].as_ref()),
                    eta: Num(eta),
                    mode: k + 1,
                    omega: Value::or_na(m.map(|m| m.omega)),
                    sigma: Value::or_na(m.map(|m| m.sigma)),
                    exact: Num(ex[i][k]),
                    rel_err: Num(rel_err(m.map(|m| m.omega), Some(ex[i][k]))),
                });
            }
        }
    }
    rows
}

/// The settings that failed somewhere, with the first reason.
fn failures(all: &Sweeps) -> Vec<String> {
    all.jobs()
        .into_iter()
        .filter_map(|(c, p, s)| {
            all.sweep(c, p, s).1.as_ref().map(|e| {
                format!(
                    "{} ({}, alpha {}, mu {}): {e}",
                    all.settings[s].label(),
                    plane_name(PLANES[p]),
                    CASES[c].0,
                    CASES[c].1
                )
            })
        })
        .collect()
}

/// The frequency and relative-error plots of one `(case, plane, mode)`.
fn plot_mode(report: &Report, all: &Sweeps, c: usize, p: usize, k: usize) -> Result<String, ReportError> {
    let ((alpha, mu), plane, ex) = (CASES[c], PLANES[p], all.exact(c, p));
    let tag = format!("alpha{alpha}_mu{mu}_{}_omega{}", plane_tag(plane), k + 1);
    let mut freq = vec![Series {
        label: "exact".into(),
        points: all.etas.iter().zip(ex).map(|(&e, w)| (e, w[k])).collect(),
        scatter: false,
    }];
    let mut err = Vec::new();
    for (s, setting) in all.settings.iter().enumerate() {
        let sw = &all.sweep(c, p, s).0;
        let pts = |f: &dyn Fn(&Mode, usize) -> f64| -> Vec<(f64, f64)> {
            all.etas.iter().enumerate().filter_map(|(i, &e)| sw[i][k].map(|m| (e, f(&m, i)))).collect()
        };
        let label = setting.label();
        let linear = label.starts_with("Linear");
        if linear || label.ends_with("n=2") || label == "Stiffened static n=8" {
            freq.push(Series { label: label.clone(), points: pts(&|m, _| m.omega), scatter: false });
        }
        if linear {
            let sigma = pts(&|m, _| m.sigma);
            if sigma.iter().any(|q| q.1 > 0.0) {
                freq.push(Series {
                    label: format!("{label}: growth rate sigma"),
                    points: sigma,
                    scatter: false,
                });
            }
        } else {
            let floor = |e: f64| e.abs().max(ERROR_FLOOR);
            err.push(Series {
                label,
                points: pts(&|m, i| floor((m.omega - ex[i][k]) / ex[i][k])),
                scatter: false,
            });
        }
    }
    let what = format!("{} omega_{}, alpha = {alpha}, mu = {mu}", plane_name(plane), k + 1);
    let (file, efile) = (format!("beam_freq_{tag}.svg"), format!("beam_freqerr_{tag}.svg"));
    let ylabel = format!("omega_{} (sigma for the growth rate)", k + 1);
    Axes { x: ETA_AXIS, y: (&ylabel, Scale::Linear) }.draw(&report.path(&file), &what, &freq)?;
    let error_axes = Axes { x: ETA_AXIS, y: ("|omega - exact| / exact", Scale::Log) };
    error_axes.draw(&report.path(&efile), &format!("relative error of {what}"), &err)?;
    Ok(if c == 0 {
        format!("![{what}]({file}) ![relative error of {what}]({efile})\n")
    } else {
        String::new()
    })
}

/// Observed order `p` in error ~ n^-p of setting `s` from n = 4 to 8 (for
/// the chains, N to 2N: the same label stem), from the errors `errs` of
/// every setting.
fn observed_order(settings: &[Box<dyn Family>], errs: &[[f64; 2]], s: usize) -> Option<f64> {
    let label = settings[s].label();
    let finer = label
        .strip_suffix("n=4")
        .map(|stem| format!("{stem}n=8"))
        .or_else(|| band::chain_links(&label).map(|(stem, k)| format!("{stem}N={}", 2 * k)));
    let s8 = settings.iter().position(|o| Some(o.label()) == finer)?;
    let (e4, e8) = (errs[s][0].abs(), errs[s8][0].abs());
    (e4 > 1e-12 && e8 > 1e-12).then(|| (e4 / e8).log2())
}

/// Every setting's errors at eta index `i10`.
fn error_rows(all: &Sweeps, i10: usize) -> Vec<ErrorRow> {
    let mut rows = Vec::new();
    for c in 0..CASES.len() {
        for p in 0..PLANES.len() {
            let ex = &all.exact(c, p)[i10];
            let errs: Vec<[f64; 2]> = (0..all.settings.len())
                .map(|s| {
                    let m = all.sweep(c, p, s).0[i10];
                    [rel_err(m[0].map(|m| m.omega), Some(ex[0])), rel_err(m[1].map(|m| m.omega), Some(ex[1]))]
                })
                .collect();
            for (s, setting) in all.settings.iter().enumerate() {
                rows.push(ErrorRow {
                    case: CaseCells::of(c, p),
                    setting: SettingCells::of(setting.as_ref()),
                    eta: Num(all.etas[i10]),
                    rel_err_omega1: Num(errs[s][0]),
                    rel_err_omega2: Num(errs[s][1]),
                    sigma1: Num(all.sweep(c, p, s).0[i10][0].map_or(0.0, |m| m.sigma)),
                    order_n4_n8: Value::or_na(observed_order(&all.settings, &errs, s)),
                });
            }
        }
    }
    rows
}

/// The error table in Markdown.
fn error_table(rows: &[ErrorRow], eta: f64) -> String {
    let mut md = format!(
        "**Relative error at eta = {eta}** (`beam_frequency_errors.csv`; the Stiffened errors are positive: a \
         Rayleigh-Ritz upper bound; the chains' are negative: rigid links are too flexible; `order` is the \
         observed p in error ~ n^-p from n = 4 to n = 8, and for the chains in error ~ N^-p from N to 2N):\n\n"
    );
    md.push_str("| alpha, mu | plane | setting | err omega_1 | err omega_2 | order p (omega_1) |\n|---|---|---|---|---|---|\n");
    for r in rows {
        let sigma = r.sigma1.0;
        let e1 =
            if sigma > 0.0 { format!("diverged (sigma_1 = {sigma:.4})") } else { sci(r.rel_err_omega1.0) };
        let _ = writeln!(
            md,
            "{} {e1} | {} | {} |",
            r.case.lead(&r.setting),
            sci(r.rel_err_omega2.0),
            r.order_n4_n8.num().map_or(String::new(), |p| format!("{p:.2}"))
        );
    }
    md
}

/// Every setting whose mode 1 grows somewhere on the grid: the onset by bisection.
fn onset_rows(all: &Sweeps, scene: &Scene) -> Vec<OnsetRow> {
    let mut rows = Vec::new();
    for (c, &(alpha, mu)) in CASES.iter().enumerate() {
        let exact0 = all.exact(c, 0)[0][0];
        for (s, setting) in all.settings.iter().enumerate() {
            for (p, &plane) in PLANES.iter().enumerate() {
                let sw = &all.sweep(c, p, s).0;
                let Some(i) = sw.iter().position(|m| m[0].is_some_and(|m| m.sigma > 0.0)) else { continue };
                let lo = if i == 0 { 0.0 } else { all.etas[i - 1] };
                let eta_star = onset(setting.as_ref(), plane, alpha, mu, lo, all.etas[i]);
                let t = SpinCase::nondimensional(scene, plane, eta_star, alpha, mu).time_scale();
                let [below, above] = [CONFIRM_BELOW, CONFIRM_ABOVE]
                    .map(|f| simulate_mode1(scene, setting.as_ref(), (plane, alpha, mu), f * eta_star));
                let confirmed = below.is_some_and(|m| !m.grows(t)) && above.is_some_and(|m| m.grows(t));
                let sigma_nd = |m: Option<Measured>| Num(m.map_or(f64::NAN, |m| m.sigma * t));
                rows.push(OnsetRow {
                    case: CaseCells::of(c, p),
                    setting: SettingCells::of(setting.as_ref()),
                    onset_eta: Num(eta_star),
                    exact_omega1_at_eta0: Num(exact0),
                    difference: Num(eta_star - exact0),
                    sim_sigma_below: sigma_nd(below),
                    sim_sigma_above: sigma_nd(above),
                    time_domain: if confirmed { "confirmed" } else { "NOT confirmed" },
                });
            }
        }
    }
    rows
}

/// The divergence paragraph and table in Markdown.
fn onset_text(all: &Sweeps, rows: &[OnsetRow]) -> String {
    let mut table = String::new();
    for r in rows {
        let _ = writeln!(
            table,
            "{} {:.10} | {:.10} | {} | {} ({} / {}) |",
            r.case.lead(&r.setting),
            r.onset_eta.0,
            r.exact_omega1_at_eta0.0,
            sci(r.difference.0),
            r.time_domain,
            sci(r.sim_sigma_below.0),
            sci(r.sim_sigma_above.0)
        );
    }
    let stiff_stable = all.jobs().into_iter().all(|(c, p, s)| {
        !all.settings[s].label().starts_with("Stiffened")
            || all.sweep(c, p, s).0.iter().all(|m| m.iter().flatten().all(|m| m.sigma == 0.0))
    });
    format!(
        "\n**Divergence** (`beam_divergence_onset.csv`): a setting diverges where its first mode has \
         `s = omega^2 < 0` (growth rate `sigma = sqrt(-s)` > 0, plotted as \"growth rate sigma\" above). \
         The Linear model drops the geometric stiffness, so in-plane `omega_1^2 = omega_1(0)^2 - eta^2` and it \
         diverges exactly at eta = omega_1(0) (seed, section 1); out-of-plane it has neither softening nor \
         stiffening and keeps its non-rotating frequencies (errors grow like the stiffening it misses). Onset by \
         bisection (to 1e-11) against the exact non-rotating frequency. Each onset is checked in the time \
         domain: mode 1 of the same setting, simulated (its free vibration at constant spin) at {CONFIRM_BELOW} \
         and {CONFIRM_ABOVE} times the onset, must stay bounded below it and grow above it (growth: sigma above \
         {GROWTH_TOL:e} of the mode's frequency scale); the column gives the verdict and the simulated sigma T \
         below / above:\n\n\
         | alpha, mu | plane | setting | onset eta | exact omega_1(0) | difference | time domain (sigma T below / above) |\n|---|---|---|---|---|---|---|\n{table}\n\
         Stiffened settings: {} on the whole grid (sigma = 0 at every point, both planes, both cases).\n\n",
        if stiff_stable { "stable" } else { "NOT stable" }
    )
}

fn intro(options: &ReportOptions, n_eta: usize) -> String {
    format!(
        "## 2. omega_1, omega_2 against eta: modal beam and link chains against the exact solution\n\n\
         Eigen-analysis of each discrete model at constant spin (`K_eff x = s M x`, one bending plane, \
         seed problem in its nondimensional form) against `flexhub-exact`, on {n_eta} values of eta in [0, 20], \
         for (alpha, mu) = (0, 0) and (1, 0.5). Settings: Stiffened modal beam with n = 1, 2, 4, 8 modes in the \
         static basis (non-rotating modes), in the rotating basis designed at eta_d = {} and in the enriched \
         basis (the first ceil(n/2) static modes and the static responses K^-1 G phi_j to their centrifugal \
         loads: spin-agnostic, `--basis enriched`); the conventional \
         Linear model with n = 4 static modes; the MuJoCo 2.2.2 link chain with N = 10, 20, 40, 80 links \
         (linearisation of one Euler step at steady spin, `mjd_transitionFD`, phase converted by the Euler \
         dispersion relation: the chain's own frequency, no time error); the rapier link chain with N = {} \
         links (step map at steady spin linearised by centred differences at dt = {} s of the Kane beam, i.e. \
         {:.3e} in units of the time scale, each mode identified by MAC >= 0.9 against the exact mode shape or \
         listed as not identified; its time error, (omega dt)^2 (1/24 - f/4) with f the springs' share of the \
         mode's stiffness, is included; `flexhub chain --engine rapier` runs the same code); the rapier-hooked \
         beam (Stiffened, n = 4 static modes, on a prescribed kinematic rapier hub: zero crossings of a free \
         vibration stepped through the hook and rapier, 64 steps per period, midpoint dispersion inverted, \
         resolution below 1e-6; it must sit on the standalone n = 4 curve). Command: `flexhub report{}` (section 2); one point: \
         `flexhub modal --model stiffened --basis static --n 4 --plane in --alpha 0 --mu 0 --eta 10 --modes 2` \
         against `flexhub exact --plane in --alpha 0 --mu 0 --eta 10 --modes 2`. \
         Data: `beam_frequencies.csv` (every point), `beam_frequency_errors.csv` (table below), \
         `beam_divergence_onset.csv`.\n\n",
        settings::DESIGN_ETA,
        if options.quick { "8, 16" } else { "8, 16, 32" },
        settings::RAPIER_DT,
        settings::RAPIER_DT / (1.2f64 * 1e4 / 14000.0).sqrt(),
        if options.quick { " --quick" } else { "" }
    )
}

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let all = measure(options)?;
    let mut md = intro(options, all.etas.len());
    report.rows("beam_frequencies.csv", &point_rows(&all))?;
    for c in 0..CASES.len() {
        for p in 0..PLANES.len() {
            for k in 0..2 {
                md.push_str(&plot_mode(report, &all, c, p, k)?);
            }
        }
    }
    md.push_str(
        "\nPlots for alpha = 1, mu = 0.5: `beam_freq_alpha1_mu0.5_*.svg`, `beam_freqerr_alpha1_mu0.5_*.svg`. \
         Relative errors are plotted as absolute values on a log axis; values below 1e-12 (round-off: the static \
         basis at eta = 0, the rotating basis at its design eta) are drawn at 1e-12.\n\n",
    );
    let etas = &all.etas;
    let i10 = etas.iter().position(|&e| (e - ETA_TABLE).abs() < 1e-12).unwrap_or(etas.len() / 2);
    let errors = error_rows(&all, i10);
    md.push_str(&error_table(&errors, etas[i10]));
    report.rows("beam_frequency_errors.csv", &errors)?;
    let band_rows = band::rows(&all);
    report.rows("beam_chain_band.csv", &band_rows)?;
    md.push_str(&band::text(&band_rows));
    let onsets = onset_rows(&all, &kane_scene()?);
    report.rows("beam_divergence_onset.csv", &onsets)?;
    md.push_str(&onset_text(&all, &onsets));
    let failures = failures(&all);
    if !failures.is_empty() {
        let _ = writeln!(md, "Settings that failed: {}.\n", failures.join("; "));
    }
    report.md(&md);
    Ok(())
}
