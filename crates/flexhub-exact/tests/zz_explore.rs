mod support;
use flexhub_exact::*;
use support::*;

#[test]
fn explore() {
    let args: Vec<f64> = std::env::var("EXP").unwrap_or("0 0 0".into()).split_whitespace().map(|x| x.parse().unwrap()).collect();
    let (eta, alpha, mu) = (args[0], args[1], args[2]);
    let b = Beam::new(eta, alpha, mu);
    let p = Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap();
    let sp = frequencies(&p, 10).unwrap();
    println!("crate methods {:?}", sp.method);
    for pp in [12usize, 16, 20, 28, 36, 48, 64, 96, 128, 192] {
        for (name, mesh) in [("ritz", Mesh::single(pp)), ("fem", Mesh::graded(&b, INTERIOR, pp, KAPPA))] {
            if name=="ritz" && pp > 400 { continue; }
            let t = std::time::Instant::now();
            let s = solve(&b, Plane::OutOfPlane, &mesh, 10);
            let worst = s.omega().iter().zip(&sp.omega).map(|(a, b)| rel(*a, *b)).fold(0.0, f64::max);
            let errs: Vec<String> = s.omega().iter().zip(&sp.omega).map(|(a, b)| format!("{:.1e}", (a-b)/b)).collect();
            println!("{name} p={pp} n={} el={} worst={worst:.2e} t={:.3}s {}", mesh.dofs(), mesh.elements(), t.elapsed().as_secs_f64(), errs.join(" "));
        }
    }
}
