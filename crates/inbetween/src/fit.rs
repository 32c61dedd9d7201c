//! Fitting a piecewise cubic Bezier, G1 at its joins, to sampled points.
//!
//! Schneider's algorithm ("An Algorithm for Automatically Fitting Digitized Curves",
//! Graphics Gems, 1990): parameterise the points by chord length, fit one cubic by least
//! squares with the end tangents fixed, improve the parameters by Newton's method on the
//! distance, and if a point is still farther than the tolerance, split at the worst point
//! with a shared tangent there and fit both halves. Every input point ends up within the
//! tolerance of its point on the curve (two points are always fitted exactly), and the
//! joins are G1 by construction.

use crate::curve::{Curve, Differentiable};
use crate::curves::CubicBez;
use crate::error::{Error, Result, check_finite};
use crate::spline::BezierSpline;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// Fits a G1 piecewise cubic to `points` so that every point is within `tolerance` of
/// the curve. Consecutive duplicate points are ignored.
///
/// ```
/// use inbetween::{fit::fit_curve, Curve};
/// use glam::DVec2;
/// let pts: Vec<DVec2> = (0..=50).map(|i| { let a = i as f64 / 50.0 * 3.0; DVec2::new(a.cos(), a.sin()) * 100.0 }).collect();
/// let spline = fit_curve(&pts, 0.5).unwrap();
/// assert!(spline.len() <= 4);
/// ```
///
/// # Errors
/// `TooFewPoints` for fewer than two distinct points, `NonFinitePoint`, `NotPositive`
/// for a tolerance that is not a positive number.
pub fn fit_curve<P: Vector>(points: &[P], tolerance: P::Scalar) -> Result<BezierSpline<P>> {
    check_finite(points)?;
    if !(tolerance > P::Scalar::ZERO) || !tolerance.is_finite() {
        return Err(Error::NotPositive {
            name: "tolerance",
            value: tolerance.to_f64(),
        });
    }
    let mut pts: Vec<P> = Vec::with_capacity(points.len());
    for &p in points {
        if pts.last() != Some(&p) {
            pts.push(p);
        }
    }
    if pts.len() < 2 {
        return Err(Error::TooFewPoints {
            needed: 2,
            got: pts.len(),
        });
    }
    let n = pts.len();
    // End tangents: the one-sided second-order difference `-3P₀ + 4P₁ - P₂` (the tangent
    // of the parabola through the first three points), falling back to the chord.
    let end_tangent = |a: P, b: P, c: Option<P>| {
        let chord = (b - a).normalize_or_none().expect("distinct consecutive points");
        match c {
            Some(c) => (b * P::Scalar::from_f64(4.0) - a * P::Scalar::from_f64(3.0) - c)
                .normalize_or_none()
                .filter(|t| t.dot(chord) > P::Scalar::ZERO)
                .unwrap_or(chord),
            None => chord,
        }
    };
    let t1 = end_tangent(pts[0], pts[1], pts.get(2).copied());
    let t2 = end_tangent(
        pts[n - 1],
        pts[n - 2],
        if n >= 3 { Some(pts[n - 3]) } else { None },
    );
    let mut segments = Vec::new();
    fit_cubic(&pts, t1, t2, tolerance, &mut segments);
    BezierSpline::new(segments)
}

fn chord_params<P: Vector>(pts: &[P]) -> Vec<P::Scalar> {
    let mut u = vec![P::Scalar::ZERO];
    for w in pts.windows(2) {
        let last = u[u.len() - 1];
        u.push(last + w[1].distance(w[0]));
    }
    let total = u[u.len() - 1];
    for v in &mut u {
        *v /= total;
    }
    u
}

