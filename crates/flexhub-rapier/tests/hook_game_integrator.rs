//! The game integrator ([`Integrator::game`], generalized-alpha with
//! `rho_inf = 0.6`) on free hosts (theory page, "The game integrator on a
//! free host", G1-G5): the host's balance of its whole momentum (F7) is
//! the midpoint rule's, the beams' modes take Chung and Hulbert's step
//! under the trial base motion.
//!
//! * momenta: the tumbling satellite of `tests/hook_free_body.rs` with
//!   game beams conserves the balanced momenta within the same bound
//!   (rapier's `f32` storage, [`storage_drift_bound`]; 1e-6 with `f64`);
//! * energy: it does not grow, and falls by the modes' numerical damping;
//! * damping: a mode on a heavy free host decays per step by the scheme's
//!   spectral radius at its `omega h`, derived here from the scheme's
//!   equations (not from the code under test);
//! * order: a tumbling box with one skew beam converges at second order
//!   in `dt` to a fine midpoint reference of the same scene;
//! * standalone: the modes follow flexhub-beam's own generalized-alpha
//!   stepped with the motion the host showed it, at second order;
//! * no allocation in the step after warm-up.
//!
//! On a spin-axis host (theory page, "The game integrator on a spin
//! axis", G6-G7; refused there before session 17):
//! * momenta: a rotor with locked axes keeps its momentum about the axis
//!   within rapier's `f32` bound, and its energy falls;
//! * damping: a mode on a heavy jointed hub, in the plane of rotation and
//!   along the axis, decays per step by the scheme's spectral radius;
//! * order: the game step and the midpoint rule converge to each other at
//!   second order.
use ::nalgebra::{DVector, Matrix3, Quaternion, UnitQuaternion, Vector3};
use flexhub_beam::{BaseMotion, FlexBeamBuilder, Integrator};
use flexhub_rapier::flex_body::{
    frame_about, storage_drift_bound, FlexBodyHandle, FlexBodySet, HostCoupling, MotionScales,
};
use flexhub_rapier::rapier::prelude::*;

mod support;
use flexhub_test_support::CountingAllocator;
use support::{recorded_run, satellite, Seen};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

/// No allocation in the game step after warm-up (as the midpoint's,
/// `tests/hook_free_rotor.rs`, whose protocol this follows: the host is
/// touched through `get_mut` before each step, so rapier's own list of
/// modified bodies is not counted): its state and scratch are sized at
/// attach time.
#[test]
fn the_game_step_allocates_nothing_after_warm_up() {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let (mut beams, body) = satellite(&mut world, 1.0, Integrator::game());
    let counted = support::allocations_per_100_steps(&mut world, &mut beams, body);
    assert_eq!(counted, 0, "allocations in 100 game steps");
}

#[test]
fn game_beams_on_a_tumbling_satellite_conserve_momentum_and_gain_no_energy() {
    let (dt, steps) = (1.0 / 60.0, 3600);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt as Real;
    let (mut beams, body) = satellite(&mut world, 1.0, Integrator::game());
    beams.step_world(&mut world).unwrap();
    let (p0, l0) = beams.momentum(body, &world.bodies).unwrap();
    let e0 = beams.energy(body, &world.bodies).unwrap();
    let (mut dp, mut dl, mut gain) = (0.0_f64, 0.0_f64, [f64::NEG_INFINITY; 3]);
    let mut scales = MotionScales::of(&world.bodies[body]);
    let mut e_end = e0;
    for k in 1..steps {
        beams.step_world(&mut world).unwrap();
        let (p, l) = beams.momentum(body, &world.bodies).unwrap();
        dp = dp.max((p - p0).norm() / p0.norm());
        dl = dl.max((l - l0).norm() / l0.norm());
        scales = scales.max(MotionScales::of(&world.bodies[body]));
        e_end = beams.energy(body, &world.bodies).unwrap();
        let third = 3 * k / steps;
        gain[third] = gain[third].max((e_end - e0) / e0);
    }
    let f64_build = std::mem::size_of::<Real>() == 8;
    let substeps = world.integration_parameters.num_solver_iterations;
    let rounding = storage_drift_bound(steps as u64, substeps, &scales);
    let (bound_p, bound_l) =
        if f64_build { (1e-6, 1e-6) } else { (rounding.linear / p0.norm(), rounding.angular / l0.norm()) };
    println!(
        "game satellite, 60 s: |dP|/|P| = {dp:.2e} (bound {bound_p:.1e}), |dL|/|L| = {dl:.2e} (bound {bound_l:.1e}), \
         largest energy change over each third {:.2e} {:.2e} {:.2e}, at the end {:.2e}",
        gain[0],
        gain[1],
        gain[2],
        (e_end - e0) / e0
    );
    assert!(dp <= bound_p && dl <= bound_l, "momentum drift: linear {dp:.3e}, angular {dl:.3e}");
    // Not growing: the last third's largest excursion stays within the
    // first third's (the rule of `tests/hook_free_body.rs`), and the
    // energy ends below its start (the modes' numerical damping).
    assert!(gain[2] <= gain[0].max(0.0) * 1.1, "energy grows: {gain:?}");
    assert!(e_end < e0, "energy {e0} -> {e_end}");
}

