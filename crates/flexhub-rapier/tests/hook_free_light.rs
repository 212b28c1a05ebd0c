//! A free host much lighter than its beam (issue 14): a 0.04 kg ball
//! (0.1 m, density 10) carrying the Kane blade (10 m, rhoA 1.2, EI 14000,
//! Stiffened, 4 modes), released at rest bent in plane, no gravity.
//!
//! The blade's root moment (about 200 N m at 5 % bend) acts on a host of
//! 1.7e-4 kg m^2: within 1/60 s the ball swivels at about 13 rad/s and the
//! blade, nearly at rest in space, bends in the host's frame from 5 % to
//! 20 % of its length. The chord Newton of the free step (Jacobian from
//! rest) overshot that and ended in `NoConvergence`; with the Jacobian
//! refreshed when the corrections stop contracting the step converges,
//! conserves the momenta, and the model's range is then reported (at a
//! step that resolves the swivel): the `LargeDeflection` warning within
//! 1/60 s, and within half a second `InertiaNotPhysical` (the
//! second-order model's inertia of host plus blade, about the centre of
//! mass, is no longer positive definite).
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

/// At `dt = 1/240`, which resolves the swivel (the first 1/60 s converged:
/// the ball turns -0.175 rad and the tip reaches 2.06 m in its frame at
/// 1/15360 s; -0.128 rad and 1.67 m at 1/240), the first step conserves
/// the momenta, the blade leaves the model's range in the ball's frame
/// within 1/60 s (`LargeDeflection`) and the model's inertia stops being
/// physical within half a second (`InertiaNotPhysical`; measured at
/// 0.22 s). At `dt = 1/60` one step spans the whole swivel (the rate
/// goes from 0 to 13 rad/s): its first step converges and conserves the
/// momenta but turns the ball the wrong way (+0.061 rad; with the
/// origin's velocity change in the midpoint's components, before the
/// theory page's F3 fix, -0.087 rad, and at 1/120 +0.058 rad and
/// `NoConvergence`), and within a few steps the run ends in a typed error.
#[test]
fn a_light_free_host_steps_then_reports_the_models_range() {
    for (dt, resolved) in [(1.0 / 240.0, true), (1.0 / 60.0, false)] {
        let (mut world, mut beams, body) = bent(0.05, 10.0);
        world.integration_parameters.dt = dt;
        // The momenta at release (the bent blade at rest: zero).
        let (p0, l0) = beams.momentum(body, &world.bodies).unwrap();
        assert!(p0.norm() == 0.0 && l0.norm() == 0.0, "{p0} {l0}");
        beams.step_world(&mut world).expect("the first step converges");
        let rb = &world.bodies[body];
        let rate = f64::from(rb.angvel().length());
        // Conserved: zero stays zero to the f32 storage of the ball's state,
        // on the scale of the momenta the step exchanged (the ball's and the
        // blade's, which cancel).
        let (p, l) = beams.momentum(body, &world.bodies).unwrap();
        let bound =
            storage_drift_bound(1, world.integration_parameters.num_solver_iterations, &MotionScales::of(rb));
        println!(
            "0.04 kg ball, 5 % bend, dt {dt:.5}: after one step |omega| = {rate:.3} rad/s, |P| = {:.2e} \
             (bound {:.2e}), |L| = {:.2e} (bound {:.2e})",
            p.norm(),
            bound.linear,
            l.norm(),
            bound.angular
        );
        assert!(p.norm() <= bound.linear && l.norm() <= bound.angular);
        assert!(rate > 1.0, "rate {rate}");
        let mut end = Ok(());
        let (mut steps, mut tip_16) = (1, 0.0);
        while steps < if resolved { 120 } else { 20 } {
            end = beams.step_world(&mut world);
            if end.is_err() {
                break;
            }
            steps += 1;
            if steps == 4 {
                tip_16 = beams.iter().next().unwrap().1.beam().tip_deflection()[1];
            }
        }
        println!("then, after {steps} steps: {end:?}");
        if resolved {
            // Within 1/60 s the blade leaves the range in the ball's frame.
            assert!(tip_16 / 10.0 > 0.1, "tip {tip_16}");
            assert!(
                beams.warnings().iter().any(|w| matches!(w, FlexBodyWarning::LargeDeflection { .. })),
                "{:?}",
                beams.warnings()
            );
            assert!(
                matches!(end, Err(FlexBodyError::InertiaNotPhysical { body: b, .. }) if b == body),
                "{end:?}"
            );
        } else {
            assert!(
                matches!(end, Err(FlexBodyError::InertiaNotPhysical { body: b, .. }
                    | FlexBodyError::NoConvergence { body: b, .. }) if b == body),
                "{end:?}"
            );
        }
    }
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
