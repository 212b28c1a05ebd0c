//! Invariant: a beam with a section table, discretised as a rigid-link
//! chain (each link's own mass, inertia and spring from the table,
//! `flexhub_chain::ChainSpec::table_segments`), converges in both engines
//! (MuJoCo 2.2.2, rapier) to the exact frequencies of the non-uniform beam
//! (flexhub-exact's certified compound solver, `nonuniform::frequencies`)
//! at second order in the number of links `N`; a uniform table is the
//! uniform chain, byte for byte.
//!
//! Tolerances, from the chains' error model `w(N) = w + C / N^2 + ...`
//! (`tests/chains_vs_exact.rs`):
//! * Closed-form taper (33 stations), both engines, N = 8, 16, 32: the
//!   observed order `p = log2((w8 - w16) / (w16 - w32))` must be in
//!   `2 +- 0.15` (measured 2.00-2.04) and the Richardson value
//!   `w_R = w32 + (w32 - w16) / (2^p - 1)` within its own estimate
//!   `|w_R - w32|` of exact, plus rapier's time error
//!   `tau = 5 (omega dt)^2 / 24` (N-independent, so it does not extrapolate
//!   away; 0 for MuJoCo, whose Euler dispersion is removed) and 4e-5 of
//!   f32 noise. Measured: `|w_R / w - 1| <= 5e-5` (MuJoCo), `5.1e-4`
//!   (rapier mode 3, its `tau`), estimates 3.4e-4-1.3e-3.
//! * NREL 5 MW blade (49 stations, `models/nrel5mw_blade.toml`) at the
//!   rated 12.1 rpm, MuJoCo: the table's stations are 0.6-2.5 m apart, so
//!   the chains are asymptotic only once links are shorter than that:
//!   measured from N = 20 to 40 the order is erratic (-0.7 to 2.8), from
//!   N = 40 to 80 it is 1.93-2.17. Asserted on N = 40, 80 (MuJoCo nests
//!   at most 95): order `2 +- 0.3`, and the Richardson value
//!   `(4 w80 - w40) / 3` within its estimate `|w80 - w40| / 3` of exact.
//! * NREL blade, rapier at N = 32 against MuJoCo at N = 32 (the same
//!   semi-discrete system, the files' numbers shared): within
//!   `1.5 tau + 4e-5` (as `tests/chains_vs_exact.rs`); the rapier chain at
//!   N = 80 costs ~1 min a case, so its N-convergence is the taper's.

use flexhub_chain::{ChainSpec, MjcfOptions, Section as LinkSection};
use flexhub_exact::{nonuniform, Plane, Section, SectionBeam, SectionProblem};
use flexhub_mujoco::{chain_frequencies, ChainModel, Method};
use flexhub_rapier_chain::LinearSettings;

const MODES: usize = 3;
/// rapier's time error bound `5 (omega dt)^2 / 24` at its default `dt`.
fn tau(omega: f64) -> f64 {
    5.0 * (omega * LinearSettings::default().dt).powi(2) / 24.0
}

fn blade() -> SectionBeam {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/nrel5mw_blade.toml");
    SectionBeam::from_file(std::path::Path::new(path)).unwrap()
}

/// A closed-form taper sampled at 33 stations: breadth and depth falling
/// linearly to half, `rhoA ~ (1 - xi/2)^2`, `EI ~ (1 - xi/2)^4`; hub
/// radius 0.2 l.
fn taper() -> SectionBeam {
    let s = Section::sampled(33, |x| {
        let d = 1.0 - 0.5 * x;
        (d * d, d.powi(4), d.powi(4))
    })
    .unwrap();
    SectionBeam::new(s, 1.0, 0.2, 0.0).unwrap()
}

/// The nondimensional spin of `rpm` for `beam` in `plane`.
fn eta(beam: &SectionBeam, plane: Plane, rpm: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0 / beam.frequency_scale(plane)
}

fn problem(beam: &SectionBeam, plane: Plane, eta: f64) -> SectionProblem {
    let (m0, l) = (beam.section().mass()[0], beam.length());
    SectionProblem::new(plane, eta, beam.hub_radius() / l, beam.tip_mass() / (m0 * l), beam.section())
        .unwrap()
}

fn exact(beam: &SectionBeam, plane: Plane, eta: f64) -> Vec<f64> {
    nonuniform::frequencies(&problem(beam, plane, eta), MODES).unwrap().omega
}

fn mujoco(beam: &SectionBeam, plane: Plane, n: usize, eta: f64) -> Vec<f64> {
    let spec = ChainModel::new(ChainSpec::from_section_beam(plane, n, beam).unwrap()).unwrap();
    chain_frequencies(&spec, eta, MODES, Method::Linearise).unwrap()
}

