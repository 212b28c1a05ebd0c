//! The validation set: the advisor on varied scenes, its chosen model
//! *measured*, and a brute-force search for the cheapest configuration
//! that actually meets the tolerance.
//!
//! * Frequency scenes: the chosen beam (built by [`Advice::build_beam`],
//!   i.e. what a user gets) is set vibrating in each mode of interest at
//!   the 17 spins evenly over the range, stepped for about two periods by its
//!   own integrator at the host `dt`, and its frequency is read off the
//!   phase of the mode's state ([`simulated_frequency`]): the measured error is that
//!   against `flexhub-exact`, so it includes the modal and the time-step
//!   error (and tests the predictor's mid-range assumption).
//! * Tip scenes: the chosen model's quasi-static tip deflection at the 17
//!   spins against the 16-exact-mode reference (the measured part); the
//!   predicted dynamic/quasi-static budget is reported, not measured.
//! * Brute force: every family the advisor weighs, `n = 1..=16` (nested
//!   subsets of one 16-mode basis per family), errors by eigen-analysis /
//!   static solve at the 17 spins and the integrator's exact discrete
//!   frequency; the cheapest meeting the tolerance at the same cost model.

use crate::advice::{Advice, Choice};
use crate::advise::design_etas;
use crate::cost::StepCost;
use crate::predict::{exact_omegas, model_omegas, reference_tip, static_tip, truncate, MAX_MODES};
use crate::request::{AdviceRequest, PlaneSet, Quantity};
use crate::scene::{AdviceScene, Host, MotionEnvelope, SceneAccuracy};
use crate::timestep::phase_error;
use crate::{advise, AdviceError};
use flexhub_beam::{BaseMotion, Basis, FlexBeam, Integrator, ModalBasis, Model, Plane, SceneBeam};
use nalgebra::DVector;

/// One validation scene's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidationRow {
    /// Short description of the scene.
    pub label: String,
    /// Quantity of interest.
    pub quantity: Quantity,
    /// Tolerance.
    pub tolerance: f64,
    /// Largest in-plane `eta` of the scene.
    pub eta_max: f64,
    /// `alpha = R / l`.
    pub alpha: f64,
    /// `mu = M / (rhoA l)`.
    pub mu: f64,
    /// Host time step \[s\].
    pub dt: f64,
    /// The advisor's choice.
    pub choice: Choice,
    /// Its description.
    pub choice_text: String,
    /// Predicted error of the measured component (frequency: total bound;
    /// tip: quasi-static part).
    pub predicted_error: f64,
    /// Predicted but unmeasured part (tip: dynamic/quasi-static budget; 0 for frequency).
    pub predicted_unmeasured: f64,
    /// Measured error of the chosen model.
    pub measured_error: f64,
    /// `predicted_error / measured_error`.
    pub ratio: f64,
    /// The advisor flagged its prediction as an upper estimate.
    pub conservative: bool,
    /// Chosen model's predicted cost \[ns/step\].
    pub chosen_cost_ns: f64,
    /// Cheapest configuration that actually met the tolerance (brute force) and its cost.
    pub cheapest: Choice,
    /// Its cost \[ns/step\].
    pub cheapest_cost_ns: f64,
    /// The advice itself.
    pub advice: Advice,
}

impl ValidationRow {
    /// Header of the Markdown table [`ValidationRow::markdown_row`] fills.
    pub const MARKDOWN_HEADER: &'static str =
        "| scene | choice | predicted | measured | ratio | conservative | cost ns | cheapest | cost ns |\n\
         |---|---|---|---|---|---|---|---|---|";

    /// The row in the Markdown table of [`ValidationRow::MARKDOWN_HEADER`]
    /// (as the `validation_table` example prints it).
    #[must_use]
    pub fn markdown_row(&self) -> String {
        format!(
            "| {} | {} | {:.2e} | {:.2e} | {:.2} | {} | {:.0} | {} | {:.0} |",
            self.label,
            self.choice_text,
            self.predicted_error,
            self.measured_error,
            self.ratio,
            self.conservative,
            self.chosen_cost_ns,
            self.cheapest,
            self.cheapest_cost_ns
        )
    }

