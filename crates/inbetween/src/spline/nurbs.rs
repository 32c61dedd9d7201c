//! NURBS: rational B-splines, exact circles, arcs and conics.

use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use crate::basis::binomial;
use crate::curve::{Curve, Differentiable};
use crate::error::{Error, Result};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst, ToPrimitive};
use crate::vector::{Scalar, Vector, Vector2};

use super::BSpline;
use crate::curves::Bezier;

/// A point in homogeneous coordinates `(w·P, w)`: the control points of a NURBS are
/// these, and the curve is the ordinary B-spline of them, projected by dividing by `w`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Homogeneous<P: Vector> {
    /// The weighted point `w·P`.
    pub wp: P,
    /// The weight `w`.
    pub w: P::Scalar,
}

impl<P: Vector> Homogeneous<P> {
    /// `(w·p, w)`.
    pub fn new(p: P, w: P::Scalar) -> Self {
        Homogeneous { wp: p * w, w }
    }
    /// The projected point `wp / w`.
    pub fn project(self) -> P {
        self.wp / self.w
    }
}

impl<P: Vector> Add for Homogeneous<P> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Homogeneous {
            wp: self.wp + o.wp,
            w: self.w + o.w,
        }
    }
}
impl<P: Vector> Sub for Homogeneous<P> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Homogeneous {
            wp: self.wp - o.wp,
            w: self.w - o.w,
        }
    }
}
impl<P: Vector> Neg for Homogeneous<P> {
    type Output = Self;
    fn neg(self) -> Self {
        Homogeneous {
            wp: -self.wp,
            w: -self.w,
        }
    }
}
impl<P: Vector> Mul<P::Scalar> for Homogeneous<P> {
    type Output = Self;
    fn mul(self, s: P::Scalar) -> Self {
        Homogeneous {
            wp: self.wp * s,
            w: self.w * s,
        }
    }
}
impl<P: Vector> Div<P::Scalar> for Homogeneous<P> {
    type Output = Self;
    fn div(self, s: P::Scalar) -> Self {
        Homogeneous {
            wp: self.wp / s,
            w: self.w / s,
        }
    }
}
impl<P: Vector> AddAssign for Homogeneous<P> {
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl<P: Vector> SubAssign for Homogeneous<P> {
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<P: Vector> Vector for Homogeneous<P> {
    type Scalar = P::Scalar;
    const DIM: usize = P::DIM + 1;
    const ZERO: Self = Homogeneous {
        wp: P::ZERO,
        w: <P::Scalar as Scalar>::ZERO,
    };
    fn component(self, axis: usize) -> P::Scalar {
        if axis < P::DIM {
            self.wp.component(axis)
        } else {
            self.w
        }
    }
    fn with_component(mut self, axis: usize, value: P::Scalar) -> Self {
        if axis < P::DIM {
            self.wp = self.wp.with_component(axis, value);
        } else {
            self.w = value;
        }
        self
    }
}

/// A NURBS curve `C(t) = Σ Nᵢ,ₚ(t) wᵢ Pᵢ / Σ Nᵢ,ₚ(t) wᵢ`: a B-spline of homogeneous
/// points `(wᵢPᵢ, wᵢ)` divided by its weight. Positive weights keep the curve in the
/// convex hull of its control points; raising a weight pulls the curve towards its
/// point.
///
/// # Interpolation
/// As the underlying B-spline (clamped knots interpolate the end points).
/// # Tangency
/// `C' = (A' - w' C)/w` with `A = Σ Nᵢ wᵢPᵢ`, `w = Σ Nᵢ wᵢ`; higher orders by
/// `C⁽ᵏ⁾ = (A⁽ᵏ⁾ - Σᵢ₌₁ᵏ C(k,i) w⁽ⁱ⁾ C⁽ᵏ⁻ⁱ⁾)/w`.
/// # Continuity
/// As the B-spline: `C^(p-m)` at a knot of multiplicity `m`.
/// # Usage
/// ```
/// use inbetween::{Curve, spline::Nurbs};
/// use glam::DVec2;
/// let circle = Nurbs::circle(DVec2::new(1.0, 2.0), 3.0).unwrap();
/// for i in 0..=16 {
///     let p = circle.eval(i as f64 / 16.0);
///     assert!((p.distance(DVec2::new(1.0, 2.0)) - 3.0).abs() < 1e-12);
/// }
/// ```
///
/// Weights are defined up to a common factor (the curve is the same for `wᵢ` and
/// `c·wᵢ`). Where the largest lies outside `[2⁻¹⁶, 2¹⁶]`, the homogeneous points are
/// kept with every weight scaled by one power of two (exact) that brings the largest into
/// `[1, 2)`, so that `w·P` and the flattener's products of them stay in range (weights of
/// `10¹⁶⁰` used to overflow those products); [`weights`](Self::weights) still returns the
/// weights as given.
#[derive(Clone, Debug, PartialEq)]
pub struct Nurbs<P: Vector> {
    curve: BSpline<Homogeneous<P>>,
    /// The weights given are the homogeneous weights times `2^weight_exponent`.
    weight_exponent: i32,
}

/// The largest weight a NURBS keeps as given (and its inverse the smallest largest
/// weight); outside, its weights are scaled by a power of two (see [`Nurbs`]).
const WEIGHT_BAND: f64 = 65536.0;

/// `2^e` as two normal factors (so that `x · f₁ · f₂` is exact wherever its result and
/// `x` are representable, for `|e| <= 2200`).
fn pow2_factors(e: i32) -> (f64, f64) {
    let half = e / 2;
    (2f64.powi(half), 2f64.powi(e - half))
}

/// The exponent `e` by which weights whose largest is `largest` are scaled (`w / 2^e`):
/// 0 within `WEIGHT_BAND`, otherwise the one that brings the largest into `[1, 2)`.
fn weight_exponent(largest: f64) -> i32 {
    if (1.0 / WEIGHT_BAND..=WEIGHT_BAND).contains(&largest) || !largest.is_finite() {
        0
    } else {
        largest.log2().floor() as i32
    }
}

/// `w / 2^exponent` for weight `index` (positive and finite), or `WeightRatio` where it
/// vanishes there (below the smallest normal number of the scalar type).
fn scaled_weight<S: Scalar>(w: S, exponent: i32, index: usize, largest: f64) -> Result<S> {
    let (f1, f2) = pow2_factors(-exponent);
    let scaled = S::from_f64(w.to_f64() * f1 * f2);
    if scaled < S::min_positive_value() {
        return Err(Error::WeightRatio {
            index,
            value: w.to_f64(),
            largest,
        });
    }
    Ok(scaled)
}

/// The homogeneous point of control point `index` at its scaled weight `w`, or
/// `NonFiniteAt` where `w·P` overflows.
fn weighted<P: Vector>(p: P, w: P::Scalar, index: usize) -> Result<Homogeneous<P>> {
    finite(Homogeneous::new(p, w), index)
}

/// `h`, or `NonFiniteAt` for control point `index` where its `w·P` overflowed.
fn finite<P: Vector>(h: Homogeneous<P>, index: usize) -> Result<Homogeneous<P>> {
    if !(0..P::DIM).all(|d| h.wp.component(d).is_finite()) {
        return Err(Error::NonFiniteAt {
            name: "weighted control point",
            index,
        });
    }
    Ok(h)
}

impl<P: Vector> Nurbs<P> {
    /// A NURBS from degree, control points, weights and knots.
    ///
    /// # Errors
    /// As [`BSpline::new`], plus `WrongCount` for a weight list of the wrong length,
    /// `NonFiniteAt` and `NonPositiveWeight` naming the weight.
    pub fn new(
        degree: usize,
        control: Vec<P>,
        weights: Vec<P::Scalar>,
        knots: Vec<P::Scalar>,
    ) -> Result<Self> {
        if weights.len() != control.len() {
            return Err(Error::WrongCount {
                name: "weights",
                expected: control.len(),
                got: weights.len(),
            });
        }
        for (index, &w) in weights.iter().enumerate() {
            if !w.is_finite() {
                return Err(Error::NonFiniteAt {
                    name: "weight",
                    index,
                });
            }
            if !(w > P::Scalar::ZERO) {
                return Err(Error::NonPositiveWeight {
                    index,
                    value: w.to_f64(),
                });
            }
        }
        crate::error::check_finite(&control)?;
        let largest = weights.iter().fold(0.0f64, |m, &w| m.max(Scalar::to_f64(w)));
        let weight_exponent = weight_exponent(largest);
        let h = control
            .iter()
            .zip(&weights)
            .enumerate()
            .map(|(index, (&p, &w))| weighted(p, scaled_weight(w, weight_exponent, index, largest)?, index))
            .collect::<Result<Vec<_>>>()?;
        Ok(Nurbs {
            curve: BSpline::new(degree, h, knots)?,
            weight_exponent,
        })
    }

    /// The conic arc from `p0` to `p2` with middle control point `p1` and middle weight
    /// `w` (a rational quadratic Bezier): an ellipse for `w < 1`, a parabola for `w = 1`,
    /// a hyperbola for `w > 1`.
    ///
    /// # Errors
    /// `NonPositiveWeight` / `NonFiniteAt` for `w`, `NonFinitePoint` for a point.
    pub fn conic(p0: P, p1: P, p2: P, w: P::Scalar) -> Result<Self> {
        let (z, o) = (P::Scalar::ZERO, P::Scalar::ONE);
        Self::new(2, vec![p0, p1, p2], vec![o, w, o], vec![z, z, z, o, o, o])
    }

    /// The degree.
    pub fn degree(&self) -> usize {
        self.curve.degree()
    }

    /// The control points (projected).
    pub fn control(&self) -> Vec<P> {
        self.curve.control().iter().map(|h| h.project()).collect()
    }

    /// The weights, as given (the homogeneous points may hold them scaled, see
    /// [`Nurbs`]).
    pub fn weights(&self) -> Vec<P::Scalar> {
        let (f1, f2) = pow2_factors(self.weight_exponent);
        self.curve
            .control()
            .iter()
            .map(|h| P::Scalar::from_f64(h.w.to_f64() * f1 * f2))
            .collect()
    }

    /// The knot vector.
    pub fn knots(&self) -> &[P::Scalar] {
        self.curve.knots()
    }

    /// Changes weight `i`, keeping its control point (and the other points and weights
    /// exactly: where the weights' scale changes, by a power of two, see [`Nurbs`]).
    ///
    /// # Errors
    /// `OutOfRange`, `NonFiniteAt` or `NonPositiveWeight`, and `WeightRatio` where the
    /// weights' ratios leave the floating-point range; the curve is unchanged then.
    pub fn set_weight(&mut self, i: usize, w: P::Scalar) -> Result<()> {
        if !w.is_finite() {
            return Err(Error::NonFiniteAt {
                name: "weight",
                index: i,
            });
        }
        if !(w > P::Scalar::ZERO) {
            return Err(Error::NonPositiveWeight {
                index: i,
                value: w.to_f64(),
            });
        }
        let p = self
            .curve
            .control()
            .get(i)
            .ok_or(Error::OutOfRange {
                name: "weight",
                index: i,
                len: self.curve.control().len(),
            })?
            .project();
        let mut weights = self.weights();
        weights[i] = w;
        let largest = weights.iter().fold(0.0f64, |m, &w| m.max(Scalar::to_f64(w)));
        let exponent = weight_exponent(largest);
        if exponent == self.weight_exponent {
            let h = weighted(p, scaled_weight(w, exponent, i, largest)?, i)?;
            return self.curve.set_control(i, h);
        }
        // A new scale: every homogeneous point rescaled by the power of two between the
        // old and new (exact), checked before any is changed.
        let (f1, f2) = pow2_factors(self.weight_exponent - exponent);
        let (f1, f2) = (P::Scalar::from_f64(f1), P::Scalar::from_f64(f2));
        let mut control = Vec::with_capacity(weights.len());
        for (j, &h) in self.curve.control().iter().enumerate() {
            control.push(if j == i {
                weighted(p, scaled_weight(w, exponent, i, largest)?, i)?
            } else {
                let w = scaled_weight(weights[j], exponent, j, largest)?;
                finite(
                    Homogeneous {
                        wp: h.wp * f1 * f2,
                        w,
                    },
                    j,
                )?
            });
        }
        for (j, h) in control.into_iter().enumerate() {
            self.curve.set_control(j, h)?;
        }
        self.weight_exponent = exponent;
        Ok(())
    }

    /// The homogeneous B-spline `(Σ Nᵢ wᵢPᵢ, Σ Nᵢ wᵢ)`.
    pub fn homogeneous(&self) -> &BSpline<Homogeneous<P>> {
        &self.curve
    }
}

impl<P: Vector2> Nurbs<P> {
    /// The full circle of `radius` about `center` as a degree-2 NURBS with 9 control
    /// points on a square, corner weights `√2/2` and knots
    /// `0,0,0,¼,¼,½,½,¾,¾,1,1,1`. Starts at `center + (r, 0)`, counter-clockwise,
    /// domain `[0, 1]`. Every point is at distance `r` exactly (to rounding).
    ///
    /// # Errors
    /// `NonFinitePoint`, `NonFiniteValue` or `NotPositive` for bad input.
    pub fn circle(center: P, radius: P::Scalar) -> Result<Self> {
        Self::arc(center, radius, P::Scalar::ZERO, P::Scalar::TAU())
    }

    /// The circular arc of `radius` about `center` from angle `start` sweeping `sweep`
    /// radians (negative for clockwise, at most a full turn), split into as many
    /// quadratic pieces of at most 90° as needed, each with middle weight `cos(Δ/2)`.
    ///
    /// # Errors
    /// `NonFinitePoint` / `NonFiniteValue`, `NotPositive` for the radius, `InvalidRange`
    /// for a zero or more than full-turn sweep.
    pub fn arc(center: P, radius: P::Scalar, start: P::Scalar, sweep: P::Scalar) -> Result<Self> {
        crate::error::check_finite(&[center])?;
        if !radius.is_finite() || !start.is_finite() || !sweep.is_finite() {
            return Err(Error::NonFiniteValue {
                name: "radius/start/sweep",
            });
        }
        if !(radius > P::Scalar::ZERO) {
            return Err(Error::NotPositive {
                name: "radius",
                value: radius.to_f64(),
            });
        }
        let tau = P::Scalar::TAU();
        if sweep == P::Scalar::ZERO
            || sweep.abs() > tau * (P::Scalar::ONE + P::Scalar::epsilon() * P::Scalar::from_f64(4.0))
        {
            return Err(Error::InvalidRange {
                start: start.to_f64(),
                end: (start + sweep).to_f64(),
            });
        }
        let pieces = (sweep.abs() / P::Scalar::FRAC_PI_2() - P::Scalar::from_f64(1e-9))
            .ceil()
            .max(P::Scalar::ONE);
        let n = pieces.to_usize().unwrap_or(4).max(1);
        let delta = sweep / P::Scalar::from_usize(n);
        let w_mid = (delta / P::Scalar::from_f64(2.0)).cos();
        let on = |a: P::Scalar| center + P::new(a.cos(), a.sin()) * radius;
        let mut control = vec![on(start)];
        let mut weights = vec![P::Scalar::ONE];
        let (z, o) = (P::Scalar::ZERO, P::Scalar::ONE);
        let mut knots = vec![z, z, z];
        for i in 0..n {
            let a0 = start + delta * P::Scalar::from_usize(i);
            let mid = a0 + delta / P::Scalar::from_f64(2.0);
            control.push(center + P::new(mid.cos(), mid.sin()) * (radius / w_mid));
            weights.push(w_mid);
            control.push(on(a0 + delta));
            weights.push(o);
            if i + 1 < n {
                let k = P::Scalar::from_usize(i + 1) / P::Scalar::from_usize(n);
                knots.extend([k, k]);
            }
        }
        knots.extend([o, o, o]);
        Self::new(2, control, weights, knots)
    }
}

impl<P: Vector> Curve for Nurbs<P> {
    type Point = P;
    fn eval(&self, t: P::Scalar) -> P {
        self.curve.eval(t).project()
    }
    fn domain(&self) -> (P::Scalar, P::Scalar) {
        self.curve.domain()
    }
}

/// Derivative `order` of the rational curve `A/w` from the derivatives `h(k)` of its
/// homogeneous curve `(A, w)`, by the quotient rule `A⁽ᵏ⁾ = Σᵢ C(k, i) w⁽ⁱ⁾ R⁽ᵏ⁻ⁱ⁾`.
/// (On the stack up to order 7, the orders animation and drawing ask for.)
fn rational_derivative<P: Vector>(h: impl Fn(usize) -> Homogeneous<P>, order: usize) -> P {
    const STACK: usize = 8;
    if order < STACK {
        let (mut hs, mut c) = ([Homogeneous::<P>::ZERO; STACK], [P::ZERO; STACK]);
        for (k, slot) in hs[..=order].iter_mut().enumerate() {
            *slot = h(k);
        }
        quotient_rule(&hs[..=order], &mut c[..=order])
    } else {
        let hs: Vec<Homogeneous<P>> = (0..=order).map(h).collect();
        quotient_rule(&hs, &mut vec![P::ZERO; order + 1])
    }
}

/// The quotient rule over the homogeneous derivatives `h[0..=m]`, with `c` (as many
/// slots) for the lower derivatives: returns derivative `m`.
fn quotient_rule<P: Vector>(h: &[Homogeneous<P>], c: &mut [P]) -> P {
    let w = h[0].w;
    for k in 0..h.len() {
        let mut v = h[k].wp;
        for i in 1..=k {
            v -= c[k - i] * (binomial::<P::Scalar>(k, i) * h[i].w);
        }
        c[k] = v / w;
    }
    c[h.len() - 1]
}

impl<P: Vector> Differentiable for Nurbs<P> {
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        // Derivatives of the homogeneous curve, then the rational quotient rule.
        rational_derivative(|k| self.curve.derivative(t, k), order)
    }
    fn max_derivative_order(&self) -> usize {
        self.curve.degree() * 2 + 2
    }
    fn smooth_pieces(&self) -> usize {
        self.curve.smooth_pieces()
    }

    /// Span by span, each span's rational Bezier segment in two halves, the second
    /// reversed (by [`adaptive_speed_integral`](crate::measure::adaptive_speed_integral)
    /// in each half's own parameter `u`, from one piece): so the end of a span is at `u = 0` of its half,
    /// where the parameter resolves `10⁻³⁰⁰`, rather than next to 1, where it resolves
    /// `10⁻¹⁶`. A heavy weight (`10⁸` next to 1) runs most of a leg within `10⁻⁸` of a
    /// span's end, and its length there cannot be resolved to `10⁻⁹` in a parameter
    /// near 1.
    fn speed_integral(&self, t0: P::Scalar, t1: P::Scalar, accuracy: P::Scalar) -> P::Scalar {
        use crate::measure::{Start, speed_integral_from};
        let zero = P::Scalar::ZERO;
        if t1 < t0 {
            return -self.speed_integral(t1, t0, accuracy);
        }
        let (a, b) = self.domain();
        let (t0, t1) = (t0.max(a), t1.min(b));
        if !(t1 > t0) {
            return zero;
        }
        // Only the spans `[t0, t1]` meets are converted (a long NURBS's arc-length view
        // measures short ranges many times).
        let (first, last) = (self.curve.span(t0), self.curve.span(t1));
        let knots = self.curve.knots();
        let spans = (first..=last).filter(|&k| knots[k] < knots[k + 1]).count();
        let share = accuracy / P::Scalar::from_usize(2 * spans.max(1));
        let half = P::Scalar::from_f64(0.5);
        let one = P::Scalar::ONE;
        let mut length = zero;
        for k in first..=last {
            let (k0, k1) = (knots[k], knots[k + 1]);
            let (lo, hi) = (t0.max(k0), t1.min(k1));
            if !(hi > lo) {
                continue;
            }
            let Some(segment) = self.curve.bezier_segment(k) else {
                continue;
            };
            // Weights far apart (a ratio `r` over 16) may run a leg within about `1/r` of an
            // end, where the nodes of a half's one piece would not see it (weights of 10⁻⁹
            // and 10⁻⁵ in a span lost 7·10⁻⁵ of its length): each half's first pieces then
            // halve towards its end, down to `2⁻⁸/r` of it.
            let weights = segment.points().iter().map(|h| h.w.to_f64());
            let (heaviest, lightest) =
                weights.fold((0.0f64, f64::INFINITY), |(h, l), w| (h.max(w), l.min(w)));
            let spread = heaviest / lightest;
            let start = if spread > 16.0 {
                Start::Graded((spread.log2().ceil() as u32).saturating_add(8))
            } else {
                Start::Whole
            };
            let span = k1 - k0;
            let (u0, u1) = ((lo - k0) / span, (hi - k0) / span);
            if u0 < half {
                length +=
                    speed_integral_from(&RationalSegment(segment.clone()), u0, u1.min(half), share, start);
            }
            if u1 > half {
                let mut points = segment.points().to_vec();
                points.reverse();
                let reversed = RationalSegment(Bezier::new(points).expect("a segment's points, reversed"));
                length += speed_integral_from(&reversed, one - u1, one - u0.max(half), share, start);
            }
        }
        length
    }
}

/// One rational Bezier segment of a NURBS in its own parameter `u` in `[0, 1]` (for
/// `Nurbs::speed_integral`).
struct RationalSegment<P: Vector>(Bezier<Homogeneous<P>>);

impl<P: Vector> Curve for RationalSegment<P> {
    type Point = P;
    fn eval(&self, u: P::Scalar) -> P {
        self.0.eval(u).project()
    }
    fn domain(&self) -> (P::Scalar, P::Scalar) {
        (P::Scalar::ZERO, P::Scalar::ONE)
    }
}

impl<P: Vector> Differentiable for RationalSegment<P> {
    fn derivative(&self, u: P::Scalar, order: usize) -> P {
        let points = self.0.points();
        let n = points.len() - 1;
        if order != 1 || !(1..16).contains(&n) {
            return rational_derivative(|k| self.0.derivative(u, k), order);
        }
        // The speed's derivative without allocating: de Casteljau down to the last two
        // points `b₀, b₁`, so `h = (1 - u) b₀ + u b₁` and `h' = n (b₁ - b₀)`.
        let mut b = [Homogeneous::<P>::ZERO; 16];
        b[..=n].copy_from_slice(points);
        let v = P::Scalar::ONE - u;
        for r in 1..n {
            for i in 0..=n - r {
                b[i] = b[i] * v + b[i + 1] * u;
            }
        }
        let h = b[0] * v + b[1] * u;
        let h1 = (b[1] - b[0]) * P::Scalar::from_usize(n);
        (h1.wp - h.wp * (h1.w / h.w)) / h.w
    }
}

impl<P: Vector> crate::curve::BoundingBox for Nurbs<P> {
    /// Exact: on each rational Bezier segment `N(u)/W(u)` (from the knot spans), a
    /// coordinate is extreme where `N' W - N W' = 0`, a polynomial of degree `2p - 2`
    /// whose real roots in `[0, 1]` are found by
    /// [`roots_in`](crate::measure::roots::roots_in); the box holds the segment ends and
    /// the points there.
    ///
    /// ```
    /// use inbetween::{BoundingBox, spline::Nurbs};
    /// use glam::DVec2;
    /// // The exact quarter circle from angle 0 to π/2 of radius 2.
    /// let arc = Nurbs::arc(DVec2::ZERO, 2.0, 0.0, std::f64::consts::FRAC_PI_2).unwrap();
    /// let b = arc.bounding_box();
    /// assert!((b.min - DVec2::ZERO).length() < 1e-12 && (b.max - DVec2::new(2.0, 2.0)).length() < 1e-12);
    /// ```
    fn bounding_box(&self) -> crate::measure::Aabb<P> {
        use crate::basis::power::bezier_to_power;
        use crate::measure::roots::roots_in;
        let (a, _) = self.domain();
        let mut bb = crate::measure::Aabb::from_point(self.eval(a));
        let pieces = self.curve.to_bezier();
        for seg in pieces.segments() {
            let points = seg.points();
            bb = bb.including(points[points.len() - 1].project());
            let coeffs = bezier_to_power(points);
            let w: Vec<P::Scalar> = coeffs.iter().map(|c| c.w).collect();
            let dw = derivative_coefficients(&w);
            for d in 0..P::DIM {
                let n: Vec<P::Scalar> = coeffs.iter().map(|c| c.wp.component(d)).collect();
                let dn = derivative_coefficients(&n);
                // N' W - N W' (ascending coefficients).
                let mut f = vec![P::Scalar::ZERO; (n.len() + w.len()).saturating_sub(2).max(1)];
                for (i, &x) in dn.iter().enumerate() {
                    for (j, &y) in w.iter().enumerate() {
                        f[i + j] += x * y;
                    }
                }
                for (i, &x) in n.iter().enumerate() {
                    for (j, &y) in dw.iter().enumerate() {
                        f[i + j] -= x * y;
                    }
                }
                for u in roots_in(&f, P::Scalar::ZERO, P::Scalar::ONE) {
                    bb = bb.including(seg.eval(u).project());
                }
            }
        }
        bb
    }
}

/// The coefficients of `p'` for `p = Σ cₖ uᵏ` (ascending).
fn derivative_coefficients<S: Scalar>(c: &[S]) -> Vec<S> {
    c.iter()
        .enumerate()
        .skip(1)
        .map(|(k, &x)| x * S::from_usize(k))
        .collect()
}
