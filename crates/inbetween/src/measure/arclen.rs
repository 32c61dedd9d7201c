//! Arc length, its inverse, and the arc-length (constant-speed) parameterisation.
//!
//! The length `L = ∫ |Q'(t)| dt` is [`Differentiable::speed_integral`]. Polynomial
//! curves (lines, quadratics, cubics, Bezier curves and polynomials of degree up to 8,
//! Hermite segments, and splines of them piece by piece) use
//! [`polynomial_speed_integral`]: Gauss-Legendre rules whose order comes from an
//! a-priori error bound, from the complex zeros of the squared speed (so the result is
//! provably within the accuracy, and no work is spent on error estimates). Other curves
//! (circles, sines, NURBS, closures) use globally adaptive Gauss-Kronrod whose pieces
//! must also be no shorter than their chords ([`adaptive_speed_integral`]; NURBS span
//! by span, each span's second half in a reversed parameter). Both are tested against
//! 30-digit quadrature (`tests/data/arclen.json`, `tests/data/conic_arclen.json`).

use crate::curve::{Curve, Differentiable, ScalarOf};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::complex_roots::{Complex, roots};
use super::gauss_legendre::{
    ORDERS, W4, W8, W12, W16, W20, W24, W28, W32, W40, W48, W56, W64, W80, W96, W128, X4, X8, X12, X16, X20,
    X24, X28, X32, X40, X48, X56, X64, X80, X96, X128,
};

/// Positive Kronrod nodes, outermost first (the last is 0).
const XK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights for `XK`.
const WK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_18,
    0.140_653_259_715_525_92,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_83,
];
/// Gauss weights for the nodes `XK[1], XK[3], XK[5], XK[7]`.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// The 15-point Kronrod and 7-point Gauss estimates of `∫ₐᵇ f`.
#[inline]
fn gauss_kronrod<S: Scalar>(f: &impl Fn(S) -> S, a: S, b: S) -> (S, S) {
    let half = (b - a) * S::from_f64(0.5);
    let mid = a + half;
    let centre = f(mid);
    let mut k = centre * S::from_f64(WK[7]);
    let mut g = centre * S::from_f64(WG[3]);
    for j in 0..7 {
        let dx = half * S::from_f64(XK[j]);
        let pair = f(mid - dx) + f(mid + dx);
        k += pair * S::from_f64(WK[j]);
        if j % 2 == 1 {
            g += pair * S::from_f64(WG[j / 2]);
        }
    }
    (k * half, g * half)
}

/// Adaptive Gauss-Kronrod integration of `f` over `[a, b]` to absolute `accuracy`.
///
/// The interval is always halved once; then each piece is accepted when its 15-point
/// Kronrod value and the embedded 7-point Gauss value agree to the piece's share of the
/// accuracy, and halved otherwise (QUADPACK's estimate, which for analytic integrands
/// overstates the Kronrod error by orders of magnitude). Splitting work is capped, so a
/// noisy or non-integrable integrand gets the best estimate reached instead of
/// exponential work.
pub fn integrate<S: Scalar>(f: &impl Fn(S) -> S, a: S, b: S, accuracy: S) -> S {
    const BUDGET: usize = 20_000;
    fn rec<S: Scalar>(f: &impl Fn(S) -> S, a: S, b: S, tol: S, budget: &mut usize) -> S {
        let (k, g) = gauss_kronrod(f, a, b);
        // Below a few ulps of the piece's own value the difference is rounding noise.
        let noise = S::epsilon() * S::from_f64(64.0) * k.abs();
        let tiny = !((b - a).abs() > S::epsilon() * (a.abs() + b.abs()) * S::from_f64(4.0));
        if (k - g).abs() <= tol.max(noise) || *budget == 0 || tiny {
            return k;
        }
        *budget -= 1;
        let m = (a + b) * S::from_f64(0.5);
        let half = tol * S::from_f64(0.5);
        rec(f, a, m, half, budget) + rec(f, m, b, half, budget)
    }
    let tol = accuracy.abs().max(S::epsilon() * S::from_f64(16.0));
    let m = (a + b) * S::from_f64(0.5);
    let mut budget = BUDGET;
    let half = tol * S::from_f64(0.5);
    rec(f, a, m, half, &mut budget) + rec(f, m, b, half, &mut budget)
}

/// The most pieces [`adaptive_speed_integral`] splits a range into.
const MAX_LENGTH_PIECES: usize = 20_000;

/// A piece of [`adaptive_speed_integral`]: its range, end points, Kronrod value and
/// error bound.
struct LengthPiece<S: Scalar, P> {
    a: S,
    b: S,
    pa: P,
    pb: P,
    value: S,
    error: f64,
}

impl<S: Scalar, P> PartialEq for LengthPiece<S, P> {
    fn eq(&self, other: &Self) -> bool {
        self.error.total_cmp(&other.error).is_eq()
    }
}
impl<S: Scalar, P> Eq for LengthPiece<S, P> {}
impl<S: Scalar, P> PartialOrd for LengthPiece<S, P> {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl<S: Scalar, P> Ord for LengthPiece<S, P> {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.error.total_cmp(&other.error)
    }
}

