//! A loaded scene: the rapier world, its hooked beams, their names, and
//! the stepping loop with one [`Row`] per [`OUTPUT_INTERVAL`].

use crate::build::{
    apply_motor, insert_beam, insert_body, insert_joint, insert_mjcf, skew_warning, MotorAt, Names,
};
use crate::error::{frame_error, joint_name, name_handles, step_message, HandleNames};
use crate::record::Row;
use crate::tables::{checked, finite3, refused, SceneFile};
use crate::SimError;
use flexhub_beam::scene_error::read_scene;
use flexhub_beam::{check_step_budget, Model, SceneError};
use flexhub_check::positive;
use flexhub_rapier::contact::FlexContactSet;
use flexhub_rapier::rapier::prelude::*;
use flexhub_rapier::{FlexBodyError, FlexBodyHandle, FlexBodySet, FlexBodyWarning, StepRate};
use std::path::Path;

/// Time between two output rows \[s\].
pub const OUTPUT_INTERVAL: f64 = 0.01;

/// The default step, half the output interval \[s\].
pub const DEFAULT_DT: f64 = 0.005;

/// The default end time \[s\].
pub const DEFAULT_T_END: f64 = 1.0;

/// A scene built into rapier, ready to step.
pub struct Simulation {
    /// The rapier world (bodies, colliders, joints, gravity, `dt`).
    pub world: PhysicsWorld,
    /// The hooked beams.
    pub beams: FlexBodySet,
    /// The beams' capsules, when any beam has a `collider_radius`.
    pub contacts: Option<FlexContactSet>,
    /// Named bodies, in CSV order (MJCF bodies first, then `[[body]]`).
    pub body_names: Vec<(String, RigidBodyHandle)>,
    /// Named beams, in CSV order.
    pub beam_names: Vec<(String, FlexBodyHandle)>,
    /// The scene's end time \[s\].
    pub t_end: f64,
    /// Joints as messages name them (MJCF names; `[[joint]]`s by their bodies).
    joint_names: Vec<(String, ImpulseJointHandle)>,
    dt: f64,
    steps: u64,
    pub(crate) pending_warnings: Vec<String>,
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("bodies", &self.body_names)
            .field("beams", &self.beam_names)
            .field("dt", &self.dt)
            .field("t_end", &self.t_end)
            .field("time", &self.time())
            .finish_non_exhaustive()
    }
}

/// The output schedule of a run of `dt` to `t_end`: the number of steps,
/// and after which steps a row is written.
///
/// Row `r` (time `r OUTPUT_INTERVAL`) goes to the step nearest its time,
/// `round(r OUTPUT_INTERVAL / dt)`, and the last step always gets one. A
/// `dt` that divides the interval (to the 1e-9 a typed step carries, e.g.
/// `0.00333333333` for 1/300) so gives one row exactly every
/// `OUTPUT_INTERVAL / dt` steps; a `dt` above it (rapier's 1/60) gives one
/// row per step. The `t` column is always the step's own time.
#[derive(Debug, Clone, Copy)]
struct Schedule {
    steps: u64,
    dt: f64,
}

impl Schedule {
    /// The schedule, or the step budget's refusal ([`check_step_budget`]).
    fn new(dt: f64, t_end: f64) -> Result<Self, SimError> {
        let steps = (t_end / dt).round().max(1.0);
        let per_row = (OUTPUT_INTERVAL / dt).max(1.0);
        check_step_budget(per_row, steps / per_row, (dt, t_end)).map_err(|e| SimError::Option {
            name: if e.name == "dt" { "dt" } else { "t-end" },
            message: e.to_string(),
        })?;
        Ok(Self { steps: steps as u64, dt })
    }

    /// Whether the step that ends at step count `n` (from 1) writes a row:
    /// the last step, or the step nearest the time of some row `r >= 1`.
    fn writes_row(&self, n: u64) -> bool {
        if n == self.steps {
            return true;
        }
        // Rows nearest step n: those with r OUTPUT_INTERVAL / dt in [n - 1/2, n + 1/2).
        let per = OUTPUT_INTERVAL / self.dt;
        let first = ((n as f64 - 0.5) / per).ceil().max(1.0);
        (first * per).round() as u64 == n
    }
}

