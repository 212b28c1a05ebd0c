//! Invariant: the modal beam built from a section table (`SectionBuilder`)
//! has the uniform beam's matrices for a uniform table, and its
//! eigen-frequencies converge from above (Rayleigh-Ritz) to the exact
//! frequencies of the table (flexhub-exact's certified compound solver,
//! `SectionBeam::frequencies_hz`, 1e-10 relative) as the number of modes n
//! grows, on each of the table's own bases (static, rotating, enriched).
//!
//! Tolerances:
//! - uniform table: the table model of two stations is the uniform Ritz
//!   source's space (`section_basis` docs), so where the uniform beam's
//!   shapes are Ritz ones too (n > 10; the enriched basis always) the
//!   frequencies at rest, Rayleigh quotients at the same eigenvectors, agree
//!   to round-off, asserted 1e-12 (the enriched basis: its first ceil(n/2)
//!   modes, the ones its space holds); everywhere else (spinning, where a
//!   frequency moves to first order with the shapes, and against the
//!   uniform beam's exact shapes for n <= 10, which the Ritz source
//!   reproduces to about 1e-10, `flexhub_beam::basis` docs) 1e-9;
//! - the table's own modes: a basis function that is a mode of the
//!   table's model has its model frequency, above the exact one by the
//!   model's own error: `TABLE_FLOOR` = 1e-9 (the exact solver's 1e-10
//!   plus the piecewise model's, measured 7.7e-10 at most for flap modes
//!   1-4 of the NREL 5 MW blade with 4 bubbles per piece, 4.6e-11 with 7);
//! - convergence: a Ritz method converges monotonically from above, so
//!   the error `f_n - f` is non-negative and non-increasing in n (both to
//!   `TABLE_FLOOR`). For an algebraic rate `f_n - f ~ n^-p` with `p >= 1`
//!   the error at n is at most `(f_n - f_2n) / (1 - 2^-p) <= 2 (f_n -
//!   f_2n)`: asserted at n = 4 and 8 (with 16) to `TABLE_FLOOR`; the
//!   measured errors and observed orders are printed.

use flexhub_beam::{BaseMotion, Basis, BeamError, FlexBeamBuilder, Model, Plane, SectionBuilder};
use flexhub_exact::{Section, SectionBeam};

fn scene(name: &str) -> SectionBeam {
    let path = format!("{}/../../models/{name}", env!("CARGO_MANIFEST_DIR"));
    SectionBeam::from_file(std::path::Path::new(&path)).unwrap()
}

/// The table model's own error above the exact frequencies (module docs).
const TABLE_FLOOR: f64 = 1e-9;

/// Rotating-frame frequencies \[Hz\] of the first `k` modes in `plane` under a spin `omega` \[rad/s\] about `z`.
fn modal_hz(beam: &SectionBeam, model: Model, n: usize, plane: Plane, omega: f64, k: usize) -> Vec<f64> {
    basis_hz(beam, Basis::Static, model, n, plane, omega, k)
}

/// As [`modal_hz`] on `basis`.
fn basis_hz(
    beam: &SectionBeam,
    basis: Basis,
    model: Model,
    n: usize,
    plane: Plane,
    omega: f64,
    k: usize,
) -> Vec<f64> {
    let b = SectionBuilder::new(beam).modes(n).basis(basis).model(model).build().unwrap();
    let s = b.plane_eigenvalues(plane, &BaseMotion::spin_z(omega, 0.0)).unwrap();
    s.iter().take(k).map(|s| s.sqrt() / std::f64::consts::TAU).collect()
}

