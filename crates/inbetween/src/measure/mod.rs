//! Measuring curves: arc length, bounding boxes, convex hulls, polynomial roots.

mod aabb;
mod arclen;
mod complex_roots;
mod gauss_legendre;
mod hull;
mod nearest;
pub mod roots;

pub use aabb::Aabb;
pub(crate) use arclen::plane_cubic_speed_integral;
pub use arclen::{ArcLength, ArcLengthParam, MAX_POLYNOMIAL_DEGREE, integrate, polynomial_speed_integral};
pub use hull::{ConvexHull2, ConvexHull3};
pub use nearest::{Nearest, NearestPoint, nearest_sampled};

#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// Distance from `p` to the segment `ab` (to `a` when the segment has no length).
pub(crate) fn distance_to_segment<P: Vector>(p: P, a: P, b: P) -> P::Scalar {
    let ab = b - a;
    let len2 = ab.length_squared();
    if !(len2 > P::Scalar::ZERO) {
        return p.distance(a);
    }
    let t = ((p - a).dot(ab) / len2).max(P::Scalar::ZERO).min(P::Scalar::ONE);
    p.distance(a + ab * t)
}
