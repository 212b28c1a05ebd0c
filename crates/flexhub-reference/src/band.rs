//! The banded Newton matrix of the free degrees of freedom and its LU
//! factorisation without pivoting.
//!
//! With the nodal ordering (node k: `r` then `r'`, 6 values) an element
//! couples two consecutive nodes, so every matrix of the beam has
//! half-bandwidth 11. Newton's matrix in a time step is
//! `2M/h^2 + K_T + (small skew and centrifugal parts)`: its symmetric part is
//! positive definite for a stable beam and `Omega h` small, so Gaussian
//! elimination without pivoting neither breaks down nor grows; a zero or
//! non-finite pivot is reported, not divided by.

/// Half-bandwidth of every beam matrix (two nodes of 6 values, minus one).
pub const HALF_BAND: usize = 11;

/// Receives matrix entries `(i, j, value)` by full degree-of-freedom index
/// (the clamped root indices included; a sink drops them).
pub trait Sink {
    /// Adds `value` to entry `(i, j)`.
    fn add(&mut self, i: usize, j: usize, value: f64);
}

/// A square band matrix of the free degrees of freedom ([`free_index`]),
/// half-bandwidth [`HALF_BAND`].
#[derive(Debug, Clone)]
pub struct Band {
    n: usize,
    /// Half-bandwidth: [`HALF_BAND`], or [`ROLL_HALF_BAND`] with roll unknowns.
    half: usize,
    /// Row-major band storage: entry `(i, j)` at `i * w + (j + half - i)`.
    a: Vec<f64>,
    /// With roll unknowns ([`Band::with_roll`]): the band position of the
    /// free unknown `k` ([`free_index`] order), which interleaves each
    /// node's roll with its centreline values; `None`: the identity.
    perm: Option<Vec<usize>>,
    /// Scratch for a permuted right-hand side.
    work: Vec<f64>,
}

/// Half-bandwidth with a roll unknown per node (theory T3b): two nodes of
/// 7 values, minus one.
pub const ROLL_HALF_BAND: usize = 13;

/// Clamped degrees of freedom of the root node: its position `0..3` and
/// the transverse components `4, 5` of its slope (theory T1).
pub const CLAMPED: usize = 5;

/// The root's free degree of freedom: the axial component of its slope,
/// the root's stretch (the clamp holds the direction of `r'(0)` only).
pub const ROOT_STRETCH: usize = 3;

/// The band index of full index `i` (`None` for a clamped one): the
/// root's stretch first, then the other nodes in order (`i - CLAMPED`),
/// so an element's entries stay within [`HALF_BAND`].
#[must_use]
pub fn free_index(i: usize) -> Option<usize> {
    match i {
        ROOT_STRETCH => Some(0),
        0..=5 => None,
        _ => Some(i - CLAMPED),
    }
}

/// The full index of band index `k` (the inverse of [`free_index`]).
#[must_use]
pub fn full_index(k: usize) -> usize {
    if k == 0 {
        ROOT_STRETCH
    } else {
        k + CLAMPED
    }
}

/// The full indices of the free degrees of freedom of a full vector of
/// length `n`, in band order.
pub fn free_dofs(n: usize) -> impl Iterator<Item = usize> {
    std::iter::once(ROOT_STRETCH).chain(6..n)
}

impl Band {
    /// A zero matrix of `n` free degrees of freedom.
    #[must_use]
    pub fn zeros(n: usize) -> Self {
        Self { n, half: HALF_BAND, a: vec![0.0; n * (2 * HALF_BAND + 1)], perm: None, work: Vec::new() }
    }

    /// A zero matrix of the free unknowns of a mesh of `elements` elements
    /// with a roll angle per node (theory T3b; the rolls of nodes
    /// `1..=elements` after the `6 (elements + 1)` centreline values, the
    /// root's clamped): in the band, node `k >= 1`'s six values and then
    /// its roll, half-bandwidth [`ROLL_HALF_BAND`].
    #[must_use]
    pub fn with_roll(elements: usize) -> Self {
        let centreline = 6 * (elements + 1) - CLAMPED;
        let n = centreline + elements;
        let perm = (0..n)
            .map(|k| match k {
                0 => 0,
                k if k < centreline => {
                    let (node, slot) = ((k + CLAMPED) / 6, (k + CLAMPED) % 6);
                    1 + 7 * (node - 1) + slot
                }
                k => 1 + 7 * (k - centreline) + 6,
            })
            .collect();
        let w = 2 * ROLL_HALF_BAND + 1;
        Self { n, half: ROLL_HALF_BAND, a: vec![0.0; n * w], perm: Some(perm), work: vec![0.0; n] }
    }

