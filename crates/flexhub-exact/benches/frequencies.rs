//! Time for omega_1..omega_5 at several eta (alpha = mu = 0, out-of-plane).
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexhub_exact::{frequencies, Plane, Problem};

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("omega_1_to_5");
    group.sample_size(10);
    for &eta in &[1.0, 10.0, 20.0, 100.0, 1000.0] {
        let p = Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0).expect("valid");
        group.bench_with_input(BenchmarkId::from_parameter(eta), &p, |b, p| {
            b.iter(|| frequencies(std::hint::black_box(p), 5).expect("solves"));
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
