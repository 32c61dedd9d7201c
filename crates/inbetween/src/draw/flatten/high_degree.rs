//! The flattener for Bezier curves of degree four and more (and the polynomials and
//! B-splines that convert to them), and for rational Bezier curves of any degree (the
//! segments of NURBS), through their homogeneous control points (`Control`).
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
//!   pieces, nearly parabolas, pass at the first test (`factored_within`; a rational
//!   piece's numerator factors the same way, and the bound divides by its least
//!   weight, so equal weights, as small pieces nearly have, lose nothing). Where it
//!   cannot decide (4 % of the pieces on random curves), the control points' own
//!   largest distance from the chord bounds the piece (the distance to a segment is
//!   convex), and the control polygon is halved by de Casteljau, whose bounds close in
//!   on the true deviation, until every part is within it; the piece fails where a
//!   point of the curve (a part's end) lies outside, or after 64 parts. A piece that
//!   fails is cut in two and both halves are proven the same way. Interior pieces take
//!   their recurrences two at a time, interleaved (`piece_polygons2`), as each is a
//!   chain of `n` dependent rounds.
//!
//! Measured on 200 random plane curves each of degree 4, 5 and 7 in a 1000-unit box
//! (`examples/high_degree_report.rs`): 1.058× to 1.070× the asymptotic optimum at
//! tolerances 0.1 to 0.001, every curve within its tolerance (subdivision until the
//! control polygons were flat, the method before, took 1.54× to 1.68×); see
//! BENCHMARKS.md for the times.

use super::Polyline;
use crate::basis::power::bezier_to_power;
use crate::curves::bezier::{de_casteljau_in_place, de_casteljau_left_in_place};
use crate::measure::distance_to_segment;
use crate::spline::Homogeneous;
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

/// The most times a failing piece is cut in two. A piece also stops being cut where its
/// parameters have no number between them. (Heavy and light weights side by side, 10⁸
/// next to 10⁻⁸, make a rational curve run a leg within 10⁻¹⁶ of a parameter: 24 cuts,
/// the old limit, then emitted pieces 1,000 tolerances off.)
const MAX_CUTS: u32 = 128;

/// The control points this flattener takes: the points of a polynomial Bezier curve, or
/// the homogeneous points `(w·P, w)` of a rational one (a NURBS's segments), whose curve
/// is the polynomial of those points divided by its weight. Positive weights keep a
/// rational curve and its pieces in the convex hulls of their projected control points,
/// as a polynomial one is.
pub(super) trait Control<P: Vector>: Vector<Scalar = P::Scalar> {
    /// The point it stands for (`w·P / w`).
    fn point(self) -> P;
    /// Its weight (1 for a point).
    fn weight(self) -> P::Scalar;
    /// The curve's first and second derivatives from the value `h` and the first two
    /// derivatives `h1`, `h2` of the polynomial of the control points (for a rational
    /// curve `R = A/w`: `R' = (A' - w'R)/w`, `R'' = (A'' - 2w'R' - w''R)/w`).
    fn derivatives(h: Self, h1: Self, h2: Self) -> (P, P);
    /// The control point of the curve scaled by `factor` (a rational one's weight stays).
    fn scaled(self, factor: P::Scalar) -> Self;
}

impl<P: Vector> Control<P> for P {
    #[inline]
    fn point(self) -> P {
        self
    }

    #[inline]
    fn weight(self) -> P::Scalar {
        P::Scalar::ONE
    }

    #[inline]
    fn derivatives(_: P, h1: P, h2: P) -> (P, P) {
        (h1, h2)
    }

    #[inline]
    fn scaled(self, factor: P::Scalar) -> P {
        self * factor
    }
}

impl<P: Vector> Control<P> for Homogeneous<P> {
    #[inline]
    fn point(self) -> P {
        self.project()
    }

    #[inline]
    fn weight(self) -> P::Scalar {
        self.w
    }

    #[inline]
    fn derivatives(h: Self, h1: Self, h2: Self) -> (P, P) {
        let inv = h.w.recip();
        let r = h.wp * inv;
        let r1 = (h1.wp - r * h1.w) * inv;
        let r2 = (h2.wp - r1 * (h1.w + h1.w) - r * h2.w) * inv;
        (r1, r2)
    }

    #[inline]
    fn scaled(self, factor: P::Scalar) -> Self {
        Homogeneous {
            wp: self.wp * factor,
            w: self.w,
        }
    }
}

