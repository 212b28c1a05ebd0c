//! Modal matrices: the nondimensional shape integrals (computed once per
//! basis) and the physical matrices of one beam (computed once per beam).
//!
//! With `u(x) = sum_k phi_k(x / l) q_k` (`q_k` in metres, `phi_k`
//! dimensionless) the Galerkin projection of the energy in the crate docs
//! gives, per bending plane,
//!
//! ```text
//! M    = rhoA l int phi_i phi_j dxi + M_tip phi_i(1) phi_j(1)            [kg]
//! K    = EI / l^3 int phi_i'' phi_j'' dxi                               [N/m]
//! G_W  = (1/l) int N_W(x) phi_i' phi_j' dxi                             [kg]
//!      = rhoA l int (alpha (1 - xi) + (1 - xi^2)/2) phi_i' phi_j'
//!        + M_tip (1 + alpha) int phi_i' phi_j'          (seed eqs. 5-6, per Omega^2)
//! G_A  = (1/l) int N_A(x) phi_i' phi_j' dxi                             [kg/m]
//!      = rhoA int (1 - xi) phi_i' phi_j' + (M_tip / l) int phi_i' phi_j'
//!                                                (per unit axial specific force)
//! p0   = rhoA l int phi_i + M_tip phi_i(1)                              [kg]
//! p1   = rhoA l int (R + l xi) phi_i + M_tip (R + l) phi_i(1)           [kg m]
//! D    = (1/l) int phi_i' phi_j'                                         [1/m]
//! ```
//!
//! `N_W(x) = rhoA (R (l - x) + (l^2 - x^2)/2) + M_tip (l + R)` is the
//! seed's `G(x)` of eq. (6) and `N_A(x) = rhoA (l - x) + M_tip` the tension
//! per unit axial specific force. `D` gives the foreshortening
//! `-1/2 int u'^2 dx = -1/2 q^T D q`.

use crate::basis::Shapes;
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Plane, SectionBeam};
use nalgebra::{DMatrix, DVector};

/// Gauss points per panel of the composite rule used for the integrals.
const POINTS: usize = 12;
/// Panels of the composite rule (mode 10 has 9 interior nodes; 192
/// points integrate its products to round-off).
const PANELS: usize = 16;
/// The end panels are graded ([`GaussLegendre::composite_graded`]) down
/// to this many boundary-layer widths of the shapes
/// (`Shapes::layer_width`): there `phi''^2 ~ exp(-2 xi / width)`, which
/// 12 points integrate on a panel of one width to a relative `2^24 (12!)^4
/// / (25 (24!)^3) = 1.5e-31`. Without it the 16 uniform panels miss the
/// clamp's layer of the rotating modes above `eta ~ 300`
/// (`Stiffened`'s Rayleigh quotient of the exact mode fell below the exact
/// `s` by a relative 5e-7 at `eta = 600` and 1.8e-5 at `eta = 1000`).
pub(crate) const LAYER_PANEL: f64 = 1.0;

/// Nondimensional integrals of the `n` shape functions over `xi in \[0, 1\]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalIntegrals {
    /// `int phi_i phi_j`, n x n \[-\].
    pub mass: DMatrix<f64>,
    /// `phi_i(1)`, n \[-\].
    pub tip: DVector<f64>,
    /// `int phi_i'' phi_j''`, n x n \[-\].
    pub stiffness: DMatrix<f64>,
    /// The slope products `int w(xi) phi_i' phi_j'` that the tensions weigh.
    pub slope: SlopeIntegrals,
    /// `int phi_i`, n \[-\].
    pub first: DVector<f64>,
    /// `int xi phi_i`, n \[-\].
    pub moment: DVector<f64>,
}

/// `int w(xi) phi_i' phi_j'` for the three weights of the axial tensions
/// `N_W`, `N_A` (module docs), each n x n \[-\].
#[derive(Debug, Clone, PartialEq)]
pub struct SlopeIntegrals {
    /// `w = 1` (tip mass; the foreshortening `D`).
    pub uniform: DMatrix<f64>,
    /// `w = 1 - xi` (beam mass outboard of `xi`).
    pub linear: DMatrix<f64>,
    /// `w = (1 - xi^2)/2` (centrifugal load of the beam mass outboard of `xi`).
    pub quadratic: DMatrix<f64>,
}

