//! Measuring curves: arc length, bounding boxes, convex hulls, polynomial roots.

mod aabb;
mod arclen;
mod complex_roots;
mod gauss_legendre;
mod hull;
mod nearest;
pub mod roots;

pub use aabb::Aabb;
pub use arclen::{
    ArcLength, ArcLengthParam, MAX_POLYNOMIAL_DEGREE, adaptive_speed_integral, integrate,
    polynomial_speed_integral,
};
pub(crate) use arclen::{Start, plane_cubic_speed_integral, speed_integral_from};
pub use hull::{ConvexHull2, ConvexHull3};
pub use nearest::{Nearest, NearestPoint, nearest_sampled};

#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// Distance from `p` to the segment `ab` (to `a` when the segment has no length).
pub(crate) fn distance_to_segment<P: Vector>(p: P, a: P, b: P) -> P::Scalar {
    let ab = b - a;
    // The projection in units of the segment's largest component, so that its squares
    // neither overflow (coordinates near 10³⁰⁰) nor underflow (near 10⁻³⁰⁰).
    let m = ab.max_abs_component();
    if !(m > P::Scalar::ZERO) || !m.is_finite() {
        return p.distance(a);
    }
    let (u, v) = (ab / m, (p - a) / m);
    let t = (v.dot(u) / u.length_squared())
        .max(P::Scalar::ZERO)
        .min(P::Scalar::ONE);
    p.distance(a + ab * t)
}
