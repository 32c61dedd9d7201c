//! Capability traits: one trait per thing a curve can do.
//!
//! Each curve type implements what it can, and generic code asks only for what it needs:
//!
//! | trait | capability |
//! |---|---|
//! | [`Curve`] | evaluation `Q(t)` over a [`domain`](Curve::domain) |
//! | [`Differentiable`] | the n-th derivative `Q⁽ⁿ⁾(t)` at a point, tangents, curvature |
//! | [`Hodograph`] | the derivative as a curve of the same family (a Bezier's is a Bezier of lower degree) |
//! | [`ControlPoints`] | the control polygon (for hulls and drawing) |
//! | [`Transform`] | affine maps applied exactly to the curve's data |
//! | [`Split`] | de Casteljau style splitting, sub-segments and reversal |
//! | [`BoundingBox`] | the exact tight axis-aligned bounding box |
//!
//! Plane and space curves get more through [`PlaneCurve`](crate::PlaneCurve) and
//! [`SpaceCurve`](crate::SpaceCurve) (normals, signed curvature, torsion, Frenet frame).

use crate::error::{Error, Result};
use crate::measure::Aabb;
use crate::transform::AffineMap;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// The scalar type of a curve's points (and of its parameter).
pub type ScalarOf<C> = <<C as Curve>::Point as Vector>::Scalar;

/// A parametric curve `Q(t)`: evaluation over a domain.
///
/// The domain is `[0, 1]` for polynomial curves and `[0, 2π]` for the circle; evaluation
/// outside it is defined by the formula of each type (polynomial curves extrapolate) and
/// documented there. A NaN parameter gives a NaN point (IEEE propagation);
/// [`try_eval`](Curve::try_eval) rejects it instead.
pub trait Curve {
    /// The value the curve carries: a scalar or a vector.
    type Point: Vector;

    /// The point at parameter `t`.
    fn eval(&self, t: ScalarOf<Self>) -> Self::Point;

    /// The parameter range `(start, end)` the curve is defined over.
    fn domain(&self) -> (ScalarOf<Self>, ScalarOf<Self>) {
        (ScalarOf::<Self>::ZERO, ScalarOf::<Self>::ONE)
    }

    /// The point at the start of the domain.
    fn start(&self) -> Self::Point {
        self.eval(self.domain().0)
    }

    /// The point at the end of the domain.
    fn end(&self) -> Self::Point {
        self.eval(self.domain().1)
    }

    /// Evaluates at `t`, rejecting a non-finite parameter with a typed error.
    fn try_eval(&self, t: ScalarOf<Self>) -> Result<Self::Point> {
        if t.is_finite() {
            Ok(self.eval(t))
        } else {
            Err(Error::NonFiniteParameter { value: t.to_f64() })
        }
    }

    /// `n` points at equal parameter steps over the domain, ends included
    /// (the course's loop `u += step; evaluate Q(u)`). `n = 1` gives the start point.
    fn sample_uniform(&self, n: usize) -> Vec<Self::Point> {
        let (t0, t1) = self.domain();
        let last = ScalarOf::<Self>::from_usize(n.saturating_sub(1).max(1));
        (0..n)
            .map(|i| {
                let f = ScalarOf::<Self>::from_usize(i) / last;
                self.eval(t0 + (t1 - t0) * f)
            })
            .collect()
    }
}

/// A curve with derivatives of any order at any parameter.
///
/// Only [`derivative`](Differentiable::derivative) is required; tangents and curvature
/// follow from it. The conventions for degenerate points are fixed here so every curve
/// type answers the same way:
///
/// * [`unit_tangent`](Differentiable::unit_tangent) falls back to the first
///   non-vanishing higher derivative (the limit direction of travel), and is `None` only
///   when every derivative vanishes (a constant curve);
/// * [`curvature`](Differentiable::curvature) is `None` where the speed `|Q'(t)|` is zero
///   (at a cusp curvature is unbounded).
pub trait Differentiable: Curve {
    /// The `order`-th derivative `dⁿQ/dtⁿ` at `t`; order 0 is the point itself.
    fn derivative(&self, t: ScalarOf<Self>, order: usize) -> Self::Point;

