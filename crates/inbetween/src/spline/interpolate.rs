//! Interpolation through keyframes: cubic splines with end conditions, monotone PCHIP,
//! Akima, Catmull-Rom through timed keys, and parameterisation of untimed points.
//!
//! Each method computes the slope `sᵢ` at every key and returns an [`Interpolant`]: the
//! cubic Hermite pieces `(yᵢ, sᵢ) → (yᵢ₊₁, sᵢ₊₁)` over each key interval. The slopes are
//! those of SciPy's `CubicSpline`, `PchipInterpolator` and `Akima1DInterpolator` (the
//! end-condition names are the same), checked against values SciPy computed
//! (`tests/data/interpolation.json`, made by `tests/data/make_interpolation.py`).
//! Every solve is tridiagonal (`O(n)`), periodic ones cyclic tridiagonal.

use core::ops::{Div, Mul, Sub, SubAssign};

use crate::curve::{Curve, Differentiable};
use crate::curves::CubicHermite;
use crate::error::{Error, Result, check_finite, check_increasing};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::{Parameterization, Spline};

/// End conditions of [`cubic_spline`], named as in SciPy's `CubicSpline`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CubicEnd<P> {
    /// Zero second derivative at both ends (`'natural'`).
    Natural,
    /// Given first derivatives at the start and the end (`'clamped'` is the zero-slope
    /// case; `((1, a), (1, b))` in SciPy).
    Clamped(P, P),
    /// The third derivative is continuous at the second and second-to-last keys
    /// (`'not-a-knot'`, SciPy's default).
    NotAKnot,
    /// The curve repeats with period `tₙ - t₀` (`'periodic'`); the first and last values
    /// must be equal. Evaluation outside the keys wraps around.
    Periodic,
}

/// A cubic Hermite interpolant through keys `(tᵢ, yᵢ)` with slopes `sᵢ`.
///
/// Outside the key range it extrapolates the first and last cubic pieces (SciPy's
/// `extrapolate=True`), or wraps around when built periodic.
#[derive(Clone, Debug, PartialEq)]
pub struct Interpolant<P: Vector> {
    spline: Spline<CubicHermite<P>>,
    slopes: Vec<P>,
    periodic: bool,
}

impl<P: Vector> Interpolant<P> {
    /// Builds the interpolant from keys and slopes (validated by the callers).
    fn from_slopes(times: &[P::Scalar], values: &[P], slopes: Vec<P>, periodic: bool) -> Self {
        let segments = (0..times.len() - 1)
            .map(|i| {
                let h = times[i + 1] - times[i];
                CubicHermite::new(values[i], values[i + 1], slopes[i] * h, slopes[i + 1] * h)
            })
            .collect();
        let spline = Spline::with_knots(segments, times.to_vec()).expect("validated keys");
        Interpolant {
            spline,
            slopes,
            periodic,
        }
    }

    /// A Hermite interpolant with the given slopes at the keys.
    ///
    /// # Errors
    /// As the key validation of [`cubic_spline`], and `WrongCount` for the slopes.
    pub fn hermite(times: &[P::Scalar], values: &[P], slopes: Vec<P>) -> Result<Self> {
        validate(times, values, 2)?;
        if slopes.len() != values.len() {
            return Err(Error::WrongCount {
                name: "slopes",
                expected: values.len(),
                got: slopes.len(),
            });
        }
        check_finite(&slopes)?;
        Ok(Self::from_slopes(times, values, slopes, false))
    }

    /// The slopes `dy/dt` at the keys.
    pub fn slopes(&self) -> &[P] {
        &self.slopes
    }

    /// The key times.
    pub fn times(&self) -> &[P::Scalar] {
        self.spline.knots()
    }

    /// The piecewise Hermite curve (for conversion to Bezier or power form).
    pub fn spline(&self) -> &Spline<CubicHermite<P>> {
        &self.spline
    }

    fn wrap(&self, t: P::Scalar) -> P::Scalar {
        if !self.periodic {
            return t;
        }
        let (a, b) = self.spline.domain();
        let period = b - a;
        let r = (t - a) % period;
        a + if r < P::Scalar::ZERO { r + period } else { r }
    }
}

impl<P: Vector> Curve for Interpolant<P> {
    type Point = P;
    fn eval(&self, t: P::Scalar) -> P {
        self.spline.eval(self.wrap(t))
    }
    fn domain(&self) -> (P::Scalar, P::Scalar) {
        self.spline.domain()
    }
}

