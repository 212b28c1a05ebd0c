//! A rapier multibody chain on a hub with a prescribed spin, built from a
//! [`ChainSpec`] or an MJCF file.
//!
//! ## How the hub is prescribed
//! rapier's multibody ignores the velocity of a kinematic *root*: a
//! multibody rooted on a kinematic body gets a fixed root joint with no
//! degree of freedom, and `Multibody::update_velocities` then overwrites the
//! root's velocity with zero each step, so the links would never feel the
//! spin (no centrifugal stiffening, no Coriolis). The hub is therefore a
//! *link*: a fixed `ground` body is the root, and the hub hangs on it by a
//! **kinematic** revolute multibody joint about `z`
//! (`MultibodyJointSet::insert_kinematic`). Before every step the hub's
//! generalised velocity is set to `(theta(t + dt) - theta(t)) / dt`, so its
//! angle advances exactly, and after every step the angle is snapped to
//! `theta(t + dt)` (an O(eps) correction), making it exact to round-off.
//!
//! A kinematic dof's acceleration is not part of rapier's multibody forward
//! dynamics (the kinematic rows are dropped from the mass matrix), so the
//! links would not feel the hub's angular acceleration. Its inertial
//! (Euler) load is added as user forces on every link, d'Alembert style:
//!
//! ```text
//! F_i = - m_i Omega_dot x (c_i - o),      T_i = - I_i Omega_dot
//! ```
//!
//! with `c_i` the link's centre of mass, `o` a point of the spin axis and
//! `Omega_dot = (v_n - v_{n-1}) / dt` the jump of the hub rate at the start of
//! step `n`. Projected on the links' dofs this is exactly the missing
//! `- M_qh Omega_dot` term.
//!
//! ## Springs
//! MJCF `stiffness`/`springref` become rapier's implicit multibody joint
//! springs (`MultibodyJoint::set_spring`), integrated by backward Euler
//! inside the multibody's own mass-matrix solve: unconditionally stable for
//! any `N` and `dt`, with a numerical damping ratio `~ f omega dt / 2` per
//! mode and a frequency error `(omega dt)^2 (1/24 - f/4)` (`f` the springs'
//! share of the mode's stiffness; crate docs). rapier's default angular
//! damping of `0.1` on every multibody dof is overwritten with the MJCF
//! `damping` (default 0), and `armature` is copied.

// `Real` is f32 or f64 by feature: the casts are needed in one of the two builds.
#![allow(clippy::unnecessary_cast)]

use flexhub_beam::SpinProfile;
use flexhub_chain::{ChainError, ChainSpec, Inertial, MjcfModel};

use crate::assembly::{Assembly, JointedBody};
use crate::rapier::prelude::*;
use crate::RapierChainError;

/// A link chain in a rapier [`PhysicsWorld`], its hub on a prescribed spin about `z`.
pub struct RapierChain {
    /// The rapier world (gravity zero, one solver iteration, no sleeping).
    pub world: PhysicsWorld,
    hub: RigidBodyHandle,
    hub_joint: MultibodyJointHandle,
    links: Vec<RigidBodyHandle>,
    tip_body: RigidBodyHandle,
    tip_local: Vector,
    /// Distance from the spin axis of each hinge, and of the tip, in the
    /// straight chain as built \[m\].
    radii: (Vec<f64>, f64),
    time: f64,
    hub_rate: f64,
}

fn v3(a: [f64; 3]) -> Vector {
    Vector::new(a[0] as Real, a[1] as Real, a[2] as Real)
}

fn mjcf_err(element: &str, reason: &str) -> RapierChainError {
    RapierChainError::Chain(ChainError::Mjcf { element: element.to_owned(), reason: reason.to_owned() })
}

/// The dynamic rapier body of `b` (a massless hub gets unit mass: its
/// motion is prescribed).
fn rigid_body(b: &JointedBody) -> Result<RigidBody, RapierChainError> {
    let m = b.mass.unwrap_or(Inertial::ZERO);
    let is_hub = b.parent.is_none();
    let positive = m.mass > 0.0 && m.diaginertia.iter().all(|x| *x > 0.0);
    if !is_hub && !positive {
        return Err(mjcf_err(
            &format!("body `{}`/inertial", b.name),
            "a jointed link needs positive mass and inertia",
        ));
    }
    let mprops = if is_hub && m.mass <= 0.0 {
        MassProperties::new(Vector::ZERO, 1.0, Vector::ONE)
    } else {
        MassProperties::new(v3(m.pos), m.mass as Real, v3(m.diaginertia))
    };
    Ok(RigidBodyBuilder::dynamic()
        .translation(v3(b.world))
        .additional_mass_properties(mprops)
        .can_sleep(false)
        .build())
}