    /// The tangent vector `Q'(t)` (not normalised: its length is the speed).
    fn tangent(&self, t: ScalarOf<Self>) -> Self::Point {
        self.derivative(t, 1)
    }

    /// Highest derivative order tried by [`unit_tangent`](Differentiable::unit_tangent)
    /// before giving up. Polynomial curves report their degree.
    fn max_derivative_order(&self) -> usize {
        8
    }

    /// `Some(d)` when the curve is one polynomial of degree at most `d` over its whole
    /// domain, so that its derivatives beyond order `d` vanish and the squared speed
    /// `|Q'|²` is a polynomial of degree `2(d - 1)`; `None` (the default) otherwise.
    /// Arc length uses it for an a-priori error bound (see
    /// [`polynomial_speed_integral`](crate::measure::polynomial_speed_integral)).
    fn polynomial_degree(&self) -> Option<usize> {
        None
    }

    /// How many smooth pieces the curve is made of over its domain: a spline's segments,
    /// a B-spline's or NURBS's non-empty knot spans; 1 (the default) for one piece. An
    /// [`ArcLengthParam`](crate::measure::ArcLengthParam) takes a table entry per piece
    /// at least, so that a lookup measures about one piece however long the curve.
    fn smooth_pieces(&self) -> usize {
        1
    }

    /// The arc length between two parameters, `∫ |Q'(t)| dt` from `t0` to `t1`
    /// (negative when `t1 < t0`), within `accuracy`: by
    /// [`polynomial_speed_integral`](crate::measure::polynomial_speed_integral) when
    /// [`polynomial_degree`](Differentiable::polynomial_degree) is known, else by adaptive
    /// Gauss-Kronrod ([`adaptive_speed_integral`](crate::measure::adaptive_speed_integral)). Piecewise curves
    /// override it to sum their pieces. [`ArcLength`](crate::measure::ArcLength) is the
    /// interface to call.
    fn speed_integral(
        &self,
        t0: ScalarOf<Self>,
        t1: ScalarOf<Self>,
        accuracy: ScalarOf<Self>,
    ) -> ScalarOf<Self> {
        match self.polynomial_degree() {
            Some(d) if d <= crate::measure::MAX_POLYNOMIAL_DEGREE => {
                crate::measure::polynomial_speed_integral(self, d, t0, t1, accuracy)
            }
            _ => crate::measure::adaptive_speed_integral(self, t0, t1, accuracy),
        }
    }

    /// The unit tangent `Q'(t) / |Q'(t)|`.
    ///
    /// Where `Q'(t) = 0` (a zero-length end tangent `P1 = P0`, a cusp) the direction is the
    /// limit of the unit tangent from inside the domain: near `t₀`,
    /// `Q'(t) ≈ (t - t₀)ᵏ⁻¹/(k-1)! · Q⁽ᵏ⁾(t₀)` for the first non-vanishing `Q⁽ᵏ⁾`, so the
    /// direction is `±Q⁽ᵏ⁾(t₀)`, with the sign `(-1)ᵏ⁻¹` when `t₀` is at the end of the
    /// domain (approached from the left). `None` when all derivatives up to
    /// [`max_derivative_order`](Differentiable::max_derivative_order) vanish.
    ///
    /// ```
    /// use inbetween::{CubicBez, Differentiable};
    /// use glam::DVec2;
    /// // P1 = P0: the end tangent has zero length; the direction comes from Q''.
    /// let c = CubicBez::new(DVec2::ZERO, DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 0.0));
    /// let t = c.unit_tangent(0.0).unwrap();
    /// assert!((t - DVec2::new(1.0, 1.0).normalize()).length() < 1e-15);
    /// ```
    fn unit_tangent(&self, t: ScalarOf<Self>) -> Option<Self::Point> {
        let at_end = t >= self.domain().1;
        for order in 1..=self.max_derivative_order().max(1) {
            if let Some(dir) = self.derivative(t, order).normalize_or_none() {
                let flip = at_end && order % 2 == 0;
                return Some(if flip { -dir } else { dir });
            }
        }
        None
    }

    /// The speed `|Q'(t)|`.
    fn speed(&self, t: ScalarOf<Self>) -> ScalarOf<Self> {
        self.tangent(t).length()
    }