/// The spectral radius of Chung and Hulbert's step for `x'' + w^2 x = 0`
/// at `w h` (the largest `|lambda|` of its amplification matrix on
/// `(x, h v, h^2 a)`, built from the scheme's three equations with the
/// published `alpha_m`, `alpha_f`, `gamma`, `beta` of `rho_inf`), and
/// that of the principal (oscillating) pair.
fn spectral_radius(wh: f64, rho_inf: f64) -> f64 {
    let am = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
    let af = rho_inf / (rho_inf + 1.0);
    let gamma = 0.5 - am + af;
    let beta = 0.25 * (1.0 - am + af).powi(2);
    let w2 = wh * wh;
    let step = |x: Vector3<f64>| {
        let (q, v, a) = (x[0], x[1], x[2]);
        // (1 - am) a1 + am a + w^2 ((1 - af) q1 + af q) = 0, q1 = q + v + (1/2 - beta) a + beta a1
        let a1 = -(am * a + w2 * ((1.0 - af) * (q + v + (0.5 - beta) * a) + af * q))
            / ((1.0 - am) + w2 * (1.0 - af) * beta);
        Vector3::new(q + v + (0.5 - beta) * a + beta * a1, v + (1.0 - gamma) * a + gamma * a1, a1)
    };
    let m = Matrix3::from_columns(&[step(Vector3::x()), step(Vector3::y()), step(Vector3::z())]);
    m.complex_eigenvalues().iter().map(|l| l.norm()).fold(0.0, f64::max)
}

