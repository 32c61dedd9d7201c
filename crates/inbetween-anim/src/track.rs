//! Keyframe tracks: keys `(time, value)`, each segment interpolated by the mode of its
//! left key, with extrapolation before the first and after the last key.

#[allow(unused_imports)]
use inbetween::vector::Float;
use inbetween::vector::{Scalar, Vector};

use crate::bezier_time::TimeMap;
use crate::easing::Easing;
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
    /// Kochanek-Bartels (TCB) through the neighbouring keys: the outgoing tangent
    /// `((1-t)(1+b)(1-c)/2) Δ₋ + ((1-t)(1-b)(1+c)/2) Δ₊` and the incoming one with `c`
    /// negated, `Δ₋`, `Δ₊` the differences to the previous and next keys, each scaled by
    /// `2h/(h₋ + h₊)` for its own interval so uneven key times stay smooth; a missing
    /// neighbour at the ends is mirrored. With `t = c = b = 0` this is Catmull-Rom.
    KochanekBartels {
        /// Tension `t`: 1 gives zero tangents, -1 doubles them.
        tension: f64,
        /// Continuity `c`: non-zero breaks the tangent (a corner).
        continuity: f64,
        /// Bias `b`: positive leans towards the previous key's direction.
        bias: f64,
    },
    /// Monotone cubic (PCHIP, as SciPy's `PchipInterpolator`): per component, the slope
    /// at a key is the weighted harmonic mean of the neighbouring secants, zero where they
    /// differ in sign, so the curve never overshoots; one-sided three-point slopes at the
    /// ends.
    Monotone,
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
    /// Automatic, clamped in magnitude, for vector channels (positions, colours): the
    /// automatic slope `w` keeps its direction and is scaled by the largest `k ∈ [0, 1]`
    /// that keeps each handle point inside the ball whose diameter is the chord to that
    /// side's neighbour, `|k w r|² ≤ k w r · d` (`r` the handle's reach in time, `d` the
    /// neighbour minus the key); `k = 0` (a flat key) when the motion turns back at the
    /// key (`w · d₊ ≤ 0` or `w · d₋ ≥ 0`) and, with constant extrapolation, at the first
    /// and last key. Both handles of every segment then lie in its chord's ball, so by
    /// the convex hull property the whole segment does: the value never passes either
    /// key, in any direction. Unlike per-component clamping the rule does not depend on
    /// the axes (rotating the keys rotates the curve). For one component this is
    /// [`HandleType::AutoClamped`].
    AutoClampedMagnitude,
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
    /// The key times on their own (a dense array for the search).
    times: Vec<T::Scalar>,
    /// Per segment, prepared so sampling does no set-up (see [`Segment`]).
    segments: Vec<Segment<T>>,
    /// The keys (with their computed handles) the segments were prepared from: an edit
    /// re-prepares only the Bezier segments whose two keys changed.
    prepared: Vec<Key<T>>,
    before: Extrapolation,
    after: Extrapolation,
}

/// A segment prepared for sampling: its start, `1/h`, and the form of its value in the
/// normalised time `s = (t - t0)/h`.
#[derive(Clone, Debug, PartialEq)]
struct Segment<T: Vector> {
    t0: T::Scalar,
    inv_h: T::Scalar,
    shape: Shape<T>,
}

