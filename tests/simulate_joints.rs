//! Invariants: a light link on a grounded chain (the light elbow arm, the
//! double pendulum with a beam on its second link) runs bounded and
//! converges in `dt` (issue 14, H13), with the midpoint rule and with the
//! game integrator (flexhub-rapier's theory page, G6-G7); a deflection warning on a beam whose host is jointed to
//! another dynamic body names that chain (U4, issue 14, H2); a
//! `[[joint]]`'s `contacts` key reaches rapier (U4, M6). A rigid double pendulum whose links meet at the elbow
//! (`tests/scenes/double_pendulum.toml`, gravity on, nothing dissipates):
//! * with `contacts = false` its energy error is rapier's joint error,
//!   first order in `dt` (measured 1.60, 0.815, 0.412 J over 2 s at 5,
//!   2.5, 1.25 ms): the ratio between two steps a factor 2 apart is 2 to
//!   within the next order's share (checked within 2 +- 0.25);
//! * with the contacts on (rapier's default) the links grind at the elbow
//!   and the loss does not shrink with `dt` (measured 40.0, 43.0, 35.9 J):
//!   at 1.25 ms it is still above half of what it is at 5 ms, and it is
//!   more than ten times the first-order joint error at 5 ms.

mod chain_support;

use chain_support::{converges, rows_of, CHAIN_DTS, CHAIN_REFERENCE_DT};
use flexhub_scene::Simulation;

const SCENE: &str = include_str!("scenes/double_pendulum.toml");

/// The largest energy loss over the run at `dt`, with the joints' contacts on or off.
fn loss(contacts: bool, dt: f64) -> f64 {
    let text = SCENE.replace("contacts = false", &format!("contacts = {contacts}"));
    let mut sim = Simulation::from_toml_str(&text, std::path::Path::new(".")).expect("loads");
    sim.set_dt(dt).expect("dt");
    let mut e0 = None;
    let mut worst = 0.0_f64;
    sim.run(sim.t_end, |r| {
        let e = *e0.get_or_insert(r.energy);
        worst = worst.max(e - r.energy);
        Ok(())
    })
    .expect("runs");
    worst
}

#[test]
fn jointed_links_that_meet_stop_grinding_with_contacts_off() {
    let off: Vec<f64> = [0.005, 0.0025, 0.00125].iter().map(|&dt| loss(false, dt)).collect();
    let on: Vec<f64> = [0.005, 0.00125].iter().map(|&dt| loss(true, dt)).collect();
    println!("energy loss over 2 s, contacts off: {off:?} J; on: {on:?} J");
    for k in 0..2 {
        let ratio = off[k] / off[k + 1];
        assert!((ratio - 2.0).abs() <= 0.25, "contacts off: first order expected, ratio {ratio} ({off:?})");
    }
    assert!(on[1] > 0.5 * on[0], "contacts on: the loss shrinks with dt ({on:?})");
    assert!(on[0] > 10.0 * off[0], "contacts on: no grinding ({on:?} against {off:?})");
}

/// The warnings of `scene` run to its end.
fn warnings(scene: &str) -> Vec<String> {
    let mut sim = Simulation::from_toml_str(scene, std::path::Path::new(".")).expect("loads");
    let mut out = Vec::new();
    sim.run(sim.t_end, |r| {
        out.extend(r.warnings.iter().cloned());
        Ok(())
    })
    .expect("runs");
    out
}

#[test]
fn a_deflection_warning_on_a_chain_host_names_the_chain() {
    // U4 (issue 14, H2): a beam on a link jointed to another link grew
    // until the deflection warning, which named only the deflection. A
    // soft beam that droops past 0.1 of its length under gravity on the
    // second link: the warning names the chain and where to read about it
    let chain = include_str!("scenes/soft_link_chain.toml");
    let said = warnings(chain);
    assert!(!said.is_empty(), "the droop passes 0.1");
    let note = "(its host `link2` is jointed to the dynamic body `link1`: on a host jointed into a chain";
    assert!(
        said.iter().all(|w| w.starts_with("flex: tip deflection / length") && w.contains(note)),
        "{said:?}"
    );
    assert!(said.iter().all(|w| !w.contains(',')), "one CSV field: {said:?}");
    // the same link pinned to the ground: the deflection alone
    let pinned = chain.replacen(
        "body1 = \"link1\"\nbody2 = \"link2\"\nanchor1 = [0.5, 0.0, 0.0]",
        "body1 = \"ground\"\nbody2 = \"link2\"\nanchor1 = [1.0, 0.0, 0.0]",
        1,
    );
    assert_ne!(pinned, chain);
    let said = warnings(&pinned);
    assert!(!said.is_empty() && said.iter().all(|w| !w.contains("chain")), "{said:?}");
}

