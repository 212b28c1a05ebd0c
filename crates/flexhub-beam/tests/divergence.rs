//! Invariant: the conventional Linear model softens the in-plane stiffness
//! by `Omega^2 M` without the compensating geometric stiffness, so its first
//! in-plane eigenvalue is `s_1 = omega_1(0)^2 - eta^2`: it diverges
//! (`sigma > 0`) exactly when `eta` exceeds the first non-rotating
//! frequency (3.5160 for `alpha = mu = 0`, seed section 1). The Stiffened
//! model and the out-of-plane Linear model never diverge.

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

use flexhub_beam::{modal_eigen, Basis, ModalRequest, Model, Plane};
use flexhub_exact::{frequencies, Problem};

fn first(model: Model, plane: Plane, eta: f64, alpha: f64, mu: f64) -> flexhub_beam::ModalEigen {
    let mut r = ModalRequest::new(plane, eta);
    r.model = model;
    r.basis = Basis::Static;
    r.n = 4;
    r.alpha = alpha;
    r.mu = mu;
    r.modes = 1;
    modal_eigen(&r).unwrap()[0]
}

#[test]
fn linear_in_plane_divergence_onset_is_the_first_static_frequency() {
    for &(alpha, mu) in &[(0.0, 0.0), (1.0, 0.0), (0.0, 0.5), (2.0, 1.0)] {
        let exact =
            frequencies(&Problem::new(Plane::OutOfPlane, 0.0, alpha, mu).unwrap(), 1).unwrap().omega[0];
        // Bisection on "diverges" over eta in [0, 2 exact].
        let (mut lo, mut hi) = (0.0, 2.0 * exact);
        assert!(first(Model::Linear, Plane::InPlane, hi, alpha, mu).sigma > 0.0);
        while hi - lo > 1e-9 {
            let mid = 0.5 * (lo + hi);
            if first(Model::Linear, Plane::InPlane, mid, alpha, mu).sigma > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        println!("alpha {alpha} mu {mu}: onset {lo:.10}, exact omega_1(0) {exact:.10}");
        assert!((lo - exact).abs() < 1e-6, "onset {lo} vs {exact}");
        if alpha == 0.0 && mu == 0.0 {
            assert!((lo - 3.5160).abs() < 5e-5);
        }
        // Growth rate above onset: sigma = sqrt(eta^2 - omega_1^2).
        let eta = 1.5 * exact;
        let e = first(Model::Linear, Plane::InPlane, eta, alpha, mu);
        let want = (eta * eta - exact * exact).sqrt();
        assert!((e.sigma - want).abs() < 1e-8 * want, "{} vs {want}", e.sigma);
    }
}

#[test]
fn stiffened_and_out_of_plane_linear_never_diverge() {
    for &(alpha, mu) in &[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] {
        for &eta in &[1.0, 3.0, 3.6, 5.0, 10.0, 50.0, 200.0] {
            for plane in [Plane::InPlane, Plane::OutOfPlane] {
                let s = first(Model::Stiffened, plane, eta, alpha, mu);
                assert!(s.sigma == 0.0 && s.omega > 0.0, "stiffened {plane:?} eta {eta}: {s:?}");
            }
            let l = first(Model::Linear, Plane::OutOfPlane, eta, alpha, mu);
            assert!(l.sigma == 0.0, "linear out-of-plane eta {eta}: {l:?}");
        }
    }
}