impl Simulation {
    /// Reads, validates and builds the scene at `path` (an MJCF file it
    /// names is read relative to it).
    ///
    /// # Errors
    /// [`SimError::Scene`]: [`SceneError::Io`] if the file cannot be read,
    /// else as [`Simulation::from_toml_str`].
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, SimError> {
        let path = path.as_ref();
        let text = read_scene(path)?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::from_toml_str(&text, base).map_err(|e| e.in_file(path))
    }

    /// Validates and builds a scene; `base` is the folder an `[mjcf]` file
    /// is relative to.
    ///
    /// # Errors
    /// [`SimError::Scene`] ([`SceneError::Invalid`]) with the line, column
    /// and field of malformed TOML, an unknown or missing field, a bad
    /// value, an unknown body name, or a beam the plugin refuses to attach.
    pub fn from_toml_str(text: &str, base: &Path) -> Result<Self, SimError> {
        let file: SceneFile = toml::from_str(text).map_err(|e| SceneError::parse(text, &e))?;
        let mut world = PhysicsWorld::new();
        let (mut names, mut mjcf_gravity, mut joint_names) = (Names::new(), None, Vec::new());
        if let Some(m) = &file.mjcf {
            let (bodies, joints, gravity) = insert_mjcf(text, base, m, &mut world)?;
            (names, mjcf_gravity) = (bodies, Some(gravity));
            joint_names.extend(joints.iter().map(|(n, &h)| (format!("`{n}`"), h)));
            for motor in &m.motor {
                let Some(name) = &motor.joint else {
                    return Err(SceneError::field("mjcf.motor.joint", "an MJCF motor needs `joint`").into());
                };
                let h = joints.get(name.get_ref()).ok_or_else(|| {
                    let mut known: Vec<&String> = joints.keys().collect();
                    known.sort();
                    refused(
                        text,
                        "mjcf.motor.joint",
                        name,
                        format!("no MJCF joint named `{}` (joints: {known:?})", name.get_ref()),
                    )
                })?;
                let joint = world.impulse_joints.get_mut(*h, true).expect("inserted by the loader");
                apply_motor(text, motor, (name.span(), MotorAt::Mjcf), &mut joint.data)?;
            }
        }
        let w = &file.world;
        world.gravity = match &w.gravity {
            Some(g) => {
                let g = finite3(text, g, "world.gravity")?;
                Vector::new(g[0] as Real, g[1] as Real, g[2] as Real)
            }
            None => mjcf_gravity.unwrap_or(world.gravity),
        };
        let dt = w.dt.as_ref().map_or(Ok(DEFAULT_DT), |d| checked(text, d, positive, "world.dt"))?;
        world.integration_parameters.dt = dt as Real;
        let t_end =
            w.t_end.as_ref().map_or(Ok(DEFAULT_T_END), |t| checked(text, t, positive, "world.t_end"))?;
        for b in &file.bodies {
            insert_body(text, b, &mut names, &mut world)?;
        }
        for j in &file.joints {
            let h = insert_joint(text, j, &names, &mut world)?;
            joint_names.push((joint_name(j.body1.get_ref(), j.body2.get_ref()), h));
        }
        let (mut beams, mut contacts, mut beam_names) = (FlexBodySet::new(), None, Vec::new());
        let (mut load_warnings, mut directions_along) = (Vec::new(), Vec::new());
        for e in &file.beams {
            if beam_names.iter().any(|(n, _)| n == e.name.get_ref()) {
                return Err(refused(
                    text,
                    "beam.name",
                    &e.name,
                    format!("a beam named `{}` exists already", e.name.get_ref()),
                )
                .into());
            }
            let (h, along) = insert_beam(text, base, e, &names, &mut world, &mut beams, &mut contacts)?;
            beam_names.push((e.name.get_ref().clone(), h));
            directions_along.extend(along);
            load_warnings.extend(skew_warning(e));
            // (what the section's reader does not apply: an ElastoDyn file's Adj* factors)
            if let Some(file) = &e.section {
                let notes = flexhub_exact::section::scene_notes(&base.join(file.get_ref()));
                load_warnings.extend(notes.into_iter().map(|n| format!("{}: {n}", e.name.get_ref())));
            }
        }
        // A frame the coupled step cannot honour, at its field (the step
        // would refuse it at t = 0; motor warnings come with the rows).
        if let Err(err) = beams.check_joints(&world) {
            let named = HandleNames { bodies: &names, beams: &beam_names, joints: &joint_names };
            let beam = match &err {
                FlexBodyError::FrameOffJointAxis { beam, .. }
                | FlexBodyError::OriginOffJointAxis { beam, .. }
                | FlexBodyError::HostWelded { beam, .. } => beam_names.iter().position(|(_, h)| h == beam),
                _ => None,
            };
            if let (Some((field, message)), Some(k)) = (frame_error(&err, named), beam) {
                let e = &file.beams[k];
                return Err(match (field, &e.origin) {
                    ("axis", _) => refused(text, "beam.axis", &e.axis, message),
                    ("host", _) => refused(text, "beam.host", &e.host, message),
                    (_, Some(origin)) => refused(text, "beam.origin", origin, message),
                    // (the default origin, off a joint whose anchor is elsewhere)
                    (_, None) => refused(text, "beam.origin", &e.name, message),
                }
                .into());
            }
        }
        // (a direction along an axis that is on its joint's axis, or on a
        // host without joints: the direction is what is wrong)
        if let Some(err) = directions_along.into_iter().next() {
            return Err(err.into());
        }
        Ok(Self {
            world,
            beams,
            contacts,
            body_names: names,
            beam_names,
            t_end,
            joint_names,
            dt,
            steps: 0,
            pending_warnings: load_warnings,
        })
    }

