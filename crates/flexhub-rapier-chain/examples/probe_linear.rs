use flexhub_chain::{ChainSpec, Plane, Section};
use flexhub_rapier_chain::{chain_modes, LinearSettings};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args[1].parse().unwrap();
    let plane = if args[2] == "in" { Plane::InPlane } else { Plane::OutOfPlane };
    let eta: f64 = args[3].parse().unwrap();
    let alpha: f64 = args[4].parse().unwrap();
    let mu: f64 = args[5].parse().unwrap();
    let spec = ChainSpec::nondimensional(plane, n, alpha, mu).unwrap().with_section(Section::Line);
    for f in [1.0, 0.5, 0.25] {
        let mut s = LinearSettings::default();
        s.dt = f * 1e-3 / (1.2f64 * 1e4 / 14_000.0).sqrt();
        let m = chain_modes(&spec, eta, 2, &s).unwrap();
        println!("dt {:.4e}: {:?}", s.dt, m.modes.iter().map(|m| (m.omega, m.omega_damped, m.sigma, m.mac)).collect::<Vec<_>>());
    }
}
