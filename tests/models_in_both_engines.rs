//! Invariant: every MJCF chain in `models/` is one semi-discrete system
//! whichever engine loads it. Each file is the writer's output for a known
//! description (`flexhub_mujoco::canonical_models`, checked byte for byte),
//! so its exact frequencies are known (flexhub-exact at the file's
//! `alpha = R/l`, `mu = M/(rhoA l)`); MuJoCo 2.2.2 and rapier (through
//! flexhub-chain's reader) both load the file, at `eta` in {0, 10}, and:
//!
//! * MuJoCo (linearised step map, Euler dispersion removed: no time error)
//!   is below the exact value (rigid links are too flexible) and its error
//!   is the `N^-2` discretisation error: the Richardson value
//!   `(4 w(2N) - w(N)) / 3` with a generated `2N = 40` chain of the same
//!   description is at least 8x closer to exact than the file's `w(N)`
//!   (`e(N) = C/N^2 (1 + O(N^-2))`; with the order measured between 1.88
//!   and 2.02 in `tests/chains_vs_exact.rs`, Richardson leaves at most
//!   `|4 - 2^p| / 3 / 2^p = 1/30` of `e(N)`).
//! * rapier (matrix pencil on a free vibration, f32, implicit springs) reads
//!   the same masses, inertias and springs, so it differs from MuJoCo only by
//!   its time error `tau_k ~ -(omega_k dt)^2 / 3`: `|w_rapier / w_mujoco - 1|
//!   <= 1.5 (omega_k dt)^2 / 3 + 1e-4` (1e-4 for the estimator and f32, 1.5
//!   for the approximate `tau`; the same bound as `tests/chains_vs_exact.rs`),
//!   for the median of three excitation amplitudes (rapier's energy guard
//!   makes a single run amplitude-dependent, see flexhub-rapier-chain's docs).
//!
//! Known failure (why the test is ignored; measured 2026-12-17 with a probe
//! that prints every fitted pole): in f32, rapier's spinning chain shows
//! excitation-independent lines at 2, 6 and 12 times `eta` (amplitudes
//! about 1e-6 to 7e-6 of `l`, also with no excitation; absent in f64, so
//! round-off tied to the hub angle). For the `alpha = mu = 1` file at
//! `eta = 10`, the 60 line is 1.5 % above mode 2 (59.13), closer than the
//! record's resolution, and the pencil's mode 2 is biased (+2.2e-3, and
//! -3.8e-3 or +2.5e-2 at the other amplitudes); in f64 it is +9.35e-5 at
//! every amplitude and scales as `dt^2` (+2.4e-5 at `dt/2`). The f64 series
//! also shows that at `eta = 10` the time error is `tau ~ +0.023 (omega
//! dt)^2` for mode 2, not the `-(omega dt)^2/3` assumed above (the joint
//! springs carry only ~7 % of mode 2's stiffness there), so the bound holds
//! by a factor ~20 for a clean estimate but its sign argument does not.

use std::path::Path;

use flexhub_comparisons::chains::{mujoco_step_modes, rapier_free_vibration, RecordPlan};
use flexhub_exact::{Plane, Problem};
use flexhub_mujoco::engine::Model;
use flexhub_mujoco::{canonical_models, chain_frequencies, ChainModel, Method};
use flexhub_rapier_chain::RapierChain;

/// Step of the report's rapier chain: 1 ms of the Kane beam, nondimensional.
fn rapier_dt() -> f64 {
    1e-3 / (1.2f64 * 1e4 / 14_000.0).sqrt()
}

/// MuJoCo's two lowest frequencies of `model` (a file of `spec`), nondimensional.
fn mujoco_file(model: &Model, spec: &ChainModel, eta: f64) -> Vec<f64> {
    let t = spec.time_scale();
    let m = mujoco_step_modes(model, spec, eta / t).expect("linearisation");
    m.modes.iter().take(2).map(|&(w, _)| 2.0 * (w * m.dt / 2.0).sin() / m.dt * t).collect()
}