#[derive(Clone, Debug, PartialEq)]
enum Shape<T: Vector> {
    /// `((c3 s + c2) s + c1) s + c0`: constant, linear, Hermite and Catmull-Rom.
    Poly([T; 4]),
    /// The Bezier: the inverse of its time cubic (the time normalised to `[0, 1]`) and
    /// its value `((y3 u + y2) u + y1) u + y0` in power form.
    Bezier { time: TimeMap, y: [T; 4] },
    /// `v0 + (v1 - v0) e(s)`.
    Eased { v0: T, dv: T, easing: Box<Easing> },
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
        validate(&keys)?;
        let times = keys.iter().map(|k| k.time).collect();
        let mut track = Track {
            keys,
            times,
            segments: Vec::new(),
            prepared: Vec::new(),
            before: Extrapolation::Constant,
            after: Extrapolation::Constant,
        };
        track.recompute();
        Ok(track)
    }

    /// [`Track::new`] for a track with a name (a channel such as `"arm.rotation"`), which
    /// every error then carries.
    ///
    /// # Errors
    /// As [`Track::new`], wrapped in `InTrack` with the name.
    ///
    /// ```
    /// use inbetween_anim::{Key, Track};
    /// let e = Track::named("jaw.open", vec![Key::new(1.0, 0.0f64), Key::new(0.0, 1.0)]).unwrap_err();
    /// assert_eq!(e.to_string(), "track `jaw.open`: key 1: time 0 comes before the previous key's 1");
    /// ```
    pub fn named(name: &str, keys: Vec<Key<T>>) -> Result<Self> {
        Track::new(keys).map_err(|e| e.in_track(name))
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
        let old_segments = std::mem::take(&mut self.segments);
        let old_keys = std::mem::take(&mut self.prepared);
        let mut j = 0;
        self.segments = (0..self.keys.len().saturating_sub(1))
            .map(|i| {
                // A Bezier segment depends on its two keys alone (the slow one to
                // prepare, for its time map): reuse it when both are unchanged.
                let (k0, k1) = (&self.keys[i], &self.keys[i + 1]);
                if matches!(k0.interpolation, Interpolation::Bezier) {
                    while j + 1 < old_keys.len() && old_keys[j].time < k0.time {
                        j += 1;
                    }
                    if j + 1 < old_keys.len() && old_keys[j] == *k0 && old_keys[j + 1] == *k1 {
                        return old_segments[j].clone();
                    }
                }
                prepare(&self.keys, i)
            })
            .collect();
        self.prepared = self.keys.clone();
    }

    /// The keys.
    pub fn keys(&self) -> &[Key<T>] {
        &self.keys
    }

    /// Inserts a key at time `t` strictly between two keys without changing the curve,
    /// and returns its index.
    ///
    /// Derived data is made explicit first (it would otherwise be recomputed with the
    /// new neighbour): Catmull-Rom and monotone keys become Hermite keys with their
    /// current tangents, computed handles become free handles. Then the segment is
    /// split exactly: a Bezier by de Casteljau at the `u` where its time is `t`, a
    /// Hermite segment with the derivative at `t` as the new key's tangents, a linear or
    /// constant one trivially.
    ///
    /// # Errors
    /// `NotInside` when `t` is not strictly inside a segment, or the segment is eased
    /// (an easing is not closed under splitting).
    ///
    /// ```
    /// use inbetween_anim::{HandleType, Interpolation, Key, Track};
    /// let keys = [(0.0, 0.0), (1.0, 2.0), (3.0, 1.0)]
    ///     .map(|(t, v): (f64, f64)| Key::new(t, v).with_interpolation(Interpolation::Bezier).with_handle_type(HandleType::Auto));
    /// let mut track = Track::new(keys.to_vec()).unwrap();
    /// let before: Vec<f64> = (0..=30).map(|i| track.sample(i as f64 * 0.1)).collect();
    /// assert_eq!(track.insert_key(1.7).unwrap(), 2);
    /// let after: Vec<f64> = (0..=30).map(|i| track.sample(i as f64 * 0.1)).collect();
    /// assert!(before.iter().zip(&after).all(|(a, b)| (a - b).abs() < 1e-9));
    /// ```
    pub fn insert_key(&mut self, t: T::Scalar) -> Result<usize> {
        let i = self.times.partition_point(|&k| k <= t);
        if i == 0 || i >= self.times.len() || !(t > self.times[i - 1]) {
            return Err(Error::NotInside { time: t.to_f64() });
        }
        if matches!(self.keys[i - 1].interpolation, Interpolation::Eased(_)) {
            return Err(Error::NotInside { time: t.to_f64() });
        }
        // Make derived tangents and handles explicit.
        let n = self.keys.len();
        for j in 0..n {
            let mode = self.keys[j].interpolation.clone();
            match mode {
                Interpolation::CatmullRom { .. }
                | Interpolation::Monotone
                | Interpolation::KochanekBartels { .. } => {
                    // This key's out tangent and the next key's in tangent, from the
                    // prepared Hermite segment.
                    if j + 1 < n {
                        let (m0, m1) = self.segment_tangents(j);
                        self.keys[j].out_tangent = m0;
                        self.keys[j + 1].in_tangent = m1;
                    }
                    self.keys[j].interpolation = Interpolation::Hermite;
                }
                _ => {}
            }
            self.keys[j].handle_type = HandleType::Free;
        }
        let (k0, k1) = (&self.keys[i - 1], &self.keys[i]);
        let value = self.sample(t);
        let mut key = Key::new(t, value).with_interpolation(k0.interpolation.clone());
        match k0.interpolation {
            Interpolation::Hermite => {
                let d = self.derivative_at(t);
                key = key.with_tangents(d, d);
            }
            Interpolation::Bezier => {
                let (a, da, b, db) = limited_handles(k0, k1);
                let (t0, t1) = (k0.time, k1.time);
                let p = [
                    (t0, k0.value),
                    (t0 + a, k0.value + da),
                    (t1 - b, k1.value + db),
                    (t1, k1.value),
                ];
                let Segment {
                    shape: Shape::Bezier { time, .. },
                    ..
                } = &self.segments[i - 1]
                else {
                    unreachable!("a Bezier key has a Bezier segment")
                };
                let h = t1 - t0;
                let u = T::Scalar::from_f64(time.solve(((t - t0) / h).to_f64()));
                let lerp =
                    |p: (T::Scalar, T), q: (T::Scalar, T)| (p.0 + (q.0 - p.0) * u, p.1 + (q.1 - p.1) * u);
                let (p01, p12, p23) = (lerp(p[0], p[1]), lerp(p[1], p[2]), lerp(p[2], p[3]));
                let (p012, p123) = (lerp(p01, p12), lerp(p12, p23));
                let mid = lerp(p012, p123);
                key = Key::new(mid.0, mid.1)
                    .with_interpolation(Interpolation::Bezier)
                    .with_handles((p012.0 - mid.0, p012.1 - mid.1), (p123.0 - mid.0, p123.1 - mid.1));
                // The split is exact only for the limited handles, which it keeps.
                self.keys[i - 1].right_handle = (p01.0 - t0, p01.1 - self.keys[i - 1].value);
                self.keys[i].left_handle = (p23.0 - t1, p23.1 - self.keys[i].value);
                key.time = t;
            }
            _ => {}
        }
        self.keys.insert(i, key);
        self.times.insert(i, t);
        self.recompute();
        Ok(i)
    }

    /// Removes key `index` (the curve changes there; automatic handles are recomputed).
    ///
    /// # Errors
    /// `NotInside` for an index out of range or the last remaining key.
    pub fn remove_key(&mut self, index: usize) -> Result<Key<T>> {
        if index >= self.keys.len() || self.keys.len() == 1 {
            return Err(Error::NotInside { time: f64::NAN });
        }
        self.times.remove(index);
        let key = self.keys.remove(index);
        self.recompute();
        Ok(key)
    }

    /// Moves key `index` to a new time and value, keeping the keys in order.
    ///
    /// # Errors
    /// As [`Track::new`] for the moved key (out of order, non-finite); the track is
    /// unchanged then.
    pub fn move_key(&mut self, index: usize, time: T::Scalar, value: T) -> Result<()> {
        let mut keys = self.keys.clone();
        let Some(k) = keys.get_mut(index) else {
            return Err(Error::NotInside { time: time.to_f64() });
        };
        k.time = time;
        k.value = value;
        validate(&keys)?;
        self.times = keys.iter().map(|k| k.time).collect();
        self.keys = keys;
        self.recompute();
        Ok(())
    }

    /// The Hermite tangents (value per second) at the ends of segment `j`, as prepared.
    fn segment_tangents(&self, j: usize) -> (T, T) {
        let seg = &self.segments[j];
        match &seg.shape {
            Shape::Poly(c) => {
                // Q'(s) = c1 + 2c2 s + 3c3 s², per unit s; per second times 1/h.
                let two = T::Scalar::from_f64(2.0);
                let three = T::Scalar::from_f64(3.0);
                (c[1] * seg.inv_h, (c[1] + c[2] * two + c[3] * three) * seg.inv_h)
            }
            _ => (T::ZERO, T::ZERO),
        }
    }

    /// The derivative (value per second) at `t` inside a polynomial segment.
    fn derivative_at(&self, t: T::Scalar) -> T {
        let i = self
            .times
            .partition_point(|&k| k <= t)
            .clamp(1, self.times.len() - 1);
        let seg = &self.segments[i - 1];
        match &seg.shape {
            Shape::Poly(c) => {
                let s = (t - seg.t0) * seg.inv_h;
                let two = T::Scalar::from_f64(2.0);
                let three = T::Scalar::from_f64(3.0);
                (c[1] + (c[2] * two + c[3] * (three * s)) * s) * seg.inv_h
            }
            _ => T::ZERO,
        }
    }

    /// The time span `(first key, last key)`.
    pub fn span(&self) -> (T::Scalar, T::Scalar) {
        (self.times[0], self.times[self.times.len() - 1])
    }

    /// The value at time `t`, in `O(log n)` (binary search for the segment). A NaN time
    /// gives the first key's value.
    pub fn sample(&self, t: T::Scalar) -> T {
        let (t, offset) = self.wrap(t);
        let i = self.times.partition_point(|&k| k <= t);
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
        let n = self.times.len();
        if i == 0 {
            return self.keys[0].value;
        }
        if i >= n {
            return self.keys[n - 1].value;
        }
        let seg = &self.segments[i - 1];
        let s = (t - seg.t0) * seg.inv_h;
        match &seg.shape {
            Shape::Poly(c) => {
                if t == seg.t0 {
                    return c[0];
                }
                ((c[3] * s + c[2]) * s + c[1]) * s + c[0]
            }
            Shape::Bezier { time, y } => {
                if t == seg.t0 {
                    return y[0];
                }
                let u = T::Scalar::from_f64(time.solve(s.to_f64()));
                // Estrin's scheme, as in the time solve.
                (y[0] + y[1] * u) + (y[2] + y[3] * u) * (u * u)
            }
            Shape::Eased { v0, dv, easing } => {
                if t == seg.t0 {
                    return *v0;
                }
                *v0 + *dv * T::Scalar::from_f64(easing.eval(s.to_f64()))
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
                if !x.is_finite() {
                    // So many cycles away that the count overflows: hold the end.
                    return (t, T::ZERO);
                }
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
        let i = self.times.partition_point(|&k| k <= t);
        self.at_segment(i, t)
    }
}

/// The checks of [`Track::new`] (see there for the errors).
fn validate<T: Vector>(keys: &[Key<T>]) -> Result<()> {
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
    Ok(())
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
            HandleType::Auto | HandleType::AutoClamped | HandleType::AutoClampedMagnitude => {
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
                if kind == HandleType::AutoClampedMagnitude {
                    let end_flat = (i == 0 && before == Extrapolation::Constant)
                        || (i + 1 == n && after == Extrapolation::Constant);
                    let w = right.1 / right.0;
                    let ww = w.dot(w);
                    let mut k = if end_flat { zero } else { T::Scalar::ONE };
                    if ww > zero {
                        // Each real neighbour: k r |w|² ≤ w · d (right), −w · d (left).
                        if i + 1 < n {
                            k = k.min(((v3 - v2).dot(w) / (right.0 * ww)).max(zero));
                        }
                        if i > 0 {
                            k = k.min((-(v1 - v2).dot(w) / (-left.0 * ww)).max(zero));
                        }
                    }
                    left.1 = left.1 * k;
                    right.1 = right.1 * k;
                }
                keys[i].left_handle = left;
                keys[i].right_handle = right;
            }
        }
    }
}

