//! Published values the crate is checked against (and the report prints).

/// Out-of-plane (flapwise) natural frequencies of the rotating cantilever
/// with `alpha = mu = 0`, as published by Wright, Smith, Thresher & Wang,
/// J. Appl. Mech. 49 (1982), and restated in the seed's `MODEL.md` (4
/// decimals): `(eta, [omega_1, omega_2, omega_3])`.
///
/// The entry `omega_1 = 3.6817` at `eta = 1` is a last-digit misprint: the
/// true value is 3.681646814 (this crate and an independent h-p finite
/// element reference agree to 1e-13), which rounds to 3.6816.
///
/// ```
/// use flexhub_exact::{frequencies, published::WRIGHT_1982, Plane, Problem};
/// let (eta, omega) = WRIGHT_1982[4];
/// let p = Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0)?;
/// assert!((frequencies(&p, 1)?.omega[0] - omega[0]).abs() < 0.5e-4);
/// # Ok::<(), flexhub_exact::ExactError>(())
/// ```
pub const WRIGHT_1982: [(f64, [f64; 3]); 6] = [
    (0.0, [3.5160, 22.0345, 61.6972]),
    (1.0, [3.6817, 22.1810, 61.8418]),
    (2.0, [4.1373, 22.6149, 62.2732]),
    (5.0, [6.4495, 25.4461, 65.2050]),
    (10.0, [11.2023, 33.6404, 74.6493]),
    (12.0, [13.1702, 37.6031, 79.6145]),
];
