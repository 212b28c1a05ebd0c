//! Invariant: the reference beam with a section table (element matrices
//! integrated from the interpolated table, `Mesh::with_table`) converges
//! to the exact frequencies of the non-uniform beam (flexhub-exact's
//! certified compound solver, `nonuniform::frequencies`, 1e-10) at the
//! cubic-Hermite order h^4 in the elements, and a uniform table is the
//! uniform reference beam.
//!
//! Tolerances:
//! - uniform table against `modal()`: the element matrices differ by the
//!   rounding of their 4-point Gauss sums (`~1e-16` relative), amplified
//!   by the conditioning of `K^-1 M` with `K = EA l^2 / EI`; measured
//!   below 1e-12 relative, asserted 1e-10;
//! - tapered beams: the observed order `log2((w_a - w_b) / (w_b - w_c))`
//!   on the meshes `(a, b, c)`, and the Richardson estimate of the error
//!   of the middle mesh, `|w_b - w_c| / (1 - 2^-p)`, bounds its true error
//!   within a factor 3 (as `tests/modal_vs_exact.rs`). A closed-form
//!   linear taper on N = 8, 16, 32: order in `[3.5, 5.5]` (at least the
//!   h^4 of the theory; measured 3.8-4.0 for modes 1 and 3, 5.15 for
//!   mode 2 in both planes at eta = 5, whose h^4 term nearly cancels) (a table whose kinks
//!   fall inside elements is not smooth there: 33 stations on these meshes
//!   measured orders 3.2-4.0 as the elements come to align with them); the NREL 5 MW
//!   blade (49 stations, kinks the elements do not resolve until their
//!   length is below the station spacing) on N = 8, 16, 32: order measured
//!   and printed, asserted only positive and the factor-3 bound.
//! - `K = EA l^2 / EI` at `4e9` on every mesh (the `K N^2` limit at
//!   N = 32; one `K`, so its `1/K` shift, below 2e-8 relative,
//!   `tests/modal_vs_exact.rs`, cancels in the differences).

use flexhub_exact::{frequencies, nonuniform, Plane, Problem, Section, SectionBeam, SectionProblem};
use flexhub_reference::{modal, modal_section, ReferenceError};

const MODES: usize = 3;
/// `K = EA l^2 / EI` of every mesh.
const STIFF: f64 = 4e9;

/// A closed-form linear taper (two stations, no kink inside the span):
/// `rhoA` falling to half, `EI` to a quarter; hub radius 0.2 l.
fn taper() -> SectionBeam {
    let s = Section::new(vec![0.0, 1.0], vec![1.0, 0.5], vec![1.0, 0.25], vec![1.0, 0.25]).unwrap();
    SectionBeam::new(s, 1.0, 0.2, 0.0).unwrap()
}

fn blade() -> SectionBeam {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/nrel5mw_blade.toml");
    SectionBeam::from_file(std::path::Path::new(path)).unwrap()
}

fn omegas(p: &SectionProblem, n: usize) -> Vec<f64> {
    modal_section(p, n, STIFF, MODES).unwrap().iter().map(|m| m.omega).collect()
}

#[test]
fn a_uniform_table_is_the_uniform_reference_beam() {
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let problem = Problem::new(plane, 5.0, 0.5, 0.2).unwrap();
        let table = Section::uniform(1.0, 1.0, 1.0).unwrap();
        let sp = SectionProblem::new(plane, 5.0, 0.5, 0.2, &table).unwrap();
        let a = modal(&problem, 12, 1e9, MODES).unwrap();
        let b = modal_section(&sp, 12, 1e9, MODES).unwrap();
        for (x, y) in a.iter().zip(&b) {
            println!("uniform {plane:?}: {:.3e}", y.omega / x.omega - 1.0);
            assert!((y.omega / x.omega - 1.0).abs() < 1e-10, "{plane:?}: {x:?} vs {y:?}");
        }
        let exact = frequencies(&problem, MODES).unwrap();
        assert!((b[0].omega / exact.omega[0] - 1.0).abs() < 1e-5);
    }
}

fn check(name: &str, beam: &SectionBeam, meshes: [usize; 3], eta: f64, order: Option<f64>) {
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let (m0, l) = (beam.section().mass()[0], beam.length());
        let p = SectionProblem::new(
            plane,
            eta,
            beam.hub_radius() / l,
            beam.tip_mass() / (m0 * l),
            beam.section(),
        )
        .unwrap();
        let w = nonuniform::frequencies(&p, MODES).unwrap().omega;
        let runs: Vec<Vec<f64>> = meshes.iter().map(|&n| omegas(&p, n)).collect();
        for k in 0..MODES {
            let (a, b, c) = (runs[0][k], runs[1][k], runs[2][k]);
            let q = ((a - b) / (b - c)).log2();
            let estimate = (b - c).abs() / (1.0 - 2f64.powf(-q));
            let error = (b - w[k]).abs();
            println!(
                "{name} {plane:?} mode {}: exact {:.10} errors {:.2e} {:.2e} {:.2e} order {q:.2} error/estimate at N = {} {:.2}",
                k + 1,
                w[k],
                a / w[k] - 1.0,
                b / w[k] - 1.0,
                c / w[k] - 1.0,
                meshes[1],
                error / estimate
            );
            if let Some(o) = order {
                assert!(q >= o - 0.5 && q <= o + 1.5, "{name} {plane:?} mode {}: order {q}", k + 1);
            } else {
                assert!(q > 0.0, "{name} {plane:?} mode {}: order {q}", k + 1);
            }
            assert!(error <= 3.0 * estimate && estimate <= 3.0 * error, "{name} {plane:?} mode {}", k + 1);
        }
    }
}

#[test]
fn a_tapered_reference_beam_converges_at_order_four() {
    check("taper", &taper(), [8, 16, 32], 5.0, Some(4.0));
}

#[test]
fn the_nrel_blade_reference_converges_to_the_exact_frequencies() {
    let b = blade();
    let eta = 12.1 * std::f64::consts::TAU / 60.0 / b.frequency_scale(Plane::OutOfPlane);
    check("nrel", &b, [8, 16, 32], eta, None);
}

#[test]
fn a_bad_table_is_a_typed_located_error() {
    // Tables are validated where they are made: the reference beam takes
    // a `SectionProblem`, itself built from a checked `Section`.
    let bad = Section::new(vec![0.0, 0.6, 0.5, 1.0], vec![1.0; 4], vec![1.0; 4], vec![1.0; 4]);
    assert!(matches!(bad, Err(flexhub_exact::ExactError::InvalidSection { row: 2, column: "station", .. })));
    let table = Section::uniform(1.0, 1.0, 1.0).unwrap();
    let p = SectionProblem::new(Plane::InPlane, 1.0, 0.0, 0.0, &table).unwrap();
    assert!(matches!(modal_section(&p, 0, 1e7, 1), Err(ReferenceError::InvalidCount { .. })));
}
