//! B-splines of any degree over any knot vector.

use crate::curve::{ControlPoints, Curve, Differentiable, Transform};
use crate::curves::Bezier;
use crate::error::{Error, Result, check_finite};
use crate::transform::{AffineMap, map_points};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::Spline;

/// A B-spline curve of degree `p`: `C(t) = Σᵢ Nᵢ,ₚ(t) Pᵢ` over the knot vector
/// `t₀ ≤ t₁ ≤ … ≤ tₙ₊ₚ` (`n` control points, `n + p + 1` knots), defined on
/// `[tₚ, tₙ]`.
///
/// The basis functions follow Cox-de Boor's recurrence
/// `Nᵢ,₀ = [tᵢ ≤ t < tᵢ₊₁]`,
/// `Nᵢ,ₖ = (t - tᵢ)/(tᵢ₊ₖ - tᵢ) Nᵢ,ₖ₋₁ + (tᵢ₊ₖ₊₁ - t)/(tᵢ₊ₖ₊₁ - tᵢ₊₁) Nᵢ₊₁,ₖ₋₁`;
/// evaluation uses de Boor's algorithm (repeated convex combinations).
///
/// # Interpolation
/// Interpolates the end control points only with clamped knots (end multiplicity
/// `p + 1`).
/// # Tangency
/// Clamped: `C'(tₚ) = p (P₁ - P₀)/(tₚ₊₁ - t₁)`.
/// # Continuity
/// `C^(p-m)` at a knot of multiplicity `m`; local control: moving `Pᵢ` changes the curve
/// only on `[tᵢ, tᵢ₊ₚ₊₁)`, and each span lies in the convex hull of its `p + 1` control
/// points.
/// # Usage
/// ```
/// use inbetween::{Curve, spline::BSpline};
/// use glam::DVec2;
/// let ctrl = vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0)];
/// let b = BSpline::clamped(3, ctrl.clone()).unwrap();   // one cubic span: the Bezier curve
/// let bez = inbetween::CubicBez::new(ctrl[0], ctrl[1], ctrl[2], ctrl[3]);
/// assert!((b.eval(0.5) - bez.eval(0.5)).length() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BSpline<P: Vector> {
    degree: usize,
    control: Vec<P>,
    knots: Vec<P::Scalar>,
}

impl<P: Vector> BSpline<P> {
    /// A B-spline from degree, control points and knots.
    ///
    /// # Errors
    /// `TooFewPoints` (needs `degree + 1` control points), `NonFinitePoint`,
    /// `WrongCount` (knots must number `control + degree + 1`), `NonFiniteAt`,
    /// `DecreasingKnots`, `KnotMultiplicity` (at most `degree + 1`), `InvalidRange` for
    /// an empty domain.
    pub fn new(degree: usize, control: Vec<P>, knots: Vec<P::Scalar>) -> Result<Self> {
        if control.len() < degree + 1 {
            return Err(Error::TooFewPoints {
                needed: degree + 1,
                got: control.len(),
            });
        }
        check_finite(&control)?;
        let expected = control.len() + degree + 1;
        if knots.len() != expected {
            return Err(Error::WrongCount {
                name: "knots",
                expected,
                got: knots.len(),
            });
        }
        let mut run_start = 0;
        for (i, &k) in knots.iter().enumerate() {
            if !k.is_finite() {
                return Err(Error::NonFiniteAt {
                    name: "knot",
                    index: i,
                });
            }
            if i > 0 && k < knots[i - 1] {
                return Err(Error::DecreasingKnots {
                    index: i,
                    value: k.to_f64(),
                });
            }
            if i > 0 && k != knots[i - 1] {
                run_start = i;
            }
            if i + 1 - run_start > degree + 1 {
                return Err(Error::KnotMultiplicity {
                    index: run_start,
                    value: k.to_f64(),
                    multiplicity: i + 1 - run_start,
                    max: degree + 1,
                });
            }
        }
        let n = control.len();
        if !(knots[n] > knots[degree]) {
            return Err(Error::InvalidRange {
                start: knots[degree].to_f64(),
                end: knots[n].to_f64(),
            });
        }
        Ok(BSpline {
            degree,
            control,
            knots,
        })
    }

