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

    /// As [`GaussLegendre::composite`], with the first and the last of
    /// the `panels` equal panels each split geometrically towards its end
    /// of the interval (the cuts at `width / 2, width / 4, ...` from the
    /// end) until the panel at the end is at most `smallest` wide: a rule
    /// for integrands with boundary layers of width about `smallest` at
    /// `0` and `1`. A `k`-point rule on a panel `w` wide integrates
    /// `exp(-x / delta)` to a relative `(w / delta)^(2k) (k!)^4 / ((2k + 1)
    /// ((2k)!)^3)` of its size there, and each graded panel is as wide as
    /// its distance from the end, across which the layer has decayed.
    /// `smallest >= 1 / panels` (or NaN) gives [`GaussLegendre::composite`]'s nodes.
    pub fn composite_graded(&self, panels: usize, smallest: f64, mut f: impl FnMut(f64, f64)) {
        let width = 1.0 / panels as f64;
        if smallest.is_nan() || width <= smallest {
            return self.composite(panels, f);
        }
        let uniform: Vec<f64> = (0..=panels).map(|p| p as f64 * width).collect();
        for c in graded_cuts(&uniform, smallest, smallest).windows(2) {
            let (a, h) = (c[0], c[1] - c[0]);
            for (x, wt) in self.nodes.iter().zip(&self.weights) {
                f(a + h * x, h * wt);
            }
        }
    }
}

/// The grading rule for boundary layers at the ends of `[0, 1]`, the one
/// [`GaussLegendre::composite_graded`] and the beam crate's section-table
/// model use: `cuts` (ascending, from 0 to 1) with the first piece cut at
/// `h / 2, h / 4, ...` from 0 until the piece at 0 is at most `root` wide
/// (`h` the piece's width), and the last piece likewise towards 1 down to
/// `tip`. Each new piece is then as wide as its distance from the end,
/// across which a layer of that width has decayed. An end piece already
/// at most as wide as its layer (or with a NaN or infinite width) is
/// left whole, so widths `>=` the end pieces return `cuts` unchanged.
#[must_use]
pub fn graded_cuts(cuts: &[f64], root: f64, tip: f64) -> Vec<f64> {
    let mut out = cuts.to_vec();
    let m = cuts.len().saturating_sub(1);
    if m == 0 {
        return out;
    }
    let (mut first, mut last) = (cuts[1] - cuts[0], cuts[m] - cuts[m - 1]);
    // At most 60 halvings (below 1e-18 of a piece: past any layer in f64).
    for _ in 0..60 {
        if first > root {
            first *= 0.5;
            out.push(cuts[0] + first);
        }
        if last > tip {
            last *= 0.5;
            out.push(cuts[m] - last);
        }
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

#[cfg(test)]
mod tests {
    use super::{graded_cuts, GaussLegendre};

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

    /// `int_0^1 exp(-x / d) + exp(-(1 - x) / d) = 2 d (1 - exp(-1 / d))`:
    /// the graded rule (smallest panel `d`) holds it to round-off for layers
    /// far thinner than its 16 panels, where the uniform rule misses it,
    /// down to `3e-5` (the modes' thinnest layer in the exact solver's
    /// range, `Problem::layer_width` at `eta = 1000`, `alpha = 10`, `mu =
    /// 100`; much thinner, the tip's layer meets the `EPSILON` spacing of
    /// `x` near 1); with no layer it is the uniform rule's node for node.
    #[test]
    fn the_graded_rule_integrates_boundary_layers_at_both_ends() {
        let q = GaussLegendre::new(12);
        for d in [1e-2_f64, 1e-3, 1e-4, 3e-5] {
            let exact = 2.0 * d * -(-1.0 / d).exp_m1();
            let layers = |x: f64| (-x / d).exp() + (-(1.0 - x) / d).exp();
            let (mut graded, mut uniform) = (0.0, 0.0);
            q.composite_graded(16, d, |x, w| graded += w * layers(x));
            q.composite(16, |x, w| uniform += w * layers(x));
            // The sum of ~500 positive terms: a few hundred ulps (measured 1.6e-14 at 3e-5).
            println!("d = {d:e}: graded {:.2e}, uniform {:.2e}", graded / exact - 1.0, uniform / exact - 1.0);
            assert!((graded / exact - 1.0).abs() < 1e-13, "d = {d}: {graded} vs {exact}");
            if d < 1e-3 {
                assert!((uniform / exact - 1.0).abs() > 1e-6, "d = {d}: the uniform rule too");
            }
        }
        let (mut a, mut b) = (Vec::new(), Vec::new());
        q.composite(16, |x, w| a.push((x, w)));
        q.composite_graded(16, 1.0 / 16.0, |x, w| b.push((x, w)));
        assert_eq!(a, b);
    }

    /// The cuts: each end piece halved towards its end down to `smallest`,
    /// each end on its own piece's width; nothing cut where no end piece
    /// is wider than `smallest`.
    #[test]
    fn graded_cuts_halve_each_end_piece_to_the_smallest_width() {
        let both = [0.0, 0.0625, 0.125, 0.25, 0.5, 0.75, 0.875, 0.9375, 1.0];
        assert_eq!(graded_cuts(&[0.0, 0.5, 1.0], 0.1, 0.1), both);
        assert_eq!(graded_cuts(&[0.0, 0.5, 1.0], 0.1, f64::INFINITY), [0.0, 0.0625, 0.125, 0.25, 0.5, 1.0]);
        assert_eq!(graded_cuts(&[0.0, 0.125, 1.0], 0.2, 0.2), [0.0, 0.125, 0.5625, 0.78125, 0.890625, 1.0]);
        assert_eq!(graded_cuts(&[0.0, 0.5, 1.0], 0.5, 0.5), [0.0, 0.5, 1.0]);
        assert_eq!(graded_cuts(&[0.0, 1.0], f64::NAN, f64::NAN), [0.0, 1.0]);
    }
}
