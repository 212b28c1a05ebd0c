//! The exact inextensible kinematics beyond the fourth-order terms (module
//! docs of [`super`]): with the squared slope `A = v'^2 + w'^2`, the
//! foreshortening rate is `s' = 1 - sqrt(1 - A) = A/2 + g(A)` exactly, and
//! the squared curvature of the centreline `r = (X - s, v, w)` (`X` the arc
//! length) is `v''^2 + w''^2 + c^2 / (1 - A)`, `c = v'v'' + w'w''`. The
//! quadratic `A/2` stays in the foreshortening matrices `D(xi)`; this module
//! adds
//!
//! * the remainder `r(x) = int_0^x g(A) dx` to the foreshortening `s` of
//!   S1-S4 at every point, a cumulative integral on the panels' own Gauss
//!   nodes (each panel's 12-point interpolant integrated from the panel's
//!   start: exact for polynomials of degree 11 per panel);
//! * `g(A)` to the tension's potential (S5: `int N g(A) dx`, of which
//!   `N A^2 / 8` is the quartic);
//! * the factor `1 / (1 - A)` to the curvature's quartic (S6).
//!
//! Every point value of these terms is a function of `A` at a node, and `A`
//! is quadratic in `q`, so `A(q_1) - A(q_0) = grad A(q_m) . dq` exactly and
//! the divided difference `(f(A_1) - f(A_0)) / (A_1 - A_0)` (in closed form,
//! without cancellation) times `grad A(q_m)` is the exact discrete gradient
//! of `f(A)`: no Gauss mean and no correction is needed. Slopes reach `A = 1`
//! only at a vertical tangent; beyond it the point values are NaN and the
//! step fails with [`crate::BeamError::NoConvergence`].

use super::{Tables, POINTS};
use crate::BeamError;
use flexhub_check::ParamError;
use flexhub_exact::quadrature::GaussLegendre;

/// `g(A) = 1 - sqrt(1 - A) - A/2` \[-\] (the foreshortening rate beyond `A/2`).
pub(super) fn beyond(a: f64) -> f64 {
    let s = 1.0 + (1.0 - a).sqrt();
    0.5 * a * a / (s * s)
}

/// The divided difference of [`beyond`] between `a0` and `a1` (its
/// derivative `1 / (2 sqrt(1 - A)) - 1/2` when they are equal) \[-\].
pub(super) fn beyond_slope(a0: f64, a1: f64) -> f64 {
    let (s0, s1) = ((1.0 - a0).sqrt(), (1.0 - a1).sqrt());
    (a0 / (1.0 + s0) + a1 / (1.0 + s1)) / (2.0 * (s0 + s1))
}

/// The second derivative of [`beyond`], `1 / (4 (1 - A)^(3/2))` \[-\].
fn beyond_curvature(a: f64) -> f64 {
    0.25 / (1.0 - a).powf(1.5)
}

/// `c_ij = int_0^{x_i} L_j(t) dt` on one panel (`[0, 1]`), row-major, for
/// the Lagrange polynomials `L_j` of the rule's nodes `x_j`.
pub(super) fn cumulative_weights(rule: &GaussLegendre) -> Vec<f64> {
    let x = &rule.nodes;
    let lagrange = |j: usize, t: f64| -> f64 {
        (0..x.len()).filter(|&m| m != j).map(|m| (t - x[m]) / (x[j] - x[m])).product()
    };
    let mut c = Vec::with_capacity(x.len() * x.len());
    for &xi in x {
        for j in 0..x.len() {
            c.push(
                xi * rule
                    .nodes
                    .iter()
                    .zip(&rule.weights)
                    .map(|(&y, &w)| w * lagrange(j, xi * y))
                    .sum::<f64>(),
            );
        }
    }
    c
}

/// The remainder's gradient data at one panel's nodes for a step.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Panel {
    /// `d(l g(A_j)) / dq`'s coefficients of `phi'_j` per plane (the
    /// discrete gradient: divided difference times `2 p_m / l`).
    by: [f64; POINTS],
    bz: [f64; POINTS],
}

