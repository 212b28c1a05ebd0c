//! `flexhub chain`: frequencies of a rigid-link chain in an engine.

use crate::cli::{sig15, CliError, ModelArgs};
use crate::values::{EngineArg, MethodArg};
use clap::Args;
use flexhub_chain::{ChainSpec, Section as LinkSection};
use flexhub_mujoco::{chain_frequencies, ChainModel, Method, MujocoError};
use std::io::Write;
use std::path::PathBuf;

/// `flexhub chain`.
#[derive(Debug, Args)]
pub struct ChainArgs {
    /// Engine.
    #[arg(long, value_enum)]
    pub engine: EngineArg,
    /// Number of links N.
    #[arg(long)]
    pub links: usize,
    #[command(flatten)]
    pub model_args: ModelArgs,
    /// Rotation parameter eta.
    #[arg(long, allow_negative_numbers = true)]
    pub eta: f64,
    /// Number of modes.
    #[arg(long, default_value_t = 3)]
    pub modes: usize,
    /// MuJoCo: `linearise` (eigenvalues of mjd_transitionFD about steady spin) or `fit`
    /// (spectrum of a simulated free vibration, 80 time units, Hann window, refined peak).
    /// rapier: always the linearised step map at steady spin, each mode identified by its shape
    /// against the exact mode (the report's rapier chain runs the same code); `fit` is refused.
    #[arg(long, value_enum, default_value_t = MethodArg::Linearise)]
    pub method: MethodArg,
    /// A beam with a section table (a TOML scene, e.g. models/nrel5mw_blade.toml): each link's
    /// mass, inertia and spring from the table; hub radius and tip mass from the scene (not
    /// --alpha, --mu); --eta and the frequencies in the root's units sqrt(EI_0 / (rhoA_0 l^4)).
    #[arg(long)]
    pub section: Option<PathBuf>,
}

/// The chain of the arguments: the nondimensional uniform one of
/// `--alpha`, `--mu`, or the physical one of the `--section` scene (the
/// engines take and give `eta` and frequencies in the chain's time scale,
/// the table's root values: the section problem's units).
fn chain_spec(args: &ChainArgs) -> Result<ChainSpec, CliError> {
    let m = &args.model_args;
    let plane = m.plane.into();
    let Some(path) = &args.section else {
        return Ok(ChainSpec::nondimensional(plane, args.links, m.alpha, m.mu).map_err(MujocoError::from)?);
    };
    m.none_beside_a_section()?;
    let beam = crate::cli::section_scene(path)?;
    Ok(ChainSpec::from_section_beam(plane, args.links, &beam).map_err(MujocoError::from)?)
}

pub fn run(args: &ChainArgs, out: &mut impl Write) -> Result<(), CliError> {
    let omega = match args.engine {
        EngineArg::Mujoco => {
            let method = match args.method {
                MethodArg::Linearise => Method::Linearise,
                MethodArg::Fit => Method::FIT,
            };
            let spec = ChainModel::new(chain_spec(args)?)?;
            chain_frequencies(&spec, args.eta, args.modes, method)?
        }
        // The rapier chain is always linearised: `fit` is MuJoCo's alone.
        EngineArg::Rapier if args.method == MethodArg::Fit => {
            return Err(CliError::Argument {
                name: "method",
                reason: "`fit` is MuJoCo's; the rapier chain is always linearised (its step map at steady \
                         spin, each mode identified by its shape): drop --method, or use --engine mujoco"
                    .into(),
            })
        }
        EngineArg::Rapier => {
            let spec = chain_spec(args)?.with_section(LinkSection::Line);
            let settings = flexhub_rapier_chain::LinearSettings::default();
            flexhub_rapier_chain::chain_frequencies(&spec, args.eta, args.modes, &settings)?
        }
    };
    let mut csv = csv::Writer::from_writer(out);
    csv.write_record(["mode", "omega"])?;
    for (k, w) in omega.iter().enumerate() {
        csv.write_record([(k + 1).to_string(), sig15(*w)])?;
    }
    csv.flush()?;
    Ok(())
}
