//! How far a curve strays from a polyline.

use crate::curve::{Curve, ScalarOf};
use crate::curves::CubicBez;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::Polyline;
pub(crate) use crate::measure::distance_to_segment;

/// The largest distance found and where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deviation<S> {
    /// The maximum distance from the curve to the polyline.
    pub distance: S,
    /// The curve parameter where it occurs.
    pub t: S,
}

/// The maximum distance from points of `curve` to the polyline: dense sampling of every
/// polyline piece's parameter range (64 samples each), then golden-section refinement
/// around the worst samples. Each curve point is measured against its own piece and the
/// two neighbours (the polyline follows the curve in order, as every method of this
/// module produces).
pub fn deviation<C: Curve>(curve: &C, polyline: &Polyline<C::Point>) -> Deviation<ScalarOf<C>> {
    let pts = &polyline.points;
    let params = &polyline.params;
    let zero = ScalarOf::<C>::ZERO;
    let mut worst = Deviation {
        distance: zero,
        t: params.first().copied().unwrap_or(zero),
    };
    if pts.len() < 2 {
        if let Some(&p) = pts.first() {
            let (a, b) = curve.domain();
            for i in 0..=64 {
                let t = a + (b - a) * ScalarOf::<C>::from_usize(i) / ScalarOf::<C>::from_f64(64.0);
                let d = curve.eval(t).distance(p);
                if d > worst.distance {
                    worst = Deviation { distance: d, t };
                }
            }
        }
        return worst;
    }
    let dist = |i: usize, t: ScalarOf<C>| {
        let q = curve.eval(t);
        let lo = i.saturating_sub(1);
        let hi = (i + 1).min(pts.len() - 2);
        (lo..=hi)
            .map(|j| distance_to_segment(q, pts[j], pts[j + 1]))
            .fold(ScalarOf::<C>::infinity(), |a, b| a.min(b))
    };
    let samples = 64;
    for i in 0..pts.len() - 1 {
        let (t0, t1) = (params[i], params[i + 1]);
        let h = (t1 - t0) / ScalarOf::<C>::from_usize(samples);
        let mut best_k = 0;
        let mut best = zero;
        for k in 0..=samples {
            let d = dist(i, t0 + h * ScalarOf::<C>::from_usize(k));
            if d > best {
                best = d;
                best_k = k;
            }
        }
        // Golden-section search for the maximum around the best sample.
        let (mut a, mut b) = (
            t0 + h * ScalarOf::<C>::from_usize(best_k.saturating_sub(1)),
            t0 + h * ScalarOf::<C>::from_usize((best_k + 1).min(samples)),
        );
        let g = ScalarOf::<C>::from_f64(0.618_033_988_749_895);
        let (mut c, mut d) = (b - (b - a) * g, a + (b - a) * g);
        let (mut fc, mut fd) = (dist(i, c), dist(i, d));
        for _ in 0..40 {
            if fc > fd {
                b = d;
                d = c;
                fd = fc;
                c = b - (b - a) * g;
                fc = dist(i, c);
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + (b - a) * g;
                fd = dist(i, d);
            }
        }
        for (t, v) in [
            (c, fc),
            (d, fd),
            (t0 + h * ScalarOf::<C>::from_usize(best_k), best),
        ] {
            if v > worst.distance {
                worst = Deviation { distance: v, t };
            }
        }
    }
    worst
}

/// The exact maximum distance between the cubic's piece over `[t0, t1]` and the chord
/// joining its end points.
///
/// With the piece's control points `A, P1, P2, B`, the projection onto the chord has
/// Bernstein coefficients `0, a1, a2, 1`; when `a1, a2 ∈ [0, 1]` it stays within the
/// chord and the distance is that to the line, `|3u(1-u)((1-u)D1 + u D2)|` with `D1, D2`
/// the perpendicular parts of `P1 - A`, `P2 - A`. In the plane (and whenever `D1 ∥ D2`)
/// its maximum comes from a quadratic in closed form; otherwise the maximum of the
/// degree-6 squared distance is found from the real roots of its derivative. Pieces whose
/// projection leaves the chord (near cusps) use the roots of the distance to the whole
/// segment, branch by branch.
pub fn piece_deviation<P: Vector>(curve: &CubicBez<P>, t0: P::Scalar, t1: P::Scalar) -> P::Scalar {
    chord_deviation(&crate::curve::Split::subsegment(curve, t0, t1))
}

