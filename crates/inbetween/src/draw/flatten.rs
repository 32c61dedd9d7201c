//! Adaptive flattening with a guaranteed tolerance.
//!
//! For a cubic the distance between a short piece of parameter length `h` and its chord
//! is about `h² |Q''⊥| / 8`, where `Q''⊥` is the part of `Q''` across the curve, so the
//! fewest segments that honour a tolerance `τ` follow the density
//! `g(t) = √(|Q''⊥(t)| / 8τ)` (in arc length, `√(|κ| / 8τ) ds`). The flattener places
//! `⌈∫g⌉` vertices at equal steps of the integral, aiming a little inside `τ` to leave
//! room for the approximation, then proves every piece within `τ` and cuts any piece
//! that really exceeds it into parts that are tested the same way. The tolerance is
//! therefore guaranteed, and the count stays close to the asymptotic optimum.
//!
//! * **Placement.** For a parabola (every piece of a TrueType outline is one) the
//!   integral has a closed form up to one special function, inverted by R. Levien's
//!   approximation (`Parabola`): no cells. Other cubics sample `g` at the ends of
//!   4 to 32 cells, take it as linear within each and invert the piecewise-quadratic
//!   integral, aiming at `0.9 τ`. A parabola whose speed varies so little that equal
//!   steps of `t` need no more pieces is drawn at equal steps instead, its tolerance
//!   proven once for all pieces by a bound on the slowest (`uniform_count`): no closed
//!   form, no test per piece.
//! * **Proof.** In the plane, `Q - chord = (t - t0)(t - t1) W(t)` with `W` linear, which
//!   bounds a piece's distance to its chord from the power form alone, without a
//!   division or a root and exactly for a parabola (`chord_bound_holds`); the pieces it
//!   cannot prove get the largest distance itself (the roots of a quadratic), and pieces
//!   whose curve runs past the chord's ends (cusps, needle-sharp turns) the exact test of
//!   their control points. Values of more components use a bound from the pieces'
//!   control points (`cheap_bound_holds`).
//! * **Vectors.** The placement only has to be good, not exact, so on x86-64 processors
//!   with AVX2 and FMA the density and the vertices are computed in `f32` from the
//!   reciprocal and reciprocal-square-root estimates, while the points and the tests
//!   stay in `f64`, four per vector. Plane cubics that take cells go through a one-pass
//!   kernel (`one_pass`, up to 1,024 pieces): each cell writes its data over its
//!   vertices' slots, every vertex is placed eight at a time whatever its cell, then
//!   all are evaluated and proven four at a time; a piece that fails is halved and both
//!   halves tested in the same vectors. Curves it declines (a half fails, more pieces,
//!   other dimensions) take batches of 48 pieces, with cells of up to 16 vertices placed
//!   a fixed number of vectors per cell, and the scalar repair where a half fails. With
//!   AVX-512F and AVX-512VL as well, the one-pass kernel is `avx512`'s, sixteen vertices
//!   and eight pieces at a time; and a parabola's plan takes its end inverses from
//!   14-bit `f64` estimates in 128-bit vectors (`inverse_j_vl`), a shorter chain than
//!   the `f32` one.
//!   A parabola's pieces are proven in one loop (`avx2::evaluate_and_prove`, pass or
//!   fail: a curve with a failing piece takes the batch); where its cubic coefficient
//!   is negligible (outline quadratics, elevated) by `Poly4::parabola_bound4`, the
//!   chord-error bound with that coefficient's terms taken into the tolerance once per
//!   curve.
//! * **Runs.** A path or a spline is flattened as a run (`flatten_path`,
//!   `Flatten::flatten_run_into`): each cubic is planned (its floor, flat test,
//!   parabola or cells) before the one before it is drawn, so the chains of roots and
//!   divisions of short curves overlap. On AVX2 (without AVX-512) the plane cubics of
//!   a run are planned four at a time, one per lane (`plan_fronts4`:
//!   `avx2::plane_fronts4` for `f64`, `Parabola::new4` for other plane types), with the
//!   same operations as one curve's plan, so the same vertices: a parabola's plan is a
//!   chain of roots and divisions too long for the processor to overlap with the next
//!   curve's, and in lanes four take the time of one. Splines of quadratics and cubics
//!   (B-splines, interpolating splines) convert their segments to cubics for the run.
//! * **Other curve types.** Bezier curves of degree four and more and NURBS (through
//!   their rational Bezier segments) take the same density placement and a proof from
//!   each piece's own control points (`high_degree`); circles and sines have closed
//!   forms (`closed_form`). Only closures ([`FnCurve`](crate::FnCurve)) have no proof:
//!   [`flatten_sampled`] measures them.

use crate::curve::{Curve, Differentiable};
use crate::curves::{Bezier, CubicBez, CubicHermite, CubicPoly, Line, Polynomial, QuadBez};
use crate::spline::{BSpline, Nurbs, Spline};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::Polyline;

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

    /// [`flatten_into`](Flatten::flatten_into) on each of `segments` in turn, segment
    /// `i` mapped by `map(i) = (offset, scale)` (the curves of a path or a spline, each
    /// starting where the one before ends). Curves that can work ahead override it: the
    /// cubic flattener plans the next curve (its floor, flat test and parabola
    /// placement) while it draws this one, so their long chains of square roots and
    /// divisions overlap.
    fn flatten_run_into<F>(
        segments: &[Self],
        tolerance: <Self::Point as Vector>::Scalar,
        map: F,
        out: &mut Polyline<Self::Point>,
    ) where
        Self: Sized,
        F: Fn(usize) -> (<Self::Point as Vector>::Scalar, <Self::Point as Vector>::Scalar),
    {
        for (i, segment) in segments.iter().enumerate() {
            let (offset, scale) = map(i);
            segment.flatten_into(tolerance, offset, scale, out);
        }
    }
}

/// Flattens `curve` to a polyline whose maximum distance from the curve is at most
/// `tolerance`.
///
/// A tolerance too small to resolve at the curve's coordinates (for cubics, below
/// `1024 ε` of `f64`, 2.3·10⁻¹³, times the largest control-point coordinate, plus twice
/// the rounding of the vertices to `f32` for `f32` curves, about `1.4 ε` of `f32` in the
/// plane) is raised to that floor, as are zero and NaN; the floor is relative, so a curve a nanometre
/// across flattens to a tolerance of `10⁻²⁰` as a metre-sized one does to `10⁻¹¹`. For
/// `f32` curves the pieces are proven in `f64` within the tolerance less that rounding,
/// so the rounded vertices honour it too.
///
/// ```
/// use inbetween::{CubicBez, draw};
/// use glam::DVec2;
/// let q = CubicBez::new(DVec2::ZERO, DVec2::new(0.0, 100.0), DVec2::new(100.0, 100.0), DVec2::new(100.0, 0.0));
/// let p = draw::flatten(&q, 0.1);
/// assert!(draw::deviation(&q, &p).distance <= 0.1);
/// ```
pub fn flatten<C: Flatten>(curve: &C, tolerance: <C::Point as Vector>::Scalar) -> Polyline<C::Point> {
    // Room for 32 vertices from the start, so that a short curve (an outline piece)
    // allocates each vector once instead of growing it: 1.8× faster on the glyph
    // outlines at 0.1.
    let mut out = Polyline {
        points: Vec::with_capacity(32),
        params: Vec::with_capacity(32),
    };
    flatten_to(curve, tolerance, &mut out);
    out
}

/// [`flatten`] into an existing polyline, replacing its contents and reusing its
/// allocations (for flattening many curves in a loop).
///
/// ```
/// use inbetween::{CubicBez, draw};
/// use glam::DVec2;
/// let mut out = draw::Polyline { points: Vec::new(), params: Vec::new() };
/// for k in 1..4 {
///     let h = 50.0 * k as f64;
///     let q = CubicBez::new(DVec2::ZERO, DVec2::new(0.0, h), DVec2::new(100.0, h), DVec2::new(100.0, 0.0));
///     draw::flatten_to(&q, 0.1, &mut out);
///     assert!(draw::deviation(&q, &out).distance <= 0.1);
/// }
/// ```
pub fn flatten_to<C: Flatten>(
    curve: &C,
    tolerance: <C::Point as Vector>::Scalar,
    out: &mut Polyline<C::Point>,
) {
    let (a, b) = curve.domain();
    out.points.clear();
    out.params.clear();
    out.points.push(curve.eval(a));
    out.params.push(a);
    // Positive (zero and NaN become the smallest normal number); each flattener raises it
    // to what its curve's coordinates can resolve.
    let tol = tolerance
        .abs()
        .max(<C::Point as Vector>::Scalar::min_positive_value());
    curve.flatten_into(tol, a, b - a, out);
}

/// Flattens a path, the curves `segments` end to end (each starting where the one before
/// ends, as the pieces of an outline), to one polyline within `tolerance` of every
/// curve; segment `i`'s parameter `u` becomes `i + u` in `params`. The same vertices as
/// flattening each curve with [`flatten`] and joining the polylines, but cubics are
/// planned one ahead (see [`Flatten::flatten_run_into`]), which is faster for short
/// curves such as glyph outlines. An empty slice gives an empty polyline.
///
/// ```
/// use inbetween::{CubicBez, draw};
/// use glam::DVec2;
/// let at = DVec2::new;
/// let path = [
///     CubicBez::new(at(0.0, 0.0), at(0.0, 50.0), at(50.0, 100.0), at(100.0, 100.0)),
///     CubicBez::new(at(100.0, 100.0), at(150.0, 100.0), at(200.0, 50.0), at(200.0, 0.0)),
/// ];
/// let p = draw::flatten_path(&path, 0.1);
/// assert_eq!(p.points.last(), Some(&at(200.0, 0.0)));
/// assert_eq!(p.params.last(), Some(&2.0));
/// for (i, c) in path.iter().enumerate() {
///     // The vertices of segment i, its parameters shifted back to [0, 1].
///     let own: Vec<usize> = (0..p.params.len()).filter(|&k| p.params[k] >= i as f64 && p.params[k] <= (i + 1) as f64).collect();
///     let piece = draw::Polyline {
///         points: own.iter().map(|&k| p.points[k]).collect(),
///         params: own.iter().map(|&k| p.params[k] - i as f64).collect(),
///     };
///     assert!(draw::deviation(c, &piece).distance <= 0.1);
/// }
/// ```
pub fn flatten_path<C: Flatten>(
    segments: &[C],
    tolerance: <C::Point as Vector>::Scalar,
) -> Polyline<C::Point> {
    let mut out = Polyline::default();
    flatten_path_to(segments, tolerance, &mut out);
    out
}

/// [`flatten_path`] into an existing polyline, replacing its contents and reusing its
/// allocations.
pub fn flatten_path_to<C: Flatten>(
    segments: &[C],
    tolerance: <C::Point as Vector>::Scalar,
    out: &mut Polyline<C::Point>,
) {
    out.points.clear();
    out.params.clear();
    let Some(first) = segments.first() else {
        return;
    };
    out.points.push(first.eval(first.domain().0));
    out.params.push(<C::Point as Vector>::Scalar::ZERO);
    let tol = tolerance
        .abs()
        .max(<C::Point as Vector>::Scalar::min_positive_value());
    let one = <C::Point as Vector>::Scalar::ONE;
    C::flatten_run_into(
        segments,
        tol,
        |i| (<C::Point as Vector>::Scalar::from_usize(i), one),
        out,
    );
}

/// The most cells a cubic's parameter range is cut into for its density.
const MAX_CELLS: usize = 32;

/// `1/n` for the cell counts (a load instead of a division).
const CELL_WIDTH: [f64; MAX_CELLS + 1] = {
    let mut width = [0.0; MAX_CELLS + 1];
    let mut n = 1;
    while n <= MAX_CELLS {
        width[n] = 1.0 / n as f64;
        n += 1;
    }
    width
};

/// The vertices of the density cells aim at this share of the tolerance (deviation
/// grows with the square of the spacing), leaving room for the density's
/// approximation. A piece the bound cannot prove costs a branch and the exact test, one
/// that fails a halving. Measured on 2,000 random cubics at 0.1 with the one-pass
/// kernel: 0.95 gives 1.056× the optimum at 337 ns a curve, 0.90 gives 1.076× at
/// 300 ns, 0.80 gives 1.134× at 288 ns (on an AMD Zen 3 with the AVX2 one-pass kernel:
/// 0.94 takes 3 % longer than 0.90 for 1.6 % fewer segments, 0.86 1 % less time for 2 %
/// more). (Outline pieces are parabolas, placed in
/// closed form at `PARABOLA_AIM`.)
const AIM: f64 = 0.90;

/// Pieces are evaluated and tested this many at a time, in structure-of-arrays form
/// (48 measured 3 % faster than 32; with `WIDE` a batch then fills the 64-bit masks).
const CHUNK: usize = 48;

/// Cells of up to this many vertices are placed in one go, a fixed number of vectors
/// per curve (no branch on each cell's count).
const WIDE: usize = 16;

/// The most pieces a batch holds: a cell of up to `WIDE` vertices is queued whole while
/// fewer than `CHUNK` wait, so a batch may run up to `WIDE - 1` past `CHUNK`.
const FULL: usize = CHUNK + WIDE - 1;

/// Slots of a batch: the previous vertex, up to `FULL` new ones, and room for the last
/// vector of four lanes to run past them.
const SLOTS: usize = FULL + 5;

impl<P: Vector> Flatten for CubicBez<P> {
    /// The cubic flattener.
    ///
    /// The fewest segments follow the density `ρ(t) = √(|Q''⊥| / 8τ)` (the part of
    /// `Q''` across the tangent). A parabola (`|3a| ≤ |b|/1024` in the power form) has
    /// its vertices in closed form at equal steps of `∫ρ` (see `Parabola`),
    /// aiming at `0.98 τ` (in the plane), or at equal steps of `t` where its speed varies
    /// so little that they need no more pieces (all of them proven at once by a bound on
    /// the slowest, so untested); otherwise `ρ` is sampled
    /// at the ends of up to 32 cells (one per four segments of Wang's uniform count
    /// `√(max|Q''| / 8τ)`), taken as linear within each cell, and the vertices placed at
    /// equal steps of its integral (the inverse of a quadratic within a cell), aiming at
    /// `0.9 τ`. Every piece is then proven within the tolerance in structure-of-arrays
    /// `f64` (AVX2 and FMA intrinsics for plane curves where the processor has them: the
    /// plane cell curves of up to 1,024 pieces in one pass, four pieces at a time, or
    /// eight with AVX-512F; the others 48 pieces at a time): in the plane by the
    /// chord-error bound of
    /// `chord_bound_holds` and, where it cannot decide, the largest distance in closed
    /// form; for more components by the control-point bound of `cheap_bound_holds`.
    /// Pieces neither proves get the exact deviation of their control points, and
    /// those that exceed the tolerance are halved (plane curves, in the same vectors)
    /// or cut into `⌈√(deviation / 0.9τ)⌉` parts until they pass.
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                let wide = std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512vl");
                // SAFETY: the CPU supports AVX2 and FMA (and AVX-512F where `wide`),
                // checked just above.
                unsafe { flatten_cubic_avx2(self, tol, offset, scale, out, wide) };
                return;
            }
        }
        flatten_cubic(self, tol, offset, scale, out, false, false);
    }

    /// The cubics in turn, each planned (`plan_cubic`) while the one before is drawn.
    fn flatten_run_into<F>(segments: &[Self], tol: P::Scalar, map: F, out: &mut Polyline<P>)
    where
        F: Fn(usize) -> (P::Scalar, P::Scalar),
    {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                let wide = std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512vl");
                // SAFETY: the CPU supports AVX2 and FMA (and AVX-512F where `wide`),
                // checked just above.
                unsafe { flatten_cubic_run_avx2(segments, tol, &map, out, wide) };
                return;
            }
        }
        flatten_cubic_run(segments, tol, &map, out, false, false);
    }
}

/// Coordinates whose size is outside `[2⁻⁴⁰⁰, 2⁴⁰⁰]` (about `4·10⁻¹²¹` to `3·10¹²⁰`) are
/// flattened scaled by a power of two into `[1, 2)`: the flattener's squares and
/// products of coordinates (its flat test, density and bounds) would overflow or
/// underflow `f64` beyond them. Only `f64` curves reach them.
const EXTREME: f64 = 2.5822498780869086e120; // 2^400

/// For a curve whose largest coordinate is `size`: the power of two that brings it into
/// `[1, 2)` (or as near as a normal factor allows), where `size` is finite and outside
/// `[1/EXTREME, EXTREME]`.
#[inline(always)]
pub(crate) fn extreme_factor(size: f64) -> Option<f64> {
    if !(size > EXTREME || (size < 1.0 / EXTREME && size > 0.0)) || !size.is_finite() {
        return None;
    }
    // 2^-e for size in [2^e, 2^(e+1)), exact (e is within ±1074; the factor stays normal).
    let e = (size.log2().floor() as i32).max(-1000);
    Some(2f64.powi(-e))
}

/// The largest absolute coordinate of the control points (a NaN coordinate is skipped,
/// as `f64::max` skips it).
#[inline(always)]
fn size_of<P: Vector>(curve: &CubicBez<P>) -> f64 {
    curve.points().iter().fold(0.0f64, |m, p| {
        (0..P::DIM).fold(m, |m, d| m.max(p.component(d).to_f64().abs()))
    })
}

/// `curve.flatten_into` for an extreme curve (`Front::Extreme`): the same curve scaled by
/// a power of two into range (so the scaling and its undoing are exact) at the tolerance
/// scaled alike, its vertices scaled back, the last one the curve's end exactly.
#[cold]
#[inline(never)]
fn flatten_scaled<P: Vector>(
    curve: &CubicBez<P>,
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
) {
    let factor = P::Scalar::from_f64(extreme_factor(size_of(curve)).expect("an extreme curve"));
    let scaled = CubicBez::new(
        curve.p0 * factor,
        curve.p1 * factor,
        curve.p2 * factor,
        curve.p3 * factor,
    );
    let start = out.points.len();
    let tol = (tol * factor).max(P::Scalar::min_positive_value());
    scaled.flatten_into(tol, offset, scale, out);
    scale_back(out, start, factor, curve.p3);
}

/// Undoes the scaling by `factor` of the vertices appended from `start` (exact for a
/// power of two), the last one set to the curve's own `end`.
pub(super) fn scale_back<P: Vector>(out: &mut Polyline<P>, start: usize, factor: P::Scalar, end: P) {
    let back = P::Scalar::ONE / factor;
    for p in &mut out.points[start..] {
        *p = *p * back;
    }
    if let Some(last) = out.points.last_mut() {
        *last = end;
    }
}

/// [`flatten_cubic_run`] compiled for AVX2 and FMA (`wide`: the processor has AVX-512F
/// too, for the one-pass kernel of `avx512`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn flatten_cubic_run_avx2<P: Vector, F: Fn(usize) -> (P::Scalar, P::Scalar)>(
    segments: &[CubicBez<P>],
    tol: P::Scalar,
    map: &F,
    out: &mut Polyline<P>,
    wide: bool,
) {
    flatten_cubic_run(segments, tol, map, out, true, wide);
}

/// A run of cubics, the next one planned before this one is drawn (its plan does not
/// depend on the output, so the processor works on both at once).
#[inline(always)]
fn flatten_cubic_run<P: Vector, F: Fn(usize) -> (P::Scalar, P::Scalar)>(
    segments: &[CubicBez<P>],
    tol: P::Scalar,
    map: &F,
    out: &mut Polyline<P>,
    simd: bool,
    wide: bool,
) {
    if segments.is_empty() {
        return;
    }
    // Two sets of cells, this curve's and the next one's, in turn.
    let mut buffers = [Cells::new(), Cells::new()];
    let (one, other) = buffers.split_at_mut(1);
    let (mut cells, mut cells_ahead) = (&mut one[0], &mut other[0]);
    // The fronts of four curves at a time, where the parabolas are planned in lanes.
    let mut group = [None; 4];
    let mut ahead = plan_in_run(segments, 0, tol, (simd, wide), &mut group, cells_ahead);
    for (i, segment) in segments.iter().enumerate() {
        let front = ahead;
        std::mem::swap(&mut cells, &mut cells_ahead);
        if i + 1 < segments.len() {
            ahead = plan_in_run(segments, i + 1, tol, (simd, wide), &mut group, cells_ahead);
        }
        let (offset, scale) = map(i);
        draw_cubic(segment, front, cells, offset, scale, out, simd, wide);
    }
}

/// `plan_cubic` for curve `i` of a run (`i < segments.len()`): on processors with AVX2
/// and FMA but not AVX-512 (`wide`), plane curves take their fronts from `group`,
/// filled four curves at a time by `plan_fronts4` when `i` is a multiple of four.
#[inline(always)]
fn plan_in_run<P: Vector>(
    segments: &[CubicBez<P>],
    i: usize,
    tol: P::Scalar,
    (simd, wide): (bool, bool),
    group: &mut [Option<Front<P>>; 4],
    cells: &mut Cells,
) -> Front<P> {
    // (The lanes exist only on x86-64; elsewhere every curve takes `plan_cubic`.)
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (i, &group);
    #[cfg(target_arch = "x86_64")]
    if simd && !wide && P::DIM == 2 {
        if i.is_multiple_of(4) {
            // SAFETY: `simd` is set only where the processor has AVX2 and FMA.
            *group = unsafe { plan_fronts4(&segments[i..], tol) };
        }
        // (Every curve of the group has its front.)
        let front = group[i % 4].take().unwrap_or(Front::Cells(tol));
        if let Front::Cells(tol) = front {
            plan_cells(&segments[i], tol, simd, cells);
        }
        return front;
    }
    plan_cubic(&segments[i], tol, simd, wide, cells)
}

/// [`flatten_cubic`] compiled for AVX2 and FMA (four `f64` lanes in the evaluation and
/// tests; the plane batch written with intrinsics; `wide`: the processor has AVX-512F
/// too, for the one-pass kernel of `avx512`). The rest of the flattener is not compiled
/// for AVX-512: its plans are chains of scalar roots and divisions, which the lower
/// clock of 512-bit arithmetic slows (measured 20 % on such a chain).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn flatten_cubic_avx2<P: Vector>(
    curve: &CubicBez<P>,
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
    wide: bool,
) {
    flatten_cubic(curve, tol, offset, scale, out, true, wide);
}

/// The body of the cubic flattener (see the [`Flatten`] implementation of [`CubicBez`]);
/// `simd`: the processor has AVX2 and FMA, `wide`: AVX-512F too (checked by the caller).
#[inline(always)]
fn flatten_cubic<P: Vector>(
    this: &CubicBez<P>,
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
    simd: bool,
    wide: bool,
) {
    match plan_front(this, tol, simd, wide) {
        // (The cells are kept per thread: a new `Cells` would clear 640 bytes a curve.)
        Front::Cells(tol) => PLANNED.with_borrow_mut(|cells| {
            #[cfg(target_arch = "x86_64")]
            if simd {
                // SAFETY: `simd` is set only where the processor has AVX2 and FMA.
                return unsafe { cells_avx2(this, tol, cells, (offset, scale), out, wide) };
            }
            plan_cells(this, tol, simd, cells);
            draw_cubic(this, Front::Cells(tol), cells, offset, scale, out, simd, wide);
        }),
        front => draw_cubic(this, front, &NO_CELLS, offset, scale, out, simd, wide),
    }
}

/// The cells and the drawing of a cubic in `flatten_cubic`, compiled for AVX2 and FMA
/// (a closure, as the one that lends the cells, does not take its caller's target
/// features).
///
/// # Safety
/// The processor must have AVX2 and FMA (and AVX-512F where `wide`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn cells_avx2<P: Vector>(
    this: &CubicBez<P>,
    tol: P::Scalar,
    cells: &mut Cells,
    (offset, scale): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    wide: bool,
) {
    plan_cells(this, tol, true, cells);
    draw_cubic(this, Front::Cells(tol), cells, offset, scale, out, true, wide);
}

/// What a cubic's flattening decides before its first vertex (`plan_cubic`), so that a
/// run of curves can plan the next while it draws this one.
#[derive(Clone, Copy)]
enum Front<P: Vector> {
    /// Within the tolerance of its chord: one segment.
    Flat,
    /// Nearly a parabola (plane curves): vertices in closed form, at the tolerance
    /// raised to its floor.
    Parabola(Parabola, P::Scalar),
    /// The density cells, at the tolerance raised to its floor.
    Cells(P::Scalar),
    /// Coordinates beyond `EXTREME` or below its reciprocal: flattened scaled
    /// (`flatten_scaled`) at the tolerance asked for.
    Extreme(P::Scalar),
}

/// The first half of the cubic flattener: the tolerance raised to what the curve's
/// coordinates resolve, the flat test, and the parabola's placement where it applies.
#[inline(always)]
fn plan_cubic<P: Vector>(
    this: &CubicBez<P>,
    tol: P::Scalar,
    simd: bool,
    wide: bool,
    cells: &mut Cells,
) -> Front<P> {
    let front = plan_front(this, tol, simd, wide);
    if let Front::Cells(tol) = front {
        plan_cells(this, tol, simd, cells);
    }
    front
}

/// `plan_cubic` short of the cells.
#[inline(always)]
fn plan_front<P: Vector>(this: &CubicBez<P>, tol: P::Scalar, simd: bool, wide: bool) -> Front<P> {
    // (The flags choose x86-64 kernels; elsewhere the portable plan runs.)
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (simd, wide);
    let tol = match plan_flat(this, tol) {
        Ok(front) => return front,
        Err(tol) => tol,
    };
    if P::DIM == 2 {
        let coef = [power_form(this, 0), power_form(this, 1)];
        let f = |k: usize| [coef[0][k], coef[1][k]];
        let parabola = {
            #[cfg(target_arch = "x86_64")]
            {
                if wide {
                    // SAFETY: `wide` is set only where the processor has AVX-512F,
                    // AVX-512VL, AVX2 and FMA.
                    unsafe { Parabola::new_avx512vl(f(0), f(1), f(2), tol.to_f64()) }
                } else if simd {
                    // SAFETY: `simd` is set only where the processor has AVX2 and FMA.
                    unsafe { Parabola::new_avx2(f(0), f(1), f(2), tol.to_f64()) }
                } else {
                    Parabola::new(f(0), f(1), f(2), tol.to_f64())
                }
            }
            #[cfg(not(target_arch = "x86_64"))]
            Parabola::new(f(0), f(1), f(2), tol.to_f64())
        };
        if let Some(parabola) = parabola {
            return Front::Parabola(parabola, tol);
        }
    }
    Front::Cells(tol)
}

/// The fronts of four plane cubics of a run (`plan_front` for each, fewer where the run
/// ends), their parabolas planned together in the four lanes of `Parabola::new4` (a
/// plan is a chain of roots and divisions too long for the processor to overlap with
/// the next curve's; in lanes, four take the time of one). The same fronts, to the bit,
/// as `plan_front` on processors with AVX2 and FMA but not AVX-512.
///
/// # Safety
/// The processor must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn plan_fronts4<P: Vector>(curves: &[CubicBez<P>], tol: P::Scalar) -> [Option<Front<P>>; 4] {
    debug_assert!(P::DIM == 2);
    let mut fronts = [None; 4];
    if std::any::TypeId::of::<P>() == std::any::TypeId::of::<glam::DVec2>() {
        // SAFETY: `P` is `DVec2` (so `P::Scalar` is `f64`, and the fronts the same type);
        // the processor has AVX2 and FMA (this function's condition).
        unsafe {
            let curves = &*(curves as *const [CubicBez<P>] as *const [CubicBez<glam::DVec2>]);
            let fronts =
                &mut *(&mut fronts as *mut [Option<Front<P>>; 4]).cast::<[Option<Front<glam::DVec2>>; 4]>();
            avx2::plane_fronts4(curves, tol.to_f64(), fronts);
        }
        return fronts;
    }
    let mut coefs = [[[0.0; 4]; 2]; 4];
    let mut tols = [1.0; 4];
    let mut open = [false; 4];
    for (lane, curve) in curves.iter().take(4).enumerate() {
        match plan_flat(curve, tol) {
            Ok(front) => fronts[lane] = Some(front),
            Err(tol) => {
                coefs[lane] = [power_form(curve, 0), power_form(curve, 1)];
                tols[lane] = tol.to_f64();
                open[lane] = true;
                fronts[lane] = Some(Front::Cells(tol));
            }
        }
    }
    if open.contains(&true) {
        // SAFETY: the processor has AVX2 and FMA (this function's condition).
        let parabolas = unsafe { Parabola::new4(&coefs, tols) };
        for lane in 0..4 {
            if let (true, Some(Front::Cells(tol)), Some(parabola)) =
                (open[lane], fronts[lane], parabolas[lane])
            {
                fronts[lane] = Some(Front::Parabola(parabola, tol));
            }
        }
    }
    fronts
}

