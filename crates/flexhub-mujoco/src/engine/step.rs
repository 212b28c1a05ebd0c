//! Stepping a [`Data`] (`mj_step`, `mj_forward`, reset, the
//! finite-difference linearisation), each call checked against MuJoCo's
//! warning counters.

use mujoco_rs_sys as sys;
use nalgebra::DMatrix;

use super::{Data, Warning};
use crate::MujocoError;

impl Data<'_> {
    /// Current values of MuJoCo's eight warning counters.
    pub fn warning_counts(&self) -> [i32; 8] {
        let w = &self.raw().warning;
        std::array::from_fn(|i| w[i].number)
    }

    /// `time`: the simulation time when the call started (after a reset
    /// MuJoCo has zeroed `d->time`, so the current value would mislead).
    fn check(&self, before: [i32; 8], time: f64) -> Result<(), MujocoError> {
        let after = self.warning_counts();
        if let Some(i) = (0..8).find(|&i| after[i] > before[i]) {
            return Err(MujocoError::Unstable { warning: Warning::ALL[i], step: self.steps, time });
        }
        let finite = self.time().is_finite() && self.qpos().iter().chain(self.qvel()).all(|x| x.is_finite());
        if finite {
            Ok(())
        } else {
            Err(MujocoError::NonFinite { step: self.steps, time })
        }
    }

    /// One `mj_step`.
    ///
    /// # Errors
    /// [`MujocoError::Unstable`] if MuJoCo raised any warning during the
    /// step (for NaN/huge state it has already reset the state; the caller
    /// must discard the run); [`MujocoError::NonFinite`] if the state is
    /// non-finite without a warning.
    pub fn step(&mut self) -> Result<(), MujocoError> {
        let (before, time) = (self.warning_counts(), self.time());
        // SAFETY: model and data are live and belong together (`Data::new`).
        unsafe { sys::mj_step(self.model.ptr.as_ptr(), self.ptr.as_ptr()) };
        self.steps += 1;
        self.check(before, time)
    }

    /// `mj_forward`: recompute positions, velocities and accelerations
    /// dependent quantities at the current state, without integrating.
    ///
    /// # Errors
    /// As [`Data::step`].
    pub fn forward(&mut self) -> Result<(), MujocoError> {
        let (before, time) = (self.warning_counts(), self.time());
        // SAFETY: model and data are live and belong together.
        unsafe { sys::mj_forward(self.model.ptr.as_ptr(), self.ptr.as_ptr()) };
        self.check(before, time)
    }

    /// `mj_resetData`: back to `qpos0`, zero velocity, time 0, zero
    /// warning counters.
    pub fn reset(&mut self) {
        // SAFETY: model and data are live and belong together.
        unsafe { sys::mj_resetData(self.model.ptr.as_ptr(), self.ptr.as_ptr()) };
        self.steps = 0;
    }

    /// Discrete-time linearisation of one step about the current state
    /// (`mjd_transitionFD`): `A = d x_next / d x` with
    /// `x = (dqpos [nv, tangent], qvel [nv], act [na])`,
    /// `(2 nv + na) x (2 nv + na)`. Controls and applied forces are held at
    /// their current values. The state itself is left unchanged.
    ///
    /// # Errors
    /// [`MujocoError::InvalidParameter`] unless `eps` is finite and > 0;
    /// [`MujocoError::Unstable`] if a perturbed step raised a warning.
    pub fn transition_matrix(&mut self, eps: f64, centered: bool) -> Result<DMatrix<f64>, MujocoError> {
        flexhub_check::positive("eps", eps)?;
        let m = self.model.raw();
        let nx = 2 * m.nv as usize + m.na as usize;
        let nu = m.nu as usize;
        let ns = m.nsensordata as usize;
        let mut a = vec![0.0; nx * nx];
        // B, C, D are not needed; give MuJoCo buffers of the documented
        // sizes (at least one element so the pointers are real).
        let mut b = vec![0.0; (nx * nu).max(1)];
        let mut c = vec![0.0; (ns * nx).max(1)];
        let mut d = vec![0.0; (ns * nu).max(1)];
        let (before, time) = (self.warning_counts(), self.time());
        // SAFETY: model and data are live and belong together; `a`, `b`,
        // `c`, `d` are writable buffers of at least the sizes the header
        // requires (A: nx*nx, B: nx*nu, C: ns*nx, D: ns*nu). MuJoCo restores
        // the state of `d` before returning.
        unsafe {
            sys::mjd_transitionFD(
                self.model.ptr.as_ptr(),
                self.ptr.as_ptr(),
                eps,
                u8::from(centered),
                a.as_mut_ptr(),
                b.as_mut_ptr(),
                c.as_mut_ptr(),
                d.as_mut_ptr(),
            );
        }
        self.check(before, time)?;
        Ok(DMatrix::from_row_slice(nx, nx, &a))
    }
}