impl ModalIntegrals {
    pub(crate) fn from_shapes(shapes: &Shapes) -> Self {
        let n = shapes.len();
        let zeros = || DMatrix::zeros(n, n);
        let mut s = Self {
            mass: zeros(),
            tip: DVector::zeros(n),
            stiffness: zeros(),
            slope: SlopeIntegrals { uniform: zeros(), linear: zeros(), quadratic: zeros() },
            first: DVector::zeros(n),
            moment: DVector::zeros(n),
        };
        let rule = GaussLegendre::new(POINTS);
        let (mut f, mut scratch) = (Vec::new(), Vec::new());
        rule.composite_graded(PANELS, LAYER_PANEL * shapes.layer_width(), |x, w| {
            shapes.eval(x, &mut f, &mut scratch);
            for i in 0..n {
                s.first[i] += w * f[i][0];
                s.moment[i] += w * x * f[i][0];
                for j in 0..=i {
                    s.mass[(i, j)] += w * f[i][0] * f[j][0];
                    s.stiffness[(i, j)] += w * f[i][2] * f[j][2];
                    let d = w * f[i][1] * f[j][1];
                    s.slope.uniform[(i, j)] += d;
                    s.slope.linear[(i, j)] += (1.0 - x) * d;
                    s.slope.quadratic[(i, j)] += 0.5 * (1.0 - x * x) * d;
                }
            }
        });
        let w = &mut s.slope;
        for m in [&mut s.mass, &mut s.stiffness, &mut w.uniform, &mut w.linear, &mut w.quadratic] {
            for i in 0..n {
                for j in 0..i {
                    m[(j, i)] = m[(i, j)];
                }
            }
        }
        shapes.eval(1.0, &mut f, &mut scratch);
        for (t, v) in s.tip.iter_mut().zip(&f) {
            *t = v[0];
        }
        s
    }

    /// The integrals of the first `n` shape functions (their leading blocks).
    ///
    /// # Panics
    /// If `n` exceeds the number of shape functions.
    #[must_use]
    pub fn leading(&self, n: usize) -> Self {
        let sq = |m: &DMatrix<f64>| m.view((0, 0), (n, n)).into_owned();
        let v = |x: &DVector<f64>| x.rows(0, n).into_owned();
        let w = &self.slope;
        Self {
            mass: sq(&self.mass),
            tip: v(&self.tip),
            stiffness: sq(&self.stiffness),
            slope: SlopeIntegrals {
                uniform: sq(&w.uniform),
                linear: sq(&w.linear),
                quadratic: sq(&w.quadratic),
            },
            first: v(&self.first),
            moment: v(&self.moment),
        }
    }
}

/// Physical modal matrices of one beam, per bending plane (both planes use
/// the same shapes, so only the stiffness differs between them).
#[derive(Debug, Clone, PartialEq)]
pub struct BeamMatrices {
    /// Modal mass `M`, n x n \[kg\].
    pub mass: DMatrix<f64>,
    /// Elastic stiffness of the in-plane (`y`) deflection, n x n \[N/m\].
    pub stiffness_y: DMatrix<f64>,
    /// Elastic stiffness of the out-of-plane (`z`) deflection, n x n \[N/m\].
    pub stiffness_z: DMatrix<f64>,
    /// Geometric stiffness per unit `(omega_y^2 + omega_z^2)`, `G_W`, n x n \[kg\].
    pub geometric_spin: DMatrix<f64>,
    /// Geometric stiffness per unit axial specific force, `G_A`, n x n \[kg/m\].
    pub geometric_axial: DMatrix<f64>,
    /// Load vector per unit transverse specific force, `p0`, n \[kg\].
    pub load_uniform: DVector<f64>,
    /// Load vector per unit transverse specific force gradient, `p1`, n \[kg m\].
    pub load_moment: DVector<f64>,
    /// Foreshortening matrix `D`, n x n \[1/m\].
    pub foreshortening: DMatrix<f64>,
    /// Tip values `phi_i(1)`, n \[-\].
    pub tip: DVector<f64>,
    /// Total mass of beam and tip mass \[kg\].
    pub total_mass: f64,
    /// First moment `int X dm` of the undeformed beam about the base origin \[kg m\].
    pub first_moment: f64,
    /// Second moment `int X^2 dm` of the undeformed beam about the base origin \[kg m^2\].
    pub second_moment: f64,
}

