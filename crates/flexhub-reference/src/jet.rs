//! Forward-mode automatic differentiation to second order: a [`Jet`]
//! carries a value with its gradient (and, when `H`, its Hessian) with
//! respect to `N` inputs, so that one generic function of [`Real`]
//! numbers gives the energy (`f64`), its gradient ([`Dual`]) and its
//! Hessian ([`Hyper`]) of the anisotropic bending law
//! ([`crate::frame`]) without hand-derived derivatives. Checked against
//! central differences in the tests here and in `crate::frame`.
//!
//! Written for this crate (a few operations: `+ - * /`, `sqrt`, `sin`,
//! `cos`): a dual-number crate would do the same with more generality
//! than the one density needs.

use std::ops::{Add, Mul, Neg, Sub};

/// The arithmetic the bending density needs, for `f64` and [`Jet`].
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// A constant.
    fn cst(x: f64) -> Self;
    /// `1 / self`.
    #[must_use]
    fn recip(self) -> Self;
    /// Square root.
    #[must_use]
    fn sqrt(self) -> Self;
    /// Sine.
    #[must_use]
    fn sin(self) -> Self;
    /// Cosine.
    #[must_use]
    fn cos(self) -> Self;
    /// `self * k` for a constant `k`.
    #[must_use]
    fn scale(self, k: f64) -> Self;
}

impl Real for f64 {
    fn cst(x: f64) -> Self {
        x
    }
    fn recip(self) -> Self {
        1.0 / self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn scale(self, k: f64) -> Self {
        self * k
    }
}

/// A value with its first (and, when `H`, second) derivatives with
/// respect to `N` inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jet<const N: usize, const H: bool> {
    /// The value.
    pub v: f64,
    /// The gradient.
    pub g: [f64; N],
    /// The Hessian (zero unless `H`).
    pub h: [[f64; N]; N],
}

/// Value and gradient.
pub type Dual<const N: usize> = Jet<N, false>;
/// Value, gradient and Hessian.
pub type Hyper<const N: usize> = Jet<N, true>;

impl<const N: usize, const H: bool> Jet<N, H> {
    /// Input number `i` of `N` at value `v`.
    #[must_use]
    pub fn input(v: f64, i: usize) -> Self {
        let mut g = [0.0; N];
        g[i] = 1.0;
        Self { v, g, h: [[0.0; N]; N] }
    }

    /// `f(self)` from `f`, `f'` and `f''` at `self.v` (the chain rule).
    fn chain(self, f: f64, f1: f64, f2: f64) -> Self {
        let mut out = Self { v: f, g: self.g.map(|x| f1 * x), h: [[0.0; N]; N] };
        if H {
            for i in 0..N {
                for j in 0..N {
                    out.h[i][j] = f1 * self.h[i][j] + f2 * self.g[i] * self.g[j];
                }
            }
        }
        out
    }
}

impl<const N: usize, const H: bool> Add for Jet<N, H> {
    type Output = Self;
    fn add(mut self, o: Self) -> Self {
        self.v += o.v;
        for i in 0..N {
            self.g[i] += o.g[i];
            if H {
                for j in 0..N {
                    self.h[i][j] += o.h[i][j];
                }
            }
        }
        self
    }
}

impl<const N: usize, const H: bool> Neg for Jet<N, H> {
    type Output = Self;
    fn neg(self) -> Self {
        self.scale(-1.0)
    }
}

impl<const N: usize, const H: bool> Sub for Jet<N, H> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + (-o)
    }
}

impl<const N: usize, const H: bool> Mul for Jet<N, H> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let mut out = Self { v: self.v * o.v, g: [0.0; N], h: [[0.0; N]; N] };
        for i in 0..N {
            out.g[i] = self.v * o.g[i] + o.v * self.g[i];
            if H {
                for j in 0..N {
                    out.h[i][j] =
                        self.v * o.h[i][j] + o.v * self.h[i][j] + self.g[i] * o.g[j] + o.g[i] * self.g[j];
                }
            }
        }
        out
    }
}

impl<const N: usize, const H: bool> Real for Jet<N, H> {
    fn cst(x: f64) -> Self {
        Self { v: x, g: [0.0; N], h: [[0.0; N]; N] }
    }
    fn recip(self) -> Self {
        let r = 1.0 / self.v;
        self.chain(r, -r * r, 2.0 * r * r * r)
    }
    fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        self.chain(s, 0.5 / s, -0.25 / (s * self.v))
    }
    fn sin(self) -> Self {
        let (s, c) = self.v.sin_cos();
        self.chain(s, c, -s)
    }
    fn cos(self) -> Self {
        let (s, c) = self.v.sin_cos();
        self.chain(c, -s, -c)
    }
    fn scale(mut self, k: f64) -> Self {
        self.v *= k;
        for i in 0..N {
            self.g[i] *= k;
            if H {
                for j in 0..N {
                    self.h[i][j] *= k;
                }
            }
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f<T: Real>(x: T, y: T) -> T {
        (x * y + x.sin()).sqrt() * (y.cos() + T::cst(2.0)).recip() - y.scale(0.5)
    }

    /// Every operation's derivatives against central differences.
    #[test]
    fn derivatives_match_differences() {
        let (x, y) = (0.7, 1.3);
        let j = f(Hyper::<2>::input(x, 0), Hyper::<2>::input(y, 1));
        assert_eq!(j.v, f(x, y));
        let d = Dual::<2>::input(x, 0);
        assert_eq!(f(d, Dual::<2>::input(y, 1)).g, j.g);
        let s = 1e-5;
        let fx = (f(x + s, y) - f(x - s, y)) / (2.0 * s);
        let fy = (f(x, y + s) - f(x, y - s)) / (2.0 * s);
        assert!((fx - j.g[0]).abs() < 1e-9 && (fy - j.g[1]).abs() < 1e-9);
        let gx = |x: f64, y: f64| f(Dual::<2>::input(x, 0), Dual::<2>::input(y, 1)).g;
        let (hp, hm) = (gx(x + s, y), gx(x - s, y));
        let (kp, km) = (gx(x, y + s), gx(x, y - s));
        for i in 0..2 {
            assert!(((hp[i] - hm[i]) / (2.0 * s) - j.h[0][i]).abs() < 1e-8);
            assert!(((kp[i] - km[i]) / (2.0 * s) - j.h[1][i]).abs() < 1e-8);
        }
        assert_eq!(j.h[0][1], j.h[1][0]);
    }
}
