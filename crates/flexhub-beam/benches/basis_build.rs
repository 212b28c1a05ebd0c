//! Building a uniform modal beam (`FlexBeamBuilder::build`: the basis'
//! shapes, their integrals, the matrices) in each basis: static (exact
//! non-rotating modes), rotating (exact modes at eta_d = 10) and enriched
//! (Legendre-Ritz static modes plus their centrifugal corrections), 4 and
//! 8 modes per plane, the Kane beam with a tip mass (mu = 0.5).
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexhub_beam::{Basis, FlexBeamBuilder, Model};

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("basis_build_kane_mu0.5");
    group.sample_size(20);
    let bases = [
        ("static", Basis::Static),
        ("rotating", Basis::Rotating { design_eta: 10.0 }),
        ("enriched", Basis::Enriched),
    ];
    for (name, basis) in bases {
        for modes in [4, 8] {
            group.bench_with_input(BenchmarkId::new(name, modes), &modes, |b, &modes| {
                b.iter(|| {
                    FlexBeamBuilder::new(10.0, 1.2, 14000.0)
                        .tip_mass(6.0)
                        .modes(modes)
                        .basis(std::hint::black_box(basis))
                        .model(Model::Stiffened)
                        .build()
                        .expect("builds")
                });
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