/// The start of `plan_front`: the tolerance raised to what the curve's coordinates
/// resolve, and the flat test (`Ok(Front::Flat)`; otherwise `Err` with the tolerance).
#[inline(always)]
fn plan_flat<P: Vector>(this: &CubicBez<P>, tol: P::Scalar) -> Result<Front<P>, P::Scalar> {
    // Within a few dozen ε (of f64, in which the flattener computes) times the largest
    // coordinate the rounding of the points and of the tests is of the order of the
    // tolerance: it cannot be proven there (and pieces would be cut without end), so the
    // tolerance is raised to a floor of 1024 ε times it (2.3·10⁻¹³), where the rounding
    // is a small part of it. Vertices of a narrower scalar type (f32) are
    // rounded to it on output, each coordinate by at most half a unit in the last place
    // (`ε/2` of it), so a vertex moves by up to `√D ε/2` times the largest coordinate and
    // a segment with it: the pieces are proven within the tolerance less that, and the
    // floor includes twice it.
    let size = size_of(this);
    // Outside [2⁻⁴⁰⁰, 2⁴⁰⁰] (`EXTREME`, as the lanes of `plane_fronts4` decide it too);
    // zero (a point) and non-finite sizes are not.
    if extreme_factor(size).is_some() {
        return Ok(Front::Extreme(tol));
    }
    let narrow = P::Scalar::epsilon().to_f64();
    let rounding = if narrow > f64::EPSILON {
        (P::DIM as f64).sqrt() * 0.5 * narrow * size
    } else {
        0.0
    };
    let floor = 1024.0 * f64::EPSILON * size + 2.0 * rounding;
    let tol = P::Scalar::from_f64(tol.to_f64().max(floor) - rounding);
    if flat_within(this, tol) {
        return Ok(Front::Flat);
    }
    Err(tol)
}

/// The second half of the cubic flattener: the vertices as `front` planned them
/// (`simd`: the processor has AVX2 and FMA, `wide`: AVX-512F too).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn draw_cubic<P: Vector>(
    this: &CubicBez<P>,
    front: Front<P>,
    cells: &Cells,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
    simd: bool,
    wide: bool,
) {
    let tol = match front {
        Front::Extreme(tol) => return flatten_scaled(this, tol, offset, scale, out),
        Front::Flat => {
            // One segment is enough (straight pieces of outlines, short curves).
            out.points.push(this.p3);
            out.params.push(offset + scale);
            return;
        }
        Front::Parabola(parabola, tol) => {
            // (Computed again rather than kept in the front: a smaller front is cheaper to
            // move through a run than the sixteen operations.)
            let coef = [power_form(this, 0), power_form(this, 1)];
            if parabola.is_uniform() {
                draw_uniform(this, &parabola, &coef, (offset, scale), out, simd);
                return;
            }
            #[cfg(target_arch = "x86_64")]
            if simd && parabola_in_one_pass(this, &parabola, &coef, tol, offset, scale, out) {
                return;
            }
            // (`coef` serves the one-pass path, on x86-64.)
            let _ = coef;
            place_parabola(this, &parabola, cubic_parts(this, tol, offset, scale), out, simd);
            return;
        }
        Front::Cells(tol) => tol,
    };
    let parts = cubic_parts(this, tol, offset, scale);
    let Cells {
        n,
        width,
        ref rho,
        ref cumulative,
        total,
    } = *cells;
    // At least one piece, also for a non-finite total (NaN control points).
    let count = (total.ceil().clamp(1.0, 1e7) as usize).max(1);
    // Room for the pieces that fail their test and are cut (a few per hundred), so a
    // repair does not reallocate and copy the polyline.
    let room = count + count / 16 + 8;
    out.points.reserve(room);
    out.params.reserve(room);
    let step = total / count as f64;
    let inv_step = if total > 0.0 { count as f64 / total } else { 0.0 };
    #[cfg(target_arch = "x86_64")]
    if P::DIM == 2 && simd {
        let drawn = if wide {
            draw_wide(this, cells, count, tol, (offset, scale), out)
        } else {
            one_pass_enabled() && draw_one_pass(this, cells, count, tol, (offset, scale), out)
        };
        if drawn {
            return;
        }
    }
    let _ = wide;
    let plan = Plan {
        n,
        width,
        rho,
        cumulative,
        count,
        step,
        inv_step,
    };
    match P::DIM {
        1 => place::<P, 1>(this, &plan, parts, out, simd),
        2 => place::<P, 2>(this, &plan, parts, out, simd),
        3 => place::<P, 3>(this, &plan, parts, out, simd),
        4 => place::<P, 4>(this, &plan, parts, out, simd),
        _ => place::<P, 0>(this, &plan, parts, out, simd),
    }
}

/// A cubic's density cells (`plan_cells`), kept by the caller so that a run of curves
/// can plan the next while it draws this one.
struct Cells {
    n: usize,
    width: f64,
    /// `ρ` at the cells' ends, padded for the vector loops.
    rho: [f64; MAX_CELLS + 8],
    /// Its integral at the cells' ends, padded for the vector loops.
    cumulative: [f64; MAX_CELLS + 8],
    total: f64,
}

thread_local! {
    /// The cells of the curve being flattened (outside a run, which keeps its own).
    static PLANNED: std::cell::RefCell<Cells> = const { std::cell::RefCell::new(Cells::new()) };
}

/// The cells of a curve that has none (flat, or a parabola).
static NO_CELLS: Cells = Cells::new();

impl Cells {
    /// Empty cells (filled by `plan_cells`).
    const fn new() -> Self {
        Cells {
            n: 0,
            width: 0.0,
            rho: [0.0; MAX_CELLS + 8],
            cumulative: [0.0; MAX_CELLS + 8],
            total: 0.0,
        }
    }
}

/// The density cells of a cubic that is neither flat nor a parabola: their count (one
/// per four of Wang's segments), `ρ` at their ends and its integral.
#[inline(always)]
fn plan_cells<P: Vector>(this: &CubicBez<P>, tol: P::Scalar, simd: bool, cells: &mut Cells) {
    #[cfg(not(target_arch = "x86_64"))]
    let _ = simd;
    let zero = P::Scalar::ZERO;
    let Parts { q, a3, b2, a6, .. } = cubic_parts(this, tol, P::Scalar::ZERO, P::Scalar::ONE);
    let eight_tol = P::Scalar::from_f64(8.0) * tol;
    // One cell per four of Wang's segments, n = ⌈√(max|Q''| / 8τ) / 4⌉ =
    // ⌈(max|Q''|² / (128τ)²)^¼⌉, in f32 (only the cell count depends on it, and the
    // chain of square roots and divisions it replaces is every curve's first wait).
    let inv_128_tol = 1.0 / (128.0 * tol.to_f64());
    let wang2 = (a6 + b2).length_squared().max(b2.length_squared()).to_f64();
    let n = cell_count(wang2 * inv_128_tol * inv_128_tol);
    let width = CELL_WIDTH[n];
    let inv = 1.0 / (AIM * eight_tol.to_f64()).sqrt();
    // ρ at the cells' ends, in f64 (padded for the vector loop).
    let rho = &mut cells.rho;
    let done = {
        #[cfg(target_arch = "x86_64")]
        {
            if P::DIM == 2 && simd {
                let f = |v: P| [v.component(0).to_f64(), v.component(1).to_f64()];
                // SAFETY: `simd` is set only where the processor has AVX2 and FMA.
                unsafe { avx2::density([f(a3), f(b2), f(q.c)], n, width, inv, rho) };
                true
            } else {
                false
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        false
    };
    if !done {
        for (k, r) in rho.iter_mut().enumerate().take(n + 1) {
            let t = P::Scalar::from_f64(width * k as f64);
            let d1 = (a3 * t + b2) * t + q.c;
            let d2 = a6 * t + b2;
            let (s2, a2, dot) = (d1.length_squared(), d2.length_squared(), d1.dot(d2));
            let across2 = if s2 > zero { a2 - dot * dot / s2 } else { a2 };
            *r = across2.max(zero).sqrt().sqrt().to_f64() * inv;
        }
    }
    // Padded for the vector loops that read one cell past the last (the padding holds
    // values from an earlier curve, which they mask).
    let cumulative = &mut cells.cumulative;
    #[cfg(target_arch = "x86_64")]
    if simd {
        // SAFETY: `simd` is set only where the processor has AVX2 and FMA; `n <=
        // MAX_CELLS`.
        cells.total = unsafe { avx2::integrate(rho, n, width, cumulative) };
        (cells.n, cells.width) = (n, width);
        return;
    }
    cumulative[0] = 0.0;
    for k in 0..n {
        // The integral of the linear density over the cell.
        cumulative[k + 1] = cumulative[k] + (rho[k] + rho[k + 1]) * 0.5 * width;
    }
    cells.total = cumulative[n];
    (cells.n, cells.width) = (n, width);
}

/// `⌈x^¼⌉` clamped to `4..=MAX_CELLS` (`MAX_CELLS = 32`), or up to 5.7 % more (a
/// cell count), from the exponent and two leading mantissa bits of `x` in `f32` and a
/// table: a few integer operations where two square roots and a rounding were every
/// cell curve's first wait. The bucket `x` in `[2^e (1 + m/4), 2^e (1 + (m + 1)/4))`
/// takes the count for its end (at most 1.25 times its start, whose fourth root is
/// 1.057); NaN takes 4.
#[inline(always)]
fn cell_count(x: f64) -> usize {
    /// The counts for the buckets from `x = 2^8` (`x^¼ = 4`) to `2^20` (32), four per
    /// octave.
    const TABLE: [u8; 48] = {
        let mut table = [0u8; 48];
        let mut i = 0;
        while i < 48 {
            // The bucket's end is 2^(8 + q)·(5 + m)/4 (q = i / 4, m = i % 4): the smallest
            // n with 4n⁴ at or above 2^(8 + q)·(5 + m), in integers.
            let (q, m) = (i / 4, i % 4);
            let end = (1u64 << (8 + q)) * (5 + m as u64);
            let mut n = 4u64;
            while 4 * n * n * n * n < end {
                n += 1;
            }
            table[i] = n as u8;
            i += 1;
        }
        table
    };
    let bits = (x as f32).to_bits();
    // Bits 21.. are the exponent (biased by 127) and the two leading mantissa bits; 2^8
    // has exponent 135. Negative and NaN values (sign or all-ones exponent) and values
    // past 2^20 fall outside the table.
    let bucket = (bits >> 21) as i64 - (135 << 2);
    if bucket < 0 {
        4
    } else if bucket >= 48 {
        if x > 0.0 { MAX_CELLS } else { 4 }
    } else {
        TABLE[bucket as usize] as usize
    }
}

/// The cubic's power form and derivative coefficients for the batch.
#[inline(always)]
fn cubic_parts<P: Vector>(
    this: &CubicBez<P>,
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
) -> Parts<P> {
    // Power form: Q' = A t² + B t + C, Q'' = 2A t + B.
    let q = this.to_poly();
    Parts {
        q,
        a3: q.a * P::Scalar::from_f64(3.0),
        b2: q.b * P::Scalar::from_f64(2.0),
        a6: q.a * P::Scalar::from_f64(6.0),
        tol,
        offset,
        scale,
    }
}

/// Whether the whole cubic is within `tol` of its chord, by the cheap bound of
/// `cheap_bound_holds` on its own control points (`h = 1`, `Q'(0) = 3(P1 - P0)`,
/// `Q'(1) = 3(P3 - P2)`).
#[inline(always)]
fn flat_within<P: Vector>(c: &CubicBez<P>, tol: P::Scalar) -> bool {
    let f = |s: P::Scalar| s.to_f64();
    let chord = c.p3 - c.p0;
    let (v0, v1) = (
        (c.p1 - c.p0) * P::Scalar::from_f64(3.0),
        (c.p3 - c.p2) * P::Scalar::from_f64(3.0),
    );
    let l2 = f(chord.length_squared());
    let (e0, e1) = (f(chord.dot(v0)), f(chord.dot(v1)));
    let (x0, x1, opposite) = if P::DIM == 2 {
        let cross = |v: P| f(chord.component(0) * v.component(1) - chord.component(1) * v.component(0));
        let (s0, s1) = (cross(v0), cross(v1));
        (s0.abs(), s1.abs(), s0 * s1 > 0.0)
    } else {
        let root = |m: f64| (if m > 0.0 { m } else { 0.0 }).sqrt();
        (
            root(l2 * f(v0.length_squared()) - e0 * e0),
            root(l2 * f(v1.length_squared()) - e1 * e1),
            false,
        )
    };
    cheap_bound_holds(l2, e0, e1, x0, x1, opposite, f(tol) * f(tol))
}

/// Where a cubic's vertices go: the density cells and the integral's steps.
#[derive(Clone, Copy)]
struct Plan<'a> {
    n: usize,
    width: f64,
    rho: &'a [f64; MAX_CELLS + 8],
    cumulative: &'a [f64; MAX_CELLS + 8],
    count: usize,
    step: f64,
    inv_step: f64,
}

/// The cubic in the forms the batch needs, and the output mapping.
struct Parts<P: Vector> {
    q: CubicPoly<P>,
    a3: P,
    b2: P,
    a6: P,
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
}

/// The arrays of a batch and of the cell table, kept per thread so that a curve does
/// not clear kilobytes of stack before it starts (about a tenth of the time of a short
/// curve). Every slot a curve reads it has written first; nothing left from the previous
/// curve is used (slot 0 of the parameters is reset to the curve's start).
struct Scratch {
    t: [f64; SLOTS],
    x: [[f64; SLOTS]; 4],
    v: [[f64; SLOTS]; 4],
    ok: [bool; SLOTS],
    mid: [[f64; SLOTS]; 3],
    #[cfg(target_arch = "x86_64")]
    table: avx2::CellTable,
}

impl Scratch {
    /// The batch's arrays (for the tests, which build batches by hand).
    #[cfg(test)]
    fn arrays(&mut self) -> Arrays<'_> {
        let Scratch { t, x, v, ok, mid, .. } = self;
        Arrays { t, x, v, ok, mid }
    }

    const fn new() -> Self {
        Scratch {
            t: [0.0; SLOTS],
            x: [[0.0; SLOTS]; 4],
            v: [[0.0; SLOTS]; 4],
            ok: [false; SLOTS],
            mid: [[0.0; SLOTS]; 3],
            #[cfg(target_arch = "x86_64")]
            table: avx2::CellTable::new(),
        }
    }
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = const { std::cell::RefCell::new(Scratch::new()) };
}

/// Places the vertices (vertex `i` where the integral of the density reaches `i·step`)
/// and sends them through a batch of `D` components (`D = 0`: one by one).
#[inline(always)]
fn place<P: Vector, const D: usize>(
    this: &CubicBez<P>,
    plan: &Plan<'_>,
    parts: Parts<P>,
    out: &mut Polyline<P>,
    simd: bool,
) {
    SCRATCH.with_borrow_mut(|scratch| {
        #[cfg(target_arch = "x86_64")]
        if simd {
            // SAFETY: `simd` is set only where the processor has AVX2 and FMA.
            return unsafe { place_with_avx2::<P, D>(this, plan, parts, out, scratch) };
        }
        place_with::<P, D>(this, plan, parts, out, simd, scratch)
    });
}

/// [`place_with`] compiled for AVX2 and FMA (a closure, as `place`'s, does not take its
/// caller's target features).
///
/// # Safety
/// The processor must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn place_with_avx2<P: Vector, const D: usize>(
    this: &CubicBez<P>,
    plan: &Plan<'_>,
    parts: Parts<P>,
    out: &mut Polyline<P>,
    scratch: &mut Scratch,
) {
    place_with::<P, D>(this, plan, parts, out, true, scratch);
}

/// [`place`] with the batch's arrays in `scratch`.
#[inline(always)]
fn place_with<P: Vector, const D: usize>(
    this: &CubicBez<P>,
    plan: &Plan<'_>,
    parts: Parts<P>,
    out: &mut Polyline<P>,
    simd: bool,
    scratch: &mut Scratch,
) {
    let Plan {
        n,
        width: w,
        rho,
        cumulative,
        count,
        step,
        inv_step,
    } = *plan;
    let Scratch {
        t,
        x,
        v,
        ok,
        mid,
        #[cfg(target_arch = "x86_64")]
        table,
    } = scratch;
    let mut batch = Batch::<P, D>::new(this, parts, simd, Arrays { t, x, v, ok, mid });
    #[cfg(target_arch = "x86_64")]
    if simd {
        // SAFETY: `simd` is set only where the processor has AVX2 and FMA; `n <=
        // MAX_CELLS` and both arrays have `MAX_CELLS + 8` slots.
        let largest = unsafe { avx2::cell_table(rho, cumulative, n, w, inv_step, count, table) };
        // The same number of vectors for every cell of the curve (a branch-free loop);
        // cells with more vertices than `WIDE` go through `extend_cell`.
        let vectors = largest.clamp(1, WIDE).div_ceil(8);
        for k in 0..n {
            let take = table.take[k] as usize;
            if take <= WIDE {
                // SAFETY: as above; `len < CHUNK` between calls, so the vectors end
                // by slot `CHUNK + WIDE < SLOTS`.
                unsafe { avx2::place_row(table, k, vectors, batch.len + 1, batch.t) };
                batch.len += take;
                if batch.len >= CHUNK {
                    batch.process(None, out);
                }
            } else {
                batch.extend_cell(table.cell(k), take, out);
            }
        }
        batch.finish(this.p3, out);
        return;
    }
    // The portable path: cell by cell, with exact square roots and divisions.
    // 2σ = 2 (ρ1 - ρ0) / w with w = 1/n.
    let two_n = 2.0 * n as f64;
    // Vertices 1..=placed are queued; the last one, at t = 1, is the curve's end.
    let mut placed = 0;
    for k in 0..n {
        // (A cell without a vertex has `take = 0`: `extend_cell` then does nothing.)
        let last = ((cumulative[k + 1] * inv_step) as usize).min(count - 1);
        let take = last.saturating_sub(placed);
        // Within the cell the density is linear, ρ0 + σx, so the integral from the
        // cell's start is ρ0 x + σx²/2 and x = 2g / (ρ0 + √(ρ0² + 2σg)).
        let (r0, r1) = (rho[k], rho[k + 1]);
        let start = w * k as f64;
        batch.extend_cell(
            Cell {
                r0,
                sigma2: (r1 - r0) * two_n,
                start,
                end: start + w,
                g0: step * (placed + 1) as f64 - cumulative[k],
                step,
            },
            take,
            out,
        );
        placed += take;
    }
    batch.finish(this.p3, out);
}

/// The vertices `1..=count` of a (nearly) quadratic plane cubic at equal steps of `t`
/// (`Parabola::is_uniform`), evaluated from its power form `coef` and appended without
/// a test: [`uniform_count`] bounds every piece within the tolerance. The last vertex is
/// the curve's end.
#[inline(always)]
fn draw_uniform<P: Vector>(
    this: &CubicBez<P>,
    parabola: &Parabola,
    coef: &[[f64; 4]; 2],
    (offset, scale): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    simd: bool,
) {
    let n = parabola.count;
    #[cfg(target_arch = "x86_64")]
    if simd && std::any::TypeId::of::<P>() == std::any::TypeId::of::<glam::DVec2>() {
        // SAFETY: `P` is `DVec2` (so `P::Scalar` is `f64`), and the processor has AVX2 and
        // FMA (`simd`); `n >= 1`.
        unsafe {
            let out = &mut *(out as *mut Polyline<P>).cast::<Polyline<glam::DVec2>>();
            let end = glam::DVec2::new(this.p3.component(0).to_f64(), this.p3.component(1).to_f64());
            let map = (offset.to_f64(), scale.to_f64());
            avx2::draw_uniform_f64(out, coef, (n, parabola.step), end, map);
        }
        return;
    }
    let _ = simd;
    out.points.reserve(n);
    out.params.reserve(n);
    let [[ax, bx, cx, dx], [ay, by, cy, dy]] = *coef;
    let points = &mut out.points.spare_capacity_mut()[..n];
    let params = &mut out.params.spare_capacity_mut()[..n];
    for (i, (point, param)) in points.iter_mut().zip(params.iter_mut()).enumerate().take(n - 1) {
        let t = parabola.step * (i + 1) as f64;
        let x = ((ax * t + bx) * t + cx) * t + dx;
        let y = ((ay * t + by) * t + cy) * t + dy;
        point.write(
            P::ZERO
                .with_component(0, P::Scalar::from_f64(x))
                .with_component(1, P::Scalar::from_f64(y)),
        );
        param.write(offset + scale * P::Scalar::from_f64(t));
    }
    points[n - 1].write(this.p3);
    params[n - 1].write(offset + scale);
    // SAFETY: the first `n` spare slots of both vectors were written just above.
    unsafe {
        out.points.set_len(out.points.len() + n);
        out.params.set_len(out.params.len() + n);
    }
}

/// A (nearly) quadratic plane cubic of at most `CHUNK` pieces in one pass, without the
/// batch's bookkeeping: its vertices placed by `parabola`, evaluated and tested by the
/// vector kernel, and appended if every piece passes (returning `true`); otherwise
/// nothing is appended and the caller runs the batch, which repairs the pieces that
/// fail. (The one-pass path is most outline pieces at tolerances of 0.1 to 0.01.)
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn parabola_in_one_pass<P: Vector>(
    this: &CubicBez<P>,
    parabola: &Parabola,
    coef: &[[f64; 4]; 2],
    tol: P::Scalar,
    offset: P::Scalar,
    scale: P::Scalar,
    out: &mut Polyline<P>,
) -> bool {
    let count = parabola.count;
    if count > CHUNK {
        return false;
    }
    // SAFETY: the plane batch runs only where the processor has AVX2 and FMA. (The body
    // is a function of its own: a closure does not take its caller's target features.)
    SCRATCH.with_borrow_mut(|scratch| unsafe {
        parabola_one_pass_with(this, parabola, coef, tol, (offset, scale), out, scratch)
    })
}

/// [`parabola_in_one_pass`] with its arrays.
///
/// # Safety
/// The processor must have AVX2 and FMA; `parabola.count <= CHUNK`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn parabola_one_pass_with<P: Vector>(
    this: &CubicBez<P>,
    parabola: &Parabola,
    coef: &[[f64; 4]; 2],
    tol: P::Scalar,
    (offset, scale): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    scratch: &mut Scratch,
) -> bool {
    let count = parabola.count;
    let Scratch { t, x, mid, .. } = scratch;
    t[0] = 0.0;
    // SAFETY: the processor has AVX2 and FMA (this function's condition); the vectors
    // end by slot `CHUNK + 3 < SLOTS`.
    unsafe { parabola.place_avx2(1, count - 1, 1, t) };
    t[count] = 1.0;
    let (first, rest) = x.split_at_mut(1);
    let (xs, ys) = (&mut first[0], &mut rest[0]);
    xs[0] = coef[0][3];
    ys[0] = coef[1][3];
    let end = [this.p3.component(0).to_f64(), this.p3.component(1).to_f64()];
    let _ = mid;
    // SAFETY: as above; `1 <= count <= CHUNK <= FULL`.
    if !unsafe { avx2::evaluate_and_prove(coef, t, count, [xs, ys], end, tol.to_f64()) } {
        return false;
    }
    append_with_splits(
        out,
        [&t[..], &x[0][..], &x[1][..]],
        count,
        (&[], &[]),
        (offset, scale),
    );
    true
}

/// A plane cubic of at most `avx512::LIMIT` pieces in one pass (see `avx512`), its
/// vertices placed from its density `cells`, appended if every piece is proven, with the
/// pieces that were halved (returning `true`); otherwise nothing is appended and the
/// caller takes the AVX2 path. Called only where the processor has AVX-512F, AVX2 and
/// FMA.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn draw_wide<P: Vector>(
    this: &CubicBez<P>,
    cells: &Cells,
    count: usize,
    tol: P::Scalar,
    map: (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
) -> bool {
    // SAFETY: the processor has AVX-512F, AVX2 and FMA (the caller's condition). (The
    // body is a function of its own: a closure does not take its caller's target
    // features, so it would be compiled for the baseline processor.)
    ONE_PASS.with_borrow_mut(|wide| unsafe { draw_wide_with(this, cells, count, tol, map, out, wide) })
}

/// [`draw_wide`] with its arrays.
///
/// # Safety
/// The processor must have AVX-512F, AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn draw_wide_with<P: Vector>(
    this: &CubicBez<P>,
    cells: &Cells,
    count: usize,
    tol: P::Scalar,
    (offset, scale): (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    wide: &mut avx512::Wide,
) -> bool {
    let end = [this.p3.component(0).to_f64(), this.p3.component(1).to_f64()];
    let tol2 = tol.to_f64() * tol.to_f64();
    let coef = [power_form(this, 0), power_form(this, 1)];
    // SAFETY: the processor has AVX-512F, AVX2 and FMA (this function's condition).
    let Some(splits) = (unsafe { wide.run(cells, &coef, count, end, tol2) }) else {
        return false;
    };
    let vertices = [&wide.t[..], &wide.x[..], &wide.y[..]];
    let halved = (&wide.split_at[..splits], &wide.split_mid[..splits]);
    append_with_splits(out, vertices, count, halved, (offset, scale));
    true
}

/// Appends the vertices `1..=count` of a one-pass path (`[t, x, y]`, slot 0 the
/// curve's start, and at least three slots of padding past `count`), with the common
/// vertex of each halved piece (`halved`: the pieces, by their end vertex, in order,
/// and the vertices) before the piece's end.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn append_with_splits<P: Vector>(
    out: &mut Polyline<P>,
    [t, x, y]: [&[f64]; 3],
    count: usize,
    (split_at, split_mid): (&[usize], &[[f64; 3]]),
    (offset, scale): (P::Scalar, P::Scalar),
) {
    if std::any::TypeId::of::<P>() == std::any::TypeId::of::<glam::DVec2>() {
        // SAFETY: `P` is `DVec2` (so `P::Scalar` is `f64`), and the processor has AVX2
        // (the callers' condition).
        let out = unsafe { &mut *(out as *mut Polyline<P>).cast::<Polyline<glam::DVec2>>() };
        let (offset, scale) = (offset.to_f64(), scale.to_f64());
        let mut from = 1;
        for (&at, &[tm, xm, ym]) in split_at.iter().zip(split_mid) {
            // SAFETY: as above (`at <= count`).
            unsafe { avx2::append_plane_f64(out, [t, x, y], from..at, (offset, scale)) };
            out.points.push(glam::DVec2::new(xm, ym));
            out.params.push(offset + scale * tm);
            from = at;
        }
        // SAFETY: as above.
        unsafe { avx2::append_plane_f64(out, [t, x, y], from..count + 1, (offset, scale)) };
        return;
    }
    let (t, x, y) = (&t[..=count], &x[..=count], &y[..=count]);
    let mut from = 1;
    for (&at, &[tm, xm, ym]) in split_at.iter().zip(split_mid) {
        append_plane(out, &t[from..at], &x[from..at], &y[from..at], offset, scale);
        append_plane(out, &[tm], &[xm], &[ym], offset, scale);
        from = at;
    }
    append_plane(out, &t[from..], &x[from..], &y[from..], offset, scale);
}

/// A plane cubic of at most `one_pass::LIMIT` pieces in one pass on AVX2 (see
/// `one_pass`), as `draw_wide` on AVX-512: appended if every piece is proven (returning
/// `true`), otherwise nothing is appended and the caller takes the batches. Called only
/// where the processor has AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn draw_one_pass<P: Vector>(
    this: &CubicBez<P>,
    cells: &Cells,
    count: usize,
    tol: P::Scalar,
    map: (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
) -> bool {
    // SAFETY: the processor has AVX2 and FMA (the caller's condition). (The body is a
    // function of its own: a closure does not take its caller's target features.)
    ONE_PASS_AVX2
        .with_borrow_mut(|arrays| unsafe { draw_one_pass_with(this, cells, count, tol, map, out, arrays) })
}

/// [`draw_one_pass`] with its arrays.
///
/// # Safety
/// The processor must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn draw_one_pass_with<P: Vector>(
    this: &CubicBez<P>,
    cells: &Cells,
    count: usize,
    tol: P::Scalar,
    map: (P::Scalar, P::Scalar),
    out: &mut Polyline<P>,
    arrays: &mut one_pass::OnePass,
) -> bool {
    let end = [this.p3.component(0).to_f64(), this.p3.component(1).to_f64()];
    let tol2 = tol.to_f64() * tol.to_f64();
    let coef = [power_form(this, 0), power_form(this, 1)];
    // SAFETY: the processor has AVX2 and FMA (this function's condition).
    let Some(splits) = (unsafe { arrays.run(cells, &coef, count, end, tol2) }) else {
        return false;
    };
    let vertices = [&arrays.t[..], &arrays.x[..], &arrays.y[..]];
    let halved = (&arrays.split_at[..splits], &arrays.split_mid[..splits]);
    append_with_splits(out, vertices, count, halved, map);
    true
}

/// Whether plane cell curves may take the AVX2 one-pass kernel (always, but in the tests
/// that run the batches alone).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn one_pass_enabled() -> bool {
    #[cfg(test)]
    return !tests::BATCHES_ONLY.get();
    #[cfg(not(test))]
    true
}

#[cfg(target_arch = "x86_64")]
thread_local! {
    static ONE_PASS: std::cell::RefCell<avx512::Wide> = const { std::cell::RefCell::new(avx512::Wide::new()) };
    static ONE_PASS_AVX2: std::cell::RefCell<one_pass::OnePass> =
        const { std::cell::RefCell::new(one_pass::OnePass::new()) };
}

