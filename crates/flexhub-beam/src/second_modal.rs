//! Small vibrations of [`Model::SecondOrder`](crate::Model::SecondOrder)
//! about its steady state under a constant base motion (with finite `EA`,
//! [`crate::axial`], the state is stretched and the stretch couples to the
//! in-plane bending).
//!
//! **Steady state.** The coordinates `x = (q, a)` (`2n + m`) solve the
//! static equations `r(x) = [K q - F; 0] - Q(x, 0) = 0` (`Q` the
//! second-order force of [`crate::second_order`] at zero rates, with the
//! axial strain and load) by Newton's method from `x = 0`, with the
//! Jacobian below; it stops when the increment is at most
//! [`crate::SECOND_ORDER_TOLERANCE`] times `|x|` (max-norms), or fails with
//! [`BeamError::NoConvergence`] after [`crate::SECOND_ORDER_MAX_ITERATIONS`].
//!
//! **Linearisation.** About `(x*, 0)` the motion is `M x'' + G x' + K_t x = 0`
//! with `M = diag(M_s, M_s, 0) + sum dm u u^T` (at `x*`), `G = C - dQ/dv`
//! and `K_t = dr/dx` (`C`, `K`, `F` the linear model's, zero-padded to the
//! axial rows). The derivatives are central differences, Richardson
//! extrapolated, `D = (4 D(d) - D(2d)) / 3` with `d = `[`DIFF_STEP`]` l`:
//! this is exact for polynomials of degree `<= 4`, and `Q` is affine in the
//! rates and its quartic potentials are exact in it, so the error is
//! round-off, about `eps |Q| / d` (relative `~1e-12` of the stiffness;
//! measured: `K_t` of a stretched beam's axial block against its analytic
//! value in the unit tests), and the truncation of what is not a
//! polynomial: the exact kinematics' terms beyond the quartic (functions of
//! the squared slope `A`, `second_order/exact.rs`), relative `~A^2`, and,
//! with finite `EA`, the bending law rational in the stretch `e`
//! (`second_order/stretched.rs`), relative `~(d/l)^4 = 1e-16`. So a bending
//! column's step is `d` divided by its shape's largest slope
//! `max |phi_j'|` (when above 1): no slope moves by more than `d/l`, `A <=
//! 1.6e-7` on the stencil, `A^2 < 1e-13` (with `d` itself, the polynomial
//! basis' steep shapes moved `A` to `~1e-4` and the frequencies by
//! `~1e-9` relative). The eigenvalues are those of
//! the first-order matrix `[0 I; -M^-1 K_t  -M^-1 G]`, as in
//! [`FlexBeam::eigen`].
//!
//! Without finite `EA` the linearisation about the undeformed beam is the
//! Stiffened model's (every second-order term is at least quadratic in
//! `q`); [`crate::modal_eigen`] keeps using [`FlexBeam::plane_eigenvalues`]
//! there.

use crate::eigen::{eigen_pairs, ModalEigen};
use crate::motion::BaseMotion;
use crate::second_order::{Loads, SecondOrderTerms, Tables};
use crate::second_step::add_mass;
use crate::{BeamError, FlexBeam, SECOND_ORDER_MAX_ITERATIONS, SECOND_ORDER_TOLERANCE};
use flexhub_exact::Plane;
use nalgebra::{DMatrix, DVector};

/// The difference step of the linearisation, relative to the beam's length \[-\].
pub const DIFF_STEP: f64 = 1e-4;

/// The static and dynamic residuals of one beam under one motion.
struct Residual<'a> {
    tables: &'a Tables,
    terms: SecondOrderTerms,
    loads: Loads,
    k: DMatrix<f64>,
    c: DMatrix<f64>,
    f: DVector<f64>,
}

