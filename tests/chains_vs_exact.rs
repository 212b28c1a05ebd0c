//! Invariant: the two link chains of the comparisons report — MuJoCo 2.2.2
//! and rapier — are consistent discretisations of the rotating cantilever.
//! Their `omega_1`, `omega_2` converge to flexhub-exact at second order in
//! the number of links `N`, in-plane and out-of-plane at `eta` in {0, 10};
//! and one MJCF file (the MuJoCo generator's committed
//! `models/chain_inplane_N20.xml`) loaded by both engines gives the same
//! frequencies up to the chains' known difference.
//!
//! Tolerances, from the error model of each chain:
//! * MuJoCo (linearised step map, Euler dispersion removed: no time error):
//!   `e(N) = C / N^2 (1 + O(N^-2))` (the mid-point scheme is symmetric;
//!   `flexhub-mujoco`'s docs). The observed order `log2(e(N)/e(2N))` from
//!   N = 20 to 40 is then `2 + O((pi k / N)^2 / 12) = 2 +- 0.02` for modes
//!   `k <= 2`; the root spring's `O(h)` curvature error enters at `O(h^2)`
//!   with its own constant, measured to move the order by up to 0.1 at
//!   N = 20 (1.88 at `alpha = 1`, `mu = 0.5`; section 2 of the report), so
//!   the window is `2 +- 0.15`; and the Richardson value
//!   `(4 w(2N) - w(N)) / 3` must be at least 4x closer to exact than `w(2N)`.
//! * rapier (linearised step map, f32, implicit springs, modes identified by
//!   shape): `e(N) = C / N^2 + tau_k`, with the time error
//!   `|tau_k| <= 5 (omega_k dt)^2 / 24` independent of N (derived in
//!   `tests/models_in_both_engines.rs`).
//!   With `r = |tau_k| / |e(2N)|` the observed order from N to 2N is
//!   `2 - log2((1 + r) / (1 + r/4))` for a bias of the same sign, so the window
//!   is `[2 - log2((1 + r)/(1 + r/4)) - 0.15, 2.15]`, 0.15 covering the
//!   `O(N^-4)` term at N = 16 (`(2 pi / 16)^2 / 12 = 0.013` relative) and the
//!   estimator's and f32's ~1e-5.
//! * One file, two engines: both engines read the same masses, inertias
//!   (MuJoCo's links carry the extra `m r^2 / 4` of the 1e-3 l section,
//!   a relative 2.5e-7) and springs, so the chains are the same
//!   semi-discrete system; the MuJoCo value has no time error, the rapier one
//!   has `tau_k`. Hence `|w_rapier / w_mujoco - 1| <= 1.5 (5/24) (omega_k dt)^2
//!   + 4e-5` (as in `tests/models_in_both_engines.rs`).

use flexhub_chain::{ChainSpec, Section};
use flexhub_comparisons::chains::{mujoco_step_modes, RapierLinkChain};
use flexhub_comparisons::family::{Family, ModeQuery};
use flexhub_exact::{Plane, Problem};
use flexhub_mujoco::engine::Model;
use flexhub_mujoco::{chain_frequencies, ChainModel, Method};
use flexhub_rapier_chain::{linear_modes, ChainUnits, LinearSettings, RapierChain};

fn exact(plane: Plane, eta: f64) -> Vec<f64> {
    flexhub_exact::frequencies(&Problem::new(plane, eta, 0.0, 0.0).expect("problem"), 2).expect("exact").omega
}

fn mujoco(plane: Plane, links: usize, eta: f64) -> Vec<f64> {
    let spec = ChainModel::new(ChainSpec::nondimensional(plane, links, 0.0, 0.0).unwrap()).expect("spec");
    chain_frequencies(&spec, eta, 2, Method::Linearise).expect("linearisation")
}

/// Step of the report's rapier chain, nondimensional (1 ms of the Kane beam).
fn rapier_dt() -> f64 {
    1e-3 / (1.2f64 * 1e4 / 14_000.0).sqrt()
}

#[test]
fn mujoco_chain_converges_at_second_order() {
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for eta in [0.0, 10.0] {
            let ex = exact(plane, eta);
            let (w20, w40) = (mujoco(plane, 20, eta), mujoco(plane, 40, eta));
            for k in 0..2 {
                let (e20, e40) = (w20[k] / ex[k] - 1.0, w40[k] / ex[k] - 1.0);
                let p = (e20 / e40).log2();
                let rich = (4.0 * w40[k] - w20[k]) / 3.0 / ex[k] - 1.0;
                eprintln!("MuJoCo {plane:?} eta {eta} mode {}: e20 {e20:+.3e} e40 {e40:+.3e} p {p:.3} rich {rich:+.2e}", k + 1);
                assert!(e40 < 0.0, "rigid links are too flexible: from below");
                assert!((p - 2.0).abs() <= 0.15, "order {p} ({plane:?}, eta {eta}, mode {})", k + 1);
                assert!(rich.abs() <= 0.25 * e40.abs(), "Richardson {rich:e} vs e40 {e40:e}");
            }
        }
    }
}

