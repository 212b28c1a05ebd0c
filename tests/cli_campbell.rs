//! `flexhub campbell` prints the exact flap and edge frequencies of a beam
//! with a section table at each rotor speed; for the NREL 5 MW blade at 0
//! and 12.1 rpm they are the eigenvalues of its variational form, checked
//! against the independent h-p finite-element reference of
//! `crates/flexhub-exact/tests/support` (stations as breakpoints, degree
//! raised until the eigenvalues change by less than 1e-12 between levels).
//! The tolerance comes from that measured convergence: 100 times the last
//! change (at least 1e-13, the reference's rounding floor), well inside the
//! crate's 1e-10 target; the CLI prints 15 significant digits.

#[path = "../crates/flexhub-exact/tests/support/mod.rs"]
mod support;

mod cli_support;

use cli_support::{flexhub, scratch};
use flexhub_exact::{Plane, SectionBeam};
use support::tapered::{section_adaptive, Tapered};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/nrel5mw_blade.toml");

#[test]
fn the_nrel_blade_at_0_and_12_1_rpm_matches_the_independent_reference() {
    let (code, out, err) = flexhub(&["campbell", SCENE, "--rpm", "0:12.1:2", "--modes", "3"]);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "rpm,plane,mode,freq_hz");
    assert_eq!(lines.len(), 1 + 2 * 2 * 3);
    let blade = SectionBeam::from_file(SCENE.as_ref()).expect("reads");
    let (l, alpha) = (blade.length(), blade.hub_radius() / blade.length());
    for line in &lines[1..] {
        let f: Vec<&str> = line.split(',').collect();
        let (rpm, mode): (f64, usize) = (f[0].parse().unwrap(), f[2].parse().unwrap());
        let plane = match f[1] {
            "flap" => Plane::OutOfPlane,
            "edge" => Plane::InPlane,
            other => panic!("plane {other}"),
        };
        let hz: f64 = f[3].parse().unwrap();
        // The reference, from the table itself (root-scaled groups).
        let s = blade.section();
        let (m0, e0) = (s.mass()[0], s.stiffness(plane)[0]);
        let scale = (e0 / (m0 * l.powi(4))).sqrt();
        let eta = rpm * std::f64::consts::TAU / 60.0 / scale;
        let reference = section_adaptive(&Tapered::new(s, plane, eta, alpha, 0.0), plane, 3, 1e-12, 40, 1);
        assert!(reference.converged, "reference not converged: {:e}", reference.last_change);
        let expected = reference.solution.lambda[mode - 1].sqrt() * scale / std::f64::consts::TAU;
        let tol = 100.0 * reference.last_change.max(1e-13);
        let rel = ((hz - expected) / expected).abs();
        assert!(rel <= tol, "{line}: {hz} vs reference {expected} ({rel:e} > {tol:e})");
    }
}