impl RapierChain {
    /// Builds the chain of `spec` directly (no MJCF text): the hub on a
    /// kinematic `z` hinge at the origin, one dynamic body per jointed
    /// segment of [`ChainSpec::segments`] on a revolute multibody joint with
    /// its spring, the cell-midpoint stub welded to the hub, the tip at the
    /// free end.
    ///
    /// # Errors
    /// [`RapierChainError::InvalidParameter`] for an invalid spec or one
    /// whose numbers fall outside rapier's `f32` range
    /// ([`flexhub_chain::mjcf::REPRESENTABLE`]), hub radius or tip mass
    /// above [`crate::MAX_RATIO`]; [`RapierChainError::JointRejected`] if
    /// rapier refuses a joint.
    pub fn from_spec(spec: &ChainSpec) -> Result<Self, RapierChainError> {
        Self::build(&Assembly::from_spec(spec)?)
    }

    /// Builds the chain from MJCF text (see [`flexhub_chain::mjcf`] for the
    /// subset).
    ///
    /// The single child of `<worldbody>` is the hub; its one hinge is the
    /// spin joint (its axis must be `z`). Every descendant with one hinge
    /// becomes a dynamic rapier body on a revolute multibody joint; a
    /// descendant without joints is welded to its parent (mass merged).
    /// The tip is the site `tip` (else the centre of mass of the last body).
    ///
    /// # Errors
    /// [`RapierChainError::Chain`] ([`flexhub_chain::ChainError::Xml`] / [`flexhub_chain::ChainError::Mjcf`]) for a file that
    /// is not such a chain, [`RapierChainError::JointRejected`] if rapier
    /// refuses a joint.
    pub fn from_mjcf(text: &str) -> Result<Self, RapierChainError> {
        Self::from_model(&MjcfModel::parse(text)?)
    }

    /// Builds the chain from a parsed model; see [`RapierChain::from_mjcf`].
    ///
    /// # Errors
    /// As [`RapierChain::from_mjcf`].
    pub fn from_model(model: &MjcfModel) -> Result<Self, RapierChainError> {
        Self::build(&Assembly::from_model(model)?)
    }

    /// Inserts the bodies and joints of `a` into a new world.
    fn build(a: &Assembly) -> Result<Self, RapierChainError> {
        let mut w = PhysicsWorld::new();
        w.gravity = Vector::ZERO;
        w.integration_parameters.num_solver_iterations = 1;
        let ground = w.bodies.insert(RigidBodyBuilder::fixed());
        let mut handles: Vec<RigidBodyHandle> = Vec::with_capacity(a.bodies.len());
        let mut hub_joint = None;
        for b in &a.bodies {
            let is_hub = b.parent.is_none();
            let h = w.bodies.insert(rigid_body(b)?);
            handles.push(h);
            let n = b.joint.axis.iter().map(|a| a * a).sum::<f64>().sqrt();
            if n.is_nan() || n <= 0.0 {
                return Err(mjcf_err(&format!("body `{}`/joint/@axis", b.name), "zero axis"));
            }
            let joint = RevoluteJointBuilder::new(v3(b.joint.axis.map(|x| x / n)))
                .local_anchor1(v3(b.anchor_parent))
                .local_anchor2(v3(b.joint.pos))
                .build();
            let jh = match b.parent {
                None => {
                    if (b.joint.axis[2] / n - 1.0).abs() > 1e-12 {
                        return Err(mjcf_err("hub/joint/@axis", "the spin axis must be z"));
                    }
                    w.multibody_joints.insert_kinematic(ground, h, joint, true)
                }
                Some(p) => w.multibody_joints.insert(handles[p], h, joint, true),
            }
            .ok_or_else(|| RapierChainError::JointRejected { body: b.name.clone() })?;
            let (mb, link_id) = w.multibody_joints.get_mut(jh).expect("just inserted");
            let dof = mb.link(link_id).expect("link exists").assembly_id();
            mb.damping_mut()[dof] = if is_hub { 0.0 } else { b.joint.damping as Real };
            mb.armature_mut()[dof] = if is_hub { 0.0 } else { b.joint.armature as Real };
            if !is_hub && b.joint.stiffness != 0.0 {
                // A revolute joint's free dof is the angular X axis of its frame.
                mb.link_mut(link_id).expect("link exists").joint.set_spring(
                    3,
                    b.joint.stiffness as Real,
                    b.joint.springref as Real,
                );
            }
            if is_hub {
                hub_joint = Some(jh);
            }
        }
        let hub = handles[0];
        let links = handles[1..].to_vec();
        let (tip_body, tip_local) = match a.tip {
            Some((b, p)) => (handles[b], v3(p)),
            None => {
                let last = *links.last().unwrap_or(&hub);
                (last, w.bodies[last].mass_properties().local_mprops.local_com)
            }
        };
        let hinge_radii = a.bodies[1..].iter().map(|b| b.world[0] + b.joint.pos[0]).collect();
        let tip_radius = w.bodies[tip_body].position().transform_point(tip_local).x as f64;
        Ok(Self {
            world: w,
            hub,
            hub_joint: hub_joint.expect("the hub comes first"),
            links,
            tip_body,
            tip_local,
            radii: (hinge_radii, tip_radius),
            time: 0.0,
            hub_rate: 0.0,
        })
    }

