//! How far a curve strays from a polyline, and a polyline from its curve.

use crate::curve::{Curve, ScalarOf};
use crate::curves::CubicBez;
use crate::measure::Aabb;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::Polyline;
pub(crate) use crate::measure::distance_to_segment;

/// The largest distance found between a curve and a polyline, both ways, and where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deviation<S> {
    /// The two-sided (Hausdorff) distance: the larger of the greatest distance from a
    /// point of the curve to the polyline and from a point of the polyline to the curve.
    pub distance: S,
    /// The curve parameter where it occurs: of the curve point farthest from the
    /// polyline, or, where a polyline point is the farther, of the curve point nearest
    /// to it.
    pub t: S,
    /// The largest distance from a point of the curve to the polyline: the one-sided
    /// measure a flattener's tolerance bounds. It equals [`distance`](Self::distance)
    /// unless a point of the polyline lies farther from the curve.
    pub from_curve: S,
}

/// Curve samples per polyline piece.
const SAMPLES: usize = 64;

/// Points measured along a polyline segment before the refinement.
const ALONG: usize = 32;

/// `1/φ`, the golden section's ratio.
const INV_PHI: f64 = 0.618_033_988_749_895;

/// The maximum distance between `curve` and the polyline, both ways (the Hausdorff
/// distance), each by dense sampling and Brent's refinement around the worst
/// sample, each point measured against the whole of the other.
///
/// The curve is the part the polyline's parameters span, `C(t)` for `t` from the first
/// to the last of them. A polyline with a non-finite point or parameter measures NaN.
///
/// * **From the curve:** every polyline piece's parameter range is sampled 64 times.
///   Each curve point is first measured against its own segment and the two neighbours
///   (the polyline follows the curve in order, as every method of this module
///   produces), which bounds its distance from above; the pieces whose bound is the
///   largest are then measured again against every segment (a tree of the segments'
///   bounding boxes), until no other piece's bound exceeds the worst found.
/// * **From the polyline:** a segment whose ends lie within `e` of the curve points at
///   their parameters, `C(t0)` and `C(t1)`, and whose piece of curve lies within `D` of
///   the segment, has every point within `max(e, D)` of the curve. By continuity the
///   nearest points on the segment to the piece's points cover it from the nearest to
///   `C(t0)` to the nearest to `C(t1)`, so each point between lies within `D` of the
///   curve point it is nearest to; the rest of the segment lies between an end and one
///   of those two, where the distance to `C(t0)` (or `C(t1)`), convex along the segment,
///   is at most the larger of `e` and `D`. Only segments where that bound exceeds the
///   worst distance found are measured: 33 points along the segment, each one's
///   distance to the curve (the nearest of the curve's samples, through a tree of their
///   bounding boxes, then refined), refined around the worst. Where the vertices lie on
///   the curve, as every method of this module places them, the bound is the piece's
///   own distance, so nothing more is measured.
///
/// Both searches stop at a part in 10⁹ of the worst distance (and 64 ε of the
/// coordinates), the measure's resolution.
///
/// ```
/// use glam::DVec2;
/// use inbetween::{draw::{self, Polyline}, Line};
///
/// // A polyline that leaves a straight curve by 3 at one vertex: the curve's points
/// // come no farther than 2.57 from it, the vertex is 3 from the curve.
/// let line = Line::new(DVec2::ZERO, DVec2::new(10.0, 0.0));
/// let spike = Polyline {
///     points: vec![DVec2::ZERO, DVec2::new(5.0, 3.0), DVec2::new(10.0, 0.0)],
///     params: vec![0.0, 0.5, 1.0],
/// };
/// let d = draw::deviation(&line, &spike);
/// assert!((d.from_curve - 15.0 / 34f64.sqrt()).abs() < 1e-9);
/// assert!((d.distance - 3.0).abs() < 1e-9);
/// assert!((d.t - 0.5).abs() < 1e-6);
/// ```
pub fn deviation<C: Curve>(curve: &C, polyline: &Polyline<C::Point>) -> Deviation<ScalarOf<C>> {
    // (A polyline whose two arrays differ in length is measured over the shorter.)
    let common = polyline.points.len().min(polyline.params.len());
    let (pts, params) = (&polyline.points[..common], &polyline.params[..common]);
    let zero = ScalarOf::<C>::ZERO;
    if pts.iter().any(|p| !p.is_finite()) || params.iter().any(|t| !t.is_finite()) {
        let nan = ScalarOf::<C>::nan();
        return Deviation {
            distance: nan,
            t: nan,
            from_curve: nan,
        };
    }
    let t_first = params.first().copied().unwrap_or(zero);
    let mut worst = Deviation {
        distance: zero,
        t: t_first,
        from_curve: zero,
    };
    if pts.len() < 2 {
        if let Some(&p) = pts.first() {
            // One point: the curve's farthest point from it (the point's own distance
            // to the curve is no larger).
            let (a, b) = curve.domain();
            for i in 0..=SAMPLES {
                let t = a + (b - a) * ScalarOf::<C>::from_usize(i) / ScalarOf::<C>::from_usize(SAMPLES);
                let d = curve.eval(t).distance(p);
                if d > worst.distance {
                    worst.distance = d;
                    worst.t = t;
                }
            }
            worst.from_curve = worst.distance;
        }
        return worst;
    }
    let n = pts.len() - 1;
    // The distance from `q` to the polyline near piece `i` (its segment and the two
    // neighbours), and to the piece's own segment.
    let near = |i: usize, q: C::Point| {
        let own = distance_to_segment(q, pts[i], pts[i + 1]);
        let (lo, hi) = (i.saturating_sub(1), (i + 1).min(n - 1));
        let near = (lo..=hi)
            .filter(|&j| j != i)
            .map(|j| distance_to_segment(q, pts[j], pts[j + 1]))
            .fold(own, |a, b| a.min(b));
        (near, own)
    };
    // Each piece's largest distance from the polyline near it (an upper bound of its
    // distance from the whole polyline) and where, and the bound `max(e, D)` on its
    // segment's distance from the curve.
    let mut upper = Vec::with_capacity(n);
    let mut bounds = Vec::with_capacity(n);
    for i in 0..n {
        let (t0, t1) = (params[i], params[i + 1]);
        let h = (t1 - t0) / ScalarOf::<C>::from_usize(SAMPLES);
        let (mut best, mut best_k) = (zero, 0);
        let (mut across, mut ends) = (zero, zero);
        for k in 0..=SAMPLES {
            let q = curve.eval(t0 + h * ScalarOf::<C>::from_usize(k));
            let (d, own) = near(i, q);
            // (The first and last samples are the curve at the segment's ends.)
            if k == 0 {
                ends = pts[i].distance(q);
            } else if k == SAMPLES {
                ends = ends.max(pts[i + 1].distance(q));
            }
            if d > best {
                best = d;
                best_k = k;
            }
            across = across.max(own);
        }
        bounds.push(ends.max(across));
        upper.push(refine_max(t0, h, best_k, best, |t| near(i, curve.eval(t)).0));
    }
    // The curve's side against the whole polyline, the largest bounds first.
    let segments = BoxTree::new(pts);
    let order = largest_first(upper.iter().map(|u| u.1));
    let margin = ScalarOf::<C>::from_f64(1.0 + 1e-9);
    for &i in &order {
        // (Pieces of equal bounds, as a circle's equal steps give, differ in their last
        // bits: a part in 10⁹ is the measure's resolution.)
        if !(upper[i].1 > worst.from_curve * margin) {
            break;
        }
        let whole = |t: ScalarOf<C>| {
            let q = curve.eval(t);
            segments.nearest(pts, q, near(i, q).0).0
        };
        let (t, v) = sampled_max(params[i], params[i + 1], whole);
        if v > worst.from_curve {
            worst.from_curve = v;
            worst.t = t;
        }
    }
    worst.distance = worst.from_curve;
    // The polyline's side: the segments whose bound exceeds the worst found.
    let order = largest_first(bounds.iter().copied());
    let mut samples = None;
    for &i in &order {
        // (The bound is sampled too; a part in 10⁹, and 64 ε of the segment's size,
        // keep rounding from sending the worst segment of a polyline on the curve to the
        // measurement below.)
        let size = pts[i].max_abs_component().max(pts[i + 1].max_abs_component());
        let slack = ScalarOf::<C>::epsilon() * ScalarOf::<C>::from_f64(64.0) * size;
        if !(bounds[i] > worst.distance * margin + slack) {
            break;
        }
        let samples = samples.get_or_insert_with(|| CurveSamples::new(curve, params));
        let (v, t) = samples.farthest_along(curve, pts[i], pts[i + 1]);
        if v > worst.distance {
            worst.distance = v;
            worst.t = t;
        }
    }
    worst
}

