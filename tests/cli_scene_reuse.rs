//! One scene file serves every command that reads its beam, and a bad one
//! is refused with its file, line and field (found by a new user: the
//! section commands refused the advisor's tables, `campbell` refused a
//! uniform beam, errors printed "line 0" and 0-based rows without a file
//! name, and a one-speed Campbell diagram drew nothing and wrote an empty
//! crossings file).

mod cli_support;

use cli_support::{ok, scratch};

const SUITE: &str = "scene-reuse";

/// Refused with a one-line error.
fn refused(args: &[&str]) -> String {
    let err = cli_support::refused(args);
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    err
}

#[test]
fn a_uniform_beam_scene_gives_the_uniform_cantilevers_frequencies() {
    // models/kane.toml: l = 10 m, rhoA = 1.2 kg/m, EI = EI_out = 14000 N m^2,
    // no hub, no tip mass: at rest omega_k = lambda_k^2 sqrt(EI / (rhoA l^4))
    // with the clamped-free roots lambda_1 = 1.875104068711961 and
    // lambda_2 = 4.694091132974175 of cos(l) cosh(l) = -1, both planes.
    let out = ok(&["campbell", "models/kane.toml", "--rpm", "0:0:1", "--modes", "2"]);
    let scale = (14000.0_f64 / (1.2 * 1e4)).sqrt() / std::f64::consts::TAU;
    let rows: Vec<Vec<&str>> = out.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4, "{out}");
    for r in &rows {
        let root: f64 = if r[2] == "1" { 3.516_015_268_500_15 } else { 22.034_491_564_666_77 };
        let hz: f64 = r[3].parse().unwrap();
        // The exact solver's accuracy is 1e-12 relative (flexhub-exact).
        assert!((hz / (root * scale) - 1.0).abs() < 1e-12, "{r:?}");
    }
}

#[test]
fn the_advisors_table_scene_runs_in_every_section_command() {
    // models/advise_tapered_blade.toml also has [spinup] and [accuracy].
    let scene = "models/advise_tapered_blade.toml";
    ok(&["campbell", scene, "--rpm", "0:30:2", "--modes", "2"]);
    ok(&["exact", "--section", scene, "--plane", "in", "--eta", "2"]);
    ok(&["modal", "--section", scene, "--plane", "in", "--eta", "2", "--n", "4", "--model", "stiffened"]);
    // The spin-up runs on the table's modal beam (U6, issue 14, L1: it was
    // refused); the chains, the hooked driver and the reference take a
    // uniform `[beam]` and say so.
    let out = ok(&["spinup", "--model", "stiffened", "--scene", scene, "--dt", "0.01"]);
    assert_eq!(out.lines().count(), 1 + 2001, "t = 0, 0.01, ..., 20");
    for model in ["mujoco", "rapier-chain", "rapier-hook", "reference"] {
        let err = refused(&["spinup", "--model", model, "--scene", scene]);
        assert!(
            err.contains("--model linear, stiffened or second-order") && err.contains("uniform `[beam]`"),
            "{err}"
        );
    }
    let err = refused(&["spinup", "--model", "second-order", "--scene", scene, "--ea-ratio", "1e4"]);
    assert!(err.contains("inextensible"), "{err}");
}

