//! Adaptive flattening with a guaranteed tolerance.
//!
//! For a cubic the distance between a short piece of parameter length `h` and its chord
//! is about `h² |Q''⊥| / 8`, where `Q''⊥` is the part of `Q''` across the curve, so the
//! fewest segments that honour a tolerance `τ` follow the density
//! `g(t) = √(|Q''⊥(t)| / 8τ)` (in arc length, `√(|κ| / 8τ) ds`). The flattener
//! integrates `g`, places `⌈∫g⌉` vertices at equal steps of that integral (aiming at
//! `0.9 τ` to leave room for the approximation), then checks every piece with the exact
//! deviation of [`piece_deviation`](super::piece_deviation) and splits any piece that exceeds `τ`. The tolerance
//! is therefore guaranteed, and the count stays close to the asymptotic optimum.

use crate::curve::{Curve, Differentiable};
use crate::curves::{Bezier, CubicBez, CubicHermite, CubicPoly, Line, Polynomial, QuadBez};
use crate::spline::{BSpline, Spline};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::{Polyline, subdivide_flat};

/// Curves that can be flattened to a guaranteed tolerance.
pub trait Flatten: Curve {
    /// Appends vertices for parameters after the start (the caller has pushed the start
    /// point), mapping the curve's parameter `u` to `offset + scale · u` in `params`.
    fn flatten_into(
        &self,
        tolerance: <Self::Point as Vector>::Scalar,
        offset: <Self::Point as Vector>::Scalar,
        scale: <Self::Point as Vector>::Scalar,
        out: &mut Polyline<Self::Point>,
    );
}

/// Flattens `curve` to a polyline whose maximum distance from the curve is at most
/// `tolerance`.
///
/// ```
/// use inbetween::{CubicBez, draw};
/// use glam::DVec2;
/// let q = CubicBez::new(DVec2::ZERO, DVec2::new(0.0, 100.0), DVec2::new(100.0, 100.0), DVec2::new(100.0, 0.0));
/// let p = draw::flatten(&q, 0.1);
/// assert!(draw::deviation(&q, &p).distance <= 0.1);
/// ```
pub fn flatten<C: Flatten>(curve: &C, tolerance: <C::Point as Vector>::Scalar) -> Polyline<C::Point> {
    let (a, b) = curve.domain();
    let mut out = Polyline {
        points: vec![curve.eval(a)],
        params: vec![a],
    };
    let tol = tolerance.abs().max(<C::Point as Vector>::Scalar::epsilon());
    curve.flatten_into(tol, a, b - a, &mut out);
    out
}

/// Number of density samples across a cubic.
const DENSITY_SAMPLES: usize = 64;

impl<P: Vector> Flatten for CubicBez<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        let zero = P::Scalar::ZERO;
        let target = tol * P::Scalar::from_f64(0.9);
        // Derivatives from the power form: Q' = (3a t + 2b) t + c, Q'' = 6a t + 2b.
        let q = self.to_poly();
        let (a3, b2, a6) = (
            q.a * P::Scalar::from_f64(3.0),
            q.b * P::Scalar::from_f64(2.0),
            q.a * P::Scalar::from_f64(6.0),
        );
        let inv = P::Scalar::ONE / (P::Scalar::from_f64(8.0) * target).sqrt();
        let density = |t: P::Scalar| {
            let d1 = (a3 * t + b2) * t + q.c;
            let d2 = a6 * t + b2;
            let s2 = d1.length_squared();
            let across = if s2 > zero {
                d2 - d1 * (d1.dot(d2) / s2)
            } else {
                d2
            };
            across.length_squared().sqrt().sqrt() * inv
        };
        // Cumulative integral of the density by the trapezoid rule.
        let n = DENSITY_SAMPLES;
        let step = P::Scalar::ONE / P::Scalar::from_usize(n);
        let mut cumulative = [zero; DENSITY_SAMPLES + 1];
        let mut prev = density(zero);
        for k in 1..=n {
            let g = density(step * P::Scalar::from_usize(k));
            cumulative[k] = cumulative[k - 1] + (prev + g) * step * P::Scalar::from_f64(0.5);
            prev = g;
        }
        let total = cumulative[n];
        let count = total.ceil().to_f64().clamp(1.0, 1e7) as usize;
        out.points.reserve(count + count / 8);
        out.params.reserve(count + count / 8);
        let mut k = 0;
        let (mut t_prev, mut p0, mut d0) = (zero, self.p0, self.start_tangent());
        for i in 1..=count {
            let t = if i == count {
                P::Scalar::ONE
            } else {
                let target_g = total * P::Scalar::from_usize(i) / P::Scalar::from_usize(count);
                while k + 1 < n && cumulative[k + 1] < target_g {
                    k += 1;
                }
                let span = cumulative[k + 1] - cumulative[k];
                let frac = if span > zero {
                    (target_g - cumulative[k]) / span
                } else {
                    zero
                };
                step * (P::Scalar::from_usize(k) + frac)
            };
            let (p1, d1) = if i == count {
                (self.p3, self.end_tangent())
            } else {
                (q.eval(t), (a3 * t + b2) * t + q.c)
            };
            emit_checked(
                &q,
                Piece {
                    t0: t_prev,
                    p0,
                    d0,
                    t1: t,
                    p1,
                    d1,
                },
                tol,
                offset,
                scale,
                out,
                0,
            );
            (t_prev, p0, d0) = (t, p1, d1);
        }
    }
}