    /// The step \[s\].
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Simulated time \[s\] (steps times `dt`).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// Overrides the scene's `dt` (before the first step).
    ///
    /// # Errors
    /// [`SimError::Option`] for a `dt` that is not positive and finite.
    pub fn set_dt(&mut self, dt: f64) -> Result<(), SimError> {
        positive("--dt", dt).map_err(|e| SimError::Option { name: "dt", message: e.to_string() })?;
        self.dt = dt;
        self.world.integration_parameters.dt = dt as Real;
        Ok(())
    }

    /// One step of beams, contacts and rapier.
    ///
    /// # Errors
    /// [`SimError::Step`] with the time and the plugin's error.
    pub fn step(&mut self) -> Result<(), SimError> {
        let result = match &mut self.contacts {
            Some(c) => c.step_world(&mut self.beams, &mut self.world),
            None => self.beams.step_world(&mut self.world),
        };
        let names =
            HandleNames { bodies: &self.body_names, beams: &self.beam_names, joints: &self.joint_names };
        if let Err(source) = result {
            // (the scene's Linear beams, for a Linear divergence's message: only on error, not every step)
            let linear: Vec<&str> = self
                .beam_names
                .iter()
                .filter(|(_, h)| self.beams.get(*h).is_some_and(|b| b.beam().model() == Model::Linear))
                .map(|(n, _)| n.as_str())
                .collect();
            let mut message = step_message(&source, names, &linear);
            let host = match &source {
                FlexBodyError::LargeDeflection { beam, .. } => self.beams.get(*beam).map(|b| b.body()),
                // (the coupled rate, not a beam's own frequency: that limit is the beam's)
                FlexBodyError::StepTooLong { body, what: StepRate::CoupledHubRate, .. }
                | FlexBodyError::NoConvergence { body, .. }
                | FlexBodyError::EffectiveInertiaNotPhysical { body, .. } => Some(*body),
                _ => None,
            };
            message.extend(host.and_then(|h| self.chain_note(h)));
            return Err(SimError::Step { time: self.time(), message, source });
        }
        self.steps += 1;
        for w in self.beams.warnings() {
            let (name, text) = match w {
                FlexBodyWarning::LargeDeflection { beam, ratio, limit } => {
                    let name =
                        self.beam_names.iter().find(|(_, h)| h == beam).map_or("?", |(n, _)| n.as_str());
                    let note =
                        self.beams.get(*beam).and_then(|b| self.chain_note(b.body())).unwrap_or_default();
                    (name, format!("{name}: tip deflection / length {ratio:.3} > {limit}{note}"))
                }
                FlexBodyWarning::MotorGainTooHigh { body, gain, limit_dt, .. } => {
                    let name =
                        self.body_names.iter().find(|(_, h)| h == body).map_or("?", |(n, _)| n.as_str());
                    // (no commas: the text is one CSV field)
                    (name, format!("{name}: joint motor gain per step {gain:.3} > 2 (a motor the coupled step does not fold in: the hub rate's step-to-step error grows {:.2}x per step; dt <= {limit_dt:.3e} s)", gain - 1.0))
                }
                other => ("", name_handles(&other.to_string(), names)),
            };
            if !self.pending_warnings.iter().any(|p| p.starts_with(&format!("{name}:"))) {
                self.pending_warnings.push(text);
            }
        }
        Ok(())
    }

