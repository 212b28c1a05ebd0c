//! `flexhub spinup`: a scene's spin-up in any of the models.

use crate::cli::{sig15, CliError};
use crate::values::{BasisArg, SpinupModelArg};
use clap::Args;
use flexhub_beam::{Model, Plane, Scene, SpinUpRow, DEFLECTION_HARD_LIMIT};
use flexhub_chain::{ChainError, ChainSpec, Section};
use flexhub_comparisons::families::hooked::experiments::hook_spinup;
use flexhub_mujoco::{ChainModel, MujocoError};
use flexhub_rapier_chain::RapierChainError;
use flexhub_reference::{ReferenceBeam, DEFAULT_EA_RATIO, DEFAULT_ELEMENTS};
use std::io::Write;

/// Links of a chain model unless `--links`.
const DEFAULT_LINKS: usize = 32;
/// Modes per plane of a modal beam unless `--modes`.
const DEFAULT_MODES: usize = 4;

/// `flexhub spinup`.
#[derive(Debug, Args)]
pub struct SpinupArgs {
    /// The model that runs the spin-up.
    #[arg(long, value_enum)]
    pub model: SpinupModelArg,
    /// Links of a chain model (mujoco, rapier-chain) (default 32).
    #[arg(long)]
    pub links: Option<usize>,
    /// Scene file (TOML).
    #[arg(long, default_value = "models/kane.toml")]
    pub scene: std::path::PathBuf,
    /// Final spin rate Omega_s in rad/s (default: the scene's).
    #[arg(long, allow_negative_numbers = true)]
    pub omega_s: Option<f64>,
    /// End time in seconds (default: the scene's).
    #[arg(long, allow_negative_numbers = true)]
    pub t_end: Option<f64>,
    /// Time step in seconds, at most the 0.01 s output interval; rounded down to a divisor of it.
    #[arg(long, default_value_t = 0.001, allow_negative_numbers = true)]
    pub dt: f64,
    /// Assumed modes per plane of the modal beams (linear, stiffened, second-order,
    /// rapier-hook) (default 4).
    #[arg(long)]
    pub modes: Option<usize>,
    /// The assumed modes of the modal beams (linear, stiffened, second-order); `polynomial`
    /// is the converging basis of `second-order --ea-ratio`.
    #[arg(long, value_enum, default_value_t = BasisArg::Static)]
    pub basis: BasisArg,
    /// Design eta of `--basis rotating` (default: the final spin rate's eta,
    /// Omega_s sqrt(rhoA l^4 / EI)).
    #[arg(long, allow_negative_numbers = true)]
    pub design_eta: Option<f64>,
    /// Elements of the reference beam (default 16).
    #[arg(long)]
    pub elements: Option<usize>,
    /// K = EA l^2 / EI of the reference beam (default 1e7, nearly inextensible) or of the
    /// second-order beam (default: inextensible).
    #[arg(long, allow_negative_numbers = true)]
    pub ea_ratio: Option<f64>,
}

