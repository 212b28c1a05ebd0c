//! Section 5: stability at the extremes. Every setting of
//! [`settings::extremes`] on `eta` in {0, 1e-6, 1, 10, 100, 1000},
//! `mu` in {0, 1, 100}, `alpha` in {0, 10}, `dt` from 1e-5 s to 1/60 s:
//! stable / diverged / error, the frequency error against the exact
//! solution, and the cost; plus three cases beyond the exact solver's
//! validated range.

use crate::common::{progress, rel_err, sci, time_steps, Timing};
use crate::families::{fmt_dt, kane_scene, settings, FamilyError, Measured, Mode, ModeQuery, SpinCase};
use crate::output::{num, Report};
use crate::{ReportError, ReportOptions};
use flexhub_exact::{frequencies, Plane, Problem};
use rayon::prelude::*;
use std::fmt::Write as _;

const ETAS: [f64; 6] = [0.0, 1e-6, 1.0, 10.0, 100.0, 1000.0];
const ALPHAS: [f64; 2] = [0.0, 10.0];
const DTS_FULL: [f64; 5] = [1e-5, 1e-4, 1e-3, 1e-2, 1.0 / 60.0];
const DTS_QUICK: [f64; 3] = [1e-5, 1e-3, 1.0 / 60.0];
/// Beyond the validated range of flexhub-exact: `(eta, alpha, mu)`.
const OUT_OF_RANGE: [(f64, f64, f64); 3] = [(2000.0, 0.0, 0.0), (10.0, 20.0, 0.0), (10.0, 0.0, 200.0)];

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
}

/// A measured growth rate counts as growth above this fraction of the
/// mode's own frequency scale (the fit of a conservative midpoint run
/// returns `|sigma| < 1e-9` of it; see the CSV's `sim_sigma` columns).
const GROWTH_TOL: f64 = 1e-7;

fn verdict(
    sim: &[Result<Measured, FamilyError>; 2],
    eigen: &Result<Vec<Mode>, FamilyError>,
    time_scale: f64,
) -> Verdict {
    let mut grows = false;
    for m in sim {
        match m {
            Err(e) => return Verdict::Error(e.to_string()),
            Ok(m) => grows |= m.sigma > GROWTH_TOL * m.omega.max(1.0 / time_scale),
        }
    }
    let model_grows = eigen.as_ref().is_ok_and(|v| v.iter().any(|m| m.sigma > 0.0));
    match (grows, model_grows) {
        (false, _) => Verdict::Stable,
        (true, true) => Verdict::DivergedPhysical,
        (true, false) => Verdict::DivergedNumerical,
    }
}

