//! The decision: enumerate the candidates, predict their error and cost,
//! take the cheapest that meets the tolerance.

use crate::cost::StepCost;
use crate::predict::{
    anchor_basis, beam_from, exact_omegas, extrapolate, frequency_total, reference_tip, static_tip,
    tip_mode_errors, ModalTable, Point, Role, ANCHOR_MODES, MAX_MODES,
};
use crate::request::{AdviceRequest, Quantity};
use crate::scene::{AdviceScene, Host};
use crate::timestep::phase_error;
use crate::AdviceError;
use flexhub_beam::{Basis, Model, Plane, SceneBeam};

/// A model configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Choice {
    /// A rigid beam: no beam degree of freedom.
    Rigid,
    /// [`Model::Linear`] with `n` static modes per plane.
    Linear {
        /// Modes per plane.
        n: usize,
    },
    /// [`Model::Stiffened`] with `n` modes per plane of `basis`.
    Stiffened {
        /// Modes per plane.
        n: usize,
        /// The basis.
        basis: Basis,
    },
}

impl Choice {
    /// Modes per plane (0 for rigid).
    #[must_use]
    pub fn modes(&self) -> usize {
        match *self {
            Choice::Rigid => 0,
            Choice::Linear { n } | Choice::Stiffened { n, .. } => n,
        }
    }

    /// The beam model (`None` for rigid).
    #[must_use]
    pub fn model(&self) -> Option<Model> {
        match self {
            Choice::Rigid => None,
            Choice::Linear { .. } => Some(Model::Linear),
            Choice::Stiffened { .. } => Some(Model::Stiffened),
        }
    }

    /// The basis (`None` for rigid).
    #[must_use]
    pub fn basis(&self) -> Option<Basis> {
        match *self {
            Choice::Rigid => None,
            Choice::Linear { .. } => Some(Basis::Static),
            Choice::Stiffened { basis, .. } => Some(basis),
        }
    }
}

impl std::fmt::Display for Choice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Choice::Rigid => write!(f, "rigid"),
            Choice::Linear { n } => write!(f, "Linear, n = {n}, static basis"),
            Choice::Stiffened { n, basis: Basis::Rotating { design_eta } } => {
                write!(f, "Stiffened, n = {n}, rotating basis at eta_d = {design_eta:.4}")
            }
            Choice::Stiffened { n, .. } => write!(f, "Stiffened, n = {n}, static basis"),
        }
    }
}

/// One candidate the advisor weighed.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// The configuration.
    pub choice: Choice,
    /// Predicted error (the bound the decision uses), relative.
    pub predicted_error: f64,
    /// Signed estimate at the worst point (modal and time errors combined with signs).
    pub predicted_signed: f64,
    /// Modal (spatial / model) part at the worst point.
    pub modal_error: f64,
    /// Integrator part at the worst point.
    pub time_error: f64,
    /// Quasi-static truncation part (tip quantity) at the worst point.
    pub quasi_static_error: f64,
    /// Was the modal part extrapolated past n = 8, and with which order.
    pub extrapolation_order: Option<f64>,
    /// Where the worst error sits.
    pub worst_plane: Option<Plane>,
    /// Spin of the worst error \[rad/s\].
    pub worst_spin: f64,
    /// Predicted cost per step \[ns\].
    pub cost_ns: f64,
    /// Why it is excluded, if it is (divergence, not allowed).
    pub excluded: Option<String>,
}

/// Advice on one mode of the chosen model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeAdvice {
    /// Bending plane.
    pub plane: Plane,
    /// Mode number (1-based).
    pub index: usize,
    /// Discrete frequency at the fastest spin \[rad/s\].
    pub omega: f64,
    /// `omega dt` \[-\].
    pub omega_dt: f64,
    /// Integrator phase error at this mode, relative.
    pub phase_error: f64,
    /// Dynamic or quasi-static.
    pub role: Role,
}

/// The advisor's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Advice {
    /// The chosen configuration.
    pub choice: Choice,
    /// The request it answers.
    pub request: AdviceRequest,
    /// Predicted error of the chosen model (bound), relative.
    pub predicted_error: f64,
    /// The chosen candidate's full prediction.
    pub candidate: Candidate,
    /// Predicted cost per step \[ns\].
    pub predicted_cost_ns: f64,
    /// Roles of the chosen model's modes at the host's `dt` (both planes of interest).
    pub modes: Vec<ModeAdvice>,
    /// The prediction is an upper estimate (pre-asymptotic extrapolation
    /// or modal and time errors of opposite sign): the chosen model may be
    /// more accurate than needed.
    pub conservative: bool,
    /// One line per decision.
    pub reasons: Vec<String>,
    /// Every candidate weighed (for the report).
    pub candidates: Vec<Candidate>,
    /// The scene's beam.
    pub beam: SceneBeam,
    /// The scene's host stepping.
    pub host: Host,
}