impl<P: Vector> Differentiable for Interpolant<P> {
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        self.spline.derivative(self.wrap(t), order)
    }
    fn max_derivative_order(&self) -> usize {
        3
    }
    fn smooth_pieces(&self) -> usize {
        self.spline.smooth_pieces()
    }
    /// Segment by segment inside the keys; a periodic interpolant repeats, so its
    /// length outside them is measured by the generic quadrature.
    fn speed_integral(&self, t0: P::Scalar, t1: P::Scalar, accuracy: P::Scalar) -> P::Scalar {
        let (a, b) = self.spline.domain();
        if !self.periodic || (t0 >= a && t0 <= b && t1 >= a && t1 <= b) {
            return self.spline.speed_integral(t0, t1, accuracy);
        }
        crate::measure::integrate(
            &|t| self.derivative(t, 1).length_squared().sqrt(),
            t0,
            t1,
            accuracy,
        )
    }
}

fn validate<P: Vector>(times: &[P::Scalar], values: &[P], needed: usize) -> Result<()> {
    if times.len() != values.len() {
        return Err(Error::WrongCount {
            name: "values (one per time)",
            expected: times.len(),
            got: values.len(),
        });
    }
    if times.len() < needed {
        return Err(Error::TooFewPoints {
            needed,
            got: times.len(),
        });
    }
    check_increasing(times, "time")?;
    check_finite(values)
}

/// Interval lengths and secant slopes `δᵢ = (yᵢ₊₁ - yᵢ)/hᵢ`.
fn secants<P: Vector>(t: &[P::Scalar], y: &[P]) -> (Vec<P::Scalar>, Vec<P>) {
    let h: Vec<P::Scalar> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let d = (0..h.len()).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    (h, d)
}

/// Solves the tridiagonal system `lowerᵢ xᵢ₋₁ + diagᵢ xᵢ + upperᵢ xᵢ₊₁ = rhsᵢ` (Thomas).
fn solve_tridiagonal<S, T>(lower: &[S], diag: &[S], upper: &[S], rhs: &[T]) -> Vec<T>
where
    S: Scalar,
    T: Copy + Sub<Output = T> + Mul<S, Output = T> + Div<S, Output = T> + SubAssign,
{
    let n = diag.len();
    let mut c = vec![S::ZERO; n];
    let mut d = rhs.to_vec();
    c[0] = upper[0] / diag[0];
    d[0] = rhs[0] / diag[0];
    for i in 1..n {
        let m = diag[i] - lower[i] * c[i - 1];
        c[i] = if i + 1 < n { upper[i] / m } else { S::ZERO };
        d[i] = (rhs[i] - d[i - 1] * lower[i]) / m;
    }
    for i in (0..n - 1).rev() {
        let next = d[i + 1];
        d[i] -= next * c[i];
    }
    d
}

/// Solves a cyclic tridiagonal system (corners `lower₀` at column `n-1` and
/// `upperₙ₋₁` at column 0) by the Sherman-Morrison formula on two tridiagonal solves.
fn solve_cyclic<P: Vector>(
    lower: &[P::Scalar],
    diag: &[P::Scalar],
    upper: &[P::Scalar],
    rhs: &[P],
) -> Vec<P> {
    let n = diag.len();
    let (alpha, beta) = (upper[n - 1], lower[0]);
    let gamma = -diag[0];
    let mut d2 = diag.to_vec();
    d2[0] -= gamma;
    d2[n - 1] -= alpha * beta / gamma;
    let x = solve_tridiagonal(lower, &d2, upper, rhs);
    let mut u = vec![P::Scalar::ZERO; n];
    u[0] = gamma;
    u[n - 1] = alpha;
    let z = solve_tridiagonal(lower, &d2, upper, &u);
    let fact_num = x[0] + x[n - 1] * (beta / gamma);
    let fact_den = P::Scalar::ONE + z[0] + z[n - 1] * beta / gamma;
    let f = fact_num / fact_den;
    (0..n).map(|i| x[i] - f * z[i]).collect()
}