/// A uniform beam written as a section table (two equal stations) spins
/// up as the uniform scene does. The table's modal beam has the uniform
/// beam's frequencies to 1e-9 relative when spinning (flexhub-beam's
/// `tests/section.rs`), so a response drifts apart by at most that times
/// `1 + omega t` of its size: with the fourth in-plane mode at about
/// 130 rad/s over the 20 s, 2.6e-6 of the largest tip deflection; asserted
/// 3e-6, in the Stiffened and the second-order model (Linear diverges here).
#[test]
fn a_uniform_table_spins_up_as_the_uniform_beam() {
    let dir = scratch(SUITE, "uniform-spinup");
    let table = dir.join("kane_table.toml");
    std::fs::write(
        &table,
        "[beam]\nlength = 10.0\nhub_radius = 0.0\ntip_mass = 0.0\n\n[section]\nstation = [0.0, 1.0]\n\
         mass = [1.2, 1.2]\nflap = [14000.0, 14000.0]\nedge = [14000.0, 14000.0]\n\n\
         [spinup]\nomega_s = 6.0\nt_s = 15.0\nt_end = 20.0\n",
    )
    .unwrap();
    let rows = |out: String| -> Vec<Vec<f64>> {
        out.lines().skip(1).map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect()
    };
    for model in ["stiffened", "second-order"] {
        let args = |scene: &str| {
            ["spinup", "--model", model, "--scene", scene, "--dt", "0.01", "--t-end", "20"].map(String::from)
        };
        let a = rows(ok(&args("models/kane.toml").each_ref().map(String::as_str)));
        let b = rows(ok(&args(table.to_str().unwrap()).each_ref().map(String::as_str)));
        assert_eq!(a.len(), b.len());
        let size = a.iter().flat_map(|r| [r[1].abs(), r[3].abs()]).fold(0.0, f64::max);
        let worst =
            a.iter().zip(&b).flat_map(|(x, y)| (1..4).map(move |c| (x[c] - y[c]).abs())).fold(0.0, f64::max);
        println!("{model}: largest tip {size:.4e} m, largest difference {worst:.2e} m");
        assert!(worst <= 3e-6 * size, "{model}: {worst:e} > 3e-6 x {size:e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_scenes_name_the_file_the_line_and_the_station() {
    let dir = scratch(SUITE, "bad");
    let table = "[beam]\nlength = 2.0\nhub_radius = 0.5\n[section]\n";
    let inline =
        format!("{table}station = [0.0, 1.0]\nmass = [2.0, -1.0]\nflap = [8.0, 1.0]\nedge = [8.0, 1.0]\n");
    std::fs::write(dir.join("inline.toml"), inline).unwrap();
    std::fs::write(dir.join("t.csv"), "# c\nstation,mass,flap,edge\n0,1,1,1\n1,0,1,1\n").unwrap();
    std::fs::write(dir.join("file.toml"), format!("{table}file = \"t.csv\"\n")).unwrap();
    std::fs::write(dir.join("typo.toml"), format!("{table}file = \"t.csv\"\n\n[spinpu]\nomega_s = 1.0\n"))
        .unwrap();
    std::fs::write(dir.join("parse.toml"), "[beam]\nlength = 2.0\nhub_radius = [\n").unwrap();
    let run = |f: &str| refused(&["campbell", dir.join(f).to_str().unwrap(), "--rpm", "0:1:2"]);
    let (inline, file, typo, parse) =
        (run("inline.toml"), run("file.toml"), run("typo.toml"), run("parse.toml"));
    let advise = refused(&["advise", dir.join("inline.toml").to_str().unwrap(), "--quantity", "frequency"]);
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        inline.contains("inline.toml`: invalid section table, station 2 (line 6), column `mass` = -1"),
        "{inline}"
    );
    assert!(
        file.contains("file.toml` (line 5): `")
            && file.contains("t.csv`: invalid section table, station 2 (line 4)"),
        "{file}"
    );
    assert!(typo.contains("typo.toml`: cannot read the scene (line 7)") && typo.contains("spinpu"), "{typo}");
    assert!(parse.contains("parse.toml`: scene error at line 4, column 1 (field `beam`)"), "{parse}");
    assert!(
        advise.contains("inline.toml`: scene error at line 6") && advise.contains("station 2"),
        "{advise}"
    );
    for e in [&inline, &file, &typo, &parse, &advise] {
        assert!(!e.contains("line 0") && !e.contains("row "), "{e}");
    }
}

#[test]
fn a_one_speed_campbell_diagram_draws_its_points_and_writes_the_crossings_header() {
    let dir = scratch(SUITE, "one");
    let (svg, csv) = (dir.join("one.svg"), dir.join("one.csv"));
    ok(&[
        "campbell",
        "models/nrel5mw_blade.toml",
        "--rpm",
        "12.1:12.1:1",
        "--svg",
        svg.to_str().unwrap(),
        "--crossings",
        csv.to_str().unwrap(),
    ]);
    let (svg, csv) = (std::fs::read_to_string(&svg).unwrap(), std::fs::read_to_string(&csv).unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(csv, "plane,mode,harmonic,rpm,freq_hz\n");
    // Six curves (3 modes x 2 planes), one marker each.
    assert_eq!(svg.matches("<circle").count(), 6, "markers");
    // The speed axis runs from 0 to twice the speed (ticks 0, 5, ..., 20),
    // not ten ticks all reading "12.1".
    let flat = svg.replace('\n', "");
    assert!(flat.contains(">20</text>") && !flat.contains(">12.1</text>"), "speed axis");
}

/// Options of another model than the one asked for are refused by name,
/// never silently ignored (a new user's `--model stiffened --links 4`
/// ran the modal beam and dropped the links); so are a spin-up step above
/// the 0.01 s row interval (it was silently made 0.01 s) and a modal
/// `--eta` past the range the models are checked in.
#[test]
fn options_of_another_model_are_refused_not_ignored() {
    for (args, option) in [
        (&["spinup", "--model", "stiffened", "--links", "4"][..], "`links`"),
        (&["spinup", "--model", "stiffened", "--elements", "4"][..], "`elements`"),
        (&["spinup", "--model", "reference", "--modes", "8"][..], "`modes`"),
        (&["spinup", "--model", "mujoco", "--modes", "8"][..], "`modes`"),
        (&["spinup", "--model", "stiffened", "--dt", "0.5"][..], "`dt`"),
        (&["modal", "--model", "stiffened", "--plane", "in", "--eta", "1e5", "--n", "2"][..], "`eta`"),
    ] {
        let err = refused(args);
        assert!(err.contains(option), "{args:?}: {err}");
    }
    ok(&["spinup", "--model", "stiffened", "--modes", "2", "--t-end", "0.02"]);
    ok(&["spinup", "--model", "rapier-chain", "--links", "4", "--t-end", "0.02"]);
}