    /// Number of hinged links.
    #[must_use]
    pub fn num_links(&self) -> usize {
        self.links.len()
    }

    /// Handles of the hinged links, root first.
    #[must_use]
    pub fn links(&self) -> &[RigidBodyHandle] {
        &self.links
    }

    /// The hub body.
    #[must_use]
    pub fn hub(&self) -> RigidBodyHandle {
        self.hub
    }

    /// Simulated time.
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Generalised velocities of the hinges (hub excluded) \[rad/s\].
    #[must_use]
    pub fn hinge_velocities(&self) -> Vec<f64> {
        let (mb, hub_link) = self.world.multibody_joints.get(self.hub_joint).expect("hub joint");
        let skip = mb.link(hub_link).expect("hub link").assembly_id() + 1;
        mb.generalized_velocity().iter().skip(skip).map(|v| *v as f64).collect()
    }

    /// Distances from the spin axis of the hinges, root first, and of the
    /// tip, in the straight chain as built \[m\] (where a mode shape is
    /// sampled).
    #[must_use]
    pub fn radii(&self) -> (&[f64], f64) {
        (&self.radii.0, self.radii.1)
    }

    /// Relative rotations of the hinges (hub excluded), root first \[rad\].
    #[must_use]
    pub fn hinge_angles(&self) -> Vec<f64> {
        let (mb, hub_link) = self.world.multibody_joints.get(self.hub_joint).expect("hub joint");
        let skip = mb.link(hub_link).expect("hub link").assembly_id() + 1;
        let mut by_dof: Vec<(usize, f64)> = mb
            .links()
            .filter(|l| l.assembly_id() >= skip)
            .map(|l| (l.assembly_id(), l.joint().coords()[3] as f64))
            .collect();
        by_dof.sort_by_key(|p| p.0);
        by_dof.into_iter().map(|p| p.1).collect()
    }

    /// Sets the hinge rotations (hub excluded) and moves the links there.
    ///
    /// # Panics
    /// If `q.len()` is not the number of hinges (a caller bug).
    pub fn set_hinge_angles(&mut self, q: &[f64]) {
        let (mb, hub_link) = self.world.multibody_joints.get_mut(self.hub_joint).expect("hub joint");
        let skip = mb.link(hub_link).expect("hub link").assembly_id() + 1;
        assert_eq!(mb.ndofs() - skip, q.len(), "one angle per hinge");
        for link in mb.links_mut() {
            let dof = link.assembly_id();
            if dof >= skip {
                let d = q[dof - skip] as Real - link.joint().coords()[3];
                link.joint.apply_displacement(&[d]);
            }
        }
        mb.forward_kinematics(&self.world.bodies, false);
        mb.update_rigid_bodies(&mut self.world.bodies, false);
    }

