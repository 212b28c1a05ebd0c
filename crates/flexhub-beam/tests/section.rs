//! Invariant: the modal beam built from a section table (`SectionBuilder`)
//! has the uniform beam's matrices for a uniform table, and its
//! eigen-frequencies converge from above (Rayleigh-Ritz) to the exact
//! frequencies of the table (flexhub-exact's certified compound solver,
//! `SectionBeam::frequencies_hz`, 1e-10 relative) as the number of static
//! modes n grows.
//!
//! Tolerances:
//! - uniform table: the matrices are the same integrals summed at the same
//!   Gauss nodes, the tension weights by a two-point rule on the tail
//!   instead of their closed form: round-off, asserted 1e-13 relative to
//!   each matrix' largest entry;
//! - tapered tables: a Ritz method converges monotonically from above, so
//!   the error `f_n - f` is non-negative (asserted down to the exact
//!   solver's 1e-10) and non-increasing in n. For an algebraic rate
//!   `f_n - f ~ n^-p` with `p >= 1` the error at n is at most
//!   `(f_n - f_2n) / (1 - 2^-p) <= 2 (f_n - f_2n)`: asserted at n = 4 and
//!   8 (with 16); the measured errors and observed orders are printed.

use flexhub_beam::{BaseMotion, BeamError, FlexBeamBuilder, Model, Plane, SectionBuilder};
use flexhub_exact::{Section, SectionBeam};

fn scene(name: &str) -> SectionBeam {
    let path = format!("{}/../../models/{name}", env!("CARGO_MANIFEST_DIR"));
    SectionBeam::from_file(std::path::Path::new(&path)).unwrap()
}

/// Rotating-frame frequencies \[Hz\] of the first `k` modes in `plane` under a spin `omega` \[rad/s\] about `z`.
fn modal_hz(beam: &SectionBeam, model: Model, n: usize, plane: Plane, omega: f64, k: usize) -> Vec<f64> {
    let b = SectionBuilder::new(beam).modes(n).model(model).build().unwrap();
    let s = b.plane_eigenvalues(plane, &BaseMotion::spin_z(omega, 0.0)).unwrap();
    s.iter().take(k).map(|s| s.sqrt() / std::f64::consts::TAU).collect()
}

fn relative(a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

#[test]
fn a_uniform_table_has_the_uniform_matrices() {
    let (l, rho, ey, ez, mt, r) = (2.0, 3.0, 5.0e3, 8.0e3, 1.5, 0.4);
    let table = SectionBeam::new(Section::uniform(rho, ez, ey).unwrap(), l, r, mt).unwrap();
    for n in [1, 4, 10] {
        let a = SectionBuilder::new(&table).modes(n).build().unwrap();
        let b =
            FlexBeamBuilder::new(l, rho, ey).ei_out(ez).tip_mass(mt).hub_radius(r).modes(n).build().unwrap();
        let (ma, mb) = (a.matrices(), b.matrices());
        let pairs = [
            (&ma.mass, &mb.mass),
            (&ma.stiffness_y, &mb.stiffness_y),
            (&ma.stiffness_z, &mb.stiffness_z),
            (&ma.geometric_spin, &mb.geometric_spin),
            (&ma.geometric_axial, &mb.geometric_axial),
            (&ma.foreshortening, &mb.foreshortening),
        ];
        let worst = pairs.iter().map(|(x, y)| relative(x, y)).fold(0.0, f64::max);
        let vec = |x: &nalgebra::DVector<f64>, y: &nalgebra::DVector<f64>| (x - y).amax() / y.amax();
        let worst =
            worst.max(vec(&ma.load_uniform, &mb.load_uniform)).max(vec(&ma.load_moment, &mb.load_moment));
        let scalars = [
            (ma.total_mass, mb.total_mass),
            (ma.first_moment, mb.first_moment),
            (ma.second_moment, mb.second_moment),
        ];
        let worst = scalars.iter().map(|(x, y)| (x / y - 1.0).abs()).fold(worst, f64::max);
        println!("uniform table n = {n}: worst relative difference {worst:.2e}");
        assert!(worst < 1e-13, "n = {n}: {worst:e}");
        assert_eq!(ma.tip, mb.tip);
        assert!((a.lowest_frequency() / b.lowest_frequency() - 1.0).abs() < 1e-13);
    }
}

/// Checks the Ritz convergence of modes 1..=3 of `beam` in both planes at
/// the spin `omega` on the bases of `ns = [n, 2n, 4n]` modes.
fn converges(name: &str, beam: &SectionBeam, omega: f64, ns: [usize; 3]) {
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let exact = beam.frequencies_hz(plane, omega, 3).unwrap();
        let f: Vec<Vec<f64>> =
            ns.iter().map(|&n| modal_hz(beam, Model::Stiffened, n, plane, omega, 3)).collect();
        for k in 0..3 {
            let e: Vec<f64> = f.iter().map(|f| f[k] / exact[k] - 1.0).collect();
            let order = ((e[0] - e[1]) / (e[1] - e[2])).log2();
            println!(
                "{name} {plane:?} Omega = {omega} rad/s mode {}: exact {:.10} Hz, error n={} {:.3e} n={} {:.3e} n={} {:.3e}, observed order {order:.2}",
                k + 1,
                exact[k],
                ns[0],
                e[0],
                ns[1],
                e[1],
                ns[2],
                e[2]
            );
            assert!(e.iter().all(|&e| e > -1e-10), "{name} {plane:?} mode {}: below exact {e:?}", k + 1);
            assert!(e[0] >= e[1] - 1e-10 && e[1] >= e[2] - 1e-10, "{name} {plane:?} mode {}: {e:?}", k + 1);
            assert!(e[0] <= 2.0 * (e[0] - e[1]) + 1e-10, "{name} {plane:?} mode {}: {e:?}", k + 1);
            assert!(e[1] <= 2.0 * (e[1] - e[2]) + 1e-10, "{name} {plane:?} mode {}: {e:?}", k + 1);
        }
    }
}

