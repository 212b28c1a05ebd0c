//! Cost of one `mj_step` on the spinning chain, N = 10, 20, 50, 95, with
//! Euler and RK4 at the default time step (a quarter of Euler's limit).
//! CPU time per simulated second = time per step / dt.

use criterion::{criterion_group, criterion_main, Criterion};
use flexhub_exact::Plane;
use flexhub_mujoco::engine::{Data, Integrator, Model};
use flexhub_mujoco::ChainSpec;

fn bench(c: &mut Criterion) {
    for integrator in [Integrator::Euler, Integrator::Rk4] {
        for n in [10, 20, 50, 95] {
            let spec = ChainSpec::nondimensional(Plane::InPlane, n, 0.0, 0.0)
                .expect("valid spec")
                .with_integrator(integrator);
            let model = Model::from_xml_str(&spec.to_mjcf().expect("valid spec")).expect("loads");
            let mut data = Data::new(&model);
            data.qvel_mut()[0] = 5.0;
            c.bench_function(&format!("mj_step {integrator:?} N={n}"), |b| {
                b.iter(|| data.step().expect("stable"))
            });
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