/// One one-mode beam (2 m, 1 kg/m, EI 1000 N m^2: `omega_1 = 27.8
/// rad/s`) bent in `y` on a free box 4e4 times its mass, nothing else
/// moving, at `omega_1 h = 1.5`: after the scheme's spurious root (0.18 at
/// this `omega h`) has died out, the mode is `Re(c lambda^k)` and the
/// Casorati determinant `D_k = q_k q_{k+2} - q_{k+1}^2` shrinks by
/// `|lambda|^2` per step exactly. The host's share of the motion shifts
/// the mode's frequency by the mass ratio (`~1e-4` with the rotation),
/// which moves `|lambda|` by `|d|lambda|/d(wh)| wh 1e-4 < 1e-5`: the
/// tolerance `1e-4` is ten times that; the midpoint rule would give 1,
/// `1.7e-2` away.
#[test]
fn a_mode_on_a_free_host_decays_by_the_schemes_spectral_radius() {
    let rho_inf = 0.6;
    let mut beam = FlexBeamBuilder::new(2.0, 1.0, 1000.0)
        .modes(1)
        .integrator(Integrator::GeneralizedAlpha { rho_inf })
        .build()
        .unwrap();
    let m = beam.matrices();
    let omega = (m.stiffness_y[(0, 0)] / m.mass[(0, 0)]).sqrt();
    let tip = m.tip[0];
    let q = DVector::from_vec(vec![0.05 / tip, 0.0]);
    beam.set_state(0.0, q, DVector::zeros(2), &BaseMotion::default()).unwrap();
    let wh = 1.5;
    let dt = wh / omega;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt as Real;
    let body = world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false));
    world.insert_collider(ColliderBuilder::cuboid(1.0, 1.0, 1.0).density(1e4), Some(body));
    let mut beams = FlexBodySet::new();
    let frame = frame_about(Vector::Z, Vector::new(1.0, 0.0, 0.0), Vector::new(1.0, 0.0, 0.0)).unwrap();
    let h = beams.insert(beam, body, frame, &mut world.bodies, &world.colliders).unwrap();
    beams.set_host_coupling(body, HostCoupling::Free).unwrap();
    let mut q = Vec::new();
    for _ in 0..240 {
        beams.step_world(&mut world).unwrap();
        q.push(beams[h].beam().state().q[0]);
    }
    let casorati = |k: usize| q[k] * q[k + 2] - q[k + 1] * q[k + 1];
    let (first, last) = (40, 200);
    let measured = (casorati(last) / casorati(first)).powf(0.5 / (last - first) as f64);
    let expected = spectral_radius(wh, rho_inf);
    println!(
        "one mode at omega h = {wh}: decay per step {measured:.6} (scheme's spectral radius {expected:.6}, omega_1 = {omega:.2} rad/s)"
    );
    assert!((measured - expected).abs() < 1e-4, "{measured} vs {expected}");
}

/// A tumbling box (no gravity) with one skew 3 m beam (first mode 7.8
/// rad/s, two modes) stepped with `integrator` at `dt` for 2 s: the
/// beam's `q` and the host's orientation at every 1/60 s (both node
/// values; rapier's velocity is the last step's, half a step back).
fn tumbling(integrator: Integrator, dt: f64) -> Samples {
    let (mut world, mut beams, body, handle, ..) = support::tumbling_box(dt, false, integrator);
    let per = (1.0 / (60.0 * dt)).round() as usize;
    let mut out = Vec::new();
    for k in 1..=(2.0 / dt).round() as usize {
        beams.step_world(&mut world).unwrap();
        if k % per == 0 {
            let r = world.bodies[body].rotation();
            let r = Quaternion::new(f64::from(r.w), f64::from(r.x), f64::from(r.y), f64::from(r.z));
            out.push((beams[handle].beam().state().q.clone(), UnitQuaternion::from_quaternion(r)));
        }
    }
    out
}

/// A tumbling run's samples: the beam's `q` and the host's orientation.
type Samples = Vec<(DVector<f64>, UnitQuaternion<f64>)>;

/// Largest gap of `run` to `reference` over the samples: `q` relative to
/// the largest `|q|`, the orientation's angle \[rad\].
fn gap(run: &Samples, reference: &Samples) -> (f64, f64) {
    let q_size = reference.iter().map(|(q, _)| q.amax()).fold(0.0, f64::max);
    run.iter().zip(reference).fold((0.0_f64, 0.0_f64), |(gq, gr), ((q, r), (qr, rr))| {
        (gq.max((q - qr).amax() / q_size), gr.max(r.angle_to(rr)))
    })
}

