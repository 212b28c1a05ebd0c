//! The validation scenes: the `models/kane.toml` beam (`l = 10 m`,
//! `rhoA = 1.2 kg/m`, `EI = 14000 N m^2`) scaled in stiffness, spun
//! across `eta` 0..100, with hub radii, tip masses, gravity, report and
//! game steps (1e-6 s .. 1/60 s, 1/240 s among them), both integrators,
//! tolerances 1e-1..1e-5 and both quantities.
//!
//! Tip scenes are kept in the small-deflection range the modal models are
//! written for (stiff beams under gravity, spin-ups slow enough for the
//! in-plane deflection to stay about 1 % of the length or less): the
//! geometrically exact reference keeps the terms the modal models drop,
//! whose share grows like the square of the deflection (the report's
//! `peak_tip_over_l` column shows each scene's).

use crate::request::{AdviceRequest, PlaneSet, Quantity};
use crate::scene::{AdviceScene, Host, MotionEnvelope, SceneAccuracy};
use flexhub_beam::{Integrator, SceneBeam};

/// A validation scene specification.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Spec {
    pub eta_max: f64,
    pub eta_min: f64,
    pub alpha: f64,
    pub mu: f64,
    /// Beam stiffness scale: EI = 14000 * stiff (kane.toml's beam otherwise).
    pub stiff: f64,
    pub dt: f64,
    pub game: bool,
    pub tol: f64,
    pub tip: bool,
    pub planes: PlaneSet,
    pub modes: usize,
    pub gravity: f64,
    /// Spin-up time of the tip scenes' motion \[s\] (0: `max_angular_acceleration = 0.2 max_spin_rate`).
    pub t_s: f64,
    /// In the quick subset (the quick report and `cargo test`).
    pub quick: bool,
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
        t_s: 0.0,
        quick: false,
    }
}

const GAME: f64 = 1.0 / 60.0;
const FAST: f64 = 1.0 / 240.0;
const G: f64 = 9.81;

/// A tip scene: `(eta_max, alpha, mu, gravity, dt, tolerance, stiff, t_s)`.
const fn tip(eta: f64, alpha: f64, mu: f64, g: f64, dt: f64, tol: f64, stiff: f64, t_s: f64) -> Spec {
    Spec { tip: true, gravity: g, stiff, t_s, ..f(eta, alpha, mu, dt, tol) }
}