/// Appends the plane vertices `(xs[i], ys[i])` at parameters `ts[i]` (mapped to
/// `offset + scale·t`), written straight into the polyline's spare room (the slices have
/// one length).
#[inline(always)]
fn append_plane<P: Vector>(
    out: &mut Polyline<P>,
    ts: &[f64],
    xs: &[f64],
    ys: &[f64],
    offset: P::Scalar,
    scale: P::Scalar,
) {
    let n = ts.len().min(xs.len()).min(ys.len());
    out.points.reserve(n);
    out.params.reserve(n);
    let points = &mut out.points.spare_capacity_mut()[..n];
    for ((slot, &x), &y) in points.iter_mut().zip(xs).zip(ys) {
        slot.write(
            P::ZERO
                .with_component(0, P::Scalar::from_f64(x))
                .with_component(1, P::Scalar::from_f64(y)),
        );
    }
    let params = &mut out.params.spare_capacity_mut()[..n];
    for (slot, &t) in params.iter_mut().zip(ts) {
        slot.write(offset + scale * P::Scalar::from_f64(t));
    }
    // SAFETY: the first `n` spare slots of both vectors were written just above.
    unsafe {
        out.points.set_len(out.points.len() + n);
        out.params.set_len(out.params.len() + n);
    }
}

/// The power coefficients `[a, b, c, d]` of component `d` of a cubic, in `f64`, from its
/// control points (as `CubicBez::to_poly`, in the same order, so `f64` curves get the
/// same bits).
#[inline(always)]
fn power_form<P: Vector>(curve: &CubicBez<P>, d: usize) -> [f64; 4] {
    // (Written out: an array `map` here was an out-of-line call whose result waited on
    // the store buffer, a tenth of a glyph piece's time.)
    let f = |p: P| p.component(d).to_f64();
    let (p0, p1, p2, p3) = (f(curve.p0), f(curve.p1), f(curve.p2), f(curve.p3));
    [
        -p0 + p1 * 3.0 + p2 * -3.0 + p3,
        p0 * 3.0 + p1 * -6.0 + p2 * 3.0,
        p0 * -3.0 + p1 * 3.0,
        p0,
    ]
}

/// Places the vertices of a (nearly) quadratic plane cubic at equal steps of the
/// parabola's integral (see [`Parabola`]) and sends them through the plane batch
/// (`simd`: the processor has AVX2 and FMA).
#[inline(always)]
fn place_parabola<P: Vector>(
    this: &CubicBez<P>,
    parabola: &Parabola,
    parts: Parts<P>,
    out: &mut Polyline<P>,
    simd: bool,
) {
    let count = parabola.count;
    let room = count + count / 16 + 8;
    out.points.reserve(room);
    out.params.reserve(room);
    SCRATCH.with_borrow_mut(|scratch| {
        let Scratch { t, x, v, ok, mid, .. } = scratch;
        let mut batch = Batch::<P, 2>::new(this, parts, simd, Arrays { t, x, v, ok, mid });
        // Vertices 1..count; the last, at t = 1, is the curve's end.
        let mut placed = 1;
        while placed < count {
            let take = (CHUNK - batch.len).min(count - placed);
            let base = batch.len + 1;
            #[cfg(target_arch = "x86_64")]
            if simd {
                // SAFETY: `simd` is set only where the processor has AVX2 and FMA;
                // `len + take <= CHUNK`, so the vectors end by slot `CHUNK + 4 < SLOTS`.
                unsafe { parabola.place_avx2(placed, take, base, batch.t) };
            } else {
                parabola.place(placed, take, base, batch.t);
            }
            #[cfg(not(target_arch = "x86_64"))]
            parabola.place(placed, take, base, batch.t);
            batch.len += take;
            placed += take;
            if batch.len >= CHUNK {
                batch.process(None, out);
            }
        }
        batch.finish(this.p3, out);
    });
}

/// The vertex placement of a cubic that is a parabola to within a part in a thousand of
/// its second derivative (`|3a| ≤ |b|/1024`, every TrueType outline piece), from the
/// parabola `Q' = 2b t + c`, in closed form: no cells.
///
/// With `Q'' = 2b` constant, `K = Q'' × Q'` is constant and `|Q'(t)|² = |2b|²(t - t*)² +
/// K²/|2b|²` with `t* = -(2b·c)/|2b|²`. The density `√(|Q''⊥|/8τ) = √(|K|/(8τ|Q'|))`
/// integrates, with `u = |2b|²(t - t*)/(2|K|)`, to `S·I(u)`, where
/// `I(u) = ∫₀ᵘ (1 + 4s²)^(-1/4) ds` and `S = |K| |2b|^(-3/2) / √(2τ)`. `I` has no
/// elementary form; its inverse is within 0.2 % of `J(y) = y(1 - β + √(β² + y²/4))`
/// with `β = 0.39` (R. Levien's approximation, "Flattening quadratic Béziers", 2019),
/// and the vertices are placed at equal steps of `J⁻¹`, the ends found by one Newton
/// step on `J` from Levien's approximation of `I`. The step in the true integral then
/// varies by at most 0.25 % (measured against a 30-digit quadrature), so the pieces aim
/// at `0.98 τ`. Every piece is still tested on the cubic itself.
///
/// Where the speed varies little, equal steps of `t` take no more pieces and no test
/// ([`uniform_count`] proves them all at once): they are chosen before the closed form
/// where a lower bound on its count shows they cost none, and after it where its count
/// is no smaller.
#[derive(Clone, Copy)]
struct Parabola {
    /// `t*` and `2|K|/|2b|²` (so `t = t* + k u`), mapped so that the ends fall on
    /// exactly 0 and 1; `k = 0` where the vertices are at equal steps of `t` instead,
    /// `t = i·step` (where that costs no more pieces, see [`uniform_count`]).
    apex: f64,
    k: f64,
    /// `J⁻¹` at the ends, and its step per vertex.
    y0: f64,
    step: f64,
    /// Pieces of the curve.
    count: usize,
}

/// Levien's constant in `J` (see [`Parabola`]).
const BETA: f64 = 0.39;

/// Levien's constant in his approximation of `I` (see [`Parabola`]).
const LEVIEN_DELTA: f64 = 0.67;

/// The share of the tolerance a parabola's pieces aim at (see [`Parabola`]).
const PARABOLA_AIM: f64 = 0.98;

impl Parabola {
    /// The placement for the cubic `a t³ + b t² + c t + d` (per component) at tolerance
    /// `tol`, or `None` if it is not nearly a parabola, if it is straight (`K = 0`: a
    /// line traced back and forth, which the cells handle) or if its apex is so far
    /// outside `[0, 1]` that `t = t* + k u` would lose digits.
    fn new(a: [f64; 2], b: [f64; 2], c: [f64; 2], tol: f64) -> Option<Self> {
        Self::build(
            a,
            b,
            c,
            tol,
            |u| u.map(levien_inverse),
            // As `place` computes `t`.
            |k, apex, y| y.map(|y| apex + k * levien_j(y)),
        )
    }

    /// `new` with the inverse of `J` at the two ends (`inverse`) and the vertices'
    /// parameter `t* + k J(y)` as the placement computes it (`at`) given.
    #[inline(always)]
    fn build(
        a: [f64; 2],
        b: [f64; 2],
        c: [f64; 2],
        tol: f64,
        inverse: impl Fn([f64; 2]) -> [f64; 2],
        at: impl Fn(f64, f64, [f64; 2]) -> [f64; 2],
    ) -> Option<Self> {
        let b2 = [2.0 * b[0], 2.0 * b[1]];
        let a2 = b2[0] * b2[0] + b2[1] * b2[1];
        let cubic = 9.0 * (a[0] * a[0] + a[1] * a[1]);
        let kappa = (b2[0] * c[1] - b2[1] * c[0]).abs();
        let dot = b2[0] * c[0] + b2[1] * c[1];
        // |t*| = |dot|/a2 ≤ 10⁶ and |K| not negligible against |2b||c|.
        if !(cubic * 1_048_576.0 <= 0.25 * a2
            && kappa > 1e-9 * a2.sqrt() * (c[0].abs() + c[1].abs())
            && dot.abs() <= 1e6 * a2
            && a2 < 1e300)
        {
            return None;
        }
        let apex = -dot / a2;
        let (pieces, holds, few) = uniform_count(a, b, c, [kappa, dot, a2, apex], tol);
        let uniform = || Parabola {
            apex: 0.0,
            k: 0.0,
            y0: 0.0,
            step: 1.0 / pieces,
            count: pieces as usize,
        };
        if holds && few {
            return Some(uniform());
        }
        let inv_2k = 0.5 / kappa;
        // u at t = 0 and t = 1.
        let u = [dot * inv_2k, (a2 + dot) * inv_2k];
        if !(u[0].abs() <= 1e12 && u[1].abs() <= 1e12) {
            return None;
        }
        let [y0, y1] = inverse(u);
        let scale = kappa / (a2 * a2.sqrt()).sqrt() / (2.0 * PARABOLA_AIM * tol).sqrt();
        let total = scale * (y1 - y0);
        if !(0.0..1e7).contains(&total) {
            return None;
        }
        let count = total.ceil().max(1.0);
        // The ends as the vertices compute them, `t* + k J(y)`, and the map that takes
        // them to exactly 0 and 1 (so the first and last vertices keep their order next
        // to the ends however fine the steps; the Newton step leaves `J(y)` within
        // 5·10⁻⁴ of `u`, and the map moves the vertices by no more).
        let k = 2.0 * kappa / a2;
        let [lo, hi] = at(k, apex, [y0, y1]);
        let inv = 1.0 / (hi - lo);
        if !(inv > 0.0 && inv < 1e300) {
            return None;
        }
        if holds && pieces <= count {
            return Some(uniform());
        }
        Some(Parabola {
            apex: (apex - lo) * inv,
            k: k * inv,
            y0,
            step: (y1 - y0) / count,
            count: count as usize,
        })
    }

    /// Whether the vertices are at equal steps of `t` (`t = i·step`, see
    /// [`uniform_count`]) rather than of the parabola's integral.
    #[inline(always)]
    fn is_uniform(&self) -> bool {
        self.k == 0.0
    }

    /// Writes the parameters of vertices `first..first + take` into
    /// `t[base..base + take]`: `t = t* + k J(y0 + i·step)`, kept within `[0, 1]`.
    fn place(&self, first: usize, take: usize, base: usize, t: &mut [f64; SLOTS]) {
        // (Equal steps of `t` are drawn by `draw_uniform`, never placed here.)
        debug_assert!(!self.is_uniform());
        let y0 = self.y0 + self.step * first as f64;
        for (i, slot) in t[base..base + take].iter_mut().enumerate() {
            let y = y0 + self.step * i as f64;
            *slot = (self.apex + self.k * levien_j(y)).clamp(0.0, 1.0);
        }
    }
}

/// The share of the tolerance uniform steps over a parabola aim at (see
/// [`uniform_count`]): their bound is exact, so this is only room for the rounding of the
/// points, which the tolerance's floor (1024 ε of the largest coordinate) keeps within
/// a few per cent of it.
const UNIFORM_AIM: f64 = 0.99;

/// The number `n` of equal steps of `t` that keep the nearly quadratic plane cubic
/// `a t³ + b t² + c t + d` within `tol` of its chords, by the bound below, for
/// [`Parabola::build`], which takes them where the bound holds and `n` is no more than
/// the closed-form placement needs. The parabola's `[|2b × c|, 2b·c, |2b|², t*]` are
/// given, as `build` computes them.
///
/// On a piece `[t0, t1]` of length `h`, `Q(t) - chord(t) = (t - t0)(t - t1) W(t)` with
/// `W = b + a (t + t0 + t1)`, so the distance to the chord's line is at most
/// `h²/4 (|b × ĉ| + 3|a|)`. The chord is `h v` with `v = Q'(tm) + a h²/4`, and
/// `b × Q'(tm) = b × c + 3 tm² (b × a)`, so `|b × ĉ| ≤ (|b × c| + 4|a||b|) / (s - 3.25|a|)`
/// where `s` is the least speed `|2b t + c|` of the parabola on `[0, 1]` (at its apex or
/// an end). For a parabola (`a = 0`) the first bound is the exact distance
/// `|b × c| h² / (4 |Q'(tm)|)`, largest at the slowest piece. The curve stays over its
/// chord (its projection on the chord runs forwards, so the distance to the line is the
/// distance to the segment) while `s - 3.5|a| > h (3|a| + |b|)`. Norms of `a` and `b`
/// are taken as the sums of the components' magnitudes, which are no smaller. Returns
/// `n`, whether the bound holds (and `n < 10⁷`), and whether `n` is within the count
/// below.
///
/// Where the speed varies, equal steps of `t` cost more pieces than equal steps of the
/// integral `∫ √(|b × c| / (4τ|Q'|)) dt`, so they are taken only where `n` is at most
/// `⌈L⌉` for a lower bound `L` of that integral at the closed form's aim: by Jensen's
/// inequality (`x^(-1/4)` is convex) `∫₀¹ |Q'|^(-1/2) dt ≥ M^(-1/4)` with
/// `M = ∫₀¹ |Q'|² dt = |2b|²/3 + 2b·c + |c|²`. The test needs no more than the
/// parabola's coefficients, so a plan that takes it skips the closed form's chain of
/// roots and divisions. (On the glyph outlines at 0.1, 173 of the 288 curved pieces take
/// equal steps, this way or after the closed form, with the same number of segments in
/// all.)
#[inline(always)]
fn uniform_count(
    a: [f64; 2],
    b: [f64; 2],
    c: [f64; 2],
    [kappa, dot, a2, apex]: [f64; 4],
    tol: f64,
) -> (f64, bool, bool) {
    let norm_a = a[0].abs() + a[1].abs();
    let norm_b = b[0].abs() + b[1].abs();
    let slowest = apex.clamp(0.0, 1.0);
    let (sx, sy) = (2.0 * b[0] * slowest + c[0], 2.0 * b[1] * slowest + c[1]);
    let speed = (sx * sx + sy * sy).sqrt();
    let across = 0.5 * kappa + 4.0 * norm_a * norm_b;
    let least = speed - 3.25 * norm_a;
    // `n = ⌈√((across / least + 3|a|) / 4τ)⌉`, with one division.
    let count = ((across + 3.0 * norm_a * least) / (least * (tol * (4.0 * UNIFORM_AIM))))
        .sqrt()
        .ceil()
        .max(1.0);
    // `n ≤ ⌈L⌉`, `L = (w² / M)^¼` with `w = |b × c| / 4τ'`, as `(n - 1)⁴ M (4τ')² < |b × c|²`.
    let mean = a2 * (1.0 / 3.0) + dot + (c[0] * c[0] + c[1] * c[1]);
    let (fewer, tol_aimed, half) = (count - 1.0, tol * (4.0 * PARABOLA_AIM), 0.5 * kappa);
    let within = (fewer * fewer) * (fewer * fewer) * mean * (tol_aimed * tol_aimed) < half * half;
    let holds = least > 0.0 && count < 1e7 && (speed - 3.5 * norm_a) * count > 1.01 * (3.0 * norm_a + norm_b);
    (count, holds, within)
}

/// Levien's `J(y) = y (1 - β + √(β² + y²/4))`, within 0.2 % of the inverse of the
/// parabola integral `I` (see [`Parabola`]).
#[inline(always)]
fn levien_j(y: f64) -> f64 {
    y * ((1.0 - BETA) + (BETA * BETA + 0.25 * (y * y)).sqrt())
}

/// `J⁻¹(u)`: Levien's `I(u) ≈ u / (1 - δ + (δ⁴ + u²/4)^¼)` (within 3 %), then one
/// Newton step on `J(y) = u`, `y ← y - (J(y) - u) r / ((1 - β + r) r + y²/4)` with
/// `r = √(β² + y²/4)`.
#[inline(always)]
fn levien_inverse(u: f64) -> f64 {
    let d4 = LEVIEN_DELTA * LEVIEN_DELTA * LEVIEN_DELTA * LEVIEN_DELTA;
    let y = u / ((1.0 - LEVIEN_DELTA) + (d4 + 0.25 * (u * u)).sqrt().sqrt());
    let quarter_y2 = 0.25 * (y * y);
    let r = (BETA * BETA + quarter_y2).sqrt();
    let base = (1.0 - BETA) + r;
    y - (y * base - u) * r / (base * r + quarter_y2)
}

/// A cell of the density: linear from `r0` with twice its slope `sigma2`, over
/// `[start, end]`, and the integral targets `g0 + m·step` measured from its start.
struct Cell {
    r0: f64,
    sigma2: f64,
    start: f64,
    end: f64,
    g0: f64,
    step: f64,
}

/// The arrays a batch works in (see `Scratch`).
struct Arrays<'s> {
    t: &'s mut [f64; SLOTS],
    x: &'s mut [[f64; SLOTS]; 4],
    v: &'s mut [[f64; SLOTS]; 4],
    ok: &'s mut [bool; SLOTS],
    mid: &'s mut [[f64; SLOTS]; 3],
}

/// Pieces of a cubic waiting to be evaluated and tested, in structure-of-arrays form
/// over its `D` components and in `f64` (the power form computed in `f64` from the control
/// points, so exact for `f32` and `f64` inputs up to `f64` rounding). Slot 0 holds
/// the previous vertex.
struct Batch<'s, P: Vector, const D: usize> {
    parts: Parts<P>,
    /// Power coefficients per component: `[a, b, c, d]`, and `Q'` as `[3a, 2b, c]`
    /// (for the control-point bound and the exact test).
    coef: [[f64; 4]; D],
    first: [[f64; 3]; D],
    len: usize,
    t: &'s mut [f64; SLOTS],
    x: &'s mut [[f64; SLOTS]; D],
    /// `Q'` at the vertices (for values that are not plane; the plane tests need only
    /// the points).
    v: &'s mut [[f64; SLOTS]; D],
    ok: &'s mut [bool; SLOTS],
    /// The previous vertex, for values of more than four components.
    prev: P,
    /// The processor has AVX2 and FMA (the plane kernels use them).
    simd: bool,
    /// Bit `j` set: piece `j` passed (from the vector kernel; otherwise `ok` holds it).
    passed: u64,
    /// Bit `j` set: piece `j` failed and its halves passed (the vector kernel), their
    /// common vertex's parameter and point in `mid` at `j`.
    split: u64,
    mid: &'s mut [[f64; SLOTS]; 3],
}

impl<'s, P: Vector, const D: usize> Batch<'s, P, D> {
    fn new(curve: &CubicBez<P>, parts: Parts<P>, simd: bool, arrays: Arrays<'s>) -> Self {
        let Arrays { t, x, v, ok, mid } = arrays;
        // The batches are instantiated for 0 to 4 components.
        let (x, v) = (
            (&mut x[..D]).try_into().expect("at most four components"),
            (&mut v[..D]).try_into().expect("at most four components"),
        );
        let mut batch = Batch {
            coef: [[0.0; 4]; D],
            first: [[0.0; 3]; D],
            len: 0,
            t,
            x,
            v,
            ok,
            prev: curve.p0,
            parts,
            simd,
            passed: 0,
            split: 0,
            mid,
        };
        // Slot 0 is the curve's start (the scratch holds the previous curve's end).
        batch.t[0] = 0.0;
        for d in 0..D {
            // The power form in f64 from the control points (as `CubicBez::to_poly`, in
            // the same order, so f64 curves get the same bits; for f32 curves the form
            // in f32 would be off the curve by its rounding, about ε times the
            // coefficients).
            let [a, b, c, p0] = power_form(curve, d);
            batch.coef[d] = [a, b, c, p0];
            batch.first[d] = [a * 3.0, b * 2.0, c];
            batch.x[d][0] = p0;
            batch.v[d][0] = c;
        }
        batch
    }

    /// Queues `count` vertices of a cell (processing each batch as it fills): the `m`-th
    /// where the integral from the cell's start reaches `g0 + m·step`.
    #[inline(always)]
    fn extend_cell(&mut self, cell: Cell, count: usize, out: &mut Polyline<P>) {
        let mut done = 0;
        while done < count {
            let take = (CHUNK - self.len).min(count - done);
            let base = self.len + 1;
            let first = cell.g0 + cell.step * done as f64;
            #[cfg(target_arch = "x86_64")]
            if self.simd {
                // SAFETY: `simd` is set only where the processor has AVX2 and FMA, and
                // `base + take <= CHUNK + 1`.
                unsafe { avx2::place(&cell, first, base, take, self.t) };
                self.len += take;
                done += take;
                if self.len == CHUNK {
                    self.process(None, out);
                }
                continue;
            }
            for (j, slot) in self.t[base..base + take].iter_mut().enumerate() {
                let g = (first + cell.step * j as f64).max(0.0);
                let denom = cell.r0 + (cell.r0 * cell.r0 + cell.sigma2 * g).max(0.0).sqrt();
                let x = if denom > 0.0 { 2.0 * g / denom } else { 0.0 };
                *slot = (cell.start + x).min(cell.end);
            }
            self.len += take;
            done += take;
            if self.len == CHUNK {
                self.process(None, out);
            }
        }
    }

    /// Queues the curve's end point `end` (at `t = 1`) and processes what is queued.
    fn finish(&mut self, end: P, out: &mut Polyline<P>) {
        // A full batch is processed as soon as it fills, so there is room.
        self.len += 1;
        self.t[self.len] = 1.0;
        self.process(Some(end), out);
    }

    #[inline(always)]
    fn process(&mut self, end: Option<P>, out: &mut Polyline<P>) {
        let m = self.len;
        if m == 0 {
            return;
        }
        if D == 0 {
            return self.process_one_by_one(end, out);
        }
        let passed = self.evaluate_and_test(m, end);
        if passed == m {
            // Every piece passed (the common case): append without per-vertex tests.
            self.emit_run(1, m + 1, out);
        } else {
            // Runs of passing pieces in bulk, the others through the exact test, found
            // from the bit mask of the pieces that passed.
            let all = if m >= 63 { u64::MAX } else { (1u64 << (m + 1)) - 1 } & !1;
            let mut failed = all & !self.passed_mask(m);
            let mut j = 1;
            while failed != 0 {
                let k = failed.trailing_zeros() as usize;
                self.emit_run(j, k, out);
                if self.split >> k & 1 == 1 {
                    // Halved and proven in the kernel.
                    self.emit_mid(k, out);
                    self.emit_run(k, k + 1, out);
                } else {
                    self.emit_failed(k, out);
                }
                j = k + 1;
                failed &= failed - 1;
            }
            self.emit_run(j, m + 1, out);
        }
        // The last vertex becomes the next batch's start.
        self.t[0] = self.t[m];
        for d in 0..D {
            self.x[d][0] = self.x[d][m];
            self.v[d][0] = self.v[d][m];
        }
        self.len = 0;
    }

    /// Evaluates the queued vertices `1..=m` (Horner for the points, and for `Q'` where
    /// the test needs it; the last point replaced by `end` where given) and tests every
    /// piece, returning how many passed: plane pieces by the chord-error bound (the
    /// AVX2 kernel, or `chord_bound_holds`), others by the control-point bound. Plain
    /// loops over arrays, so they vectorise.
    #[inline(always)]
    fn evaluate_and_test(&mut self, m: usize, end: Option<P>) -> usize {
        let m = m.min(FULL);
        #[cfg(target_arch = "x86_64")]
        if D == 2 && self.simd {
            let end = end.map(|e| [e.component(0).to_f64(), e.component(1).to_f64()]);
            let coef = [self.coef[0], self.coef[1.min(D - 1)]];
            let tol2 = self.parts.tol.to_f64() * self.parts.tol.to_f64();
            let (x, rest) = self.x.split_at_mut(1);
            // SAFETY: `simd` is set only where the processor has AVX2 and FMA.
            let (mask, split) = unsafe {
                avx2::evaluate_and_test(&coef, self.t, m, [&mut x[0], &mut rest[0]], self.mid, end, tol2)
            };
            self.passed = mask;
            self.split = split;
            return mask.count_ones() as usize;
        }
        let t = &self.t;
        for d in 0..D {
            let [a, b, c, e] = self.coef[d];
            let [d3, d2, d1] = self.first[d];
            let (x, v) = (&mut self.x[d], &mut self.v[d]);
            for j in 1..m + 1 {
                let tj = t[j];
                x[j] = ((a * tj + b) * tj + c) * tj + e;
                if D != 2 {
                    // (The plane test needs only the points.)
                    v[j] = (d3 * tj + d2) * tj + d1;
                }
            }
            if let Some(end) = end {
                x[m] = end.component(d).to_f64();
            }
        }
        let tol2 = self.parts.tol.to_f64() * self.parts.tol.to_f64();
        let (x, v, ok) = (&self.x, &self.v, &mut self.ok);
        let mut passed = 0;
        if D == 2 {
            // The plane: the cross product directly (the common case, written out so it
            // vectorises).
            let (px, py) = (&x[0], &x[1]);
            let y = 1.min(D - 1);
            let (a, b) = (
                [self.coef[0][0], self.coef[y][0]],
                [self.coef[0][1], self.coef[y][1]],
            );
            for j in 1..m + 1 {
                let ch = [px[j] - px[j - 1], py[j] - py[j - 1]];
                ok[j] = chord_bound_holds(t[j - 1], t[j], ch, a, b, tol2);
                passed += ok[j] as usize;
            }
        } else {
            for j in 1..m + 1 {
                let h = t[j] - t[j - 1];
                let (mut l2, mut dot0, mut dot1, mut n0, mut n1) = (0.0, 0.0, 0.0, 0.0, 0.0);
                for d in 0..D {
                    let c = x[d][j] - x[d][j - 1];
                    l2 += c * c;
                    dot0 += c * v[d][j - 1];
                    dot1 += c * v[d][j];
                    n0 += v[d][j - 1] * v[d][j - 1];
                    n1 += v[d][j] * v[d][j];
                }
                // |c × v| = √(|c|²|v|² - (c·v)²) (Lagrange).
                let root = |m: f64| (if m > 0.0 { m } else { 0.0 }).sqrt();
                let (x0, x1) = (h * root(l2 * n0 - dot0 * dot0), h * root(l2 * n1 - dot1 * dot1));
                ok[j] = cheap_bound_holds(l2, h * dot0, h * dot1, x0, x1, false, tol2);
                passed += ok[j] as usize;
            }
        }
        passed
    }

    /// Sends piece `j`, which its bound could not prove, through the exact test.
    #[cold]
    #[inline(never)]
    fn emit_failed(&self, j: usize, out: &mut Polyline<P>) {
        if D == 2 {
            self.exact_plane(self.plane_point(j - 1), self.plane_point(j), out, 0);
        } else {
            let t = |k: usize| P::Scalar::from_f64(self.t[k]);
            self.exact(t(j - 1), self.point(j - 1), t(j), self.point(j), out);
        }
    }

    /// Appends the common vertex of the halves of piece `j` (see `split`).
    #[inline]
    fn emit_mid(&self, j: usize, out: &mut Polyline<P>) {
        let y = 1.min(D - 1);
        out.points.push(
            P::ZERO
                .with_component(0, P::Scalar::from_f64(self.mid[1][j]))
                .with_component(y, P::Scalar::from_f64(self.mid[2][j])),
        );
        out.params
            .push(self.parts.offset + self.parts.scale * P::Scalar::from_f64(self.mid[0][j]));
    }

    /// Appends the vertices `from..to` of the batch, whose pieces passed.
    #[inline(always)]
    fn emit_run(&self, from: usize, to: usize, out: &mut Polyline<P>) {
        let (offset, scale) = (self.parts.offset, self.parts.scale);
        if D == 2 {
            let y = 1.min(D - 1);
            #[cfg(target_arch = "x86_64")]
            if self.simd && std::any::TypeId::of::<P>() == std::any::TypeId::of::<glam::DVec2>() {
                // SAFETY: `P` is `DVec2` (so `P::Scalar` is `f64`), `simd` is set only where
                // the processor has AVX2, and `to + 3 <= FULL + 4 <= SLOTS`.
                let out = unsafe { &mut *(out as *mut Polyline<P>).cast::<Polyline<glam::DVec2>>() };
                let arrays = [&self.t[..], &self.x[0][..], &self.x[y][..]];
                let map = (offset.to_f64(), scale.to_f64());
                return unsafe { avx2::append_plane_f64(out, arrays, from..to.max(from), map) };
            }
            let range = from..to.max(from);
            return append_plane(
                out,
                &self.t[range.clone()],
                &self.x[0][range.clone()],
                &self.x[y][range],
                offset,
                scale,
            );
        }
        out.points.extend((from..to).map(|j| self.point(j)));
        out.params.extend(
            self.t[from..to]
                .iter()
                .map(|&t| offset + scale * P::Scalar::from_f64(t)),
        );
    }

    /// The pieces `1..=m` that passed, as bits.
    #[inline]
    fn passed_mask(&self, m: usize) -> u64 {
        if D == 2 && self.simd {
            return self.passed;
        }
        (1..m + 1).fold(0u64, |bits, j| bits | (u64::from(self.ok[j]) << j))
    }

    /// Vertex `j` of a plane batch.
    #[inline]
    fn plane_point(&self, j: usize) -> PlanePoint {
        let y = 1.min(D - 1);
        // Q' from its power form, as the portable evaluation computes it (the vector
        // kernel evaluates only the points).
        let t = self.t[j];
        let slope = |[a, b, c]: [f64; 3]| (a * t + b) * t + c;
        PlanePoint {
            t,
            p: [self.x[0][j], self.x[y][j]],
            v: [slope(self.first[0]), slope(self.first[y])],
        }
    }

