//! A free host much lighter than its beam (issue 14): a 0.04 kg ball
//! (0.1 m, density 10) carrying the Kane blade (10 m, rhoA 1.2, EI 14000,
//! Stiffened, 4 modes), released at rest bent in plane, no gravity.
//!
//! The blade's root moment (about 200 N m at 5 % bend) acts on a host of
//! 1.7e-4 kg m^2: within one step the ball swivels at about 5 rad/s and the
//! blade, nearly at rest in space, bends in the host's frame from 5 % to
//! 13 % of its length. The chord Newton of the free step (Jacobian from
//! rest) overshot that and ended in `NoConvergence`; with the Jacobian
//! refreshed when the corrections stop contracting the step converges,
//! conserves the momenta, and the model's range is then reported:
//! the `LargeDeflection` warning after the first step, and within a few
//! steps `InertiaNotPhysical` (the second-order model's inertia of host
//! plus blade, about the centre of mass, is no longer positive definite).
//!
//! A heavier ball (density 1e5: 419 kg) with the same blade bent 5 % and
//! 10 % runs 10 s: before, its chord Newton stalled at the residual's
//! round-off floor (corrections of 5e-13 to 3e-12 of the velocity scale,
//! above the 64 x 16 eps it accepted) and returned `NoConvergence` after
//! 35 and 64 steps.
mod support;

use flexhub_rapier::flex_body::{storage_drift_bound, FlexBodyWarning, MotionScales};
use flexhub_rapier::FlexBodyError;
use support::bent_blade_on_ball as bent;

#[test]
fn a_light_free_host_steps_then_reports_the_models_range() {
    let (mut world, mut beams, body) = bent(0.05, 10.0);
    // The momenta at release (the bent blade at rest: zero).
    let (p0, l0) = beams.momentum(body, &world.bodies).unwrap();
    assert!(p0.norm() == 0.0 && l0.norm() == 0.0, "{p0} {l0}");
    beams.step_world(&mut world).expect("the first step converges");
    let rb = &world.bodies[body];
    let rate = f64::from(rb.angvel().length());
    let tip = beams.iter().next().unwrap().1.beam().tip_deflection()[1];
    // Conserved: zero stays zero to the f32 storage of the ball's state,
    // on the scale of the momenta the step exchanged (the ball's and the
    // blade's, which cancel).
    let (p, l) = beams.momentum(body, &world.bodies).unwrap();
    let bound =
        storage_drift_bound(1, world.integration_parameters.num_solver_iterations, &MotionScales::of(rb));
    println!(
        "0.04 kg ball, 5 % bend: after one step |omega| = {rate:.3} rad/s, tip {tip:.3} m, |P| = {:.2e} \
         (bound {:.2e}), |L| = {:.2e} (bound {:.2e})",
        p.norm(),
        bound.linear,
        l.norm(),
        bound.angular
    );
    assert!(p.norm() <= bound.linear && l.norm() <= bound.angular);
    // The ball swivels (a few rad/s) and the blade leaves the range in its frame.
    assert!(rate > 1.0 && tip / 10.0 > 0.1, "rate {rate}, tip {tip}");
    assert!(
        beams.warnings().iter().any(|w| matches!(w, FlexBodyWarning::LargeDeflection { .. })),
        "{:?}",
        beams.warnings()
    );
    // Within a few steps the model's inertia stops being physical: refused.
    let mut end = Ok(());
    for _ in 0..20 {
        end = beams.step_world(&mut world);
        if end.is_err() {
            break;
        }
    }
    println!("then: {end:?}");
    assert!(matches!(end, Err(FlexBodyError::InertiaNotPhysical { body: b, .. }) if b == body), "{end:?}");
}

#[test]
fn a_heavy_free_host_with_a_bent_blade_runs_ten_seconds() {
    for ratio in [0.05, 0.1] {
        let (mut world, mut beams, body) = bent(ratio, 1e5);
        let (_, l0) = beams.momentum(body, &world.bodies).unwrap();
        let mut scales = MotionScales::of(&world.bodies[body]);
        let (mut dl, mut lmax) = (0.0_f64, 0.0_f64);
        for _ in 0..600 {
            beams.step_world(&mut world).unwrap();
            scales = scales.max(MotionScales::of(&world.bodies[body]));
            let (_, l) = beams.momentum(body, &world.bodies).unwrap();
            dl = dl.max((l - l0).norm());
            lmax = lmax.max(l.norm());
        }
        let bound = storage_drift_bound(600, world.integration_parameters.num_solver_iterations, &scales);
        println!(
            "419 kg ball, {ratio} bend, 10 s: max |L - L0| = {dl:.2e} kg m^2/s (bound {:.2e})",
            bound.angular
        );
        assert!(dl <= bound.angular, "{dl:e} > {:e}", bound.angular);
    }
}
