//! The cubic Bezier curve, the workhorse of drawing and animation.

use crate::basis::matrix;
use crate::curve::{BoundingBox, ControlPoints, Curve, Differentiable, Hodograph, Split, Transform};
use crate::error::{Result, check_finite};
use crate::measure::Aabb;
use crate::transform::AffineMap;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::bezier::bounding_box_of_power;
use super::{Bezier, CubicHermite, CubicPoly, QuadBez};

/// A cubic Bezier curve with control points `p0, p1, p2, p3`:
///
/// `Q(u) = (1-u)³ P0 + 3u(1-u)² P1 + 3u²(1-u) P2 + u³ P3`,   `0 ≤ u ≤ 1`,
///
/// or in the course's matrix form `Q(u) = U · M_B · [P0 P1 P2 P3]ᵀ` with
/// `U = [u³ u² u 1]` and `M_B` = [`matrix::BEZIER`].
///
/// # Interpolation
/// Passes through `p0` and `p3`; `p1` and `p2` shape the curve.
///
/// # Tangency
/// `Q'(0) = 3(P1 - P0)` and `Q'(1) = 3(P3 - P2)`: the handles are a third of the end
/// tangents.
///
/// # Continuity
/// C^∞ on the segment; joins between segments are the business of splines.
///
/// # Usage
/// ```
/// use inbetween::{CubicBez, Curve, Differentiable, Split};
/// use glam::DVec2;
/// let q = CubicBez::new(DVec2::ZERO, DVec2::new(0.0, 1.0), DVec2::new(1.0, 1.0), DVec2::new(1.0, 0.0));
/// assert_eq!(q.eval(0.5), DVec2::new(0.5, 0.75));
/// assert_eq!(q.start_tangent(), DVec2::new(0.0, 3.0));
/// let (left, right) = q.split(0.5);
/// assert_eq!(left.p3, right.p0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CubicBez<P> {
    /// Start point, `Q(0)`.
    pub p0: P,
    /// First handle.
    pub p1: P,
    /// Second handle.
    pub p2: P,
    /// End point, `Q(1)`.
    pub p3: P,
}

impl<P: Vector> CubicBez<P> {
    /// A cubic from its four control points (no validation: use
    /// [`try_new`](CubicBez::try_new) for untrusted input).
    #[inline]
    pub const fn new(p0: P, p1: P, p2: P, p3: P) -> Self {
        CubicBez { p0, p1, p2, p3 }
    }

    /// A cubic from untrusted control points.
    ///
    /// # Errors
    /// `NonFinitePoint` naming the first non-finite point.
    pub fn try_new(p0: P, p1: P, p2: P, p3: P) -> Result<Self> {
        check_finite(&[p0, p1, p2, p3])?;
        Ok(Self::new(p0, p1, p2, p3))
    }

    /// The control points as an array.
    pub fn points(&self) -> [P; 4] {
        [self.p0, self.p1, self.p2, self.p3]
    }

    /// The power-basis coefficients: `a = -P0+3P1-3P2+P3`, `b = 3P0-6P1+3P2`,
    /// `c = -3P0+3P1`, `d = P0`.
    ///
    /// The rows of the Bezier basis matrix `M_B` (see [`matrix::BEZIER`]) written out, in
    /// the order of [`matrix::apply`], so the results are the same to the last bit.
    #[inline]
    pub fn to_poly(&self) -> CubicPoly<P> {
        let k = |w: f64| P::Scalar::from_f64(w);
        let [p0, p1, p2, p3] = self.points();
        CubicPoly {
            a: -p0 + p1 * k(3.0) + p2 * k(-3.0) + p3,
            b: p0 * k(3.0) + p1 * k(-6.0) + p2 * k(3.0),
            c: p0 * k(-3.0) + p1 * k(3.0),
            d: p0,
        }
    }

