//! `flexhub simulate`: runs a rapier scene with hooked beams described in
//! TOML (`flexhub_scene`), one CSV row per 0.01 s.

use crate::cli::CliError;
use clap::Args;
use flexhub_scene::{SimError, Simulation};
use std::io::Write;

/// `flexhub simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Scene file (TOML, e.g. models/scenes/rotor_y_up.toml; format in crates/flexhub-scene/README.md).
    pub scene: std::path::PathBuf,
    /// End time in seconds (overrides the scene's `world.t_end`).
    #[arg(long, allow_negative_numbers = true)]
    pub t_end: Option<f64>,
    /// Step in seconds (overrides the scene's `world.dt`); any positive step: rows at the step nearest each 0.01 s, every step above 0.01 s.
    #[arg(long, allow_negative_numbers = true)]
    pub dt: Option<f64>,
}

pub fn run(args: &SimulateArgs, out: &mut impl Write) -> Result<(), CliError> {
    let mut sim = Simulation::from_path(&args.scene)?;
    if let Some(dt) = args.dt {
        sim.set_dt(dt)?;
    }
    let t_end = args.t_end.unwrap_or(sim.t_end);
    let mut csv = csv::Writer::from_writer(out);
    // The header goes out with the first row, once the run's options are
    // checked: a refused `--t-end` leaves no header-only CSV.
    let mut header = Some(sim.header());
    let mut failure = None;
    let result = sim.run(t_end, |row| {
        let first = header.take().map_or(Ok(()), |h| csv.write_record(h));
        first.and_then(|()| csv.write_record(row.fields())).map_err(|e| {
            let message = e.to_string();
            failure = Some(e);
            SimError::Output(message)
        })
    });
    if let Some(e) = failure {
        return Err(e.into());
    }
    result?;
    csv.flush()?;
    Ok(())
}
