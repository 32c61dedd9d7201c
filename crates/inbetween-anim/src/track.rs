//! Keyframe tracks: keys `(time, value)`, each segment interpolated by the mode of its
//! left key, with extrapolation before the first and after the last key.

#[allow(unused_imports)]
use inbetween::vector::Float;
use inbetween::vector::{Scalar, Vector};

use crate::easing::{Easing, bezier1, solve_monotone_cubic};
use crate::error::{Error, Result};

/// How the segment after a key is interpolated (the left key's mode governs, so modes
/// mix within a track).
#[derive(Clone, Debug, PartialEq)]
pub enum Interpolation {
    /// Hold the key's value until the next key (a step; glTF `STEP`).
    Constant,
    /// Straight to the next key (glTF `LINEAR`).
    Linear,
    /// A cubic Bezier in the (time, value) plane through the key's right handle and the
    /// next key's left handle, as in Blender's F-curves: the time `x(u)` is solved for
    /// `u` at each sample (see [`Track::sample`]).
    Bezier,
    /// Cubic Hermite with the key's out tangent and the next key's in tangent, in value
    /// per second (glTF `CUBICSPLINE`: the tangents are scaled by the key interval).
    Hermite,
    /// Catmull-Rom through the neighbouring keys: tangents are the finite differences
    /// `(v₊ - v₋)/(t₊ - t₋)` over the neighbours (one-sided at the ends), scaled by
    /// `1 - tension` (0: Catmull-Rom, 1: zero tangents), then Hermite.
    CatmullRom {
        /// The cardinal tension.
        tension: f64,
    },
    /// `lerp(v₀, v₁, e(s))` for an easing `e` of the normalised segment time `s`.
    Eased(Easing),
}

/// A key: a time, a value, the mode of the segment that follows, and the tangent or
/// handle data that mode uses.
///
/// ```
/// use inbetween_anim::{Key, Interpolation};
/// let k = Key::new(0.5, 3.0f64).with_interpolation(Interpolation::Linear);
/// assert_eq!(k.time, 0.5);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Key<T: Vector> {
    /// When.
    pub time: T::Scalar,
    /// The value at that time.
    pub value: T,
    /// The mode of the segment to the next key.
    pub interpolation: Interpolation,
    /// The incoming tangent (value per second), for the Hermite segment before this key.
    pub in_tangent: T,
    /// The outgoing tangent (value per second), for the Hermite segment after this key.
    pub out_tangent: T,
    /// The left Bezier handle, relative to the key: `(Δtime ≤ 0, Δvalue)`.
    pub left_handle: (T::Scalar, T),
    /// The right Bezier handle, relative to the key: `(Δtime ≥ 0, Δvalue)`.
    pub right_handle: (T::Scalar, T),
    /// How the handles are set: given ([`HandleType::Free`], [`HandleType::Aligned`])
    /// or computed from the neighbours when the track is built.
    pub handle_type: HandleType,
}

/// How a key's Bezier handles are set, after Blender's handle types.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum HandleType {
    /// As given, independently.
    #[default]
    Free,
    /// As given for the right handle; the left handle keeps its length in time but is
    /// turned to lie on the line through the right one (a smooth key).
    Aligned,
    /// Each handle points at the neighbouring key, a third of the way there (a corner).
    Vector,
    /// Blender's automatic handles: the slope is the mean of the secants to the
    /// neighbours, `(s₋ + s₊)/2`, and each handle reaches `2/5.1228 ≈ 0.39` of its
    /// interval in time (the shorter interval at least a fifth of the longer); at the
    /// ends a missing neighbour is mirrored.
    Auto,
    /// Automatic, clamped so the curve never overshoots between keys: flat at extremes
    /// and plateaus (and, with constant extrapolation, at the first and last key), and
    /// no handle beyond a neighbour's value, per component.
    AutoClamped,
}

