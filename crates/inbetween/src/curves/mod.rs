//! The curve types, one module each.
//!
//! | type | form |
//! |---|---|
//! | [`Line`] | `P0 (1-t) + P1 t` = `a t + b` |
//! | [`Polynomial`], [`CubicPoly`] | power basis `Σ cₖ uᵏ`, `a u³ + b u² + c u + d` |
//! | [`Bezier`], [`QuadBez`], [`CubicBez`] | Bernstein `Σ Pᵢ Bᵢ,ₙ(u)` |
//! | [`CubicHermite`] | two points, two tangents |
//! | [`Sine`], [`Circle`], [`FnCurve`] | parametric functions |

pub mod bezier;
mod cubic;
mod function;
mod hermite;
mod line;
mod polynomial;
mod quad;

pub use bezier::{Bezier, DeCasteljau};
pub use cubic::CubicBez;
pub use function::{Circle, FnCurve, Sine};
pub use hermite::CubicHermite;
pub use line::Line;
pub use polynomial::{CubicPoly, Polynomial};
pub use quad::QuadBez;
