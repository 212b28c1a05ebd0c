//! Test support: an **independent** solver for the seed model, written
//! from the variational form only (no code shared with the crate's series,
//! compound or shape modules), plus small closed-form helpers.
//!
//! # The variational form
//!
//! Multiplying the mode equation by a test function and integrating by
//! parts twice, with `phi(0) = phi'(0) = 0` imposed on the trial space
//! and the free-end conditions arising naturally, gives the Rayleigh
//! quotient in the shared eigenvalue `s = omega_out^2`:
//!
//! ```text
//! K(u, v) = int u'' v'' + eta^2 int g u' v'
//! M(u, v) = int u v + mu u(1) v(1)
//! g(xi)   = alpha (1 - xi) + (1 - xi^2)/2 + mu (1 + alpha)
//! ```
//!
//! and, in-plane, `omega_in^2 = s - eta^2`, i.e. the shifted stiffness
//! `K_in(u, v) = K(u, v) - eta^2 M(u, v)` (the centrifugal softening of
//! the beam and of the tip mass), assembled at the integrand level.
//!
//! # The discretisation (h-p finite elements; one element = global Ritz)
//!
//! On an element `[a, b]` of width `h`, with `t in [-1, 1]` and
//! `xi = a + h (t + 1)/2`, the local space of degree `p` is spanned by
//!
//! * the four cubic Hermite functions (value and slope at both ends),
//!   glued C1 across elements, and
//! * the bubbles `B_k`, `k = 2..=p-2`, with `B_k'' = P_k(t)` (Legendre),
//!   `B_k = (h^2/4) I2_k(t)`: they vanish with their slope at both ends and
//!   are mutually orthogonal in `int u'' v''` and orthogonal to the
//!   Hermite cubics (whose second derivative is linear), so the bending
//!   part is diagonal on them: the basis is well conditioned.
//!
//! With a single element `[0, 1]` and the clamp removing the two dofs at
//! `xi = 0`, this is exactly the global Ritz basis `phi_j'' = P_j(2 xi - 1)`,
//! `phi_j(0) = phi_j'(0) = 0` (`j >= 2` are the bubbles, and the two
//! remaining Hermite functions span the same space as `phi_0`, `phi_1`).
//!
//! Integrals are by Gauss-Legendre rules exact for the polynomial degree
//! (integrands have degree `<= 2p`, `p + 2` points are used). The
//! generalized eigenproblem `K x = lambda M x` is reduced with the
//! Cholesky factor of the (Jacobi-scaled) **stiffness** `K = L L^T`:
//! `L^-1 M L^-T y = (1/lambda) y`. The wanted low modes are then the
//! *largest* eigenvalues of a matrix of norm `1/lambda_1`, so their
//! absolute rounding error is `~ eps / lambda_1` and the relative error of
//! `lambda_k` is `~ eps lambda_k / lambda_1`, however ill-conditioned the
//! mass matrix of a high-degree basis is.
//!
//! # Meshes
//!
//! At large `eta` the modes have boundary layers: at the clamp (width
//! `delta_0 = 1 / (eta sqrt(g(0)))`, where the string-like outer
//! solution cannot meet `phi'(0) = 0`) and at the tip (width set by
//! `L^2 eta^2 (g(1) + (1 + alpha) L) = 1`, where `phi''(1) = 0` must be
//! met). Following Schwab & Suri's result for boundary layers in the p/h-p
//! version, one element of width `~ p delta` at each end suffices for
//! robust exponential convergence; [`Mesh::graded`] puts one there and
//! grows the widths geometrically (ratio 1/SIGMA) to a uniform interior.

#![allow(dead_code)]
// Index loops mirror the element/mode formulas they implement.
#![allow(clippy::needless_range_loop)]

pub mod tapered;

use flexhub_exact::Plane;
use nalgebra::{DMatrix, SymmetricEigen};

// ---------------------------------------------------------------------------
// Quadrature and Legendre polynomials
// ---------------------------------------------------------------------------

