//! Eigen-analysis of the discrete model under a constant base motion.
//!
//! Solutions `q = x e^{lambda t}`, `lambda = sigma +- i omega`: a mode with
//! `sigma > 0` grows (divergence if `omega = 0`, flutter otherwise).
//!
//! * Single plane, spin about an axis perpendicular to the beam
//!   ([`modal_eigen`]): no gyroscopic coupling reaches the bending
//!   deflection (the Coriolis force of a spin about `z` is axial), so
//!   `K_eff x = s M x` is a symmetric-definite pencil; `s > 0` gives
//!   `omega = sqrt(s)`, `s < 0` gives `sigma = sqrt(-s)`.
//! * General motion ([`FlexBeam::eigen`]): both planes coupled by the
//!   gyroscopic matrix `C = 2 omega_x [0 -M; M 0]` and the off-diagonal
//!   stiffness; the `4n x 4n` first-order matrix
//!   `[0 I; -M_s^{-1} K_eff  -M_s^{-1} C]` is reduced by real Schur
//!   decomposition.

use crate::basis::Basis;
use crate::motion::BaseMotion;
use crate::{linalg, BeamError};
use crate::{FlexBeam, FlexBeamBuilder, Model};
use flexhub_exact::{Plane, SectionBeam};
use nalgebra::{DMatrix, DVector};

/// One eigenvalue `sigma +- i omega` of the discrete model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalEigen {
    /// Oscillation frequency `omega >= 0` (nondimensional in
    /// [`modal_eigen`], rad/s in [`FlexBeam::eigen`]).
    pub omega: f64,
    /// Growth rate `sigma` (> 0: unstable), same units per time as `omega`.
    pub sigma: f64,
}

/// A nondimensional eigen-analysis request: the seed problem (spin at
/// `eta` about an axis perpendicular to the beam, one bending plane) in
/// the discrete model.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct ModalRequest {
    /// Model.
    pub model: Model,
    /// Basis.
    pub basis: Basis,
    /// Number of assumed modes `n`.
    pub n: usize,
    /// Bending plane.
    pub plane: Plane,
    /// Rotation parameter `eta` \[-\].
    pub eta: f64,
    /// Hub radius ratio `alpha` \[-\].
    pub alpha: f64,
    /// Tip mass ratio `mu` \[-\].
    pub mu: f64,
    /// How many eigenvalues to return (`<= n`).
    pub modes: usize,
    /// `K = EA l^2 / EI` of an extensible [`Model::SecondOrder`] beam
    /// (`None`: inextensible; [`crate::FlexBeamBuilder::ea_ratio`]): its
    /// frequencies about the stretched steady spin
    /// ([`FlexBeam::second_order_eigen`]).
    pub ea_ratio: Option<f64>,
    /// Axial shapes of an extensible beam.
    pub axial_modes: usize,
}

impl ModalRequest {
    /// Stiffened model, static basis, `n = 4`, `alpha = mu = 0`, 4 modes.
    #[must_use]
    pub fn new(plane: Plane, eta: f64) -> Self {
        Self {
            model: Model::Stiffened,
            basis: Basis::Static,
            n: 4,
            plane,
            eta,
            alpha: 0.0,
            mu: 0.0,
            modes: 4,
            ea_ratio: None,
            axial_modes: crate::axial::DEFAULT_AXIAL_MODES,
        }
    }
}

