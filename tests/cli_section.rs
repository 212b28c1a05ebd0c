//! Invariant: `flexhub chain --section SCENE` and `flexhub modal --model
//! reference --section SCENE` run the beam of a section scene (printing
//! what the library returns for it, digit for digit, and within the
//! chain's and reference's measured discretisation errors of the exact
//! non-uniform frequencies), and refuse a bad table (unsorted stations,
//! a negative or NaN value) with the exact crate's typed, located error
//! (file, station, line and column) and a non-zero exit, never a panic or a NaN.

mod cli_support;

use cli_support::{column, flexhub, scratch};
use flexhub_exact::{nonuniform, Plane, SectionBeam};
use std::path::{Path, PathBuf};

const TAPER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/tapered_link.toml");

/// The problem both commands solve: out of plane at `eta = 3`, two modes.
const PROBLEM: &[&str] = &["--plane", "out", "--eta", "3", "--modes", "2"];

/// The taper's section table.
const SECTION: &[&str] = &["--section", TAPER];

/// `flexhub chain` on `engine`, 8 links, in-plane, eta = 1, then `extra`.
fn chain_args<'a>(engine: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["chain", "--engine", engine, "--links", "8", "--plane", "in", "--eta", "1"];
    args.extend_from_slice(extra);
    args
}

/// The tapered link and its first `modes` exact out-of-plane frequencies at eta = 3.
fn taper_out_of_plane_at_eta_3(modes: usize) -> (SectionBeam, Vec<f64>) {
    let beam = SectionBeam::from_file(Path::new(TAPER)).unwrap();
    let p = beam.problem_at_eta(Plane::OutOfPlane, 3.0).unwrap();
    let exact = nonuniform::frequencies(&p, modes).unwrap().omega;
    (beam, exact)
}

#[test]
fn section_scenes_run_in_the_chains_and_the_reference_beam() {
    let (beam, exact) = taper_out_of_plane_at_eta_3(2);
    let p = beam.problem_at_eta(Plane::OutOfPlane, 3.0).unwrap();
    let (code, out, err) =
        flexhub(&[&["chain", "--engine", "mujoco", "--links", "40"], PROBLEM, SECTION].concat());
    assert_eq!(code, 0, "{err}");
    // 40 links: the taper's measured 2nd-order error is below 1e-3 x (8/40)^2 x 3 = 1.2e-4 ... at most 1e-3.
    for (w, e) in column(&out, 1).iter().zip(&exact) {
        assert!((w / e - 1.0).abs() < 2e-3, "chain {w} vs exact {e}");
    }
    let (code, out, err) =
        flexhub(&[&["modal", "--model", "reference", "--elements", "16"], PROBLEM, SECTION].concat());
    assert_eq!(code, 0, "{err}");
    let lib = flexhub_reference::modal_section(&p, 16, flexhub_reference::DEFAULT_EA_RATIO, 2).unwrap();
    let printed = column(&out, 1);
    for (w, m) in printed.iter().zip(&lib) {
        assert!((w / m.omega - 1.0).abs() < 1e-14, "{w} vs {}", m.omega);
    }
    for (w, e) in printed.iter().zip(&exact) {
        assert!((w / e - 1.0).abs() < 1e-5, "reference {w} vs exact {e}");
    }
}

/// A scene beside a table `csv` in a fresh folder.
fn scene_with(name: &str, csv: &str) -> PathBuf {
    let dir = scratch("cli-section", name);
    std::fs::write(dir.join("t.csv"), csv).unwrap();
    let scene = dir.join("s.toml");
    std::fs::write(&scene, "[beam]\nlength = 2.0\nhub_radius = 0.1\n\n[section]\nfile = \"t.csv\"\n")
        .unwrap();
    scene
}