/// Gauss-Legendre rule on `[-1, 1]`.
#[derive(Debug, Clone)]
pub struct Gauss {
    /// Nodes, ascending.
    pub x: Vec<f64>,
    /// Weights (sum 2).
    pub w: Vec<f64>,
}

/// `(P_n(x), P_n'(x))` by the three-term recurrence.
fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1), fine at interior nodes.
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// Gauss-Legendre nodes by Golub-Welsch (eigenvalues of the Jacobi
/// matrix), polished by Newton on `P_n`; weights `2 / ((1-x^2) P_n'^2)`.
pub fn gauss(n: usize) -> Gauss {
    assert!(n >= 1);
    let mut j = DMatrix::<f64>::zeros(n, n);
    for k in 1..n {
        let kf = k as f64;
        let b = kf / (4.0 * kf * kf - 1.0).sqrt();
        j[(k - 1, k)] = b;
        j[(k, k - 1)] = b;
    }
    let mut x: Vec<f64> = SymmetricEigen::new(j).eigenvalues.iter().copied().collect();
    x.sort_by(f64::total_cmp);
    let mut w = vec![0.0; n];
    for (xi, wi) in x.iter_mut().zip(w.iter_mut()) {
        if n == 1 {
            *xi = 0.0;
            *wi = 2.0;
            continue;
        }
        for _ in 0..3 {
            let (p, d) = legendre_and_derivative(n, *xi);
            *xi -= p / d;
        }
        let (_, d) = legendre_and_derivative(n, *xi);
        *wi = 2.0 / ((1.0 - *xi * *xi) * d * d);
    }
    Gauss { x, w }
}

/// `P_0(t) ..= P_n(t)`.
fn legendre_all(n: usize, t: f64, out: &mut Vec<f64>) {
    out.clear();
    out.push(1.0);
    if n >= 1 {
        out.push(t);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * t * out[out.len() - 1] - (k - 1.0) * out[out.len() - 2]) / k;
        out.push(p2);
    }
}

// ---------------------------------------------------------------------------
// Local shape functions
// ---------------------------------------------------------------------------

/// Values `(u, u', u'')` (derivatives in `xi`) of the `p - 3 + 4` local
/// functions of an element of width `h` at local `t`:
/// order `[v_a, theta_a, v_b, theta_b, B_2, ..., B_{p-2}]`.
fn local_functions(p: usize, h: f64, t: f64, leg: &mut Vec<f64>, out: &mut Vec<[f64; 3]>) {
    out.clear();
    let s = 0.5 * (t + 1.0);
    // Hermite cubics in s (d/dxi = (1/h) d/ds).
    let (s2, s3) = (s * s, s * s * s);
    out.push([2.0 * s3 - 3.0 * s2 + 1.0, (6.0 * s2 - 6.0 * s) / h, (12.0 * s - 6.0) / (h * h)]);
    out.push([h * (s3 - 2.0 * s2 + s), 3.0 * s2 - 4.0 * s + 1.0, (6.0 * s - 4.0) / h]);
    out.push([-2.0 * s3 + 3.0 * s2, (-6.0 * s2 + 6.0 * s) / h, (-12.0 * s + 6.0) / (h * h)]);
    out.push([h * (s3 - s2), 3.0 * s2 - 2.0 * s, (6.0 * s - 2.0) / h]);
    if p < 4 {
        return;
    }
    // Bubbles: I1_m = int_{-1}^t P_m = (P_{m+1} - P_{m-1}) / (2m + 1),
    // I2_k = int_{-1}^t I1_k = (I1_{k+1} - I1_{k-1}) / (2k + 1).
    legendre_all(p, t, leg);
    let i1 = |m: usize| (leg[m + 1] - leg[m - 1]) / (2.0 * m as f64 + 1.0);
    for k in 2..=p - 2 {
        let i2 = (i1(k + 1) - i1(k - 1)) / (2.0 * k as f64 + 1.0);
        out.push([0.25 * h * h * i2, 0.5 * h * i1(k), leg[k]]);
    }
}