/// Second order: the game step's gap to the midpoint rule at `dt =
/// 1/960` (whose own error is `(1/4)^2` of the midpoint's at 1/240,
/// printed) must shrink by 3 or more (order 1.6) per halving of `dt` from
/// 1/60 to 1/240 in the modes (measured 4.6e-2, 1.3e-2, 3.4e-3 of the
/// largest `|q|`, ratios 3.6 and 3.7), and in the host's orientation from
/// 1/60 to 1/120 (1.7e-4 rad -> 5.3e-5, 3.3). A first-order
/// step (the motion sampled at the step's midpoint instead of at the
/// scheme's time, or the kick left out of the acceleration: theory page)
/// gives ratios near 2.
#[test]
fn the_game_step_converges_at_second_order_to_a_fine_midpoint_reference() {
    let reference = tumbling(Integrator::ImplicitMidpoint, 1.0 / 960.0);
    let gaps: Vec<(f64, f64)> = [60.0, 120.0, 240.0]
        .iter()
        .map(|&r| gap(&tumbling(Integrator::game(), 1.0 / r), &reference))
        .collect();
    let midpoint = gap(&tumbling(Integrator::ImplicitMidpoint, 1.0 / 240.0), &reference);
    let show =
        |g: &[(f64, f64)]| g.iter().map(|(q, w)| format!("({q:.3e}, {w:.3e})")).collect::<Vec<_>>().join(" ");
    println!(
        "game step's gap (q, angle) at dt = 1/60, 1/120, 1/240: {}; midpoint's at 1/240: {}",
        show(&gaps),
        show(&[midpoint])
    );
    for pair in gaps.windows(2) {
        assert!(pair[0].0 / pair[1].0 >= 3.0, "q: {:.3e} -> {:.3e}", pair[0].0, pair[1].0);
    }
    // The orientation from 1/60 to 1/120 only: below ~1e-5 rad both
    // integrators meet the same floor (measured before main d635ca2: the
    // midpoint rule's gap 1.7e-5 at 1/240, 9.8e-6 at 1/480; the game
    // step's 1.9e-5, 1.1e-5; after it 1.6e-5 and 1.7e-5 at 1/240),
    // rapier's f32 orientation rounded every substep in both runs, a
    // random walk of `eps_f32 sqrt(steps substeps)` ~ 5e-6 rad for the
    // reference's 7680 substeps.
    assert!(gaps[0].1 / gaps[1].1 >= 3.0, "orientation: {:.3e} -> {:.3e}", gaps[0].1, gaps[1].1);
}

/// The motion the record implies at the game step's sample time `t_k + c
/// h` (`c = 1 - alpha_f`): the rates (midpoint values) and the base
/// rotation interpolated between steps `k` and `k + 1`, the accelerations
/// (central differences, at the nodes) between the nodes `k` and `k + 1`.
fn motion_at_sample(seen: &[Seen], k: usize, c: f64, dt: f64) -> BaseMotion {
    let last = seen.len() - 1;
    let (s0, s1) = (&seen[k], &seen[(k + 1).min(last)]);
    let f = c - 0.5;
    let node = |j: usize| {
        // (rate, origin velocity) differences at node j (between steps j - 1 and j)
        let (a, b) = (&seen[j.saturating_sub(1).min(last)], &seen[j.min(last)]);
        let span = if j == 0 || j > last { 1.0 } else { dt };
        ((b.omega_b - a.omega_b) / span, (b.origin_velocity - a.origin_velocity) / span)
    };
    let ((dw0, a0), (dw1, a1)) = (node(k.max(1)), node(k + 1));
    let base = s0.base.slerp(&s1.base, f);
    BaseMotion {
        angular_velocity: s0.omega_b + (s1.omega_b - s0.omega_b) * f,
        angular_acceleration: dw0 + (dw1 - dw0) * c,
        linear_acceleration: base.inverse() * (a0 + (a1 - a0) * c),
        gravity: Vector3::zeros(),
    }
}

/// The game beam stepped standalone ([`flexhub_beam::FlexBeam::step_with`],
/// its generalized-alpha sampling the motion at `t_k + (1 - alpha_f) h`)
/// under the recorded motion, from the hooked beam's start with the
/// acceleration of the first step's motion; largest `|q_hook -
/// q_standalone|` over the run, relative to the largest `|q|`.
fn standalone_gap(dt: f64, steps: usize) -> f64 {
    let game = Integrator::game();
    let (mut beam, hooked, seen) = recorded_run(dt, steps, false, game);
    let c = game.sample_fraction();
    let start = beam.state().clone();
    beam.set_state(0.0, start.q, start.v, &motion_at_sample(&seen, 0, 0.0, dt)).unwrap();
    let (mut gap, mut size) = (0.0_f64, 0.0_f64);
    for (k, q_hook) in hooked.iter().enumerate() {
        let motion = motion_at_sample(&seen, k, c, dt);
        beam.step_with(dt, |_| motion).unwrap();
        gap = gap.max((q_hook - &beam.state().q).amax());
        size = size.max(q_hook.amax());
    }
    gap / size
}

