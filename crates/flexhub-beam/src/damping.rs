//! Structural damping: a modal damping ratio per bending mode.
//!
//! The beam's assumed modes are not its natural modes, so the ratios are
//! applied in the natural modes of the *non-rotating* beam: with `X` the
//! `M`-orthonormal eigenvectors of `K_y X = M X Lambda` (`X^T M X = I`;
//! `K_z = (EI_z / EI_y) K_y` shares them), each plane gets the damping
//! matrix
//!
//! ```text
//! D = M X diag(2 zeta_i omega_i) X^T M,     omega_i = sqrt(lambda_i)  (in-plane),
//!                                           omega_i = sqrt(r lambda_i) (out-of-plane, r = EI_z / EI_y)
//! ```
//!
//! so that natural mode `i` of the non-rotating beam decays as
//! `exp(-zeta_i omega_i t)` (`X^T D X = diag(2 zeta_i omega_i)`). `D` is
//! added to the gyroscopic matrix `C` of the equations of motion (a
//! dissipative force `-D q'` in the base frame, an internal force: it
//! exerts no net force or torque on the base). For a single mode the
//! decay rate `D / (2 M) = zeta omega_1` holds at *any* constant spin (the
//! spin only changes the stiffness). With zeta = 0 (the default) `D = 0`
//! and a step is bit-for-bit the undamped one.
//!
//! **Tables whose planes differ.** A section table whose flap-to-edge
//! ratio varies along the span ([`crate::section`]) has different natural
//! modes in each plane: each plane `p` then gets `D_p` from its own
//! `K_p X_p = M X_p Lambda_p` (`X_p^T M X_p = I`), ratio `i` on its mode
//! `i` in ascending frequency, so that every natural mode of either plane
//! decays as `exp(-zeta_i omega_pi t)` at rest (`tests/section.rs` checks
//! the damped eigenvalues of both planes of the NREL 5 MW blade).
//!
//! **Games.** [`GAME_DAMPING_RATIO`] (5 %) on every mode: a blade's
//! higher modes (hundreds of rad/s) settle within a few frames, the first
//! one within `1 / (zeta omega_1)` (5 s for a 4 rad/s blade), and nothing
//! rings for ever; measured structures lie between 0.5 % (welded steel)
//! and 5 % (bolted, composite), so 5 % is the high, quiet end.

use crate::{BeamError, FlexBeam};
use nalgebra::DMatrix;

/// The documented game preset: a modal damping ratio of 5 % on every
/// mode (module docs of [`crate::damping`]); pass it to
/// [`crate::FlexBeamBuilder::damping`].
pub const GAME_DAMPING_RATIO: f64 = 0.05;

/// Modal damping ratios and the damping matrices they give.
#[derive(Debug, Clone)]
pub(crate) struct ModalDamping {
    /// `zeta_i`, one per mode (n) \[-\].
    pub ratios: Vec<f64>,
    /// `[D_y, D_z]`, n x n each \[N s/m\] (zero without damping).
    pub matrices: [DMatrix<f64>; 2],
    /// `X`, the `M`-orthonormal natural modes of the non-rotating beam, n x n.
    pub modes: DMatrix<f64>,
}

impl ModalDamping {
    /// No damping for `n` modes with natural modes `modes`.
    pub(crate) fn none(modes: DMatrix<f64>) -> Self {
        let n = modes.nrows();
        Self { ratios: vec![0.0; n], matrices: [DMatrix::zeros(n, n), DMatrix::zeros(n, n)], modes }
    }
}

impl FlexBeam {
    /// Sets the modal damping ratio of each natural bending mode of the
    /// non-rotating beam (`ratios.len()` = modes per plane; the same
    /// ratios in both planes). Module docs of [`crate::damping`].
    ///
    /// # Errors
    /// [`BeamError::InvalidCount`] for a wrong length;
    /// [`BeamError::InvalidParameter`] for a negative or non-finite ratio;
    /// [`BeamError::Singular`] if the damping matrices overflow `f64`.
    /// Nothing is changed on error.
    pub fn set_modal_damping(&mut self, ratios: &[f64]) -> Result<(), BeamError> {
        let n = self.modes();
        if ratios.len() != n {
            return Err(BeamError::InvalidCount {
                name: "damping ratios",
                value: ratios.len(),
                reason: "must have one ratio per mode",
            });
        }
        for &z in ratios {
            flexhub_check::non_negative("damping ratio", z)?;
        }
        let mut planes = [DMatrix::zeros(n, n), DMatrix::zeros(n, n)];
        if ratios.iter().any(|&z| z > 0.0) {
            planes = if self.general_planes().is_some() {
                self.plane_damping(ratios)?
            } else {
                self.shared_damping(ratios)
            };
        }
        if !planes.iter().all(|d| d.iter().all(|x| x.is_finite())) {
            return Err(BeamError::Singular {
                what: "damping matrix overflows f64 (ratio of absurd magnitude)",
            });
        }
        self.damping.ratios = ratios.to_vec();
        self.damping.matrices = planes;
        Ok(())
    }

