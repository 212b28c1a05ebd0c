//! Invariant: the certified frequencies of a beam with a section table
//! (`flexhub_exact::nonuniform`) are the eigenvalues of its variational
//! form. Checked against
//!
//! * the uniform solver, for a uniform table (the same problem, solved by
//!   different equations: another state vector and determinant);
//! * an independent h-p finite-element reference (`tests/support/tapered.rs`,
//!   the stations as breakpoints, properties integrated exactly), converged
//!   by raising the degree until the eigenvalues change by `< 1e-12`
//!   between levels (nested spaces, exponential convergence: the change
//!   bounds the coarser level's error) with a rounding floor of ~1e-13,
//!   so a difference above the 1e-10 target is the crate's;
//! * a published table of a breadth-tapered cantilever, to its printed digits.

mod support;

use flexhub_exact::{frequencies, nonuniform, Plane, Problem, Section, SectionProblem};
use support::rel;
use support::tapered::{section_adaptive, Tapered};

/// Accuracy target of the issue.
const TARGET: f64 = 1e-10;
/// Convergence tolerance of the reference (change between degrees).
const REF_TOL: f64 = 1e-12;

fn nrel_blade() -> Section {
    Section::from_csv_str(include_str!("../../../models/nrel5mw_blade.csv")).expect("the shipped table reads")
}

fn linear_taper(root_to_tip: f64, stiffness_power: i32) -> Section {
    // Width ratio `root_to_tip`: mass ~ b, stiffness ~ b (breadth taper)
    // or b^3 sampled at 9 stations (depth taper: piecewise linear between).
    Section::sampled(9, |x| {
        let b = 1.0 - (1.0 - 1.0 / root_to_tip) * x;
        (b, b.powi(stiffness_power), 2.0 * b.powi(stiffness_power))
    })
    .expect("valid")
}

/// Issue 17's claim: a uniform table reproduces the uniform solver to
/// 1e-12, in both planes, up to eta = 1000. In-plane the frequency
/// `w = sqrt(s - eta^2)` amplifies the error of `s` by `s / (2 w^2)` (up to
/// 544 on this grid: eta 1000, mu 1, mode 1), so the claim needs `s` from
/// both solvers to within about 8 ulps there; the section sweep once
/// missed it (1.1e-12) by rounding its step positions cumulatively, which
/// changed the beam's length by ulps (the crate README, item 2 of session
/// 14). The tolerance is the claim itself, never widened.
#[test]
fn a_uniform_table_reproduces_the_uniform_solver() {
    let uniform = Section::uniform(1.0, 1.0, 1.0).expect("valid");
    let mut worst = (0.0_f64, String::new());
    for &eta in &[0.0, 1.0, 10.0, 50.0, 300.0, 1000.0] {
        for &(alpha, mu) in &[(0.0, 0.0), (1.0, 0.5), (10.0, 10.0), (0.0, 1.0)] {
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let a = frequencies(&Problem::new(plane, eta, alpha, mu).expect("valid"), 5).expect("solves");
                let p = SectionProblem::new(plane, eta, alpha, mu, &uniform).expect("valid");
                let b = nonuniform::frequencies(&p, 5).expect("solves");
                for k in 0..5 {
                    let d = rel(b.omega[k], a.omega[k]);
                    let case = format!("eta {eta} alpha {alpha} mu {mu} {plane:?} mode {}", k + 1);
                    assert!(d <= 1e-12, "{case}: {d:e} > 1e-12");
                    if d > worst.0 {
                        worst = (d, case);
                    }
                }
            }
        }
    }
    println!("uniform table vs uniform solver: worst {:e} ({})", worst.0, worst.1);
}