impl BeamMatrices {
    /// Physical matrices for a beam of `length` \[m\], `rho_a` \[kg/m\],
    /// bending stiffnesses `ei_y`, `ei_z` \[N m^2\], `tip_mass` \[kg\] and
    /// clamp offset `hub_radius` \[m\], from the shape integrals.
    #[must_use]
    pub fn new(
        integrals: &ModalIntegrals,
        length: f64,
        rho_a: f64,
        ei_y: f64,
        ei_z: f64,
        tip_mass: f64,
        hub_radius: f64,
    ) -> Self {
        let (l, r, mt) = (length, hub_radius, tip_mass);
        let alpha = r / l;
        let tt = &integrals.tip * integrals.tip.transpose();
        let beam_mass = rho_a * l;
        let w = &integrals.slope;
        Self {
            mass: &integrals.mass * beam_mass + &tt * mt,
            stiffness_y: &integrals.stiffness * (ei_y / (l * l * l)),
            stiffness_z: &integrals.stiffness * (ei_z / (l * l * l)),
            geometric_spin: (&w.linear * alpha + &w.quadratic) * beam_mass
                + &w.uniform * (mt * (1.0 + alpha)),
            geometric_axial: &w.linear * rho_a + &w.uniform * (mt / l),
            load_uniform: &integrals.first * beam_mass + &integrals.tip * mt,
            load_moment: (&integrals.first * r + &integrals.moment * l) * beam_mass
                + &integrals.tip * (mt * (r + l)),
            foreshortening: &w.uniform / l,
            tip: integrals.tip.clone(),
            total_mass: beam_mass + mt,
            first_moment: beam_mass * (r + 0.5 * l) + mt * (r + l),
            second_moment: rho_a * ((r + l).powi(3) - r.powi(3)) / 3.0 + mt * (r + l) * (r + l),
        }
    }

    /// Number of modes per plane.
    #[must_use]
    pub fn modes(&self) -> usize {
        self.tip.len()
    }

    /// Whether every entry of every matrix and vector is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        let all = |x: &[f64]| x.iter().all(|v| v.is_finite());
        all(self.mass.as_slice())
            && all(self.stiffness_y.as_slice())
            && all(self.stiffness_z.as_slice())
            && all(self.geometric_spin.as_slice())
            && all(self.geometric_axial.as_slice())
            && all(self.load_uniform.as_slice())
            && all(self.load_moment.as_slice())
            && all(self.foreshortening.as_slice())
            && all(self.tip.as_slice())
            && [self.total_mass, self.first_moment, self.second_moment].iter().all(|v| v.is_finite())
    }
}

/// Tension weights of a section table: `(N_A, N_W)` of the module docs
/// with the table's `rhoA(x)`, `N_A = int_x^l rhoA ds + M_tip` \[kg\],
/// `N_W = int_x^l rhoA(s) (R + s) ds + M_tip (R + l)` \[kg m\].
///
/// The tails `int_xi^1 m` and `int_xi^1 m t` are precomputed once at every
/// station (cumulative from the tip), so a weight costs one piece, not a
/// sum over the stations outboard. Each piece uses
/// [`flexhub_exact::Section::integrate`] with two points: exact, the
/// integrands being linear and quadratic between stations.
pub(crate) struct SectionTension<'a> {
    beam: &'a SectionBeam,
    rule: GaussLegendre,
    /// `(int_{x_j}^1 m, int_{x_j}^1 m t)` at each station `x_j`.
    tails: Vec<(f64, f64)>,
}

impl<'a> SectionTension<'a> {
    pub(crate) fn new(beam: &'a SectionBeam) -> Self {
        let rule = GaussLegendre::new(2);
        let s = beam.section();
        let x = s.stations();
        let mut tails = vec![(0.0, 0.0); x.len()];
        for j in (0..x.len() - 1).rev() {
            let piece = Self::piece(beam, &rule, x[j], x[j + 1]);
            tails[j] = (tails[j + 1].0 + piece.0, tails[j + 1].1 + piece.1);
        }
        Self { beam, rule, tails }
    }

    /// `(int_a^b m, int_a^b m t)` over `[a, b]`.
    fn piece(beam: &SectionBeam, rule: &GaussLegendre, a: f64, b: f64) -> (f64, f64) {
        let s = beam.section();
        let (mut mass, mut moment) = (0.0, 0.0);
        s.integrate(a, b, rule, |t, w| {
            let m = w * s.mass_at(t);
            mass += m;
            moment += m * t;
        });
        (mass, moment)
    }

    /// `(N_A, N_W)` at `xi`.
    pub(crate) fn at(&self, xi: f64) -> (f64, f64) {
        let b = self.beam;
        let (l, r, mt) = (b.length(), b.hub_radius(), b.tip_mass());
        let x = b.section().stations();
        // The first station outboard of xi (the tip for xi = 1).
        let j = x.partition_point(|&s| s <= xi).min(x.len() - 1);
        let piece = Self::piece(b, &self.rule, xi, x[j]);
        let (outboard, moment) = (piece.0 + self.tails[j].0, piece.1 + self.tails[j].1);
        (l * outboard + mt, l * (r * outboard + l * moment) + mt * (r + l))
    }
}

