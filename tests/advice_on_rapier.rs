//! The advisor's answer on a rapier body (found by a new user: the game
//! scene's advice carried the scene's generalized-alpha integrator and a
//! tight tip tolerance picked SecondOrder; the hook refuses both on a
//! dynamic host). What `Advice::builder` documents, checked: on a kinematic
//! host the hook takes any advice as it is; on a dynamic (two-way coupled)
//! host it takes Linear and Stiffened (`[accuracy] models = ["linear",
//! "stiffened"]`), with either integrator, jointed (since session 17) or
//! free.

use flexhub_advisor::{advise, AdviceScene};
use flexhub_rapier::rapier::prelude::*;
use flexhub_rapier::{FlexBodyError, FlexBodySet};

const GAME: &str = include_str!("../models/advise_game.toml");

fn advised(text: &str) -> flexhub_beam::FlexBeam {
    let scene = AdviceScene::from_toml_str(text).expect("scene");
    let request = scene.request(None, None).expect("request");
    let advice = advise(&scene, &request).expect("advice");
    advice.build_beam().expect("builds").expect("a flexible choice")
}

/// A Y-up hub of the README's kind on a free revolute joint about y; a
/// dynamic host (`kinematic` false) or a velocity-based kinematic one. No
/// gravity: the game scene has none (`[motion] gravity = 0`; its beam,
/// omega_1 = 1.2 rad/s, would droop past its length under 1 g). Returns the insertion's and 120 steps'
/// result.
fn run_on_hub(beam: flexhub_beam::FlexBeam, kinematic: bool) -> Result<(), FlexBodyError> {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let hub = if kinematic {
        RigidBodyBuilder::kinematic_velocity_based().angvel(Vector::new(0.0, 1.0, 0.0))
    } else {
        RigidBodyBuilder::dynamic().angvel(Vector::new(0.0, 1.0, 0.0)).gyroscopic_forces_enabled(false)
    };
    let hub = world.insert_body(hub);
    world.insert_collider(ColliderBuilder::ball(0.5).density(2000.0), Some(hub));
    if !kinematic {
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Y));
    }
    let frame = flexhub_rapier::flex_body::frame_about(Vector::Y, Vector::X, Vector::ZERO)?;
    let mut bodies = FlexBodySet::new();
    bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?;
    for _ in 0..120 {
        bodies.step_world(&mut world)?;
    }
    Ok(())
}

#[test]
fn the_game_scenes_advice_runs_on_a_kinematic_hub_and_on_a_jointed_dynamic_one() {
    // As shipped (generalized-alpha host): fine on a kinematic hub and,
    // since session 17, on a jointed dynamic one (refused at its first
    // step before: the spin-axis balance takes generalized-alpha trials,
    // flexhub-rapier theory G6-G7).
    run_on_hub(advised(GAME), true).expect("a kinematic hub takes the advice as it is");
    run_on_hub(advised(GAME), false).expect("a jointed dynamic hub takes the advice as it is");
    // With the scene written for the midpoint rule its advice runs there too.
    let dynamic = GAME
        .replace("integrator = \"generalized-alpha\"", "integrator = \"implicit-midpoint\"")
        .replace("rho_inf = 0.6", "")
        .replace("[accuracy]", "[accuracy]\nmodels = [\"rigid\", \"linear\", \"stiffened\"]");
    run_on_hub(advised(&dynamic), false).expect("a dynamic hub takes the restricted advice");
}

/// The game scene's advice as it is (generalized-alpha, the model it
/// picks) on a free dynamic body (no joint: the free step, whose balance
/// takes the game integrator; theory page of flexhub-rapier, G1-G5): 120
/// steps run. Before session 16 it was refused at insertion.
#[test]
fn the_game_scenes_advice_runs_as_it_is_on_a_free_dynamic_body() {
    let beam = advised(GAME);
    assert_eq!(beam.integrator(), flexhub_beam::Integrator::game(), "the scene's integrator");
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let body =
        world.insert_body(RigidBodyBuilder::dynamic().angvel(Vector::new(0.0, 1.0, 0.0)).can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.5).density(2000.0), Some(body));
    let frame = flexhub_rapier::flex_body::frame_about(Vector::Y, Vector::X, Vector::ZERO).unwrap();
    let mut bodies = FlexBodySet::new();
    let handle = bodies.insert(beam, body, frame, &mut world.bodies, &world.colliders).unwrap();
    for _ in 0..120 {
        bodies.step_world(&mut world).unwrap();
    }
    assert!(bodies[handle].beam().state().time > 1.9, "stepped");
}