// ---------------------------------------------------------------------------
// Problem data, mesh, assembly
// ---------------------------------------------------------------------------

/// The three nondimensional groups of the seed model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Beam {
    /// Rotation parameter.
    pub eta: f64,
    /// Hub radius over length.
    pub alpha: f64,
    /// Tip mass over beam mass.
    pub mu: f64,
}

impl Beam {
    /// Convenience constructor.
    pub fn new(eta: f64, alpha: f64, mu: f64) -> Self {
        Self { eta, alpha, mu }
    }
    /// Centrifugal tension profile.
    pub fn g(&self, xi: f64) -> f64 {
        self.alpha * (1.0 - xi) + 0.5 * (1.0 - xi * xi) + self.mu * (1.0 + self.alpha)
    }
    /// Boundary-layer width at the clamp (infinite without rotation).
    pub fn clamp_layer(&self) -> f64 {
        1.0 / (self.eta * self.g(0.0).sqrt())
    }
    /// Boundary-layer width at the tip: root of
    /// `L^2 eta^2 (g(1) + (1 + alpha) L) = 1` (by bisection on log L).
    pub fn tip_layer(&self) -> f64 {
        if self.eta == 0.0 {
            return f64::INFINITY;
        }
        let e2 = self.eta * self.eta;
        let f = |l: f64| l * l * e2 * (self.g(1.0) + (1.0 + self.alpha) * l) - 1.0;
        let (mut lo, mut hi) = (1e-12_f64, 1e6_f64);
        for _ in 0..200 {
            let mid = (lo * hi).sqrt();
            if f(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        hi
    }
}

/// What the assembly needs of a beam: its three groups (the rotation
/// parameter, the tip mass) and the coefficients `[e, m, g]` (stiffness,
/// mass per length and tension profile, nondimensional) at `xi`.
pub trait Model {
    /// The nondimensional groups (root values for a section table).
    fn groups(&self) -> Beam;
    /// `[e(xi), m(xi), g(xi)]`.
    fn coefficients(&self, xi: f64) -> [f64; 3];
    /// Rotation parameter.
    fn eta(&self) -> f64 {
        self.groups().eta
    }
    /// Tip mass ratio.
    fn mu(&self) -> f64 {
        self.groups().mu
    }
}

impl Model for Beam {
    fn groups(&self) -> Beam {
        *self
    }
    fn coefficients(&self, xi: f64) -> [f64; 3] {
        [1.0, 1.0, self.g(xi)]
    }
}

/// Ratio between the widths of neighbouring graded elements.
pub const SIGMA: f64 = 0.35;

/// Element breakpoints `0 = x_0 < ... < x_E = 1` and the degree per element.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Breakpoints.
    pub nodes: Vec<f64>,
    /// Polynomial degree on every element (>= 3).
    pub p: usize,
}

impl Mesh {
    /// One element: the global Ritz method of degree `p` (`p - 1` dofs).
    pub fn single(p: usize) -> Self {
        Self { nodes: vec![0.0, 1.0], p }
    }

    /// Schwab-Suri-type boundary-layer mesh of degree `p`: an element of
    /// width `layer delta` at each end whose layer is thinner than the
    /// interior element size `1 / interior`, widths growing by `1/SIGMA`
    /// into a uniform interior. The breakpoints do not depend on `p`, so
    /// raising `p` on them gives nested spaces (monotone Ritz values).
    pub fn graded(beam: &Beam, interior: usize, p: usize, layer: f64) -> Self {
        let big = 1.0 / interior as f64;
        let end_widths = |delta: f64| -> Vec<f64> {
            let mut w = Vec::new();
            let mut cur = layer * delta;
            while cur < SIGMA * big {
                w.push(cur);
                cur /= SIGMA;
            }
            w
        };
        let left = end_widths(beam.clamp_layer());
        let right = end_widths(beam.tip_layer());
        let mut nodes = vec![0.0];
        let mut x = 0.0;
        for w in &left {
            x += w;
            nodes.push(x);
        }
        let mut tail = vec![1.0];
        let mut y = 1.0;
        for w in &right {
            y -= w;
            tail.push(y);
        }
        let (a, b) = (x, y);
        let n_mid = (((b - a) / big).ceil() as usize).max(1);
        for i in 1..n_mid {
            nodes.push(a + (b - a) * i as f64 / n_mid as f64);
        }
        tail.reverse();
        nodes.extend(tail);
        Self { nodes, p }
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.nodes.len() - 1
    }