/// The lowest `req.modes` eigenvalues of the discrete model for the seed
/// problem, in the seed's nondimensional units (`l = rhoA = EI = 1`,
/// `R = alpha`, `M = mu`, `Omega = eta`), ordered by `s = omega^2 - sigma^2`.
///
/// # Errors
/// [`BeamError::InvalidParameter`] for a non-finite or negative `eta`,
/// `alpha`, `mu`, a bad `ea_ratio` or one beside a model other than
/// [`Model::SecondOrder`]; [`BeamError::InvalidCount`] for `n = 0`,
/// `modes = 0`, `modes > n` or bad `axial_modes`; basis construction
/// errors; with `ea_ratio`, those of [`FlexBeam::second_order_eigen`].
pub fn modal_eigen(req: &ModalRequest) -> Result<Vec<ModalEigen>, BeamError> {
    flexhub_check::non_negative("eta", req.eta)?;
    if req.modes == 0 || req.modes > req.n {
        return Err(BeamError::InvalidCount { name: "modes", value: req.modes, reason: "must be in 1..=n" });
    }
    let mut builder = FlexBeamBuilder::new(1.0, 1.0, 1.0)
        .hub_radius(req.alpha)
        .tip_mass(req.mu)
        .modes(req.n)
        .basis(req.basis)
        .model(req.model);
    if let Some(k) = req.ea_ratio {
        builder = builder.ea_ratio(k).axial_modes(req.axial_modes);
        let beam = builder.build()?;
        let all = beam.second_order_eigen(&BaseMotion::spin_z(req.eta, 0.0), Some(req.plane))?;
        return Ok(all.into_iter().take(req.modes).collect());
    }
    lowest(&builder.build()?, req, 1.0)
}

/// As [`modal_eigen`] for the modal beam of a section table
/// ([`crate::SectionBuilder`]; `req.alpha` and `req.mu` are not used: the
/// table's hub radius and tip mass are), with `eta`, a rotating basis'
/// design `eta` and the frequencies in the units of the table's root in
/// `req.plane`, `sqrt(EI_0 / (rhoA_0 l^4))` (as
/// [`flexhub_exact::SectionProblem`]).
///
/// # Errors
/// As [`modal_eigen`]; [`BeamError::SectionUnsupported`] for what
/// [`crate::SectionBuilder::build`] refuses and for `ea_ratio`.
pub fn modal_eigen_section(req: &ModalRequest, table: &SectionBeam) -> Result<Vec<ModalEigen>, BeamError> {
    flexhub_check::non_negative("eta", req.eta)?;
    if req.ea_ratio.is_some() {
        return Err(BeamError::SectionUnsupported { what: "a finite axial stiffness (ea_ratio)" });
    }
    if req.modes == 0 || req.modes > req.n {
        return Err(BeamError::InvalidCount { name: "modes", value: req.modes, reason: "must be in 1..=n" });
    }
    let scale = table.frequency_scale(req.plane);
    let builder = crate::SectionBuilder::new(table).modes(req.n).basis(req.basis).model(req.model);
    let builder = match req.basis {
        // The design eta in the root's units too: the table's modes at that spin.
        crate::Basis::Rotating { design_eta } => {
            flexhub_check::non_negative("design_eta", design_eta)?;
            builder.rotating_basis_at(design_eta * scale)
        }
        _ => builder,
    };
    lowest(&builder.build()?, req, scale)
}

/// The lowest `req.modes` eigenvalues of `beam` in `req.plane` under a spin
/// `req.eta scale` about `z`, in units of `scale` \[rad/s\].
fn lowest(beam: &FlexBeam, req: &ModalRequest, scale: f64) -> Result<Vec<ModalEigen>, BeamError> {
    let s = beam.plane_eigenvalues(req.plane, &BaseMotion::spin_z(req.eta * scale, 0.0))?;
    Ok(s.into_iter()
        .take(req.modes)
        .map(|s| s / (scale * scale))
        .map(|s| {
            if s >= 0.0 {
                ModalEigen { omega: s.sqrt(), sigma: 0.0 }
            } else {
                ModalEigen { omega: 0.0, sigma: (-s).sqrt() }
            }
        })
        .collect())
}

impl FlexBeam {
    /// Eigenvalues `s` (ascending, \[1/s^2\]) of one plane's block
    /// `K_eff x = s M x` under `motion`, ignoring the coupling to the other
    /// plane (exact when the motion does not couple them, as for a spin
    /// about `z`).
    ///
    /// # Errors
    /// [`BeamError::Singular`] if the modal mass is not positive definite.
    pub fn plane_eigenvalues(&self, plane: Plane, motion: &BaseMotion) -> Result<Vec<f64>, BeamError> {
        Ok(self.plane_modes(plane, motion)?.0)
    }