/// The arc length `∫ |Q'(t)| dt` over `[t0, t1]` of any differentiable curve, within
/// `accuracy`, by globally adaptive Gauss-Kronrod quadrature (the 15-point Kronrod rule
/// and its 7-point Gauss rule): the piece with the largest error estimate is halved
/// until the estimates sum to at most `accuracy` (floored at 64 ulp of the length), or
/// until 20,000 pieces.
///
/// A piece's estimate is the larger of QUADPACK's `|K - G|` and the amount by which its
/// value falls short of its chord `|Q(b) - Q(a)|`, which no length can: where the speed
/// is concentrated between the nodes (a NURBS with a weight of `10⁸` next to weights of
/// 1 runs most of a leg within `10⁻⁸` of its end), the nodes alone would see a still
/// curve and both rules agree on nothing, but the chord does not. (Rational curves,
/// circles, sines and closures take this; polynomial ones
/// [`polynomial_speed_integral`], whose bound is a proof.)
///
/// ```
/// use inbetween::{measure, spline::Nurbs};
/// use glam::DVec2;
/// // A heavy middle weight pulls the conic onto its control polygon, two legs of 100.
/// let p = [DVec2::ZERO, DVec2::new(100.0, 0.0), DVec2::new(100.0, 100.0)];
/// let corner = Nurbs::conic(p[0], p[1], p[2], 1e12).unwrap();
/// let l = measure::adaptive_speed_integral(&corner, 0.0, 1.0, 1e-9);
/// assert!((l - 200.0).abs() < 1e-6);
/// ```
pub fn adaptive_speed_integral<C: Differentiable + ?Sized>(
    curve: &C,
    t0: ScalarOf<C>,
    t1: ScalarOf<C>,
    accuracy: ScalarOf<C>,
) -> ScalarOf<C> {
    speed_integral_from(curve, t0, t1, accuracy, Start::Halves)
}

/// How [`speed_integral_from`] first divides its range.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Start {
    /// Two halves.
    Halves,
    /// One piece (a range known to hold no closed loop, whose chord would be zero: the
    /// halves of a NURBS's spans).
    Whole,
    /// Pieces halving towards the start, this many times (at most 60): for a speed that
    /// may be a spike at the start narrower than any node of the whole range sees (a
    /// NURBS span with weights far apart).
    Graded(u32),
}

/// [`adaptive_speed_integral`], its range first divided as `start` says.
pub(crate) fn speed_integral_from<C: Differentiable + ?Sized>(
    curve: &C,
    t0: ScalarOf<C>,
    t1: ScalarOf<C>,
    accuracy: ScalarOf<C>,
    start: Start,
) -> ScalarOf<C> {
    type S<C> = ScalarOf<C>;
    if t1 < t0 {
        return -speed_integral_from(curve, t1, t0, accuracy, start);
    }
    if !(t1 > t0) {
        return S::<C>::ZERO;
    }
    // (`length` scales by the largest component: no overflow of the squares.)
    let speed = |t: S<C>| curve.derivative(t, 1).length();
    let piece = |a: S<C>, b: S<C>, pa: C::Point, pb: C::Point| {
        let (k, g) = gauss_kronrod(&speed, a, b);
        let chord = (pb - pa).length();
        // Below a few ulps of the piece's own value the difference is rounding noise; a
        // piece too short to halve is taken as it is.
        let noise = S::<C>::epsilon() * S::<C>::from_f64(64.0) * k.abs().max(chord);
        let tiny = !((b - a).abs() > S::<C>::epsilon() * (a.abs() + b.abs()) * S::<C>::from_f64(4.0));
        let error = (k - g).abs().max(chord - k);
        let error = if tiny || error <= noise {
            0.0
        } else {
            error.to_f64()
        };
        // (A piece too short to halve whose rules disagree is a speed spike narrower than
        // the parameter's rounding: its chord, no longer than the curve, is the estimate.)
        let value = if tiny && (k - g).abs() > noise { chord } else { k };
        LengthPiece {
            a,
            b,
            pa,
            pb,
            value,
            error: if error.is_nan() { 0.0 } else { error },
        }
    };
    let tol = accuracy.abs().to_f64().max(S::<C>::epsilon().to_f64() * 16.0);
    let (p0, p1) = (curve.eval(t0), curve.eval(t1));
    let mut heap = std::collections::BinaryHeap::with_capacity(64);
    match start {
        Start::Whole => heap.push(piece(t0, t1, p0, p1)),
        Start::Halves => {
            let mid = (t0 + t1) * S::<C>::from_f64(0.5);
            let pm = curve.eval(mid);
            heap.push(piece(t0, mid, p0, pm));
            heap.push(piece(mid, t1, pm, p1));
        }
        Start::Graded(levels) => {
            let (mut b, mut pb) = (t1, p1);
            let mut width = t1 - t0;
            for _ in 0..levels.min(60) {
                width *= S::<C>::from_f64(0.5);
                let a = t0 + width;
                if !(a > t0 && a < b) {
                    break;
                }
                let pa = curve.eval(a);
                heap.push(piece(a, b, pa, pb));
                (b, pb) = (a, pa);
            }
            heap.push(piece(t0, b, p0, pb));
        }
    }
    let mut error: f64 = heap.iter().map(|p| p.error).sum();
    while heap.len() < MAX_LENGTH_PIECES {
        if error <= tol {
            // (The running sum drifts with its subtractions: confirm it.)
            error = heap.iter().map(|p| p.error).sum();
            let length: f64 = heap.iter().map(|p| p.value.to_f64()).sum();
            if error <= tol.max(f64::EPSILON * 64.0 * length.abs()) {
                break;
            }
        }
        let Some(worst) = heap.pop() else { break };
        if worst.error == 0.0 {
            heap.push(worst);
            break;
        }
        let m = (worst.a + worst.b) * S::<C>::from_f64(0.5);
        let pm = curve.eval(m);
        let (left, right) = (piece(worst.a, m, worst.pa, pm), piece(m, worst.b, pm, worst.pb));
        error += left.error + right.error - worst.error;
        heap.push(left);
        heap.push(right);
    }
    // Summed in the order of the parameter (the heap's order would sum large and small
    // values in no order).
    let mut pieces = heap.into_vec();
    pieces.sort_by(|x, y| x.a.partial_cmp(&y.a).unwrap_or(std::cmp::Ordering::Equal));
    pieces.iter().fold(S::<C>::ZERO, |sum, p| sum + p.value)
}

/// The largest degree [`polynomial_speed_integral`] handles (higher degrees use
/// [`adaptive_speed_integral`]).
pub const MAX_POLYNOMIAL_DEGREE: usize = 8;

