//! Measuring curves: arc length, bounding boxes, convex hulls, polynomial roots.

mod aabb;
mod arclen;
mod hull;
mod nearest;
pub mod roots;

pub use aabb::Aabb;
pub use arclen::{ArcLength, ArcLengthParam, integrate};
pub use hull::{ConvexHull2, ConvexHull3};
pub use nearest::{Nearest, NearestPoint, nearest_sampled};
