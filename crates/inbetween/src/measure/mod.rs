//! Measuring curves: bounding boxes, convex hulls, polynomial roots.

mod aabb;
mod hull;
pub mod roots;

pub use aabb::Aabb;
pub use hull::{ConvexHull2, ConvexHull3};
