//! The flattener for Bezier curves of degree four and more (and the polynomials and
//! B-splines that convert to them).
//!
//! * **Placement**, as the cubic flattener's cells: the density `ρ = √(|Q''⊥| / 8τ)` at
//!   the ends of 64 cells, taken as linear within each, and the vertices at equal steps
//!   of its integral (the inverse of a quadratic within a cell), aiming at `0.9 τ`.
//! * **Proof.** A piece `[t0, t1]` lies in the convex hull of its own control points
//!   (the curve's blossom there, two de Casteljau splits), and the distance to the chord
//!   segment is convex, so the largest distance of those control points from the chord
//!   bounds the piece's deviation. Where that bound exceeds the tolerance the control
//!   polygon is halved by de Casteljau, whose bounds close in on the true deviation
//!   (quadratically in the part's length), until every part is within it; the piece
//!   fails where a point of the curve (a part's end) lies outside, or after 64 parts.
//!   A piece that fails is cut in two and both halves are proven the same way.
//!
//! Measured on 200 random curves each of degree 4, 5 and 7 in a 1000-unit box: 1.058×
//! to 1.070× the asymptotic optimum at tolerances 0.1 to 0.001, every curve within its
//! tolerance (subdivision until the control polygons were flat, the method before,
//! took 1.54× to 1.68×), and 22 to 41 µs a curve at 0.1 against 33 to 61.

use super::Polyline;
use crate::curves::Bezier;
use crate::curves::bezier::de_casteljau_in_place;
use crate::measure::distance_to_segment;
#[allow(unused_imports)]
use crate::vector::Float;
use crate::vector::{Scalar, Vector};

/// Cells of the density.
const CELLS: usize = 64;

/// The share of the tolerance the vertices aim at (as the cubic flattener's cells).
const AIM: f64 = 0.9;

/// The most parts of a piece's control polygon one proof examines before the piece is
/// cut instead.
const PARTS: usize = 64;

/// The most times a failing piece is cut in two (2²⁴ parts of it): pieces of curves
/// whose arithmetic overflows are never proven and stop there.
const MAX_CUTS: u32 = 24;

/// Appends the vertices after the start of the Bezier `curve` (degree four or more)
/// within `tol` (positive; raised to `1024 ε` of the scalar type times the largest
/// coordinate, where the rounding of de Casteljau's points is a small part of it), its
/// parameter `u` mapped to `offset + scale · u`.
pub(super) fn flatten_high_degree<P: Vector>(
    curve: &Bezier<P>,
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
) {
    let zero = P::Scalar::ZERO;
    let points = curve.points();
    let n = points.len() - 1;
    debug_assert!(n >= 4);
    let (first, last) = (points[0], points[n]);
    let size = points.iter().fold(zero, |m, p| {
        (0..P::DIM).fold(m, |m, d| m.max(p.component(d).abs()))
    });
    let tol = tol.max(P::Scalar::from_f64(1024.0) * P::Scalar::epsilon() * size);
    let mut scratch = Scratch::new(n);
    // Within the tolerance of its chord already (straight pieces, short curves).
    if hull_distance(points, first, last) <= tol {
        out.points.push(last);
        out.params.push(offset + scale);
        return;
    }
    let params = place(curve, tol, &mut scratch);
    let mut before = (zero, first);
    for (i, &t) in params.iter().enumerate().skip(1) {
        let end = i + 1 == params.len();
        // (A vertex that rounding placed on the one before, or on the end, is dropped:
        // its neighbours' piece is proven, and cut where it needs to be.)
        let inside = t > before.0 && t < P::Scalar::ONE;
        if !(end || inside) {
            continue;
        }
        let p = if end {
            last
        } else {
            eval(points, t, &mut scratch.eval)
        };
        let piece = Piece {
            t0: before.0,
            t1: t,
            a: before.1,
            z: p,
        };
        emit(points, piece, tol, 0, (offset, scale), out, &mut scratch);
        before = (t, p);
    }
}

/// Buffers reused across a curve's pieces.
struct Scratch<P> {
    eval: Vec<P>,
    split: Vec<P>,
    /// The parts of a piece's control polygon waiting to be examined, `n + 1` points
    /// each.
    parts: Vec<P>,
}