/// One (case, setting, dt) run.
struct Run {
    sim: [Result<Measured, FamilyError>; 2],
}

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let scene = kane_scene()?;
    let quick = options.quick;
    let dts: &[f64] = if quick { &DTS_QUICK } else { &DTS_FULL };
    let mus: &[f64] = if quick { &[0.0, 100.0] } else { &[0.0, 1.0, 100.0] };
    // Quick mode leaves out the two slowest exact solutions (eta = 1000 with mu = 100).
    let cases: Vec<(f64, f64, f64)> = ETAS
        .iter()
        .flat_map(|&e| mus.iter().flat_map(move |&m| ALPHAS.iter().map(move |&a| (e, m, a))))
        .filter(|&(e, m, _)| !(quick && e >= 1000.0 && m >= 100.0))
        .collect();
    let names: Vec<String> = settings::extremes(dts[0]).iter().map(|s| s.label()).collect();
    let n_set = names.len();
    let max_steps = if quick { 10_000 } else { 100_000 };
    let jobs: Vec<(usize, usize, usize)> = (0..cases.len())
        .flat_map(|c| (0..dts.len()).flat_map(move |d| (0..n_set).map(move |s| (c, d, s))))
        .collect();

    let bar = progress(options, cases.len() * (1 + n_set) + jobs.len(), "5 extremes");
    let (exact, (eigen, runs)) = rayon::join(
        || {
            cases
                .par_iter()
                .map(|&(eta, mu, alpha)| {
                    let r = Problem::new(Plane::InPlane, eta, alpha, mu)
                        .and_then(|p| frequencies(&p, 2))
                        .map(|s| [s.omega[0], s.omega[1]]);
                    bar.inc(1);
                    r
                })
                .collect::<Vec<_>>()
        },
        || {
            let eigen: Vec<Result<Vec<Mode>, FamilyError>> = (0..cases.len() * n_set)
                .into_par_iter()
                .map(|j| {
                    let (eta, mu, alpha) = cases[j / n_set];
                    let s = &settings::extremes(dts[0])[j % n_set];
                    let r = s.frequencies_at(&ModeQuery { plane: Plane::InPlane, alpha, mu, modes: 2 }, eta);
                    bar.inc(1);
                    r
                })
                .collect();
            let runs: Vec<Run> = jobs
                .par_iter()
                .map(|&(c, d, s)| {
                    let (eta, mu, alpha) = cases[c];
                    let case = SpinCase::nondimensional(&scene, Plane::InPlane, eta, alpha, mu);
                    let setting = &settings::extremes(dts[d])[s];
                    let sim = [1, 2].map(|k| setting.free_vibration(&case, k, max_steps));
                    bar.inc(1);
                    Run { sim }
                })
                .collect();
            (eigen, runs)
        },
    );
    bar.finish_and_clear();

    // Cost per (setting, dt): the step does not depend on eta, alpha, mu (same matrix sizes).
    let reps = 3;
    let min_seconds = if quick { 0.005 } else { 0.02 };
    let probe = SpinCase::nondimensional(&scene, Plane::InPlane, 10.0, 0.0, 0.0);
    let mut trows = Vec::new();
    let mut cost_md = String::new();
    for (s, name) in names.iter().enumerate() {
        let _ = write!(cost_md, "{name}: ");
        let mut parts = Vec::new();
        for &dt in dts {
            let setting = &settings::extremes(dt)[s];
            let t = setting.stepper(&probe).and_then(|mut st| time_steps(&mut *st, 100, min_seconds, reps));
            match t {
                Ok((t, _)) => {
                    let c = Timing { median: t.median / dt, min: t.min / dt, max: t.max / dt };
                    parts.push(format!("{} s at dt = {}", sci(c.median), fmt_dt(dt)));
                    trows.push(vec![
                        setting.family().into(),
                        setting.label(),
                        setting.knobs(),
                        fmt_dt(dt),
                        num(t.median),
                        num(c.median),
                        num(c.min),
                        num(c.max),
                        num(c.spread()),
                    ]);
                }
                Err(e) => parts.push(format!("error {e} at dt = {}", fmt_dt(dt))),
            }
        }
        let _ = writeln!(cost_md, "{}.", parts.join(", "));
        cost_md.push('\n');
    }
    report.csv(
        "timing_extremes.csv",
        &[
            "family",
            "setting",
            "knobs",
            "dt",
            "s_per_step_median",
            "cpu_s_per_sim_s_median",
            "cpu_s_per_sim_s_min",
            "cpu_s_per_sim_s_max",
            "spread",
        ],
        &trows,
    )?;

    // Deterministic table of every run.
    let t_scale = probe.time_scale();
    let mut rows = Vec::new();
    let mut verdicts = vec![Verdict::Stable; jobs.len()];
    for (j, &(c, d, s)) in jobs.iter().enumerate() {
        let (eta, mu, alpha) = cases[c];
        let setting = &settings::extremes(dts[d])[s];
        let eig = &eigen[c * n_set + s];
        let ex = exact[c].as_ref().ok();
        let v = verdict(&runs[j].sim, eig, t_scale);
        let mut row = vec![
            num(eta),
            num(mu),
            num(alpha),
            setting.family().into(),
            setting.label(),
            setting.knobs(),
            fmt_dt(dts[d]),
            ex.map_or_else(
                || format!("error: {}", exact[c].as_ref().err().map_or(String::new(), ToString::to_string)),
                |e| num(e[0]),
            ),
            ex.map_or("n/a".into(), |e| num(e[1])),
        ];
        for k in 0..2 {
            let m = eig.as_ref().ok().and_then(|v| v.get(k).copied());
            row.push(m.map_or("n/a".into(), |m| num(m.omega)));
            row.push(m.map_or("n/a".into(), |m| num(m.sigma)));
            // The rapier estimate carries the implicit springs' damping (sigma < 0).
            let stable = m.is_some_and(|m| m.sigma <= 0.0);
            row.push(num(if stable { rel_err(m.map(|m| m.omega), ex.map(|e| e[k])) } else { f64::NAN }));
        }
        for k in 0..2 {
            match &runs[j].sim[k] {
                Ok(m) => {
                    row.push(num(m.omega));
                    row.push(num(m.sigma));
                    let e = if v == Verdict::Stable {
                        rel_err(Some(m.omega * t_scale), ex.map(|e| e[k]))
                    } else {
                        f64::NAN
                    };
                    row.push(num(e));
                    row.push(m.steps.to_string());
                }
                Err(_) => row.extend(["n/a".to_string(), "n/a".into(), "n/a".into(), "0".into()]),
            }
        }
        row.push(v.name().into());
        row.push(match &v {
            Verdict::Error(e) => e.clone(),
            _ => String::new(),
        });
        rows.push(row);
        verdicts[j] = v;
    }
    report.csv(
        "extremes.csv",
        &[
            "eta",
            "mu",
            "alpha",
            "family",
            "setting",
            "knobs",
            "dt",
            "exact_omega1",
            "exact_omega2",
            "eigen_omega1",
            "eigen_sigma1",
            "eigen_rel_err1",
            "eigen_omega2",
            "eigen_sigma2",
            "eigen_rel_err2",
            "sim_omega1_rad_s",
            "sim_sigma1_per_s",
            "sim_rel_err1",
            "sim_steps1",
            "sim_omega2_rad_s",
            "sim_sigma2_per_s",
            "sim_rel_err2",
            "sim_steps2",
            "verdict",
            "reason",
        ],
        &rows,
    )?;

    // Out of the validated range: what the exact solver says, and the model's own answer.
    let mut oor_rows = Vec::new();
    let mut oor_md = String::new();
    for &(eta, alpha, mu) in &OUT_OF_RANGE {
        let ex = Problem::new(Plane::InPlane, eta, alpha, mu).and_then(|p| frequencies(&p, 2));
        let ex_text = match &ex {
            Ok(s) => format!("{} / {}", num(s.omega[0]), num(s.omega[1])),
            Err(e) => format!("error: {e}"),
        };
        for s in settings::extremes(1e-3) {
            let eig = s.frequencies_at(&ModeQuery { plane: Plane::InPlane, alpha, mu, modes: 2 }, eta);
            let eig_text = match &eig {
                Ok(v) => v
                    .iter()
                    .map(|m| if m.sigma > 0.0 { format!("sigma = {}", num(m.sigma)) } else { num(m.omega) })
                    .collect::<Vec<_>>()
                    .join(" / "),
                Err(e) => format!("error: {e}"),
            };
            let _ = writeln!(oor_md, "| {eta} | {mu} | {alpha} | {ex_text} | {} | {eig_text} |", s.label());
            oor_rows.push(vec![
                num(eta),
                num(mu),
                num(alpha),
                ex_text.clone(),
                s.family().into(),
                s.label(),
                s.knobs(),
                eig_text,
            ]);
        }
    }
    report.csv(
        "extremes_out_of_range.csv",
        &["eta", "mu", "alpha", "exact", "family", "setting", "knobs", "eigen_omega1_omega2"],
        &oor_rows,
    )?;

    // README.
    let mut md = String::new();
    md.push_str("## 5. Stability at the extremes\n\n");
    let _ = writeln!(
        md,
        "Every combination of eta in {{0, 1e-6, 1, 10, 100, 1000}}, mu in {{{}}}, alpha in {{0, 10}} (in-plane, \
         the Kane beam of `models/kane.toml` with the tip mass and hub radius set from mu and alpha, spinning at \
         Omega = eta / T, T = {:.6} s), for each setting ({}) and dt in {{{}}} s. Each run is a simulated free \
         vibration of mode 1 and of mode 2 (as in section 4: start in the discrete mode, fit the one-step map; \
         at most {max_steps} steps). Verdicts: *stable*; *diverged (model)*: the run grows and the model's own \
         eigen-analysis has sigma > 0 (the model is unstable, not the integrator); *diverged (numerical)*: it \
         grows although the semi-discrete model is stable; *error*: the model could not be built or stepped. \
         A growth counts when sigma > {GROWTH_TOL:e} of the mode's frequency. Frequency errors against \
         `flexhub-exact`; `eigen` is the semi-discrete model (no time error), `sim` the simulated run. \
         Command: `flexhub report{}` (section 5). Data: `extremes.csv` (every run), \
         `extremes_out_of_range.csv`, `timing_extremes.csv` (cost).{}\n",
        mus.iter().map(|m| m.to_string()).collect::<Vec<_>>().join(", "),
        t_scale,
        names.join(", "),
        dts.iter().map(|&d| fmt_dt(d)).collect::<Vec<_>>().join(", "),
        if quick { " --quick" } else { "" },
        if quick { " Quick mode: mu in {0, 100} only, and eta = 1000 with mu = 100 left out (its exact solution alone takes ~20 s)." } else { "" }
    );
    let summary = |c: usize, s: usize| -> String {
        let per_dt: Vec<&Verdict> =
            (0..dts.len()).map(|d| &verdicts[(c * dts.len() + d) * n_set + s]).collect();
        if per_dt.iter().all(|v| *v == per_dt[0]) {
            format!("{}, every dt", per_dt[0].name())
        } else {
            per_dt
                .iter()
                .zip(dts)
                .map(|(v, &d)| format!("{} at {}", v.name(), fmt_dt(d)))
                .collect::<Vec<_>>()
                .join("; ")
        }
    };
    let sim_err = |c: usize, d: usize, s: usize, k: usize| -> String {
        let j = (c * dts.len() + d) * n_set + s;
        match (&runs[j].sim[k], &exact[c], &verdicts[j]) {
            (Ok(m), Ok(e), Verdict::Stable) => sci(rel_err(Some(m.omega * t_scale), Some(e[k]))),
            (Ok(m), _, Verdict::DivergedPhysical | Verdict::DivergedNumerical) => {
                format!("grows {}/s", sci(m.sigma))
            }
            _ => "n/a".into(),
        }
    };
    let lin = names.iter().position(|n| n.starts_with("Linear")).unwrap_or(0);
    let stf = names.iter().position(|n| n.starts_with("Stiffened")).unwrap_or(n_set - 1);
    let (d_first, d_last) = (0, dts.len() - 1);
    let d_mid = dts.iter().position(|&d| (d - 1e-3).abs() < 1e-12).unwrap_or(d_first);
    let _ = writeln!(
        md,
        "| eta | mu | alpha | exact omega_1, omega_2 | {L} | {L} sim err omega_1 (dt = {}) | {S} | {S} eigen err omega_1 / omega_2 | {S} sim err omega_1 (dt = {} / {} / {}) | {S} sim err omega_2 (same dts) |\n|---|---|---|---|---|---|---|---|---|---|",
        fmt_dt(dts[d_mid]),
        fmt_dt(dts[d_first]),
        fmt_dt(dts[d_mid]),
        fmt_dt(dts[d_last]),
        L = names[lin],
        S = names[stf],
    );
    for (c, &(eta, mu, alpha)) in cases.iter().enumerate() {
        let ex = match &exact[c] {
            Ok(e) => format!("{:.6} / {:.6}", e[0], e[1]),
            Err(e) => format!("error: {e}"),
        };
        let eig = &eigen[c * n_set + stf];
        let ee = |k: usize| {
            let m = eig.as_ref().ok().and_then(|v| v.get(k).copied());
            sci(rel_err(m.map(|m| m.omega), exact[c].as_ref().ok().map(|e| e[k])))
        };
        let _ = writeln!(
            md,
            "| {eta} | {mu} | {alpha} | {ex} | {} | {} | {} | {} / {} | {} / {} / {} | {} / {} / {} |",
            summary(c, lin),
            sim_err(c, d_mid, lin, 0),
            summary(c, stf),
            ee(0),
            ee(1),
            sim_err(c, d_first, stf, 0),
            sim_err(c, d_mid, stf, 0),
            sim_err(c, d_last, stf, 0),
            sim_err(c, d_first, stf, 1),
            sim_err(c, d_mid, stf, 1),
            sim_err(c, d_last, stf, 1),
        );
    }

    // The link chains, one table for all of them.
    let chain_sets: Vec<usize> = (0..n_set).filter(|&s| s != lin && s != stf).collect();
    if !chain_sets.is_empty() {
        let _ = writeln!(
            md,
            "\n**The link chains and the hooked beam at the extremes** ({}; every dt as above; `sim err` at dt = {}; the reason is the \
             first error's, if any):\n\n| eta | mu | alpha | setting | verdicts | sim err omega_1 | sim err omega_2 | reason |\n|---|---|---|---|---|---|---|---|",
            chain_sets.iter().map(|&s| names[s].as_str()).collect::<Vec<_>>().join(", "),
            fmt_dt(dts[d_mid])
        );
        for (c, &(eta, mu, alpha)) in cases.iter().enumerate() {
            for &s in &chain_sets {
                let reason = (0..dts.len())
                    .find_map(|d| match &verdicts[(c * dts.len() + d) * n_set + s] {
                        Verdict::Error(e) => Some(format!("dt = {}: {e}", fmt_dt(dts[d]))),
                        _ => None,
                    })
                    .unwrap_or_default();
                let _ = writeln!(
                    md,
                    "| {eta} | {mu} | {alpha} | {} | {} | {} | {} | {reason} |",
                    names[s],
                    summary(c, s),
                    sim_err(c, d_mid, s, 0),
                    sim_err(c, d_mid, s, 1)
                );
            }
        }
    }
    let chain_md = chain_failures(&names, &chain_sets, &jobs, &verdicts, dts, n_set);

    // Why the failures happen, with counts from the table.
    let count = |s: usize, f: &dyn Fn(&Verdict) -> bool| {
        jobs.iter().enumerate().filter(|(j, &(_, _, sj))| sj == s && f(&verdicts[*j])).count()
    };
    let per_set = jobs.len() / n_set;
    let lin_div = count(lin, &|v| *v == Verdict::DivergedPhysical);
    let any_num = (0..n_set).map(|s| count(s, &|v| *v == Verdict::DivergedNumerical)).sum::<usize>();
    let any_err = (0..n_set).map(|s| count(s, &|v| matches!(v, Verdict::Error(_)))).sum::<usize>();
    let stf_ok = count(stf, &|v| *v == Verdict::Stable);
    let exact_err = exact.iter().filter(|e| e.is_err()).count();
    // Worst space error of the Stiffened setting, and where.
    let worst = (0..cases.len())
        .filter_map(|c| {
            let m = eigen[c * n_set + stf].as_ref().ok()?.first().copied()?;
            let e = exact[c].as_ref().ok()?[0];
            Some((rel_err(Some(m.omega), Some(e)).abs(), c))
        })
        .max_by(|a, b| a.0.total_cmp(&b.0));
    let worst_text = worst.map_or(String::new(), |(e, c)| {
        let (eta, mu, alpha) = cases[c];
        format!(" The largest omega_1 eigen error is {} at eta = {eta}, mu = {mu}, alpha = {alpha}.", sci(e))
    });
    let _ = writeln!(
        md,
        "\n**What fails, and why.**\n\n\
         * {} diverges in {lin_div} of its {per_set} runs, always where its own eigen-analysis has sigma > 0: \
         without the geometric stiffness its in-plane `omega_1^2 = omega_1(0)^2 - eta^2` turns negative once eta \
         exceeds the non-rotating omega_1(0) (3.516 for mu = 0, 1.557 for mu = 1, 0.173 for mu = 100), so it \
         fails at eta >= 10 for every mu and already at eta = 1 for mu = 100. The implicit midpoint rule \
         maps a real growth rate sigma to `ln|(1 + sigma dt/2)/(1 - sigma dt/2)|/dt`, so at large sigma dt the \
         simulated growth is far below the model's (see `sim_sigma1_per_s` against `eigen_sigma1`).\n\
         * {} is stable in {stf_ok} of {per_set} runs; the implicit midpoint rule is A-stable and conserves the \
         energy of every undamped mode, so no dt diverges ({any_num} numerically diverged runs in all). What goes \
         wrong is accuracy: (i) in time, a mode with `omega dt >> 1` is aliased to `(2/dt) atan(omega dt / 2) < \
         pi/dt` (relative error towards -1, e.g. omega_2 at eta = 1000 with dt = 1/60); (ii) in space, the four \
         static (non-rotating) modes cannot represent the shapes of a fast-spinning beam, so the eigen error at \
         high eta, worst with a heavy tip mass, is large (pre-asymptotic, the beam README's eta = 50 row shows the trend) — a rotating basis \
         at the operating speed or more modes is the remedy.{worst_text}\n\
         * eta = 1e-6 differs from eta = 0 by O(eta^2) = 1e-12 relative: no model shows a discontinuity there.\n\
         * Errors: {any_err} model runs failed to build or step; the exact solver failed on {exact_err} of the \
         {} in-range cases. Beyond its validated range (eta <= 1000, alpha <= 10, mu <= 100) it refuses with a \
         typed error, while the modal beam still answers (its static basis then comes from its own Rayleigh-Ritz \
         shapes) but without a reference to judge it (`extremes_out_of_range.csv`):\n\n\
         | eta | mu | alpha | exact omega_1 / omega_2 | setting | model omega_1 / omega_2 |\n|---|---|---|---|---|---|\n{oor_md}\n\
         {chain_md}\n\
         **Cost** per simulated second (`timing_extremes.csv`; the step cost does not depend on eta, mu, alpha):\n\n{cost_md}",
        names[lin],
        names[stf],
        cases.len(),
    );
    report.md(&md);
    Ok(())
}