    /// Clamped (open) uniform knots `0,…,0, 1, 2, …, n-p, …,n-p` (end multiplicity
    /// `p + 1`): the curve starts at `P₀` and ends at `Pₙ₋₁`; domain `[0, n - p]`.
    ///
    /// # Errors
    /// As [`new`](BSpline::new).
    pub fn clamped(degree: usize, control: Vec<P>) -> Result<Self> {
        if control.len() < degree + 1 {
            return Err(Error::TooFewPoints {
                needed: degree + 1,
                got: control.len(),
            });
        }
        let spans = control.len() - degree;
        let mut knots = vec![P::Scalar::ZERO; degree + 1];
        knots.extend((1..spans).map(P::Scalar::from_usize));
        knots.extend(std::iter::repeat_n(P::Scalar::from_usize(spans), degree + 1));
        Self::new(degree, control, knots)
    }

    /// Uniform (unclamped) knots `0, 1, …, n + p`: domain `[p, n]`; the curve does not
    /// reach the end control points.
    ///
    /// # Errors
    /// As [`new`](BSpline::new).
    pub fn uniform(degree: usize, control: Vec<P>) -> Result<Self> {
        let knots = (0..control.len() + degree + 1)
            .map(P::Scalar::from_usize)
            .collect();
        Self::new(degree, control, knots)
    }

    /// A closed (periodic) uniform B-spline through the loop of `control` points: the
    /// first `p` points are repeated at the end, knots `0, 1, …`; the curve is
    /// `C^(p-1)` everywhere, including where it closes. Domain `[p, p + control.len()]`.
    ///
    /// # Errors
    /// `TooFewPoints` when there are fewer than `degree + 1` points; as
    /// [`new`](BSpline::new).
    pub fn periodic(degree: usize, control: Vec<P>) -> Result<Self> {
        if control.len() < degree + 1 {
            return Err(Error::TooFewPoints {
                needed: degree + 1,
                got: control.len(),
            });
        }
        let mut wrapped = control.clone();
        wrapped.extend_from_slice(&control[..degree]);
        Self::uniform(degree, wrapped)
    }

    /// The degree `p`.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The control points.
    pub fn control(&self) -> &[P] {
        &self.control
    }

    /// The knot vector.
    pub fn knots(&self) -> &[P::Scalar] {
        &self.knots
    }

    /// Replaces control point `i`.
    ///
    /// # Errors
    /// `OutOfRange` or `NonFinitePoint`.
    pub fn set_control(&mut self, i: usize, p: P) -> Result<()> {
        if i >= self.control.len() {
            return Err(Error::OutOfRange {
                name: "control point",
                index: i,
                len: self.control.len(),
            });
        }
        if !p.is_finite() {
            return Err(Error::NonFinitePoint { index: i });
        }
        self.control[i] = p;
        Ok(())
    }

    /// The knot span `k` with `tₖ ≤ t < tₖ₊₁` and `p ≤ k < n`, clamped to the domain
    /// (so parameters outside it extrapolate the end spans).
    pub fn span(&self, t: P::Scalar) -> usize {
        let (p, n) = (self.degree, self.control.len());
        let k = self.knots.partition_point(|&x| x <= t).saturating_sub(1);
        let mut k = k.clamp(p, n - 1);
        while k > p && self.knots[k] == self.knots[k + 1] {
            k -= 1;
        }
        k
    }

