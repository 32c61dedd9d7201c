//! Turning curves into polylines: the course's four methods, each with its statistics.
//!
//! 1. [`step`]: iterative stepping, `u += step; evaluate Q(u); draw line`;
//! 2. [`forward_differencing`]: the polynomial form stepped by additions only;
//! 3. [`subdivide_depth`] and [`subdivide_flat`]: de Casteljau subdivision to a uniform
//!    depth, or until each control polygon is flat within a tolerance;
//! 4. [`flatten`]: adaptive flattening with a guaranteed maximum deviation.
//!
//! Every method returns a [`Polyline`] whose vertices carry their curve parameters, and
//! [`deviation`] measures how far a curve and any polyline stray from each other, both
//! ways.

mod deviation;
mod flatten;

pub use deviation::{Deviation, deviation, piece_deviation};
pub(crate) use flatten::extreme_factor;
pub use flatten::{
    Flatten, SAMPLED_MAX_DEPTH, flatten, flatten_path, flatten_path_to, flatten_sampled, flatten_to,
};

use crate::batch;
use crate::curve::{Curve, ScalarOf};
use crate::curves::{Bezier, CubicBez};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// A polyline approximating a curve: vertex `i` is the curve's point at `params[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline<P: Vector> {
    /// The vertices.
    pub points: Vec<P>,
    /// The curve parameter of each vertex (increasing).
    pub params: Vec<P::Scalar>,
}

impl<P: Vector> Default for Polyline<P> {
    /// An empty polyline (no vertices).
    fn default() -> Self {
        Polyline {
            points: Vec::new(),
            params: Vec::new(),
        }
    }
}

impl<P: Vector> Polyline<P> {
    /// Number of line segments.
    pub fn segments(&self) -> usize {
        self.points.len().saturating_sub(1)
    }

    /// The polyline's own length.
    pub fn length(&self) -> P::Scalar {
        self.points.windows(2).map(|w| w[0].distance(w[1])).sum()
    }
}

/// Uniform stepping: `segments + 1` points at equal parameter steps over the domain (the
/// course's loop `u += step; evaluate Q(u); draw line`).
///
/// ```
/// use inbetween::{CubicBez, draw};
/// let q = CubicBez::new(0.0f64, 1.0, 2.0, 3.0);
/// assert_eq!(draw::step(&q, 10).segments(), 10);
/// ```
pub fn step<C: Curve>(curve: &C, segments: usize) -> Polyline<C::Point> {
    let n = segments.max(1);
    let (a, b) = curve.domain();
    let params: Vec<ScalarOf<C>> = (0..=n)
        .map(|i| {
            if i == n {
                b
            } else {
                a + (b - a) * ScalarOf::<C>::from_usize(i) / ScalarOf::<C>::from_usize(n)
            }
        })
        .collect();
    let points = params.iter().map(|&t| curve.eval(t)).collect();
    Polyline { points, params }
}

/// Forward differencing of a cubic: `segments + 1` points from three additions per
/// component each (see [`batch::forward_difference`]).
pub fn forward_differencing<P: Vector>(curve: &CubicBez<P>, segments: usize) -> Polyline<P> {
    let n = segments.max(1);
    let mut points = vec![P::ZERO; n + 1];
    batch::forward_difference(&curve.to_poly(), &mut points);
    let params = (0..=n)
        .map(|i| P::Scalar::from_usize(i) / P::Scalar::from_usize(n))
        .collect();
    Polyline { points, params }
}

/// The result of de Casteljau subdivision: the control polygons at the limit (the
/// course draws them) and the polyline through their end points.
#[derive(Clone, Debug, PartialEq)]
pub struct Subdivision<P: Vector> {
    /// The control polygon of every piece, in order.
    pub polygons: Vec<Vec<P>>,
    /// The polyline joining the pieces' end points.
    pub polyline: Polyline<P>,
}

