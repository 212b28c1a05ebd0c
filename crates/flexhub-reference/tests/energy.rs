//! Invariant: at constant spin (and gravity constant in the rotating
//! frame: along the spin axis) the integrator conserves the Jacobi integral
//! `H = T_rel + U_b + U_a - Omega^2/2 q.M P q - F.d` exactly as a discrete
//! map (theory T7): over a large-amplitude free vibration of the Kane beam
//! in both planes, `|H_n - H_0|` stays within the sum of the Newton
//! residuals' work `sum |R . Delta|` (each step reports it) plus round-off,
//! `8 eps (|H(Omega)| + |H(0)|)` per step.

use flexhub_beam::Scene;
use flexhub_reference::statics::steady_state;
use flexhub_reference::{jacobi_integral, Drive, ReferenceBeam, ReferenceRun};

#[test]
fn the_jacobi_integral_is_conserved_to_the_newton_residuals() {
    let scene =
        Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).expect("scene");
    let omega = 6.0;
    let g = [0.0, 0.0, -9.81];
    let beam = ReferenceBeam::new(scene.beam).elements(4).gravity(g);
    let mut run = ReferenceRun::new(&beam).expect("beam");
    let d = steady_state(run.mesh(), omega, g).expect("steady state");
    run.state.d = d;
    // A large kick: tip speeds of 2 m/s in-plane and 1.5 m/s out of plane,
    // growing like (x/l)^2 along the beam (positions and their slopes).
    let l = scene.beam.length;
    for k in 1..=4 {
        let x = l * k as f64 / 4.0;
        let base = 6 * k;
        for (c, a) in [(1, 2.0), (2, 1.5)] {
            run.state.v[base + c] = a * (x / l).powi(2);
            run.state.v[base + 3 + c] = a * 2.0 * x / (l * l);
        }
    }
    let drive = Drive { omega, omega_dot: 0.0, gravity: g };
    let h0 = jacobi_integral(run.mesh(), &run.state, omega, g);
    let (mut budget, mut worst, mut swing) = (0.0, 0.0_f64, 0.0_f64);
    let tip0 = run.tip();
    for _ in 0..3000 {
        let info = run.step(1e-3, &drive).expect("step");
        let h = jacobi_integral(run.mesh(), &run.state, omega, g);
        let still = jacobi_integral(run.mesh(), &run.state, 0.0, g);
        budget += info.energy_residual + 8.0 * f64::EPSILON * (h.abs() + still.abs());
        worst = worst.max((h - h0).abs());
        assert!((h - h0).abs() <= budget, "H drifted by {} past the budget {budget}", h - h0);
        swing = swing.max((run.tip().0 - tip0.0).abs());
    }
    println!("H0 = {h0}, worst |H - H0| = {worst:e}, budget {budget:e}, tip swing {swing} m");
    // The motion is large: the tip moves by decimetres.
    assert!(swing > 0.1, "tip swing {swing}");
}