/// The indices of `values`, largest first (NaN last, so that the order is total).
fn largest_first<S: Scalar>(values: impl Iterator<Item = S>) -> Vec<usize> {
    let mut keyed: Vec<(S, usize)> = values
        .enumerate()
        .map(|(i, v)| (if v.is_nan() { S::neg_infinity() } else { v }, i))
        .collect();
    keyed.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(core::cmp::Ordering::Equal));
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// The refined maximum of `f` near its best sample `best` at `t0 + h·best_k`: where and
/// what (the sample itself where the refinement finds less).
fn refine_max<S: Scalar>(t0: S, h: S, best_k: usize, best: S, f: impl Fn(S) -> S) -> (S, S) {
    let (t, v) = brent_max(
        t0 + h * S::from_usize(best_k.saturating_sub(1)),
        t0 + h * S::from_usize((best_k + 1).min(SAMPLES)),
        f,
    );
    if v > best {
        (t, v)
    } else {
        (t0 + h * S::from_usize(best_k), best)
    }
}

/// The maximum of `f` over `[t0, t1]`: 65 samples, refined around the best.
fn sampled_max<S: Scalar>(t0: S, t1: S, f: impl Fn(S) -> S) -> (S, S) {
    let h = (t1 - t0) / S::from_usize(SAMPLES);
    let (mut best, mut best_k) = (S::ZERO, 0);
    for k in 0..=SAMPLES {
        let d = f(t0 + h * S::from_usize(k));
        if d > best {
            best = d;
            best_k = k;
        }
    }
    refine_max(t0, h, best_k, best, f)
}

