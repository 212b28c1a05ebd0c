//! The terms [`crate::Model::SecondOrder`] adds to [`crate::Model::Stiffened`]:
//! the foreshortening `s(x) = int_0^x (1 - sqrt(1 - v'^2 - w'^2))` moves the
//! beam's points axially by `-s`, so (crate docs, "Kept and dropped terms")
//! the position is `r = (X - s, v, w)` exactly, the kinetic energy keeps
//! `1/2 int s'^2 dm` and the rotating-frame loads act on `r`, not on the
//! undeformed `(X, v, w)`. With `A = v'^2 + w'^2` and `s = s_2 + r`, `s_2 =
//! 1/2 int_0^x A` (the quadratic part, in the matrices `D`) and `r = int_0^x
//! g(A)` (the remainder, `g(A) = 1 - sqrt(1 - A) - A/2 = A^2/8 + A^3/16 +
//! ...`, `exact.rs`), this adds, per unit mass at each point,
//!
//! ```text
//! Coriolis of the foreshortening   2 s' (omega_z, -omega_y) on (v, w);   2 (omega_y w' - omega_z v') on -s   (S1)
//! rigid loads on -s e_x            -s (A_yx, A_zx) on (v, w)                                             (S2)
//! deflection-dependent axial load  (-A_xx s + A_xy v + A_xz w) on -s                                     (S3)
//! axial inertia                    -s'' on -s  (mass matrix M_s + int u u^T dm, u = ds/dq)               (S4)
//! exact foreshortening             U = int N g(A) dx  (N A^2 / 8 its quartic)                            (S5)
//! exact curvature                  U = 1/2 int c (EI_y v'v'' + EI_z w'w'') / (1 - A) dx,  c = v'v'' + w'w''   (S6)
//! axial elasticity (finite EA)     -s -> u_e - s in S1-S4, U_a = EA/2 int u_e'^2 dx,                     (S7)
//!                                  and v', v'' -> p = v'/(1 + u_e'), p' in U_1 and S6
//! ```
//!
//! with `A = (|omega|^2 I - omega omega^T) - [dot omega]x` (the rigid
//! load per unit mass is `g - a_O + A r`) and `N` the Stiffened tension.
//! (S6) is exact for one bending plane and for `EI_y = EI_z`; for two
//! different stiffnesses bent in both planes it is the symmetric form
//! without the section's twist (torsion is not modelled). (S7), only
//! with [`crate::FlexBeamBuilder::ea_ratio`], adds axial coordinates
//! `a` (the stretch `u_e = sum a_j psi_j`); its derivation is in
//! [`crate::axial`]. The vectors of this module then run over `(q, a)`
//! (`2n + m` entries) and `s` stands for the shortening `s - psi . a`;
//! the bending law becomes the rate of turn of the stretched tangent
//! (`stretched.rs`; its part beyond the linear `EI/2 int v''^2` is added
//! here, and S6 is then taken in `p`, as its quartic: the factor
//! `1 / (1 - A)` is the inextensible curvature's).
//!
//! Every term of S1-S6 is a quadratic polynomial in the point values `s`,
//! `v`, `w`, `c`, `f(A)` (`v`, `w` linear in `q`; `c`, `A` quadratic), so
//! the discrete gradient is the midpoint gradient with those values
//! averaged over the step's ends (`second_step.rs`), where a value's
//! change over the step is exact: the quadratics' through their midpoint
//! gradients, `f(A)`'s (`g`, `1/(1 - A)`, and `s`'s remainder, their
//! cumulative integral) through the divided difference of `f` times `A`'s
//! midpoint gradient (`exact.rs`); S7's strain energy is
//! a polynomial whose gradient's mean along the step a 3-point Gauss rule
//! integrates exactly, and its bending law, rational in the stretch, adds
//! Gonzalez's correction to that mean (`stretched.rs`). The integrals run on the same
//! composite Gauss rule as [`crate::matrices`], with the foreshortening
//! matrices `D(xi) = int_0^xi phi' phi'^T` tabulated at its nodes (computed
//! once per beam).

mod exact;
mod stretched;
mod tables;

use crate::motion::BaseMotion;
use flexhub_exact::quadrature::GaussLegendre;

/// Gauss points per panel of the second-order tables' rule.
const POINTS: usize = 12;

/// Gauss points of the strain energy's discrete gradient (S7): exact for
/// its gradient, a polynomial of degree 5 along the step.
const AVF_POINTS: usize = 3;

