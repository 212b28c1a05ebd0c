//! Reaction of the beam on its base: what a host engine (the rapier hook)
//! applies to the body the beam is attached to.
//!
//! With `r = (X + 0, v, w)`, `X = R + x`, the position of a beam point in
//! the base frame and `a = a_O + dot omega x r + omega x (omega x r) + 2 omega x r' + r''`
//! its absolute acceleration, Newton and Euler for the beam (tip mass
//! included) give the force and the torque about the base origin that the
//! beam exerts on its base:
//!
//! ```text
//! F   = int (g - a) dm
//!     = m g - m a_O - dot omega x S - omega x (omega x S) - 2 omega x S' - S''
//! tau = int r x (g - a) dm
//!     = -[ S x (a_O - g) + J dot omega + omega x (J omega) + H_c + H_r ]
//! ```
//!
//! with the first moment `S = int r dm = (S_x, p0 . q_y, p0 . q_z)`, the
//! inertia tensor about the origin `J` to first order in `q`
//! (`J_yy = J_zz = int X^2 dm`, `J_xy = -p1 . q_y`, `J_xz = -p1 . q_z`),
//! the Coriolis moment `H_c = int r x (2 omega x r') dm = -2 omega_x (0, p1 . q_y', p1 . q_z')`
//! and the relative moment `H_r = int r x r'' dm = (0, -p1 . q_z'', p1 . q_y'')`.
//! Terms of second order in the deflection are dropped, as in the
//! equations of motion; the rigid-beam part is exact.

use crate::beam::{FlexBeam, Reaction};
use crate::motion::BaseMotion;
use nalgebra::{DVector, Matrix3, Vector3};

/// The elastic part of the beam's momenta, base-frame components
/// ([`FlexBeam::elastic_momenta`]): what the deflection adds to the
/// momenta of the rigid beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElasticMomenta {
    /// Linear momentum `S' + omega x S`, `S = (0, p0 . q_y, p0 . q_z)` \[kg m/s\].
    pub linear: Vector3<f64>,
    /// Angular momentum about the base origin, `dJ omega + int r x r' dm`,
    /// `dJ` the elastic part of the inertia tensor (`dJ_xy = -p1 . q_y`,
    /// `dJ_xz = -p1 . q_z`) \[kg m^2/s\].
    pub angular: Vector3<f64>,
}

impl FlexBeam {
    /// Reaction (force, torque about the base origin) under `motion` for
    /// the current state, including the rigid beam's own inertia and weight.
    #[must_use]
    pub fn compute_reaction(&self, motion: &BaseMotion) -> Reaction {
        let m = &self.matrices;
        let n = m.modes();
        let s = &self.state;
        // (on slices: the same products summed in the same order as indexing)
        let dot = |v: &nalgebra::DVector<f64>, x: &nalgebra::DVector<f64>, off: usize| -> f64 {
            v.as_slice().iter().zip(&x.as_slice()[off..off + n]).map(|(a, b)| a * b).sum()
        };
        let (p0, p1) = (&m.load_uniform, &m.load_moment);
        let sv = Vector3::new(m.first_moment, dot(p0, &s.q, 0), dot(p0, &s.q, n));
        let sd = Vector3::new(0.0, dot(p0, &s.v, 0), dot(p0, &s.v, n));
        let sdd = Vector3::new(0.0, dot(p0, &s.a, 0), dot(p0, &s.a, n));
        let (w, wd, a0, g) = (
            motion.angular_velocity,
            motion.angular_acceleration,
            motion.linear_acceleration,
            motion.gravity,
        );
        let force =
            (g - a0) * m.total_mass - wd.cross(&sv) - w.cross(&w.cross(&sv)) - 2.0 * w.cross(&sd) - sdd;
        let (py, pz) = (dot(p1, &s.q, 0), dot(p1, &s.q, n));
        let i0 = m.second_moment;
        let j = Matrix3::new(0.0, -py, -pz, -py, i0, 0.0, -pz, 0.0, i0);
        let hc = Vector3::new(0.0, dot(p1, &s.v, 0), dot(p1, &s.v, n)) * (-2.0 * w.x);
        let hr = Vector3::new(0.0, -dot(p1, &s.a, n), dot(p1, &s.a, 0));
        let torque = -(sv.cross(&(a0 - g)) + j * wd + w.cross(&(j * w)) + hc + hr);
        Reaction { force, torque }
    }

    /// Elastic linear and angular momentum (about the base origin) of the
    /// current state for a base spinning at `omega` (base-frame components
    /// \[rad/s\]), to first order in `q` like [`FlexBeam::compute_reaction`]
    /// (module docs: `S`, `J`, `H_r`): the momenta whose changes over a step
    /// a host engine exchanges with the body it holds the rigid beam in.
    #[must_use]
    pub fn elastic_momenta(&self, omega: &Vector3<f64>) -> ElasticMomenta {
        let m = &self.matrices;
        let n = m.modes();
        let st = &self.state;
        let (p0, p1) = (&m.load_uniform, &m.load_moment);
        let d = |x: &DVector<f64>, v: &DVector<f64>, off: usize| x.dot(&v.rows(off, n));
        let s = Vector3::new(0.0, d(p0, &st.q, 0), d(p0, &st.q, n));
        let sd = Vector3::new(0.0, d(p0, &st.v, 0), d(p0, &st.v, n));
        let (py, pz) = (d(p1, &st.q, 0), d(p1, &st.q, n));
        let dj = Matrix3::new(0.0, -py, -pz, -py, 0.0, 0.0, -pz, 0.0, 0.0);
        let hr = Vector3::new(0.0, -d(p1, &st.v, n), d(p1, &st.v, 0));
        ElasticMomenta { linear: sd + omega.cross(&s), angular: dj * omega + hr }
    }
}
