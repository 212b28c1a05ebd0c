//! Invariant: with two bending stiffnesses (theory T3b: flap `EI` out of
//! the plane of rotation, edge `EI` in it, on a section frame) the
//! reference beam's small vibrations about the steady spin converge, in
//! BOTH planes, to flexhub-exact's frequencies of that plane's stiffness
//! (the uniform solver, and the certified non-uniform one for a section
//! table), at the cubic-Hermite order h^4 in the elements.
//!
//! Tolerances (as `tests/modal_vs_exact.rs` and `tests/modal_sections.rs`):
//! - on N = 8, 16, 32 with `K = 4e9` (the `K N^2` limit at N = 32; one
//!   `K`, so its `1/K` shift, below 3e-8 relative, cancels in the
//!   differences): the observed order `q = log2((w_8 - w_16) / (w_16 - w_32))`
//!   in `[3.5, 5.5]` (theory 4) and the Richardson estimate
//!   `|w_16 - w_32| / (1 - 2^-q)` within a factor 3 of the error at N = 16;
//! - uniform beams, `EI_flap / EI_edge` = 4 and 0.25, `alpha = 0.5`,
//!   `mu = 0.2`, spin `Omega = eta sqrt(EI_edge / (rhoA l^4))` with
//!   eta = 0, 5, 20 (out of plane the exact problem's own eta is
//!   `Omega / sqrt(EI_flap / (rhoA l^4))`, up to 40: there, with its
//!   boundary layer of width `~ l / eta`, N = 8..32 are not yet in the
//!   h^4 range, the order window is `[2.5, 4.5]`; measured 2.91, the same
//!   errors as the isotropic beam's `modal()` at eta = 40 to three digits,
//!   -1.55e-4, -1.98e-5, -1.81e-6 for mode 1);
//! - section tables with flap != edge: the tapered link (three stations,
//!   kinks at element ends; order as above) and the NREL 5 MW blade (49
//!   stations the elements do not resolve: order only positive).

use flexhub_beam::BeamParameters;
use flexhub_exact::{frequencies, Plane, Problem, SectionBeam};
use flexhub_reference::{modal_beam, ReferenceBeam};

const MODES: usize = 2;

/// `K = EA l^2 / EI` of every mesh.
const STIFF: f64 = 4e9;

fn omegas(
    p: BeamParameters,
    table: Option<&flexhub_exact::Section>,
    plane: Plane,
    spin: f64,
    n: usize,
) -> Vec<f64> {
    let beam = ReferenceBeam::new(p).elements(n).ea_ratio(STIFF);
    modal_beam(&beam, table, plane, spin, MODES).expect("modal").iter().map(|m| m.omega).collect()
}

#[test]
fn a_uniform_beam_with_two_stiffnesses_converges_in_both_planes() {
    for ratio in [4.0, 0.25] {
        let p = BeamParameters {
            length: 1.0,
            rho_a: 1.0,
            ei: 1.0,
            ei_out: ratio,
            tip_mass: 0.2,
            hub_radius: 0.5,
        };
        for eta in [0.0, 5.0, 20.0] {
            for plane in [Plane::InPlane, Plane::OutOfPlane] {
                let e = if plane == Plane::InPlane { 1.0 } else { ratio };
                let problem = Problem::new(plane, eta / e.sqrt(), 0.5, 0.2).expect("problem");
                let exact: Vec<f64> =
                    frequencies(&problem, MODES).expect("exact").omega.iter().map(|w| w * e.sqrt()).collect();
                let runs: Vec<Vec<f64>> =
                    [8, 16, 32].iter().map(|&n| omegas(p, None, plane, eta, n)).collect();
                // Pre-asymptotic at the problem's own eta 40 (module docs).
                let order = if eta / e.sqrt() > 20.0 { 3.0 } else { 4.0 };
                converges(&format!("ratio {ratio} eta {eta}"), plane, &runs, &exact, Some(order));
            }
        }
    }
}

/// The order and Richardson checks of the module docs on the meshes
/// N = 8, 16, 32.
fn converges(name: &str, plane: Plane, runs: &[Vec<f64>], exact: &[f64], order: Option<f64>) {
    for k in 0..MODES {
        let (a, b, c) = (runs[0][k], runs[1][k], runs[2][k]);
        let q = ((a - b) / (b - c)).log2();
        let estimate = (b - c).abs() / (1.0 - 2f64.powf(-q));
        let error = (b - exact[k]).abs();
        println!(
            "{name} {plane:?} mode {}: exact {:.10} errors {:.2e} {:.2e} {:.2e} order {q:.2} error/estimate at N = 16 {:.2}",
            k + 1,
            exact[k],
            a / exact[k] - 1.0,
            b / exact[k] - 1.0,
            c / exact[k] - 1.0,
            error / estimate
        );
        match order {
            Some(o) => assert!(q >= o - 0.5 && q <= o + 1.5, "{name} {plane:?} mode {}: order {q}", k + 1),
            None => assert!(q > 0.0, "{name} {plane:?} mode {}: order {q}", k + 1),
        }
        assert!(error <= 3.0 * estimate && estimate <= 3.0 * error, "{name} {plane:?} mode {}", k + 1);
    }
}

fn table(name: &str) -> SectionBeam {
    let path = format!("{}/../../models/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    SectionBeam::from_file(std::path::Path::new(&path)).expect("section scene")
}

fn check_table(name: &str, beam: &SectionBeam, spin: f64, order: Option<f64>) {
    let s = beam.section();
    let p = BeamParameters {
        length: beam.length(),
        rho_a: s.mass()[0],
        ei: s.stiffness(Plane::InPlane)[0],
        ei_out: s.stiffness(Plane::OutOfPlane)[0],
        tip_mass: beam.tip_mass(),
        hub_radius: beam.hub_radius(),
    };
    assert_ne!(s.stiffness(Plane::InPlane), s.stiffness(Plane::OutOfPlane), "{name}: flap and edge differ");
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let scale = beam.frequency_scale(plane);
        let exact: Vec<f64> =
            beam.spectrum(plane, spin, MODES).expect("exact").omega.iter().map(|w| w * scale).collect();
        let runs: Vec<Vec<f64>> = [8, 16, 32].iter().map(|&n| omegas(p, Some(s), plane, spin, n)).collect();
        converges(name, plane, &runs, &exact, order);
    }
}

#[test]
fn the_tapered_link_converges_in_both_planes() {
    let link = table("tapered_link");
    check_table("tapered link", &link, 5.0 * link.frequency_scale(Plane::InPlane), Some(4.0));
}

#[test]
fn the_nrel_blade_converges_in_both_planes() {
    let blade = table("nrel5mw_blade");
    check_table("nrel", &blade, 12.1 * std::f64::consts::TAU / 60.0, None);
}
