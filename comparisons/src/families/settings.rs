//! The settings each section sweeps, one list per section. A new family
//! adds its settings here.

use super::chains::{ChainStep, MujocoChain, RapierLinkChain};
use super::hooked::HookedModalBeam;
use super::{Family, ModalBeam, ReferenceFamily};
use flexhub_beam::{Basis, Integrator, Model};
use flexhub_mujoco::engine::Integrator as MjIntegrator;

/// Design `eta` of the rotating basis in the frequency sweeps.
pub const DESIGN_ETA: f64 = 10.0;
/// Step of the rapier chain \[s\] (of the Kane beam; 1.08e-3 in units of its time scale).
pub const RAPIER_DT: f64 = 1e-3;
/// Step of the MuJoCo spin-up runs: this fraction of semi-implicit Euler's limit.
pub const MUJOCO_SPINUP_LIMIT: f64 = 0.5;

fn boxed<F: Family + 'static>(f: F) -> Box<dyn Family> {
    Box::new(f)
}

/// Section a: every setting whose frequencies are plotted against `eta`.
#[must_use]
pub fn frequency_sweep(quick: bool) -> Vec<Box<dyn Family>> {
    let mut v: Vec<Box<dyn Family>> = Vec::new();
    for basis in [Basis::Static, Basis::Rotating { design_eta: DESIGN_ETA }, Basis::Enriched] {
        for n in [1, 2, 4, 8] {
            v.push(Box::new(ModalBeam::new(Model::Stiffened, n).basis(basis)));
        }
    }
    v.push(Box::new(ModalBeam::new(Model::Linear, 4)));
    v.push(boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4))));
    for n in [10, 20, 40, 80] {
        v.push(boxed(MujocoChain::new(n)));
    }
    let rapier: &[usize] = if quick { &[8, 16] } else { &[8, 16, 32] };
    for &n in rapier {
        v.push(boxed(RapierLinkChain::new(n, RAPIER_DT)));
    }
    v
}

/// Section b: the settings drawn against time (`Linear`, `Stiffened`,
/// `n = 4`, 1 ms; MuJoCo and rapier chains with 32 links; the
/// Stiffened beam through the rapier hook).
#[must_use]
pub fn spinup_curves() -> Vec<Box<dyn Family>> {
    vec![
        Box::new(ModalBeam::new(Model::Linear, 4)),
        Box::new(ModalBeam::new(Model::Stiffened, 4)),
        boxed(MujocoChain { step: ChainStep::Limit(MUJOCO_SPINUP_LIMIT), ..MujocoChain::new(32) }),
        boxed(RapierLinkChain::new(32, RAPIER_DT)),
        boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4))),
    ]
}

/// Section b: convergence studies, `(knob, settings from coarse to fine)`.
#[must_use]
pub fn spinup_convergence(quick: bool) -> Vec<(&'static str, Vec<Box<dyn Family>>)> {
    let ns: &[usize] = if quick { &[1, 2, 4, 8] } else { &[1, 2, 4, 8, 12] };
    let dts: &[f64] =
        if quick { &[0.01, 0.005, 0.0025, 0.00125] } else { &[0.01, 0.005, 0.0025, 0.00125, 0.000625] };
    let by_n = ns.iter().map(|&n| Box::new(ModalBeam::new(Model::Stiffened, n)) as Box<dyn Family>).collect();
    let by_dt = dts
        .iter()
        .map(|&dt| Box::new(ModalBeam::new(Model::Stiffened, 4).dt(dt)) as Box<dyn Family>)
        .collect();
    let mj: &[usize] = if quick { &[8, 16, 32] } else { &[8, 16, 32, 64] };
    let by_mj = mj
        .iter()
        .map(|&n| boxed(MujocoChain { step: ChainStep::Limit(MUJOCO_SPINUP_LIMIT), ..MujocoChain::new(n) }))
        .collect();
    let by_rp = [8, 16, 32].iter().map(|&n| boxed(RapierLinkChain::new(n, RAPIER_DT))).collect();
    let by_hook = dts
        .iter()
        .map(|&dt| boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4).dt(dt))))
        .collect();
    // The reference beam: elements at 1 ms, then the step (halving
    // divisors of the 0.01 s output interval) at one element count.
    let (ref_ns, ref_n_dt, ref_dts): (&[usize], usize, &[f64]) = if quick {
        (&[8, 16, 32], 8, &[5e-3, 2.5e-3, 1.25e-3])
    } else {
        (&[16, 32, 64], 16, &[5e-3, 2.5e-3, 1.25e-3, 6.25e-4])
    };
    let by_ref = ref_ns.iter().map(|&elements| boxed(ReferenceFamily { elements, dt: 1e-3 })).collect();
    let by_ref_dt = ref_dts.iter().map(|&dt| boxed(ReferenceFamily { elements: ref_n_dt, dt })).collect();
    // The second-order model: the Stiffened studies with the dropped terms added back.
    let by_second = ns.iter().map(|&n| boxed(ModalBeam::new(Model::SecondOrder, n))).collect();
    let by_second_dt = dts.iter().map(|&dt| boxed(ModalBeam::new(Model::SecondOrder, 4).dt(dt))).collect();
    // Both models again in the enriched basis (static modes plus their centrifugal corrections).
    let enriched =
        |model| ns.iter().map(|&n| boxed(ModalBeam::new(model, n).basis(Basis::Enriched))).collect();
    vec![
        ("n", by_n),
        ("dt", by_dt),
        ("N (MuJoCo)", by_mj),
        ("N (rapier)", by_rp),
        ("dt (hooked)", by_hook),
        ("N (reference)", by_ref),
        ("dt (reference)", by_ref_dt),
        ("n (second order)", by_second),
        ("dt (second order)", by_second_dt),
        ("n (enriched)", enriched(Model::Stiffened)),
        ("n (second order, enriched)", enriched(Model::SecondOrder)),
    ]
}

