//! The bases of a section table: shapes computed for the table itself
//! ([`crate::section`] module docs, "Basis").
//!
//! A Rayleigh-Ritz model of the table on piecewise polynomials whose
//! pieces are the table's own (between consecutive stations): on each
//! piece the cubic Hermite functions of its end values and slopes
//! (shared with the neighbours, so the functions are `C^1`; the root's are
//! clamped) and `B` bubbles, the integrated Legendre functions `psi_j`,
//! `j = 2..B+2` of [`crate::basis`] on the piece (zero value and slope at
//! both ends), `B` chosen so that the model has at least `n + 24`
//! functions ([`RITZ_EXTRA`]) and at least [`MIN_BUBBLES`] per piece.
//! The table's `rhoA`, `EI` are linear and its tension cubic on each
//! piece, so the mode shapes are smooth there and the model converges
//! spectrally in `B`, where a single polynomial across the table's kinks
//! converges only algebraically (measured at order 3: on the NREL 5 MW
//! blade 1.1e-4, 1.7e-5, 1.6e-6 for 32, 64, 128 Legendre functions).
//! The model's integrals are exact: `B + 4` Gauss points on each piece
//! integrate its polynomial products times the table's properties.
//!
//! A table with two stations (one piece) gets `n + 22` bubbles: its
//! model is the uniform Ritz source's space (the clamped polynomials of
//! degree `<= n + 25`), so a uniform table reproduces the uniform bases.
//!
//! **Dense tables.** The model's pieces are the table's own only up to
//! [`MAX_PIECES`] pieces. A longer table (a finite-element or CFD export
//! of thousands of stations) keeps as breakpoints only the root, the tip
//! and the [`MAX_PIECES`]` - 1` stations with the largest kinks (jumps of
//! the slope of `rhoA`, `EI_edge` or `EI_flap`, relative to the column's
//! largest value; those within the rounding of the tabulated values do not
//! count, [`KINK_FLOOR`]): at most `6 MAX_PIECES` functions whatever
//! the station count, where one piece per station made the dense
//! eigen-solves grow as the cube of the station count (a 20001-station
//! table asked for 115 GB). The integrals still split at every station, so
//! the model is of the table as given; only its functions are polynomials
//! across the stations dropped (smooth there, or with smaller kinks). A
//! table refined by stations that do not change its piecewise-linear
//! columns gets the model of the original table, and a linear taper
//! sampled at any number of stations gets the 2-station table's
//! (`tests/section_dense.rs`).
//!
//! At a spin (a rotating basis' design spin, or the spin of
//! [`SectionModeShapes`]) the modes have boundary layers at the clamp and
//! at the tip (`graded_ends`: the clamp's `sqrt(EI / T)`, the tip's
//! turning point or tip mass); where one is thinner than its end piece,
//! that piece is cut by halving towards its end down to the layer's width
//! ([`flexhub_exact::quadrature::graded_cuts`], the rule the uniform
//! beam's graded quadrature uses too), every piece keeping the ungraded
//! model's `B` (at least [`GRADED_BUBBLES`]): the graded model's space
//! holds the ungraded one's, so it is never worse. The first modes of a
//! graded model are refined by subspace iteration (`first_modes`). At
//! rest, or with layers wider than the end pieces, the model is the
//! stations' alone, as before.
//!
//! Measured (`s` of modes 1-4 against [`flexhub_exact::nonuniform`],
//! rotating basis at its design spin, `n` = 1, 4, 10, both planes;
//! isotropic uniform two-station table and an isotropic tapered
//! three-station table with hub and tip mass; unit tests of this module):
//! without the grading `+1.3e-7 .. +2.0e-4` at `eta = 300` and `+1.1e-4
//! .. +1.9e-3` at `eta = 999.9`; with it within `7.6e-12` of `s` from
//! `eta = 30` to 1000, against a rounding bound of `1e-10 .. 5e-8` (the
//! module's tests derive it). Cost: the graded two-station model at `eta = 1000`
//! has about 600 functions for `n = 10`, a build of 2 s on a loaded
//! machine (10 ms ungraded).