    /// `D` of both planes from the natural modes they share (module docs).
    #[allow(non_snake_case)]
    fn shared_damping(&self, ratios: &[f64]) -> [DMatrix<f64>; 2] {
        let MX = &self.matrices.mass * &self.damping.modes;
        [1.0, self.ei_ratio].map(|r| {
            let mut scaled = MX.clone();
            for (i, mut col) in scaled.column_iter_mut().enumerate() {
                let omega = (r * self.bending_eigenvalues[i]).max(0.0).sqrt();
                col *= 2.0 * ratios[i] * omega;
            }
            symmetric(&scaled * MX.transpose())
        })
    }

    /// `D` of each plane from its own natural modes, for a table whose
    /// planes do not share them (module docs): with `M = L L^T` and
    /// `L^-1 K_p L^-T = U_p Lambda_p U_p^T`, `X_p = L^-T U_p` and
    /// `D_p = M X_p diag(2 zeta_i omega_pi) X_p^T M = (L U_p) diag(..) (L U_p)^T`.
    fn plane_damping(&self, ratios: &[f64]) -> Result<[DMatrix<f64>; 2], BeamError> {
        let m = &self.matrices;
        let chol = m.mass.clone().cholesky().ok_or(BeamError::Singular { what: "modal mass matrix" })?;
        let l = chol.l();
        let mut out = [DMatrix::zeros(0, 0), DMatrix::zeros(0, 0)];
        for (d, k) in out.iter_mut().zip([&m.stiffness_y, &m.stiffness_z]) {
            let mut a = k.clone();
            l.solve_lower_triangular_mut(&mut a);
            let mut a = a.transpose();
            l.solve_lower_triangular_mut(&mut a);
            let eig = nalgebra::SymmetricEigen::new((&a + a.transpose()) * 0.5);
            // Natural modes in ascending frequency: ratio i for mode i.
            let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
            order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
            let mut lu = DMatrix::zeros(a.nrows(), a.nrows());
            for (rank, &i) in order.iter().enumerate() {
                let omega = eig.eigenvalues[i].max(0.0).sqrt();
                let col = &l * eig.eigenvectors.column(i);
                lu.set_column(rank, &(col * (2.0 * ratios[rank] * omega).sqrt()));
            }
            *d = symmetric(&lu * lu.transpose());
        }
        Ok(out)
    }

    /// The modal damping ratios, one per mode \[-\] (all 0 by default).
    #[must_use]
    pub fn modal_damping(&self) -> &[f64] {
        &self.damping.ratios
    }

    /// The damping matrices `(D_y, D_z)`, n x n each \[N s/m\] (module docs
    /// of [`crate::damping`]; zero without damping).
    #[must_use]
    pub fn damping_matrices(&self) -> (&DMatrix<f64>, &DMatrix<f64>) {
        (&self.damping.matrices[0], &self.damping.matrices[1])
    }

    /// The lowest natural frequency of the non-rotating beam's retained
    /// modes, the smaller of the in-plane and out-of-plane ones \[rad/s\].
    #[must_use]
    pub fn lowest_frequency(&self) -> f64 {
        if let Some(planes) = self.general_planes() {
            return planes.lowest().max(0.0).sqrt();
        }
        let l1 = self.bending_eigenvalues.first().copied().unwrap_or(0.0).max(0.0);
        (l1 * self.ei_ratio.min(1.0)).sqrt()
    }
}

/// `(d + d^T) / 2`: symmetric by construction, round-off symmetrised.
fn symmetric(d: DMatrix<f64>) -> DMatrix<f64> {
    (&d + d.transpose()) * 0.5
}