/// A piece of a cubic with its end points and end derivatives (carried from piece to
/// piece so each point is evaluated once).
#[derive(Clone, Copy)]
struct Piece<P: Vector> {
    t0: P::Scalar,
    p0: P,
    d0: P,
    t1: P::Scalar,
    p1: P,
    d1: P,
}

/// Emits the piece if it is within `tol` of its chord, else splits it in two.
fn emit_checked<P: Vector>(
    q: &CubicPoly<P>,
    piece: Piece<P>,
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
    depth: u32,
) {
    let Piece {
        t0,
        p0,
        d0,
        t1,
        p1,
        d1,
    } = piece;
    // The sub-curve's control points by blossoming: P0, P0 + h Q'(t0)/3, P1 - h Q'(t1)/3, P1.
    let third = (t1 - t0) / P::Scalar::from_f64(3.0);
    let sub = CubicBez::new(p0, p0 + d0 * third, p1 - d1 * third, p1);
    if depth < 32 && super::deviation::chord_deviation(&sub) > tol {
        let m = (t0 + t1) * P::Scalar::from_f64(0.5);
        let (pm, dm) = (q.eval(m), q.derivative(m, 1));
        emit_checked(
            q,
            Piece {
                t0,
                p0,
                d0,
                t1: m,
                p1: pm,
                d1: dm,
            },
            tol,
            offset,
            scale,
            out,
            depth + 1,
        );
        emit_checked(
            q,
            Piece {
                t0: m,
                p0: pm,
                d0: dm,
                t1,
                p1,
                d1,
            },
            tol,
            offset,
            scale,
            out,
            depth + 1,
        );
        return;
    }
    out.points.push(p1);
    out.params.push(offset + scale * t1);
}

impl<P: Vector> Flatten for QuadBez<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.elevate().flatten_into(tol, offset, scale, out);
    }
}

impl<P: Vector> Flatten for Line<P> {
    fn flatten_into(&self, _tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        out.points.push(self.p1);
        out.params.push(offset + scale);
    }
}

impl<P: Vector> Flatten for CubicPoly<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        CubicBez::from_poly(self).flatten_into(tol, offset, scale, out);
    }
}

impl<P: Vector> Flatten for CubicHermite<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.to_bezier().flatten_into(tol, offset, scale, out);
    }
}

