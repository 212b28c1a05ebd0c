//! Free hosts (no joint, no locked axis: `HostCoupling::Free`): the host's
//! whole motion and its beams' modes solved together on the balance of
//! the total linear and angular momentum (theory page, F1-F7).
//!
//! * A free-floating box tumbling near its intermediate principal axis
//!   with four beams at skew frames, no gravity (the scene is about zero
//!   gravity), 60 s at dt = 1/60: the momenta the step balances
//!   ([`FlexBodySet::momentum`]: rapier's rigid body at the step's
//!   midpoint configuration plus the beams' elastic momenta) are conserved
//!   to the Newton tolerance plus rapier's storage rounding. With the
//!   `f64` feature that is below the 1e-6; with `f32` (default)
//!   the bound is [`storage_drift_bound`] (its docs derive it: the
//!   position's rounding adds up linearly, the velocities' and the
//!   orientation's as a random walk) at the run's largest scales. The
//!   energy (rapier's kinetic energy plus the beams', each at its own step
//!   point) oscillates, boundedly, by the coupling terms evaluated at the
//!   node and at the midpoint of a step (`O(omega_i h)` of the coupling
//!   energy); it must not grow.
use ::nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3};
use flexhub_beam::{BaseMotion, FlexBeamBuilder};
use flexhub_rapier::flex_body::{frame_about, storage_drift_bound, FlexBodySet, HostCoupling, MotionScales};
use flexhub_rapier::rapier::prelude::*;

const DT: f64 = 1.0 / 60.0;

fn v64(v: Vector) -> Vector3<f64> {
    Vector3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

fn total_momenta(
    beams: &FlexBodySet,
    world: &PhysicsWorld,
    body: RigidBodyHandle,
) -> (Vector3<f64>, Vector3<f64>) {
    beams.momentum(body, &world.bodies).expect("the host carries beams")
}

/// A beam of `length` with a first-mode tip deflection `tip` in both planes.
fn beam(length: f64, ei: f64, tip: f64) -> flexhub_beam::FlexBeam {
    let mut b = FlexBeamBuilder::new(length, 1.0, ei).modes(3).build().unwrap();
    let n = b.modes();
    let mut q = DVector::zeros(2 * n);
    q[0] = tip / b.matrices().tip[0];
    q[n] = -0.5 * tip / b.matrices().tip[0];
    b.set_state(0.0, q, DVector::zeros(2 * n), &BaseMotion::default()).unwrap();
    b
}

/// A box (principal moments about 1 : 2.2 : 2.6 with the beams) with four
/// beams at skew frames, tumbling at `rate` about its intermediate axis
/// (plus 1 % about the major one), drifting at (0.3, -0.2, 0.1) m/s.
fn satellite(world: &mut PhysicsWorld, rate: f64) -> (FlexBodySet, RigidBodyHandle) {
    let body = world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false));
    world.insert_collider(ColliderBuilder::cuboid(0.4, 0.8, 1.2).density(300.0), Some(body));
    let mut beams = FlexBodySet::new();
    let mounts = [
        (Vector::new(1.0, 0.2, 0.1), Vector::new(0.4, 0.1, 0.0), 3.0, 4000.0, 0.05),
        (Vector::new(-0.3, 1.0, 0.5), Vector::new(-0.4, 0.3, 0.6), 2.5, 3000.0, -0.04),
        (Vector::new(0.2, -0.4, 1.0), Vector::new(0.0, -0.8, -0.5), 2.0, 2500.0, 0.03),
        (Vector::new(0.6, 0.6, -0.8), Vector::new(0.2, 0.5, -1.2), 3.5, 6000.0, 0.06),
    ];
    for (axis, origin, length, ei, tip) in mounts {
        // The radial direction: outward from the centre, normal to the axis.
        let frame = frame_about(axis, origin, origin).unwrap();
        beams.insert(beam(length, ei, tip), body, frame, &mut world.bodies, &world.colliders).unwrap();
    }
    beams.set_host_coupling(body, HostCoupling::Free).unwrap();
    let rb = &mut world.bodies[body];
    let local = rb.mass_properties().local_mprops.reconstruct_inertia_matrix();
    let i_local = Matrix3::from_fn(|i, k| f64::from(local.col(k)[i]));
    let eig = i_local.symmetric_eigen();
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let (mid, major) =
        (eig.eigenvectors.column(order[1]).into_owned(), eig.eigenvectors.column(order[2]).into_owned());
    let w = (mid + major * 0.01) * rate;
    rb.set_angvel(Vector::new(w.x as Real, w.y as Real, w.z as Real), true);
    rb.set_linvel(Vector::new(0.3, -0.2, 0.1), true);
    (beams, body)
}

