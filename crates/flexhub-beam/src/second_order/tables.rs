//! Building the second-order tables (module docs of [`super`]): the
//! shapes, foreshortening matrices, masses, tension tails and stiffnesses
//! at every quadrature node, for a uniform beam or a section table.

use super::{panels, Tables, AVF_POINTS, POINTS};
use crate::axial::Extensible;
use crate::basis::Shapes;
use crate::builder::BeamParameters;
use crate::matrices::{SectionTension, LAYER_PANEL};
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Plane, SectionBeam};

fn push_shapes(t: &mut Tables, f: &[[f64; 3]]) {
    for v in f {
        t.phi.push(v[0]);
        t.dphi.push(v[1]);
        t.ddphi.push(v[2]);
    }
}

fn add_slopes(d: &mut [f64], f: &[[f64; 3]], w: f64) {
    let n = f.len();
    for j in 0..n {
        for i in 0..n {
            d[i + j * n] += w * f[i][1] * f[j][1];
        }
    }
}

impl Tables {
    /// The tables of `shapes` on the beam `p`, or, with `section`, on the
    /// section table's `rhoA(x)`, `EI(x)` per plane and their tension tails
    /// (`p` then gives only the length, hub radius and tip mass; a table
    /// has no finite EA here: `axial` must be `None`).
    pub(crate) fn new(
        shapes: &Shapes,
        p: &BeamParameters,
        section: Option<&SectionBeam>,
        axial: Option<Extensible>,
    ) -> Self {
        Self::on_panels(shapes, p, section, axial, panels(shapes.len()))
    }

    /// As [`Tables::new`] on `uniform` equal panels before the grading.
    pub(crate) fn on_panels(
        shapes: &Shapes,
        p: &BeamParameters,
        section: Option<&SectionBeam>,
        axial: Option<Extensible>,
        uniform: usize,
    ) -> Self {
        let tension = section.map(SectionTension::new);
        let n = shapes.len();
        let m = axial.map_or(0, |a| a.modes);
        // The uniform panels, graded into the shapes' boundary layers as the
        // modal integrals' (`crate::matrices`, `LAYER_PANEL`).
        let uniform: Vec<f64> = (0..=uniform).map(|p| p as f64 / uniform as f64).collect();
        let layer = LAYER_PANEL * shapes.layer_width();
        let cuts = flexhub_exact::quadrature::graded_cuts(&uniform, layer, layer);
        let points = (cuts.len() - 1) * POINTS;
        let (l, r, mt) = (p.length, p.hub_radius, p.tip_mass);
        let mut t = Tables {
            n,
            points,
            phi: Vec::with_capacity((points + 1) * n),
            dphi: Vec::with_capacity((points + 1) * n),
            ddphi: Vec::with_capacity((points + 1) * n),
            fore: Vec::with_capacity((points + 1) * n * n),
            mass: Vec::with_capacity(points + 1),
            weight: Vec::with_capacity(points),
            n_w: Vec::with_capacity(points),
            n_a: Vec::with_capacity(points),
            length: l,
            ei: Vec::with_capacity(points),
            m,
            psi: Vec::with_capacity((points + 1) * m),
            arm: Vec::with_capacity(points + 1),
            ka: axial.map_or_else(Vec::new, |a| a.stiffnesses(l, p.ei)),
            dpsi: Vec::with_capacity(points * m),
            ddpsi: Vec::with_capacity(points * m),
            ea: axial.map_or(0.0, |a| a.ea_ratio * p.ei / (l * l)),
            avf: GaussLegendre::new(AVF_POINTS),
            widths: cuts.windows(2).map(|c| c[1] - c[0]).collect(),
            within: Vec::new(),
        };
        let rule = GaussLegendre::new(POINTS);
        t.within = super::exact::cumulative_weights(&rule);
        let (mut f, mut g, mut scratch) = (Vec::new(), Vec::new(), Vec::new());
        let mut start = vec![0.0; n * n];
        for c in cuts.windows(2) {
            let (a, width) = (c[0], c[1] - c[0]);
            for (&x, &w) in rule.nodes.iter().zip(&rule.weights) {
                let xi = a + width * x;
                // D(xi) = D(a) + int_a^xi phi' phi'^T, on the same rule scaled to [a, xi].
                let mut d = start.clone();
                let sub = xi - a;
                for (&y, &wy) in rule.nodes.iter().zip(&rule.weights) {
                    shapes.eval(a + sub * y, &mut g, &mut scratch);
                    add_slopes(&mut d, &g, sub * wy);
                }
                t.fore.extend_from_slice(&d);
                shapes.eval(xi, &mut f, &mut scratch);
                push_shapes(&mut t, &f);
                let xl = l * xi;
                let mut psi = [Vec::new(), Vec::new(), Vec::new()];
                crate::axial::shapes(xi, m, &mut psi);
                t.psi.extend_from_slice(&psi[0]);
                t.dpsi.extend_from_slice(&psi[1]);
                t.ddpsi.extend_from_slice(&psi[2]);
                t.arm.push(r + xl);
                t.weight.push(width * w);
                match (section, &tension) {
                    (Some(b), Some(tension)) => {
                        let s = b.section();
                        t.mass.push(s.mass_at(xi) * l * width * w);
                        let (na, nw) = tension.at(xi);
                        t.n_w.push(nw);
                        t.n_a.push(na);
                        t.ei.push([
                            s.stiffness_at(Plane::InPlane, xi),
                            s.stiffness_at(Plane::OutOfPlane, xi),
                        ]);
                    }
                    _ => {
                        t.mass.push(p.rho_a * l * width * w);
                        t.n_w.push(p.rho_a * (r * (l - xl) + 0.5 * (l * l - xl * xl)) + mt * (l + r));
                        t.n_a.push(p.rho_a * (l - xl) + mt);
                        t.ei.push([p.ei, p.ei_out]);
                    }
                }
            }
            for (&x, &w) in rule.nodes.iter().zip(&rule.weights) {
                shapes.eval(a + width * x, &mut g, &mut scratch);
                add_slopes(&mut start, &g, width * w);
            }
        }
        shapes.eval(1.0, &mut f, &mut scratch);
        push_shapes(&mut t, &f);
        t.fore.extend_from_slice(&start);
        t.mass.push(mt);
        let mut psi = [Vec::new(), Vec::new(), Vec::new()];
        crate::axial::shapes(1.0, m, &mut psi);
        t.psi.extend_from_slice(&psi[0]);
        t.arm.push(r + l);
        t
    }
}