impl<T: Vector> Key<T> {
    /// A key with linear interpolation, zero tangents and zero-length handles.
    pub fn new(time: T::Scalar, value: T) -> Self {
        Key {
            time,
            value,
            interpolation: Interpolation::Linear,
            in_tangent: T::ZERO,
            out_tangent: T::ZERO,
            left_handle: (T::Scalar::ZERO, T::ZERO),
            right_handle: (T::Scalar::ZERO, T::ZERO),
            handle_type: HandleType::Free,
        }
    }

    /// The same key with computed (or aligned) handles.
    pub fn with_handle_type(mut self, handle_type: HandleType) -> Self {
        self.handle_type = handle_type;
        self
    }

    /// The same key with another interpolation mode.
    pub fn with_interpolation(mut self, interpolation: Interpolation) -> Self {
        self.interpolation = interpolation;
        self
    }

    /// The same key with Hermite tangents (value per second).
    pub fn with_tangents(mut self, in_tangent: T, out_tangent: T) -> Self {
        self.in_tangent = in_tangent;
        self.out_tangent = out_tangent;
        self
    }

    /// The same key with Bezier handles relative to it (`left.0 ≤ 0 ≤ right.0`).
    pub fn with_handles(mut self, left: (T::Scalar, T), right: (T::Scalar, T)) -> Self {
        self.left_handle = left;
        self.right_handle = right;
        self
    }
}

/// What a track does outside its keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Extrapolation {
    /// Hold the end key's value.
    #[default]
    Constant,
    /// Continue along the end segment's slope.
    Linear,
    /// Repeat the keyed span.
    Cycle,
    /// Repeat it, each repetition offset by the change over one span (a walk cycle that
    /// travels).
    CycleWithOffset,
    /// Repeat it forwards, then backwards.
    PingPong,
}

/// A keyframe track over values of type `T`.
///
/// Sampling at a key's time returns the key's value exactly. Two keys at the same time
/// make a jump: before that time the first governs, at and after it the second (the
/// track is continuous from the right).
///
/// ```
/// use inbetween_anim::{Interpolation, Key, Track};
/// let track = Track::new(vec![
///     Key::new(0.0, 0.0f64),
///     Key::new(1.0, 10.0).with_interpolation(Interpolation::Constant),
///     Key::new(2.0, 4.0),
/// ])
/// .unwrap();
/// assert_eq!(track.sample(0.5), 5.0);
/// assert_eq!(track.sample(1.5), 10.0);
/// assert_eq!(track.sample(2.0), 4.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Track<T: Vector> {
    keys: Vec<Key<T>>,
    /// Per segment: the (limited) Bezier handles in absolute time and value, or the
    /// Hermite tangents scaled to the segment, so sampling does no set-up.
    segments: Vec<Segment<T>>,
    before: Extrapolation,
    after: Extrapolation,
}

/// A segment prepared for sampling.
#[derive(Clone, Debug, PartialEq)]
enum Segment<T: Vector> {
    Constant,
    Linear,
    /// The four time coefficients and four values of the Bezier.
    Bezier {
        x: [f64; 4],
        y: [T; 4],
    },
    /// Hermite with the tangents times the segment's length.
    Hermite {
        m0: T,
        m1: T,
    },
    Eased(Easing),
}