#[test]
fn the_nrel_blade_is_near_the_published_flap_frequency() {
    // Sanity only, with its own tolerance: the OC3 code comparison of the
    // NREL 5 MW turbine (Jonkman et al. 2010, figure 6; median over the
    // participating codes as tabulated in the Ashes documentation of OC3
    // phase I, load case 1.2) gives 0.6955 Hz for the first blade
    // collective flap mode, a full-system mode (hub, drivetrain and tower
    // included, ElastoDyn's 4.5 % blade mass factor applied), so 10 % is allowed.
    let (code, out, err) = flexhub(&["campbell", SCENE, "--rpm", "0:0:1", "--modes", "1"]);
    assert_eq!(code, 0, "{err}");
    let flap: f64 = out.lines().nth(1).unwrap().split(',').nth(3).unwrap().parse().unwrap();
    assert!((flap / 0.6955 - 1.0).abs() < 0.1, "flap {flap}");
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    for args in [
        vec!["campbell", "no/such/scene.toml"],
        vec!["campbell", SCENE, "--rpm", "0:12:0"],
        vec!["campbell", SCENE, "--rpm", "-5:5:3"],
        vec!["campbell", SCENE, "--modes", "0"],
        vec!["campbell", SCENE, "--modes", "11"],
        vec!["campbell", SCENE, "--rpm", "20:0:3"],
    ] {
        let (code, out, err) = flexhub(&args);
        assert_eq!(code, 2, "{args:?}: {out}{err}");
        assert!(out.is_empty(), "{args:?} printed {out}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    }
    // A descending range is named as typed (U3's L5).
    let (_, _, err) = flexhub(&["campbell", SCENE, "--rpm", "20:0:3"]);
    assert!(err.contains("`20:0:3`") && err.contains("ascend"), "{err}");
}

/// The NREL blade's planes differ (its flap-to-edge ratio varies), so an
/// n-mode basis holds n/2 modes of each: asking for more is said on stderr
/// (a new user, U3 M5: mode 3 at n = 4 was 17 % high without a word), and
/// the held modes are the exact ones at rest to the table model's floor
/// (1e-9: the static basis is the table's modes at rest).
/// The tapered link's planes are proportional: its static basis serves both.
#[test]
fn modes_beyond_what_the_basis_holds_per_plane_are_warned_about() {
    let (code, out, err) = flexhub(&[
        "campbell",
        SCENE,
        "--rpm",
        "0:12.1:2",
        "--model",
        "stiffened",
        "--n",
        "4",
        "--modes",
        "3",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("hold the first 2 flap and 2 edge modes") && err.contains("use --n 6"), "{err}");
    assert_eq!(out.lines().count(), 1 + 2 * 2 * 3);
    let (_, exact, _) = flexhub(&["campbell", SCENE, "--rpm", "0:0:1", "--modes", "2"]);
    let (code, held, err) =
        flexhub(&["campbell", SCENE, "--rpm", "0:0:1", "--model", "stiffened", "--n", "4", "--modes", "2"]);
    assert_eq!((code, err.as_str()), (0, ""));
    for (a, b) in exact.lines().skip(1).zip(held.lines().skip(1)) {
        let hz = |l: &str| l.rsplit(',').next().unwrap().parse::<f64>().unwrap();
        assert!((hz(b) / hz(a) - 1.0).abs() < 1e-9, "{a} vs {b}");
    }
    let link = concat!(env!("CARGO_MANIFEST_DIR"), "/models/tapered_link.toml");
    let (code, _, err) =
        flexhub(&["campbell", link, "--rpm", "0:300:2", "--model", "stiffened", "--n", "4", "--modes", "3"]);
    assert_eq!((code, err.as_str()), (0, ""));
}

/// Past its first edge frequency (about 2700 rpm on the tapered link) the
/// Linear model has no in-plane frequency: refused in the CLI's words.
#[test]
fn the_linear_models_divergence_is_refused_in_the_clis_words() {
    let link = concat!(env!("CARGO_MANIFEST_DIR"), "/models/tapered_link.toml");
    let (code, out, err) = flexhub(&["campbell", link, "--rpm", "0:6000:2", "--model", "linear", "--n", "4"]);
    assert_eq!(code, 2, "{out}");
    assert!(err.contains("use --model stiffened") && !err.contains("allow_divergence"), "{err}");
}

/// The crossings file of `--crossings`: (plane, mode, harmonic, rpm, Hz).
fn crossings_of(args: &[&str], file: &std::path::Path) -> Vec<(String, usize, usize, f64, f64)> {
    let (code, _, err) = flexhub(args);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(file).expect("crossings written");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("plane,mode,harmonic,rpm,freq_hz"));
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (
                f[0].to_string(),
                f[1].parse().unwrap(),
                f[2].parse().unwrap(),
                f[3].parse().unwrap(),
                f[4].parse().unwrap(),
            )
        })
        .collect()
}