    /// Number of unknowns after the clamp.
    pub fn dofs(&self) -> usize {
        2 * self.elements() + self.elements() * (self.p - 3)
    }

    /// Global index of local function `i` of element `e` (`None`: clamped).
    fn global(&self, e: usize, i: usize) -> Option<usize> {
        let ne = self.elements();
        let node_dof =
            |node: usize, which: usize| -> Option<usize> { (node > 0).then(|| 2 * (node - 1) + which) };
        match i {
            0 => node_dof(e, 0),
            1 => node_dof(e, 1),
            2 => node_dof(e + 1, 0),
            3 => node_dof(e + 1, 1),
            k => Some(2 * ne + e * (self.p - 3) + (k - 4)),
        }
    }
}

/// One Gauss point of a mesh: its element, the element's length `h`,
/// the reference coordinate `t` in `[-1, 1]`, the point `xi` and its
/// weight `w` (the Gauss weight times `h / 2`).
struct QuadPoint {
    element: usize,
    h: f64,
    t: f64,
    xi: f64,
    w: f64,
}

impl Mesh {
    /// Every element's `p + 2` Gauss points (exact for degree `2p`), element by element.
    fn quadrature(&self) -> Vec<QuadPoint> {
        let q = gauss(self.p + 2);
        let mut points = Vec::with_capacity(self.elements() * q.x.len());
        for element in 0..self.elements() {
            let (a, b) = (self.nodes[element], self.nodes[element + 1]);
            let h = b - a;
            for (&t, &wt) in q.x.iter().zip(&q.w) {
                points.push(QuadPoint { element, h, t, xi: a + 0.5 * h * (t + 1.0), w: 0.5 * h * wt });
            }
        }
        points
    }
}

/// Assembled stiffness and mass for `plane` (in-plane: shifted stiffness).
fn assemble(beam: &impl Model, plane: Plane, mesh: &Mesh) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = mesh.dofs();
    let p = mesh.p;
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut m = DMatrix::<f64>::zeros(n, n);
    let e2 = beam.eta() * beam.eta();
    let shift = match plane {
        Plane::OutOfPlane => 0.0,
        Plane::InPlane => e2,
    };
    let (mut leg, mut f) = (Vec::new(), Vec::new());
    let nl = p + 1;
    let idx: Vec<Vec<Option<usize>>> =
        (0..mesh.elements()).map(|e| (0..nl).map(|i| mesh.global(e, i)).collect()).collect();
    for QuadPoint { element: e, h, t, xi, w } in mesh.quadrature() {
        let [stiff, line_mass, g] = beam.coefficients(xi);
        let tension = e2 * g;
        local_functions(p, h, t, &mut leg, &mut f);
        for i in 0..nl {
            let Some(gi) = idx[e][i] else { continue };
            for j in 0..nl {
                let Some(gj) = idx[e][j] else { continue };
                let mass = line_mass * (f[i][0] * f[j][0]);
                k[(gi, gj)] += w * (stiff * f[i][2] * f[j][2] + tension * f[i][1] * f[j][1] - shift * mass);
                m[(gi, gj)] += w * mass;
            }
        }
    }
    // Tip mass: the value dof of the last node is phi(1).
    let tip = 2 * (mesh.elements() - 1);
    m[(tip, tip)] += beam.mu();
    k[(tip, tip)] -= shift * beam.mu();
    (k, m)
}