/// The hooked game beam's modes against flexhub-beam's generalized-alpha
/// standalone under the motion the host showed it (no gravity; the
/// tumbling box of `tests/hook_free_body.rs`'s midpoint version): two
/// second-order discretisations of (K4) for the same motion (the hook's
/// takes the rates' changes as impulses at the nodes, G1; the
/// standalone their differences as loads at its sample time), so their
/// gap is `O(h^2)`: halving `dt` must divide it by 3 or more (order 1.6),
/// and it is below 5 % at `dt = 1/120`.
#[test]
fn a_hooked_game_beam_follows_the_standalone_game_beam_under_the_recorded_motion() {
    let t_end = 4.0;
    let coarse = standalone_gap(1.0 / 60.0, (t_end * 60.0) as usize);
    let fine = standalone_gap(1.0 / 120.0, (t_end * 120.0) as usize);
    println!(
        "hooked vs standalone game beam over {t_end} s: max |dq| / max |q| = {coarse:.2e} (dt 1/60), {fine:.2e} (dt 1/120), ratio {:.2}",
        coarse / fine
    );
    assert!(coarse / fine >= 3.0, "gap {coarse:.3e} -> {fine:.3e}: converges too slowly");
    assert!(fine < 0.05, "gap {fine:.3e}");
}

// ---- The game integrator on a spin-axis host (theory page, G6-G7) ----

/// A hub spinning at 2 rad/s about world `z` (a ball, r = 0.5 m, of
/// `density`; its translations and tilts locked, or, `jointed`, on a
/// revolute joint to the ground) carrying two Kane beams at 0 and pi
/// with first-mode tips `(0.5, 0.3)` and `(-0.2, 0)` m, both with
/// `integrator`; no gravity, rapier's step `dt`.
fn spin_rotor(
    (integrator, modes): (Integrator, usize),
    dt: f64,
    jointed: bool,
    density: f64,
) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle, [FlexBodyHandle; 2]) {
    let mut world = support::world(dt as Real);
    let hub =
        if jointed { support::jointed_hub(&mut world, 2.0) } else { support::locked_hub(&mut world, 2.0) };
    world.insert_collider(ColliderBuilder::ball(0.5).density(density as Real), Some(hub));
    let mut beams = FlexBodySet::new();
    let frames = [Pose::IDENTITY, Pose::from_rotation(Rotation::from_rotation_z(std::f32::consts::PI))];
    let mut handles = Vec::new();
    for (frame, (ty, tz)) in frames.into_iter().zip([(0.5, 0.3), (-0.2, 0.0)]) {
        let mut beam = support::kane_beam(modes, ty, tz, 2.0);
        beam.set_integrator(integrator).unwrap();
        handles.push(beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders).unwrap());
    }
    (world, beams, hub, [handles[0], handles[1]])
}

