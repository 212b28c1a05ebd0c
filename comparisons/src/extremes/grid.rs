//! The grid of section 5 and everything measured on it.

use super::{verdict, Verdict};
use crate::common::progress;
use crate::families::{kane_scene, settings, Family, FamilyResult, Measured, Mode, ModeQuery, SpinCase};
use crate::{ReportError, ReportOptions};
use flexhub_exact::{frequencies, ExactError, Plane, Problem};
use rayon::prelude::*;

const ETAS: [f64; 6] = [0.0, 1e-6, 1.0, 10.0, 100.0, 1000.0];
const ALPHAS: [f64; 2] = [0.0, 10.0];
const DTS_FULL: [f64; 5] = [1e-5, 1e-4, 1e-3, 1e-2, 1.0 / 60.0];
const DTS_QUICK: [f64; 3] = [1e-5, 1e-3, 1.0 / 60.0];

/// Every run of section 5: per case `(eta, mu, alpha)`, per step `dt`, per
/// setting (`jobs`, in that order), and what each gave.
pub(super) struct Extremes {
    pub quick: bool,
    pub dts: &'static [f64],
    pub mus: &'static [f64],
    /// `(eta, mu, alpha)`.
    pub cases: Vec<(f64, f64, f64)>,
    /// Labels of the settings.
    pub names: Vec<String>,
    pub max_steps: usize,
    /// `(case, dt, setting)` of every run.
    pub jobs: Vec<(usize, usize, usize)>,
    /// Per case: exact in-plane `omega_1, omega_2`.
    pub exact: Vec<Result<[f64; 2], ExactError>>,
    /// Per `(case, setting)`: the semi-discrete model's modes
    /// ([`crate::families::Family::model_modes`]: no time step, so one per case).
    pub eigen: Vec<FamilyResult<Vec<Mode>>>,
    /// Per job: the free vibrations of modes 1 and 2.
    pub sims: Vec<[FamilyResult<Measured>; 2]>,
    /// Per job.
    pub verdicts: Vec<Verdict>,
    /// The probe of the timings (eta = 10, alpha = mu = 0).
    pub probe: SpinCase,
    /// Time scale `T` of the beam \[s\].
    pub t_scale: f64,
}

impl Extremes {
    /// Runs every setting on every case and step, in parallel, collected in order.
    pub fn measure(options: &ReportOptions) -> Result<Self, ReportError> {
        let scene = kane_scene()?;
        let quick = options.quick;
        let dts: &'static [f64] = if quick { &DTS_QUICK } else { &DTS_FULL };
        let mus: &'static [f64] = if quick { &[0.0, 100.0] } else { &[0.0, 1.0, 100.0] };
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
        let exact_of = |&(eta, mu, alpha): &(f64, f64, f64)| {
            let r = Problem::new(Plane::InPlane, eta, alpha, mu).and_then(|p| frequencies(&p, 2));
            bar.inc(1);
            r.map(|s| [s.omega[0], s.omega[1]])
        };
        let eigen_of = |j: usize| {
            let (eta, mu, alpha) = cases[j / n_set];
            let query = ModeQuery { plane: Plane::InPlane, alpha, mu, modes: 2 };
            let r = settings::extremes(dts[0])[j % n_set].model_modes(&query, eta);
            bar.inc(1);
            r
        };
        let sim_of = |&(c, d, s): &(usize, usize, usize)| {
            let (eta, mu, alpha) = cases[c];
            let case = SpinCase::nondimensional(&scene, Plane::InPlane, eta, alpha, mu);
            let setting = &settings::extremes(dts[d])[s];
            let sim = [1, 2].map(|k| setting.free_vibration(&case, k, max_steps));
            bar.inc(1);
            sim
        };
        let (exact, (eigen, sims)) = rayon::join(
            || cases.par_iter().map(exact_of).collect::<Vec<_>>(),
            || {
                let eigen: Vec<_> = (0..cases.len() * n_set).into_par_iter().map(eigen_of).collect();
                (eigen, jobs.par_iter().map(sim_of).collect::<Vec<_>>())
            },
        );
        bar.finish_and_clear();
        let probe = SpinCase::nondimensional(&scene, Plane::InPlane, 10.0, 0.0, 0.0);
        let t_scale = probe.time_scale();
        let verdicts = jobs
            .iter()
            .zip(&sims)
            .map(|(&(c, _, s), sim)| verdict(sim, &eigen[c * n_set + s], t_scale))
            .collect();
        Ok(Self {
            quick,
            dts,
            mus,
            cases,
            names,
            max_steps,
            jobs,
            exact,
            eigen,
            sims,
            verdicts,
            probe,
            t_scale,
        })
    }

    /// Number of settings.
    pub fn n_set(&self) -> usize {
        self.names.len()
    }

    /// Index of the run `(case, dt, setting)` in `jobs`.
    pub fn job(&self, c: usize, d: usize, s: usize) -> usize {
        (c * self.dts.len() + d) * self.n_set() + s
    }

    /// Setting `s` at step `dts[d]`.
    pub fn setting(&self, d: usize, s: usize) -> Box<dyn Family> {
        settings::extremes(self.dts[d]).swap_remove(s)
    }

    /// The semi-discrete model's mode `k` (0-based) of setting `s` on case `c`.
    pub fn eigen_mode(&self, c: usize, s: usize, k: usize) -> Option<Mode> {
        self.eigen[c * self.n_set() + s].as_ref().ok().and_then(|v| v.get(k).copied())
    }

    /// The exact `omega_k` (0-based `k`) of case `c`.
    pub fn exact_omega(&self, c: usize, k: usize) -> Option<f64> {
        self.exact[c].as_ref().ok().map(|e| e[k])
    }
}