/// Result of one discrete solve.
#[derive(Debug, Clone)]
pub struct RitzSolution {
    /// Mesh used.
    pub mesh: Mesh,
    /// Plane of `lambda`.
    pub plane: Plane,
    /// Eigenvalues `omega^2` in `plane`, ascending (first `modes`).
    pub lambda: Vec<f64>,
    /// Coefficient vectors (unscaled basis), one per mode.
    pub vectors: Vec<Vec<f64>>,
}

impl RitzSolution {
    /// Frequencies in `plane`.
    pub fn omega(&self) -> Vec<f64> {
        self.lambda.iter().map(|l| l.sqrt()).collect()
    }

    /// `(phi, phi', phi'')` of mode `k` (1-based) at `xi`, unnormalised.
    pub fn eval_raw(&self, k: usize, xi: f64) -> [f64; 3] {
        let mesh = &self.mesh;
        let e = mesh.nodes.partition_point(|&x| x <= xi).clamp(1, mesh.elements()) - 1;
        let (a, b) = (mesh.nodes[e], mesh.nodes[e + 1]);
        let h = b - a;
        let t = (2.0 * (xi - a) / h - 1.0).clamp(-1.0, 1.0);
        let (mut leg, mut f) = (Vec::new(), Vec::new());
        local_functions(mesh.p, h, t, &mut leg, &mut f);
        let c = &self.vectors[k - 1];
        let mut out = [0.0; 3];
        for (i, fi) in f.iter().enumerate() {
            if let Some(g) = mesh.global(e, i) {
                for d in 0..3 {
                    out[d] += c[g] * fi[d];
                }
            }
        }
        out
    }

    /// Mode `k` normalised like the crate's (max |phi| = 1 located by a
    /// dense scan refined by golden-section, phi(1) > 0): returns a closure.
    pub fn normalised(&self, k: usize) -> impl Fn(f64) -> [f64; 3] + '_ {
        let n = 4000;
        let mut best = (0.0, 0.0_f64);
        for i in 0..=n {
            let x = i as f64 / n as f64;
            let v = self.eval_raw(k, x)[0].abs();
            if v > best.1 {
                best = (x, v);
            }
        }
        // Golden-section refinement of max |phi| around the best sample.
        let (mut lo, mut hi) = ((best.0 - 1.0 / n as f64).max(0.0), (best.0 + 1.0 / n as f64).min(1.0));
        let gr = 0.5 * (5.0_f64.sqrt() - 1.0);
        for _ in 0..80 {
            let (c, d) = (hi - gr * (hi - lo), lo + gr * (hi - lo));
            if self.eval_raw(k, c)[0].abs() > self.eval_raw(k, d)[0].abs() {
                hi = d;
            } else {
                lo = c;
            }
        }
        let peak = best.1.max(self.eval_raw(k, 0.5 * (lo + hi))[0].abs());
        let tip = self.eval_raw(k, 1.0)[0];
        let scale = tip.signum() / peak;
        move |xi| self.eval_raw(k, xi).map(|v| v * scale)
    }
}