    /// The (unsigned) curvature `κ = √(|Q'|²|Q''|² - (Q'·Q'')²) / |Q'|³`, valid in any
    /// dimension (for 3-D it equals `|Q' × Q''| / |Q'|³`). `None` where `Q'(t) = 0`.
    fn curvature(&self, t: ScalarOf<Self>) -> Option<ScalarOf<Self>> {
        let d1 = self.derivative(t, 1);
        let d2 = self.derivative(t, 2);
        let speed = d1.length();
        if !(speed > ScalarOf::<Self>::ZERO) || !speed.is_finite() {
            return None;
        }
        // Work with the unit tangent so the Gram determinant does not cancel badly.
        let u = d1 / speed;
        let along = u.dot(d2);
        let across = d2 - u * along;
        Some(across.length() / (speed * speed))
    }
}

/// A curve whose derivative is a curve of the same family (kurbo's `ParamCurveDeriv`).
pub trait Hodograph: Curve {
    /// The derivative curve's type.
    type Derivative: Curve<Point = Self::Point>;
    /// The derivative curve `Q'(t)`, the hodograph.
    fn hodograph(&self) -> Self::Derivative;
}

/// A curve defined by control points (the control polygon).
pub trait ControlPoints: Curve {
    /// The control points in order, `P0 ... Pn`.
    fn control_points(&self) -> Vec<Self::Point>;
}

/// A curve whose data can be mapped exactly by an affine map `A`.
///
/// For Bezier curves affine invariance means transforming the control points transforms
/// the curve: `A(Q(t)) = Σ A(Pᵢ) Bᵢ(t)` because `Σ Bᵢ = 1`. Curves that are not closed
/// under affine maps (a circle becomes an ellipse) are wrapped in
/// [`Transformed`](crate::Transformed) instead.
pub trait Transform<A: AffineMap<Self::Point>>: Curve + Sized {
    /// The curve mapped by `affine`.
    fn transform(&self, affine: &A) -> Self;
}

/// Splitting, sub-segments and reversal of a curve over `[0, 1]`.
pub trait Split: Curve + Sized {
    /// The two curves `[0, t]` and `[t, 1]`, each reparameterised to `[0, 1]`; they meet
    /// exactly at `Q(t)`.
    fn split(&self, t: ScalarOf<Self>) -> (Self, Self);
    /// The part of the curve over `[t0, t1]`, reparameterised to `[0, 1]`
    /// (`t0 > t1` gives the reversed piece).
    fn subsegment(&self, t0: ScalarOf<Self>, t1: ScalarOf<Self>) -> Self;
    /// The same curve traversed backwards: `R(t) = Q(1 - t)`.
    fn reverse(&self) -> Self;
}

/// The exact tight axis-aligned bounding box of the curve over its domain.
pub trait BoundingBox: Curve {
    /// The smallest axis-aligned box containing the curve over its domain, found from
    /// the end points and the roots of each coordinate's derivative.
    fn bounding_box(&self) -> Aabb<Self::Point>;
}

impl<C: Curve + ?Sized> Curve for &C {
    type Point = C::Point;
    fn eval(&self, t: ScalarOf<Self>) -> Self::Point {
        (**self).eval(t)
    }
    fn domain(&self) -> (ScalarOf<Self>, ScalarOf<Self>) {
        (**self).domain()
    }
}

impl<C: Differentiable + ?Sized> Differentiable for &C {
    fn derivative(&self, t: ScalarOf<Self>, order: usize) -> Self::Point {
        (**self).derivative(t, order)
    }
    fn max_derivative_order(&self) -> usize {
        (**self).max_derivative_order()
    }
    fn polynomial_degree(&self) -> Option<usize> {
        (**self).polynomial_degree()
    }
    fn smooth_pieces(&self) -> usize {
        (**self).smooth_pieces()
    }
    fn speed_integral(
        &self,
        t0: ScalarOf<Self>,
        t1: ScalarOf<Self>,
        accuracy: ScalarOf<Self>,
    ) -> ScalarOf<Self> {
        (**self).speed_integral(t0, t1, accuracy)
    }
}