fn relative(a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

/// The worst relative difference of the matrices of two beams.
fn worst_difference(a: &flexhub_beam::FlexBeam, b: &flexhub_beam::FlexBeam) -> f64 {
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
    let worst = worst
        .max(vec(&ma.load_uniform, &mb.load_uniform))
        .max(vec(&ma.load_moment, &mb.load_moment))
        .max(vec(&ma.tip, &mb.tip));
    let scalars = [
        (ma.total_mass, mb.total_mass),
        (ma.first_moment, mb.first_moment),
        (ma.second_moment, mb.second_moment),
    ];
    scalars.iter().map(|(x, y)| (x / y - 1.0).abs()).fold(worst, f64::max)
}

#[test]
fn a_uniform_table_has_the_uniform_bases() {
    let (l, rho, ey, mt, r) = (2.0, 3.0, 5.0e3, 1.5, 0.4);
    let eta = 3.0;
    // A uniform beam's rotating basis is its in-plane modes; a table's splits
    // between planes of different stiffness (`flexhub_beam::section` docs), so
    // the two agree on a rotating basis only when the planes are equal.
    for (basis, ez) in
        [(Basis::Static, 8.0e3), (Basis::Rotating { design_eta: eta }, ey), (Basis::Enriched, 8.0e3)]
    {
        let table = SectionBeam::new(Section::uniform(rho, ez, ey).unwrap(), l, r, mt).unwrap();
        let uniform = FlexBeamBuilder::new(l, rho, ey).ei_out(ez).tip_mass(mt).hub_radius(r);
        for n in [1, 4, 10, 12, 16] {
            let a = SectionBuilder::new(&table).modes(n).basis(basis).build().unwrap();
            let b = uniform.modes(n).basis(basis).build().unwrap();
            let ritz = n > 10 || basis == Basis::Enriched;
            // The enriched space's upper modes are poor approximations that its two
            // computations (different Legendre and piecewise bases, Gram-Schmidt of
            // nearly dependent corrections) place differently: compare its first
            // ceil(n/2), the modes the space holds (`flexhub_beam::basis` docs).
            let k = if basis == Basis::Enriched { n.div_ceil(2) } else { n };
            let (rest, spin) = (frequency_difference(&a, &b, 0.0, k), frequency_difference(&a, &b, 2.0, k));
            println!(
                "uniform table {basis:?} n = {n}: frequencies at rest {rest:.2e}, spinning {spin:.2e}, matrices {:.2e}",
                worst_difference(&a, &b)
            );
            assert!(rest.max(spin) < 1e-9, "{basis:?} n = {n}: frequencies {rest:e}, {spin:e}");
            if ritz {
                assert!(rest < 1e-12, "{basis:?} n = {n}: frequencies at rest {rest:e}");
            }
            if ritz {
                // Printed, not asserted: eigenvectors computed in two different
                // bases of one space agree only to the eigen-solves' conditioning.
                println!("  shapes {:.2e}", shape_difference(&a, &b, k));
            }
        }
    }
}

/// The worst difference of two beams' first `k` shape functions (values,
/// slopes and curvatures, relative to each one's largest) at 101 points.
fn shape_difference(a: &flexhub_beam::FlexBeam, b: &flexhub_beam::FlexBeam, k: usize) -> f64 {
    let (mut sa, mut sb) = (a.shape_functions().unwrap(), b.shape_functions().unwrap());
    let (mut fa, mut fb) = (Vec::new(), Vec::new());
    let (mut diff, mut scale) = ([0.0_f64; 3], [0.0_f64; 3]);
    for i in 0..=100 {
        sa.eval(f64::from(i) / 100.0, &mut fa);
        sb.eval(f64::from(i) / 100.0, &mut fb);
        for (x, y) in fa.iter().zip(&fb).take(k) {
            for d in 0..3 {
                diff[d] = diff[d].max((x[d] - y[d]).abs());
                scale[d] = scale[d].max(y[d].abs());
            }
        }
    }
    (0..3).map(|d| diff[d] / scale[d]).fold(0.0, f64::max)
}

/// The worst relative difference of the two beams' frequencies in both
/// planes (the first `k` modes) under a spin of `ratio` times `b`'s lowest frequency.
fn frequency_difference(a: &flexhub_beam::FlexBeam, b: &flexhub_beam::FlexBeam, ratio: f64, k: usize) -> f64 {
    let mut worst = 0.0_f64;
    {
        for plane in [Plane::InPlane, Plane::OutOfPlane] {
            let motion = BaseMotion::spin_z(ratio * b.lowest_frequency(), 0.0);
            let (x, y) =
                (a.plane_eigenvalues(plane, &motion).unwrap(), b.plane_eigenvalues(plane, &motion).unwrap());
            worst = x.iter().zip(&y).take(k).map(|(x, y)| (x / y - 1.0).abs()).fold(worst, f64::max);
        }
    }
    worst
}

/// Checks the Ritz convergence of modes 1..=3 of `beam` in both planes at
/// the spin `omega` on the bases of `ns = [n, 2n, 4n]` modes.
fn converges(name: &str, beam: &SectionBeam, basis: Basis, omega: f64, ns: [usize; 3]) {
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let exact = beam.frequencies_hz(plane, omega, 3).unwrap();
        let f: Vec<Vec<f64>> =
            ns.iter().map(|&n| basis_hz(beam, basis, Model::Stiffened, n, plane, omega, 3)).collect();
        for k in 0..3 {
            let e: Vec<f64> = f.iter().map(|f| f[k] / exact[k] - 1.0).collect();
            let order = ((e[0] - e[1]) / (e[1] - e[2])).log2();
            println!(
                "{name} {basis:?} {plane:?} Omega = {omega:.4} rad/s mode {}: exact {:.10} Hz, error n={} {:.3e} n={} {:.3e} n={} {:.3e}, observed order {order:.2}",
                k + 1,
                exact[k],
                ns[0],
                e[0],
                ns[1],
                e[1],
                ns[2],
                e[2]
            );
            let floor = TABLE_FLOOR;
            let what = format!("{name} {basis:?} {plane:?} mode {}: {e:?}", k + 1);
            assert!(e.iter().all(|&e| e > -1e-10), "below exact: {what}");
            assert!(e[0] >= e[1] - floor && e[1] >= e[2] - floor, "{what}");
            assert!(e[0] <= 2.0 * (e[0] - e[1]) + floor, "{what}");
            assert!(e[1] <= 2.0 * (e[1] - e[2]) + floor, "{what}");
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
    // The polynomial basis is for a finite EA, which a table does not take.
    let polynomial = SectionBuilder::new(&link).basis(Basis::Polynomial).build();
    assert!(matches!(polynomial, Err(BeamError::SectionUnsupported { .. })), "{polynomial:?}");
    let negative = SectionBuilder::new(&link).basis(Basis::Rotating { design_eta: -1.0 }).build();
    assert!(matches!(negative, Err(BeamError::InvalidParameter(_))), "{negative:?}");
    // The link's flap-to-edge ratio is 1/2 at every station: proportional planes, damping allowed.
    assert!(SectionBuilder::new(&link).damping(0.02).build().is_ok());
    let varying =
        Section::new(vec![0.0, 1.0], vec![2.0, 1.0], vec![800.0, 100.0], vec![800.0, 300.0]).unwrap();
    let varying = SectionBeam::new(varying, 1.0, 0.0, 0.0).unwrap();
    assert!(SectionBuilder::new(&varying).damping(0.02).build().is_ok());
    assert!(matches!(SectionBuilder::new(&link).modes(0).build(), Err(BeamError::InvalidCount { .. })));
    // Switching a section beam to SecondOrder later: its tables are built at its next step.
    let mut beam = SectionBuilder::new(&link).build().unwrap();
    beam.set_model(Model::SecondOrder);
    assert!(beam.step(1e-3, &BaseMotion::spin_z(1.0, 0.0)).is_ok());
}

/// Modal damping on a table whose planes are not proportional (the NREL
/// 5 MW blade): every natural mode of either plane decays at
/// `zeta omega_i` at rest. Checked on the damped first-order system's own
/// eigenvalues (a non-symmetric eigen-solve, independent of the
/// symmetric one the damping is built from): `Re s_i = -zeta omega_i` with
/// `omega_i` the undamped plane's `|s|`, to the eigen-solves' round-off
/// (1e-8 relative to `zeta omega_i`, condition of the blade's
/// 1e3-spread modal matrices times 1e-16, with margin).
#[test]
fn modal_damping_on_a_table_with_differing_planes_damps_each_planes_own_modes() {
    use nalgebra::DMatrix;
    let zeta = [0.005, 0.01, 0.02, 0.04];
    let mut beam = SectionBuilder::new(&scene("nrel5mw_blade.toml")).modes(4).build().unwrap();
    beam.set_modal_damping(&zeta).unwrap();
    let m = beam.matrices().clone();
    let (dy, dz) = beam.damping_matrices();
    let n = m.mass.nrows();
    let minv = m.mass.clone().try_inverse().unwrap();
    for (k, d) in [(&m.stiffness_y, dy), (&m.stiffness_z, dz)] {
        let state = |d: &DMatrix<f64>| {
            let mut a = DMatrix::zeros(2 * n, 2 * n);
            a.view_mut((0, n), (n, n)).copy_from(&DMatrix::identity(n, n));
            a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * k));
            a.view_mut((n, n), (n, n)).copy_from(&(-&minv * d));
            a
        };
        let sorted = |a: DMatrix<f64>| {
            let mut s: Vec<_> = a.complex_eigenvalues().iter().copied().filter(|s| s.im > 0.0).collect();
            s.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
            s
        };
        let undamped = sorted(state(&DMatrix::zeros(n, n)));
        let damped = sorted(state(d));
        assert_eq!((undamped.len(), damped.len()), (n, n));
        for i in 0..n {
            let omega = undamped[i].norm();
            let rel = (damped[i].re + zeta[i] * omega).abs() / (zeta[i] * omega);
            assert!(
                rel < 1e-8,
                "mode {}: Re s = {} vs -zeta omega = {} ({rel:e})",
                i + 1,
                damped[i].re,
                -zeta[i] * omega
            );
            assert!(
                (damped[i].norm() / omega - 1.0).abs() < 1e-8,
                "|s| of a classically damped mode is omega"
            );
        }
    }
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

/// The design speed's rotation parameter of a table (span averages, `Basis::Rotating` docs).
fn design_eta(beam: &SectionBeam, omega: f64) -> f64 {
    let p = *SectionBuilder::new(beam).modes(1).build().unwrap().parameters();
    omega * (p.rho_a * p.length.powi(4) / p.ei).sqrt()
}

#[test]
fn the_tapered_link_converges_to_the_exact_frequencies() {
    let link = scene("tapered_link.toml");
    let omega = 30.0;
    converges("link", &link, Basis::Static, 0.0, [4, 8, 16]);
    converges("link", &link, Basis::Static, omega, [4, 8, 16]);
    converges("link", &link, Basis::Rotating { design_eta: design_eta(&link, omega) }, 0.0, [4, 8, 16]);
    converges("link", &link, Basis::Enriched, omega, [4, 8, 16]);
}

/// The link's flap stiffness is half its edge stiffness all along
/// (proportional planes, `r = 1/2`): its flap modes at a spin are its edge
/// modes at another spin, so a rotating basis of the edge modes alone left
/// the flap frequencies off at the design speed (a new user, U3 M1: 2.5e-4
/// on a uniform table with `r = 1/3` at eta 10). Split between the planes
/// (`flexhub_beam::section` docs), n = 4 holds the first two modes of each
/// plane at the design speed to the table model's floor.
#[test]
fn a_rotating_basis_of_proportional_planes_is_exact_in_both_at_its_design_speed() {
    let link = scene("tapered_link.toml");
    let omega = 30.0;
    let rotating = Basis::Rotating { design_eta: design_eta(&link, omega) };
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let exact = link.frequencies_hz(plane, omega, 2).unwrap();
        let f = basis_hz(&link, rotating, Model::Stiffened, 4, plane, omega, 2);
        for k in 0..2 {
            let e = f[k] / exact[k] - 1.0;
            println!("link rotating {plane:?} Omega = {omega} mode {} n = 4: error {e:.2e}", k + 1);
            assert!(e > -1e-10 && e < TABLE_FLOOR, "{plane:?} mode {}: {e:e}", k + 1);
        }
    }
}

