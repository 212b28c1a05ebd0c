//! `flexhub advise` climbs the model ladder rigid < Linear < Stiffened <
//! SecondOrder (< reference): on the Kane spin-up a tip tolerance below
//! Stiffened's model-error floor (its dropped second-order terms, about
//! 9e-5 of the length there) gets SecondOrder, a looser one does not, and
//! the reference is always reported as the truth, never chosen.

mod cli_support;

use cli_support::flexhub;

#[test]
fn the_kane_tip_climbs_to_second_order_below_the_stiffened_floor() {
    let (code, out, err) =
        flexhub(&["advise", "models/kane.toml", "--quantity", "tip", "--tolerance", "1e-5"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("choice: SecondOrder"), "{out}");
    assert!(out.contains("reference (geometrically exact, the truth, not for real time)"), "{out}");
    assert!(out.contains(", model "), "{out}");
    let (code, out, err) =
        flexhub(&["advise", "models/kane.toml", "--quantity", "tip", "--tolerance", "1e-3"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("choice: Stiffened"), "{out}");
    assert!(out.contains("- second order, static basis: n = "), "{out}");
}
