//! The model-error floors of the tip quantity: what each model's dropped
//! terms cost, from the physics, independently of any time-domain run.
//!
//! ## Stiffened (and Linear): the second-order terms
//!
//! Stiffened keeps the equations to first order in the deflection; it
//! drops the terms of fourth order in the energy (third in the equations)
//! that [`Model::SecondOrder`] keeps (beam crate docs, "Kept and dropped
//! terms": the foreshortening's axial inertia and Coriolis force, the rigid
//! loads on the foreshortened shape, the deflection-dependent axial load,
//! the exact foreshortening and curvature beyond their quadratics). Under the
//! envelope's loads the floor is computed as the *quasi-static* effect of
//! exactly those terms: at each prediction spin `Omega`, with the largest
//! angular acceleration and gravity (along `-z`, the spin axis, and, if
//! the scene has gravity, also along `-y` in the plane of rotation with the
//! Euler load's sign: the worse of the two),
//!
//! ```text
//! e_S(Omega) = | tip(q_2) - tip(q_1) | / l                                   (F1)
//! q_1 = K_eff(Omega)^-1 F                (Stiffened static equilibrium, K4)
//! q_2 : K q - F - Q(q, 0) = 0            (SecondOrder steady state, Newton)
//! ```
//!
//! on the static basis with [`ANCHOR_MODES`] modes (where SecondOrder's
//! Kane peaks agree with the geometrically exact reference to a few 1e-6
//! relative, beam crate `tests/second_order.rs`). The difference starts at
//! second order in the load: `e_S ~ (delta / l)^3` for a tip deflection
//! `delta`, i.e. a relative error `~ (delta / l)^2`, the scaling of the
//! report's Kane hierarchy (`hierarchy_kane.csv`: Stiffened is 5.6e-4,
//! 1.1e-3, 2.1e-3 off the reference's peak at `delta / l` = 0.040, 0.057,
//! 0.086). The rates' terms (foreshortening Coriolis) vanish in this
//! quasi-static estimate; the validation's spin-ups measure what they add.
//! Because (F1) applies the envelope's largest Euler load at every spin
//! (a spin-up applies it at one), it is an upper estimate of a spin-up's
//! floor: on the Kane spin-ups 1.2, 1.4 and 2.2 times the measured
//! `|peak_Stiffened - peak_reference| / l` (2.2e-5, 6.2e-5, 1.8e-4 at 4, 6,
//! 10 rad/s; `tests/decisions.rs`).
//!
//! ## SecondOrder: the next order
//!
//! Up to session 11 SecondOrder truncated the inextensible kinematics at
//! the fourth order in the energy, so its floor was the sixth order: one
//! more factor `(delta / l)^2` of the same series,
//!
//! ```text
//! e_2(Omega) = e_S(Omega) (delta_2 / l)^2,    delta_2 = |tip(q_2)|              (F2)
//! ```
//!
//! an estimate of the order, not a bound (on the Kane spin-ups it was 1.1,
//! 1.2 and 2.3 times SecondOrder n = 12's measured 4.1e-8, 2.8e-7, 1.9e-6
//! of the length; `tests/decisions.rs`). Its kinematics are now exact
//! (flexhub-beam, `second_order` S1-S6), so (F2) is the truncation it no
//! longer makes: an upper estimate of its floor, kept until the floor of
//! what it still drops (the reference's finite `EA`, torsion) is derived.
//!
//! On a section table ([`crate::section`]) both equilibria are the
//! table's: its SecondOrder and Stiffened beams on the static basis, whose
//! second-order terms take the table's `rhoA(x)`, `EI(x)` and tension
//! tails (flexhub-beam, `SectionBuilder`).
//!
//! If SecondOrder's Newton solve fails (a deflection too large for it) the
//! floors are infinite: no modal model is predicted adequate there.

use crate::predict::{parameters, plane_stiffness, ANCHOR_MODES};
use crate::scene::AdviceScene;
use crate::AdviceError;
use flexhub_beam::{BaseMotion, Basis, FlexBeam, Integrator, ModalBasis, Model, Plane, SectionBuilder};
use nalgebra::{DVector, Vector3};