impl<P: Vector> Scratch<P> {
    fn new(n: usize) -> Self {
        Scratch {
            eval: Vec::with_capacity(n + 1),
            split: Vec::with_capacity(2 * n + 2),
            parts: Vec::with_capacity(8 * (n + 1)),
        }
    }
}

/// A piece of the curve and its chord's ends (the polyline's vertices).
#[derive(Clone, Copy)]
struct Piece<P: Vector> {
    t0: P::Scalar,
    t1: P::Scalar,
    a: P,
    z: P,
}

/// The vertex parameters, from 0 to 1: `⌈∫ρ⌉` pieces at equal steps of the integral of
/// the density, linear within each of the `CELLS` cells.
fn place<P: Vector>(curve: &Bezier<P>, tol: P::Scalar, scratch: &mut Scratch<P>) -> Vec<P::Scalar> {
    let s = |v: f64| P::Scalar::from_f64(v);
    // The first and second hodographs.
    let first = curve.hodograph();
    let (d1, d2) = (first.points(), first.hodograph().points().to_vec());
    let inv = (s(AIM * 8.0) * tol).sqrt().recip();
    let width = 1.0 / CELLS as f64;
    let rho: Vec<f64> = (0..=CELLS)
        .map(|k| {
            let t = s(k as f64 * width);
            let (v, a) = (eval(d1, t, &mut scratch.eval), eval(&d2, t, &mut scratch.eval));
            let (s2, a2, dot) = (v.length_squared(), a.length_squared(), v.dot(a));
            // |Q''⊥|² = |Q''|² - (Q'·Q'')²/|Q'|² (all of Q'' where the curve stops).
            let across2 = if s2 > P::Scalar::ZERO {
                a2 - dot * dot / s2
            } else {
                a2
            };
            (across2.max(P::Scalar::ZERO).sqrt().sqrt() * inv).to_f64()
        })
        .collect();
    let mut cumulative = vec![0.0; CELLS + 1];
    for k in 0..CELLS {
        cumulative[k + 1] = cumulative[k] + 0.5 * (rho[k] + rho[k + 1]) * width;
    }
    let total = cumulative[CELLS];
    // At least one piece, also for a non-finite total (overflowing coordinates).
    let count = (total.ceil().clamp(1.0, 1e7) as usize).max(1);
    let step = total / count as f64;
    let mut params = Vec::with_capacity(count + 1);
    params.push(P::Scalar::ZERO);
    let mut k = 0;
    let mut previous = 0.0;
    for i in 1..count {
        let g = i as f64 * step;
        while k + 1 < CELLS && cumulative[k + 1] <= g {
            k += 1;
        }
        // Within cell k the density is ρ0 + σx, its integral ρ0 x + σx²/2 = g': x =
        // 2g' / (ρ0 + √(ρ0² + 2σg')), stable for either sign of σ.
        let (rho0, sigma) = (rho[k], (rho[k + 1] - rho[k]) / width);
        let local = (g - cumulative[k]).max(0.0);
        let root = (rho0 * rho0 + 2.0 * sigma * local).max(0.0).sqrt();
        let x = if rho0 + root > 0.0 {
            2.0 * local / (rho0 + root)
        } else {
            0.0
        };
        let t = (k as f64 * width + x)
            .min((k + 1) as f64 * width)
            .clamp(previous, 1.0);
        previous = t;
        params.push(s(t));
    }
    params.push(P::Scalar::ONE);
    params
}

/// Proves `piece` (`piece_fits`) and appends its end, or cuts it in two at the middle
/// and does the same for both halves (`cuts` deep already).
fn emit<P: Vector>(
    points: &[P],
    piece: Piece<P>,
    tol: P::Scalar,
    cuts: u32,
    (offset, scale): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    scratch: &mut Scratch<P>,
) {
    if cuts >= MAX_CUTS || piece_fits(points, piece, tol, scratch) {
        out.points.push(piece.z);
        out.params.push(offset + scale * piece.t1);
        return;
    }
    let tm = (piece.t0 + piece.t1) * P::Scalar::from_f64(0.5);
    let m = eval(points, tm, &mut scratch.eval);
    let (left, right) = (
        Piece {
            t1: tm,
            z: m,
            ..piece
        },
        Piece {
            t0: tm,
            a: m,
            ..piece
        },
    );
    emit(points, left, tol, cuts + 1, (offset, scale), out, scratch);
    emit(points, right, tol, cuts + 1, (offset, scale), out, scratch);
}

