//! Piecewise curves: segments joined end to end under one global parameter.

use crate::curve::{Curve, Differentiable, ScalarOf, Split};
use crate::error::{Error, Result, check_increasing};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// A piecewise curve: segments of any curve type over `[0, 1]`, joined end to end, with
/// one global parameter `t` running over the knots `t₀ < t₁ < … < tₙ`.
///
/// Segment `i` covers `[tᵢ, tᵢ₊₁]` with local parameter `u = (t - tᵢ)/(tᵢ₊₁ - tᵢ)`, so
/// by the chain rule `dᵏQ/dtᵏ = hᵢ⁻ᵏ dᵏSᵢ/duᵏ` with `hᵢ = tᵢ₊₁ - tᵢ`. Before `t₀` and
/// after `tₙ` the first and last segments extrapolate. At a knot the segment to the
/// right is used (the last knot belongs to the last segment).
///
/// Locating `t` is `O(1)` for uniform knots and `O(log n)` otherwise; a
/// [`SplineCursor`] makes ordered sampling amortised `O(1)`.
///
/// # Usage
/// ```
/// use inbetween::{CubicBez, Curve, spline::Spline};
/// let a = CubicBez::new(0.0f64, 1.0, 2.0, 3.0);
/// let b = CubicBez::new(3.0f64, 4.0, 5.0, 6.0);
/// let s = Spline::with_knots(vec![a, b], vec![0.0, 1.0, 3.0]).unwrap();
/// assert_eq!(s.eval(1.0), 3.0);
/// assert_eq!(s.locate(2.0), (1, 0.5));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Spline<C: Curve> {
    segments: Vec<C>,
    knots: Vec<ScalarOf<C>>,
    /// `Some(1 / step)` when the knots are `t₀ + i·step` exactly.
    uniform_inv_step: Option<ScalarOf<C>>,
}

impl<C: Curve> Spline<C> {
    /// Segments at the knots `0, 1, …, n` (the parameter is the segment index plus `u`).
    ///
    /// # Errors
    /// `TooFewPoints` for an empty list.
    pub fn new(segments: Vec<C>) -> Result<Self> {
        let knots = (0..=segments.len()).map(ScalarOf::<C>::from_usize).collect();
        Self::with_knots(segments, knots)
    }

    /// Segments with explicit knots (`segments.len() + 1`, strictly increasing, finite).
    ///
    /// # Errors
    /// `TooFewPoints` for no segments, `WrongCount` for a knot list of the wrong length,
    /// `UnsortedKnots` / `NonFiniteAt` naming the offending knot.
    pub fn with_knots(segments: Vec<C>, knots: Vec<ScalarOf<C>>) -> Result<Self> {
        if segments.is_empty() {
            return Err(Error::TooFewPoints { needed: 1, got: 0 });
        }
        if knots.len() != segments.len() + 1 {
            return Err(Error::WrongCount {
                name: "knots",
                expected: segments.len() + 1,
                got: knots.len(),
            });
        }
        check_increasing(&knots, "knot")?;
        let mut s = Spline {
            segments,
            knots,
            uniform_inv_step: None,
        };
        s.detect_uniform();
        Ok(s)
    }

    fn detect_uniform(&mut self) {
        let n = self.segments.len();
        let step = (self.knots[n] - self.knots[0]) / ScalarOf::<C>::from_usize(n);
        let exact = (0..=n).all(|i| self.knots[i] == self.knots[0] + step * ScalarOf::<C>::from_usize(i));
        self.uniform_inv_step = exact.then(|| ScalarOf::<C>::ONE / step);
    }

    /// The segments in order.
    pub fn segments(&self) -> &[C] {
        &self.segments
    }

    /// The knots `t₀ … tₙ`.
    pub fn knots(&self) -> &[ScalarOf<C>] {
        &self.knots
    }

    /// Number of segments.
    pub fn len(&self) -> usize {
        self.segments.len()
    }

    /// Always `false`: a spline has at least one segment.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The segment index and local parameter `u` for global `t` (`u` outside `[0, 1]`
    /// only before the first or after the last knot).
    #[inline]
    pub fn locate(&self, t: ScalarOf<C>) -> (usize, ScalarOf<C>) {
        let n = self.segments.len();
        if let Some(inv) = self.uniform_inv_step {
            // Uniform knots: the index is the integer part of the scaled parameter, with
            // no search, no division and no call to `floor` (a float-to-int cast
            // truncates towards zero and saturates negatives and NaN to 0).
            let x = (t - self.knots[0]) * inv;
            let i = (x.to_f64() as usize).min(n - 1);
            return (i, x - ScalarOf::<C>::from_usize(i));
        }
        let i = self.knots[1..n].partition_point(|&k| k <= t);
        (i, self.local(i, t))
    }

    #[inline]
    fn local(&self, i: usize, t: ScalarOf<C>) -> ScalarOf<C> {
        (t - self.knots[i]) / (self.knots[i + 1] - self.knots[i])
    }

