//! The assembled beam: the mesh's constant matrices applied element by
//! element, the bending and axial energies with their gradients and
//! tangents, and the component patterns of the rotating frame (theory
//! T2-T6).
//!
//! Vectors are *full*: `6 (elements + 1)` values, node `k` at
//! `6k..6k+6` (`r` then `r'`), so the scalar Hermite value `s = 2k` (the
//! position) or `2k + 1` (the slope) of component `c` sits at `3 s + c`.
//! The root node is clamped but for its stretch: its position (`0..3`)
//! and the transverse components of its slope (`4, 5`) stay zero and
//! matrix sinks drop their rows and columns; the axial component of its
//! slope (index [`crate::band::ROOT_STRETCH`]) is free (theory T1), held
//! by the root strain's extrapolation condition (T4, [`RootStrain`]).

use crate::band::{Band, Sink, CLAMPED};
use crate::curvature::{self, BendingQuadrature};
use crate::element::{self, AxialQuadrature, RootStrain};
use crate::frame::FrameBending;
use crate::ReferenceBeam;
use flexhub_exact::{Plane, Section};

/// Component pattern `(c, d, coefficient)` of a 3 x 3 block.
pub type Pattern = &'static [(usize, usize, f64)];

/// The identity: `M (x) I`.
pub const IDENTITY: Pattern = &[(0, 0, 1.0), (1, 1, 1.0), (2, 2, 1.0)];
/// The spin axis' cross product `J v = e_z x v`: `M (x) J` (theory T6).
pub const SPIN: Pattern = &[(0, 1, -1.0), (1, 0, 1.0)];
/// The projection on the plane of rotation `P = -J^2`: `M (x) P`.
pub const PLANE: Pattern = &[(0, 0, 1.0), (1, 1, 1.0)];

/// A scaled tangent sink for [`Mesh::axial`]: `(add(i, j, value), scale)`.
pub type TangentSink<'a> = (&'a mut dyn FnMut(usize, usize, f64), f64);

/// The assembled beam.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Number of elements.
    pub elements: usize,
    /// Beam length `l` \[m\].
    pub length: f64,
    /// Hub radius `R` \[m\].
    pub hub_radius: f64,
    /// Tip point mass \[kg\].
    pub tip_mass: f64,
    /// Element mass matrices (scalar, T2), one per element.
    me: Vec<[[f64; 4]; 4]>,
    /// Bending quadratures (T3).
    bend: Vec<BendingQuadrature>,
    /// Element unit body-force loads (scalar, T5).
    fe: Vec<[f64; 4]>,
    /// Axial quadratures (T4).
    axial: Vec<AxialQuadrature>,
    /// The root strain's extrapolation condition (T4).
    root: RootStrain,
    /// Two bending stiffnesses (T3b): the section-frame law and its roll
    /// unknowns, in place of `bend`.
    frame: Option<FrameBending>,
    /// The straight reference configuration `r = (R + x, 0, 0)`,
    /// `r' = e_x` (full vector) \[m, -\].
    pub q_ref: Vec<f64>,
}

impl Mesh {
    /// The mesh of a beam (already validated).
    #[must_use]
    pub fn new(beam: &ReferenceBeam) -> Self {
        let p = &beam.beam;
        let n = beam.elements;
        let le = p.length / n as f64;
        let mesh = Self {
            me: vec![element::mass(le, p.rho_a); n],
            bend: vec![BendingQuadrature::new(le, p.ei); n],
            fe: vec![element::unit_load(le, p.rho_a); n],
            axial: vec![AxialQuadrature::new(le, beam.ea()); n],
            root: RootStrain::new(le, beam.ea()),
            ..Self::straight(beam)
        };
        if p.ei_out == p.ei {
            mesh
        } else {
            mesh.with_frame(FrameBending::uniform(n, le, p.ei_out, p.ei, beam.gj_ratio))
        }
    }