    /// For a step error or a deflection warning on `host` when it is
    /// jointed to another dynamic body: the known cause to look at first
    /// (no commas: a CSV field), else `None`.
    fn chain_note(&self, host: RigidBodyHandle) -> Option<String> {
        if !self.world.bodies.get(host)?.is_dynamic() {
            return None;
        }
        let other = self.world.impulse_joints.attached_joints(host).find_map(|(b1, b2, _, j)| {
            let other = if b1 == host { b2 } else { b1 };
            (j.data.is_enabled() && self.world.bodies.get(other)?.is_dynamic()).then_some(other)
        })?;
        let name = |h: RigidBodyHandle| {
            self.body_names.iter().find(|(_, b)| *b == h).map_or("?".to_string(), |(n, _)| format!("`{n}`"))
        };
        Some(format!(
            " (its host {} is jointed to the dynamic body {}: on a host jointed into a chain the beam \
             exchanges its momenta with the articulated response of the dynamic bodies impulse-jointed to \
             it (at most 8 of them): see flexhub-rapier's theory page on chains)",
            name(host),
            name(other)
        ))
    }

    /// Runs to `t_end` \[s\] (the step count nearest `t_end / dt`, at
    /// least one), handing `out` the row at `t = 0`, one per
    /// [`OUTPUT_INTERVAL`] at the step nearest its time (one per step when
    /// `dt` is longer), and one after the last step.
    ///
    /// # Errors
    /// [`SimError::Option`] for a `t_end` that is not positive, or a run
    /// of more than [`flexhub_beam::SPINUP_MAX_STEPS`] steps (the spin-up's
    /// budget, [`check_step_budget`]: naming `--dt` if one row alone takes
    /// more, else `--t-end`), before any row; [`SimError::Step`]; whatever
    /// `out` returns.
    pub fn run(
        &mut self,
        t_end: f64,
        mut out: impl FnMut(&Row) -> Result<(), SimError>,
    ) -> Result<(), SimError> {
        positive("--t-end", t_end).map_err(|e| SimError::Option { name: "t-end", message: e.to_string() })?;
        let schedule = Schedule::new(self.dt, t_end)?;
        out(&self.row())?;
        for n in 1..=schedule.steps {
            self.step()?;
            if schedule.writes_row(n) {
                out(&self.row())?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The steps after which rows are written, for `dt` to `t_end`.
    fn rows(dt: f64, t_end: f64) -> Vec<u64> {
        let s = Schedule::new(dt, t_end).expect("within budget");
        (1..=s.steps).filter(|&n| s.writes_row(n)).collect()
    }

    #[test]
    fn a_dividing_step_writes_one_row_every_interval() {
        assert_eq!(rows(0.005, 0.05), (1..=5).map(|r| 2 * r).collect::<Vec<_>>());
        assert_eq!(rows(0.01, 0.03), vec![1, 2, 3]);
        assert_eq!(rows(1e-3, 0.02), vec![10, 20]);
        // 1/300 typed to 11 digits: still every third step, for 1e5 rows.
        let r = rows(0.003_333_333_33, 1000.0);
        assert_eq!(r.len(), 100_000);
        assert!(r.iter().enumerate().all(|(i, &n)| n == 3 * (i as u64 + 1)));
    }

    #[test]
    fn a_step_above_the_interval_writes_every_step() {
        assert_eq!(rows(1.0 / 60.0, 1.0), (1..=60).collect::<Vec<_>>());
        assert_eq!(rows(0.025, 0.1), vec![1, 2, 3, 4]);
    }

    #[test]
    fn other_steps_write_at_the_step_nearest_each_row_and_at_the_end() {
        // dt = 0.003: rows 0.01, 0.02, 0.03 nearest steps 3 (0.009), 7 (0.021), 10; the end 11 (0.033).
        assert_eq!(rows(0.003, 0.033), vec![3, 7, 10, 11]);
        // t_end below one interval: one step, one row.
        assert_eq!(rows(0.005, 0.005), vec![1]);
    }
}
