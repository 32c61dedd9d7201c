//! Affine maps and the [`Transformed`] curve adaptor.
//!
//! An affine map `A(p) = L p + o` sends points through the linear part and the offset,
//! and difference vectors (tangents, polynomial coefficients other than the constant)
//! through the linear part alone. glam's affine types implement [`AffineMap`] for their
//! vectors; [`Affine1`] does it for scalars.

use glam::{Affine2, Affine3A, DAffine2, DAffine3, DVec2, DVec3, Vec2, Vec3, Vec3A};

use crate::curve::{Curve, Differentiable, ScalarOf};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// An affine map on values of type `P`.
pub trait AffineMap<P> {
    /// Maps a point: `L p + o`.
    fn apply_point(&self, p: P) -> P;
    /// Maps a difference vector: `L v` (no offset).
    fn apply_vector(&self, v: P) -> P;
}

macro_rules! impl_affine {
    ($aff:ty, $vec:ty, $pt:ident, $vc:ident) => {
        impl AffineMap<$vec> for $aff {
            #[inline]
            fn apply_point(&self, p: $vec) -> $vec {
                self.$pt(p)
            }
            #[inline]
            fn apply_vector(&self, v: $vec) -> $vec {
                self.$vc(v)
            }
        }
    };
}
impl_affine!(DAffine2, DVec2, transform_point2, transform_vector2);
impl_affine!(Affine2, Vec2, transform_point2, transform_vector2);
impl_affine!(DAffine3, DVec3, transform_point3, transform_vector3);
impl_affine!(Affine3A, Vec3A, transform_point3a, transform_vector3a);
impl_affine!(Affine3A, Vec3, transform_point3, transform_vector3);

/// A 1-D affine map `x ↦ scale·x + offset`, for scalar curves (timing curves, angles).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine1<S> {
    /// The linear part.
    pub scale: S,
    /// The offset.
    pub offset: S,
}

impl<S: Scalar> AffineMap<S> for Affine1<S> {
    #[inline]
    fn apply_point(&self, p: S) -> S {
        self.scale * p + self.offset
    }
    #[inline]
    fn apply_vector(&self, v: S) -> S {
        self.scale * v
    }
}

impl<P, F: Fn(P) -> P, G: Fn(P) -> P> AffineMap<P> for (F, G) {
    /// A pair of closures `(point map, vector map)`; the caller keeps them consistent.
    fn apply_point(&self, p: P) -> P {
        (self.0)(p)
    }
    fn apply_vector(&self, v: P) -> P {
        (self.1)(v)
    }
}

/// Any curve followed by an affine map: `A(Q(t))`, with derivatives `L Q⁽ⁿ⁾(t)`.
///
/// Used for curves that are not closed under affine maps (a circle maps to an ellipse).
/// Curves with control points implement [`Transform`](crate::Transform) instead, which
/// gives a curve of the same type.
///
/// ```
/// use inbetween::{Circle, Curve, Transformed};
/// use glam::{DAffine2, DVec2};
/// let ellipse = Transformed::new(Circle::new(DVec2::ZERO, 1.0).unwrap(), DAffine2::from_scale(DVec2::new(2.0, 1.0)));
/// assert!((ellipse.eval(std::f64::consts::FRAC_PI_2) - DVec2::new(2.0, 0.0)).length() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transformed<C, A> {
    /// The curve.
    pub curve: C,
    /// The map applied after it.
    pub affine: A,
}

impl<C, A> Transformed<C, A> {
    /// Wraps `curve` so it evaluates to `affine(curve(t))`.
    pub fn new(curve: C, affine: A) -> Self {
        Transformed { curve, affine }
    }
}

impl<C: Curve, A: AffineMap<C::Point>> Curve for Transformed<C, A> {
    type Point = C::Point;
    fn eval(&self, t: ScalarOf<Self>) -> C::Point {
        self.affine.apply_point(self.curve.eval(t))
    }
    fn domain(&self) -> (ScalarOf<Self>, ScalarOf<Self>) {
        self.curve.domain()
    }
}

impl<C: Differentiable, A: AffineMap<C::Point>> Differentiable for Transformed<C, A> {
    fn derivative(&self, t: ScalarOf<Self>, order: usize) -> C::Point {
        if order == 0 {
            self.eval(t)
        } else {
            self.affine.apply_vector(self.curve.derivative(t, order))
        }
    }
    fn max_derivative_order(&self) -> usize {
        self.curve.max_derivative_order()
    }
    fn polynomial_degree(&self) -> Option<usize> {
        self.curve.polynomial_degree()
    }
    fn smooth_pieces(&self) -> usize {
        self.curve.smooth_pieces()
    }
}

/// Maps a list of control points.
pub(crate) fn map_points<P: Vector, A: AffineMap<P>>(points: &[P], affine: &A) -> Vec<P> {
    points.iter().map(|&p| affine.apply_point(p)).collect()
}