impl<T: Vector> Track<T> {
    /// A track from keys in time order, extrapolating with [`Extrapolation::Constant`].
    ///
    /// Bezier handles of each segment are limited so that its time `x(u)` is monotone:
    /// with handle reaches `a`, `b` in time over a segment of length `h`, `x'(u)` has
    /// Bernstein coefficients `a, h - a - b, b`, non-negative on `[0, 1]` exactly when
    /// `h - a - b ≥ 0` or `(h - a - b)² ≤ ab`; when neither holds both handles are scaled
    /// by `h / (a + b - √(ab))` (the pair, keeping their directions), which makes the
    /// middle coefficient `-√(ab)` (monotone, touching zero slope at one point at most).
    ///
    /// # Errors
    /// `EmptyTrack`; `NonFiniteTime`, `NonFiniteValue` (value, tangents or handles);
    /// `UnsortedKeys`; `TripleKey` for three keys at one time; `HandleBackwards` for a
    /// left handle after its key or a right handle before it.
    pub fn new(keys: Vec<Key<T>>) -> Result<Self> {
        if keys.is_empty() {
            return Err(Error::EmptyTrack);
        }
        for (i, k) in keys.iter().enumerate() {
            if !k.time.is_finite() {
                return Err(Error::NonFiniteTime {
                    index: i,
                    time: k.time.to_f64(),
                });
            }
            for (what, v) in [
                ("value", k.value),
                ("in tangent", k.in_tangent),
                ("out tangent", k.out_tangent),
                ("left handle", k.left_handle.1),
                ("right handle", k.right_handle.1),
            ] {
                if !v.is_finite() {
                    return Err(Error::NonFiniteValue { index: i, what });
                }
            }
            for (what, dt) in [
                ("left handle", k.left_handle.0),
                ("right handle", k.right_handle.0),
            ] {
                if !dt.is_finite() {
                    return Err(Error::NonFiniteValue { index: i, what });
                }
            }
            if k.left_handle.0 > T::Scalar::ZERO {
                return Err(Error::HandleBackwards {
                    index: i,
                    side: "left",
                });
            }
            if k.right_handle.0 < T::Scalar::ZERO {
                return Err(Error::HandleBackwards {
                    index: i,
                    side: "right",
                });
            }
            if i > 0 {
                let prev = keys[i - 1].time;
                if k.time < prev {
                    return Err(Error::UnsortedKeys {
                        index: i,
                        time: k.time.to_f64(),
                        previous: prev.to_f64(),
                    });
                }
                if i > 1 && k.time == prev && keys[i - 2].time == prev {
                    return Err(Error::TripleKey {
                        index: i,
                        time: k.time.to_f64(),
                    });
                }
            }
        }
        let mut track = Track {
            keys,
            segments: Vec::new(),
            before: Extrapolation::Constant,
            after: Extrapolation::Constant,
        };
        track.recompute();
        Ok(track)
    }

    /// The same track with extrapolation modes before the first and after the last key
    /// (automatic clamped handles at the ends depend on it).
    pub fn with_extrapolation(mut self, before: Extrapolation, after: Extrapolation) -> Self {
        self.before = before;
        self.after = after;
        self.recompute();
        self
    }

    /// Recomputes automatic and aligned handles and the prepared segments.
    fn recompute(&mut self) {
        compute_handles(&mut self.keys, self.before, self.after);
        self.segments = (0..self.keys.len().saturating_sub(1))
            .map(|i| prepare(&self.keys, i))
            .collect();
    }

    /// The keys.
    pub fn keys(&self) -> &[Key<T>] {
        &self.keys
    }

    /// The time span `(first key, last key)`.
    pub fn span(&self) -> (T::Scalar, T::Scalar) {
        (self.keys[0].time, self.keys[self.keys.len() - 1].time)
    }

    /// The value at time `t`, in `O(log n)` (binary search for the segment).
    pub fn sample(&self, t: T::Scalar) -> T {
        let (t, offset) = self.wrap(t);
        let i = self.keys.partition_point(|k| k.time <= t);
        self.at_segment(i, t) + offset
    }

