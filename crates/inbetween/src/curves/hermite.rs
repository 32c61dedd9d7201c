//! Hermite cubic segments: two points and two tangents.

use crate::basis::matrix;
use crate::curve::{BoundingBox, Curve, Differentiable, Hodograph, Split, Transform};
use crate::error::{Result, check_finite};
use crate::measure::Aabb;
use crate::transform::AffineMap;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::{CubicBez, CubicPoly, QuadBez};

/// A cubic Hermite segment from `p0` (tangent `m0`) to `p1` (tangent `m1`):
///
/// `Q(u) = h₀₀(u) P0 + h₁₀(u) M0 + h₀₁(u) P1 + h₁₁(u) M1` with
/// `h₀₀ = 2u³-3u²+1`, `h₁₀ = u³-2u²+u`, `h₀₁ = -2u³+3u²`, `h₁₁ = u³-u²`,
///
/// or `Q(u) = U · M_H · [P0 P1 M0 M1]ᵀ` with `M_H` = [`matrix::HERMITE`].
///
/// # Interpolation
/// `Q(0) = P0`, `Q(1) = P1`.
///
/// # Tangency
/// `Q'(0) = M0`, `Q'(1) = M1` (per unit of `u`; scale by the key interval for time).
///
/// # Continuity
/// C^∞ on the segment; segments sharing end points and tangents join C1.
///
/// # Usage
/// ```
/// use inbetween::{CubicHermite, Curve, Differentiable};
/// let h = CubicHermite::new(0.0f64, 1.0, 0.0, 0.0); // smoothstep
/// assert_eq!(h.eval(0.5), 0.5);
/// assert_eq!(h.derivative(0.0, 1), 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CubicHermite<P> {
    /// Start point.
    pub p0: P,
    /// End point.
    pub p1: P,
    /// Tangent at the start.
    pub m0: P,
    /// Tangent at the end.
    pub m1: P,
}

impl<P: Vector> CubicHermite<P> {
    /// The segment from `p0` to `p1` with end tangents `m0`, `m1` (no validation).
    #[inline]
    pub const fn new(p0: P, p1: P, m0: P, m1: P) -> Self {
        CubicHermite { p0, p1, m0, m1 }
    }

    /// A segment from untrusted data.
    ///
    /// # Errors
    /// `NonFinitePoint` with index 0..4 in the order `p0, p1, m0, m1`.
    pub fn try_new(p0: P, p1: P, m0: P, m1: P) -> Result<Self> {
        check_finite(&[p0, p1, m0, m1])?;
        Ok(Self::new(p0, p1, m0, m1))
    }

    /// The power-basis form `M_H · [P0 P1 M0 M1]ᵀ`.
    pub fn to_poly(&self) -> CubicPoly<P> {
        let [a, b, c, d] = matrix::apply(&matrix::HERMITE, [self.p0, self.p1, self.m0, self.m1]);
        CubicPoly { a, b, c, d }
    }

    /// The equivalent cubic Bezier (`P1 = P0 + M0/3`, `P2 = P1 - M1/3`).
    pub fn to_bezier(&self) -> CubicBez<P> {
        CubicBez::from_hermite(self)
    }

    /// The four Hermite basis functions `[h₀₀, h₀₁, h₁₀, h₁₁]` at `u` (weights of
    /// `P0, P1, M0, M1`).
    pub fn basis(u: P::Scalar) -> [P::Scalar; 4] {
        let one = P::Scalar::ONE;
        let two = P::Scalar::from_f64(2.0);
        let three = P::Scalar::from_f64(3.0);
        let u2 = u * u;
        let u3 = u2 * u;
        [
            two * u3 - three * u2 + one,
            three * u2 - two * u3,
            u3 - two * u2 + u,
            u3 - u2,
        ]
    }
}

impl<P: Vector> Curve for CubicHermite<P> {
    type Point = P;
    fn eval(&self, u: P::Scalar) -> P {
        let [h00, h01, h10, h11] = Self::basis(u);
        self.p0 * h00 + self.p1 * h01 + self.m0 * h10 + self.m1 * h11
    }
}

impl<P: Vector> Differentiable for CubicHermite<P> {
    fn derivative(&self, u: P::Scalar, order: usize) -> P {
        self.to_poly().derivative(u, order)
    }
    fn max_derivative_order(&self) -> usize {
        3
    }
    fn polynomial_degree(&self) -> Option<usize> {
        Some(3)
    }
}

impl<P: Vector> Hodograph for CubicHermite<P> {
    type Derivative = QuadBez<P>;
    fn hodograph(&self) -> QuadBez<P> {
        self.to_bezier().hodograph()
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for CubicHermite<P> {
    /// End points map as points, tangents as vectors.
    fn transform(&self, a: &A) -> Self {
        CubicHermite::new(
            a.apply_point(self.p0),
            a.apply_point(self.p1),
            a.apply_vector(self.m0),
            a.apply_vector(self.m1),
        )
    }
}

impl<P: Vector> Split for CubicHermite<P> {
    /// Tangents are rescaled to the new unit parameter (`× t` and `× (1 - t)`).
    fn split(&self, t: P::Scalar) -> (Self, Self) {
        let (l, r) = self.to_bezier().split(t);
        (l.to_hermite(), r.to_hermite())
    }
    fn subsegment(&self, t0: P::Scalar, t1: P::Scalar) -> Self {
        self.to_bezier().subsegment(t0, t1).to_hermite()
    }
    fn reverse(&self) -> Self {
        CubicHermite::new(self.p1, self.p0, -self.m1, -self.m0)
    }
}

impl<P: Vector> BoundingBox for CubicHermite<P> {
    fn bounding_box(&self) -> Aabb<P> {
        self.to_bezier().bounding_box()
    }
}
