//! Catmull-Rom, cardinal and Kochanek-Bartels splines through a list of points.
//!
//! Every family builds a [`BezierSpline`]: each segment is converted exactly to a cubic
//! Bezier from its end tangents (`B1 = P1 + m1 h/3`, `B2 = P2 - m2 h/3` for a segment of
//! parameter length `h`), so all of them evaluate, split and draw like any Bezier path.

use crate::curves::CubicBez;
use crate::error::{Error, Result, check_finite};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::{BezierSpline, Spline};

/// How the knots of a Catmull-Rom spline are spaced: `tᵢ₊₁ = tᵢ + |Pᵢ₊₁ - Pᵢ|^α`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Parameterization<S> {
    /// `α = 0`: equal steps. Can overshoot, form cusps and self-intersect on uneven spacing.
    Uniform,
    /// `α = 0.5`: no cusps or self-intersections within a segment (Yuksel et al. 2011).
    Centripetal,
    /// `α = 1`: steps proportional to the chord lengths.
    Chordal,
    /// Any `α ≥ 0`.
    Alpha(S),
}

impl<S: Scalar> Parameterization<S> {
    /// The exponent `α`.
    pub fn alpha(self) -> S {
        match self {
            Parameterization::Uniform => S::ZERO,
            Parameterization::Centripetal => S::from_f64(0.5),
            Parameterization::Chordal => S::ONE,
            Parameterization::Alpha(a) => a,
        }
    }
}

/// What happens at the first and last points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EndCondition {
    /// The curve starts at the first point and ends at the last, using phantom points
    /// reflected through the ends (`P₋₁ = 2P₀ - P₁`).
    Clamped,
    /// A closed loop: the last point joins back to the first.
    Closed,
}

/// Tension, continuity and bias of one Kochanek-Bartels key (all 0 is Catmull-Rom).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tcb<S> {
    /// Tension: 1 makes the tangents vanish (tight), -1 doubles them (loose).
    pub tension: S,
    /// Continuity: non-zero breaks C1 (corners when ±1).
    pub continuity: S,
    /// Bias: positive weights the incoming chord, negative the outgoing one.
    pub bias: S,
}

/// The points with phantoms (clamped) or wrap-around (closed): `ext[k + 1] = P_k`.
fn extended<P: Vector>(points: &[P], ends: EndCondition) -> Result<Vec<P>> {
    let needed = if ends == EndCondition::Closed { 3 } else { 2 };
    if points.len() < needed {
        return Err(Error::TooFewPoints {
            needed,
            got: points.len(),
        });
    }
    check_finite(points)?;
    let n = points.len();
    let two = P::Scalar::from_f64(2.0);
    let mut ext = Vec::with_capacity(n + 3);
    match ends {
        EndCondition::Clamped => {
            ext.push(points[0] * two - points[1]);
            ext.extend_from_slice(points);
            ext.push(points[n - 1] * two - points[n - 2]);
        }
        EndCondition::Closed => {
            ext.push(points[n - 1]);
            ext.extend_from_slice(points);
            ext.push(points[0]);
            ext.push(points[1]);
        }
    }
    Ok(ext)
}

/// Builds the Bezier spline from points, knots and tangents (w.r.t. the knots) at both
/// ends of each segment.
fn assemble<P: Vector>(
    ext: &[P],
    knots: &[P::Scalar],
    out_tangent: &[P],
    in_tangent: &[P],
) -> Result<BezierSpline<P>> {
    let segments = (0..knots.len() - 1)
        .map(|i| {
            let h = (knots[i + 1] - knots[i]) / P::Scalar::from_f64(3.0);
            let (a, b) = (ext[i + 1], ext[i + 2]);
            CubicBez::new(a, a + out_tangent[i] * h, b - in_tangent[i] * h, b)
        })
        .collect();
    Spline::with_knots(segments, knots.to_vec())
}