/// The ratio of a rational segment's largest weight to its smallest above which
/// [`flatten_rational`] flattens it in two halves, the second reversed.
const WEIGHT_SPREAD: f64 = 65536.0;

/// Appends the vertices after the start of the rational Bezier segment with homogeneous
/// control points `points` (degree two or more), its parameter mapped onto `[start,
/// end]`, within `tol`, by [`flatten_high_degree`].
///
/// Weights far apart (a ratio over 2¹⁶) make the curve run most of a leg within a
/// fraction of the parameter as small as their ratio from an end of the segment. Near
/// `u = 0` the parameter resolves that; near `u = 1` only to 10⁻¹⁶, where pieces were
/// cut down to single steps of the parameter (75 million segments for one span at 10⁻⁹)
/// and still not proven. Such a segment is split at `u = 1/2` and its second half
/// flattened reversed, from its end, so that both ends sit at a parameter of 0; the
/// vertices are then emitted in order, their parameters measured back from `end`.
pub(super) fn flatten_rational<P: Vector>(
    points: &[Homogeneous<P>],
    tol: P::Scalar,
    (start, end): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
) {
    let (heaviest, lightest) = points
        .iter()
        .fold((points[0].w, points[0].w), |(h, l), p| (h.max(p.w), l.min(p.w)));
    if !(heaviest.to_f64() > WEIGHT_SPREAD * lightest.to_f64()) {
        flatten_high_degree(points, tol, start, end - start, out);
        return;
    }
    let half = P::Scalar::from_f64(0.5);
    let width = (end - start) * half;
    let mut left = points.to_vec();
    de_casteljau_left_in_place(&mut left, half);
    flatten_high_degree(&left, tol, start, width, out);
    // The second half, from the segment's end to its middle.
    let mut right = points.to_vec();
    de_casteljau_in_place(&mut right, half);
    right.reverse();
    let mut back = Polyline {
        points: Vec::new(),
        params: Vec::new(),
    };
    flatten_high_degree(&right, tol, P::Scalar::ZERO, P::Scalar::ONE, &mut back);
    // Its last vertex is the middle, which the first half ended on.
    let inner = back.points.len().saturating_sub(1);
    for i in (0..inner).rev() {
        out.points.push(back.points[i]);
        // (Never past the middle nor the end, whatever the rounding.)
        let t = (end - width * back.params[i]).max(start + width).min(end);
        out.params.push(t);
    }
    out.points.push(points[points.len() - 1].project());
    out.params.push(end);
}

/// Appends the vertices after the start of the Bezier curve (degree two or more; four or/// Appends the vertices after the start of the Bezier curve (degree two or more; four or
/// more for polynomial curves, which take the cubic flattener below that) with control
/// points `points` within `tol` (positive; raised to `1024 ε` of the scalar type times
/// the largest coordinate, where the rounding of de Casteljau's points is a small part
/// of it), its parameter `u` mapped to `offset + scale · u`.
pub(super) fn flatten_high_degree<P: Vector, H: Control<P>>(
    points: &[H],
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
) {
    let zero = P::Scalar::ZERO;
    let n = points.len() - 1;
    debug_assert!(n >= 2);
    let (first, last) = (points[0].point(), points[n].point());
    let size = points.iter().fold(zero, |m, &h| {
        let p = h.point();
        (0..P::DIM).fold(m, |m, d| m.max(p.component(d).abs()))
    });
    if let Some(factor) = super::extreme_factor(size.to_f64()) {
        // Coordinates whose squares overflow or underflow: the curve scaled by a power
        // of two (exact), its vertices scaled back, the last one the end exactly.
        let factor = P::Scalar::from_f64(factor);
        let scaled: Vec<H> = points.iter().map(|&h| h.scaled(factor)).collect();
        let start = out.points.len();
        let tol = (tol * factor).max(P::Scalar::min_positive_value());
        flatten_high_degree(&scaled, tol, offset, scale, out);
        super::scale_back(out, start, factor, last);
        return;
    }
    let tol = tol.max(P::Scalar::from_f64(1024.0) * P::Scalar::epsilon() * size);
    // Within the tolerance of its chord already (straight pieces, short curves).
    if factored_within(points, first, last, tol) || hull_distance(points, first, last) <= tol {
        out.points.push(last);
        out.params.push(offset + scale);
        return;
    }
    let mut scratch = Scratch::new(n);
    let density = Density::new(points, tol);
    // The vertices' parameters, strictly increasing, the last 1. (A vertex that rounding
    // placed on the one before, or on the end, is dropped: its neighbours' piece is
    // proven, and cut where it needs to be.)
    let mut ts = Vec::with_capacity(density.count + 1);
    ts.push(zero);
    let mut k = 0;
    for i in 1..density.count {
        let t = P::Scalar::from_f64(density.vertex(i, &mut k));
        if t > ts[ts.len() - 1] && t < P::Scalar::ONE {
            ts.push(t);
        }
    }
    ts.push(P::Scalar::ONE);
    let mut emit = |piece: Piece<P>, scratch: &mut Scratch<H>| {
        if polygon_fits(n, piece, tol, scratch) {
            out.points.push(piece.z);
            out.params.push(offset + scale * piece.t1);
        } else {
            cut(points, piece, tol, 0, (offset, scale), out, scratch);
        }
    };
    let pieces = ts.len() - 1;
    let (mut j, mut before) = (0, first);
    while j < pieces {
        let (t0, t1) = (ts[j], ts[j + 1]);
        // Two interior pieces at once, their recurrences interleaved: two chains of
        // latencies in flight instead of one (1.3-1.5× faster).
        if j > 0 && j + 2 < pieces {
            let t2 = ts[j + 2];
            let (p1, p2) = piece_polygons2(points, (t0, t1), (t1, t2), &mut scratch.parts, &mut scratch.pair);
            let (p1, p2) = (p1.point(), p2.point());
            emit(
                Piece {
                    t0,
                    t1,
                    a: before,
                    z: p1,
                },
                &mut scratch,
            );
            std::mem::swap(&mut scratch.parts, &mut scratch.pair);
            emit(
                Piece {
                    t0: t1,
                    t1: t2,
                    a: p1,
                    z: p2,
                },
                &mut scratch,
            );
            before = p2;
            j += 2;
            continue;
        }
        let p = piece_polygon(points, t0, t1, &mut scratch.parts).point();
        let z = if j + 1 == pieces { last } else { p };
        emit(Piece { t0, t1, a: before, z }, &mut scratch);
        before = z;
        j += 1;
    }
}