fn frequency_specs() -> Vec<Spec> {
    let mut v = vec![
        // Near-zero and slow spin.
        Spec { quick: true, ..f(0.01, 0.0, 0.0, GAME, 1e-3) },
        f(0.05, 1.0, 0.5, 1e-3, 1e-4),
        Spec { quick: true, ..f(1.0, 0.0, 0.0, 1e-3, 1e-4) },
        Spec { quick: true, ..f(1.0, 0.0, 0.0, 1e-4, 1e-5) },
        Spec { quick: true, ..f(2.0, 1.0, 0.5, 1e-3, 1e-3) },
        // Past the first frequency.
        f(5.0, 0.0, 0.0, 1e-3, 1e-3),
        f(5.0, 0.5, 1.0, 1e-4, 1e-5),
        Spec { quick: true, ..f(5.0, 2.0, 0.0, 1e-3, 1e-2) },
        f(10.0, 0.0, 0.0, 1e-3, 1e-2),
        f(10.0, 0.0, 0.2, 1e-4, 1e-4),
        f(10.0, 1.0, 1.0, 1e-4, 1e-3),
        f(20.0, 2.0, 0.0, 1e-4, 1e-3),
        f(20.0, 0.0, 0.5, 1e-4, 1e-2),
        f(50.0, 0.0, 0.0, 1e-5, 1e-2),
        f(50.0, 1.0, 0.0, 1e-5, 1e-1),
        f(100.0, 0.0, 0.0, 1e-5, 1e-1),
        f(100.0, 0.5, 0.2, 1e-6, 5e-2),
        // The 1/240 s step of a fast game loop.
        Spec { quick: true, ..f(1.0, 0.0, 0.0, FAST, 1e-3) },
        f(2.0, 0.5, 0.2, FAST, 1e-3),
        f(5.0, 1.0, 0.0, FAST, 1e-2),
        f(10.0, 0.0, 0.5, FAST, 5e-2),
        f(20.0, 1.0, 1.0, FAST, 1e-2),
        f(1.0, 2.0, 0.0, FAST, 1e-4),
        Spec { game: true, ..f(5.0, 0.0, 0.0, FAST, 1e-2) },
        f(3.0, 0.0, 0.0, GAME, 1e-2),
        f(0.5, 0.0, 1.0, GAME, 1e-2),
        Spec { game: true, ..f(2.0, 0.0, 0.0, GAME, 1e-2) },
    ];
    // Game steps on soft beams (EI / 100), midpoint and generalized-alpha.
    for (eta, tol, game, quick) in [
        (0.5, 1e-2, false, false),
        (3.0, 1e-2, true, true),
        (8.0, 5e-2, false, false),
        (8.0, 1e-1, true, false),
    ] {
        v.push(Spec { stiff: 0.01, game, quick, ..f(eta, 0.0, 0.0, GAME, tol) });
    }
    // Constant-spin scenes (narrow range): rotating basis territory.
    v.push(Spec { eta_min: 9.0, ..f(10.0, 0.0, 0.0, 1e-4, 1e-4) });
    v.push(Spec { eta_min: 30.0, ..f(30.0, 1.0, 0.5, 1e-5, 1e-3) });
    // One plane, two and three modes of interest.
    v.push(Spec { planes: PlaneSet::InPlane, modes: 2, quick: true, ..f(5.0, 0.0, 0.0, 1e-4, 1e-3) });
    v.push(Spec { planes: PlaneSet::OutOfPlane, modes: 3, ..f(10.0, 1.0, 0.0, 1e-5, 1e-3) });
    v.push(Spec { planes: PlaneSet::InPlane, modes: 2, ..f(3.0, 0.0, 2.0, 1e-4, 1e-4) });
    v.push(Spec { planes: PlaneSet::InPlane, modes: 2, ..f(4.0, 0.0, 0.5, FAST, 1e-2) });
    v.push(Spec { planes: PlaneSet::OutOfPlane, modes: 2, ..f(1.0, 0.0, 0.0, GAME, 5e-2) });
    v
}

fn tip_specs() -> Vec<Spec> {
    vec![
        Spec { quick: true, ..tip(0.01, 0.0, 0.0, 0.0, 1e-3, 1e-1, 1.0, 10.0) },
        tip(0.5, 0.0, 0.0, G, 1e-3, 1e-3, 100.0, 2.0),
        Spec { quick: true, ..tip(1.0, 0.0, 0.0, G, GAME, 1e-3, 100.0, 2.0) },
        Spec { game: true, ..tip(1.0, 0.0, 0.0, G, GAME, 1e-3, 100.0, 2.0) },
        tip(2.0, 1.0, 0.0, 0.0, 1e-3, 1e-3, 100.0, 10.0),
        Spec { quick: true, ..tip(2.0, 0.0, 1.0, G, FAST, 1e-3, 100.0, 4.0) },
        Spec { quick: true, ..tip(5.0, 0.0, 0.0, G, 1e-3, 1e-4, 100.0, 10.0) },
        tip(5.0, 0.0, 0.5, G, FAST, 1e-4, 200.0, 10.0),
        Spec { game: true, quick: true, ..tip(5.0, 0.5, 0.0, 0.0, GAME, 1e-2, 100.0, 4.0) },
        tip(10.0, 0.0, 0.0, 0.0, 1e-3, 1e-4, 20.0, 20.0),
        tip(10.0, 2.0, 1.0, G, 1e-3, 1e-3, 300.0, 10.0),
        Spec { planes: PlaneSet::InPlane, ..tip(10.0, 0.0, 0.0, G, FAST, 1e-3, 100.0, 10.0) },
        Spec { planes: PlaneSet::OutOfPlane, ..tip(10.0, 0.0, 0.2, G, GAME, 1e-2, 100.0, 5.0) },
        tip(20.0, 0.0, 0.0, 0.0, 1e-3, 1e-3, 10.0, 20.0),
        tip(20.0, 1.0, 0.5, G, FAST, 1e-3, 100.0, 20.0),
        tip(50.0, 0.5, 0.0, 0.0, 1e-3, 1e-3, 20.0, 20.0),
        tip(50.0, 0.0, 0.0, 0.0, FAST, 1e-2, 4.0, 20.0),
        Spec { game: true, quick: true, ..tip(3.0, 0.0, 0.0, G, GAME, 1e-2, 30.0, 3.0) },
        tip(1.0, 1.0, 2.0, G, 1e-3, 1e-4, 1000.0, 4.0),
        tip(8.0, 0.0, 0.0, 0.0, GAME, 5e-2, 1.0, 20.0),
        Spec { quick: true, ..tip(0.5, 2.0, 0.0, G, GAME, 1e-2, 100.0, 1.0) },
        tip(15.0, 0.5, 0.5, G, 1e-3, 1e-4, 500.0, 10.0),
        Spec { game: true, ..tip(30.0, 0.0, 0.0, 0.0, FAST, 1e-2, 4.0, 20.0) },
        tip(2.0, 0.0, 0.0, G, 1e-3, 1e-5, 100.0, 10.0),
        // The ladder's upper rungs: the Kane beam itself (EI x1, T_s = 15 s)
        // at tolerances below Stiffened's floor (its dropped second-order
        // terms, ~(delta/l)^3 of the length at the ~6-9 % deflections of
        // these spin-ups), where SecondOrder is needed: the spin-up to
        // 10 rad/s (eta 9.258), to 6 rad/s (eta 5.555) at 2e-5, and the
        // drooping blade (1 g along the spin axis) spun up to 6 rad/s.
        tip(KANE_ETA_10, 0.0, 0.0, 0.0, 1e-3, 1e-4, 1.0, 15.0),
        Spec { quick: true, ..tip(KANE_ETA_6, 0.0, 0.0, 0.0, 1e-3, 2e-5, 1.0, 15.0) },
        tip(KANE_ETA_6, 0.0, 0.0, G, 1e-3, 2e-4, 1.0, 15.0),
    ]
}

