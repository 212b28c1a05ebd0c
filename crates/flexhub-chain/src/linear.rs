//! The chain's own linearised dynamics at steady spin: no engine, no time
//! step. This is the semi-discrete model an engine integrates, so its
//! eigenvalues say whether the *model* is stable, independently of any
//! integrator (a growing engine run whose model is stable is a numerical
//! instability).
//!
//! Coordinates: the hinge rotations `theta` (root first; a welded stub has
//! none), in the frame turning with the hub at the constant rate `Omega`
//! about `z`, the straight radial chain an equilibrium. Segment `j` turns
//! by `psi_j = sum_{hinges h at or inside j} theta_h` about the hinge axis,
//! its centre of mass moves across the beam by
//! `y_j = sum_{i<j} L_i psi_i + c_j psi_j` (`L_i` the inner segments'
//! lengths, `c_j` its own centre), and to second order
//!
//! ```text
//! T = 1/2 sum_j ( m_j ydot_j^2 + I_j psidot_j^2 )          (I_j about the hinge axis, at the centre)
//! U = 1/2 sum_h k_h theta_h^2 - 1/2 Omega^2 sum_j int (x^2 + y^2) dm_j
//! ```
//!
//! The centrifugal potential of a rigid body is
//! `m |p_c,perp|^2 + e_z^T I_world e_z`. With `a_i = L_i` (`i < j`),
//! `a_j = c_j` and `A_j = sum a_i`, the centre's
//! `|p_c,perp|^2 = (R + A_j)^2 - (R + A_j) sum_i a_i psi_i^2 + s y_j^2 + O(psi^4)`,
//! `s = 1` in-plane (the centre leaves the radial line within the
//! rotation plane) and `s = 0` out-of-plane (it leaves the plane, which
//! `x^2 + y^2` does not see). A segment tilted out of the plane also turns
//! its inertia: `e_z^T I_world e_z = I_zz cos^2 psi + I_xx sin^2 psi`. So
//!
//! ```text
//! M theta'' + (K_springs + Omega^2 G) theta = 0,
//! G = sum_j m_j [ (R + A_j) sum_i a_i s_i s_i^T - s b_j b_j^T ] + (1 - s) sum_j (I_zz - I_xx)_j s_j s_j^T
//! ```
//!
//! with `psi_j = s_j . theta` and `y_j = b_j . theta`. The Coriolis terms
//! have no linear part (the transverse velocity is normal to the spin axis
//! out-of-plane; in-plane `m Omega x_c ydot_j` is a time derivative at this
//! order), so the model is `M theta'' + K theta = 0` with `M` and `K`
//! symmetric: its eigenvalues `lambda = omega^2` are real, a mode with
//! `lambda < 0` grows at `sigma = sqrt(-lambda)`, and the model is stable
//! exactly when every `lambda > 0`. The uniform chain's in-plane `G` is its
//! out-of-plane `G` minus its mass matrix's transverse part (`lambda_in =
//! lambda_out - Omega^2` when the links carry no rotary inertia), the
//! beam's `omega_in^2 = omega_out^2 - eta^2`.

use crate::{ChainError, ChainSpec, Plane};
use flexhub_check::finite;
use nalgebra::{DMatrix, DVector};

/// The squared frequencies `lambda = omega^2` of the chain of `spec` at the
/// steady spin `spin` (rad per time unit of `spec`: `eta` for the
/// nondimensional chain), ascending, one per hinge (module docs). A
/// negative `lambda` is a mode the model itself makes grow at
/// `sqrt(-lambda)`.
///
/// # Errors
/// [`ChainError::InvalidParameter`] for a spec that fails
/// [`ChainSpec::validate`] or a non-finite `spin`;
/// [`ChainError::Estimation`] if the mass matrix is not positive definite
/// (a chain whose links carry no mass).
pub fn steady_spin_squares(spec: &ChainSpec, spin: f64) -> Result<Vec<f64>, ChainError> {
    spec.validate()?;
    finite("spin", spin)?;
    let (m, k) = matrices(spec, spin);
    let chol =
        m.cholesky().ok_or(ChainError::Estimation("the chain's mass matrix is not positive definite"))?;
    // L^-1 K L^-T: symmetric, with the pencil's eigenvalues.
    let l_inv = chol.l().try_inverse().ok_or(ChainError::Estimation("singular mass matrix"))?;
    let c = &l_inv * k * l_inv.transpose();
    let c = (&c + c.transpose()) * 0.5;
    let mut lambda: Vec<f64> = c.symmetric_eigenvalues().iter().copied().collect();
    lambda.sort_by(f64::total_cmp);
    Ok(lambda)
}

