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
//! * rapier (linearised step map, f32, implicit springs, modes identified
//!   by MAC against the exact shapes: `flexhub_rapier_chain::linear_modes`,
//!   the report's code, on the chain rapier builds from the file) reads the
//!   same masses, inertias and springs, so it differs from MuJoCo only by its
//!   time error `tau_k` and the linearisation's noise. Time error: rapier
//!   steps `v+ = v + dt (-K_g q - K_s q - K_s dt v+)`, `q+ = q + dt v+`
//!   (springs `K_s` backward Euler, the centrifugal stiffness `K_g`
//!   explicit; Coriolis vanishes at the straight chain), so a mode with
//!   `omega^2 = omega_s^2 + omega_g^2` and spring fraction
//!   `f = omega_s^2 / omega^2` has, with `y = (omega dt)^2`,
//!   `|lambda|^2 = 1 / (1 + f y)` and
//!   `cos(arg lambda) = (2 + (f - 1) y) / (2 sqrt(1 + f y))`, whence
//!   `|s| dt = sqrt(arg(lambda)^2 + ln^2 |lambda|)` gives
//!   `|s| / omega - 1 = y (1/24 - f/4) + O(y^2)`: between `-5 y / 24` (all
//!   springs, `eta = 0`) and `+y / 24` whatever `f`. Measured (this file,
//!   `eta = 0`, mode 2: `-0.20 y`; dt/2, dt/4 scale as `dt^2`) and the f64
//!   pencil's `+0.023 y` for mode 2 of the `alpha = mu = 1` file at
//!   `eta = 10` (`f ~ 0.07`) agree with it; an earlier version of this test
//!   assumed `-y / 3` throughout, whose sign is wrong at `eta = 10`. Noise: the
//!   linearisation's frequencies move by at most `2e-5` (relative) when its
//!   perturbation goes from `1e-3` to `3e-3` rad or its span from 0.5 to 1
//!   rad of mode 1 (`flexhub-rapier-chain/tests/linearise.rs`). Bound:
//!   `|w_rapier / w_mujoco - 1| <= 1.5 (5/24) (omega_k dt)^2 + 4e-5` (1.5 for
//!   the `O(y^2)` remainder, 4e-5 twice the noise).

use std::path::Path;

use flexhub_comparisons::chains::mujoco_step_modes;
use flexhub_exact::{Plane, Problem};
use flexhub_mujoco::engine::Model;
use flexhub_mujoco::{canonical_models, chain_frequencies, ChainModel, Method};
use flexhub_rapier_chain::{linear_modes, ChainUnits, LinearSettings, RapierChain};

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
/// nondimensional, identified against `problem`.
fn rapier_file(text: &str, spec: &ChainModel, problem: &Problem) -> Vec<f64> {
    let units =
        ChainUnits { time_scale: spec.time_scale(), length: spec.length, hub_radius: spec.hub_radius };
    let build = || RapierChain::from_mjcf(text);
    assert_eq!(build().expect("rapier reads the file").num_links(), spec.links);
    let mut settings = LinearSettings::default();
    settings.dt = rapier_dt();
    let m = linear_modes(&build, units, problem, 2, &settings).expect("rapier modes identified");
    m.modes.iter().map(|m| m.omega).collect()
}

#[test]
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
        let mut fine = spec.chain.clone();
        fine.links = 2 * spec.links;
        let fine = ChainModel::new(fine).expect("2N chain");
        let dt = rapier_dt();
        for eta in [0.0, 10.0] {
            let problem = Problem::new(spec.plane, eta, alpha, mu).expect("problem");
            let ex = flexhub_exact::frequencies(&problem, 2).expect("exact").omega;
            let w_mj = mujoco_file(&model, spec, eta);
            let w_fine = chain_frequencies(&fine, eta, 2, Method::Linearise).expect("2N chain");
            let w_rp = rapier_file(&text, spec, &problem);
            for k in 0..2 {
                let e = w_mj[k] / ex[k] - 1.0;
                let rich = (4.0 * w_fine[k] - w_mj[k]) / 3.0 / ex[k] - 1.0;
                let diff = w_rp[k] / w_mj[k] - 1.0;
                let tol = 1.5 * 5.0 * (w_mj[k] * dt).powi(2) / 24.0 + 4e-5;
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
