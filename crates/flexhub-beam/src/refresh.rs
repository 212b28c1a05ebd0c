//! The accelerations of a newly set state without the matrices:
//! `F - C v - K q` (K1-K4, `FlexBeam::assemble`'s `K_eff`, `C`, `F`)
//! formed entry by entry, each entry the same expression as `assemble`'s and the sums
//! in `gemv`'s order (column by column, `y -= a_ij x_j`), so the same bits
//! as assembling the two `2n x 2n` matrices and multiplying (the test
//! below), with less work: [`FlexBeam::set_state`] refreshes
//! the accelerations of every state the rapier hook sets, once a step.

use crate::beam::FlexBeam;
use crate::builder::Model;
use crate::motion::Coefficients;

impl FlexBeam {
    /// `rhs = F - C v - K q` for the Linear and Stiffened models under
    /// `c` (`rhs` 2n; the state's `q`, `v`).
    pub(crate) fn load_residual(&self, c: &Coefficients, rhs: &mut [f64]) {
        debug_assert!(self.model != Model::SecondOrder, "the second-order model's own equations");
        let m = &self.matrices;
        let n = m.modes();
        let stiff = self.model != Model::Linear;
        let (mass, ky, kz) = (m.mass.as_slice(), m.stiffness_y.as_slice(), m.stiffness_z.as_slice());
        let (gw, ga) = (m.geometric_spin.as_slice(), m.geometric_axial.as_slice());
        let [dy, dz] = &self.damping.matrices;
        let (dy, dz) = (dy.as_slice(), dz.as_slice());
        let (p0, p1) = (m.load_uniform.as_slice(), m.load_moment.as_slice());
        let (q, v) = (self.state.q.as_slice(), self.state.v.as_slice());
        let (ry, rz) = rhs.split_at_mut(n);
        for j in 0..n {
            ry[j] = c.uniform_y * p0[j] + c.moment_y * p1[j];
            rz[j] = c.uniform_z * p0[j] + c.moment_z * p1[j];
        }
        // (column j of an n x n block, the slices zipped: no index checks)
        let col = |j: usize| j * n..(j + 1) * n;
        // - C v: the y columns, then the z columns
        for (j, x) in v[..n].iter().enumerate() {
            for (r, d) in ry.iter_mut().zip(&dy[col(j)]) {
                *r -= d * x;
            }
            for (r, m) in rz.iter_mut().zip(&mass[col(j)]) {
                *r -= c.gyro * m * x;
            }
        }
        for (j, x) in v[n..].iter().enumerate() {
            for (r, m) in ry.iter_mut().zip(&mass[col(j)]) {
                *r -= -c.gyro * m * x;
            }
            for (r, d) in rz.iter_mut().zip(&dz[col(j)]) {
                *r -= d * x;
            }
        }
        // - K q, the diagonal blocks `K_b + geo - soft_b M` (`geo` 0 for Linear)
        let diagonal = |r: &mut [f64], k: &[f64], soft: f64, j: usize, x: f64| {
            let (k, m, gw, ga) = (&k[col(j)], &mass[col(j)], &gw[col(j)], &ga[col(j)]);
            if stiff {
                for ((((r, k), m), gw), ga) in r.iter_mut().zip(k).zip(m).zip(gw).zip(ga) {
                    let geo = c.spin_tension * gw + c.axial_force * ga;
                    *r -= (k + geo - soft * m) * x;
                }
            } else {
                for ((r, k), m) in r.iter_mut().zip(k).zip(m) {
                    let geo = 0.0;
                    *r -= (k + geo - soft * m) * x;
                }
            }
        };
        for (j, x) in q[..n].iter().enumerate() {
            diagonal(ry, ky, c.soft_yy, j, *x);
            for (r, m) in rz.iter_mut().zip(&mass[col(j)]) {
                *r -= -c.couple_zy * m * x;
            }
        }
        for (j, x) in q[n..].iter().enumerate() {
            for (r, m) in ry.iter_mut().zip(&mass[col(j)]) {
                *r -= -c.couple_yz * m * x;
            }
            diagonal(rz, kz, c.soft_zz, j, *x);
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::{BaseMotion, FlexBeamBuilder, Model};
    use nalgebra::{DVector, Vector3};

    /// `load_residual` gives `assemble` + `gemv`'s bits for both models,
    /// damped or not, under a motion with every coefficient nonzero (and
    /// with a zero roll rate, whose gyroscopic entries are `-0`).
    #[test]
    fn the_load_residual_has_the_assembled_matrices_bits() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for (model, damped, roll) in
            [(Model::Linear, false, 0.3), (Model::Stiffened, true, 0.3), (Model::Stiffened, false, 0.0)]
        {
            let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build().unwrap();
            beam.set_model(model);
            if damped {
                beam.set_modal_damping(&[0.02, 0.01, 0.03, 0.05]).unwrap();
            }
            let n = 2 * beam.modes();
            for _ in 0..10 {
                let q = DVector::from_fn(n, |_, _| 0.1 * next());
                let v = DVector::from_fn(n, |_, _| next());
                let motion = BaseMotion {
                    angular_velocity: Vector3::new(roll, 2.0 * next(), 3.0 + next()),
                    angular_acceleration: Vector3::new(next(), next(), next()),
                    linear_acceleration: Vector3::new(next(), next(), next()),
                    gravity: Vector3::new(next(), -9.81, next()),
                };
                beam.set_state(0.0, q, v, &motion).unwrap();
                let c = motion.coefficients();
                let mut w = beam.work.clone();
                beam.assemble(&c, &mut w.k, &mut w.c, &mut w.f);
                let mut expected = w.f.clone();
                expected.gemv(-1.0, &w.c, &beam.state.v, 1.0);
                expected.gemv(-1.0, &w.k, &beam.state.q, 1.0);
                let mut fused = vec![f64::NAN; n];
                beam.load_residual(&c, &mut fused);
                for (x, e) in fused.iter().zip(expected.iter()) {
                    assert_eq!(x.to_bits(), e.to_bits(), "{model:?}");
                }
            }
        }
    }
}