    /// Sets every entry to zero (keeps the storage).
    pub fn clear(&mut self) {
        self.a.fill(0.0);
    }

    fn at(&self, i: usize, j: usize) -> usize {
        i * (2 * self.half + 1) + (j + self.half - i)
    }

    /// Factorises in place (`L U`, unit lower `L`) and solves `A x = b`,
    /// overwriting `b` with `x`.
    ///
    /// # Errors
    /// `Err(k)` with the index of the first zero or non-finite pivot.
    pub fn solve_in_place(&mut self, b: &mut [f64]) -> Result<(), usize> {
        if let Some(perm) = self.perm.take() {
            let mut work = std::mem::take(&mut self.work);
            for (k, &p) in perm.iter().enumerate() {
                work[p] = b[k];
            }
            let out = self.solve_band::<ROLL_HALF_BAND>(&mut work);
            for (k, &p) in perm.iter().enumerate() {
                b[k] = work[p];
            }
            self.perm = Some(perm);
            self.work = work;
            // A failed pivot is reported by its free-unknown index.
            return out
                .map_err(|p| self.perm.as_ref().and_then(|m| m.iter().position(|&q| q == p)).unwrap_or(p));
        }
        self.solve_band::<HALF_BAND>(b)
    }

    /// The elimination with the half-bandwidth `H` a constant (the
    /// isotropic beam's loops as before the roll unknowns).
    #[allow(clippy::needless_range_loop)] // index loops mirror the band elimination
    fn solve_band<const H: usize>(&mut self, b: &mut [f64]) -> Result<(), usize> {
        let at = |i: usize, j: usize| i * (2 * H + 1) + (j + H - i);
        let n = self.n;
        for k in 0..n {
            let pivot = self.a[at(k, k)];
            if pivot == 0.0 || !pivot.is_finite() {
                return Err(k);
            }
            let end = (k + H + 1).min(n);
            for i in k + 1..end {
                let ik = at(i, k);
                let l = self.a[ik] / pivot;
                if l == 0.0 {
                    continue;
                }
                self.a[ik] = l;
                for j in k + 1..end {
                    let (ij, kj) = (at(i, j), at(k, j));
                    self.a[ij] -= l * self.a[kj];
                }
                b[i] -= l * b[k];
            }
        }
        for k in (0..n).rev() {
            let end = (k + H + 1).min(n);
            let mut s = b[k];
            for j in k + 1..end {
                s -= self.a[at(k, j)] * b[j];
            }
            b[k] = s / self.a[at(k, k)];
            if !b[k].is_finite() {
                return Err(k);
            }
        }
        Ok(())
    }
}

impl Sink for Band {
    fn add(&mut self, i: usize, j: usize, value: f64) {
        let (Some(mut i), Some(mut j)) = (free_index(i), free_index(j)) else {
            return;
        };
        if let Some(perm) = &self.perm {
            (i, j) = (perm[i], perm[j]);
        }
        debug_assert!(i.abs_diff(j) <= self.half, "entry ({i}, {j}) outside the band");
        let k = self.at(i, j);
        self.a[k] += value;
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index loops mirror the matrices
mod tests {
    use super::*;

    /// A diagonally dominant band system, nonsymmetric, solved to round-off.
    #[test]
    fn solves_a_band_system() {
        let n = 40;
        let mut m = Band::zeros(n);
        let entry = |i: usize, j: usize| {
            if i == j {
                30.0
            } else {
                ((i * 7 + j * 3) % 5) as f64 - 2.0 + 0.1 * (i as f64 - j as f64)
            }
        };
        for i in 0..n {
            for j in i.saturating_sub(HALF_BAND)..(i + HALF_BAND + 1).min(n) {
                m.add(full_index(i), full_index(j), entry(i, j));
            }
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut b = vec![0.0; n];
        for i in 0..n {
            for j in i.saturating_sub(HALF_BAND)..(i + HALF_BAND + 1).min(n) {
                b[i] += entry(i, j) * x[j];
            }
        }
        m.solve_in_place(&mut b).unwrap();
        for i in 0..n {
            assert!((b[i] - x[i]).abs() < 1e-13, "x[{i}]");
        }
        assert_eq!(Band::zeros(3).solve_in_place(&mut [1.0, 1.0, 1.0]), Err(0));
    }
}
