//! The decision: enumerate the candidates, predict their error and cost,
//! take the cheapest that meets the tolerance.

use crate::advice::{basis_text, Advice, Candidate, Choice, ModeAdvice};
use crate::candidates::{family_candidates, rigid_candidate, Family};
use crate::cost::REFERENCE_STEP_NS;
use crate::predict::{exact_omegas, tip_mode_errors, Role, MAX_MODES};
use crate::request::{AdviceRequest, Allowed, Quantity};
use crate::scene::AdviceScene;
use crate::timestep::phase_error;
use crate::AdviceError;
use flexhub_beam::{Basis, Integrator, Model, Plane};

/// Spins at which the advisor evaluates the error: `count` evenly over the range \[rad/s\].
pub(crate) fn spin_samples(scene: &AdviceScene, count: usize) -> Vec<f64> {
    let (lo, hi) = (scene.motion.min_spin_rate, scene.motion.max_spin_rate);
    if hi > lo {
        (0..count).map(|i| lo + (hi - lo) * i as f64 / (count - 1) as f64).collect()
    } else {
        vec![hi]
    }
}

/// Spins the advisor samples per range.
pub const PREDICTION_SPINS: usize = 9;

/// Rotating-basis design points: the fastest spin and mid-range, as `eta_d` (in-plane `EI`).
pub(crate) fn design_etas(scene: &AdviceScene) -> Vec<f64> {
    let (lo, hi) = (scene.motion.min_spin_rate, scene.motion.max_spin_rate);
    let t = scene.time_scale(Plane::InPlane);
    let mut v = Vec::new();
    if hi > 0.0 {
        v.push(hi * t);
        if hi > lo {
            v.push(0.5 * (lo + hi) * t);
        }
    }
    v
}

/// Advises the cheapest model that meets `request` in `scene`.
///
/// # Errors
/// [`AdviceError::InvalidParameter`] / [`AdviceError::Contradiction`] for
/// a bad request or a bad hand-made scene ([`AdviceScene::validate`]); [`AdviceError::LinearDiverges`] if only Linear (and
/// possibly rigid, failing) is allowed and it diverges in-plane inside the
/// spin range; [`AdviceError::NoModelMeetsTolerance`] if nothing allowed
/// meets the tolerance; exact-solver and beam errors for parameters
/// outside their validated ranges.
pub fn advise(scene: &AdviceScene, request: &AdviceRequest) -> Result<Advice, AdviceError> {
    scene.validate()?;
    request.validate()?;
    let tol = request.tolerance;
    let ends = spin_samples(scene, PREDICTION_SPINS);
    let hi = scene.motion.max_spin_rate;
    let mut reasons = vec![scene_reason(scene)];

    // Linear divergence (seed section 1): in-plane Linear s_1 = omega_1(0)^2 - Omega^2.
    let onset = exact_omegas(scene, Plane::InPlane, 0.0, 1)?[0];
    let linear_diverges = request.planes.planes().contains(&Plane::InPlane) && hi >= onset;
    if linear_diverges {
        reasons.push(format!(
            "linear: excluded, its in-plane first mode diverges at Omega = omega_1(0) = {onset:.4} rad/s <= max spin {hi:.4} rad/s"
        ));
    }
    let allowed = request.allowed;
    let mut candidates = Vec::new();
    if allowed.rigid {
        candidates.push(rigid_candidate(scene, request, &ends, &mut reasons)?);
    }
    if allowed.second_order && scene.host.integrator != Integrator::ImplicitMidpoint {
        reasons.push(
            "second order: excluded, it steps with the implicit midpoint rule only (the host's integrator is generalized-alpha)"
                .into(),
        );
    }
    let families = families(scene, allowed, linear_diverges);
    candidates.extend(family_candidates(scene, request, &families, &ends)?);

    let best = candidates
        .iter()
        .filter(|c| c.excluded.is_none() && c.predicted_error <= tol)
        .min_by(|a, b| a.cost_ns.total_cmp(&b.cost_ns).then(a.predicted_error.total_cmp(&b.predicted_error)))
        .cloned();
    let Some(best) = best else {
        if linear_diverges && allowed.linear && !allowed.stiffened {
            let eta_onset = onset * scene.time_scale(Plane::InPlane);
            return Err(AdviceError::LinearDiverges { spin_max: hi, spin_onset: onset, eta_onset });
        }
        return Err(no_model_meets(tol, &candidates));
    };

    describe_families(&candidates, tol, &mut reasons);
    reasons.push(format!(
        "reference: flexhub-reference (geometrically exact, 16 elements), the ladder's top rung: the truth the tip validation measures against, not offered for real time ({:.0} ns per step, {:.0}x the choice)",
        REFERENCE_STEP_NS,
        REFERENCE_STEP_NS / best.cost_ns.max(1.0)
    ));
    let modes = mode_roles(scene, request, &best)?;
    let conservative = explain_choice(&best, &modes, scene.host.dt, tol, &mut reasons);
    Ok(Advice {
        choice: best.choice,
        request: *request,
        predicted_error: best.predicted_error,
        predicted_cost_ns: best.cost_ns,
        reference_cost_ns: REFERENCE_STEP_NS,
        candidate: best,
        modes,
        conservative,
        reasons,
        candidates,
        beam: scene.beam,
        section: scene.section.clone(),
        host: scene.host,
    })
}