/// `piece_polygon` for two pieces `(a0, a1)` and `(b0, b1)` (`0 < a0`, `b1 < 1`) at
/// once, into `pa` and `pb`, their recurrences interleaved; returns the curve's points
/// at `a1` and `b1`.
fn piece_polygons2<H: Vector>(
    points: &[H],
    (a0, a1): (H::Scalar, H::Scalar),
    (b0, b1): (H::Scalar, H::Scalar),
    pa: &mut Vec<H>,
    pb: &mut Vec<H>,
) -> (H, H) {
    let len = points.len();
    pa.clear();
    pa.extend_from_slice(points);
    pb.clear();
    pb.extend_from_slice(points);
    let (pa, pb) = (&mut pa[..len], &mut pb[..len]);
    // As `de_casteljau_left_in_place` at a1 and b1, then `de_casteljau_in_place` at
    // a0/a1 and b0/b1.
    for k in 1..len {
        for j in (k..len).rev() {
            pa[j] = pa[j - 1].lerp(pa[j], a1);
            pb[j] = pb[j - 1].lerp(pb[j], b1);
        }
    }
    let (za, zb) = (pa[len - 1], pb[len - 1]);
    let (ua, ub) = (a0 / a1, b0 / b1);
    for k in 1..len {
        for i in 0..len - k {
            pa[i] = pa[i].lerp(pa[i + 1], ua);
            pb[i] = pb[i].lerp(pb[i + 1], ub);
        }
    }
    (za, zb)
}

/// Buffers reused across a curve's pieces.
struct Scratch<P> {
    eval: Vec<P>,
    split: Vec<P>,
    /// The parts of a piece's control polygon waiting to be examined, `n + 1` points
    /// each.
    parts: Vec<P>,
    /// The next piece's control points, computed with this one's.
    pair: Vec<P>,
}