    /// The mesh of a beam (already validated) whose section varies as
    /// `table`, bending with both of its columns: flap `EI(x)` out of the
    /// plane of rotation and edge `EI(x)` in it (T3b; when the two columns
    /// are equal, [`Mesh::with_table`]'s isotropic law, T3). `rhoA(x)` and
    /// `EA(x) = K EI_edge(x) / l^2` as [`Mesh::with_table`] in the plane of
    /// rotation.
    #[must_use]
    pub fn with_section(beam: &ReferenceBeam, table: &Section) -> Self {
        let mesh = Self::with_table(beam, table, Plane::InPlane);
        if table.stiffness(Plane::OutOfPlane) == table.stiffness(Plane::InPlane) {
            mesh
        } else {
            let frame = FrameBending::tabled(beam.elements, beam.beam.length, table, beam.gj_ratio);
            mesh.with_frame(frame)
        }
    }

    /// Bends with the section-frame law `frame` (T3b): the roll unknowns
    /// join the full vector.
    fn with_frame(mut self, frame: FrameBending) -> Self {
        self.q_ref.resize(6 * (self.elements + 1) + self.elements, 0.0);
        self.bend.clear();
        self.frame = Some(frame);
        self
    }

    /// The mesh of a beam (already validated) whose section varies as
    /// `table` (stations as fractions of the length; `rhoA` and the `EI`
    /// of `plane` in place of the beam's, [`element::tabled`]); the axial
    /// stiffness follows the bending one, `EA(x) = K EI(x) / l^2` with
    /// the beam's `K = ea_ratio`, so the inextensible limit is as close
    /// everywhere along the span. Every component bends with the one `EI`
    /// of `plane`: exact for the planar problems (the modal analysis of
    /// one plane, a spin-up in the plane of rotation), not for motion in
    /// both planes at once.
    #[must_use]
    pub fn with_table(beam: &ReferenceBeam, table: &Section, plane: Plane) -> Self {
        let p = &beam.beam;
        let n = beam.elements;
        let le = p.length / n as f64;
        let k = beam.ea_ratio / (p.length * p.length);
        let elements: Vec<_> =
            (0..n).map(|e| element::tabled(e as f64 * le, le, p.length, table, plane)).collect();
        let axial = (0..n).map(|e| {
            let ea = |t: f64| k * table.stiffness_at(plane, (e as f64 + t) * le / p.length);
            AxialQuadrature::varying(le, ea)
        });
        let root = RootStrain::new(le, k * table.stiffness_at(plane, 0.0));
        Self {
            me: elements.iter().map(|m| m.mass).collect(),
            bend: (0..n)
                .map(|e| BendingQuadrature::tabled(e as f64 * le, le, p.length, table, plane))
                .collect(),
            fe: elements.iter().map(|m| m.load).collect(),
            axial: axial.collect(),
            root,
            ..Self::straight(beam)
        }
    }

    /// The straight reference configuration, without element matrices.
    fn straight(beam: &ReferenceBeam) -> Self {
        let p = &beam.beam;
        let n = beam.elements;
        let le = p.length / n as f64;
        let mut q_ref = vec![0.0; 6 * (n + 1)];
        for k in 0..=n {
            q_ref[6 * k] = p.hub_radius + le * k as f64;
            q_ref[6 * k + 3] = 1.0;
        }
        Self {
            elements: n,
            length: p.length,
            hub_radius: p.hub_radius,
            tip_mass: p.tip_mass,
            me: Vec::new(),
            bend: Vec::new(),
            fe: Vec::new(),
            axial: Vec::new(),
            root: RootStrain::new(le, 0.0),
            frame: None,
            q_ref,
        }
    }

    /// Length of a full vector: `6 (elements + 1)` centreline values, and
    /// with two bending stiffnesses (T3b) the `elements` roll angles of
    /// nodes `1..=elements` after them ([`crate::frame::roll_index`]).
    #[must_use]
    pub fn dofs(&self) -> usize {
        6 * (self.elements + 1) + if self.frame.is_some() { self.elements } else { 0 }
    }