impl<P: Vector> Flatten for Bezier<P> {
    /// Degrees up to 3 use the cubic flattener; higher degrees subdivide until each
    /// control polygon is flat within the tolerance (guaranteed by the convex hull).
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        let p = self.points();
        match p.len() {
            1 => {
                out.points.push(p[0]);
                out.params.push(offset + scale);
            }
            2 => Line::new(p[0], p[1]).flatten_into(tol, offset, scale, out),
            3 => QuadBez::new(p[0], p[1], p[2]).flatten_into(tol, offset, scale, out),
            4 => CubicBez::new(p[0], p[1], p[2], p[3]).flatten_into(tol, offset, scale, out),
            _ => {
                let sub = subdivide_flat(self, tol);
                for (q, t) in sub.polyline.points.iter().zip(&sub.polyline.params).skip(1) {
                    out.points.push(*q);
                    out.params.push(offset + scale * *t);
                }
            }
        }
    }
}

impl<P: Vector> Flatten for Polynomial<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.to_bezier().flatten_into(tol, offset, scale, out);
    }
}

impl<C: Flatten> Flatten for Spline<C> {
    /// Each segment in turn, parameters mapped to the spline's knots.
    fn flatten_into(
        &self,
        tol: <C::Point as Vector>::Scalar,
        offset: <C::Point as Vector>::Scalar,
        scale: <C::Point as Vector>::Scalar,
        out: &mut Polyline<C::Point>,
    ) {
        let (a, b) = self.domain();
        for (i, seg) in self.segments().iter().enumerate() {
            let (k0, k1) = (self.knots()[i], self.knots()[i + 1]);
            // Global knot k maps to offset + scale (k - a)/(b - a).
            let map = |k: <C::Point as Vector>::Scalar| offset + scale * (k - a) / (b - a);
            seg.flatten_into(tol, map(k0), map(k1) - map(k0), out);
        }
    }
}

impl<P: Vector> Flatten for BSpline<P> {
    /// Through its exact Bezier segments.
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.to_bezier().flatten_into(tol, offset, scale, out);
    }
}

/// Flattens any curve (circles, sines, NURBS, closures) by recursive bisection until each
/// piece's deviation, measured on 32 samples with refinement, is within `tolerance`.
/// Not a proof like [`flatten`] (a feature narrower than the sampling could hide), but
/// measured on every piece; use [`flatten`] for curves that implement [`Flatten`].
pub fn flatten_sampled<C: Curve>(curve: &C, tolerance: <C::Point as Vector>::Scalar) -> Polyline<C::Point> {
    let (a, b) = curve.domain();
    let tol = tolerance.abs().max(<C::Point as Vector>::Scalar::epsilon());
    let mut out = Polyline {
        points: vec![curve.eval(a)],
        params: vec![a],
    };
    // Start from 8 pieces so a closed curve (start = end) is not mistaken for a point.
    let n = 8;
    let step = (b - a) / <C::Point as Vector>::Scalar::from_usize(n);
    for i in 0..n {
        let t0 = a + step * <C::Point as Vector>::Scalar::from_usize(i);
        let t1 = if i + 1 == n { b } else { t0 + step };
        sampled_rec(curve, t0, t1, tol, &mut out, 0);
    }
    out
}

/// [`flatten_sampled`] halves each of its 8 starting pieces at most this many times
/// (at most 8 · 2¹³ = 65,536 segments): a tolerance far below the curve's scale would
/// otherwise split without end. The limit is uniform, so the output stays even.
pub const SAMPLED_MAX_DEPTH: u32 = 13;

fn sampled_rec<C: Curve>(
    c: &C,
    t0: <C::Point as Vector>::Scalar,
    t1: <C::Point as Vector>::Scalar,
    tol: <C::Point as Vector>::Scalar,
    out: &mut Polyline<C::Point>,
    depth: u32,
) {
    let (p0, p1) = (c.eval(t0), c.eval(t1));
    let piece = Polyline {
        points: vec![p0, p1],
        params: vec![t0, t1],
    };
    if depth < SAMPLED_MAX_DEPTH && super::deviation(c, &piece).distance > tol {
        let m = (t0 + t1) * <C::Point as Vector>::Scalar::from_f64(0.5);
        sampled_rec(c, t0, m, tol, out, depth + 1);
        sampled_rec(c, m, t1, tol, out, depth + 1);
        return;
    }
    out.points.push(p1);
    out.params.push(t1);
}
