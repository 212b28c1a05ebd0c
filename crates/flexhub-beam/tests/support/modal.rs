//! The Stiffened model's modal analysis on a uniform beam, as the
//! convergence tests call it (`convergence.rs`, `high_eta.rs`).

use flexhub_beam::{modal_eigen, Basis, ModalEigen, ModalRequest, Model, Plane};

/// The first `modes` eigenvalues of the Stiffened model on `basis` with
/// `n` shapes, in `plane`, at `(eta, alpha, mu)`.
pub fn stiffened(
    basis: Basis,
    n: usize,
    plane: Plane,
    (eta, alpha, mu): (f64, f64, f64),
    modes: usize,
) -> Vec<ModalEigen> {
    let mut r = ModalRequest::new(plane, eta);
    r.model = Model::Stiffened;
    r.basis = basis;
    r.n = n;
    r.alpha = alpha;
    r.mu = mu;
    r.modes = modes;
    modal_eigen(&r).expect("modal analysis")
}