    /// Whether full index `i` is a roll angle (T3b), not a centreline value.
    #[must_use]
    pub fn is_roll(&self, i: usize) -> bool {
        i >= 6 * (self.elements + 1)
    }

    /// Whether the beam bends with two stiffnesses (T3b).
    #[must_use]
    pub fn is_anisotropic(&self) -> bool {
        self.frame.is_some()
    }

    /// A zero Newton matrix for this mesh's free unknowns.
    #[must_use]
    pub fn band(&self) -> Band {
        if self.frame.is_some() {
            Band::with_roll(self.elements)
        } else {
            Band::zeros(self.dofs() - CLAMPED)
        }
    }

    /// Full index of the tip node's position.
    #[must_use]
    pub fn tip_index(&self) -> usize {
        6 * self.elements
    }

    fn apply(&self, mats: &[[[f64; 4]; 4]], x: &[f64], out: &mut [f64]) {
        for (e, mat) in mats.iter().enumerate() {
            let base = 6 * e;
            for (a, row) in mat.iter().enumerate() {
                for (b, &m) in row.iter().enumerate() {
                    for c in 0..3 {
                        out[base + 3 * a + c] += m * x[base + 3 * b + c];
                    }
                }
            }
        }
    }

    /// `out += M x`: beam mass (T2) plus the tip point mass.
    pub fn mass_apply(&self, x: &[f64], out: &mut [f64]) {
        self.apply(&self.me, x, out);
        let t = self.tip_index();
        for c in 0..3 {
            out[t + c] += self.tip_mass * x[t + c];
        }
    }

    /// `out += F`: the load of the body force `g` \[m/s^2\] on the beam
    /// and the tip mass (T5).
    pub fn gravity_load(&self, g: [f64; 3], out: &mut [f64]) {
        for (e, fe) in self.fe.iter().enumerate() {
            for (a, f) in fe.iter().enumerate() {
                for c in 0..3 {
                    out[6 * e + 3 * a + c] += f * g[c];
                }
            }
        }
        let t = self.tip_index();
        for c in 0..3 {
            out[t + c] += self.tip_mass * g[c];
        }
    }

    fn add_matrix(&self, mats: &[[[f64; 4]; 4]], pattern: Pattern, scale: f64, sink: &mut impl Sink) {
        for (e, mat) in mats.iter().enumerate() {
            let base = 6 * e;
            for (a, row) in mat.iter().enumerate() {
                for (b, &m) in row.iter().enumerate() {
                    for &(c, d, k) in pattern {
                        sink.add(base + 3 * a + c, base + 3 * b + d, scale * k * m);
                    }
                }
            }
        }
    }

    /// Adds `scale M (x) pattern` (beam and tip mass).
    pub fn add_mass(&self, pattern: Pattern, scale: f64, sink: &mut impl Sink) {
        self.add_matrix(&self.me, pattern, scale, sink);
        let t = self.tip_index();
        for &(c, d, k) in pattern {
            sink.add(t + c, t + d, scale * k * self.tip_mass);
        }
    }

