//! A free host tumbling about no principal axis with one boom (issue 14,
//! U5's H2): a 1 m box of 6.25 kg, no joint (the coupling chooses
//! `Free`), no gravity, no damping, carrying one 3 m boom (`rhoA` 1, tip
//! mass 0.5 kg, `hub_radius` 0.5, identity frame), tumbling at
//! `(-2.88, -0.63, 1.74)` rad/s for 30 s.
//!
//! The energy of host plus beam must stay within rapier's own energy error
//! on the scene's rigid twin (the box and the undeformed boom as rigid
//! colliders, rapier alone, gyroscopic forces on) at the same `dt`,
//! measured here: the hook must not make the host's energy worse than
//! rapier makes a rigid body's. And it must converge at the scheme's
//! order: the free step is a symmetric second-order scheme, so its
//! energy's excursion at `dt = 1/120` is at most a third of that at
//! `1/60` (order 1.6, as `hook_free_body.rs` requires of its beam).
//! Before the fix (the origin's velocity change taken in the midpoint's
//! base components, theory page F3) the energy rose to 1.78 E0 (`EI`
//! 200) and 8.9 E0 (`EI` 2000) at `dt = 1/60`.
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{storage_drift_bound, FlexBodySet, HostCoupling, MotionScales};
use flexhub_rapier::rapier::prelude::*;

const SECONDS: f64 = 30.0;

fn tumble() -> Vector {
    Vector::new(-2.88, -0.63, 1.74)
}

fn world(hz: f64) -> PhysicsWorld {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = (1.0 / hz) as Real;
    world
}

/// The box, tumbling (the caller adds any further colliders).
fn host(world: &mut PhysicsWorld) -> RigidBodyHandle {
    let body = world.insert_body(RigidBodyBuilder::dynamic().angvel(tumble()).can_sleep(false));
    world.insert_collider(ColliderBuilder::cuboid(0.5, 0.5, 0.5).density(6.25), Some(body));
    body
}

/// Largest `|E/E0 - 1|` of host plus boom over the run at `hz`, and the
/// largest `|dL|/|L|` against its storage bound.
fn flexible(ei: f64, hz: f64) -> (f64, f64, f64) {
    let mut world = world(hz);
    let body = host(&mut world);
    let mut set = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(3.0, 1.0, ei).hub_radius(0.5).tip_mass(0.5).build().unwrap();
    set.insert(beam, body, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    let steps = (SECONDS * hz).round() as u64;
    set.step_world(&mut world).unwrap();
    assert_eq!(set.host_coupling(body), Some(HostCoupling::Auto));
    let e0 = set.energy(body, &world.bodies).unwrap();
    let (_, l0) = set.momentum(body, &world.bodies).unwrap();
    let (mut excursion, mut dl) = (0.0_f64, 0.0_f64);
    let mut scales = MotionScales::of(&world.bodies[body]);
    for _ in 1..steps {
        set.step_world(&mut world).unwrap();
        let e = set.energy(body, &world.bodies).unwrap();
        excursion = excursion.max((e / e0 - 1.0).abs());
        let (_, l) = set.momentum(body, &world.bodies).unwrap();
        dl = dl.max((l - l0).norm() / l0.norm());
        scales = scales.max(MotionScales::of(&world.bodies[body]));
    }
    let substeps = world.integration_parameters.num_solver_iterations;
    let bound = storage_drift_bound(steps, substeps, &scales).angular / l0.norm();
    (excursion, dl, bound)
}

/// rapier alone on the rigid twin: largest `|E/E0 - 1|` at `hz`.
fn rigid_twin(hz: f64) -> f64 {
    let mut world = world(hz);
    let body = host(&mut world);
    // The boom: 3 kg from x = 0.5 to 3.5 m (a thin rod), the tip mass at 3.5 m.
    let rod = ColliderBuilder::cuboid(1.5, 0.01, 0.01).translation(Vector::new(2.0, 0.0, 0.0)).mass(3.0);
    world.insert_collider(rod, Some(body));
    let tip = ColliderBuilder::ball(0.001).translation(Vector::new(3.5, 0.0, 0.0)).mass(0.5);
    world.insert_collider(tip, Some(body));
    let e0 = f64::from(world.bodies[body].kinetic_energy());
    let mut excursion = 0.0_f64;
    for _ in 0..(SECONDS * hz).round() as usize {
        world.step();
        excursion = excursion.max((f64::from(world.bodies[body].kinetic_energy()) / e0 - 1.0).abs());
    }
    excursion
}

#[test]
fn a_tumbling_host_with_one_boom_keeps_its_energy() {
    let rigid = rigid_twin(60.0);
    println!("rigid twin, rapier alone, 60 Hz: max |E/E0 - 1| = {rigid:.2e}");
    for ei in [200.0, 2000.0] {
        let (coarse, dl, bound) = flexible(ei, 60.0);
        let (fine, ..) = flexible(ei, 120.0);
        println!(
            "EI {ei}: max |E/E0 - 1| = {coarse:.2e} (60 Hz), {fine:.2e} (120 Hz), ratio {:.2}; \
             |dL|/|L| = {dl:.1e} (bound {bound:.1e})",
            coarse / fine
        );
        assert!(
            coarse <= rigid,
            "EI {ei}: energy excursion {coarse:.3e} above rapier's rigid twin's {rigid:.3e}"
        );
        assert!(coarse / fine >= 3.0, "EI {ei}: excursion {coarse:.3e} -> {fine:.3e}: not second order");
        assert!(dl <= bound, "EI {ei}: |dL|/|L| {dl:.3e} above the storage bound {bound:.3e}");
    }
}
