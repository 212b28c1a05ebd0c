//! Error predictors: the discrete model against `flexhub-exact`,
//! extrapolated in `n` with the observed convergence order; the
//! integrator's phase error; the quasi-static truncation.
//!
//! ## Modal (spatial) error
//!
//! The assumed modes are nested: the `n`-mode basis is the first `n`
//! functions of the 8-mode one, so one [`ModalBasis`] of
//! [`ANCHOR_MODES`] modes per candidate basis gives every `n <= 8` as a
//! leading sub-block of its integrals. For those `n` the error is
//! *computed*: the discrete frequencies (`K_eff x = s M x`, beam crate)
//! against `flexhub_exact::frequencies` at nine spins evenly over the
//! scene's range (the static basis is exact at `eta = 0` and its error
//! grows with `eta`; a rotating basis is exact at its design `eta` and its
//! error grows away from it, not always monotonically; a tip error may
//! change sign inside the range). For `8 < n <= 16` it is *extrapolated*:
//!
//! ```text
//! e(n) = e(8) (8 / n)^p,    p = log(e(6) / e(8)) / log(8 / 6)   (clamped to [1, 6])
//! ```
//!
//! the algebraic convergence the beam README measures (`p = 2.6..5` for
//! `eta <= 10`; pre-asymptotic at `eta = 50`, `p` rising with `n`). Where
//! the order still rises, `p(6 -> 8)` under-estimates the order past 8 and
//! the prediction is an upper estimate; the advice says so. Errors below
//! [`ROUND_OFF`] (the exact solver's accuracy) are not extrapolated.
//! The Linear model's error does not vanish with `n` (it lacks the
//! stiffening): with the static basis its frequencies are
//! `sqrt(omega_k(0)^2 - Omega^2)` in-plane and `omega_k(0)` out-of-plane
//! for every `n >= k`, so `e(n > 8) = e(8)`.
//!
//! ## Time-step error
//!
//! [`crate::timestep::phase_error`] at the model's discrete frequency;
//! combined with the modal error as the bound `|e_m| + |e_t| + |e_m e_t|`
//! (the two have opposite signs for the Stiffened model with the midpoint
//! rule, Ritz from above and the midpoint lag, so the true error may be
//! smaller; the advice says so when they are comparable).
//!
//! ## Tip deflection
//!
//! The quasi-static tip deflection `delta = tip . K_eff(Omega)^{-1} F`
//! under the envelope's transverse loads (in-plane: Euler load of the
//! largest angular acceleration plus gravity; out-of-plane: gravity),
//! against the reference: the Stiffened model on the rotating basis
//! designed at that `Omega` with 16 modes (the exact eigenfunctions of
//! `flexhub-exact`'s problem, so its static deflection is the modal sum of
//! the exact modes, tail below `16^-4`). Per mode `j` of the model, the
//! static contribution `c_j = (tip . x_j)(x_j . F) / s_j` carries a
//! dynamic part `D_j c_j`, `D_j = min(1, r^2 / |1 - r^2|)`,
//! `r = bandwidth / omega_j` (harmonic response at the excitation
//! bandwidth, capped by a step load's overshoot); a dynamic mode gets the
//! phase drift over one excitation period on it, `min(2, 2 pi |e_t| / r)`,
//! a quasi-static one loses it (the quasi-static truncation). Each mode
//! takes the role with the smaller error.

use crate::scene::AdviceScene;
use crate::section::TABLE_REFERENCE_MODES;
use crate::timestep::phase_error;
use crate::AdviceError;
use flexhub_beam::SectionBuilder;
use flexhub_beam::{BaseMotion, Basis, BeamParameters, FlexBeam, Integrator, ModalBasis, Model, Plane};
use flexhub_exact::SectionBeam;
use flexhub_exact::{frequencies, Problem};
use nalgebra::{DMatrix, DVector};

/// A hash of a section table's values (the tip memo's key).
fn table_hash(section: &SectionBeam) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    let s = section.section();
    for column in [s.stations(), s.mass(), s.stiffness(Plane::InPlane), s.stiffness(Plane::OutOfPlane)] {
        column.len().hash(&mut h);
        for v in column {
            v.to_bits().hash(&mut h);
        }
    }
    [section.length(), section.hub_radius(), section.tip_mass()].map(f64::to_bits).hash(&mut h);
    h.finish()
}

