//! The chain's derived physical data: one rigid segment per body, root
//! first, with its mass properties and the spring of the hinge at its
//! inner end. Both the MJCF writer and the rapier builder read these, so
//! the two engines get the same numbers.

use crate::spec::{ChainSpec, Discretisation, Section, AXIAL_INERTIA_FRACTION};
use flexhub_exact::quadrature::GaussLegendre;

/// A body's mass properties in its own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// Centre of mass in the body frame \[m\].
    pub pos: [f64; 3],
    /// Mass \[kg\].
    pub mass: f64,
    /// Principal moments about the centre of mass, body axes \[kg m^2\].
    pub diaginertia: [f64; 3],
}

impl Inertial {
    /// No mass.
    pub const ZERO: Self = Self { pos: [0.0; 3], mass: 0.0, diaginertia: [0.0; 3] };

    /// Sum of two mass distributions given with principal axes along the
    /// body axes; the cross terms of the parallel-axis shift are dropped,
    /// exact when the centres lie on a common coordinate axis (every chain
    /// body).
    #[must_use]
    pub fn combine(self, b: Inertial) -> Inertial {
        let a = self;
        let mass = a.mass + b.mass;
        if mass == 0.0 {
            return a;
        }
        let pos = [0, 1, 2].map(|k| (a.mass * a.pos[k] + b.mass * b.pos[k]) / mass);
        let shift = |p: [f64; 3], m: f64| {
            let d = [p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]];
            [
                m * (d[1] * d[1] + d[2] * d[2]),
                m * (d[0] * d[0] + d[2] * d[2]),
                m * (d[0] * d[0] + d[1] * d[1]),
            ]
        };
        let sa = shift(a.pos, a.mass);
        let sb = shift(b.pos, b.mass);
        Inertial {
            pos,
            mass,
            diaginertia: [0, 1, 2].map(|k| a.diaginertia[k] + b.diaginertia[k] + sa[k] + sb[k]),
        }
    }
}

/// One rigid segment of the chain, in its own frame: origin at its inner
/// end, `x` along the beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Length along the beam \[m\].
    pub length: f64,
    /// Mass properties: the uniform rod `rhoA len` at `len / 2` with the
    /// spec's section inertia, and for the last segment the tip mass, a
    /// point at `len`, merged in (parallel-axis theorem).
    pub inertial: Inertial,
    /// Stiffness of the hinge at the segment's inner end \[N m/rad\];
    /// `None` for the stub the cell-midpoint scheme welds to the hub.
    pub stiffness: Option<f64>,
}

impl ChainSpec {
    /// The segments, root first (see [`Discretisation`] for the lengths and
    /// springs of each scheme; with a [`ChainSpec::table`], see
    /// [`ChainSpec::table_segments`]).
    #[must_use]
    pub fn segments(&self) -> Vec<Segment> {
        if let Some(table) = &self.table {
            return self.table_segments(table);
        }
        let n = self.links;
        let h = self.link_length();
        let k = self.ei / h;
        let shape: Vec<(f64, Option<f64>)> = match self.discretisation {
            Discretisation::RootSpring => {
                (0..n).map(|j| (h, Some(if j == 0 { 2.0 * k } else { k }))).collect()
            }
            Discretisation::UniformSprings => (0..n).map(|_| (h, Some(k))).collect(),
            Discretisation::CellMidpoint => {
                let mut s = vec![(h / 2.0, None)];
                s.extend((1..n).map(|_| (h, Some(k))));
                s.push((h / 2.0, Some(k)));
                s
            }
        };
        let last = shape.len() - 1;
        shape
            .into_iter()
            .enumerate()
            .map(|(j, (len, stiffness))| {
                let rod = Inertial {
                    pos: [len / 2.0, 0.0, 0.0],
                    mass: self.rho_a * len,
                    diaginertia: self.section_inertia(len),
                };
                let inertial = if j == last && self.tip_mass > 0.0 {
                    rod.combine(Inertial { pos: [len, 0.0, 0.0], mass: self.tip_mass, diaginertia: [0.0; 3] })
                } else {
                    rod
                };
                Segment { length: len, inertial, stiffness }
            })
            .collect()
    }