/// The arc length `∫ |Q'(t)| dt` over `[t0, t1]` of a curve that is one polynomial of
/// degree at most `degree`, within `accuracy`, by Gauss-Legendre quadrature with an
/// a-priori error bound.
///
/// The squared speed `p(t) = |Q'(t)|²` is a polynomial, so the speed `√p` is analytic
/// away from the complex zeros of `p`. They are found once: in the plane `p = z z̄` with
/// `z = x' + i y'`, so they are the roots of `z` (a quadratic for a cubic, in closed
/// form) and their conjugates; in other dimensions the roots of `p` (Aberth-Ehrlich).
/// On a piece `[m - h, m + h]` the nearest zero `w` (in units of `h` from `m`) fixes the
/// Bernstein ellipse `ρ = |w ± √(w² - 1)|` in which `√p` is analytic, with
/// `|√p| ≤ M = √(|lead| Πⱼ (h a + |m - zⱼ|))` on it (`a = (ρ + 1/ρ)/2` its semi-major
/// axis), and the `n`-point Gauss rule is then within `(64/15) M h ρ⁻²ⁿ / (ρ² - 1)` of the
/// integral (Trefethen, *Approximation Theory and Approximation Practice*, Theorem
/// 19.3). The smallest order of 4, 8, ..., 32, 40, 48, 56, 64, 80, 96, 128 that meets the piece's share of the
/// accuracy is used; otherwise (a cusp or a tight turn nearby) the piece is halved. A
/// piece so small that `2h · max √p` is within its share is accepted as it is. The result
/// is within `accuracy` of the exact length (rounding aside: the accuracy is floored at
/// 64 ulp of the length).
///
/// ```
/// use inbetween::{CubicBez, measure};
/// use glam::DVec2;
/// // A straight cubic with evenly spaced control points has length 3.
/// let q = CubicBez::new(DVec2::ZERO, DVec2::X, DVec2::X * 2.0, DVec2::X * 3.0);
/// let l = measure::polynomial_speed_integral(&q, 3, 0.0, 1.0, 1e-12);
/// assert!((l - 3.0).abs() < 1e-12);
/// ```
pub fn polynomial_speed_integral<C: Differentiable + ?Sized>(
    curve: &C,
    degree: usize,
    t0: ScalarOf<C>,
    t1: ScalarOf<C>,
    accuracy: ScalarOf<C>,
) -> ScalarOf<C> {
    if t1 < t0 {
        return -polynomial_speed_integral(curve, degree, t1, t0, accuracy);
    }
    if degree == 0 || !(t1 > t0) {
        return ScalarOf::<C>::ZERO;
    }
    let degree = degree.min(MAX_POLYNOMIAL_DEGREE);
    let speed = SpeedZeros::new(curve, degree, t0, t1);
    let (a, b) = (t0.to_f64(), t1.to_f64());
    let (h, m) = ((b - a) * 0.5, (a + b) * 0.5);
    let max_p = speed.max_on_disk(m, h);
    // A squared speed beyond 2^±800 (coordinates beyond about 10^±120, or underflowed
    // to zero): its squares overflow or underflow, so the integral is of the curve
    // scaled by a power of two, scaled back (exact). The derivatives' own size decides.
    if !(max_p < 2f64.powi(800)) || max_p < 2f64.powi(-800) {
        let v = taylor_of_derivative(curve, degree, ScalarOf::<C>::from_f64(m));
        let size = v[..degree]
            .iter()
            .fold(0.0f64, |s, vi| s.max(vi.max_abs_component().to_f64()));
        if let Some(factor) = crate::draw::extreme_factor(size) {
            let factor = ScalarOf::<C>::from_f64(factor);
            let scaled = ScaledCurve { curve, factor };
            let speed = SpeedZeros::new(&scaled, degree, t0, t1);
            let max_p = speed.max_on_disk(m, h);
            return speed_integral_in_range(&scaled, degree, &speed, max_p, (a, b), accuracy * factor)
                / factor;
        }
    }
    speed_integral_in_range(curve, degree, &speed, max_p, (a, b), accuracy)
}

/// The rest of [`polynomial_speed_integral`], once the squared speed is in range:
/// `max_p` bounds it on the disk about `[a, b]`.
fn speed_integral_in_range<C: Differentiable + ?Sized>(
    curve: &C,
    degree: usize,
    speed: &SpeedZeros,
    max_p: f64,
    (a, b): (f64, f64),
    accuracy: ScalarOf<C>,
) -> ScalarOf<C> {
    // An upper bound of the length, (b - a) max √p, sets the rounding floor.
    let floor = ScalarOf::<C>::epsilon().to_f64() * 64.0 * (b - a) * max_p.sqrt();
    let tol = accuracy.abs().to_f64().max(floor).max(f64::MIN_POSITIVE);
    let mut budget = 4096usize;
    polynomial_rec(curve, degree, speed, a, b, tol, &mut budget)
}

/// A curve scaled by `factor` about the origin (for `polynomial_speed_integral` at
/// extreme coordinates; a power of two, so the scaling is exact).
struct ScaledCurve<'a, C: ?Sized + Curve> {
    curve: &'a C,
    factor: ScalarOf<C>,
}

impl<C: ?Sized + Curve> Curve for ScaledCurve<'_, C> {
    type Point = C::Point;
    fn eval(&self, t: ScalarOf<C>) -> C::Point {
        self.curve.eval(t) * self.factor
    }
    fn domain(&self) -> (ScalarOf<C>, ScalarOf<C>) {
        self.curve.domain()
    }
}

impl<C: ?Sized + Differentiable> Differentiable for ScaledCurve<'_, C> {
    fn derivative(&self, t: ScalarOf<C>, order: usize) -> C::Point {
        self.curve.derivative(t, order) * self.factor
    }
    fn max_derivative_order(&self) -> usize {
        self.curve.max_derivative_order()
    }
    fn polynomial_degree(&self) -> Option<usize> {
        self.curve.polynomial_degree()
    }
}