fn subdivide_rec<P: Vector>(
    b: &Bezier<P>,
    t0: P::Scalar,
    t1: P::Scalar,
    stop: &impl Fn(&Bezier<P>, u32) -> bool,
    depth: u32,
    out: &mut Vec<(P::Scalar, Vec<P>)>,
) {
    if stop(b, depth) {
        out.push((t1, b.points().to_vec()));
        return;
    }
    let (l, r) = crate::curve::Split::split(b, P::Scalar::from_f64(0.5));
    let tm = (t0 + t1) * P::Scalar::from_f64(0.5);
    subdivide_rec(&l, t0, tm, stop, depth + 1, out);
    subdivide_rec(&r, tm, t1, stop, depth + 1, out);
}

fn collect<P: Vector>(b: &Bezier<P>, pieces: Vec<(P::Scalar, Vec<P>)>) -> Subdivision<P> {
    let mut points = vec![b.points()[0]];
    let mut params = vec![P::Scalar::ZERO];
    let mut polygons = Vec::with_capacity(pieces.len());
    for (t, poly) in pieces {
        points.push(poly[poly.len() - 1]);
        params.push(t);
        polygons.push(poly);
    }
    Subdivision {
        polygons,
        polyline: Polyline { points, params },
    }
}

/// Segment count and measured maximum deviation of a polyline drawn for a curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stats<S> {
    /// Number of line segments.
    pub segments: usize,
    /// The measured maximum distance between the curve and the polyline, both ways
    /// ([`deviation`]).
    pub max_deviation: S,
}

/// The statistics of `polyline` as a drawing of `curve`.
pub fn stats<C: Curve>(curve: &C, polyline: &Polyline<C::Point>) -> Stats<ScalarOf<C>> {
    Stats {
        segments: polyline.segments(),
        max_deviation: deviation(curve, polyline).distance,
    }
}

/// The asymptotically fewest segments that keep within `tolerance` of a plane or space
/// curve: `∫ √(|κ| / 8τ) ds`, integrated to about 1e-6 relative (the yardstick for
/// flatteners).
pub fn optimal_segments<C: crate::curve::Differentiable>(curve: &C, tolerance: ScalarOf<C>) -> ScalarOf<C> {
    let (a, b) = curve.domain();
    let eight_tol = ScalarOf::<C>::from_f64(8.0) * tolerance;
    let f = |t: ScalarOf<C>| {
        let d1 = curve.derivative(t, 1);
        let d2 = curve.derivative(t, 2);
        let s2 = d1.length_squared();
        let across = if s2 > ScalarOf::<C>::ZERO {
            d2 - d1 * (d1.dot(d2) / s2)
        } else {
            d2
        };
        (across.length() / eight_tol).sqrt()
    };
    let rough = crate::measure::integrate(&f, a, b, ScalarOf::<C>::from_f64(1e-2));
    crate::measure::integrate(
        &f,
        a,
        b,
        ScalarOf::<C>::from_f64(1e-6) * (ScalarOf::<C>::ONE + rough),
    )
}

/// De Casteljau subdivision at `u = 1/2` to a uniform `depth` (`2^depth` pieces).
pub fn subdivide_depth<P: Vector>(curve: &Bezier<P>, depth: u32) -> Subdivision<P> {
    let depth = depth.min(24);
    let mut out = Vec::new();
    subdivide_rec(
        curve,
        P::Scalar::ZERO,
        P::Scalar::ONE,
        &|_, d| d >= depth,
        0,
        &mut out,
    );
    collect(curve, out)
}

/// De Casteljau subdivision until every piece's control polygon is flat: each inner
/// control point within `tolerance` of the chord segment. By the convex hull property
/// the curve is then within `tolerance` of the polyline (a guarantee, bought with more
/// segments than [`flatten`] needs). Stops at depth 20 (a million pieces) whatever the
/// tolerance.
pub fn subdivide_flat<P: Vector>(curve: &Bezier<P>, tolerance: P::Scalar) -> Subdivision<P> {
    let tol = tolerance.abs();
    let flat = |b: &Bezier<P>, depth: u32| {
        if depth >= 20 {
            return true;
        }
        let pts = b.points();
        let (a, z) = (pts[0], pts[pts.len() - 1]);
        pts[1..pts.len() - 1]
            .iter()
            .all(|&p| deviation::distance_to_segment(p, a, z) <= tol)
    };
    let mut out = Vec::new();
    subdivide_rec(curve, P::Scalar::ZERO, P::Scalar::ONE, &flat, 0, &mut out);
    collect(curve, out)
}
