//! The quadratic Bezier curve.

use crate::curve::{BoundingBox, ControlPoints, Curve, Differentiable, Hodograph, Split, Transform};
use crate::error::{Result, check_finite};
use crate::measure::Aabb;
use crate::transform::AffineMap;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::bezier::bounding_box_of_power;
use super::{Bezier, CubicBez, Line};

/// A quadratic Bezier curve `Q(u) = (1-u)² P0 + 2u(1-u) P1 + u² P2`, `0 ≤ u ≤ 1`.
///
/// # Interpolation
/// Passes through `p0` and `p2`.
///
/// # Tangency
/// `Q'(0) = 2(P1 - P0)`, `Q'(1) = 2(P2 - P1)`: both end tangents point at `p1`.
///
/// # Continuity
/// C^∞ on the segment (a parabola arc).
///
/// # Usage
/// ```
/// use inbetween::{QuadBez, Curve};
/// let q = QuadBez::new(0.0f64, 1.0, 0.0);
/// assert_eq!(q.eval(0.5), 0.5);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct QuadBez<P> {
    /// Start point.
    pub p0: P,
    /// The handle.
    pub p1: P,
    /// End point.
    pub p2: P,
}

impl<P: Vector> QuadBez<P> {
    /// A quadratic from its control points (no validation; see [`try_new`](QuadBez::try_new)).
    #[inline]
    pub const fn new(p0: P, p1: P, p2: P) -> Self {
        QuadBez { p0, p1, p2 }
    }

    /// A quadratic from untrusted control points.
    ///
    /// # Errors
    /// `NonFinitePoint` naming the first non-finite point.
    pub fn try_new(p0: P, p1: P, p2: P) -> Result<Self> {
        check_finite(&[p0, p1, p2])?;
        Ok(Self::new(p0, p1, p2))
    }

    /// Exact degree elevation: `P0, (P0 + 2P1)/3, (2P1 + P2)/3, P2`.
    pub fn elevate(&self) -> CubicBez<P> {
        let third = P::Scalar::ONE / P::Scalar::from_f64(3.0);
        let two = P::Scalar::from_f64(2.0);
        CubicBez::new(
            self.p0,
            (self.p0 + self.p1 * two) * third,
            (self.p1 * two + self.p2) * third,
            self.p2,
        )
    }

    /// As a general [`Bezier`].
    pub fn to_bezier(&self) -> Bezier<P> {
        Bezier::new(vec![self.p0, self.p1, self.p2]).expect("three points")
    }

    /// Power coefficients ascending: `[P0, 2(P1-P0), P0 - 2P1 + P2]`.
    pub fn power_coeffs(&self) -> [P; 3] {
        let two = P::Scalar::from_f64(2.0);
        [
            self.p0,
            (self.p1 - self.p0) * two,
            self.p0 - self.p1 * two + self.p2,
        ]
    }
}

impl<P: Vector> Curve for QuadBez<P> {
    type Point = P;
    #[inline]
    fn eval(&self, u: P::Scalar) -> P {
        let mt = P::Scalar::ONE - u;
        self.p0 * (mt * mt) + (self.p1 * (mt * P::Scalar::from_f64(2.0)) + self.p2 * u) * u
    }
}

impl<P: Vector> Differentiable for QuadBez<P> {
    fn derivative(&self, u: P::Scalar, order: usize) -> P {
        let two = P::Scalar::from_f64(2.0);
        match order {
            0 => self.eval(u),
            1 => (self.p1 - self.p0).lerp(self.p2 - self.p1, u) * two,
            2 => (self.p2 - self.p1 * two + self.p0) * two,
            _ => P::ZERO,
        }
    }
    fn max_derivative_order(&self) -> usize {
        2
    }
    fn polynomial_degree(&self) -> Option<usize> {
        Some(2)
    }
}

impl<P: Vector> Hodograph for QuadBez<P> {
    type Derivative = Line<P>;
    /// The line from `2(P1-P0)` to `2(P2-P1)`.
    fn hodograph(&self) -> Line<P> {
        let two = P::Scalar::from_f64(2.0);
        Line::new((self.p1 - self.p0) * two, (self.p2 - self.p1) * two)
    }
}

impl<P: Vector> ControlPoints for QuadBez<P> {
    fn control_points(&self) -> Vec<P> {
        vec![self.p0, self.p1, self.p2]
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for QuadBez<P> {
    fn transform(&self, a: &A) -> Self {
        QuadBez::new(
            a.apply_point(self.p0),
            a.apply_point(self.p1),
            a.apply_point(self.p2),
        )
    }
}

impl<P: Vector> Split for QuadBez<P> {
    fn split(&self, u: P::Scalar) -> (Self, Self) {
        let a = self.p0.lerp(self.p1, u);
        let b = self.p1.lerp(self.p2, u);
        let m = a.lerp(b, u);
        (QuadBez::new(self.p0, a, m), QuadBez::new(m, b, self.p2))
    }
    fn subsegment(&self, u0: P::Scalar, u1: P::Scalar) -> Self {
        // Blossom b(u0, u1) is the middle point.
        let mid = self.p0.lerp(self.p1, u0).lerp(self.p1.lerp(self.p2, u0), u1);
        QuadBez::new(self.eval(u0), mid, self.eval(u1))
    }
    fn reverse(&self) -> Self {
        QuadBez::new(self.p2, self.p1, self.p0)
    }
}

impl<P: Vector> BoundingBox for QuadBez<P> {
    fn bounding_box(&self) -> Aabb<P> {
        bounding_box_of_power(&self.power_coeffs(), |u| self.eval(u))
    }
}
