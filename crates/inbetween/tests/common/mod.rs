//! Shared helpers for the integration tests: points of every dimension from arrays.
#![allow(dead_code)]

use glam::{DVec2, DVec3, DVec4};
use inbetween::Vector;
use proptest::prelude::*;

/// A test point type built from four random coordinates (extra ones ignored).
pub trait TestPoint: Vector<Scalar = f64> {
    fn from4(a: [f64; 4]) -> Self;
}
impl TestPoint for f64 {
    fn from4(a: [f64; 4]) -> Self {
        a[0]
    }
}
impl TestPoint for DVec2 {
    fn from4(a: [f64; 4]) -> Self {
        DVec2::new(a[0], a[1])
    }
}
impl TestPoint for DVec3 {
    fn from4(a: [f64; 4]) -> Self {
        DVec3::new(a[0], a[1], a[2])
    }
}
impl TestPoint for DVec4 {
    fn from4(a: [f64; 4]) -> Self {
        DVec4::from_array(a)
    }
}

/// Control polygons of `min..=max` points with coordinates in `[-scale, scale]`.
pub fn polygon<P: TestPoint>(min: usize, max: usize, scale: f64) -> impl Strategy<Value = Vec<P>> {
    prop::collection::vec(prop::array::uniform4(-scale..scale), min..=max)
        .prop_map(|v| v.into_iter().map(P::from4).collect())
}

/// The largest coordinate magnitude of a set of points (the "control-point scale").
pub fn scale_of<P: Vector<Scalar = f64>>(points: &[P]) -> f64 {
    points
        .iter()
        .map(|p| p.max_abs_component())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE)
}

// The seeded generator the unit tests use too (one definition in the library's source).
#[path = "../../src/testing.rs"]
mod testing;
#[allow(unused_imports)] // not every test binary draws random curves
pub use testing::uniform;