use crate::basis::{self, Basis, Galerkin, Shapes};
use crate::matrices::{BeamMatrices, SectionTension};
use crate::{linalg, BeamError};
use flexhub_exact::{Plane, Section, SectionBeam};
use nalgebra::{DMatrix, DVector};

/// Functions of a table's model beyond the `n` shapes (the uniform Ritz
/// source's margin, [`crate::basis`]).
const RITZ_EXTRA: usize = 24;
/// Bubbles per piece at least.
pub(crate) const MIN_BUBBLES: usize = 4;
/// Most pieces of a table's model (module docs, "Dense tables"): above the
/// 48 of the NREL 5 MW blade, whose model is its own table's.
pub(crate) const MAX_PIECES: usize = 64;
/// A slope jump at a station counts as a kink only above this many times
/// the rounding it can carry from the tabulated values,
/// `eps max|column| (1/h_left + 1/h_right)`.
pub(crate) const KINK_FLOOR: f64 = 1e3;

/// The breakpoints of a table's model (module docs, "Dense tables").
fn breakpoints(s: &Section) -> Vec<f64> {
    let x = s.stations();
    let pieces = x.len() - 1;
    if pieces <= MAX_PIECES {
        return x.to_vec();
    }
    let columns = [s.mass(), s.stiffness(Plane::InPlane), s.stiffness(Plane::OutOfPlane)];
    let scales = columns.map(|c| c.iter().fold(0.0_f64, |a, v| a.max(v.abs())));
    let kink = |j: usize| {
        let (hl, hr) = (x[j] - x[j - 1], x[j + 1] - x[j]);
        let floor = KINK_FLOOR * f64::EPSILON * (1.0 / hl + 1.0 / hr);
        columns
            .iter()
            .zip(scales)
            .map(|(c, scale)| ((c[j + 1] - c[j]) / hr - (c[j] - c[j - 1]) / hl).abs() / scale)
            .filter(|&k| k > floor)
            .fold(0.0_f64, f64::max)
    };
    let mut ranked: Vec<(f64, usize)> = (1..pieces).map(|j| (kink(j), j)).filter(|k| k.0 > 0.0).collect();
    ranked.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    ranked.truncate(MAX_PIECES - 1);
    let mut keep: Vec<usize> = ranked.into_iter().map(|k| k.1).collect();
    keep.sort_unstable();
    std::iter::once(0.0).chain(keep.into_iter().map(|j| x[j])).chain(std::iter::once(1.0)).collect()
}
/// Bubbles per piece at least where the end pieces are graded into a
/// boundary layer ([`graded_ends`]). Measured on a uniform two-station
/// table at its rotating basis' design `eta` = 3..1000, `n` = 1, 4, 10,
/// modes 1-4 in both planes (`s` against the exact solver): with 4
/// bubbles the graded pieces (degree 7) left up to `3e-9` of `s` (at
/// `eta = 30`); 8 and 12 reach round-off (`|error| <= 1.3e-11` and
/// `2.5e-11`), 12 at three times the cost.
const GRADED_BUBBLES: usize = 8;

/// The piecewise functions of a table's model and shapes made of them
/// (`coefficients`: functions x shapes).
#[derive(Debug, Clone)]
pub(crate) struct TableShapes {
    /// The pieces' ends: the table's stations on `[0, 1]`.
    pub(crate) ends: Vec<f64>,
    /// Bubbles per piece `B`.
    pub(crate) bubbles: usize,
    /// Coefficients of the shapes on the functions (functions x shapes).
    pub(crate) coefficients: DMatrix<f64>,
}

impl TableShapes {
    /// Number of model functions: the end values and slopes of every
    /// station but the root, and the bubbles.
    pub(crate) fn functions(&self) -> usize {
        let pieces = self.ends.len() - 1;
        2 * pieces + pieces * self.bubbles
    }

