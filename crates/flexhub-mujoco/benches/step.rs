//! Cost of one `mj_step` on the spinning chain (eta = 10, in plane),
//! N = 10, 20, 50, 95, Euler, RK4 and implicit, each at 0.9 of its
//! blow-up stability limit (`stability::BLOWUP_TOL`; the per-step cost does
//! not depend on dt). CPU time per simulated second = time per step / dt;
//! `examples/cost_per_second.rs` prints that table.

use criterion::{criterion_group, criterion_main, Criterion};
use flexhub_exact::Plane;
use flexhub_mujoco::engine::{Data, Integrator, Model};
use flexhub_mujoco::stability::{stability_analysis, BLOWUP_TOL};
use flexhub_mujoco::{ChainModel, ChainSpec};

const ETA: f64 = 10.0;

fn bench(c: &mut Criterion) {
    for integrator in [Integrator::Euler, Integrator::Rk4, Integrator::Implicit] {
        for n in [10, 20, 50, 95] {
            let spec = ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, n, 0.0, 0.0).unwrap())
                .expect("valid spec");
            let limit = stability_analysis(&spec, ETA, integrator, BLOWUP_TOL).expect("limit").dt;
            let spec = spec.with_integrator(integrator).with_timestep(0.9 * limit).expect("valid dt");
            let model = Model::from_xml_str(&spec.to_mjcf().expect("valid spec")).expect("loads");
            let mut data = Data::new(&model);
            data.qvel_mut()[0] = ETA;
            c.bench_function(&format!("mj_step {integrator:?} N={n}"), |b| {
                b.iter(|| data.step().expect("stable"))
            });
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