    /// A cursor for sampling in order: each sample starts its search from the last
    /// segment, so playback costs amortised `O(1)` per sample.
    pub fn cursor(&self) -> TrackCursor<'_, T> {
        TrackCursor {
            track: self,
            index: 0,
        }
    }

    /// Values at `rate` samples per second from the first key's time to the last's (both
    /// included when the span is a whole number of frames).
    pub fn bake(&self, rate: f64) -> Vec<(T::Scalar, T)> {
        let (a, b) = self.span();
        if !(rate > 0.0) || !rate.is_finite() {
            return vec![(a, self.sample(a))];
        }
        let frames = ((b - a).to_f64() * rate + 1e-9).floor().max(0.0) as usize;
        let mut cursor = self.cursor();
        (0..=frames)
            .map(|f| {
                let t = a + T::Scalar::from_f64(f as f64 / rate);
                (t, cursor.sample(t))
            })
            .collect()
    }

    /// The value for `t` inside the span, given `i`, the number of keys at or before `t`.
    #[inline]
    fn at_segment(&self, i: usize, t: T::Scalar) -> T {
        let n = self.keys.len();
        if i == 0 {
            return self.keys[0].value;
        }
        if i >= n {
            return self.keys[n - 1].value;
        }
        let (k0, k1) = (&self.keys[i - 1], &self.keys[i]);
        if t == k0.time {
            return k0.value;
        }
        let h = k1.time - k0.time;
        let s = (t - k0.time) / h;
        match &self.segments[i - 1] {
            Segment::Constant => k0.value,
            Segment::Linear => k0.value + (k1.value - k0.value) * s,
            Segment::Hermite { m0, m1 } => hermite(k0.value, *m0, k1.value, *m1, s),
            Segment::Bezier { x, y } => {
                let u = solve_monotone_cubic(x[0], x[1], x[2], x[3], t.to_f64(), 1e-12);
                let u = T::Scalar::from_f64(u);
                let v = T::Scalar::ONE - u;
                let three = T::Scalar::from_f64(3.0);
                y[0] * (v * v * v) + (y[1] * v + y[2] * u) * (three * u * v) + y[3] * (u * u * u)
            }
            Segment::Eased(e) => {
                let p = T::Scalar::from_f64(e.eval(s.to_f64()));
                k0.value + (k1.value - k0.value) * p
            }
        }
    }

    /// Maps `t` into the span by the extrapolation modes, with the value offset that
    /// cycling with offset adds; outside the span with `Constant` or `Linear`, `t` is
    /// returned as is and the end handling happens in [`Track::sample`].
    fn wrap(&self, t: T::Scalar) -> (T::Scalar, T) {
        let (a, b) = self.span();
        let len = b - a;
        let mode = if t < a {
            self.before
        } else if t > b {
            self.after
        } else {
            return (t, T::ZERO);
        };
        if !(len > T::Scalar::ZERO) {
            return (t, T::ZERO);
        }
        let first = self.keys[0].value;
        let last = self.keys[self.keys.len() - 1].value;
        match mode {
            Extrapolation::Constant => (t, T::ZERO),
            Extrapolation::Linear => {
                // Along the end segment's slope, measured by a difference over 1e-6 of
                // the span inside it (exact for linear and constant ends).
                let d = len * T::Scalar::from_f64(1e-6);
                let (end, inside) = if t < a { (a, a + d) } else { (b, b - d) };
                let slope = (self.sample_inside(end) - self.sample_inside(inside)) / (end - inside);
                (end, slope * (t - end))
            }
            Extrapolation::Cycle | Extrapolation::CycleWithOffset | Extrapolation::PingPong => {
                let x = (t - a) / len;
                let cycles = x.floor();
                let mut frac = x - cycles;
                if mode == Extrapolation::PingPong && (cycles.to_f64().rem_euclid(2.0)) >= 1.0 {
                    frac = T::Scalar::ONE - frac;
                }
                let offset = if mode == Extrapolation::CycleWithOffset {
                    (last - first) * cycles
                } else {
                    T::ZERO
                };
                (a + frac * len, offset)
            }
        }
    }

    fn sample_inside(&self, t: T::Scalar) -> T {
        let i = self.keys.partition_point(|k| k.time <= t);
        self.at_segment(i, t)
    }
}

