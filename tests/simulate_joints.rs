//! Invariant: a `[[joint]]`'s `contacts` key reaches rapier (U4, issue 14,
//! M6). A rigid double pendulum whose links meet at the elbow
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