    /// How far the prediction is off, either way: `max(ratio, 1 / ratio)` (>= 1).
    #[must_use]
    pub fn ratio_factor(&self) -> f64 {
        self.ratio.max(1.0 / self.ratio)
    }
}

/// Spins the measurement samples, evenly over the range (the prediction
/// uses [`crate::advise::PREDICTION_SPINS`] = 9; these are those and the eight between).
pub const MEASURED_SPINS: usize = 17;

fn measured_spins(scene: &AdviceScene) -> Vec<f64> {
    crate::advise::spin_samples(scene, MEASURED_SPINS)
}

/// Frequency \[rad/s\] of mode `j` of `plane` as the integrator steps it
/// (simulated free vibration at constant spin `omega`): the phase of the
/// mode's state `(c, -c'/omega_j)` (modal coordinate and rate) unwrapped
/// step by step, averaged over the run after a short start (where
/// generalized-alpha's spurious root dies out). For the midpoint rule the
/// state turns by exactly `2 atan(omega_j h / 2)` per step (the energy is a
/// quadratic invariant), so this reads the discrete frequency to round-off.
pub fn simulated_frequency(
    beam: &mut FlexBeam,
    plane: Plane,
    omega: f64,
    j: usize,
    dt: f64,
) -> Result<f64, AdviceError> {
    let motion = BaseMotion::spin_z(omega, 0.0);
    let (s, x) = beam.plane_modes(plane, &motion)?;
    let wj = s[j].max(0.0).sqrt();
    let n = beam.modes();
    let off = if plane == Plane::InPlane { 0 } else { n };
    let mut q = DVector::zeros(2 * n);
    for i in 0..n {
        q[off + i] = x[(i, j)];
    }
    beam.set_state(0.0, q, DVector::zeros(2 * n), &motion)?;
    let mx = &beam.matrices().mass * x.column(j);
    let phase = |b: &FlexBeam| -> f64 {
        let c = mx.dot(&b.state().q.rows(off, n));
        let v = mx.dot(&b.state().v.rows(off, n));
        (-v / wj).atan2(c)
    };
    // About 2 periods of the discrete motion, at least 64 and at most 4000 steps.
    let steps = ((4.0 * std::f64::consts::PI / (wj * dt)).ceil() as usize).clamp(64, 4000);
    let skip = 16;
    let (mut total, mut last) = (0.0, 0.0);
    for i in 0..skip + steps {
        beam.step(dt, &motion)?;
        let p = phase(beam);
        if i >= skip {
            let mut d = p - last;
            while d > std::f64::consts::PI {
                d -= 2.0 * std::f64::consts::PI;
            }
            while d <= -std::f64::consts::PI {
                d += 2.0 * std::f64::consts::PI;
            }
            total += d;
        }
        last = p;
    }
    Ok(total / (steps as f64 * dt))
}

/// Measured error of `advice` in `scene` (see module docs).
pub fn measure(scene: &AdviceScene, advice: &Advice) -> Result<f64, AdviceError> {
    let req = &advice.request;
    let l = scene.beam.length;
    let mut worst = 0.0_f64;
    match req.quantity {
        Quantity::Frequency => {
            let Some(mut beam) = advice.build_beam()? else { return Ok(1.0) };
            for &plane in req.planes.planes() {
                for &w in &measured_spins(scene) {
                    let ex = exact_omegas(scene, plane, w, req.modes)?;
                    for (j, e) in ex.iter().enumerate() {
                        let sim = simulated_frequency(&mut beam, plane, w, j, scene.host.dt)?;
                        worst = worst.max((sim / e - 1.0).abs());
                    }
                }
            }
        }
        Quantity::TipDeflection => {
            let beam = advice.build_beam()?;
            for &plane in req.planes.planes() {
                for &w in &measured_spins(scene) {
                    let r = reference_tip(scene, plane, w)?;
                    let d = match &beam {
                        None => 0.0,
                        Some(b) => static_tip(b, scene, plane, w).unwrap_or(f64::INFINITY),
                    };
                    worst = worst.max((d - r).abs() / l);
                }
            }
        }
    }
    Ok(worst)
}

