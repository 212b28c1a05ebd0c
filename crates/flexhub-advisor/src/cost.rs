//! Predicted cost of one time step: a flop-count model fitted to step
//! costs measured by the comparisons report's own timing code (section 4,
//! `timing_advisor_cost.csv`: the standalone Kane beam's step, static
//! basis, implicit midpoint, thread CPU time, interleaved rounds), which
//! also checks in every run that the model's relative costs still agree
//! with the measurement.
//!
//! One implicit step of the `2n`-unknown system (`m = 2n`) recombines the
//! precomputed matrices into `K_eff`, `C` (O(m^2)), forms the step matrix
//! and right-hand side (O(m^2)), and factors and solves it densely
//! (`2/3 m^3` flops), plus a fixed overhead (reaction, acceleration
//! refresh, call). So
//!
//! ```text
//! t(n) = c0 + c2 m^2 + c3 m^3,    m = 2 n                          [ns]
//! ```
//!
//! fitted by least squares on the *relative* residuals to the five
//! measured points. The Linear model skips the geometric-stiffness terms
//! of the assembly (two planes, `n^2` entries, 3 flops each, see
//! [`StepCost::linear_ns`]); its cost is the Stiffened one less those flops
//! at the fitted price per flop of the factorisation, `c3 / (2/3)`. The
//! same run measured the Linear step equal to the Stiffened one within its
//! noise (`timing_advisor_cost.csv`), which this small saving respects.
//! The rigid model has no beam degree of freedom: 0 ns.
//!
//! [`Model::SecondOrder`](flexhub_beam::Model::SecondOrder) steps by Newton's method on the same
//! `2n` unknowns (its cubic force and tangent evaluated at the quadrature
//! points of its tables, O(m^2) per iteration, one dense `m x m` solve per
//! iteration, a few iterations): the same form `c0 + c2 m^2 + c3 m^3`,
//! with its own coefficients, fitted the same way (relative least
//! squares) to [`MEASURED_SECOND_ORDER_STEP_NS`]. Those come from the same
//! timing code in the same run as a Stiffened table (the report's
//! `timing_advisor_cost.csv`, which times both models interleaved) and are
//! stored on the scale of [`MEASURED_STEP_NS`]: each is that run's
//! SecondOrder/Stiffened ratio at the same `n` times the Stiffened entry
//! here, so the two tables compare as the run measured them even though
//! the machine's speed differed between the runs.
//! The basis does not change the cost (same matrix sizes), nor does the
//! integrator to this model's resolution (one dense solve per step either way).
//! The absolute numbers depend on the machine and its load; the advisor
//! compares models by ratio, which is what the report checks.
//! The decision is deterministic: the fit uses the fixed measured table.

/// Measured Stiffened step costs: (modes per plane, ns per step), from
/// `comparisons/report-quick/timing_advisor_cost.csv` of the run of
/// 2026-12-18 13:00 UTC (thread CPU time; spreads 0.2 %-5 %).
pub const MEASURED_STEP_NS: [(usize, f64); 5] =
    [(1, 534.0), (2, 790.0), (4, 1527.0), (8, 4238.0), (16, 17409.0)];

/// Measured SecondOrder step costs (static basis, inextensible, implicit
/// midpoint): (modes per plane, ns per step) on the scale of
/// [`MEASURED_STEP_NS`] (module docs): the run of 2026-12-24 13:53 UTC
/// (`flexhub report --quick`, `timing_advisor_cost.csv`: the medians of
/// SecondOrder and Stiffened at each `n`, 3 interleaved rounds, spreads
/// 2 %-5 %), that run's SecondOrder/Stiffened ratio times the Stiffened
/// entry of the same `n` (the ratios: 29.9, 23.2, 17.4, 18.4, 23.4).
pub const MEASURED_SECOND_ORDER_STEP_NS: [(usize, f64); 5] = [
    (1, 534.0 * (5512.176 / 184.4751)),
    (2, 790.0 * (7421.050 / 319.8517)),
    (4, 1527.0 * (10898.59 / 627.3460)),
    (8, 4238.0 * (33779.72 / 1840.689)),
    (16, 17409.0 * (180803.5 / 7728.144)),
];

