//! Theory T7: one time step of the energy-consistent integrator (the
//! average-vector-field discrete gradient, which is the implicit midpoint
//! rule on every term but the elastic energies), solved by Newton's
//! method with the analytic tangent; and the Jacobi integral it conserves
//! at constant spin.

use crate::band::{free_dofs, Band, CLAMPED};
use crate::mesh::{spin_j, Mesh, PLANE, SPIN};
use crate::ReferenceError;
use flexhub_exact::quadrature::GaussLegendre;

/// Newton iterations allowed per step before [`ReferenceError::NoConvergence`].
pub const MAX_NEWTON_ITERATIONS: usize = 30;

/// Newton stops when the max-norm of its increment is below this times
/// the beam's size `l + R` (positions \[m\]; slopes are of order 1).
pub const NEWTON_TOLERANCE: f64 = 1e-12;

/// Points of the Gauss rule along the step for the mean of the bending
/// gradient (theory T7): its error is `O(|Delta|^7)` and an exact energy
/// balance restores the rest.
pub const AVF_POINTS: usize = 3;

/// The hub's motion during a step, taken at its midpoint: spin rate
/// `Omega` \[rad/s\] and acceleration `dOmega/dt` \[rad/s^2\] about `z`,
/// and gravity in the rotating frame \[m/s^2\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// Spin rate `Omega` \[rad/s\].
    pub omega: f64,
    /// Spin acceleration `dOmega/dt` \[rad/s^2\].
    pub omega_dot: f64,
    /// Gravity in the rotating frame \[m/s^2\].
    pub gravity: [f64; 3],
}

/// The beam's state in the rotating frame: time, displacement `d = q -
/// q_ref` and velocity (full vectors, clamped entries zero: `band::free_dofs`).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Time \[s\].
    pub t: f64,
    /// Displacement from the straight configuration \[m, -\].
    pub d: Vec<f64>,
    /// Velocity relative to the rotating frame \[m/s, 1/s\].
    pub v: Vec<f64>,
}

impl State {
    /// The straight beam at rest at `t = 0`.
    #[must_use]
    pub fn at_rest(mesh: &Mesh) -> Self {
        Self { t: 0.0, d: vec![0.0; mesh.dofs()], v: vec![0.0; mesh.dofs()] }
    }
}

/// What a converged step reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInfo {
    /// Newton iterations taken.
    pub iterations: usize,
    /// `|R . Delta|` at the accepted solution \[J\]: the most energy the
    /// unfinished Newton solve can add or remove in this step.
    pub energy_residual: f64,
}

/// The integrator with its scratch space (no allocation per step).
#[derive(Debug, Clone)]
pub struct Stepper {
    band: Band,
    r: Vec<f64>,
    z: Vec<f64>,
    jx: Vec<f64>,
    w: Vec<f64>,
    g_n: Vec<f64>,
    u_b: f64,
    gb: Vec<f64>,
    avf: GaussLegendre,
    delta: Vec<f64>,
    trial: Vec<f64>,
    rhs: Vec<f64>,
}

impl Stepper {
    /// Scratch space for `mesh`.
    #[must_use]
    pub fn new(mesh: &Mesh) -> Self {
        let n = mesh.dofs();
        let v = vec![0.0; n];
        Self {
            band: mesh.band(),
            r: v.clone(),
            z: v.clone(),
            jx: v.clone(),
            w: v.clone(),
            g_n: v.clone(),
            u_b: 0.0,
            gb: v.clone(),
            avf: GaussLegendre::new(AVF_POINTS),
            delta: v.clone(),
            trial: v.clone(),
            rhs: vec![0.0; n - CLAMPED],
        }
    }