#[test]
fn linear_equals_stiffened_at_rest_and_unsupported_features_are_refused() {
    let link = scene("tapered_link.toml");
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        assert_eq!(
            modal_hz(&link, Model::Linear, 6, plane, 0.0, 6),
            modal_hz(&link, Model::Stiffened, 6, plane, 0.0, 6)
        );
    }
    // The second-order model takes a table (tests/section_second_order.rs of flexhub-reference).
    assert!(SectionBuilder::new(&link).model(Model::SecondOrder).build().is_ok());
    let rotating =
        SectionBuilder::new(&link).basis(flexhub_beam::Basis::Rotating { design_eta: 2.0 }).build();
    assert!(matches!(rotating, Err(BeamError::SectionUnsupported { .. })), "{rotating:?}");
    let enriched = SectionBuilder::new(&link).basis(flexhub_beam::Basis::Enriched).build();
    assert!(matches!(enriched, Err(BeamError::SectionUnsupported { .. })), "{enriched:?}");
    // The link's flap-to-edge ratio is 1/2 at every station: proportional planes, damping allowed.
    assert!(SectionBuilder::new(&link).damping(0.02).build().is_ok());
    let varying =
        Section::new(vec![0.0, 1.0], vec![2.0, 1.0], vec![800.0, 100.0], vec![800.0, 300.0]).unwrap();
    let varying = SectionBeam::new(varying, 1.0, 0.0, 0.0).unwrap();
    let damped = SectionBuilder::new(&varying).damping(0.02).build();
    assert!(matches!(damped, Err(BeamError::SectionUnsupported { .. })), "{damped:?}");
    assert!(matches!(SectionBuilder::new(&link).modes(0).build(), Err(BeamError::InvalidCount { .. })));
    // Switching a section beam to SecondOrder later: its tables are built at its next step.
    let mut beam = SectionBuilder::new(&link).build().unwrap();
    beam.set_model(Model::SecondOrder);
    assert!(beam.step(1e-3, &BaseMotion::spin_z(1.0, 0.0)).is_ok());
}

/// A table whose planes are not proportional: the Linear divergence check
/// of the coupled planes refuses a spin above the lowest in-plane
/// frequency, as for a uniform beam, and lets a slow spin through.
#[test]
fn non_proportional_planes_keep_the_linear_divergence_check() {
    let varying =
        Section::new(vec![0.0, 1.0], vec![2.0, 1.0], vec![800.0, 100.0], vec![800.0, 300.0]).unwrap();
    let varying = SectionBeam::new(varying, 1.0, 0.0, 0.0).unwrap();
    let mut beam = SectionBuilder::new(&varying).model(Model::Linear).build().unwrap();
    let first = beam.lowest_frequency();
    let fy = modal_hz(&varying, Model::Linear, 4, Plane::InPlane, 0.0, 1)[0] * std::f64::consts::TAU;
    let fz = modal_hz(&varying, Model::Linear, 4, Plane::OutOfPlane, 0.0, 1)[0] * std::f64::consts::TAU;
    assert!((first / fy.min(fz) - 1.0).abs() < 1e-12, "{first} vs {fy}, {fz}");
    assert!(beam.check_linear_divergence(&BaseMotion::spin_z(0.9 * fy, 0.0)).is_ok());
    let fast = beam.check_linear_divergence(&BaseMotion::spin_z(1.1 * fy, 0.0));
    assert!(matches!(fast, Err(BeamError::LinearDivergence { .. })), "{fast:?}");
    assert!(beam.step(1e-3, &BaseMotion::spin_z(0.5 * fy, 0.0)).is_ok());
}

#[test]
fn the_tapered_link_converges_to_the_exact_frequencies() {
    let link = scene("tapered_link.toml");
    converges("link", &link, 0.0, [4, 8, 16]);
    converges("link", &link, 30.0, [4, 8, 16]);
}

#[test]
fn the_nrel5mw_blade_converges_to_the_exact_frequencies() {
    let blade = scene("nrel5mw_blade.toml");
    let rated = 12.1 * std::f64::consts::TAU / 60.0;
    converges("blade", &blade, 0.0, [16, 32, 64]);
    converges("blade", &blade, rated, [16, 32, 64]);
    // Below n = 16 the uniform cantilever shapes have not reached the
    // asymptotic regime for this table (its root region changes over a few
    // per cent of the span): the first in-plane error stays near 4e-3 from
    // n = 4 to 10 (printed here), still above the exact value.
    let exact = blade.frequencies_hz(Plane::InPlane, 0.0, 1).unwrap()[0];
    for n in [4, 8] {
        let e = modal_hz(&blade, Model::Stiffened, n, Plane::InPlane, 0.0, 1)[0] / exact - 1.0;
        println!("blade InPlane mode 1 n = {n}: error {e:.3e}");
        assert!(e > 0.0);
    }
}