    /// Theory T3: the bending energy `U_b(d) = EI/2 int |t'|^2 dx` \[J\]
    /// of the displacement `d` (full vector, [`crate::curvature`]); adds
    /// `grad_scale * dU_b/dd` to `grad` and `hess_scale * d^2U_b/dd^2` to
    /// `hess` when given.
    pub fn bending(
        &self,
        d: &[f64],
        mut grad: Option<(&mut [f64], f64)>,
        mut hess: Option<TangentSink<'_>>,
    ) -> f64 {
        if let Some(fb) = &self.frame {
            return self.frame_bending(fb, d, grad, hess);
        }
        let mut energy = 0.0;
        for (e, rule) in self.bend.iter().enumerate() {
            let base = 6 * e;
            for (w, g, b) in &rule.points {
                let (mut p, mut c) = ([1.0, 0.0, 0.0], [0.0; 3]);
                for a in 0..4 {
                    for k in 0..3 {
                        p[k] += g[a] * d[base + 3 * a + k];
                        c[k] += b[a] * d[base + 3 * a + k];
                    }
                }
                let (f, fp, fc) = curvature::density(&p, &c);
                energy += 0.5 * w * f;
                if let Some((grad, s)) = grad.as_mut() {
                    for a in 0..4 {
                        for k in 0..3 {
                            grad[base + 3 * a + k] += *s * 0.5 * w * (g[a] * fp[k] + b[a] * fc[k]);
                        }
                    }
                }
                if let Some((add, s)) = hess.as_mut() {
                    let [hpp, hpc, hcc] = curvature::density_hessian(&p, &c);
                    for a in 0..4 {
                        for bb in 0..4 {
                            let f = *s * 0.5 * w;
                            for k in 0..3 {
                                for l in 0..3 {
                                    let v = g[a] * g[bb] * hpp[k][l]
                                        + g[a] * b[bb] * hpc[k][l]
                                        + b[a] * g[bb] * hpc[l][k]
                                        + b[a] * b[bb] * hcc[k][l];
                                    add(base + 3 * a + k, base + 3 * bb + l, f * v);
                                }
                            }
                        }
                    }
                }
            }
        }
        energy
    }

    /// Adds `scale d^2U_b/dd^2` at `d` to `sink`.
    pub fn add_bending_tangent(&self, d: &[f64], scale: f64, sink: &mut impl Sink) {
        let mut add = |i, j, v| sink.add(i, j, v);
        self.bending(d, None, Some((&mut add, scale)));
    }

    /// Theory T4: the axial energy `U_a(d) = EA/2 int eps^2 dx` \[J\] of the
    /// displacement `d` (full vector), with the root strain's
    /// extrapolation condition ([`RootStrain`]); adds
    /// `grad_scale * dU_a/dd` to `grad` and `hess_scale * d^2U_a/dd^2` to
    /// `hess` when given.
    pub fn axial(
        &self,
        d: &[f64],
        mut grad: Option<(&mut [f64], f64)>,
        mut hess: Option<TangentSink<'_>>,
    ) -> f64 {
        let mut energy = 0.0;
        let mut de = [[0.0; 3]; 4];
        for (e, axial) in self.axial.iter().enumerate() {
            let base = 6 * e;
            for (a, da) in de.iter_mut().enumerate() {
                da.copy_from_slice(&d[base + 3 * a..base + 3 * a + 3]);
            }
            for (w, g) in &axial.points {
                let (dp, eps) = element::strain(g, &de);
                energy += 0.5 * w * eps * eps;
                let rp = [1.0 + dp[0], dp[1], dp[2]];
                if let Some((grad, s)) = grad.as_mut() {
                    for (a, ga) in g.iter().enumerate() {
                        for c in 0..3 {
                            grad[base + 3 * a + c] += *s * w * eps * ga * rp[c];
                        }
                    }
                }
                if let Some((add, s)) = hess.as_mut() {
                    for (a, ga) in g.iter().enumerate() {
                        for (b, gb) in g.iter().enumerate() {
                            let f = *s * w * ga * gb;
                            for c in 0..3 {
                                for dd in 0..3 {
                                    let delta = if c == dd { eps } else { 0.0 };
                                    add(base + 3 * a + c, base + 3 * b + dd, f * (delta + rp[c] * rp[dd]));
                                }
                            }
                        }
                    }
                }
            }
        }
        energy + self.root_strain(d, grad, hess)
    }