impl BeamMatrices {
    /// Physical matrices of a beam with a section table (`rhoA(x)`, the
    /// in-plane `EI` from the table's `edge` column, the out-of-plane one
    /// from `flap`) on the given shapes: the integrals of the module docs
    /// with the properties inside them, summed by [`flexhub_exact::Section::integrate`]
    /// on each panel between consecutive `cuts` (ascending from 0 to 1),
    /// so that every piece between stations gets its own Gauss rule and
    /// the table's kinks fall on piece ends. A uniform table reproduces
    /// [`BeamMatrices::new`] to round-off (tested).
    ///
    /// `points` Gauss points on each piece between cuts and stations; the
    /// products of shapes that vanish at a node are skipped there (a
    /// table's piecewise functions, [`crate::section_basis`]).
    pub(crate) fn from_section(shapes: &Shapes, beam: &SectionBeam, cuts: &[f64], points: usize) -> Self {
        let n = shapes.len();
        let (s, l, r, mt) = (beam.section(), beam.length(), beam.hub_radius(), beam.tip_mass());
        let zeros = || DMatrix::zeros(n, n);
        let [mut mass, mut ky, mut kz, mut gw, mut ga, mut fore] = [(); 6].map(|()| zeros());
        let (mut p0, mut p1) = (DVector::zeros(n), DVector::zeros(n));
        let mut moments = [0.0; 3];
        let (rule, tension) = (GaussLegendre::new(points), SectionTension::new(beam));
        let (mut f, mut scratch, mut nonzero) = (Vec::new(), Vec::new(), Vec::new());
        for panel in cuts.windows(2) {
            s.integrate(panel[0], panel[1], &rule, |x, w| {
                shapes.eval(x, &mut f, &mut scratch);
                let rho = w * l * s.mass_at(x);
                let (ey, ez) = (s.stiffness_at(Plane::InPlane, x), s.stiffness_at(Plane::OutOfPlane, x));
                let (na, nw) = tension.at(x);
                let arm = r + l * x;
                moments[0] += rho;
                moments[1] += rho * arm;
                moments[2] += rho * arm * arm;
                nonzero.clear();
                nonzero.extend((0..n).filter(|&i| f[i] != [0.0; 3]));
                for (a, &i) in nonzero.iter().enumerate() {
                    p0[i] += rho * f[i][0];
                    p1[i] += rho * arm * f[i][0];
                    for &j in &nonzero[..=a] {
                        mass[(i, j)] += rho * f[i][0] * f[j][0];
                        let bend = w * f[i][2] * f[j][2] / (l * l * l);
                        ky[(i, j)] += ey * bend;
                        kz[(i, j)] += ez * bend;
                        let slope = w * f[i][1] * f[j][1] / l;
                        gw[(i, j)] += nw * slope;
                        ga[(i, j)] += na * slope;
                        fore[(i, j)] += slope;
                    }
                }
            });
        }
        for m in [&mut mass, &mut ky, &mut kz, &mut gw, &mut ga, &mut fore] {
            for i in 0..n {
                for j in 0..i {
                    m[(j, i)] = m[(i, j)];
                }
            }
        }
        shapes.eval(1.0, &mut f, &mut scratch);
        let tip = DVector::from_iterator(n, f.iter().map(|v| v[0]));
        Self {
            mass: mass + &tip * tip.transpose() * mt,
            stiffness_y: ky,
            stiffness_z: kz,
            geometric_spin: gw,
            geometric_axial: ga,
            load_uniform: p0 + &tip * mt,
            load_moment: p1 + &tip * (mt * (r + l)),
            foreshortening: fore,
            tip,
            total_mass: moments[0] + mt,
            first_moment: moments[1] + mt * (r + l),
            second_moment: moments[2] + mt * (r + l) * (r + l),
        }
    }

    /// The matrices of the shapes `phi_k = sum_j c_jk f_j` whose
    /// coefficients on this model's functions `f_j` are the columns of `c`:
    /// `C^T X C` of each matrix, `C^T x` of each vector (every entry is
    /// linear in each shape), the moments unchanged.
    pub(crate) fn project(&self, c: &DMatrix<f64>) -> Self {
        let sq = |x: &DMatrix<f64>| c.transpose() * x * c;
        let v = |x: &DVector<f64>| c.transpose() * x;
        Self {
            mass: sq(&self.mass),
            stiffness_y: sq(&self.stiffness_y),
            stiffness_z: sq(&self.stiffness_z),
            geometric_spin: sq(&self.geometric_spin),
            geometric_axial: sq(&self.geometric_axial),
            load_uniform: v(&self.load_uniform),
            load_moment: v(&self.load_moment),
            foreshortening: sq(&self.foreshortening),
            tip: v(&self.tip),
            total_mass: self.total_mass,
            first_moment: self.first_moment,
            second_moment: self.second_moment,
        }
    }
}
