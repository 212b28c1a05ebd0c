use flexhub_exact::*;
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (eta, alpha, mu, modes) = (args[0], args[1], args[2], args.get(3).copied().unwrap_or(10.0) as usize);
    let p = Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap();
    let mut best = f64::INFINITY;
    let mut sp = None;
    for _ in 0..5 {
        let t = std::time::Instant::now();
        sp = Some(frequencies(&p, modes));
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!("best of 5: {:.3} ms", best * 1e3);
    match sp.unwrap() {
        Ok(sp) => {
            for k in 0..sp.omega.len() {
                println!("{} {:.15} {:e} {:?}", k + 1, sp.omega[k], sp.error_estimate[k], sp.method[k]);
            }
        }
        Err(e) => println!("{e}"),
    }
}