/// Section c: the speed-vs-accuracy grid (`design_eta` is the case's
/// `eta` for the rotating basis: exact in space by construction).
#[must_use]
pub fn speed_grid(quick: bool, design_eta: f64) -> Vec<Box<dyn Family>> {
    let dts: &[f64] = if quick {
        &[1e-4, 1e-3, 1e-2, 1.0 / 60.0]
    } else {
        &[1e-4, 2.5e-4, 5e-4, 1e-3, 2.5e-3, 5e-3, 1e-2, 1.0 / 60.0]
    };
    let mut v: Vec<Box<dyn Family>> = Vec::new();
    for integrator in [Integrator::ImplicitMidpoint, Integrator::game()] {
        for n in [1, 2, 4, 8] {
            for &dt in dts {
                v.push(Box::new(ModalBeam::new(Model::Stiffened, n).integrator(integrator).dt(dt)));
            }
        }
    }
    for n in [2, 4] {
        for &dt in dts {
            v.push(Box::new(
                ModalBeam::new(Model::Stiffened, n).basis(Basis::Rotating { design_eta }).dt(dt),
            ));
        }
    }
    // MuJoCo: links N at three steps (fractions of the Euler limit), and
    // the other two integrators at the default step.
    let mj: &[usize] = if quick { &[10, 20, 40, 64, 95] } else { &[10, 20, 30, 40, 50, 64, 80, 95] };
    for f in [0.25, 0.5, 0.9] {
        for &n in mj {
            v.push(boxed(MujocoChain { step: ChainStep::Limit(f), ..MujocoChain::new(n) }));
        }
    }
    for integrator in [MjIntegrator::Rk4, MjIntegrator::Implicit] {
        for n in [20, 64] {
            v.push(boxed(MujocoChain { integrator, ..MujocoChain::new(n) }));
        }
    }
    // rapier: links N at 1 ms (its cost grows about as N^3).
    let rp: &[usize] = if quick { &[8, 16, 32] } else { &[8, 16, 32, 48, 64] };
    for &n in rp {
        v.push(boxed(RapierLinkChain::new(n, RAPIER_DT)));
    }
    // The hooked beam: the Stiffened beam through rapier, every
    // standalone setting above (the headline compares each with its twin).
    for integrator in [Integrator::ImplicitMidpoint, Integrator::game()] {
        for n in [1, 2, 4, 8] {
            for &dt in dts {
                let beam = ModalBeam::new(Model::Stiffened, n).integrator(integrator).dt(dt);
                v.push(boxed(HookedModalBeam::new(beam)));
            }
        }
    }
    for n in [2, 4] {
        for &dt in dts {
            let beam = ModalBeam::new(Model::Stiffened, n).basis(Basis::Rotating { design_eta }).dt(dt);
            v.push(boxed(HookedModalBeam::new(beam)));
        }
    }
    v
}

/// Section d: the settings run at the extremes, at step `dt` (`n = 4`,
/// implicit midpoint; MuJoCo N = 20, Euler; rapier N = 8).
#[must_use]
pub fn extremes(dt: f64) -> Vec<Box<dyn Family>> {
    vec![
        Box::new(ModalBeam::new(Model::Linear, 4).dt(dt)),
        Box::new(ModalBeam::new(Model::Stiffened, 4).dt(dt)),
        boxed(MujocoChain { step: ChainStep::Seconds(dt), ..MujocoChain::new(20) }),
        boxed(RapierLinkChain::new(8, dt)),
        boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4).dt(dt))),
    ]
}
