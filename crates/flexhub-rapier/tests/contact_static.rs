//! A static point load through the contact path gives the beam model's
//! static deflection. A fixed box pressed onto the tip region of a
//! cantilever on a fixed host is stepped to rest (generalized-alpha with
//! `rho_inf = 0` and a damped penalty). At rest
//! (a) the modal coordinates solve the beam's own static problem
//! `K q = Q` for the generalised force `Q` the contact applied (same
//! model, so they agree up to the rounding of the capsule geometry to
//! rapier's `Real`: the depth is known to `~ eps |x|`, `|x| = R + l`,
//! which moves `q` by at most that much), and
//! (b) the tip deflection is Euler-Bernoulli's `F a^2 (3 l - a) / (6 EI)`
//! for the contact force `F` at its point `a`, short by no more than the
//! modal truncation: with the clamped-free modes normalised to
//! `phi(1) = 1` (`int phi^2 = 1/4`, `K_k = EI beta_k^4 / (4 l^3)`), the
//! missing modes carry at most `F sum_{k>n} 4 l^3 / (beta_k^4 EI)`
//! (`|phi_k| <= 1`), `beta_k = (k - 1/2) pi` for `k > 4` (to `1e-7`).
use flexhub_beam::{FlexBeamBuilder, Integrator};
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;

#[test]
fn static_point_load_through_contact_matches_the_beam_model() {
    let (l, rho_a, ei, r_hub, radius) = (10.0, 1.2, 14000.0, 0.5, 0.1);
    let n = 4;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let host = world.insert_body(RigidBodyBuilder::fixed());
    let beam = FlexBeamBuilder::new(l, rho_a, ei)
        .hub_radius(r_hub)
        .modes(n)
        .integrator(Integrator::GeneralizedAlpha { rho_inf: 0.0 })
        .build()
        .unwrap();
    let mut beams = FlexBodySet::new();
    let handle = beams.insert(beam, host, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    // A fixed box above the last 5 cm of the beam, its lower face 0.1 m into the capsules.
    let depth0 = 0.1;
    let x_edge = r_hub + l - 0.05;
    world.insert_collider(
        ColliderBuilder::cuboid(0.5, 0.5, 0.5).translation(Vector::new(
            (x_edge + 0.5) as Real,
            (radius - depth0 + 0.5) as Real,
            0.0,
        )),
        None,
    );
    // Penalty k = 100 N/m (the tip's own stiffness is 3 EI / l^3 = 42 N/m), damped; at dt = 0.05
    // omega_c dt = dt sqrt(k / m_eff) ~ 0.6 < 2, and rho_inf = 0 removes modes 2-4 (omega h > 1).
    let settings = FlexContactSettings::default().with_stiffness(100.0).with_damping_ratio(1.0);
    let mut contacts = FlexContactSet::new(settings).unwrap();
    contacts.insert(&beams, &world.bodies, handle, FlexBodyShape::new(radius).segments(32)).unwrap();
    let dt = 0.05;
    let mut last = ::nalgebra::DVector::zeros(2 * n);
    for _ in 0..1200 {
        last.copy_from(&beams[handle].beam().state().q);
        contacts.step(dt, &mut beams, &mut world.bodies, &world.colliders).unwrap();
        beams.step(dt, Vector::ZERO, &mut world.bodies).unwrap();
    }
    let c = *contacts.contacts().first().expect("the box still presses on the beam");
    assert_eq!(contacts.contacts().len(), 1, "one capsule under the box");
    assert!(c.frequency_ratio < 2.0);
    // parry's capsule-cuboid normal is normal to the (tilted) capsule axis: mostly -y, a small -x.
    assert!(c.normal.y < -0.99 && c.normal.z.abs() <= 1e-5, "normal {:?}", c.normal);
    let b = beams[handle].beam();
    let st = b.state();
    // At rest: q stationary (the state's rates are half a contact kick off, the leapfrog stagger).
    let rounding = 16.0 * f64::from(Real::EPSILON) * (r_hub + l);
    assert!((&st.q - &last).amax() <= rounding, "at rest: |dq| = {}", (&st.q - &last).amax());

    // (a) K q = Q, Q = J / dt.
    let j = contacts.generalized_impulse(handle).unwrap();
    let k = &b.matrices().stiffness_y;
    let qy_static = k.clone().lu().solve(&(::nalgebra::DVector::from_column_slice(&j[..n]) / dt)).unwrap();
    let qy = st.q.rows(0, n);
    let scale = qy_static.amax();
    let err_a = (qy - &qy_static).amax();
    eprintln!("(a) |q - K^-1 Q| = {err_a:.3e} m of |q| = {scale:.3e} m (tolerance {rounding:.3e} m)");
    assert!(err_a <= rounding, "(a) {err_a:e} > {rounding:e}");
    // Out of plane only the rounding of the normal (~eps) loads the beam.
    assert!(st.q.rows(n, n).amax() <= rounding, "no out-of-plane load");

    // (b) Euler-Bernoulli tip deflection under F at a.
    let force = -c.force * c.normal.y;
    let axial = (c.force * c.normal.x).abs();
    let a = c.location.xi * l;
    let tip_eb = -force * a * a * (3.0 * l - a) / (6.0 * ei);
    let tip = b.tip_deflection()[1];
    let tail: f64 = (n + 1..20_000)
        .map(|k| (k as f64 - 0.5) * std::f64::consts::PI)
        .map(|bk| 4.0 * l.powi(3) / (bk.powi(4) * ei))
        .sum();
    let truncation = force * tail;
    // The axial part of the force (compressive, |F_x|) softens the cantilever by at most the factor
    // 1 / (1 - |F_x| / P_cr) - 1 ~ |F_x| / P_cr, P_cr = pi^2 EI / (4 l^2) (Euler buckling of a cantilever).
    let p_cr = std::f64::consts::PI.powi(2) * ei / (4.0 * l * l);
    let geometric = 2.0 * axial / p_cr * tip_eb.abs();
    eprintln!(
        "(b) F = {force:.4} N at a = {a:.4} m: tip {tip:.6e} m, Euler-Bernoulli {tip_eb:.6e} m, difference {:.3e} m, truncation bound {truncation:.3e} m, axial-load bound {geometric:.3e} m",
        tip - tip_eb
    );
    assert!((tip - tip_eb).abs() <= truncation + geometric + rounding, "(b)");
    // The load is what the penalty says: k (depth0 - deflection under the box edge) within the same rounding.
    // At rest the damper carries nothing: f = k delta (the rate is a rounding of the stationary state).
    assert!(
        (c.force - 100.0 * c.depth).abs() <= 1e-3 * c.force,
        "f {} vs k delta {}",
        c.force,
        100.0 * c.depth
    );
}
