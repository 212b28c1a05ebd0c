//! Gauss-Legendre quadrature on `[0, 1]`.

use crate::ExactError;

/// Largest point count [`GaussLegendre::try_new`] accepts (the Newton
/// iteration is O(n^2) per rule).
pub const MAX_POINTS: usize = 10_000;

/// Gauss-Legendre rule with `n` points on `[0, 1]`.
#[derive(Debug, Clone)]
pub struct GaussLegendre {
    /// Nodes in `(0, 1)`, ascending.
    pub nodes: Vec<f64>,
    /// Weights, summing to 1.
    pub weights: Vec<f64>,
}

impl GaussLegendre {
    /// [`GaussLegendre::new`] for a point count fed by a user.
    ///
    /// # Errors
    /// [`ExactError::InvalidCount`] for `n == 0` or `n` above 10 000.
    pub fn try_new(n: usize) -> Result<Self, ExactError> {
        if n == 0 || n > MAX_POINTS {
            return Err(ExactError::InvalidCount {
                name: "quadrature points",
                value: n,
                reason: "must be between 1 and 10000",
            });
        }
        Ok(Self::new(n))
    }

    /// Nodes by Newton's method on `P_n` from Tricomi's initial guesses.
    ///
    /// # Panics
    /// If `n == 0` (a bug in the caller: the crates pass constants; use
    /// [`GaussLegendre::try_new`] for a count fed by a user).
    #[must_use]
    pub fn new(n: usize) -> Self {
        assert!(n > 0, "a quadrature rule needs at least one point");
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        let nf = n as f64;
        for i in 0..n {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
                let p = if n == 1 { x } else { p1 };
                let pm = if n == 1 { 1.0 } else { p0 };
                dp = nf * (x * p - pm) / (x * x - 1.0);
                let dx = p / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            // Map from [-1, 1] to [0, 1].
            nodes[n - 1 - i] = 0.5 * (x + 1.0);
            weights[n - 1 - i] = 1.0 / ((1.0 - x * x) * dp * dp);
        }
        Self { nodes, weights }
    }

    /// Calls `f(x, w)` for every node of the rule repeated on `panels`
    /// equal panels of `[0, 1]`, with weights scaled to the panel.
    pub fn composite(&self, panels: usize, mut f: impl FnMut(f64, f64)) {
        let width = 1.0 / panels as f64;
        for p in 0..panels {
            let a = p as f64 * width;
            for (x, w) in self.nodes.iter().zip(&self.weights) {
                f(a + width * x, width * w);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::GaussLegendre;

    #[test]
    fn integrates_polynomials_of_degree_2n_minus_1_exactly() {
        for n in 1..=20 {
            let q = GaussLegendre::new(n);
            let deg = 2 * n - 1;
            let got: f64 = q.nodes.iter().zip(&q.weights).map(|(x, w)| w * x.powi(deg as i32)).sum();
            let exact = 1.0 / (deg as f64 + 1.0);
            assert!((got - exact).abs() < 1e-14, "n = {n}: {got} vs {exact}");
        }
    }
}
