use flexhub_exact::*;
fn main() {
    for eta in [0.0, 10.0, 50.0] {
        let p = Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0).unwrap();
        let t = std::time::Instant::now();
        let sp = frequencies(&p, 10).unwrap();
        let t1 = t.elapsed();
        let mut shapes = vec![];
        for k in 1..=10 { shapes.push(mode_shape(&p, k).unwrap()); }
        let t2 = t.elapsed();
        let q = quadrature::GaussLegendre::new(12);
        let mut s = 0.0;
        for sh in &shapes { q.composite(16, |x, w| s += w * sh.eval(x)[2]); }
        println!("eta {eta}: freq {:?} shapes {:?} quad {:?} {:?}", t1, t2, t.elapsed(), &sp.omega[..3]);
    }
}