/// Number of modes whose errors are computed, not extrapolated.
pub const ANCHOR_MODES: usize = 8;
/// Largest number of modes per plane the advisor considers.
pub const MAX_MODES: usize = 16;
/// Relative accuracy of the exact frequencies (flexhub-exact's target):
/// modal errors below it are round-off and are not extrapolated.
pub const ROUND_OFF: f64 = 1e-10;
/// Bounds of the extrapolation order (README: observed 1.1..5).
pub const ORDER_RANGE: (f64, f64) = (1.0, 6.0);

/// The beam's physical parameters.
pub(crate) fn parameters(scene: &AdviceScene) -> BeamParameters {
    let b = &scene.beam;
    BeamParameters {
        length: b.length,
        rho_a: b.rho_a,
        ei: b.ei,
        ei_out: b.ei_out,
        tip_mass: b.tip_mass,
        hub_radius: b.hub_radius,
    }
}

/// The first `n` functions of a basis (leading blocks of its integrals).
pub(crate) fn truncate(modal: &ModalBasis, n: usize) -> ModalBasis {
    let integrals = modal.integrals.leading(n);
    ModalBasis { basis: modal.basis, alpha: modal.alpha, mu: modal.mu, source: modal.source, integrals }
}

/// The beam of the first `n` functions of `modal`.
pub(crate) fn beam_from(
    scene: &AdviceScene,
    modal: &ModalBasis,
    n: usize,
    model: Model,
) -> Result<FlexBeam, AdviceError> {
    Ok(FlexBeam::from_basis(parameters(scene), &truncate(modal, n), model, scene.host.integrator)?)
}

thread_local! {
    /// Memo of exact eigenvalues `s` keyed by `(eta, alpha, mu, k)` bits.
    static EXACT: std::cell::RefCell<std::collections::HashMap<[u64; 4], Vec<f64>>> = Default::default();
    /// Memo of reference tip deflections keyed by the scene's beam, loads, spin and plane bits.
    static TIPS: std::cell::RefCell<std::collections::HashMap<[u64; 10], f64>> = Default::default();
}

/// Entries a memo holds before it is cleared.
const MEMO_LIMIT: usize = 4096;

/// Exact frequencies \[rad/s\] of the first `k` modes in `plane` at spin `omega` \[rad/s\].
///
/// Both planes share the eigenvalue `s` (MODEL.md: `omega_in^2 = omega_out^2 - eta^2`),
/// so one out-of-plane solve per `(eta, alpha, mu)` serves both; memoised per thread
/// (the advisor and the validation ask for the same spins many times).
pub(crate) fn exact_omegas(
    scene: &AdviceScene,
    plane: Plane,
    omega: f64,
    k: usize,
) -> Result<Vec<f64>, AdviceError> {
    if let Some(section) = &scene.section {
        // The table's exact frequencies: flexhub-exact's non-uniform solver.
        let scale = section.frequency_scale(plane);
        return Ok(section.spectrum(plane, omega, k)?.omega.iter().map(|w| w * scale).collect());
    }
    let t = scene.time_scale(plane);
    let eta = omega * t;
    let key = [eta.to_bits(), scene.alpha().to_bits(), scene.mu().to_bits(), k as u64];
    let cached = EXACT.with(|m| m.borrow().get(&key).cloned());
    let s = match cached {
        Some(s) => s,
        None => {
            let p = Problem::new(Plane::OutOfPlane, eta, scene.alpha(), scene.mu())?;
            let s: Vec<f64> = frequencies(&p, k)?.omega.iter().map(|w| w * w).collect();
            EXACT.with(|m| {
                let mut m = m.borrow_mut();
                if m.len() > MEMO_LIMIT {
                    m.clear();
                }
                m.insert(key, s.clone());
            });
            s
        }
    };
    Ok(s.iter().map(|&s| plane.omega_from_s(s, eta) / t).collect())
}

/// Discrete frequencies \[rad/s\] of the first `k` modes of `beam` in
/// `plane` at spin `omega`; `None` for a mode with `s <= 0` (divergent).
pub(crate) fn model_omegas(
    beam: &FlexBeam,
    plane: Plane,
    omega: f64,
    k: usize,
) -> Result<Vec<Option<f64>>, AdviceError> {
    let s = beam.plane_eigenvalues(plane, &BaseMotion::spin_z(omega, 0.0))?;
    Ok(s.iter().take(k).map(|&s| if s > 0.0 { Some(s.sqrt()) } else { None }).collect())
}