/// [`polynomial_speed_integral`] for a plane cubic given by its power-form
/// coefficients (`Q(t) = a t³ + b t² + c t + d`, each `[x, y]`): the same bound and the
/// same splitting, computed directly. The speed is `|z(t)|` with `z = x' + i y'` a
/// complex quadratic, so `|z| = |lead| Πⱼ |t - zⱼ|` over its (at most two) zeros, found
/// once in closed form; on a piece `[m - h, m + h]` the nearest zero fixes the Bernstein
/// ellipse `ρ` and `M ≤ |lead| Πⱼ (h a + |m - zⱼ|)` on it (`a` its semi-major axis).
/// The computation is in `f64`; `epsilon` is the precision of the caller's values (the
/// accuracy is floored at 64 of its ulps of the length).
pub(crate) fn plane_cubic_speed_integral(
    coef: [[f64; 2]; 3],
    t0: f64,
    t1: f64,
    accuracy: f64,
    epsilon: f64,
) -> f64 {
    if t1 < t0 {
        return -plane_cubic_speed_integral(coef, t1, t0, accuracy, epsilon);
    }
    if !(t1 > t0) {
        return 0.0;
    }
    // Coefficients whose squares overflow or underflow (coordinates beyond about
    // 10^±120): the integral of the curve scaled by a power of two, scaled back (exact).
    let size = coef.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if let Some(factor) = crate::draw::extreme_factor(size) {
        let scaled = coef.map(|c| c.map(|v| v * factor));
        return plane_cubic_speed_integral(scaled, t0, t1, accuracy * factor, epsilon) / factor;
    }
    let speed = PlaneSpeed::new(coef, t0, t1);
    let (h, m) = ((t1 - t0) * 0.5, (t0 + t1) * 0.5);
    // The rounding floor, from the upper bound 2h max|z| of the length.
    let floor = epsilon * 64.0 * (2.0 * h) * speed.bound(m, h);
    let tol = accuracy.abs().max(floor).max(f64::MIN_POSITIVE);
    let mut budget = 4096usize;
    speed.integral(t0, t1, tol, &mut budget)
}

/// The smallest Gauss-Legendre order in [`ORDERS`] with `lhs ≤ ρ^(2n) · factor`, if
/// any: the powers `ρ⁸ … ρ¹²⁸` by squaring and the orders' powers as their products (a
/// shallow tree of multiplications rather than a chain).
#[inline]
fn order_for(rho: f64, lhs: f64, factor: f64) -> Option<usize> {
    let r2 = rho * rho;
    let r4 = r2 * r2;
    let q8 = r4 * r4;
    let q16 = q8 * q8;
    let q32 = q16 * q16;
    let q64 = q32 * q32;
    let q128 = q64 * q64;
    // ρ^(2n) for the entries of ORDERS: n = 4, 8, ..., 32, 40, 48, 56, 64, 80, 96, 128.
    let powers = [
        q8,
        q16,
        q16 * q8,
        q32,
        q32 * q8,
        q32 * q16,
        q32 * (q16 * q8),
        q64,
        q64 * q16,
        q64 * q32,
        q64 * (q32 * q16),
        q128,
        q128 * q32,
        q128 * q64,
        q128 * q128,
    ];
    for (&n, p) in ORDERS.iter().zip(powers) {
        if !(lhs > p * factor) {
            return Some(n);
        }
    }
    None
}

/// A plane cubic's `Q'` (power form in `t`, `[x, y]`: `Q' = 3a t² + 2b t + c`) and the
/// zeros of `z = x' + i y'` with its leading coefficient's modulus.
struct PlaneSpeed {
    coef: [[f64; 2]; 3],
    zeros: [Complex; 2],
    count: usize,
    lead: f64,
}

impl PlaneSpeed {
    fn new(coef: [[f64; 2]; 3], t0: f64, t1: f64) -> Self {
        let [a, b, c] = coef;
        // Solved about the middle m, in s = (t - m)/h, where the coefficients are of
        // similar size: z = U0 + U1 s + U2 s².
        let h = (t1 - t0) * 0.5;
        let m = t0 + h;
        let u0 = Complex::new(
            (3.0 * a[0] * m + 2.0 * b[0]) * m + c[0],
            (3.0 * a[1] * m + 2.0 * b[1]) * m + c[1],
        );
        let u1 = Complex::new(
            (6.0 * a[0] * m + 2.0 * b[0]) * h,
            (6.0 * a[1] * m + 2.0 * b[1]) * h,
        );
        let u2 = Complex::new(3.0 * a[0] * h * h, 3.0 * a[1] * h * h);
        let mut zeros = [Complex::ZERO; 2];
        let to_t = |w: Complex| Complex::new(m + h * w.re, h * w.im);
        // Exact zeros lower the degree, as in `roots`; the modulus of the leading
        // coefficient is that of `t`'s power, hence the division by powers of h.
        let (count, lead) = if u2 != Complex::ZERO {
            // s = (-U1 ± √(U1² - 4 U2 U0)) / 2 U2, the pair taken stably.
            let d = (u1 * u1 - u2 * u0 * 4.0).sqrt();
            let sign = if u1.re * d.re + u1.im * d.im >= 0.0 {
                1.0
            } else {
                -1.0
            };
            let q = (u1 + d * sign) * -0.5;
            if q != Complex::ZERO {
                zeros = [to_t(q / u2), to_t(u0 / q)];
            } else {
                zeros = [to_t(Complex::ZERO); 2];
            }
            (2, u2.abs() / (h * h))
        } else if u1 != Complex::ZERO {
            zeros[0] = to_t(-u0 / u1);
            (1, u1.abs() / h)
        } else {
            (0, u0.abs())
        };
        PlaneSpeed {
            coef,
            zeros,
            count,
            lead,
        }
    }

    /// An upper bound of `|z|` on the disk of radius `r` about the real point `m`.
    #[inline]
    fn bound(&self, m: f64, r: f64) -> f64 {
        self.zeros[..self.count]
            .iter()
            .fold(self.lead, |acc, z| acc * (r + Complex::new(z.re - m, z.im).abs()))
    }