    /// The exact test for a plane piece from `a` to `b` that its bound could not prove, and
    /// its repair: the piece is emitted if its deviation (in closed form when its inner
    /// control points project onto the chord, else bounded by their distance to the
    /// chord segment) is within the tolerance, otherwise cut into
    /// `k = ⌈√(deviation / 0.9 τ)⌉` equal parts (the deviation falls with the square of
    /// the length, so the parts usually pass at once), each tested the same way.
    fn exact_plane(&self, a: PlanePoint, b: PlanePoint, out: &mut Polyline<P>, depth: u32) {
        let tol = self.parts.tol.to_f64();
        let h = b.t - a.t;
        let c = [b.p[0] - a.p[0], b.p[1] - a.p[1]];
        let deviation = match plane_offset(h, c, a.v, b.v) {
            Some((best2, l2)) if best2 <= tol * tol * l2 => 0.0,
            Some((best2, l2)) => (best2 / l2).sqrt(),
            None => {
                // The projection leaves the chord (a cusp or a tight turn nearby): the
                // largest distance from an inner control point to the chord segment
                // bounds the piece's distance to it (the curve lies in its control
                // points' hull, and the distance to a segment is convex).
                let third = h / 3.0;
                let to_segment = |q: [f64; 2]| {
                    let (qx, qy) = (q[0] - a.p[0], q[1] - a.p[1]);
                    let l2 = c[0] * c[0] + c[1] * c[1];
                    let u = if l2 > 0.0 {
                        ((qx * c[0] + qy * c[1]) / l2).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    let (dx, dy) = (qx - u * c[0], qy - u * c[1]);
                    (dx * dx + dy * dy).sqrt()
                };
                let inner = [
                    [a.p[0] + third * a.v[0], a.p[1] + third * a.v[1]],
                    [b.p[0] - third * b.v[0], b.p[1] - third * b.v[1]],
                ];
                let d = to_segment(inner[0]).max(to_segment(inner[1]));
                if d <= tol { 0.0 } else { d }
            }
        };
        if deviation == 0.0 || depth >= 32 || !(deviation.is_finite()) {
            out.points.push(
                P::ZERO
                    .with_component(0, P::Scalar::from_f64(b.p[0]))
                    .with_component(1, P::Scalar::from_f64(b.p[1])),
            );
            out.params
                .push(self.parts.offset + self.parts.scale * P::Scalar::from_f64(b.t));
            return;
        }
        let k = ((deviation / (AIM * tol)).sqrt().ceil() as usize).clamp(2, 16);
        let mut prev = a;
        for i in 1..k + 1 {
            let next = if i == k {
                b
            } else {
                let t = a.t + h * (i as f64 / k as f64);
                let [cx, cy] = [self.coef[0], self.coef[1.min(D - 1)]];
                let [fx, fy] = [self.first[0], self.first[1.min(D - 1)]];
                PlanePoint {
                    t,
                    p: [
                        ((cx[0] * t + cx[1]) * t + cx[2]) * t + cx[3],
                        ((cy[0] * t + cy[1]) * t + cy[2]) * t + cy[3],
                    ],
                    v: [(fx[0] * t + fx[1]) * t + fx[2], (fy[0] * t + fy[1]) * t + fy[2]],
                }
            };
            self.exact_plane(prev, next, out, depth + 1);
            prev = next;
        }
    }

    /// The exact test for piece `j` of a plane cubic: its inner control points project
    /// onto the chord and the largest offset `max |3u(1-u)((1-u) d1 + u d2)|` (from the
    /// root of a quadratic) is within the tolerance.
    #[cfg(test)]
    fn planar_exact_holds(&self, j: usize) -> bool {
        let (a, b) = (self.plane_point(j - 1), self.plane_point(j));
        let c = [b.p[0] - a.p[0], b.p[1] - a.p[1]];
        let tol = self.parts.tol.to_f64();
        plane_offset(b.t - a.t, c, a.v, b.v).is_some_and(|(best2, l2)| best2 <= tol * tol * l2)
    }

    #[inline(always)]
    fn point(&self, j: usize) -> P {
        let mut p = P::ZERO;
        for d in 0..D {
            p = p.with_component(d, P::Scalar::from_f64(self.x[d][j]));
        }
        p
    }

    /// The same steps, one piece at a time, for values of more than four components.
    #[cold]
    fn process_one_by_one(&mut self, end: Option<P>, out: &mut Polyline<P>) {
        let m = self.len;
        let Parts {
            q,
            a3,
            b2,
            a6,
            tol,
            offset,
            scale,
        } = self.parts;
        let mut t0 = P::Scalar::from_f64(self.t[0]);
        let mut p0 = self.prev;
        for j in 1..m + 1 {
            let t1 = P::Scalar::from_f64(self.t[j]);
            let p1 = match end {
                Some(e) if j == m => e,
                _ => q.eval(t1),
            };
            let h = t1 - t0;
            let (s0, s1) = (a6 * t0 + b2, a6 * t1 + b2);
            let _ = a3;
            if exact_or_split_needed(p1 - p0, h, s0, s1, tol) {
                self.exact(t0, p0, t1, p1, out);
            } else {
                out.points.push(p1);
                out.params.push(offset + scale * t1);
            }
            (t0, p0) = (t1, p1);
        }
        self.t[0] = self.t[m];
        self.prev = p0;
        self.len = 0;
    }

    #[inline(never)]
    fn exact(&self, t0: P::Scalar, p0: P, t1: P::Scalar, p1: P, out: &mut Polyline<P>) {
        let Parts {
            q,
            a3,
            b2,
            tol,
            offset,
            scale,
            ..
        } = self.parts;
        let d0 = (a3 * t0 + b2) * t0 + q.c;
        let d1 = (a3 * t1 + b2) * t1 + q.c;
        emit_checked(
            &q,
            Piece {
                t0,
                p0,
                d0,
                t1,
                p1,
                d1,
            },
            tol,
            offset,
            scale,
            out,
            0,
        );
    }
}

/// A vertex of a plane cubic's polyline in `f64`: parameter, point and `Q'`.
#[derive(Clone, Copy)]
struct PlanePoint {
    t: f64,
    p: [f64; 2],
    v: [f64; 2],
}

/// The exact deviation of a plane cubic's piece from its chord `c`, given `h = t1 - t0`
/// and `Q'` at the ends, where the inner control points project onto the chord
/// (`0 ≤ h Q'(tk)·c ≤ 3|c|²`, so the distance to the segment is the distance to its
/// line): `Some((m², |c|²))` with `m = max |3u(1-u)((1-u) d1 + u d2)|`, the offsets
/// `d1 = h/3 c×Q'(t0)` and `d2 = -h/3 c×Q'(t1)` times `|c|` (the maximum from the roots
/// of a quadratic), so the deviation is `m / |c|`; `None` where the projection leaves
/// the chord.
#[inline]
fn plane_offset(h: f64, c: [f64; 2], v0: [f64; 2], v1: [f64; 2]) -> Option<(f64, f64)> {
    let [cx, cy] = c;
    let l2 = cx * cx + cy * cy;
    let (e0, e1) = (h * (cx * v0[0] + cy * v0[1]), h * (cx * v1[0] + cy * v1[1]));
    if !(l2 > 0.0 && e0 >= 0.0 && e0 <= 3.0 * l2 && e1 >= 0.0 && e1 <= 3.0 * l2) {
        return None;
    }
    let d1 = h / 3.0 * (cx * v0[1] - cy * v0[0]);
    let d2 = -h / 3.0 * (cx * v1[1] - cy * v1[0]);
    let k = d2 - d1;
    let g = |u: f64| 3.0 * u * (1.0 - u) * (d1 + k * u);
    // g'/3 = d1 + 2(k - d1) u - 3k u².
    let mut best = g(0.5).abs();
    if k.abs() > 1e-300 {
        let disc = ((k - d1) * (k - d1) + 3.0 * k * d1).max(0.0).sqrt();
        for u in [((k - d1) + disc) / (3.0 * k), ((k - d1) - disc) / (3.0 * k)] {
            if u > 0.0 && u < 1.0 {
                best = best.max(g(u).abs());
            }
        }
    }
    Some((best * best, l2))
}

/// Whether a piece of a value type of more than four components needs the exact test: the
/// same bound as `cheap_bound_holds` with the Lagrange identity for the cross product.
fn exact_or_split_needed<P: Vector>(c: P, h: P::Scalar, s0: P, s1: P, tol: P::Scalar) -> bool {
    let zero = P::Scalar::ZERO;
    let l2 = c.length_squared();
    let (dot0, dot1) = (c.dot(s0), c.dot(s1));
    let h2 = h * h;
    let on_chord = h2 * dot0.abs().max(dot1.abs()) <= P::Scalar::from_f64(2.0) * l2;
    let x0 = (l2 * s0.length_squared() - dot0 * dot0).max(zero).sqrt();
    let x1 = (l2 * s1.length_squared() - dot1 * dot1).max(zero).sqrt();
    let m = h2 * (P::Scalar::from_f64(0.125) * x0.max(x1)).min(P::Scalar::from_f64(0.064_150_03) * (x0 + x1));
    !(l2 > zero && on_chord && m * m <= tol * tol * l2)
}

/// A rigorous, cheap test that a cubic's piece is within `tol` of its chord, from the
/// chord `c` and the first derivatives `Q'(t0)`, `Q'(t1)` at its ends (`h = t1 - t0`).
///
/// The piece's control points are `P0`, `P0 + h/3 Q'(t0)`, `P3 - h/3 Q'(t1)`, `P3`. Its
/// projection onto the chord has Bernstein coefficients `0, a1, a2, 1` with
/// `a1 = h Q'(t0)·c / 3|c|²` and `1 - a2 = h Q'(t1)·c / 3|c|²`; when both lie in `[0, 1]`
/// the projection stays on the chord (convex hull) and the distance to the segment is
/// the distance to its line, `|3u(1-u)((1-u) D1 + u D2)|` with `D1`, `D2` the offsets of
/// the inner control points across the chord, `|Dk| = h/3 |c × Q'(tk)| / |c|`. That is
/// at most `3/4 max(|D1|, |D2|)` (exact when `D1 = D2`, the common case for a short
/// piece) and at most `4/9 (|D1| + |D2|)`; when the inner points lie on opposite sides
/// (`opposite`, known in the plane from the signs of the cross products) the two terms
/// of `(1-u) D1 + u D2` cancel and the distance is at most `4/9 max(|D1|, |D2|)`. The
/// arguments are `l2 = |c|²`, `e_k = h Q'(tk)·c` and `x_k = h |c × Q'(tk)|`; nothing is
/// divided by `|c|`: the test is `0 ≤ e_k ≤ 3|c|²` and `m² ≤ τ²|c|²` with
/// `m = min(¼ max(x0, x1), 4/27 (x0 + x1))`, or `4/27 max(x0, x1)` for opposite sides.
///
/// On the same side a tighter bound usually decides: with `s = 2u - 1`, `a = |D1|`,
/// `b = |D2|`, `μ = (a + b)/2` and `δ = (b - a)/2` the distance is
/// `¾ (1 - s²)(μ + δs) = ¾ (μ - μs² + δs(1 - s²)) ≤ ¾ (μ + δ²/4μ)` (the largest of
/// `|δ||s| - μs²` is `δ²/4μ`), within a few per cent of the true largest distance for
/// the nearly equal offsets of a well-placed piece, where the bounds above are 5–15 %
/// over it. In the arguments' units, with `S = x0 + x1` and `Δ = x1 - x0`, that is
/// `(4S² + Δ²)/(32 S) ≤ τ|c|`, tested squared as `(4S² + Δ²)² ≤ 1024 S² τ² |c|²` (where
/// `4S² + Δ²` is at least `10⁻¹⁴⁰`, so its square has not underflowed; an overflow only
/// rejects).
#[inline(always)]
fn cheap_bound_holds(l2: f64, e0: f64, e1: f64, x0: f64, x1: f64, opposite: bool, tol2: f64) -> bool {
    // Plain comparisons rather than `max` (no NaN propagation needed: a NaN fails every
    // test below and goes to the exact check) and `&` rather than `&&`, so the test is
    // branch-free.
    let larger = |a: f64, b: f64| if a > b { a } else { b };
    let three_l2 = 3.0 * l2;
    let on_chord = (e0 >= 0.0) & (e0 <= three_l2) & (e1 >= 0.0) & (e1 <= three_l2);
    let by_max = 0.25 * larger(x0, x1);
    let by_sum = (4.0 / 27.0) * (x0 + x1);
    let same_side = if by_max < by_sum { by_max } else { by_sum };
    let m = if opposite {
        (4.0 / 27.0) * larger(x0, x1)
    } else {
        same_side
    };
    let (sum, delta) = (x0 + x1, x1 - x0);
    let shape = 4.0 * sum * sum + delta * delta;
    let by_shape = !opposite & (shape >= 1e-140) & (shape * shape <= 1024.0 * sum * sum * (tol2 * l2));
    (l2 > 0.0) & on_chord & ((m * m <= tol2 * l2) | by_shape)
}

/// The chord-error bound: a rigorous test, from the power form alone, that the plane
/// piece `t0..t1` of the cubic `Q = a t³ + b t² + c t + d` is within `tol` of its chord
/// `ch = Q(t1) - Q(t0)` (`h = t1 - t0`, `tm = (t0 + t1)/2`; `tol2 = tol²`). The vector
/// kernel's test, the same arithmetic four pieces at a time.
///
/// `Q` less its chord is a cubic that vanishes at `t0` and `t1` with the leading
/// coefficients of `Q`, so `Q(t) - L(t) = (t - t0)(t - t1) W(t)` exactly, with
/// `W(t) = b + a(t0 + t1) + a t`. Write `t = tm + s`: `W = Wm + a s` with
/// `Wm = b + 3a tm = Q''(tm)/2`, and `(t - t0)(t1 - t) = h²/4 - s²`. Across the chord the
/// error is therefore at most `(h²/4 - s²)(|Wm × ĉ| + |s||a × ĉ|)`, whose largest value
/// is at most `h²/4 |Wm × ĉ| + h³/(12√3) |a × ĉ|` (the second term's largest, at
/// `|s| = h/(2√3)`). Along the chord the point `Q(t) - Q(t0)` projects to
/// `(t - t0)(|ch|/h - (t1 - t)(W·ĉ))`, inside `[0, |ch|]` for every `t` when
/// `h² (|Wm·ch| + h/2 |a·ch|) < |ch|²`; then the distance to the segment is the distance
/// to its line and the piece passes when `(h² (¼|Wm × ch| + h/(12√3) |a × ch|))² <
/// τ²|ch|²`. Nothing is divided or square-rooted, and the bound is exact for a parabola
/// (`a = 0`) and otherwise over it by at most the cubic term. Where it fails, the
/// largest distance itself decides: `max |g(s)|` with `g(s) = (q - s²)(α + βs)` times
/// `|ch|`, `q = h²/4`, `α = Wm × ch`, `β = a × ch`, at `s = 0` and at the roots of `g'`
/// inside the piece, `s1 = r/3β` with `r = -(α + sgn(α)√(α² + 3β²q))` and `s2 = -qβ/r`
/// (their product is `-q/3`; stable as `β` vanishes). Both comparisons are strict and
/// `τ²|ch|²` must be a normal number well above underflow, so a vanished chord, an
/// underflow or a NaN fails (and goes to the exact test of the control points).
#[inline(always)]
fn chord_bound_holds(t0: f64, t1: f64, ch: [f64; 2], a: [f64; 2], b: [f64; 2], tol2: f64) -> bool {
    let (h, tm) = (t1 - t0, 0.5 * (t0 + t1));
    let w = [b[0] + 3.0 * a[0] * tm, b[1] + 3.0 * a[1] * tm];
    let l2 = ch[0] * ch[0] + ch[1] * ch[1];
    let cross = |v: [f64; 2]| v[0] * ch[1] - v[1] * ch[0];
    let dot = |v: [f64; 2]| (v[0] * ch[0] + v[1] * ch[1]).abs();
    let h2 = h * h;
    let (alpha, beta) = (cross(w), cross(a));
    let off = h2 * (0.25 * alpha.abs() + h * CUBIC_TERM * beta.abs());
    let along = h2 * (dot(w) + 0.5 * h * dot(a));
    let rhs = tol2 * l2;
    let valid = (along < l2) & (rhs >= BOUND_FLOOR);
    if !valid || off * off < rhs {
        return valid;
    }
    let q = 0.25 * h2;
    let r = -(alpha + (alpha * alpha + 3.0 * beta * beta * q).sqrt().copysign(alpha));
    let g = |s: f64| {
        if s * s < q {
            ((q - s * s) * (alpha + beta * s)).abs()
        } else {
            0.0
        }
    };
    let best = (q * alpha).abs().max(g(r / (3.0 * beta))).max(g(-q * beta / r));
    best * best < rhs
}

/// `1/(12√3)`, the largest of `(1/4 - s²)|s|` over `|s| ≤ 1/2` (see `chord_bound_holds`).
const CUBIC_TERM: f64 = 0.048_112_522_432_468_816;

/// The least `τ²|ch|²` the chord-error bound decides (far above `f64`'s underflow, so
/// both sides of its comparison are computed to full precision).
const BOUND_FLOOR: f64 = 1e-280;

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

/// The batch's kernels written with AVX2 and FMA intrinsics, four pieces per vector.
#[cfg(target_arch = "x86_64")]
mod avx512;

#[cfg(target_arch = "x86_64")]
mod one_pass;

mod high_degree;

mod closed_form;

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{
        BETA, CHUNK, Cell, FULL, LEVIEN_DELTA, MAX_CELLS, PARABOLA_AIM, Parabola, SLOTS, UNIFORM_AIM,
    };
    use std::arch::x86_64::*;

