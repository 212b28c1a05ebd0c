//! The independent reference for beams with a section table: the same
//! h-p finite elements ([`super::solve`]) on the variational form with a
//! variable section,
//!
//! ```text
//! K(u, v) = int e u'' v'' + eta^2 int g u' v',   M(u, v) = int m u v + mu u(1) v(1),
//! g(xi) = int_xi^1 m(t) (alpha + t) dt + mu (1 + alpha),
//! ```
//!
//! on a mesh whose breakpoints include every station (so `e`, `m` are
//! linear and `g` cubic on each element: the `p + 2`-point Gauss rules of
//! the assembly are exact). `g` is integrated here by a two-point Gauss
//! rule per segment (exact for the quadratic integrand), not by the
//! crate's closed form. Nothing is shared with `flexhub_exact::nonuniform`.

use super::{adapt, Adaptive, Beam, Mesh, Model};
use flexhub_exact::{Plane, Section};

/// A nondimensional beam with a section table (root-scaled, as the crate
/// documents `SectionProblem`), for the reference.
#[derive(Debug, Clone)]
pub struct Tapered {
    /// The groups, root-scaled: `eta`, hub radius over length, tip mass
    /// over root mass per length times length.
    pub groups: Beam,
    x: Vec<f64>,
    m: Vec<f64>,
    e: Vec<f64>,
    /// `g` at each station.
    tail: Vec<f64>,
}

/// `int_a^b m(t) (alpha + t) dt` for `m` linear from `ma` to `mb` (two-point Gauss).
fn segment_integral(a: f64, b: f64, ma: f64, mb: f64, alpha: f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    let r = 0.5 / 3f64.sqrt();
    let (h, mid) = (b - a, 0.5 * (a + b));
    let mut sum = 0.0;
    for t in [mid - r * h, mid + r * h] {
        let m = ma + (mb - ma) * (t - a) / h;
        sum += 0.5 * h * m * (alpha + t);
    }
    sum
}

impl Tapered {
    /// The beam of `section` bending in `plane` (edge column in-plane, flap out-of-plane).
    pub fn new(section: &Section, plane: Plane, eta: f64, alpha: f64, mu: f64) -> Self {
        let x = section.stations().to_vec();
        let (m, e) = section.root_scaled(plane);
        let n = x.len();
        let mut tail = vec![mu * (1.0 + alpha); n];
        for j in (0..n - 1).rev() {
            tail[j] = tail[j + 1] + segment_integral(x[j], x[j + 1], m[j], m[j + 1], alpha);
        }
        Self { groups: Beam::new(eta, alpha, mu), x, m, e, tail }
    }

    fn locate(&self, xi: f64) -> (usize, f64) {
        let j = self.x.partition_point(|&s| s <= xi).clamp(1, self.x.len() - 1) - 1;
        (j, (xi - self.x[j]) / (self.x[j + 1] - self.x[j]))
    }

    /// Every station interval split into `sub` equal elements, degree `p`.
    pub fn mesh(&self, sub: usize, p: usize) -> Mesh {
        let mut nodes = vec![0.0];
        for w in self.x.windows(2) {
            for i in 1..=sub {
                nodes.push(w[0] + (w[1] - w[0]) * i as f64 / sub as f64);
            }
        }
        *nodes.last_mut().unwrap() = 1.0;
        Mesh { nodes, p }
    }
}

impl Model for Tapered {
    fn groups(&self) -> Beam {
        self.groups
    }
    fn coefficients(&self, xi: f64) -> [f64; 3] {
        let (j, t) = self.locate(xi);
        let e = self.e[j] + t * (self.e[j + 1] - self.e[j]);
        let m = self.m[j] + t * (self.m[j + 1] - self.m[j]);
        let g = self.tail[j + 1] + segment_integral(xi, self.x[j + 1], m, self.m[j + 1], self.groups.alpha);
        [e, m, g]
    }
}

/// First degree of [`section_adaptive`] (the mesh already resolves the table).
pub const P_START_SECTION: usize = 5;

/// The h-p reference on the station mesh (`sub` elements per station
/// interval), `p` raised from [`P_START_SECTION`] until the first `modes`
/// eigenvalues change by less than `tol` between levels.
pub fn section_adaptive(
    beam: &Tapered,
    plane: Plane,
    modes: usize,
    tol: f64,
    p_max: usize,
    sub: usize,
) -> Adaptive {
    adapt(beam, plane, modes, tol, (P_START_SECTION, p_max), |p| beam.mesh(sub, p))
}