/// The mass and stiffness matrices on the hinge rotations (module docs).
fn matrices(spec: &ChainSpec, spin: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let segments = spec.segments();
    let hinges: Vec<usize> = (0..segments.len()).filter(|&j| segments[j].stiffness.is_some()).collect();
    let n = hinges.len();
    let in_plane = spec.plane == Plane::InPlane;
    // Row j of S: which hinge rotations turn segment j.
    let s_rows: Vec<DVector<f64>> = (0..segments.len())
        .map(|j| DVector::from_fn(n, |h, _| if hinges[h] <= j { 1.0 } else { 0.0 }))
        .collect();
    let (mut m, mut g) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    let mut k = DMatrix::zeros(n, n);
    for (h, &j) in hinges.iter().enumerate() {
        k[(h, h)] = segments[j].stiffness.unwrap_or(0.0);
    }
    let mut inner = 0.0; // sum of the inner segments' lengths
    for (j, seg) in segments.iter().enumerate() {
        let inertial = seg.inertial;
        let c = inertial.pos[0];
        let hinge_axis = if in_plane { 2 } else { 1 };
        // b_j and sum_i a_i s_i s_i^T over the segments inside j, then j itself.
        let mut b = DVector::zeros(n);
        let mut shortening = DMatrix::zeros(n, n);
        for (i, row) in s_rows.iter().enumerate().take(j + 1) {
            let a = if i < j { segments[i].length } else { c };
            b += row * a;
            shortening += row * row.transpose() * a;
        }
        let s = &s_rows[j];
        m += &b * b.transpose() * inertial.mass + s * s.transpose() * inertial.diaginertia[hinge_axis];
        g += shortening * (inertial.mass * (spec.hub_radius + inner + c));
        if in_plane {
            g -= &b * b.transpose() * inertial.mass;
        } else {
            g += s * s.transpose() * (inertial.diaginertia[2] - inertial.diaginertia[0]);
        }
        inner += seg.length;
    }
    (m, k + g * (spin * spin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexhub_exact::{frequencies, Problem};

    /// Relative error of the chain's `omega_k` against the exact beam.
    fn errors(plane: Plane, n: usize, eta: f64, alpha: f64, mu: f64) -> [f64; 2] {
        let spec = ChainSpec::nondimensional(plane, n, alpha, mu).unwrap();
        let lambda = steady_spin_squares(&spec, eta).unwrap();
        let exact = frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), 2).unwrap().omega;
        [0, 1].map(|k| lambda[k].sqrt() / exact[k] - 1.0)
    }

    /// The chain converges to the exact beam at its `O(1/N^2)` (crate
    /// docs): halving `h` divides the error by 4 (observed order within
    /// 0.2 of 2 in the asymptotic range), in both planes, with spin, hub
    /// radius and tip mass.
    #[test]
    fn converges_to_the_exact_beam_at_second_order() {
        for plane in [Plane::InPlane, Plane::OutOfPlane] {
            for &(eta, alpha, mu) in &[(0.0, 0.0, 0.0), (10.0, 0.5, 0.5), (5.0, 1.0, 1.0)] {
                let (e1, e2) = (errors(plane, 64, eta, alpha, mu), errors(plane, 128, eta, alpha, mu));
                for k in 0..2 {
                    let order = (e1[k] / e2[k]).log2();
                    assert!(
                        (order - 2.0).abs() < 0.2,
                        "{plane:?} eta {eta} alpha {alpha} mu {mu} mode {}: errors {:e} -> {:e}, order {order}",
                        k + 1,
                        e1[k],
                        e2[k]
                    );
                    assert!(e2[k].abs() < 1e-2, "{plane:?} mode {}: {:e}", k + 1, e2[k]);
                }
            }
        }
    }

    /// Without rotary inertia (a single point mass on a massless rod is
    /// the cleanest case) the in-plane eigenvalue is the out-of-plane one
    /// minus `Omega^2`: one link of a tip mass only.
    #[test]
    fn in_plane_is_out_of_plane_minus_spin_squared_for_a_point_mass() {
        // A heavy tip on light links: the links' own rotary inertia is 1e-6 of the tip's moment.
        let (n, alpha, mu, eta) = (1, 0.7, 1e6, 3.0);
        let lam = |plane| {
            steady_spin_squares(&ChainSpec::nondimensional(plane, n, alpha, mu).unwrap(), eta).unwrap()[0]
        };
        let (lin, lout) = (lam(Plane::InPlane), lam(Plane::OutOfPlane));
        // Out-of-plane, one point mass M at l on a hinge at R: M l^2 theta'' + (2 EI/l + M Omega^2 (R + l) l) theta = 0.
        let expected_out = (2.0 + mu * eta * eta * (alpha + 1.0)) / mu;
        assert!((lout / expected_out - 1.0).abs() < 1e-5, "{lout} vs {expected_out}");
        assert!(((lout - lin) / (eta * eta) - 1.0).abs() < 1e-5, "{lout} - {lin}");
    }

    #[test]
    fn rejects_a_non_finite_spin() {
        let spec = ChainSpec::nondimensional(Plane::InPlane, 4, 0.0, 0.0).unwrap();
        assert!(matches!(steady_spin_squares(&spec, f64::NAN), Err(ChainError::InvalidParameter(_))));
    }
}
