//! The straight line segment in both of the course's forms.

use crate::curve::{BoundingBox, ControlPoints, Curve, Differentiable, Split, Transform};
use crate::error::{Result, check_finite};
use crate::measure::Aabb;
use crate::transform::AffineMap;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// A line segment, `Q(t) = P0 (1 - t) + P1 t` (point form), equivalently
/// `Q(t) = a t + b` (coefficient form) with `a = P1 - P0`, `b = P0`.
///
/// # Interpolation
/// `Q(0) = P0`, `Q(1) = P1`.
///
/// # Tangency
/// `Q'(t) = a = P1 - P0` everywhere.
///
/// # Continuity
/// C^∞; extrapolates along the line outside `[0, 1]`.
///
/// # Usage
/// ```
/// use inbetween::{Curve, Line};
/// use glam::DVec2;
/// let line = Line::new(DVec2::new(1.0, 1.0), DVec2::new(3.0, 2.0));
/// let (a, b) = line.coefficients();
/// assert_eq!((a, b), (DVec2::new(2.0, 1.0), DVec2::new(1.0, 1.0)));
/// assert_eq!(line.eval(0.5), a * 0.5 + b);
/// assert_eq!(Line::from_coefficients(a, b), line);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Line<P> {
    /// Start point, `Q(0)`.
    pub p0: P,
    /// End point, `Q(1)`.
    pub p1: P,
}

impl<P: Vector> Line<P> {
    /// The segment from `p0` to `p1` (no validation; see [`try_new`](Line::try_new)).
    #[inline]
    pub const fn new(p0: P, p1: P) -> Self {
        Line { p0, p1 }
    }

    /// A segment from untrusted points.
    ///
    /// # Errors
    /// `NonFinitePoint` naming the first non-finite point.
    pub fn try_new(p0: P, p1: P) -> Result<Self> {
        check_finite(&[p0, p1])?;
        Ok(Line { p0, p1 })
    }

    /// The segment `Q(t) = a t + b`: `P0 = b`, `P1 = a + b`.
    pub fn from_coefficients(a: P, b: P) -> Self {
        Line { p0: b, p1: a + b }
    }

    /// The coefficient form `(a, b)` with `a = P1 - P0`, `b = P0`.
    pub fn coefficients(&self) -> (P, P) {
        (self.p1 - self.p0, self.p0)
    }

    /// Evaluates the coefficient form `a t + b` (equal to [`eval`](Curve::eval) up to
    /// rounding; this one is exact at `t = 0`, the point form at both ends).
    pub fn eval_coefficients(&self, t: P::Scalar) -> P {
        let (a, b) = self.coefficients();
        a * t + b
    }

    /// The length `|P1 - P0|`.
    pub fn length(&self) -> P::Scalar {
        self.p0.distance(self.p1)
    }
}

impl<P: Vector> Curve for Line<P> {
    type Point = P;
    /// The point form `P0 (1 - t) + P1 t`, exact at both ends.
    #[inline]
    fn eval(&self, t: P::Scalar) -> P {
        self.p0 * (P::Scalar::ONE - t) + self.p1 * t
    }
}

impl<P: Vector> Differentiable for Line<P> {
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        match order {
            0 => self.eval(t),
            1 => self.p1 - self.p0,
            _ => P::ZERO,
        }
    }
    fn max_derivative_order(&self) -> usize {
        1
    }
    fn polynomial_degree(&self) -> Option<usize> {
        Some(1)
    }
}

impl<P: Vector> ControlPoints for Line<P> {
    fn control_points(&self) -> Vec<P> {
        vec![self.p0, self.p1]
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for Line<P> {
    fn transform(&self, a: &A) -> Self {
        Line::new(a.apply_point(self.p0), a.apply_point(self.p1))
    }
}

impl<P: Vector> Split for Line<P> {
    fn split(&self, t: P::Scalar) -> (Self, Self) {
        let m = self.eval(t);
        (Line::new(self.p0, m), Line::new(m, self.p1))
    }
    fn subsegment(&self, t0: P::Scalar, t1: P::Scalar) -> Self {
        Line::new(self.eval(t0), self.eval(t1))
    }
    fn reverse(&self) -> Self {
        Line::new(self.p1, self.p0)
    }
}

impl<P: Vector> BoundingBox for Line<P> {
    fn bounding_box(&self) -> Aabb<P> {
        Aabb::from_point(self.p0).including(self.p1)
    }
}