    /// `∫ₐᵇ |z|` within `tol`, as `polynomial_rec`, with shortcuts that keep the bound
    /// rigorous and shorten its chain of square roots and divisions: the ellipse through
    /// the nearest zero has semi-major axis `α` (the least of the zeros' `αⱼ`) and
    /// semi-minor `β = √(α² - 1)`, so `ρ = α + β` and `ρ² - 1 = 2ρβ` without dividing;
    /// `|m - zⱼ| ≤ h αⱼ` (a point on an ellipse with foci `m ± h` is no farther from `m`
    /// than its semi-major axis), which saves two square roots; and the order test
    /// `need ≤ ρ^(2n)` is made as `(64/15) M h ≤ ρ^(2n) · 2ρβ · tol`.
    fn integral(&self, a: f64, b: f64, tol: f64, budget: &mut usize) -> f64 {
        let h = (b - a) * 0.5;
        let m = a + h;
        let mut semis = [f64::INFINITY; 2];
        for (z, semi_j) in self.zeros[..self.count].iter().zip(&mut semis) {
            let (x, y) = ((z.re - m) / h, z.im / h);
            *semi_j = 0.5 * (((x - 1.0) * (x - 1.0) + y * y).sqrt() + ((x + 1.0) * (x + 1.0) + y * y).sqrt());
        }
        let near = usize::from(semis[1] < semis[0]);
        // No zero near (constant speed, or all far away): the bound at ρ = 1000, whose
        // ellipse has α = 500.0005.
        let semi = semis[near].min(500.0005);
        let minor = (semi * semi - 1.0).max(0.0).sqrt();
        let rho = semi + minor;
        if rho > 1.0 + 1e-9 {
            // M ≤ |lead| Π (h α + |m - zⱼ|) ≤ |lead| hᵏ Π (α + αⱼ).
            let mut bound = self.lead;
            for &sj in &semis[..self.count] {
                bound *= h * (semi + sj);
            }
            // (64/15) M h ρ^(-2n) / (ρ² - 1) ≤ tol.
            if let Some(n) = order_for(rho, 64.0 / 15.0 * bound * h, 2.0 * rho * minor * tol) {
                return self.rule(n, a, b);
            }
        }
        let tiny = !(h > f64::EPSILON * (a.abs() + b.abs()) * 4.0);
        if 2.0 * h * self.bound(m, h) <= tol || *budget == 0 || tiny {
            return self.rule(8, a, b);
        }
        *budget -= 1;
        let nearest = if self.count > 0 { self.zeros[near].re } else { m };
        let cut = nearest.clamp(a + 0.2 * (b - a), b - 0.2 * (b - a));
        let share = tol / (b - a);
        self.integral(a, cut, share * (cut - a), budget) + self.integral(cut, b, share * (b - cut), budget)
    }

    /// The `n`-point rule on `[a, b]`, from the Taylor expansion of `Q'` about the middle.
    fn rule(&self, n: usize, a: f64, b: f64) -> f64 {
        let [ca, cb, cc] = self.coef;
        let h = (b - a) * 0.5;
        let m = a + h;
        let v0 = [
            (3.0 * ca[0] * m + 2.0 * cb[0]) * m + cc[0],
            (3.0 * ca[1] * m + 2.0 * cb[1]) * m + cc[1],
        ];
        let v1 = [6.0 * ca[0] * m + 2.0 * cb[0], 6.0 * ca[1] * m + 2.0 * cb[1]];
        let v2 = [3.0 * ca[0], 3.0 * ca[1]];
        let (xs, ws) = rule(n);
        let t = [
            [v0[0], v0[1], 0.0, 0.0],
            [v1[0], v1[1], 0.0, 0.0],
            [v2[0], v2[1], 0.0, 0.0],
        ];
        cubic_rule::<2>(&t, xs, ws, h) * h
    }
}

/// The complex zeros of a polynomial curve's squared speed and its leading coefficient
/// (`|p(z)| = |lead| Πⱼ |z - zⱼ|`), in `f64`. In the plane only the zeros of
/// `x' + i y'` are kept (`paired`): `p` has each of them and its conjugate, which lie at
/// the same distances from any real point.
struct SpeedZeros {
    zeros: [Complex; 2 * MAX_POLYNOMIAL_DEGREE],
    count: usize,
    lead: f64,
    paired: bool,
    /// For cubics and lower degrees in up to four dimensions: `Q'` about `centre` as
    /// `V0 + V1 s + V2 s²`, per component, in `f64`.
    taylor: Option<[[f64; 4]; 3]>,
    centre: f64,
}

impl SpeedZeros {
    fn new<C: Differentiable + ?Sized>(curve: &C, degree: usize, t0: ScalarOf<C>, t1: ScalarOf<C>) -> Self {
        // Taylor coefficients of Q' about the middle: V_i = Q^(i+1)(c) / i!.
        let c = (t0 + t1) * ScalarOf::<C>::from_f64(0.5);
        let centre = c.to_f64();
        let v = taylor_of_derivative(curve, degree, c);
        let shift = |z: Complex| Complex::new(z.re + centre, z.im);
        let dim = <C::Point as Vector>::DIM;
        let taylor = (degree <= 3 && dim <= 4).then(|| {
            let mut t = [[0.0; 4]; 3];
            for (i, ti) in t.iter_mut().enumerate().take(degree) {
                for (d, x) in ti.iter_mut().enumerate().take(dim) {
                    *x = v[i].component(d).to_f64();
                }
            }
            t
        });
        let mut out = SpeedZeros {
            zeros: [Complex::ZERO; 2 * MAX_POLYNOMIAL_DEGREE],
            count: 0,
            lead: 0.0,
            paired: dim == 2,
            taylor,
            centre,
        };
        if out.paired {
            // p = z z̄ with z = x' + i y'.
            let mut coef = [Complex::ZERO; MAX_POLYNOMIAL_DEGREE];
            for (k, vi) in v.iter().enumerate().take(degree) {
                coef[k] = Complex::new(vi.component(0).to_f64(), vi.component(1).to_f64());
            }
            let zs = roots(&coef[..degree]);
            let lead = coef.get(zs.as_slice().len()).map_or(0.0, |l| l.abs());
            for &z in zs.as_slice() {
                out.zeros[out.count] = shift(z);
                out.count += 1;
            }
            out.lead = lead * lead;
        } else {
            let mut p = [Complex::ZERO; 2 * MAX_POLYNOMIAL_DEGREE - 1];
            for i in 0..degree {
                for j in 0..degree {
                    p[i + j].re += v[i].dot(v[j]).to_f64();
                }
            }
            let zs = roots(&p[..2 * degree - 1]);
            out.lead = p.get(zs.as_slice().len()).map_or(0.0, |l| l.abs());
            for &z in zs.as_slice() {
                out.zeros[out.count] = shift(z);
                out.count += 1;
            }
        }
        out
    }

