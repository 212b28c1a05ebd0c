//! Section 5: stability at the extremes. Every setting of
//! [`crate::families::settings::extremes`] on `eta` in {0, 1e-6, 1, 10, 100, 1000},
//! `mu` in {0, 1, 100}, `alpha` in {0, 10}, `dt` from 1e-5 s to 1/60 s:
//! stable / diverged / error, the frequency error against the exact
//! solution, and the cost; plus three cases beyond the exact solver's
//! validated range. The section measures every run ([`grid`]), writes its
//! rows ([`rows`]) and explains them ([`text`]).

mod grid;
mod rows;
mod text;

use crate::families::{FamilyResult, Measured, Mode};
use crate::output::Report;
use crate::{ReportError, ReportOptions};
use grid::Extremes;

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

    fn diverged(&self) -> bool {
        matches!(self, Verdict::DivergedPhysical | Verdict::DivergedNumerical)
    }
}

fn verdict(sim: &[FamilyResult<Measured>; 2], eigen: &FamilyResult<Vec<Mode>>, time_scale: f64) -> Verdict {
    let mut grows = false;
    for m in sim {
        match m {
            Err(e) => return Verdict::Error(e.to_string()),
            Ok(m) => grows |= m.grows(time_scale),
        }
    }
    let model_grows = eigen.as_ref().is_ok_and(|v| v.iter().any(|m| m.sigma > 0.0));
    match (grows, model_grows) {
        (false, _) => Verdict::Stable,
        (true, true) => Verdict::DivergedPhysical,
        (true, false) => Verdict::DivergedNumerical,
    }
}

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let ex = Extremes::measure(options)?;
    let (timings, cost_md) = ex.timing_rows();
    report.rows("timing_extremes.csv", &timings)?;
    report.rows("extremes.csv", &ex.run_rows())?;
    let (out_of_range, oor_md) = rows::out_of_range();
    report.rows("extremes_out_of_range.csv", &out_of_range)?;
    let mut md = ex.intro();
    md.push_str(&ex.model_table());
    md.push_str(&ex.chain_table());
    md.push_str(&ex.what_fails(&oor_md, &cost_md));
    report.md(&md);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::families::chains::RapierLinkChain;
    use crate::families::{kane_scene, Family, ModeQuery, SpinCase};
    use flexhub_exact::Plane;

    /// The rapier N = 8 chain on the full report's (eta 100, mu 100,
    /// alpha 10) case at dt = 1e-3: its run grows (mode 2, at the step's
    /// Nyquist frequency), and its step map at dt = 1e-5 (what the eigen
    /// columns used to be) grows too, so the run was called *diverged
    /// (model)*. The chain's own equations are stable and do not depend on
    /// dt: the divergence is numerical.
    #[test]
    fn a_step_map_chain_is_judged_by_its_model_not_by_its_step_map() {
        let (eta, mu, alpha) = (100.0, 100.0, 10.0);
        let query = ModeQuery { plane: Plane::InPlane, alpha, mu, modes: 2 };
        let model = |dt: f64| RapierLinkChain::new(8, dt).model_modes(&query, eta).unwrap();
        let m = model(1e-5);
        assert_eq!(m, model(1e-3), "the model does not depend on dt");
        assert!(m.iter().all(|m| m.sigma == 0.0 && m.omega > 0.0), "{m:?}");
        // What the old eigen columns held: the step map at the grid's first dt, growing.
        let step_map = RapierLinkChain::new(8, 1e-5).frequencies_at(&query, eta).unwrap();
        assert!(step_map.iter().any(|m| m.sigma > 0.0), "{step_map:?}");

        let scene = kane_scene().unwrap();
        let case = SpinCase::nondimensional(&scene, Plane::InPlane, eta, alpha, mu);
        let t = case.time_scale();
        let chain = RapierLinkChain::new(8, 1e-3);
        let sim = [1, 2].map(|k| chain.free_vibration(&case, k, 100_000));
        assert!(sim[1].as_ref().unwrap().grows(t), "{sim:?}");
        assert_eq!(verdict(&sim, &Ok(m), t), Verdict::DivergedNumerical);
        assert_eq!(verdict(&sim, &Ok(step_map), t), Verdict::DivergedPhysical, "the old verdict");
    }
}