/// Game beams on a hub with locked axes (the spin-axis step, H7-H10, with
/// generalized-alpha trials, G6): the balance conserves the momentum about
/// the axis exactly up to its Newton tolerance, so what remains is
/// rapier's `f32` storage of the hub's rate, at most `N eps_32 / 2` after
/// `N` steps (`tests/hook_long_run.rs`'s bound for the midpoint rule);
/// the energy falls (the scheme's damping of the beams' high modes) and
/// never rises above its start by more than the midpoint rule's own
/// excursion on the same rotor (the coupling terms evaluated at the
/// step's mean state, not an invariant of either scheme).
#[test]
fn game_beams_on_a_spin_axis_hub_conserve_its_momentum_and_lose_energy() {
    let (dt, steps) = (1.0 / 60.0, 3600);
    let density = support::ball_density(2.0 * 1.2 * 1000.0 / 3.0, 0.5);
    let run = |integrator| {
        let (mut world, mut beams, hub, _) = spin_rotor((integrator, 4), dt, false, density);
        let p0 = beams.axial_momentum(hub, &world.bodies).unwrap();
        beams.step_world(&mut world).unwrap();
        let e0 = beams.energy(hub, &world.bodies).unwrap();
        let (mut drift, mut rise, mut e) = (0.0_f64, 0.0_f64, e0);
        for _ in 1..steps {
            beams.step_world(&mut world).unwrap();
            let p = beams.axial_momentum(hub, &world.bodies).unwrap();
            drift = drift.max(((p - p0) / p0).abs());
            e = beams.energy(hub, &world.bodies).unwrap();
            rise = rise.max((e - e0) / e0);
        }
        (drift, rise, (e - e0) / e0)
    };
    let (drift, rise, end) = run(Integrator::game());
    let (mid_drift, mid_rise, mid_end) = run(Integrator::ImplicitMidpoint);
    let bound = steps as f64 * f64::from(f32::EPSILON) / 2.0;
    println!(
        "spin-axis rotor, 60 s at 1/60: game |dP|/P {drift:.2e}, energy rise {rise:.2e}, end {end:.2e}; \
         midpoint {mid_drift:.2e}, {mid_rise:.2e}, {mid_end:.2e} (momentum bound {bound:.2e})"
    );
    assert!(drift <= bound, "momentum drift {drift:e} above {bound:e}");
    assert!(rise <= mid_rise.max(0.0), "energy rose by {rise:e} (midpoint {mid_rise:e})");
    assert!(end < mid_end.min(0.0), "energy {end:e} (midpoint {mid_end:e}): the scheme dissipates");
}

/// One one-mode beam (as the free host's test above: `omega_1 = 27.8
/// rad/s`) bent in `plane` (0: in the plane of rotation, `y`; 1: along
/// the axis, `z`) on a hub at rest on a revolute joint to the ground,
/// the hub a ball of 1e4 kg/m^3, r = 1 m (its inertia 1.7e4 kg m^2, 8e3
/// times the beam's `int x^2 dm`), at `omega_1 h = 1.5`: the Casorati
/// decay per step (above) against the scheme's spectral radius. The
/// in-plane mode turns the hub (the coupled balance, G6), which shifts
/// its frequency by the inertia ratio, `1e-4` of `omega h` at most, and
/// `|lambda|` by less than `1e-5`: the tolerance `1e-4` is ten times
/// that; the midpoint rule would give 1, `1.7e-2` away.
#[test]
fn a_mode_on_a_jointed_hub_decays_by_the_schemes_spectral_radius() {
    let rho_inf = 0.6;
    for plane in [0, 1] {
        let mut beam = FlexBeamBuilder::new(2.0, 1.0, 1000.0)
            .modes(1)
            .integrator(Integrator::GeneralizedAlpha { rho_inf })
            .build()
            .unwrap();
        let m = beam.matrices();
        let omega = (m.stiffness_y[(0, 0)] / m.mass[(0, 0)]).sqrt();
        let mut q = DVector::zeros(2);
        q[plane] = 0.05 / m.tip[0];
        beam.set_state(0.0, q, DVector::zeros(2), &BaseMotion::default()).unwrap();
        let wh = 1.5;
        let dt = wh / omega;
        let mut world = support::world(dt as Real);
        let hub = support::jointed_hub(&mut world, 0.0);
        world.insert_collider(ColliderBuilder::ball(1.0).density(1e4), Some(hub));
        let mut beams = FlexBodySet::new();
        let frame = frame_about(Vector::Z, Vector::new(1.0, 0.0, 0.0), Vector::ZERO).unwrap();
        let h = beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders).unwrap();
        let mut q = Vec::new();
        for _ in 0..240 {
            beams.step_world(&mut world).unwrap();
            q.push(beams[h].beam().state().q[plane]);
        }
        let casorati = |k: usize| q[k] * q[k + 2] - q[k + 1] * q[k + 1];
        let (first, last) = (40, 200);
        let measured = (casorati(last) / casorati(first)).powf(0.5 / (last - first) as f64);
        let expected = spectral_radius(wh, rho_inf);
        // (per period: the scheme's phase per step at this omega h, from the Casorati ratio's angle)
        let phase = ((q[first] + q[first + 2]) / (2.0 * q[first + 1])).clamp(-1.0, 1.0).acos();
        let per_period = measured.powf(std::f64::consts::TAU / phase);
        println!(
            "jointed hub, plane {plane}, omega h = {wh}: decay per step {measured:.6} (spectral radius {expected:.6}), \
             amplitude per period {per_period:.4} ({:.4} from the radius)",
            expected.powf(std::f64::consts::TAU / phase)
        );
        assert!((measured - expected).abs() < 1e-4, "plane {plane}: {measured} vs {expected}");
    }
}