/// Panels of that rule for `n` modes: `max(2, ceil(n / 3))`. Measured: at
/// `n = 8` the Kane peak (`Omega_s = 6`) with 2, 3 and 16 panels agrees
/// to 1e-10 m (the integrands are smooth products of four shapes; the
/// cost of a step is proportional to the number of points). The end
/// panels are then graded into the shapes' boundary layers (`tables.rs`,
/// [`flexhub_exact::quadrature::graded_cuts`] down to
/// `crate::matrices::LAYER_PANEL` layer widths, as the modal integrals):
/// on a rotating basis at its design `eta` the 2 uniform panels of
/// `n = 4` left the potential a relative `-4.3e-4` off at `eta = 100` and
/// `-5.6e-3` at 1000 (`exact.rs` tests); graded, round-off.
fn panels(n: usize) -> usize {
    n.div_ceil(3).max(2)
}

/// Which second-order terms a [`crate::Model::SecondOrder`] beam keeps
/// (module docs of `second_order`, S1-S6): all by default. Switching
/// some off measures what each contributes (`tests/second_order.rs`); a
/// partial set is no longer energy-consistent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(clippy::struct_excessive_bools)]
pub struct SecondOrderTerms {
    /// (S1) The Coriolis force of the foreshortening and on it.
    pub coriolis: bool,
    /// (S2) The rigid (Euler, centrifugal) loads on the foreshortened shape.
    pub foreshortened_loads: bool,
    /// (S3) The deflection-dependent part of the axial load.
    pub axial_load: bool,
    /// (S4) The axial inertia of the foreshortening (`s''`).
    pub axial_inertia: bool,
    /// (S5) The tension's potential on the foreshortening beyond its
    /// quadratic (the foreshortening of S1-S4 is exact whatever this flag).
    pub exact_foreshortening: bool,
    /// (S6) The curvature beyond `v''^2 + w''^2` (with finite EA, its
    /// quartic in the stretched slope, S7).
    pub exact_curvature: bool,
}

impl Default for SecondOrderTerms {
    fn default() -> Self {
        Self::all()
    }
}

impl SecondOrderTerms {
    /// Every term (the model proper).
    #[must_use]
    pub fn all() -> Self {
        Self {
            coriolis: true,
            foreshortened_loads: true,
            axial_load: true,
            axial_inertia: true,
            exact_foreshortening: true,
            exact_curvature: true,
        }
    }
    /// No term: the model steps as [`crate::Model::Stiffened`] (through the
    /// second-order integrator).
    #[must_use]
    pub fn none() -> Self {
        Self {
            coriolis: false,
            foreshortened_loads: false,
            axial_load: false,
            axial_inertia: false,
            exact_foreshortening: false,
            exact_curvature: false,
        }
    }
}

/// The base motion's coefficients of the second-order terms.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Loads {
    axx: f64,
    axy: f64,
    axz: f64,
    ayx: f64,
    azx: f64,
    wy: f64,
    wz: f64,
    /// The Stiffened tension's coefficients (`N = spin N_W + axial N_A`).
    spin: f64,
    axial: f64,
}

impl Loads {
    pub(crate) fn new(m: &BaseMotion) -> Self {
        let (w, a) = (m.angular_velocity, m.angular_acceleration);
        let f = m.gravity - m.linear_acceleration;
        Self {
            axx: w.y * w.y + w.z * w.z,
            axy: -w.x * w.y + a.z,
            axz: -w.x * w.z - a.y,
            ayx: -w.x * w.y - a.z,
            azx: -w.x * w.z + a.y,
            wy: w.y,
            wz: w.z,
            spin: w.y * w.y + w.z * w.z,
            axial: f.x,
        }
    }
}

/// The point values of one configuration at every point (module docs):
/// foreshortening `s` \[m\] and, in `xi`-derivatives, the slopes
/// `p = phi' . q` and curvatures `r = phi'' . q` of both planes \[m\].
#[derive(Debug, Clone, Default)]
pub(crate) struct PointValues {
    pub s: Vec<f64>,
    pub py: Vec<f64>,
    pub pz: Vec<f64>,
    pub ry: Vec<f64>,
    pub rz: Vec<f64>,
}

impl PointValues {
    fn new(points: usize) -> Self {
        let z = || vec![0.0; points];
        Self { s: z(), py: z(), pz: z(), ry: z(), rz: z() }
    }
}

