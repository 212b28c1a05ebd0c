//! `flexhub campbell`: exact flap and edge frequencies of a beam with a
//! section table over a range of rotor speeds (a Campbell diagram as CSV),
//! optionally drawn with its `1P..6P` lines and crossings
//! (`flexhub_comparisons::campbell`).

use crate::cli::{sig15, CliError};
use crate::commands::exact::parse_range_named;
use clap::Args;
use flexhub_comparisons::campbell::Campbell;
use flexhub_exact::SectionBeam;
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
    /// Also draw the diagram, with the 1P..6P lines and a table of their
    /// crossings, to this SVG file.
    #[arg(long)]
    pub svg: Option<std::path::PathBuf>,
    /// Also write the crossings (plane, mode, harmonic, rpm, freq_hz) to
    /// this CSV file.
    #[arg(long)]
    pub crossings: Option<std::path::PathBuf>,
}

/// Prints CSV `rpm,plane,mode,freq_hz`; everything is solved before anything is printed.
pub fn run(args: &CampbellArgs, out: &mut impl Write) -> Result<(), CliError> {
    let beam = SectionBeam::from_file(&args.scene)?;
    let speeds = parse_range_named("rpm", &args.rpm)?;
    let diagram = Campbell::new(&beam, &speeds, args.modes)?;
    if args.svg.is_some() || args.crossings.is_some() {
        let crossings = diagram.crossings(&beam)?;
        if let Some(path) = &args.svg {
            let title = format!("Campbell diagram: {}", args.scene.display());
            diagram.svg(path, &title, &crossings)?;
        }
        if let Some(path) = &args.crossings {
            let mut csv = csv::Writer::from_path(path)?;
            for c in &crossings {
                csv.serialize(c)?;
            }
            csv.flush()?;
        }
    }
    let mut csv = csv::Writer::from_writer(out);
    csv.write_record(["rpm", "plane", "mode", "freq_hz"])?;
    for (i, rpm) in diagram.rpm.iter().enumerate() {
        for c in &diagram.curves {
            csv.write_record([format!("{rpm}"), c.plane.to_string(), c.mode.to_string(), sig15(c.hz[i])])?;
        }
    }
    csv.flush()?;
    Ok(())
}