/// Brute force: the cheapest configuration whose measured error meets the tolerance.
pub fn cheapest_meeting(
    scene: &AdviceScene,
    req: &AdviceRequest,
) -> Result<Option<(Choice, f64)>, AdviceError> {
    let cost = StepCost::default();
    let spins = measured_spins(scene);
    let planes = req.planes.planes();
    let l = scene.beam.length;
    let (h, integ) = (scene.host.dt, scene.host.integrator);
    let mut best: Option<(Choice, f64)> = None;
    let consider = |c: Choice, ns: f64, best: &mut Option<(Choice, f64)>| {
        if best.as_ref().is_none_or(|b| ns < b.1) {
            *best = Some((c, ns));
        }
    };
    let mut refs = Vec::new();
    let mut exact = Vec::new();
    for &p in planes {
        for &w in &spins {
            match req.quantity {
                Quantity::TipDeflection => refs.push((p, w, reference_tip(scene, p, w)?)),
                Quantity::Frequency => exact.push((p, w, exact_omegas(scene, p, w, req.modes)?)),
            }
        }
    }
    if req.allowed.rigid && req.quantity == Quantity::TipDeflection {
        let e = refs.iter().map(|r| r.2.abs() / l).fold(0.0, f64::max);
        if e <= req.tolerance {
            return Ok(Some((Choice::Rigid, 0.0)));
        }
    }
    let onset = exact_omegas(scene, Plane::InPlane, 0.0, 1)?[0];
    let mut families = Vec::new();
    if req.allowed.linear && !(planes.contains(&Plane::InPlane) && scene.motion.max_spin_rate >= onset) {
        families.push((Model::Linear, Basis::Static));
    }
    if req.allowed.stiffened {
        families.push((Model::Stiffened, Basis::Static));
        if req.allowed.rotating_basis {
            for eta in design_etas(scene) {
                families.push((Model::Stiffened, Basis::Rotating { design_eta: eta }));
            }
        }
    }
    let params = crate::predict::parameters(scene);
    for (model, basis) in families {
        let full = ModalBasis::new(basis, MAX_MODES, scene.alpha(), scene.mu())?;
        for n in 1..=MAX_MODES {
            let ns = if model == Model::Linear { cost.linear_ns(n) } else { cost.stiffened_ns(n) };
            if best.as_ref().is_some_and(|b| ns >= b.1) {
                break;
            }
            let beam = FlexBeam::from_basis(params, &truncate(&full, n), model, integ)?;
            let mut e = 0.0_f64;
            match req.quantity {
                Quantity::Frequency => {
                    for (p, w, ex) in &exact {
                        let wm = model_omegas(&beam, *p, *w, ex.len().min(n))?;
                        for (j, x) in ex.iter().enumerate() {
                            e = e.max(match wm.get(j) {
                                Some(Some(m)) => ((1.0 + phase_error(integ, *m, h)) * m / x - 1.0).abs(),
                                _ => f64::INFINITY,
                            });
                        }
                    }
                }
                Quantity::TipDeflection => {
                    for (p, w, r) in &refs {
                        e = e.max(
                            static_tip(&beam, scene, *p, *w).map_or(f64::INFINITY, |d| (d - r).abs() / l),
                        );
                    }
                }
            }
            if e <= req.tolerance {
                let c = if model == Model::Linear {
                    Choice::Linear { n }
                } else {
                    Choice::Stiffened { n, basis }
                };
                consider(c, ns, &mut best);
                break;
            }
        }
    }
    Ok(best)
}

/// A validation scene specification.
#[derive(Debug, Clone, Copy)]
struct Spec {
    eta_max: f64,
    eta_min: f64,
    alpha: f64,
    mu: f64,
    /// Beam stiffness scale: EI = 14000 * stiff (kane.toml's beam otherwise).
    stiff: f64,
    dt: f64,
    game: bool,
    tol: f64,
    tip: bool,
    planes: PlaneSet,
    modes: usize,
    gravity: f64,
}