/// The floors at the worst prediction spin, relative to the length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Floors {
    /// Stiffened's (and Linear's) dropped second-order terms, (F1).
    pub stiffened: f64,
    /// SecondOrder's dropped terms, (F2).
    pub second_order: f64,
}

impl Floors {
    /// The floor of `model`.
    pub(crate) fn of(&self, model: Model) -> f64 {
        match model {
            Model::SecondOrder => self.second_order,
            _ => self.stiffened,
        }
    }
}

/// Stiffened's static equilibrium tip `[y, z]` \[m\] under `motion` (K4, spin about `z`).
fn first_order_tip(beam: &FlexBeam, motion: &BaseMotion, omega: f64) -> Option<[f64; 2]> {
    let m = beam.matrices();
    let (g, alpha) = (motion.gravity, motion.angular_acceleration.z);
    let loads = [&m.load_uniform * g.y - &m.load_moment * alpha, &m.load_uniform * g.z];
    let mut tip = [0.0; 2];
    for (k, plane) in [Plane::InPlane, Plane::OutOfPlane].into_iter().enumerate() {
        let s = plane_stiffness(beam, plane, omega);
        let q = ((&s + s.transpose()) * 0.5).cholesky()?.solve(&loads[k]);
        tip[k] = m.tip.dot(&q);
    }
    Some(tip)
}

/// SecondOrder's steady-state tip `[y, z]` \[m\] under `motion`.
fn second_order_tip(beam: &FlexBeam, motion: &BaseMotion) -> Option<[f64; 2]> {
    let x: DVector<f64> = beam.second_order_steady_state(motion).ok()?;
    let (n, tip) = (beam.modes(), &beam.matrices().tip);
    Some([tip.dot(&x.rows(0, n)), tip.dot(&x.rows(n, n))])
}

/// The floors (module docs) over the spins `ends` \[rad/s\] and the planes of interest.
///
/// # Errors
/// Basis and beam construction errors.
pub(crate) fn model_floors(
    scene: &AdviceScene,
    planes: &[Plane],
    ends: &[f64],
) -> Result<Floors, AdviceError> {
    let (g, alpha, l) = (scene.motion.gravity, scene.motion.max_angular_acceleration, scene.beam.length);
    if g == 0.0 && alpha == 0.0 {
        return Ok(Floors { stiffened: 0.0, second_order: 0.0 });
    }
    let beam = match &scene.section {
        // The table's own SecondOrder beam: its rhoA(x), EI(x) and tension tails.
        Some(section) => SectionBuilder::new(section)
            .modes(ANCHOR_MODES)
            .model(Model::SecondOrder)
            .integrator(Integrator::ImplicitMidpoint)
            .build()?,
        None => {
            let modal = ModalBasis::new(Basis::Static, ANCHOR_MODES, scene.alpha(), scene.mu())?;
            FlexBeam::from_basis(parameters(scene), &modal, Model::SecondOrder, Integrator::ImplicitMidpoint)?
        }
    };
    let mut gravities = vec![Vector3::new(0.0, 0.0, -g)];
    if g > 0.0 {
        gravities.push(Vector3::new(0.0, -g, 0.0));
    }
    let mut floors = Floors { stiffened: 0.0, second_order: 0.0 };
    for &w in ends {
        for gv in &gravities {
            let motion = BaseMotion::spin_z(w, alpha).with_gravity(*gv);
            let (Some(t1), Some(t2)) = (first_order_tip(&beam, &motion, w), second_order_tip(&beam, &motion))
            else {
                return Ok(Floors { stiffened: f64::INFINITY, second_order: f64::INFINITY });
            };
            for &p in planes {
                let k = usize::from(p == Plane::OutOfPlane);
                let e_s = (t2[k] - t1[k]).abs() / l;
                let delta = t2[0].hypot(t2[1]) / l;
                floors.stiffened = floors.stiffened.max(e_s);
                floors.second_order = floors.second_order.max(e_s * delta * delta);
            }
        }
    }
    Ok(floors)
}