impl Tables {
    /// Refuses bending coordinates `q` (2n) whose slope reaches a vertical
    /// tangent (`A >= 1`) at a node: the kinematics are undefined there.
    ///
    /// # Errors
    /// [`ParamError`] on `q` naming the largest slope `sqrt(A)`.
    pub(crate) fn check_slopes(&self, q: &[f64]) -> Result<(), BeamError> {
        let worst = (0..self.points)
            .map(|k| {
                let (py, pz) = self.pair(&self.dphi, k, q);
                self.squared_slope(py, pz)
            })
            .fold(0.0, f64::max);
        if worst < 1.0 {
            return Ok(());
        }
        let reason = "the SecondOrder model's slope sqrt(v'^2 + w'^2) reaches 1 at some point \
                      (a vertical tangent): outside its inextensible kinematics";
        Err(ParamError::rule("q", worst.sqrt(), reason).into())
    }

    /// The largest `|phi_j'|` over the nodes (`xi`-derivative) of coordinate
    /// `j` (`j < 2n`; 0 for an axial coordinate) \[-\].
    pub(crate) fn slope_scale(&self, j: usize) -> f64 {
        if j >= 2 * self.n {
            return 0.0;
        }
        let i = j % self.n;
        (0..self.points).map(|k| self.dphi[k * self.n + i].abs()).fold(0.0, f64::max)
    }

    /// `A` at beam node `k` for the `xi`-slopes `(py, pz)` \[-\].
    fn squared_slope(&self, py: f64, pz: f64) -> f64 {
        (py * py + pz * pz) / (self.length * self.length)
    }

    /// `out(k, l sum_j C_kj f(j))` for every point `k` (the beam nodes and
    /// the tip) in order: the cumulative integral `int_0^{x_k}` of the node
    /// values `f` (`xi`-weights `C`, module docs).
    pub(super) fn cumulate(&self, mut f: impl FnMut(usize) -> f64, mut out: impl FnMut(usize, f64)) {
        let mut total = 0.0;
        let mut vals = [0.0; POINTS];
        for first in (0..self.points).step_by(POINTS) {
            for (j, v) in vals.iter_mut().enumerate() {
                *v = f(first + j);
            }
            for i in 0..POINTS {
                let row = &self.within[i * POINTS..(i + 1) * POINTS];
                let local: f64 = row.iter().zip(&vals).map(|(c, v)| c * v).sum();
                out(first + i, self.length * (total + self.widths[first / POINTS] * local));
            }
            total += vals.iter().zip(&self.weight[first..first + POINTS]).map(|(v, w)| v * w).sum::<f64>();
        }
        out(self.points, self.length * total);
    }

    /// The remainder `r_k` of configuration `q` added to `s` (every point).
    pub(super) fn add_remainder(&self, q: &[f64], s: &mut [f64]) {
        self.cumulate(
            |j| {
                let (py, pz) = self.pair(&self.dphi, j, q);
                beyond(self.squared_slope(py, pz))
            },
            |k, r| s[k] += r,
        );
    }

    /// The remainder `r` at the tip of bending coordinates `q` (2n) \[m\].
    pub(crate) fn tip_remainder(&self, q: &[f64]) -> f64 {
        let sum: f64 = (0..self.points)
            .map(|j| {
                let (py, pz) = self.pair(&self.dphi, j, q);
                self.weight[j] * beyond(self.squared_slope(py, pz))
            })
            .sum();
        self.length * sum
    }