    /// The density `ρ = √(|Q''⊥|) · inv` at `t = k · width` for `k = 0..=n` into `rho`
    /// (eight at a time; slots past `n` get values that are not used), for a plane cubic
    /// with `Q' = A t² + B t + C` given as `first = [A, B, C]` (per component) and
    /// `Q'' = 2A t + B`, from `|Q''⊥|² = (Q' × Q'')² / |Q'|²` (or `|Q''|²` where `Q'`
    /// vanishes).
    ///
    /// The density only places the vertices (every piece is then tested), so it is
    /// computed in `f32` with the reciprocal and reciprocal-square-root estimates
    /// (relative error about 10⁻³, and no use of the divider): `ρ ≈ rsqrt(rsqrt(x))` for
    /// `x = cross² · rcp(|Q'|²)`. The coefficients are first scaled by a power of four
    /// so that they are near 1 (f32's range), and `ρ` scaled back by its square root.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `n <= MAX_CELLS`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn density(
        first: [[f64; 2]; 3],
        n: usize,
        width: f64,
        inv: f64,
        rho: &mut [f64; MAX_CELLS + 8],
    ) {
        let largest = first.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        if !(largest > 0.0 && largest < 1e300) {
            // Nothing to scale (a straight or degenerate cubic, or non-finite input): the
            // f64 computation.
            for (k, r) in rho.iter_mut().enumerate().take(n + 1) {
                let t = width * k as f64;
                let [a, b, c] = first;
                let d1 = [(a[0] * t + b[0]) * t + c[0], (a[1] * t + b[1]) * t + c[1]];
                let d2 = [2.0 * a[0] * t + b[0], 2.0 * a[1] * t + b[1]];
                let s2 = d1[0] * d1[0] + d1[1] * d1[1];
                let cross = d1[0] * d2[1] - d1[1] * d2[0];
                let a2 = d2[0] * d2[0] + d2[1] * d2[1];
                let across2 = if s2 > 0.0 { cross * cross / s2 } else { a2 };
                *r = across2.max(0.0).sqrt().sqrt() * inv;
            }
            return;
        }
        // largest · 4^(-e) in [1/4, 1]: scale = 4^(-e), and ρ scales by 2^(-e).
        // From the exponent bits (largest = f · 2^p with f in [1, 2)), no logarithm.
        let p = ((largest.to_bits() >> 52) & 0x7ff) as i64 - 1023;
        let e = (p + 2).div_euclid(2).clamp(-500, 500);
        let power_of_two = |x: i64| f64::from_bits(((1023 + x) as u64) << 52);
        let scale = power_of_two(-2 * e);
        let back = power_of_two(e) * inv;
        let splat = |c: f64| _mm256_set1_ps((c * scale) as f32);
        let [a, b, c] = first;
        let (ax, ay, bx, by, cx, cy) = (
            splat(a[0]),
            splat(a[1]),
            splat(b[0]),
            splat(b[1]),
            splat(c[0]),
            splat(c[1]),
        );
        let (ax2, ay2) = (splat(2.0 * a[0]), splat(2.0 * a[1]));
        let zero = _mm256_setzero_ps();
        let width = _mm256_set1_ps(width as f32);
        let back = _mm256_set1_pd(back);
        let mut index = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
        let eight = _mm256_set1_ps(8.0);
        let mut k = 0;
        while k <= n.min(MAX_CELLS) {
            let t = _mm256_mul_ps(width, index);
            let d1x = _mm256_fmadd_ps(_mm256_fmadd_ps(ax, t, bx), t, cx);
            let d1y = _mm256_fmadd_ps(_mm256_fmadd_ps(ay, t, by), t, cy);
            let d2x = _mm256_fmadd_ps(ax2, t, bx);
            let d2y = _mm256_fmadd_ps(ay2, t, by);
            let s2 = _mm256_fmadd_ps(d1x, d1x, _mm256_mul_ps(d1y, d1y));
            let a2 = _mm256_fmadd_ps(d2x, d2x, _mm256_mul_ps(d2y, d2y));
            let cross = _mm256_fmsub_ps(d1x, d2y, _mm256_mul_ps(d1y, d2x));
            let moving = _mm256_cmp_ps(s2, _mm256_set1_ps(1e-30), _CMP_GT_OQ);
            let across2 = _mm256_blendv_ps(
                a2,
                _mm256_mul_ps(_mm256_mul_ps(cross, cross), _mm256_rcp_ps(s2)),
                moving,
            );
            // across2^(1/4); rsqrt(0) = ∞ and rsqrt(∞) = 0, so zero stays zero.
            let r = _mm256_rsqrt_ps(_mm256_rsqrt_ps(_mm256_max_ps(across2, zero)));
            let lo = _mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(r)), back);
            let hi = _mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(r, 1)), back);
            // SAFETY: k + 7 <= MAX_CELLS + 7; the array has MAX_CELLS + 8 slots.
            unsafe {
                _mm256_storeu_pd(rho.as_mut_ptr().add(k), lo);
                _mm256_storeu_pd(rho.as_mut_ptr().add(k + 4), hi);
            }
            index = _mm256_add_ps(index, eight);
            k += 8;
        }
    }

    /// The integral of the density `rho` (linear within each of the `n` cells of width
    /// `width`) at the cells' ends into `cumulative` (slot 0 is 0), returning the total:
    /// the trapezoids of four cells at a time summed as prefix sums in the vector (two
    /// shifts and adds), each vector carrying the last lane of the one before (a chain
    /// of one addition and one permutation per four cells, not one addition per cell).
    /// Slots past `n` get values from the padding, which are not used.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `n <= MAX_CELLS`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn integrate(
        rho: &[f64; MAX_CELLS + 8],
        n: usize,
        width: f64,
        cumulative: &mut [f64; MAX_CELLS + 8],
    ) -> f64 {
        let half_width = _mm256_set1_pd(0.5 * width);
        let zero = _mm256_setzero_pd();
        let mut carry = zero;
        cumulative[0] = 0.0;
        let mut k = 0;
        while k < n.min(MAX_CELLS) {
            // SAFETY: k + 4 < MAX_CELLS + 4 and k + 1 + 3 < MAX_CELLS + 8.
            unsafe {
                let (a, b) = (
                    _mm256_loadu_pd(rho.as_ptr().add(k)),
                    _mm256_loadu_pd(rho.as_ptr().add(k + 1)),
                );
                let d = _mm256_mul_pd(_mm256_add_pd(a, b), half_width);
                // [d0, d0 + d1, d1 + d2, d2 + d3], then plus [0, 0, s0, s1].
                let s = _mm256_add_pd(
                    d,
                    _mm256_blend_pd(_mm256_permute4x64_pd(d, 0b10_01_00_00), zero, 0b0001),
                );
                let s = _mm256_add_pd(s, _mm256_permute2f128_pd(s, s, 0x08));
                let v = _mm256_add_pd(s, carry);
                _mm256_storeu_pd(cumulative.as_mut_ptr().add(k + 1), v);
                carry = _mm256_permute4x64_pd(v, 0xff);
            }
            k += 4;
        }
        cumulative[n.min(MAX_CELLS)]
    }

    /// Writes the `take` vertices of `cell` whose integral targets are `first + i·step`
    /// into `t[base..]`, four at a time (the last vector may write up to three slots past
    /// them, into slots that are written again before they are read): `x = 2g / (ρ0 +
    /// √(ρ0² + 2σg))` from the cell's start, clamped to its end. Where `g = 0` the
    /// denominator's floor gives `x = 0`; `ρ0 = 0` with `σ = 0` does not occur (the cell
    /// would have no density).
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `base + take <= CHUNK + 1`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn place(cell: &Cell, first: f64, base: usize, take: usize, t: &mut [f64; SLOTS]) {
        debug_assert!(base + take <= CHUNK + 1);
        let splat = |c: f64| _mm256_set1_pd(c);
        let (r0, sigma2, start, end, step) = (
            splat(cell.r0),
            splat(cell.sigma2),
            splat(cell.start),
            splat(cell.end),
            splat(cell.step),
        );
        let r0_squared = splat(cell.r0 * cell.r0);
        let (zero, floor, two) = (_mm256_setzero_pd(), splat(f64::MIN_POSITIVE), splat(2.0));
        let mut index = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
        let four = splat(4.0);
        let first = splat(first);
        let mut i = 0;
        while i < take {
            let g = _mm256_max_pd(_mm256_fmadd_pd(step, index, first), zero);
            let disc = _mm256_max_pd(_mm256_fmadd_pd(sigma2, g, r0_squared), zero);
            let denom = _mm256_max_pd(_mm256_add_pd(r0, _mm256_sqrt_pd(disc)), floor);
            let x = _mm256_div_pd(_mm256_mul_pd(two, g), denom);
            let v = _mm256_min_pd(_mm256_add_pd(start, x), end);
            // SAFETY: base + i + 3 <= CHUNK + 3 < SLOTS.
            unsafe { _mm256_storeu_pd(t.as_mut_ptr().add(base + i), v) };
            index = _mm256_add_pd(index, four);
            i += 4;
        }
    }

    /// The cells of a curve's density in the units of the vertex count (the density
    /// times `count / total`, so each piece takes one unit of its integral), four per
    /// vector, as `place_row` reads them: `ρ0`, twice the slope, the cell's ends, the
    /// integral from its start to its first vertex, and how many vertices it holds.
    pub(super) struct CellTable {
        pub(super) r0: [f64; MAX_CELLS + 4],
        pub(super) sigma2: [f64; MAX_CELLS + 4],
        pub(super) start: [f64; MAX_CELLS + 4],
        pub(super) end: [f64; MAX_CELLS + 4],
        pub(super) g0: [f64; MAX_CELLS + 4],
        pub(super) take: [i32; MAX_CELLS + 4],
        /// `ρ0`, `ρ0²`, twice the slope and `g0` in `f32`, as `place_row` uses them.
        pub(super) single: [[f32; MAX_CELLS + 4]; 4],
    }

    impl CellTable {
        /// A table of zeros (filled by `cell_table`).
        pub(super) const fn new() -> Self {
            let zero = [0.0; MAX_CELLS + 4];
            CellTable {
                r0: zero,
                sigma2: zero,
                start: zero,
                end: zero,
                g0: zero,
                take: [0; MAX_CELLS + 4],
                single: [[0.0; MAX_CELLS + 4]; 4],
            }
        }

        /// Cell `k` for `extend_cell` (steps of one unit).
        pub(super) fn cell(&self, k: usize) -> Cell {
            Cell {
                r0: self.r0[k],
                sigma2: self.sigma2[k],
                start: self.start[k],
                end: self.end[k],
                g0: self.g0[k],
                step: 1.0,
            }
        }
    }

    /// Fills `table` for the `n` cells of width `width` from the density `rho` at their
    /// ends and its integral `cumulative` at their starts (vertex `i` where the integral
    /// reaches `i / inv_step`; vertices `1..count`, the last being the curve's end, which
    /// is not placed), and returns the most vertices a cell holds. A cell holds the
    /// vertices between `⌊c0⌋` and `⌊c1⌋` (each capped at `count - 1`), `c` being the
    /// integral at its ends in vertex units, and its first is `⌊c0⌋ + 1 - c0` past its
    /// start.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `n <= MAX_CELLS`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn cell_table(
        rho: &[f64; MAX_CELLS + 8],
        cumulative: &[f64; MAX_CELLS + 8],
        n: usize,
        width: f64,
        inv_step: f64,
        count: usize,
        table: &mut CellTable,
    ) -> usize {
        let splat = |c: f64| _mm256_set1_pd(c);
        let (scale, two_n, w, limit) = (
            splat(inv_step),
            splat(2.0 * n as f64),
            splat(width),
            splat(count.saturating_sub(1) as f64),
        );
        let mut index = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
        let cells = splat(n as f64);
        let mut largest = _mm256_setzero_pd();
        let mut k = 0;
        while k < n {
            // SAFETY: k + 4 <= MAX_CELLS + 3 < MAX_CELLS + 8 for the inputs, and k + 3 <
            // MAX_CELLS + 4 for the table.
            unsafe {
                let [r0, sigma2, g0, l0] = cells_in_units(rho, cumulative, k, scale, two_n, limit);
                let c1 = _mm256_mul_pd(_mm256_loadu_pd(cumulative.as_ptr().add(k + 1)), scale);
                let l1 = _mm256_min_pd(_mm256_round_pd(c1, _MM_FROUND_TO_NEG_INF), limit);
                let inside = _mm256_cmp_pd(index, cells, _CMP_LT_OQ);
                let take = _mm256_and_pd(_mm256_max_pd(_mm256_sub_pd(l1, l0), _mm256_setzero_pd()), inside);
                largest = _mm256_max_pd(largest, take);
                let start = _mm256_mul_pd(index, w);
                let put =
                    |a: &mut [f64; MAX_CELLS + 4], v: __m256d| _mm256_storeu_pd(a.as_mut_ptr().add(k), v);
                put(&mut table.r0, r0);
                put(&mut table.sigma2, sigma2);
                put(&mut table.start, start);
                put(&mut table.end, _mm256_add_pd(start, w));
                put(&mut table.g0, g0);
                _mm_storeu_si128(table.take.as_mut_ptr().add(k).cast(), _mm256_cvttpd_epi32(take));
                for (row, value) in [r0, _mm256_mul_pd(r0, r0), sigma2, g0].into_iter().enumerate() {
                    _mm_storeu_ps(table.single[row].as_mut_ptr().add(k), _mm256_cvtpd_ps(value));
                }
            }
            index = _mm256_add_pd(index, splat(4.0));
            k += 4;
        }
        let high = _mm_max_pd(_mm256_castpd256_pd128(largest), _mm256_extractf128_pd(largest, 1));
        _mm_cvtsd_f64(_mm_max_sd(high, _mm_unpackhi_pd(high, high))) as usize
    }

    /// Cells `k..k + 4` in vertex units, from the density `rho` and its integral
    /// `cumulative` (`scale`: the vertex count over the integral, `two_n`: twice the cell
    /// count, `limit`: the last vertex's index): `[ρ0, 2σ, g0, l0]`, the density at the
    /// cell's start, twice its slope, the integral from the start to the first vertex
    /// and the floor of the integral at the start (capped at `limit`; `min` gives the cap
    /// for NaN). (`cell_table` and the one-pass kernel.)
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `k + 4 <= MAX_CELLS + 7`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn cells_in_units(
        rho: &[f64; MAX_CELLS + 8],
        cumulative: &[f64; MAX_CELLS + 8],
        k: usize,
        scale: __m256d,
        two_n: __m256d,
        limit: __m256d,
    ) -> [__m256d; 4] {
        // SAFETY: k + 1 + 3 < MAX_CELLS + 8 (the caller's bound).
        let at = |a: &[f64; MAX_CELLS + 8], i: usize| unsafe { _mm256_loadu_pd(a.as_ptr().add(i)) };
        let r0 = _mm256_mul_pd(at(rho, k), scale);
        let r1 = _mm256_mul_pd(at(rho, k + 1), scale);
        let c0 = _mm256_mul_pd(at(cumulative, k), scale);
        let l0 = _mm256_min_pd(_mm256_round_pd(c0, _MM_FROUND_TO_NEG_INF), limit);
        let sigma2 = _mm256_mul_pd(_mm256_sub_pd(r1, r0), two_n);
        let g0 = _mm256_sub_pd(_mm256_add_pd(l0, _mm256_set1_pd(1.0)), c0);
        [r0, sigma2, g0, l0]
    }

    /// Places the vertices of cell `k` of `table` into `t[base..]`, `vectors` vectors of
    /// eight (slots past the cell's count are filled with values that later cells or the
    /// curve's end overwrite): `x = 2g / (ρ0 + √(ρ0² + 2σg))` from the cell's start,
    /// `g = g0 + i`, in `f32` with the square root and the reciprocal estimated and
    /// refined by one Newton step (relative error a few units in `f32`'s last place), and
    /// `t = start + x` in `f64`. For cells of at most `WIDE` vertices: in vertex units
    /// their density is below `2·(WIDE + 1)/width` (the integral over the cell is at
    /// most `WIDE + 1` and the density linear), so `ρ²` is in `f32`'s range, and their
    /// vertices are at least `width / (2·(WIDE + 1))` apart, far more than the error, so
    /// they stay in order. The density at the vertices is floored at `10⁻¹⁵` (a vertex
    /// where it vanishes, at `g = 0`, stays at `x = 0`).
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `k < MAX_CELLS` and
    /// `base + 8·vectors <= SLOTS`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn place_row(
        table: &CellTable,
        k: usize,
        vectors: usize,
        base: usize,
        t: &mut [f64; SLOTS],
    ) {
        debug_assert!(k < MAX_CELLS && base + 8 * vectors <= SLOTS);
        let splat = |c: f32| _mm256_set1_ps(c);
        let [r0, r0_squared, sigma2, g0] = table.single.each_ref().map(|row| _mm256_broadcast_ss(&row[k]));
        let (start, end) = (
            _mm256_broadcast_sd(&table.start[k]),
            _mm256_broadcast_sd(&table.end[k]),
        );
        let mut g = _mm256_add_ps(g0, _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0));
        for i in 0..vectors {
            let x = cell_offset(r0, r0_squared, sigma2, g);
            let lo = _mm256_cvtps_pd(_mm256_castps256_ps128(x));
            let hi = _mm256_cvtps_pd(_mm256_extractf128_ps(x, 1));
            // SAFETY: base + 8i + 7 < SLOTS (the caller's bound).
            unsafe {
                let at = t.as_mut_ptr().add(base + 8 * i);
                _mm256_storeu_pd(at, _mm256_min_pd(_mm256_add_pd(start, lo), end));
                _mm256_storeu_pd(at.add(4), _mm256_min_pd(_mm256_add_pd(start, hi), end));
            }
            g = _mm256_add_ps(g, splat(8.0));
        }
    }

    /// Appends the plane vertices `(x[i], y[i])` at parameters `t[i]` (mapped to `offset +
    /// scale·t`, a product and a sum as `append_plane` computes it) for `i` in `range` to
    /// an `f64` polyline, four at a time in one loop (where `append_plane` has a loop per
    /// array, each with a data-dependent exit: 4 % of the time of a random cubic at 0.1).
    /// The last vector reads up to three slots past the range, and writes into the
    /// polylines' spare room.
    ///
    /// # Safety
    /// The processor must have AVX2.
    ///
    /// # Panics
    /// If `t`, `x` or `y` holds fewer than `range.end + 3` slots, or the range is empty
    /// the wrong way round.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn append_plane_f64(
        out: &mut super::Polyline<glam::DVec2>,
        [t, x, y]: [&[f64]; 3],
        range: std::ops::Range<usize>,
        (offset, scale): (f64, f64),
    ) {
        assert!(range.start <= range.end && range.end + 3 <= t.len().min(x.len()).min(y.len()));
        let n = range.end - range.start;
        out.points.reserve(n + 3);
        out.params.reserve(n + 3);
        let (offset, scale) = (_mm256_set1_pd(offset), _mm256_set1_pd(scale));
        // SAFETY: the spare room holds n + 3 slots, and DVec2 is two f64 (`repr(C)`).
        let points = unsafe { out.points.as_mut_ptr().add(out.points.len()).cast::<f64>() };
        let params = unsafe { out.params.as_mut_ptr().add(out.params.len()) };
        let mut i = 0;
        while i < n {
            let k = range.start + i;
            // SAFETY: k + 3 < range.end + 3 <= a.len() (asserted above).
            let load = |a: &[f64]| unsafe { _mm256_loadu_pd(a.as_ptr().add(k)) };
            let (xs, ys, ts) = (load(x), load(y), load(t));
            // SAFETY: i + 3 < n + 3 slots of spare room.
            unsafe { store_plane4(points.add(2 * i), params.add(i), [xs, ys, ts], (offset, scale)) };
            i += 4;
        }
        // SAFETY: the first n spare slots of both were written just above.
        unsafe {
            out.points.set_len(out.points.len() + n);
            out.params.set_len(out.params.len() + n);
        }
    }

    /// Four plane vertices (`[x, y, t]` in vectors) as points `[x, y]` in order from
    /// `points` and parameters `offset + scale·t` from `params`.
    ///
    /// # Safety
    /// The processor must have AVX2; `points` must have room for eight `f64`, `params`
    /// for four.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    unsafe fn store_plane4(
        points: *mut f64,
        params: *mut f64,
        [xs, ys, ts]: [__m256d; 3],
        (offset, scale): (__m256d, __m256d),
    ) {
        // [x0, y0, x2, y2] and [x1, y1, x3, y3], then the points in order.
        let (even, odd) = (_mm256_unpacklo_pd(xs, ys), _mm256_unpackhi_pd(xs, ys));
        // SAFETY: the caller's bounds.
        unsafe {
            _mm256_storeu_pd(points, _mm256_permute2f128_pd(even, odd, 0x20));
            _mm256_storeu_pd(points.add(4), _mm256_permute2f128_pd(even, odd, 0x31));
            _mm256_storeu_pd(params, _mm256_add_pd(offset, _mm256_mul_pd(scale, ts)));
        }
    }

    /// `super::draw_uniform` for `f64` plane curves, four vertices a vector: `t = i·step`
    /// for `i` in `1..count`, the points by Horner's rule from the power form `coef`
    /// (fused), then the curve's `end` at `t = 1`.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `count >= 1`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn draw_uniform_f64(
        out: &mut super::Polyline<glam::DVec2>,
        coef: &[[f64; 4]; 2],
        (count, step): (usize, f64),
        end: glam::DVec2,
        (offset, scale): (f64, f64),
    ) {
        let n = count;
        out.points.reserve(n + 3);
        out.params.reserve(n + 3);
        let s = _mm256_set1_pd;
        let [[ax, bx, cx, dx], [ay, by, cy, dy]] = *coef;
        let (ax, bx, cx, dx) = (s(ax), s(bx), s(cx), s(dx));
        let (ay, by, cy, dy) = (s(ay), s(by), s(cy), s(dy));
        let (offset_v, scale_v, step) = (s(offset), s(scale), s(step));
        let len = (out.points.len(), out.params.len());
        // SAFETY: the spare room holds n + 3 slots, and DVec2 is two f64 (`repr(C)`).
        let points = unsafe { out.points.as_mut_ptr().add(len.0).cast::<f64>() };
        let params = unsafe { out.params.as_mut_ptr().add(len.1) };
        let mut index = _mm256_setr_pd(1.0, 2.0, 3.0, 4.0);
        let mut i = 0;
        while i + 1 < n {
            let t = _mm256_mul_pd(step, index);
            let xs = _mm256_fmadd_pd(_mm256_fmadd_pd(_mm256_fmadd_pd(ax, t, bx), t, cx), t, dx);
            let ys = _mm256_fmadd_pd(_mm256_fmadd_pd(_mm256_fmadd_pd(ay, t, by), t, cy), t, dy);
            // SAFETY: i + 3 < n + 2 slots of spare room.
            unsafe { store_plane4(points.add(2 * i), params.add(i), [xs, ys, t], (offset_v, scale_v)) };
            index = _mm256_add_pd(index, s(4.0));
            i += 4;
        }
        // SAFETY: slot n - 1 is in the spare room; the first n were written (the last just
        // here, over what the vectors put past the curve's end).
        unsafe {
            out.points.as_mut_ptr().add(len.0 + n - 1).write(end);
            params.add(n - 1).write(offset + scale);
            out.points.set_len(len.0 + n);
            out.params.set_len(len.1 + n);
        }
    }

    /// The offsets `x = 2g / (ρ0 + √(ρ0² + 2σg))` from their cell's start of eight vertices
    /// with integral targets `g` (floored at 0) in cells with `ρ0`, `ρ0²` and `2σ` (in
    /// vertex units), in `f32`: the square root and the reciprocal from their estimates
    /// refined by one Newton step each (relative error a few units in the last place),
    /// the discriminant floored at `10⁻³⁰`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn cell_offset(r0: __m256, r0_squared: __m256, sigma2: __m256, g: __m256) -> __m256 {
        let splat = _mm256_set1_ps;
        let g = _mm256_max_ps(g, _mm256_setzero_ps());
        let disc = _mm256_max_ps(_mm256_fmadd_ps(sigma2, g, r0_squared), splat(1e-30));
        let r = _mm256_rsqrt_ps(disc);
        // Newton: r ← r (3/2 - disc r² / 2), then √disc = disc · r.
        let r = _mm256_mul_ps(
            r,
            _mm256_fnmadd_ps(_mm256_mul_ps(splat(0.5), disc), _mm256_mul_ps(r, r), splat(1.5)),
        );
        let denom = _mm256_fmadd_ps(disc, r, r0);
        let y = _mm256_rcp_ps(denom);
        // Newton: y ← y (2 - denom y).
        let y = _mm256_mul_ps(y, _mm256_fnmadd_ps(denom, y, splat(2.0)));
        _mm256_mul_ps(_mm256_add_ps(g, g), y)
    }

    /// A `Parabola` constructor compiled for `$features`: `Parabola::build` with the end
    /// inverses of `$inverse` (two values per vector) and the vertices' parameter as
    /// `Parabola::place_avx2` computes it.
    macro_rules! vector_constructor {
        ($(#[$doc:meta])* $name:ident, $features:literal, $inverse:ident) => {
            $(#[$doc])*
            #[target_feature(enable = $features)]
            #[inline]
            pub(super) fn $name(a: [f64; 2], b: [f64; 2], c: [f64; 2], tol: f64) -> Option<Self> {
                let pair = |v: __m128d| [_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v))];
                Self::build(
                    a,
                    b,
                    c,
                    tol,
                    |[u0, u1]| pair($inverse(_mm_setr_pd(u0, u1))),
                    |k, apex, [y0, y1]| pair(_mm_fmadd_pd(_mm_set1_pd(k), j(_mm_setr_pd(y0, y1)), _mm_set1_pd(apex))),
                )
            }
        };
    }

    impl Parabola {
        vector_constructor!(
            /// [`Parabola::new`] with the end inverses from `f32` estimates (see
            /// `inverse_j`), two values per vector.
            ///
            /// # Safety
            /// The processor must have AVX2 and FMA.
            new_avx2, "avx2,fma", inverse_j
        );

        vector_constructor!(
            /// [`Parabola::new_avx2`] with the end inverses of `inverse_j_vl`.
            ///
            /// # Safety
            /// The processor must have AVX-512F, AVX-512VL, AVX2 and FMA.
            new_avx512vl, "avx512f,avx512vl,avx2,fma", inverse_j_vl
        );

        /// Writes the parameters of vertices `first..first + take` into
        /// `t[base..base + take]`, four at a time (the last vector may write up to three
        /// slots past them, which are written again before they are read):
        /// `t = t* + k J(y0 + i·step)`, kept within `[0, 1]`.
        ///
        /// # Safety
        /// The processor must have AVX2 and FMA; `base + take + 3 <= SLOTS`.
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) unsafe fn place_avx2(&self, first: usize, take: usize, base: usize, t: &mut [f64; SLOTS]) {
            debug_assert!(base + take + 3 <= SLOTS);
            let s = _mm256_set1_pd;
            // (Equal steps of `t` are drawn by `draw_uniform`, never placed here.)
            debug_assert!(!self.is_uniform());
            let (apex, k, step) = (s(self.apex), s(self.k), s(self.step));
            let y0 = s(self.y0 + self.step * first as f64);
            let (beta2, base_j) = (s(BETA * BETA), s(1.0 - BETA));
            let (zero, one) = (_mm256_setzero_pd(), s(1.0));
            let mut index = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
            let mut i = 0;
            while i < take {
                let y = _mm256_fmadd_pd(step, index, y0);
                let r = _mm256_sqrt_pd(_mm256_fmadd_pd(_mm256_mul_pd(y, y), s(0.25), beta2));
                let u = _mm256_mul_pd(y, _mm256_add_pd(base_j, r));
                let v = _mm256_min_pd(_mm256_max_pd(_mm256_fmadd_pd(k, u, apex), zero), one);
                // SAFETY: base + i + 3 < SLOTS (the caller's bound).
                unsafe { _mm256_storeu_pd(t.as_mut_ptr().add(base + i), v) };
                index = _mm256_add_pd(index, s(4.0));
                i += 4;
            }
        }
    }

    /// `J(y) = y (1 - β + √(β² + y²/4))` for two values (as `levien_j`, with a fused
    /// multiply-add).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn j(y: __m128d) -> __m128d {
        let s = |c: f64| _mm_set1_pd(c);
        let r = _mm_sqrt_pd(_mm_fmadd_pd(_mm_mul_pd(y, y), s(0.25), s(BETA * BETA)));
        _mm_mul_pd(y, _mm_add_pd(s(1.0 - BETA), r))
    }

    /// `inverse_j` for the tests.
    #[cfg(test)]
    pub(super) fn inverse_j_for_test(u: __m128d) -> __m128d {
        // SAFETY: the caller has checked for AVX2 and FMA.
        unsafe { inverse_j(u) }
    }

    /// `J⁻¹(u)` for two values: Levien's `I(u) ≈ u / (1 - δ + (δ⁴ + u²/4)^¼)`
    /// (`δ = 0.67`, within 3 %) in `f32` from the reciprocal and reciprocal-square-root
    /// estimates (a start, so their 10⁻³ do not matter), then one Newton step on
    /// `J(y) = u` in `f64`, `y ← y - (J(y) - u) r / ((1 - β + r) r + y²/4)` with
    /// `r = √(β² + y²/4)` (one division). `|u| ≤ 10¹²`.
    /// (Two lanes of `inverse_j4`, whose other two hold zeros: the same operations, so
    /// one curve's plan and four curves' plans in lanes agree to the bit.)
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn inverse_j(u: __m128d) -> __m128d {
        _mm256_castpd256_pd128(inverse_j4(_mm256_zextpd128_pd256(u)))
    }

    /// `J⁻¹` for four values (see `inverse_j`).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn inverse_j4(u: __m256d) -> __m256d {
        let s = |c: f64| _mm256_set1_pd(c);
        let f = |c: f32| _mm_set1_ps(c);
        let u32 = _mm256_cvtpd_ps(u);
        let d = LEVIEN_DELTA as f32;
        let q = _mm_fmadd_ps(_mm_mul_ps(u32, u32), f(0.25), f(d * d * d * d));
        let den = _mm_add_ps(f(1.0 - d), _mm_rsqrt_ps(_mm_rsqrt_ps(q)));
        let y = _mm256_cvtps_pd(_mm_mul_ps(u32, _mm_rcp_ps(den)));
        let quarter_y2 = _mm256_mul_pd(s(0.25), _mm256_mul_pd(y, y));
        let r = _mm256_sqrt_pd(_mm256_add_pd(s(BETA * BETA), quarter_y2));
        let base = _mm256_add_pd(s(1.0 - BETA), r);
        let j = _mm256_mul_pd(y, base);
        let step = _mm256_div_pd(
            _mm256_mul_pd(_mm256_sub_pd(j, u), r),
            _mm256_fmadd_pd(base, r, quarter_y2),
        );
        _mm256_sub_pd(y, step)
    }

    impl Parabola {
        /// `Parabola::new_avx2` for four cubics at once, one per lane (`coefs`: their
        /// power coefficients `[a, b, c, d]` per component, `tols`: their tolerances),
        /// with the same operations in the same order, so the same bits; lanes whose
        /// cubic is not nearly a parabola (or is outside `build`'s limits) get `None`.
        ///
        /// # Safety
        /// The processor must have AVX2 and FMA.
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) unsafe fn new4(coefs: &[[[f64; 4]; 2]; 4], tols: [f64; 4]) -> [Option<Self>; 4] {
            macro_rules! lanes {
                ($d:expr, $k:expr) => {
                    _mm256_setr_pd(
                        coefs[0][$d][$k],
                        coefs[1][$d][$k],
                        coefs[2][$d][$k],
                        coefs[3][$d][$k],
                    )
                };
            }
            let tol = _mm256_setr_pd(tols[0], tols[1], tols[2], tols[3]);
            // SAFETY: the processor has AVX2 and FMA (this function's condition).
            unsafe {
                Self::new_lanes(
                    [lanes!(0, 0), lanes!(1, 0)],
                    [lanes!(0, 1), lanes!(1, 1)],
                    [lanes!(0, 2), lanes!(1, 2)],
                    tol,
                )
            }
        }

        /// `new4` from the power coefficients `a`, `b`, `c` (per component, a cubic per
        /// lane) and the tolerances in vectors.
        ///
        /// # Safety
        /// The processor must have AVX2 and FMA.
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) unsafe fn new_lanes(
            [ax, ay]: [__m256d; 2],
            [bx, by]: [__m256d; 2],
            [cx, cy]: [__m256d; 2],
            tol: __m256d,
        ) -> [Option<Self>; 4] {
            let s = _mm256_set1_pd;
            let (mul, add, sub, div) = (_mm256_mul_pd, _mm256_add_pd, _mm256_sub_pd, _mm256_div_pd);
            let abs = |v: __m256d| _mm256_andnot_pd(s(-0.0), v);
            let (le, lt, gt) = (
                |a, b| _mm256_cmp_pd(a, b, _CMP_LE_OQ),
                |a, b| _mm256_cmp_pd(a, b, _CMP_LT_OQ),
                |a, b| _mm256_cmp_pd(a, b, _CMP_GT_OQ),
            );
            let and = _mm256_and_pd;
            // As `build`, lane by lane.
            let (b2x, b2y) = (mul(s(2.0), bx), mul(s(2.0), by));
            let a2 = add(mul(b2x, b2x), mul(b2y, b2y));
            let cubic = mul(s(9.0), add(mul(ax, ax), mul(ay, ay)));
            let kappa = abs(sub(mul(b2x, cy), mul(b2y, cx)));
            let dot = add(mul(b2x, cx), mul(b2y, cy));
            let mut ok = and(
                and(
                    le(mul(cubic, s(1_048_576.0)), mul(s(0.25), a2)),
                    gt(
                        kappa,
                        mul(mul(s(1e-9), _mm256_sqrt_pd(a2)), add(abs(cx), abs(cy))),
                    ),
                ),
                and(le(abs(dot), mul(s(1e6), a2)), lt(a2, s(1e300))),
            );
            let first = ok;
            let apex = div(_mm256_xor_pd(dot, s(-0.0)), a2);
            let inv_2k = div(s(0.5), kappa);
            let (u0, u1) = (mul(dot, inv_2k), mul(add(a2, dot), inv_2k));
            ok = and(ok, and(le(abs(u0), s(1e12)), le(abs(u1), s(1e12))));
            let (y0, y1) = (inverse_j4(u0), inverse_j4(u1));
            let scale = div(
                div(kappa, _mm256_sqrt_pd(mul(a2, _mm256_sqrt_pd(a2)))),
                _mm256_sqrt_pd(mul(s(2.0 * PARABOLA_AIM), tol)),
            );
            let total = mul(scale, sub(y1, y0));
            ok = and(ok, and(le(s(0.0), total), lt(total, s(1e7))));
            let count = _mm256_max_pd(_mm256_round_pd(total, _MM_FROUND_TO_POS_INF), s(1.0));
            // `uniform_count`, lane by lane (taken where the first checks passed, whatever
            // the closed form's).
            let norm_a = add(abs(ax), abs(ay));
            let norm_b = add(abs(bx), abs(by));
            let slowest = _mm256_min_pd(_mm256_max_pd(apex, s(0.0)), s(1.0));
            let (sx, sy) = (add(mul(b2x, slowest), cx), add(mul(b2y, slowest), cy));
            let speed = _mm256_sqrt_pd(add(mul(sx, sx), mul(sy, sy)));
            let across = add(mul(s(0.5), kappa), mul(mul(s(4.0), norm_a), norm_b));
            let least = sub(speed, mul(s(3.25), norm_a));
            let pieces = _mm256_max_pd(
                _mm256_round_pd(
                    _mm256_sqrt_pd(div(
                        add(across, mul(mul(s(3.0), norm_a), least)),
                        mul(least, mul(tol, s(4.0 * UNIFORM_AIM))),
                    )),
                    _MM_FROUND_TO_POS_INF,
                ),
                s(1.0),
            );
            let mean = add(add(mul(a2, s(1.0 / 3.0)), dot), add(mul(cx, cx), mul(cy, cy)));
            let (fewer, tol_aimed, half) = (
                sub(pieces, s(1.0)),
                mul(tol, s(4.0 * PARABOLA_AIM)),
                mul(s(0.5), kappa),
            );
            let within = lt(
                mul(
                    mul(mul(mul(fewer, fewer), mul(fewer, fewer)), mean),
                    mul(tol_aimed, tol_aimed),
                ),
                mul(half, half),
            );
            let holds = and(
                and(first, and(gt(least, s(0.0)), lt(pieces, s(1e7)))),
                gt(
                    mul(sub(speed, mul(s(3.5), norm_a)), pieces),
                    mul(s(1.01), add(mul(s(3.0), norm_a), norm_b)),
                ),
            );
            let early = and(holds, within);
            let k = div(mul(s(2.0), kappa), a2);
            let j = |y: __m256d| {
                let r = _mm256_sqrt_pd(_mm256_fmadd_pd(mul(y, y), s(0.25), s(BETA * BETA)));
                mul(y, add(s(1.0 - BETA), r))
            };
            let (lo, hi) = (_mm256_fmadd_pd(k, j(y0), apex), _mm256_fmadd_pd(k, j(y1), apex));
            let inv = div(s(1.0), sub(hi, lo));
            ok = and(ok, and(gt(inv, s(0.0)), lt(inv, s(1e300))));
            let uniform = _mm256_or_pd(early, and(and(holds, ok), le(pieces, count)));
            let step = _mm256_blendv_pd(div(sub(y1, y0), count), div(s(1.0), pieces), uniform);
            let count = _mm256_blendv_pd(count, pieces, uniform);
            let keep = |v: __m256d| _mm256_andnot_pd(uniform, v);
            let out = |v: __m256d| {
                let mut a = [0.0; 4];
                // SAFETY: four lanes into four slots.
                unsafe { _mm256_storeu_pd(a.as_mut_ptr(), v) };
                a
            };
            let (apex, k, y0, step, count) = (
                out(keep(mul(sub(apex, lo), inv))),
                out(keep(mul(k, inv))),
                out(keep(y0)),
                out(step),
                out(count),
            );
            let ok = _mm256_movemask_pd(_mm256_or_pd(ok, uniform));
            std::array::from_fn(|lane| {
                (ok >> lane & 1 == 1).then(|| Parabola {
                    apex: apex[lane],
                    k: k[lane],
                    y0: y0[lane],
                    step: step[lane],
                    count: count[lane] as usize,
                })
            })
        }
    }

    /// The fronts of up to four `f64` plane cubics of a run (`plan_front`, to the bit,
    /// on processors with AVX2 and FMA but not AVX-512), one per lane: the tolerance's
    /// floor, the flat test of `flat_within` and `cheap_bound_holds`, the power form and
    /// the parabolas of `Parabola::new_lanes`, with the same operations in the same
    /// order. (Without closures, which do not take their caller's target features.)
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `1 <= curves.len()`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn plane_fronts4(
        curves: &[super::CubicBez<glam::DVec2>],
        tol: f64,
        fronts: &mut [Option<super::Front<glam::DVec2>>; 4],
    ) {
        use super::Front;
        macro_rules! s {
            ($c:expr) => {
                _mm256_set1_pd($c)
            };
        }
        macro_rules! abs {
            ($v:expr) => {
                _mm256_andnot_pd(s!(-0.0), $v)
            };
        }
        macro_rules! cmp {
            ($a:expr, $op:ident, $b:expr) => {
                _mm256_cmp_pd($a, $b, $op)
            };
        }
        let (mul, add, sub) = (_mm256_mul_pd, _mm256_add_pd, _mm256_sub_pd);
        let n = curves.len().min(4);
        // Lanes past the curves hold copies of the last.
        let (c0, c1, c2, c3) = (
            &curves[0],
            &curves[1.min(n - 1)],
            &curves[2.min(n - 1)],
            &curves[3.min(n - 1)],
        );
        macro_rules! gather {
            ($p:ident) => {
                [
                    _mm256_setr_pd(c0.$p.x, c1.$p.x, c2.$p.x, c3.$p.x),
                    _mm256_setr_pd(c0.$p.y, c1.$p.y, c2.$p.y, c3.$p.y),
                ]
            };
        }
        let (p0, p1, p2, p3) = (gather!(p0), gather!(p1), gather!(p2), gather!(p3));
        // The floor (as `plan_flat`; `max` with the coordinate first keeps the larger and
        // skips a NaN coordinate, as `f64::max` does).
        let mut size = _mm256_setzero_pd();
        for v in [p0[0], p0[1], p1[0], p1[1], p2[0], p2[1], p3[0], p3[1]] {
            size = _mm256_max_pd(abs!(v), size);
        }
        // The lanes of finite extreme coordinates (as `plan_flat`), flattened scaled.
        let asked = tol;
        let extreme = _mm256_movemask_pd(_mm256_and_pd(
            _mm256_or_pd(
                cmp!(size, _CMP_GT_OQ, s!(super::EXTREME)),
                _mm256_and_pd(
                    cmp!(size, _CMP_LT_OQ, s!(1.0 / super::EXTREME)),
                    cmp!(size, _CMP_GT_OQ, s!(0.0)),
                ),
            ),
            cmp!(size, _CMP_LT_OQ, s!(f64::INFINITY)),
        ));
        let floor = add(mul(s!(1024.0 * f64::EPSILON), size), s!(0.0));
        let tol = sub(_mm256_max_pd(s!(tol), floor), s!(0.0));
        // `flat_within`.
        let (cx, cy) = (sub(p3[0], p0[0]), sub(p3[1], p0[1]));
        let (v0x, v0y) = (mul(sub(p1[0], p0[0]), s!(3.0)), mul(sub(p1[1], p0[1]), s!(3.0)));
        let (v1x, v1y) = (mul(sub(p3[0], p2[0]), s!(3.0)), mul(sub(p3[1], p2[1]), s!(3.0)));
        let l2 = add(mul(cx, cx), mul(cy, cy));
        let (e0, e1) = (add(mul(cx, v0x), mul(cy, v0y)), add(mul(cx, v1x), mul(cy, v1y)));
        let (s0, s1) = (sub(mul(cx, v0y), mul(cy, v0x)), sub(mul(cx, v1y), mul(cy, v1x)));
        let (x0, x1) = (abs!(s0), abs!(s1));
        let opposite = cmp!(mul(s0, s1), _CMP_GT_OQ, s!(0.0));
        let tol2 = mul(tol, tol);
        // `cheap_bound_holds`.
        let larger = _mm256_blendv_pd(x1, x0, cmp!(x0, _CMP_GT_OQ, x1));
        let three_l2 = mul(s!(3.0), l2);
        let on_chord = _mm256_and_pd(
            _mm256_and_pd(cmp!(e0, _CMP_GE_OQ, s!(0.0)), cmp!(e0, _CMP_LE_OQ, three_l2)),
            _mm256_and_pd(cmp!(e1, _CMP_GE_OQ, s!(0.0)), cmp!(e1, _CMP_LE_OQ, three_l2)),
        );
        let by_max = mul(s!(0.25), larger);
        let by_sum = mul(s!(4.0 / 27.0), add(x0, x1));
        let same_side = _mm256_blendv_pd(by_sum, by_max, cmp!(by_max, _CMP_LT_OQ, by_sum));
        let m = _mm256_blendv_pd(same_side, mul(s!(4.0 / 27.0), larger), opposite);
        let (sum, delta) = (add(x0, x1), sub(x1, x0));
        let shape = add(mul(mul(s!(4.0), sum), sum), mul(delta, delta));
        let by_shape = _mm256_andnot_pd(
            opposite,
            _mm256_and_pd(
                cmp!(shape, _CMP_GE_OQ, s!(1e-140)),
                cmp!(
                    mul(shape, shape),
                    _CMP_LE_OQ,
                    mul(mul(mul(s!(1024.0), sum), sum), mul(tol2, l2))
                ),
            ),
        );
        let flat = _mm256_and_pd(
            _mm256_and_pd(cmp!(l2, _CMP_GT_OQ, s!(0.0)), on_chord),
            _mm256_or_pd(cmp!(mul(m, m), _CMP_LE_OQ, mul(tol2, l2)), by_shape),
        );
        let flat = _mm256_movemask_pd(flat) as usize;
        let mut tols = [0.0; 4];
        // SAFETY: four lanes into four slots.
        unsafe { _mm256_storeu_pd(tols.as_mut_ptr(), tol) };
        let used = (1usize << n) - 1;
        let mut parabolas = [None; 4];
        if flat & used != used {
            // `power_form`, per component.
            macro_rules! power {
                ($d:expr) => {{
                    let (q0, q1, q2) = (p0[$d], p1[$d], p2[$d]);
                    [
                        add(
                            add(
                                add(_mm256_xor_pd(q0, s!(-0.0)), mul(q1, s!(3.0))),
                                mul(q2, s!(-3.0)),
                            ),
                            p3[$d],
                        ),
                        add(add(mul(q0, s!(3.0)), mul(q1, s!(-6.0))), mul(q2, s!(3.0))),
                        add(mul(q0, s!(-3.0)), mul(q1, s!(3.0))),
                    ]
                }};
            }
            let (px, py) = (power!(0), power!(1));
            // `build`'s first condition, nearly a parabola (`|3a| ≤ |b|/1024`), alone
            // first: a group of cubics that are not (random curves) skips the plan.
            let (b2x, b2y) = (mul(s!(2.0), px[1]), mul(s!(2.0), py[1]));
            let a2 = add(mul(b2x, b2x), mul(b2y, b2y));
            let cubic = mul(s!(9.0), add(mul(px[0], px[0]), mul(py[0], py[0])));
            let near =
                _mm256_movemask_pd(cmp!(mul(cubic, s!(1_048_576.0)), _CMP_LE_OQ, mul(s!(0.25), a2))) as usize;
            if near & !flat & used != 0 {
                // SAFETY: the processor has AVX2 and FMA (this function's condition).
                parabolas =
                    unsafe { Parabola::new_lanes([px[0], py[0]], [px[1], py[1]], [px[2], py[2]], tol) };
            }
        }
        for (lane, front) in fronts.iter_mut().enumerate() {
            *front = if lane >= n {
                None
            } else if extreme >> lane & 1 == 1 {
                Some(Front::Extreme(asked))
            } else if flat >> lane & 1 == 1 {
                Some(Front::Flat)
            } else if let Some(parabola) = parabolas[lane] {
                Some(Front::Parabola(parabola, tols[lane]))
            } else {
                Some(Front::Cells(tols[lane]))
            };
        }
    }

    /// `inverse_j` on processors with AVX-512VL, with a shorter chain: the start from the
    /// 14-bit `f64` estimates (no conversions to `f32`), and in the Newton step `r` as
    /// `s·rsqrt(s)` and the division as a product with the reciprocal estimate (no
    /// divider: the plan of an outline piece is a chain of roots and divisions, and
    /// this takes about a quarter of its length off). The estimates' relative error
    /// `δ < 2⁻¹⁴` makes the step solve `J̃(y) = u` for a `J̃` within `δ` of `J`, so the
    /// result moves by at most `6.1·10⁻⁵` relative; the step itself (at most 3 % of `y`)
    /// is off by `δ` of itself. (The vertices are still placed with the exact `J`.)
    #[target_feature(enable = "avx512f,avx512vl,avx2,fma")]
    #[inline]
    fn inverse_j_vl(u: __m128d) -> __m128d {
        let s = |c: f64| _mm_set1_pd(c);
        let d = LEVIEN_DELTA;
        let q = _mm_fmadd_pd(_mm_mul_pd(u, u), s(0.25), s(d * d * d * d));
        let den = _mm_add_pd(s(1.0 - d), _mm_rsqrt14_pd(_mm_rsqrt14_pd(q)));
        let y = _mm_mul_pd(u, _mm_rcp14_pd(den));
        let quarter_y2 = _mm_mul_pd(s(0.25), _mm_mul_pd(y, y));
        let square = _mm_add_pd(s(BETA * BETA), quarter_y2);
        let r = _mm_mul_pd(square, _mm_rsqrt14_pd(square));
        let base = _mm_add_pd(s(1.0 - BETA), r);
        let j = _mm_mul_pd(y, base);
        let step = _mm_mul_pd(
            _mm_mul_pd(_mm_sub_pd(j, u), r),
            _mm_rcp14_pd(_mm_fmadd_pd(base, r, quarter_y2)),
        );
        _mm_sub_pd(y, step)
    }

    /// `inverse_j_vl` for the tests.
    ///
    /// # Safety
    /// The processor must have AVX-512F and AVX-512VL.
    #[cfg(test)]
    #[target_feature(enable = "avx512f,avx512vl,avx2,fma")]
    pub(super) unsafe fn inverse_j_vl_for_test(u: __m128d) -> __m128d {
        inverse_j_vl(u)
    }

    /// The cubic's power form as vectors of four equal lanes (the chord-error bound
    /// needs only its `a` and `b`).
    #[derive(Clone, Copy)]
    pub(super) struct Poly4 {
        point: [[__m256d; 4]; 2],
    }

    impl Poly4 {
        /// From the power coefficients `[a, b, c, d]` per component.
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) fn new(coef: &[[f64; 4]; 2]) -> Self {
            let s = |c: f64| _mm256_set1_pd(c);
            let [a, b] = coef;
            Poly4 {
                point: [
                    [s(a[0]), s(a[1]), s(a[2]), s(a[3])],
                    [s(b[0]), s(b[1]), s(b[2]), s(b[3])],
                ],
            }
        }

        /// `Q` at `t` (Horner): `(x, y)`.
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) fn at(&self, t: __m256d) -> [__m256d; 2] {
            let point = |[a, b, c, d]: [__m256d; 4]| {
                _mm256_fmadd_pd(_mm256_fmadd_pd(_mm256_fmadd_pd(a, t, b), t, c), t, d)
            };
            [point(self.point[0]), point(self.point[1])]
        }

        /// `chord_bound_holds` for four pieces from `ta` to `tb` with chords
        /// `(cx, cy)`: all bits set in the lanes that pass (the exact refinement only
        /// where the bound fails in one of `lanes`).
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) fn chord4(
            &self,
            ta: __m256d,
            tb: __m256d,
            cx: __m256d,
            cy: __m256d,
            tol2: __m256d,
            lanes: u64,
        ) -> __m256d {
            self.test4(ta, tb, cx, cy, tol2, lanes, true)
        }

        /// The division-free bound alone (no refinement), for the first pass.
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) fn bound4(
            &self,
            ta: __m256d,
            tb: __m256d,
            cx: __m256d,
            cy: __m256d,
            tol2: __m256d,
        ) -> __m256d {
            self.test4(ta, tb, cx, cy, tol2, 0, false)
        }

        /// `bound4` for a cubic whose cubic coefficient `a` is negligible, with `a`'s
        /// terms taken into the tolerance and a margin once per curve rather than in
        /// every vector (a third fewer operations): for `t0, t1` in `[0, 1]`,
        /// `|Wm × ĉ| ≤ |b × ĉ| + 3|a|` and the cubic term is at most `0.049|a|`, so a
        /// piece passes when `(¼h²|b × ch|)² < τ'²|ch|²` with `τ' = τ - 0.8|a|`
        /// (`tol2 = τ'²`); along the chord, `|Wm·ch| + h/2 |a·ch| ≤ |b·ch| + 3.5|a| |ch|`
        /// and `|ch| ≤ h·max|Q'|`, so the projection stays on the chord when
        /// `h²(|b·ch| + margin) < |ch|²` with `margin = 3.5|a|·max|Q'|`. Exact, as
        /// `bound4`, for a parabola.
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        pub(super) fn parabola_bound4(
            &self,
            ta: __m256d,
            tb: __m256d,
            cx: __m256d,
            cy: __m256d,
            tol2: __m256d,
            margin: __m256d,
        ) -> __m256d {
            let splat = |c: f64| _mm256_set1_pd(c);
            let abs = |v: __m256d| _mm256_andnot_pd(splat(-0.0), v);
            let [[_, bx, ..], [_, by, ..]] = self.point;
            let h = _mm256_sub_pd(tb, ta);
            let h2 = _mm256_mul_pd(h, h);
            let l2 = _mm256_fmadd_pd(cx, cx, _mm256_mul_pd(cy, cy));
            let cross = abs(_mm256_fmsub_pd(bx, cy, _mm256_mul_pd(by, cx)));
            let dot = abs(_mm256_fmadd_pd(bx, cx, _mm256_mul_pd(by, cy)));
            let off = _mm256_mul_pd(_mm256_mul_pd(splat(0.25), h2), cross);
            let along = _mm256_mul_pd(h2, _mm256_add_pd(dot, margin));
            let rhs = _mm256_mul_pd(tol2, l2);
            let valid = _mm256_and_pd(
                _mm256_cmp_pd(along, l2, _CMP_LT_OQ),
                _mm256_cmp_pd(rhs, splat(super::BOUND_FLOOR), _CMP_GE_OQ),
            );
            _mm256_and_pd(valid, _mm256_cmp_pd(_mm256_mul_pd(off, off), rhs, _CMP_LT_OQ))
        }

        /// `chord4` and `bound4` (`refine`: the exact largest distance where the bound
        /// fails in one of `lanes`).
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        #[allow(clippy::too_many_arguments)]
        fn test4(
            &self,
            ta: __m256d,
            tb: __m256d,
            cx: __m256d,
            cy: __m256d,
            tol2: __m256d,
            lanes: u64,
            refine: bool,
        ) -> __m256d {
            let splat = |c: f64| _mm256_set1_pd(c);
            let sign = splat(-0.0);
            let abs = |v: __m256d| _mm256_andnot_pd(sign, v);
            let [[ax, bx, ..], [ay, by, ..]] = self.point;
            let h = _mm256_sub_pd(tb, ta);
            // W = Q''(tm)/2 = b + 3a tm = b + a·(3tm), with 3tm = 1.5 (ta + tb) (so the
            // kernel keeps no `3a` in registers).
            let tm3 = _mm256_mul_pd(splat(1.5), _mm256_add_pd(ta, tb));
            let wx = _mm256_fmadd_pd(ax, tm3, bx);
            let wy = _mm256_fmadd_pd(ay, tm3, by);
            let l2 = _mm256_fmadd_pd(cx, cx, _mm256_mul_pd(cy, cy));
            let cross = |vx, vy| abs(_mm256_fmsub_pd(vx, cy, _mm256_mul_pd(vy, cx)));
            let dot = |vx, vy| abs(_mm256_fmadd_pd(vx, cx, _mm256_mul_pd(vy, cy)));
            let h2 = _mm256_mul_pd(h, h);
            let off = _mm256_mul_pd(
                h2,
                _mm256_fmadd_pd(
                    _mm256_mul_pd(h, splat(super::CUBIC_TERM)),
                    cross(ax, ay),
                    _mm256_mul_pd(splat(0.25), cross(wx, wy)),
                ),
            );
            let along = _mm256_mul_pd(
                h2,
                _mm256_fmadd_pd(_mm256_mul_pd(splat(0.5), h), dot(ax, ay), dot(wx, wy)),
            );
            let rhs = _mm256_mul_pd(tol2, l2);
            let valid = _mm256_and_pd(
                _mm256_cmp_pd(along, l2, _CMP_LT_OQ),
                _mm256_cmp_pd(rhs, splat(super::BOUND_FLOOR), _CMP_GE_OQ),
            );
            let pass = _mm256_and_pd(valid, _mm256_cmp_pd(_mm256_mul_pd(off, off), rhs, _CMP_LT_OQ));
            if !refine {
                return pass;
            }
            // Only the lanes that hold pieces (`lanes`, a 4-bit mask) may need the
            // refinement (the others hold values left from earlier curves).
            let undecided = (_mm256_movemask_pd(valid) & !_mm256_movemask_pd(pass)) as u64 & lanes;
            if undecided == 0 {
                return pass;
            }
            // Some pieces on their chords failed the bound: the largest of
            // |g(s)| = |(q - s²)(α + βs)| exactly (q = h²/4, α = Wm × ch, β = a × ch),
            // at s = 0 and at the roots of g' = -(3βs² + 2αs - βq) inside (-h/2, h/2):
            // s1 = r/3β with r = -(α + sgn(α)√(α² + 3β²q)), and s2 = -qβ/r (their
            // product is -q/3), stable as β vanishes.
            let (alpha, beta) = (
                _mm256_fmsub_pd(wx, cy, _mm256_mul_pd(wy, cx)),
                _mm256_fmsub_pd(ax, cy, _mm256_mul_pd(ay, cx)),
            );
            let q = _mm256_mul_pd(splat(0.25), h2);
            let disc = _mm256_fmadd_pd(
                _mm256_mul_pd(splat(3.0), _mm256_mul_pd(beta, beta)),
                q,
                _mm256_mul_pd(alpha, alpha),
            );
            let root = _mm256_or_pd(_mm256_sqrt_pd(disc), _mm256_and_pd(sign, alpha));
            let r = _mm256_sub_pd(_mm256_setzero_pd(), _mm256_add_pd(alpha, root));
            let s1 = _mm256_div_pd(r, _mm256_mul_pd(splat(3.0), beta));
            let s2 = _mm256_div_pd(_mm256_sub_pd(_mm256_setzero_pd(), _mm256_mul_pd(q, beta)), r);
            let g = |s: __m256d| {
                let value = abs(_mm256_mul_pd(
                    _mm256_fnmadd_pd(s, s, q),
                    _mm256_fmadd_pd(beta, s, alpha),
                ));
                // Only roots inside the piece (a NaN or infinite root is not).
                let inside = _mm256_cmp_pd(_mm256_mul_pd(s, s), q, _CMP_LT_OQ);
                _mm256_and_pd(value, inside)
            };
            let best = _mm256_max_pd(_mm256_max_pd(abs(_mm256_mul_pd(q, alpha)), g(s1)), g(s2));
            let exact = _mm256_cmp_pd(_mm256_mul_pd(best, best), rhs, _CMP_LT_OQ);
            _mm256_or_pd(pass, _mm256_and_pd(valid, exact))
        }
    }

    /// `evaluate_and_test` for a curve ending at vertex `m` (replaced by `end`) at
    /// tolerance `tol`, where only whether every piece passes matters (the parabola's
    /// one pass, which leaves a curve with a failing piece to the batch): no refinement
    /// and no halving, the vector with the end after the loop (no test for it in every
    /// vector), and `Poly4::parabola_bound4` where the cubic coefficient `a` is below
    /// `τ/1.6` (so `τ' = τ - 0.8|a|` is over `τ/2`; `|a|` and `max|Q'|` bounded by
    /// the sums of their components' magnitudes).
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `1 <= m <= FULL`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn evaluate_and_prove(
        coef: &[[f64; 4]; 2],
        t: &[f64; SLOTS],
        m: usize,
        [x0, x1]: [&mut [f64; SLOTS]; 2],
        end: [f64; 2],
        tol: f64,
    ) -> bool {
        let m = m.clamp(1, FULL);
        let poly = Poly4::new(coef);
        // The parabola's bound where the cubic coefficient is negligible (outlines'
        // quadratics, elevated: `a` is rounding), the full bound otherwise.
        let [[ax, bx, cx, _], [ay, by, cy, _]] = *coef;
        let a = ax.abs() + ay.abs();
        let reduced = tol - 0.8 * a;
        let lean = reduced > 0.5 * tol;
        let (tol2, margin) = if lean {
            let speed = 3.0 * a + 2.0 * (bx.abs() + by.abs()) + cx.abs() + cy.abs();
            (reduced * reduced, 3.5 * a * speed)
        } else {
            (tol * tol, 0.0)
        };
        let (tol2, margin) = (_mm256_set1_pd(tol2), _mm256_set1_pd(margin));
        let mut before = [t[0], x0[0], x1[0]].map(|v| _mm256_set1_pd(v));
        let mut open = 0;
        let mut j = 1;
        let bounds = (tol2, margin, lean);
        while j + 3 < m {
            // SAFETY: j + 3 < m <= FULL < SLOTS.
            open |=
                unsafe { prove4::<false>(&poly, t, [&mut *x0, &mut *x1], j, m, end, bounds, &mut before) };
            j += 4;
        }
        // SAFETY: j <= m <= j + 3, and j + 3 <= FULL + 3 < SLOTS.
        open |= unsafe { prove4::<true>(&poly, t, [x0, x1], j, m, end, bounds, &mut before) };
        open == 0
    }

    /// Four pieces of a proof loop, as `pieces4` gives them: their parameters, chords
    /// and the lanes that hold pieces.
    pub(super) struct Pieces4 {
        pub(super) ta: __m256d,
        pub(super) tb: __m256d,
        pub(super) cx: __m256d,
        pub(super) cy: __m256d,
        pub(super) lanes: u32,
    }

    /// The vertices `j..j + 4` of a proof loop (the one-pass kernel's and the parabola's):
    /// `Q` at `t[j..j + 4]`, stored into `x` and `y`, and the pieces ending there, each
    /// vector's previous vertices its own lanes moved up by one with lane 3 of the
    /// vector before (`before`, updated) in lane 0. `LAST`: the vector holds vertex `m`,
    /// whose point is replaced by `end` and whose parameter (in the returned `tb`) by 1,
    /// and lanes past it hold no pieces.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `j + 3` must be below the lengths of `t`,
    /// `x` and `y`, and `j <= m <= j + 3` where `LAST`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn pieces4<const LAST: bool>(
        poly: &Poly4,
        t: &[f64],
        [x, y]: [&mut [f64]; 2],
        j: usize,
        m: usize,
        end: [f64; 2],
        before: &mut [__m256d; 3],
    ) -> Pieces4 {
        debug_assert!(j + 3 < t.len().min(x.len()).min(y.len()));
        // SAFETY: j + 3 is within the three arrays (the caller's bound).
        let (tb, pxb, pyb) = unsafe {
            let mut tb = _mm256_loadu_pd(t.as_ptr().add(j));
            let [mut pxb, mut pyb] = poly.at(tb);
            if LAST {
                // The curve's end exactly, in the lane of slot m, at t = 1.
                let index = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
                let last = _mm256_cmp_pd(index, _mm256_set1_pd((m - j) as f64), _CMP_EQ_OQ);
                pxb = _mm256_blendv_pd(pxb, _mm256_set1_pd(end[0]), last);
                pyb = _mm256_blendv_pd(pyb, _mm256_set1_pd(end[1]), last);
                tb = _mm256_blendv_pd(tb, _mm256_set1_pd(1.0), last);
            }
            _mm256_storeu_pd(x.as_mut_ptr().add(j), pxb);
            _mm256_storeu_pd(y.as_mut_ptr().add(j), pyb);
            (tb, pxb, pyb)
        };
        let rotate = |v: __m256d| _mm256_permute4x64_pd(v, 0b10_01_00_11);
        let now = [rotate(tb), rotate(pxb), rotate(pyb)];
        let ta = _mm256_blend_pd(now[0], before[0], 0b0001);
        let pxa = _mm256_blend_pd(now[1], before[1], 0b0001);
        let pya = _mm256_blend_pd(now[2], before[2], 0b0001);
        *before = now;
        Pieces4 {
            ta,
            tb,
            cx: _mm256_sub_pd(pxb, pxa),
            cy: _mm256_sub_pd(pyb, pya),
            lanes: if LAST { (1u32 << (m + 1 - j)) - 1 } else { 0xf },
        }
    }

    /// One vector of `evaluate_and_prove`: the points at `t[j..j + 4]` into `x`, and the
    /// lanes of the pieces ending there that the bound does not prove (`LAST`: the
    /// vector holds vertex `m`, whose point is `end`, and lanes past it no pieces).
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `j + 3 < SLOTS`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    #[allow(clippy::too_many_arguments)]
    unsafe fn prove4<const LAST: bool>(
        poly: &Poly4,
        t: &[f64; SLOTS],
        [x0, x1]: [&mut [f64; SLOTS]; 2],
        j: usize,
        m: usize,
        end: [f64; 2],
        (tol2, margin, lean): (__m256d, __m256d, bool),
        before: &mut [__m256d; 3],
    ) -> u32 {
        // SAFETY: j + 3 < SLOTS (the caller's bound).
        let Pieces4 {
            ta,
            tb,
            cx,
            cy,
            lanes,
        } = unsafe { pieces4::<LAST>(poly, &t[..], [&mut x0[..], &mut x1[..]], j, m, end, before) };
        let pass = if lean {
            poly.parabola_bound4(ta, tb, cx, cy, tol2, margin)
        } else {
            poly.bound4(ta, tb, cx, cy, tol2)
        };
        lanes & !(_mm256_movemask_pd(pass) as u32)
    }

    /// Evaluates `Q` at `t[1..=m]` into `x` (per component; the point at `m` replaced by
    /// `end` where given) and tests the pieces `t[j-1]..t[j]` by the chord-error bound
    /// (`chord_bound_holds`), returning the mask of those that pass (bit `j`) and the
    /// mask of those that failed but whose two halves pass, with the halves' common
    /// vertex (parameter and point) in `mid` at `j`. A piece placed at `0.9 τ` that
    /// fails is rarely more than 10 % over `τ`, so halving it (one more segment, as
    /// cutting it into `⌈√(deviation / 0.9τ)⌉` parts would give) almost always repairs
    /// it here, in the same vectors.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `m <= FULL`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn evaluate_and_test(
        coef: &[[f64; 4]; 2],
        t: &[f64; SLOTS],
        m: usize,
        x: [&mut [f64; SLOTS]; 2],
        mid: &mut [[f64; SLOTS]; 3],
        end: Option<[f64; 2]>,
        tol2: f64,
    ) -> (u64, u64) {
        let m = m.min(FULL);
        let poly = Poly4::new(coef);
        let [x0, x1] = x;
        let tol2 = _mm256_set1_pd(tol2);
        let sub = _mm256_sub_pd;
        // Each vector's previous vertices are its own lanes moved up by one, with lane 3
        // of the vector before in lane 0 (so nothing just stored is loaded again).
        let rotate = |v: __m256d| _mm256_permute4x64_pd(v, 0b10_01_00_11);
        let mut before = [t[0], x0[0], x1[0]].map(|v| _mm256_set1_pd(v));
        let index = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
        let mut mask = 0u64;
        let mut j = 1;
        while j <= m {
            // SAFETY: j + 3 <= m + 3 <= FULL + 3 < SLOTS (the last vector may run into
            // the padding, which is never read as a result).
            unsafe {
                let tb = _mm256_loadu_pd(t.as_ptr().add(j));
                let [mut pxb, mut pyb] = poly.at(tb);
                if let Some([ex, ey]) = end
                    && j + 3 >= m
                {
                    // The curve's end exactly, in the lane of slot m.
                    let last = _mm256_cmp_pd(index, _mm256_set1_pd((m - j) as f64), _CMP_EQ_OQ);
                    pxb = _mm256_blendv_pd(pxb, _mm256_set1_pd(ex), last);
                    pyb = _mm256_blendv_pd(pyb, _mm256_set1_pd(ey), last);
                }
                _mm256_storeu_pd(x0.as_mut_ptr().add(j), pxb);
                _mm256_storeu_pd(x1.as_mut_ptr().add(j), pyb);
                let now = [tb, pxb, pyb].map(rotate);
                let [ta, pxa, pya] = [0, 1, 2].map(|k| _mm256_blend_pd(now[k], before[k], 0b0001));
                before = now;
                // The lanes that hold pieces (j + lane <= m).
                let lanes = if m + 1 - j >= 4 {
                    0xf
                } else {
                    (1u64 << (m + 1 - j)) - 1
                };
                let pass = poly.bound4(ta, tb, sub(pxb, pxa), sub(pyb, pya), tol2);
                mask |= (_mm256_movemask_pd(pass) as u64 & lanes) << j;
            }
            j += 4;
        }
        // The pieces the bound could not prove: the exact largest distance, then halving,
        // four from each failed piece on (rare, so the arrays are read back).
        let keep = if m >= 63 { u64::MAX } else { (1u64 << (m + 1)) - 1 };
        let mut failed = !mask & keep & !1;
        let mut split = 0u64;
        let half = _mm256_set1_pd(0.5);
        while failed != 0 {
            let j = failed.trailing_zeros() as usize;
            let lanes = (failed >> j) & 0xf;
            // SAFETY: 1 <= j <= m, so j - 1 >= 0 and j + 3 < SLOTS.
            unsafe {
                let at = |a: &[f64; SLOTS], k: usize| _mm256_loadu_pd(a.as_ptr().add(k));
                let (ta, tb) = (at(t, j - 1), at(t, j));
                let (pxa, pya, pxb, pyb) = (at(x0, j - 1), at(x1, j - 1), at(x0, j), at(x1, j));
                let pass = poly.chord4(ta, tb, sub(pxb, pxa), sub(pyb, pya), tol2, lanes);
                let passed = _mm256_movemask_pd(pass) as u64 & lanes;
                mask |= passed << j;
                let still = lanes & !passed;
                if still != 0 {
                    // Halve the failed pieces and test both halves.
                    let tm = _mm256_mul_pd(half, _mm256_add_pd(ta, tb));
                    let [pxm, pym] = poly.at(tm);
                    let first = poly.chord4(ta, tm, sub(pxm, pxa), sub(pym, pya), tol2, still);
                    let second = poly.chord4(tm, tb, sub(pxb, pxm), sub(pyb, pym), tol2, still);
                    let both = _mm256_movemask_pd(_mm256_and_pd(first, second)) as u64;
                    split |= (both & still) << j;
                    _mm256_storeu_pd(mid[0].as_mut_ptr().add(j), tm);
                    _mm256_storeu_pd(mid[1].as_mut_ptr().add(j), pxm);
                    _mm256_storeu_pd(mid[2].as_mut_ptr().add(j), pym);
                }
            }
            failed &= !(0xf << j);
        }
        (mask & keep & !1, split & keep & !1)
    }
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
    let dev = super::deviation::chord_deviation(&sub);
    if depth < 32 && dev > tol {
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

/// The cubics `cubics` (the exact cubic forms of a run's curves) flattened as a run of
/// cubics (the next one planned while this one is drawn; the same vertices as one by
/// one).
fn run_as_cubics<P: Vector, F>(
    cubics: impl Iterator<Item = CubicBez<P>>,
    tol: P::Scalar,
    map: F,
    out: &mut Polyline<P>,
) where
    F: Fn(usize) -> (P::Scalar, P::Scalar),
{
    let cubics: Vec<CubicBez<P>> = cubics.collect();
    CubicBez::flatten_run_into(&cubics, tol, map, out);
}

impl<P: Vector> Flatten for QuadBez<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.elevate().flatten_into(tol, offset, scale, out);
    }

    /// As a run of the elevated cubics.
    fn flatten_run_into<F>(segments: &[Self], tol: P::Scalar, map: F, out: &mut Polyline<P>)
    where
        F: Fn(usize) -> (P::Scalar, P::Scalar),
    {
        run_as_cubics(segments.iter().map(QuadBez::elevate), tol, map, out);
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

    /// As a run of their Bezier forms.
    fn flatten_run_into<F>(segments: &[Self], tol: P::Scalar, map: F, out: &mut Polyline<P>)
    where
        F: Fn(usize) -> (P::Scalar, P::Scalar),
    {
        run_as_cubics(segments.iter().map(CubicBez::from_poly), tol, map, out);
    }
}

