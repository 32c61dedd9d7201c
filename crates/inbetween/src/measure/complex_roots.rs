//! Complex roots of small polynomials (for the analyticity region of a curve's speed).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A complex number in `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Complex {
    pub re: f64,
    pub im: f64,
}

impl Complex {
    pub const ZERO: Complex = Complex { re: 0.0, im: 0.0 };
    pub const ONE: Complex = Complex { re: 1.0, im: 0.0 };

    pub fn new(re: f64, im: f64) -> Self {
        Complex { re, im }
    }

    pub fn abs(self) -> f64 {
        // `hypot` only where the squares could overflow or underflow (it is slow).
        let big = self.re.abs().max(self.im.abs());
        if big < 1e150 && big > 1e-150 {
            (self.re * self.re + self.im * self.im).sqrt()
        } else {
            self.re.hypot(self.im)
        }
    }

    /// The principal square root (branch cut along the negative real axis).
    pub fn sqrt(self) -> Self {
        let r = self.abs();
        if r == 0.0 {
            return Complex::ZERO;
        }
        // Stable: compute the larger of the two parts first.
        let t = ((r + self.re.abs()) * 0.5).sqrt();
        if self.re >= 0.0 {
            Complex::new(t, self.im / (2.0 * t))
        } else {
            Complex::new(self.im.abs() / (2.0 * t), t.copysign(self.im))
        }
    }
}

impl Add for Complex {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Complex::new(self.re + o.re, self.im + o.im)
    }
}

impl Sub for Complex {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Complex::new(self.re - o.re, self.im - o.im)
    }
}

impl Neg for Complex {
    type Output = Self;
    fn neg(self) -> Self {
        Complex::new(-self.re, -self.im)
    }
}

impl Mul for Complex {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Complex::new(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)
    }
}

impl Mul<f64> for Complex {
    type Output = Self;
    fn mul(self, s: f64) -> Self {
        Complex::new(self.re * s, self.im * s)
    }
}

impl Div for Complex {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        // Smith's algorithm, which avoids overflow in |o|².
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            Complex::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            Complex::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }
}

/// The most roots [`roots`] returns (polynomials of degree up to 16).
pub(crate) const MAX_ROOTS: usize = 16;

/// Up to [`MAX_ROOTS`] roots, without allocating.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Roots {
    items: [Complex; MAX_ROOTS],
    len: usize,
}

impl Roots {
    fn from_slice(z: &[Complex]) -> Self {
        let mut items = [Complex::ZERO; MAX_ROOTS];
        let len = z.len().min(MAX_ROOTS);
        items[..len].copy_from_slice(&z[..len]);
        Roots { items, len }
    }

    /// The roots found.
    pub fn as_slice(&self) -> &[Complex] {
        &self.items[..self.len]
    }
}

/// The roots of `Σ coef[k] zᵏ` (degree at most [`MAX_ROOTS`]), at most
/// `coef.len() - 1` of them (leading zero coefficients lower the degree; an all-zero or
/// constant polynomial has none): closed forms up to degree 2, the Aberth-Ehrlich
/// iteration above.
pub(crate) fn roots(coef: &[Complex]) -> Roots {
    let none = Roots::from_slice(&[]);
    let scale = coef.iter().map(|c| c.re.abs() + c.im.abs()).fold(0.0, f64::max);
    if !(scale > 0.0) || !scale.is_finite() || coef.len() > MAX_ROOTS + 1 {
        return none;
    }
    // Drop leading coefficients that are zero (exactly: tiny ones give far roots, which
    // is right).
    let mut n = coef.len();
    while n > 0 && coef[n - 1] == Complex::ZERO {
        n -= 1;
    }
    let c = &coef[..n];
    match n {
        0 | 1 => none,
        2 => Roots::from_slice(&[-c[0] / c[1]]),
        3 => {
            // z = (-b ± √(b² - 4ac)) / 2a, the pair taken stably: q = -(b + s√D)/2 with
            // the sign making |q| large, then z1 = q/a, z2 = c/q.
            let (a, b, c0) = (c[2], c[1], c[0]);
            let d = (b * b - a * c0 * 4.0).sqrt();
            let sign = if (b.re * d.re + b.im * d.im) >= 0.0 {
                1.0
            } else {
                -1.0
            };
            let q = (b + d * sign) * -0.5;
            if q == Complex::ZERO {
                return Roots::from_slice(&[Complex::ZERO, Complex::ZERO]);
            }
            Roots::from_slice(&[q / a, c0 / q])
        }
        _ => aberth(c),
    }
}

