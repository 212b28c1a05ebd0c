//! Invariant: on every validation scene (spin rates across eta 0..100, hub
//! radii, tip masses, game and report steps, both integrators, tolerances
//! 1e-1..1e-5, frequency and tip quantities) the model the advisor picks
//! *measurably* meets the tolerance (eigen-analysis and simulated free
//! vibration against flexhub-exact), its predicted error is within a
//! factor 2 of the measured one -- or larger, and then the advice says it
//! is an upper estimate (a model more accurate than needed) -- and it costs
//! no less than the cheapest configuration a brute-force search finds.

use flexhub_advisor::{validation_set, ValidationRow};
use std::sync::OnceLock;

fn rows() -> &'static [ValidationRow] {
    static ROWS: OnceLock<Vec<ValidationRow>> = OnceLock::new();
    ROWS.get_or_init(|| validation_set().expect("every validation scene has an answer"))
}

/// The measured error is the model's own: the exact solver's accuracy
/// (1e-10, flexhub-exact README) is the only slack.
const EXACT_ACCURACY: f64 = 1e-10;

#[test]
fn at_least_30_varied_scenes() {
    let r = rows();
    assert!(r.len() >= 30, "{} scenes", r.len());
    let eta_max = r.iter().map(|r| r.eta_max).fold(0.0, f64::max);
    let tol_min = r.iter().map(|r| r.tolerance).fold(1.0, f64::min);
    let tol_max = r.iter().map(|r| r.tolerance).fold(0.0, f64::max);
    assert!(eta_max >= 100.0 && tol_min <= 1e-5 && tol_max >= 1e-1);
    assert!(r.iter().any(|r| r.dt == 1.0 / 60.0) && r.iter().any(|r| r.dt <= 1e-3));
    assert!(r.iter().any(|r| r.mu > 0.0) && r.iter().any(|r| r.alpha > 0.0));
}

#[test]
fn chosen_models_meet_the_tolerance_and_predictions_hold() {
    let mut worst: f64 = 1.0;
    println!("{}", ValidationRow::MARKDOWN_HEADER);
    for r in rows() {
        println!("{}", r.markdown_row());
        assert!(
            r.measured_error <= r.tolerance + EXACT_ACCURACY,
            "{}: measured {:e} above tolerance {:e}",
            r.label,
            r.measured_error,
            r.tolerance
        );
        let within = (0.5..=2.0).contains(&r.ratio);
        let says_upper = r.ratio > 1.0 && r.conservative;
        assert!(
            within || says_upper,
            "{}: predicted {:e} vs measured {:e}",
            r.label,
            r.predicted_error,
            r.measured_error
        );
        worst = worst.max(r.ratio_factor());
    }
    println!("worst predicted/measured ratio: {worst:.3}");
}

#[test]
fn chosen_cost_is_never_below_the_brute_force_cheapest() {
    let mut excess: f64 = 1.0;
    for r in rows() {
        assert!(
            r.chosen_cost_ns >= r.cheapest_cost_ns - 1e-9,
            "{}: the brute force missed the chosen model",
            r.label
        );
        if r.cheapest_cost_ns > 0.0 {
            excess = excess.max(r.chosen_cost_ns / r.cheapest_cost_ns);
        }
        if r.chosen_cost_ns > r.cheapest_cost_ns {
            assert!(r.conservative, "{}: costlier than needed without saying so", r.label);
        }
    }
    println!("worst chosen / cheapest cost: {excess:.3}");
}