    /// `dr_k/dq . v` (the remainder's rates, added to `sigma`) and, with
    /// `second`, `v^T (d^2 r_k / dq^2) v` instead (the `x''` term of the
    /// continuous acceleration).
    pub(super) fn remainder_rates(&self, q: &[f64], v: &[f64], second: bool, out: &mut [f64]) {
        let il2 = 1.0 / (self.length * self.length);
        self.cumulate(
            |j| {
                let (py, pz) = self.pair(&self.dphi, j, q);
                let (vy, vz) = self.pair(&self.dphi, j, v);
                let a = self.squared_slope(py, pz);
                let da = 2.0 * (py * vy + pz * vz) * il2;
                if second {
                    beyond_curvature(a) * da * da + beyond_slope(a, a) * 2.0 * (vy * vy + vz * vz) * il2
                } else {
                    beyond_slope(a, a) * da
                }
            },
            |k, r| out[k] += r,
        );
    }

    /// The panel starting at beam node `first` for the step `q0 -> q0 + dq`
    /// (`py0`, `pz0` the start's `xi`-slopes at every node).
    pub(super) fn panel(&self, first: usize, (py0, pz0): (&[f64], &[f64]), dq: &[f64]) -> Panel {
        let mut p = Panel { by: [0.0; POINTS], bz: [0.0; POINTS] };
        let c = 2.0 / self.length;
        for j in 0..POINTS {
            let k = first + j;
            let (dy, dz) = self.pair(&self.dphi, k, dq);
            let (y0, z0) = (py0[k], pz0[k]);
            let gamma = beyond_slope(self.squared_slope(y0, z0), self.squared_slope(y0 + dy, z0 + dz)) * c;
            p.by[j] = gamma * (y0 + 0.5 * dy);
            p.bz[j] = gamma * (z0 + 0.5 * dz);
        }
        p
    }

    /// Adds `d r_k / dq` (the discrete gradient of the step of `panel`) to
    /// `u[..2n]` at point `k` (a beam node of the panel starting at `first`,
    /// or the tip), with `prefix` the sum of the previous panels (2n).
    pub(super) fn add_remainder_gradient(
        &self,
        k: usize,
        first: usize,
        panel: &Panel,
        prefix: &[f64],
        u: &mut [f64],
    ) {
        let n = self.n;
        let (uy, uz) = u[..2 * n].split_at_mut(n);
        for ((y, z), (py, pz)) in
            uy.iter_mut().zip(uz.iter_mut()).zip(prefix[..n].iter().zip(&prefix[n..2 * n]))
        {
            *y += py;
            *z += pz;
        }
        if k >= self.points {
            return;
        }
        let row = &self.within[(k - first) * POINTS..(k - first + 1) * POINTS];
        for (j, &cj) in row.iter().enumerate() {
            let dphi = &self.dphi[(first + j) * n..(first + j + 1) * n];
            let c = self.widths[first / POINTS] * cj;
            let (cy, cz) = (c * panel.by[j], c * panel.bz[j]);
            for ((y, z), d) in uy.iter_mut().zip(uz.iter_mut()).zip(dphi) {
                *y += cy * d;
                *z += cz * d;
            }
        }
    }

    /// Adds the panel starting at `first` to `prefix` (its full integral).
    pub(super) fn close_panel(&self, first: usize, panel: &Panel, prefix: &mut [f64]) {
        let n = self.n;
        let (py, pz) = prefix[..2 * n].split_at_mut(n);
        for j in 0..POINTS {
            let k = first + j;
            let dphi = &self.dphi[k * n..(k + 1) * n];
            let w = self.weight[k];
            let (cy, cz) = (w * panel.by[j], w * panel.bz[j]);
            for ((y, z), d) in py.iter_mut().zip(pz.iter_mut()).zip(dphi) {
                *y += cy * d;
                *z += cz * d;
            }
        }
    }

    /// The tension's potential on the foreshortening beyond `A/2` (S5): `w l N g(A)` at
    /// beam node `k` \[J\] for the `xi`-slopes `(py, pz)`.
    pub(super) fn tension_energy(&self, k: usize, tension: f64, py: f64, pz: f64) -> f64 {
        self.weight[k] * self.length * tension * beyond(self.squared_slope(py, pz))
    }

