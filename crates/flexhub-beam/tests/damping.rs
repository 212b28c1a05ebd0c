//! Invariant: with a modal damping ratio `zeta`, a free vibration of a
//! one-mode beam at constant spin decays as `exp(-zeta omega_1 t)` with
//! `omega_1` the non-rotating frequency (its damping `D = 2 zeta omega_1 M`
//! over its mass `M` gives the decay rate `D / (2 M)` whatever the spin
//! does to the stiffness), in both planes and with both integrators;
//! the decay rate converges at second order in `omega h`. Zero damping
//! leaves a step bit-for-bit unchanged; bad ratios are typed errors.
use flexhub_beam::{BaseMotion, BeamError, FlexBeamBuilder, Integrator, GAME_DAMPING_RATIO};
use nalgebra::{DVector, Vector3};

const ZETA: f64 = 0.05;
const SPIN: f64 = 2.0; // rad/s about the base z

/// `(measured decay exponent, exact, omega h)` of plane `plane` over `t_end`:
/// `A^2 = q^2 + ((v + sigma q) / omega_d)^2` is `A_0^2 exp(-2 sigma t)` exactly
/// for the damped oscillator `m q'' + d q' + k q = 0` (no ripple).
fn decay(integrator: Integrator, plane: usize, h: f64, t_end: f64) -> (f64, f64, f64) {
    let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0)
        .modes(1)
        .integrator(integrator)
        .damping(ZETA)
        .build()
        .unwrap();
    let m = beam.matrices();
    let (mass, k, gw) = (m.mass[(0, 0)], m.stiffness_y[(0, 0)], m.geometric_spin[(0, 0)]);
    // Stiffened, spin about z: in plane k + W^2 (G_W - M), out of plane k + W^2 G_W.
    let k_eff = if plane == 0 { k + SPIN * SPIN * (gw - mass) } else { k + SPIN * SPIN * gw };
    let omega_1 = (k / mass).sqrt();
    assert!((beam.lowest_frequency() - omega_1).abs() <= 1e-12 * omega_1);
    let sigma = ZETA * omega_1;
    let omega = (k_eff / mass).sqrt();
    let omega_d = (omega * omega - sigma * sigma).sqrt();
    let motion = BaseMotion::constant_spin(Vector3::new(0.0, 0.0, SPIN));
    let mut q = DVector::zeros(2);
    q[plane] = 0.01;
    beam.set_state(0.0, q, DVector::zeros(2), &motion).unwrap();
    let amp2 = |b: &flexhub_beam::FlexBeam| {
        let (q, v) = (b.state().q[plane], b.state().v[plane]);
        q * q + ((v + sigma * q) / omega_d).powi(2)
    };
    let a0 = amp2(&beam);
    let steps = (t_end / h).round() as usize;
    for _ in 0..steps {
        beam.step(h, &motion).unwrap();
    }
    let t = steps as f64 * h;
    (0.5 * (amp2(&beam) / a0).ln(), -sigma * t, omega * h)
}

#[test]
fn a_free_vibration_decays_as_exp_minus_zeta_omega_t_in_both_planes() {
    for integrator in [Integrator::ImplicitMidpoint, Integrator::game()] {
        for plane in [0, 1] {
            let (e1, exact, wh1) = decay(integrator, plane, 0.02, 20.0);
            let (e2, _, _) = decay(integrator, plane, 0.01, 20.0);
            let (err1, err2) = (((e1 - exact) / exact).abs(), ((e2 - exact) / exact).abs());
            // Second order: the decay rate's relative error is C (omega h)^2
            // (midpoint: ln of the Cayley factor is h lambda + (h lambda)^3 / 12,
            // whose real part gives C = 1/4 at small zeta; the ripple of A^2
            // adds at most (omega h)^2 / (sigma t)); C <= 1 for both schemes.
            assert!(err1 <= wh1 * wh1, "{integrator:?} plane {plane}: {e1} vs {exact} (omega h {wh1})");
            // and halving h cuts it by 4 (asserted >= 3: the next order's share).
            assert!(err2 <= err1 / 3.0, "{integrator:?} plane {plane}: order {err1} -> {err2}");
        }
    }
}

#[test]
fn zero_damping_is_bit_for_bit_the_undamped_step_and_bad_ratios_are_errors() {
    let motion = BaseMotion::spin_z(2.0, 0.5).with_gravity(Vector3::new(0.0, -3.0, -9.81));
    let mut plain = FlexBeamBuilder::new(5.0, 2.0, 4.0e4).modes(3).build().unwrap();
    let mut zero = FlexBeamBuilder::new(5.0, 2.0, 4.0e4).modes(3).damping(0.0).build().unwrap();
    zero.set_modal_damping(&[0.0; 3]).unwrap();
    for _ in 0..50 {
        plain.step(1.0 / 60.0, &motion).unwrap();
        zero.step(1.0 / 60.0, &motion).unwrap();
    }
    assert_eq!(plain.state(), zero.state());
    let mut beam =
        FlexBeamBuilder::new(5.0, 2.0, 4.0e4).modes(3).damping(GAME_DAMPING_RATIO).build().unwrap();
    assert_eq!(beam.modal_damping(), &[GAME_DAMPING_RATIO; 3]);
    for bad in [[-0.1, 0.0, 0.0], [f64::NAN, 0.0, 0.0], [0.0, f64::INFINITY, 0.0]] {
        assert!(matches!(beam.set_modal_damping(&bad), Err(BeamError::InvalidParameter(_))), "{bad:?}");
    }
    assert!(matches!(beam.set_modal_damping(&[0.1; 2]), Err(BeamError::InvalidCount { .. })));
    assert_eq!(beam.modal_damping(), &[GAME_DAMPING_RATIO; 3]);
    assert!(FlexBeamBuilder::new(5.0, 2.0, 4.0e4).damping(-1.0).build().is_err());
}