impl<H: Vector> Scratch<H> {
    fn new(n: usize) -> Self {
        Scratch {
            eval: Vec::with_capacity(n + 1),
            split: Vec::with_capacity(n + 1),
            parts: Vec::with_capacity(8 * (n + 1)),
            pair: Vec::with_capacity(8 * (n + 1)),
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
    fn new<P: Vector, H: Control<P>>(points: &[H], tol: P::Scalar) -> Self {
        let s = |v: f64| P::Scalar::from_f64(v);
        let power = bezier_to_power(points);
        let inv = (s(AIM * 8.0) * tol).sqrt().recip();
        // One cell per segment of Wang's uniform count √(n(n - 1) max|Δ²P| / 8τ), at
        // least MIN_CELLS (64 cells cost a curve of six pieces half its time).
        let n = points.len() - 1;
        let second = points.windows(3).fold(P::Scalar::ZERO, |m, w| {
            let [p0, p1, p2] = [w[0].point(), w[1].point(), w[2].point()];
            m.max((p2 - p1 - (p1 - p0)).length())
        });
        let wang = (s((n * (n - 1)) as f64) * second / (s(8.0) * tol))
            .sqrt()
            .to_f64();
        // (NaN and negative counts saturate to 0.)
        let cells = (wang.ceil() as usize).clamp(MIN_CELLS, CELLS);
        let width = 1.0 / cells as f64;
        let mut rho = [0.0; CELLS + 1];
        let density_at = |t: f64| {
            let t = s(t);
            // The polynomial and its first two derivatives by Horner on the power form
            // Σ cⱼ tʲ, then the curve's.
            let (mut h, mut h1, mut h2) = (H::ZERO, H::ZERO, H::ZERO);
            for (j, &c) in power.iter().enumerate().rev() {
                let fj = s(j as f64);
                h = h * t + c;
                if j >= 1 {
                    h1 = h1 * t + c * fj;
                }
                if j >= 2 {
                    h2 = h2 * t + c * (fj * (fj - P::Scalar::ONE));
                }
            }
            let (v, a) = H::derivatives(h, h1, h2);
            let (s2, a2, dot) = (v.length_squared(), a.length_squared(), v.dot(a));
            // |Q''⊥|² = |Q''|² - (Q'·Q'')²/|Q'|² (all of Q'' where the curve stops).
            let across2 = if s2 > P::Scalar::ZERO {
                a2 - dot * dot / s2
            } else {
                a2
            };
            (across2.max(P::Scalar::ZERO).sqrt().sqrt() * inv).to_f64()
        };
        for (k, r) in rho.iter_mut().enumerate().take(cells + 1) {
            *r = density_at(k as f64 * width);
        }
        // A rational curve whose end weight is far below the others (10⁻²⁰ next to 1)
        // runs from its end within that fraction of `t`, where its density in `t` is a
        // spike that a cell's end samples but its integral does not hold (10⁷ pieces for
        // a curve of 36): where an end's density is far above its cell's middle, the end
        // takes the value that makes the cell's integral the middle's.
        for (end, other) in [(0, 1), (cells, cells - 1)] {
            let middle = density_at((end + other) as f64 * 0.5 * width);
            if rho[end] > 16.0 * middle.max(rho[other]) {
                rho[end] = (2.0 * middle - rho[other]).max(0.0);
            }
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
fn piece_polygon<H: Vector>(points: &[H], t0: H::Scalar, t1: H::Scalar, parts: &mut Vec<H>) -> H {
    parts.clear();
    parts.extend_from_slice(points);
    let z = if t1 < H::Scalar::ONE {
        de_casteljau_left_in_place(parts, t1)
    } else {
        points[points.len() - 1]
    };
    if t0 > H::Scalar::ZERO {
        de_casteljau_in_place(parts, t0 / t1);
    }
    z
}

/// Cuts `piece`, which failed its proof, in two at the middle and proves both halves
/// the same way, cutting again where they fail (`cuts` deep already; at `MAX_CUTS` a
/// piece is taken as it is).
fn cut<P: Vector, H: Control<P>>(
    points: &[H],
    piece: Piece<P>,
    tol: P::Scalar,
    cuts: u32,
    (offset, scale): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    scratch: &mut Scratch<H>,
) {
    let tm = (piece.t0 + piece.t1) * P::Scalar::from_f64(0.5);
    if !(tm > piece.t0 && tm < piece.t1) {
        // No parameter between its ends: the piece is as fine as the parameter allows.
        out.points.push(piece.z);
        out.params.push(offset + scale * piece.t1);
        return;
    }
    let m = eval(points, tm, &mut scratch.eval).point();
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
fn polygon_fits<P: Vector, H: Control<P>>(
    n: usize,
    piece: Piece<P>,
    tol: P::Scalar,
    scratch: &mut Scratch<H>,
) -> bool {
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
        let ends = distance_to_segment(parts[start].point(), a, z).max(distance_to_segment(
            parts[start + n].point(),
            a,
            z,
        ));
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
fn halve_last<H: Vector>(parts: &mut Vec<H>, n: usize, buf: &mut Vec<H>) {
    let start = parts.len() - (n + 1);
    let half = H::Scalar::from_f64(0.5);
    buf.clear();
    buf.extend_from_slice(&parts[start..]);
    de_casteljau_left_in_place(&mut parts[start..], half);
    de_casteljau_in_place(buf, half);
    parts.extend_from_slice(buf);
}

/// Whether the Bezier curve with control points `part` (degree `n`; homogeneous points
/// `(wᵢbᵢ, wᵢ)` for a rational curve) stays within `tol` of the segment `a z` of its
/// ends, by a bound exact for a parabola; `false` also where the chord is empty or the
/// curve's projection on it may leave it.
///
/// The curve's offset across the chord's line is `F(s) / w(s)` with `F(s) = Σ wᵢ Bᵢ(s)
/// (bᵢ - a)⊥` (`w = 1` for a polynomial curve). `F` vanishes at both ends (up to the
/// rounding of `b₀` and `bₙ`, counted twice below: across and past the chord's ends),
/// so its interior terms factor as `s(1 - s) E(s)`, `E` of degree `n - 2` with
/// coefficients `fᵢ C(n, i) / C(n - 2, i - 1)`; by the convex hull of `E`'s
/// coefficients, `s(1 - s) <= 1/4` and `w(s) >= min wᵢ`, the distance across the chord
/// is at most `max n(n - 1) wᵢ |(bᵢ - a)⊥| / (4 i (n - i) min w)` over the interior `i`.
/// Where every `(bᵢ - a)·(z - a)` lies in `[0, |z - a|²]` the curve projects within the
/// chord (its projection is a weighted mean of theirs), so that is its distance from
/// the segment. The control points' own distances (`hull_distance`) overstate a
/// parabola's by up to `4·max i(n - i)/(n(n - 1))`, 4/3 for a quartic.
fn factored_within<P: Vector, H: Control<P>>(part: &[H], a: P, z: P, tol: P::Scalar) -> bool {
    let zero = P::Scalar::ZERO;
    let n = part.len() - 1;
    let c = z - a;
    let l2 = c.length_squared();
    let ends = (part[0].point() - a).length() + (part[n].point() - z).length();
    let room = tol - P::Scalar::from_f64(2.0) * ends;
    if !(l2 > zero && room > zero) {
        return false;
    }
    let least = part.iter().fold(part[0].weight(), |m, h| m.min(h.weight()));
    let inv_l2 = l2.recip();
    // The test for point i, squared and times |c|²: (wᵢ / min w)² |(bᵢ - a)⊥|² |c|²
    // n²(n - 1)² <= (4 i (n - i))² room² |c|². (In ratios of the weights: their squares
    // underflow for weights near 10⁻²⁰⁰, and both sides of the test with them.)
    let nn = P::Scalar::from_f64((n * (n - 1)) as f64);
    let room2 = room * room * l2;
    let inv_least = least.recip();
    for (i, &h) in part.iter().enumerate().take(n).skip(1) {
        let v = h.point() - a;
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
        let (w, weight) = (
            P::Scalar::from_f64((4 * i * (n - i)) as f64),
            h.weight() * inv_least,
        );
        if !(across2 * weight * weight * nn * nn <= w * w * room2) {
            return false;
        }
    }
    true
}

/// The largest distance of the control points `part` from the segment `a z`: a bound on
/// the distance of the curve they control (inside their convex hull) from it.
fn hull_distance<P: Vector, H: Control<P>>(part: &[H], a: P, z: P) -> P::Scalar {
    part.iter().fold(P::Scalar::ZERO, |m, &h| {
        m.max(distance_to_segment(h.point(), a, z))
    })
}

/// The Bezier curve with control points `ctrl` at `t`, by de Casteljau in `buf`.
fn eval<H: Vector>(ctrl: &[H], t: H::Scalar, buf: &mut Vec<H>) -> H {
    buf.clear();
    buf.extend_from_slice(ctrl);
    de_casteljau_in_place(buf, t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Curve;
    use crate::curves::Bezier;
    use glam::{DVec2, DVec3};

    /// The control points of the curve `points` over `[t0, t1]`, its ends there, and
    /// its largest distance from the segment of those ends by 1,001 samples (at most
    /// the true distance).
    fn piece_and_deviation<P: Vector<Scalar = f64>, H: Control<P>>(
        points: &[H],
        t0: f64,
        t1: f64,
    ) -> (Vec<H>, P, P, f64) {
        let curve = Bezier::new(points.to_vec()).unwrap();
        let mut parts = Vec::new();
        let z = piece_polygon(points, t0, t1, &mut parts).point();
        let a = curve.eval(t0).point();
        let exact = (0..=1000)
            .map(|i| distance_to_segment(curve.eval(t0 + (t1 - t0) * i as f64 / 1000.0).point(), a, z))
            .fold(0.0, f64::max);
        (parts, a, z, exact)
    }

    /// A random piece `[t0, t1]` of `[0, 1]`, up to 0.02 long where `short` (else 0.5),
    /// or `None` where it is empty.
    fn piece_range(next: &mut impl FnMut() -> f64, short: bool) -> Option<(f64, f64)> {
        let t0 = (next() + 1.0) * 0.5;
        let length = if short { 0.02 } else { 0.5 };
        let t1 = (t0 + (next() + 1.0) * 0.5 * length).min(1.0);
        (t1 > t0).then_some((t0, t1))
    }

    /// Asserts that the factored bound refuses the piece just below its sampled
    /// deviation `exact` (at most its true deviation).
    fn refuses_below<P: Vector<Scalar = f64>, H: Control<P>>(
        parts: &[H],
        a: P,
        z: P,
        exact: f64,
        what: &str,
    ) {
        assert!(
            !factored_within(parts, a, z, exact * (1.0 - 1e-6)),
            "{what}: accepted below {exact}"
        );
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
            let Some((t0, t1)) = piece_range(&mut next, round % 2 == 0) else {
                continue;
            };
            let (parts, a, z, exact) = piece_and_deviation(&plane, t0, t1);
            refuses_below(&parts, a, z, exact, &format!("plane, degree {degree}"));
            if round % 2 == 0 {
                short += 1;
                accepted += factored_within(&parts, a, z, exact * 1.3) as usize;
                close += factored_within(&parts, a, z, exact * 1.1) as usize;
                hull_close += (hull_distance(&parts, a, z) <= exact * 1.1) as usize;
            }
            let (parts, a, z, exact) = piece_and_deviation(&space, t0, t1);
            refuses_below(&parts, a, z, exact, &format!("space, degree {degree}"));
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

    /// The same for rational curves (homogeneous control points, weights from 0.2 to
    /// 5), whose bound divides by the least weight: never accepted just below the
    /// sampled deviation, and most short pieces accepted at 1.3 times it.
    #[test]
    fn factored_bound_holds_for_rational_pieces() {
        let mut next = crate::testing::uniform(0x0DDB_A11C_AFE0_F00Du64);
        let (mut short, mut accepted) = (0, 0);
        for round in 0..400 {
            let degree = 2 + round % 5;
            let points: Vec<Homogeneous<DVec2>> = (0..=degree)
                .map(|_| Homogeneous::new(DVec2::new(next(), next()) * 500.0, 5f64.powf(next())))
                .collect();
            let Some((t0, t1)) = piece_range(&mut next, round % 2 == 0) else {
                continue;
            };
            let (parts, a, z, exact): (_, DVec2, _, _) = piece_and_deviation(&points, t0, t1);
            refuses_below(&parts, a, z, exact, &format!("rational, degree {degree}"));
            if round % 2 == 0 {
                short += 1;
                accepted += factored_within(&parts, a, z, exact * 1.3) as usize;
            }
        }
        assert!(
            accepted * 10 >= short * 9,
            "{accepted} of {short} short pieces accepted"
        );
    }

    /// Two pieces' control points at once are each piece's own, to the bit.
    #[test]
    fn paired_pieces_are_each_pieces_own() {
        let mut next = crate::testing::uniform(0x9A12_5EED_0001_0002u64);
        for degree in 2..=9 {
            let points: Vec<DVec3> = (0..=degree)
                .map(|_| DVec3::new(next(), next(), next()) * 500.0)
                .collect();
            let mut ts: Vec<f64> = (0..3).map(|_| (next() + 1.0) * 0.45 + 0.05).collect();
            ts.sort_by(f64::total_cmp);
            let (mut pa, mut pb, mut one) = (Vec::new(), Vec::new(), Vec::new());
            let (za, zb) = piece_polygons2(&points, (ts[0], ts[1]), (ts[1], ts[2]), &mut pa, &mut pb);
            assert_eq!(za, piece_polygon(&points, ts[0], ts[1], &mut one));
            assert_eq!(pa, one);
            assert_eq!(zb, piece_polygon(&points, ts[1], ts[2], &mut one));
            assert_eq!(pb, one);
        }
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