#[test]
fn crossings_are_roots_of_the_exact_frequency_minus_the_harmonic_and_none_is_missed() {
    // The diagram of the report: 0-20 rpm, modes 1-3 per plane, 21 speeds.
    let dir = scratch("campbell", "svg");
    let (svg, csv) = (dir.join("c.svg"), dir.join("c.csv"));
    let args = [
        "campbell",
        SCENE,
        "--rpm",
        "0:20:21",
        "--svg",
        svg.to_str().unwrap(),
        "--crossings",
        csv.to_str().unwrap(),
    ];
    let found = crossings_of(&args, &csv);
    let blade = SectionBeam::from_file(SCENE.as_ref()).expect("reads");
    // Each crossing is a root: the exact frequency at that speed is the
    // harmonic, to the 1e-9 rpm tolerance times the slope (< 1 Hz/rpm).
    for (plane, mode, n, rpm, hz) in &found {
        let p = if plane == "flap" { Plane::OutOfPlane } else { Plane::InPlane };
        let f = blade.frequencies_hz(p, rpm * std::f64::consts::TAU / 60.0, *mode).unwrap()[mode - 1];
        assert!((f - hz).abs() < 1e-8, "{plane} {mode} x {n}P at {rpm}: f = {f}, line {hz}");
        assert!((hz - *n as f64 * rpm / 60.0).abs() < 1e-12);
    }
    // None is missed: a 201-speed scan finds the same (mode, harmonic)
    // sign changes (the frequencies vary smoothly; no tangency in range).
    let mut scanned = Vec::new();
    for (p, name) in [(Plane::OutOfPlane, "flap"), (Plane::InPlane, "edge")] {
        let speeds: Vec<f64> = (0..=200).map(|i| f64::from(i) * 0.1).collect();
        let f: Vec<Vec<f64>> = speeds
            .iter()
            .map(|r| blade.frequencies_hz(p, r * std::f64::consts::TAU / 60.0, 3).unwrap())
            .collect();
        for mode in 1..=3 {
            for n in 1..=6 {
                let g: Vec<f64> =
                    speeds.iter().zip(&f).map(|(r, f)| f[mode - 1] - n as f64 * r / 60.0).collect();
                for i in 1..g.len() {
                    if g[i - 1].signum() != g[i].signum() {
                        scanned.push((name.to_string(), mode, n));
                    }
                }
            }
        }
    }
    let listed: Vec<(String, usize, usize)> =
        found.iter().map(|(p, m, n, _, _)| (p.clone(), *m, *n)).collect();
    assert_eq!(listed, scanned);
    assert!(!found.is_empty(), "the blade's first flap mode crosses 3P below 20 rpm");
    // The SVG holds the diagram, the harmonic labels and the crossing table.
    let picture = std::fs::read_to_string(&svg).expect("svg written");
    for label in ["1P", "6P", "flap 1", "edge 3", "Crossings:"] {
        assert!(picture.contains(label), "svg lacks {label}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A linear taper sampled at 20001 stations is the same section as its
/// 2-station table: `campbell` prints the same Hz, to twice the exact
/// solver's 1e-10 target plus the 15 printed digits (U3's H1: from 11452
/// stations every spinning flap mode 1 was exactly 1P and edge mode 1 was 0 Hz,
/// exit code 0).
#[test]
fn twenty_thousand_stations_print_the_two_station_frequencies() {
    let dir = scratch("campbell", "many");
    let scene = |n: usize| {
        let mut csv = String::from("station,mass,flap,edge\n");
        for i in 0..n {
            let x = i as f64 / (n - 1) as f64;
            csv += &format!("{x},{},{},{}\n", 500.0 - 300.0 * x, 9e9 - 7e9 * x, 9.2e9 - 6e9 * x);
        }
        std::fs::write(dir.join(format!("lin{n}.csv")), csv).unwrap();
        let path = dir.join(format!("lin{n}.toml"));
        let toml = format!(
            "[beam]\nlength = 40.0\nhub_radius = 1.2\ntip_mass = 0.0\n\n[section]\nfile = \"lin{n}.csv\"\n"
        );
        std::fs::write(&path, toml).unwrap();
        path
    };
    let hz = |path: &std::path::Path| -> Vec<f64> {
        let (code, out, err) =
            flexhub(&["campbell", path.to_str().unwrap(), "--rpm", "0:20:3", "--modes", "2"]);
        assert_eq!(code, 0, "{err}");
        out.lines().skip(1).map(|l| l.split(',').nth(3).unwrap().parse().unwrap()).collect()
    };
    let (two, many) = (hz(&scene(2)), hz(&scene(20_001)));
    assert_eq!(two.len(), 3 * 2 * 2);
    for (a, b) in two.iter().zip(&many) {
        assert!(((b - a) / a).abs() <= 2e-10 + 1e-14, "{b} vs {a}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
