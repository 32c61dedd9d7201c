//! The flattener for Bezier curves of degree four and more (and the polynomials and
//! B-splines that convert to them).
//!
//! * **Placement**, as the cubic flattener's cells: the density `ρ = √(|Q''⊥| / 8τ)`
//!   (from the power form, by Horner) at the ends of 8 to 64 cells, one per segment of
//!   Wang's uniform count, taken as linear within each, and the vertices at equal steps
//!   of its integral (the inverse of a quadratic within a cell), aiming at `0.9 τ`.
//! * **Proof.** Each piece `[t0, t1]` takes its own control points `bᵢ` (two de
//!   Casteljau splits in place, the second giving the piece's end as well). Its offset
//!   from the chord's line vanishes at both ends, so it factors as `s(1 - s) E(s)`, and
//!   the convex hull of `E`'s Bernstein coefficients bounds the distance across the
//!   chord by `max n(n - 1) |bᵢ⊥| / (4 i (n - i))`: exact for a parabola, so the
//!   pieces, nearly parabolas, pass at the first test (`factored_within`). Where it
//!   cannot decide (4 % of the pieces on random curves), the control points' own
//!   largest distance from the chord bounds the piece (the distance to a segment is
//!   convex), and the control polygon is halved by de Casteljau, whose bounds close in
//!   on the true deviation, until every part is within it; the piece fails where a
//!   point of the curve (a part's end) lies outside, or after 64 parts. A piece that
//!   fails is cut in two and both halves are proven the same way.
//!
//! Measured on 200 random plane curves each of degree 4, 5 and 7 in a 1000-unit box
//! (`examples/high_degree_report.rs`): 1.058× to 1.070× the asymptotic optimum at
//! tolerances 0.1 to 0.001, every curve within its tolerance (subdivision until the
//! control polygons were flat, the method before, took 1.54× to 1.68×); see
//! BENCHMARKS.md for the times.

use super::Polyline;
use crate::basis::power::bezier_to_power;
use crate::curves::Bezier;
use crate::curves::bezier::{de_casteljau_in_place, de_casteljau_left_in_place};
use crate::measure::distance_to_segment;
#[allow(unused_imports)]
use crate::vector::Float;
use crate::vector::{Scalar, Vector};

/// The most cells of the density.
const CELLS: usize = 64;