#[test]
fn rapier_chain_converges_at_second_order() {
    let dt = rapier_dt();
    let (coarse, fine) = (RapierLinkChain::new(16, 1e-3), RapierLinkChain::new(32, 1e-3));
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let etas = [0.0, 10.0];
        let query = ModeQuery { plane, alpha: 0.0, mu: 0.0, modes: 2 };
        let wc = coarse.frequencies(&query, &etas);
        let wf = fine.frequencies(&query, &etas);
        for (i, &eta) in etas.iter().enumerate() {
            let ex = exact(plane, eta);
            let (mc, mf) = (wc[i].as_ref().expect("N = 16"), wf[i].as_ref().expect("N = 32"));
            for k in 0..2 {
                let (e1, e2) = (mc[k].omega / ex[k] - 1.0, mf[k].omega / ex[k] - 1.0);
                let p = (e1 / e2).log2();
                let r = 5.0 * (ex[k] * dt).powi(2) / 24.0 / e2.abs();
                let lower = 2.0 - ((1.0 + r) / (1.0 + r / 4.0)).log2() - 0.15;
                eprintln!("rapier {plane:?} eta {eta} mode {}: e16 {e1:+.3e} e32 {e2:+.3e} p {p:.3} window [{lower:.3}, 2.15]", k + 1);
                assert!(e2 < 0.0, "from below");
                assert!(p >= lower && p <= 2.15, "order {p} ({plane:?}, eta {eta}, mode {})", k + 1);
            }
        }
    }
}

#[test]
fn one_mjcf_file_two_engines() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/chain_inplane_N20.xml");
    let text = std::fs::read_to_string(path).expect("committed model");
    // The file is the generator's N = 20 in-plane chain (alpha = mu = 0).
    let spec =
        ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, 20, 0.0, 0.0).unwrap()).expect("spec");
    assert_eq!(
        spec.to_mjcf().expect("mjcf"),
        text,
        "models/chain_inplane_N20.xml is not the generator's output"
    );
    let model = Model::from_xml_str(&text).expect("MuJoCo loads the file");
    let dt = rapier_dt();
    for eta in [0.0, 10.0] {
        // MuJoCo: step map of the file's model, Euler dispersion removed.
        let m = mujoco_step_modes(&model, &spec, eta).expect("linearisation");
        let w_mj: Vec<f64> =
            m.modes.iter().take(2).map(|&(w, _)| 2.0 * (w * m.dt / 2.0).sin() / m.dt).collect();
        // rapier: the same file, and the report's rapier chain built from its
        // description (line-of-mass links), same measurement.
        let own = ChainSpec::nondimensional(Plane::InPlane, 20, 0.0, 0.0)
            .expect("spec")
            .with_section(Section::Line);
        let problem = Problem::new(Plane::InPlane, eta, 0.0, 0.0).expect("problem");
        let units = ChainUnits { time_scale: 1.0, length: 1.0, hub_radius: 0.0 };
        let mut settings = LinearSettings::default();
        settings.dt = dt;
        let modes = |build: &dyn Fn() -> Result<RapierChain, flexhub_rapier_chain::RapierChainError>| {
            let m = linear_modes(build, units, &problem, 2, &settings).expect("rapier modes identified");
            m.modes.iter().map(|m| m.omega).collect::<Vec<f64>>()
        };
        let w_file = modes(&|| RapierChain::from_mjcf(&text));
        let w_own = modes(&|| RapierChain::from_spec(&own));
        let ex = exact(Plane::InPlane, eta);
        for k in 0..2 {
            let (w_file, w_own) = (w_file[k], w_own[k]);
            let tol = 1.5 * 5.0 * (w_mj[k] * dt).powi(2) / 24.0 + 4e-5;
            eprintln!(
                "eta {eta} mode {}: exact {:.6} MuJoCo(file) {:.6} rapier(file) {w_file:.6} rapier(own) {w_own:.6} \
                 diff file {:+.2e} own {:+.2e} tol {tol:.1e}",
                k + 1,
                ex[k],
                w_mj[k],
                w_file / w_mj[k] - 1.0,
                w_own / w_mj[k] - 1.0
            );
            assert!(
                (w_file / w_mj[k] - 1.0).abs() <= tol,
                "one file, two engines: mode {} at eta {eta}",
                k + 1
            );
            assert!((w_own / w_mj[k] - 1.0).abs() <= tol, "rapier's generator vs MuJoCo's: mode {}", k + 1);
        }
    }
}