impl Advice {
    /// Modes to integrate in time, per plane: `(plane, mode numbers)`.
    #[must_use]
    pub fn dynamic_modes(&self, plane: Plane) -> Vec<usize> {
        self.modes.iter().filter(|m| m.plane == plane && m.role == Role::Dynamic).map(|m| m.index).collect()
    }
}

impl std::fmt::Display for Advice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "choice: {}", self.choice)?;
        writeln!(
            f,
            "predicted error: {:.3e} (tolerance {:.1e}{})",
            self.predicted_error,
            self.request.tolerance,
            if self.conservative { ", upper estimate" } else { "" }
        )?;
        writeln!(f, "predicted cost: {:.0} ns per step", self.predicted_cost_ns)?;
        for m in &self.modes {
            writeln!(
                f,
                "mode {:?} {}: omega = {:.4} rad/s, omega dt = {:.3}, phase error {:.2e}: {:?}",
                m.plane, m.index, m.omega, m.omega_dt, m.phase_error, m.role
            )?;
        }
        for r in &self.reasons {
            writeln!(f, "- {r}")?;
        }
        Ok(())
    }
}

/// One model family on one basis.
struct Family {
    model: Model,
    basis: Basis,
}

fn make_choice(family: &Family, n: usize) -> Choice {
    match family.model {
        Model::Linear => Choice::Linear { n },
        _ => Choice::Stiffened { n, basis: family.basis },
    }
}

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
    let planes = request.planes.planes();
    let ends = spin_samples(scene, PREDICTION_SPINS);
    let hi = scene.motion.max_spin_rate;
    let (h, integ) = (scene.host.dt, scene.host.integrator);
    let cost = StepCost::default();
    let t_in = scene.time_scale(Plane::InPlane);
    let mut reasons = Vec::new();
    reasons.push(format!(
        "scene: spin {:.4}..{:.4} rad/s (eta {:.3}..{:.3} in-plane), alpha = {:.3}, mu = {:.3}, dt = {:.3e} s, {:?}, bandwidth {:.3} rad/s",
        scene.motion.min_spin_rate,
        hi,
        scene.motion.min_spin_rate * t_in,
        hi * t_in,
        scene.alpha(),
        scene.mu(),
        h,
        integ,
        scene.motion.bandwidth
    ));

    // Linear divergence (seed section 1): in-plane Linear s_1 = omega_1(0)^2 - Omega^2.
    let onset = exact_omegas(scene, Plane::InPlane, 0.0, 1)?[0];
    let linear_diverges = planes.contains(&Plane::InPlane) && hi >= onset;
    let allowed = request.allowed;
    if linear_diverges {
        reasons.push(format!(
            "linear: excluded, its in-plane first mode diverges at Omega = omega_1(0) = {onset:.4} rad/s <= max spin {hi:.4} rad/s"
        ));
    }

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
    }

    let mut candidates = Vec::new();
    // Rigid.
    if allowed.rigid {
        let (err, why) = match request.quantity {
            Quantity::Frequency => (1.0, "a rigid beam has no bending frequency"),
            Quantity::TipDeflection => {
                let mut worst = 0.0_f64;
                for &p in planes {
                    for &w in &ends {
                        worst = worst.max(reference_tip(scene, p, w)?.abs() / scene.beam.length);
                    }
                }
                (worst, "misses the whole quasi-static tip deflection")
            }
        };
        reasons.push(format!("rigid: predicted error {err:.3e} ({why})"));
        candidates.push(Candidate {
            choice: Choice::Rigid,
            predicted_error: err,
            predicted_signed: -err,
            modal_error: err,
            time_error: 0.0,
            quasi_static_error: 0.0,
            extrapolation_order: None,
            worst_plane: None,
            worst_spin: hi,
            cost_ns: 0.0,
            excluded: None,
        });
    }

    // Anchor bases are shared by the Linear and Stiffened static families.
    let mut static_anchor = None;
    for fam in &families {
        let modal = match fam.basis {
            Basis::Static => {
                static_anchor.get_or_insert_with(|| anchor_basis(scene, Basis::Static)).clone()?
            }
            b => anchor_basis(scene, b)?,
        };
        let rows = match request.quantity {
            Quantity::Frequency => frequency_rows(scene, request, &modal, fam.model, planes, &ends)?,
            Quantity::TipDeflection => tip_rows(scene, &modal, fam.model, planes, &ends)?,
        };
        for (n, mut c) in rows.into_iter().enumerate() {
            let n = n + 1;
            c.choice = make_choice(fam, n);
            c.cost_ns = match fam.model {
                Model::Linear => cost.linear_ns(n),
                _ => cost.stiffened_ns(n),
            };
            candidates.push(c);
        }
    }

    let best = candidates
        .iter()
        .filter(|c| c.excluded.is_none() && c.predicted_error <= tol)
        .min_by(|a, b| a.cost_ns.total_cmp(&b.cost_ns).then(a.predicted_error.total_cmp(&b.predicted_error)))
        .cloned();
    let Some(best) = best else {
        if linear_diverges && allowed.linear && !allowed.stiffened {
            return Err(AdviceError::LinearDiverges {
                spin_max: hi,
                spin_onset: onset,
                eta_onset: onset * t_in,
            });
        }
        let b = candidates.iter().min_by(|a, b| a.predicted_error.total_cmp(&b.predicted_error));
        return Err(match b {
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
        });
    };

    describe_families(&candidates, tol, &mut reasons);
    let modes = mode_roles(scene, request, &best)?;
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
        "cost: {:.0} ns per step (fit c0 + c2 (2n)^2 + c3 (2n)^3 to the beam crate's measured 235 ns .. 17.4 us)",
        best.cost_ns
    ));
    reasons.push(format!(
        "choice: {} -- the cheapest with predicted error {:.3e} <= {tol:.1e} ({})",
        best.choice,
        best.predicted_error,
        limit_reason(&best)
    ));
    Ok(Advice {
        choice: best.choice,
        request: *request,
        predicted_error: best.predicted_error,
        predicted_cost_ns: best.cost_ns,
        candidate: best,
        modes,
        conservative,
        reasons,
        candidates,
        beam: scene.beam,
        host: scene.host,
    })
}