/// A Catmull-Rom spline through `points` with the given knot spacing (Barry-Goldman's
/// formulation).
///
/// The tangent at `Pᵢ` is the derivative of Barry and Goldman's pyramid of linear
/// interpolations,
/// `mᵢ = (Pᵢ-Pᵢ₋₁)/(tᵢ-tᵢ₋₁) - (Pᵢ₊₁-Pᵢ₋₁)/(tᵢ₊₁-tᵢ₋₁) + (Pᵢ₊₁-Pᵢ)/(tᵢ₊₁-tᵢ)`,
/// which for uniform knots is the familiar `(Pᵢ₊₁ - Pᵢ₋₁)/2`. The global parameter runs
/// over the knots of the input points (`t₀ = 0`).
///
/// # Interpolation
/// Passes through every point.
/// # Tangency
/// As above; clamped ends use phantom points reflected through the end points.
/// # Continuity
/// C1 with respect to the knot parameter.
/// # Usage
/// ```
/// use inbetween::{Curve, spline::{catmull_rom, EndCondition, Parameterization}};
/// use glam::DVec2;
/// let pts = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0)];
/// let s = catmull_rom(&pts, Parameterization::Centripetal, EndCondition::Clamped).unwrap();
/// assert_eq!(s.len(), 3);
/// assert!((s.eval(s.knots()[1]) - pts[1]).length() < 1e-12);
/// ```
///
/// # Errors
/// `TooFewPoints` (2 needed, 3 for closed), `NonFinitePoint`, and `CoincidentPoints`
/// for repeated consecutive points when `α > 0`.
pub fn catmull_rom<P: Vector>(
    points: &[P],
    param: Parameterization<P::Scalar>,
    ends: EndCondition,
) -> Result<BezierSpline<P>> {
    let alpha = param.alpha();
    if !(alpha >= P::Scalar::ZERO) || !alpha.is_finite() {
        return Err(Error::NotPositive {
            name: "alpha",
            value: alpha.to_f64(),
        });
    }
    let ext = extended(points, ends)?;
    // Knots over the extended list; ext[1] (= P₀) sits at t = 0.
    let mut t = vec![P::Scalar::ZERO; ext.len()];
    for k in 1..ext.len() {
        let d = ext[k].distance(ext[k - 1]);
        let step = if alpha == P::Scalar::ZERO {
            P::Scalar::ONE
        } else {
            d.powf(alpha)
        };
        if !(step > P::Scalar::ZERO) {
            // ext[k] is P_(k-1); a zero phantom step means P0 = P1 (or the last two).
            let n = points.len();
            let index = match ends {
                EndCondition::Clamped => k.saturating_sub(2).min(n - 2),
                EndCondition::Closed => (k + n - 2) % n,
            };
            let method = match param {
                Parameterization::Centripetal => "centripetal",
                Parameterization::Chordal => "chordal",
                _ => "non-uniform",
            };
            return Err(Error::CoincidentPoints { index, method });
        }
        t[k] = t[k - 1] + step;
    }
    let shift = t[1];
    for v in &mut t {
        *v -= shift;
    }
    let tangent = |i: usize| {
        // Derivative of the Barry-Goldman pyramid at ext[i].
        let (p0, p1, p2) = (ext[i - 1], ext[i], ext[i + 1]);
        let (t0, t1, t2) = (t[i - 1], t[i], t[i + 1]);
        (p1 - p0) / (t1 - t0) - (p2 - p0) / (t2 - t0) + (p2 - p1) / (t2 - t1)
    };
    let segments = ext.len() - 3;
    let tangents: Vec<P> = (1..=segments + 1).map(tangent).collect();
    let knots = &t[1..=segments + 1];
    assemble(&ext, knots, &tangents[..segments], &tangents[1..])
}

