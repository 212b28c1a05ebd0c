//! Invariant: the modal beam agrees with the exact solution of the seed
//! problem where theory says it must. The Stiffened model is a
//! Rayleigh-Ritz approximation of seed eqs. (8)-(9): its omega_1 and
//! omega_2 lie above the exact ones and converge to them as the number of
//! static modes n doubles at no less than the algebraic order measured in
//! `crates/flexhub-beam/README.md`; the conventional Linear model drops the
//! geometric stiffness, so in-plane `omega_1^2 = omega_1(0)^2 - eta^2` and
//! it diverges exactly above the exact non-rotating omega_1(0), where the
//! Stiffened model stays stable. These are the comparisons of sections 2
//! and 5 of the report, as pass/fail checks.

use flexhub_beam::{modal_eigen, Basis, ModalEigen, ModalRequest, Model, Plane};
use flexhub_exact::{frequencies, Problem};

fn modal(
    model: Model,
    n: usize,
    plane: Plane,
    eta: f64,
    alpha: f64,
    mu: f64,
    modes: usize,
) -> Vec<ModalEigen> {
    let mut r = ModalRequest::new(plane, eta);
    r.model = model;
    r.basis = Basis::Static;
    r.n = n;
    r.alpha = alpha;
    r.mu = mu;
    r.modes = modes;
    modal_eigen(&r).expect("modal eigen-analysis")
}

fn exact(plane: Plane, eta: f64, alpha: f64, mu: f64, modes: usize) -> Vec<f64> {
    frequencies(&Problem::new(plane, eta, alpha, mu).expect("valid problem"), modes).expect("exact").omega
}

/// A list of errors printed in `{:.2e}` style.
struct Errs<'a>(&'a [f64]);
impl std::fmt::LowerExp for Errs<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            write!(f, "{}{e:.2e}", if i == 0 { "" } else { " " })?;
        }
        Ok(())
    }
}

/// Smallest observed order p (error ~ n^-p, static basis, eta <= 10)
/// documented in the beam README is 2.6 (mode 1, eta = 10, over
/// alpha, mu in {0, 1, 0.5}); doubling n must gain at least 2^2.5.
/// The report's section 2 measures 3.2..3.8 for mode 2 at eta = 10, so
/// the same bound holds for omega_2.
const MIN_ORDER: f64 = 2.5;

/// Quadrature and eigen-solver round-off on a relative frequency error
/// (the beam crate's convergence test uses the same floor), amplified
/// in-plane by `omega_out^2 / omega_in^2`; errors within 1e3 of it are
/// converged and carry no rate information.
const ROUND_OFF: f64 = 1e-10;

#[test]
fn stiffened_omega_1_and_omega_2_converge_to_exact_at_the_documented_order() {
    let ns = [4usize, 8, 16];
    for &(alpha, mu) in &[(0.0, 0.0), (1.0, 0.5), (0.0, 1.0)] {
        for &eta in &[1.0, 5.0, 10.0] {
            for plane in [Plane::InPlane, Plane::OutOfPlane] {
                let ex = exact(plane, eta, alpha, mu, 2);
                let errs: Vec<[f64; 2]> = ns
                    .iter()
                    .map(|&n| {
                        let m = modal(Model::Stiffened, n, plane, eta, alpha, mu, 2);
                        assert!(m.iter().all(|m| m.sigma == 0.0), "Stiffened must be stable");
                        [0, 1].map(|k| (m[k].omega - ex[k]) / ex[k])
                    })
                    .collect();
                for k in 0..2 {
                    let amplify =
                        if plane == Plane::InPlane { 1.0 + eta * eta / (ex[k] * ex[k]) } else { 1.0 };
                    let floor = ROUND_OFF * amplify;
                    let e: Vec<f64> = errs.iter().map(|e| e[k]).collect();
                    println!("alpha {alpha} mu {mu} eta {eta} {plane:?} omega_{}: {:.2e}", k + 1, Errs(&e));
                    for (i, err) in e.iter().enumerate() {
                        assert!(*err > -floor, "below the Ritz upper bound: n = {}, err {err:e}", ns[i]);
                    }
                    for i in 0..e.len() - 1 {
                        if e[i + 1] > 1e3 * floor {
                            let gain = e[i] / e[i + 1];
                            assert!(
                                gain >= 2f64.powf(MIN_ORDER),
                                "omega_{} order below {MIN_ORDER} from n = {} to {}: {:.2e} (alpha {alpha}, mu {mu}, \
                                 eta {eta}, {plane:?})",
                                k + 1,
                                ns[i],
                                ns[i + 1],
                                Errs(&e)
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn stiffened_errors_at_eta_10_match_the_documented_values() {
    // crates/flexhub-beam/README.md, in-plane, alpha = mu = 0, static basis:
    // 2.9e-3 (n = 4), 1.6e-4 (n = 8), 6.6e-6 (n = 16), printed to 2 digits,
    // so each must agree to within half a unit of the second digit.
    let ex = exact(Plane::InPlane, 10.0, 0.0, 0.0, 1)[0];
    for (n, documented) in [(4usize, 2.9e-3_f64), (8, 1.6e-4), (16, 6.6e-6)] {
        let err = (modal(Model::Stiffened, n, Plane::InPlane, 10.0, 0.0, 0.0, 1)[0].omega - ex) / ex;
        let half_unit = 0.05 * 10f64.powf(documented.log10().floor());
        println!("n = {n}: err {err:.3e}, documented {documented:e}");
        assert!((err - documented).abs() <= half_unit, "n = {n}: {err:e} vs documented {documented:e}");
    }
}

#[test]
fn linear_in_plane_diverges_exactly_above_the_exact_first_frequency() {
    for &(alpha, mu) in &[(0.0, 0.0), (0.0, 0.5), (1.0, 0.5), (2.0, 1.0), (0.0, 100.0)] {
        // Non-rotating: both planes coincide.
        let w0 = exact(Plane::OutOfPlane, 0.0, alpha, mu, 1)[0];
        // The static basis holds the exact eta = 0 modes, so the Linear
        // model's omega_1(0) equals the exact one to the exact solver's
        // 1e-10 target; a window of 1e-6 around it is far outside that.
        let below = modal(Model::Linear, 4, Plane::InPlane, w0 * (1.0 - 1e-6), alpha, mu, 1)[0];
        let above = modal(Model::Linear, 4, Plane::InPlane, w0 * (1.0 + 1e-6), alpha, mu, 1)[0];
        assert!(below.sigma == 0.0 && below.omega > 0.0, "alpha {alpha} mu {mu}: stable below: {below:?}");
        assert!(above.sigma > 0.0, "alpha {alpha} mu {mu}: diverges above omega_1(0) = {w0}: {above:?}");
        // Well above: sigma = sqrt(eta^2 - omega_1(0)^2).
        let eta = 2.0 * w0;
        let grow = modal(Model::Linear, 4, Plane::InPlane, eta, alpha, mu, 1)[0];
        let expected = (eta * eta - w0 * w0).sqrt();
        assert!((grow.sigma - expected).abs() <= 1e-8 * expected, "sigma {} vs {expected}", grow.sigma);
        // The Stiffened model at the same spin is stable and above the exact omega_1.
        let stiff = modal(Model::Stiffened, 4, Plane::InPlane, eta, alpha, mu, 1)[0];
        let ex = exact(Plane::InPlane, eta, alpha, mu, 1)[0];
        assert!(stiff.sigma == 0.0 && stiff.omega >= ex * (1.0 - 1e-10), "{stiff:?} vs exact {ex}");
    }
}
