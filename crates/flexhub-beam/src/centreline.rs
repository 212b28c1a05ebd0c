//! The deformed centreline of a beam at equally spaced nodes: the one
//! table that rendering and contact geometry read.
//!
//! Nodes at `xi_j = j / S` (`j = 0..=S`) of the centreline (crate docs,
//! eq. K1) in the base frame,
//!
//! ```text
//! r_j = (R + l xi_j - s_j, sum_k phi_k(xi_j) q_yk, sum_k phi_k(xi_j) q_zk),     s_j = 1/2 (q_y^T D_j q_y + q_z^T D_j q_z)
//! D_j = (1/l) int_0^{xi_j} phi' phi'^T dxi                                                  (C1)
//! ```
//!
//! are exact for the beam's own shape functions: the tables `phi_k(xi_j)`
//! and `D_j` are computed once, `D_j` by an 8-point Gauss rule on each
//! segment (the shapes are smooth, so the rule's error is far below the
//! shapes' own accuracy). `D_S` is the beam's foreshortening matrix, so
//! the last node is the tip of [`FlexBeam::tip_deflection`].

use crate::{BeamError, FlexBeam};
use flexhub_exact::quadrature::GaussLegendre;
use nalgebra::Point3;

/// Largest segment count a [`CentrelineTable`] accepts.
pub const MAX_CENTRELINE_SEGMENTS: usize = 4096;
/// Tolerance on `|phi_k(1) - tip_k|` between the rebuilt shapes and the beam's matrices.
const TIP_MATCH: f64 = 1e-9;
/// Gauss points per segment for the foreshortening tables (C1).
const GAUSS_POINTS: usize = 8;

/// `phi_k(xi_j)` and `D_j` (C1) of one beam at `S + 1` equally spaced nodes.
#[derive(Debug, Clone)]
pub struct CentrelineTable {
    segments: usize,
    modes: usize,
    length: f64,
    hub_radius: f64,
    /// `phi_k(xi_j)`, (S + 1) x n, row `j` at `j * n`.
    phi: Vec<f64>,
    /// `D_j`, (S + 1) blocks of n x n (column-major) \[1/m\].
    fore: Vec<f64>,
}

impl CentrelineTable {
    /// The table of `beam` with `segments` segments (`segments + 1` nodes).
    /// Costly (it rebuilds the beam's shape functions): build once, then
    /// evaluate with [`Self::node`] for each state.
    ///
    /// # Errors
    /// [`BeamError::InvalidCount`] unless `1 <= segments <=`
    /// [`MAX_CENTRELINE_SEGMENTS`]; [`BeamError::ShapeMismatch`] if the
    /// rebuilt shapes do not reproduce the beam's tip values; errors of
    /// [`FlexBeam::shape_functions`].
    pub fn new(beam: &FlexBeam, segments: usize) -> Result<Self, BeamError> {
        if segments == 0 || segments > MAX_CENTRELINE_SEGMENTS {
            return Err(BeamError::InvalidCount {
                name: "segments",
                value: segments,
                reason: "must be in 1..=4096",
            });
        }
        let p = beam.parameters();
        let n = beam.modes();
        let mut shapes = beam.shape_functions()?;
        let mut out = Vec::with_capacity(n);
        shapes.eval(1.0, &mut out);
        let tip = &beam.matrices().tip;
        if let Some(k) = (0..n).find(|&k| (out[k][0] - tip[k]).abs() > TIP_MATCH * tip[k].abs().max(1.0)) {
            return Err(BeamError::ShapeMismatch { mode: k + 1 });
        }
        let s = segments;
        let mut phi = vec![0.0; (s + 1) * n];
        let mut fore = vec![0.0; (s + 1) * n * n];
        let rule = GaussLegendre::new(GAUSS_POINTS);
        let h = 1.0 / s as f64;
        let mut acc = vec![0.0; n * n];
        for j in 0..=s {
            let xi = j as f64 * h;
            shapes.eval(xi, &mut out);
            for k in 0..n {
                phi[j * n + k] = out[k][0];
            }
            fore[j * n * n..(j + 1) * n * n].copy_from_slice(&acc);
            if j < s {
                for (&x, &w) in rule.nodes.iter().zip(&rule.weights) {
                    shapes.eval(xi + x * h, &mut out);
                    for a in 0..n {
                        for b in 0..n {
                            acc[a + b * n] += w * h * out[a][1] * out[b][1] / p.length;
                        }
                    }
                }
            }
        }
        Ok(Self { segments: s, modes: n, length: p.length, hub_radius: p.hub_radius, phi, fore })
    }

    /// Number of segments `S` (the table has `S + 1` nodes).
    #[must_use]
    pub fn segments(&self) -> usize {
        self.segments
    }

    /// Modes per plane `n`.
    #[must_use]
    pub fn modes(&self) -> usize {
        self.modes
    }

    /// `phi_k(xi_j)` for `k < n` at node `j`.
    ///
    /// # Panics
    /// If `j > segments()`.
    #[must_use]
    pub fn phi(&self, j: usize) -> &[f64] {
        &self.phi[j * self.modes..(j + 1) * self.modes]
    }

    /// `D_j q_b` (C1) for one plane's block `q_b` (n entries), into `out` (n).
    ///
    /// # Panics
    /// If `j > segments()` or a slice is shorter than `n`.
    pub fn fore_times(&self, j: usize, q_b: &[f64], out: &mut [f64]) {
        let n = self.modes;
        let d = &self.fore[j * n * n..(j + 1) * n * n];
        for (a, o) in out.iter_mut().enumerate().take(n) {
            *o = (0..n).map(|b| d[a + b * n] * q_b[b]).sum();
        }
    }

    /// Node `j` (C1) in the base frame for modal coordinates
    /// `q = [q_y; q_z]` (2n entries) \[m\]. No allocation.
    ///
    /// # Panics
    /// If `j > segments()` or `q` has fewer than `2n` entries.
    #[must_use]
    pub fn node(&self, j: usize, q: &[f64]) -> Point3<f64> {
        let n = self.modes;
        let (qy, qz) = (&q[..n], &q[n..2 * n]);
        let row = self.phi(j);
        let v: f64 = row.iter().zip(qy).map(|(p, q)| p * q).sum();
        let w: f64 = row.iter().zip(qz).map(|(p, q)| p * q).sum();
        let d = &self.fore[j * n * n..(j + 1) * n * n];
        let mut fs = 0.0;
        for b in 0..n {
            for a in 0..n {
                fs += d[a + b * n] * (qy[a] * qy[b] + qz[a] * qz[b]);
            }
        }
        let xi = j as f64 / self.segments as f64;
        Point3::new(self.hub_radius + self.length * xi - 0.5 * fs, v, w)
    }

    /// Every node, root to tip, in the base frame for `q` \[m\].
    #[must_use]
    pub fn nodes(&self, q: &[f64]) -> Vec<Point3<f64>> {
        (0..=self.segments).map(|j| self.node(j, q)).collect()
    }
}

impl FlexBeam {
    /// `points >= 2` points of the deformed centreline at the current
    /// state, root to tip, in the base frame \[m\] (a [`CentrelineTable`]
    /// built for this call: keep a table to draw many states).
    ///
    /// # Errors
    /// As [`CentrelineTable::new`] with `points - 1` segments.
    pub fn centreline(&self, points: usize) -> Result<Vec<Point3<f64>>, BeamError> {
        let table = CentrelineTable::new(self, points.max(2) - 1)?;
        Ok(table.nodes(self.state().q.as_slice()))
    }
}