/// Sets the handles of keys whose [`HandleType`] is computed (see there).
fn compute_handles<T: Vector>(keys: &mut [Key<T>], before: Extrapolation, after: Extrapolation) {
    let n = keys.len();
    let zero = T::Scalar::ZERO;
    for i in 0..n {
        let kind = keys[i].handle_type;
        if kind == HandleType::Free {
            continue;
        }
        let (t2, v2) = (keys[i].time, keys[i].value);
        // Neighbours, mirrored where missing.
        let (t1, v1) = if i > 0 {
            (keys[i - 1].time, keys[i - 1].value)
        } else if n > 1 {
            (t2 + t2 - keys[1].time, v2 + v2 - keys[1].value)
        } else {
            (t2 - T::Scalar::ONE, v2)
        };
        let (t3, v3) = if i + 1 < n {
            (keys[i + 1].time, keys[i + 1].value)
        } else if n > 1 {
            (t2 + t2 - keys[n - 2].time, v2 + v2 - keys[n - 2].value)
        } else {
            (t2 + T::Scalar::ONE, v2)
        };
        let nonzero = |d: T::Scalar| if d > zero { d } else { T::Scalar::ONE };
        let (mut len_a, mut len_b) = (nonzero(t2 - t1), nonzero(t3 - t2));
        match kind {
            HandleType::Free => {}
            HandleType::Aligned => {
                // Turn the left handle onto the right handle's line, keeping its reach
                // in time.
                let (rt, rv) = keys[i].right_handle;
                let lt = keys[i].left_handle.0;
                if rt > zero {
                    keys[i].left_handle.1 = rv * (lt / rt);
                }
            }
            HandleType::Vector => {
                let third = T::Scalar::ONE / T::Scalar::from_f64(3.0);
                keys[i].left_handle = ((t1 - t2) * third, (v1 - v2) * third);
                keys[i].right_handle = ((t3 - t2) * third, (v3 - v2) * third);
                if i == 0 {
                    keys[i].left_handle = (zero, T::ZERO);
                }
                if i + 1 == n {
                    keys[i].right_handle = (zero, T::ZERO);
                }
            }
            HandleType::Auto | HandleType::AutoClamped => {
                // tvec = secant_b + secant_a in (time, value): time part 2, value part
                // the sum of the neighbouring slopes; reach len/5.1228 of tvec.
                let slope_sum = (v3 - v2) / len_b + (v2 - v1) / len_a;
                let five = T::Scalar::from_f64(5.0);
                if len_a > five * len_b {
                    len_a = five * len_b;
                }
                if len_b > five * len_a {
                    len_b = five * len_a;
                }
                let len = T::Scalar::from_f64(2.0 * 2.5614);
                let (ka, kb) = (len_a / len, len_b / len);
                let two = T::Scalar::from_f64(2.0);
                let mut left = (-(two * ka), -(slope_sum * ka));
                let mut right = (two * kb, slope_sum * kb);
                if kind == HandleType::AutoClamped {
                    let end_flat = (i == 0 && before == Extrapolation::Constant)
                        || (i + 1 == n && after == Extrapolation::Constant);
                    let (mut lv, mut rv) = (left.1, right.1);
                    for d in 0..T::DIM {
                        let (a, b, c) = (v1.component(d), v2.component(d), v3.component(d));
                        let (d1, d2) = (a - b, c - b);
                        let (mut l, mut r) = (lv.component(d), rv.component(d));
                        let extremum = (d1 <= zero && d2 <= zero) || (d1 >= zero && d2 >= zero);
                        if end_flat || (i > 0 && i + 1 < n && extremum) {
                            l = zero;
                            r = zero;
                        } else if i > 0 && i + 1 < n {
                            // Neither handle beyond its neighbour's value; if one is cut,
                            // the other is cut in proportion so they stay aligned.
                            let (reach_l, reach_r) = (left.0.abs(), right.0.abs());
                            let mut slope = r / reach_r;
                            let limit_l = d1.abs() / reach_l;
                            let limit_r = d2.abs() / reach_r;
                            if slope.abs() > limit_l {
                                slope = slope.signum() * limit_l;
                            }
                            if slope.abs() > limit_r {
                                slope = slope.signum() * limit_r;
                            }
                            l = -slope * reach_l;
                            r = slope * reach_r;
                        }
                        lv = lv.with_component(d, l);
                        rv = rv.with_component(d, r);
                    }
                    left.1 = lv;
                    right.1 = rv;
                }
                keys[i].left_handle = left;
                keys[i].right_handle = right;
            }
        }
    }
}