/// The first reason: the scene as the advisor reads it.
fn scene_reason(scene: &AdviceScene) -> String {
    let (lo, hi) = (scene.motion.min_spin_rate, scene.motion.max_spin_rate);
    let t_in = scene.time_scale(Plane::InPlane);
    let table = match &scene.section {
        Some(s) => {
            format!("section table of {} stations (eta of its span averages), ", s.section().stations().len())
        }
        None => String::new(),
    };
    format!(
        "scene: {table}spin {:.4}..{:.4} rad/s (eta {:.3}..{:.3} in-plane), alpha = {:.3}, mu = {:.3}, dt = {:.3e} s, {:?}, bandwidth {:.3} rad/s",
        lo,
        hi,
        lo * t_in,
        hi * t_in,
        scene.alpha(),
        scene.mu(),
        scene.host.dt,
        scene.host.integrator,
        scene.motion.bandwidth
    )
}

/// The allowed beam families, the ladder's rungs in order: Linear (unless
/// it diverges), Stiffened on the static basis, on each rotating design
/// point and on the enriched basis, SecondOrder on the static and the
/// enriched basis (implicit-midpoint hosts only: its step is the midpoint
/// rule); on a section table the same families, on the table's own bases.
pub(crate) fn families(scene: &AdviceScene, allowed: Allowed, linear_diverges: bool) -> Vec<Family> {
    let mut families = Vec::new();
    if allowed.linear && !linear_diverges {
        families.push(Family { model: Model::Linear, basis: Basis::Static });
    }
    if allowed.stiffened {
        families.push(Family { model: Model::Stiffened, basis: Basis::Static });
        if allowed.rotating_basis {
            for eta in design_etas(scene) {
                families.push(Family { model: Model::Stiffened, basis: Basis::Rotating { design_eta: eta } });
            }
        }
        if allowed.enriched_basis {
            families.push(Family { model: Model::Stiffened, basis: Basis::Enriched });
        }
    }
    if allowed.second_order && scene.host.integrator == Integrator::ImplicitMidpoint {
        families.push(Family { model: Model::SecondOrder, basis: Basis::Static });
        if allowed.enriched_basis {
            families.push(Family { model: Model::SecondOrder, basis: Basis::Enriched });
        }
    }
    families
}

/// The refusal when no candidate meets `tol`: the most accurate one and what limits it.
fn no_model_meets(tol: f64, candidates: &[Candidate]) -> AdviceError {
    match candidates.iter().min_by(|a, b| a.predicted_error.total_cmp(&b.predicted_error)) {
        Some(b) => AdviceError::NoModelMeetsTolerance {
            tolerance: tol,
            best_error: b.predicted_error,
            best_model: b.choice.to_string(),
            reason: limit_reason(b),
        },
        None => AdviceError::NoModelMeetsTolerance {
            tolerance: tol,
            best_error: f64::INFINITY,
            best_model: "none".into(),
            reason: "no allowed candidate".into(),
        },
    }
}

/// The reasons for the chosen candidate (extrapolation, cancelling
/// errors, time step, cost); returns whether its prediction is an upper
/// estimate.
fn explain_choice(
    best: &Candidate,
    modes: &[ModeAdvice],
    h: f64,
    tol: f64,
    reasons: &mut Vec<String>,
) -> bool {
    let mut conservative = false;
    if let Some(p) = best.extrapolation_order {
        conservative = true;
        reasons.push(format!(
            "n = {}: modal error extrapolated from the computed n = 6, 8 with order p = {p:.2}; the order rises with n before the asymptotic range (beam README), so this is an upper estimate",
            best.choice.modes()
        ));
    }
    let (em, et) = (best.modal_error, best.time_error);
    if em * et < 0.0 && em.abs().min(et.abs()) > 0.25 * em.abs().max(et.abs()) {
        conservative = true;
        reasons.push(format!(
            "modal error {em:.2e} and integrator phase error {et:.2e} have opposite signs and may cancel: the bound {:.2e} is an upper estimate (signed estimate {:.2e})",
            best.predicted_error, best.predicted_signed
        ));
    }
    let qs: Vec<String> = modes
        .iter()
        .filter(|m| m.role == Role::QuasiStatic)
        .map(|m| format!("{:?} {}", m.plane, m.index))
        .collect();
    if qs.is_empty() {
        if best.choice != Choice::Rigid {
            reasons.push(format!(
                "time step: every mode is resolved at dt = {h:.3e} s (phase error <= tolerance): all dynamic"
            ));
        }
    } else {
        reasons.push(format!(
            "time step: modes {} have phase error above the tolerance at dt = {h:.3e} s: treat them quasi-statically (or damp them: generalized-alpha)",
            qs.join(", ")
        ));
    }
    reasons.push(format!(
        "cost: {:.0} ns per step (c0 + c2 (2n)^2 + c3 (2n)^3 fitted per model to measured step costs, cost module)",
        best.cost_ns
    ));
    reasons.push(format!(
        "choice: {} -- the cheapest with predicted error {:.3e} <= {tol:.1e} ({})",
        best.choice,
        best.predicted_error,
        limit_reason(best)
    ));
    conservative
}

