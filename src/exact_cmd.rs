//! `flexhub exact` and `flexhub shape`.

use crate::cli::{parse_range, sig15, CliError, ExactArgs, ShapeArgs};
use flexhub_exact::{frequencies, mode_shape, Problem};
use std::io::Write;

pub fn exact(args: &ExactArgs, out: &mut impl Write) -> Result<(), CliError> {
    let m = &args.model;
    let mut csv = csv::Writer::from_writer(out);
    match (&args.eta_range, args.eta) {
        (Some(range), _) => {
            let etas = parse_range(range)?;
            // Validate everything before printing anything.
            let problems = etas
                .iter()
                .map(|&eta| Problem::new(m.plane, eta, m.alpha, m.mu))
                .collect::<Result<Vec<_>, _>>()?;
            csv.write_record(["eta", "mode", "omega"])?;
            for p in &problems {
                let sp = frequencies(p, args.modes)?;
                for (k, w) in sp.omega.iter().enumerate() {
                    csv.write_record([sig15(p.eta), (k + 1).to_string(), sig15(*w)])?;
                }
            }
        }
        (None, Some(eta)) => {
            let p = Problem::new(m.plane, eta, m.alpha, m.mu)?;
            let sp = frequencies(&p, args.modes)?;
            csv.write_record(["mode", "omega"])?;
            for (k, w) in sp.omega.iter().enumerate() {
                csv.write_record([(k + 1).to_string(), sig15(*w)])?;
            }
        }
        (None, None) => unreachable!("clap requires --eta or --eta-range"),
    }
    csv.flush()?;
    Ok(())
}

pub fn shape(args: &ShapeArgs, out: &mut impl Write) -> Result<(), CliError> {
    let m = &args.model;
    if args.points < 2 || args.points > 1_000_000 {
        return Err(CliError::Argument {
            name: "points",
            reason: format!("must be in 2..=1000000, got {}", args.points),
        });
    }
    let p = Problem::new(m.plane, args.eta, m.alpha, m.mu)?;
    let shape = mode_shape(&p, args.mode)?;
    let mut csv = csv::Writer::from_writer(out);
    csv.write_record(["xi", "phi"])?;
    for i in 0..args.points {
        let xi = i as f64 / (args.points - 1) as f64;
        csv.write_record([sig15(xi), sig15(shape.phi(xi))])?;
    }
    csv.flush()?;
    Ok(())
}