/// Whether the curve over `[t0, t1]` stays within `tol` of the segment `a z`, proven by
/// the convex hulls of its control polygon and of their de Casteljau halves (see the
/// module's notes). A piece whose bound is not a number (overflowing coordinates) is
/// taken as it is: no cut can prove it.
fn piece_fits<P: Vector>(points: &[P], piece: Piece<P>, tol: P::Scalar, scratch: &mut Scratch<P>) -> bool {
    let Piece { t0, t1, a, z } = piece;
    if !(t1 > t0) {
        return true;
    }
    let n = points.len() - 1;
    // The control points of [t0, t1]: the left part of a split at t1, then the right
    // part of that at t0 / t1.
    let parts = &mut scratch.parts;
    parts.clear();
    parts.extend_from_slice(points);
    split_last(parts, n, t1, false, &mut scratch.split);
    split_last(parts, n, t0 / t1, true, &mut scratch.split);
    let mut examined = 0;
    while !parts.is_empty() {
        let start = parts.len() - (n + 1);
        let bound = hull_distance(&parts[start..], a, z);
        if bound <= tol {
            parts.truncate(start);
            continue;
        }
        if !bound.is_finite() {
            return true;
        }
        // A point of the curve outside: the piece really exceeds the tolerance.
        let ends = distance_to_segment(parts[start], a, z).max(distance_to_segment(parts[start + n], a, z));
        examined += 1;
        if ends > tol || examined >= PARTS {
            return false;
        }
        // The last part replaced by its halves (the right one last, examined next).
        halve_last(parts, n, &mut scratch.split);
    }
    true
}

/// Replaces the last part of `parts` (`n + 1` control points) by its part before `t`
/// (`keep_right`: after `t`).
fn split_last<P: Vector>(parts: &mut [P], n: usize, t: P::Scalar, keep_right: bool, buf: &mut Vec<P>) {
    let start = parts.len() - (n + 1);
    let part = &mut parts[start..];
    buf.clear();
    buf.extend_from_slice(part);
    if keep_right {
        split(buf, t, None, Some(part));
    } else {
        split(buf, t, Some(part), None);
    }
}

/// Replaces the last part of `parts` (`n + 1` control points) by its halves at `t =
/// 1/2`, the left one first.
fn halve_last<P: Vector>(parts: &mut Vec<P>, n: usize, buf: &mut Vec<P>) {
    let start = parts.len() - (n + 1);
    buf.clear();
    buf.extend_from_slice(&parts[start..]);
    parts.resize(start + 2 * (n + 1), buf[n]);
    let (left, right) = parts[start..].split_at_mut(n + 1);
    split(buf, P::Scalar::from_f64(0.5), Some(left), Some(right));
}

/// De Casteljau at `t` on the control points in `buf` (consumed), writing the parts
/// before and after `t` into `left` and `right` where given: after round `k`, `buf[0]`
/// is the left part's point `k` and `buf[n - k]` the right part's point `n - k`.
fn split<P: Vector>(buf: &mut [P], t: P::Scalar, mut left: Option<&mut [P]>, mut right: Option<&mut [P]>) {
    let n = buf.len() - 1;
    if let Some(l) = left.as_deref_mut() {
        l[0] = buf[0];
    }
    if let Some(r) = right.as_deref_mut() {
        r[n] = buf[n];
    }
    for k in 1..=n {
        for j in 0..=n - k {
            buf[j] = buf[j].lerp(buf[j + 1], t);
        }
        if let Some(l) = left.as_deref_mut() {
            l[k] = buf[0];
        }
        if let Some(r) = right.as_deref_mut() {
            r[n - k] = buf[n - k];
        }
    }
}

/// The largest distance of the control points `part` from the segment `a z`: a bound on
/// the distance of the curve they control (inside their convex hull) from it.
fn hull_distance<P: Vector>(part: &[P], a: P, z: P) -> P::Scalar {
    part.iter()
        .fold(P::Scalar::ZERO, |m, &p| m.max(distance_to_segment(p, a, z)))
}

/// The Bezier curve with control points `ctrl` at `t`, by de Casteljau in `buf`.
fn eval<P: Vector>(ctrl: &[P], t: P::Scalar, buf: &mut Vec<P>) -> P {
    buf.clear();
    buf.extend_from_slice(ctrl);
    de_casteljau_in_place(buf, t)
}
