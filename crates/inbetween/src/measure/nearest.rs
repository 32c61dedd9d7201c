//! The nearest point on a curve, found globally.

use crate::basis::power;
use crate::curve::{Curve, Differentiable, ScalarOf};
use crate::curves::{Bezier, Circle, CubicBez, CubicHermite, CubicPoly, Line, Polynomial, QuadBez};
use crate::measure::Aabb;
use crate::measure::roots::roots_in;
use crate::spline::{BSpline, Nurbs, Spline};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector, Vector2};

/// The point of a curve nearest to a query point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearestPoint<P: Vector> {
    /// Its parameter.
    pub t: P::Scalar,
    /// The point on the curve.
    pub point: P,
    /// Its distance to the query point.
    pub distance: P::Scalar,
}

/// Curves that find their nearest point to a query point globally (no local-minimum
/// traps).
pub trait Nearest: Curve {
    /// The point of the curve (over its domain) nearest to `p`.
    fn nearest(&self, p: Self::Point) -> NearestPoint<Self::Point>;
}

/// The exact global nearest point of the polynomial curve `Σ cₖ uᵏ` on `[0, 1]`: the
/// squared distance has derivative `2 (Q(u) - p) · Q'(u)`, a polynomial of degree
/// `2n - 1`, whose real roots with the end points are every candidate.
fn nearest_power<P: Vector>(coeffs: &[P], p: P) -> NearestPoint<P> {
    let mut shifted = coeffs.to_vec();
    shifted[0] -= p;
    let deriv = power::derivative_coeffs(&shifted);
    let mut prod = vec![P::Scalar::ZERO; shifted.len() + deriv.len() - 1];
    for (i, a) in shifted.iter().enumerate() {
        for (j, b) in deriv.iter().enumerate() {
            prod[i + j] += a.dot(*b);
        }
    }
    let mut best = NearestPoint {
        t: P::Scalar::ZERO,
        point: coeffs[0],
        distance: coeffs[0].distance(p),
    };
    let one = P::Scalar::ONE;
    for t in roots_in(&prod, P::Scalar::ZERO, one).into_iter().chain([one]) {
        let q = power::horner(coeffs, t);
        let d = q.distance(p);
        if d < best.distance {
            best = NearestPoint {
                t,
                point: q,
                distance: d,
            };
        }
    }
    best
}

macro_rules! nearest_via_power {
    ($ty:ident, $coeffs:expr) => {
        impl<P: Vector> Nearest for $ty<P> {
            fn nearest(&self, p: P) -> NearestPoint<P> {
                #[allow(clippy::redundant_closure_call)]
                let coeffs: Vec<P> = ($coeffs)(self);
                nearest_power(&coeffs, p)
            }
        }
    };
}

nearest_via_power!(Line, |l: &Line<P>| vec![l.p0, l.p1 - l.p0]);
nearest_via_power!(QuadBez, |q: &QuadBez<P>| q.power_coeffs().to_vec());
nearest_via_power!(CubicBez, |c: &CubicBez<P>| {
    let q = c.to_poly();
    vec![q.d, q.c, q.b, q.a]
});
nearest_via_power!(CubicPoly, |q: &CubicPoly<P>| vec![q.d, q.c, q.b, q.a]);
nearest_via_power!(CubicHermite, |h: &CubicHermite<P>| {
    let q = h.to_poly();
    vec![q.d, q.c, q.b, q.a]
});
nearest_via_power!(Bezier, |b: &Bezier<P>| power::bezier_to_power(b.points()));
nearest_via_power!(Polynomial, |q: &Polynomial<P>| q.coeffs().to_vec());

impl<C: Nearest> Nearest for Spline<C> {
    /// The nearest over every segment, with the parameter mapped to the spline's knots.
    fn nearest(&self, p: C::Point) -> NearestPoint<C::Point> {
        let mut best: Option<NearestPoint<C::Point>> = None;
        for (i, seg) in self.segments().iter().enumerate() {
            let mut n = seg.nearest(p);
            let (k0, k1) = (self.knots()[i], self.knots()[i + 1]);
            n.t = k0 + (k1 - k0) * n.t;
            if best.is_none_or(|b| n.distance < b.distance) {
                best = Some(n);
            }
        }
        best.expect("a spline has a segment")
    }
}