/// The curve sampled as finely as the deviation samples each piece, over the span of
/// the polyline's parameters, with a tree of the samples' bounding boxes.
struct CurveSamples<P: Vector> {
    t: Vec<P::Scalar>,
    points: Vec<P>,
    tree: BoxTree<P>,
}

impl<P: Vector> CurveSamples<P> {
    fn new<C: Curve<Point = P>>(curve: &C, params: &[P::Scalar]) -> Self {
        let mut t = Vec::with_capacity(SAMPLES * (params.len() - 1) + 1);
        for w in params.windows(2) {
            let h = (w[1] - w[0]) / P::Scalar::from_usize(SAMPLES);
            t.extend((0..SAMPLES).map(|k| w[0] + h * P::Scalar::from_usize(k)));
        }
        t.extend(params.last().copied());
        let points: Vec<P> = t.iter().map(|&t| curve.eval(t)).collect();
        let tree = BoxTree::new(&points);
        CurveSamples { t, points, tree }
    }

    /// The distance from `q` to the curve and the parameter of the nearest point: the
    /// samples' polyline nearest to `q`, then the curve refined between the samples
    /// around it.
    fn nearest<C: Curve<Point = P>>(&self, curve: &C, q: P) -> (P::Scalar, P::Scalar) {
        let (_, j) = self.tree.nearest(&self.points, q, P::Scalar::infinity());
        let last = self.t.len() - 1;
        let (lo, hi) = (j.saturating_sub(1), (j + 2).min(last));
        let (t, d) = brent_max(self.t[lo], self.t[hi], |t| -curve.eval(t).distance(q));
        // The nearest of the refinement and the samples it lies between (each a point of
        // the curve).
        let mut best = (-d, t);
        for k in lo..=hi {
            let d = self.points[k].distance(q);
            if d < best.0 {
                best = (d, self.t[k]);
            }
        }
        best
    }

    /// The largest distance from a point of the segment `ab` to the curve, and the
    /// parameter of the curve point nearest to that point.
    fn farthest_along<C: Curve<Point = P>>(&self, curve: &C, a: P, b: P) -> (P::Scalar, P::Scalar) {
        let point = |s: P::Scalar| a + (b - a) * s;
        let h = P::Scalar::ONE / P::Scalar::from_usize(ALONG);
        let (mut best, mut best_j, mut best_t) = (P::Scalar::ZERO, 0, P::Scalar::ZERO);
        for j in 0..=ALONG {
            let (d, t) = self.nearest(curve, point(h * P::Scalar::from_usize(j)));
            if d > best {
                (best, best_j, best_t) = (d, j, t);
            }
        }
        let (s, _) = brent_max(
            h * P::Scalar::from_usize(best_j.saturating_sub(1)),
            h * P::Scalar::from_usize((best_j + 1).min(ALONG)),
            |s| self.nearest(curve, point(s)).0,
        );
        let (d, t) = self.nearest(curve, point(s));
        if d > best { (d, t) } else { (best, best_t) }
    }
}

/// Segments of a polyline per leaf of a [`BoxTree`].
const LEAF: usize = 8;

/// A bounding-box tree over the segments of a polyline (its points passed to each
/// query), each node a run of consecutive segments (a polyline that follows a curve
/// keeps such runs compact), for the nearest segment to a point.
struct BoxTree<P: Vector> {
    /// The root is the last node.
    nodes: Vec<BoxNode<P>>,
}