/// Effective stiffness of one plane at spin `omega` (crate docs of the beam, K4) \[N/m\].
#[allow(non_snake_case)]
pub(crate) fn plane_stiffness(beam: &FlexBeam, plane: Plane, omega: f64) -> DMatrix<f64> {
    let m = beam.matrices();
    let w2 = omega * omega;
    let K = match plane {
        Plane::InPlane => &m.stiffness_y - &m.mass * w2,
        Plane::OutOfPlane => m.stiffness_z.clone(),
    };
    if beam.model() != Model::Linear {
        K + &m.geometric_spin * w2
    } else {
        K
    }
}

/// Envelope load of one plane (transverse, worst-case signs) \[N\]:
/// in-plane `g p0 + alpha_max p1`, out-of-plane `g p0`.
pub(crate) fn plane_load(beam: &FlexBeam, scene: &AdviceScene, plane: Plane) -> DVector<f64> {
    let m = beam.matrices();
    let g = scene.motion.gravity;
    match plane {
        Plane::InPlane => &m.load_uniform * g + &m.load_moment * scene.motion.max_angular_acceleration,
        Plane::OutOfPlane => &m.load_uniform * g,
    }
}

/// Quasi-static tip deflection \[m\] of `beam` in `plane` at spin `omega`;
/// `None` if the effective stiffness is not positive definite (divergence).
pub(crate) fn static_tip(beam: &FlexBeam, scene: &AdviceScene, plane: Plane, omega: f64) -> Option<f64> {
    let k = plane_stiffness(beam, plane, omega);
    let k = (&k + k.transpose()) * 0.5;
    let f = plane_load(beam, scene, plane);
    let q = k.cholesky()?.solve(&f);
    Some(beam.matrices().tip.dot(&q))
}

/// A plane and a spin \[rad/s\].
type SpinKey = (Plane, f64);

/// One sample point of the error: plane, spin \[rad/s\] and mode (0-based).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Point {
    pub plane: Plane,
    pub omega: f64,
    pub mode: usize,
}

/// Signed relative modal errors `e[n - 1][point]` for `n = 1..=16`,
/// computed for `n <= 8`, extrapolated above; infinite where the model
/// lacks the mode (`n <= mode`) or diverges. Also the order used per point.
pub(crate) struct ModalTable {
    pub points: Vec<Point>,
    /// Exact frequency per point \[rad/s\].
    pub exact: Vec<f64>,
    /// `err[n - 1][i]`.
    pub err: Vec<Vec<f64>>,
    /// Order `p` used past n = 8 per point (None: not extrapolated).
    pub order: Vec<Option<f64>>,
}

/// The computed size whose error, with `e(8)`, gives the extrapolation order.
pub const ORDER_FROM: usize = 6;

/// Extrapolates `e(8)` with the order between [`ORDER_FROM`] and 8.
pub(crate) fn extrapolate(e6: f64, e8: f64, n: usize, linear: bool) -> (f64, Option<f64>) {
    if linear || !e8.is_finite() || e8.abs() < ROUND_OFF || !e6.is_finite() {
        return (e8, None);
    }
    let span = (ANCHOR_MODES as f64 / ORDER_FROM as f64).ln();
    let p = if e6.abs() > e8.abs() { (e6.abs() / e8.abs()).ln() / span } else { ORDER_RANGE.0 };
    let p = p.clamp(ORDER_RANGE.0, ORDER_RANGE.1);
    (e8 * (ANCHOR_MODES as f64 / n as f64).powf(p), Some(p))
}

impl ModalTable {
    /// Computes the table for `model` on `anchor`.
    pub(crate) fn new(
        scene: &AdviceScene,
        anchor: &Anchor,
        model: Model,
        points: Vec<Point>,
        exact: Vec<f64>,
    ) -> Result<Self, AdviceError> {
        let kmax = points.iter().map(|p| p.mode + 1).max().unwrap_or(1);
        let mut err = Vec::with_capacity(MAX_MODES);
        for n in 1..=ANCHOR_MODES {
            let beam = anchor.beam(scene, n, model)?;
            let mut row = Vec::with_capacity(points.len());
            let mut cache: Vec<(SpinKey, Vec<Option<f64>>)> = Vec::new();
            for (p, &ex) in points.iter().zip(&exact) {
                let key = (p.plane, p.omega);
                let w = match cache.iter().find(|(k, _)| *k == key) {
                    Some((_, w)) => w.clone(),
                    None => {
                        let w = model_omegas(&beam, p.plane, p.omega, kmax.min(n))?;
                        cache.push((key, w.clone()));
                        w
                    }
                };
                row.push(match w.get(p.mode) {
                    Some(Some(w)) => w / ex - 1.0,
                    _ => f64::INFINITY,
                });
            }
            err.push(row);
        }
        let mut order = vec![None; points.len()];
        for n in ANCHOR_MODES + 1..=MAX_MODES {
            let row: Vec<f64> = (0..points.len())
                .map(|i| {
                    let (e, p) = extrapolate(
                        err[ORDER_FROM - 1][i],
                        err[ANCHOR_MODES - 1][i],
                        n,
                        model == Model::Linear,
                    );
                    order[i] = p;
                    e
                })
                .collect();
            err.push(row);
        }
        Ok(Self { points, exact, err, order })
    }
}

