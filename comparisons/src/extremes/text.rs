//! The README text of section 5: what was run, the tables of verdicts and
//! errors, and why the failures happen (with counts from the runs).

use super::grid::Extremes;
use super::Verdict;
use crate::common::{rel_err, sci};
use crate::families::fmt_dt;
use crate::families::GROWTH_TOL;
use flexhub_exact::Plane;
use flexhub_mujoco::{ChainModel, ChainSpec, MujocoError};
use std::fmt::Write as _;

impl Extremes {
    /// The section's heading and its description of the grid.
    pub fn intro(&self) -> String {
        let (quick, max_steps) = (self.quick, self.max_steps);
        let mut md = String::from("## 5. Stability at the extremes\n\n");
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
             `flexhub-exact`; `eigen` is the semi-discrete model (no time error, the same at every dt; for the \
             rapier chain, whose frequencies elsewhere come from its step map at its own dt, the chain's own \
             linearised equations at steady spin, `flexhub_chain::steady_spin_squares`, modes in frequency order), \
             `sim` the simulated run. \
             Command: `flexhub report{}` (section 5). Data: `extremes.csv` (every run), \
             `extremes_out_of_range.csv`, `timing_extremes.csv` (cost).{}\n",
            self.mus.iter().map(|m| m.to_string()).collect::<Vec<_>>().join(", "),
            self.t_scale,
            self.names.join(", "),
            self.dts.iter().map(|&d| fmt_dt(d)).collect::<Vec<_>>().join(", "),
            if quick { " --quick" } else { "" },
            if quick { " Quick mode: mu in {0, 100} only, and eta = 1000 with mu = 100 left out (its exact solution alone takes ~20 s)." } else { "" }
        );
        md
    }

    /// The verdicts of setting `s` on case `c`: one, or one per dt.
    fn summary(&self, c: usize, s: usize) -> String {
        let per_dt: Vec<&Verdict> = (0..self.dts.len()).map(|d| &self.verdicts[self.job(c, d, s)]).collect();
        if per_dt.iter().all(|v| *v == per_dt[0]) {
            format!("{}, every dt", per_dt[0].name())
        } else {
            per_dt
                .iter()
                .zip(self.dts)
                .map(|(v, &d)| format!("{} at {}", v.name(), fmt_dt(d)))
                .collect::<Vec<_>>()
                .join("; ")
        }
    }

    /// The simulated error of mode `k` of run `(c, d, s)`, or its growth.
    fn sim_err(&self, c: usize, d: usize, s: usize, k: usize) -> String {
        let j = self.job(c, d, s);
        match (&self.sims[j][k], &self.exact[c], &self.verdicts[j]) {
            (Ok(m), Ok(e), Verdict::Stable) => sci(rel_err(Some(m.omega * self.t_scale), Some(e[k]))),
            (Ok(m), _, v) if v.diverged() && m.grows(self.t_scale) => format!("grows {}/s", sci(m.sigma)),
            // The run's other mode grows; this one does not.
            (Ok(m), _, v) if v.diverged() => format!("does not grow (sigma {}/s)", sci(m.sigma)),
            _ => "n/a".into(),
        }
    }

    /// The settings the tables name: the Linear and the Stiffened modal beam.
    fn modal_settings(&self) -> (usize, usize) {
        let lin = self.names.iter().position(|n| n.starts_with("Linear")).unwrap_or(0);
        let stf = self.names.iter().position(|n| n.starts_with("Stiffened")).unwrap_or(self.n_set() - 1);
        (lin, stf)
    }

    /// The settings of the chain table: all but the two modal beams.
    fn chain_settings(&self) -> Vec<usize> {
        let (lin, stf) = self.modal_settings();
        (0..self.n_set()).filter(|&s| s != lin && s != stf).collect()
    }

    /// The step of the tables' single-dt columns (1 ms, else the first).
    fn d_mid(&self) -> usize {
        self.dts.iter().position(|&d| (d - 1e-3).abs() < 1e-12).unwrap_or(0)
    }