/// Solves the discrete eigenproblem on `mesh`, first `modes` eigenvalues.
pub fn solve(beam: &impl Model, plane: Plane, mesh: &Mesh, modes: usize) -> RitzSolution {
    let (k, m) = assemble(beam, plane, mesh);
    let n = k.nrows();
    assert!(n >= modes, "basis of {n} functions cannot give {modes} modes");
    // Jacobi scaling D K D with D = diag(K)^-1/2.
    let d: Vec<f64> = (0..n).map(|i| 1.0 / k[(i, i)].sqrt()).collect();
    let ks = DMatrix::from_fn(n, n, |i, j| k[(i, j)] * d[i] * d[j]);
    let ms = DMatrix::from_fn(n, n, |i, j| m[(i, j)] * d[i] * d[j]);
    let l = ks.clone().cholesky().expect("stiffness is positive definite").l();
    let x = l.solve_lower_triangular(&ms).expect("non-singular L");
    let c = l.solve_lower_triangular(&x.transpose()).expect("non-singular L");
    let c = (&c + c.transpose()) * 0.5;
    let eig = SymmetricEigen::new(c);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let lt = l.transpose();
    let mut sol = RitzSolution {
        mesh: mesh.clone(),
        plane,
        lambda: Vec::with_capacity(modes),
        vectors: Vec::with_capacity(modes),
    };
    for &i in order.iter().take(modes) {
        let y = eig.eigenvectors.column(i).into_owned();
        let z = lt.solve_upper_triangular(&y).expect("non-singular L");
        let mut x = z;
        // The reduced matrix gives lambda_k to ~ eps lambda_k / lambda_1 only
        // (absolute error eps * its norm 1/lambda_1), too coarse when a heavy
        // tip mass makes lambda_1 small. Two steps of inverse iteration with
        // the estimate as shift, then the Rayleigh quotient by quadrature of
        // the (pointwise non-negative) energy densities: relative error ~ eps.
        let shift = 1.0 / eig.eigenvalues[i];
        let lu = (&ks - &ms * shift).lu();
        for _ in 0..2 {
            let rhs = &ms * &x;
            if let Some(next) = lu.solve(&rhs) {
                let norm = next.norm();
                if norm.is_finite() && norm > 0.0 {
                    x = next / norm;
                }
            }
        }
        sol.vectors.push((0..n).map(|j| x[j] * d[j]).collect());
        let k_idx = sol.vectors.len();
        let (stiff, mass) = sol.energies(beam, k_idx);
        sol.lambda.push(stiff / mass);
    }
    // Refinement may reorder nearly equal values in principle; keep ascending.
    let mut pairs: Vec<(f64, Vec<f64>)> = sol.lambda.drain(..).zip(sol.vectors.drain(..)).collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (l, v) in pairs {
        sol.lambda.push(l);
        sol.vectors.push(v);
    }
    sol
}

impl RitzSolution {
    /// `(K(u, u), M(u, u))` of mode `k` by Gauss quadrature of the energy
    /// densities on every element (`p + 2` points: exact for degree `2p`);
    /// in-plane `K_in = K - eta^2 M`.
    pub fn energies(&self, beam: &impl Model, k: usize) -> (f64, f64) {
        let e2 = beam.eta() * beam.eta();
        let (mut bend, mut tens, mut mass) = (0.0, 0.0, 0.0);
        for QuadPoint { xi, w, .. } in self.mesh.quadrature() {
            let [u, u1, u2] = self.eval_raw(k, xi);
            let [stiff, line_mass, g] = beam.coefficients(xi);
            bend += w * stiff * u2 * u2;
            tens += w * g * u1 * u1;
            mass += w * line_mass * u * u;
        }
        let tip = self.eval_raw(k, 1.0)[0];
        mass += beam.mu() * tip * tip;
        let stiff = bend + e2 * tens;
        match self.plane {
            Plane::OutOfPlane => (stiff, mass),
            Plane::InPlane => (stiff - e2 * mass, mass),
        }
    }
}

/// Outcome of an adaptive solve.
#[derive(Debug, Clone)]
pub struct Adaptive {
    /// Final (finest) solution.
    pub solution: RitzSolution,
    /// Largest relative change of the first `modes` eigenvalues between
    /// the last two levels.
    pub last_change: f64,
    /// Whether `last_change < tol`.
    pub converged: bool,
}

/// Global Ritz with `N = p - 1` functions, `p` raised by `step` until the
/// first `modes` eigenvalues change by less than `tol` (relative) or
/// `p > p_max`.
pub fn ritz_adaptive(beam: &Beam, plane: Plane, modes: usize, tol: f64, p_max: usize) -> Adaptive {
    adapt(beam, plane, modes, tol, (P_START, p_max), Mesh::single)
}