/// Frequency error bound and signed estimate of a mode with modal error
/// `e_m` and exact frequency `exact` \[rad/s\] stepped at `h`.
pub(crate) fn frequency_total(integrator: Integrator, h: f64, exact: f64, e_m: f64) -> (f64, f64, f64) {
    if !e_m.is_finite() {
        return (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    }
    let e_t = phase_error(integrator, exact * (1.0 + e_m), h);
    let bound = e_m.abs() + e_t.abs() + (e_m * e_t).abs();
    let signed = (1.0 + e_m) * (1.0 + e_t) - 1.0;
    (bound, signed, e_t)
}

/// Role of a mode in the host's time stepping.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Integrated in time.
    Dynamic,
    /// Too fast for the host's `dt`: its static response is kept, its dynamics dropped.
    QuasiStatic,
}

/// Dynamic amplification `D = min(1, r^2 / |1 - r^2|)` at `r = bandwidth / omega`.
#[must_use]
pub fn dynamic_fraction(bandwidth: f64, omega: f64) -> f64 {
    if omega <= 0.0 {
        return 1.0;
    }
    let r2 = (bandwidth / omega).powi(2);
    if (1.0 - r2).abs() < 1e-12 {
        1.0
    } else {
        (r2 / (1.0 - r2).abs()).min(1.0)
    }
}

/// Tip errors of the modes of one plane (relative to the length):
/// `(omega_j, error if dynamic, error if quasi-static)` at spin `omega`.
pub(crate) fn tip_mode_errors(
    beam: &FlexBeam,
    scene: &AdviceScene,
    plane: Plane,
    omega: f64,
) -> Result<Vec<(f64, f64, f64)>, AdviceError> {
    let (s, x) = beam.plane_modes(plane, &BaseMotion::spin_z(omega, 0.0))?;
    let f = plane_load(beam, scene, plane);
    let tip = &beam.matrices().tip;
    let (h, l, bw) = (scene.host.dt, scene.beam.length, scene.motion.bandwidth);
    Ok(s.iter()
        .enumerate()
        .map(|(j, &s)| {
            if s <= 0.0 {
                return (0.0, f64::INFINITY, f64::INFINITY);
            }
            let w = s.sqrt();
            let xj = x.column(j);
            let c = tip.dot(&xj) * xj.dot(&f) / s;
            let d = dynamic_fraction(bw, w);
            let r = (bw / w).max(1e-300);
            let drift =
                (2.0 * std::f64::consts::PI * phase_error(scene.host.integrator, w, h).abs() / r).min(2.0);
            (w, (c * d * drift).abs() / l, (c * d).abs() / l)
        })
        .collect())
}

/// Where a family's `n`-mode bases come from: the first `n` functions of
/// one nested 8-mode basis (static, rotating), or a basis built for each
/// `n` ([`Basis::Enriched`], whose functions change with `n`: its first
/// `ceil(n/2)` static modes and `floor(n/2)` corrections).
#[derive(Clone)]
pub(crate) enum Anchor {
    /// One basis of [`ANCHOR_MODES`] functions, truncated.
    Nested(Box<ModalBasis>),
    /// A basis of its own per `n`.
    PerN(Basis),
    /// A section table's beam, built for each `n` on the table's own
    /// basis ([`SectionBuilder`]: a table's shapes and matrices are built
    /// from the table, not truncated from integrals).
    Table(Box<SectionBeam>, Basis),
}