const fn f(eta_max: f64, alpha: f64, mu: f64, dt: f64, tol: f64) -> Spec {
    Spec {
        eta_max,
        eta_min: 0.0,
        alpha,
        mu,
        stiff: 1.0,
        dt,
        game: false,
        tol,
        tip: false,
        planes: PlaneSet::Both,
        modes: 1,
        gravity: 0.0,
    }
}

const GAME: f64 = 1.0 / 60.0;

fn specs() -> Vec<Spec> {
    let mut v = vec![
        // Near-zero and slow spin.
        f(0.01, 0.0, 0.0, GAME, 1e-3),
        f(0.05, 1.0, 0.5, 1e-3, 1e-4),
        f(1.0, 0.0, 0.0, 1e-3, 1e-4),
        f(1.0, 0.0, 0.0, 1e-4, 1e-5),
        f(2.0, 1.0, 0.5, 1e-3, 1e-3),
        // Past the first frequency.
        f(5.0, 0.0, 0.0, 1e-3, 1e-3),
        f(5.0, 0.5, 1.0, 1e-4, 1e-5),
        f(5.0, 2.0, 0.0, 1e-3, 1e-2),
        f(10.0, 0.0, 0.0, 1e-3, 1e-2),
        f(10.0, 0.0, 0.2, 1e-4, 1e-4),
        f(10.0, 1.0, 1.0, 1e-4, 1e-3),
        f(20.0, 2.0, 0.0, 1e-4, 1e-3),
        f(20.0, 0.0, 0.5, 1e-4, 1e-2),
        f(50.0, 0.0, 0.0, 1e-5, 1e-2),
        f(50.0, 1.0, 0.0, 1e-5, 1e-1),
        f(100.0, 0.0, 0.0, 1e-5, 1e-1),
        f(100.0, 0.5, 0.2, 1e-6, 5e-2),
    ];
    // Game steps on soft beams (EI / 100), midpoint and generalized-alpha.
    for (eta, tol, game) in [(0.5, 1e-2, false), (3.0, 1e-2, true), (8.0, 5e-2, false), (8.0, 1e-1, true)] {
        v.push(Spec { stiff: 0.01, game, ..f(eta, 0.0, 0.0, GAME, tol) });
    }
    // Constant-spin scenes (narrow range): rotating basis territory.
    v.push(Spec { eta_min: 9.0, ..f(10.0, 0.0, 0.0, 1e-4, 1e-4) });
    v.push(Spec { eta_min: 30.0, ..f(30.0, 1.0, 0.5, 1e-5, 1e-3) });
    // In-plane only, two and three modes of interest.
    v.push(Spec { planes: PlaneSet::InPlane, modes: 2, ..f(5.0, 0.0, 0.0, 1e-4, 1e-3) });
    v.push(Spec { planes: PlaneSet::OutOfPlane, modes: 3, ..f(10.0, 1.0, 0.0, 1e-5, 1e-3) });
    v.push(Spec { planes: PlaneSet::InPlane, modes: 2, ..f(3.0, 0.0, 2.0, 1e-4, 1e-4) });
    // Tip deflection.
    for (eta, alpha, mu, tol, g) in [
        (0.01, 0.0, 0.0, 1e-1, 0.0),
        (0.5, 0.0, 0.0, 1e-3, 9.81),
        (2.0, 1.0, 0.0, 1e-3, 0.0),
        (5.0, 0.0, 0.5, 1e-4, 9.81),
        (5.0, 0.0, 0.0, 1e-5, 0.0),
        (10.0, 2.0, 1.0, 1e-3, 9.81),
        (20.0, 0.0, 0.0, 1e-4, 0.0),
        (50.0, 0.5, 0.0, 1e-3, 9.81),
        (100.0, 0.0, 0.0, 1e-2, 0.0),
    ] {
        v.push(Spec { tip: true, gravity: g, ..f(eta, alpha, mu, 1e-3, tol) });
    }
    v
}

