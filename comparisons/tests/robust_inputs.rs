//! Invariant: the spin-up run through the plugin (`hook_spinup`) refuses
//! an absurdly long run (a `dt` of 1e-300, a `t_end` of 1e300) at once,
//! with a typed error naming the parameter, instead of running for ever or
//! overflowing its row count (the shared cap `SPINUP_MAX_STEPS`).

use flexhub_beam::{Model, Scene};
use flexhub_comparisons::families::hooked::experiments::hook_spinup;
use flexhub_rapier::flex_body::FlexBodyError;
use flexhub_test_support::within;

#[test]
fn absurdly_long_hook_spinups_are_refused_not_run() {
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../models/kane.toml")).unwrap();
    for (dt, t_end, name) in [(1e-300, 0.02, "dt"), (1e-3, 1e300, "t_end")] {
        let r = within(30, move || hook_spinup(&scene, Model::Stiffened, dt, t_end, 2).map(|r| r.len()));
        match r {
            Some(Err(FlexBodyError::InvalidParameter(p))) => assert_eq!(p.name, name),
            other => panic!("dt {dt} t_end {t_end}: {other:?}"),
        }
    }
}