    /// The Bezier form of a power-basis cubic: `P0 = d`, `P1 = d + c/3`,
    /// `P2 = d + 2c/3 + b/3`, `P3 = a + b + c + d`.
    pub fn from_poly(q: &CubicPoly<P>) -> Self {
        let third = P::Scalar::ONE / P::Scalar::from_f64(3.0);
        let p1 = q.d + q.c * third;
        let p2 = p1 + (q.c + q.b) * third;
        CubicBez::new(q.d, p1, p2, q.a + q.b + q.c + q.d)
    }

    /// The Hermite form: end points and end tangents `R0 = 3(P1 - P0)`, `R1 = 3(P3 - P2)`.
    pub fn to_hermite(&self) -> CubicHermite<P> {
        let three = P::Scalar::from_f64(3.0);
        CubicHermite::new(
            self.p0,
            self.p3,
            (self.p1 - self.p0) * three,
            (self.p3 - self.p2) * three,
        )
    }

    /// The Bezier form of a Hermite segment: `P1 = P0 + R0/3`, `P2 = P3 - R1/3`.
    pub fn from_hermite(h: &CubicHermite<P>) -> Self {
        let three = P::Scalar::from_f64(3.0);
        CubicBez::new(h.p0, h.p0 + h.m0 / three, h.p1 - h.m1 / three, h.p1)
    }

    /// As a general [`Bezier`] (for degree elevation and the de Casteljau triangle).
    pub fn to_bezier(&self) -> Bezier<P> {
        Bezier::new(self.points().to_vec()).expect("four points")
    }

    /// The matrix form `U · M_B · P`, computed literally.
    pub fn eval_matrix(&self, u: P::Scalar) -> P {
        matrix::eval(&matrix::BEZIER, self.points(), u)
    }

    /// De Casteljau evaluation (three rounds of linear interpolation).
    pub fn eval_de_casteljau(&self, u: P::Scalar) -> P {
        let a = self.p0.lerp(self.p1, u);
        let b = self.p1.lerp(self.p2, u);
        let c = self.p2.lerp(self.p3, u);
        let d = a.lerp(b, u);
        let e = b.lerp(c, u);
        d.lerp(e, u)
    }

    /// `Q'(0) = 3(P1 - P0)`.
    pub fn start_tangent(&self) -> P {
        (self.p1 - self.p0) * P::Scalar::from_f64(3.0)
    }

    /// `Q'(1) = 3(P3 - P2)`.
    pub fn end_tangent(&self) -> P {
        (self.p3 - self.p2) * P::Scalar::from_f64(3.0)
    }

    /// Degree elevation to a quartic with the same shape.
    pub fn elevate(&self) -> Bezier<P> {
        self.to_bezier().elevate()
    }

    /// The axis-aligned box of the control points (contains the curve on `[0, 1]`).
    pub fn control_box(&self) -> Aabb<P> {
        Aabb::from_point(self.p0)
            .including(self.p1)
            .including(self.p2)
            .including(self.p3)
    }
}

impl<P: crate::vector::Vector2> CubicBez<P> {
    /// The inflection points of a plane cubic: the parameters in `(0, 1)` where the
    /// signed curvature changes sign, the roots of `Q'(u) × Q''(u)` (a quadratic, since
    /// the cubic terms cancel).
    ///
    /// ```
    /// use inbetween::CubicBez;
    /// use glam::DVec2;
    /// let s = CubicBez::new(DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, -1.0), DVec2::new(3.0, 0.0));
    /// assert_eq!(s.inflections(), vec![0.5]);
    /// ```
    pub fn inflections(&self) -> Vec<P::Scalar> {
        let q = self.to_poly();
        let (two, six) = (P::Scalar::from_f64(2.0), P::Scalar::from_f64(6.0));
        // Q' = c + 2b u + 3a u², Q'' = 2b + 6a u: Q' × Q'' = 2 c×b + 6 c×a u + 6 b×a u².
        let c0 = q.c.perp_dot(q.b) * two;
        let c1 = q.c.perp_dot(q.a) * six;
        let c2 = q.b.perp_dot(q.a) * six;
        crate::measure::roots::roots_in(&[c0, c1, c2], P::Scalar::ZERO, P::Scalar::ONE)
            .into_iter()
            .filter(|&u| u > P::Scalar::ZERO && u < P::Scalar::ONE)
            .collect()
    }
}