    /// The coefficient `G` of S5's discrete gradient `G p_m phi'` at beam
    /// node `k` between the `xi`-slopes `(py0, pz0)` and `(py1, pz1)`.
    pub(super) fn tension_slope(
        &self,
        k: usize,
        tension: f64,
        (py0, pz0): (f64, f64),
        (py1, pz1): (f64, f64),
    ) -> f64 {
        let g = beyond_slope(self.squared_slope(py0, pz0), self.squared_slope(py1, pz1));
        self.weight[k] * self.length * tension * g * 2.0 / (self.length * self.length)
    }

    /// `1 / (1 - A)` for the `xi`-slopes `(py, pz)` (S6's factor).
    pub(super) fn curvature_factor(&self, py: f64, pz: f64) -> f64 {
        1.0 / (1.0 - self.squared_slope(py, pz))
    }
}

#[cfg(test)]
mod tests {
    use super::{beyond, beyond_slope};
    use crate::second_order::{Loads, SecondOrderTerms, Tables};
    use crate::{BaseMotion, FlexBeamBuilder, Model};
    use nalgebra::Vector3;

    /// An inextensible beam's tables (6 modes, 2 panels).
    fn tables() -> Tables {
        let beam = FlexBeamBuilder::new(2.0, 1.5, 3.0).modes(6).model(Model::SecondOrder).build().unwrap();
        beam.second.as_ref().unwrap().tables.clone()
    }

    /// A configuration with squared slopes up to about 0.3.
    fn state(t: &Tables, phase: f64) -> Vec<f64> {
        (0..t.coordinates()).map(|i| 0.15 / (1 + i % t.n) as f64 * (1.3 * i as f64 + phase).sin()).collect()
    }

    /// A constant spin about a skew axis (every A term nonzero) under gravity.
    fn loads() -> Loads {
        Loads::new(
            &BaseMotion::constant_spin(Vector3::new(1.0, 2.0, 6.0))
                .with_gravity(Vector3::new(3.0, -2.0, -9.81)),
        )
    }

    fn energy(t: &Tables, loads: &Loads, x: &[f64]) -> f64 {
        let mut v = t.point_values();
        t.values(x, &mut vec![0.0; x.len()], &mut v);
        t.energy(&SecondOrderTerms::all(), loads, x, &v, &vec![0.0; t.len()])
    }

    /// `g` and its divided difference: the closed forms against the
    /// definitions (`1e-15` absolute; the divided difference at equal ends
    /// is the derivative, checked by central differences, step `1e-5`).
    #[test]
    fn the_remainder_function_and_its_divided_difference() {
        for a in [1e-6, 0.01, 0.3, 0.9] {
            assert!((beyond(a) - (1.0 - (1.0 - a).sqrt() - 0.5 * a)).abs() <= 1e-15);
            let b = 0.7 * a;
            let dd = (beyond(a) - beyond(b)) / (a - b);
            assert!((beyond_slope(a, b) - dd).abs() <= 1e-15 / (a - b), "{a}");
            let h = 1e-5 * a;
            let fd = (beyond(a + h) - beyond(a - h)) / (2.0 * h);
            assert!((beyond_slope(a, a) - fd).abs() <= 1e-8 * fd, "{a}: {} vs {fd}", beyond_slope(a, a));
        }
        // The series A^2/8 + A^3/16 + 5 A^4/128 + ...: the sextic and beyond.
        let a = 0.1_f64;
        let rest = (beyond(a) - a * a / 8.0 - a.powi(3) / 16.0) / a.powi(4);
        assert!((0.039..0.05).contains(&rest), "{rest}");
    }

    /// The cumulative rule integrates a smooth function from the root to
    /// every point: `int_0^x cos(3 x / l) dx` to `1e-13` of `l`.
    #[test]
    fn the_cumulative_rule_integrates_to_every_point() {
        let t = tables();
        let (l, r) = (t.length, t.arm[t.points] - t.length);
        let xi = |k: usize| (t.arm[k] - r) / l;
        let mut worst = 0.0_f64;
        t.cumulate(
            |j| (3.0 * xi(j)).cos(),
            |k, v| worst = worst.max((v - l * (3.0 * xi(k)).sin() / 3.0).abs()),
        );
        assert!(worst <= 1e-13 * l, "{worst:e}");
    }