/// rapier's two lowest frequencies of the chain in `text` (of `spec`),
/// nondimensional: the median over three amplitudes, per mode.
fn rapier_file(text: &str, spec: &ChainModel, eta: f64) -> Vec<f64> {
    let (t, l) = (spec.time_scale(), spec.length);
    let (alpha, mu) = (spec.hub_radius / l, spec.tip_mass / (spec.rho_a * l));
    let nd_plan = RecordPlan::new(spec.plane, alpha, mu, eta, rapier_dt(), 100_000).expect("plan");
    // The file is in physical units: rates over T, steps times T, hinges over l.
    let mut hinges = vec![0.0];
    for s in spec.segments().iter().take(spec.links - 1) {
        hinges.push(hinges.last().unwrap() + s.length / l);
    }
    let mut runs: Vec<Vec<f64>> = [1e-3, 6e-4, 3e-4]
        .iter()
        .map(|&a| {
            let chain = RapierChain::from_mjcf(text).expect("rapier reads the file");
            assert_eq!(chain.num_links(), spec.links);
            let mut plan = nd_plan;
            plan.dt = nd_plan.dt * t;
            plan.amplitude = a / t;
            let (poles, _) =
                rapier_free_vibration(chain, &hinges, eta / t, &plan, 2).expect("free vibration");
            poles.iter().map(|p| p.omega * t).collect()
        })
        .collect();
    (0..2)
        .map(|k| {
            runs.sort_by(|a, b| a[k].total_cmp(&b[k]));
            runs[1][k]
        })
        .collect()
}

#[test]
#[ignore = "fails on one case, left open (issue 15): chain_inplane_N20_alpha1_mu1.xml at eta 10, mode 2, \
            rapier f32 is +2.2e-3 above MuJoCo against a bound of 2.1e-3: an f32 round-off line at 6 eta = 60 \
            lies 1.5 % above mode 2 and the matrix pencil merges them (in f64 the line is gone and the case \
            is +9.4e-5); every other file, mode and eta passes (run with --ignored)"]
fn every_model_file_gives_the_same_frequencies_in_both_engines() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let canonical = canonical_models();
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("models/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    files.sort();
    assert!(files.len() >= 4, "{files:?}");
    for path in files {
        let name = path.file_name().unwrap().to_str().unwrap();
        let (_, spec) = canonical
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("{name} is not a canonical model: its description is unknown"));
        let text = std::fs::read_to_string(&path).expect("read");
        assert_eq!(spec.to_mjcf().expect("mjcf"), text, "{name} is not the writer's output");
        let model = Model::from_xml_file(&path).expect("MuJoCo loads the file");
        let l = spec.length;
        let (alpha, mu) = (spec.hub_radius / l, spec.tip_mass / (spec.rho_a * l));
        let mut fine = spec.chain;
        fine.links = 2 * spec.links;
        let fine = ChainModel::new(fine).expect("2N chain");
        let dt = rapier_dt();
        for eta in [0.0, 10.0] {
            let problem = Problem::new(spec.plane, eta, alpha, mu).expect("problem");
            let ex = flexhub_exact::frequencies(&problem, 2).expect("exact").omega;
            let w_mj = mujoco_file(&model, spec, eta);
            let w_fine = chain_frequencies(&fine, eta, 2, Method::Linearise).expect("2N chain");
            let w_rp = rapier_file(&text, spec, eta);
            for k in 0..2 {
                let e = w_mj[k] / ex[k] - 1.0;
                let rich = (4.0 * w_fine[k] - w_mj[k]) / 3.0 / ex[k] - 1.0;
                let diff = w_rp[k] / w_mj[k] - 1.0;
                let tol = 1.5 * (w_mj[k] * dt).powi(2) / 3.0 + 1e-4;
                eprintln!(
                    "{name} eta {eta} mode {}: exact {:.6} MuJoCo {:.6} ({e:+.2e}, Richardson {rich:+.1e}) \
                     rapier {:.6} ({diff:+.2e}, tol {tol:.1e})",
                    k + 1,
                    ex[k],
                    w_mj[k],
                    w_rp[k]
                );
                assert!(e < 0.0, "{name}: MuJoCo from below");
                assert!(rich.abs() <= e.abs() / 8.0, "{name}: not an N^-2 error (mode {})", k + 1);
                assert!(diff.abs() <= tol, "{name}: rapier vs MuJoCo, mode {} at eta {eta}", k + 1);
            }
        }
    }
}

/// The description's plane is the file's: a guard for the table above.
#[test]
fn canonical_models_cover_both_planes() {
    let planes: Vec<Plane> = canonical_models().iter().map(|(_, s)| s.plane).collect();
    assert!(planes.contains(&Plane::InPlane) && planes.contains(&Plane::OutOfPlane));
}