impl<P: Vector> Curve for CubicBez<P> {
    type Point = P;
    /// Bernstein form with shared factors (as kurbo does): 10 multiplies and 6 adds per
    /// component, every weight non-negative on `[0, 1]`.
    #[inline]
    fn eval(&self, u: P::Scalar) -> P {
        let mt = P::Scalar::ONE - u;
        let three = P::Scalar::from_f64(3.0);
        self.p0 * (mt * mt * mt)
            + (self.p1 * (mt * mt * three) + (self.p2 * (mt * three) + self.p3 * u) * u) * u
    }
}

impl<P: Vector> Differentiable for CubicBez<P> {
    fn derivative(&self, u: P::Scalar, order: usize) -> P {
        let three = P::Scalar::from_f64(3.0);
        let six = P::Scalar::from_f64(6.0);
        match order {
            0 => self.eval(u),
            1 => {
                let d0 = self.p1 - self.p0;
                let d1 = self.p2 - self.p1;
                let d2 = self.p3 - self.p2;
                d0.lerp(d1, u).lerp(d1.lerp(d2, u), u) * three
            }
            2 => {
                let e0 = self.p2 - self.p1 * P::Scalar::from_f64(2.0) + self.p0;
                let e1 = self.p3 - self.p2 * P::Scalar::from_f64(2.0) + self.p1;
                e0.lerp(e1, u) * six
            }
            3 => (self.p3 - self.p0 + (self.p1 - self.p2) * three) * six,
            _ => P::ZERO,
        }
    }
    fn max_derivative_order(&self) -> usize {
        3
    }
    fn polynomial_degree(&self) -> Option<usize> {
        Some(3)
    }
    /// [`polynomial_speed_integral`](crate::measure::polynomial_speed_integral), with the
    /// bound computed directly from the power form for plane cubics (the common case,
    /// and the same proof).
    fn speed_integral(&self, t0: P::Scalar, t1: P::Scalar, accuracy: P::Scalar) -> P::Scalar {
        if P::DIM == 2 {
            let q = self.to_poly();
            let f = |v: P| [v.component(0).to_f64(), v.component(1).to_f64()];
            let (a, b, acc) = (t0.to_f64(), t1.to_f64(), accuracy.to_f64());
            let eps = P::Scalar::epsilon().to_f64();
            return P::Scalar::from_f64(crate::measure::plane_cubic_speed_integral(
                [f(q.a), f(q.b), f(q.c)],
                a,
                b,
                acc,
                eps,
            ));
        }
        crate::measure::polynomial_speed_integral(self, 3, t0, t1, accuracy)
    }
}

impl<P: Vector> Hodograph for CubicBez<P> {
    type Derivative = QuadBez<P>;
    /// The quadratic Bezier with control points `3(P1-P0), 3(P2-P1), 3(P3-P2)`.
    fn hodograph(&self) -> QuadBez<P> {
        let three = P::Scalar::from_f64(3.0);
        QuadBez::new(
            (self.p1 - self.p0) * three,
            (self.p2 - self.p1) * three,
            (self.p3 - self.p2) * three,
        )
    }
}

