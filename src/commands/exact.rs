//! `flexhub exact`: exact natural frequencies, at one eta or over a sweep.

use crate::cli::{sig15, CliError, ModelArgs};
use clap::Args;
use flexhub_exact::{frequencies, nonuniform, Problem};
use std::io::Write;
use std::path::PathBuf;

/// `flexhub exact`.
#[derive(Debug, Args)]
pub struct ExactArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Rotation parameter eta = Omega sqrt(rhoA l^4 / EI), in [0, 1000].
    #[arg(
        long,
        allow_negative_numbers = true,
        required_unless_present = "eta_range",
        conflicts_with = "eta_range"
    )]
    pub eta: Option<f64>,
    /// Sweep of eta as START:STOP:COUNT (COUNT >= 1 equally spaced values, both ends included).
    #[arg(long)]
    pub eta_range: Option<String>,
    /// Number of modes, 1..=10.
    #[arg(long, default_value_t = 3)]
    pub modes: usize,
    /// A beam with a section table (a TOML scene, e.g. models/nrel5mw_blade.toml): its exact
    /// non-uniform frequencies (the certified compound solver); hub radius and tip mass from
    /// the scene (not --alpha, --mu); --eta and the frequencies in the root's units
    /// sqrt(EI_0 / (rhoA_0 l^4)) of the plane's stiffness, as `flexhub modal --section`.
    #[arg(long)]
    pub section: Option<PathBuf>,
}

pub fn run(args: &ExactArgs, out: &mut impl Write) -> Result<(), CliError> {
    let m = &args.model;
    let etas = match (&args.eta_range, args.eta) {
        (Some(range), _) => parse_range(range)?,
        (None, Some(eta)) => vec![eta],
        (None, None) => unreachable!("clap requires --eta or --eta-range"),
    };
    let table = match &args.section {
        Some(path) => {
            m.none_beside_a_section()?;
            Some(crate::cli::section_scene(path)?)
        }
        None => None,
    };
    // Every problem is validated, and every spectrum solved, before anything is printed.
    let spectra = etas
        .iter()
        .map(|&eta| -> Result<Vec<f64>, CliError> {
            Ok(match &table {
                Some(t) => {
                    nonuniform::frequencies(&t.problem_at_eta(m.plane.into(), eta)?, args.modes)?.omega
                }
                None => frequencies(&Problem::new(m.plane.into(), eta, m.alpha, m.mu)?, args.modes)?.omega,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut csv = csv::Writer::from_writer(out);
    if args.eta_range.is_some() {
        csv.write_record(["eta", "mode", "omega"])?;
    } else {
        csv.write_record(["mode", "omega"])?;
    }
    for (eta, omega) in etas.iter().zip(&spectra) {
        for (k, w) in omega.iter().enumerate() {
            let (mode, w) = ((k + 1).to_string(), sig15(*w));
            if args.eta_range.is_some() {
                csv.write_record([sig15(*eta), mode, w])?;
            } else {
                csv.write_record([mode, w])?;
            }
        }
    }
    csv.flush()?;
    Ok(())
}

/// Parses `START:STOP:COUNT` (of `--eta-range`) into the list of values.
pub fn parse_range(text: &str) -> Result<Vec<f64>, CliError> {
    parse_range_named("eta-range", text)
}

/// [`parse_range`] for the option `name`: `COUNT` equally spaced values
/// from `START` to `STOP`, both ends included.
pub fn parse_range_named(name: &'static str, text: &str) -> Result<Vec<f64>, CliError> {
    let bad = |reason: String| CliError::Argument { name, reason };
    let parts: Vec<&str> = text.split(':').collect();
    let [a, b, n] = parts.as_slice() else {
        return Err(bad(format!("`{text}` is not START:STOP:COUNT")));
    };
    let num = |t: &str| -> Result<f64, CliError> {
        let v: f64 = t.trim().parse().map_err(|_| bad(format!("`{t}` is not a number")))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(bad(format!("`{t}` is not finite")))
        }
    };
    let (start, stop) = (num(a)?, num(b)?);
    let count: usize = n.trim().parse().map_err(|_| bad(format!("COUNT `{n}` is not a positive integer")))?;
    if count == 0 || count > 100_000 {
        return Err(bad(format!("COUNT must be in 1..=100000, got {count}")));
    }
    if count == 1 {
        return if start == stop { Ok(vec![start]) } else { Err(bad("COUNT = 1 needs START = STOP".into())) };
    }
    Ok((0..count)
        .map(|i| {
            let t = i as f64 / (count - 1) as f64;
            if i == count - 1 {
                stop
            } else {
                start + (stop - start) * t
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_include_both_ends() {
        assert_eq!(parse_range("0:10:3").unwrap(), vec![0.0, 5.0, 10.0]);
        assert_eq!(parse_range("2:2:1").unwrap(), vec![2.0]);
        for bad in ["0:10", "a:1:2", "0:1:0", "0:1:-3", "0:inf:3", "0:1:2:3", "1:2:1"] {
            assert!(parse_range(bad).is_err(), "{bad}");
        }
    }
}
