//! Several beams on one body and beams on several bodies: hosts are
//! independent, so a set holding a free two-blade rotor and a
//! kinematic hub with its own prescribed beam steps each of them exactly
//! as a set (and a world) holding it alone. rapier integrates unjointed
//! bodies one by one, so the runs perform the same floating-point
//! operations: the tip deflections agree to the last bit (tolerance 0).
//! The debug renderer (feature `debug-render`:
//! `cargo test --release -p flexhub-rapier --features debug-render --test hook_multi`)
//! draws `points - 1` segments per beam, end to end, from its clamp.
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{FlexBodyHandle, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

mod support;

const DT: f32 = 1.0 / 60.0;

/// Adds a free rotor (two blades, spinning at 2 rad/s, one blade bent
/// at rest) and/or a kinematic hub at `x = 20 m` carrying a prescribed
/// beam clamped off its axis.
fn build(rotor: bool, kinematic: bool) -> (PhysicsWorld, FlexBodySet, Vec<FlexBodyHandle>) {
    let mut world = support::world(DT);
    let mut beams = FlexBodySet::new();
    let mut handles = Vec::new();
    if rotor {
        let hub = support::locked_hub(&mut world, 2.0);
        world.insert_collider(ColliderBuilder::ball(0.5).density(500.0), Some(hub));
        for (angle, tip) in [(0.0_f32, 0.3_f32), (std::f32::consts::PI, 0.0)] {
            let b = support::kane_beam(4, f64::from(tip), 0.0, 2.0);
            let frame = Pose::from_rotation(Rotation::from_rotation_z(angle));
            handles.push(beams.insert(b, hub, frame, &mut world.bodies, &world.colliders).unwrap());
        }
    }
    if kinematic {
        let hub = world.insert_body(
            RigidBodyBuilder::kinematic_velocity_based()
                .translation(Vector::new(20.0, 0.0, 0.0))
                .angvel(Vector::new(0.0, 0.0, 1.5)),
        );
        // Clamped 1 m off the spin axis: the clamp's centripetal acceleration
        // loads the beam sideways (a beam on the axis only stretches).
        let b = FlexBeamBuilder::new(5.0, 1.0, 2000.0).modes(3).build().unwrap();
        let frame = Pose::from_translation(Vector::new(0.0, 1.0, 0.0));
        handles.push(beams.insert(b, hub, frame, &mut world.bodies, &world.colliders).unwrap());
    }
    (world, beams, handles)
}

fn tips(beams: &FlexBodySet, handles: &[FlexBodyHandle]) -> Vec<[f64; 3]> {
    handles.iter().map(|&h| beams[h].beam().tip_deflection()).collect()
}

#[test]
fn hosts_in_one_set_step_as_they_would_alone() {
    let (mut both, mut set, handles) = build(true, true);
    let (mut rotor, mut rotor_set, rotor_handles) = build(true, false);
    let (mut kin, mut kin_set, kin_handles) = build(false, true);
    assert_eq!(set.len(), 3);
    for _ in 0..120 {
        set.step_world(&mut both).unwrap();
        rotor_set.step_world(&mut rotor).unwrap();
        kin_set.step_world(&mut kin).unwrap();
    }
    let together = tips(&set, &handles);
    let alone: Vec<[f64; 3]> =
        tips(&rotor_set, &rotor_handles).into_iter().chain(tips(&kin_set, &kin_handles)).collect();
    println!("tips together {together:?}");
    assert_eq!(together, alone);
    // The bent blade has moved, and the kinematic beam deflects under its spin.
    assert!(together.iter().all(|t| t[1] != 0.0 && t.iter().all(|x| x.is_finite())));
}

#[cfg(feature = "debug-render")]
#[test]
fn debug_renderer_draws_every_beam_end_to_end() {
    use flexhub_rapier::flex_body::BEAM_DEBUG_COLOR;
    struct Recorder(Vec<(Vector, Vector, DebugColor)>);
    impl DebugRenderBackend for Recorder {
        fn draw_line(&mut self, _: DebugRenderObject, a: Vector, b: Vector, color: DebugColor) {
            self.0.push((a, b, color));
        }
    }
    let (mut world, mut set, handles) = build(true, true);
    for _ in 0..30 {
        set.step_world(&mut world).unwrap();
    }
    let points = 9;
    let mut rec = Recorder(Vec::new());
    set.debug_render(&world.bodies, &mut rec, points);
    assert_eq!(rec.0.len(), handles.len() * (points - 1));
    for (k, &h) in handles.iter().enumerate() {
        let line = set[h].centreline(&world.bodies, points).unwrap();
        let segs = &rec.0[k * (points - 1)..(k + 1) * (points - 1)];
        for (i, (a, b, color)) in segs.iter().enumerate() {
            assert_eq!((*a, *b), (line[i], line[i + 1]));
            assert_eq!(*color, BEAM_DEBUG_COLOR);
        }
    }
}
