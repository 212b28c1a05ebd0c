//! The candidates: every allowed model family and mode count, each with
//! its predicted error (modal, integrator, quasi-static) and cost.

use crate::advice::{Candidate, Choice};
use crate::cost::StepCosts;
use crate::floor::model_floors;
use crate::predict::{
    exact_omegas, extrapolate, frequency_total, reference_tip, static_tip, tip_mode_errors, Anchor,
    ModalTable, Point, ANCHOR_MODES, MAX_MODES,
};
use crate::request::{AdviceRequest, Quantity};
use crate::scene::AdviceScene;
use crate::AdviceError;
use flexhub_beam::{Basis, Model, Plane};

/// One model family on one basis.
pub(crate) struct Family {
    pub(crate) model: Model,
    pub(crate) basis: Basis,
}

impl Family {
    /// The family's configuration with `n` modes per plane.
    pub(crate) fn choice(&self, n: usize) -> Choice {
        match self.model {
            Model::Linear => Choice::Linear { n },
            Model::SecondOrder => Choice::SecondOrder { n, basis: self.basis },
            _ => Choice::Stiffened { n, basis: self.basis },
        }
    }

    /// The model whose eigen-analysis and static response the predictor
    /// computes: SecondOrder linearised about the straight beam is
    /// Stiffened (beam crate, `Model::SecondOrder`), so it shares
    /// Stiffened's computed rows on the same basis and adds its own floor.
    fn linearised(&self) -> Model {
        match self.model {
            Model::SecondOrder => Model::Stiffened,
            m => m,
        }
    }
}

/// The rigid candidate: no bending frequency at all, or the whole
/// quasi-static tip deflection missed.
pub(crate) fn rigid_candidate(
    scene: &AdviceScene,
    request: &AdviceRequest,
    ends: &[f64],
    reasons: &mut Vec<String>,
) -> Result<Candidate, AdviceError> {
    let (err, why) = match request.quantity {
        Quantity::Frequency => (1.0, "a rigid beam has no bending frequency"),
        Quantity::TipDeflection => {
            let tips = grid(request.planes.planes(), ends, |p, w| reference_tip(scene, p, w))?;
            let worst =
                tips.iter().fold(0.0_f64, |worst, &(_, _, tip)| worst.max(tip.abs() / scene.beam.length));
            (worst, "misses the whole quasi-static tip deflection")
        }
    };
    reasons.push(format!("rigid: predicted error {err:.3e} ({why})"));
    Ok(Candidate {
        predicted_error: err,
        predicted_signed: -err,
        modal_error: err,
        worst_spin: scene.motion.max_spin_rate,
        ..empty_candidate()
    })
}

/// Every `n = 1..=16` of every family, with its predicted error and cost.
pub(crate) fn family_candidates(
    scene: &AdviceScene,
    request: &AdviceRequest,
    families: &[Family],
    ends: &[f64],
) -> Result<Vec<Candidate>, AdviceError> {
    let cost = StepCosts::default();
    let planes = request.planes.planes();
    let floors = match request.quantity {
        Quantity::TipDeflection => Some(model_floors(scene, planes, ends)?),
        Quantity::Frequency => None,
    };
    let mut candidates = Vec::new();
    // Anchors and computed rows are shared between the families of one
    // basis (Linear and Stiffened static; Stiffened and SecondOrder).
    let mut anchors: Vec<(Basis, Anchor)> = Vec::new();
    let mut computed: Vec<((Basis, Model), Vec<Candidate>)> = Vec::new();
    for fam in families {
        let key = (fam.basis, fam.linearised());
        let rows = match computed.iter().find(|(k, _)| *k == key) {
            Some((_, rows)) => rows.clone(),
            None => {
                if !anchors.iter().any(|(b, _)| *b == fam.basis) {
                    anchors.push((fam.basis, Anchor::new(scene, fam.basis)?));
                }
                let anchor = &anchors.iter().find(|(b, _)| *b == fam.basis).expect("pushed above").1;
                let grid = FamilyGrid { scene, anchor, model: key.1, planes, ends };
                let rows = match request.quantity {
                    Quantity::Frequency => grid.frequency_rows(request)?,
                    Quantity::TipDeflection => grid.tip_rows()?,
                };
                computed.push((key, rows.clone()));
                rows
            }
        };
        for (n, mut c) in rows.into_iter().enumerate() {
            let n = n + 1;
            c.choice = fam.choice(n);
            c.cost_ns = cost.ns(fam.model, n);
            if let Some(f) = floors {
                c.model_floor = f.of(fam.model);
                c.predicted_error += c.model_floor;
            }
            candidates.push(c);
        }
    }
    Ok(candidates)
}

fn empty_candidate() -> Candidate {
    Candidate {
        choice: Choice::Rigid,
        predicted_error: f64::INFINITY,
        predicted_signed: f64::INFINITY,
        modal_error: f64::INFINITY,
        time_error: 0.0,
        quasi_static_error: 0.0,
        model_floor: 0.0,
        extrapolation_order: None,
        worst_plane: None,
        worst_spin: 0.0,
        cost_ns: 0.0,
        excluded: None,
    }
}

/// `f` at every `(plane, spin)` of the prediction grid, plane by plane.
fn grid<T>(
    planes: &[Plane],
    ends: &[f64],
    mut f: impl FnMut(Plane, f64) -> Result<T, AdviceError>,
) -> Result<Vec<(Plane, f64, T)>, AdviceError> {
    let mut out = Vec::with_capacity(planes.len() * ends.len());
    for &plane in planes {
        for &w in ends {
            out.push((plane, w, f(plane, w)?));
        }
    }
    Ok(out)
}

/// One family's anchor and the grid (planes of interest times the
/// spins of the envelope's ends) its error is predicted on.
struct FamilyGrid<'a> {
    scene: &'a AdviceScene,
    anchor: &'a Anchor,
    model: Model,
    planes: &'a [Plane],
    ends: &'a [f64],
}

impl FamilyGrid<'_> {
    /// Frequency predictions for `n = 1..=16`.
    fn frequency_rows(&self, request: &AdviceRequest) -> Result<Vec<Candidate>, AdviceError> {
        let (scene, model) = (self.scene, self.model);
        let omegas = grid(self.planes, self.ends, |plane, w| exact_omegas(scene, plane, w, request.modes))?;
        let mut points = Vec::new();
        let mut exact = Vec::new();
        for (plane, w, ex) in omegas {
            for (mode, e) in ex.into_iter().enumerate() {
                points.push(Point { plane, omega: w, mode });
                exact.push(e);
            }
        }
        let table = ModalTable::new(scene, self.anchor, model, points, exact)?;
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

    /// Tip predictions for `n = 1..=16`.
    fn tip_rows(&self) -> Result<Vec<Candidate>, AdviceError> {
        let (scene, anchor, model, planes) = (self.scene, self.anchor, self.model, self.planes);
        let l = scene.beam.length;
        let hi = scene.motion.max_spin_rate;
        let refs = grid(planes, self.ends, |plane, w| reference_tip(scene, plane, w))?;
        // Computed static errors and dynamic budgets for n <= 8.
        let mut stat: Vec<Vec<f64>> = Vec::new();
        let mut budget: Vec<Vec<f64>> = Vec::new();
        for n in 1..=ANCHOR_MODES {
            let beam = anchor.beam(scene, n, model)?;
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
}