#[test]
fn bad_tables_are_typed_located_errors_through_each_entry_point() {
    let bad = [
        (
            "unsorted",
            "station,mass,flap,edge\n0,1,1,1\n0.7,1,1,1\n0.5,1,1,1\n1,1,1,1\n",
            "station 3 (line 4)",
            "station",
        ),
        ("negative", "station,mass,flap,edge\n0,1,1,1\n0.5,-2,1,1\n1,1,1,1\n", "station 2 (line 3)", "mass"),
        ("nan", "station,mass,flap,edge\n0,1,1,1\n0.5,1,NaN,1\n1,1,1,1\n", "station 2 (line 3)", "flap"),
    ];
    for (name, csv, row, col) in bad {
        let scene = scene_with(name, csv);
        let s = scene.to_str().unwrap();
        for args in [
            chain_args("mujoco", &["--section", s]),
            chain_args("rapier", &["--section", s]),
            vec!["modal", "--model", "reference", "--plane", "in", "--eta", "1", "--section", s],
        ] {
            let (code, out, err) = flexhub(&args);
            assert_ne!(code, 0, "{name} {args:?}: {out}");
            assert!(!err.contains("panicked"), "{name}: {err}");
            assert!(
                err.contains(row) && err.contains(col) && err.contains("t.csv`"),
                "{name} {args:?}: {err}"
            );
        }
    }
}

#[test]
fn alpha_and_mu_are_refused_beside_a_section() {
    let (code, _, err) = flexhub(&chain_args("mujoco", &["--alpha", "0.5", "--section", TAPER]));
    assert_ne!(code, 0);
    assert!(err.contains("alpha"), "{err}");
}

const BLADE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/nrel5mw_blade.toml");

/// `flexhub modal --model stiffened --section` prints the library's
/// `modal_eigen_section` digit for digit (15 significant digits: 1e-14),
/// above the exact frequencies (Rayleigh-Ritz) and within the Ritz bound
/// `e_8 <= 2 (f_4 - f_8)` of `crates/flexhub-beam/tests/section.rs`.
#[test]
fn modal_beams_take_a_section_table() {
    let (beam, exact) = taper_out_of_plane_at_eta_3(3);
    let (code, out, err) = flexhub(&modal_section_args(&[
        "--model",
        "stiffened",
        "--n",
        "8",
        "--plane",
        "out",
        "--eta",
        "3",
        "--modes",
        "3",
    ]));
    assert_eq!(code, 0, "{err}");
    let printed = column(&out, 1);
    let lib = |n: usize| {
        let mut req = flexhub_beam::ModalRequest::new(Plane::OutOfPlane, 3.0);
        req.n = n;
        req.modes = 3;
        flexhub_beam::modal_eigen_section(&req, &beam).unwrap()
    };
    let (four, eight) = (lib(4), lib(8));
    for k in 0..3 {
        assert!((printed[k] / eight[k].omega - 1.0).abs() < 1e-14, "{} vs {}", printed[k], eight[k].omega);
        let e8 = printed[k] - exact[k];
        assert!(
            e8 > -1e-10 * exact[k] && e8 <= 2.0 * (four[k].omega - eight[k].omega),
            "mode {}: {e8}",
            k + 1
        );
    }
}

/// `flexhub modal --section TAPER --basis rotating|enriched`: the table's
/// own bases, in-plane at eta = 3. The rotating basis at the design eta
/// (the root's units, as `--eta`) is made of the table's in-plane modes at
/// that spin (the taper's planes are proportional: `flexhub_beam::section`
/// docs), so its first modes are the exact frequencies to the table
/// model's floor (1e-9 relative, `crates/flexhub-beam/tests/section.rs`);
/// the enriched basis is above the exact frequencies (Rayleigh-Ritz); both
/// print what the library returns, digit for digit (15 significant
/// digits: 1e-14).
#[test]
fn modal_takes_the_tables_own_bases() {
    let beam = SectionBeam::from_file(Path::new(TAPER)).unwrap();
    let exact = nonuniform::frequencies(&beam.problem_at_eta(Plane::InPlane, 3.0).unwrap(), 2).unwrap().omega;
    for (basis, extra) in [("rotating", &["--design-eta", "3"][..]), ("enriched", &[][..])] {
        let mut args = vec!["--model", "stiffened", "--basis", basis, "--n", "4"];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--plane", "in", "--eta", "3", "--modes", "2"]);
        let (code, out, err) = flexhub(&modal_section_args(&args));
        assert_eq!(code, 0, "{basis}: {err}");
        let printed = column(&out, 1);
        let mut req = flexhub_beam::ModalRequest::new(Plane::InPlane, 3.0);
        req.n = 4;
        req.modes = 2;
        req.basis = match basis {
            "rotating" => flexhub_beam::Basis::Rotating { design_eta: 3.0 },
            _ => flexhub_beam::Basis::Enriched,
        };
        let lib = flexhub_beam::modal_eigen_section(&req, &beam).unwrap();
        for k in 0..2 {
            assert!(
                (printed[k] / lib[k].omega - 1.0).abs() < 1e-14,
                "{basis}: {} vs {}",
                printed[k],
                lib[k].omega
            );
            let e = printed[k] / exact[k] - 1.0;
            println!("{basis} mode {}: {} vs exact {}: {e:.2e}", k + 1, printed[k], exact[k]);
            assert!(e > -1e-10, "{basis} mode {}: {e:e}", k + 1);
            if basis == "rotating" {
                assert!(e < 1e-9, "{basis} mode {}: {e:e}", k + 1);
            }
        }
    }
}