    /// Appends a segment lasting `duration` after the last knot.
    ///
    /// # Errors
    /// `NotPositive` when `duration` is not a positive finite number.
    pub fn push(&mut self, segment: C, duration: ScalarOf<C>) -> Result<()> {
        if !(duration > ScalarOf::<C>::ZERO) || !duration.is_finite() {
            return Err(Error::NotPositive {
                name: "duration",
                value: duration.to_f64(),
            });
        }
        let last = self.knots[self.knots.len() - 1];
        self.segments.push(segment);
        self.knots.push(last + duration);
        self.detect_uniform();
        Ok(())
    }

    /// A cursor for ordered (or nearly ordered) sampling.
    pub fn cursor(&self) -> SplineCursor<'_, C> {
        SplineCursor {
            spline: self,
            index: 0,
        }
    }

    pub(crate) fn segments_mut(&mut self) -> &mut [C] {
        &mut self.segments
    }

    /// The spline with every segment mapped (for example to its power form for speed).
    /// The knots are kept.
    pub fn map_segments<D: Curve<Point = C::Point>>(&self, f: impl FnMut(&C) -> D) -> Spline<D> {
        Spline {
            segments: self.segments.iter().map(f).collect(),
            knots: self.knots.clone(),
            uniform_inv_step: self.uniform_inv_step,
        }
    }
}

impl<C: Curve + Split + Clone> Spline<C> {
    /// Inserts a joint at global `t` by splitting its segment there; the shape is
    /// unchanged. Returns the index of the new joint. A `t` at an existing knot or
    /// outside the domain changes nothing and returns `None`.
    pub fn insert_joint(&mut self, t: ScalarOf<C>) -> Option<usize> {
        let (i, u) = self.locate(t);
        if !(u > ScalarOf::<C>::ZERO && u < ScalarOf::<C>::ONE) {
            return None;
        }
        let (a, b) = self.segments[i].split(u);
        self.segments[i] = a;
        self.segments.insert(i + 1, b);
        self.knots.insert(i + 1, t);
        self.detect_uniform();
        Some(i + 1)
    }
}

impl<C: Curve> Curve for Spline<C> {
    type Point = C::Point;
    #[inline]
    fn eval(&self, t: ScalarOf<C>) -> C::Point {
        let (i, u) = self.locate(t);
        self.segments[i].eval(u)
    }
    fn domain(&self) -> (ScalarOf<C>, ScalarOf<C>) {
        (self.knots[0], self.knots[self.knots.len() - 1])
    }
}

impl<C: Differentiable> Differentiable for Spline<C> {
    fn derivative(&self, t: ScalarOf<C>, order: usize) -> C::Point {
        let (i, u) = self.locate(t);
        let h = self.knots[i + 1] - self.knots[i];
        self.segments[i].derivative(u, order) / h.powi(order as i32)
    }
    fn max_derivative_order(&self) -> usize {
        self.segments[0].max_derivative_order()
    }
    fn smooth_pieces(&self) -> usize {
        self.segments.iter().map(Differentiable::smooth_pieces).sum()
    }
    /// The sum over the segments (each in its own parameter, where it is smooth), the
    /// accuracy shared in proportion to each segment's part of `[t0, t1]`.
    fn speed_integral(&self, t0: ScalarOf<C>, t1: ScalarOf<C>, accuracy: ScalarOf<C>) -> ScalarOf<C> {
        if t1 < t0 {
            return -self.speed_integral(t1, t0, accuracy);
        }
        let span = t1 - t0;
        if !(span > ScalarOf::<C>::ZERO) {
            return ScalarOf::<C>::ZERO;
        }
        let (first, _) = self.locate(t0);
        let (last, _) = self.locate(t1);
        let mut total = ScalarOf::<C>::ZERO;
        for i in first..=last {
            // The first and last segments extend beyond the knots (extrapolation).
            let lo = if i == first { t0 } else { self.knots[i] };
            let hi = if i == last { t1 } else { self.knots[i + 1] };
            if hi > lo {
                let share = accuracy * (hi - lo) / span;
                total += self.segments[i].speed_integral(self.local(i, lo), self.local(i, hi), share);
            }
        }
        total
    }
}

/// Sequential access to a [`Spline`]: remembers the last segment, so ordered sampling
/// costs `O(1)` per sample (a step to the neighbouring segment) instead of a search.
#[derive(Clone, Debug)]
pub struct SplineCursor<'a, C: Curve> {
    spline: &'a Spline<C>,
    index: usize,
}

impl<C: Curve> SplineCursor<'_, C> {
    /// The point at `t`, starting the search from the last segment used.
    #[inline]
    pub fn eval(&mut self, t: ScalarOf<C>) -> C::Point {
        let (i, u) = self.locate(t);
        self.spline.segments[i].eval(u)
    }

    /// The segment and local parameter for `t`.
    #[inline]
    pub fn locate(&mut self, t: ScalarOf<C>) -> (usize, ScalarOf<C>) {
        let s = self.spline;
        let n = s.segments.len();
        let mut i = self.index;
        // Walk a few segments; fall back to the search for big jumps.
        let mut steps = 0;
        while i + 1 < n && t >= s.knots[i + 1] && steps < 4 {
            i += 1;
            steps += 1;
        }
        while i > 0 && t < s.knots[i] && steps < 4 {
            i -= 1;
            steps += 1;
        }
        let inside = (i == 0 || t >= s.knots[i]) && (i + 1 == n || t < s.knots[i + 1]);
        if !inside {
            return {
                let (j, u) = s.locate(t);
                self.index = j;
                (j, u)
            };
        }
        self.index = i;
        (i, s.local(i, t))
    }
}