/// Shape values at the quadrature nodes and the tip, and the beam's
/// weights there (computed once per beam).
#[derive(Debug, Clone)]
pub(crate) struct Tables {
    pub(crate) n: usize,
    /// Quadrature nodes on the beam; index `points` is the tip mass.
    points: usize,
    pub(crate) phi: Vec<f64>,
    pub(crate) dphi: Vec<f64>,
    ddphi: Vec<f64>,
    /// `D(xi_k)`, column-major n x n per point \[-\].
    fore: Vec<f64>,
    /// Mass of each point \[kg\].
    mass: Vec<f64>,
    /// `xi` weight of each beam node \[-\].
    pub(crate) weight: Vec<f64>,
    /// `N_W`, `N_A` at each beam node \[kg\], \[kg/m\] x m.
    n_w: Vec<f64>,
    n_a: Vec<f64>,
    pub(crate) length: f64,
    /// `(EI_y, EI_z)` at each beam node \[N m^2\] (S6).
    ei: Vec<[f64; 2]>,
    /// Axial shapes (S7): `m`, `psi_j` at every point (`m` per point),
    /// `R + X` at every point \[m\], the stiffnesses `k_j` \[N/m\].
    pub(crate) m: usize,
    psi: Vec<f64>,
    arm: Vec<f64>,
    ka: Vec<f64>,
    /// `psi_j'` at the beam nodes (`xi`-derivatives), `EA` \[N\], and the
    /// 3-point Gauss rule of the strain energy's discrete gradient.
    pub(crate) dpsi: Vec<f64>,
    /// `psi_j''` at the beam nodes (`xi`-derivatives; the stretch gradient
    /// of the bending law, S7).
    pub(crate) ddpsi: Vec<f64>,
    pub(crate) ea: f64,
    pub(crate) avf: GaussLegendre,
    /// Each panel's `xi`-width (graded into the shapes' boundary layers,
    /// `tables.rs`) and the cumulative weights (`exact.rs`, `POINTS x
    /// POINTS`, row-major; times the width on the beam).
    widths: Vec<f64>,
    within: Vec<f64>,
}

impl Tables {
    /// Number of points (beam nodes and the tip).
    pub(crate) fn len(&self) -> usize {
        self.points + 1
    }

    /// A zeroed set of point values.
    pub(crate) fn point_values(&self) -> PointValues {
        PointValues::new(self.len())
    }

    /// Number of coordinates, `2n + m` (bending of both planes, axial).
    pub(crate) fn coordinates(&self) -> usize {
        2 * self.n + self.m
    }

    /// Number `m` of axial coordinates (0: inextensible).
    pub(crate) fn axial_modes(&self) -> usize {
        self.m
    }

    /// The axial stiffnesses `k_j` \[N/m\] (S7; empty when inextensible).
    pub(crate) fn axial_stiffness(&self) -> &[f64] {
        &self.ka
    }

    /// `psi_j` at point `k` (S7; empty when inextensible).
    fn psi_at(&self, k: usize) -> &[f64] {
        &self.psi[k * self.m..(k + 1) * self.m]
    }

    /// `u_k = dx_k/d(q, a) = (D_k q / l, -psi_k)` into `u` (`2n + m`) and
    /// the shortening `x_k = 1/2 u_k . q - psi_k . a` \[m\] (S7; without
    /// axial coordinates `x_k = s_k`).
    fn foreshortening(&self, k: usize, q: &[f64], u: &mut [f64]) -> f64 {
        let n2 = 2 * self.n;
        let s = self.bending_foreshortening(k, q, u);
        let mut x = s;
        for ((uj, &p), &a) in u[n2..].iter_mut().zip(self.psi_at(k)).zip(&q[n2..]) {
            *uj = -p;
            x -= p * a;
        }
        x
    }

    /// `ds_k/dq = D_k q / l` into `u[..2n]` (the rest zeroed) and the
    /// bending foreshortening `s_k = 1/2 u_k . q` \[m\].
    fn bending_foreshortening(&self, k: usize, q: &[f64], u: &mut [f64]) -> f64 {
        let n = self.n;
        let d = &self.fore[k * n * n..(k + 1) * n * n];
        let il = 1.0 / self.length;
        u.fill(0.0);
        let (uy, uz) = u[..2 * n].split_at_mut(n);
        for (j, col) in d.chunks_exact(n).enumerate() {
            let (a, b) = (q[j] * il, q[n + j] * il);
            for ((y, z), c) in uy.iter_mut().zip(uz.iter_mut()).zip(col) {
                *y += c * a;
                *z += c * b;
            }
        }
        0.5 * u[..2 * n].iter().zip(q).map(|(a, b)| a * b).sum::<f64>()
    }