    /// The table of the two modal beams, one row per case.
    pub fn model_table(&self) -> String {
        let (lin, stf) = self.modal_settings();
        let (d_first, d_mid, d_last) = (0, self.d_mid(), self.dts.len() - 1);
        let dts = self.dts;
        let mut md = String::new();
        let _ = writeln!(
            md,
            "| eta | mu | alpha | exact omega_1, omega_2 | {L} | {L} sim err omega_1 (dt = {}) | {S} | {S} eigen err omega_1 / omega_2 | {S} sim err omega_1 (dt = {} / {} / {}) | {S} sim err omega_2 (same dts) |\n|---|---|---|---|---|---|---|---|---|---|",
            fmt_dt(dts[d_mid]),
            fmt_dt(dts[d_first]),
            fmt_dt(dts[d_mid]),
            fmt_dt(dts[d_last]),
            L = self.names[lin],
            S = self.names[stf],
        );
        for (c, &(eta, mu, alpha)) in self.cases.iter().enumerate() {
            let ex = match &self.exact[c] {
                Ok(e) => format!("{:.6} / {:.6}", e[0], e[1]),
                Err(e) => format!("error: {e}"),
            };
            let ee =
                |k: usize| sci(rel_err(self.eigen_mode(c, stf, k).map(|m| m.omega), self.exact_omega(c, k)));
            let sim = |d: usize, k: usize| self.sim_err(c, d, stf, k);
            let _ = writeln!(
                md,
                "| {eta} | {mu} | {alpha} | {ex} | {} | {} | {} | {} / {} | {} / {} / {} | {} / {} / {} |",
                self.summary(c, lin),
                self.sim_err(c, d_mid, lin, 0),
                self.summary(c, stf),
                ee(0),
                ee(1),
                sim(d_first, 0),
                sim(d_mid, 0),
                sim(d_last, 0),
                sim(d_first, 1),
                sim(d_mid, 1),
                sim(d_last, 1),
            );
        }
        md
    }

    /// The link chains and the hooked beam, one table for all of them.
    pub fn chain_table(&self) -> String {
        let chain_sets = self.chain_settings();
        let mut md = String::new();
        if chain_sets.is_empty() {
            return md;
        }
        let d_mid = self.d_mid();
        let _ = writeln!(
            md,
                "\n**The link chains and the hooked beam at the extremes** ({}; every dt as above; `sim err` at dt = {}; the reason is the \
                 first error's, if any):\n\n| eta | mu | alpha | setting | verdicts | sim err omega_1 | sim err omega_2 | reason |\n|---|---|---|---|---|---|---|---|",
            chain_sets.iter().map(|&s| self.names[s].as_str()).collect::<Vec<_>>().join(", "),
            fmt_dt(self.dts[d_mid])
        );
        for (c, &(eta, mu, alpha)) in self.cases.iter().enumerate() {
            for &s in &chain_sets {
                let reason = (0..self.dts.len())
                    .find_map(|d| match &self.verdicts[self.job(c, d, s)] {
                        Verdict::Error(e) => Some(format!("dt = {}: {e}", fmt_dt(self.dts[d]))),
                        _ => None,
                    })
                    .unwrap_or_default();
                let _ = writeln!(
                    md,
                    "| {eta} | {mu} | {alpha} | {} | {} | {} | {} | {reason} |",
                    self.names[s],
                    self.summary(c, s),
                    self.sim_err(c, d_mid, s, 0),
                    self.sim_err(c, d_mid, s, 1)
                );
            }
        }
        md
    }

    /// Runs of setting `s` (at step `d`, if given) whose verdict passes `f`.
    fn count(&self, s: usize, d: Option<usize>, f: &dyn Fn(&Verdict) -> bool) -> usize {
        self.jobs
            .iter()
            .zip(&self.verdicts)
            .filter(|(&(_, dj, sj), v)| sj == s && d.is_none_or(|d| d == dj) && f(v))
            .count()
    }