/// The NREL 5 MW blade at its rated 12.1 rpm: each basis converges from
/// above; a basis of the table's own modes at a speed (static at 0, rotating
/// at its design speed) has their frequencies there to the model's floor
/// from the first n on; the enriched basis beats the static one at the
/// rated speed where both hold the mode (n >= 2 per plane).
#[test]
fn the_nrel5mw_blade_converges_to_the_exact_frequencies() {
    let blade = scene("nrel5mw_blade.toml");
    let rated = 12.1 * std::f64::consts::TAU / 60.0;
    let rotating = Basis::Rotating { design_eta: design_eta(&blade, rated) };
    converges("blade", &blade, Basis::Static, rated, [4, 8, 16]);
    converges("blade", &blade, rotating, 0.0, [4, 8, 16]);
    converges("blade", &blade, Basis::Enriched, rated, [4, 8, 16]);
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for (basis, omega) in [(Basis::Static, 0.0), (rotating, rated)] {
            let exact = blade.frequencies_hz(plane, omega, 2).unwrap();
            // n = 4: the first two modes of each plane (module docs of flexhub_beam::section).
            let f = basis_hz(&blade, basis, Model::Stiffened, 4, plane, omega, 2);
            for k in 0..2 {
                let e = f[k] / exact[k] - 1.0;
                println!("blade {basis:?} {plane:?} Omega = {omega:.4} mode {} n = 4: error {e:.2e}", k + 1);
                assert!(e > -1e-10 && e < TABLE_FLOOR, "{basis:?} {plane:?} mode {}: {e:e}", k + 1);
            }
        }
        let exact = blade.frequencies_hz(plane, rated, 1).unwrap()[0];
        for n in [4, 8] {
            let s = basis_hz(&blade, Basis::Static, Model::Stiffened, n, plane, rated, 1)[0] / exact - 1.0;
            let e = basis_hz(&blade, Basis::Enriched, Model::Stiffened, n, plane, rated, 1)[0] / exact - 1.0;
            println!("blade {plane:?} rated mode 1 n = {n}: static {s:.2e}, enriched {e:.2e}");
            assert!(e <= s, "{plane:?} n = {n}: enriched {e:e} vs static {s:e}");
        }
    }
}
