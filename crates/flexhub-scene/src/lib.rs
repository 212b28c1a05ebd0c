//! rapier scenes with hooked flexhub beams, described in TOML: what
//! `flexhub simulate SCENE.toml` runs, for Rust users too.
//!
//! A scene holds rigid bodies (`[[body]]`: shape, density or mass, pose,
//! velocity, dynamic / kinematic / fixed), joints (`[[joint]]`: fixed,
//! revolute, spherical; revolute motors with velocity or position targets,
//! limits), gravity and the step (`[world]`), beams (`[[beam]]`: host body,
//! frame, modes, model, basis, damping, capsule colliders; their physical
//! properties are the beam crate's own `[beam.properties]` table), or a
//! rigid part from an MJCF file (`[mjcf]`, read by `rapier3d-mjcf`, with
//! `[[mjcf.motor]]` on its named joints) with beams on its named bodies.
//! The format, field by field, is in `docs/simulate.md` of the workspace
//! and in the [`tables`] types; `models/scenes/` holds five scenes.
//!
//! ```
//! use flexhub_scene::Simulation;
//! let scene = r#"
//! [world]
//! t_end = 0.05
//!
//! [[body]]
//! name = "ground"
//! type = "fixed"
//!
//! [[body]]
//! name = "hub"
//! shape = "ball"
//! radius = 0.3
//! density = 2000.0
//! angvel = [0.0, 2.0, 0.0]
//! gyroscopic = false
//!
//! [[joint]]
//! type = "revolute"
//! body1 = "ground"
//! body2 = "hub"
//! axis = [0.0, 1.0, 0.0]
//!
//! [[beam]]
//! name = "blade"
//! host = "hub"
//! axis = [0.0, 1.0, 0.0]       # the beam's base z: the spin axis
//! direction = [1.0, 0.0, 0.0]  # along the beam
//! [beam.properties]
//! length = 5.0
//! rho_a = 10.0
//! ei = 1.0e6
//! hub_radius = 0.3
//! "#;
//! let mut sim = Simulation::from_toml_str(scene, std::path::Path::new("."))?;
//! let mut rows = Vec::new();
//! let t_end = sim.t_end;
//! sim.run(t_end, |row| Ok(rows.push(row.clone())))?;
//! assert_eq!(rows.len(), 6); // t = 0, 0.01, ..., 0.05
//! let droop = rows.last().unwrap().tips[0][2]; // out of plane, down under gravity
//! assert!(droop < 0.0 && droop > -0.05, "{droop}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

mod build;
mod error;
pub mod record;
mod simulation;
pub mod tables;

pub use error::SimError;
pub use record::{Row, BEAM_COLUMNS, BODY_COLUMNS};
pub use simulation::{Simulation, DEFAULT_DT, DEFAULT_T_END, OUTPUT_INTERVAL};
