//! `flexhub campbell`: flap and edge frequencies of a beam with a section
//! table over a range of rotor speeds (a Campbell diagram as CSV), exact
//! or of the modal beam, optionally drawn with its `1P..6P` lines and
//! crossings (`flexhub_comparisons::campbell`).

use crate::cli::{sig15, CliError};
use crate::commands::exact::parse_range_named;
use clap::{Args, ValueEnum};
use flexhub_beam::campbell::{Campbell, CampbellModel, Solver};
use flexhub_beam::{Model, Plane};
use std::io::Write;

/// `flexhub campbell`.
#[derive(Debug, Args)]
pub struct CampbellArgs {
    /// Scene file: a beam with a section table (e.g. models/nrel5mw_blade.toml) or a uniform
    /// beam (e.g. models/kane.toml); the tables of other commands in it are left to them.
    pub scene: std::path::PathBuf,
    /// Rotor speeds as START:STOP:COUNT in rpm (COUNT equally spaced values, both ends included;
    /// ascending: 0 <= START < STOP, or START = STOP with COUNT = 1).
    #[arg(long, default_value = "0:20:21", allow_hyphen_values = true)]
    pub rpm: String,
    /// Number of modes per plane, 1..=10 (the modal beam: at most --n; above the n/2 of each plane
    /// a table with differing planes holds, a warning).
    #[arg(long, default_value_t = 3)]
    pub modes: usize,
    /// Which model gives the frequencies.
    #[arg(long, value_enum, default_value_t = CampbellModelArg::Exact)]
    pub model: CampbellModelArg,
    /// Assumed modes of the modal beam (linear, stiffened; default 8), shared by both planes: when
    /// the table's flap-to-edge ratio varies along the span, half come from each plane.
    #[arg(long)]
    pub n: Option<usize>,
    /// Also draw the diagram, with the 1P..6P lines and a table of their
    /// crossings, to this SVG file (its name must end in .svg).
    #[arg(long)]
    pub svg: Option<std::path::PathBuf>,
    /// Also write the crossings (plane, mode, harmonic, rpm, freq_hz) to
    /// this CSV file.
    #[arg(long)]
    pub crossings: Option<std::path::PathBuf>,
}

/// `campbell --model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CampbellModelArg {
    /// The exact solver of the table.
    Exact,
    /// The modal beam without geometric stiffness (static basis).
    Linear,
    /// The modal beam with the centrifugal geometric stiffness (static basis).
    Stiffened,
}

/// Modes per plane of the modal beam unless `--n` says otherwise.
const DEFAULT_N: usize = 8;

fn model(args: &CampbellArgs) -> Result<CampbellModel, CliError> {
    if let Some(n) = args.n.filter(|&n| n == 0 || n > flexhub_beam::MAX_BASIS) {
        return Err(CliError::Argument {
            name: "n",
            reason: format!("{n} assumed modes: must be in 1..=64"),
        });
    }
    let modal = |model| CampbellModel::Modal { model, n: args.n.unwrap_or(DEFAULT_N) };
    match args.model {
        CampbellModelArg::Exact if args.n.is_some() => Err(CliError::Argument {
            name: "n",
            reason: "only meaningful with --model linear or stiffened".into(),
        }),
        CampbellModelArg::Exact => Ok(CampbellModel::Exact),
        CampbellModelArg::Linear => Ok(modal(Model::Linear)),
        CampbellModelArg::Stiffened => Ok(modal(Model::Stiffened)),
    }
}

/// The exact solver's `eta` range in the CLI's words: the first speed of
/// `speeds` and the plane whose `eta` (root units) is above
/// [`flexhub_exact::MAX_ETA`], and the highest speed the beam allows.
fn eta_out_of_range(beam: &flexhub_exact::SectionBeam, speeds: &[f64]) -> Option<CliError> {
    let to_rad_s = std::f64::consts::TAU / 60.0;
    let limit = |p: Plane| flexhub_exact::MAX_ETA * beam.frequency_scale(p) / to_rad_s;
    let top = limit(Plane::OutOfPlane).min(limit(Plane::InPlane));
    speeds.iter().find_map(|&rpm| {
        flexhub_beam::campbell::PLANES.iter().find_map(|&(plane, name)| {
            let eta = rpm * to_rad_s / beam.frequency_scale(plane);
            (eta > flexhub_exact::MAX_ETA).then(|| CliError::Argument {
                name: "rpm",
                reason: format!(
                    "at {rpm} rpm the {name} plane's spin is eta = {} (Omega sqrt(rhoA l^4 / EI) with the \
                     table's root values), outside the exact solver's validated range 0..={}: this beam allows \
                     --rpm up to {} rpm",
                    sig15(eta),
                    flexhub_exact::MAX_ETA,
                    sig15(top)
                ),
            })
        })
    })
}

/// Prints CSV `rpm,plane,mode,freq_hz`; everything is solved before anything is printed.
pub fn run(args: &CampbellArgs, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(path) =
        args.svg.as_ref().filter(|p| !p.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg")))
    {
        return Err(CliError::Argument {
            name: "svg",
            reason: format!(
                "`{}`: the diagram is written as SVG; give a file name ending in .svg",
                path.display()
            ),
        });
    }
    let beam = crate::cli::section_scene(&args.scene)?;
    let speeds = parse_range_named("rpm", &args.rpm)?;
    if speeds.windows(2).any(|w| w[1] <= w[0]) {
        return Err(CliError::Argument {
            name: "rpm",
            reason: format!("`{}`: the speeds must ascend (START < STOP, or COUNT = 1)", args.rpm),
        });
    }
    let solver = Solver::new(&beam, model(args)?)?;
    let diagram = Campbell::new(&solver, &speeds, args.modes).map_err(|e| match e {
        // (the library's advice names its Rust API; say it in the CLI's words)
        flexhub_beam::BeamError::LinearDivergence { .. } => CliError::Argument {
            name: "model",
            reason: "the Linear model has no in-plane frequency at some of these speeds (it diverges above its \
                     first edge frequency, the model's documented failure): use --model stiffened, or a lower --rpm"
                .into(),
        },
        flexhub_beam::BeamError::Exact(flexhub_exact::ExactError::InvalidParameter(p)) if p.name == "eta" => {
            eta_out_of_range(&beam, &speeds).unwrap_or_else(|| p.into())
        }
        e => e.into(),
    })?;
    let held = [Plane::OutOfPlane, Plane::InPlane].map(|p| solver.modes_held(p));
    if args.modes > held[0].min(held[1]) {
        eprintln!(
            "flexhub: warning: the modal beam's {} modes hold the first {} flap and {} edge modes of this table \
             (its planes differ: half come from each); the modes above are far less accurate: use --n {} for --modes {}",
            args.n.unwrap_or(DEFAULT_N),
            held[0],
            held[1],
            2 * args.modes,
            args.modes
        );
    }
    if args.svg.is_some() || args.crossings.is_some() {
        let crossings = diagram.crossings(&solver)?;
        if let Some(path) = &args.svg {
            let title = format!("Campbell diagram: {}", args.scene.display());
            flexhub_comparisons::campbell::svg(&diagram, path, &title, &crossings)?;
        }
        if let Some(path) = &args.crossings {
            let mut csv = csv::Writer::from_path(path)?;
            if crossings.is_empty() {
                // No row to take the header from: write it (the
                // `Crossing` fields, as serialised).
                csv.write_record(["plane", "mode", "harmonic", "rpm", "freq_hz"])?;
            }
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