/// The spin-axis rotor (locked axes, the hub's inertia equal to the
/// blades', two modes per plane: the highest at `omega h = 0.4` at
/// `dt = 1/60`) stepped for 2 s: both beams' `q` and the hub's rate at
/// every 1/60 s.
fn spin_samples(integrator: Integrator, dt: f64) -> Vec<(DVector<f64>, f64)> {
    let density = support::ball_density(2.0 * 1.2 * 1000.0 / 3.0, 0.5);
    let (mut world, mut beams, hub, [a, b]) = spin_rotor((integrator, 2), dt, false, density);
    let per = (1.0 / (60.0 * dt)).round() as usize;
    let mut out = Vec::new();
    for k in 1..=(2.0 / dt).round() as usize {
        beams.step_world(&mut world).unwrap();
        if k % per == 0 {
            let (qa, qb) = (&beams[a].beam().state().q, &beams[b].beam().state().q);
            let q = DVector::from_iterator(qa.len() + qb.len(), qa.iter().chain(qb.iter()).copied());
            out.push((q, f64::from(world.bodies[hub].angvel().z)));
        }
    }
    out
}

/// Second order on the spin axis: the game step and the midpoint rule,
/// both second order, converge to each other at second order. They are
/// compared at the same `dt` because both share the coupled step's
/// start-up error (the beam's node state against rapier's velocity of
/// the step, half a step apart: H8's "Measured"), first order in the
/// hub's rate: the midpoint rule's own gap to its `dt = 1/1920` run is
/// 8.9e-4, 4.0e-4, 1.8e-4 of the rate at `dt = 1/60, 1/120, 1/240`.
/// Measured: the modes' gap 1.05e-3, 2.6e-4, 5.7e-5 of the largest `|q|`
/// (ratios 4.0, 4.6), the rate's 2.9e-5, 8.1e-6 of its 2 rad/s (3.6),
/// then 1.4e-6 at 1/240, at the floor of rapier's `f32` rate (a random
/// walk of its rounding, `sqrt(480) eps_32 / 2 ~ 1.3e-6`): the ratio is
/// asserted from 1/60 to 1/120 only. Each ratio must be 3 or more (order
/// 1.6; first order gives 2).
#[test]
fn the_game_step_on_a_spin_axis_converges_at_second_order_to_the_midpoint_rule() {
    let gaps: Vec<(f64, f64)> = [60.0, 120.0, 240.0]
        .iter()
        .map(|&r| {
            let (game, midpoint) = (
                spin_samples(Integrator::game(), 1.0 / r),
                spin_samples(Integrator::ImplicitMidpoint, 1.0 / r),
            );
            let q_size = midpoint.iter().map(|(q, _)| q.amax()).fold(0.0, f64::max);
            game.iter().zip(&midpoint).fold((0.0_f64, 0.0_f64), |(gq, gw), ((q, w), (qm, wm))| {
                (gq.max((q - qm).amax() / q_size), gw.max((w - wm).abs() / 2.0))
            })
        })
        .collect();
    let show = gaps.iter().map(|(q, w)| format!("({q:.3e}, {w:.3e})")).collect::<Vec<_>>().join(" ");
    println!("spin axis, game against midpoint (q, rate) at dt = 1/60, 1/120, 1/240: {show}");
    for pair in gaps.windows(2) {
        assert!(pair[0].0 / pair[1].0 >= 3.0, "q: {:.3e} -> {:.3e}", pair[0].0, pair[1].0);
    }
    assert!(gaps[0].1 / gaps[1].1 >= 3.0, "rate: {:.3e} -> {:.3e}", gaps[0].1, gaps[1].1);
}