impl Residual<'_> {
    /// `r(x, v) = [K q + C v_q - F; 0] - Q(x, v)` (zero accelerations).
    fn eval(&self, x: &[f64], v: &[f64]) -> DVector<f64> {
        let t = self.tables;
        let n2 = self.f.len();
        let mut values = t.point_values();
        let (mut u, mut qm, mut prefix) = (vec![0.0; x.len()], vec![0.0; x.len()], vec![0.0; x.len()]);
        t.values(x, &mut u, &mut values);
        let mut out = DVector::zeros(x.len());
        let zero = vec![0.0; x.len()];
        t.force(
            &self.terms,
            &self.loads,
            (x, &values),
            &zero,
            v,
            (&mut u, &mut qm, &mut prefix),
            |_, _, _| 0.0,
            out.as_mut_slice(),
            None,
        );
        out.neg_mut();
        for i in 0..n2 {
            let (mut kq, mut cv) = (0.0, 0.0);
            for j in 0..n2 {
                kq += self.k[(i, j)] * x[j];
                cv += self.c[(i, j)] * v[j];
            }
            out[i] += kq + cv - self.f[i];
        }
        out
    }

    /// `d r / d x` (`rates = false`) or `d r / d v` at `(x, 0)`, column by
    /// column (module docs: exact for the residual's degree).
    fn jacobian(&self, x: &[f64], rates: bool, d: f64) -> DMatrix<f64> {
        let nx = x.len();
        let zero = vec![0.0; nx];
        let mut jac = DMatrix::zeros(nx, nx);
        let difference = |j: usize, h: f64| {
            let mut plus = if rates { zero.clone() } else { x.to_vec() };
            plus[j] += h;
            let mut minus = if rates { zero.clone() } else { x.to_vec() };
            minus[j] -= h;
            let (rp, rm) = if rates {
                (self.eval(x, &plus), self.eval(x, &minus))
            } else {
                (self.eval(&plus, &zero), self.eval(&minus, &zero))
            };
            (rp - rm) / (2.0 * h)
        };
        for j in 0..nx {
            // A bending column's step moves no slope by more than `d / l` (module docs).
            let h = d / self.tables.slope_scale(j).max(1.0);
            let richardson = (difference(j, h) * 4.0 - difference(j, 2.0 * h)) / 3.0;
            jac.set_column(j, &richardson);
        }
        jac
    }
}