/// Cost of one step of the geometrically exact reference beam
/// (`flexhub-reference`, 16 elements, inextensible limit `K = 1e7`) on the
/// scale of [`MEASURED_STEP_NS`] \[ns\]: the full report's
/// `timing_hierarchy.csv` (run of 2026-12-24, Kane spin-up, dt = 1e-3 s)
/// measured it at 0.06925 CPU s per simulated s, 44.2 times that run's
/// Stiffened static n = 8 (0.001567), times the Stiffened n = 8 entry here.
/// The advisor reports it as the ladder's top rung, the truth, and never
/// picks it (not for real time).
pub const REFERENCE_STEP_NS: f64 = 4238.0 * (0.069_254_337_5 / 0.001_566_931_68);

/// The step costs of every model: [`StepCost`] fits per model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepCosts {
    /// Stiffened (and, less the geometric terms, Linear).
    pub stiffened: StepCost,
    /// SecondOrder.
    pub second_order: StepCost,
}

impl Default for StepCosts {
    fn default() -> Self {
        Self { stiffened: StepCost::default(), second_order: StepCost::fit(&MEASURED_SECOND_ORDER_STEP_NS) }
    }
}

impl StepCosts {
    /// Step cost of `model` with `n` modes per plane \[ns\] (the basis does
    /// not change it: same matrix sizes).
    #[must_use]
    pub fn ns(&self, model: flexhub_beam::Model, n: usize) -> f64 {
        match model {
            flexhub_beam::Model::Linear => self.stiffened.linear_ns(n),
            flexhub_beam::Model::SecondOrder => self.second_order.stiffened_ns(n),
            _ => self.stiffened.stiffened_ns(n),
        }
    }
}

/// The fitted cost model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepCost {
    /// Fixed cost per step \[ns\].
    pub c0: f64,
    /// Cost per `m^2` \[ns\].
    pub c2: f64,
    /// Cost per `m^3` \[ns\].
    pub c3: f64,
}

impl Default for StepCost {
    fn default() -> Self {
        Self::fit(&MEASURED_STEP_NS)
    }
}

impl StepCost {
    /// Least-squares fit of `c0 + c2 m^2 + c3 m^3` to `(n, ns)` points,
    /// minimising the sum of squared relative residuals.
    ///
    /// # Panics
    /// If fewer than three distinct points are given (a bug: the table is fixed).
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

    /// Stiffened step cost with `n` modes per plane \[ns\].
    #[must_use]
    pub fn stiffened_ns(&self, n: usize) -> f64 {
        let m = 2.0 * n as f64;
        self.c0 + self.c2 * m * m + self.c3 * m * m * m
    }

    /// Price of one flop of the dense factorisation \[ns\].
    #[must_use]
    pub fn ns_per_flop(&self) -> f64 {
        self.c3 / (2.0 / 3.0)
    }

    /// Linear step cost \[ns\]: the Stiffened cost less the geometric
    /// terms of the assembly, `2 planes x n^2 entries x 3 flops`
    /// (`c_spin G_W + c_axial G_A` added to each entry).
    #[must_use]
    pub fn linear_ns(&self, n: usize) -> f64 {
        let saved = 6.0 * (n * n) as f64;
        (self.stiffened_ns(n) - saved * self.ns_per_flop()).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_reproduces_the_measured_costs() {
        let c = StepCost::default();
        for &(n, t) in &MEASURED_STEP_NS {
            let r = c.stiffened_ns(n) / t;
            assert!((0.75..1.33).contains(&r), "n = {n}: fit {} vs measured {t}", c.stiffened_ns(n));
            assert!(c.linear_ns(n) < c.stiffened_ns(n));
        }
        for n in 1..16 {
            assert!(c.stiffened_ns(n + 1) > c.stiffened_ns(n), "cost must grow with n");
        }
    }

    #[test]
    fn second_order_fit_reproduces_its_measured_costs_and_costs_more() {
        let c = StepCosts::default();
        for &(n, t) in &MEASURED_SECOND_ORDER_STEP_NS {
            let fit = c.ns(flexhub_beam::Model::SecondOrder, n);
            assert!((0.75..1.33).contains(&(fit / t)), "n = {n}: fit {fit} vs measured {t}");
        }
        for n in 1..=16 {
            let (so, st) =
                (c.ns(flexhub_beam::Model::SecondOrder, n), c.ns(flexhub_beam::Model::Stiffened, n));
            assert!(so > st, "n = {n}: SecondOrder {so} ns must cost more than Stiffened {st} ns");
            if n < 16 {
                assert!(c.ns(flexhub_beam::Model::SecondOrder, n + 1) > so, "cost must grow with n");
            }
        }
    }
}