/// `eta` of the Kane beam (`t = sqrt(rhoA l^4 / EI) = sqrt(1.2e4 / 1.4e4)
/// = 0.92582` s) at 10 rad/s, to four digits (9.9998 rad/s; the labels print it).
const KANE_ETA_10: f64 = 9.258;
/// `eta` of the Kane beam at 6 rad/s, to four digits (6.0001 rad/s).
const KANE_ETA_6: f64 = 5.555;

/// Every validation scene, frequency scenes first.
pub(crate) fn specs() -> Vec<Spec> {
    let mut v = frequency_specs();
    v.extend(tip_specs());
    v
}

/// The advice scene of a spec.
pub(crate) fn scene_of(s: &Spec) -> AdviceScene {
    let (l, rho_a, ei): (f64, f64, f64) = (10.0, 1.2, 14000.0 * s.stiff);
    let t = (rho_a * l.powi(4) / ei).sqrt();
    let max = s.eta_max / t;
    let (acc, bandwidth) = if s.t_s > 0.0 {
        (2.0 * max / s.t_s, max.max(2.0 * std::f64::consts::PI / s.t_s))
    } else {
        (0.2 * max, max)
    };
    AdviceScene {
        beam: SceneBeam {
            length: l,
            rho_a,
            ei,
            ei_out: ei,
            tip_mass: s.mu * rho_a * l,
            hub_radius: s.alpha * l,
        },
        section: None,
        motion: MotionEnvelope {
            min_spin_rate: s.eta_min / t,
            max_spin_rate: max,
            max_angular_acceleration: acc,
            gravity: s.gravity,
            bandwidth,
        },
        host: Host {
            dt: s.dt,
            integrator: if s.game { Integrator::game() } else { Integrator::ImplicitMidpoint },
        },
        accuracy: SceneAccuracy::default(),
    }
}

/// The request of a spec.
pub(crate) fn request_of(s: &Spec) -> AdviceRequest {
    let q = if s.tip { Quantity::TipDeflection } else { Quantity::Frequency };
    let mut req = AdviceRequest::new(q, s.tol);
    req.planes = s.planes;
    req.modes = s.modes;
    req
}

/// The label of a spec.
pub(crate) fn label_of(s: &Spec) -> String {
    let motion = if s.tip {
        format!(" EI x{} T_s {}", s.stiff, s.t_s)
    } else if s.stiff != 1.0 {
        format!(" EI x{}", s.stiff)
    } else {
        String::new()
    };
    format!(
        "{} eta {}..{} a {} mu {} dt {:.2e}{} tol {:.0e} {:?} k={}{}{}",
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
        if s.gravity > 0.0 { " g" } else { "" },
        motion
    )
}