impl<P: Vector> Flatten for CubicHermite<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.to_bezier().flatten_into(tol, offset, scale, out);
    }

    /// As a run of their Bezier forms (the interpolating splines' segments).
    fn flatten_run_into<F>(segments: &[Self], tol: P::Scalar, map: F, out: &mut Polyline<P>)
    where
        F: Fn(usize) -> (P::Scalar, P::Scalar),
    {
        run_as_cubics(segments.iter().map(CubicHermite::to_bezier), tol, map, out);
    }
}

impl<P: Vector> Flatten for Bezier<P> {
    /// Degrees up to 3 use the cubic flattener. Higher degrees place their vertices at
    /// equal steps of the density's integral (8 to 64 cells) and prove every piece by a
    /// bound from its own control points that is exact for a parabola, or else by the
    /// convex hulls of its control polygon and of its de Casteljau halves, cutting the
    /// pieces that fail (`high_degree`): 1.06× to 1.07× the optimum on random curves
    /// of degree 4 to 7.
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
            _ => high_degree::flatten_high_degree(p, tol, offset, scale, out),
        }
    }

    /// Quadratic and cubic segments (a B-spline's of degree 2 or 3) as a run of cubics;
    /// other degrees one by one.
    fn flatten_run_into<F>(segments: &[Self], tol: P::Scalar, map: F, out: &mut Polyline<P>)
    where
        F: Fn(usize) -> (P::Scalar, P::Scalar),
    {
        if segments.iter().all(|b| matches!(b.points().len(), 3 | 4)) {
            let cubic = |b: &Bezier<P>| match *b.points() {
                [p0, p1, p2] => QuadBez::new(p0, p1, p2).elevate(),
                [p0, p1, p2, p3] => CubicBez::new(p0, p1, p2, p3),
                _ => unreachable!("every segment has three or four points"),
            };
            run_as_cubics(segments.iter().map(cubic), tol, map, out);
            return;
        }
        for (i, segment) in segments.iter().enumerate() {
            let (offset, scale) = map(i);
            segment.flatten_into(tol, offset, scale, out);
        }
    }
}