fn scene_of(s: &Spec) -> AdviceScene {
    let (l, rho_a, ei): (f64, f64, f64) = (10.0, 1.2, 14000.0 * s.stiff);
    let t = (rho_a * l.powi(4) / ei).sqrt();
    let max = s.eta_max / t;
    AdviceScene {
        beam: SceneBeam {
            length: l,
            rho_a,
            ei,
            ei_out: ei,
            tip_mass: s.mu * rho_a * l,
            hub_radius: s.alpha * l,
        },
        motion: MotionEnvelope {
            min_spin_rate: s.eta_min / t,
            max_spin_rate: max,
            max_angular_acceleration: 0.2 * max,
            gravity: s.gravity,
            bandwidth: max,
        },
        host: Host {
            dt: s.dt,
            integrator: if s.game { Integrator::game() } else { Integrator::ImplicitMidpoint },
        },
        accuracy: SceneAccuracy::default(),
    }
}

fn row(s: &Spec) -> Result<ValidationRow, AdviceError> {
    let scene = scene_of(s);
    let q = if s.tip { Quantity::TipDeflection } else { Quantity::Frequency };
    let mut req = AdviceRequest::new(q, s.tol);
    req.planes = s.planes;
    req.modes = s.modes;
    let advice = advise(&scene, &req)?;
    let measured = measure(&scene, &advice)?;
    let (predicted, unmeasured) = match q {
        Quantity::Frequency => (advice.predicted_error, 0.0),
        Quantity::TipDeflection => match advice.choice {
            Choice::Rigid => (advice.predicted_error, 0.0),
            _ => (advice.candidate.modal_error.abs(), advice.candidate.quasi_static_error),
        },
    };
    let (cheapest, cheapest_cost_ns) = cheapest_meeting(&scene, &req)?.unwrap_or((advice.choice, f64::NAN));
    Ok(ValidationRow {
        label: format!(
            "{} eta {}..{} a {} mu {} dt {:.2e}{} tol {:.0e} {:?} k={}{}",
            if s.tip { "tip" } else { "freq" },
            s.eta_min,
            s.eta_max,
            s.alpha,
            s.mu,
            s.dt,
            if s.game { " gen-alpha" } else { "" },
            s.tol,
            s.planes,
            s.modes,
            if s.gravity > 0.0 { " g" } else { "" }
        ),
        quantity: q,
        tolerance: s.tol,
        eta_max: s.eta_max,
        alpha: s.alpha,
        mu: s.mu,
        dt: s.dt,
        choice: advice.choice,
        choice_text: advice.choice.to_string(),
        predicted_error: predicted,
        predicted_unmeasured: unmeasured,
        measured_error: measured,
        ratio: predicted / measured,
        conservative: advice.conservative,
        chosen_cost_ns: advice.predicted_cost_ns,
        cheapest,
        cheapest_cost_ns,
        advice,
    })
}

/// Runs the advisor on the validation scenes (35: spin rates across
/// `eta` 0..100, hub radii, tip masses, game and report steps, both
/// integrators, tolerances 1e-1..1e-5, both quantities), measures each
/// choice and brute-forces the cheapest adequate configuration. Uses two
/// threads. Rows come back in scene order.
///
/// # Errors
/// The first scene the advisor or the measurement fails on.
pub fn validation_set() -> Result<Vec<ValidationRow>, AdviceError> {
    let specs = specs();
    let threads = 2;
    let mut slots: Vec<Option<Result<ValidationRow, AdviceError>>> = vec![None; specs.len()];
    std::thread::scope(|s| {
        let chunks: Vec<_> = (0..threads)
            .map(|t| {
                let specs = &specs;
                s.spawn(move || {
                    (t..specs.len()).step_by(threads).map(|i| (i, row(&specs[i]))).collect::<Vec<_>>()
                })
            })
            .collect();
        for c in chunks {
            for (i, r) in c.join().expect("validation worker panicked") {
                slots[i] = Some(r);
            }
        }
    });
    slots.into_iter().map(|r| r.expect("every scene ran")).collect()
}