    /// The `p + 1` basis functions `Nₖ₋ₚ,ₚ(t) … Nₖ,ₚ(t)` that are non-zero on span `k`
    /// (The NURBS Book, algorithm A2.2). Non-negative and summing to one inside the
    /// domain.
    pub fn basis_functions(&self, span: usize, t: P::Scalar) -> Vec<P::Scalar> {
        let p = self.degree;
        let mut n = vec![P::Scalar::ZERO; p + 1];
        let mut left = vec![P::Scalar::ZERO; p + 1];
        let mut right = vec![P::Scalar::ZERO; p + 1];
        n[0] = P::Scalar::ONE;
        for j in 1..=p {
            left[j] = t - self.knots[span + 1 - j];
            right[j] = self.knots[span + j] - t;
            let mut saved = P::Scalar::ZERO;
            for r in 0..j {
                let temp = n[r] / (right[r + 1] + left[j - r]);
                n[r] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            n[j] = saved;
        }
        n
    }

    /// The single basis function `Nᵢ,ₚ(t)` by the Cox-de Boor recurrence (with `0/0 = 0`;
    /// the last non-empty span is closed on the right so the basis sums to one at the
    /// end of the domain).
    pub fn basis(&self, i: usize, t: P::Scalar) -> P::Scalar {
        let k = self.span(t);
        if i + self.degree < k || i > k {
            return P::Scalar::ZERO;
        }
        self.basis_functions(k, t)[i + self.degree - k]
    }

    /// The derivative B-spline: degree `p - 1`, control points
    /// `Qᵢ = p (Pᵢ₊₁ - Pᵢ)/(tᵢ₊ₚ₊₁ - tᵢ₊₁)`, knots without the first and last. `None` for
    /// degree 0.
    pub fn derivative_spline(&self) -> Option<BSpline<P>> {
        let p = self.degree;
        if p == 0 {
            return None;
        }
        let scale = P::Scalar::from_usize(p);
        let control = (0..self.control.len() - 1)
            .map(|i| {
                let d = self.knots[i + p + 1] - self.knots[i + 1];
                if d > P::Scalar::ZERO {
                    (self.control[i + 1] - self.control[i]) * (scale / d)
                } else {
                    P::ZERO
                }
            })
            .collect();
        Some(BSpline {
            degree: p - 1,
            control,
            knots: self.knots[1..self.knots.len() - 1].to_vec(),
        })
    }

    /// Inserts the knot `u` once (Boehm's algorithm) without changing the curve.
    ///
    /// # Errors
    /// `InvalidRange` when `u` is outside the domain or not finite; `KnotMultiplicity`
    /// when `u` already has multiplicity `p + 1`.
    pub fn insert_knot(&mut self, u: P::Scalar) -> Result<()> {
        let (a, b) = self.domain();
        if !(u >= a && u <= b) {
            return Err(Error::InvalidRange {
                start: u.to_f64(),
                end: u.to_f64(),
            });
        }
        let p = self.degree;
        let mult = self.knots.iter().filter(|&&k| k == u).count();
        if mult > p {
            let index = self.knots.iter().position(|&k| k == u).unwrap_or(0);
            return Err(Error::KnotMultiplicity {
                index,
                value: u.to_f64(),
                multiplicity: mult + 1,
                max: p + 1,
            });
        }
        let k = if u == b {
            self.span(u)
        } else {
            self.knots.partition_point(|&x| x <= u) - 1
        };
        let mut q = Vec::with_capacity(self.control.len() + 1);
        for i in 0..=self.control.len() {
            let v = if i + p <= k {
                self.control[i]
            } else if i > k {
                self.control[i - 1]
            } else {
                let alpha = (u - self.knots[i]) / (self.knots[i + p] - self.knots[i]);
                self.control[i - 1] * (P::Scalar::ONE - alpha) + self.control[i] * alpha
            };
            q.push(v);
        }
        self.control = q;
        self.knots.insert(k + 1, u);
        Ok(())
    }

    /// The exact Bezier segments of the curve over its domain, as a spline with one
    /// degree-`p` Bezier per non-empty knot span ([`bezier_segment`](Self::bezier_segment)
    /// for each, `O(n p³)` in all).
    pub fn to_bezier(&self) -> Spline<Bezier<P>> {
        let (p, n) = (self.degree, self.control.len());
        let mut segments = Vec::with_capacity(n - p);
        let mut knots = Vec::with_capacity(n - p + 1);
        knots.push(self.knots[p]);
        for k in p..n {
            if let Some(segment) = self.bezier_segment(k) {
                segments.push(segment);
                knots.push(self.knots[k + 1]);
            }
        }
        Spline::with_knots(segments, knots).expect("spans are non-empty and increasing")
    }

    /// The Bezier control points of knot span `k` (`p ≤ k < n`, `tₖ < tₖ₊₁`), the curve
    /// over `[tₖ, tₖ₊₁]` in its own parameter `u = (t - tₖ)/(tₖ₊₁ - tₖ)`, or `None` for
    /// an empty span or one outside the domain.
    ///
    /// Point `i` is the blossom `C[tₖ^(p-i), tₖ₊₁^i]`: de Boor's algorithm on the span
    /// with `p - i` of its steps at `tₖ` and `i` at `tₖ₊₁` (every step a convex
    /// combination). Only the span's `p + 1` control points are read, so a long spline's
    /// segment costs `O(p³)` whatever its length.
    /// ```
    /// use inbetween::{Curve, spline::BSpline};
    /// let b = BSpline::uniform(3, vec![0.0f64, 1.0, 4.0, 2.0, 5.0, 3.0]).unwrap();
    /// let k = b.span(0.6 * b.domain().1 + 0.4 * b.domain().0);
    /// let (t0, t1) = (b.knots()[k], b.knots()[k + 1]);
    /// let segment = b.bezier_segment(k).unwrap();
    /// let t = 0.3 * t0 + 0.7 * t1;
    /// assert!((segment.eval(0.7) - b.eval(t)).abs() < 1e-12);
    /// ```
    pub fn bezier_segment(&self, k: usize) -> Option<Bezier<P>> {
        let (p, n) = (self.degree, self.control.len());
        if !(p..n).contains(&k) || !(self.knots[k] < self.knots[k + 1]) {
            return None;
        }
        let (t0, t1) = (self.knots[k], self.knots[k + 1]);
        let points = (0..=p)
            .map(|i| with_local(p, |d| self.de_boor(k, |r| if r <= p - i { t0 } else { t1 }, d)))
            .collect();
        Some(Bezier::new(points).expect("convex combinations of finite control points"))
    }

    /// de Boor's algorithm on span `k` with step `r` (`1..=p`) at `x(r)`: the blossom
    /// `C[x(1), …, x(p)]` (the point `C(t)` where every `x(r) = t`), in `d` (`p + 1`
    /// slots of scratch).
    fn de_boor(&self, k: usize, x: impl Fn(usize) -> P::Scalar, d: &mut [P]) -> P {
        d.copy_from_slice(&self.control[k - self.degree..=k]);
        self.de_boor_steps(k, 0, x, d)
    }

    /// The steps of de Boor's algorithm on span `k` for the points `d[0..=p - m]` of the
    /// `m`-th derivative spline (degree `p - m`, knots `tᵢ₊ₘ`): step `r` at `x(r)`,
    /// `dⱼ ← (1 - α) dⱼ₋₁ + α dⱼ` with `α = (x - tₖ₋ₚ₊ⱼ₊ₘ)/(tₖ₊ⱼ₊₁₋ᵣ - tₖ₋ₚ₊ⱼ₊ₘ)`.
    fn de_boor_steps(&self, k: usize, m: usize, x: impl Fn(usize) -> P::Scalar, d: &mut [P]) -> P {
        let (p, q) = (self.degree, self.degree - m);
        for r in 1..=q {
            let t = x(r);
            for j in (r..=q).rev() {
                let lo = self.knots[j + k - p + m];
                let hi = self.knots[j + 1 + k - r];
                let alpha = (t - lo) / (hi - lo);
                d[j] = d[j - 1] * (P::Scalar::ONE - alpha) + d[j] * alpha;
            }
        }
        d[q]
    }
}

/// The largest degree whose local arrays live on the stack.
const STACK_DEGREE: usize = 15;

/// `f` on `p + 1` slots of scratch: on the stack up to [`STACK_DEGREE`], else on the heap.
/// (Cubics, the common case, take four slots, so that no more than they use is cleared.)
#[inline]
fn with_local<P: Vector, R>(p: usize, f: impl FnOnce(&mut [P]) -> R) -> R {
    if p <= 3 {
        let mut local = [P::ZERO; 4];
        f(&mut local[..=p])
    } else if p <= STACK_DEGREE {
        let mut local = [P::ZERO; STACK_DEGREE + 1];
        f(&mut local[..=p])
    } else {
        f(&mut vec![P::ZERO; p + 1])
    }
}

impl<P: Vector> Curve for BSpline<P> {
    type Point = P;
    /// de Boor's algorithm on the span of `t` (`O(p²)`, no allocation up to degree 15).
    fn eval(&self, t: P::Scalar) -> P {
        let k = self.span(t);
        with_local(self.degree, |d| self.de_boor(k, |_| t, d))
    }
    fn domain(&self) -> (P::Scalar, P::Scalar) {
        (self.knots[self.degree], self.knots[self.control.len()])
    }
}

impl<P: Vector> Differentiable for BSpline<P> {
    /// On the span of `t` alone (`O(p²)`, no allocation up to degree 15): its `p + 1`
    /// control points differenced `order` times as
    /// [`derivative_spline`](BSpline::derivative_spline) does, at level `r`
    /// `Qⱼ = (p - r + 1)(dⱼ₊₁ - dⱼ)/(tₖ₊ⱼ₊₁ - tₖ₋ₚ₊ⱼ₊ᵣ)` (zero over an empty span of
    /// knots), then de Boor's algorithm of degree `p - order` on the same span.
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        let p = self.degree;
        if order > p {
            return P::ZERO;
        }
        let k = self.span(t);
        let knots = &self.knots;
        with_local(p, |d| {
            d.copy_from_slice(&self.control[k - p..=k]);
            for r in 1..=order {
                let q = P::Scalar::from_usize(p - r + 1);
                for j in 0..=p - r {
                    let gap = knots[k + j + 1] - knots[k - p + j + r];
                    d[j] = if gap > P::Scalar::ZERO {
                        (d[j + 1] - d[j]) * (q / gap)
                    } else {
                        P::ZERO
                    };
                }
            }
            self.de_boor_steps(k, order, |_| t, d)
        })
    }
    fn max_derivative_order(&self) -> usize {
        self.degree
    }
    fn smooth_pieces(&self) -> usize {
        let k = &self.knots;
        (self.degree..self.control.len())
            .filter(|&i| k[i] < k[i + 1])
            .count()
    }
    /// Through the exact Bezier segments of the spans that `[t0, t1]` meets (each knot
    /// span is one polynomial; only those spans are converted), the accuracy shared in
    /// proportion to each span's part of the range. The end spans extend beyond the
    /// domain, as [`eval`](Curve::eval) does.
    fn speed_integral(&self, t0: P::Scalar, t1: P::Scalar, accuracy: P::Scalar) -> P::Scalar {
        if t1 < t0 {
            return -self.speed_integral(t1, t0, accuracy);
        }
        let range = t1 - t0;
        if !(range > P::Scalar::ZERO) {
            return P::Scalar::ZERO;
        }
        let (first, last) = (self.span(t0), self.span(t1));
        let mut total = P::Scalar::ZERO;
        for k in first..=last {
            let (k0, k1) = (self.knots[k], self.knots[k + 1]);
            let lo = if k == first { t0 } else { k0 };
            let hi = if k == last { t1 } else { k1 };
            let Some(segment) = self.bezier_segment(k) else {
                continue;
            };
            if hi > lo {
                let h = k1 - k0;
                let share = accuracy * (hi - lo) / range;
                total += segment.speed_integral((lo - k0) / h, (hi - k0) / h, share);
            }
        }
        total
    }
}

impl<P: Vector> ControlPoints for BSpline<P> {
    fn control_points(&self) -> Vec<P> {
        self.control.clone()
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for BSpline<P> {
    fn transform(&self, a: &A) -> Self {
        BSpline {
            degree: self.degree,
            control: map_points(&self.control, a),
            knots: self.knots.clone(),
        }
    }
}

impl<P: Vector> crate::curve::BoundingBox for BSpline<P> {
    /// Exact, through the Bezier segments.
    fn bounding_box(&self) -> crate::measure::Aabb<P> {
        crate::curve::BoundingBox::bounding_box(&self.to_bezier())
    }
}
