//! Building a modal beam, 4 and 8 modes per plane:
//! - `section_build_nrel5mw`: from a section table (`SectionBuilder::build`:
//!   the table's piecewise Ritz model (288 functions on the blade's 48
//!   pieces) with its tension weights, its eigen-solves for the table's own
//!   modes of each plane, the projected matrices, the planes' whitening),
//!   the NREL 5 MW blade's 49 stations;
//! - `section_build_nrel5mw_dense`: the same blade refined to 20017
//!   stations by linear interpolation (417 per piece: the same columns,
//!   its own 48 pieces kept as the model's), where the build's quadrature
//!   runs over every station (measured on the CLI: `campbell --model
//!   stiffened` 0.08 s CPU at 49 stations, 0.20 at 4801, 0.57 at 20017;
//!   `advise` 5.4 s, 11.0, 29.3 s: linear, about 1.2 ms per station);
//! - `basis_build_kane_mu0.5`: a uniform beam (`FlexBeamBuilder::build`:
//!   the basis' shapes, their integrals, the matrices) in each basis, static
//!   (exact non-rotating modes), rotating (exact modes at eta_d = 10) and
//!   enriched (Legendre-Ritz static modes plus their centrifugal
//!   corrections), the Kane beam with a tip mass (mu = 0.5).
use criterion::{criterion_group, criterion_main, BenchmarkGroup, BenchmarkId, Criterion};
use flexhub_beam::{Basis, FlexBeam, FlexBeamBuilder, Model, SectionBuilder};
use flexhub_exact::{Plane, Section, SectionBeam};

/// Times `build(modes)` for 4 and 8 modes under the id `name/modes`.
fn over_modes(
    group: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    build: impl Fn(usize) -> FlexBeam,
) {
    for modes in [4, 8] {
        group.bench_with_input(BenchmarkId::new(name, modes), &modes, |b, &modes| {
            b.iter(|| build(std::hint::black_box(modes)));
        });
    }
}

/// `section` with every piece cut into `per` equal ones, the columns
/// interpolated linearly (the same piecewise-linear section).
fn refined(section: &Section, per: usize) -> Section {
    let (x, m) = (section.stations(), section.mass());
    let (f, e) = (section.stiffness(Plane::OutOfPlane), section.stiffness(Plane::InPlane));
    let mut cols: [Vec<f64>; 4] = Default::default();
    for j in 0..x.len() - 1 {
        for i in 0..per {
            let t = i as f64 / per as f64;
            for (col, c) in cols.iter_mut().zip([x, m, f, e]) {
                col.push(c[j] + t * (c[j + 1] - c[j]));
            }
        }
    }
    for (col, c) in cols.iter_mut().zip([x, m, f, e]) {
        col.push(c[c.len() - 1]);
    }
    let [xs, ms, fs, es] = cols;
    Section::new(xs, ms, fs, es).expect("a valid table")
}

fn bench(c: &mut Criterion) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    let blade = SectionBeam::from_file(&dir.join("nrel5mw_blade.toml")).expect("reads");
    let mut group = c.benchmark_group("section_build_nrel5mw");
    group.sample_size(20);
    over_modes(&mut group, "stiffened", |modes| {
        SectionBuilder::new(&blade).modes(modes).model(Model::Stiffened).build().expect("builds")
    });
    group.finish();
    let dense =
        SectionBeam::new(refined(blade.section(), 417), blade.length(), blade.hub_radius(), blade.tip_mass())
            .expect("refined");
    assert_eq!(dense.section().stations().len(), 20_017);
    let mut group = c.benchmark_group("section_build_nrel5mw_dense");
    group.sample_size(10);
    group.bench_function("stiffened/4", |b| {
        b.iter(|| {
            SectionBuilder::new(&dense)
                .modes(std::hint::black_box(4))
                .model(Model::Stiffened)
                .build()
                .expect("builds")
        });
    });
    group.finish();
    let mut group = c.benchmark_group("basis_build_kane_mu0.5");
    group.sample_size(20);
    let bases = [
        ("static", Basis::Static),
        ("rotating", Basis::Rotating { design_eta: 10.0 }),
        ("enriched", Basis::Enriched),
    ];
    for (name, basis) in bases {
        over_modes(&mut group, name, |modes| {
            FlexBeamBuilder::new(10.0, 1.2, 14000.0)
                .tip_mass(6.0)
                .modes(modes)
                .basis(basis)
                .model(Model::Stiffened)
                .build()
                .expect("builds")
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