    /// The root strain's condition ([`RootStrain`]): its energy
    /// `W e^2 / 2` at `d`, with gradient and tangent as [`Mesh::axial`].
    fn root_strain(
        &self,
        d: &[f64],
        mut grad: Option<(&mut [f64], f64)>,
        mut hess: Option<TangentSink<'_>>,
    ) -> f64 {
        let mut de = [[0.0; 3]; 4];
        for (a, da) in de.iter_mut().enumerate() {
            da.copy_from_slice(&d[3 * a..3 * a + 3]);
        }
        let w = self.root.weight;
        let (mut defect, mut a) = (0.0, [[0.0; 3]; 4]);
        for (c, g) in &self.root.points {
            let (dp, eps) = element::strain(g, &de);
            defect += c * eps;
            for (k, ga) in g.iter().enumerate() {
                for (i, r) in [1.0 + dp[0], dp[1], dp[2]].iter().enumerate() {
                    a[k][i] += c * ga * r;
                }
            }
        }
        if let Some((grad, s)) = grad.as_mut() {
            for (k, ak) in a.iter().enumerate() {
                for i in 0..3 {
                    grad[3 * k + i] += *s * w * defect * ak[i];
                }
            }
        }
        if let Some((add, s)) = hess.as_mut() {
            for k in 0..4 {
                for l in 0..4 {
                    let geo: f64 = self.root.points.iter().map(|(c, g)| c * g[k] * g[l]).sum();
                    for i in 0..3 {
                        for j in 0..3 {
                            let delta = if i == j { defect * geo } else { 0.0 };
                            add(3 * k + i, 3 * l + j, *s * w * (a[k][i] * a[l][j] + delta));
                        }
                    }
                }
            }
        }
        0.5 * w * defect * defect
    }

    /// Adds `scale d^2U_a/dd^2` at `d` to `sink`.
    pub fn add_axial_tangent(&self, d: &[f64], scale: f64, sink: &mut impl Sink) {
        let mut add = |i, j, v| sink.add(i, j, v);
        self.axial(d, None, Some((&mut add, scale)));
    }
}