pub fn run(args: &SpinupArgs, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(spinup) = flexhub_beam::scene::section_spinup(&args.scene)? {
        return run_table(args, spinup, out);
    }
    let mut scene = Scene::from_path(&args.scene)?;
    if let Some(w) = args.omega_s {
        scene.spinup.omega_s = flexhub_check::non_negative("omega-s", w)?;
    }
    let t_end = args.t_end.unwrap_or(scene.spinup.t_end);
    check_dt(args.dt)?;
    let extensible = matches!(args.model, SpinupModelArg::SecondOrder | SpinupModelArg::Reference);
    super::only_with("ea-ratio", args.ea_ratio.is_some() && !extensible, "second-order or reference")?;
    let planar = matches!(
        args.model,
        SpinupModelArg::Mujoco | SpinupModelArg::RapierChain | SpinupModelArg::RapierHook
    );
    let modal = matches!(
        args.model,
        SpinupModelArg::Linear | SpinupModelArg::Stiffened | SpinupModelArg::SecondOrder
    );
    super::only_with("basis", args.basis != BasisArg::Static && !modal, "linear, stiffened or second-order")?;
    let chain = matches!(args.model, SpinupModelArg::Mujoco | SpinupModelArg::RapierChain);
    let reference = matches!(args.model, SpinupModelArg::Reference);
    let modal_or_hook = modal || matches!(args.model, SpinupModelArg::RapierHook);
    super::only_with("links", args.links.is_some() && !chain, "mujoco or rapier-chain")?;
    super::only_with("elements", args.elements.is_some() && !reference, "reference")?;
    super::only_with(
        "modes",
        args.modes.is_some() && !modal_or_hook,
        "linear, stiffened, second-order or rapier-hook",
    )?;
    let (links, modes) = (args.links.unwrap_or(DEFAULT_LINKS), args.modes.unwrap_or(DEFAULT_MODES));
    super::only_with("design-eta", args.design_eta.is_some() && !modal, "linear, stiffened or second-order")?;
    if planar && scene.spinup.has_gravity() {
        return Err(CliError::Argument {
            name: "scene",
            reason: "its [spinup] gravity is not modelled by the link chains or the hooked driver; \
                     use --model linear, stiffened, second-order or reference"
                .into(),
        });
    }
    // Each model's own spin-up, as the report's families call it: one
    // profile (the scene's), one clock and sub-step rule, one row type.
    let profile = scene.profile();
    let rows = match args.model {
        SpinupModelArg::Mujoco => {
            let spec = ChainModel::new(scene_chain(&scene, links).map_err(MujocoError::from)?)?;
            // `dt` if it is below the chain's stability-derived default step.
            let dt = flexhub_check::positive("dt", args.dt)?.min(spec.default_timestep());
            flexhub_mujoco::spinup(&spec.with_timestep(dt)?, &profile, t_end)?
        }
        SpinupModelArg::RapierChain => {
            let chain = scene_chain(&scene, links).map_err(RapierChainError::from)?;
            let chain = chain.with_section(Section::Line);
            flexhub_rapier_chain::spinup(&chain, &profile, args.dt, t_end)?
        }
        SpinupModelArg::RapierHook => hook_spinup(&scene, Model::Stiffened, args.dt, t_end, modes)?,
        SpinupModelArg::Linear => modal_spinup(args, &scene, Model::Linear, t_end)?,
        SpinupModelArg::Stiffened => modal_spinup(args, &scene, Model::Stiffened, t_end)?,
        SpinupModelArg::SecondOrder => modal_spinup(args, &scene, Model::SecondOrder, t_end)?,
        SpinupModelArg::Reference => ReferenceBeam::new(scene.beam)
            .elements(args.elements.unwrap_or(DEFAULT_ELEMENTS))
            .ea_ratio(args.ea_ratio.unwrap_or(DEFAULT_EA_RATIO))
            .gravity(scene.spinup.gravity)
            .spinup(&profile, args.dt, t_end)?,
    };
    write_rows(&rows, scene.beam.length, out)
}

/// Refuses a step above the output interval.
fn check_dt(dt: f64) -> Result<(), CliError> {
    let interval = flexhub_beam::spinup::SPINUP_OUTPUT_INTERVAL;
    if dt > interval {
        // Rounding 0.5 s "down" to the 0.01 s interval would be a 50 times
        // smaller step than asked for, silently.
        return Err(CliError::Argument {
            name: "dt",
            reason: format!(
                "{dt} s is above the {interval} s output interval, the largest step a spin-up takes \
                 (`flexhub simulate` steps a scene at its own dt)"
            ),
        });
    }
    Ok(())
}