#[test]
fn a_tumbling_satellite_conserves_momentum_and_gains_no_energy() {
    let steps = 3600;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = DT as Real;
    let rate = 1.0;
    let (mut beams, body) = satellite(&mut world, rate);
    beams.step_world(&mut world).unwrap();
    let (p0, l0) = total_momenta(&beams, &world, body);
    let e0 = beams.energy(body, &world.bodies).unwrap();
    let (mut dp, mut dl, mut tip) = (0.0_f64, 0.0_f64, 0.0_f64);
    // Energy gain over the first and the last third.
    let mut gain = [0.0_f64; 3];
    let local_rate = |world: &PhysicsWorld| {
        let rb = &world.bodies[body];
        v64(rb.rotation().inverse() * rb.angvel())
    };
    let w0 = local_rate(&world);
    let mut turned = 0.0_f64;
    let mut scales = MotionScales::of(&world.bodies[body]);
    for k in 1..steps {
        beams.step_world(&mut world).unwrap();
        let (p, l) = total_momenta(&beams, &world, body);
        dp = dp.max((p - p0).norm() / p0.norm());
        dl = dl.max((l - l0).norm() / l0.norm());
        let e = beams.energy(body, &world.bodies).unwrap();
        scales = scales.max(MotionScales::of(&world.bodies[body]));
        let third = 3 * k / steps;
        gain[third] = gain[third].max((e - e0) / e0);
        turned = turned.max(local_rate(&world).angle(&w0));
        for &b in beams.beams_on(body) {
            let [_, y, z] = beams[b].beam().tip_deflection();
            tip = tip.max(y.hypot(z));
        }
    }
    let f64_build = std::mem::size_of::<Real>() == 8;
    let substeps = world.integration_parameters.num_solver_iterations;
    let rounding = storage_drift_bound(steps as u64, substeps, &scales);
    let (bound_p, bound_l) =
        if f64_build { (1e-6, 1e-6) } else { (rounding.linear / p0.norm(), rounding.angular / l0.norm()) };
    println!(
        "free satellite, 60 s: |dP|/|P| = {dp:.2e} (bound {bound_p:.1e}), |dL|/|L| = {dl:.2e} (bound {bound_l:.1e}), \
         max energy gain over each third {:.2e} {:.2e} {:.2e}, max tip {tip:.3} m, \
         body-frame rate turned up to {turned:.2} rad",
        gain[0], gain[1], gain[2]
    );
    assert!(dp <= bound_p && dl <= bound_l, "momentum drift: linear {dp:.3e}, angular {dl:.3e}");
    // Not growing: the energy's excursion over the last third stays within
    // that of the first third (the bounded oscillation of the symmetric
    // scheme; 10 % for where in its period each window's maximum falls).
    assert!(gain[2] <= 1.1 * gain[0], "energy grows: {gain:?}");
    // It tumbles: the rate leaves the intermediate axis (by more than 1 rad).
    assert!(turned > 1.0, "the rate stayed within {turned} rad of its start");
    assert!(tip < 0.5, "tip {tip}");
}

/// What one step of a free host showed its beam (base-frame components),
/// recorded from rapier's state: the step's midpoint angular velocity,
/// the frame origin's midpoint velocity (world) and the base rotation at
/// the step's midpoint configuration.
struct Seen {
    omega_b: Vector3<f64>,
    origin_velocity: Vector3<f64>,
    base: UnitQuaternion<f64>,
}

fn rotation64(q: Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(::nalgebra::Quaternion::new(
        f64::from(q.w),
        f64::from(q.x),
        f64::from(q.y),
        f64::from(q.z),
    ))
}

/// A falling, tumbling box with one skew 3 m beam (first mode 7.8 rad/s),
/// gravity on, stepped `steps` times at `dt`: the beam's `q` after every
/// step and what each step showed it.
fn recorded_run(
    dt: f64,
    steps: usize,
    gravity: bool,
) -> (flexhub_beam::FlexBeam, Vec<DVector<f64>>, Vec<Seen>) {
    let mut world = PhysicsWorld::new(); // rapier's gravity
    if !gravity {
        world.gravity = Vector::ZERO;
    }
    world.integration_parameters.dt = dt as Real;
    let body = world.insert_body(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .angvel(Vector::new(0.3, 0.5, -0.4))
            .linvel(Vector::new(1.0, 2.0, 0.0)),
    );
    world.insert_collider(ColliderBuilder::cuboid(0.3, 0.5, 0.7).density(200.0), Some(body));
    let mut beams = FlexBodySet::new();
    let start = {
        let mut b = FlexBeamBuilder::new(3.0, 1.0, 400.0).modes(2).build().unwrap();
        let mut q = DVector::zeros(4);
        q[0] = 0.05;
        q[2] = -0.03;
        b.set_state(0.0, q, DVector::zeros(4), &BaseMotion::default()).unwrap();
        b
    };
    let frame =
        frame_about(Vector::new(0.3, 1.0, 0.2), Vector::new(1.0, 0.0, 0.4), Vector::new(0.3, 0.1, 0.2))
            .unwrap();
    let handle = beams.insert(start.clone(), body, frame, &mut world.bodies, &world.colliders).unwrap();
    let (f_rot, f_t) = (rotation64(frame.rotation), v64(frame.translation));
    let (mut qs, mut seen) = (Vec::new(), Vec::new());
    for _ in 0..steps {
        let rb = &world.bodies[body];
        let r_k = rotation64(*rb.rotation());
        let local_com = v64(rb.mass_properties().local_mprops.local_com);
        beams.step_world(&mut world).unwrap();
        let rb = &world.bodies[body];
        let (w, v) = (v64(rb.angvel()), v64(rb.linvel()));
        let half = if w.norm() > 0.0 { w * (4.0 * (w.norm() * dt / 8.0).atan() / w.norm()) } else { w };
        let r_mid = UnitQuaternion::from_scaled_axis(half) * r_k;
        let arm = r_mid * (f_t - local_com);
        let base = r_mid * f_rot;
        seen.push(Seen { omega_b: base.inverse() * w, origin_velocity: v + w.cross(&arm), base });
        qs.push(beams[handle].beam().state().q.clone());
    }
    (start, qs, seen)
}

