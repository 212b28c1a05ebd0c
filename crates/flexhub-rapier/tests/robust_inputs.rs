//! Invariant: no public entry point of flexhub-rapier panics or yields NaN
//! on adversarial numbers (NaN, +-inf, +-0, subnormals, +-1e300): the
//! hook's step. Each call returns a typed error or finite results. Seeded
//! proptest, bounded case counts. (The hooked spin-up experiment's absurd
//! runs are refused in comparisons' `tests/robust_inputs.rs`.)

use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;
use flexhub_test_support::{config, mixed};
use proptest::prelude::*;

proptest! {
    #![proptest_config(config(64, 101))]

    #[test]
    fn hook_steps_are_typed_or_finite(
        dt in mixed(1e-4..0.05), g in (mixed(-10.0..10.0), mixed(-10.0..10.0), mixed(-10.0..10.0)),
        spin in mixed(-5.0..5.0),
    ) {
        let mut world = PhysicsWorld::new();
        let hub = world.insert_body(
            RigidBodyBuilder::dynamic()
                .angvel(Vector::new(0.0, 0.0, spin as f32))
                .can_sleep(false),
        );
        world.insert_collider(ColliderBuilder::ball(0.5).density(100.0), Some(hub));
        let mut beams = FlexBodySet::new();
        let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(2).build().unwrap();
        // A non-finite host spin is refused at attach time already.
        let h = match beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders) {
            Ok(h) => h,
            Err(e) => {
                prop_assert!(!(spin as f32).is_finite() && format!("{e:?}").contains("InvalidParameter"), "{:?}", e);
                return Ok(());
            }
        };
        let gravity = Vector::new(g.0 as f32, g.1 as f32, g.2 as f32);
        match beams.step(dt, gravity, &mut world.bodies) {
            Ok(()) => {
                let b = beams.get(h).unwrap().beam();
                prop_assert!(b.tip_deflection().iter().all(|x| x.is_finite()));
                let w = world.bodies[hub].angvel();
                prop_assert!(w.x.is_finite() && w.y.is_finite() && w.z.is_finite());
            }
            Err(e) => prop_assert!(format!("{e:?}").contains("InvalidParameter") || format!("{e:?}").contains("Beam"), "{:?}", e),
        }
    }
}