fn limit_reason(c: &Candidate) -> String {
    let parts = [
        ("modal", c.modal_error.abs()),
        ("time step", c.time_error.abs()),
        ("quasi-static", c.quasi_static_error),
    ];
    let (name, _) = parts.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap_or(&parts[0]);
    format!(
        "dominated by the {name} error: modal {:.2e}, time step {:.2e}, quasi-static {:.2e}{}",
        c.modal_error,
        c.time_error,
        c.quasi_static_error,
        c.worst_plane.map_or(String::new(), |p| format!(", worst {p:?} at {:.4} rad/s", c.worst_spin))
    )
}

/// One line per family: its cheapest passing `n`.
fn describe_families(candidates: &[Candidate], tol: f64, reasons: &mut Vec<String>) {
    let mut seen: Vec<String> = Vec::new();
    for c in candidates.iter().filter(|c| c.choice != Choice::Rigid) {
        let family = match c.choice {
            Choice::Linear { .. } => "linear".to_string(),
            Choice::Stiffened { basis: Basis::Rotating { design_eta }, .. } => {
                format!("stiffened, rotating basis eta_d = {design_eta:.3}")
            }
            _ => "stiffened, static basis".to_string(),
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

fn empty_candidate() -> Candidate {
    Candidate {
        choice: Choice::Rigid,
        predicted_error: f64::INFINITY,
        predicted_signed: f64::INFINITY,
        modal_error: f64::INFINITY,
        time_error: 0.0,
        quasi_static_error: 0.0,
        extrapolation_order: None,
        worst_plane: None,
        worst_spin: 0.0,
        cost_ns: 0.0,
        excluded: None,
    }
}

/// Frequency predictions for `n = 1..=16` of one family.
fn frequency_rows(
    scene: &AdviceScene,
    request: &AdviceRequest,
    modal: &flexhub_beam::ModalBasis,
    model: Model,
    planes: &[Plane],
    ends: &[f64],
) -> Result<Vec<Candidate>, AdviceError> {
    let k = request.modes;
    let mut points = Vec::new();
    let mut exact = Vec::new();
    for &plane in planes {
        for &w in ends {
            let ex = exact_omegas(scene, plane, w, k)?;
            for (mode, e) in ex.into_iter().enumerate() {
                points.push(Point { plane, omega: w, mode });
                exact.push(e);
            }
        }
    }
    let table = ModalTable::new(scene, modal, model, points, exact)?;
    let (h, integ) = (scene.host.dt, scene.host.integrator);
    let mut out = Vec::new();
    for n in 1..=MAX_MODES {
        let mut c = empty_candidate();
        c.predicted_error = 0.0;
        for (i, p) in table.points.iter().enumerate() {
            let e_m = table.err[n - 1][i];
            let (bound, signed, e_t) = frequency_total(integ, h, table.exact[i], e_m);
            if bound > c.predicted_error
                || (bound.is_infinite() && c.predicted_error.is_finite())
                || c.worst_plane.is_none()
            {
                c.predicted_error = bound;
                c.predicted_signed = signed;
                c.modal_error = e_m;
                c.time_error = e_t;
                c.worst_plane = Some(p.plane);
                c.worst_spin = p.omega;
                c.extrapolation_order = if n > ANCHOR_MODES { table.order[i] } else { None };
            }
        }
        out.push(c);
    }
    Ok(out)
}

/// Tip predictions for `n = 1..=16` of one family.
fn tip_rows(
    scene: &AdviceScene,
    modal: &flexhub_beam::ModalBasis,
    model: Model,
    planes: &[Plane],
    ends: &[f64],
) -> Result<Vec<Candidate>, AdviceError> {
    let l = scene.beam.length;
    let hi = scene.motion.max_spin_rate;
    let mut refs = Vec::new();
    for &plane in planes {
        for &w in ends {
            refs.push((plane, w, reference_tip(scene, plane, w)?));
        }
    }
    // Computed static errors and dynamic budgets for n <= 8.
    let mut stat: Vec<Vec<f64>> = Vec::new();
    let mut budget: Vec<Vec<f64>> = Vec::new();
    for n in 1..=ANCHOR_MODES {
        let beam = beam_from(scene, modal, n, model)?;
        stat.push(
            refs.iter()
                .map(|&(p, w, r)| static_tip(&beam, scene, p, w).map_or(f64::INFINITY, |d| (d - r) / l))
                .collect(),
        );
        let mut b = Vec::new();
        for &p in planes {
            let modes = tip_mode_errors(&beam, scene, p, hi)?;
            b.push(modes.iter().map(|&(_, dy, qs)| dy.min(qs)).sum::<f64>());
        }
        budget.push(b);
    }
    let mut out = Vec::new();
    for n in 1..=MAX_MODES {
        let mut c = empty_candidate();
        c.predicted_error = 0.0;
        let bi = budget[n.min(ANCHOR_MODES) - 1].clone();
        for (i, &(p, w, _)) in refs.iter().enumerate() {
            let (e, order) = if n <= ANCHOR_MODES {
                (stat[n - 1][i], None)
            } else {
                extrapolate(
                    stat[crate::predict::ORDER_FROM - 1][i],
                    stat[ANCHOR_MODES - 1][i],
                    n,
                    model == Model::Linear,
                )
            };
            let pi = planes.iter().position(|q| *q == p).unwrap_or(0);
            let total = e.abs() + bi[pi];
            if total > c.predicted_error || c.worst_plane.is_none() || total.is_infinite() {
                c.predicted_error = total;
                c.predicted_signed = e;
                c.modal_error = e;
                c.quasi_static_error = bi[pi];
                c.worst_plane = Some(p);
                c.worst_spin = w;
                c.extrapolation_order = order;
            }
        }
        out.push(c);
    }
    Ok(out)
}

/// Roles of the chosen model's modes at the fastest spin.
fn mode_roles(
    scene: &AdviceScene,
    request: &AdviceRequest,
    best: &Candidate,
) -> Result<Vec<ModeAdvice>, AdviceError> {
    let Some(beam) =
        crate::build::builder_for(&best.choice, &scene.beam, &scene.host).map(|b| b.build()).transpose()?
    else {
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
        for (j, w) in w.iter().enumerate() {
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
            out.push(ModeAdvice { plane, index: j + 1, omega: w, omega_dt: w * h, phase_error: e_t, role });
        }
    }
    Ok(out)
}