    fn zeros(&self) -> &[Complex] {
        &self.zeros[..self.count]
    }

    /// An upper bound of `|p|` on the disk of radius `r` about the real point `m`.
    fn max_on_disk(&self, m: f64, r: f64) -> f64 {
        let product = self.zeros().iter().fold(1.0, |acc, z| {
            let d = r + Complex::new(z.re - m, z.im).abs();
            acc * if self.paired { d * d } else { d }
        });
        self.lead * product
    }
}

/// `V_i = Q^(i+1)(t) / i!` for `i < degree`: the Taylor coefficients of `Q'` about `t`.
#[inline]
fn taylor_of_derivative<C: Differentiable + ?Sized>(
    curve: &C,
    degree: usize,
    t: ScalarOf<C>,
) -> [C::Point; MAX_POLYNOMIAL_DEGREE] {
    let mut v = [<C::Point as Vector>::ZERO; MAX_POLYNOMIAL_DEGREE];
    let mut factorial = ScalarOf::<C>::ONE;
    for (i, vi) in v.iter_mut().enumerate().take(degree) {
        if i > 0 {
            factorial *= ScalarOf::<C>::from_usize(i);
        }
        *vi = curve.derivative(t, i + 1) / factorial;
    }
    v
}

fn polynomial_rec<C: Differentiable + ?Sized>(
    curve: &C,
    degree: usize,
    speed: &SpeedZeros,
    a: f64,
    b: f64,
    tol: f64,
    budget: &mut usize,
) -> ScalarOf<C> {
    let h = (b - a) * 0.5;
    let m = a + h;
    // The largest Bernstein ellipse about [a, b] free of zeros: for a zero w (in units
    // of h from m), ρ = max |w ± √(w² - 1)|.
    let mut rho = f64::INFINITY;
    let mut nearest = m;
    for &z in speed.zeros() {
        // The ellipse through w with foci ±1 has semi-major axis (|w - 1| + |w + 1|)/2.
        let (x, y) = ((z.re - m) / h, z.im / h);
        let semi = 0.5 * (((x - 1.0) * (x - 1.0) + y * y).sqrt() + ((x + 1.0) * (x + 1.0) + y * y).sqrt());
        let r = semi + (semi * semi - 1.0).max(0.0).sqrt();
        if r < rho {
            rho = r;
            nearest = z.re;
        }
    }
    if !(rho < 1e3) {
        // No zero near (constant speed, or all far away): the bound at ρ = 1000.
        rho = 1e3;
    }
    if rho > 1.0 + 1e-9 {
        let semi = (rho + 1.0 / rho) * 0.5;
        let bound_m = speed.max_on_disk(m, h * semi).sqrt();
        // (64/15) M h ρ^(-2n) / (ρ² - 1) ≤ tol  ⇔  ρ^(2n) ≥ need.
        let need = 64.0 / 15.0 * bound_m * h / ((rho * rho - 1.0) * tol);
        // ρ^(2n) for the orders in turn (all multiples of 4).
        let q4 = (rho * rho) * (rho * rho);
        let step = q4 * q4;
        let mut power = 1.0;
        let mut reached = 0;
        for n in ORDERS {
            while reached < n {
                power *= step;
                reached += 4;
            }
            if !(need > power) {
                return speed_rule(curve, speed, degree, n, a, b);
            }
        }
    }
    // Too close to a zero of the speed for a rule of order 128. A piece whose crude bound
    // (integral and rule both within [0, 2h max √p]) already meets its share is done.
    let max_p = speed.max_on_disk(m, h);
    let tiny = !(h > f64::EPSILON * (a.abs() + b.abs()) * 4.0);
    if 2.0 * h * max_p.sqrt() <= tol || *budget == 0 || tiny {
        return speed_rule(curve, speed, degree, 8, a, b);
    }
    *budget -= 1;
    // Split under the nearest zero (so each half has it off its end), but not too close
    // to an end; the accuracy is shared in proportion.
    let cut = nearest.clamp(a + 0.2 * (b - a), b - 0.2 * (b - a));
    let share = tol / (b - a);
    polynomial_rec(curve, degree, speed, a, cut, share * (cut - a), budget)
        + polynomial_rec(curve, degree, speed, cut, b, share * (b - cut), budget)
}

/// The nodes and weights of the `n`-point rule (`n` one of [`ORDERS`]).
fn rule(n: usize) -> (&'static [f64], &'static [f64]) {
    match n {
        4 => (&X4, &W4),
        8 => (&X8, &W8),
        12 => (&X12, &W12),
        16 => (&X16, &W16),
        20 => (&X20, &W20),
        24 => (&X24, &W24),
        28 => (&X28, &W28),
        32 => (&X32, &W32),
        40 => (&X40, &W40),
        48 => (&X48, &W48),
        56 => (&X56, &W56),
        64 => (&X64, &W64),
        80 => (&X80, &W80),
        96 => (&X96, &W96),
        _ => (&X128, &W128),
    }
}