/// The prepared form of segment `i` (from key `i` to key `i + 1`).
fn prepare<T: Vector>(keys: &[Key<T>], i: usize) -> Segment<T> {
    let (k0, k1) = (&keys[i], &keys[i + 1]);
    let h = k1.time - k0.time;
    let (v0, v1) = (k0.value, k1.value);
    let constant = |v: T| Shape::Poly([v, T::ZERO, T::ZERO, T::ZERO]);
    if !(h > T::Scalar::ZERO) {
        // A jump: the segment has no length and is never sampled inside.
        return Segment {
            t0: k0.time,
            inv_h: T::Scalar::ZERO,
            shape: constant(v0),
        };
    }
    // Hermite in power form: c0 = p0, c1 = m0, c2 = 3(p1 - p0) - 2m0 - m1,
    // c3 = 2(p0 - p1) + m0 + m1.
    let hermite = |m0: T, m1: T| {
        let d = v1 - v0;
        let two = T::Scalar::from_f64(2.0);
        let three = T::Scalar::from_f64(3.0);
        Shape::Poly([v0, m0, d * three - m0 * two - m1, m0 + m1 - d * two])
    };
    let shape = match &k0.interpolation {
        Interpolation::Constant => constant(v0),
        Interpolation::Linear => Shape::Poly([v0, v1 - v0, T::ZERO, T::ZERO]),
        Interpolation::Eased(e) => Shape::Eased {
            v0,
            dv: v1 - v0,
            easing: Box::new(e.clone()),
        },
        Interpolation::Hermite => hermite(k0.out_tangent * h, k1.in_tangent * h),
        Interpolation::Monotone => hermite(monotone_slope(keys, i) * h, monotone_slope(keys, i + 1) * h),
        Interpolation::KochanekBartels {
            tension,
            continuity,
            bias,
        } => {
            let (out0, _) = tcb_tangents(keys, i, *tension, *continuity, *bias);
            // The next key's incoming tangent uses its own mode's parameters when it is a
            // TCB key, else this segment's.
            let (t1, c1, b1) = match keys[i + 1].interpolation {
                Interpolation::KochanekBartels {
                    tension,
                    continuity,
                    bias,
                } => (tension, continuity, bias),
                _ => (*tension, *continuity, *bias),
            };
            let (_, in1) = tcb_tangents(keys, i + 1, t1, c1, b1);
            hermite(out0, in1)
        }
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
            hermite(slope(i) * h, slope(i + 1) * h)
        }
        Interpolation::Bezier => {
            let (a, da, b, db) = limited_handles(k0, k1);
            let hf = h.to_f64();
            let time = TimeMap::new(a.to_f64() / hf, 1.0 - b.to_f64() / hf, 1e-12 / hf);
            // Power form of the value from its Bernstein coefficients p0..p3.
            let (p0, p1, p2, p3) = (v0, v0 + da, v1 + db, v1);
            let three = T::Scalar::from_f64(3.0);
            let y = [
                p0,
                (p1 - p0) * three,
                (p0 - p1 * T::Scalar::from_f64(2.0) + p2) * three,
                p3 - p0 + (p1 - p2) * three,
            ];
            Shape::Bezier { time, y }
        }
    };
    Segment {
        t0: k0.time,
        inv_h: T::Scalar::ONE / h,
        shape,
    }
}

