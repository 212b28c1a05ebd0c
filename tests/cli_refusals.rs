//! What the CLI refuses or warns about instead of doing silently (the new
//! user's findings of session 14): a `--svg` file that is not `.svg`, a
//! rapier chain asked for MuJoCo's `fit`, the `Adj*` factors of an
//! ElastoDyn file that are not applied, an unknown key of a scene's
//! `[beam]`, and a Campbell speed beyond the exact solver's range.

mod cli_support;

use cli_support::{flexhub, refused, scratch};
use std::path::PathBuf;

const SUITE: &str = "cli-refusals";

const BLADE: &str = "models/nrel5mw_blade.toml";

#[test]
fn an_svg_file_must_be_named_svg() {
    let dir = scratch(SUITE, "svg");
    let png = dir.join("x.png");
    let err = refused(&["campbell", BLADE, "--rpm", "0:12:3", "--svg", png.to_str().unwrap()]);
    assert!(!png.exists(), "nothing is written");
    assert!(err.contains("invalid argument `svg`") && err.contains("x.png") && err.contains(".svg"), "{err}");
    let svg = dir.join("x.SVG");
    let (code, _, err) = flexhub(&["campbell", BLADE, "--rpm", "0:12:3", "--svg", svg.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_rapier_chain_refuses_the_fit_method() {
    let base = ["chain", "--engine", "rapier", "--links", "8", "--plane", "in", "--eta", "1", "--modes", "1"];
    let err = refused(&[&base[..], &["--method", "fit"]].concat());
    assert!(err.contains("invalid argument `method`") && err.contains("--engine mujoco"), "{err}");
    let (code, out, err) = flexhub(&[&base[..], &["--method", "linearise"]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("mode,omega\n1,"), "{out}");
}

/// A two-station ElastoDyn blade file with the given `AdjBlMs`, and a scene reading it.
fn elastodyn_scene(dir: &std::path::Path, adj_bl_ms: &str) -> PathBuf {
    let dat = format!(
        "------- ELASTODYN INDIVIDUAL BLADE INPUT FILE ------\n\
         test blade\n\
         ---------------------- BLADE PARAMETERS ----------------------------------------\n\
         \x20         2   NBlInpSt    - Number of blade input stations (-)\n\
         \x20   {adj_bl_ms}   AdjBlMs     - Factor to adjust blade mass density (-)\n\
         \x20   1.0   AdjFlSt     - Factor to adjust blade flap stiffness (-)\n\
         \x20   1.0   AdjEdSt     - Factor to adjust blade edge stiffness (-)\n\
         ---------------------- DISTRIBUTED BLADE PROPERTIES ----------------------------\n\
         \x20   BlFract      PitchAxis      StrcTwst       BMassDen        FlpStff        EdgStff\n\
         \x20     (-)           (-)          (deg)          (kg/m)         (Nm^2)         (Nm^2)\n\
         \x20  0.0   0.25   0.0   100.0   1.0E+07   2.0E+07\n\
         \x20  1.0   0.25   0.0   100.0   1.0E+07   2.0E+07\n"
    );
    std::fs::write(dir.join("blade.dat"), dat).unwrap();
    let scene = dir.join("blade.toml");
    std::fs::write(&scene, "[beam]\nlength = 10.0\n\n[section]\nfile = \"blade.dat\"\n").unwrap();
    scene
}

#[test]
fn elastodyn_adjustment_factors_are_reported_as_not_applied() {
    let dir = scratch(SUITE, "adj");
    let scene = elastodyn_scene(&dir, "1.04536");
    let scene = scene.to_str().unwrap();
    let (code, out, err) =
        flexhub(&["exact", "--section", scene, "--plane", "out", "--eta", "0", "--modes", "1"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("mode,omega\n"), "{out}");
    assert!(
        err.contains("flexhub: warning: ") && err.contains("blade.dat`: AdjBlMs = 1.04536 is not applied"),
        "{err}"
    );
    assert!(!err.contains("AdjFlSt"), "factors of 1 are not mentioned: {err}");
    let (code, _, err) = flexhub(&["campbell", scene, "--rpm", "0:1:2"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("AdjBlMs = 1.04536"), "campbell warns too: {err}");
    // and simulate, in its first row's warnings, once
    let sim = dir.join("sim.toml");
    std::fs::write(
        &sim,
        "[world]\nt_end = 0.02\n\n[[body]]\nname = \"ground\"\ntype = \"fixed\"\n\n[[beam]]\nname = \"b\"\n\
         host = \"ground\"\naxis = [0.0, 1.0, 0.0]\ndirection = [1.0, 0.0, 0.0]\nsection = \"blade.toml\"\n",
    )
    .unwrap();
    let (code, out, err) = flexhub(&["simulate", sim.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = out.lines().skip(1).collect();
    assert!(rows[0].contains("b: `") && rows[0].contains("AdjBlMs = 1.04536 is not applied"), "{out}");
    assert!(rows[1..].iter().all(|r| !r.contains("AdjBlMs")), "said once: {out}");
    let scene = elastodyn_scene(&dir, "1.0");
    let (code, _, err) = flexhub(&[
        "exact",
        "--section",
        scene.to_str().unwrap(),
        "--plane",
        "out",
        "--eta",
        "0",
        "--modes",
        "1",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "no warning when every factor is 1: {err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_unknown_key_of_beam_names_the_beam_table() {
    let dir = scratch(SUITE, "beam");
    let scene = dir.join("s.toml");
    std::fs::write(
        &scene,
        "[beam]\nlength = 2.0\nhub_radius = 0.5\n\nrho_a = 1.0\n\n[section]\nstation = [0.0, 1.0]\n\
         mass = [2.0, 1.0]\nflap = [8.0, 1.0]\nedge = [8.0, 1.0]\n",
    )
    .unwrap();
    let err = refused(&["campbell", scene.to_str().unwrap(), "--rpm", "0:1:2"]);
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(err.contains("cannot read the scene's [beam] table (line 5): unknown field `rho_a`"), "{err}");
    assert!(!err.contains("section table"), "{err}");
}

/// Each plane's spin is `eta = Omega sqrt(rhoA_0 l^4 / EI_0)` (root
/// values); the message names the first speed and plane past the exact
/// solver's 1000, and the highest speed both planes allow, which is the
/// limit: just below it runs, just above it is refused.
#[test]
fn a_campbell_speed_beyond_the_exact_range_names_the_rpm_and_the_plane() {
    let err = refused(&["campbell", BLADE, "--rpm", "0:1e6:3"]);
    assert!(err.contains("invalid argument `rpm`: at 500000 rpm the "), "{err}");
    assert!(err.contains(" plane's spin is eta = ") && err.contains("validated range 0..=1000"), "{err}");
    assert!(err.contains("this beam allows --rpm up to "), "{err}");
    let limit: f64 = err.split("up to ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    let below = format!("0:{}:2", limit * (1.0 - 1e-9));
    let (code, _, e) = flexhub(&["campbell", BLADE, "--rpm", &below, "--modes", "1"]);
    assert_eq!(code, 0, "{e}");
    let above =
        refused(&["campbell", BLADE, "--rpm", &format!("0:{}:2", limit * (1.0 + 1e-9)), "--modes", "1"]);
    assert!(above.contains("invalid argument `rpm`"), "{above}");
}