/// Boundary-layer h-p FEM, `p` raised until converged as in [`ritz_adaptive`].
pub fn fem_adaptive(beam: &Beam, plane: Plane, modes: usize, tol: f64, p_max: usize) -> Adaptive {
    adapt(beam, plane, modes, tol, (P_START, p_max), |p| Mesh::graded(beam, INTERIOR, p, LAYER))
}

/// Uniform interior elements of the h-p mesh.
pub const INTERIOR: usize = 4;
/// Width of the end element in units of the layer width `delta` (Schwab
/// and Suri: `O(p delta)`, here for the degrees `p ~ 10-30` used).
pub const LAYER: f64 = 8.0;

/// Raises `p` from `p_start` on the meshes `mesh(p)` until the first
/// `modes` eigenvalues change by less than `tol` (relative) or `p > p_max`.
pub fn adapt(
    beam: &impl Model,
    plane: Plane,
    modes: usize,
    tol: f64,
    (p_start, p_max): (usize, usize),
    mesh: impl Fn(usize) -> Mesh,
) -> Adaptive {
    let mut p = p_start;
    let mut prev = solve(beam, plane, &mesh(p), modes);
    loop {
        // Small steps while cheap, then about 20 % per level.
        let next_p = p + (p / 5).max(2);
        let next = solve(beam, plane, &mesh(next_p), modes);
        // In-plane, omega_in^2 = s - eta^2 can be ~1e-4 s (heavy tip mass,
        // eta = 1000), and no f64 method working with energies resolves it
        // better than ~eps s; so the change is measured against
        // max(omega_in^2, 1e-3 s): still <= 1e-12 * 1e-3 s, i.e. far below
        // the 1e-8 being confirmed, wherever omega_in^2 >= 1e-7 s.
        let shift = if plane == Plane::InPlane { beam.eta() * beam.eta() } else { 0.0 };
        let change = prev
            .lambda
            .iter()
            .zip(&next.lambda)
            .map(|(a, b)| (a - b).abs() / b.abs().max(1e-3 * (b + shift)))
            .fold(0.0, f64::max);
        if change < tol || next_p >= p_max {
            return Adaptive { solution: next, last_change: change, converged: change < tol };
        }
        p = next_p;
        prev = next;
    }
}

/// First degree tried by the adaptive solvers (enough for mode 10 to be
/// represented on one element: 11 functions).
pub const P_START: usize = 12;

// ---------------------------------------------------------------------------
// Closed forms
// ---------------------------------------------------------------------------

/// Characteristic function of the non-rotating cantilever with tip mass
/// ratio `mu` in `b = s^(1/4)`, divided by `cosh b` to stay O(1):
/// `(1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b)) / cosh b`.
pub fn tip_mass_characteristic(mu: f64, b: f64) -> f64 {
    let (c, s) = (b.cos(), b.sin());
    let sech = 1.0 / b.cosh();
    let tanh = b.tanh();
    sech + c + mu * b * (c * tanh - s)
}

/// Roots `b_1 < b_2 < ...` of [`tip_mass_characteristic`]: scan in steps
/// of 0.01 then bisection to the last bit (interval width `<= 1e-15 b`).
pub fn tip_mass_roots(mu: f64, count: usize) -> Vec<f64> {
    let f = |b: f64| tip_mass_characteristic(mu, b);
    let mut roots = Vec::new();
    let mut a = 1e-3;
    let mut fa = f(a);
    while roots.len() < count {
        let b = a + 0.01;
        let fb = f(b);
        if fa == 0.0 || fa.signum() != fb.signum() {
            let (mut lo, mut hi, mut flo) = (a, b, fa);
            while hi - lo > 1e-15 * hi {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let fm = f(mid);
                if fm.signum() == flo.signum() && fm != 0.0 {
                    lo = mid;
                    flo = fm;
                } else {
                    hi = mid;
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        a = b;
        fa = fb;
    }
    roots
}

/// Relative difference `|a - b| / |b|`.
pub fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}
