//! A free two-blade rotor (dynamic hub on a revolute joint, the Kane
//! blades of `models/kane.toml` hooked to it) spinning at 1 rad/s strikes
//! a box at game steps, `dt = 1/60`, tip speed 10 m/s:
//!
//! * against a **fixed** box: no NaN; the penetration stays below the
//!   box's half thickness (no tunnelling); every contact force is
//!   positive and the contact lasts several steps; the rotor bounces
//!   (its axial momentum reverses, `-1 <= P_end / P_0 < 0`); the energy (rigid + elastic +
//!   penalty) never exceeds its initial value by more than the
//!   symplectic-Euler bound `kappa / 2` of the energy carried into the
//!   contact (kappa = 1), and ends below it; the axial angular momentum changes by
//!   exactly the contact torques' impulse (to the rounding of rapier's `Real`: `8 eps` per step of `|P|`);
//! * against a **free** box: the axial angular momentum of rotor + box is
//!   conserved to the same rounding bound (the contact pair is equal and
//!   opposite at one point);
//! * a *kinematic* rotor (prescribed beams) gives a free box exactly the
//!   impulses its contacts report.
use ::nalgebra::Vector3;
use flexhub_beam::Scene;
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;

mod support;

const OMEGA0: Real = 1.0;
const STEPS: usize = 150;

struct Rotor {
    world: PhysicsWorld,
    beams: FlexBodySet,
    contacts: FlexContactSet,
    hub: RigidBodyHandle,
    block: RigidBodyHandle,
}

/// The Kane blades (`models/kane.toml`, 10 m, very flexible) or the stiff
/// 5 m blades of `models/contact_rotor.toml`.
#[derive(Clone, Copy)]
enum Blades {
    Kane,
    Stiff,
}

fn rotor(free_box: bool, omega0: Real, settings: FlexContactSettings) -> Rotor {
    rotor_of(Blades::Kane, free_box, omega0, settings)
}

fn rotor_of(blades: Blades, free_box: bool, omega0: Real, settings: FlexContactSettings) -> Rotor {
    let (file, capsule, r): (&str, f64, Real) = match blades {
        Blades::Kane => ("kane.toml", 0.1, 8.5),
        Blades::Stiff => ("contact_rotor.toml", 0.05, 4.3),
    };
    let path = format!("{}/../../models/{file}", env!("CARGO_MANIFEST_DIR"));
    let scene = Scene::from_path(path).unwrap();
    let mut world = support::world(1.0 / 60.0);
    let hub = support::jointed_hub(&mut world, omega0);
    world.insert_collider(ColliderBuilder::cylinder(0.2, 0.5).density(500.0), Some(hub));
    let mut beams = FlexBodySet::new();
    let mut contacts = FlexContactSet::new(settings).unwrap();
    for angle in [0.0, std::f64::consts::PI as Real] {
        let beam = scene.beam_builder().modes(4).build().unwrap();
        let frame = Pose::from_rotation(Rotation::from_rotation_z(angle));
        let h = beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders).unwrap();
        contacts.insert(&beams, &world.bodies, h, FlexBodyShape::new(capsule)).unwrap();
    }
    // A 1 m cube at radius r, 0.5 rad ahead of blade 0, faces aligned with the blade.
    let a: Real = 0.5;
    let body = if free_box {
        RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false)
    } else {
        RigidBodyBuilder::fixed()
    };
    let block = world.insert_body(
        body.translation(Vector::new(r * a.cos(), r * a.sin(), 0.0)).rotation(Vector::new(0.0, 0.0, a)),
    );
    world.insert_collider(ColliderBuilder::cuboid(0.5, 0.5, 0.5).density(20.0), Some(block));
    Rotor { world, beams, contacts, hub, block }
}

