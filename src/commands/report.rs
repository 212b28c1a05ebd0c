//! `flexhub report`: regenerate the comparisons report.

use crate::cli::CliError;
use clap::Args;

/// `flexhub report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Output folder.
    #[arg(long, default_value = "comparisons/report")]
    pub out: std::path::PathBuf,
    /// Fewer points and shorter runs (about two minutes), for CI.
    #[arg(long)]
    pub quick: bool,
    /// No progress bars.
    #[arg(long)]
    pub no_progress: bool,
    /// Also rewrite this file's headline block (between the markers of
    /// `flexhub_comparisons::headline`) from the new report's CSVs.
    #[arg(long)]
    pub readme: Option<std::path::PathBuf>,
    /// Do not run the report: only rewrite `--readme`'s headline from the
    /// report already in `--out`.
    #[arg(long, requires = "readme")]
    pub headline_only: bool,
}

pub fn run(args: &ReportArgs) -> Result<(), CliError> {
    let mut options = flexhub_comparisons::ReportOptions::new(&args.out, args.quick);
    options.progress = !args.no_progress;
    if !args.headline_only {
        flexhub_comparisons::run(&options)?;
    }
    if let Some(readme) = &args.readme {
        let block = flexhub_comparisons::headline::readme_block(&args.out)?;
        let text = std::fs::read_to_string(readme)?;
        std::fs::write(readme, flexhub_comparisons::headline::splice(&text, &block)?)?;
    }
    Ok(())
}
