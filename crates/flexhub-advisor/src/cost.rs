//! Predicted cost of one time step: a flop-count model fitted to step
//! costs measured by the comparisons report's own timing code (section 4,
//! `timing_advisor_cost.csv`: the standalone Kane beam's step, static
//! basis, implicit midpoint, thread CPU time, median of the repetitions),
//! which also checks in every run that the model still agrees with it.
//!
//! One implicit step of the `2n`-unknown system (`m = 2n`) recombines the
//! precomputed matrices into `K_eff`, `C` (O(m^2)), forms the step matrix
//! and right-hand side (O(m^2)), and factors and solves it densely
//! (`2/3 m^3` flops), plus a fixed overhead (reaction, acceleration
//! refresh, call). So, for each model,
//!
//! ```text
//! t(n) = c0 + c2 m^2 + c3 m^3,    m = 2 n                          [ns]
//! ```
//!
//! fitted by least squares on the *relative* residuals to the five
//! measured points of that model (the Linear model skips the
//! geometric-stiffness terms of the assembly and their refresh, which the
//! measurement shows costs far more than its flop count: 38 %-45 % of the
//! Stiffened step at n = 1-8, 29 % at n = 16, so it gets its own fit).
//! The rigid model has no beam degree of freedom: 0 ns.
//! The basis does not change the cost (same matrix sizes), nor does the
//! integrator to this model's resolution (one dense solve per step either way).
//! The decision is deterministic: the fit uses the fixed measured tables.

/// Measured Stiffened step costs: (modes per plane, ns per step), from
/// `timing_advisor_cost.csv` of the quick report run of 2026-12-18
/// (thread CPU time; spreads 2 %-21 %).
pub const MEASURED_STEP_NS: [(usize, f64); 5] =
    [(1, 963.0), (2, 1491.0), (4, 2930.0), (8, 8015.0), (16, 24469.0)];

/// Measured Linear step costs, the same run (spreads 1 %-12 %).
pub const MEASURED_LINEAR_STEP_NS: [(usize, f64); 5] =
    [(1, 596.0), (2, 837.0), (4, 1656.0), (8, 4408.0), (16, 17356.0)];

/// The cost model `c0 + c2 m^2 + c3 m^3` of one model's step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cubic {
    /// Fixed cost per step \[ns\].
    pub c0: f64,
    /// Cost per `m^2` \[ns\].
    pub c2: f64,
    /// Cost per `m^3` \[ns\].
    pub c3: f64,
}

impl Cubic {
    /// Least-squares fit of `c0 + c2 m^2 + c3 m^3` to `(n, ns)` points,
    /// minimising the sum of squared relative residuals.
    ///
    /// # Panics
    /// If fewer than three distinct points are given (a bug: the tables are fixed).
    #[must_use]
    pub fn fit(points: &[(usize, f64)]) -> Self {
        let mut a = nalgebra::Matrix3::<f64>::zeros();
        let mut b = nalgebra::Vector3::<f64>::zeros();
        for &(n, t) in points {
            let m = 2.0 * n as f64;
            // Row scaled by 1 / t: relative residuals.
            let row = nalgebra::Vector3::new(1.0, m * m, m * m * m) / t;
            a += row * row.transpose();
            b += row; // target t / t = 1
        }
        let c = a.lu().solve(&b).expect("three distinct points determine the fit");
        Self { c0: c[0], c2: c[1], c3: c[2] }
    }

    /// Step cost with `n` modes per plane \[ns\].
    #[must_use]
    pub fn ns(&self, n: usize) -> f64 {
        let m = 2.0 * n as f64;
        self.c0 + self.c2 * m * m + self.c3 * m * m * m
    }
}

/// The fitted cost models of the two beam models.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepCost {
    /// The Stiffened step.
    pub stiffened: Cubic,
    /// The Linear step.
    pub linear: Cubic,
}

impl Default for StepCost {
    fn default() -> Self {
        Self::fit(&MEASURED_STEP_NS, &MEASURED_LINEAR_STEP_NS)
    }
}

impl StepCost {
    /// Fits both models ([`Cubic::fit`]).
    ///
    /// # Panics
    /// If either table has fewer than three distinct points.
    #[must_use]
    pub fn fit(stiffened: &[(usize, f64)], linear: &[(usize, f64)]) -> Self {
        Self { stiffened: Cubic::fit(stiffened), linear: Cubic::fit(linear) }
    }

    /// Stiffened step cost with `n` modes per plane \[ns\].
    #[must_use]
    pub fn stiffened_ns(&self, n: usize) -> f64 {
        self.stiffened.ns(n)
    }

    /// Linear step cost with `n` modes per plane \[ns\].
    #[must_use]
    pub fn linear_ns(&self, n: usize) -> f64 {
        self.linear.ns(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_reproduces_the_measured_costs() {
        // Three coefficients through five points measured with spreads up
        // to 21 %: the fit must stay within that noise, 1.33x either way.
        let c = StepCost::default();
        for (table, model) in [(&MEASURED_STEP_NS, c.stiffened), (&MEASURED_LINEAR_STEP_NS, c.linear)] {
            for &(n, t) in table {
                let r = model.ns(n) / t;
                assert!((0.75..1.33).contains(&r), "n = {n}: fit {} vs measured {t}", model.ns(n));
            }
        }
        for n in 1..16 {
            assert!(c.stiffened_ns(n + 1) > c.stiffened_ns(n), "cost must grow with n");
            assert!(c.linear_ns(n + 1) > c.linear_ns(n), "cost must grow with n");
        }
    }
}