    /// `(phi . x_y, phi . x_z)` for the shape values `f` at point `k`.
    pub(crate) fn pair(&self, f: &[f64], k: usize, x: &[f64]) -> (f64, f64) {
        let n = self.n;
        let f = &f[k * n..(k + 1) * n];
        let (mut y, mut z) = (0.0, 0.0);
        for i in 0..n {
            y += f[i] * x[i];
            z += f[i] * x[n + i];
        }
        (y, z)
    }

    /// The point values of configuration `q` into `out`; `u` is scratch (2n).
    pub(crate) fn values(&self, q: &[f64], u: &mut [f64], out: &mut PointValues) {
        for k in 0..self.len() {
            out.s[k] = self.foreshortening(k, q, u);
            (out.py[k], out.pz[k]) = self.pair(&self.dphi, k, q);
            (out.ry[k], out.rz[k]) = self.pair(&self.ddphi, k, q);
        }
        self.add_remainder(q, &mut out.s);
    }

    /// The second-order generalised force of a step from `q0` (point
    /// values `v0`) to `q0 + dq`, evaluated as the discrete gradient
    /// (module docs), with the rate `rate` (`dq / h`; the state's rate
    /// for the continuous force, `dq = 0`), into `out` (2n, overwritten).
    /// `kinetic(k, u_k, ds_k)` gives the weight of `dm_k u_k` to subtract
    /// (the axial inertia, S4). With `mass_out`, also accumulates
    /// `sum dm u_m u_m^T` into it (2n x 2n, column-major).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn force(
        &self,
        terms: &SecondOrderTerms,
        loads: &Loads,
        (q0, v0): (&[f64], &PointValues),
        dq: &[f64],
        rate: &[f64],
        (u, qm, prefix): (&mut [f64], &mut [f64], &mut [f64]),
        mut kinetic: impl FnMut(usize, &[f64], f64) -> f64,
        out: &mut [f64],
        mut mass_out: Option<&mut [f64]>,
    ) {
        let n = self.n;
        let n2 = 2 * n;
        out.fill(0.0);
        for ((m, a), b) in qm.iter_mut().zip(q0).zip(dq) {
            *m = a + 0.5 * b;
        }
        let il = 1.0 / self.length;
        prefix.fill(0.0);
        let mut panel = exact::Panel::default();
        for k in 0..self.len() {
            // u at the midpoint q_m = q0 + dq/2 (in `qm`), column by column.
            let d = &self.fore[k * n * n..(k + 1) * n * n];
            u.fill(0.0);
            let (uy, uz) = u[..n2].split_at_mut(n);
            for (j, col) in d.chunks_exact(n).enumerate() {
                let (a, b) = (qm[j] * il, qm[n + j] * il);
                for ((y, z), c) in uy.iter_mut().zip(uz.iter_mut()).zip(col) {
                    *y += c * a;
                    *z += c * b;
                }
            }
            // The remainder's discrete gradient (`exact.rs`), panel by panel.
            let first = k - k % POINTS;
            if k < self.points && k == first {
                panel = self.panel(first, (&v0.py, &v0.pz), dq);
            }
            self.add_remainder_gradient(k, first, &panel, prefix, u);
            if k < self.points && k + 1 == first + POINTS {
                self.close_panel(first, &panel, prefix);
            }
            let psi = self.psi_at(k);
            for (uj, &p) in u[n2..].iter_mut().zip(psi) {
                *uj = -p;
            }
            let ds: f64 = u.iter().zip(dq).map(|(a, b)| a * b).sum();
            let s_bar = v0.s[k] + 0.5 * ds;
            let dm = self.mass[k];
            let (phi_y, phi_z) = self.pair(&self.phi, k, q0);
            let (dv, dw) = self.pair(&self.phi, k, dq);
            let (vm, wm) = (phi_y + 0.5 * dv, phi_z + 0.5 * dw);
            let (vd, wd) = self.pair(&self.phi, k, rate);
            let sd: f64 = (0..u.len()).map(|i| u[i] * rate[i]).sum();
            // Coefficients of dm u (axial) and dm phi (transverse y, z).
            let (mut cu, mut cy, mut cz) = (0.0, 0.0, 0.0);
            if terms.coriolis {
                cy += 2.0 * loads.wz * sd;
                cz -= 2.0 * loads.wy * sd;
                cu += 2.0 * (loads.wy * wd - loads.wz * vd);
            }
            if terms.foreshortened_loads {
                cy -= loads.ayx * s_bar;
                cz -= loads.azx * s_bar;
            }
            if terms.axial_load {
                cu -= -loads.axx * s_bar + loads.axy * vm + loads.axz * wm;
            }
            if terms.axial_inertia {
                cu -= kinetic(k, u, ds);
            }
            let phi = &self.phi[k * n..(k + 1) * n];
            for i in 0..n {
                out[i] += dm * (cu * u[i] + cy * phi[i]);
                out[n + i] += dm * (cu * u[n + i] + cz * phi[i]);
            }
            if self.m > 0 {
                // (S7) the undeformed configuration's axial load on u_e (module `axial`).
                let f0 = loads.axial + loads.spin * self.arm[k];
                for ((o, &uj), &p) in out[n2..].iter_mut().zip(&u[n2..]).zip(psi) {
                    *o += dm * (cu * uj + f0 * p);
                }
            }
            if let (Some(m), true) = (mass_out.as_deref_mut(), terms.axial_inertia) {
                for (col, &uj) in m.chunks_exact_mut(u.len()).zip(u.iter()) {
                    let uj = dm * uj;
                    for (x, &ui) in col.iter_mut().zip(u.iter()) {
                        *x += ui * uj;
                    }
                }
            }
            if k < self.points {
                self.geometry_force(terms, loads, k, v0, dq, out);
            }
        }
        if self.m > 0 {
            let (mut ends, mut scale) = ([0.0; 3], 0.0);
            for k in 0..self.points {
                self.strain_force(k, q0, dq, out);
                let node = self.stretched_force(k, q0, dq, terms.exact_curvature, out);
                for (a, b) in ends.iter_mut().zip(node) {
                    *a += b;
                }
                scale += node[0].abs() + node[1].abs();
            }
            stretched::balance(out, dq, ends, scale);
        }
    }

    /// Subtracts the discrete gradients of (S5) and (S6) at beam node `k`.
    fn geometry_force(
        &self,
        terms: &SecondOrderTerms,
        loads: &Loads,
        k: usize,
        v0: &PointValues,
        dq: &[f64],
        out: &mut [f64],
    ) {
        // With finite EA the curvature's quartic is the stretched law's (S7, `stretched.rs`).
        let curvature = terms.exact_curvature && self.m == 0;
        if !(terms.exact_foreshortening || curvature) {
            return;
        }
        let n = self.n;
        let l = self.length;
        let (dpy, dpz) = self.pair(&self.dphi, k, dq);
        let (dry, drz) = self.pair(&self.ddphi, k, dq);
        // Midpoint and end values of the slopes and curvatures.
        let (py, pz, ry, rz) = (v0.py[k], v0.pz[k], v0.ry[k], v0.rz[k]);
        let (pym, pzm, rym, rzm) = (py + 0.5 * dpy, pz + 0.5 * dpz, ry + 0.5 * dry, rz + 0.5 * drz);
        let (py1, pz1, ry1, rz1) = (py + dpy, pz + dpz, ry + dry, rz + drz);
        let dphi = &self.dphi[k * n..(k + 1) * n];
        let ddphi = &self.ddphi[k * n..(k + 1) * n];
        let w = self.weight[k];
        let (mut gy, mut gz) = (0.0, 0.0);
        let (mut hy, mut hz) = (0.0, 0.0);
        if terms.exact_foreshortening {
            // U = w l N g(A) (`exact.rs`); grad = its divided difference times grad A(q_m).
            let tension = loads.spin * self.n_w[k] + loads.axial * self.n_a[k];
            let c = self.tension_slope(k, tension, (py, pz), (py1, pz1));
            gy += c * pym;
            gz += c * pzm;
        }
        if curvature {
            // U = w / (2 l^5) h P, P = C CE, h = 1/(1 - A): the mean of h times P's
            // discrete gradient, grad_y P = (CE_bar + EI_y C_bar) (phi' r_y + phi'' p_y),
            // plus P_bar h_0 h_1 grad A (the divided difference of h is h_0 h_1).
            let [ey, ez] = self.ei[k];
            let (c0, c1) = (py * ry + pz * rz, py1 * ry1 + pz1 * rz1);
            let (ce0, ce1) = (ey * py * ry + ez * pz * rz, ey * py1 * ry1 + ez * pz1 * rz1);
            let (c_bar, ce_bar) = (0.5 * (c0 + c1), 0.5 * (ce0 + ce1));
            let (h0, h1) = (self.curvature_factor(py, pz), self.curvature_factor(py1, pz1));
            let c = w / (2.0 * l.powi(5));
            let ch = c * 0.5 * (h0 + h1);
            let (cy, cz) = (ch * (ce_bar + ey * c_bar), ch * (ce_bar + ez * c_bar));
            let ga = c * 0.5 * (c0 * ce0 + c1 * ce1) * h0 * h1 * 2.0 / (l * l);
            gy += cy * rym + ga * pym;
            gz += cz * rzm + ga * pzm;
            hy += cy * pym;
            hz += cz * pzm;
        }
        for i in 0..n {
            out[i] -= gy * dphi[i] + hy * ddphi[i];
            out[n + i] -= gz * dphi[i] + hz * ddphi[i];
        }
    }

    /// The second-order potential `V_nl(q)` \[J\] under a constant motion
    /// (point values `v` of `q`) and the axial kinetic energy
    /// `1/2 sum dm sigma_k^2` of the foreshortening rates `sigma` \[J\].
    pub(crate) fn energy(
        &self,
        terms: &SecondOrderTerms,
        loads: &Loads,
        q: &[f64],
        v: &PointValues,
        sigma: &[f64],
    ) -> f64 {
        let l = self.length;
        let n2 = 2 * self.n;
        let mut e = 0.0;
        for (k, &sig) in sigma.iter().enumerate() {
            let dm = self.mass[k];
            let s = v.s[k];
            if self.m > 0 {
                // (S7) the work of F_0 on u_e.
                let stretch: f64 = self.psi_at(k).iter().zip(&q[n2..]).map(|(p, a)| p * a).sum();
                e -= dm * (loads.axial + loads.spin * self.arm[k]) * stretch;
            }
            let (vk, wk) = self.pair(&self.phi, k, q);
            if terms.axial_load {
                // The (S2)-(S3) potential s (A_xy v + A_xz w) - A_xx s^2 / 2 (A symmetric at constant spin).
                e += dm * (s * (loads.axy * vk + loads.axz * wk) - 0.5 * loads.axx * s * s);
            }
            if terms.axial_inertia {
                e += 0.5 * dm * sig * sig;
            }
            if k < self.points {
                let w = self.weight[k];
                if self.m > 0 {
                    let [se, sp] = self.strain_values(k, q);
                    e += w * self.strain_density(se, sp).0;
                    e += self.stretched_energy(k, q, terms.exact_curvature);
                }
                if terms.exact_foreshortening {
                    let tension = loads.spin * self.n_w[k] + loads.axial * self.n_a[k];
                    e += self.tension_energy(k, tension, v.py[k], v.pz[k]);
                }
                if terms.exact_curvature && self.m == 0 {
                    let [ey, ez] = self.ei[k];
                    let (cy, cz) = (v.py[k] * v.ry[k], v.pz[k] * v.rz[k]);
                    let h = self.curvature_factor(v.py[k], v.pz[k]);
                    e += w / (2.0 * l.powi(5)) * h * (cy + cz) * (ey * cy + ez * cz);
                }
            }
        }
        e
    }

    /// `sigma_k = u_k(q) . v` (the foreshortening rates of a state) into `sigma`.
    pub(crate) fn rates(&self, q: &[f64], v: &[f64], u: &mut [f64], sigma: &mut [f64]) {
        for (k, out) in sigma.iter_mut().enumerate() {
            self.foreshortening(k, q, u);
            *out = u.iter().zip(v).map(|(a, b)| a * b).sum();
        }
        self.remainder_rates(q, v, false, sigma);
    }

    /// `x^T (d^2 s_k / dq^2) x` at `q` for a rate vector `x` at every point
    /// into `out` (the `x''` term of the continuous acceleration: `2 s_k(x)`
    /// of the quadratic part, constant in `a`, plus the remainder's).
    pub(crate) fn double_foreshortening(&self, q: &[f64], x: &[f64], u: &mut [f64], out: &mut [f64]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = 2.0 * self.bending_foreshortening(k, x, u);
        }
        self.remainder_rates(q, x, true, out);
    }
}
