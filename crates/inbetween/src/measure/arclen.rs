//! Arc length, its inverse, and the arc-length (constant-speed) parameterisation.
//!
//! The length `L = ∫ |Q'(t)| dt` is integrated by adaptive Gauss-Kronrod quadrature
//! (7-point Gauss nested in 15-point Kronrod, see [`integrate`]): an interval is accepted
//! when the two rules agree to its share of the requested accuracy, otherwise it is
//! halved. For smooth integrands the difference overestimates the error by orders of
//! magnitude, so the result is within `accuracy` of the true length; kinks of the speed
//! (cusps, where `|Q'|` touches zero) are resolved by the bisection. Tested against 30-digit
//! quadrature (`tests/data/arclen.json`).

use crate::curve::{Curve, Differentiable, ScalarOf};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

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
        // sqrt(|Q'|²) directly: the robust `length` is slower and only matters for
        // coordinates beyond 1e150.
        integrate(
            &|t| self.derivative(t, 1).length_squared().sqrt(),
            t0,
            t1,
            accuracy,
        )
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
    pub fn new(curve: C, accuracy: ScalarOf<C>) -> Self {
        let segments = 32;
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