    /// Sets the hinge velocities (hub excluded), e.g. to excite free vibration.
    ///
    /// # Panics
    /// If `v.len()` is not the number of hinges (a caller bug).
    pub fn set_hinge_velocities(&mut self, v: &[f64]) {
        let (mb, hub_link) = self.world.multibody_joints.get_mut(self.hub_joint).expect("hub joint");
        let skip = mb.link(hub_link).expect("hub link").assembly_id() + 1;
        let mut gv = mb.generalized_velocity_mut();
        assert_eq!(gv.len() - skip, v.len(), "one velocity per hinge");
        for (k, x) in v.iter().enumerate() {
            gv[skip + k] = *x as Real;
        }
    }

    /// Current hub angle, read back from rapier \[rad\].
    #[must_use]
    pub fn hub_angle(&self) -> f64 {
        let (mb, l) = self.world.multibody_joints.get(self.hub_joint).expect("hub joint");
        mb.link(l).expect("hub link").joint().coords()[3] as f64
    }

    /// Starts the hub at rate `rate` at the current time, the links co-rotating
    /// (their relative velocities unchanged), without an Euler impulse.
    pub fn set_hub_rate(&mut self, rate: f64) {
        self.hub_rate = rate;
        self.write_hub_rate(rate);
    }

    fn write_hub_rate(&mut self, rate: f64) {
        let (mb, l) = self.world.multibody_joints.get_mut(self.hub_joint).expect("hub joint");
        let dof = mb.link(l).expect("hub link").assembly_id();
        mb.generalized_velocity_mut()[dof] = rate as Real;
    }

    /// Advances one step of `dt` with the hub on `profile`'s angle.
    ///
    /// # Errors
    /// [`RapierChainError::Diverged`] if the tip position becomes non-finite.
    pub fn step(&mut self, dt: f64, profile: &SpinProfile) -> Result<(), RapierChainError> {
        let t0 = self.time;
        let t1 = t0 + dt;
        let theta1 = profile.angle(t1);
        let rate = (theta1 - profile.angle(t0)) / dt;
        let omega_dot = (rate - self.hub_rate) / dt;
        self.hub_rate = rate;
        self.write_hub_rate(rate);
        self.world.integration_parameters.dt = dt as Real;
        let axis_point = self.world.bodies[self.hub].translation();
        for &h in &self.links {
            let rb = &mut self.world.bodies[h];
            rb.reset_forces(false);
            rb.reset_torques(false);
            if omega_dot != 0.0 {
                let wdot = Vector::new(0.0, 0.0, omega_dot as Real);
                let mp = rb.mass_properties();
                let com = mp.world_com;
                let m = mp.local_mprops.mass();
                let rot = Matrix::from_quat(*rb.rotation());
                let inertia = rot * mp.local_mprops.reconstruct_inertia_matrix() * rot.transpose();
                rb.add_force(-m * wdot.cross(com - axis_point), false);
                rb.add_torque(-(inertia * wdot), false);
            }
        }
        self.world.step();
        self.time = t1;
        // Snap the hub angle to the exact value (removes the O(eps) drift of q += dt v).
        let (mb, l) = self.world.multibody_joints.get_mut(self.hub_joint).expect("hub joint");
        let link = mb.link_mut(l).expect("hub link");
        let err = theta1 as Real - link.joint.coords()[3];
        if err != 0.0 {
            link.joint.apply_displacement(&[err]);
            mb.forward_kinematics(&self.world.bodies, false);
            mb.update_rigid_bodies(&mut self.world.bodies, false);
        }
        let p = self.tip_world();
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return Err(RapierChainError::Diverged { t: t1 });
        }
        Ok(())
    }

    /// Tip position in the world \[m\].
    #[must_use]
    pub fn tip_world(&self) -> Vector {
        self.world.bodies[self.tip_body].position().transform_point(self.tip_local)
    }

    /// Tip position in the hub (rotating) frame: `x` radial, `y` in-plane
    /// lateral, `z` out-of-plane \[m\].
    #[must_use]
    pub fn tip_in_hub_frame(&self) -> [f64; 3] {
        let p = self.world.bodies[self.hub].position().inverse_transform_point(self.tip_world());
        [p.x as f64, p.y as f64, p.z as f64]
    }
}