impl Anchor {
    /// The anchor of `basis` in `scene`.
    pub(crate) fn new(scene: &AdviceScene, basis: Basis) -> Result<Self, AdviceError> {
        if let Some(section) = &scene.section {
            return match basis {
                Basis::Static | Basis::Rotating { .. } | Basis::Enriched => {
                    Ok(Anchor::Table(Box::new(section.clone()), basis))
                }
                other => Err(AdviceError::SectionUnsupported { what: table_basis_refusal(other) }),
            };
        }
        Ok(match basis {
            Basis::Enriched => Anchor::PerN(basis),
            b => Anchor::Nested(Box::new(anchor_basis(scene, b)?)),
        })
    }

    /// The `n`-mode beam of `model` on this anchor.
    pub(crate) fn beam(&self, scene: &AdviceScene, n: usize, model: Model) -> Result<FlexBeam, AdviceError> {
        match self {
            Anchor::Nested(modal) => beam_from(scene, modal, n, model),
            Anchor::Table(section, basis) => table_beam(scene, section, *basis, n, model),
            Anchor::PerN(basis) => {
                let modal = ModalBasis::new(*basis, n, scene.alpha(), scene.mu())?;
                Ok(FlexBeam::from_basis(parameters(scene), &modal, model, scene.host.integrator)?)
            }
        }
    }
}

/// Why a section table has no `basis` (flexhub-beam refuses it: the
/// polynomial basis is for a finite EA, which a table does not take).
pub(crate) fn table_basis_refusal(basis: Basis) -> String {
    format!(
        "the basis {basis:?} is not available for a section table: the static, rotating and enriched bases are (flexhub-beam's SectionBuilder)"
    )
}

/// The `n`-mode beam of `model` on a section table's own `basis`, stepped as the scene's host.
pub(crate) fn table_beam(
    scene: &AdviceScene,
    section: &SectionBeam,
    basis: Basis,
    n: usize,
    model: Model,
) -> Result<FlexBeam, AdviceError> {
    Ok(SectionBuilder::new(section)
        .modes(n)
        .basis(basis)
        .model(model)
        .integrator(scene.host.integrator)
        .build()?)
}

/// Builds the 8-mode anchor basis.
pub(crate) fn anchor_basis(scene: &AdviceScene, basis: Basis) -> Result<ModalBasis, AdviceError> {
    Ok(ModalBasis::new(basis, ANCHOR_MODES, scene.alpha(), scene.mu())?)
}

/// The reference quasi-static tip deflection \[m\] at spin `omega`: the
/// Stiffened model on 16 exact modes of that spin (see module docs), or,
/// for a section table, on [`TABLE_REFERENCE_MODES`] static modes of the
/// table ([`crate::section`]); memoised per thread.
pub(crate) fn reference_tip(scene: &AdviceScene, plane: Plane, omega: f64) -> Result<f64, AdviceError> {
    let b = &scene.beam;
    let m = &scene.motion;
    let key = [
        b.length.to_bits(),
        b.rho_a.to_bits(),
        b.ei.to_bits(),
        b.ei_out.to_bits(),
        b.tip_mass.to_bits(),
        b.hub_radius.to_bits(),
        m.gravity.to_bits(),
        m.max_angular_acceleration.to_bits(),
        omega.to_bits(),
        u64::from(plane == Plane::InPlane),
    ];
    let mut key = key;
    if let Some(section) = &scene.section {
        // The beam fields are the table's span averages: key the table itself.
        key[2] = table_hash(section);
    }
    if let Some(v) = TIPS.with(|t| t.borrow().get(&key).copied()) {
        return Ok(v);
    }
    let beam = match &scene.section {
        Some(section) => table_beam(scene, section, Basis::Static, TABLE_REFERENCE_MODES, Model::Stiffened)?,
        None => {
            let eta = omega * scene.time_scale(Plane::InPlane);
            let basis = Basis::Rotating { design_eta: eta };
            let modal = ModalBasis::new(basis, MAX_MODES, scene.alpha(), scene.mu())?;
            FlexBeam::from_basis(parameters(scene), &modal, Model::Stiffened, scene.host.integrator)?
        }
    };
    let mut out = None;
    for p in [Plane::InPlane, Plane::OutOfPlane] {
        let v = static_tip(&beam, scene, p, omega).ok_or(AdviceError::Beam(
            flexhub_beam::BeamError::Singular { what: "reference effective stiffness" },
        ))?;
        let mut k = key;
        k[9] = u64::from(p == Plane::InPlane);
        TIPS.with(|t| {
            let mut t = t.borrow_mut();
            if t.len() > MEMO_LIMIT {
                t.clear();
            }
            t.insert(k, v);
        });
        if p == plane {
            out = Some(v);
        }
    }
    Ok(out.unwrap_or(0.0))
}
