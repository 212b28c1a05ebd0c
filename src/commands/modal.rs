//! `flexhub modal`: eigen-analysis at constant spin, of the modal beam or
//! of the reference beam linearised about its steady spin.

use super::only_with;
use crate::cli::{sig15, CliError, ModelArgs};
use crate::values::{BasisArg, ModelArg};
use clap::Args;
use flexhub_beam::{modal_eigen, modal_eigen_section, ModalRequest, Model};
use flexhub_exact::Problem;
use flexhub_reference::{DEFAULT_EA_RATIO, DEFAULT_ELEMENTS};
use std::io::Write;
use std::path::PathBuf;

/// `flexhub modal`.
#[derive(Debug, Args)]
pub struct ModalArgs {
    /// The beam model.
    #[arg(long, value_enum)]
    pub model: ModelArg,
    /// The assumed modes (modal beams).
    #[arg(long, value_enum, default_value_t = BasisArg::Static)]
    pub basis: BasisArg,
    /// Number of assumed modes in the basis (modal beams; required for them).
    #[arg(long)]
    pub n: Option<usize>,
    #[command(flatten)]
    pub model_args: ModelArgs,
    /// Rotation parameter eta.
    #[arg(long, allow_negative_numbers = true)]
    pub eta: f64,
    /// How many eigenvalues to print (default: all n; the reference beam: 4).
    #[arg(long)]
    pub modes: Option<usize>,
    /// Design eta of the rotating basis (default: --eta).
    #[arg(long, allow_negative_numbers = true)]
    pub design_eta: Option<f64>,
    /// Elements of the reference beam (default 16).
    #[arg(long)]
    pub elements: Option<usize>,
    /// K = EA l^2 / EI of the reference beam (default 1e7, nearly inextensible) or of the
    /// second-order beam (default: inextensible; its frequencies about the stretched steady spin;
    /// converged on `--basis polynomial`).
    #[arg(long, allow_negative_numbers = true)]
    pub ea_ratio: Option<f64>,
    /// Axial shapes of the extensible second-order beam (default 6; with --ea-ratio).
    #[arg(long)]
    pub axial_modes: Option<usize>,
    /// A beam with a section table (a TOML scene, e.g. models/nrel5mw_blade.toml): the
    /// reference beam's elements or the modal beam's matrices (linear, stiffened,
    /// second-order; on the table's own static, rotating or enriched modes) integrated from
    /// the table; hub radius and tip mass from the scene (not --alpha, --mu); --eta,
    /// --design-eta and the frequencies in the root's units sqrt(EI_0 / (rhoA_0 l^4)).
    #[arg(long)]
    pub section: Option<PathBuf>,
}

/// Eigenvalues printed for the reference beam unless `--modes` says otherwise.
const REFERENCE_MODES: usize = 4;

pub fn run(args: &ModalArgs, out: &mut impl Write) -> Result<(), CliError> {
    // The range every model is checked in against the exact solver (as
    // `exact`, `--design-eta` and the spin-ups).
    if args.eta > flexhub_exact::MAX_ETA {
        return Err(flexhub_check::ParamError::rule(
            "eta",
            args.eta,
            "is above 1000, past the range the models are checked in against the exact solver",
        )
        .into());
    }
    let rows = match args.model.beam_model() {
        Some(model) => beam_rows(args, model)?,
        None => reference_rows(args)?,
    };
    let mut csv = csv::Writer::from_writer(out);
    csv.write_record(["mode", "omega", "sigma"])?;
    for (k, (omega, sigma)) in rows.iter().enumerate() {
        csv.write_record([(k + 1).to_string(), sig15(*omega), sig15(*sigma)])?;
    }
    csv.flush()?;
    Ok(())
}

/// `(omega, sigma)` of the modal beam.
fn beam_rows(args: &ModalArgs, model: Model) -> Result<Vec<(f64, f64)>, CliError> {
    only_with("elements", args.elements.is_some(), "reference")?;
    if model != Model::SecondOrder {
        only_with("ea-ratio", args.ea_ratio.is_some(), "reference or second-order")?;
    }
    only_with(
        "axial-modes",
        args.axial_modes.is_some() && args.ea_ratio.is_none(),
        "second-order --ea-ratio",
    )?;
    let n = args.n.ok_or(CliError::Argument {
        name: "n",
        reason: "the number of assumed modes is required for the modal beams".into(),
    })?;
    if n == 0 || n > flexhub_beam::MAX_BASIS {
        return Err(CliError::Argument {
            name: "n",
            reason: format!("{n} assumed modes: must be in 1..=64"),
        });
    }
    let modes = args.modes.unwrap_or(n);
    if modes == 0 || modes > n {
        return Err(CliError::Argument {
            name: "modes",
            reason: format!("{modes}: must be in 1..=n = 1..={n}"),
        });
    }
    let basis = args.basis.basis(args.design_eta, args.eta)?;
    let mut req = ModalRequest::new(args.model_args.plane.into(), args.eta);
    req.model = model;
    req.basis = basis;
    req.n = n;
    req.alpha = args.model_args.alpha;
    req.mu = args.model_args.mu;
    req.modes = modes;
    req.ea_ratio = args.ea_ratio;
    if let Some(m) = args.axial_modes {
        req.axial_modes = m;
    }
    if let Some(path) = &args.section {
        args.model_args.none_beside_a_section()?;
        let table = crate::cli::section_scene(path)?;
        return Ok(modal_eigen_section(&req, &table)?.iter().map(|e| (e.omega, e.sigma)).collect());
    }
    Ok(modal_eigen(&req)?.iter().map(|e| (e.omega, e.sigma)).collect())
}

/// `(omega, sigma)` of the reference beam about its steady spin.
fn reference_rows(args: &ModalArgs) -> Result<Vec<(f64, f64)>, CliError> {
    only_with(
        "n",
        args.n.is_some(),
        "linear, stiffened or second-order (the reference beam takes --elements)",
    )?;
    only_with(
        "design-eta",
        args.design_eta.is_some(),
        "linear, stiffened or second-order and --basis rotating",
    )?;
    only_with("basis", args.basis != BasisArg::Static, "the modal beams (linear, stiffened, second-order)")?;
    only_with("axial-modes", args.axial_modes.is_some(), "second-order --ea-ratio")?;
    let m = &args.model_args;
    let elements = args.elements.unwrap_or(DEFAULT_ELEMENTS);
    let ea_ratio = args.ea_ratio.unwrap_or(DEFAULT_EA_RATIO);
    let count = args.modes.unwrap_or(REFERENCE_MODES);
    let modes = if let Some(path) = &args.section {
        m.none_beside_a_section()?;
        let problem = crate::cli::section_scene(path)?.problem_at_eta(m.plane.into(), args.eta)?;
        flexhub_reference::modal_section(&problem, elements, ea_ratio, count)?
    } else {
        let problem = Problem::new(m.plane.into(), args.eta, m.alpha, m.mu)?;
        flexhub_reference::modal(&problem, elements, ea_ratio, count)?
    };
    Ok(modes.iter().map(|e| (e.omega, e.sigma)).collect())
}
