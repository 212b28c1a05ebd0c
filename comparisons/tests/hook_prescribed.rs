//! Prescribed hub: the spin-up through the plugin (a beam hooked to a
//! position-based kinematic body that follows the Kane spin-up
//! `theta(t)`, `hook_spinup`) reproduces the standalone beam model
//! (`flexhub_beam::spinup`, same `Omega(t)`) to round-off.
//!
//! With a prescribed motion function the hook feeds the beam exactly the
//! `Omega(t)` samples the standalone driver uses, on the same spin-up
//! clock, so both runs perform the same f64 operations: the tolerance is a
//! few ulps of the largest tip deflection, `4 eps_64 max|tip|` per row.
use flexhub_beam::{spinup, Model, Scene};
use flexhub_comparisons::families::hooked::experiments::hook_spinup;

#[test]
fn hooked_spinup_matches_standalone_beam() {
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../models/kane.toml")).unwrap();
    for (model, modes) in [(Model::Stiffened, 4), (Model::Linear, 2)] {
        let t_end = 3.0;
        let reference = spinup(&scene, model, 0.005, t_end, modes).unwrap();
        let hooked = hook_spinup(&scene, model, 0.005, t_end, modes).unwrap();
        assert_eq!(reference.len(), hooked.len());
        let peak = reference.iter().fold(0.0_f64, |m, r| m.max(r.tip_inplane.abs()));
        let tol = 4.0 * f64::EPSILON * peak;
        let mut worst = 0.0_f64;
        for (a, b) in reference.iter().zip(&hooked) {
            assert_eq!(a.t, b.t);
            worst = worst.max((a.tip_inplane - b.tip_inplane).abs()).max((a.tip_axial - b.tip_axial).abs());
        }
        println!("{model:?}: max |hook - standalone| = {worst:.2e} (tol {tol:.2e}, peak tip {peak:.3e} m)");
        assert!(worst <= tol, "{model:?}: {worst:e} > {tol:e}");
    }
}
