//! What a simulation reports at each output time: the [`Row`] (momenta
//! about the world origin, energy, tip deflections, body states,
//! warnings) and its CSV column names.

use crate::simulation::Simulation;
use flexhub_beam::BaseMotion;
use flexhub_rapier::convert::{iso, vec_in, world_inertia};
use flexhub_rapier::rapier::dynamics::RigidBody;
use nalgebra::Vector3;

/// The per-body columns, after `NAME.` (position of the body's origin,
/// its rotation quaternion, the linear velocity of its centre of mass and
/// its angular velocity; world frame, SI units).
pub const BODY_COLUMNS: [&str; 13] =
    ["x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz"];

/// The per-beam columns, after `NAME.` (tip deflection in the beam's base
/// frame \[m\]: along the beam, in the plane normal to the base `z`, along `z`).
pub const BEAM_COLUMNS: [&str; 3] = ["tip_axial", "tip_inplane", "tip_outofplane"];

/// One output row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Time \[s\].
    pub t: f64,
    /// Total linear momentum of the bodies and beams, world \[kg m/s\].
    pub linear_momentum: [f64; 3],
    /// Total angular momentum about the world origin, world \[kg m^2/s\].
    pub angular_momentum: [f64; 3],
    /// Kinetic + elastic + gravitational energy \[J\] (module docs of [`Simulation::row`]).
    pub energy: f64,
    /// Per beam (scene order): tip deflection `[axial, inplane, outofplane]` \[m\], base frame.
    pub tips: Vec<[f64; 3]>,
    /// Per named body: [`BODY_COLUMNS`].
    pub bodies: Vec<[f64; 13]>,
    /// Warnings since the previous row (empty when none).
    pub warnings: Vec<String>,
}

impl Row {
    /// The CSV fields of the row, in [`Simulation::header`]'s order
    /// (numbers in Rust's shortest round-trip form, `t` rounded to the
    /// nanosecond; warnings joined by `; `).
    #[must_use]
    pub fn fields(&self) -> Vec<String> {
        let mut f = vec![((self.t * 1e9).round() / 1e9).to_string()];
        f.extend(self.linear_momentum.iter().chain(&self.angular_momentum).map(f64::to_string));
        f.push(self.energy.to_string());
        f.extend(self.tips.iter().flatten().map(f64::to_string));
        f.extend(self.bodies.iter().flatten().map(f64::to_string));
        f.push(self.warnings.join("; "));
        f
    }
}

/// A rigid body's momenta about the world origin and its energy (kinetic
/// and gravitational, `-m g . c`).
fn rigid(rb: &RigidBody, g: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, f64) {
    if rb.is_fixed() {
        return (Vector3::zeros(), Vector3::zeros(), 0.0);
    }
    let m = f64::from(rb.mass());
    let (c, v, w) = (vec_in(rb.center_of_mass()), vec_in(rb.linvel()), vec_in(rb.angvel()));
    let iw = world_inertia(rb) * w;
    let p = v * m;
    (p, c.cross(&p) + iw, 0.5 * (m * v.norm_squared() + w.dot(&iw)) - m * g.dot(&c))
}

impl Simulation {
    /// The CSV column names: `t`, the momenta, `energy`, per beam
    /// [`BEAM_COLUMNS`], per body [`BODY_COLUMNS`], `warnings`.
    #[must_use]
    pub fn header(&self) -> Vec<String> {
        let mut h: Vec<String> = ["t", "linear_momentum_x", "linear_momentum_y", "linear_momentum_z"]
            .into_iter()
            .chain(["angular_momentum_x", "angular_momentum_y", "angular_momentum_z", "energy"])
            .map(str::to_string)
            .collect();
        for (name, _) in &self.beam_names {
            h.extend(BEAM_COLUMNS.iter().map(|c| format!("{name}.{c}")));
        }
        for (name, _) in &self.body_names {
            h.extend(BODY_COLUMNS.iter().map(|c| format!("{name}.{c}")));
        }
        h.push("warnings".to_string());
        h
    }