/// The Bezier handles of the segment from `k0` to `k1` as `(a, Δv₀, b, Δv₁)` (reaches in
/// time `a`, `b` ≥ 0), the pair limited so that the segment's time is monotone (see
/// [`Track::new`]).
fn limited_handles<T: Vector>(k0: &Key<T>, k1: &Key<T>) -> (T::Scalar, T, T::Scalar, T) {
    let h = k1.time - k0.time;
    let (mut a, mut da) = (k0.right_handle.0, k0.right_handle.1);
    let (mut b, mut db) = (-k1.left_handle.0, k1.left_handle.1);
    let middle = h - a - b;
    if middle < T::Scalar::ZERO && middle * middle > a * b {
        let k = h / (a + b - (a * b).sqrt());
        a *= k;
        b *= k;
        da = da * k;
        db = db * k;
    }
    (a, da, b, db)
}

/// Kochanek-Bartels `(outgoing, incoming)` tangents at key `j`, per unit of the
/// segment after (outgoing) and before (incoming) it.
fn tcb_tangents<T: Vector>(keys: &[Key<T>], j: usize, t: f64, c: f64, b: f64) -> (T, T) {
    let n = keys.len();
    let zero = T::Scalar::ZERO;
    let (v, time) = (keys[j].value, keys[j].time);
    let (d_prev, h_prev) = if j > 0 {
        (v - keys[j - 1].value, time - keys[j - 1].time)
    } else if n > 1 {
        (keys[1].value - v, keys[1].time - time)
    } else {
        (T::ZERO, zero)
    };
    let (d_next, h_next) = if j + 1 < n {
        (keys[j + 1].value - v, keys[j + 1].time - time)
    } else if n > 1 {
        (v - keys[n - 2].value, time - keys[n - 2].time)
    } else {
        (T::ZERO, zero)
    };
    let f = |x: f64| T::Scalar::from_f64(x);
    let out = d_prev * f((1.0 - t) * (1.0 + b) * (1.0 - c) / 2.0)
        + d_next * f((1.0 - t) * (1.0 - b) * (1.0 + c) / 2.0);
    let inc = d_prev * f((1.0 - t) * (1.0 + b) * (1.0 + c) / 2.0)
        + d_next * f((1.0 - t) * (1.0 - b) * (1.0 - c) / 2.0);
    let total = h_prev + h_next;
    if !(total > zero) {
        return (T::ZERO, T::ZERO);
    }
    let two = f(2.0);
    (out * (two * h_next / total), inc * (two * h_prev / total))
}