impl<P: Vector> Flatten for Polynomial<P> {
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.to_bezier().flatten_into(tol, offset, scale, out);
    }
}

impl<C: Flatten> Flatten for Spline<C> {
    /// Its segments as a run (`Flatten::flatten_run_into`), parameters mapped to the
    /// spline's knots.
    fn flatten_into(
        &self,
        tol: <C::Point as Vector>::Scalar,
        offset: <C::Point as Vector>::Scalar,
        scale: <C::Point as Vector>::Scalar,
        out: &mut Polyline<C::Point>,
    ) {
        let (a, b) = self.domain();
        let knots = self.knots();
        // Global knot k maps to offset + scale (k - a)/(b - a).
        let at = |k: <C::Point as Vector>::Scalar| offset + scale * (k - a) / (b - a);
        C::flatten_run_into(
            self.segments(),
            tol,
            |i| (at(knots[i]), at(knots[i + 1]) - at(knots[i])),
            out,
        );
    }
}

impl<P: Vector> Flatten for BSpline<P> {
    /// Through its exact Bezier segments.
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        self.to_bezier().flatten_into(tol, offset, scale, out);
    }
}

impl<P: Vector> Flatten for Nurbs<P> {
    /// Through its exact rational Bezier segments, each placed by its density and every
    /// piece proven from its own homogeneous control points, as Bezier curves of degree
    /// four and more are (`high_degree`): positive weights keep each piece inside the
    /// convex hull of its projected control points.
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        let beziers = self.homogeneous().to_bezier();
        let (a, b) = beziers.domain();
        let knots = beziers.knots();
        // Knot k maps to offset + scale (k - a)/(b - a), as a spline's segments do.
        let at = |k: P::Scalar| offset + scale * (k - a) / (b - a);
        for (i, segment) in beziers.segments().iter().enumerate() {
            let (start, end) = (at(knots[i]), at(knots[i + 1]));
            match segment.points() {
                // A rational line is its chord (a point where it has one control point).
                points @ ([_] | [_, _]) => {
                    out.points.push(points[points.len() - 1].project());
                    out.params.push(end);
                }
                points => high_degree::flatten_rational(points, tol, (start, end), out),
            }
        }
    }
}

