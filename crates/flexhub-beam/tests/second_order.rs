//! Invariant: the second-order model (`Model::SecondOrder`) reproduces the
//! geometrically exact reference's Kane spin-up peaks to 1e-4 relative at
//! Omega_s = 4, 6, 10 rad/s where the Stiffened model does not, names the
//! term that closes the Stiffened gap, and its step conserves its energy
//! at constant spin.
//!
//! References (flexhub-reference, `K = 1e7`, `cargo test --release -p
//! flexhub-reference --test kane_convergence -- --ignored --nocapture`):
//! converged peaks -0.40010324 (error 4.9e-8), -0.57375129 (+-1e-6 incl. the
//! finite `K`: `K = 1e7 -> 1e9` moves it by 7.1e-7 m at N = 64), -0.85786514
//! (error 2.2e-8) m.

use flexhub_beam::{
    peak_tip_inplane, spinup, BaseMotion, FlexBeamBuilder, Integrator, Model, Scene, SecondOrderTerms,
    SpinUpClock,
};

const KANE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml");

fn kane(omega_s: f64) -> Scene {
    Scene::from_path(KANE).expect("scene").with_omega_s(omega_s)
}

fn run(omega_s: f64, model: Model, n: usize, dt: f64) -> f64 {
    let s = kane(omega_s);
    peak_tip_inplane(&spinup(&s, model, dt, s.spinup.t_end, n).expect("spin-up"))
}

/// The Kane spin-up with only `terms` of the second-order model.
fn run_terms(omega_s: f64, terms: SecondOrderTerms, n: usize, dt: f64) -> f64 {
    let scene = kane(omega_s);
    let profile = scene.profile();
    let clock = SpinUpClock::new(dt, scene.spinup.t_end).unwrap();
    let mut beam = scene.beam_builder().modes(n).model(Model::SecondOrder).build().unwrap();
    beam.set_second_order_terms(terms).unwrap();
    let rows = clock
        .run(
            &mut beam,
            |b, t0| {
                let q = b.state().q.clone();
                let v = b.state().v.clone();
                if (b.state().time - t0).abs() > 1e-9 {
                    b.set_state(t0, q, v, &profile.motion(t0))?;
                }
                b.step_with(clock.h, |t| profile.motion(t))
            },
            |b| {
                let [axial, inplane, outofplane] = b.tip_deflection();
                Ok::<_, flexhub_beam::BeamError>((inplane, axial, outofplane))
            },
        )
        .unwrap();
    peak_tip_inplane(&rows)
}

/// (Omega_s, converged reference peak, its error estimate) [rad/s, m, m].
const REFERENCE: [(f64, f64, f64); 3] =
    [(4.0, -0.400_103_24, 4.9e-8), (6.0, -0.573_751_29, 1e-6), (10.0, -0.857_865_14, 2.2e-8)];

#[test]
#[ignore = "convergence study of the second-order model, about a minute"]
fn kane_convergence_in_modes_and_time_step() {
    for (omega_s, reference, _) in REFERENCE {
        let n = [4, 6, 8, 10].map(|n| run(omega_s, Model::SecondOrder, n, 1e-3));
        let t = [2e-3, 1e-3, 5e-4].map(|dt| run(omega_s, Model::SecondOrder, 8, dt));
        let p = ((t[0] - t[1]) / (t[1] - t[2])).abs().log2();
        let dt_err = (t[1] - t[2]) * 2f64.powf(p) / (2f64.powf(p) - 1.0);
        println!(
            "Omega_s = {omega_s}: n = 4, 6, 8, 10 at 1 ms {n:?}; dt = 2, 1, 0.5 ms at n = 8 {t:?} \
             (order {p:.2}, error at 1 ms {dt_err:.2e}); n = 8 at 1 ms - reference = {:.2e} ({:.2e} rel)",
            n[2] - reference,
            (n[2] - reference) / reference.abs()
        );
    }
}

/// Issue 16: within 1e-4 relative of the reference at the three spin
/// rates. Measured (`kane_convergence_in_modes_and_time_step`): at n = 8,
/// dt = 1 ms the peaks are 1.1e-7, 2.7e-6, 1.5e-5 relative from the
/// reference; the residuals of that run are below 4.4e-6 relative in `n`
/// (n = 8 against 10; the differences fall by 4-5 per two modes) and
/// 1.1e-7 in `dt` (Richardson, order 2.00), the reference's own error below
/// 1.7e-6: the 1e-4 bound holds with a margin of 4 over the largest gap
/// plus every residual. The Stiffened model, converged, is 6.3e-4, 1.08e-3
/// and 2.1e-3 off (issue 15) and must fail the same bound.
#[test]
fn kane_peaks_match_the_reference_where_stiffened_does_not() {
    for (omega_s, reference, _) in REFERENCE {
        let second = run(omega_s, Model::SecondOrder, 8, 1e-3);
        let rel = (second - reference).abs() / reference.abs();
        println!("Omega_s = {omega_s}: SecondOrder {second:.8} against {reference:.8}: {rel:.2e} relative");
        assert!(rel <= 1e-4, "Omega_s = {omega_s}: {rel:e}");
    }
    let stiffened = run(6.0, Model::Stiffened, 8, 1e-3);
    let rel = (stiffened - REFERENCE[1].1).abs() / REFERENCE[1].1.abs();
    println!("Omega_s = 6: Stiffened {stiffened:.8}: {rel:.2e} relative");
    assert!(rel > 1e-4, "Stiffened passes: {rel:e}");
    // The second-order terms switched off: the same step gives the Stiffened peak.
    let none = run_terms(6.0, SecondOrderTerms::none(), 8, 1e-3);
    assert!((none - stiffened).abs() <= 1e-9, "{none} against {stiffened}");
}