    /// The nonzero functions at `xi`: `(index, [f, f', f''])` (derivatives in `xi`).
    fn local(&self, xi: f64, out: &mut Vec<(usize, [f64; 3])>, scratch: &mut Vec<[f64; 3]>) {
        out.clear();
        let pieces = self.ends.len() - 1;
        let e = self.ends.partition_point(|&s| s <= xi).clamp(1, pieces) - 1;
        let (a, h) = (self.ends[e], self.ends[e + 1] - self.ends[e]);
        let t = (xi - a) / h;
        let (t2, t3) = (t * t, t * t * t);
        let hermite = [
            [1.0 - 3.0 * t2 + 2.0 * t3, (-6.0 * t + 6.0 * t2) / h, (-6.0 + 12.0 * t) / (h * h)],
            [h * (t - 2.0 * t2 + t3), 1.0 - 4.0 * t + 3.0 * t2, (-4.0 + 6.0 * t) / h],
            [3.0 * t2 - 2.0 * t3, (6.0 * t - 6.0 * t2) / h, (6.0 - 12.0 * t) / (h * h)],
            [h * (t3 - t2), 3.0 * t2 - 2.0 * t, (6.0 * t - 2.0) / h],
        ];
        // Node e's value and slope (none at the clamped root), then node e + 1's.
        for (k, f) in hermite.into_iter().enumerate() {
            let node = e + k / 2;
            if node > 0 {
                out.push((2 * (node - 1) + k % 2, f));
            }
        }
        basis::legendre_functions(self.bubbles + 2, t, scratch);
        for (b, f) in scratch.iter().skip(2).enumerate() {
            out.push((2 * pieces + e * self.bubbles + b, [f[0], f[1] / h, f[2] / (h * h)]));
        }
    }

    /// `[phi_k, phi_k', phi_k'']` of every shape at `xi` (into `out`).
    pub(crate) fn eval(&self, xi: f64, out: &mut Vec<[f64; 3]>, scratch: &mut Vec<[f64; 3]>) {
        let mut local = Vec::with_capacity(4 + self.bubbles);
        self.local(xi, &mut local, scratch);
        out.clear();
        out.resize(self.coefficients.ncols(), [0.0; 3]);
        for (i, f) in local {
            for (k, v) in out.iter_mut().enumerate() {
                let c = self.coefficients[(i, k)];
                for d in 0..3 {
                    v[d] += c * f[d];
                }
            }
        }
    }
}

/// A table's Ritz model: its piecewise functions and their matrices.
pub(crate) struct TableModel {
    functions: TableShapes,
    /// Whether the end pieces are graded ([`graded_ends`]).
    graded: bool,
    pub(crate) matrices: BeamMatrices,
}

impl TableModel {
    /// The model of `beam` for `n` shapes at the spin `spin` \[rad/s\]
    /// (module docs; the spin only grades the end pieces, [`graded_ends`]).
    pub(crate) fn new(beam: &SectionBeam, n: usize, spin: f64) -> Self {
        let ends = graded_ends(beam, spin);
        let pieces = breakpoints(beam.section()).len() - 1;
        let wanted = (n + RITZ_EXTRA).saturating_sub(2 * pieces);
        let graded = ends.len() - 1 > pieces;
        let bubbles = wanted.div_ceil(pieces).max(if graded { GRADED_BUBBLES } else { MIN_BUBBLES });
        let mut functions = TableShapes { ends, bubbles, coefficients: DMatrix::zeros(0, 0) };
        functions.coefficients = DMatrix::identity(functions.functions(), functions.functions());
        let raw = Shapes::Table(Box::new(functions.clone()));
        let matrices = BeamMatrices::from_section(&raw, beam, &functions.ends, bubbles + 4);
        Self { functions, graded, matrices }
    }