    /// Why the failures happen, with counts from the runs; `oor_md`: the
    /// rows of the out-of-range table, `cost_md`: the cost list.
    pub fn what_fails(&self, oor_md: &str, cost_md: &str) -> String {
        let (lin, stf) = self.modal_settings();
        let n_set = self.n_set();
        let per_set = self.jobs.len() / n_set;
        let lin_div = self.count(lin, None, &|v| *v == Verdict::DivergedPhysical);
        let num_of = |s: usize| self.count(s, None, &|v| *v == Verdict::DivergedNumerical);
        let stf_num = num_of(stf);
        let others: Vec<String> = (0..n_set)
            .filter(|&s| s != stf && num_of(s) > 0)
            .map(|s| format!("{} {}", self.names[s], num_of(s)))
            .collect();
        let others_text = if others.is_empty() {
            "no other setting has one".to_string()
        } else {
            format!("the grid's other numerically diverged runs: {}", others.join(", "))
        };
        let any_err =
            (0..n_set).map(|s| self.count(s, None, &|v| matches!(v, Verdict::Error(_)))).sum::<usize>();
        let stf_ok = self.count(stf, None, &|v| *v == Verdict::Stable);
        let exact_err = self.exact.iter().filter(|e| e.is_err()).count();
        // Worst space error of the Stiffened setting, and where.
        let worst = (0..self.cases.len())
            .filter_map(|c| {
                let m = self.eigen_mode(c, stf, 0)?;
                Some((rel_err(Some(m.omega), Some(self.exact_omega(c, 0)?)).abs(), c))
            })
            .max_by(|a, b| a.0.total_cmp(&b.0));
        let worst_text = worst.map_or(String::new(), |(e, c)| {
            let (eta, mu, alpha) = self.cases[c];
            format!(
                " The largest omega_1 eigen error is {} at eta = {eta}, mu = {mu}, alpha = {alpha}.",
                sci(e)
            )
        });
        let chain_md = self.chain_failures();
        let mut md = String::new();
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
             energy of every undamped mode, so no dt diverges ({stf_num} of its runs diverged numerically; {others_text}). What goes \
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
            self.names[lin],
            self.names[stf],
            self.cases.len(),
        );
        md
    }

    /// Why the chains fail, with counts: MuJoCo's Euler step limit and
    /// nesting limit, rapier's record cost and damping.
    fn chain_failures(&self) -> String {
        let chain_sets = self.chain_settings();
        let mut md = String::new();
        for &s in &chain_sets {
            let per_dt: Vec<String> = (0..self.dts.len())
                .map(|d| {
                    let of = |f: &dyn Fn(&Verdict) -> bool| self.count(s, Some(d), f);
                    let total = of(&|_| true);
                    format!(
                        "dt = {}: {} stable, {} diverged (numerical), {} diverged (model), {} error of {total}",
                        fmt_dt(self.dts[d]),
                        of(&|v| *v == Verdict::Stable),
                        of(&|v| *v == Verdict::DivergedNumerical),
                        of(&|v| *v == Verdict::DivergedPhysical),
                        of(&|v| matches!(v, Verdict::Error(_)))
                    )
                })
                .collect();
            let _ = writeln!(md, "* {}: {}.", self.names[s], per_dt.join("; "));
        }
        if chain_sets.is_empty() {
            return md;
        }
        md.push_str(&chain_causes());
        for &s in &chain_sets {
            if self.setting(0, s).family() == "rapier chain" {
                md.push_str(&self.step_map_divergences(s));
            }
        }
        md
    }

    /// Why a step-map chain's runs diverge, from its runs: its model's
    /// stability, the runs that grow at the Nyquist frequency `pi/dt`,
    /// their `omega_2 dt`, and the cases whose verdict is not monotone in dt.
    fn step_map_divergences(&self, s: usize) -> String {
        let model_stable = (0..self.cases.len())
            .filter(|&c| {
                self.eigen[c * self.n_set() + s].as_ref().is_ok_and(|v| v.iter().all(|m| m.sigma <= 0.0))
            })
            .count();
        let diverged: Vec<(usize, usize)> = self
            .jobs
            .iter()
            .zip(&self.verdicts)
            .filter(|(&(_, _, sj), v)| sj == s && v.diverged())
            .map(|(&(c, d, _), _)| (c, d))
            .collect();
        let model_div = diverged
            .iter()
            .filter(|&&(c, d)| self.verdicts[self.job(c, d, s)] == Verdict::DivergedPhysical)
            .count();
        // The growing mode of each diverged run, and whether it oscillates at pi/dt.
        let growing = |c: usize, d: usize| {
            self.sims[self.job(c, d, s)].iter().flatten().find(|m| m.grows(self.t_scale)).copied()
        };
        let at_nyquist = |c: usize, d: usize| {
            growing(c, d).is_some_and(|m| (m.omega * self.dts[d] / std::f64::consts::PI - 1.0).abs() < 1e-6)
        };
        let where_ = |c: usize, d: usize| {
            let (eta, mu, alpha) = self.cases[c];
            format!("eta = {eta}, mu = {mu}, alpha = {alpha}, dt = {}", fmt_dt(self.dts[d]))
        };
        // Exact omega_2 dt (nondimensional) of the Nyquist runs.
        let nyquist: Vec<f64> = diverged
            .iter()
            .filter(|&&(c, d)| at_nyquist(c, d))
            .filter_map(|&(c, d)| Some(self.exact_omega(c, 1)? * self.dts[d] / self.t_scale))
            .collect();
        let (lo, hi) = nyquist.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), &x| (lo.min(x), hi.max(x)));
        let others: Vec<String> = diverged
            .iter()
            .filter(|&&(c, d)| !at_nyquist(c, d))
            .filter_map(|&(c, d)| {
                let m = growing(c, d)?;
                Some(format!("{} at {}", sci(m.sigma / m.omega), where_(c, d)))
            })
            .collect();
        // Cases with a diverged run at some dt and a stable one at a larger dt.
        let non_monotone: Vec<String> = (0..self.cases.len())
            .filter(|&c| {
                let v = |d: usize| &self.verdicts[self.job(c, d, s)];
                (0..self.dts.len())
                    .any(|d| v(d).diverged() && (d + 1..self.dts.len()).any(|e| *v(e) == Verdict::Stable))
            })
            .map(|c| {
                let (eta, mu, alpha) = self.cases[c];
                format!("eta = {eta}, mu = {mu}, alpha = {alpha} ({})", self.summary(c, s))
            })
            .collect();
        let list = |v: &[String]| if v.is_empty() { "none".to_string() } else { v.join("; ") };
        let mut md = String::new();
        let _ = write!(
            md,
            "* {}: its model (the chain's own equations at steady spin, the `eigen` columns) has sigma <= 0 in \
             {model_stable} of {} cases, so {model_div} of its {} diverged runs are *diverged (model)* and {} \
             *diverged (numerical)*. {} of them grow at the step's Nyquist frequency `omega = pi/dt` (a step-map \
             eigenvalue on the negative real axis beyond -1: the state flips sign every step)",
            self.names[s],
            self.cases.len(),
            diverged.len(),
            diverged.len() - model_div,
            nyquist.len(),
        );
        if !nyquist.is_empty() {
            let _ = write!(
                md,
                ", each with the exact `omega_2 dt` between {} and {} (above pi: the step does not resolve mode 2)",
                sci(lo),
                sci(hi)
            );
        }
        let _ = writeln!(
            md,
            ". The other {} grow at `sigma / omega` = {} (above the linearisation's noise bound {:e}; not \
             investigated further). Verdicts not monotone in dt (diverged at one dt, stable at a larger one): {}.",
            others.len(),
            list(&others),
            flexhub_rapier_chain::SIGMA_NOISE,
            list(&non_monotone)
        );
        md
    }
}