/// `scene` with its beams stepped by the game integrator (generalized-alpha,
/// flexhub-rapier's theory page G6-G7) instead of the midpoint rule.
fn with_game(scene: &str) -> String {
    assert_eq!(scene.matches("[beam.properties]").count(), 1, "one beam");
    scene.replace("[beam.properties]", "integrator = \"game\"\n[beam.properties]")
}

/// For the chain `scene` (bodies: ground, upper link, host link) with a
/// beam of `length`, [`chain_support::converges`] with the midpoint rule
/// and with the game integrator. The reference is the midpoint rule's for
/// both: the game integrator's runs converge to the same motion (the
/// first-order error is rapier's joint error, which both share). Returns
/// the midpoint's runs and the game's.
fn chain_converges(scene: &str, length: f64) -> [Vec<Vec<flexhub_scene::Row>>; 2] {
    let reference = rows_of(scene, CHAIN_REFERENCE_DT);
    let game = with_game(scene);
    [("midpoint", scene), ("game", game.as_str())]
        .map(|(name, text)| converges(name, text, &reference, length, 2))
}

#[test]
fn a_light_elbow_on_a_dynamic_upper_arm_is_bounded_and_converges_in_dt() {
    // U4 (issue 14, H2): a light elbow (0.04 kg m^2 about its joint
    // against its forearm beam's 1.6) on the dynamic upper arm was refused
    // within a few steps at any dt (its coupled rate ran past 2 / dt at
    // 0.012 s): the spin balance took the host's inertia about the elbow
    // as if the upper arm were fixed (1.63 kg m^2 with the beam, its
    // articulated inertia 0.91). The exchange's moment about the axis now
    // moves the whole composite (H13): 4 s at 5 to 0.5 ms
    chain_converges(include_str!("scenes/light_elbow_arm.toml"), 1.2);
}

#[test]
fn a_beam_on_the_light_link_of_a_double_pendulum_keeps_its_energy_to_rapiers_joint_error() {
    // U4's double pendulum with a 1 m, 1 kg beam on its 3 kg second link
    // left the model within five steps at 5 ms (tip 1.84 L at 0.025 s).
    // Nothing dissipates but the beam's 2 % modal damping; the energy
    // error is rapier's joint error, first order in dt: at the run's end
    // it is at most the rigid double pendulum's (double_pendulum.toml, no
    // beam) at the same step, and falls with it
    let [midpoint, game] = chain_converges(include_str!("scenes/pendulum_chain_beam.toml"), 1.0);
    let rigid: Vec<f64> = CHAIN_DTS
        .iter()
        .map(|&dt| {
            let rigid = rows_of(SCENE, dt);
            rigid[0].energy - rigid[rigid.len() - 1].energy
        })
        .collect();
    for (name, runs) in [("midpoint", midpoint), ("game", game)] {
        let mut losses = Vec::new();
        for ((&dt, rows), &rigid) in CHAIN_DTS.iter().zip(&runs).zip(&rigid) {
            let hooked = rows[0].energy - rows[rows.len() - 1].energy;
            println!(
                "{name}, dt = {dt}: energy lost over 4 s {hooked:.4} J, the rigid pendulum's {rigid:.4} J"
            );
            assert!(
                hooked.abs() <= rigid,
                "{name}, dt = {dt}: {hooked} J lost against rapier's own {rigid} J"
            );
            losses.push(hooked);
        }
        for k in 0..CHAIN_DTS.len() - 1 {
            let r = CHAIN_DTS[k] / CHAIN_DTS[k + 1];
            let fall = losses[k] / losses[k + 1];
            assert!(
                fall >= 0.8 * r,
                "{name}: the loss falls {fall:.2}x over a step {r}x shorter ({losses:?})"
            );
        }
    }
}