    /// The model's `(K, G_W, M)` with the stiffness of `plane`.
    fn galerkin(&self, plane: Plane) -> Galerkin {
        let m = &self.matrices;
        let k = match plane {
            Plane::InPlane => &m.stiffness_y,
            Plane::OutOfPlane => &m.stiffness_z,
        };
        Galerkin { k: k.clone(), g: m.geometric_spin.clone(), a: m.mass.clone() }
    }

    /// The `n` shapes of `basis` for the table (their coefficients on the
    /// model's functions); `spin_per_eta` converts a design `eta` to the
    /// spin \[rad/s\]; `proportional`: whether the planes share their modes
    /// (else half the shapes come from each plane, [`crate::section`]).
    ///
    /// # Errors
    /// [`BeamError::SectionUnsupported`] for [`Basis::Polynomial`];
    /// [`BeamError::Singular`] from the eigen-solves.
    pub(crate) fn shapes(
        &self,
        basis: Basis,
        n: usize,
        spin_per_eta: f64,
        proportional: bool,
    ) -> Result<TableShapes, BeamError> {
        let spin = basis.design_eta() * spin_per_eta;
        let plane_space = |plane: Plane, count: usize| -> Result<Vec<DVector<f64>>, BeamError> {
            let gal = self.galerkin(plane);
            match basis {
                Basis::Enriched => basis::enriched_space(&gal, count),
                Basis::Static | Basis::Rotating { .. } => first_modes(&gal, spin, count, self.graded),
                _ => Err(BeamError::SectionUnsupported {
                    what: "the polynomial basis (for a finite EA, which a table does not take)",
                }),
            }
        };
        let edge = self.galerkin(Plane::InPlane);
        let space = if proportional {
            plane_space(Plane::InPlane, n)?
        } else {
            let p = n.div_ceil(2);
            let mut space = plane_space(Plane::InPlane, p)?;
            space.extend(plane_space(Plane::OutOfPlane, n - p)?);
            space
        };
        let stiffness = &edge.k + &edge.g * (spin * spin);
        let coefficients = basis::own_modes(space, &stiffness, &edge.a)?;
        Ok(TableShapes { coefficients: self.normalised(coefficients)?, ..self.functions.clone() })
    }

    /// Scales each shape to `max |phi| = 1` on a fine grid, `phi(1) > 0`.
    fn normalised(&self, mut c: DMatrix<f64>) -> Result<DMatrix<f64>, BeamError> {
        let shapes = TableShapes { coefficients: c.clone(), ..self.functions.clone() };
        let (mut f, mut scratch) = (Vec::new(), Vec::new());
        let samples = 2001;
        let mut peaks = vec![0.0_f64; c.ncols()];
        for s in 0..samples {
            shapes.eval(s as f64 / (samples - 1) as f64, &mut f, &mut scratch);
            for (p, v) in peaks.iter_mut().zip(&f) {
                *p = p.max(v[0].abs());
            }
        }
        for (col, peak) in peaks.into_iter().enumerate() {
            let scale = f.get(col).map_or(f64::NAN, |v| v[0].signum()) / peak;
            if !scale.is_finite() || scale == 0.0 {
                return Err(BeamError::Singular { what: "table mode normalisation" });
            }
            c.column_mut(col).scale_mut(scale);
        }
        Ok(c)
    }
}