    /// The state now, with the warnings gathered since the last row.
    ///
    /// Momenta: a dynamic body carrying beams gives the plugin's momenta of
    /// it plus its beams, [`flexhub_rapier::FlexBodySet::momentum`] (the
    /// quantity its step conserves); every other non-fixed body rapier's
    /// (the rigid beams are folded into dynamic hosts), plus, on a
    /// kinematic host, each beam's: its rigid part (the undeformed line of
    /// mass moving with the host) and its elastic part, the beam's
    /// [`flexhub_beam::FlexBeam::elastic_momenta`] at its host's angular
    /// velocity, rotated to the world and moved to the origin.
    /// Energy: rapier's kinetic energy of the bodies, `-m g . c` of the
    /// bodies, and per beam the plugin's elastic energy on a dynamic host
    /// ([`flexhub_rapier::FlexBody::elastic_energy`], with the beam's
    /// gravity load), or the beam's energy in its base frame
    /// ([`flexhub_beam::FlexBeam::jacobi_energy`]) on a kinematic or fixed
    /// host, whose drive does work (no conservation there).
    #[must_use]
    pub fn row(&mut self) -> Row {
        let g = vec_in(self.world.gravity);
        let (mut p, mut l, mut energy) = (Vector3::zeros(), Vector3::zeros(), 0.0);
        for (h, rb) in self.world.bodies.iter() {
            let (dp, dl, e) = rigid(rb, &g);
            // A dynamic host's momenta are the plugin's (host plus beams).
            let hosted = rb.is_dynamic().then(|| self.beams.momentum(h, &self.world.bodies)).flatten();
            let (dp, dl) = hosted.unwrap_or((dp, dl));
            (p, l, energy) = (p + dp, l + dl, energy + e);
        }
        let mut tips = Vec::with_capacity(self.beam_names.len());
        for &(_, h) in &self.beam_names {
            let b = &self.beams[h];
            tips.push(b.beam().tip_deflection());
            let Some(rb) = self.world.bodies.get(b.body()) else { continue };
            if rb.is_dynamic() {
                // (its momenta are in its host's, above)
                energy += b.elastic_energy();
                continue;
            }
            let base = iso(rb.position()) * iso(b.frame());
            let w = base.rotation.inverse() * vec_in(rb.angvel());
            let em = b.beam().elastic_momenta(&w);
            let motion = BaseMotion::constant_spin(w).with_gravity(base.rotation.inverse() * g);
            energy += b.beam().jacobi_energy(&motion);
            let lin = base.rotation * em.linear;
            p += lin;
            l += base.rotation * em.angular + base.translation.vector.cross(&lin);
            // The undeformed beam's rigid motion with its host (only a
            // dynamic host holds it in its mass): a line of mass along
            // the base x, its mass, first and second moments about the
            // base origin o moving at v_o = v_c + w x (o - c).
            if !rb.is_fixed() {
                let m = b.beam().matrices();
                let (o, e) = (base.translation.vector, base.rotation * Vector3::x());
                let w = vec_in(rb.angvel());
                let v_o = vec_in(rb.linvel()) + w.cross(&(o - vec_in(rb.center_of_mass())));
                let rigid = v_o * m.total_mass + w.cross(&e) * m.first_moment;
                p += rigid;
                l += o.cross(&rigid)
                    + e.cross(&v_o) * m.first_moment
                    + e.cross(&w.cross(&e)) * m.second_moment;
            }
        }
        let bodies = self.body_names.iter().map(|&(_, h)| body_state(&self.world.bodies[h])).collect();
        Row {
            t: self.time(),
            linear_momentum: p.into(),
            angular_momentum: l.into(),
            energy,
            tips,
            bodies,
            warnings: std::mem::take(&mut self.pending_warnings),
        }
    }
}

fn body_state(rb: &RigidBody) -> [f64; 13] {
    let pose = iso(rb.position());
    let (t, q) = (pose.translation.vector, pose.rotation);
    let (v, w) = (vec_in(rb.linvel()), vec_in(rb.angvel()));
    [t.x, t.y, t.z, q.w, q.i, q.j, q.k, v.x, v.y, v.z, w.x, w.y, w.z]
}