fn check_against_reference(
    section: &Section,
    eta: f64,
    alpha: f64,
    mu: f64,
    modes: usize,
    sub: usize,
) -> f64 {
    let mut worst = 0.0_f64;
    for plane in [Plane::OutOfPlane, Plane::InPlane] {
        let p = SectionProblem::new(plane, eta, alpha, mu, section).expect("valid");
        let exact = nonuniform::frequencies(&p, modes).expect("solves");
        let reference =
            section_adaptive(&Tapered::new(section, plane, eta, alpha, mu), plane, modes, REF_TOL, 40, sub);
        assert!(reference.converged, "reference not converged: {:e}", reference.last_change);
        for k in 0..modes {
            let d = rel(exact.omega[k], reference.solution.lambda[k].sqrt());
            assert!(
                d <= TARGET,
                "eta {eta} {plane:?} mode {}: {d:e} (p = {})",
                k + 1,
                reference.solution.mesh.p
            );
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn tapered_links_agree_with_the_independent_reference() {
    let mut worst = 0.0_f64;
    for (ratio, power) in [(2.0, 1), (3.0, 3)] {
        let section = linear_taper(ratio, power);
        for &(eta, alpha, mu) in &[(0.0, 0.0, 0.0), (5.0, 0.5, 0.2), (30.0, 1.0, 1.0)] {
            worst = worst.max(check_against_reference(&section, eta, alpha, mu, 5, 2));
        }
    }
    println!("tapered links vs h-p reference: worst {worst:e}");
}

#[test]
fn the_nrel_blade_agrees_with_the_independent_reference() {
    let blade = nrel_blade();
    let (length, hub) = (61.5_f64, 1.5);
    let mut worst = 0.0_f64;
    for rpm in [0.0, 12.1, 20.0] {
        // eta from the root values of each plane's stiffness.
        for plane in [Plane::OutOfPlane, Plane::InPlane] {
            let e0 = blade.stiffness(plane)[0];
            let eta = rpm * std::f64::consts::TAU / 60.0 * (blade.mass()[0] * length.powi(4) / e0).sqrt();
            let p = SectionProblem::new(plane, eta, hub / length, 0.0, &blade).expect("valid");
            let exact = nonuniform::frequencies(&p, 4).expect("solves");
            let tapered = Tapered::new(&blade, plane, eta, hub / length, 0.0);
            let reference = section_adaptive(&tapered, plane, 4, REF_TOL, 40, 1);
            assert!(reference.converged, "reference not converged: {:e}", reference.last_change);
            for k in 0..4 {
                let d = rel(exact.omega[k], reference.solution.lambda[k].sqrt());
                assert!(d <= TARGET, "{rpm} rpm {plane:?} mode {}: {d:e}", k + 1);
                worst = worst.max(d);
            }
        }
    }
    println!("NREL 5 MW blade vs h-p reference: worst {worst:e}");
}

#[test]
fn the_published_breadth_tapered_cantilever() {
    // Non-rotating cantilever of constant depth whose breadth falls
    // linearly, b(x) = b0 (1 - c x/l): rhoA and EI both linear. Table 1 of
    // "Flapwise bending vibration analysis of functionally graded rotating
    // double-tapered beams" (Int. J. Mech. Mater. Eng. 2015,
    // doi 10.1186/s40712-015-0040-0), row tau_h = 0, values of Ozdemir
    // Ozgumus & Kaya quoted there; six significant digits.
    let table: [(f64, [f64; 3]); 4] = [
        (0.2, [3.76286, 22.5018, 62.1525]),
        (0.4, [4.09698, 23.1186, 62.7763]),
        (0.6, [4.58531, 24.0211, 63.7515]),
        (0.8, [5.39759, 25.6558, 65.7470]),
    ];
    for (c, published) in table {
        let tip = 1.0 - c;
        let s = Section::new(vec![0.0, 1.0], vec![1.0, tip], vec![1.0, tip], vec![1.0, tip]).expect("valid");
        let p = SectionProblem::new(Plane::OutOfPlane, 0.0, 0.0, 0.0, &s).expect("valid");
        let omega = nonuniform::frequencies(&p, 3).expect("solves").omega;
        for k in 0..3 {
            // Half a unit in the last printed digit.
            let half_unit = 0.5 * 10f64.powi(published[k].log10().floor() as i32 - 5);
            assert!(
                (omega[k] - published[k]).abs() <= half_unit * (1.0 + 1e-9),
                "c = {c} mode {}: {} vs published {}",
                k + 1,
                omega[k],
                published[k]
            );
        }
    }
}

#[test]
fn counts_certify_the_roots() {
    // Between consecutive computed eigenvalues the count is exactly k.
    let blade = nrel_blade();
    let p = SectionProblem::new(Plane::InPlane, 0.5, 1.5 / 61.5, 0.0, &blade).expect("valid");
    let spectrum = nonuniform::frequencies(&p, 6).expect("solves");
    for k in 0..6 {
        let below = if k == 0 { 0.5 * spectrum.s[0] } else { 0.5 * (spectrum.s[k - 1] + spectrum.s[k]) };
        assert_eq!(nonuniform::compound::eigenvalue_count(&p, below), Some(k), "below mode {}", k + 1);
    }
}

#[test]
fn the_shipped_scenes_read() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    let blade = flexhub_exact::SectionBeam::from_file(&dir.join("nrel5mw_blade.toml")).expect("reads");
    assert_eq!((blade.length(), blade.hub_radius(), blade.section().stations().len()), (61.5, 1.5, 49));
    assert_eq!(blade.section(), &nrel_blade());
    let link = flexhub_exact::SectionBeam::from_file(&dir.join("tapered_link.toml")).expect("reads");
    assert_eq!(link.section().mass(), &[3.0, 2.1, 1.2]);
    let hz = link.frequencies_hz(Plane::InPlane, 3.0, 3).expect("solves");
    assert!(hz.windows(2).all(|w| w[0] < w[1]), "{hz:?}");
}

#[test]
fn bad_tables_are_typed_errors() {
    use flexhub_exact::ExactError;
    let bad = |r: Result<Section, ExactError>, column: &str| match r {
        Err(ExactError::InvalidSection { column: c, .. } | ExactError::SectionShape { column: c, .. }) => {
            assert_eq!(c, column);
        }
        other => panic!("expected a bad `{column}`, got {other:?}"),
    };
    let v = |x: &[f64]| x.to_vec();
    bad(Section::new(v(&[0.0]), v(&[1.0]), v(&[1.0]), v(&[1.0])), "station");
    bad(Section::new(v(&[0.0, 0.5]), v(&[1.0; 2]), v(&[1.0; 2]), v(&[1.0; 2])), "station");
    bad(Section::new(v(&[0.1, 1.0]), v(&[1.0; 2]), v(&[1.0; 2]), v(&[1.0; 2])), "station");
    bad(Section::new(v(&[0.0, 0.5, 0.5, 1.0]), v(&[1.0; 4]), v(&[1.0; 4]), v(&[1.0; 4])), "station");
    bad(Section::new(v(&[0.0, f64::NAN, 1.0]), v(&[1.0; 3]), v(&[1.0; 3]), v(&[1.0; 3])), "station");
    bad(Section::new(v(&[0.0, 1.0]), v(&[1.0, 0.0]), v(&[1.0; 2]), v(&[1.0; 2])), "mass");
    bad(Section::new(v(&[0.0, 1.0]), v(&[1.0; 2]), v(&[1.0, f64::INFINITY]), v(&[1.0; 2])), "flap");
    bad(Section::new(v(&[0.0, 1.0]), v(&[1.0; 2]), v(&[1.0; 2]), v(&[-1.0, 1.0])), "edge");
    bad(Section::new(v(&[0.0, 1.0]), v(&[1.0; 3]), v(&[1.0; 2]), v(&[1.0; 2])), "mass");
    let s = Section::uniform(1.0, 1.0, 1.0).expect("valid");
    assert!(matches!(
        flexhub_exact::SectionBeam::new(s.clone(), 0.0, 0.0, 0.0),
        Err(ExactError::InvalidParameter(p)) if p.name == "length"
    ));
    assert!(matches!(
        SectionProblem::new(Plane::InPlane, f64::NAN, 0.0, 0.0, &s),
        Err(ExactError::InvalidParameter(p)) if p.name == "eta"
    ));
    assert!(matches!(
        nonuniform::frequencies(&SectionProblem::new(Plane::InPlane, 1.0, 0.0, 0.0, &s).unwrap(), 0),
        Err(ExactError::InvalidMode { .. })
    ));
}

/// A linear taper sampled at 20001 stations is the same piecewise-linear
/// section as its 2-station table, so both give the same frequencies, each
/// within the 1e-10 target (U3's H1, session 14: from 11452 such stations
/// every spinning mode 1 came out as the pinned root `w = omega_in = 0`,
/// i.e. flap = 1P and edge = 0 Hz, with no error; the estimating model of so
/// many elements had lost its digits, the first bracket started at w = 0
/// and the polish's tolerance was infinite there).
#[test]
fn many_stations_equal_two() {
    let taper = |x: f64| (1.0 - 0.6 * x, 1.0 - 0.78 * x, 1.0 - 0.65 * x);
    let two = Section::sampled(2, taper).expect("valid");
    let many = Section::sampled(20_001, taper).expect("valid");
    for &eta in &[0.0, 0.5, 5.0, 50.0] {
        for &(alpha, mu) in &[(0.03, 0.0), (0.5, 0.2)] {
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let solve = |s: &Section| {
                    let p = SectionProblem::new(plane, eta, alpha, mu, s).expect("valid");
                    nonuniform::frequencies(&p, 3).expect("solves")
                };
                let (a, b) = (solve(&two), solve(&many));
                for k in 0..3 {
                    let d = rel(b.omega[k], a.omega[k]);
                    assert!(
                        d <= 2.0 * TARGET,
                        "eta {eta} alpha {alpha} mu {mu} {plane:?} mode {}: {} vs {}",
                        k + 1,
                        b.omega[k],
                        a.omega[k]
                    );
                }
            }
        }
    }
}