/// Issue 15 item 5: which term closes the Stiffened gap at Omega_s = 6.
/// Each term alone (the others off) closes a fraction `f` of the gap
/// between `none` (= Stiffened) and `all`. Measured: foreshortened loads
/// (the Euler load on `-s`) +1.50, deflection-dependent axial load -3.77,
/// exact curvature +2.42, exact foreshortening +0.94, Coriolis of the
/// foreshortening -0.05, axial inertia -0.09: no single term, the gap is
/// the net of the Euler-load and exact-geometry terms; the fractions add up
/// to 0.95 (the terms nearly superpose). Asserted: each of the four large
/// terms closes more than half the gap by itself (sign as measured), the
/// Coriolis force and the axial inertia less than a tenth, the sum is
/// within 0.1 of 1, and switching any one term off from `all` moves the
/// peak by the same fraction within 0.15 (superposition; measured at most
/// 0.093, for the axial load).
#[test]
#[ignore = "term-by-term measurement, about a minute"]
fn the_gap_is_the_euler_load_and_exact_geometry_not_the_coriolis_force() {
    type Switch = fn(&mut SecondOrderTerms, bool);
    let switches: [(&str, Switch, f64); 6] = [
        ("coriolis", |t, v| t.coriolis = v, -0.05),
        ("foreshortened_loads", |t, v| t.foreshortened_loads = v, 1.50),
        ("axial_load", |t, v| t.axial_load = v, -3.77),
        ("axial_inertia", |t, v| t.axial_inertia = v, -0.09),
        ("exact_foreshortening", |t, v| t.exact_foreshortening = v, 0.94),
        ("exact_curvature", |t, v| t.exact_curvature = v, 2.42),
    ];
    let (all, none) = (SecondOrderTerms::all(), SecondOrderTerms::none());
    let p_all = run_terms(6.0, all, 8, 1e-3);
    let p_none = run_terms(6.0, none, 8, 1e-3);
    let gap = p_all - p_none;
    println!("Omega_s = 6, n = 8, 1 ms: all {p_all:.9}, none (Stiffened) {p_none:.9}, gap {gap:.3e}");
    let mut sum = 0.0;
    for (name, switch, measured) in switches {
        let (mut only, mut but) = (none, all);
        switch(&mut only, true);
        switch(&mut but, false);
        let f_only = (run_terms(6.0, only, 8, 1e-3) - p_none) / gap;
        let f_but = (p_all - run_terms(6.0, but, 8, 1e-3)) / gap;
        println!("{name}: alone closes {f_only:.3} of the gap, all but it {f_but:.3}");
        sum += f_only;
        assert!((f_only - f_but).abs() < 0.15, "{name}: {f_only} against {f_but}");
        if measured.abs() > 0.5 {
            assert!(f_only * measured.signum() > 0.5, "{name}: {f_only}");
        } else {
            assert!(f_only.abs() < 0.1, "{name}: {f_only}");
        }
    }
    println!("sum of the single-term fractions: {sum:.3}");
    assert!((sum - 1.0).abs() < 0.1, "{sum}");
}

/// The step conserves its energy at constant spin (`second_step.rs`):
/// `E_1 - E_0` is the Newton residual's work plus round-off. From a large
/// deflection (tip 1 m in plane, 0.5 m out of plane, slope 0.15) at
/// Omega = 6 rad/s about z with gravity along the beam and across it,
/// 3000 steps of 1 ms: the drift is asserted below `3000 * 64 eps |E|_max`,
/// a worst case of each step losing 64 rounding units of the energy (the
/// energy and the step's residual are sums of about a hundred terms none
/// larger than |E| here; the Newton stop at 1e-13 of the state leaves a
/// residual work of the same size). Measured: 8.4e-12 J of 101 J (380
/// rounding units, a random walk's sqrt(3000) times 7), against the bound
/// 4.3e-9 J. The Stiffened energy of the same states misses it by far.
#[test]
fn the_energy_of_the_step_is_conserved_at_constant_spin() {
    let motion = BaseMotion::spin_z(6.0, 0.0).with_gravity(nalgebra::Vector3::new(-2.0, 1.0, -9.81));
    let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0)
        .ei_out(20000.0)
        .tip_mass(0.5)
        .hub_radius(1.0)
        .modes(6)
        .model(Model::SecondOrder)
        .build()
        .unwrap();
    let n = beam.modes();
    let mut q = nalgebra::DVector::zeros(2 * n);
    q[0] = 1.0;
    q[1] = 0.05;
    q[n] = 0.5;
    beam.set_state(0.0, q, nalgebra::DVector::zeros(2 * n), &motion).unwrap();
    let e0 = beam.jacobi_energy(&motion);
    let mut worst: f64 = 0.0;
    let mut scale = e0.abs();
    for _ in 0..3000 {
        beam.step(1e-3, &motion).unwrap();
        let e = beam.jacobi_energy(&motion);
        worst = worst.max((e - e0).abs());
        scale = scale.max(e.abs());
    }
    let bound = 3000.0 * 64.0 * f64::EPSILON * scale;
    println!("E0 = {e0:.6} J, largest drift {worst:.3e} J over 3000 steps (bound {bound:.1e})");
    assert!(worst <= bound, "{worst} > {bound}");
    // Linear bookkeeping only (the Stiffened energy of the same states) is far off.
    let mut stiff = beam.clone();
    stiff.set_model(Model::Stiffened);
    let miss = (stiff.jacobi_energy(&motion) - beam.jacobi_energy(&motion)).abs();
    assert!(miss > 1e3 * bound, "{miss}");
    let _ = Integrator::default();
}