    /// The mean of the bending gradient along the step into `self.gb`
    /// (theory T7): the Gauss rule in `tau` on `dU_b/dd (d_n + tau Delta)`,
    /// then along `Delta` the defect of the energy balance
    /// `gb . Delta = U_b(d_n + Delta) - U_b(d_n)` when it exceeds the
    /// energies' round-off.
    fn bending_mean(&mut self, mesh: &Mesh, s: &State) {
        let n = mesh.dofs();
        self.gb.fill(0.0);
        for (&tau, &w) in self.avf.nodes.iter().zip(&self.avf.weights) {
            for i in 0..n {
                self.trial[i] = s.d[i] + tau * self.delta[i];
            }
            mesh.bending(&self.trial, Some((&mut self.gb, w)), None);
        }
        for i in 0..n {
            self.trial[i] = s.d[i] + self.delta[i];
        }
        let u_next = mesh.bending(&self.trial, None, None);
        let (mut work, mut norm) = (0.0, 0.0);
        for i in free_dofs(n) {
            work += self.gb[i] * self.delta[i];
            norm += self.delta[i] * self.delta[i];
        }
        let defect = u_next - self.u_b - work;
        if norm > 0.0 && defect.abs() > 4.0 * f64::EPSILON * (u_next.abs() + self.u_b.abs()) {
            for i in free_dofs(n) {
                self.gb[i] += defect / norm * self.delta[i];
            }
        }
    }

    /// Residual of the step equations at `self.delta` into `self.r`:
    ///
    /// ```text
    /// R = M [ 2 Delta / h^2 - 2 v_n / h + J (2 Omega Delta / h + Omega' w) - Omega^2 P w ]
    ///   + gb + (g(d_n) + 4 g(d_n + Delta/2) + g(d_n + Delta)) / 6 - F,
    /// w = q_ref + d_n + Delta / 2,   g = dU_a/dd,   gb the mean of dU_b/dd
    /// ```
    fn residual(&mut self, mesh: &Mesh, s: &State, h: f64, dr: &Drive) {
        let n = mesh.dofs();
        self.bending_mean(mesh, s);
        self.r.copy_from_slice(&self.gb);
        for i in 0..n {
            self.w[i] = s.d[i] + 0.5 * self.delta[i];
        }
        mesh.axial(&self.w, Some((&mut self.r, 4.0 / 6.0)), None);
        for i in 0..n {
            self.trial[i] = s.d[i] + self.delta[i];
        }
        mesh.axial(&self.trial, Some((&mut self.r, 1.0 / 6.0)), None);
        for i in 0..n {
            self.r[i] += self.g_n[i] / 6.0;
            self.w[i] += mesh.q_ref[i];
            self.trial[i] = 2.0 * dr.omega / h * self.delta[i] + dr.omega_dot * self.w[i];
        }
        spin_j(&self.trial, &mut self.jx);
        let om2 = dr.omega * dr.omega;
        for i in 0..n {
            let p = if i % 3 == 2 { 0.0 } else { 1.0 };
            self.z[i] = 2.0 / (h * h) * self.delta[i] - 2.0 / h * s.v[i] + self.jx[i] - om2 * p * self.w[i];
        }
        mesh.mass_apply(&self.z, &mut self.r);
        let mut f = std::mem::take(&mut self.trial);
        f.fill(0.0);
        mesh.gravity_load(dr.gravity, &mut f);
        for (r, f) in self.r.iter_mut().zip(&f) {
            *r -= f;
        }
        self.trial = f;
    }

    /// Newton's matrix `dR/dDelta` at `self.delta` into the band.
    fn tangent(&mut self, mesh: &Mesh, s: &State, h: f64, dr: &Drive) {
        self.band.clear();
        mesh.add_mass(crate::mesh::IDENTITY, 2.0 / (h * h), &mut self.band);
        mesh.add_mass(SPIN, 2.0 * dr.omega / h + 0.5 * dr.omega_dot, &mut self.band);
        mesh.add_mass(PLANE, -0.5 * dr.omega * dr.omega, &mut self.band);
        let n = mesh.dofs();
        for (&tau, &w) in self.avf.nodes.iter().zip(&self.avf.weights) {
            for i in 0..n {
                self.trial[i] = s.d[i] + tau * self.delta[i];
            }
            mesh.add_bending_tangent(&self.trial, w * tau, &mut self.band);
        }
        for i in 0..n {
            self.w[i] = s.d[i] + 0.5 * self.delta[i];
            self.trial[i] = s.d[i] + self.delta[i];
        }
        mesh.add_axial_tangent(&self.w, 1.0 / 3.0, &mut self.band);
        mesh.add_axial_tangent(&self.trial, 1.0 / 6.0, &mut self.band);
    }