    /// As [`FlexBeam::plane_eigenvalues`], with the mass-normalised
    /// eigenvectors (columns, n x n, modal coordinates of that plane).
    ///
    /// # Errors
    /// [`BeamError::Singular`] if the modal mass is not positive definite.
    pub fn plane_modes(
        &self,
        plane: Plane,
        motion: &BaseMotion,
    ) -> Result<(Vec<f64>, DMatrix<f64>), BeamError> {
        let n = self.modes();
        let (mut k, mut c, mut f) =
            (DMatrix::zeros(2 * n, 2 * n), DMatrix::zeros(2 * n, 2 * n), DVector::zeros(2 * n));
        self.assemble(&motion.coefficients(), &mut k, &mut c, &mut f);
        let off = if plane == Plane::InPlane { 0 } else { n };
        let block = k.view((off, off), (n, n));
        let sym = (block + block.transpose()) * 0.5;
        linalg::sym_generalized(&sym, &self.matrices.mass)
    }

    /// All `2n` eigenvalue pairs of the coupled two-plane model under a
    /// constant `motion`, \[rad/s\] and \[1/s\], sorted by `omega` then `sigma`.
    /// Complex pairs are reported once (`omega > 0`); real eigenvalues
    /// (`omega = 0`) come in `+-sigma` pairs for this Hamiltonian system and
    /// the non-negative one is reported.
    ///
    /// # Errors
    /// [`BeamError::Singular`] if the eigen-decomposition fails.
    #[allow(non_snake_case)]
    pub fn eigen(&self, motion: &BaseMotion) -> Result<Vec<ModalEigen>, BeamError> {
        let n = self.modes();
        let n2 = 2 * n;
        let (mut K, mut C, mut f) = (DMatrix::zeros(n2, n2), DMatrix::zeros(n2, n2), DVector::zeros(n2));
        self.assemble(&motion.coefficients(), &mut K, &mut C, &mut f);
        let mut A = DMatrix::zeros(2 * n2, 2 * n2);
        for i in 0..n2 {
            A[(i, n2 + i)] = 1.0;
        }
        let (mut col, mut out) = (DVector::zeros(n2), DVector::zeros(n2));
        for j in 0..n2 {
            col.copy_from(&K.column(j));
            self.apply_mass_inverse(&col, &mut out);
            for i in 0..n2 {
                A[(n2 + i, j)] = -out[i];
            }
            col.copy_from(&C.column(j));
            self.apply_mass_inverse(&col, &mut out);
            for i in 0..n2 {
                A[(n2 + i, n2 + j)] = -out[i];
            }
        }
        eigen_pairs(&A)
    }
}

/// The eigenvalues of a real first-order matrix `a` of a Hamiltonian
/// system as [`FlexBeam::eigen`] reports them. A conservative system's
/// stable modes are exactly imaginary; the non-symmetric eigen-solver
/// gives them real parts of its own round-off (measured: about 3e-11 on
/// the extensible second-order beam), so a real or imaginary part within
/// `1e-9` of the spectral radius is reported as 0.
pub(crate) fn eigen_pairs(a: &DMatrix<f64>) -> Result<Vec<ModalEigen>, BeamError> {
    let lam = a.complex_eigenvalues();
    if lam.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        return Err(BeamError::Singular { what: "state-space eigen-decomposition" });
    }
    let scale = lam.iter().fold(0.0_f64, |a, z| a.max(z.norm()));
    let tol = 1e-9 * scale;
    let mut complex: Vec<ModalEigen> = Vec::new();
    let mut real: Vec<f64> = Vec::new();
    for z in lam.iter() {
        if z.im > tol {
            let sigma = if z.re.abs() <= tol { 0.0 } else { z.re };
            complex.push(ModalEigen { omega: z.im, sigma });
        } else if z.im.abs() <= tol {
            real.push(z.re);
        }
    }
    real.sort_by(|a, b| b.total_cmp(a));
    let keep = real.len() / 2 + real.len() % 2;
    let mut all: Vec<ModalEigen> =
        real.into_iter().take(keep).map(|s| ModalEigen { omega: 0.0, sigma: s }).collect();
    all.extend(complex);
    all.sort_by(|a, b| a.omega.total_cmp(&b.omega).then(a.sigma.total_cmp(&b.sigma)));
    Ok(all)
}