/// Least-squares cubic with end points fixed and handles along `t1` (at the start) and
/// `t2` (at the end, pointing back into the curve).
fn generate<P: Vector>(pts: &[P], u: &[P::Scalar], t1: P, t2: P) -> CubicBez<P> {
    let (first, last) = (pts[0], pts[pts.len() - 1]);
    let three = P::Scalar::from_f64(3.0);
    let (mut c00, mut c01, mut c11, mut x0, mut x1) = (
        P::Scalar::ZERO,
        P::Scalar::ZERO,
        P::Scalar::ZERO,
        P::Scalar::ZERO,
        P::Scalar::ZERO,
    );
    for (&p, &t) in pts.iter().zip(u) {
        let s = P::Scalar::ONE - t;
        let (b0, b1, b2, b3) = (s * s * s, three * t * s * s, three * t * t * s, t * t * t);
        let (a1, a2) = (t1 * b1, t2 * b2);
        c00 += a1.dot(a1);
        c01 += a1.dot(a2);
        c11 += a2.dot(a2);
        let tmp = p - (first * (b0 + b1) + last * (b2 + b3));
        x0 += a1.dot(tmp);
        x1 += a2.dot(tmp);
    }
    let det = c00 * c11 - c01 * c01;
    let seg = first.distance(last);
    let eps = P::Scalar::from_f64(1e-6) * seg;
    let (mut al, mut ar) = if det.abs() > P::Scalar::epsilon() * c00 * c11 {
        ((x0 * c11 - x1 * c01) / det, (c00 * x1 - c01 * x0) / det)
    } else {
        (P::Scalar::ZERO, P::Scalar::ZERO)
    };
    if !(al > eps) || !(ar > eps) || !al.is_finite() || !ar.is_finite() {
        // The Wu-Barsky heuristic: a third of the chord along each tangent.
        al = seg / three;
        ar = al;
    }
    CubicBez::new(first, first + t1 * al, last + t2 * ar, last)
}

/// The largest distance `|Q(uᵢ) - pᵢ|` and the index where it occurs.
fn max_error<P: Vector>(pts: &[P], u: &[P::Scalar], c: &CubicBez<P>) -> (P::Scalar, usize) {
    let mut worst = (P::Scalar::ZERO, pts.len() / 2);
    for i in 1..pts.len() - 1 {
        let d = c.eval(u[i]).distance(pts[i]);
        if d > worst.0 {
            worst = (d, i);
        }
    }
    worst
}

/// One Newton step on `(Q(u) - p) · Q'(u) = 0` for every point.
fn reparameterize<P: Vector>(pts: &[P], u: &mut [P::Scalar], c: &CubicBez<P>) {
    for (p, t) in pts.iter().zip(u.iter_mut()) {
        let d = c.eval(*t) - *p;
        let d1 = c.derivative(*t, 1);
        let d2 = c.derivative(*t, 2);
        let den = d1.dot(d1) + d.dot(d2);
        if den.abs() > P::Scalar::epsilon() {
            *t = (*t - d.dot(d1) / den).max(P::Scalar::ZERO).min(P::Scalar::ONE);
        }
    }
}

fn fit_cubic<P: Vector>(pts: &[P], t1: P, t2: P, tol: P::Scalar, out: &mut Vec<CubicBez<P>>) {
    let n = pts.len();
    if n == 2 {
        let d = pts[0].distance(pts[1]) / P::Scalar::from_f64(3.0);
        out.push(CubicBez::new(pts[0], pts[0] + t1 * d, pts[1] + t2 * d, pts[1]));
        return;
    }
    let mut u = chord_params(pts);
    let mut c = generate(pts, &u, t1, t2);
    let (mut err, mut split) = max_error(pts, &u, &c);
    if err <= tol {
        out.push(c);
        return;
    }
    // Newton reparameterisation, as long as it keeps improving the fit.
    for _ in 0..20 {
        reparameterize(pts, &mut u, &c);
        let next = generate(pts, &u, t1, t2);
        let (e, s) = max_error(pts, &u, &next);
        if e <= tol {
            out.push(next);
            return;
        }
        if !(e < err * P::Scalar::from_f64(0.999)) {
            break;
        }
        c = next;
        err = e;
        split = s;
    }
    let split = split.clamp(1, n - 2);
    let centre = (pts[split - 1] - pts[split + 1])
        .normalize_or_none()
        .or_else(|| (pts[split - 1] - pts[split]).normalize_or_none())
        .unwrap_or(t2);
    fit_cubic(&pts[..=split], t1, centre, tol, out);
    fit_cubic(&pts[split..], -centre, t2, tol, out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn rejects_bad_input() {
        assert!(matches!(
            fit_curve(&[DVec2::ZERO, DVec2::ZERO], 1.0),
            Err(Error::TooFewPoints { needed: 2, got: 1 })
        ));
        assert!(matches!(
            fit_curve(&[DVec2::ZERO, DVec2::NAN], 1.0),
            Err(Error::NonFinitePoint { index: 1 })
        ));
        assert!(matches!(
            fit_curve(&[DVec2::ZERO, DVec2::ONE], 0.0),
            Err(Error::NotPositive { .. })
        ));
    }
}