/// The exact maximum distance between a cubic and its chord `p0 p3` (see
/// [`piece_deviation`]).
pub(crate) fn chord_deviation<P: Vector>(s: &CubicBez<P>) -> P::Scalar {
    let (a, b) = (s.p0, s.p3);
    let e = b - a;
    let l2 = e.length_squared();
    let zero = P::Scalar::ZERO;
    let one = P::Scalar::ONE;
    let three = P::Scalar::from_f64(3.0);
    if l2 > zero {
        let (v1, v2) = (s.p1 - a, s.p2 - a);
        let (a1, a2) = (v1.dot(e) / l2, v2.dot(e) / l2);
        if a1 >= zero && a1 <= one && a2 >= zero && a2 <= one {
            // Signed distances of P1, P2 from the chord line, along one perpendicular
            // direction: directly by the 2-D cross product in the plane; in space when
            // the two offsets are parallel (otherwise the non-planar case below).
            let planar = if P::DIM == 2 {
                let inv = one / l2.sqrt();
                let cross = |v: P| (e.component(0) * v.component(1) - e.component(1) * v.component(0)) * inv;
                Some((cross(v1), cross(v2)))
            } else {
                let (d1v, d2v) = (v1 - e * a1, v2 - e * a2);
                let n1 = d1v.length_squared().sqrt();
                let n2 = d2v.length_squared().sqrt();
                let dot = d1v.dot(d2v);
                let parallel =
                    (n1 * n2 - dot.abs()) <= P::Scalar::epsilon() * P::Scalar::from_f64(64.0) * (n1 * n2);
                if P::DIM < 2 || parallel || n1 == zero || n2 == zero {
                    Some(if n1 >= n2 {
                        (n1, if n1 > zero { dot / n1 } else { zero })
                    } else {
                        (if n2 > zero { dot / n2 } else { zero }, n2)
                    })
                } else {
                    None
                }
            };
            if let Some((d1, d2)) = planar {
                // f(u) = 3[d1 u + (d2 - 2 d1) u² + (d1 - d2) u³]
                let f = |u: P::Scalar| three * u * (one - u) * (d1 + (d2 - d1) * u);
                // f'(u)/3 = d1 + 2(d2 - 2d1) u + 3(d1 - d2) u², solved in closed form.
                // Equal offsets (the common case for a well-placed piece) peak at 3/4 d
                // at u = 1/2.
                if d1 == d2 {
                    return (three / P::Scalar::from_f64(4.0) * d1).abs();
                }
                let (qa, qb, qc) = (
                    three * (d1 - d2),
                    P::Scalar::from_f64(2.0) * (d2 - P::Scalar::from_f64(2.0) * d1),
                    d1,
                );
                let mut best = zero;
                let mut consider = |u: P::Scalar| {
                    if u > zero && u < one {
                        best = best.max(f(u).abs());
                    }
                };
                if qa.abs() <= P::Scalar::epsilon() * (qb.abs() + qc.abs()) {
                    if qb != zero {
                        consider(-qc / qb);
                    }
                } else {
                    let disc = qb * qb - P::Scalar::from_f64(4.0) * qa * qc;
                    if disc >= zero {
                        // The stable pair of roots: q = -(b + sign(b)√disc)/2, u = q/a, c/q.
                        let q = -(qb + disc.sqrt().copysign(qb)) * P::Scalar::from_f64(0.5);
                        consider(q / qa);
                        if q != zero {
                            consider(qc / q);
                        }
                    }
                }
                return best;
            }
            // 3-D, not coplanar: maximise 3u(1-u)|(1-u)D1 + uD2| numerically.
            let (d1v, d2v) = (v1 - e * a1, v2 - e * a2);
            let (p, q, r) = (d1v.length_squared(), d1v.dot(d2v), d2v.length_squared());
            let g = |u: P::Scalar| {
                let w = one - u;
                (three * u * w)
                    * ((w * w * p + P::Scalar::from_f64(2.0) * u * w * q + u * u * r).max(zero)).sqrt()
            };
            return sample_and_refine(g);
        }
    }
    // General case: distance to the segment, maximised by dense sampling with refinement
    // (rare: the chord is degenerate or the piece doubles back past its end points).
    sample_and_refine(|u| distance_to_segment(s.eval(u), a, b))
}

/// Maximum of a continuous function on `[0, 1]`: 64 samples, then golden-section search
/// around the best.
fn sample_and_refine<S: Scalar>(f: impl Fn(S) -> S) -> S {
    let n = 64;
    let h = S::ONE / S::from_usize(n);
    let (mut best, mut at) = (S::ZERO, 0);
    for k in 0..=n {
        let v = f(h * S::from_usize(k));
        if v > best {
            best = v;
            at = k;
        }
    }
    let (mut a, mut b) = (
        h * S::from_usize(at.saturating_sub(1)),
        h * S::from_usize((at + 1).min(n)),
    );
    let g = S::from_f64(0.618_033_988_749_895);
    for _ in 0..40 {
        let (c, d) = (b - (b - a) * g, a + (b - a) * g);
        if f(c) > f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    best.max(f((a + b) * S::from_f64(0.5)))
}