/// A cubic spline through the keys `(tᵢ, yᵢ)`, C2 everywhere, with the given end
/// condition (SciPy's `CubicSpline`, including its special cases: two keys give the
/// straight line, three keys with not-a-knot give the parabola).
///
/// ```
/// use inbetween::{Curve, Differentiable, spline::{cubic_spline, CubicEnd}};
/// let s = cubic_spline(&[0.0f64, 1.0, 2.0, 3.0], &[0.0f64, 1.0, 0.0, 1.0], CubicEnd::Natural).unwrap();
/// assert_eq!(s.eval(2.0), 0.0);
/// assert!(s.derivative(0.0, 2).abs() < 1e-12);
/// ```
///
/// # Errors
/// `WrongCount` (one value per time), `TooFewPoints` (2), `UnsortedKnots` or
/// `NonFiniteAt` for the times, `NonFinitePoint` for the values or clamped slopes,
/// `PeriodicMismatch` for periodic data whose ends differ.
pub fn cubic_spline<P: Vector>(
    times: &[P::Scalar],
    values: &[P],
    end: CubicEnd<P>,
) -> Result<Interpolant<P>> {
    validate(times, values, 2)?;
    if let CubicEnd::Clamped(a, b) = end {
        check_finite(&[a, b])?;
    }
    let n = times.len();
    let (h, d) = secants(times, values);
    let three = P::Scalar::from_f64(3.0);
    let two = P::Scalar::from_f64(2.0);
    if let CubicEnd::Periodic = end {
        let (first, last) = (values[0], values[n - 1]);
        let scale = P::Scalar::ONE
            .max(first.max_abs_component())
            .max(last.max_abs_component());
        if (first - last).max_abs_component() > P::Scalar::from_f64(1e-15) * scale {
            return Err(Error::PeriodicMismatch);
        }
    }
    let end = match (n, end) {
        (2, CubicEnd::NotAKnot | CubicEnd::Periodic) => CubicEnd::Clamped(d[0], d[0]),
        (_, e) => e,
    };
    let slopes = match end {
        CubicEnd::NotAKnot if n == 3 => {
            // The parabola through three points: s₀ + s₁ = 2δ₀, s₁ + s₂ = 2δ₁ and the
            // interior row.
            let (h0, h1) = (h[0], h[1]);
            let rhs1 = (d[0] * h1 + d[1] * h0) * three;
            // s₀ = 2δ₀ - s₁, s₂ = 2δ₁ - s₁ substituted in h1 s₀ + 2(h0+h1) s₁ + h0 s₂ = rhs1.
            let s1 = (rhs1 - d[0] * (two * h1) - d[1] * (two * h0)) / (two * (h0 + h1) - h1 - h0);
            vec![d[0] * two - s1, s1, d[1] * two - s1]
        }
        CubicEnd::Periodic if n == 3 => {
            let num = d[0] / h[0] + d[1] / h[1];
            let den = P::Scalar::ONE / h[0] + P::Scalar::ONE / h[1];
            vec![num / den; 3]
        }
        CubicEnd::Periodic => {
            let m = n - 1;
            let (mut lower, mut diag, mut upper, mut rhs) = (
                vec![P::Scalar::ZERO; m],
                vec![P::Scalar::ZERO; m],
                vec![P::Scalar::ZERO; m],
                vec![P::ZERO; m],
            );
            for i in 0..m {
                let (hp, hc) = (h[(i + m - 1) % m], h[i]);
                let (dp, dc) = (d[(i + m - 1) % m], d[i]);
                lower[i] = hc;
                diag[i] = two * (hp + hc);
                upper[i] = hp;
                rhs[i] = (dp * hc + dc * hp) * three;
            }
            let mut s = solve_cyclic(&lower, &diag, &upper, &rhs);
            s.push(s[0]);
            s
        }
        _ => {
            let (mut lower, mut diag, mut upper, mut rhs) = (
                vec![P::Scalar::ZERO; n],
                vec![P::Scalar::ZERO; n],
                vec![P::Scalar::ZERO; n],
                vec![P::ZERO; n],
            );
            for i in 1..n - 1 {
                lower[i] = h[i];
                diag[i] = two * (h[i - 1] + h[i]);
                upper[i] = h[i - 1];
                rhs[i] = (d[i - 1] * h[i] + d[i] * h[i - 1]) * three;
            }
            match end {
                CubicEnd::NotAKnot => {
                    let dd = times[2] - times[0];
                    diag[0] = h[1];
                    upper[0] = dd;
                    rhs[0] = (d[0] * ((h[0] + two * dd) * h[1]) + d[1] * (h[0] * h[0])) / dd;
                    let de = times[n - 1] - times[n - 3];
                    diag[n - 1] = h[n - 3];
                    lower[n - 1] = de;
                    rhs[n - 1] = (d[n - 3] * (h[n - 2] * h[n - 2])
                        + d[n - 2] * ((two * de + h[n - 2]) * h[n - 3]))
                        / de;
                }
                CubicEnd::Natural => {
                    diag[0] = two;
                    upper[0] = P::Scalar::ONE;
                    rhs[0] = d[0] * three;
                    lower[n - 1] = P::Scalar::ONE;
                    diag[n - 1] = two;
                    rhs[n - 1] = d[n - 2] * three;
                }
                CubicEnd::Clamped(a, b) => {
                    diag[0] = P::Scalar::ONE;
                    upper[0] = P::Scalar::ZERO;
                    rhs[0] = a;
                    lower[n - 1] = P::Scalar::ZERO;
                    diag[n - 1] = P::Scalar::ONE;
                    rhs[n - 1] = b;
                }
                CubicEnd::Periodic => unreachable!("handled above"),
            }
            solve_tridiagonal(&lower, &diag, &upper, &rhs)
        }
    };
    Ok(Interpolant::from_slopes(
        times,
        values,
        slopes,
        matches!(end, CubicEnd::Periodic),
    ))
}

