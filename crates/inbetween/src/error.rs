//! The one error type of the curve kernel.

use thiserror::Error;

#[allow(unused_imports)]
use crate::vector::Float;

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
    /// Knot or key times must increase strictly; `index` is the first that does not.
    #[error("knot {index} ({value}) is not greater than the one before it; knots must increase strictly")]
    UnsortedKnots {
        /// Index of the offending knot or key.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// Knot vectors must not decrease; `index` is the first knot smaller than its
    /// predecessor.
    #[error("knot {index} ({value}) is smaller than the one before it; a knot vector must not decrease")]
    DecreasingKnots {
        /// Index of the offending knot.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A knot, key time or weight is NaN or infinite.
    #[error("{name} {index} is not finite")]
    NonFiniteAt {
        /// What kind of value (`knot`, `time`, `weight`).
        name: &'static str,
        /// Its index.
        index: usize,
    },
    /// A list has the wrong length for the others it goes with.
    #[error("{name}: expected {expected} values, got {got}")]
    WrongCount {
        /// What is being counted (`knots`, `weights`, `times`).
        name: &'static str,
        /// How many are needed.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A knot appears more often than the degree allows.
    #[error("knot {index} ({value}) has multiplicity {multiplicity}, more than degree + 1 = {max}")]
    KnotMultiplicity {
        /// Index of its first occurrence.
        index: usize,
        /// The knot value.
        value: f64,
        /// How often it appears.
        multiplicity: usize,
        /// The most allowed.
        max: usize,
    },
    /// Consecutive points coincide where the method divides by their distance.
    #[error("points {index} and {} coincide; {method} parameterisation needs distinct consecutive points", index + 1)]
    CoincidentPoints {
        /// Index of the first of the two points.
        index: usize,
        /// The method that needs them distinct.
        method: &'static str,
    },
    /// A NURBS weight is zero or negative.
    #[error("weight {index} must be positive, got {value}")]
    NonPositiveWeight {
        /// Index of the weight.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A NURBS weight so much smaller than the largest that their ratio leaves the
    /// floating-point range (the curve is computed with the weights scaled so that the
    /// largest is near 1, and this one would vanish).
    #[error(
        "weight {index} ({value:?}) is too small next to the largest weight ({largest:?}): their ratio must stay within the floating-point range"
    )]
    WeightRatio {
        /// Index of the weight.
        index: usize,
        /// Its value.
        value: f64,
        /// The largest weight.
        largest: f64,
    },
    /// Periodic data must end where it starts.
    #[error("periodic data must end with the value it starts with (first and last values differ)")]
    PeriodicMismatch,
    /// An index into a spline's joints or segments is out of range.
    #[error("{name} {index} is out of range (there are {len})")]
    OutOfRange {
        /// What is indexed (`joint`, `segment`).
        name: &'static str,
        /// The index given.
        index: usize,
        /// How many there are.
        len: usize,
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

/// Checks that `knots` are finite and strictly increasing.
pub(crate) fn check_increasing<S: crate::Scalar>(knots: &[S], name: &'static str) -> Result<()> {
    for (index, &k) in knots.iter().enumerate() {
        if !k.is_finite() {
            return Err(Error::NonFiniteAt { name, index });
        }
        if index > 0 && !(k > knots[index - 1]) {
            return Err(Error::UnsortedKnots {
                index,
                value: k.to_f64(),
            });
        }
    }
    Ok(())
}

/// Checks that every point is finite, naming the first one that is not.
pub(crate) fn check_finite<P: crate::Vector>(points: &[P]) -> Result<()> {
    match points.iter().position(|p| !p.is_finite()) {
        Some(index) => Err(Error::NonFinitePoint { index }),
        None => Ok(()),
    }
}
