//! Measuring curves: arc length, bounding boxes, convex hulls, polynomial roots.

mod aabb;
mod arclen;
mod hull;
pub mod roots;

pub use aabb::Aabb;
pub use arclen::{ArcLength, ArcLengthParam, integrate};
pub use hull::{ConvexHull2, ConvexHull3};