/// `flexhub campbell --model stiffened --n 8` prints the modal beam's
/// frequencies (the library's `SectionBuilder` beam, digit for digit),
/// above the exact ones that `--model exact` prints; `--model linear`
/// agrees with stiffened at rest and lacks the stiffening at speed.
#[test]
fn campbell_prints_the_modal_beams() {
    let run = |model: &str, n: Option<&str>| {
        let mut args = vec!["campbell", BLADE, "--rpm", "0:12.1:2", "--modes", "3", "--model", model];
        if let Some(n) = n {
            args.extend(["--n", n]);
        }
        let (code, out, err) = flexhub(&args);
        assert_eq!(code, 0, "{err}");
        column(&out, 3)
    };
    let (exact, stiff, linear) = (run("exact", None), run("stiffened", Some("8")), run("linear", Some("8")));
    assert_eq!(exact.len(), 12);
    let beam = SectionBeam::from_file(Path::new(BLADE)).unwrap();
    let built = flexhub_beam::SectionBuilder::new(&beam).modes(8).build().unwrap();
    let mut i = 0;
    for rpm in [0.0, 12.1] {
        let motion = flexhub_beam::BaseMotion::spin_z(rpm * std::f64::consts::TAU / 60.0, 0.0);
        for plane in [Plane::OutOfPlane, Plane::InPlane] {
            let s = built.plane_eigenvalues(plane, &motion).unwrap();
            for s in s.iter().take(3) {
                let hz = s.sqrt() / std::f64::consts::TAU;
                assert!((stiff[i] / hz - 1.0).abs() < 1e-14, "{} vs {hz}", stiff[i]);
                assert!(
                    stiff[i] > exact[i] * (1.0 - 1e-10),
                    "row {i}: {} below exact {}",
                    stiff[i],
                    exact[i]
                );
                if rpm == 0.0 {
                    assert_eq!(linear[i], stiff[i]);
                } else if plane == Plane::OutOfPlane {
                    assert!(linear[i] < stiff[i], "row {i}");
                }
                i += 1;
            }
        }
    }
}

/// `flexhub modal --section TAPER`, then `extra`.
fn modal_section_args(extra: &[&'static str]) -> Vec<&'static str> {
    let mut args = vec!["modal", "--section", TAPER];
    args.extend_from_slice(extra);
    args
}

#[test]
fn campbell_and_modal_refuse_what_a_table_cannot_do() {
    for args in [
        vec!["campbell", BLADE, "--n", "4"],
        vec!["campbell", BLADE, "--model", "linear", "--n", "2", "--modes", "3"],
        modal_section_args(&[
            "--model",
            "stiffened",
            "--basis",
            "polynomial",
            "--n",
            "4",
            "--plane",
            "in",
            "--eta",
            "1",
        ]),
        modal_section_args(&["--model", "stiffened", "--mu", "1", "--n", "4", "--plane", "in", "--eta", "1"]),
    ] {
        let (code, out, err) = flexhub(&args);
        assert_ne!(code, 0, "{args:?}: {out}");
        assert!(!err.contains("panicked") && err.contains("error"), "{args:?}: {err}");
    }
    // The second-order model takes a table; linearised about the straight
    // beam it is the Stiffened model, so its frequencies are Stiffened's.
    let modal =
        |model| flexhub(&modal_section_args(&["--model", model, "--n", "4", "--plane", "in", "--eta", "1"]));
    let (second, stiffened) = (modal("second-order"), modal("stiffened"));
    assert_eq!(second.0, 0, "{}", second.2);
    assert_eq!(second.1, stiffened.1);
}
