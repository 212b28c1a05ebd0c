//! Invariant: `flexhub exact --section SCENE` prints the exact
//! non-uniform frequencies of the scene's section table
//! (`flexhub_exact::nonuniform::frequencies` of its problem at `--eta`, in
//! the root's units), digit for digit at the printed 15 significant
//! digits, at one eta and over a sweep; a uniform table prints the
//! uniform beam's (`flexhub exact` without a table) to the section
//! solver's accuracy; `--alpha` / `--mu` beside a table are refused.

mod cli_support;

use cli_support::{column, flexhub, scratch};
use flexhub_exact::{nonuniform, Plane, SectionBeam};

const BLADE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/nrel5mw_blade.toml");

#[test]
fn exact_takes_a_section_table() {
    let (code, out, err) =
        flexhub(&["exact", "--section", BLADE, "--plane", "out", "--eta", "2", "--modes", "3"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().next(), Some("mode,omega"));
    let blade = SectionBeam::from_file(std::path::Path::new(BLADE)).expect("blade");
    let lib = nonuniform::frequencies(&blade.problem_at_eta(Plane::OutOfPlane, 2.0).expect("problem"), 3)
        .expect("library")
        .omega;
    let printed = column(&out, 1);
    assert_eq!(printed.len(), 3);
    for (p, w) in printed.iter().zip(&lib) {
        assert!((p / w - 1.0).abs() < 1e-14, "{p} vs {w}");
    }
    // A sweep prints the same values at its points.
    let (code, sweep, err) =
        flexhub(&["exact", "--section", BLADE, "--plane", "out", "--eta-range", "0:2:2", "--modes", "3"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(sweep.lines().next(), Some("eta,mode,omega"));
    let at_two: Vec<f64> =
        sweep.lines().skip(4).map(|l| l.split(',').nth(2).unwrap().parse().unwrap()).collect();
    assert_eq!(at_two, printed);
    // Hub radius and tip mass come from the scene.
    let (code, _, err) =
        flexhub(&["exact", "--section", BLADE, "--plane", "in", "--eta", "1", "--mu", "0.5"]);
    assert_ne!(code, 0);
    assert!(err.contains("mu") && err.contains("section"), "{err}");
}

/// A uniform table (two stations, equal values) is the uniform beam: the
/// section solver's answer is within its validated 1e-12 of the Frobenius
/// solver's (`flexhub-exact/tests`, "uniform-as-table").
#[test]
fn a_uniform_table_prints_the_uniform_frequencies() {
    let dir = scratch("exact-section", "uniform");
    let scene = dir.join("uniform.toml");
    let text = "[beam]\nlength = 1.0\nhub_radius = 0.5\ntip_mass = 0.0\n\n[section]\n\
                station = [0.0, 1.0]\nmass = [1.0, 1.0]\nflap = [1.0, 1.0]\nedge = [1.0, 1.0]\n";
    std::fs::write(&scene, text).expect("scene");
    let (code, table, err) =
        flexhub(&["exact", "--section", scene.to_str().unwrap(), "--plane", "in", "--eta", "10"]);
    assert_eq!(code, 0, "{err}");
    let (code, uniform, err) = flexhub(&["exact", "--plane", "in", "--eta", "10", "--alpha", "0.5"]);
    assert_eq!(code, 0, "{err}");
    for (t, u) in column(&table, 1).iter().zip(column(&uniform, 1)) {
        assert!((t / u - 1.0).abs() < 1e-12, "{t} vs {u}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A section table's CSV (or an ElastoDyn blade file) given where the
/// section scene goes is named as such, with what a scene is (U6, issue
/// 14, L4: it said only "scene error at line 1, column 8: expected `.`,
/// `=`").
#[test]
fn a_csv_in_the_scenes_place_is_named_with_what_is_expected() {
    let csv = concat!(env!("CARGO_MANIFEST_DIR"), "/models/nrel5mw_blade.csv");
    let err = cli_support::refused(&["exact", "--section", csv, "--plane", "out", "--eta", "2"]);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("nrel5mw_blade.csv`: scene error at line "), "{err}");
    assert!(err.contains("this is a CSV table (a section table's columns), not a TOML scene"), "{err}");
    assert!(err.contains("`[section]`, which names such a file as `file = \"NAME\"`"), "{err}");
}