    /// The segments of a beam with a section table, root first: the
    /// lengths and hinges of [`Discretisation`], each link's mass, centre
    /// of mass and transverse moment the integrals of the table's `rhoA`
    /// over its span (`int rhoA`, `int rhoA x`, `int rhoA (x - x_c)^2`,
    /// exact: Gauss-Legendre on every piece between stations,
    /// [`flexhub_exact::Section::integrate`]), plus the section's own
    /// `m r^2 / 4` for a [`Section::Cylinder`] (axial moments as
    /// [`ChainSpec::section_inertia`]); each hinge's spring the mean `EI` of
    /// the plane over its tributary length `L_j` (the half cells on either
    /// side of it, cut at the root) over `L_j`:
    ///
    /// ```text
    /// k_j = int_{trib j} EI dx / L_j^2     (RootSpring, CellMidpoint)
    /// k_j = int_{trib j} EI dx / (L_j h)   (UniformSprings)
    /// ```
    ///
    /// which is `2 EI/h` at the root and `EI/h` inside for a uniform `EI`
    /// (the uniform schemes' springs, their energy argument in the crate
    /// docs, with the curvature's weight `EI` averaged where it varies).
    #[must_use]
    pub fn table_segments(&self, table: &flexhub_exact::Section) -> Vec<Segment> {
        let (n, l) = (self.links, self.length);
        let h = 1.0 / n as f64; // in xi
                                // (start, length) in xi and the hinge's tributary (a, b, divisor
                                // in xi) at the segment's inner end.
        type Hinge = Option<(f64, f64, f64)>;
        let trib = |x: f64| ((x - h / 2.0).max(0.0), x + h / 2.0);
        let shape: Vec<(f64, f64, Hinge)> = match self.discretisation {
            Discretisation::RootSpring | Discretisation::UniformSprings => (0..n)
                .map(|j| {
                    let x = j as f64 * h;
                    let (a, b) = trib(x);
                    let div = if self.discretisation == Discretisation::RootSpring { b - a } else { h };
                    (x, h, Some((a, b, (b - a) * div)))
                })
                .collect(),
            Discretisation::CellMidpoint => {
                let mut s = vec![(0.0, h / 2.0, None)];
                s.extend((0..n).map(|j| {
                    let x = (j as f64 + 0.5) * h;
                    let len = if j + 1 == n { h / 2.0 } else { h };
                    (x, len, Some((j as f64 * h, (j + 1) as f64 * h, h * h)))
                }));
                s
            }
        };
        let rule = GaussLegendre::new(2);
        let last = shape.len() - 1;
        shape
            .into_iter()
            .enumerate()
            .map(|(j, (x0, len, hinge))| {
                let [m0, m1, _] = moments(table, x0, x0 + len, x0);
                let xc = m1 / m0; // from the segment's start, in xi
                let [_, _, m2] = moments(table, x0, x0 + len, x0 + xc);
                let mass = m0 * l;
                let line = m2 * l.powi(3);
                let diaginertia = match self.section {
                    Section::Cylinder { radius: r } => [mass * r * r / 2.0, line + mass * r * r / 4.0, 0.0],
                    Section::Line => [AXIAL_INERTIA_FRACTION * line, line, 0.0],
                };
                let rod = Inertial {
                    pos: [xc * l, 0.0, 0.0],
                    mass,
                    diaginertia: [diaginertia[0], diaginertia[1], diaginertia[1]],
                };
                let inertial = if j == last && self.tip_mass > 0.0 {
                    rod.combine(Inertial {
                        pos: [len * l, 0.0, 0.0],
                        mass: self.tip_mass,
                        diaginertia: [0.0; 3],
                    })
                } else {
                    rod
                };
                let stiffness = hinge.map(|(a, b, div)| {
                    let mut ei = 0.0;
                    table.integrate(a, b, &rule, |x, w| ei += w * table.stiffness_at(self.plane, x));
                    ei / (div * l)
                });
                Segment { length: len * l, inertial, stiffness }
            })
            .collect()
    }

    /// Joint spring constants \[N m/rad\], root first (the welded stub of
    /// the cell-midpoint scheme has none).
    #[must_use]
    pub fn joint_stiffness(&self) -> Vec<f64> {
        self.segments().iter().filter_map(|s| s.stiffness).collect()
    }
}

/// `[int m, int m (xi - c), int m (xi - c)^2]` over `[a, b]` (in `xi`) of
/// the table's mass per length \[kg/m\], exact (the integrands are cubic
/// between stations: 2-point Gauss-Legendre on every piece).
pub(crate) fn moments(table: &flexhub_exact::Section, a: f64, b: f64, c: f64) -> [f64; 3] {
    let mut out = [0.0; 3];
    table.integrate(a, b, &GaussLegendre::new(2), |x, w| {
        let m = w * table.mass_at(x);
        out[0] += m;
        out[1] += m * (x - c);
        out[2] += m * (x - c) * (x - c);
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Plane;

    #[test]
    fn root_spring_is_doubled() {
        let s = ChainSpec::nondimensional(Plane::InPlane, 4, 0.0, 0.0).unwrap();
        assert_eq!(s.joint_stiffness(), vec![8.0, 4.0, 4.0, 4.0]);
        let u = s.clone().with_discretisation(Discretisation::UniformSprings);
        assert_eq!(u.joint_stiffness(), vec![4.0; 4]);
        let c = s.clone().with_discretisation(Discretisation::CellMidpoint);
        assert_eq!(c.joint_stiffness(), vec![4.0; 4]);
        assert_eq!(c.segments().len(), 5);
    }

    /// The segments carry the whole beam mass plus the tip mass.
    #[test]
    fn masses_add_up() {
        for d in [Discretisation::RootSpring, Discretisation::CellMidpoint] {
            let s = ChainSpec::physical(Plane::OutOfPlane, 5, 2.0, 3.0, 7.0, 0.5, 0.25)
                .unwrap()
                .with_discretisation(d);
            let m: f64 = s.segments().iter().map(|g| g.inertial.mass).sum();
            assert!((m - 6.25).abs() < 1e-12, "{d:?}: {m}");
            let l: f64 = s.segments().iter().map(|g| g.length).sum();
            assert!((l - 2.0).abs() < 1e-12);
        }
    }
}
