//! A loaded scene: the rapier world, its hooked beams, their names, and
//! the stepping loop with one [`Row`] per [`OUTPUT_INTERVAL`].

use crate::build::{apply_motor, insert_beam, insert_body, insert_joint, insert_mjcf, Names};
use crate::error::name_handles;
use crate::record::Row;
use crate::tables::{checked, finite3, refused, SceneFile};
use crate::SimError;
use flexhub_beam::scene_error::read_scene;
use flexhub_beam::{check_step_budget, SceneError};
use flexhub_check::positive;
use flexhub_rapier::contact::FlexContactSet;
use flexhub_rapier::rapier::prelude::*;
use flexhub_rapier::{FlexBodyHandle, FlexBodySet, FlexBodyWarning};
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

/// The step as a whole number of steps per output interval, or why not.
fn steps_per_row(dt: f64) -> Result<u64, &'static str> {
    let k = (OUTPUT_INTERVAL / dt).round();
    if k >= 1.0 && ((k * dt - OUTPUT_INTERVAL) / OUTPUT_INTERVAL).abs() <= 1e-9 {
        Ok(k as u64)
    } else {
        Err("must divide the 0.01 s output interval (0.01 / dt a whole number: 0.01, 0.005, 0.0025, 0.002, ...)")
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
        let (mut names, mut mjcf_gravity) = (Names::new(), None);
        if let Some(m) = &file.mjcf {
            let (bodies, joints, gravity) = insert_mjcf(text, base, m, &mut world)?;
            (names, mjcf_gravity) = (bodies, Some(gravity));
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
                apply_motor(text, motor, name.span(), &mut joint.data)?;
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
        if let Some(d) = &w.dt {
            steps_per_row(dt).map_err(|m| refused(text, "world.dt", d, m))?;
        }
        world.integration_parameters.dt = dt as Real;
        let t_end =
            w.t_end.as_ref().map_or(Ok(DEFAULT_T_END), |t| checked(text, t, positive, "world.t_end"))?;
        for b in &file.bodies {
            insert_body(text, b, &mut names, &mut world)?;
        }
        for j in &file.joints {
            insert_joint(text, j, &names, &mut world)?;
        }
        let (mut beams, mut contacts, mut beam_names) = (FlexBodySet::new(), None, Vec::new());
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
            let h = insert_beam(text, base, e, &names, &mut world, &mut beams, &mut contacts)?;
            beam_names.push((e.name.get_ref().clone(), h));
        }
        Ok(Self {
            world,
            beams,
            contacts,
            body_names: names,
            beam_names,
            t_end,
            dt,
            steps: 0,
            pending_warnings: Vec::new(),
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
    /// [`SimError::Option`] for a `dt` that is not positive or does not
    /// divide the output interval.
    pub fn set_dt(&mut self, dt: f64) -> Result<(), SimError> {
        positive("--dt", dt).map_err(|e| SimError::Option { name: "dt", message: e.to_string() })?;
        steps_per_row(dt).map_err(|m| SimError::Option { name: "dt", message: m.to_string() })?;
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
        result.map_err(|source| SimError::Step {
            time: self.time(),
            message: name_handles(&source.to_string(), &self.body_names, &self.beam_names),
            source,
        })?;
        self.steps += 1;
        for w in self.beams.warnings() {
            let (name, text) = match w {
                FlexBodyWarning::LargeDeflection { beam, ratio, limit } => {
                    let name =
                        self.beam_names.iter().find(|(_, h)| h == beam).map_or("?", |(n, _)| n.as_str());
                    (name, format!("{name}: tip deflection / length {ratio:.3} > {limit}"))
                }
                FlexBodyWarning::MotorGainTooHigh { body, gain, limit_dt, .. } => {
                    let name =
                        self.body_names.iter().find(|(_, h)| h == body).map_or("?", |(n, _)| n.as_str());
                    // (no commas: the text is one CSV field)
                    (name, format!("{name}: joint motor gain per step {gain:.3} > 2 (hub rate alternates; dt <= {limit_dt:.3e} s)"))
                }
                other => ("", name_handles(&other.to_string(), &self.body_names, &self.beam_names)),
            };
            if !self.pending_warnings.iter().any(|p| p.starts_with(&format!("{name}:"))) {
                self.pending_warnings.push(text);
            }
        }
        Ok(())
    }

    /// Runs to `t_end` \[s\], handing `out` the row at `t = 0` and one per
    /// [`OUTPUT_INTERVAL`].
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
        let per_row =
            steps_per_row(self.dt).map_err(|m| SimError::Option { name: "dt", message: m.to_string() })?;
        let rows = (t_end / OUTPUT_INTERVAL).round();
        check_step_budget(per_row as f64, rows, (self.dt, t_end)).map_err(|e| SimError::Option {
            name: if e.name == "dt" { "dt" } else { "t-end" },
            message: e.to_string(),
        })?;
        let rows = rows as u64;
        out(&self.row())?;
        for _ in 0..rows {
            for _ in 0..per_row {
                self.step()?;
            }
            out(&self.row())?;
        }
        Ok(())
    }
}
