//! Invariant (issue 17 item 3, the hook): a beam built from a section
//! table (`flexhub_beam::SectionBuilder`, the tapered robot-arm link of
//! `models/tapered_link.toml`) attaches to rapier bodies like a uniform one.
//! - On a prescribed kinematic hub it steps exactly as the same beam
//!   stepped standalone with the same base motion: the hook calls the
//!   beam's own step with the world's `f32` step read back in `f64`, so
//!   the two agree to round-off (asserted: 1e-12 of the largest
//!   coordinate over the run; measured: bit for bit).
//! - On a free host (no joint, no gravity) the host plus the link conserve
//!   their total linear and angular momentum within rapier's f32 storage
//!   rounding ([`storage_drift_bound`]), as uniform beams do
//!   (`hook_free_body.rs`). Measured over 10 s at 1/240 s: |dP| 1.0e-5 of
//!   5.8 kg m/s (bound 9.8e-5), |dL| 4.9e-5 of 20 kg m^2/s (bound 1.9e-2:
//!   the bound's position term is loose).

use ::nalgebra::DVector;
use flexhub_beam::{BaseMotion, FlexBeam, Model, SectionBuilder, SpinProfile};
use flexhub_exact::SectionBeam;
use flexhub_rapier::flex_body::{frame_about, storage_drift_bound, FlexBodySet, HostCoupling, MotionScales};
use flexhub_rapier::rapier::prelude::*;

fn link_beam() -> FlexBeam {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/tapered_link.toml");
    let link = SectionBeam::from_file(std::path::Path::new(path)).expect("models/tapered_link.toml");
    SectionBuilder::new(&link).modes(4).model(Model::Stiffened).build().expect("the link's beam")
}

#[test]
fn a_section_beam_on_a_prescribed_hub_steps_as_it_does_standalone() {
    // The arm's shoulder spun up to 6 rad/s in 0.5 s, 1 s at 1/240 s.
    let profile = SpinProfile::KaneSpinUp { omega_s: 6.0, t_s: 0.5 };
    let h = 1.0 / 240.0;
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = h as Real;
    let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut beams = FlexBodySet::new();
    let handle = beams.insert(link_beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    let motion = profile.clone();
    beams.prescribe(handle, &world.bodies, move |t| motion.motion(t)).unwrap();
    let mut alone = link_beam();
    // The hook steps by the world's f32 step, read back in f64.
    let step = f64::from(world.integration_parameters.dt);
    let (mut gap, mut peak) = (0.0_f64, 0.0_f64);
    for k in 0..240 {
        let theta = profile.angle((k + 1) as f64 * h);
        world.bodies[hub]
            .set_next_kinematic_position(Pose::from_rotation(Rotation::from_rotation_z(theta as f32)));
        beams.step_world(&mut world).unwrap();
        alone.step_with(step, |t| profile.motion(t)).unwrap();
        let (hooked, own) = (&beams[handle].beam().state().q, &alone.state().q);
        gap = gap.max((hooked - own).amax());
        peak = peak.max(own.amax());
    }
    println!("tapered link, hooked vs standalone: max |dq| = {gap:.2e} of max |q| = {peak:.3e}");
    assert!(peak > 1e-5, "the spin-up must bend the link: {peak:e}");
    assert!(gap <= 1e-12 * peak, "hooked vs standalone {gap:e} (max |q| {peak:e})");
}

#[test]
fn a_section_beam_on_a_free_host_conserves_momentum() {
    // 10 s at 1/240 s: the link's lowest frequency (161 rad/s on this
    // host) refuses 1/60 s with `StepTooLong`.
    let steps = 2400;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = (1.0 / 240.0) as Real;
    let body = world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false));
    world.insert_collider(ColliderBuilder::cuboid(0.15, 0.15, 0.1).density(2700.0), Some(body));
    let mut link = link_beam();
    let n = link.modes();
    let mut q = DVector::zeros(2 * n);
    q[0] = 0.02 / link.matrices().tip[0];
    q[n] = -0.01 / link.matrices().tip[0];
    link.set_state(0.0, q, DVector::zeros(2 * n), &BaseMotion::default()).unwrap();
    let frame =
        frame_about(Vector::new(0.2, 0.1, 1.0), Vector::new(0.15, 0.0, 0.0), Vector::new(1.0, 0.0, 0.0))
            .unwrap();
    let mut beams = FlexBodySet::new();
    beams.insert(link, body, frame, &mut world.bodies, &world.colliders).unwrap();
    beams.set_host_coupling(body, HostCoupling::Free).unwrap();
    world.bodies[body].set_angvel(Vector::new(0.3, -0.5, 2.0), true);
    world.bodies[body].set_linvel(Vector::new(0.1, 0.05, -0.02), true);
    beams.step_world(&mut world).unwrap();
    let (p0, l0) = beams.momentum(body, &world.bodies).unwrap();
    let mut scales = MotionScales::of(&world.bodies[body]);
    let (mut dp, mut dl) = (0.0_f64, 0.0_f64);
    for _ in 1..steps {
        beams.step_world(&mut world).unwrap();
        let (p, l) = beams.momentum(body, &world.bodies).unwrap();
        dp = dp.max((p - p0).norm());
        dl = dl.max((l - l0).norm());
        scales = scales.max(MotionScales::of(&world.bodies[body]));
    }
    let substeps = world.integration_parameters.num_solver_iterations;
    let bound = storage_drift_bound(steps as u64, substeps, &scales);
    println!(
        "tapered link on a free box, 10 s: |dP| = {dp:.2e} (bound {:.1e}) of {:.3e}, |dL| = {dl:.2e} (bound {:.1e}) of {:.3e}",
        bound.linear,
        p0.norm(),
        bound.angular,
        l0.norm()
    );
    assert!(dp <= bound.linear && dl <= bound.angular, "momentum drift beyond the f32 storage bound");
}
