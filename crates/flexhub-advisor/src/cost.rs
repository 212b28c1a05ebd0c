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
//! geometric-stiffness terms of the assembly; measured, it costs the same
//! as the Stiffened step to within the timing noise, and is fitted on its
//! own so the table says what was measured). The absolute numbers depend
//! on the machine and its load; the advisor compares models by ratio,
//! which is what the report checks.
//! The rigid model has no beam degree of freedom: 0 ns.
//! The basis does not change the cost (same matrix sizes), nor does the
//! integrator to this model's resolution (one dense solve per step either way).
//! The decision is deterministic: the fit uses the fixed measured tables.

/// Measured Stiffened step costs: (modes per plane, ns per step), from
/// `comparisons/report-quick/timing_advisor_cost.csv` of the run of
/// 2026-12-18 13:00 UTC (thread CPU time; spreads 0.2 %-5 %).
pub const MEASURED_STEP_NS: [(usize, f64); 5] =
    [(1, 534.0), (2, 790.0), (4, 1527.0), (8, 4238.0), (16, 17409.0)];

/// Measured Linear step costs, the same run (spreads 2 %-17 %): the same
/// as the Stiffened ones to within the run's noise.
pub const MEASURED_LINEAR_STEP_NS: [(usize, f64); 5] =
    [(1, 534.0), (2, 816.0), (4, 1587.0), (8, 4180.0), (16, 17254.0)];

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
        // to 17 %: the fit must stay within 1.33x either way.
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
