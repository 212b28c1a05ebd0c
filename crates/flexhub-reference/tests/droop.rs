//! Invariant: the drooping blade of issue 16 (the Kane beam horizontal
//! under 1 g along the spin axis, released straight and at rest and spun
//! up to Omega_s = 6 rad/s over 20 s) is within 1e-3 of the geometrically
//! exact reference in the second-order modal model where the Stiffened
//! one is not. The tip droops to 2.09 m (slope about 0.3) and the droop
//! couples into the plane of rotation: the reference's in-plane peak is
//! -1.0645 m against the Stiffened -0.574.
//!
//! Measured (`drooping_blade_peaks_measured`, `--ignored`): reference
//! N = 16 and 32 at 1 ms differ by 4.5e-6 (in-plane) and 2.9e-6 (droop)
//! relative; the modal beams at n = 6 and 8 by below 1.3e-5. Against the
//! N = 32 reference at the same step, SecondOrder n = 8: in-plane -4.1e-6,
//! droop +8.3e-7 (with the foreshortening truncated at its quartic, before
//! session 12: -3.61e-3 and +6.94e-4); Stiffened: in-plane -0.460, droop
//! +1.84e-2. Asserted here: both SecondOrder peaks within 1e-3 of N = 16
//! (measured 1.2e-5 and 4.3e-6), the Stiffened droop outside 1e-3; and
//! (`drooping_blade_inplane_within_1e_3_at_three_spin_rates`, ignored) the
//! in-plane peak at 4, 6, 10 rad/s against the extrapolated truth.
//!
//! Measured there (6 min): truth -0.897345581 +- 1.35e-4, -1.064665731 +-
//! 7.7e-5, -1.290556952 +- 1.2e-4 m; SecondOrder n = 8 at 1 ms is 1.47e-4,
//! 1.77e-4, 8.3e-5 off, budgets (with the truth's error and the model's
//! n = 6 and 0.5 ms changes) 4.4e-4, 3.1e-4, 2.0e-4; Stiffened 0.55, 0.46,
//! 0.33.

use flexhub_beam::{peak_tip_inplane, spinup, Model, Scene, SpinUpRow};
use flexhub_reference::ReferenceBeam;

/// The scene: the Kane beam and spin-up under 1 g along the spin axis.
fn drooping() -> Scene {
    Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/drooping_blade.toml")).expect("scene")
}

/// (peak in-plane, peak droop) of a spin-up's rows (largest magnitudes).
fn peaks(rows: &[SpinUpRow]) -> (f64, f64) {
    let droop =
        rows.iter().map(|r| r.tip_outofplane).fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a });
    (peak_tip_inplane(rows), droop)
}

fn reference(elements: usize, dt: f64, t_end: f64) -> (f64, f64) {
    let scene = drooping();
    let beam = ReferenceBeam::new(scene.beam).elements(elements).gravity(scene.spinup.gravity);
    peaks(&beam.spinup(&scene.profile(), dt, t_end).unwrap())
}

fn modal(model: Model, n: usize, dt: f64, t_end: f64) -> (f64, f64) {
    peaks(&spinup(&drooping(), model, dt, t_end, n).unwrap())
}

fn relative(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 / b.0 - 1.0, a.1 / b.1 - 1.0)
}

#[test]
fn the_drooping_blade_is_within_1e_3_in_second_order_only() {
    let t_end = drooping().spinup.t_end;
    let r = reference(16, 1e-3, t_end);
    let second = relative(modal(Model::SecondOrder, 6, 1e-3, t_end), r);
    let stiff = relative(modal(Model::Stiffened, 6, 1e-3, t_end), r);
    println!(
        "reference N = 16 {r:?}; relative (in-plane, droop): SecondOrder {second:?}, Stiffened {stiff:?}"
    );
    assert!(second.1.abs() <= 1e-3, "{second:?}");
    assert!(second.0.abs() <= 1e-3, "{second:?}");
    assert!(stiff.1.abs() > 1e-3 && stiff.0.abs() > 1e-1, "{stiff:?}");
}

