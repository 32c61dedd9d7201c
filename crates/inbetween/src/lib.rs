//! # inbetween: parametric curves for animation and drawing
//!
//! The curve kernel: lines, power-basis polynomials, Bezier curves of any degree,
//! Hermite segments and parametric functions, generic over the value they carry
//! ([`Vector`]: `f32`, `f64` and glam's vectors, or your own type), with exact basis
//! conversions, derivatives of every order, splitting, bounds and hulls.
//!
//! ```
//! use inbetween::prelude::*;
//! use glam::DVec2;
//!
//! let q = CubicBez::new(DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0));
//! let mid = q.eval(0.5);                       // (2, 1.5)
//! let (left, right) = q.split(0.5);            // de Casteljau
//! assert_eq!(left.p3, mid);
//! assert_eq!(right.p0, mid);
//! let tangent = q.unit_tangent(0.0).unwrap();  // along P1 - P0
//! assert!((tangent - DVec2::new(1.0, 2.0).normalize()).length() < 1e-15);
//! let poly = q.to_poly();                      // a u³ + b u² + c u + d
//! assert_eq!(poly.a, -q.p0 + q.p1 * 3.0 - q.p2 * 3.0 + q.p3);
//! ```
//!
//! ## Map of the crate
//! * [`vector`]: the value trait ([`Vector`], [`Scalar`], [`Vector2`], [`Vector3`]);
//! * [`curve`]: the capability traits ([`Curve`], [`Differentiable`], [`Hodograph`],
//!   [`Split`], [`Transform`], [`BoundingBox`], [`ControlPoints`]);
//! * [`curves`]: the curve types; [`basis`]: Bernstein, power and matrix forms;
//! * [`frame`]: normals, curvature, torsion and the Frenet frame;
//! * [`measure`]: bounding boxes, convex hulls, polynomial roots;
//! * [`transform`]: affine maps; [`batch`]: fast evaluation of many points.

#![warn(missing_docs)]

pub mod basis;
pub mod batch;
pub mod curve;
pub mod curves;
pub mod draw;
mod error;
pub mod fit;
pub mod frame;
pub mod measure;
pub mod spline;
pub mod transform;
pub mod vector;

#[cfg(test)]
mod testing;

pub use curve::{BoundingBox, ControlPoints, Curve, Differentiable, Hodograph, ScalarOf, Split, Transform};
pub use curves::{
    Bezier, Circle, CubicBez, CubicHermite, CubicPoly, DeCasteljau, FnCurve, Line, Polynomial, QuadBez, Sine,
};
pub use error::{Error, Result};
pub use frame::{FrenetFrame, PlaneCurve, SpaceCurve};
pub use measure::{Aabb, ConvexHull2, ConvexHull3};
pub use transform::{Affine1, AffineMap, Transformed};
pub use vector::{Scalar, Vector, Vector2, Vector3};

/// The traits and types most programs use, for a glob import.
pub mod prelude {
    pub use crate::curve::{BoundingBox, ControlPoints, Curve, Differentiable, Hodograph, Split, Transform};
    pub use crate::curves::{
        Bezier, Circle, CubicBez, CubicHermite, CubicPoly, FnCurve, Line, Polynomial, QuadBez, Sine,
    };
    pub use crate::frame::{PlaneCurve, SpaceCurve};
    pub use crate::measure::{Aabb, ConvexHull2, ConvexHull3};
    pub use crate::transform::{AffineMap, Transformed};
    pub use crate::vector::{Scalar, Vector, Vector2, Vector3};
}