/// `J v` per 3-vector block of a full vector (theory T6).
pub fn spin_j(x: &[f64], out: &mut [f64]) {
    for (o, v) in out.chunks_exact_mut(3).zip(x.chunks_exact(3)) {
        o[0] = -v[1];
        o[1] = v[0];
        o[2] = 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexhub_beam::BeamParameters;

    fn beam() -> ReferenceBeam {
        let p =
            BeamParameters { length: 2.0, rho_a: 1.5, ei: 3.0, ei_out: 3.0, tip_mass: 0.4, hub_radius: 0.5 };
        ReferenceBeam::new(p).elements(3).ea_ratio(1e3)
    }

    struct Dense(Vec<Vec<f64>>);
    impl Sink for Dense {
        fn add(&mut self, i: usize, j: usize, v: f64) {
            self.0[i][j] += v;
        }
    }

    /// The axial and bending gradients and tangents are the derivatives
    /// of their energies: central differences agree to their O(h^2)
    /// truncation.
    #[test]
    fn gradients_and_tangents_are_derivatives() {
        let mut two = beam().gj_ratio(3.0);
        two.beam.ei_out = 7.0;
        for m in [Mesh::new(&beam()), Mesh::new(&two)] {
            derivatives(&m);
        }
    }

    /// With two bending stiffnesses (T3b), the roll unknowns included.
    fn derivatives(m: &Mesh) {
        let n = m.dofs();
        let free: Vec<usize> = crate::band::free_dofs(n).collect();
        let d: Vec<f64> =
            (0..n).map(|i| if free.contains(&i) { 0.05 * ((i as f64) * 1.3).sin() } else { 0.0 }).collect();
        type Energy = fn(&Mesh, &[f64], Option<(&mut [f64], f64)>, Option<TangentSink<'_>>) -> f64;
        let energies: [(&str, Energy); 2] = [("axial", Mesh::axial), ("bending", Mesh::bending)];
        for (name, energy) in energies {
            let mut g = vec![0.0; n];
            energy(m, &d, Some((&mut g, 1.0)), None);
            let mut h = Dense(vec![vec![0.0; n]; n]);
            let mut add = |i: usize, j: usize, v: f64| h.0[i][j] += v;
            energy(m, &d, None, Some((&mut add, 1.0)));
            let step = 1e-5;
            for &i in &free {
                let mut dp = d.clone();
                let mut dm = d.clone();
                dp[i] += step;
                dm[i] -= step;
                let fd = (energy(m, &dp, None, None) - energy(m, &dm, None, None)) / (2.0 * step);
                assert!((fd - g[i]).abs() < 1e-6 * (1.0 + g[i].abs()), "{name} grad {i}: {fd} vs {}", g[i]);
                let (mut gp, mut gm) = (vec![0.0; n], vec![0.0; n]);
                energy(m, &dp, Some((&mut gp, 1.0)), None);
                energy(m, &dm, Some((&mut gm, 1.0)), None);
                for &j in &free {
                    let fd = (gp[j] - gm[j]) / (2.0 * step);
                    assert!((fd - h.0[j][i]).abs() < 1e-6 * (1.0 + fd.abs()), "{name} hess {j},{i}");
                }
            }
        }
    }

    /// The bending energy vanishes for the straight beam turned rigidly
    /// and stretched along itself; its tangent there is the cubic beam's
    /// bending matrix in the two transverse directions and none along the
    /// beam; the mass matrix gives the beam's plus the tip's mass.
    #[test]
    fn rigid_modes_and_total_mass() {
        let b = beam();
        let m = Mesh::new(&b);
        let n = m.dofs();
        let (s, c) = 0.6_f64.sin_cos();
        // A rigid turn of the straight beam (positions and slopes), stretched
        // uniformly by 1.3 along itself: r = 1.3 (x - R) t + R t, r' = 1.3 t.
        let t = [c, s, 0.0];
        let mut d = vec![0.0; n];
        for k in 0..=b.elements {
            let x = m.q_ref[6 * k] - b.beam.hub_radius;
            for j in 0..3 {
                d[6 * k + j] = (b.beam.hub_radius + 1.3 * x) * t[j] - m.q_ref[6 * k + j];
                d[6 * k + 3 + j] = 1.3 * t[j] - m.q_ref[6 * k + 3 + j];
            }
        }
        assert!(m.bending(&d, None, None).abs() < 1e-12, "{}", m.bending(&d, None, None));
        let mut h = Dense(vec![vec![0.0; n]; n]);
        m.add_bending_tangent(&vec![0.0; n], 1.0, &mut h);
        let le = b.beam.length / b.elements as f64;
        let kb = element::bending(le, b.beam.ei);
        for i in (0..n).step_by(3) {
            assert!((0..n).all(|j| h.0[i][j] == 0.0), "no bending stiffness along the beam");
        }
        // The transverse part, assembled: compare the quadratic forms.
        let probe: Vec<f64> =
            (0..n).map(|i| if i % 3 == 0 { 0.0 } else { ((i as f64) * 0.7).cos() }).collect();
        let quad = |mat: &dyn Fn(usize, usize) -> f64| -> f64 {
            (0..n).map(|i| (0..n).map(|j| probe[i] * mat(i, j) * probe[j]).sum::<f64>()).sum()
        };
        let tangent = quad(&|i, j| h.0[i][j]);
        let mut cubic = 0.0;
        for e in 0..b.elements {
            for (a, row) in kb.iter().enumerate() {
                for (bb, &k) in row.iter().enumerate() {
                    for c in 1..3 {
                        cubic += probe[6 * e + 3 * a + c] * k * probe[6 * e + 3 * bb + c];
                    }
                }
            }
        }
        assert!((tangent - cubic).abs() < 1e-12 * cubic.abs(), "{tangent} vs {cubic}");
        let unit_x: Vec<f64> = (0..n).map(|i| if i % 6 == 0 { 1.0 } else { 0.0 }).collect();
        let mut mx = vec![0.0; n];
        m.mass_apply(&unit_x, &mut mx);
        let total: f64 = unit_x.iter().zip(&mx).map(|(a, b)| a * b).sum();
        let expected = b.beam.rho_a * b.beam.length + b.beam.tip_mass;
        assert!((total - expected).abs() < 1e-13 * expected);
    }
}