/// The `n`-point Gauss-Legendre rule for `∫ₐᵇ |Q'(t)| dt` of a polynomial curve of
/// `degree`, from the Taylor expansion of `Q'` about the middle `m`: at the pair of
/// nodes `m ± s`, `Q' = E ± O` with `E` the even and `O` the odd part in `s`, so each
/// pair costs one polynomial in `s²` and two square roots. Cubics and lower degrees in up
/// to four dimensions run in `f64` over plain arrays (the loop vectorises).
fn speed_rule<C: Differentiable + ?Sized>(
    curve: &C,
    speed: &SpeedZeros,
    degree: usize,
    n: usize,
    a: f64,
    b: f64,
) -> ScalarOf<C> {
    type S<C> = ScalarOf<C>;
    let (xs, ws) = rule(n);
    let half = (b - a) * 0.5;
    if let Some(t) = speed.taylor {
        // Re-centre the expansion at the middle m: V0 + V1 δ + V2 δ², V1 + 2 V2 δ, V2.
        let delta = a + half - speed.centre;
        let mut c = [[0.0; 4]; 3];
        for d in 0..4 {
            c[0][d] = t[0][d] + delta * (t[1][d] + delta * t[2][d]);
            c[1][d] = t[1][d] + 2.0 * delta * t[2][d];
            c[2][d] = t[2][d];
        }
        let sum = match <C::Point as Vector>::DIM {
            1 => cubic_rule::<1>(&c, xs, ws, half),
            2 => cubic_rule::<2>(&c, xs, ws, half),
            3 => cubic_rule::<3>(&c, xs, ws, half),
            _ => cubic_rule::<4>(&c, xs, ws, half),
        };
        return S::<C>::from_f64(sum * half);
    }
    let m = S::<C>::from_f64(a + half);
    let v = taylor_of_derivative(curve, degree, m);
    let half = S::<C>::from_f64(half);
    let mut sum = S::<C>::ZERO;
    for (&x, &w) in xs.iter().zip(ws) {
        let dx = half * S::<C>::from_f64(x);
        let dx2 = dx * dx;
        // Even part Σ V_2k s^2k and odd part s Σ V_2k+1 s^2k, by Horner in s².
        let (mut even, mut odd) = (<C::Point as Vector>::ZERO, <C::Point as Vector>::ZERO);
        for i in (0..degree).rev() {
            if i % 2 == 0 {
                even = even * dx2 + v[i];
            } else {
                odd = odd * dx2 + v[i];
            }
        }
        let odd = odd * dx;
        sum += ((even + odd).length_squared().sqrt() + (even - odd).length_squared().sqrt())
            * S::<C>::from_f64(w);
    }
    sum * half
}

/// `Σ w (|E + O| + |E - O|)` over the nodes for `Q' = V0 + V1 s + V2 s²` in `D`
/// components: `E = V0 + V2 s²`, `O = V1 s`. Four nodes at a time in separate lanes (a
/// float sum is not reordered by the compiler, so the lanes are written out), compiled
/// for AVX2 where the processor has it.
#[inline]
fn cubic_rule<const D: usize>(v: &[[f64; 4]; 3], xs: &[f64], ws: &[f64], half: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { cubic_rule_avx2::<D>(v, xs, ws, half) };
        }
    }
    cubic_rule_lanes::<D>(v, xs, ws, half)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn cubic_rule_avx2<const D: usize>(v: &[[f64; 4]; 3], xs: &[f64], ws: &[f64], half: f64) -> f64 {
    cubic_rule_lanes::<D>(v, xs, ws, half)
}

