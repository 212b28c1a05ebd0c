//! One time step of the beam (both models, n = 1, 2, 4, 8, 16 modes per
//! plane) against a bare hand-written n-mode implicit-midpoint loop on flat
//! arrays (the same algebra: assemble `M + h^2/4 K(t)`, one dense solve,
//! no reaction, no acceleration refresh): the floor the library is compared to.
//! The group `table_step` times the Stiffened and SecondOrder steps of
//! beams built from section tables against the uniform beam's.

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use flexhub_beam::{BaseMotion, FlexBeamBuilder, Model};
use nalgebra::DVector;

/// The floor: both planes, spin about z, Stiffened, flat row-major arrays.
struct Bare {
    n: usize,
    m: Vec<f64>,
    k: Vec<f64>,
    g: Vec<f64>,
    p1: Vec<f64>,
    q: Vec<f64>,
    v: Vec<f64>,
    s: Vec<f64>,
    r: Vec<f64>,
}

impl Bare {
    fn step(&mut self, h: f64, w: f64, wd: f64) {
        let n = self.n;
        let n2 = 2 * n;
        let (a, b) = (0.25 * h * h, 0.5 * h * h);
        // Effective stiffness per plane: in-plane K + w^2 G - w^2 M, out-of-plane K + w^2 G.
        for p in 0..2 {
            let soft = if p == 0 { w * w } else { 0.0 };
            for i in 0..n {
                let mut acc = if p == 0 { -wd * self.p1[i] } else { 0.0 };
                let mut mv = 0.0;
                let row = (p * n + i) * n2;
                for c in 0..n2 {
                    self.s[row + c] = 0.0;
                }
                for j in 0..n {
                    let mij = self.m[i * n + j];
                    let kk = self.k[i * n + j] + w * w * self.g[i * n + j] - soft * mij;
                    acc -= kk * self.q[p * n + j];
                    mv += mij * self.v[p * n + j];
                    self.s[row + p * n + j] = mij + a * kk;
                }
                self.r[p * n + i] = h * mv + b * acc;
            }
        }
        // Gaussian elimination with partial pivoting.
        for c in 0..n2 {
            let mut piv = c;
            for r in c + 1..n2 {
                if self.s[r * n2 + c].abs() > self.s[piv * n2 + c].abs() {
                    piv = r;
                }
            }
            if piv != c {
                for k in 0..n2 {
                    self.s.swap(c * n2 + k, piv * n2 + k);
                }
                self.r.swap(c, piv);
            }
            let inv = 1.0 / self.s[c * n2 + c];
            for r in c + 1..n2 {
                let f = self.s[r * n2 + c] * inv;
                for k in c + 1..n2 {
                    self.s[r * n2 + k] -= f * self.s[c * n2 + k];
                }
                self.r[r] -= f * self.r[c];
            }
        }
        for c in (0..n2).rev() {
            let mut x = self.r[c];
            for k in c + 1..n2 {
                x -= self.s[c * n2 + k] * self.r[k];
            }
            self.r[c] = x / self.s[c * n2 + c];
        }
        for i in 0..n2 {
            self.q[i] += self.r[i];
            self.v[i] = 2.0 * self.r[i] / h - self.v[i];
        }
    }
}

fn bench(c: &mut Criterion) {
    let h = 1.0 / 60.0;
    let motion = BaseMotion::spin_z(3.0, 0.4);
    let mut group = c.benchmark_group("step");
    for n in [1usize, 2, 4, 8, 16] {
        for model in [Model::Linear, Model::Stiffened] {
            let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(n).model(model).build().unwrap();
            beam.set_state(0.0, DVector::from_element(2 * n, 1e-3), DVector::zeros(2 * n), &motion).unwrap();
            group.bench_with_input(BenchmarkId::new(format!("{model:?}"), n), &n, |bch, _| {
                bch.iter(|| beam.step(black_box(h), black_box(&motion)).unwrap())
            });
        }
        let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(n).build().unwrap();
        let mm = beam.matrices();
        let flat = |m: &nalgebra::DMatrix<f64>| (0..n * n).map(|k| m[(k / n, k % n)]).collect::<Vec<f64>>();
        let mut bare = Bare {
            n,
            m: flat(&mm.mass),
            k: flat(&mm.stiffness_y),
            g: flat(&mm.geometric_spin),
            p1: mm.load_moment.iter().copied().collect(),
            q: vec![1e-3; 2 * n],
            v: vec![0.0; 2 * n],
            s: vec![0.0; 4 * n * n],
            r: vec![0.0; 2 * n],
        };
        group.bench_with_input(BenchmarkId::new("bare", n), &n, |bch, _| {
            bch.iter(|| bare.step(black_box(h), black_box(3.0), black_box(0.4)))
        });
    }
    group.finish();
}

/// One step of a beam built from a section table against the uniform beam
/// of the same model and `n` (the advisor reuses the uniform cost fit for
/// tables: same matrix sizes, and SecondOrder's tables have the same
/// quadrature nodes): the tapered Kane blade (2 stations) and the NREL
/// 5 MW blade (49 stations), Kane spin-up state, dt = 1 ms.
fn table_bench(c: &mut Criterion) {
    use flexhub_beam::SectionBuilder;
    use flexhub_exact::{Section, SectionBeam};
    let h = 1e-3;
    let motion = BaseMotion::spin_z(3.0, 0.4);
    let tapered =
        Section::new(vec![0.0, 1.0], vec![1.8, 0.6], vec![21000.0, 7000.0], vec![21000.0, 7000.0]).unwrap();
    let nrel = flexhub_exact::section::read_section_file(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/nrel5mw_blade.csv"
    )))
    .unwrap();
    let tables = [
        ("tapered", SectionBeam::new(tapered, 10.0, 0.0, 0.0).unwrap()),
        ("nrel", { SectionBeam::new(nrel, 61.5, 1.5, 0.0).unwrap() }),
    ];
    let mut group = c.benchmark_group("table_step");
    for n in [4usize, 8] {
        for model in [Model::Stiffened, Model::SecondOrder] {
            let mut beams = vec![(
                "uniform",
                FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(n).model(model).build().unwrap(),
                1e-3,
            )];
            for (name, t) in &tables {
                let beam = SectionBuilder::new(t).modes(n).model(model).build().unwrap();
                beams.push((name, beam, 1e-3));
            }
            for (name, mut beam, q0) in beams {
                beam.set_state(0.0, DVector::from_element(2 * n, q0), DVector::zeros(2 * n), &motion)
                    .unwrap();
                group.bench_with_input(BenchmarkId::new(format!("{model:?}/{name}"), n), &n, |bch, _| {
                    bch.iter(|| beam.step(black_box(h), black_box(&motion)).unwrap())
                });
            }
        }
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_millis(800));
    targets = bench, table_bench
}
criterion_main!(benches);