    /// Advances `s` by `h` \[s\] under `drive` (taken at the step's midpoint).
    ///
    /// # Errors
    /// [`ReferenceError::NoConvergence`] after [`MAX_NEWTON_ITERATIONS`],
    /// [`ReferenceError::Singular`] for a zero or non-finite pivot; `s` is
    /// then unchanged.
    pub fn step(
        &mut self,
        mesh: &Mesh,
        s: &mut State,
        h: f64,
        drive: &Drive,
    ) -> Result<StepInfo, ReferenceError> {
        let n = mesh.dofs();
        let scale = mesh.length + mesh.hub_radius;
        self.g_n.fill(0.0);
        mesh.axial(&s.d, Some((&mut self.g_n, 1.0)), None);
        self.u_b = mesh.bending(&s.d, None, None);
        for i in 0..n {
            self.delta[i] = h * s.v[i];
        }
        let mut increment = f64::INFINITY;
        for iterations in 0..=MAX_NEWTON_ITERATIONS {
            self.residual(mesh, s, h, drive);
            if increment <= NEWTON_TOLERANCE * scale {
                let energy_residual = free_dofs(n).map(|i| self.r[i] * self.delta[i]).sum::<f64>().abs();
                for i in free_dofs(n) {
                    s.d[i] += self.delta[i];
                    s.v[i] = 2.0 * self.delta[i] / h - s.v[i];
                }
                s.t += h;
                return Ok(StepInfo { iterations, energy_residual });
            }
            if iterations == MAX_NEWTON_ITERATIONS {
                break;
            }
            self.tangent(mesh, s, h, drive);
            for (b, i) in self.rhs.iter_mut().zip(free_dofs(n)) {
                *b = -self.r[i];
            }
            self.band.solve_in_place(&mut self.rhs).map_err(|pivot| ReferenceError::Singular {
                stage: "time step",
                t: s.t,
                pivot,
            })?;
            increment = 0.0;
            for (i, x) in free_dofs(n).zip(&self.rhs) {
                self.delta[i] += x;
                increment = increment.max(x.abs());
            }
            if !increment.is_finite() {
                break;
            }
        }
        Err(ReferenceError::NoConvergence {
            stage: "time step",
            t: s.t,
            iterations: MAX_NEWTON_ITERATIONS,
            increment: increment / scale,
        })
    }
}

/// The Jacobi integral at constant spin `Omega` \[rad/s\] and constant
/// rotating-frame gravity `g` \[m/s^2\] (theory T7):
///
/// ```text
/// H = v.M v / 2 + U_b(d) + U_a(d) - Omega^2 q.M P q / 2 - F.d,   q = q_ref + d
/// ```
///
/// \[J\]; the integrator conserves it up to the Newton residuals
/// ([`StepInfo::energy_residual`]) and round-off.
#[must_use]
pub fn jacobi_integral(mesh: &Mesh, s: &State, omega: f64, g: [f64; 3]) -> f64 {
    let n = mesh.dofs();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut tmp = vec![0.0; n];
    mesh.mass_apply(&s.v, &mut tmp);
    let kinetic = 0.5 * dot(&s.v, &tmp);
    let bending = mesh.bending(&s.d, None, None);
    let axial = mesh.axial(&s.d, None, None);
    let q: Vec<f64> = (0..n).map(|i| if i % 3 == 2 { 0.0 } else { mesh.q_ref[i] + s.d[i] }).collect();
    tmp.fill(0.0);
    mesh.mass_apply(&q, &mut tmp);
    let centrifugal = -0.5 * omega * omega * dot(&q, &tmp);
    tmp.fill(0.0);
    mesh.gravity_load(g, &mut tmp);
    kinetic + bending + axial + centrifugal - dot(&tmp, &s.d)
}
