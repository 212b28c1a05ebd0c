//! Frequencies of a sampled free response: the matrix-pencil method
//! (Hua & Sarkar 1990, IEEE Trans. ASSP 38(5), eqs. 2-3, 14-17).
//!
//! The record `y_k = y(k Delta)`, `k = 0..n`, is modelled as a sum of `M`
//! damped complex exponentials `y_k = sum_i h_i z_i^k`. With the Hankel
//! matrix `Y\[r\]\[c\] = y_{r+c}` (`n - L` rows, `L + 1` columns, pencil
//! parameter `L = n/3`), its SVD `Y = U S V^T` truncated to the `M` largest
//! singular values, and `V1`, `V2` the right vectors without their last and
//! first row,
//!
//! ```text
//! z_i = eig( V2^T pinv(V1^T) ),   s_i = ln(z_i) / Delta,
//! omega_i = |s_i|   (undamped natural frequency),   zeta_i = -Re(s_i) / |s_i|.
//! ```
//!
//! Unlike an FFT peak, whose resolution is `2 pi / T`, the pencil has no
//! Fourier resolution limit on noise-free data: a sum of `M/2` damped
//! sinusoids is recovered to round-off from any record longer than about
//! `M` samples and a fraction of the slowest period (measured in the unit
//! tests: relative error below `1e-9` from 1.5 periods of the slowest mode
//! with three modes present). On simulated data the error is set by
//! un-modelled content (modes above `M/2`, nonlinearity `O(amplitude^2)`,
//! f32 round-off); see the crate docs for the measured figures.

use crate::ChainError;
use nalgebra::{Complex, DMatrix, DVector};

/// One fitted mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pole {
    /// Undamped natural frequency `|s|` \[rad per unit time\].
    pub omega: f64,
    /// Damped frequency `Im s`.
    pub omega_damped: f64,
    /// Damping ratio `-Re s / |s|`.
    pub zeta: f64,
    /// Amplitude of the real sinusoid (`2 |h|`).
    pub amplitude: f64,
}

/// Range of the record's largest magnitude `max |y|` that the
/// decompositions handle: its square must stay finite and normal.
pub const MAGNITUDE: (f64, f64) = (1e-150, 1e150);

/// Fits `order` complex exponentials to `y` sampled every `delta` and returns
/// the oscillatory poles (positive frequency below Nyquist), lowest
/// frequency first.
///
/// # Errors
/// [`ChainError::Estimation`] for a record too short for the order, a
/// non-finite record or one whose magnitude is outside [`MAGNITUDE`], a
/// failed decomposition, or poles that overflow; [`ChainError::InvalidParameter`] for a
/// non-positive `delta`.
pub fn matrix_pencil(y: &[f64], delta: f64, order: usize) -> Result<Vec<Pole>, ChainError> {
    flexhub_check::positive("delta", delta)?;
    let n = y.len();
    let l = n / 3;
    if order == 0 || l < order + 1 || n - l < order + 1 {
        return Err(ChainError::Estimation("record too short for the model order"));
    }
    if y.iter().any(|v| !v.is_finite()) {
        return Err(ChainError::Estimation("non-finite sample"));
    }
    // The decompositions square the samples (norms, Householder vectors):
    // outside this range those squares overflow or go subnormal, NaN
    // appears inside nalgebra's unbounded iterations and they never end
    // (a record with one sample of 1e300 ran for minutes).
    let peak = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if !(MAGNITUDE.0..=MAGNITUDE.1).contains(&peak) {
        return Err(ChainError::Estimation("record magnitude outside 1e-150 ..= 1e150 (rescale it)"));
    }
    let rows = n - l;
    let hankel = DMatrix::from_fn(rows, l + 1, |r, c| y[r + c]);
    let svd = hankel.svd(false, true);
    let v_t = svd.v_t.ok_or(ChainError::Estimation("SVD failed"))?;
    let mut idx: Vec<usize> = (0..svd.singular_values.len()).collect();
    idx.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let m = order.min(idx.len());
    // Rows of V^T for the m largest singular values: m x (L+1).
    let vt = DMatrix::from_fn(m, l + 1, |r, c| v_t[(idx[r], c)]);
    let v1t = vt.columns(0, l).into_owned();
    let v2t = vt.columns(1, l).into_owned();
    let pinv = v1t.pseudo_inverse(1e-14).map_err(|_| ChainError::Estimation("pseudo-inverse failed"))?;
    let a = &v2t * pinv;
    if !a.iter().all(|x| x.is_finite()) {
        // NaN would never let the Schur iteration converge.
        return Err(ChainError::Estimation("non-finite pencil matrix"));
    }
    let z = a.complex_eigenvalues();
    // Amplitudes by least squares on the Vandermonde system y_k = sum h_i z_i^k.
    let vand = DMatrix::from_fn(n, m, |k, i| z[i].powu(k as u32));
    let b = DVector::from_fn(n, |k, _| Complex::new(y[k], 0.0));
    let h = vand
        .svd(true, true)
        .solve(&b, 1e-14)
        .map_err(|_| ChainError::Estimation("amplitude solve failed"))?;
    let mut poles: Vec<Pole> = z
        .iter()
        .zip(h.iter())
        .filter(|(zi, _)| zi.im > 0.0)
        .map(|(zi, hi)| {
            let s = Complex::new(zi.norm().ln(), zi.im.atan2(zi.re)) / delta;
            Pole { omega: s.norm(), omega_damped: s.im, zeta: -s.re / s.norm(), amplitude: 2.0 * hi.norm() }
        })
        .collect();
    let finite = |p: &Pole| [p.omega, p.omega_damped, p.zeta, p.amplitude].iter().all(|x| x.is_finite());
    if !poles.iter().all(finite) {
        return Err(ChainError::Estimation("a pole overflows f64 (sample interval too small?)"));
    }
    poles.sort_by(|a, b| a.omega_damped.total_cmp(&b.omega_damped));
    Ok(poles)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three damped modes, 1.5 periods of the slowest: recovered to ~1e-9.
    #[test]
    fn recovers_damped_sinusoids() {
        let modes = [(3.516, 0.002, 1.0, 0.3), (22.03, 0.01, 0.2, 1.1), (61.7, 0.03, 0.05, 2.0)];
        let delta = 2.0 * std::f64::consts::PI / 61.7 / 20.0;
        let n = (1.5 * 2.0 * std::f64::consts::PI / 3.516 / delta) as usize;
        let y: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 * delta;
                modes
                    .iter()
                    .map(|&(w, z, a, p)| a * (-z * w * t).exp() * ((1.0f64 - z * z).sqrt() * w * t + p).cos())
                    .sum()
            })
            .collect();
        let poles = matrix_pencil(&y, delta, 6).unwrap();
        assert_eq!(poles.len(), 3);
        for (p, m) in poles.iter().zip(modes) {
            assert!((p.omega / m.0 - 1.0).abs() < 1e-9, "{p:?} vs {m:?}");
            assert!((p.zeta - m.1).abs() < 1e-9, "{p:?} vs {m:?}");
            assert!((p.amplitude / m.2 - 1.0).abs() < 1e-7, "{p:?} vs {m:?}");
        }
    }
}
