//! Time per rapier step of a spinning link chain, N = 10 .. 200 links
//! (in-plane, eta = 5, nondimensional dt = 1e-3, hub on a constant spin).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexhub_chain::{ChainSpec, Plane, Section};
use flexhub_rapier_chain::{RapierChain, SpinProfile};

fn chain_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("rapier_chain_step");
    group.sample_size(20);
    for n in [10usize, 20, 50, 100, 200] {
        let spec = ChainSpec::nondimensional(Plane::InPlane, n, 0.0, 0.0).expect("valid spec");
        let mut chain = RapierChain::from_spec(&spec.with_section(Section::Line)).expect("valid chain");
        chain.set_hub_rate(5.0);
        chain.set_hinge_velocities(&vec![1e-3; n]);
        let spin = SpinProfile::Constant { omega: 5.0 };
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| chain.step(1e-3, &spin).expect("finite"));
        });
    }
    group.finish();
}

criterion_group!(benches, chain_step);
criterion_main!(benches);