/// How two segments meet at a joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointContinuity<S> {
    /// Index of the joint (knot index, `1 ..= n-1`).
    pub joint: usize,
    /// Positions agree (C0, also called G0).
    pub c0: bool,
    /// Unit tangents agree (G1): same direction, lengths may differ.
    pub g1: bool,
    /// First derivatives with respect to the global parameter agree (C1).
    pub c1: bool,
    /// G1 and equal curvature vectors (G2).
    pub g2: bool,
    /// C1 and equal second derivatives (C2).
    pub c2: bool,
    /// With G1: `k` in `S3 - S2 = k (R1 - R0)`, the ratio of the left segment's end
    /// tangent to the right one's start tangent in their local parameters.
    pub ratio: Option<S>,
}

impl<S> JointContinuity<S> {
    /// The strongest label that holds: `C2`, `C1`, `G2`, `G1`, `C0` or `none`.
    pub fn label(&self) -> &'static str {
        match (self.c0, self.g1, self.c1, self.g2, self.c2) {
            (true, _, true, _, true) => "C2",
            (true, _, true, _, false) => "C1",
            (true, true, false, true, _) => "G2",
            (true, true, false, false, _) => "G1",
            (true, false, false, _, _) => "C0",
            _ => "none",
        }
    }
}

fn close<P: Vector>(a: P, b: P, tolerance: P::Scalar) -> bool {
    let scale = P::Scalar::ONE
        .max(a.max_abs_component())
        .max(b.max_abs_component());
    (a - b).max_abs_component() <= tolerance * scale
}

impl<C: Differentiable> Spline<C> {
    /// The continuity at joint `j` (between segments `j-1` and `j`), each condition
    /// checked to `tolerance` relative to the magnitude of the compared values (at
    /// least 1).
    ///
    /// # Errors
    /// `OutOfRange` unless `1 ≤ j ≤ n - 1`.
    pub fn continuity(&self, joint: usize, tolerance: ScalarOf<C>) -> Result<JointContinuity<ScalarOf<C>>> {
        let n = self.segments.len();
        if joint == 0 || joint >= n {
            return Err(Error::OutOfRange {
                name: "joint",
                index: joint,
                len: n.saturating_sub(1),
            });
        }
        let one = ScalarOf::<C>::ONE;
        let zero = ScalarOf::<C>::ZERO;
        let (l, r) = (&self.segments[joint - 1], &self.segments[joint]);
        let (hl, hr) = (
            self.knots[joint] - self.knots[joint - 1],
            self.knots[joint + 1] - self.knots[joint],
        );
        let c0 = close(l.eval(one), r.eval(zero), tolerance);
        let (dl, dr) = (l.derivative(one, 1), r.derivative(zero, 1));
        let c1 = c0 && close(dl / hl, dr / hr, tolerance);
        let c2 = c1
            && close(
                l.derivative(one, 2) / (hl * hl),
                r.derivative(zero, 2) / (hr * hr),
                tolerance,
            );
        let (tl, tr) = (l.unit_tangent(one), r.unit_tangent(zero));
        let g1 = c0 && matches!((tl, tr), (Some(a), Some(b)) if close(a, b, tolerance));
        let ratio = (g1 && dr.length() > zero).then(|| dl.length() / dr.length());
        let curvature_vector = |seg: &C, u, h: ScalarOf<C>| {
            let d1 = seg.derivative(u, 1) / h;
            let d2 = seg.derivative(u, 2) / (h * h);
            let s2 = d1.length_squared();
            if s2 > zero {
                Some((d2 - d1 * (d1.dot(d2) / s2)) / s2)
            } else {
                None
            }
        };
        let g2 = g1
            && matches!((curvature_vector(l, one, hl), curvature_vector(r, zero, hr)), (Some(a), Some(b)) if close(a, b, tolerance));
        Ok(JointContinuity {
            joint,
            c0,
            g1,
            c1,
            g2,
            c2,
            ratio,
        })
    }

    /// The continuity of every joint in order.
    pub fn continuity_report(&self, tolerance: ScalarOf<C>) -> Vec<JointContinuity<ScalarOf<C>>> {
        (1..self.segments.len())
            .filter_map(|j| self.continuity(j, tolerance).ok())
            .collect()
    }
}

impl<C: crate::curve::BoundingBox> crate::curve::BoundingBox for Spline<C> {
    /// The union of the segments' exact boxes.
    fn bounding_box(&self) -> crate::measure::Aabb<C::Point> {
        self.segments()
            .iter()
            .map(|s| s.bounding_box())
            .reduce(|a, b| a.union(b))
            .expect("a spline has a segment")
    }
}