impl<P: Vector> ControlPoints for CubicBez<P> {
    fn control_points(&self) -> Vec<P> {
        self.points().to_vec()
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for CubicBez<P> {
    fn transform(&self, affine: &A) -> Self {
        CubicBez::new(
            affine.apply_point(self.p0),
            affine.apply_point(self.p1),
            affine.apply_point(self.p2),
            affine.apply_point(self.p3),
        )
    }
}

impl<P: Vector> Split for CubicBez<P> {
    /// De Casteljau at `u`: the left edge of the triangle is `[0, u]`, the right `[u, 1]`.
    fn split(&self, u: P::Scalar) -> (Self, Self) {
        let a = self.p0.lerp(self.p1, u);
        let b = self.p1.lerp(self.p2, u);
        let c = self.p2.lerp(self.p3, u);
        let d = a.lerp(b, u);
        let e = b.lerp(c, u);
        let m = d.lerp(e, u);
        (CubicBez::new(self.p0, a, d, m), CubicBez::new(m, e, c, self.p3))
    }

    /// Blossom values: `Q(u0)`, `Q(u0) + (u1-u0) Q'(u0)/3`, `Q(u1) - (u1-u0) Q'(u1)/3`, `Q(u1)`.
    fn subsegment(&self, u0: P::Scalar, u1: P::Scalar) -> Self {
        let three = P::Scalar::from_f64(3.0);
        let scale = (u1 - u0) / three;
        let q0 = self.eval(u0);
        let q1 = self.eval(u1);
        CubicBez::new(
            q0,
            q0 + self.derivative(u0, 1) * scale,
            q1 - self.derivative(u1, 1) * scale,
            q1,
        )
    }

    fn reverse(&self) -> Self {
        CubicBez::new(self.p3, self.p2, self.p1, self.p0)
    }
}

impl<P: Vector> BoundingBox for CubicBez<P> {
    fn bounding_box(&self) -> Aabb<P> {
        let q = self.to_poly();
        bounding_box_of_power(&[q.d, q.c, q.b, q.a], |u| self.eval(u))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    /// The written-out power form is the matrix product `M_B · P`, bit for bit.
    #[test]
    fn power_form_is_the_matrix_product() {
        let mut uniform = crate::testing::uniform(0x853C_49E6_748F_EA9B);
        let mut next = || uniform() * 2000.0 - 1000.0;
        for _ in 0..1000 {
            let mut p = || DVec2::new(next(), next());
            let c = CubicBez::new(p(), p(), p(), p());
            let q = c.to_poly();
            let m = matrix::apply(&matrix::BEZIER, c.points());
            assert_eq!([q.a, q.b, q.c, q.d], m);
        }
    }

    fn curve() -> CubicBez<DVec2> {
        CubicBez::new(
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(3.0, 2.0),
            DVec2::new(4.0, 0.0),
        )
    }

    #[test]
    fn all_forms_agree() {
        let q = curve();
        let poly = q.to_poly();
        for i in 0..=20 {
            let u = i as f64 / 20.0;
            let p = q.eval(u);
            assert!((q.eval_matrix(u) - p).length() < 1e-14);
            assert!((q.eval_de_casteljau(u) - p).length() < 1e-14);
            assert!((poly.eval(u) - p).length() < 1e-14);
            assert!((q.to_hermite().eval(u) - p).length() < 1e-14);
            assert!((q.to_bezier().eval(u) - p).length() < 1e-14);
            assert!((q.elevate().eval(u) - p).length() < 1e-14);
        }
        assert_eq!(CubicBez::from_poly(&poly), q);
        assert_eq!(CubicBez::from_hermite(&q.to_hermite()), q);
    }

    #[test]
    fn end_tangents_follow_the_handles() {
        let q = curve();
        assert_eq!(q.derivative(0.0, 1), q.start_tangent());
        assert_eq!(q.derivative(1.0, 1), q.end_tangent());
        assert_eq!(q.start_tangent(), DVec2::new(3.0, 6.0));
        assert_eq!(q.end_tangent(), DVec2::new(3.0, -6.0));
        assert!((q.hodograph().eval(0.3) - q.derivative(0.3, 1)).length() < 1e-14);
    }

    #[test]
    fn try_new_rejects_nan() {
        assert_eq!(
            CubicBez::try_new(DVec2::ZERO, DVec2::ZERO, DVec2::new(0.0, f64::NAN), DVec2::ZERO),
            Err(crate::Error::NonFinitePoint { index: 2 })
        );
    }

    #[test]
    fn tight_box_of_an_arch() {
        let b = curve().bounding_box();
        assert_eq!(b.min, DVec2::new(0.0, 0.0));
        assert!((b.max - DVec2::new(4.0, 1.5)).length() < 1e-15);
        assert!(curve().control_box().contains_box(&b, 0.0));
    }
}
