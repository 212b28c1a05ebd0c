//! The inner product a chain's mode and the beam's are compared in: the
//! beam's kinetic energy, which on the chain's links is the chain's own
//! mass matrix (module docs of [`crate::modes`], step 3).
//!
//! A shape on the links is its node displacements `W_1..W_N` at the
//! hinges `xi_1..xi_{N-1}` and the free end (`W_0 = 0` at the first hinge:
//! the hub side is rigid), linear along each link. The metric is
//!
//! ```text
//! <u, v> = int m(xi) u(xi) v(xi) dxi + mu u(1) v(1)
//! ```
//!
//! over the links, `m` the beam's mass per length over the root's (linear
//! between a table's stations), `mu` its tip mass over `rhoA l`: a
//! tridiagonal `N x N` matrix, each link's `2 x 2` block integrated exactly
//! (a linear `m` times a product of two linear shapes is a cubic, which the
//! 2-point Gauss rule on each piece between stations integrates exactly,
//! [`flexhub_exact::Section::integrate`]).
//!
//! Why this metric: a rigid link's transverse kinetic energy is `int rhoA
//! w_dot^2` along it with `w` linear, so with its mass, centre and
//! transverse moment the integrals of the table's `rhoA` over its span
//! ([`crate::ChainSpec::table_segments`]; for a uniform beam the rod's
//! `m h^2 / 12`) this is the chain's own linearised mass matrix: exactly for
//! [`crate::Section::Line`], and within the cylinder's `(r/l)^2 / 4`
//! rotary inertia otherwise. The chain's modes are orthogonal in it (its
//! linearisation about steady spin is `M q'' + K q = 0`, symmetric, no
//! gyroscopic term), and so are the beam's modes in its continuous form
//! (the planar problem is self-adjoint with weight `m` and the tip mass's
//! boundary term). See the unit test that builds the chain's mass matrix
//! from its segments.

use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Problem, Section, SectionProblem};
use nalgebra::{Complex, DMatrix};

use crate::ChainError;

/// The beam's mass along its span, nondimensional: the metric a chain's
/// modes are compared in (module docs of [`crate::modes`], step 3).
#[derive(Debug, Clone, PartialEq)]
pub struct BeamMass {
    /// `m(xi)` (its mass column; the stiffness columns are unused).
    density: Section,
    /// Tip mass over `rhoA l` (root `rhoA` for a table).
    tip: f64,
}

impl BeamMass {
    /// The uniform beam of `problem` (`m = 1`, tip mass `mu`).
    ///
    /// # Errors
    /// [`ChainError::InvalidParameter`] for a negative or non-finite `mu`.
    pub fn of_problem(problem: &Problem) -> Result<Self, ChainError> {
        let tip = flexhub_check::non_negative("mu", problem.mu)?;
        Ok(Self { density: Section::uniform(1.0, 1.0, 1.0)?, tip })
    }

    /// The table of `problem` (its root-scaled mass column and `mu`).
    ///
    /// # Errors
    /// [`ChainError::Exact`] if the column is refused (it never is for a
    /// built problem).
    pub fn of_table(problem: &SectionProblem) -> Result<Self, ChainError> {
        let ones = vec![1.0; problem.stations().len()];
        let density = Section::new(problem.stations().to_vec(), problem.mass().to_vec(), ones.clone(), ones)?;
        Ok(Self { density, tip: problem.mu() })
    }

    /// The metric's matrix on the displacements of `nodes[1..]` (`nodes`
    /// the hinges then the free end, ascending; `W` at `nodes[0]` is 0).
    fn matrix(&self, nodes: &[f64]) -> DMatrix<f64> {
        let n = nodes.len() - 1;
        let rule = GaussLegendre::new(2);
        let mut m = DMatrix::zeros(n, n);
        for j in 0..n {
            let (a, b) = (nodes[j], nodes[j + 1]);
            let mut block = [[0.0; 2]; 2];
            self.density.integrate(a, b, &rule, |xi, w| {
                let t = (xi - a) / (b - a);
                let hat = [1.0 - t, t];
                let wm = w * self.density.mass_at(xi);
                for (r, row) in block.iter_mut().enumerate() {
                    for (c, v) in row.iter_mut().enumerate() {
                        *v += wm * hat[r] * hat[c];
                    }
                }
            });
            // Node j is unknown j - 1 (node 0 is fixed).
            for (r, row) in block.iter().enumerate() {
                for (c, v) in row.iter().enumerate() {
                    if let (Some(i), Some(k)) = ((j + r).checked_sub(1), (j + c).checked_sub(1)) {
                        m[(i, k)] += v;
                    }
                }
            }
        }
        m[(n - 1, n - 1)] += self.tip;
        m
    }
}