/// The pieces' ends of a table's model at the spin `spin` \[rad/s\]:
/// the table's stations, with the end pieces cut towards their end of the
/// span by [`flexhub_exact::quadrature::graded_cuts`] down to the width of
/// the boundary layer that the centrifugal tension `T` makes there, the
/// `d` (a fraction of `l`) at which `EI / (l d)^2` matches `T`, with the
/// smaller `EI` of the two planes:
/// - at the clamp `delta_0 = sqrt(EI(0) / T(0)) / l`
///   ([`flexhub_exact::Problem::layer_width`] for a uniform beam);
/// - at the tip, where `T(1 - d) = T(1) + a d` with `T(1) = spin^2 M_tip
///   (R + l)` and `a = spin^2 rhoA(1) l (R + l)`, the smaller of
///   `sqrt(EI(1) / T(1)) / l` (a tip mass' layer) and `(EI(1) / (a
///   l^2))^(1/3)` (the turning point of a free tip, whose tension falls to
///   zero: the `(eta^2 (1 + alpha))^(1/3)` of the exact shapes' step rule).
///
/// At rest: the stations alone.
fn graded_ends(beam: &SectionBeam, spin: f64) -> Vec<f64> {
    let s = beam.section();
    let (l, r) = (beam.length(), beam.hub_radius());
    let ei = |x: f64| s.stiffness_at(Plane::InPlane, x).min(s.stiffness_at(Plane::OutOfPlane, x));
    let root = (ei(0.0) / (spin * spin * SectionTension::new(beam).at(0.0).1)).sqrt() / l;
    let tip_mass = (ei(1.0) / (spin * spin * beam.tip_mass() * (r + l))).sqrt() / l;
    let turning = (ei(1.0) / (spin * spin * s.mass_at(1.0) * (r + l) * l * l * l)).cbrt();
    flexhub_exact::quadrature::graded_cuts(&breakpoints(s), root, tip_mass.min(turning))
}

/// Subspace-iteration steps that refine the model's first modes (below).
const REFINE_STEPS: usize = 2;

/// The first `n` modes of `(K + spin^2 G) c = s A c`, refined (`refine`:
/// a graded model) or as the eigen-solve gives them.
///
/// The eigen-solve of the whole model ([`linalg::sym_generalized`]) is
/// backward stable relative to the model's largest eigenvalue, which the
/// bubbles of the pieces graded into a boundary layer push to `1e20`
/// times the first: its first eigenvectors then carry enough of the
/// neighbouring modes to lift a Rayleigh quotient by `1e-9` of `s`
/// (measured at `eta = 300`). Subspace iteration with `(K + spin^2
/// G)^-1 A` on a block of `2 n` of them (at least `n + 8`), each step
/// rotated onto its own modes ([`basis::own_modes`]), damps the mode
/// `j` outside the block by `s_k / s_j` per step; a Cholesky solve's
/// rounding stays at the scale of the entries that the shapes use.
fn first_modes(gal: &Galerkin, spin: f64, n: usize, refine: bool) -> Result<Vec<DVector<f64>>, BeamError> {
    let k = &gal.k + &gal.g * (spin * spin);
    let (_, vecs) = linalg::sym_generalized(&k, &gal.a)?;
    if !refine {
        return Ok((0..n).map(|j| vecs.column(j).into_owned()).collect());
    }
    let block = (2 * n).max(n + 8).min(vecs.ncols());
    let chol = k.clone().cholesky().ok_or(BeamError::Singular { what: "table model stiffness" })?;
    let mut x = vecs.columns(0, block).into_owned();
    for _ in 0..REFINE_STEPS {
        let y = chol.solve(&(&gal.a * &x));
        x = basis::own_modes(y.column_iter().map(|c| c.into_owned()).collect(), &k, &gal.a)?;
    }
    Ok((0..n).map(|j| x.column(j).into_owned()).collect())
}

/// The natural mode shapes of a section table's beam bending in one plane
/// at a steady spin, from the table's Ritz model (module docs): what a
/// chain of the table identifies its modes against (the exact solver has
/// the table's frequencies, not its shapes). Each is normalised to
/// `max |phi| = 1` with `phi(1) > 0`.
#[derive(Debug, Clone)]
pub struct SectionModeShapes {
    shapes: TableShapes,
}