/// Why the chains fail, with counts: MuJoCo's Euler step limit and nesting
/// limit, rapier's record cost and damping.
fn chain_failures(
    names: &[String],
    chain_sets: &[usize],
    jobs: &[(usize, usize, usize)],
    verdicts: &[Verdict],
    dts: &[f64],
    n_set: usize,
) -> String {
    let mut md = String::new();
    for &s in chain_sets {
        let per_dt: Vec<String> = (0..dts.len())
            .map(|d| {
                let of = |f: &dyn Fn(&Verdict) -> bool| {
                    jobs.iter()
                        .enumerate()
                        .filter(|(j, &(_, dj, sj))| sj == s && dj == d && f(&verdicts[*j]))
                        .count()
                };
                let total = of(&|_| true);
                format!(
                    "dt = {}: {} stable, {} diverged (numerical), {} diverged (model), {} error of {total}",
                    fmt_dt(dts[d]),
                    of(&|v| *v == Verdict::Stable),
                    of(&|v| *v == Verdict::DivergedNumerical),
                    of(&|v| *v == Verdict::DivergedPhysical),
                    of(&|v| matches!(v, Verdict::Error(_)))
                )
            })
            .collect();
        let _ = writeln!(md, "* {}: {}.", names[s], per_dt.join("; "));
    }
    if chain_sets.is_empty() {
        return md;
    }
    let _ = n_set;
    let kane = flexhub_mujoco::ChainModel::kane(20).map(|s| 2.0 / s.omega_max_estimate());
    let nesting = match flexhub_mujoco::ChainModel::nondimensional(
        Plane::InPlane,
        flexhub_mujoco::MAX_LINKS + 1,
        0.0,
        0.0,
    ) {
        Err(e) => format!("`{e}`"),
        Ok(_) => "accepted".into(),
    };
    let _ = writeln!(
        md,
        "* Why the MuJoCo chain fails: semi-implicit Euler is stable only for dt < 2/omega_max, omega_max the \
         chain's highest frequency (the zig-zag mode, `omega_max^2 ~ 48 EI/(rhoA h^4)`, plus the centrifugal \
         stiffening at high eta and the tip mass's effect on the last link). For the Kane beam with N = 20 that \
         limit is {} s, so every step from 1e-3 s up diverges (spectral radius of the step map > 1: *diverged \
         (numerical)*), at any eta; the limit falls as 1/N^2, so a finer chain needs a proportionally smaller \
         step. The chain cannot be refined past {} links: MuJoCo 2.2.2's XML reader stops at a nesting depth \
         that leaves 96 bodies (hub + 95 links); N = {} gives {nesting}.\n\
         * Why the rapier chain fails: its implicit springs never blow up, but (i) they damp a mode with \
         zeta ~ omega dt / 2, so at large omega dt (eta >= 100 at the game step) the modes are damped out before \
         the fit can see them (`matrix pencil: 0 of 2 modes found`); (ii) a free-vibration record of 1.5 periods \
         of omega_1 at dt = 1e-5 s needs more steps than allowed (its cost per simulated second at N = 8 is in \
         the cost list below and grows faster than N^2, section 4), reported as an error rather than run. A \
         rapier run counted as *diverged* is a fit with a negative damping ratio; a run whose state became \
         non-finite is an error (`diverged at t = ...`).",
        kane.map_or("n/a".into(), |d| format!("{d:.3e}")),
        flexhub_mujoco::MAX_LINKS,
        flexhub_mujoco::MAX_LINKS + 1,
    );
    md
}