fn rapier(beam: &SectionBeam, plane: Plane, n: usize, eta: f64) -> Vec<f64> {
    let spec = ChainSpec::from_section_beam(plane, n, beam).unwrap().with_section(LinkSection::Line);
    flexhub_rapier_chain::chain_frequencies(&spec, eta, MODES, &LinearSettings::default()).unwrap()
}

#[test]
fn a_uniform_table_is_the_uniform_chain_byte_for_byte() {
    let uniform =
        SectionBeam::new(Section::uniform(1.2, 14_000.0, 14_000.0).unwrap(), 10.0, 0.0, 0.0).unwrap();
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let a = ChainSpec::from_section_beam(plane, 20, &uniform).unwrap();
        let b = ChainSpec::physical(plane, 20, 10.0, 1.2, 14_000.0, 0.0, 0.0).unwrap();
        assert_eq!(
            a.to_mjcf(&MjcfOptions::for_chain(&a)).unwrap(),
            b.to_mjcf(&MjcfOptions::for_chain(&b)).unwrap()
        );
        assert_eq!(a, b);
    }
    // The table's own lumping on a uniform table: the uniform numbers to
    // rounding (a few ulps of the sums of 2-point Gauss rules).
    let table = uniform.section();
    for d in [
        flexhub_chain::Discretisation::RootSpring,
        flexhub_chain::Discretisation::CellMidpoint,
        flexhub_chain::Discretisation::UniformSprings,
    ] {
        let spec = ChainSpec::physical(Plane::InPlane, 7, 10.0, 1.2, 14_000.0, 0.3, 0.2)
            .unwrap()
            .with_discretisation(d);
        for (t, u) in spec.table_segments(table).iter().zip(spec.segments()) {
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-13 * y.abs().max(1e-300);
            assert!(close(t.length, u.length) && close(t.inertial.mass, u.inertial.mass), "{d:?}");
            assert!(close(t.inertial.pos[0], u.inertial.pos[0]), "{d:?}: {t:?} {u:?}");
            for k in 0..3 {
                assert!(close(t.inertial.diaginertia[k], u.inertial.diaginertia[k]), "{d:?}: {t:?} {u:?}");
            }
            assert_eq!(t.stiffness.is_some(), u.stiffness.is_some());
            if let (Some(a), Some(b)) = (t.stiffness, u.stiffness) {
                assert!(close(a, b), "{d:?}: {a} vs {b}");
            }
        }
    }
}

/// `(p, w_R, estimate)` of three runs at N, 2N, 4N.
fn richardson(w: [f64; 3]) -> (f64, f64, f64) {
    let p = ((w[0] - w[1]) / (w[1] - w[2])).log2();
    let wr = w[2] + (w[2] - w[1]) / (2f64.powf(p) - 1.0);
    (p, wr, (wr - w[2]).abs())
}

#[test]
fn tapered_chains_converge_to_the_exact_non_uniform_beam_at_second_order() {
    let beam = taper();
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let eta = 5.0;
        let w = exact(&beam, plane, eta);
        for engine in ["mujoco", "rapier"] {
            let runs: Vec<Vec<f64>> = [8, 16, 32]
                .iter()
                .map(|&n| {
                    if engine == "mujoco" {
                        mujoco(&beam, plane, n, eta)
                    } else {
                        rapier(&beam, plane, n, eta)
                    }
                })
                .collect();
            for k in 0..MODES {
                let (p, wr, est) = richardson([runs[0][k], runs[1][k], runs[2][k]]);
                let bias = if engine == "rapier" { tau(w[k]) + 4e-5 } else { 0.0 };
                println!(
                    "taper {plane:?} {engine} mode {}: p {p:.3}, R error {:.2e}, estimate {:.2e}",
                    k + 1,
                    wr / w[k] - 1.0,
                    est / w[k]
                );
                assert!((p - 2.0).abs() <= 0.15, "{plane:?} {engine} mode {}: order {p}", k + 1);
                assert!(
                    (wr - w[k]).abs() <= est + bias * w[k],
                    "{plane:?} {engine} mode {}: {wr} vs {}",
                    k + 1,
                    w[k]
                );
            }
        }
    }
}