/// The PCHIP slope at key `j`, per component (SciPy's formulas, including its end rule:
/// the three-point slope, zeroed when its sign differs from the first secant's and
/// limited to three times that secant when the secants change sign).
fn monotone_slope<T: Vector>(keys: &[Key<T>], j: usize) -> T {
    let n = keys.len();
    let zero = T::Scalar::ZERO;
    let secant = |k: usize| {
        let h = keys[k + 1].time - keys[k].time;
        if h > zero {
            (keys[k + 1].value - keys[k].value) / h
        } else {
            T::ZERO
        }
    };
    let width = |k: usize| keys[k + 1].time - keys[k].time;
    if n < 2 {
        return T::ZERO;
    }
    if n == 2 {
        return secant(0);
    }
    let mut out = T::ZERO;
    let two = T::Scalar::from_f64(2.0);
    let three = T::Scalar::from_f64(3.0);
    let end = |h0: T::Scalar, h1: T::Scalar, d0: T::Scalar, d1: T::Scalar| {
        let m = ((two * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if m.signum() != d0.signum() || d0 == zero {
            zero
        } else if d0.signum() != d1.signum() && m.abs() > three * d0.abs() {
            three * d0
        } else {
            m
        }
    };
    for d in 0..T::DIM {
        let m = if j == 0 {
            end(width(0), width(1), secant(0).component(d), secant(1).component(d))
        } else if j == n - 1 {
            end(
                width(n - 2),
                width(n - 3),
                secant(n - 2).component(d),
                secant(n - 3).component(d),
            )
        } else {
            let (d0, d1) = (secant(j - 1).component(d), secant(j).component(d));
            let (h0, h1) = (width(j - 1), width(j));
            if d0 * d1 <= zero {
                zero
            } else {
                let (w1, w2) = (two * h1 + h0, h1 + two * h0);
                (w1 + w2) / (w1 / d0 + w2 / d1)
            }
        };
        out = out.with_component(d, m);
    }
    out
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
        if t.is_nan() {
            // As random access answers it: the first key's value.
            return self.track.sample(t);
        }
        let times = &self.track.times;
        let n = times.len();
        let mut i = self.index;
        while i < n && times[i] <= t {
            i += 1;
        }
        while i > 0 && times[i - 1] > t {
            i -= 1;
        }
        self.index = i;
        self.track.at_segment(i, t) + offset
    }
}