#[inline(always)]
fn cubic_rule_lanes<const D: usize>(v: &[[f64; 4]; 3], xs: &[f64], ws: &[f64], half: f64) -> f64 {
    const L: usize = 4;
    let mut lanes = [0.0; L];
    let full = xs.len() / L * L;
    for (xc, wc) in xs[..full].chunks_exact(L).zip(ws[..full].chunks_exact(L)) {
        let (mut plus, mut minus) = ([0.0; L], [0.0; L]);
        for d in 0..D {
            for k in 0..L {
                let s = half * xc[k];
                let e = v[0][d] + v[2][d] * (s * s);
                let o = v[1][d] * s;
                plus[k] += (e + o) * (e + o);
                minus[k] += (e - o) * (e - o);
            }
        }
        for k in 0..L {
            lanes[k] += wc[k] * (plus[k].sqrt() + minus[k].sqrt());
        }
    }
    let mut sum = (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
    for (&x, &w) in xs[full..].iter().zip(&ws[full..]) {
        let s = half * x;
        let (mut plus, mut minus) = (0.0, 0.0);
        for d in 0..D {
            let e = v[0][d] + v[2][d] * (s * s);
            let o = v[1][d] * s;
            plus += (e + o) * (e + o);
            minus += (e - o) * (e - o);
        }
        sum += w * (plus.sqrt() + minus.sqrt());
    }
    sum
}

/// Arc length for every differentiable curve.
pub trait ArcLength: Differentiable {
    /// The length of the whole curve, within `accuracy` (absolute, in the curve's units).
    ///
    /// ```
    /// use inbetween::{Circle, measure::ArcLength};
    /// use glam::DVec2;
    /// let c = Circle::new(DVec2::ZERO, 2.0).unwrap();
    /// assert!((c.arclen(1e-12) - 4.0 * std::f64::consts::PI).abs() < 1e-12);
    /// ```
    fn arclen(&self, accuracy: ScalarOf<Self>) -> ScalarOf<Self> {
        let (a, b) = self.domain();
        self.arclen_range(a, b, accuracy)
    }

    /// The length between parameters `t0` and `t1` (negative when `t1 < t0`).
    fn arclen_range(
        &self,
        t0: ScalarOf<Self>,
        t1: ScalarOf<Self>,
        accuracy: ScalarOf<Self>,
    ) -> ScalarOf<Self> {
        self.speed_integral(t0, t1, accuracy)
    }

    /// The parameter where the length from the start of the domain reaches `s` (clamped
    /// to the curve), within `accuracy` in length: safeguarded Newton iteration on
    /// `L(t) - s` with `L' = |Q'|`, keeping a bracket and bisecting when a step leaves
    /// it or the speed vanishes.
    fn inv_arclen(&self, s: ScalarOf<Self>, accuracy: ScalarOf<Self>) -> ScalarOf<Self> {
        let (a, b) = self.domain();
        let quarter = accuracy * ScalarOf::<Self>::from_f64(0.25);
        let total = self.arclen_range(a, b, quarter);
        if !(s > ScalarOf::<Self>::ZERO) {
            return a;
        }
        if s >= total {
            return b;
        }
        let (mut lo, mut hi) = (a, b);
        let mut t = a + (b - a) * (s / total);
        let mut len = self.arclen_range(a, t, quarter);
        for _ in 0..100 {
            let err = len - s;
            if err.abs() <= accuracy * ScalarOf::<Self>::from_f64(0.5) {
                break;
            }
            if err > ScalarOf::<Self>::ZERO {
                hi = t;
            } else {
                lo = t;
            }
            let speed = self.derivative(t, 1).length();
            let newton = t - err / speed;
            let next = if speed > ScalarOf::<Self>::ZERO && newton > lo && newton < hi {
                newton
            } else {
                (lo + hi) * ScalarOf::<Self>::from_f64(0.5)
            };
            len += self.arclen_range(t, next, quarter);
            t = next;
        }
        t
    }
}

impl<C: Differentiable + ?Sized> ArcLength for C {}

/// A curve re-parameterised by arc length: `R(s) = Q(t(s))` for `0 ≤ s ≤ L`, so equal
/// steps in `s` are equal distances along the curve (constant speed 1).
///
/// Built with a table of `(sᵢ, tᵢ)` at `segments` equal parameter steps; each
/// evaluation starts Newton's method from the table's interpolated guess, so `t(s)` is
/// found to `accuracy` in length.
///
/// ```
/// use inbetween::{CubicBez, Curve, measure::ArcLengthParam};
/// use glam::DVec2;
/// let q = CubicBez::new(DVec2::ZERO, DVec2::new(0.0, 3.0), DVec2::new(4.0, 3.0), DVec2::new(4.0, 0.0));
/// let r = ArcLengthParam::new(q, 1e-9);
/// let l = r.length();
/// // Points a tenth of the length apart are (almost exactly) a tenth of the length apart along the curve.
/// let (a, b) = (r.eval(0.3 * l), r.eval(0.4 * l));
/// assert!(a.distance(b) <= 0.1 * l + 1e-9);
/// ```
#[derive(Clone, Debug)]
pub struct ArcLengthParam<C: Curve> {
    curve: C,
    table_s: Vec<ScalarOf<C>>,
    table_t: Vec<ScalarOf<C>>,
    accuracy: ScalarOf<C>,
}

impl<C: Differentiable> ArcLengthParam<C> {
    /// The arc-length view of `curve`, with positions accurate to `accuracy` in length.
    ///
    /// Its table holds the length at 32 equal steps of the parameter, or one step per
    /// smooth piece of a longer curve ([`smooth_pieces`](Differentiable::smooth_pieces),
    /// up to 2¹⁶), so that a lookup measures about one piece.
    pub fn new(curve: C, accuracy: ScalarOf<C>) -> Self {
        let segments = curve.smooth_pieces().clamp(32, 1 << 16);
        let (a, b) = curve.domain();
        let n = ScalarOf::<C>::from_usize(segments);
        let table_t: Vec<_> = (0..=segments)
            .map(|i| a + (b - a) * ScalarOf::<C>::from_usize(i) / n)
            .collect();
        let mut table_s = vec![ScalarOf::<C>::ZERO];
        let share = accuracy / n;
        for w in table_t.windows(2) {
            let last = table_s[table_s.len() - 1];
            table_s.push(last + curve.arclen_range(w[0], w[1], share));
        }
        ArcLengthParam {
            curve,
            table_s,
            table_t,
            accuracy,
        }
    }

    /// The total length `L`.
    pub fn length(&self) -> ScalarOf<C> {
        self.table_s[self.table_s.len() - 1]
    }

    /// The curve parameter `t(s)` at length `s` (clamped to `[0, L]`).
    pub fn param_at(&self, s: ScalarOf<C>) -> ScalarOf<C> {
        let zero = ScalarOf::<C>::ZERO;
        let s = s.max(zero).min(self.length());
        let i = self
            .table_s
            .partition_point(|&x| x <= s)
            .clamp(1, self.table_s.len() - 1)
            - 1;
        let (s0, s1) = (self.table_s[i], self.table_s[i + 1]);
        let (mut lo, mut hi) = (self.table_t[i], self.table_t[i + 1]);
        let span = s1 - s0;
        let mut t = if span > zero {
            lo + (hi - lo) * ((s - s0) / span)
        } else {
            lo
        };
        let tol = self.accuracy * ScalarOf::<C>::from_f64(0.25);
        let mut len = s0 + self.curve.arclen_range(lo, t, tol);
        for _ in 0..60 {
            let err = len - s;
            if err.abs() <= self.accuracy * ScalarOf::<C>::from_f64(0.5) {
                break;
            }
            if err > zero {
                hi = t;
            } else {
                lo = t;
            }
            let speed = self.curve.derivative(t, 1).length();
            let newton = t - err / speed;
            let next = if speed > zero && newton > lo && newton < hi {
                newton
            } else {
                (lo + hi) * ScalarOf::<C>::from_f64(0.5)
            };
            len += self.curve.arclen_range(t, next, tol);
            t = next;
        }
        t
    }

    /// The underlying curve.
    pub fn curve(&self) -> &C {
        &self.curve
    }

    /// The unit tangent `dR/ds = Q'/|Q'|` at length `s` (`None` where the curve stops).
    pub fn tangent_at(&self, s: ScalarOf<C>) -> Option<C::Point> {
        self.curve.unit_tangent(self.param_at(s))
    }

    /// The point at normalised time `τ ∈ [0, 1]` under a speed profile: `R(L · ease(τ))`.
    /// `ease` maps `[0, 1]` to `[0, 1]` (an easing function or a 1-D timing curve).
    pub fn eval_eased(&self, tau: ScalarOf<C>, ease: impl Fn(ScalarOf<C>) -> ScalarOf<C>) -> C::Point {
        self.eval(self.length() * ease(tau))
    }
}

impl<C: Differentiable> Curve for ArcLengthParam<C> {
    type Point = C::Point;
    fn eval(&self, s: ScalarOf<C>) -> C::Point {
        self.curve.eval(self.param_at(s))
    }
    fn domain(&self) -> (ScalarOf<C>, ScalarOf<C>) {
        (ScalarOf::<C>::ZERO, self.length())
    }
}