/// Evaluates one Catmull-Rom segment directly by Barry and Goldman's pyramid of linear
/// interpolations over the knots `t0 < t1 < t2 < t3`, at `t ∈ [t1, t2]`. The reference
/// for [`catmull_rom`]'s Bezier conversion.
pub fn barry_goldman<P: Vector>(p: [P; 4], k: [P::Scalar; 4], t: P::Scalar) -> P {
    let lerp =
        |a: P, b: P, ta: P::Scalar, tb: P::Scalar| a * ((tb - t) / (tb - ta)) + b * ((t - ta) / (tb - ta));
    let a1 = lerp(p[0], p[1], k[0], k[1]);
    let a2 = lerp(p[1], p[2], k[1], k[2]);
    let a3 = lerp(p[2], p[3], k[2], k[3]);
    let b1 = lerp(a1, a2, k[0], k[2]);
    let b2 = lerp(a2, a3, k[1], k[3]);
    lerp(b1, b2, k[1], k[2])
}

/// A cardinal spline: uniform Catmull-Rom with tangents `(1 - s)(Pᵢ₊₁ - Pᵢ₋₁)/2` for
/// tension `s` (`s = 0` is Catmull-Rom, `s = 1` gives zero tangents). Knots `0, 1, …`.
///
/// # Errors
/// As [`catmull_rom`], and `NonFiniteValue` for the tension.
pub fn cardinal<P: Vector>(points: &[P], tension: P::Scalar, ends: EndCondition) -> Result<BezierSpline<P>> {
    if !tension.is_finite() {
        return Err(Error::NonFiniteValue { name: "tension" });
    }
    let tcb = Tcb {
        tension,
        continuity: P::Scalar::ZERO,
        bias: P::Scalar::ZERO,
    };
    kochanek_bartels(points, &[tcb], ends)
}

/// A Kochanek-Bartels (TCB) spline, knots `0, 1, …`. `keys` holds one [`Tcb`] for all
/// points or one per point. With `T, C, B` of key `i`, the tangent leaving `Pᵢ` is
/// `(1-T)(1+B)(1+C)/2 (Pᵢ - Pᵢ₋₁) + (1-T)(1-B)(1-C)/2 (Pᵢ₊₁ - Pᵢ)` and the tangent
/// arriving at `Pᵢ` is `(1-T)(1+B)(1-C)/2 (Pᵢ - Pᵢ₋₁) + (1-T)(1-B)(1+C)/2 (Pᵢ₊₁ - Pᵢ)`.
///
/// # Errors
/// `TooFewPoints`, `NonFinitePoint`, `WrongCount` when `keys` is neither 1 nor one per
/// point, `NonFiniteValue` for a non-finite parameter.
pub fn kochanek_bartels<P: Vector>(
    points: &[P],
    keys: &[Tcb<P::Scalar>],
    ends: EndCondition,
) -> Result<BezierSpline<P>> {
    if keys.len() != 1 && keys.len() != points.len() {
        return Err(Error::WrongCount {
            name: "tcb keys",
            expected: points.len(),
            got: keys.len(),
        });
    }
    if keys
        .iter()
        .any(|k| !(k.tension.is_finite() && k.continuity.is_finite() && k.bias.is_finite()))
    {
        return Err(Error::NonFiniteValue {
            name: "tension/continuity/bias",
        });
    }
    let ext = extended(points, ends)?;
    let n = points.len();
    let key = |i: usize| keys[if keys.len() == 1 { 0 } else { (i + n - 1) % n }];
    let half = P::Scalar::from_f64(0.5);
    let one = P::Scalar::ONE;
    let tangents = |i: usize| {
        let Tcb {
            tension: t,
            continuity: c,
            bias: b,
        } = key(i);
        let (back, fwd) = (ext[i] - ext[i - 1], ext[i + 1] - ext[i]);
        let out = back * ((one - t) * (one + b) * (one + c) * half)
            + fwd * ((one - t) * (one - b) * (one - c) * half);
        let inc = back * ((one - t) * (one + b) * (one - c) * half)
            + fwd * ((one - t) * (one - b) * (one + c) * half);
        (out, inc)
    };
    let segments = ext.len() - 3;
    let outs: Vec<P> = (1..=segments).map(|i| tangents(i).0).collect();
    let ins: Vec<P> = (2..=segments + 1).map(|i| tangents(i).1).collect();
    let knots: Vec<P::Scalar> = (0..=segments).map(P::Scalar::from_usize).collect();
    assemble(&ext, &knots, &outs, &ins)
}