#[test]
fn the_nrel_blade_chain_converges_at_second_order_once_links_resolve_the_table() {
    let beam = blade();
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let eta = eta(&beam, plane, 12.1);
        let w = exact(&beam, plane, eta);
        let coarse = mujoco(&beam, plane, 40, eta);
        let fine = mujoco(&beam, plane, 80, eta);
        let rapier32 = rapier(&beam, plane, 32, eta);
        let mujoco32 = mujoco(&beam, plane, 32, eta);
        let n20 = mujoco(&beam, plane, 20, eta);
        for k in 0..MODES {
            let p = ((n20[k] - w[k]) / (coarse[k] - w[k])).abs().log2();
            let order = ((coarse[k] - w[k]) / (fine[k] - w[k])).log2();
            let wr = (4.0 * fine[k] - coarse[k]) / 3.0;
            let est = (fine[k] - coarse[k]).abs() / 3.0;
            println!(
                "nrel {plane:?} mode {}: exact {:.10}, e80 {:.2e}, order 20-40 {p:.2}, 40-80 {order:.3}, R error {:.2e}, estimate {:.2e}",
                k + 1,
                w[k],
                fine[k] / w[k] - 1.0,
                wr / w[k] - 1.0,
                est / w[k]
            );
            assert!((order - 2.0).abs() <= 0.3, "{plane:?} mode {}: order {order}", k + 1);
            assert!((wr - w[k]).abs() <= est, "{plane:?} mode {}: {wr} vs {}", k + 1, w[k]);
            let both = (rapier32[k] / mujoco32[k] - 1.0).abs();
            assert!(both <= 1.5 * tau(w[k]) + 4e-5, "{plane:?} mode {}: rapier vs MuJoCo {both:e}", k + 1);
        }
    }
}

/// A table's chains, in both engines, have their modes identified by
/// shape (against the table's own mode shapes,
/// `flexhub_beam::SectionModeShapes`, in the beam's mass metric: one rule,
/// `flexhub_chain::BeamReference`), no longer taken in frequency order: on
/// the taper (N = 16, spinning) and on the NREL blade (N = 32, rated
/// 12.1 rpm) every mode's MAC against the table's mode is at least
/// `MAC_MIN` in both planes (a chain's mode differs from the beam's by
/// `O(N^-2)`, its MAC by `O(N^-4)`: module docs of `flexhub_chain::modes`).
/// The rule's separation test passes on its own terms: neighbouring
/// shapes' MAC on the links below `MAC_MIN_SEPARATION` (the blade's flap
/// modes 1 and 2, whose plain MAC of slopes failed it in session 12, are
/// orthogonal in the mass metric up to their interpolation on the links).
/// The frequencies are within the chains' `O(N^-2)` of exact (2 % at
/// these N).
#[test]
fn table_chains_are_identified_by_shape() {
    use flexhub_chain::modes::{MAC_MIN, MAC_MIN_SEPARATION};
    for (beam, n, rpm) in [(taper(), 16, None), (blade(), 32, Some(12.1))] {
        for plane in [Plane::InPlane, Plane::OutOfPlane] {
            let eta = rpm.map_or(3.0, |rpm| eta(&beam, plane, rpm));
            let spec = ChainSpec::from_section_beam(plane, n, &beam).unwrap().with_section(LinkSection::Line);
            let reference = flexhub_chain::BeamReference::of_spec(&spec, eta, MODES).unwrap();
            let geometry = flexhub_chain::ChainGeometry::of_spec(&spec);
            let rapier = flexhub_rapier_chain::chain_modes(&spec, eta, MODES, &LinearSettings::default())
                .unwrap()
                .modes;
            let mujoco =
                flexhub_mujoco::chain_modes(&ChainModel::new(spec.clone()).unwrap(), eta, MODES).unwrap();
            let exact = exact(&beam, plane, eta);
            for k in 0..MODES {
                let separation = reference.separation(&geometry, k + 1).unwrap();
                let w = exact[k];
                for (engine, m) in [("rapier", &rapier[k]), ("mujoco", &mujoco[k])] {
                    println!(
                        "{plane:?} N = {n} {engine}: mode {} MAC {:.7}, neighbours' MAC {separation:.2e}, omega {:.6} (exact {w:.6})",
                        m.mode, m.mac, m.omega
                    );
                    assert_eq!(m.mode, k + 1);
                    assert!(m.mac >= MAC_MIN, "{plane:?} {engine} mode {}: MAC {}", m.mode, m.mac);
                    assert!(
                        (m.omega / w - 1.0).abs() < 0.02,
                        "{plane:?} {engine} mode {}: {} vs {w}",
                        m.mode,
                        m.omega
                    );
                }
                assert!(separation < MAC_MIN_SEPARATION, "{plane:?} mode {}: {separation}", k + 1);
            }
        }
    }
}