/// A node: its box, its segments `first..last`, and its children (none for a leaf).
struct BoxNode<P> {
    bounds: Aabb<P>,
    first: usize,
    last: usize,
    children: Option<(usize, usize)>,
}

impl<P: Vector> BoxTree<P> {
    /// The tree of the segments between `points` (at least two).
    fn new(points: &[P]) -> Self {
        let mut tree = BoxTree {
            nodes: Vec::with_capacity(2 * points.len().div_ceil(LEAF)),
        };
        tree.build(points, 0, points.len() - 1);
        tree
    }

    fn build(&mut self, points: &[P], first: usize, last: usize) -> usize {
        let (bounds, children) = if last - first <= LEAF {
            let bounds = Aabb::from_points(&points[first..=last]).expect("a segment has two points");
            (bounds, None)
        } else {
            let mid = first + (last - first) / 2;
            let (l, r) = (self.build(points, first, mid), self.build(points, mid, last));
            (self.nodes[l].bounds.union(self.nodes[r].bounds), Some((l, r)))
        };
        self.nodes.push(BoxNode {
            bounds,
            first,
            last,
            children,
        });
        self.nodes.len() - 1
    }

    /// The distance from `q` to the nearest segment between `points` (those the tree was
    /// built on), and that segment, where nearer than `bound` (otherwise `bound` and
    /// segment 0).
    fn nearest(&self, points: &[P], q: P, bound: P::Scalar) -> (P::Scalar, usize) {
        let mut best = (bound, 0);
        // (Depth first, both children pushed when a node is popped: the stack holds at
        // most one node per level beside the path, and a tree over `usize` segments has
        // fewer than 64 levels.)
        let mut stack = [0usize; 128];
        stack[0] = self.nodes.len() - 1;
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top]];
            if !(node.bounds.distance(q) < best.0) {
                continue;
            }
            match node.children {
                None => {
                    for j in node.first..node.last {
                        let d = distance_to_segment(q, points[j], points[j + 1]);
                        if d < best.0 {
                            best = (d, j);
                        }
                    }
                }
                Some((l, r)) => {
                    // The nearer child on top, searched first.
                    let (dl, dr) = (self.nodes[l].bounds.distance(q), self.nodes[r].bounds.distance(q));
                    let (near, far) = if dl <= dr { (l, r) } else { (r, l) };
                    stack[top] = far;
                    stack[top + 1] = near;
                    top += 2;
                }
            }
        }
        best
    }
}

/// The largest value of `f` on `[a, b]`, where and what: Brent's method (parabolic
/// steps through the three best points, golden-section steps where those would leave
/// the bracket or shrink it too slowly), to a part in 10⁹ of the bracket. A smooth
/// maximum takes about a dozen values of `f`, a kink (where the nearest segment
/// changes) the golden section's 40.
fn brent_max<S: Scalar>(a: S, b: S, f: impl Fn(S) -> S) -> (S, S) {
    let (x, v) = brent_min(a, b, |x| -f(x));
    (x, -v)
}

/// Brent's minimisation of `f` on `[a, b]` (R. P. Brent, *Algorithms for Minimization
/// without Derivatives*, 1973, ch. 5), to `10⁻⁹ (b - a)`: where and what.
fn brent_min<S: Scalar>(mut a: S, mut b: S, f: impl Fn(S) -> S) -> (S, S) {
    let c = S::ONE - S::from_f64(INV_PHI);
    let half = S::from_f64(0.5);
    let tol = S::from_f64(1e-9) * (b - a) + S::min_positive_value();
    let (mut x, mut w, mut v) = (a + c * (b - a), a + c * (b - a), a + c * (b - a));
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (S::ZERO, S::ZERO);
    for _ in 0..100 {
        let m = half * (a + b);
        let tol2 = S::from_f64(2.0) * tol;
        if (x - m).abs() <= tol2 - half * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol {
            // The parabola through (x, fx), (w, fw), (v, fv).
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = S::from_f64(2.0) * (q - r);
            if q > S::ZERO {
                p = -p;
            } else {
                q = -q;
            }
            if p.abs() < (half * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = if x < m { tol } else { -tol };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = c * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else if d > S::ZERO {
            x + tol
        } else {
            x - tol
        };
        let fu = f(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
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
            return sampled_max(zero, one, g).1;
        }
    }
    // General case: distance to the segment, maximised by dense sampling with refinement
    // (rare: the chord is degenerate or the piece doubles back past its end points).
    sampled_max(zero, P::Scalar::ONE, |u| distance_to_segment(s.eval(u), a, b)).1
}