fn sign<S: Scalar>(x: S) -> i8 {
    if x > S::ZERO {
        1
    } else if x < S::ZERO {
        -1
    } else {
        0
    }
}

/// Monotone piecewise cubic interpolation (Fritsch-Carlson, as SciPy's
/// `PchipInterpolator`): slopes are zero where the data has an extremum or a flat
/// secant, otherwise the weighted harmonic mean of the neighbouring secants, so the
/// curve never overshoots monotone data. Applied to each component of vector values.
///
/// # Errors
/// As [`cubic_spline`] (needs 2 keys).
pub fn pchip<P: Vector>(times: &[P::Scalar], values: &[P]) -> Result<Interpolant<P>> {
    validate(times, values, 2)?;
    let n = times.len();
    let (h, d) = secants(times, values);
    if n == 2 {
        return Ok(Interpolant::from_slopes(times, values, vec![d[0], d[0]], false));
    }
    let two = P::Scalar::from_f64(2.0);
    let three = P::Scalar::from_f64(3.0);
    let mut slopes = vec![P::ZERO; n];
    for axis in 0..P::DIM {
        let m: Vec<P::Scalar> = d.iter().map(|v| v.component(axis)).collect();
        let mut s = vec![P::Scalar::ZERO; n];
        for k in 1..n - 1 {
            let (m0, m1) = (m[k - 1], m[k]);
            if sign(m0) != sign(m1) || m0 == P::Scalar::ZERO || m1 == P::Scalar::ZERO {
                s[k] = P::Scalar::ZERO;
            } else {
                let w1 = two * h[k] + h[k - 1];
                let w2 = h[k] + two * h[k - 1];
                s[k] = (w1 + w2) / (w1 / m0 + w2 / m1);
            }
        }
        let edge = |h0: P::Scalar, h1: P::Scalar, m0: P::Scalar, m1: P::Scalar| {
            let e = ((two * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
            if sign(e) != sign(m0) {
                P::Scalar::ZERO
            } else if sign(m0) != sign(m1) && e.abs() > three * m0.abs() {
                three * m0
            } else {
                e
            }
        };
        s[0] = edge(h[0], h[1], m[0], m[1]);
        s[n - 1] = edge(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
        for (slope, v) in slopes.iter_mut().zip(s) {
            *slope = slope.with_component(axis, v);
        }
    }
    Ok(Interpolant::from_slopes(times, values, slopes, false))
}

/// Akima interpolation (`modified = false`, SciPy's `method="akima"`) or modified Akima
/// (`true`, `"makima"`): each slope is a weighted average of the neighbouring secants,
/// weighted by how much the secants on the other side change, which resists the
/// wiggles of a global spline near outliers. Ends extend the secants linearly.
///
/// # Errors
/// As [`cubic_spline`] (needs 2 keys).
pub fn akima<P: Vector>(times: &[P::Scalar], values: &[P], modified: bool) -> Result<Interpolant<P>> {
    validate(times, values, 2)?;
    let n = times.len();
    let (_, d) = secants(times, values);
    if n == 2 {
        return Ok(Interpolant::from_slopes(times, values, vec![d[0], d[0]], false));
    }
    let two = P::Scalar::from_f64(2.0);
    let half = P::Scalar::from_f64(0.5);
    // m[2..n+1] are the secants, two extrapolated on each side.
    let mut m = vec![P::ZERO; n + 3];
    m[2..n + 1].copy_from_slice(&d);
    m[1] = m[2] * two - m[3];
    m[0] = m[1] * two - m[2];
    m[n + 1] = m[n] * two - m[n - 1];
    m[n + 2] = m[n + 1] * two - m[n];
    let mut f1 = vec![P::ZERO; n];
    let mut f2 = vec![P::ZERO; n];
    let dm = |i: usize, axis: usize| (m[i + 1].component(axis) - m[i].component(axis)).abs();
    let pm = |i: usize, axis: usize| (m[i + 1].component(axis) + m[i].component(axis)).abs();
    let mut max = P::Scalar::neg_infinity();
    for i in 0..n {
        for axis in 0..P::DIM {
            let (mut a, mut b) = (dm(i + 2, axis), dm(i, axis));
            if modified {
                a += half * pm(i + 2, axis);
                b += half * pm(i, axis);
            }
            f1[i] = f1[i].with_component(axis, a);
            f2[i] = f2[i].with_component(axis, b);
            max = max.max(a + b);
        }
    }
    let mut slopes = vec![P::ZERO; n];
    for i in 0..n {
        for axis in 0..P::DIM {
            let (a, b) = (f1[i].component(axis), f2[i].component(axis));
            let (ml, mr) = (m[i + 1].component(axis), m[i + 2].component(axis));
            let v = if a + b > P::Scalar::from_f64(1e-9) * max {
                ml + (b / (a + b)) * (mr - ml)
            } else {
                half * (m[i + 3].component(axis) + m[i].component(axis))
            };
            slopes[i] = slopes[i].with_component(axis, v);
        }
    }
    Ok(Interpolant::from_slopes(times, values, slopes, false))
}

/// Catmull-Rom through timed keys: the slope at an inner key is the secant of its two
/// neighbours, `(yᵢ₊₁ - yᵢ₋₁)/(tᵢ₊₁ - tᵢ₋₁)`; at the ends the one-sided secant. C1,
/// local (moving a key changes two intervals on each side), no solve.
///
/// # Errors
/// As [`cubic_spline`] (needs 2 keys).
pub fn catmull_rom_keys<P: Vector>(times: &[P::Scalar], values: &[P]) -> Result<Interpolant<P>> {
    validate(times, values, 2)?;
    let n = times.len();
    let slopes = (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            (values[b] - values[a]) / (times[b] - times[a])
        })
        .collect();
    Ok(Interpolant::from_slopes(times, values, slopes, false))
}

/// Parameter values for points given without times: `t₀ = 0`,
/// `tᵢ₊₁ = tᵢ + |Pᵢ₊₁ - Pᵢ|^α` (uniform α = 0, centripetal 0.5, chordal 1).
///
/// # Errors
/// `TooFewPoints` for an empty list, `NonFinitePoint`, and `CoincidentPoints` when two
/// consecutive points coincide and `α > 0`.
pub fn parameterize<P: Vector>(points: &[P], param: Parameterization<P::Scalar>) -> Result<Vec<P::Scalar>> {
    if points.is_empty() {
        return Err(Error::TooFewPoints { needed: 1, got: 0 });
    }
    check_finite(points)?;
    let alpha = param.alpha();
    let mut t = vec![P::Scalar::ZERO];
    for (i, w) in points.windows(2).enumerate() {
        let step = if alpha == P::Scalar::ZERO {
            P::Scalar::ONE
        } else {
            w[1].distance(w[0]).powf(alpha)
        };
        if !(step > P::Scalar::ZERO) {
            return Err(Error::CoincidentPoints {
                index: i,
                method: "chordal or centripetal",
            });
        }
        t.push(t[i] + step);
    }
    Ok(t)
}

/// A cubic spline through points given without times, after [`parameterize`].
///
/// # Errors
/// As [`parameterize`] and [`cubic_spline`].
pub fn interpolate_points<P: Vector>(
    points: &[P],
    param: Parameterization<P::Scalar>,
    end: CubicEnd<P>,
) -> Result<Interpolant<P>> {
    let t = parameterize(points, param)?;
    cubic_spline(&t, points, end)
}