#[test]
#[ignore = "measurement, about a minute"]
fn drooping_blade_peaks_measured() {
    let t_end = drooping().spinup.t_end;
    let r = [16, 32].map(|e| reference(e, 1e-3, t_end));
    println!("reference N = 16, 32 at 1 ms: {r:?}");
    for model in [Model::Stiffened, Model::SecondOrder] {
        for n in [6, 8] {
            let m = modal(model, n, 1e-3, t_end);
            println!(
                "{model:?} n = {n}: {m:?}; relative to N = 32 (in-plane, droop): {:?}",
                relative(m, r[1])
            );
        }
    }
}

/// Richardson limit of three values whose knob doubles (or halves), with
/// its correction as the error; the last value and change when the
/// changes do not shrink.
fn limit(v: [f64; 3]) -> (f64, f64) {
    let (d1, d2) = (v[1] - v[0], v[2] - v[1]);
    let r = d1 / d2;
    if d2 != 0.0 && r > 1.0 {
        (v[2] + d2 / (r - 1.0), (d2 / (r - 1.0)).abs())
    } else {
        (v[2], d2.abs())
    }
}

/// Issue 16 item 2 at the three spin rates: the SecondOrder in-plane peak
/// (static basis, n = 8, 1 ms) within 1e-3 of the reference's truth, where
/// Stiffened is not. The truth is the full report's: the elements'
/// Richardson limit (N = 8, 16, 32 at 1 ms) plus the step correction
/// (N = 8 at 2, 1, 0.5 ms), its error the sum of both corrections. The
/// budget: `|peak - truth| / |truth|` plus the truth's relative error plus
/// the modal model's own discretisation (`|peak(n = 8) - peak(n = 6)|` for
/// the basis, `|peak(1 ms) - peak(0.5 ms)|` for the step: both converge,
/// so the larger setting's error is below the change), all below 1e-3.
///
/// Measured: module docs.
#[test]
#[ignore = "the reference's truth at three spin rates, about 6 min"]
fn drooping_blade_inplane_within_1e_3_at_three_spin_rates() {
    let t_end = drooping().spinup.t_end;
    for omega_s in [4.0, 6.0, 10.0] {
        let scene = drooping().with_omega_s(omega_s);
        let run = |elements: usize, dt: f64| {
            let b = ReferenceBeam::new(scene.beam).elements(elements).gravity(scene.spinup.gravity);
            peaks(&b.spinup(&scene.profile(), dt, t_end).unwrap()).0
        };
        let space = [8, 16, 32].map(|e| run(e, 1e-3));
        let time = [2e-3, 1e-3, 5e-4].map(|dt| run(8, dt));
        let ((s, es), (d, ed)) = (limit(space), limit(time));
        let (truth, err) = (s + d - space[0], es + ed);
        let modal = |model, n, dt| peaks(&spinup(&scene, model, dt, t_end, n).unwrap()).0;
        let (second, coarse, fine) = (
            modal(Model::SecondOrder, 8, 1e-3),
            modal(Model::SecondOrder, 6, 1e-3),
            modal(Model::SecondOrder, 8, 5e-4),
        );
        let gap = (second - truth).abs() / truth.abs();
        let budget = gap + (err + (second - coarse).abs() + (second - fine).abs()) / truth.abs();
        let stiffened = (modal(Model::Stiffened, 8, 1e-3) - truth).abs() / truth.abs();
        println!(
            "Omega_s = {omega_s}: truth {truth:.9} +- {err:.2e} (space {space:?}, time {time:?}); \
             SecondOrder n = 8 {second:.9} (n = 6 {coarse:.9}, 0.5 ms {fine:.9}): gap {gap:.2e}, \
             budget {budget:.2e}; Stiffened {stiffened:.2e}"
        );
        assert!(budget <= 1e-3, "Omega_s = {omega_s}: {budget:e}");
        assert!(stiffened > 1e-3, "Omega_s = {omega_s}: {stiffened:e}");
    }
}
