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
    /// degree-`p` Bezier per non-empty knot span (by inserting every knot of the domain
    /// up to multiplicity `p`).
    pub fn to_bezier(&self) -> Spline<Bezier<P>> {
        let p = self.degree;
        let mut work = self.clone();
        let (a, b) = self.domain();
        let mut distinct: Vec<P::Scalar> = self.knots.iter().copied().filter(|&k| k >= a && k <= b).collect();
        distinct.dedup();
        for &u in &distinct {
            while work.knots.iter().filter(|&&k| k == u).count() < p {
                work.insert_knot(u)
                    .expect("inside the domain and below full multiplicity");
            }
        }
        let mut segments = Vec::new();
        let mut knots = vec![a];
        for k in p..work.control.len() {
            if work.knots[k] < work.knots[k + 1] && work.knots[k] >= a && work.knots[k + 1] <= b {
                segments.push(Bezier::new(work.control[k - p..=k].to_vec()).expect("finite"));
                knots.push(work.knots[k + 1]);
            }
        }
        Spline::with_knots(segments, knots).expect("spans are non-empty and increasing")
    }
}

impl<P: Vector> Curve for BSpline<P> {
    type Point = P;
    /// de Boor's algorithm on the span of `t`.
    fn eval(&self, t: P::Scalar) -> P {
        let p = self.degree;
        let k = self.span(t);
        let mut d: Vec<P> = self.control[k - p..=k].to_vec();
        for r in 1..=p {
            for j in (r..=p).rev() {
                let lo = self.knots[j + k - p];
                let hi = self.knots[j + 1 + k - r];
                let alpha = (t - lo) / (hi - lo);
                d[j] = d[j - 1] * (P::Scalar::ONE - alpha) + d[j] * alpha;
            }
        }
        d[p]
    }
    fn domain(&self) -> (P::Scalar, P::Scalar) {
        (self.knots[self.degree], self.knots[self.control.len()])
    }
}

impl<P: Vector> Differentiable for BSpline<P> {
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        let mut s = self.clone();
        for _ in 0..order {
            match s.derivative_spline() {
                Some(d) => s = d,
                None => return P::ZERO,
            }
        }
        s.eval(t)
    }
    fn max_derivative_order(&self) -> usize {
        self.degree
    }
    /// Through the exact Bezier segments (each knot span is one polynomial).
    fn speed_integral(&self, t0: P::Scalar, t1: P::Scalar, accuracy: P::Scalar) -> P::Scalar {
        self.to_bezier().speed_integral(t0, t1, accuracy)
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
