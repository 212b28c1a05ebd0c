//! CPU time per simulated second of the spinning chain (eta = 10, in
//! plane): time per `mj_step` (median of 5 batches, each at least 0.2 s of
//! steps) divided by the largest stable dt, both by the strict criterion
//! (rho <= 1 + 1e-6) and the blow-up boundary (rho <= 1 + 1e-2). Time is
//! nondimensional (units of sqrt(rhoA l^4 / EI)); for the Kane beam that
//! unit is 0.926 s.
//!
//! `cargo run --release -p flexhub-mujoco --example cost_per_second [N...]`

use std::time::Instant;

use flexhub_mujoco::engine::{Data, Model};
use flexhub_mujoco::stability::{stability_analysis, BLOWUP_TOL, RADIUS_TOL};
use flexhub_mujoco::ChainModel;

mod support;

const ETA: f64 = 10.0;

fn time_per_step(spec: &ChainModel) -> Result<f64, Box<dyn std::error::Error>> {
    let model = Model::from_xml_str(&spec.to_mjcf()?)?;
    let mut data = Data::new(&model);
    data.qvel_mut()[0] = ETA;
    let mut batches = Vec::new();
    let mut n = 1000u32;
    while batches.len() < 5 {
        let t0 = Instant::now();
        for _ in 0..n {
            data.step()?;
        }
        let el = t0.elapsed().as_secs_f64();
        if el < 0.2 {
            n *= 2;
            continue;
        }
        batches.push(el / f64::from(n));
    }
    batches.sort_by(f64::total_cmp);
    Ok(batches[2])
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    support::print_header(&[
        "N",
        "integrator",
        "us/step",
        "dt blow-up",
        "CPU s per sim. unit (blow-up dt)",
        "dt strict",
        "CPU s per sim. unit (strict dt)",
    ]);
    for n in support::link_counts()? {
        for integ in support::INTEGRATORS {
            let spec = support::chain(n)?;
            let loose = stability_analysis(&spec, ETA, integ, BLOWUP_TOL)?.dt;
            let strict = stability_analysis(&spec, ETA, integ, RADIUS_TOL)?.dt;
            let step = time_per_step(&spec.with_integrator(integ).with_timestep(0.9 * loose)?)?;
            println!(
                "| {n} | {integ:?} | {:.2} | {loose:.4e} | {:.3e} | {strict:.4e} | {:.3e} |",
                step * 1e6,
                step / loose,
                step / strict
            );
        }
    }
    Ok(())
}