fn limit_reason(c: &Candidate) -> String {
    let parts = [
        ("modal", c.modal_error.abs()),
        ("time step", c.time_error.abs()),
        ("quasi-static", c.quasi_static_error),
        ("model (dropped terms)", c.model_floor),
    ];
    let (name, _) = parts.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap_or(&parts[0]);
    format!(
        "dominated by the {name} error: modal {:.2e}, time step {:.2e}, quasi-static {:.2e}, model {:.2e}{}",
        c.modal_error,
        c.time_error,
        c.quasi_static_error,
        c.model_floor,
        c.worst_plane.map_or(String::new(), |p| format!(", worst {p:?} at {:.4} rad/s", c.worst_spin))
    )
}

/// One line per family: its cheapest passing `n`.
fn describe_families(candidates: &[Candidate], tol: f64, reasons: &mut Vec<String>) {
    let mut seen: Vec<String> = Vec::new();
    for c in candidates.iter().filter(|c| c.choice != Choice::Rigid) {
        let family = match c.choice {
            Choice::Linear { .. } => "linear".to_string(),
            Choice::Stiffened { basis, .. } => format!("stiffened, {}", basis_text(basis)),
            Choice::SecondOrder { basis, .. } => format!("second order, {}", basis_text(basis)),
            Choice::Rigid => "rigid".to_string(),
        };
        if seen.contains(&family) {
            continue;
        }
        seen.push(family.clone());
        let same: Vec<&Candidate> = candidates
            .iter()
            .filter(|d| {
                std::mem::discriminant(&d.choice) == std::mem::discriminant(&c.choice)
                    && d.choice.basis() == c.choice.basis()
            })
            .collect();
        match same.iter().find(|d| d.predicted_error <= tol) {
            Some(d) => reasons.push(format!(
                "{family}: n = {} is the smallest meeting the tolerance (predicted {:.2e}, {:.0} ns)",
                d.choice.modes(),
                d.predicted_error,
                d.cost_ns
            )),
            None => {
                let b = same.iter().min_by(|a, b| a.predicted_error.total_cmp(&b.predicted_error));
                if let Some(b) = b {
                    reasons.push(format!(
                        "{family}: no n <= {MAX_MODES} meets the tolerance (best n = {}: {:.2e})",
                        b.choice.modes(),
                        b.predicted_error
                    ));
                }
            }
        }
    }
}

/// Roles of the chosen model's modes at the fastest spin.
fn mode_roles(
    scene: &AdviceScene,
    request: &AdviceRequest,
    best: &Candidate,
) -> Result<Vec<ModeAdvice>, AdviceError> {
    let Some(beam) = crate::build::beam_for(&best.choice, scene)? else {
        return Ok(Vec::new());
    };
    let (h, integ, tol) = (scene.host.dt, scene.host.integrator, request.tolerance);
    let hi = scene.motion.max_spin_rate;
    let mut out = Vec::new();
    for &plane in request.planes.planes() {
        let tip = if request.quantity == Quantity::TipDeflection {
            Some(tip_mode_errors(&beam, scene, plane, hi)?)
        } else {
            None
        };
        let w = crate::predict::model_omegas(&beam, plane, hi, beam.modes())?;
        let exact = exact_omegas(scene, plane, hi, w.len())?;
        for (j, (w, &exact_omega)) in w.iter().zip(&exact).enumerate() {
            let w = w.unwrap_or(0.0);
            let e_t = phase_error(integ, w, h);
            let role = match &tip {
                Some(t) => {
                    if t[j].1 <= t[j].2 {
                        Role::Dynamic
                    } else {
                        Role::QuasiStatic
                    }
                }
                None => {
                    if j < request.modes || e_t.abs() <= tol {
                        Role::Dynamic
                    } else {
                        Role::QuasiStatic
                    }
                }
            };
            out.push(ModeAdvice {
                plane,
                index: j + 1,
                omega: w,
                exact_omega,
                omega_dt: w * h,
                phase_error: e_t,
                role,
            });
        }
    }
    Ok(out)
}