/// Aberth-Ehrlich simultaneous iteration for the roots of a polynomial of degree ≥ 3.
fn aberth(c: &[Complex]) -> Roots {
    let deg = c.len() - 1;
    let lead = c[deg];
    // Monic coefficients; a root bound (Cauchy) gives the radius of the starting circle.
    let mut monic = [Complex::ZERO; MAX_ROOTS + 1];
    for (m, &x) in monic.iter_mut().zip(c) {
        *m = x / lead;
    }
    let bound = 1.0 + monic[..deg].iter().map(|x| x.abs()).fold(0.0, f64::max);
    let radius = bound * 0.5;
    let mut z = [Complex::ZERO; MAX_ROOTS];
    for (k, zk) in z.iter_mut().enumerate().take(deg) {
        let angle = std::f64::consts::TAU * (k as f64 + 0.25) / deg as f64 + 0.4;
        *zk = Complex::new(radius * angle.cos(), radius * angle.sin());
    }
    let eval = |x: Complex| {
        // p and p' by Horner.
        let (mut p, mut dp) = (monic[deg], Complex::ZERO);
        for k in (0..deg).rev() {
            dp = dp * x + p;
            p = p * x + monic[k];
        }
        (p, dp)
    };
    for _ in 0..200 {
        let mut moved = 0.0f64;
        for i in 0..deg {
            let (p, dp) = eval(z[i]);
            if p == Complex::ZERO {
                continue;
            }
            let ratio = p / dp;
            let mut sum = Complex::ZERO;
            for j in 0..deg {
                if j != i {
                    let diff = z[i] - z[j];
                    if diff != Complex::ZERO {
                        sum = sum + Complex::ONE / diff;
                    }
                }
            }
            let step = ratio / (Complex::ONE - ratio * sum);
            if step.re.is_finite() && step.im.is_finite() {
                z[i] = z[i] - step;
                moved = moved.max(step.abs() / (1.0 + z[i].abs()));
            }
        }
        if moved < 1e-15 {
            break;
        }
    }
    Roots::from_slice(&z[..deg])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(coef: &[Complex], z: Complex) -> Complex {
        coef.iter().rev().fold(Complex::ZERO, |acc, &c| acc * z + c)
    }

    #[test]
    fn roots_satisfy_their_polynomials() {
        let r = |re, im| Complex::new(re, im);
        let cases: Vec<Vec<Complex>> = vec![
            vec![r(2.0, 0.0), r(-3.0, 0.0), r(1.0, 0.0)],
            vec![r(1.0, 2.0), r(0.0, -1.0), r(3.0, 0.5)],
            vec![r(-6.0, 0.0), r(11.0, 0.0), r(-6.0, 0.0), r(1.0, 0.0)],
            vec![r(5.0, 0.0), r(0.0, 0.0), r(2.0, 0.0), r(0.0, 0.0), r(1.0, 0.0)],
            vec![
                r(1.0, 1.0),
                r(-2.0, 0.5),
                r(0.3, 0.0),
                r(4.0, -1.0),
                r(0.0, 2.0),
                r(1.0, 0.0),
            ],
        ];
        for c in cases {
            let zs = roots(&c);
            assert_eq!(zs.as_slice().len(), c.len() - 1);
            for &z in zs.as_slice() {
                let scale: f64 = c
                    .iter()
                    .enumerate()
                    .map(|(k, x)| x.abs() * z.abs().powi(k as i32))
                    .sum();
                assert!(poly(&c, z).abs() <= 1e-12 * scale, "{z:?} for {c:?}");
            }
        }
        // (z - 1)(z - 2)(z - 3): the real roots, to 1e-12.
        let mut zs = roots(&[r(-6.0, 0.0), r(11.0, 0.0), r(-6.0, 0.0), r(1.0, 0.0)])
            .as_slice()
            .to_vec();
        zs.sort_by(|a, b| a.re.total_cmp(&b.re));
        for (z, want) in zs.iter().zip([1.0, 2.0, 3.0]) {
            assert!((z.re - want).abs() < 1e-12 && z.im.abs() < 1e-12);
        }
        assert!(roots(&[r(0.0, 0.0)]).as_slice().is_empty());
        assert_eq!(
            roots(&[r(1.0, 0.0), r(1.0, 0.0), r(0.0, 0.0)]).as_slice().len(),
            1
        );
        let s = Complex::new(-4.0, 0.0).sqrt();
        assert!((s.re).abs() < 1e-15 && (s.im - 2.0).abs() < 1e-15);
    }
}