impl SectionModeShapes {
    /// The first `modes` shapes of `beam` in `plane` at the spin `omega`
    /// \[rad/s\]: `(K_plane + omega^2 G_W) c = s M c` on the model (the
    /// in-plane softening `-omega^2 M` shifts `s` only, not the shapes).
    ///
    /// # Errors
    /// [`BeamError::InvalidCount`] for `modes` outside `1..=`[`crate::MAX_BASIS`];
    /// [`BeamError::InvalidParameter`] for a negative or non-finite `omega`;
    /// [`BeamError::Singular`] from the eigen-solve.
    pub fn new(beam: &SectionBeam, plane: Plane, omega: f64, modes: usize) -> Result<Self, BeamError> {
        if modes == 0 || modes > crate::MAX_BASIS {
            return Err(BeamError::InvalidCount { name: "modes", value: modes, reason: "must be in 1..=64" });
        }
        let omega = flexhub_check::non_negative("omega", omega)?;
        let model = TableModel::new(beam, modes, omega);
        let space = first_modes(&model.galerkin(plane), omega, modes, model.graded)?;
        let mut c = DMatrix::zeros(model.functions.functions(), modes);
        for (j, v) in space.iter().enumerate() {
            c.set_column(j, v);
        }
        Ok(Self { shapes: TableShapes { coefficients: model.normalised(c)?, ..model.functions.clone() } })
    }

    /// Number of shapes.
    #[must_use]
    pub fn len(&self) -> usize {
        self.shapes.coefficients.ncols()
    }

    /// Whether there are none (never, once built).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Shape `k` (0-based) at `xi = x / l` in `[0, 1]`.
    #[must_use]
    pub fn phi(&self, k: usize, xi: f64) -> f64 {
        let (mut out, mut scratch) = (Vec::new(), Vec::new());
        self.shapes.eval(xi, &mut out, &mut scratch);
        out.get(k).map_or(f64::NAN, |v| v[0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A dense table keeps at most `MAX_PIECES` pieces, at its kinks: a
    /// linear taper at 20001 stations has none (one piece), the NREL 5 MW
    /// blade refined by linear interpolation keeps exactly its own 49
    /// stations (each of its 47 interior ones is a kink).
    #[test]
    fn dense_tables_keep_their_kinks() {
        let taper = Section::sampled(20_001, |x| (2.0 - x, 3.0 - 2.0 * x, 4.0 - x)).unwrap();
        assert_eq!(breakpoints(&taper), vec![0.0, 1.0]);
        let nrel = Section::from_csv_str(include_str!("../../../models/nrel5mw_blade.csv")).unwrap();
        let (x, m) = (nrel.stations(), nrel.mass());
        let (e, f) = (nrel.stiffness(Plane::InPlane), nrel.stiffness(Plane::OutOfPlane));
        let mut cols = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
        for j in 0..x.len() - 1 {
            for i in 0..20 {
                let t = f64::from(i) / 20.0;
                for (col, c) in cols.iter_mut().zip([x, m, f, e]) {
                    col.push(c[j] + t * (c[j + 1] - c[j]));
                }
            }
        }
        for (col, c) in cols.iter_mut().zip([x, m, f, e]) {
            col.push(c[c.len() - 1]);
        }
        let [xs, ms, fs, es] = cols;
        let fine = Section::new(xs, ms, fs, es).unwrap();
        assert_eq!(fine.stations().len(), 961);
        assert_eq!(breakpoints(&fine), x.to_vec());
        // Kinks everywhere: the MAX_PIECES - 1 largest, in order.
        let zigzag = Section::sampled(1001, |x| (1.0 + 0.1 * (x * 1000.0).sin().abs(), 1.0, 1.0)).unwrap();
        let b = breakpoints(&zigzag);
        assert_eq!(b.len(), MAX_PIECES + 1);
        assert!(b.windows(2).all(|p| p[0] < p[1]) && b[0] == 0.0 && b[MAX_PIECES] == 1.0);
    }
}

#[cfg(test)]
#[path = "section_basis_tests.rs"]
mod high_eta_tests;