/// Cubic Hermite `p0 h00 + m0 h10 + p1 h01 + m1 h11` at `s ∈ [0, 1]`.
#[inline]
fn hermite<T: Vector>(p0: T, m0: T, p1: T, m1: T, s: T::Scalar) -> T {
    let one = T::Scalar::ONE;
    let two = T::Scalar::from_f64(2.0);
    let three = T::Scalar::from_f64(3.0);
    let s2 = s * s;
    let s3 = s2 * s;
    let h00 = two * s3 - three * s2 + one;
    let h10 = s3 - two * s2 + s;
    let h01 = three * s2 - two * s3;
    let h11 = s3 - s2;
    p0 * h00 + m0 * h10 + p1 * h01 + m1 * h11
}

/// The prepared form of segment `i` (from key `i` to key `i + 1`).
fn prepare<T: Vector>(keys: &[Key<T>], i: usize) -> Segment<T> {
    let (k0, k1) = (&keys[i], &keys[i + 1]);
    let h = k1.time - k0.time;
    if !(h > T::Scalar::ZERO) {
        // A jump: the segment has no length and is never sampled inside.
        return Segment::Constant;
    }
    match &k0.interpolation {
        Interpolation::Constant => Segment::Constant,
        Interpolation::Linear => Segment::Linear,
        Interpolation::Eased(e) => Segment::Eased(e.clone()),
        Interpolation::Hermite => Segment::Hermite {
            m0: k0.out_tangent * h,
            m1: k1.in_tangent * h,
        },
        Interpolation::CatmullRom { tension } => {
            let scale = T::Scalar::from_f64(1.0 - tension);
            let slope = |j: usize| {
                let lo = j.saturating_sub(1);
                let hi = (j + 1).min(keys.len() - 1);
                let dt = keys[hi].time - keys[lo].time;
                if dt > T::Scalar::ZERO {
                    (keys[hi].value - keys[lo].value) / dt * scale
                } else {
                    T::ZERO
                }
            };
            Segment::Hermite {
                m0: slope(i) * h,
                m1: slope(i + 1) * h,
            }
        }
        Interpolation::Bezier => {
            let (mut a, mut da) = (k0.right_handle.0, k0.right_handle.1);
            let (mut b, mut db) = (-k1.left_handle.0, k1.left_handle.1);
            // Limit the pair so that x(u) is monotone.
            let middle = h - a - b;
            let root = (a * b).sqrt();
            if middle < T::Scalar::ZERO && middle * middle > a * b {
                let k = h / (a + b - root);
                a *= k;
                b *= k;
                da = da * k;
                db = db * k;
            }
            let (t0, t1) = (k0.time.to_f64(), k1.time.to_f64());
            Segment::Bezier {
                x: [t0, t0 + a.to_f64(), t1 - b.to_f64(), t1],
                y: [k0.value, k0.value + da, k1.value + db, k1.value],
            }
        }
    }
}

/// Ordered sampling of a [`Track`]: remembers the segment of the last sample.
#[derive(Clone, Debug)]
pub struct TrackCursor<'a, T: Vector> {
    track: &'a Track<T>,
    /// The number of keys at or before the last sample's time.
    index: usize,
}

impl<T: Vector> TrackCursor<'_, T> {
    /// The value at `t`, found by stepping from the last sample's segment (amortised
    /// `O(1)` when the times move steadily in either direction).
    #[inline]
    pub fn sample(&mut self, t: T::Scalar) -> T {
        let (t, offset) = self.track.wrap(t);
        let keys = &self.track.keys;
        let n = keys.len();
        let mut i = self.index;
        while i < n && keys[i].time <= t {
            i += 1;
        }
        while i > 0 && keys[i - 1].time > t {
            i -= 1;
        }
        self.index = i;
        self.track.at_segment(i, t) + offset
    }
}

/// The time-solve primitive on its own: the progress of a Bezier segment with time
/// coefficients `x` and value coefficients `y` at time `t` (used by tests and tools).
pub fn bezier_segment_at(x: [f64; 4], y: [f64; 4], t: f64) -> f64 {
    let u = solve_monotone_cubic(x[0], x[1], x[2], x[3], t, 1e-12);
    bezier1(y[0], y[1], y[2], y[3], u)
}