/// Flattens any curve (closures, and any curve type of your own) by recursive bisection
/// until each piece's deviation, measured on 32 samples with refinement, is within
/// `tolerance`. Not a proof like [`flatten`] (a feature narrower than the sampling could
/// hide), but measured on every piece; use [`flatten`] for curves that implement
/// [`Flatten`] (every curve type of this crate but [`FnCurve`](crate::FnCurve)).
///
/// A tolerance below what the curve's coordinates resolve (`64 ε` of its scalar type
/// times the largest coordinate of its nine starting points), zero or NaN, is raised to
/// that floor, which is relative: a circle a nanometre across flattens to `10⁻²⁰` as one
/// a metre across does to `10⁻¹¹`. Each of the 8 starting pieces is halved at most
/// [`SAMPLED_MAX_DEPTH`] times.
///
/// ```
/// use inbetween::{Circle, draw};
/// use glam::DVec2;
/// let tiny = Circle::new(DVec2::ZERO, 1e-9).unwrap();
/// let p = draw::flatten_sampled(&tiny, 1e-12);
/// assert!(draw::deviation(&tiny, &p).distance <= 1e-12);
/// ```
pub fn flatten_sampled<C: Curve>(curve: &C, tolerance: <C::Point as Vector>::Scalar) -> Polyline<C::Point> {
    let (a, b) = curve.domain();
    // Start from 8 pieces so a closed curve (start = end) is not mistaken for a point.
    let n = 8;
    let step = (b - a) / <C::Point as Vector>::Scalar::from_usize(n);
    let at = |i: usize| {
        if i == n {
            b
        } else {
            a + step * <C::Point as Vector>::Scalar::from_usize(i)
        }
    };
    let size = (0..=n).fold(<C::Point as Vector>::Scalar::ZERO, |m, i| {
        let p = curve.eval(at(i));
        (0..<C::Point as Vector>::DIM).fold(m, |m, d| m.max(p.component(d).abs()))
    });
    let floor = <C::Point as Vector>::Scalar::from_f64(64.0) * <C::Point as Vector>::Scalar::epsilon() * size;
    let tol = tolerance
        .abs()
        .max(floor)
        .max(<C::Point as Vector>::Scalar::min_positive_value());
    let mut out = Polyline {
        points: vec![curve.eval(a)],
        params: vec![a],
    };
    for i in 0..n {
        sampled_rec(curve, at(i), at(i + 1), tol, &mut out, 0);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::Hodograph;
    use crate::draw::piece_deviation;
    use glam::{DVec2, DVec3};
    #[cfg(target_arch = "x86_64")]
    use std::arch::x86_64::{_mm_cvtsd_f64, _mm_set1_pd};

    /// The cheap test is a proof: on random pieces of random cubics (2-D and 3-D), it
    /// never accepts a piece whose exact deviation exceeds the tolerance, and it accepts
    /// most pieces whose deviation is comfortably inside.
    #[test]
    fn cheap_bound_never_accepts_a_piece_over_the_tolerance() {
        let mut next = crate::testing::uniform(0x2545_F491_4F6C_DD1Du64);
        let (mut accepted, mut comfortable) = (0, 0);
        for _ in 0..4000 {
            let mut p = || DVec3::new(next() * 1000.0, next() * 1000.0, next() * 1000.0);
            let c3 = CubicBez::new(p(), p(), p(), p());
            let c2 = CubicBez::new(
                c3.p0.truncate(),
                c3.p1.truncate(),
                c3.p2.truncate(),
                c3.p3.truncate(),
            );
            let t0 = next();
            let t1 = (t0 + next() * 0.1).min(1.0);
            let h = t1 - t0;
            let tol = 0.01 + next();
            // 2-D, as the batch computes it.
            let (q, d) = (c2.to_poly(), c2.hodograph());
            let (p0, p1, v0, v1) = (q.eval(t0), q.eval(t1), d.eval(t0), d.eval(t1));
            let ok2 = plane_cheap(p1 - p0, h, v0, v1, tol);
            let exact2 = piece_deviation(&c2, t0, t1);
            assert!(
                !ok2 || exact2 <= tol * (1.0 + 1e-12),
                "2-D: accepted {exact2} over {tol}"
            );
            if exact2 < 0.7 * tol {
                comfortable += 1;
                accepted += ok2 as usize;
            }
            // 3-D, with the cross product by Lagrange's identity.
            let (q, d) = (c3.to_poly(), c3.hodograph());
            let (p0, p1, v0, v1) = (q.eval(t0), q.eval(t1), d.eval(t0), d.eval(t1));
            let c = p1 - p0;
            let ok3 = cheap_bound_holds(
                c.length_squared(),
                h * c.dot(v0),
                h * c.dot(v1),
                h * c.cross(v0).length(),
                h * c.cross(v1).length(),
                false,
                tol * tol,
            );
            let exact3 = piece_deviation(&c3, t0, t1);
            assert!(
                !ok3 || exact3 <= tol * (1.0 + 1e-12),
                "3-D: accepted {exact3} over {tol}"
            );
        }
        assert!(
            accepted * 10 >= comfortable * 7,
            "{accepted} of {comfortable} accepted"
        );
    }

    /// The exact planar test agrees with [`piece_deviation`] where the projection stays
    /// on the chord.
    #[test]
    fn planar_exact_test_matches_the_exact_deviation() {
        let c = CubicBez::new(
            DVec2::new(0.0, 0.0),
            DVec2::new(300.0, 900.0),
            DVec2::new(700.0, -900.0),
            DVec2::new(1000.0, 0.0),
        );
        for (t0, t1) in [(0.1, 0.2), (0.45, 0.55), (0.0, 0.05), (0.3, 0.7)] {
            let exact = piece_deviation(&c, t0, t1);
            for (tol, expect) in [(exact * 1.001, true), (exact * 0.999, false)] {
                let parts = {
                    let q = c.to_poly();
                    Parts {
                        q,
                        a3: q.a * 3.0,
                        b2: q.b * 2.0,
                        a6: q.a * 6.0,
                        tol,
                        offset: 0.0,
                        scale: 1.0,
                    }
                };
                let mut scratch = Scratch::new();
                let mut b = Batch::<DVec2, 2>::new(&c, parts, false, scratch.arrays());
                b.t[0] = t0;
                b.t[1] = t1;
                b.len = 1;
                b.evaluate_and_test(1, None);
                let inside = {
                    let q = c.to_poly();
                    let p = q.eval(t0);
                    b.x[0][0] = p.x;
                    b.x[1][0] = p.y;
                    let v = c.hodograph().eval(t0);
                    b.v[0][0] = v.x;
                    b.v[1][0] = v.y;
                    b.planar_exact_holds(1)
                };
                assert_eq!(inside, expect, "piece {t0}..{t1}, deviation {exact}, tol {tol}");
            }
        }
    }

    /// The cheap bound for a plane piece from its chord `c`, `h` and `Q'` at its ends.
    /// At the limit: for short pieces (as the flattener makes them) and tolerances just
    /// below, at and just above each piece's exact deviation, the cheap bound never
    /// accepts a piece over its tolerance, and accepts nearly every piece with 3 %
    /// to spare (the same-side bound `(4S² + Δ²)/32S` is what makes it that tight).
    #[test]
    fn cheap_bound_is_sound_and_tight_at_the_limit() {
        let mut next = crate::testing::uniform(0x9E37_79B9_7F4A_7C15u64);
        let (mut close, mut accepted) = (0, 0);
        for _ in 0..20_000 {
            let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
            let c = CubicBez::new(p(), p(), p(), p());
            let t0 = next() * 0.95;
            let t1 = t0 + 0.002 + next() * 0.04;
            let (q, d) = (c.to_poly(), c.hodograph());
            let (p0, p1, v0, v1) = (q.eval(t0), q.eval(t1), d.eval(t0), d.eval(t1));
            let exact = piece_deviation(&c, t0, t1);
            if !(exact > 1e-9) {
                continue;
            }
            for factor in [0.99, 0.999_999, 1.0 + 1e-9, 1.03] {
                let ok = plane_cheap(p1 - p0, t1 - t0, v0, v1, exact * factor);
                assert!(!ok || factor > 1.0, "accepted {exact} at {factor} of it");
                if factor == 1.03 && (v0.perp_dot(p1 - p0) * v1.perp_dot(p1 - p0)) < 0.0 {
                    close += 1;
                    accepted += ok as usize;
                }
            }
        }
        assert!(
            accepted * 100 >= close * 95,
            "{accepted} of {close} accepted with 3 % to spare"
        );
    }

    /// The chord-error bound is exact where it decides: on short random pieces (as the
    /// flattener makes them) and on long ones, it never accepts a piece over its
    /// tolerance, and it accepts nearly every short piece at a part in 10⁹ over its
    /// exact deviation (long ones may fail the projection condition and go to the
    /// control-point test). On elevated
    /// quadratics (`a` = 0 up to rounding) the first, division-free bound is exact.
    #[test]
    fn chord_bound_is_sound_and_exact() {
        let mut next = crate::testing::uniform(0x1234_5678_9ABC_DEF1);
        let (mut tight, mut pieces, mut parabolas, mut parabolas_cheap) = (0, 0, 0, 0);
        for round in 0..20_000 {
            let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
            let quadratic = round % 4 == 3;
            let c = if quadratic {
                crate::QuadBez::new(p(), p(), p()).elevate()
            } else {
                CubicBez::new(p(), p(), p(), p())
            };
            let t0 = next() * 0.95;
            let t1 = if round % 2 == 0 {
                t0 + 0.002 + next() * 0.04
            } else {
                (t0 + next() * 0.5).min(1.0)
            };
            let q = c.to_poly();
            let ch = q.eval(t1) - q.eval(t0);
            let (a, b) = (q.a.to_array(), q.b.to_array());
            let exact = piece_deviation(&c, t0, t1);
            if !(exact > 1e-9) {
                continue;
            }
            for factor in [0.99, 0.999_999, 1.0 + 1e-9, 1.03] {
                let tol = exact * factor;
                let ok = chord_bound_holds(t0, t1, ch.to_array(), a, b, tol * tol);
                assert!(
                    !ok || factor > 1.0,
                    "accepted {exact} at {factor} of it ({t0}..{t1})"
                );
                if factor == 1.0 + 1e-9 && round % 2 == 0 {
                    pieces += 1;
                    tight += ok as usize;
                }
            }
            if quadratic {
                // The division-free bound alone, at a part in 10⁹.
                let tol = exact * (1.0 + 1e-9);
                let h = t1 - t0;
                let w = q.b + q.a * (3.0 * 0.5 * (t0 + t1));
                let off = h * h * (0.25 * w.perp_dot(ch).abs() + h * CUBIC_TERM * q.a.perp_dot(ch).abs());
                parabolas += 1;
                parabolas_cheap += (off * off < tol * tol * ch.length_squared()) as usize;
            }
        }
        assert!(
            tight * 1000 >= pieces * 995,
            "{tight} of {pieces} short pieces accepted at 1 + 10⁻⁹"
        );
        assert!(
            parabolas_cheap * 100 >= parabolas * 97,
            "{parabolas_cheap} of {parabolas} parabola pieces by the first bound"
        );
    }

    fn plane_cheap(c: DVec2, h: f64, v0: DVec2, v1: DVec2, tol: f64) -> bool {
        let (s0, s1) = (c.perp_dot(v0), c.perp_dot(v1));
        cheap_bound_holds(
            c.length_squared(),
            h * c.dot(v0),
            h * c.dot(v1),
            h * s0.abs(),
            h * s1.abs(),
            s0 * s1 > 0.0,
            tol * tol,
        )
    }

    /// The AVX2 batch's test is a proof: it never accepts a piece whose exact deviation
    /// exceeds the tolerance, it agrees with the scalar chord-error bound, it accepts the
    /// pieces the control-point bound accepts, and the halves of the failed pieces it
    /// halves are within the tolerance.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn vector_test_never_accepts_a_piece_over_the_tolerance() {
        if !vector_available() {
            return;
        }
        let mut next = crate::testing::uniform(0x5DEE_CE66_D1CE_4E5B);
        let (mut accepted, mut by_cheap, mut halved, mut differ, mut cheap_rejected) = (0, 0, 0, 0, 0);
        for _ in 0..400 {
            let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
            let c = CubicBez::new(p(), p(), p(), p());
            let q = c.to_poly();
            let tol = 0.01 + next();
            let parts = Parts {
                q,
                a3: q.a * 3.0,
                b2: q.b * 2.0,
                a6: q.a * 6.0,
                tol,
                offset: 0.0,
                scale: 1.0,
            };
            let mut scratch = Scratch::new();
            let mut b = Batch::<DVec2, 2>::new(&c, parts, true, scratch.arrays());
            // A random increasing sequence of 32 parameters from a random start.
            let mut t = next() * 0.5;
            b.t[0] = t;
            let v = c.hodograph().eval(t);
            let (x0, v0) = (q.eval(t), v);
            b.x[0][0] = x0.x;
            b.x[1][0] = x0.y;
            b.v[0][0] = v0.x;
            b.v[1][0] = v0.y;
            for j in 1..CHUNK + 1 {
                t = (t + next() * 0.02).min(1.0);
                b.t[j] = t;
            }
            b.len = CHUNK;
            let passed = b.evaluate_and_test(CHUNK, None);
            assert_eq!(passed, b.passed.count_ones() as usize);
            for j in 1..CHUNK + 1 {
                let (t0, t1) = (b.t[j - 1], b.t[j]);
                let exact = piece_deviation(&c, t0, t1);
                let ok = b.passed >> j & 1 == 1;
                if ok {
                    accepted += 1;
                    assert!(
                        exact <= tol * (1.0 + 1e-9),
                        "accepted {exact} over {tol} ({t0}..{t1})"
                    );
                }
                if b.split >> j & 1 == 1 {
                    // Failed, then halved in the kernel: both halves are proven, and the
                    // common vertex is on the curve.
                    assert!(!ok);
                    halved += 1;
                    let tm = b.mid[0][j];
                    assert!(t0 < tm && tm < t1);
                    assert!((q.eval(tm) - DVec2::new(b.mid[1][j], b.mid[2][j])).length() <= 1e-9);
                    for (a, z) in [(t0, tm), (tm, t1)] {
                        let half = piece_deviation(&c, a, z);
                        assert!(half <= tol * (1.0 + 1e-9), "half {a}..{z}: {half} over {tol}");
                    }
                }
                // The scalar chord-error bound on the same piece (the kernel's twin, up to
                // the rounding of its fused multiply-adds) and the control-point bound.
                let (pa, pb) = (b.plane_point(j - 1), b.plane_point(j));
                let cv = DVec2::new(pb.p[0] - pa.p[0], pb.p[1] - pa.p[1]);
                let scalar =
                    chord_bound_holds(t0, t1, cv.to_array(), q.a.to_array(), q.b.to_array(), tol * tol);
                differ += (scalar != ok) as usize;
                let (va, vb) = (DVec2::from(pa.v), DVec2::from(pb.v));
                if plane_cheap(cv, t1 - t0, va, vb, tol) {
                    by_cheap += 1;
                    cheap_rejected += !ok as usize;
                }
            }
        }
        assert!(
            accepted >= by_cheap && by_cheap > 0 && halved > 0 && differ * 1000 <= 400 * CHUNK,
            "{accepted} accepted, {by_cheap} by the cheap bound, {halved} halved, {differ} differ from the scalar bound"
        );
        // Where the control-point bound proves a piece, the chord-error bound (exact on
        // its chord) does too, but for the rare piece it leaves to the exact test.
        assert!(
            cheap_rejected * 1000 <= by_cheap,
            "{cheap_rejected} of {by_cheap}"
        );
    }

    /// The parabola one pass's proof (`avx2::evaluate_and_prove`) never accepts a curve
    /// with a piece over the tolerance, with the lean bound (`Poly4::parabola_bound4`,
    /// where the cubic coefficient is negligible) and with the full one: on random
    /// parabolas (scaled down up to a hundred times) with cubic terms from none (elevated
    /// quadratics), rounding-sized, as large as the lean bound takes, and up to
    /// `|3a| = |b|/1024` (the full bound),
    /// vertices at near-uniform steps, tolerances around the pieces' deviations. With
    /// `a = 0` the lean bound is the full one, so it accepts every curve whose pieces
    /// the scalar chord-error bound proves a part in 10⁶ inside the tolerance.
    #[test]
    fn parabola_proof_never_accepts_a_piece_over_the_tolerance() {
        if !vector_available() {
            return;
        }
        let mut next = crate::testing::uniform(0x0A7A_B01A_5EED_1234);
        let (mut accepted, mut exact_accepted, mut exact_under) = (0, 0, 0);
        let mut by_kind = [0; 4];
        for round in 0..8000 {
            let mut p = || DVec2::new(next() * 500.0 + 500.0, next() * 500.0 + 500.0);
            let quad = crate::QuadBez::new(p(), p(), p()).elevate();
            // Scaled towards the origin by up to a hundred times.
            let scale_points = 10f64.powf(-2.0 * next().abs());
            let quad = CubicBez::new(
                quad.p0 * scale_points,
                quad.p1 * scale_points,
                quad.p2 * scale_points,
                quad.p3 * scale_points,
            );
            let q = quad.to_poly();
            // A cubic term along a random direction, from none to the parabola limit.
            let kind = round % 4;
            let m = 2 + (next().abs() * 58.0) as usize;
            let tol = (2.0 * q.b.length()) / (8.0 * (m * m) as f64) * (0.6 + 0.8 * next().abs());
            let a = match kind {
                0 => DVec2::ZERO,
                1 => DVec2::new(next(), next()) * 1e-9,
                // As large as the lean bound takes (`0.8 (|ax| + |ay|) < τ/2`).
                2 => DVec2::new(next(), next()) * 0.31 * tol,
                _ => DVec2::new(next(), next()).normalize_or_zero() * (q.b.length() / 3072.0) * next().abs(),
            };
            let coef = [[a.x, q.b.x, q.c.x, q.d.x], [a.y, q.b.y, q.c.y, q.d.y]];
            let c = CubicBez::from_poly(&CubicPoly { a, ..q });
            // Near-uniform steps (above), and a tolerance around the largest piece's
            // deviation (at most |Q''| h²/8), so that both outcomes occur.
            let mut t = [0.0; SLOTS];
            for (j, slot) in t.iter_mut().enumerate().take(m).skip(1) {
                *slot = (j as f64 + 0.15 * next()) / m as f64;
            }
            t[m] = 1.0;
            let (mut xs, mut ys) = ([0.0; SLOTS], [0.0; SLOTS]);
            xs[0] = coef[0][3];
            ys[0] = coef[1][3];
            let end = c.p3.to_array();
            // SAFETY: the processor has AVX2 and FMA (checked above).
            let ok = unsafe { avx2::evaluate_and_prove(&coef, &t, m, [&mut xs, &mut ys], end, tol) };
            let worst = (1..=m)
                .map(|j| piece_deviation(&c, t[j - 1], t[j]))
                .fold(0.0, f64::max);
            if ok {
                accepted += 1;
                by_kind[kind] += 1;
                assert!(
                    worst <= tol * (1.0 + 1e-9),
                    "round {round}: accepted {worst} over {tol}"
                );
            }
            if kind == 0 {
                // The scalar chord-error bound (the full bound's twin) on every piece, a
                // part in 10⁶ inside the tolerance.
                let inner = tol * (1.0 - 1e-6);
                let all = (1..=m).all(|j| {
                    let (pa, pb) = (q.eval(t[j - 1]), if j == m { c.p3 } else { q.eval(t[j]) });
                    chord_bound_holds(
                        t[j - 1],
                        t[j],
                        (pb - pa).to_array(),
                        [0.0; 2],
                        q.b.to_array(),
                        inner * inner,
                    )
                });
                if all {
                    exact_under += 1;
                    exact_accepted += ok as usize;
                }
            }
        }
        assert!(
            by_kind.iter().all(|&k| k > 200) && exact_under > 200,
            "{accepted} accepted ({by_kind:?} by kind), {exact_under} by the full bound"
        );
        assert_eq!(exact_accepted, exact_under);
    }

    /// A front as comparable bits: its kind, the tolerance, and the parabola's fields.
    fn front_bits(front: Option<Front<DVec2>>) -> Option<(u8, u64, [u64; 4], usize)> {
        front.map(|front| match front {
            Front::Flat => (0, 0, [0; 4], 0),
            Front::Cells(tol) => (1, tol.to_bits(), [0; 4], 0),
            Front::Parabola(p, tol) => (
                2,
                tol.to_bits(),
                [p.apex, p.k, p.y0, p.step].map(f64::to_bits),
                p.count,
            ),
            Front::Extreme(tol) => (3, tol.to_bits(), [0; 4], 0),
        })
    }

    /// A run's fronts, four curves in the lanes of one pass (`avx2::plane_fronts4`, and
    /// `Parabola::new4` for other plane types), are `plan_front`'s to the bit: on lines,
    /// flat and tiny curves, outline quadratics (elevated), cubics at and around the
    /// parabola limit, apexes far outside the curve, a line traced back and forth,
    /// coordinates from 10⁻³ to 10⁹ and beyond 2^±400, non-finite coordinates, and groups cut short by the
    /// end of the run.
    #[test]
    fn fronts_in_lanes_are_the_curves_own() {
        if !vector_available() || std::arch::is_x86_feature_detected!("avx512f") {
            return;
        }
        let mut next = crate::testing::uniform(0x4F2E_A1B7_90C3_D5E6);
        let mut curves = Vec::new();
        let mut kinds = [0usize; 5];
        for round in 0..4000 {
            // (One curve in 50 at coordinates beyond 2^±400, which `plan_flat` sends to
            // the scaled flattener.)
            let scale = match round % 100 {
                7 => 2f64.powi(500),
                57 => 2f64.powi(-500),
                _ => 10f64.powf(-3.0 + 12.0 * next().abs()),
            };
            let mut p = || DVec2::new(next(), next()) * scale;
            let c = match round % 8 {
                0 => {
                    let (a, b) = (p(), p());
                    CubicBez::new(a, a.lerp(b, 1.0 / 3.0), a.lerp(b, 2.0 / 3.0), b)
                }
                1 => crate::QuadBez::new(p(), p(), p()).elevate(),
                2 => {
                    // A gentle arc, which equal steps of `t` flatten in as few pieces.
                    let (a, b) = (p(), p());
                    let mid = a.lerp(b, 0.5 + 0.3 * next()) + (b - a).perp() * (0.4 * next());
                    crate::QuadBez::new(a, mid, b).elevate()
                }
                3 => {
                    // The cubic term at a random fraction of the parabola limit and past it.
                    let q = crate::QuadBez::new(p(), p(), p()).elevate().to_poly();
                    let a = DVec2::new(next(), next()).normalize_or_zero() * q.b.length() / 3072.0
                        * (2.0 * next().abs());
                    CubicBez::from_poly(&CubicPoly { a, ..q })
                }
                4 => {
                    // A short piece of a long parabola, its apex far away.
                    let (a, b) = (p(), p());
                    let far = a + (b - a) * 1e7 + DVec2::new(-(b - a).y, (b - a).x) * 1e3;
                    crate::QuadBez::new(a, a.lerp(far, 1e-7), b).elevate()
                }
                5 => {
                    // A line traced back and forth.
                    let (a, b) = (p(), p());
                    crate::QuadBez::new(a, b, a.lerp(b, 0.5)).elevate()
                }
                6 if round % 16 == 6 => CubicBez::new(p(), DVec2::new(f64::NAN, 1.0), p(), p()),
                6 if round % 32 == 14 => CubicBez::new(p(), p(), DVec2::new(1.0, f64::INFINITY), p()),
                _ => CubicBez::new(p(), p(), p(), p()),
            };
            curves.push(c);
        }
        for tol in [0.1, 1e-3, 1e-9] {
            for start in (0..curves.len()).step_by(4) {
                // Groups cut short at the end of every eleventh.
                let end = if start % 44 == 40 {
                    start + 1 + start % 3
                } else {
                    start + 4
                };
                let group = &curves[start..end.min(curves.len())];
                // SAFETY: the processor has AVX2 and FMA (checked above).
                let lanes = unsafe { plan_fronts4(group, tol) };
                for (lane, front) in lanes.into_iter().enumerate() {
                    let own = group.get(lane).map(|c| plan_front(c, tol, true, false));
                    if let Some(f) = own {
                        kinds[match f {
                            Front::Flat => 0,
                            Front::Cells(_) => 1,
                            Front::Parabola(p, _) if p.is_uniform() => 3,
                            Front::Parabola(..) => 2,
                            Front::Extreme(_) => 4,
                        }] += 1;
                    }
                    assert_eq!(
                        front_bits(front),
                        front_bits(own),
                        "curve {} at {tol}",
                        start + lane
                    );
                }
                // The plane type of `f32` through `Parabola::new4`.
                let narrow: Vec<CubicBez<glam::Vec2>> = group
                    .iter()
                    .map(|c| CubicBez::new(c.p0.as_vec2(), c.p1.as_vec2(), c.p2.as_vec2(), c.p3.as_vec2()))
                    .collect();
                // SAFETY: as above.
                let lanes = unsafe { plan_fronts4(&narrow, tol as f32) };
                for (lane, front) in lanes.into_iter().enumerate() {
                    let own = narrow.get(lane).map(|c| plan_front(c, tol as f32, true, false));
                    let bits = |f: Option<Front<glam::Vec2>>| {
                        f.map(|f| match f {
                            Front::Flat => (0, 0, [0; 4], 0),
                            Front::Cells(tol) => (1, tol.to_bits(), [0; 4], 0),
                            Front::Parabola(p, tol) => (
                                2,
                                tol.to_bits(),
                                [p.apex, p.k, p.y0, p.step].map(f64::to_bits),
                                p.count,
                            ),
                            Front::Extreme(tol) => (3, tol.to_bits(), [0; 4], 0),
                        })
                    };
                    assert_eq!(bits(front), bits(own), "f32 curve {} at {tol}", start + lane);
                }
            }
        }
        assert!(
            kinds[..3].iter().all(|&k| k > 1000) && kinds[3] > 100 && kinds[4] > 100,
            "{kinds:?} flat, cells, parabolas, parabolas at equal steps, extreme"
        );
    }

    /// Levien's `J` is within 0.2 % of the inverse of `I(u) = ∫₀ᵘ (1 + 4s²)^(-1/4) ds`
    /// (computed here by Simpson's rule to about 10⁻⁹), and its local step in `I` within
    /// 0.3 %, over six decades of `u`; the parabola placement's claims rest on both. The
    /// end inverse (`levien_inverse`, and the vector kernels' from `f32` and from 14-bit
    /// `f64` estimates) is
    /// within 5·10⁻⁴ of `J⁻¹`.
    #[test]
    fn levien_inverse_is_within_its_stated_error() {
        let integral = |u: f64| {
            let n = 20_000;
            let h = u / n as f64;
            let f = |s: f64| (1.0 + 4.0 * s * s).powf(-0.25);
            let inner: f64 = (1..n)
                .map(|i| f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
                .sum();
            (f(0.0) + inner + f(u)) * h / 3.0
        };
        let j = levien_j;
        let (mut worst, mut worst_step, mut worst_end) = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..=60 {
            let u = 10f64.powf(-3.0 + k as f64 * 0.1);
            worst_end = worst_end.max((j(levien_inverse(u)) / u - 1.0).abs());
            #[cfg(target_arch = "x86_64")]
            if vector_available() {
                // SAFETY: the processor has AVX2 and FMA (checked just above).
                let y = unsafe { _mm_cvtsd_f64(avx2::inverse_j_for_test(_mm_set1_pd(u))) };
                worst_end = worst_end.max((j(y) / u - 1.0).abs());
                if kernels().contains(&Kernel::Avx512) {
                    // SAFETY: the processor has AVX-512F and AVX-512VL (`kernels`).
                    let y = unsafe { _mm_cvtsd_f64(avx2::inverse_j_vl_for_test(_mm_set1_pd(u))) };
                    worst_end = worst_end.max((j(y) / u - 1.0).abs());
                }
            }
            let y = integral(u);
            worst = worst.max((j(y) / u - 1.0).abs());
            // dI(J(y))/dy = I'(J(y)) J'(y), by a central difference of J.
            let e = 1e-6 * y;
            let slope = (j(y + e) - j(y - e)) / (2.0 * e);
            let x = j(y);
            worst_step = worst_step.max(((1.0 + 4.0 * x * x).powf(-0.25) * slope - 1.0).abs());
        }
        assert!(worst < 0.002, "J off the inverse by {worst}");
        assert!(worst_step < 0.003, "J's step off by {worst_step}");
        assert!(worst_end < 5e-4, "the end inverse off by {worst_end}");
    }

    /// Elevated quadratics take the closed-form placement (true cubics and straight folds
    /// do not), on the portable path and the vector one; their pieces come out balanced
    /// (every piece's exact deviation within 10 % of the others'), all within the
    /// tolerance, at the asymptotic count for the aim, and the pieces are rarely cut (only
    /// where a needle-sharp apex sends a piece to the control-point test).
    #[test]
    fn parabola_placement_balances_the_pieces() {
        for kernel in kernels() {
            let parabola = |c: &CubicBez<DVec2>, tol: f64| {
                let q = c.to_poly();
                let (a, b, c) = (q.a.to_array(), q.b.to_array(), q.c.to_array());
                #[cfg(target_arch = "x86_64")]
                match kernel {
                    // SAFETY: the processor has AVX2 and FMA (`kernels`).
                    Kernel::Avx2 | Kernel::Avx2Batches => return unsafe { Parabola::new_avx2(a, b, c, tol) },
                    // SAFETY: and AVX-512F and AVX-512VL (`kernels`).
                    Kernel::Avx512 => return unsafe { Parabola::new_avx512vl(a, b, c, tol) },
                    Kernel::Portable => {}
                }
                Parabola::new(a, b, c, tol)
            };
            let at = |x: f64, y: f64| DVec2::new(x, y);
            let cubic = CubicBez::new(at(0.0, 0.0), at(0.0, 1.0), at(1.0, 1.0), at(1.0, 0.0));
            assert!(parabola(&cubic, 0.01).is_none());
            let fold = crate::QuadBez::new(at(0.0, 0.0), at(1000.0, 0.0), at(200.0, 0.0)).elevate();
            assert!(parabola(&fold, 0.01).is_none());
            let mut next = crate::testing::uniform(0xC0FF_EE00_1234_5678);
            let (mut balanced, mut cut, mut uniform) = (0, 0, 0);
            for _ in 0..200 {
                let mut p = || at(next() * 1000.0, next() * 1000.0);
                let c = crate::QuadBez::new(p(), p(), p()).elevate();
                for tol in [0.1, 0.01] {
                    let plan = parabola(&c, tol).expect("an elevated quadratic is a parabola");
                    let out = flatten_on(&c, tol, kernel);
                    if out.segments() != plan.count {
                        // A piece whose curve runs past its chord's ends (by a needle-sharp
                        // apex) goes to the control-point test, which may cut it.
                        cut += 1;
                        continue;
                    }
                    let optimum = crate::draw::optimal_segments(&c, tol);
                    assert!(
                        plan.count as f64 <= (optimum / 0.98f64.sqrt() * 1.003).ceil(),
                        "{} pieces for an optimum of {optimum}",
                        plan.count
                    );
                    let deviations: Vec<f64> = out
                        .params
                        .windows(2)
                        .map(|w| piece_deviation(&c, w[0], w[1]))
                        .collect();
                    let (low, high) = deviations
                        .iter()
                        .fold((f64::INFINITY, 0.0f64), |(l, h), &d| (l.min(d), h.max(d)));
                    assert!(high <= tol, "{high} over {tol}");
                    if plan.is_uniform() {
                        // Equal steps of `t`, where they cost no more pieces: the slowest
                        // piece is the fullest.
                        uniform += 1;
                        continue;
                    }
                    if deviations.len() >= 8 {
                        assert!(low >= 0.9 * high, "pieces from {low} to {high}");
                        balanced += 1;
                    }
                }
            }
            assert!(
                balanced > 100,
                "{balanced} curves of 8 pieces or more ({uniform} at equal steps)"
            );
            assert!(cut * 100 <= 400 * 3, "{cut} of 400 cut ({kernel:?})");
        }
    }

    /// Parabolas at equal steps of `t` (`uniform_count`) stay within the tolerance on
    /// every kernel, measured by `draw::deviation` on the polyline itself: elevated
    /// quadratics from 10⁻³ to 10⁵ across, offset up to 10⁶, with no cubic term, one of
    /// rounding size and one up to the parabola limit (`|3a| = |b|/1024`), and needle-sharp
    /// apexes, where the curve runs past its chords' ends and the bound declines. Where
    /// they are taken they use no more pieces than the closed form is held to. The same
    /// curves in `f32` stay within the tolerance (raised to its floor) after their
    /// vertices are rounded to `f32`.
    #[test]
    fn uniform_steps_hold_the_tolerance() {
        let mut next = crate::testing::uniform(0x5EED_0F0A_1F01_2300);
        let (mut taken, mut declined, mut fullest, mut narrow_fullest) = (0, 0, 0.0f64, 0.0f64);
        for round in 0..6000 {
            let size = 10f64.powf(-3.0 + 8.0 * next().abs());
            let offset = DVec2::new(next(), next()) * 1e6 * (round % 3 == 0) as u8 as f64;
            let mut p = || DVec2::new(next(), next()) * size + offset;
            let (p0, p2) = (p(), p());
            let chord = p2 - p0;
            let p1 = match round % 5 {
                // A needle: the control point far out along the chord's normal.
                4 => (p0 + p2) * 0.5 + chord.perp() * (50.0 + 1e4 * next().abs()),
                // A gentle arc, as most outline pieces are.
                1 | 2 => (p0 + p2) * 0.5 + chord * (0.3 * next()) + chord.perp() * (0.4 * next()),
                _ => p(),
            };
            let q = crate::QuadBez::new(p0, p1, p2).elevate().to_poly();
            let a = match round % 3 {
                0 => DVec2::ZERO,
                1 => DVec2::new(next(), next()) * 1e-9 * size,
                _ => DVec2::new(next(), next()).normalize_or_zero() * (q.b.length() / 3072.0) * next().abs(),
            };
            let c = CubicBez::from_poly(&CubicPoly { a, ..q });
            let q = c.to_poly();
            let tol = size * 10f64.powf(-1.0 - 4.0 * next().abs());
            let (a2, b2, c2) = (q.a.to_array(), q.b.to_array(), q.c.to_array());
            // (As the flattener plans it: a curve within the tolerance of its chord is one
            // segment before it is a parabola, and the tolerance is raised to its floor,
            // 1024 ε of the largest coordinate.)
            let Front::Parabola(plan, floored) = plan_front(&c, tol, false, false) else {
                continue;
            };
            let tol = floored;
            if !plan.is_uniform() {
                let kappa = (2.0 * q.b).perp_dot(q.c).abs();
                let dot = (2.0 * q.b).dot(q.c);
                let apex = -dot / (2.0 * q.b).length_squared();
                let (_, holds, _) =
                    uniform_count(a2, b2, c2, [kappa, dot, (2.0 * q.b).length_squared(), apex], tol);
                declined += !holds as usize;
                continue;
            }
            taken += 1;
            let optimum = crate::draw::optimal_segments(&c, tol);
            assert!(
                plan.count as f64 <= (optimum / 0.98f64.sqrt() * 1.003).ceil(),
                "round {round}: {} pieces for an optimum of {optimum}",
                plan.count
            );
            for kernel in kernels() {
                let out = flatten_on(&c, tol, kernel);
                assert_eq!(out.segments(), plan.count, "round {round} ({kernel:?})");
                let worst = crate::draw::deviation(&c, &out).distance;
                assert!(worst <= tol, "round {round} ({kernel:?}): {worst} over {tol}");
                fullest = fullest.max(worst / tol);
            }
            // The same curve in `f32` (the control points rounded), its polyline's
            // vertices rounded to `f32` on output, measured in `f64` (exactly the same
            // curve and vertices).
            let narrow = CubicBez::new(c.p0.as_vec2(), c.p1.as_vec2(), c.p2.as_vec2(), c.p3.as_vec2());
            let out = crate::draw::flatten(&narrow, tol as f32);
            let wide = CubicBez::new(
                narrow.p0.as_dvec2(),
                narrow.p1.as_dvec2(),
                narrow.p2.as_dvec2(),
                narrow.p3.as_dvec2(),
            );
            let polyline = Polyline {
                points: out.points.iter().map(|p| p.as_dvec2()).collect(),
                params: out.params.iter().map(|&t| t as f64).collect(),
            };
            let worst = crate::draw::deviation(&wide, &polyline).distance;
            // The guarantee: within the tolerance raised to its floor, `1024 ε` of `f64`
            // plus twice the vertices' rounding to `f32` (`√2 ε/2` of `f32`), times the
            // largest coordinate (as `plan_flat`).
            let largest = wide
                .points()
                .iter()
                .fold(0.0f64, |m, p| m.max(p.abs().max_element()));
            let rounding = 2f64.sqrt() * 0.5 * f32::EPSILON as f64 * largest;
            let floored = ((tol as f32) as f64).max(1024.0 * f64::EPSILON * largest + 2.0 * rounding);
            assert!(
                worst <= floored * (1.0 + 1e-9),
                "round {round} (f32): {worst} over {floored}"
            );
            narrow_fullest = narrow_fullest.max(worst / floored);
        }
        // (The bound is exact for a parabola's slowest piece, so some curves come close.)
        assert!(
            taken > 800 && declined > 100 && fullest > 0.95 && narrow_fullest > 0.9,
            "{taken} taken, {declined} declined by the bound, fullest piece {fullest} of the \
             tolerance ({narrow_fullest} in f32)"
        );
    }

    /// The table-driven cell count is `⌈x^¼⌉` (clamped to 4..=32) or at most 5.7 % more,
    /// over twelve decades of `x` and at the buckets' edges, and 4 for zero, negative and
    /// NaN values.
    #[test]
    fn cell_count_is_the_fourth_root_or_a_little_more() {
        let mut next = crate::testing::uniform(0x5EED_CE11_C0DE_0004);
        let mut xs: Vec<f64> = (0..20_000).map(|_| 10f64.powf(next() * 6.0 + 1.0)).collect();
        // The buckets' edges, 2^(8 + i/4), and just either side of them.
        for i in 0..=48 {
            let edge = 2f64.powf(8.0 + i as f64 / 4.0);
            xs.extend([edge, edge * (1.0 - 1e-6), edge * (1.0 + 1e-6)]);
        }
        let mut over = 0;
        for x in xs {
            let exact = x.powf(0.25).ceil().clamp(4.0, 32.0) as usize;
            let n = cell_count(x);
            let limit = (x.powf(0.25) * 1.057).ceil().clamp(4.0, 32.0) as usize;
            assert!(exact <= n && n <= limit, "{x}: {n} for {exact} (at most {limit})");
            over += (n > exact) as usize;
        }
        assert!(over > 0, "the buckets' ends round up somewhere");
        for x in [0.0, -1.0, f64::NAN, f64::NEG_INFINITY] {
            assert_eq!(cell_count(x), 4, "{x}");
        }
        assert_eq!(cell_count(f64::INFINITY), 32);
    }

    /// Whether the AVX2 flattener can run on this processor.
    fn vector_available() -> bool {
        #[cfg(target_arch = "x86_64")]
        return std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
        #[cfg(not(target_arch = "x86_64"))]
        false
    }

    thread_local! {
        /// Set: plane cell curves skip the AVX2 one-pass kernel (`one_pass`) for the
        /// batches (`Kernel::Avx2Batches`).
        pub(super) static BATCHES_ONLY: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    }

    /// The flattener's kernels.
    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Kernel {
        /// No intrinsics (WebAssembly, other processors).
        Portable,
        /// AVX2 and FMA: the batches alone (where the one-pass kernel declines a curve).
        Avx2Batches,
        /// AVX2 and FMA: plane cell curves in one pass (`one_pass`), the others in
        /// batches.
        Avx2,
        /// AVX-512F and AVX-512VL as well: plane cell curves in one pass (`avx512`), and
        /// the parabolas' end inverses from `f64` estimates (`inverse_j_vl`).
        Avx512,
    }

    /// The kernels this processor can run.
    fn kernels() -> Vec<Kernel> {
        let mut all = vec![Kernel::Portable];
        if vector_available() {
            all.push(Kernel::Avx2Batches);
            all.push(Kernel::Avx2);
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx512vl")
            {
                all.push(Kernel::Avx512);
            }
        }
        all
    }

    /// Flattens `c` with `kernel` (one of `kernels()`).
    fn flatten_on(c: &CubicBez<DVec2>, tol: f64, kernel: Kernel) -> Polyline<DVec2> {
        let mut out = Polyline {
            points: vec![c.p0],
            params: vec![0.0],
        };
        if kernel == Kernel::Portable {
            flatten_cubic(c, tol, 0.0, 1.0, &mut out, false, false);
        } else {
            assert!(kernels().contains(&kernel));
            #[cfg(target_arch = "x86_64")]
            {
                BATCHES_ONLY.set(kernel == Kernel::Avx2Batches);
                // SAFETY: the processor has AVX2 and FMA, and AVX-512F for that kernel
                // (checked just above).
                unsafe { flatten_cubic_avx2(c, tol, 0.0, 1.0, &mut out, kernel == Kernel::Avx512) };
                BATCHES_ONLY.set(false);
            }
        }
        out
    }

    /// Non-finite control points or tolerances give a polyline ending at the curve's end
    /// (NaN vertices where the curve is NaN), without panicking, on every kernel.
    #[test]
    fn non_finite_input_does_not_panic() {
        let at = |x: f64, y: f64| DVec2::new(x, y);
        let curves = [
            CubicBez::new(at(0.0, 0.0), at(f64::NAN, 1.0), at(2.0, 0.0), at(3.0, 1.0)),
            CubicBez::new(at(0.0, 0.0), at(f64::INFINITY, 1.0), at(2.0, 0.0), at(3.0, 1.0)),
            CubicBez::new(at(0.0, 0.0), at(1.0, 1.0), at(2.0, -1.0), at(3.0, 0.0)),
        ];
        for c in &curves {
            for tol in [0.1, f64::NAN, f64::INFINITY, 0.0] {
                for kernel in kernels() {
                    let out = flatten_on(c, tol, kernel);
                    assert!(out.points.len() >= 2 && out.points.len() == out.params.len());
                    assert_eq!(*out.params.last().unwrap(), 1.0);
                }
            }
        }
        // The same curves in runs (where the fronts are planned four at a time), each
        // with at least one segment and its parameters ending at its index.
        for tol in [0.1, f64::NAN, f64::INFINITY, 0.0] {
            let path: Vec<_> = (0..9).map(|i| curves[i % 3]).collect();
            let out = super::flatten_path(&path, tol);
            assert!(out.points.len() > path.len() && out.points.len() == out.params.len());
            assert_eq!(*out.params.last().unwrap(), path.len() as f64);
        }
    }

    /// Every kernel (portable, AVX2, AVX-512 where the processor has them) honours the
    /// tolerance on hard curves (loops, cusps, near-straight, 1e6 scale), keeps the
    /// parameters in order and agrees closely in count with the portable one.
    #[test]
    fn portable_and_vector_flatteners_both_honour_the_tolerance() {
        let mut next = crate::testing::uniform(0x2545_F491_4F6C_DD1D);
        let mut curves: Vec<CubicBez<DVec2>> = (0..40)
            .map(|_| {
                let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
                CubicBez::new(p(), p(), p(), p())
            })
            .collect();
        let at = |x: f64, y: f64| DVec2::new(x, y);
        curves.push(CubicBez::new(
            at(0.0, 0.0),
            at(100.0, 100.0),
            at(0.0, 100.0),
            at(100.0, 0.0),
        ));
        curves.push(CubicBez::new(
            at(0.0, 0.0),
            at(300.0, 200.0),
            at(-100.0, 200.0),
            at(200.0, 0.0),
        ));
        curves.push(CubicBez::new(
            at(0.0, 0.0),
            at(1.0, 1e-9),
            at(2.0, -1e-9),
            at(3.0, 0.0),
        ));
        curves.push(CubicBez::new(
            at(1e6, 1e6),
            at(2e6, 3e6),
            at(3e6, -1e6),
            at(4e6, 1e6),
        ));
        for c in &curves {
            for tol in [0.1, 0.01, 0.001] {
                let portable = flatten_on(c, tol, Kernel::Portable);
                for kernel in kernels() {
                    let out = flatten_on(c, tol, kernel);
                    let dev = crate::draw::deviation(c, &out).distance;
                    assert!(dev <= tol * (1.0 + 1e-9), "{kernel:?}: {dev} over {tol}");
                    assert!(
                        out.params.windows(2).all(|w| w[0] < w[1]),
                        "{kernel:?}: params out of order"
                    );
                    let (a, b) = (portable.points.len() as f64, out.points.len() as f64);
                    assert!((a - b).abs() <= 0.05 * a + 2.0, "{kernel:?}: counts {a} and {b}");
                }
            }
        }
    }

    /// Curves whose piece count straddles the one-pass kernel's limit (1,024 pieces, at
    /// and past which the AVX2 batches take over) flatten on every kernel within the
    /// tolerance, in order, and with nearly the portable count.
    #[test]
    fn counts_around_the_one_pass_limit_flatten_on_every_kernel() {
        let mut next = crate::testing::uniform(0x0BAD_5EED_1234_4321);
        let mut straddled = [false, false];
        for _ in 0..6 {
            let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
            let c = CubicBez::new(p(), p(), p(), p());
            // The count grows as 1/√τ: aim at 1,024 from a first count, then around it.
            let first = flatten_on(&c, 0.01, Kernel::Portable).segments() as f64;
            let aim = 0.01 * (first / 1024.0).powi(2);
            for factor in [1.1, 1.04, 1.0, 0.96, 0.9] {
                let tol = aim * factor;
                let portable = flatten_on(&c, tol, Kernel::Portable);
                let n = portable.segments();
                straddled[(n > 1024) as usize] = true;
                for kernel in kernels() {
                    let out = flatten_on(&c, tol, kernel);
                    let dev = crate::draw::deviation(&c, &out).distance;
                    assert!(
                        dev <= tol * (1.0 + 1e-9),
                        "{kernel:?}: {dev} over {tol} ({n} pieces)"
                    );
                    assert!(
                        out.params.windows(2).all(|w| w[0] < w[1]),
                        "{kernel:?}: out of order"
                    );
                    let (a, b) = (n as f64, out.segments() as f64);
                    assert!((a - b).abs() <= 0.05 * a, "{kernel:?}: counts {a} and {b}");
                }
            }
        }
        assert!(
            straddled == [true, true],
            "counts on both sides of the limit: {straddled:?}"
        );
    }

    /// The one-pass kernel's test (`avx512`) is a proof and as tight as the exact
    /// largest distance: on 20,000 pieces, short and long, it never accepts one whose
    /// exact deviation is over the tolerance (at 0.99 and 1 - 10⁻⁶ times it), and at
    /// 1 + 10⁻⁶ and 1.03 times it accepts what the scalar chord-error bound (exact where
    /// it decides) accepts. Without the exact refinement the bound alone rejects a good
    /// share of those.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn wide_test_is_sound_and_exact() {
        if !kernels().contains(&Kernel::Avx512) {
            return;
        }
        let mut next = crate::testing::uniform(0x9E37_79B9_7F4A_7C15);
        let (mut scalar, mut wide, mut bound_alone, mut missed) = (0, 0, 0, 0);
        for i in 0..20_000 {
            let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
            let c = CubicBez::new(p(), p(), p(), p());
            let coef = [power_form(&c, 0), power_form(&c, 1)];
            let t0 = next() * 0.8;
            let t1 = t0 + next() * if i % 2 == 0 { 0.02 } else { 0.2 };
            let exact = piece_deviation(&c, t0, t1);
            // (Deviations far above the rounding of the points, about 10⁻¹³ here.)
            if !(exact > 1e-5) {
                continue;
            }
            for factor in [0.99, 1.0 - 1e-6, 1.0 + 1e-6, 1.03] {
                let tol = exact * factor;
                // SAFETY: the processor has AVX-512F (`kernels`).
                let [alone, refined] = unsafe { avx512::passes(&coef, t0, t1, tol * tol) };
                if factor < 1.0 {
                    assert!(!refined, "accepted {exact} over {tol} ({t0}..{t1})");
                    continue;
                }
                let q = c.to_poly();
                let chord = (q.eval(t1) - q.eval(t0)).to_array();
                let by_scalar = chord_bound_holds(t0, t1, chord, q.a.to_array(), q.b.to_array(), tol * tol);
                scalar += by_scalar as usize;
                wide += refined as usize;
                bound_alone += alone as usize;
                missed += (by_scalar && !refined) as usize;
            }
        }
        assert!(
            scalar > 10_000 && missed * 10_000 <= scalar,
            "{missed} of {scalar} missed"
        );
        assert!(
            bound_alone * 10 < wide * 9,
            "the bound alone accepts {bound_alone} of {wide}"
        );
    }

    /// What a one-pass kernel's evaluation and proof gave for a curve: the halved pieces
    /// (by their end vertex), their halves' common vertices (`[t, x, y]`) and the points
    /// at the vertices; `None` where it left the curve to the batches.
    type OnePassResult = Option<(Vec<usize>, Vec<[f64; 3]>, Vec<[f64; 2]>)>;

    /// A one-pass kernel's evaluation and proof of whole curves (`run`: the coefficients,
    /// the vertices' parameters, the end and the squared tolerance): every piece it
    /// accepts is within the tolerance, the pieces it halves have both halves within
    /// it and their common vertex on the curve, and it leaves a curve to the batches
    /// only for a reason (`None`) they then handle.
    fn one_pass_proves_or_halves_every_piece(
        mut run: impl FnMut(&[[f64; 4]; 2], &[f64], [f64; 2], f64) -> OnePassResult,
    ) {
        let mut next = crate::testing::uniform(0xD1B5_4A32_D192_ED03);
        let (mut pieces, mut halved, mut declined) = (0, 0, 0);
        for _ in 0..400 {
            let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
            let c = CubicBez::new(p(), p(), p(), p());
            let coef = [power_form(&c, 0), power_form(&c, 1)];
            let tol = 0.01 + next();
            let m = 40 + (next() * 40.0) as usize;
            let mut t = vec![0.0];
            for _ in 1..m {
                let last = t[t.len() - 1];
                t.push((last + next() * 2.0 / m as f64).min(1.0 - 1e-6));
            }
            t.push(1.0);
            let end = [c.p3.x, c.p3.y];
            let Some((split, mids, points)) = run(&coef, &t, end, tol * tol) else {
                declined += 1;
                continue;
            };
            assert!(split.windows(2).all(|w| w[0] < w[1]));
            for j in 1..=m {
                let (t0, t1) = (t[j - 1], t[j]);
                let on_curve = if j == m { c.p3 } else { c.to_poly().eval(t1) };
                assert!((DVec2::from(points[j]) - on_curve).length() <= 1e-9);
                pieces += 1;
                if let Some(k) = split.iter().position(|&s| s == j) {
                    halved += 1;
                    let [tm, x, y] = mids[k];
                    assert!(t0 < tm && tm < t1);
                    assert!((c.to_poly().eval(tm) - DVec2::new(x, y)).length() <= 1e-9);
                    for (a, z) in [(t0, tm), (tm, t1)] {
                        let half = piece_deviation(&c, a, z);
                        assert!(half <= tol * (1.0 + 1e-9), "half {a}..{z}: {half} over {tol}");
                    }
                } else {
                    let exact = piece_deviation(&c, t0, t1);
                    assert!(
                        exact <= tol * (1.0 + 1e-9),
                        "accepted {exact} over {tol} ({t0}..{t1})"
                    );
                }
            }
        }
        assert!(
            pieces > 5_000 && halved > 0 && declined < 400,
            "{pieces} pieces, {halved} halved, {declined} declined"
        );
    }

    /// `one_pass_proves_or_halves_every_piece` for the AVX-512 kernel (`avx512`).
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn wide_kernel_proves_or_halves_every_piece() {
        if !kernels().contains(&Kernel::Avx512) {
            return;
        }
        let mut wide = Box::new(avx512::Wide::new());
        one_pass_proves_or_halves_every_piece(|coef, t, end, tol2| {
            // SAFETY: the processor has AVX-512F (`kernels`).
            let splits = unsafe { wide.test_pieces(coef, t, end, tol2) }?;
            let points = (0..t.len()).map(|j| [wide.x[j], wide.y[j]]).collect();
            Some((
                wide.split_at[..splits].to_vec(),
                wide.split_mid[..splits].to_vec(),
                points,
            ))
        });
    }

    /// `one_pass_proves_or_halves_every_piece` for the AVX2 kernel (`one_pass`).
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn avx2_one_pass_kernel_proves_or_halves_every_piece() {
        if !kernels().contains(&Kernel::Avx2) {
            return;
        }
        let mut arrays = Box::new(one_pass::OnePass::new());
        one_pass_proves_or_halves_every_piece(|coef, t, end, tol2| {
            // SAFETY: the processor has AVX2 and FMA (`kernels`).
            let splits = unsafe { arrays.test_pieces(coef, t, end, tol2) }?;
            let points = (0..t.len()).map(|j| [arrays.x[j], arrays.y[j]]).collect();
            Some((
                arrays.split_at[..splits].to_vec(),
                arrays.split_mid[..splits].to_vec(),
                points,
            ))
        });
    }
}