impl FlexBeam {
    /// The second-order model's residual under a constant `motion` (its
    /// tables built now if the beam has none).
    fn second_order_residual<'a>(&self, tables: &'a Tables, motion: &BaseMotion) -> Residual<'a> {
        let n2 = 2 * self.modes();
        let (mut k, mut c, mut f) = (DMatrix::zeros(n2, n2), DMatrix::zeros(n2, n2), DVector::zeros(n2));
        self.assemble(&motion.coefficients(), &mut k, &mut c, &mut f);
        Residual { tables, terms: self.second_order_terms(), loads: Loads::new(motion), k, c, f }
    }

    fn with_tables<T>(&self, run: impl FnOnce(&Tables) -> Result<T, BeamError>) -> Result<T, BeamError> {
        if let Some(so) = self.second.as_ref() {
            return run(&so.tables);
        }
        let mut beam = self.clone();
        beam.ensure_second_order()?;
        run(&beam.second.as_ref().expect("built above").tables)
    }

    /// The steady state `(q, a)` of the second-order model under a
    /// constant `motion` (module docs; `a` empty when inextensible) \[m\].
    ///
    /// # Errors
    /// [`BeamError::NoConvergence`] if Newton's method fails,
    /// [`BeamError::Singular`] for a singular Jacobian.
    pub fn second_order_steady_state(&self, motion: &BaseMotion) -> Result<DVector<f64>, BeamError> {
        self.with_tables(|t| steady(&self.second_order_residual(t, motion), self.params.length))
    }

    /// The eigenvalues of the second-order model linearised about its
    /// steady state under a constant `motion` (module docs), \[rad/s\],
    /// \[1/s\], sorted as [`FlexBeam::eigen`]. `plane` keeps only the
    /// in-plane bending with the axial coordinates (`Some(InPlane)`) or
    /// the out-of-plane bending (`Some(OutOfPlane)`), fixing the others at
    /// the steady state (exact when the motion does not couple them, as
    /// for a spin about `z`); `None` keeps all.
    ///
    /// # Errors
    /// As [`FlexBeam::second_order_steady_state`]; [`BeamError::Singular`]
    /// if the mass matrix is singular or the eigen-decomposition fails.
    pub fn second_order_eigen(
        &self,
        motion: &BaseMotion,
        plane: Option<Plane>,
    ) -> Result<Vec<ModalEigen>, BeamError> {
        let (n, l) = (self.modes(), self.params.length);
        self.with_tables(|t| {
            let r = self.second_order_residual(t, motion);
            let x = steady(&r, l)?;
            let nx = x.len();
            let keep: Vec<usize> = match plane {
                None => (0..nx).collect(),
                Some(Plane::InPlane) => (0..n).chain(2 * n..nx).collect(),
                Some(Plane::OutOfPlane) => (n..2 * n).collect(),
            };
            let stiff = r.jacobian(x.as_slice(), false, DIFF_STEP * l);
            let gyro = r.jacobian(x.as_slice(), true, DIFF_STEP * l);
            let mut mass = DMatrix::zeros(nx, nx);
            let (mut u, mut qm, mut out) = (vec![0.0; nx], vec![0.0; nx], vec![0.0; nx]);
            let mut prefix = vec![0.0; nx];
            let mut values = t.point_values();
            t.values(x.as_slice(), &mut u, &mut values);
            let zero = vec![0.0; nx];
            let terms = r.terms;
            t.force(
                &terms,
                &r.loads,
                (x.as_slice(), &values),
                &zero,
                &zero,
                (&mut u, &mut qm, &mut prefix),
                |_, _, _| 0.0,
                &mut out,
                Some(mass.as_mut_slice()),
            );
            add_mass(&mut mass, &self.matrices.mass, n);
            let pick =
                |a: &DMatrix<f64>| DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
            let (m, k, g) = (pick(&mass), pick(&stiff), pick(&gyro));
            let lu = m.lu();
            let singular = || BeamError::Singular { what: "second-order mass matrix" };
            let (mk, mg) = (lu.solve(&k).ok_or_else(singular)?, lu.solve(&g).ok_or_else(singular)?);
            let nk = keep.len();
            let mut a = DMatrix::zeros(2 * nk, 2 * nk);
            a.view_mut((0, nk), (nk, nk)).fill_with_identity();
            a.view_mut((nk, 0), (nk, nk)).copy_from(&(-mk));
            a.view_mut((nk, nk), (nk, nk)).copy_from(&(-mg));
            eigen_pairs(&a)
        })
    }
}

/// Newton's method for `r(x, 0) = 0` from `x = 0` (module docs).
fn steady(r: &Residual<'_>, length: f64) -> Result<DVector<f64>, BeamError> {
    let nx = r.tables.coordinates();
    let zero = vec![0.0; nx];
    let mut x = DVector::zeros(nx);
    let mut last = f64::INFINITY;
    for _ in 0..SECOND_ORDER_MAX_ITERATIONS {
        let res = r.eval(x.as_slice(), &zero);
        let jac = r.jacobian(x.as_slice(), false, DIFF_STEP * length);
        let dx = jac.lu().solve(&res).ok_or(BeamError::Singular { what: "steady-state Jacobian" })?;
        x -= &dx;
        last = dx.amax();
        if !last.is_finite() {
            break;
        }
        if last <= SECOND_ORDER_TOLERANCE * x.amax() {
            return Ok(x);
        }
    }
    Err(BeamError::NoConvergence { iterations: SECOND_ORDER_MAX_ITERATIONS, increment: last })
}
