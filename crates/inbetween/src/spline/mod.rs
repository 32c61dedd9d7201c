//! Splines: piecewise curves, their continuity, constrained editing, and the spline
//! families (Catmull-Rom, cardinal, Kochanek-Bartels, B-splines, NURBS).

mod bspline;
mod catmull_rom;
mod edit;
mod interpolate;
mod nurbs;
mod piecewise;

pub use bspline::BSpline;
pub use catmull_rom::{
    EndCondition, Parameterization, Tcb, barry_goldman, cardinal, catmull_rom, kochanek_bartels,
};
pub use edit::{BezierSpline, HandleMode, Side};
pub use interpolate::{
    CubicEnd, Interpolant, akima, catmull_rom_keys, cubic_spline, interpolate_points, parameterize, pchip,
};
pub use nurbs::{Homogeneous, Nurbs};
pub use piecewise::{JointContinuity, Spline, SplineCursor};
