//! The balance's analytic rate derivative ([`residual`] with `slope`)
//! against a central difference of two residuals, for the spin-axis
//! balance (H10) and the composite's balance along its axis (H11).

use super::{prepare_beam, residual, Balance, Trials};
use crate::flex_body::set::slot_mut;
use crate::flex_body::FlexBodySet;
use crate::rapier::prelude::{MassProperties, PhysicsWorld, Pose, Real, RigidBodyBuilder, Rotation, Vector};
use flexhub_beam::{BaseMotion, FlexBeamBuilder};
use nalgebra::{DVector, Isometry3, Vector3};

/// Two 4-mode beams on one dynamic hub, deflected and moving, one along
/// the hub's `z` and one against it (`s_b = -1`), each prepared for a
/// step (H8) under a tilting spin with an origin velocity and jump (the
/// composite's response, H11), so that every term of (F4) and of the
/// balance's torque moves with the rate.
fn prepared() -> (FlexBodySet, Vec<crate::flex_body::FlexBodyHandle>, f64) {
    let mut world = PhysicsWorld::new();
    let hub = world.insert_body(RigidBodyBuilder::dynamic().additional_mass_properties(MassProperties::new(
        Vector::ZERO,
        100.0,
        Vector::new(2.0, 2.0, 4.0),
    )));
    let mut set = FlexBodySet::new();
    let frames =
        [Pose::IDENTITY, Pose::from_rotation(Rotation::from_rotation_x(std::f64::consts::PI as Real))];
    let mut handles = Vec::new();
    for (k, frame) in frames.into_iter().enumerate() {
        let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build().expect("a beam");
        let q =
            DVector::from_fn(8, |i, _| 0.02 / (1.0 + i as f64) * if (i + k) % 3 == 0 { -1.0 } else { 1.0 });
        let v = DVector::from_fn(8, |i, _| 0.01 * (i as f64 - 3.0 + k as f64));
        beam.set_state(0.0, q, v, &BaseMotion::default()).expect("a state");
        handles.push(set.insert(beam, hub, frame, &mut world.bodies, &world.colliders).expect("hooked"));
    }
    let h = 1.0 / 60.0;
    let (omega, v_o, g) =
        (Vector3::new(0.3, -0.4, 2.0), Vector3::new(0.5, 1.5, -0.7), Vector3::new(-1.0, 2.0, -9.8));
    for (&handle, sign) in handles.iter().zip([1.0, -1.0]) {
        let b = slot_mut(&mut set.slots, handle).expect("a beam");
        let base = Isometry3::identity() * b.frame;
        prepare_beam(b, (&base, sign), (&omega, &v_o), h, &g);
        b.work.motion.origin_jump = Vector3::new(0.0, 0.01, -0.02);
        b.work.now.origin_given = Vector3::new(0.4, -1.1, 0.3);
        b.work.node_torque = 0.7;
    }
    (set, handles, h)
}

/// At `d = 1e-5` rad/s (rates and their scales of order 1) the central
/// difference's truncation `d^2 |f'''| / 6` is near `2e-11` of the
/// derivative and its round-off `eps |f| / d` (`|f|` bounded by the
/// balance's `size`) near `1e-11` of it here; the tolerance is `1e-9` of
/// the derivative plus ten times that round-off bound, while a wrong or
/// missing term is of the order of that term (the derivative is near
/// `-800` kg m^2 here, its tolerance near `1e-6`). `j = 0`: the beams'
/// terms alone.
#[test]
fn the_balance_slope_matches_a_central_difference_with_and_without_the_axis() {
    let (mut set, handles, h) = prepared();
    let axis = Vector3::new(0.1, -0.05, 1.0).normalize();
    let spin = Balance {
        j: 0.0,
        host: 0.0,
        omega_cur: 2.0,
        previous: 0.3,
        carry: 0.1,
        torque: 0.2,
        axis: None,
        start: 2.0,
        motor: None,
    };
    for balance in [spin, spin.along(axis, 0.05)] {
        let (w, d) = (2.1, 1e-5);
        let at = |set: &mut FlexBodySet, w: f64| {
            residual(&mut set.slots, &handles, &balance, h, (w, Trials::Near)).unwrap()
        };
        let ((up, size, _), (down, _, _)) = (at(&mut set, w + d), at(&mut set, w - d));
        let (_, _, slope) =
            residual(&mut set.slots, &handles, &balance, h, (w, Trials::FreshWithSlope)).unwrap();
        let difference = (up - down) / (2.0 * d);
        let tol = 1e-9 * difference.abs() + 10.0 * f64::EPSILON * size / d;
        assert!(
            (slope - difference).abs() <= tol,
            "axis {:?}: {slope} vs {difference} (tol {tol})",
            balance.axis
        );
        // (not a vanishing derivative: the beams' terms are far above the tolerance)
        assert!(difference.abs() > 1e3 * tol, "{difference} vs {tol}");
    }
}