/// Why the MuJoCo and the rapier chain fail (the limits computed).
fn chain_causes() -> String {
    let kane = ChainSpec::kane(20)
        .map_err(MujocoError::from)
        .and_then(ChainModel::new)
        .map(|s| 2.0 / s.omega_max_estimate());
    let nesting = match ChainSpec::nondimensional(Plane::InPlane, flexhub_mujoco::MAX_LINKS + 1, 0.0, 0.0)
        .map_err(MujocoError::from)
        .and_then(ChainModel::new)
    {
        Err(e) => format!("`{e}`"),
        Ok(_) => "accepted".into(),
    };
    let mut md = String::new();
    let _ = writeln!(
        md,
        "* Why the MuJoCo chain fails: semi-implicit Euler is stable only for dt < 2/omega_max, omega_max the \
         chain's highest frequency (the zig-zag mode, `omega_max^2 ~ 48 EI/(rhoA h^4)`, plus the centrifugal \
         stiffening at high eta and the tip mass's effect on the last link). For the Kane beam with N = 20 that \
         limit is {} s, so every step from 1e-3 s up diverges (spectral radius of the step map > 1: *diverged \
         (numerical)*), at any eta; the limit falls as 1/N^2, so a finer chain needs a proportionally smaller \
         step. The chain cannot be refined past {} links: MuJoCo 2.2.2's XML reader stops at a nesting depth \
         that leaves 96 bodies (hub + 95 links); N = {} gives {nesting}.\n\
         * Why the rapier chain fails: its frequencies come from its step map linearised at steady spin \
         (`4 N K` steps, K the steps of half a radian of omega_1), each mode identified by MAC >= 0.9 against the \
         exact shape; (i) where the chain's mode no longer resembles the exact one (coarse N = 8 against a large \
         tip mass or spin) it is reported as `mode k not identified` with its best MAC, never as another mode; \
         (ii) at dt = 1e-5 s, or with a tip mass that lowers omega_1, the linearisation needs more steps than \
         allowed and is reported as an error rather than run. A rapier run counted as *diverged* has a step-map \
         eigenvalue growing faster than the linearisation's noise (Re s > 2e-5 |s|); a run whose state became \
         non-finite is an error (`diverged at t = ...`).",
        kane.map_or("n/a".into(), |d| format!("{d:.3e}")),
        flexhub_mujoco::MAX_LINKS,
        flexhub_mujoco::MAX_LINKS + 1,
    );
    md
}