/// The metric on one chain's links (module docs).
pub(crate) struct Metric {
    /// Link lengths in `xi`.
    lengths: Vec<f64>,
    matrix: DMatrix<Complex<f64>>,
}

impl Metric {
    /// The metric of `mass` on the links between `nodes` (hinges then the
    /// free end, strictly ascending).
    pub(crate) fn new(mass: &BeamMass, nodes: &[f64]) -> Self {
        let lengths = nodes.windows(2).map(|w| w[1] - w[0]).collect();
        Self { lengths, matrix: mass.matrix(nodes).map(|x| Complex::new(x, 0.0)) }
    }

    /// Node displacements of the absolute link angles (or chord slopes)
    /// `psi`: `W_{j+1} = W_j + L_j psi_j`, `W_0 = 0`.
    pub(crate) fn displacements(&self, psi: &[Complex<f64>]) -> Vec<Complex<f64>> {
        let mut w = Complex::new(0.0, 0.0);
        psi.iter()
            .zip(&self.lengths)
            .map(|(p, &l)| {
                w += p * l;
                w
            })
            .collect()
    }

    /// `<a, b>` (conjugate-linear in `a`).
    fn inner(&self, a: &[Complex<f64>], b: &[Complex<f64>]) -> Complex<f64> {
        let n = a.len();
        let mut sum = Complex::new(0.0, 0.0);
        for (i, ai) in a.iter().enumerate() {
            // Tridiagonal: neighbours only.
            let lo = i.saturating_sub(1);
            for (k, bk) in b.iter().enumerate().take((i + 2).min(n)).skip(lo) {
                sum += ai.conj() * self.matrix[(i, k)] * bk;
            }
        }
        sum
    }

    /// The MAC of two shapes' displacements in the metric, `|<a, b>|^2 /
    /// (<a, a> <b, b>)`: `cos^2` of their Hermitian angle.
    pub(crate) fn mac(&self, a: &[Complex<f64>], b: &[Complex<f64>]) -> f64 {
        let (ab, aa, bb) = (self.inner(a, b), self.inner(a, a), self.inner(b, b));
        ab.norm_sqr() / (aa.re * bb.re)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ChainSpec, Plane, Section as LinkSection};

    /// The chain's own linearised mass matrix, from its segments, on the
    /// absolute link angles: a point of link `j` at `s` from its hinge
    /// moves `sum_{i<j} L_i psi_i + s psi_j`, so link `j` adds `m_j a a^T
    /// + I_j e_j e_j^T` with `a = (L_0, .., L_{j-1}, c_j, 0, ..)`, `c_j` its
    /// centre of mass from its hinge, `I_j` its transverse moment there.
    fn chain_mass_matrix(spec: &ChainSpec) -> DMatrix<f64> {
        let segments = spec.segments();
        let n = segments.len();
        let mut m = DMatrix::zeros(n, n);
        for (j, s) in segments.iter().enumerate() {
            let mut a = nalgebra::DVector::zeros(n);
            for (i, t) in segments.iter().enumerate().take(j) {
                a[i] = t.length;
            }
            a[j] = s.inertial.pos[0];
            m += &a * a.transpose() * s.inertial.mass;
            m[(j, j)] += s.inertial.diaginertia[1];
        }
        m
    }

    #[test]
    fn the_metric_is_the_chains_own_mass_matrix() {
        let table =
            Section::new(vec![0.0, 0.3, 1.0], vec![2.0, 1.5, 0.4], vec![1.0; 3], vec![1.0; 3]).unwrap();
        let beam = flexhub_exact::SectionBeam::new(table, 1.0, 0.2, 0.3).unwrap();
        let (m0, n) = (2.0, 7);
        let spec = ChainSpec::from_section_beam(Plane::OutOfPlane, n, &beam)
            .unwrap()
            .with_section(LinkSection::Line);
        let problem = SectionProblem::new(Plane::OutOfPlane, 0.0, 0.2, 0.3 / m0, beam.section()).unwrap();
        let nodes: Vec<f64> = (0..=n).map(|j| j as f64 / n as f64).collect();
        let metric = Metric::new(&BeamMass::of_table(&problem).unwrap(), &nodes);
        let chain = chain_mass_matrix(&spec);
        // The metric on angles: W = T psi, T lower triangular of the lengths.
        let t = DMatrix::from_fn(n, n, |i, k| if k <= i { 1.0 / n as f64 } else { 0.0 });
        let on_angles = t.transpose() * metric.matrix.map(|z| z.re) * &t;
        // The chain is in kg m^2 with l = 1: over the root's rhoA.
        let scale = chain.norm();
        let diff = (&chain / m0 - &on_angles).norm() / scale * m0;
        assert!(diff < 1e-13, "relative difference {diff:e}");
    }
}