/// The base motion the record implies at the midpoint of step `k`
/// (rates and accelerations by central differences of the midpoint values).
fn motion_at(seen: &[Seen], k: usize, dt: f64, g: Vector3<f64>) -> BaseMotion {
    let (a, b) = (k.saturating_sub(1), (k + 1).min(seen.len() - 1));
    let span = (b - a) as f64 * dt;
    let s = &seen[k];
    let inv = s.base.inverse();
    BaseMotion {
        angular_velocity: s.omega_b,
        angular_acceleration: (seen[b].omega_b - seen[a].omega_b) / span,
        linear_acceleration: inv * ((seen[b].origin_velocity - seen[a].origin_velocity) / span),
        gravity: inv * g,
    }
}

/// The beam stepped standalone ([`flexhub_beam::FlexBeam::step_with`],
/// implicit midpoint, sampling the motion at each step's midpoint) under
/// the recorded motion; largest `|q_hook - q_standalone|` over the run,
/// relative to the largest `|q|`.
fn standalone_gap(dt: f64, steps: usize, gravity: bool) -> f64 {
    let (mut beam, hooked, seen) = recorded_run(dt, steps, gravity);
    let g = if gravity { Vector3::new(0.0, -9.81, 0.0) } else { Vector3::zeros() };
    let (mut gap, mut size) = (0.0_f64, 0.0_f64);
    for (k, q_hook) in hooked.iter().enumerate() {
        let t_mid = (k as f64 + 0.5) * dt;
        let motion = motion_at(&seen, k, dt, g);
        beam.step_with(dt, |t| {
            if (t - t_mid).abs() < 0.25 * dt {
                motion
            } else {
                BaseMotion { gravity: motion.gravity, ..motion }
            }
        })
        .unwrap();
        gap = gap.max((q_hook - &beam.state().q).amax());
        size = size.max(q_hook.amax());
    }
    gap / size
}

/// The hooked beam's modes against the standalone beam under the motion
/// the host showed it: both are second-order discretisations of the same
/// equations (K4) for the same motion (the hook's variational midpoint
/// takes the rates' changes as impulses at the nodes, the standalone
/// implicit midpoint their central differences as loads at the
/// midpoints), so their gap is the integrators' `O(h^2)` error: halving
/// `dt` must divide it by about 4 (we require 3, order 1.6). Measured:
/// 1.31e-2 -> 4.34e-3 of the largest `|q|` tumbling without gravity,
/// 1.29e-2 -> 4.27e-3 with gravity (the box falls), and both gaps below
/// 5 % at `dt = 1/120`. Under gravity the gap converged at first order
/// only (2.5e-2 -> 1.1e-2) while the free step took the origin's velocity
/// change in the step's midpoint components instead of the node's
/// (theory page, F3).
#[test]
fn a_hooked_beam_follows_the_standalone_beam_under_the_recorded_motion() {
    let t_end = 4.0;
    for gravity in [false, true] {
        let coarse = standalone_gap(1.0 / 60.0, (t_end * 60.0) as usize, gravity);
        let fine = standalone_gap(1.0 / 120.0, (t_end * 120.0) as usize, gravity);
        println!(
            "hooked vs standalone over {t_end} s, gravity {gravity}: max |dq| / max |q| = {coarse:.2e} (dt 1/60), \
             {fine:.2e} (dt 1/120), ratio {:.2}",
            coarse / fine
        );
        assert!(coarse / fine >= 3.0, "gap {coarse:.3e} -> {fine:.3e}: converges too slowly");
        assert!(fine < 0.05, "gap {fine:.3e}");
    }
}
