//! Invariant: on the validation scenes (the quick subset here, both
//! quantities; the whole set with `--ignored` and in the full report) the
//! model the advisor picks, *simulated* at the host dt, meets the tolerance
//! against an independent reference -- flexhub-exact for frequencies, a
//! converged run of the geometrically exact reference beam for tip scenes,
//! whose own Richardson error estimate is at most 1e-2 of the tolerance --
//! with that estimate added to the simulated error; a search that
//! simulates the candidates in increasing cost finds nothing cheaper than
//! the chosen model that the chosen model's bound would hide (the search is
//! bounded by the chosen cost, so its answer never costs more); frequency
//! predictions are within a factor 2 of the simulated error or flagged as
//! upper estimates; tip scenes stay in the deflection range the chosen
//! model is written for (its dropped terms' share: peak deflection over
//! length cubed for the first-order models, to the fifth for SecondOrder,
//! at most a tenth of the tolerance). The ladder's upper rung is exercised:
//! on a quick scene below Stiffened's floor (the Kane spin-up to 6 rad/s
//! at 2e-5 of the length) SecondOrder is chosen, meets the tolerance
//! against the reference and no simulated Stiffened candidate does.

use flexhub_advisor::validation::tip::REFERENCE_SHARE;
use flexhub_advisor::validation::{validation_scenes, AGREEMENT_FACTOR};
use flexhub_advisor::{validation_set, Choice, Quantity, ValidationRow, ValidationScope};
use flexhub_beam::Model;
use std::sync::OnceLock;

fn quick() -> &'static [ValidationRow] {
    static ROWS: OnceLock<Vec<ValidationRow>> = OnceLock::new();
    ROWS.get_or_init(|| validation_set(ValidationScope::Quick).expect("every validation scene has an answer"))
}

#[test]
fn the_full_set_covers_the_asked_range_and_the_quick_subset_both_quantities() {
    let full = validation_scenes(ValidationScope::Full);
    assert!(full.len() >= 60, "{} scenes", full.len());
    let any = |f: &dyn Fn(&flexhub_advisor::AdviceScene, &flexhub_advisor::AdviceRequest) -> bool| {
        full.iter().any(|(_, s, r)| f(s, r))
    };
    assert!(any(&|s, _| s.motion.gravity > 0.0));
    assert!(any(&|s, _| s.beam.tip_mass > 0.0) && any(&|s, _| s.beam.hub_radius > 0.0));
    assert!(any(&|s, _| s.host.dt == 1.0 / 60.0) && any(&|s, _| s.host.dt == 1.0 / 240.0));
    for q in [Quantity::Frequency, Quantity::TipDeflection] {
        assert!(any(&|_, r| r.quantity == q));
        assert!(quick().iter().filter(|r| r.quantity == q).count() >= 6, "{q:?}");
    }
    assert!(quick().len() >= 12);
}

fn check(rows: &[ValidationRow]) {
    println!("{}", ValidationRow::MARKDOWN_HEADER);
    for r in rows {
        println!("{}", r.markdown_row());
    }
    for r in rows {
        assert!(
            r.adequate(),
            "{}: simulated {:e} + reference {:e} above tolerance {:e}",
            r.label,
            r.measured_error,
            r.reference_error,
            r.tolerance
        );
        assert!(
            r.reference_error <= REFERENCE_SHARE * r.tolerance,
            "{}: reference {:e}",
            r.label,
            r.reference_error
        );
        assert!(
            r.cheapest_cost_ns <= r.chosen_cost_ns * (1.0 + 1e-12) && r.cheapest_error <= r.tolerance,
            "{}: the search bounded by the chosen cost found {} at {}",
            r.label,
            r.cheapest,
            r.cheapest_cost_ns
        );
        match r.quantity {
            Quantity::Frequency => assert!(
                r.ratio_factor() <= AGREEMENT_FACTOR || (r.ratio > 1.0 && r.conservative),
                "{}: predicted {:e} vs simulated {:e}",
                r.label,
                r.predicted_error,
                r.measured_error
            ),
            Quantity::TipDeflection => {
                let order = if r.choice.model() == Some(Model::SecondOrder) { 5 } else { 3 };
                assert!(
                    r.peak_tip_over_l.powi(order) <= 0.1 * r.tolerance,
                    "{}: peak deflection {} of the length is outside the range of {}",
                    r.label,
                    r.peak_tip_over_l,
                    r.choice
                );
            }
        }
    }
}

#[test]
fn chosen_models_meet_the_tolerance_in_simulation() {
    check(quick());
}

#[test]
fn below_the_stiffened_floor_second_order_is_chosen_and_nothing_first_order_is_adequate() {
    let rows: Vec<&ValidationRow> =
        quick().iter().filter(|r| r.choice.model() == Some(Model::SecondOrder)).collect();
    assert!(!rows.is_empty(), "no quick scene climbs to SecondOrder");
    for r in rows {
        assert!(r.adequate() && r.cheapest_chosen(), "{}", r.markdown_row());
        // The search simulates in increasing cost: every first-order
        // candidate cheaper than the choice was simulated before it, and
        // none met the tolerance.
        assert!(
            matches!(r.cheapest, Choice::SecondOrder { .. }),
            "{}: the simulated search found {} adequate",
            r.label,
            r.cheapest
        );
        for c in r.advice.candidates.iter().filter(|c| c.choice.model() == Some(Model::Stiffened)) {
            assert!(c.predicted_error > r.tolerance, "{}: {} predicted adequate", r.label, c.choice);
        }
    }
}

#[test]
#[ignore = "the whole validation set, several minutes on two cores (the full report runs it)"]
fn chosen_models_meet_the_tolerance_in_simulation_on_the_full_set() {
    check(&validation_set(ValidationScope::Full).expect("every validation scene has an answer"));
}
