//! `flexhub campbell`: exact flap and edge frequencies of a beam with a
//! section table over a range of rotor speeds (a Campbell diagram as CSV).

use crate::cli::{sig15, CliError};
use crate::commands::exact::parse_range_named;
use clap::Args;
use flexhub_exact::{Plane, SectionBeam};
use std::io::Write;

/// `flexhub campbell`.
#[derive(Debug, Args)]
pub struct CampbellArgs {
    /// Scene file (TOML with a section table, e.g. models/nrel5mw_blade.toml).
    pub scene: std::path::PathBuf,
    /// Rotor speeds as START:STOP:COUNT in rpm (COUNT equally spaced values, both ends included; >= 0).
    #[arg(long, default_value = "0:20:21", allow_hyphen_values = true)]
    pub rpm: String,
    /// Number of modes per plane, 1..=10.
    #[arg(long, default_value_t = 3)]
    pub modes: usize,
}

/// Plane names of the CSV: `flap` = out of the plane of rotation, `edge` = in it.
const PLANES: [(Plane, &str); 2] = [(Plane::OutOfPlane, "flap"), (Plane::InPlane, "edge")];

/// Prints CSV `rpm,plane,mode,freq_hz`; everything is solved before anything is printed.
pub fn run(args: &CampbellArgs, out: &mut impl Write) -> Result<(), CliError> {
    let beam = SectionBeam::from_file(&args.scene)?;
    let speeds = parse_range_named("rpm", &args.rpm)?;
    let mut rows = Vec::with_capacity(speeds.len() * 2 * args.modes);
    for &rpm in &speeds {
        let spin = flexhub_check::non_negative("rpm", rpm)? * std::f64::consts::TAU / 60.0;
        for (plane, name) in PLANES {
            for (k, hz) in beam.frequencies_hz(plane, spin, args.modes)?.into_iter().enumerate() {
                rows.push([format!("{rpm}"), name.to_string(), (k + 1).to_string(), sig15(hz)]);
            }
        }
    }
    let mut csv = csv::Writer::from_writer(out);
    csv.write_record(["rpm", "plane", "mode", "freq_hz"])?;
    for row in rows {
        csv.write_record(row)?;
    }
    csv.flush()?;
    Ok(())
}