impl<P: Vector2> Nearest for Circle<P> {
    /// In closed form: the point of the circle on the ray from its centre through `p`,
    /// at `t = atan2(px - a, py - b)` (in `[0, 2π)`); the centre itself is nearest to
    /// every point, and takes `t = 0`.
    fn nearest(&self, p: P) -> NearestPoint<P> {
        let d = p - self.center;
        let mut t = d.x().atan2(d.y());
        if t < P::Scalar::ZERO {
            t += P::Scalar::TAU();
        }
        let point = self.eval(t);
        NearestPoint {
            t,
            point,
            distance: point.distance(p),
        }
    }
}

/// The spans of a B-spline of degree `p` with `n` control points, nearest box first:
/// `(box distance, span)` for every non-empty span, the box around the span's `p + 1`
/// points `point(i)`.
fn spans_by_box<S: Scalar, P: Vector<Scalar = S>>(
    knots: &[S],
    degree: usize,
    n: usize,
    point: impl Fn(usize) -> P,
    p: P,
) -> Vec<(S, usize)> {
    let mut spans: Vec<(S, usize)> = (degree..n)
        .filter(|&k| knots[k] < knots[k + 1])
        .map(|k| {
            let bounds =
                (k - degree + 1..=k).fold(Aabb::from_point(point(k - degree)), |b, i| b.including(point(i)));
            (bounds.distance(p), k)
        })
        .collect();
    // (NaN boxes last: the order must be total.)
    let key = |d: S| if d.is_nan() { S::infinity() } else { d };
    spans.sort_by(|a, b| {
        key(a.0)
            .partial_cmp(&key(b.0))
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    spans
}

impl<P: Vector> Nearest for BSpline<P> {
    /// Exact, span by span: each span's Bezier segment in power form, the real roots of
    /// its squared distance's derivative with the ends as the candidates. A span lies in
    /// the convex hull of its `p + 1` control points, so spans whose box is farther than
    /// the nearest point found are skipped (nearest box first).
    fn nearest(&self, p: P) -> NearestPoint<P> {
        let (control, knots) = (self.control(), self.knots());
        let mut best: Option<NearestPoint<P>> = None;
        for (bound, k) in spans_by_box(knots, self.degree(), control.len(), |i| control[i], p) {
            if best.is_some_and(|b| !(bound < b.distance)) {
                break;
            }
            let Some(segment) = self.bezier_segment(k) else {
                continue;
            };
            let mut n = segment.nearest(p);
            n.t = knots[k] + (knots[k + 1] - knots[k]) * n.t;
            if best.is_none_or(|b| n.distance < b.distance) {
                best = Some(n);
            }
        }
        best.expect("a B-spline has a non-empty span")
    }
}

impl<P: Vector> Nearest for Nurbs<P> {
    /// Exact, span by span. On a span's rational Bezier segment `C = A/w`, with
    /// `B = A - p·w`, the squared distance's derivative vanishes where
    /// `w (B · B') - w' (B · B) = 0`, a polynomial of degree `3n - 1` (the derivative is
    /// `2 B·(B'w - Bw')/w³`); its real roots in `[0, 1]` with the ends are the
    /// candidates. A span lies in the convex hull of its control points (the weights are
    /// positive), so spans whose box is farther than the nearest found are skipped.
    fn nearest(&self, p: P) -> NearestPoint<P> {
        let curve = self.homogeneous();
        let (control, knots) = (curve.control(), curve.knots());
        let point = |i: usize| control[i].project();
        let mut best: Option<NearestPoint<P>> = None;
        let zero = P::Scalar::ZERO;
        for (bound, k) in spans_by_box(knots, curve.degree(), control.len(), point, p) {
            if best.is_some_and(|b| !(bound < b.distance)) {
                break;
            }
            let Some(segment) = curve.bezier_segment(k) else {
                continue;
            };
            let power = power::bezier_to_power(segment.points());
            // B = A - p w, and w, as power series in the span's own parameter.
            let b: Vec<P> = power.iter().map(|h| h.wp - p * h.w).collect();
            let w: Vec<P::Scalar> = power.iter().map(|h| h.w).collect();
            let db = power::derivative_coeffs(&b);
            let dw: Vec<P::Scalar> = (1..w.len()).map(|k| w[k] * P::Scalar::from_usize(k)).collect();
            let mut f = vec![zero; 3 * b.len()];
            for (i, bi) in b.iter().enumerate() {
                for (j, dbj) in db.iter().enumerate() {
                    let bdb = bi.dot(*dbj);
                    for (l, wl) in w.iter().enumerate() {
                        f[i + j + l] += bdb * *wl;
                    }
                }
                for (j, bj) in b.iter().enumerate() {
                    let bb = bi.dot(*bj);
                    for (l, dwl) in dw.iter().enumerate() {
                        f[i + j + l] -= bb * *dwl;
                    }
                }
            }
            let (k0, k1) = (knots[k], knots[k + 1]);
            let one = P::Scalar::ONE;
            for u in roots_in(&f, zero, one).into_iter().chain([zero, one]) {
                let t = k0 + (k1 - k0) * u;
                let q = self.eval(t);
                let d = q.distance(p);
                if best.is_none_or(|b| d < b.distance) {
                    best = Some(NearestPoint {
                        t,
                        point: q,
                        distance: d,
                    });
                }
            }
        }
        best.expect("a NURBS has a non-empty span")
    }
}

/// The nearest point of any differentiable curve, by sampling `samples` points over the
/// domain and refining every local minimum of the distance with safeguarded Newton
/// iteration on `(Q - p) · Q' = 0`. Global as long as no local minimum is narrower than
/// the sampling step; use the exact [`Nearest`] where a curve implements it.
pub fn nearest_sampled<C: Differentiable>(curve: &C, p: C::Point, samples: usize) -> NearestPoint<C::Point> {
    let n = samples.max(8);
    let (a, b) = curve.domain();
    let h = (b - a) / ScalarOf::<C>::from_usize(n);
    let dist = |t: ScalarOf<C>| curve.eval(t).distance(p);
    let d: Vec<ScalarOf<C>> = (0..=n)
        .map(|i| dist(a + h * ScalarOf::<C>::from_usize(i)))
        .collect();
    let mut best = NearestPoint {
        t: a,
        point: curve.eval(a),
        distance: d[0],
    };
    for i in 0..=n {
        let is_min = (i == 0 || d[i] <= d[i - 1]) && (i == n || d[i] <= d[i + 1]);
        if !is_min {
            continue;
        }
        let (mut lo, mut hi) = (
            a + h * ScalarOf::<C>::from_usize(i.saturating_sub(1)),
            a + h * ScalarOf::<C>::from_usize((i + 1).min(n)),
        );
        let mut t = a + h * ScalarOf::<C>::from_usize(i);
        for _ in 0..50 {
            let q = curve.eval(t) - p;
            let d1 = curve.derivative(t, 1);
            let d2 = curve.derivative(t, 2);
            let g = q.dot(d1);
            let gp = d1.dot(d1) + q.dot(d2);
            if g > ScalarOf::<C>::ZERO {
                hi = t;
            } else {
                lo = t;
            }
            let newton = t - g / gp;
            let next = if gp > ScalarOf::<C>::ZERO && newton > lo && newton < hi {
                newton
            } else {
                (lo + hi) * ScalarOf::<C>::from_f64(0.5)
            };
            if (next - t).abs() <= ScalarOf::<C>::epsilon() * (ScalarOf::<C>::ONE + t.abs()) {
                t = next;
                break;
            }
            t = next;
        }
        let dt = dist(t);
        if dt < best.distance {
            best = NearestPoint {
                t,
                point: curve.eval(t),
                distance: dt,
            };
        }
    }
    best
}