    /// Under a constant skew spin the force is the exact discrete gradient
    /// of the second-order potential: `-Q . dq = V(q_1) - V(q_0)` to
    /// round-off (`64 eps` of the energies) for a step to slopes near 0.3
    /// (where the quartic truncation would leave `O(A^3)`); at `dq = 0` it
    /// is the gradient (central differences, `h = 1e-6`: truncation `~h^2`).
    /// The rates `sigma = ds/dq . v` and the second derivatives of `s`
    /// match differences of the point values (`1e-6`).
    #[test]
    fn the_exact_terms_are_discrete_gradients() {
        let (t, loads) = (tables(), loads());
        let nx = t.coordinates();
        let (q0, dq) = (state(&t, 0.0), state(&t, 2.0));
        let q1: Vec<f64> = q0.iter().zip(&dq).map(|(a, b)| a + b).collect();
        let mut v0 = t.point_values();
        let (mut u, mut qm, mut prefix, mut out) =
            (vec![0.0; nx], vec![0.0; nx], vec![0.0; nx], vec![0.0; nx]);
        t.values(&q0, &mut u, &mut v0);
        let largest = (0..t.points).map(|k| t.squared_slope(v0.py[k], v0.pz[k])).fold(0.0, f64::max);
        assert!(largest > 0.1 && largest < 0.6, "slopes^2 up to {largest}");
        let tip = t.points;
        let quadratic = t.bending_foreshortening(tip, &q0, &mut u);
        assert!((t.tip_remainder(&q0) - (v0.s[tip] - quadratic)).abs() <= 1e-15 * v0.s[tip]);
        let terms = SecondOrderTerms::all();
        let zero = vec![0.0; nx];
        let scratch = (u.as_mut_slice(), qm.as_mut_slice(), prefix.as_mut_slice());
        t.force(&terms, &loads, (&q0, &v0), &dq, &zero, scratch, |_, _, _| 0.0, &mut out, None);
        let work: f64 = -out.iter().zip(&dq).map(|(a, b)| a * b).sum::<f64>();
        let (e0, e1) = (energy(&t, &loads, &q0), energy(&t, &loads, &q1));
        let round_off = 64.0 * f64::EPSILON * (e0.abs() + e1.abs());
        println!("V0 {e0:.6e}, V1 {e1:.6e}, balance {:.1e}", e1 - e0 - work);
        assert!((e1 - e0 - work).abs() <= round_off, "{} vs {round_off}", e1 - e0 - work);
        let scratch = (u.as_mut_slice(), qm.as_mut_slice(), prefix.as_mut_slice());
        t.force(&terms, &loads, (&q0, &v0), &zero, &zero, scratch, |_, _, _| 0.0, &mut out, None);
        let h = 1e-6;
        let shifted = |i: usize, by: f64| -> Vec<f64> {
            let mut q = q0.clone();
            q[i] += by;
            q
        };
        for (i, &o) in out.iter().enumerate() {
            let fd = (energy(&t, &loads, &shifted(i, h)) - energy(&t, &loads, &shifted(i, -h))) / (2.0 * h);
            assert!((fd + o).abs() <= 1e-6 * (1.0 + fd.abs()), "{i}: {fd} vs {}", -o);
        }
        // Rates and second derivatives of s along v = dq.
        let s_at = |x: f64| -> Vec<f64> {
            let q: Vec<f64> = q0.iter().zip(&dq).map(|(a, b)| a + x * b).collect();
            let mut v = t.point_values();
            t.values(&q, &mut vec![0.0; nx], &mut v);
            v.s
        };
        let (sp, sm, s0) = (s_at(1e-4), s_at(-1e-4), s_at(0.0));
        let (mut sigma, mut second) = (vec![0.0; t.len()], vec![0.0; t.len()]);
        t.rates(&q0, &dq, &mut u, &mut sigma);
        t.double_foreshortening(&q0, &dq, &mut u, &mut second);
        for k in 0..t.len() {
            let rate = (sp[k] - sm[k]) / 2e-4;
            let curve = (sp[k] - 2.0 * s0[k] + sm[k]) / 1e-8;
            assert!((sigma[k] - rate).abs() <= 1e-6 * (1.0 + rate.abs()), "{k}: {} vs {rate}", sigma[k]);
            assert!((second[k] - curve).abs() <= 1e-4 * (1.0 + curve.abs()), "{k}: {} vs {curve}", second[k]);
        }
    }