/// The fewest cells of the density.
const MIN_CELLS: usize = 8;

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
    // Within the tolerance of its chord already (straight pieces, short curves).
    if factored_within(points, first, last, tol) || hull_distance(points, first, last) <= tol {
        out.points.push(last);
        out.params.push(offset + scale);
        return;
    }
    let mut scratch = Scratch::new(n);
    let density = Density::new(points, tol);
    let mut before = (zero, first);
    let mut k = 0;
    for i in 1..=density.count {
        let end = i == density.count;
        let t = if end {
            P::Scalar::ONE
        } else {
            P::Scalar::from_f64(density.vertex(i, &mut k))
        };
        // (A vertex that rounding placed on the one before, or on the end, is dropped:
        // its neighbours' piece is proven, and cut where it needs to be.)
        if !(end || (t > before.0 && t < P::Scalar::ONE)) {
            continue;
        }
        // The piece's control points, and its end from them.
        let p = piece_polygon(points, before.0, t, &mut scratch.parts);
        let piece = Piece {
            t0: before.0,
            t1: t,
            a: before.1,
            z: if end { last } else { p },
        };
        if polygon_fits(n, piece, tol, &mut scratch) {
            out.points.push(piece.z);
            out.params.push(offset + scale * piece.t1);
        } else {
            cut(points, piece, tol, 0, (offset, scale), out, &mut scratch);
        }
        before = (t, piece.z);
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
            split: Vec::with_capacity(n + 1),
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

/// The density `ρ = √(|Q''⊥| / 8τ)` at the ends of `CELLS` cells, its integral, and the
/// vertex count `⌈∫ρ⌉`: the vertices lie at equal steps of the integral of the density
/// taken as linear within each cell.
struct Density {
    cells: usize,
    width: f64,
    rho: [f64; CELLS + 1],
    cumulative: [f64; CELLS + 1],
    count: usize,
    step: f64,
}

impl Density {
    /// The density of the Bezier curve with control points `points` at the tolerance
    /// `tol`, from its power form (the density only places the vertices, which are then
    /// proven, so the power form's rounding at high degrees costs at most a few pieces).
    fn new<P: Vector>(points: &[P], tol: P::Scalar) -> Self {
        let s = |v: f64| P::Scalar::from_f64(v);
        let power = bezier_to_power(points);
        let inv = (s(AIM * 8.0) * tol).sqrt().recip();
        // One cell per segment of Wang's uniform count √(n(n - 1) max|Δ²P| / 8τ), at
        // least MIN_CELLS (64 cells cost a curve of six pieces half its time).
        let n = points.len() - 1;
        let second = points.windows(3).fold(P::Scalar::ZERO, |m, w| {
            m.max((w[2] - w[1] - (w[1] - w[0])).length())
        });
        let wang = (s((n * (n - 1)) as f64) * second / (s(8.0) * tol))
            .sqrt()
            .to_f64();
        // (NaN and negative counts saturate to 0.)
        let cells = (wang.ceil() as usize).clamp(MIN_CELLS, CELLS);
        let width = 1.0 / cells as f64;
        let mut rho = [0.0; CELLS + 1];
        for (k, r) in rho.iter_mut().enumerate().take(cells + 1) {
            let t = s(k as f64 * width);
            // Q' and Q'' by Horner on the power form Σ cⱼ tʲ.
            let (mut v, mut a) = (P::ZERO, P::ZERO);
            for (j, &c) in power.iter().enumerate().skip(1).rev() {
                let fj = s(j as f64);
                v = v * t + c * fj;
                if j >= 2 {
                    a = a * t + c * (fj * (fj - P::Scalar::ONE));
                }
            }
            let (s2, a2, dot) = (v.length_squared(), a.length_squared(), v.dot(a));
            // |Q''⊥|² = |Q''|² - (Q'·Q'')²/|Q'|² (all of Q'' where the curve stops).
            let across2 = if s2 > P::Scalar::ZERO {
                a2 - dot * dot / s2
            } else {
                a2
            };
            *r = (across2.max(P::Scalar::ZERO).sqrt().sqrt() * inv).to_f64();
        }
        let mut cumulative = [0.0; CELLS + 1];
        for k in 0..cells {
            cumulative[k + 1] = cumulative[k] + 0.5 * (rho[k] + rho[k + 1]) * width;
        }
        let total = cumulative[cells];
        // At least one piece, also for a non-finite total (overflowing coordinates).
        let count = (total.ceil().clamp(1.0, 1e7) as usize).max(1);
        Density {
            cells,
            width,
            rho,
            cumulative,
            count,
            step: total / count as f64,
        }
    }

    /// The parameter of vertex `i` (`0 < i < count`), the vertices taken in order with
    /// `cell` the cell of the one before (0 at the start).
    fn vertex(&self, i: usize, cell: &mut usize) -> f64 {
        let width = self.width;
        let g = i as f64 * self.step;
        let mut k = *cell;
        while k + 1 < self.cells && self.cumulative[k + 1] <= g {
            k += 1;
        }
        *cell = k;
        // Within cell k the density is ρ0 + σx, its integral ρ0 x + σx²/2 = g': x =
        // 2g' / (ρ0 + √(ρ0² + 2σg')), stable for either sign of σ.
        let (rho0, sigma) = (self.rho[k], (self.rho[k + 1] - self.rho[k]) / width);
        let local = (g - self.cumulative[k]).max(0.0);
        let root = (rho0 * rho0 + 2.0 * sigma * local).max(0.0).sqrt();
        let x = if rho0 + root > 0.0 {
            2.0 * local / (rho0 + root)
        } else {
            0.0
        };
        (k as f64 * width + x).min((k + 1) as f64 * width).clamp(0.0, 1.0)
    }
}

/// Writes the control points of the curve over `[t0, t1]` (`0 <= t0 < t1 <= 1`) into
/// `parts` (cleared), returning the curve's point at `t1`: de Casteljau at `t1` keeping
/// the part before it, then at `t0 / t1` keeping the part after (both in place).
fn piece_polygon<P: Vector>(points: &[P], t0: P::Scalar, t1: P::Scalar, parts: &mut Vec<P>) -> P {
    parts.clear();
    parts.extend_from_slice(points);
    let z = if t1 < P::Scalar::ONE {
        de_casteljau_left_in_place(parts, t1)
    } else {
        points[points.len() - 1]
    };
    if t0 > P::Scalar::ZERO {
        de_casteljau_in_place(parts, t0 / t1);
    }
    z
}

/// Cuts `piece`, which failed its proof, in two at the middle and proves both halves
/// the same way, cutting again where they fail (`cuts` deep already; at `MAX_CUTS` a
/// piece is taken as it is).
fn cut<P: Vector>(
    points: &[P],
    piece: Piece<P>,
    tol: P::Scalar,
    cuts: u32,
    (offset, scale): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    scratch: &mut Scratch<P>,
) {
    let tm = (piece.t0 + piece.t1) * P::Scalar::from_f64(0.5);
    let m = eval(points, tm, &mut scratch.eval);
    let halves = [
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
    ];
    for half in halves {
        piece_polygon(points, half.t0, half.t1, &mut scratch.parts);
        if cuts + 1 >= MAX_CUTS || polygon_fits(points.len() - 1, half, tol, scratch) {
            out.points.push(half.z);
            out.params.push(offset + scale * half.t1);
        } else {
            cut(points, half, tol, cuts + 1, (offset, scale), out, scratch);
        }
    }
}

/// Whether the curve over the piece, whose control points (degree `n`) are in
/// `scratch.parts`, stays within `tol` of the segment of its ends, proven by the
/// factored bound or by the convex hulls of its control polygon and of their de
/// Casteljau halves (see the module's notes). A piece whose bound is not a number
/// (overflowing coordinates) is taken as it is: no cut can prove it.
fn polygon_fits<P: Vector>(n: usize, piece: Piece<P>, tol: P::Scalar, scratch: &mut Scratch<P>) -> bool {
    let Piece { t0, t1, a, z } = piece;
    if !(t1 > t0) {
        return true;
    }
    let parts = &mut scratch.parts;
    if factored_within(parts, a, z, tol) {
        return true;
    }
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

/// Replaces the last part of `parts` (`n + 1` control points) by its halves at `t =
/// 1/2`, the left one first.
fn halve_last<P: Vector>(parts: &mut Vec<P>, n: usize, buf: &mut Vec<P>) {
    let start = parts.len() - (n + 1);
    let half = P::Scalar::from_f64(0.5);
    buf.clear();
    buf.extend_from_slice(&parts[start..]);
    de_casteljau_left_in_place(&mut parts[start..], half);
    de_casteljau_in_place(buf, half);
    parts.extend_from_slice(buf);
}

/// Whether the Bezier curve with control points `part` (degree `n`) stays within `tol`
/// of the segment `a z` of its ends, by a bound exact for a parabola; `false` also
/// where the chord is empty or the curve's projection on it may leave it.
///
/// With `δᵢ = bᵢ - a - (i/n)(z - a)` the Bernstein coefficients of the curve's offset
/// from the chord's line, the interior terms factor as `s(1 - s) E(s)`, `E` of degree
/// `n - 2` with coefficients `δᵢ C(n, i) / C(n - 2, i - 1)`, so (by the convex hull of
/// `E`'s coefficients, and `s(1 - s) <= 1/4`) the distance across the chord is at most
/// `max n(n - 1) |δᵢ⊥| / (4 i (n - i))` over the interior `i`, plus the ends' rounding
/// (`δ₀` and `δₙ`, counted twice: across and past the chord's ends). `δᵢ⊥ = (bᵢ - a)⊥`,
/// as the chord has no part across itself. Where every `(bᵢ - a)·(z - a)` lies in
/// `[0, |z - a|²]` the curve projects within the chord, so that is its distance from
/// the segment. The control points' own distances (`hull_distance`) overstate a
/// parabola's by up to `4·max i(n - i)/(n(n - 1))`, 4/3 for a quartic.
fn factored_within<P: Vector>(part: &[P], a: P, z: P, tol: P::Scalar) -> bool {
    let zero = P::Scalar::ZERO;
    let n = part.len() - 1;
    let c = z - a;
    let l2 = c.length_squared();
    let room = tol - P::Scalar::from_f64(2.0) * ((part[0] - a).length() + (part[n] - z).length());
    if !(l2 > zero && room > zero) {
        return false;
    }
    let inv_l2 = l2.recip();
    // The test for point i, squared and times |c|²: |δᵢ⊥|² |c|² n²(n - 1)² <= (4 i (n -
    // i))² room² |c|².
    let nn = P::Scalar::from_f64((n * (n - 1)) as f64);
    let room2 = room * room * l2;
    for (i, &b) in part.iter().enumerate().take(n).skip(1) {
        let v = b - a;
        let along = v.dot(c);
        if !(along >= zero && along <= l2) {
            return false;
        }
        let across2 = if P::DIM == 2 {
            let cross = v.component(0) * c.component(1) - v.component(1) * c.component(0);
            cross * cross
        } else {
            (v - c * (along * inv_l2)).length_squared() * l2
        };
        let w = P::Scalar::from_f64((4 * i * (n - i)) as f64);
        if !(across2 * nn * nn <= w * w * room2) {
            return false;
        }
    }
    true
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Curve;
    use glam::{DVec2, DVec3};

    /// The control points of the curve `points` over `[t0, t1]`, its ends there, and
    /// its largest distance from the segment of those ends by 1,001 samples (at most
    /// the true distance).
    fn piece_and_deviation<P: Vector<Scalar = f64>>(points: &[P], t0: f64, t1: f64) -> (Vec<P>, P, P, f64) {
        let curve = Bezier::new(points.to_vec()).unwrap();
        let mut parts = Vec::new();
        let z = piece_polygon(points, t0, t1, &mut parts);
        let a = curve.eval(t0);
        let exact = (0..=1000)
            .map(|i| distance_to_segment(curve.eval(t0 + (t1 - t0) * i as f64 / 1000.0), a, z))
            .fold(0.0, f64::max);
        (parts, a, z, exact)
    }

    /// The factored bound is a proof: on random pieces of random curves of degree 4 to
    /// 9 (plane and space), it never accepts a piece at a tolerance just below its
    /// sampled deviation, and it accepts nearly every short piece at 1.3 times it, and
    /// nine in ten at 1.1 times, where the control points' own distances accept at most
    /// one in ten.
    #[test]
    fn factored_bound_never_accepts_a_piece_over_the_tolerance() {
        let mut next = crate::testing::uniform(0x51_7CC1_B727_220Au64);
        let (mut short, mut accepted, mut close, mut hull_close) = (0, 0, 0, 0);
        for round in 0..600 {
            let degree = 4 + round % 6;
            let space: Vec<DVec3> = (0..=degree)
                .map(|_| DVec3::new(next(), next(), next()) * 500.0)
                .collect();
            let plane: Vec<DVec2> = space.iter().map(|p| p.truncate()).collect();
            let t0 = (next() + 1.0) * 0.5;
            let length = if round % 2 == 0 { 0.02 } else { 0.5 };
            let t1 = (t0 + (next() + 1.0) * 0.5 * length).min(1.0);
            if !(t1 > t0) {
                continue;
            }
            let (parts, a, z, exact) = piece_and_deviation(&plane, t0, t1);
            assert!(
                !factored_within(&parts, a, z, exact * (1.0 - 1e-6)),
                "plane, degree {degree}: accepted below {exact}"
            );
            if round % 2 == 0 {
                short += 1;
                accepted += factored_within(&parts, a, z, exact * 1.3) as usize;
                close += factored_within(&parts, a, z, exact * 1.1) as usize;
                hull_close += (hull_distance(&parts, a, z) <= exact * 1.1) as usize;
            }
            let (parts, a, z, exact) = piece_and_deviation(&space, t0, t1);
            assert!(
                !factored_within(&parts, a, z, exact * (1.0 - 1e-6)),
                "space, degree {degree}: accepted below {exact}"
            );
        }
        assert!(
            accepted * 100 >= short * 95,
            "{accepted} of {short} short pieces accepted"
        );
        assert!(
            close * 10 >= short * 9 && hull_close * 10 <= short,
            "at 1.1 times, {close} against the hull's {hull_close} of {short}"
        );
    }

    /// Exact for a parabola: a quadratic elevated to degrees 4 to 8 is accepted at its
    /// deviation (half its middle control point's distance from the chord) and rejected
    /// just below it; a chord of no length, or a curve that runs past its chord's end,
    /// is left to the hulls.
    #[test]
    fn factored_bound_is_exact_for_parabolas() {
        let (p0, p1, p2) = (DVec2::new(0.0, 0.0), DVec2::new(3.0, 8.0), DVec2::new(10.0, 1.0));
        let chord = p2 - p0;
        let deviation = chord.perp_dot(p1 - p0).abs() / chord.length() / 2.0;
        let mut curve = Bezier::new(vec![p0, p1, p2]).unwrap();
        for _ in 4..=8 {
            curve = curve.elevate();
            let points = curve.points();
            assert!(factored_within(points, p0, p2, deviation * (1.0 + 1e-12)));
            assert!(!factored_within(points, p0, p2, deviation * (1.0 - 1e-9)));
            // The hull of the control points overstates it.
            assert!(hull_distance(points, p0, p2) > deviation * 1.1);
        }
        let closed = [p0, p1, p2, p1, p0];
        assert!(!factored_within(&closed, p0, p0, 100.0));
        let past = [
            p0,
            DVec2::new(20.0, 0.1),
            DVec2::new(20.0, -0.1),
            DVec2::new(5.0, 0.0),
            p2,
        ];
        assert!(!factored_within(&past, p0, p2, 100.0));
    }
}