/// The spin-up of a scene whose beam is a section table (`[beam]` +
/// `[section]` + `[spinup]`): the table's modal beam
/// ([`flexhub_beam::SectionBuilder`] on the table's own modes, as
/// `campbell --model` and `advise` build it) under the scene's profile
/// and gravity ([`flexhub_beam::spinup_of`]). The link chains, the hooked
/// driver and the reference beam take a uniform `[beam]` only.
fn run_table(
    args: &SpinupArgs,
    mut spinup: flexhub_beam::scene::SceneSpinup,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let model =
        match args.model {
            SpinupModelArg::Linear => Model::Linear,
            SpinupModelArg::Stiffened => Model::Stiffened,
            SpinupModelArg::SecondOrder => Model::SecondOrder,
            _ => return Err(CliError::Argument {
                name: "model",
                reason:
                    "the scene's beam is a section table, whose spin-up runs on its modal beam: use --model \
                         linear, stiffened or second-order (the link chains, the hooked driver and the \
                         reference beam take a uniform `[beam]`)"
                        .into(),
            }),
        };
    if args.ea_ratio.is_some() {
        return Err(CliError::Argument {
            name: "ea-ratio",
            reason: "a section table's modal beam is inextensible; --ea-ratio needs a uniform `[beam]`"
                .into(),
        });
    }
    super::only_with("links", args.links.is_some(), "mujoco or rapier-chain")?;
    super::only_with("elements", args.elements.is_some(), "reference")?;
    if let Some(w) = args.omega_s {
        spinup.omega_s = flexhub_check::non_negative("omega-s", w)?;
    }
    let t_end = args.t_end.unwrap_or(spinup.t_end);
    check_dt(args.dt)?;
    let table = crate::cli::section_scene(&args.scene)?;
    let builder = flexhub_beam::SectionBuilder::new(&table);
    let final_eta = spinup.omega_s * builder.parameters().time_scale();
    let beam = builder
        .modes(args.modes.unwrap_or(DEFAULT_MODES))
        .model(model)
        .basis(args.basis.basis(args.design_eta, final_eta)?)
        .allow_divergence(true)
        .build()?;
    let profile = flexhub_beam::SpinProfile::KaneSpinUp { omega_s: spinup.omega_s, t_s: spinup.t_s };
    let rows = flexhub_beam::spinup_of(beam, &profile, spinup.gravity, args.dt, t_end)?;
    write_rows(&rows, table.length(), out)
}

/// The rows as CSV, after a warning on stderr for a tip past the hard
/// limit (the Linear model's divergence, kept as the demonstration: the
/// other models refuse such a tip).
fn write_rows(rows: &[SpinUpRow], length: f64, out: &mut impl Write) -> Result<(), CliError> {
    let past = rows.iter().find(|r| r.tip_inplane.hypot(r.tip_outofplane) / length > DEFLECTION_HARD_LIMIT);
    if let Some(r) = past {
        eprintln!(
            "flexhub: warning: from t = {:.2} s the tip deflection is {:.3e} beam lengths: \
             past tip / length = {DEFLECTION_HARD_LIMIT}, the Linear model has diverged (its documented failure \
             above the first bending frequency); the rows after it are not physical",
            r.t,
            r.tip_inplane.hypot(r.tip_outofplane) / length
        );
    }
    let mut csv = csv::Writer::from_writer(out);
    csv.write_record(["t", "tip_inplane", "tip_axial", "tip_outofplane"])?;
    for r in rows {
        let t = format!("{:.2}", r.t);
        csv.write_record([t, sig15(r.tip_inplane), sig15(r.tip_axial), sig15(r.tip_outofplane)])?;
    }
    csv.flush()?;
    Ok(())
}

/// The spin-up of a modal beam: the scene's, with `--modes`, `--basis`
/// (a rotating one designed at the final spin rate unless `--design-eta`)
/// and, for the second-order model, `--ea-ratio`.
fn modal_spinup(
    args: &SpinupArgs,
    scene: &Scene,
    model: Model,
    t_end: f64,
) -> Result<Vec<SpinUpRow>, CliError> {
    let final_eta = scene.spinup.omega_s * scene.beam.time_scale();
    let basis = args.basis.basis(args.design_eta, final_eta)?;
    let mut builder =
        scene.beam_builder().modes(args.modes.unwrap_or(DEFAULT_MODES)).model(model).basis(basis);
    if let Some(k) = args.ea_ratio {
        builder = builder.ea_ratio(k);
    }
    Ok(flexhub_beam::spinup_with(scene, builder, args.dt, t_end)?)
}

/// The scene's beam as an in-plane chain of `links` links.
fn scene_chain(scene: &Scene, links: usize) -> Result<ChainSpec, ChainError> {
    let b = &scene.beam;
    ChainSpec::physical(Plane::InPlane, links, b.length, b.rho_a, b.ei, b.hub_radius, b.tip_mass)
}
