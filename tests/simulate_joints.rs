//! Invariants: a deflection warning on a beam whose host is jointed to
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

#[test]
fn a_step_error_on_a_light_chain_host_names_the_chain() {
    // U4 (issue 14, H2): a light elbow jointed to the dynamic upper arm is
    // refused within a few steps as "too long for the coupled step" (its
    // coupled rate grows as 1 / dt: the advice to shorten the step chases
    // itself) or as a step that did not converge; either names the chain
    let mut sim =
        Simulation::from_toml_str(include_str!("scenes/light_elbow_arm.toml"), std::path::Path::new("."))
            .expect("loads");
    let err = sim.run(sim.t_end, |_| Ok(())).expect_err("the light chain is refused").to_string();
    assert!(
        err.contains(
            "(its host `elbow` is jointed to the dynamic body `upper`: on a host jointed into a chain"
        ),
        "{err}"
    );
}