    /// Issue 17: the second-order potential on a rotating basis at its
    /// design `eta` (exact shapes, with the clamp's boundary layer of width
    /// `1 / (eta sqrt(g(0)))`) is the converged quadrature's: the tables'
    /// panels are graded into the layer as the modal integrals' are. On the
    /// session 13 tables (2 uniform panels for `n = 4`) it was off by a
    /// relative `-4.3e-4` at `eta = 100`, `+3.0e-3` at 300 and `-5.6e-3` at
    /// 1000 (against 768 and 3072 points, which agree to 8e-8 at 1000 and
    /// 1e-14 below). Reference: the tables on 256 uniform panels, graded
    /// the same way (a refinement of the same rule: every panel's nodes
    /// resolve the shapes, whose own rounding is one `EPSILON` per step
    /// of [`flexhub_exact::shape_steps`]). Tolerance: on an isotropic beam at
    /// a constant spin every term of the potential (the tension's `N g(A)`,
    /// the curvature's `h C^2 EI`) is non-negative, so the sum over `P`
    /// points rounds to at most `(P + 32) EPSILON` of it (32 operations per
    /// node bound a term's own rounding), for each of the two sums, plus
    /// the shapes' rounding at first order (`2 shape_steps EPSILON` per
    /// sum: the potential is quartic in them).
    #[test]
    fn the_second_order_potential_holds_the_boundary_layer_at_high_eta() {
        let (l, rho, ei) = (2.0_f64, 1.5, 3.0);
        for eta in [10.0, 100.0, 300.0, 1000.0] {
            let spin = eta * (ei / (rho * l.powi(4))).sqrt();
            let basis = crate::Basis::Rotating { design_eta: eta };
            let beam = FlexBeamBuilder::new(l, rho, ei)
                .modes(4)
                .basis(basis)
                .model(Model::SecondOrder)
                .build()
                .unwrap();
            let t = beam.second.as_ref().unwrap().tables.clone();
            let shapes = beam.own_shapes().unwrap();
            let fine = Tables::on_panels(&shapes, &beam.params, None, None, 256);
            let loads = Loads::new(&BaseMotion::constant_spin(Vector3::new(0.0, 0.0, spin)));
            let mut x = vec![0.0; t.coordinates()];
            (x[0], x[1], x[4]) = (0.05 * l, 0.01 * l, 0.03 * l);
            let (e, reference) = (energy(&t, &loads, &x), energy(&fine, &loads, &x));
            let problem =
                flexhub_exact::Problem::new(flexhub_exact::Plane::OutOfPlane, eta, 0.0, 0.0).unwrap();
            let s4 = flexhub_exact::frequencies(&problem, 4).unwrap().s[3];
            let steps = flexhub_exact::shape_steps(&problem, s4) as f64;
            let tol = (t.points as f64 + fine.points as f64 + 64.0 + 4.0 * steps) * f64::EPSILON;
            let rel = e / reference - 1.0;
            println!(
                "eta {eta}: {} points {e:.15e}, {} points {reference:.15e}: {rel:+.2e} (tol {tol:.1e})",
                t.points, fine.points
            );
            assert!(rel.abs() <= tol, "eta {eta}: {rel:e} > {tol:e}");
        }
    }
}
