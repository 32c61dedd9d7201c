//! The one error type of the curve kernel.

use thiserror::Error;

/// What can go wrong building or querying a curve.
///
/// Every validating constructor returns `Result<_, Error>`; variants name the offending
/// index so a caller can point at the bad input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A curve needs at least `needed` points or coefficients; `got` were given.
    #[error("needs at least {needed} control points or coefficients, got {got}")]
    TooFewPoints {
        /// How many the curve needs.
        needed: usize,
        /// How many were given.
        got: usize,
    },
    /// Point or coefficient `index` has a NaN or infinite component.
    #[error("point {index} is not finite (NaN or infinite component)")]
    NonFinitePoint {
        /// Index of the offending point in the list given.
        index: usize,
    },
    /// A scalar argument (radius, amplitude, range bound, ...) is NaN or infinite.
    #[error("{name} is not finite")]
    NonFiniteValue {
        /// Name of the argument.
        name: &'static str,
    },
    /// A curve parameter is NaN or infinite.
    #[error("parameter {value} is not finite")]
    NonFiniteParameter {
        /// The parameter value given.
        value: f64,
    },
    /// A parameter range `[start, end]` is empty, reversed or not finite.
    #[error("invalid parameter range [{start}, {end}]")]
    InvalidRange {
        /// Start of the range.
        start: f64,
        /// End of the range.
        end: f64,
    },
    /// A value that must be positive is zero or negative.
    #[error("{name} must be positive, got {value}")]
    NotPositive {
        /// Name of the argument.
        name: &'static str,
        /// The value given.
        value: f64,
    },
}

/// `Result` with this crate's [`Error`](enum@Error).
pub type Result<T, E = Error> = core::result::Result<T, E>;

/// Checks that every point is finite, naming the first one that is not.
pub(crate) fn check_finite<P: crate::Vector>(points: &[P]) -> Result<()> {
    match points.iter().position(|p| !p.is_finite()) {
        Some(index) => Err(Error::NonFinitePoint { index }),
        None => Ok(()),
    }
}
