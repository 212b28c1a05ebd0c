//! One solve of omega_1..omega_5, for instruction counts under callgrind
//! (immune to the machine's load, unlike the criterion benches):
//!
//! ```text
//! cargo build --release -p flexhub-exact --example solve_once
//! valgrind --tool=callgrind target/release/examples/solve_once CASE ETA
//! ```
//!
//! `CASE` is `uniform` (the uniform solver, alpha = mu = 0, out-of-plane),
//! `uniform_table` (the section solver on a uniform table), `taper` (the
//! bench's 50-station taper) or `nrel5mw` (the blade at 12.1 rpm, flap;
//! `ETA` ignored). Prints the frequencies and the method of each. An
//! optional third argument `REPS` repeats the solve (for CPU time by
//! `/usr/bin/time`, less sensitive to the load than criterion's wall time).
use flexhub_exact::{frequencies, nonuniform, Method, Plane, Problem, Section, SectionBeam, SectionProblem};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map_or("uniform", String::as_str);
    let eta: f64 = args.get(2).map_or(Ok(10.0), |s| s.parse())?;
    let reps: usize = args.get(3).map_or(Ok(1), |s| s.parse())?;
    for _ in 1..reps {
        std::hint::black_box(solve(case, eta)?);
    }
    let (omega, method) = solve(case, eta)?;
    println!("{omega:?} {method:?}");
    Ok(())
}

/// The frequencies and methods of `case` at `eta` (module docs).
fn solve(case: &str, eta: f64) -> Result<(Vec<f64>, Vec<Method>), Box<dyn std::error::Error>> {
    let section = |s: &Section| SectionProblem::new(Plane::OutOfPlane, eta, 0.0, 0.0, s);
    let (omega, method) = match case {
        "uniform" => {
            let s = frequencies(&Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0)?, 5)?;
            (s.omega, s.method)
        }
        "uniform_table" => {
            let s = nonuniform::frequencies(&section(&Section::uniform(1.0, 1.0, 1.0)?)?, 5)?;
            (s.omega, s.method)
        }
        "taper" => {
            let taper = Section::sampled(50, |x| {
                let b = 1.0 - 0.6 * x;
                (b, b * b * b, 2.0 * b * b * b)
            })?;
            let s = nonuniform::frequencies(&section(&taper)?, 5)?;
            (s.omega, s.method)
        }
        "nrel5mw" => {
            // Read once: the repeats time the solve, not the file.
            static BLADE: std::sync::OnceLock<SectionProblem> = std::sync::OnceLock::new();
            let p = match BLADE.get() {
                Some(p) => p,
                None => {
                    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
                    let blade = SectionBeam::from_file(&dir.join("nrel5mw_blade.toml"))?;
                    let p = blade.problem(Plane::OutOfPlane, 12.1 * std::f64::consts::TAU / 60.0)?;
                    BLADE.get_or_init(|| p)
                }
            };
            let s = nonuniform::frequencies(p, 5)?;
            (s.omega, s.method)
        }
        other => return Err(format!("unknown case {other}").into()),
    };
    Ok((omega, method))
}