fn to64(v: Vector) -> Vector3<f64> {
    Vector3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

/// Angular momentum of a rigid body about the world z axis through the origin \[kg m^2/s\].
fn axial_momentum_of(rb: &RigidBody) -> f64 {
    let c = to64(rb.center_of_mass());
    let lin = to64(rb.linvel()) * f64::from(rb.mass());
    let w = rb.angvel();
    let iw = rb.mass_properties().effective_angular_inertia() * w;
    c.cross(&lin).z + f64::from(iw.z)
}

#[derive(Default)]
struct Record {
    energy: Vec<f64>,
    momentum: Vec<f64>,
    force: Vec<f64>,
    depth: Vec<f64>,
    /// Angular impulse of the contact forces on the beams about z, per step.
    torque_impulse: Vec<f64>,
    /// Largest `omega_c dt` of any contact.
    kappa: f64,
    /// Some blade axis crossed the box's mid-plane.
    passed: bool,
    /// A step failed or produced a non-finite energy.
    diverged: bool,
    /// A contact force was not positive and finite.
    bad_force: bool,
}

fn run(free_box: bool) -> (Rotor, Record) {
    run_with(free_box, OMEGA0, FlexContactSettings::default(), STEPS)
}

fn run_with(free_box: bool, omega0: Real, settings: FlexContactSettings, steps: usize) -> (Rotor, Record) {
    run_of(rotor(free_box, omega0, settings), steps)
}

fn run_of(mut s: Rotor, steps: usize) -> (Rotor, Record) {
    let dt = 1.0 / 60.0;
    let mut rec = Record::default();
    let mut prev_y: Vec<(bool, Real)> = Vec::new();
    for _ in 0..steps {
        if s.contacts.step(dt, &mut s.beams, &mut s.world.bodies, &s.world.colliders).is_err() {
            rec.diverged = true;
            break;
        }
        let cs = s.contacts.contacts();
        rec.force.push(cs.iter().map(|c| c.force).sum());
        rec.depth.push(cs.iter().map(|c| c.depth).fold(0.0, f64::max));
        rec.torque_impulse.push(cs.iter().map(|c| c.location.point.cross(&c.force_vector()).z * dt).sum());
        for c in cs {
            rec.bad_force |= !(c.force > 0.0 && c.force.is_finite());
            rec.kappa = rec.kappa.max(c.frequency_ratio);
        }
        // Tunnelling: a blade node inside the box's footprint crossing its mid-plane
        // (box-local y from negative to positive or back, both within the box).
        let block = *s.world.bodies[s.block].position();
        let mut k = 0;
        for g in s.contacts.iter() {
            for &p in g.world_nodes() {
                let l = block.inverse_transform_point(p);
                let inside = l.x.abs() < 0.5 && l.z.abs() < 0.5 && l.y.abs() < 0.5;
                if k < prev_y.len() {
                    let (was_inside, y0) = prev_y[k];
                    rec.passed |= inside && was_inside && y0 * l.y < 0.0;
                    prev_y[k] = (inside, l.y);
                } else {
                    prev_y.push((inside, l.y));
                }
                k += 1;
            }
        }
        let potential: f64 = cs.iter().map(|c| c.potential_energy()).sum();
        if s.beams.step_world(&mut s.world).is_err() {
            rec.diverged = true;
            break;
        }
        let e = s.beams.energy(s.hub, &s.world.bodies).unwrap();
        let block = &s.world.bodies[s.block];
        let e_box = 0.5 * f64::from(block.mass()) * to64(block.linvel()).norm_squared()
            + 0.5
                * f64::from(
                    block.angvel().dot(block.mass_properties().effective_angular_inertia() * block.angvel()),
                );
        rec.energy.push(e + e_box + potential);
        rec.momentum.push(s.beams.axial_momentum(s.hub, &s.world.bodies).unwrap());
        if !rec.energy.last().unwrap().is_finite() {
            rec.diverged = true;
            break;
        }
    }
    (s, rec)
}

#[test]
fn blade_strikes_a_fixed_box() {
    let (_, rec) = run(false);
    let e0 = rec.energy[0];
    let p0 = rec.momentum[0];
    let p_end = *rec.momentum.last().unwrap();
    let steps_in_contact = rec.force.iter().filter(|f| **f > 0.0).count();
    let max_depth = rec.depth.iter().copied().fold(0.0, f64::max);
    let e_max = rec.energy.iter().copied().fold(0.0, f64::max);
    let e_end = *rec.energy.last().unwrap();
    let peak = rec.force.iter().copied().fold(0.0, f64::max);
    eprintln!(
        "fixed box: contact steps {steps_in_contact}, peak force {peak:.1} N, max depth {max_depth:.4} m, \
         E0 {e0:.3} J, Emax/E0 - 1 = {:.3e}, Eend/E0 = {:.4}, P_end/P0 = {:.4}",
        e_max / e0 - 1.0,
        e_end / e0,
        p_end / p0
    );
    assert!(steps_in_contact >= 3, "the contact is resolved over several steps");
    assert!(!rec.diverged && !rec.bad_force, "finite, positive forces, no failed step");
    assert!(rec.kappa < 2.0, "stable frequency ratio");
    assert!(!rec.passed, "no blade axis past the box's mid-plane");
    assert!(max_depth < 0.5, "no tunnelling: depth {max_depth} < half thickness 0.5 m");
    // The rotor bounces: its total axial momentum reverses, and no more than fully. (The hub
    // rate itself swings with the blades' in-plane vibration: hub 20 kg m^2 against 800.)
    assert!(p_end < 0.0 && p_end >= -p0, "bounce: P {p0} -> {p_end}");
    // kappa / 2 of the energy carried in (the symplectic-Euler shadow energy of the contact spring).
    assert!(e_max <= e0 * (1.0 + 0.5), "energy bounded: {e_max} vs {e0}");
    assert!(e_end < e0, "the damped contact dissipates");
    // Momentum: P changes by the contact torques' impulse only.
    let impulse: f64 = rec.torque_impulse.iter().sum();
    let tol = 8.0 * f64::from(Real::EPSILON) * STEPS as f64 * p0.abs();
    eprintln!(
        "dP = {:.6e}, contact angular impulse {impulse:.6e}, difference {:.3e} (tolerance {tol:.3e})",
        p_end - p0,
        p_end - p0 - impulse
    );
    assert!((p_end - p0 - impulse).abs() <= tol);
}

#[test]
fn momentum_is_exchanged_with_a_free_box() {
    let (s, rec) = run(true);
    assert!(!rec.diverged && !rec.bad_force);
    let block = &s.world.bodies[s.block];
    let l_box = axial_momentum_of(block);
    let p0 = rec.momentum[0];
    let p_end = *rec.momentum.last().unwrap();
    let total = p_end + l_box;
    let tol = 8.0 * f64::from(Real::EPSILON) * STEPS as f64 * p0.abs();
    eprintln!(
        "free box: rotor P {p0:.4} -> {p_end:.4}, box {l_box:.4}, total drift {:.3e} (tolerance {tol:.3e}), box speed {:.3} m/s",
        total - p0,
        to64(block.linvel()).norm()
    );
    assert!(l_box > 0.1 * p0.abs(), "the box took momentum");
    assert!((total - p0).abs() <= tol);
}

/// The measured limits of the contact model (run by hand, prints a table):
/// `cargo test --release -p flexhub-rapier --test contact_strike -- --ignored --nocapture`.
#[test]
#[ignore = "a parameter sweep for the notes, ~1 s"]
fn limits_sweep() {
    let sweeps: [(Blades, &str, Real, [Real; 6]); 2] = [
        (Blades::Kane, "Kane blades", 10.0, [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]),
        (Blades::Stiff, "stiff blades", 5.3, [1.0, 2.0, 4.0, 6.0, 8.0, 12.0]),
    ];
    for (blades, name, tip, omegas) in sweeps {
        eprintln!(
            "{name}\nomega0  tip_speed  kappa  stiffness  max_depth  passed  Emax/E0  P_end/P0  diverged"
        );
        for &omega0 in &omegas {
            for &(kappa, k) in
                &[(0.5, None), (1.0, None), (1.5, None), (1.9, None), (1.0, Some(2.0e4)), (1.0, Some(2.0e5))]
            {
                let mut settings = FlexContactSettings::default().with_frequency_ratio(kappa);
                if let Some(k) = k {
                    settings = settings.with_stiffness(k);
                }
                let (_, rec) = run_of(rotor_of(blades, false, omega0, settings), 2 * STEPS);
                let e0 = rec.energy[0];
                let e_max = rec.energy.iter().copied().fold(0.0, f64::max);
                let depth = rec.depth.iter().copied().fold(0.0, f64::max);
                eprintln!(
                    "{omega0:6.1}  {:9.1}  {:5.2}  {:>9}  {depth:9.3}  {:6}  {:7.3}  {:8.3}  {}",
                    tip * omega0,
                    rec.kappa,
                    k.map_or("auto".to_string(), |k: f64| format!("{k:.0e}")),
                    rec.passed,
                    e_max / e0,
                    rec.momentum.last().unwrap() / rec.momentum[0],
                    rec.diverged
                );
            }
        }
    }
}

/// A *kinematic* (velocity-based) rotor, whose beams follow the prescribed
/// motion, knocks a free box away: the box's linear momentum is exactly the
/// sum of the impulses the contacts gave it (`-dt F`), to the same rounding
/// bound, and the blade's tip takes the opposite load (it bends backwards).
#[test]
fn kinematic_rotor_pushes_a_free_box() {
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).unwrap();
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1.0 / 60.0;
    let hub =
        world.insert_body(RigidBodyBuilder::kinematic_velocity_based().angvel(Vector::new(0.0, 0.0, 1.0)));
    let mut beams = FlexBodySet::new();
    let mut contacts = FlexContactSet::new(FlexContactSettings::default()).unwrap();
    let beam = scene.beam_builder().modes(4).build().unwrap();
    let h = beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    contacts.insert(&beams, &world.bodies, h, FlexBodyShape::new(0.1)).unwrap();
    let a: Real = 0.5;
    let block = world.insert_body(
        RigidBodyBuilder::dynamic()
            .gyroscopic_forces_enabled(false)
            .can_sleep(false)
            .translation(Vector::new(8.5 * a.cos(), 8.5 * a.sin(), 0.0))
            .rotation(Vector::new(0.0, 0.0, a)),
    );
    world.insert_collider(ColliderBuilder::cuboid(0.5, 0.5, 0.5).density(20.0), Some(block));
    let dt = 1.0 / 60.0;
    let mut given = Vector3::zeros();
    let mut min_tip = 0.0_f64;
    for _ in 0..STEPS {
        contacts.step(dt, &mut beams, &mut world.bodies, &world.colliders).unwrap();
        for c in contacts.contacts() {
            given -= c.force_vector() * dt;
        }
        beams.step_world(&mut world).unwrap();
        min_tip = min_tip.min(beams[h].beam().tip_deflection()[1]);
    }
    let b = &world.bodies[block];
    let p = to64(b.linvel()) * f64::from(b.mass());
    let tol = 8.0 * f64::from(Real::EPSILON) * STEPS as f64 * given.norm();
    eprintln!("kinematic rotor: box momentum {p:?}, impulses given {given:?}, tip min {min_tip:.3} m");
    assert!(given.norm() > 0.0, "the box was hit");
    assert!((p - given).norm() <= tol, "|p - sum J| = {:e} > {tol:e}", (p - given).norm());
    assert!(min_tip < 0.0, "the blade is bent backwards by the strike");
}
