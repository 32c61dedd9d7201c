//! Fast blendshape evaluation: structure-of-arrays `f32`, shapes blocked eight per
//! pass, vertex ranges in parallel (rayon), in four storage layouts.
//!
//! A frame is `out = n + Σₖ cₖ Δₖ` over the stored deltas with non-zero coefficient
//! (the active-shape list). Positions are stored as one array `[x₀…xₙ₋₁ y₀…yₙ₋₁ z₀…zₙ₋₁]`,
//! so the sum is one long `f32` axpy per shape; each parallel task owns a slice of that
//! array (2,048 floats) short enough to stay in the L1 cache while eight shapes at a time
//! stream past it. The deltas are stored *chunk-major*: the 2,048 values of every shape
//! for the first slice, then every shape's values for the second, so a task reads one
//! contiguous stream, the access pattern hardware prefetchers follow best (one stream
//! per shape reached 0.71–0.83 of the triad's bandwidth on one thread, one stream per
//! task 1.0). On x86-64 processors with AVX2, FMA and F16C the kernels are written with
//! intrinsics (eight lanes, half deltas converted by `vcvtph2ps`, `i16` deltas widened in
//! registers); elsewhere portable loops that the compiler vectorises. The layouts trade
//! bytes read per frame for precision:
//!
//! | layout | bytes per delta component | error |
//! |---|---|---|
//! | [`Layout::Dense`] | 4 | none |
//! | [`Layout::Half`] | 2 | IEEE half: relative 2⁻¹¹ of each component |
//! | [`Layout::Quantized`] | 2 | `i16` with a per-shape scale: `max |Δ| / 32767` |
//! | [`Layout::Sparse`] | 4 per stored vertex and axis, plus 6 per run | none |
//!
//! The sparse layout keeps, per slice of vertices and shape, runs of consecutive moved
//! vertices (gaps of up to 16 unmoved vertices are stored as zeros: fewer, longer runs
//! read faster than they cost in bytes), each run added on the three axes at once, its
//! tail under a mask.
//!
//! [`Evaluator::error_bound`] reports the worst position error of a layout for given
//! coefficients (exact for dense and sparse).

use glam::Vec3;
use half::f16;
use rayon::prelude::*;

use crate::blendshape::Blendshapes;

/// How the deltas are stored (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// `f32` for every vertex of every shape.
    Dense,
    /// IEEE half precision for every vertex of every shape.
    Half,
    /// `i16` with a per-shape, per-axis scale.
    Quantized,
    /// Only the vertices a shape moves: sorted indices and `f32` deltas.
    Sparse,
}

/// The floats each parallel task owns: 8 KB, with eight shapes' values streaming past.
const CHUNK: usize = 2048;

enum Store {
    Dense(Chunked<f32>),
    /// IEEE half bits.
    Half(Chunked<u16>),
    /// `i16` values and per shape the scale of each axis.
    Quantized(Chunked<i16>, Vec<[f32; 3]>),
    Sparse(Runs),
}

/// Every shape's `3n` values stored chunk by chunk: the [`CHUNK`] values of chunk 0 for
/// every shape, then chunk 1 for every shape, and so on, so the task that owns a chunk
/// reads one contiguous stream (what hardware prefetchers follow best) rather than one
/// stream per shape.
struct Chunked<T> {
    data: Vec<T>,
    shapes: usize,
    total: usize,
}

impl<T: Copy> Chunked<T> {
    /// From each shape's `total` values.
    fn new(rows: &[Vec<f32>], total: usize, conv: impl Fn(usize, usize, f32) -> T) -> Self {
        let shapes = rows.len();
        let mut data = Vec::with_capacity(shapes * total);
        for start in (0..total).step_by(CHUNK) {
            let end = (start + CHUNK).min(total);
            for (k, row) in rows.iter().enumerate() {
                data.extend((start..end).map(|j| conv(k, j, row[j])));
            }
        }
        Chunked { data, shapes, total }
    }

    /// Shape `k`'s values in the chunk that starts at value `start`.
    #[inline]
    fn row(&self, start: usize, k: usize) -> &[T] {
        let len = (self.total - start).min(CHUNK);
        let offset = start * self.shapes + k * len;
        &self.data[offset..offset + len]
    }
}

/// Every shape's moved vertices as runs of consecutive vertices (gaps of up to
/// [`RUN_GAP`] unmoved vertices are stored as zeros rather than starting a new run),
/// stored chunk by chunk like [`Chunked`]: for each range of [`CHUNK`] vertices, each
/// shape's runs in it and their deltas (all x, then all y, then all z), so the task
/// that owns a range reads one contiguous stream.
struct Runs {
    shapes: usize,
    /// Per (vertex range, shape): where its runs and its values start; one more entry
    /// closes the last.
    index: Vec<[u32; 2]>,
    /// `[first vertex in the range, vertices, offset into the (range, shape)'s values]`.
    runs: Vec<[u16; 3]>,
    values: Vec<f32>,
}

/// Unmoved vertices between two moved ones that are stored as zeros, joining the runs.
/// On the real head's shapes a gap of 3 stores 4 % zeros and gives runs of 33 vertices
/// on average, a gap of 16 stores 20 % zeros with runs of 106; measured on the
/// production-scale frame (946 shapes), 16 is the fastest per frame (10.0 ms on two
/// threads against 11.1 ms with 3).
const RUN_GAP: usize = 16;

impl Runs {
    fn new(deltas: &[Vec<Vec3>], n: usize) -> Self {
        let shapes = deltas.len();
        let mut index = Vec::with_capacity(n.div_ceil(CHUNK) * shapes + 1);
        let (mut runs, mut values) = (Vec::new(), Vec::new());
        for v0 in (0..n).step_by(CHUNK) {
            let v1 = (v0 + CHUNK).min(n);
            for d in deltas {
                index.push([runs.len() as u32, values.len() as u32]);
                let d = &d[v0..v1];
                let mut spans = Vec::new();
                let mut i = 0;
                while i < d.len() {
                    if d[i] == Vec3::ZERO {
                        i += 1;
                        continue;
                    }
                    // Extend while the next moved vertex is within the gap.
                    let first = i;
                    let mut last = i;
                    let mut j = i + 1;
                    while j < d.len() && j <= last + RUN_GAP + 1 {
                        if d[j] != Vec3::ZERO {
                            last = j;
                        }
                        j += 1;
                    }
                    spans.push((first, last + 1));
                    i = last + 1;
                }
                let mut offset = 0;
                for &(a, b) in &spans {
                    runs.push([a as u16, (b - a) as u16, offset as u16]);
                    offset += b - a;
                }
                for axis in 0..3 {
                    for &(a, b) in &spans {
                        values.extend(d[a..b].iter().map(|v| v[axis]));
                    }
                }
            }
        }
        index.push([runs.len() as u32, values.len() as u32]);
        Runs {
            shapes,
            index,
            runs,
            values,
        }
    }

    /// The bytes a frame reads for shape `k` (its runs, values and index entries).
    fn bytes(&self, k: usize) -> usize {
        let ranges = (self.index.len() - 1) / self.shapes.max(1);
        (0..ranges)
            .map(|r| {
                let (e0, e1) = (
                    self.index[r * self.shapes + k],
                    self.index[r * self.shapes + k + 1],
                );
                8 + 6 * (e1[0] - e0[0]) as usize + 4 * (e1[1] - e0[1]) as usize
            })
            .sum()
    }

    /// Adds `c` times shape `k`'s deltas in vertex range `range` into `x`, `y`, `z` (that
    /// range's parts of the output); `simd`: the processor has AVX2 and FMA.
    #[inline(always)]
    fn add_to(&self, range: usize, k: usize, c: f32, [x, y, z]: [&mut [f32]; 3], simd: bool) {
        let e = range * self.shapes + k;
        let ([r0, o0], [r1, o1]) = (self.index[e], self.index[e + 1]);
        let values = &self.values[o0 as usize..o1 as usize];
        let m = values.len() / 3;
        let (vx, rest) = values.split_at(m);
        let (vy, vz) = rest.split_at(m);
        let runs = &self.runs[r0 as usize..r1 as usize];
        #[cfg(target_arch = "x86_64")]
        if simd {
            // SAFETY: the caller checked that the processor has AVX2 and FMA.
            unsafe { simd::add_runs(c, runs, [vx, vy, vz], [x, y, z]) };
            return;
        }
        let _ = simd;
        for &[first, len, offset] in runs {
            let (a, len, o) = (first as usize, len as usize, offset as usize);
            for (out, src) in [(&mut *x, vx), (&mut *y, vy), (&mut *z, vz)] {
                for (q, d) in out[a..a + len].iter_mut().zip(&src[o..o + len]) {
                    *q += c * *d;
                }
            }
        }
    }
}

/// A blendshape model prepared for fast evaluation in one [`Layout`].
pub struct Evaluator {
    n: usize,
    neutral: Vec<f32>,
    store: Store,
    /// Per delta, the largest |component| (for the error bounds).
    largest: Vec<f32>,
}

/// Positions as `[x… y… z…]`.
pub fn to_soa(points: &[Vec3]) -> Vec<f32> {
    let n = points.len();
    let mut out = vec![0.0; 3 * n];
    for (i, p) in points.iter().enumerate() {
        out[i] = p.x;
        out[n + i] = p.y;
        out[2 * n + i] = p.z;
    }
    out
}

/// Positions from `[x… y… z…]`.
pub fn from_soa(soa: &[f32]) -> Vec<Vec3> {
    let n = soa.len() / 3;
    (0..n)
        .map(|i| Vec3::new(soa[i], soa[n + i], soa[2 * n + i]))
        .collect()
}

impl Evaluator {
    /// Prepares `model`'s stored deltas in `layout`.
    pub fn new(model: &Blendshapes, layout: Layout) -> Self {
        Self::from_deltas(model.neutral().positions(), model.deltas(), layout)
    }

    /// Prepares raw deltas (each one displacement per vertex of `neutral`).
    pub fn from_deltas(neutral: &[Vec3], deltas: &[Vec<Vec3>], layout: Layout) -> Self {
        let n = neutral.len();
        let soa: Vec<Vec<f32>> = deltas.iter().map(|d| to_soa(d)).collect();
        let largest = soa
            .iter()
            .map(|d| d.iter().fold(0.0f32, |a, v| a.max(v.abs())))
            .collect();
        let total = 3 * n;
        let store = match layout {
            Layout::Dense => Store::Dense(Chunked::new(&soa, total, |_, _, v| v)),
            Layout::Half => Store::Half(Chunked::new(&soa, total, |_, _, v| {
                f16::from_f32(v.clamp(-65504.0, 65504.0)).to_bits()
            })),
            Layout::Quantized => {
                let scales: Vec<[f32; 3]> = soa
                    .iter()
                    .map(|d| {
                        std::array::from_fn(|axis| {
                            let m = d[axis * n..(axis + 1) * n]
                                .iter()
                                .fold(0.0f32, |a, v| a.max(v.abs()));
                            if m > 0.0 { m / 32767.0 } else { 1.0 }
                        })
                    })
                    .collect();
                let values = Chunked::new(&soa, total, |k, j, v| {
                    (v / scales[k][j / n.max(1)]).round() as i16
                });
                Store::Quantized(values, scales)
            }
            Layout::Sparse => Store::Sparse(Runs::new(deltas, n)),
        };
        Evaluator {
            n,
            neutral: to_soa(neutral),
            store,
            largest,
        }
    }

    /// The number of vertices.
    pub fn vertices(&self) -> usize {
        self.n
    }

    /// The bytes of delta data a frame with these coefficients reads (the active shapes'
    /// storage), plus the neutral positions read and the output written.
    pub fn bytes_per_frame(&self, coefficients: &[f32]) -> usize {
        let active = coefficients
            .iter()
            .enumerate()
            .filter(|(_, c)| **c != 0.0)
            .map(|(k, _)| k);
        let deltas: usize = match &self.store {
            Store::Dense(_) => active.count() * 3 * self.n * 4,
            Store::Half(_) | Store::Quantized(..) => active.count() * 3 * self.n * 2,
            Store::Sparse(s) => active.map(|k| s.bytes(k)).sum(),
        };
        deltas + 2 * 3 * self.n * 4
    }

    /// A bound on the position error of this layout against exact `f32` deltas, for
    /// these coefficients (per component; 0 for dense and sparse).
    pub fn error_bound(&self, coefficients: &[f32]) -> f32 {
        let per = |k: usize| match &self.store {
            Store::Dense(_) | Store::Sparse(_) => 0.0,
            Store::Half(_) => self.largest[k] * 2f32.powi(-11),
            Store::Quantized(_, scales) => scales[k].iter().fold(0.0f32, |a, &s| a.max(s)) / 2.0,
        };
        coefficients
            .iter()
            .enumerate()
            .map(|(k, c)| c.abs() * per(k))
            .sum()
    }

    /// The frame for `coefficients` (one per stored delta) into `out` (`[x… y… z…]`,
    /// `3n` floats), in parallel over vertex ranges.
    pub fn evaluate_into(&self, coefficients: &[f32], out: &mut [f32]) {
        #[cfg(target_arch = "x86_64")]
        let simd = simd::available();
        #[cfg(not(target_arch = "x86_64"))]
        let simd = false;
        self.evaluate_with(coefficients, out, simd);
    }

    /// [`Self::evaluate_into`], with the kernels written for AVX2, FMA and F16C when
    /// `simd` (the caller has checked the processor) or the portable ones otherwise.
    fn evaluate_with(&self, coefficients: &[f32], out: &mut [f32], simd: bool) {
        assert_eq!(out.len(), 3 * self.n, "the output holds 3 floats per vertex");
        let active: Vec<(usize, f32)> = coefficients
            .iter()
            .copied()
            .enumerate()
            .filter(|&(_, c)| c != 0.0)
            .collect();
        if let Store::Sparse(sparse) = &self.store {
            // By vertex range, the x, y and z parts together: each shape's moved
            // vertices in the range are found once and scattered into all three.
            let n = self.n;
            let (x, rest) = out.split_at_mut(n);
            let (y, z) = rest.split_at_mut(n);
            x.par_chunks_mut(CHUNK)
                .zip(y.par_chunks_mut(CHUNK))
                .zip(z.par_chunks_mut(CHUNK))
                .enumerate()
                .for_each(|(chunk, ((x, y), z))| {
                    let v0 = chunk * CHUNK;
                    let v1 = v0 + x.len();
                    x.copy_from_slice(&self.neutral[v0..v1]);
                    y.copy_from_slice(&self.neutral[n + v0..n + v1]);
                    z.copy_from_slice(&self.neutral[2 * n + v0..2 * n + v1]);
                    for &(k, c) in &active {
                        sparse.add_to(chunk, k, c, [&mut *x, &mut *y, &mut *z], simd);
                    }
                });
            return;
        }
        // Per axis, the coefficients as the kernel reads them (for i16 deltas, times the
        // shape's scale on that axis), computed once per frame.
        let per_axis: [Vec<(usize, f32)>; 3] = std::array::from_fn(|axis| match &self.store {
            Store::Quantized(_, scales) => active.iter().map(|&(k, c)| (k, c * scales[k][axis])).collect(),
            _ => active.clone(),
        });
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(chunk, slice)| {
            let start = chunk * CHUNK;
            slice.copy_from_slice(&self.neutral[start..start + slice.len()]);
            self.accumulate(&per_axis, start, slice, simd);
        });
    }

    /// The frame as points.
    pub fn evaluate(&self, coefficients: &[f32]) -> Vec<Vec3> {
        let mut out = vec![0.0; 3 * self.n];
        self.evaluate_into(coefficients, &mut out);
        from_soa(&out)
    }

    /// Adds the active deltas to `slice`, the floats `start..` of the output, axis
    /// segment by axis segment (a chunk may straddle the end of the x or y part), with
    /// the kernels compiled for AVX2 and FMA (and F16C for half deltas) where the
    /// processor has them.
    fn accumulate(&self, per_axis: &[Vec<(usize, f32)>; 3], start: usize, slice: &mut [f32], simd: bool) {
        #[cfg(target_arch = "x86_64")]
        {
            if simd {
                // SAFETY: the caller checked that the processor has AVX2, FMA and F16C.
                unsafe { self.accumulate_avx2(per_axis, start, slice) };
                return;
            }
        }
        self.accumulate_portable(per_axis, start, slice, false);
    }

    /// [`Self::accumulate`]'s body compiled for AVX2, FMA and F16C.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn accumulate_avx2(&self, per_axis: &[Vec<(usize, f32)>; 3], start: usize, slice: &mut [f32]) {
        self.accumulate_portable(per_axis, start, slice, true);
    }

    /// The body of [`Self::accumulate`]; `simd` says whether the processor has AVX2, FMA
    /// and F16C (checked by the caller), for the kernels written with intrinsics.
    #[inline(always)]
    fn accumulate_portable(
        &self,
        per_axis: &[Vec<(usize, f32)>; 3],
        start: usize,
        slice: &mut [f32],
        simd: bool,
    ) {
        let _ = simd;
        let mut j = start;
        while j < start + slice.len() {
            let axis = j / self.n;
            let end = ((axis + 1) * self.n).min(start + slice.len());
            let span = j - start..end - start;
            let out = &mut slice[span.clone()];
            let active = &per_axis[axis];
            #[cfg(target_arch = "x86_64")]
            if simd {
                // SAFETY: the caller checked that the processor has AVX2, FMA and F16C.
                unsafe {
                    match &self.store {
                        Store::Dense(d) => simd::blocked(out, active, |k| &d.row(start, k)[span.clone()]),
                        Store::Half(h) => simd::blocked(out, active, |k| &h.row(start, k)[span.clone()]),
                        Store::Quantized(q, _) => {
                            simd::blocked(out, active, |k| &q.row(start, k)[span.clone()])
                        }
                        Store::Sparse(_) => unreachable!("sparse frames are evaluated by vertex range"),
                    }
                }
                j = end;
                continue;
            }
            match &self.store {
                Store::Dense(d) => blocked(out, active, |k| &d.row(start, k)[span.clone()], |v: f32| v),
                Store::Half(h) => {
                    let table = half_table();
                    blocked(
                        out,
                        active,
                        |k| &h.row(start, k)[span.clone()],
                        |v: u16| table[v as usize],
                    )
                }
                Store::Quantized(q, _) => {
                    blocked(out, active, |k| &q.row(start, k)[span.clone()], |v: i16| v as f32)
                }
                Store::Sparse(_) => unreachable!("sparse frames are evaluated by vertex range"),
            }
            j = end;
        }
    }
}

/// `out += Σ cₖ·conv(rowₖ)` over the active rows, eight rows per pass (then four, then
/// one), so each pass reads and writes `out` once for many rows.
#[inline(always)]
fn blocked<'a, T: Copy + 'a>(
    out: &mut [f32],
    active: &[(usize, f32)],
    row: impl Fn(usize) -> &'a [T],
    conv: impl Fn(T) -> f32 + Copy,
) {
    let n = out.len();
    let mut eights = active.chunks_exact(8);
    for block in &mut eights {
        let c: [f32; 8] = std::array::from_fn(|i| block[i].1);
        // Separate locals sliced to `n`, so the compiler sees every index in bounds and
        // vectorises the loop.
        let (d0, d1, d2, d3) = (
            &row(block[0].0)[..n],
            &row(block[1].0)[..n],
            &row(block[2].0)[..n],
            &row(block[3].0)[..n],
        );
        let (d4, d5, d6, d7) = (
            &row(block[4].0)[..n],
            &row(block[5].0)[..n],
            &row(block[6].0)[..n],
            &row(block[7].0)[..n],
        );
        for i in 0..n {
            out[i] += (c[0] * conv(d0[i]) + c[1] * conv(d1[i]))
                + (c[2] * conv(d2[i]) + c[3] * conv(d3[i]))
                + ((c[4] * conv(d4[i]) + c[5] * conv(d5[i])) + (c[6] * conv(d6[i]) + c[7] * conv(d7[i])));
        }
    }
    let mut fours = eights.remainder().chunks_exact(4);
    for block in &mut fours {
        let c: [f32; 4] = std::array::from_fn(|i| block[i].1);
        let (d0, d1, d2, d3) = (
            &row(block[0].0)[..n],
            &row(block[1].0)[..n],
            &row(block[2].0)[..n],
            &row(block[3].0)[..n],
        );
        for i in 0..n {
            out[i] += (c[0] * conv(d0[i]) + c[1] * conv(d1[i])) + (c[2] * conv(d2[i]) + c[3] * conv(d3[i]));
        }
    }
    for &(k, c) in fours.remainder() {
        let d = &row(k)[..n];
        for i in 0..n {
            out[i] += c * conv(d[i]);
        }
    }
}

/// Kernels written with x86-64 intrinsics, for processors that have them.
#[cfg(target_arch = "x86_64")]
mod simd {
    use std::arch::x86_64::*;

    /// Whether the processor has AVX2, FMA and F16C (detected once, cached by `std`).
    #[inline]
    pub(super) fn available() -> bool {
        is_x86_feature_detected!("avx2")
            && is_x86_feature_detected!("fma")
            && is_x86_feature_detected!("f16c")
    }

    /// A stored delta component that converts to `f32` eight at a time.
    pub(super) trait Lanes: Copy {
        /// Eight values from `p` as `f32`.
        ///
        /// # Safety
        /// `p` must point to eight readable values; the processor must have AVX2 and F16C.
        unsafe fn load8(p: *const Self) -> __m256;
        /// One value as `f32` (F16C required for halves).
        fn one(self) -> f32;
    }

    impl Lanes for f32 {
        #[inline(always)]
        unsafe fn load8(p: *const f32) -> __m256 {
            // SAFETY: the caller guarantees eight readable values.
            unsafe { _mm256_loadu_ps(p) }
        }
        #[inline(always)]
        fn one(self) -> f32 {
            self
        }
    }

    impl Lanes for i16 {
        #[inline(always)]
        unsafe fn load8(p: *const i16) -> __m256 {
            // SAFETY: the caller guarantees eight readable values and AVX2.
            unsafe { _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm_loadu_si128(p as *const __m128i))) }
        }
        #[inline(always)]
        fn one(self) -> f32 {
            self as f32
        }
    }

    /// IEEE half bits.
    impl Lanes for u16 {
        #[inline(always)]
        unsafe fn load8(p: *const u16) -> __m256 {
            // SAFETY: the caller guarantees eight readable values and F16C.
            unsafe { _mm256_cvtph_ps(_mm_loadu_si128(p as *const __m128i)) }
        }
        #[inline(always)]
        fn one(self) -> f32 {
            super::half_to_f32(self)
        }
    }

    /// `out[a..a + len] += c · values[o..o + len]` for every run `[a, len, o]`, on the three
    /// axes at once, eight values at a time with the run's tail under a mask (so a short
    /// run costs one masked step, not a scalar loop). Runs that do not fit the slices are
    /// skipped (the store builds none).
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn add_runs(c: f32, runs: &[[u16; 3]], values: [&[f32]; 3], out: [&mut [f32]; 3]) {
        static MASK: [i32; 16] = [-1, -1, -1, -1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0];
        let cv = _mm256_set1_ps(c);
        let m = values[0].len().min(values[1].len()).min(values[2].len());
        let n = out[0].len().min(out[1].len()).min(out[2].len());
        let src = values.map(|v| v.as_ptr());
        let dst = out.map(|o| o.as_mut_ptr());
        for &[first, len, offset] in runs {
            let (a, len, o) = (first as usize, len as usize, offset as usize);
            if a + len > n || o + len > m {
                continue;
            }
            let full = len - len % 8;
            let mut i = 0;
            // SAFETY: `a + len <= n` and `o + len <= m` (checked above), and the tail's
            // masked lanes are neither read nor written.
            unsafe {
                while i < full {
                    for axis in 0..3 {
                        let p = dst[axis].add(a + i);
                        let v = _mm256_loadu_ps(src[axis].add(o + i));
                        _mm256_storeu_ps(p, _mm256_fmadd_ps(cv, v, _mm256_loadu_ps(p)));
                    }
                    i += 8;
                }
                if i < len {
                    let mask = _mm256_loadu_si256(MASK.as_ptr().add(8 - (len - i)) as *const __m256i);
                    for axis in 0..3 {
                        let p = dst[axis].add(a + i);
                        let v = _mm256_maskload_ps(src[axis].add(o + i), mask);
                        _mm256_maskstore_ps(p, mask, _mm256_fmadd_ps(cv, v, _mm256_maskload_ps(p, mask)));
                    }
                }
            }
        }
    }

    /// `out += Σ cₖ·rowₖ` over the active rows, eight rows per pass, eight values at a
    /// time converted to `f32` in registers and accumulated by fused multiply-adds (the
    /// tail, under eight values, one by one).
    ///
    /// # Safety
    /// The processor must have AVX2, FMA and F16C.
    #[target_feature(enable = "avx2,fma,f16c")]
    pub(super) unsafe fn blocked<'a, T: Lanes + 'a>(
        out: &mut [f32],
        active: &[(usize, f32)],
        row: impl Fn(usize) -> &'a [T],
    ) {
        let n = out.len();
        for block in active.chunks(8) {
            let mut rows: [&[T]; 8] = [&[]; 8];
            let mut c = [0.0f32; 8];
            for (r, &(k, w)) in block.iter().enumerate() {
                rows[r] = &row(k)[..n];
                c[r] = w;
            }
            let used = block.len();
            let body = n - n % 8;
            let mut i = 0;
            if used == 8 {
                // A full block: the eight products summed as a tree, so the fused
                // multiply-adds do not wait on each other.
                let cv: [__m256; 8] = std::array::from_fn(|r| _mm256_set1_ps(c[r]));
                while i < body {
                    // SAFETY: `i + 8 <= n`, and all eight rows and `out` hold `n` values.
                    unsafe {
                        let v = |r: usize| T::load8(rows[r].as_ptr().add(i));
                        let s01 = _mm256_fmadd_ps(cv[0], v(0), _mm256_mul_ps(cv[1], v(1)));
                        let s23 = _mm256_fmadd_ps(cv[2], v(2), _mm256_mul_ps(cv[3], v(3)));
                        let s45 = _mm256_fmadd_ps(cv[4], v(4), _mm256_mul_ps(cv[5], v(5)));
                        let s67 = _mm256_fmadd_ps(cv[6], v(6), _mm256_mul_ps(cv[7], v(7)));
                        let sum = _mm256_add_ps(_mm256_add_ps(s01, s23), _mm256_add_ps(s45, s67));
                        let p = out.as_mut_ptr().add(i);
                        _mm256_storeu_ps(p, _mm256_add_ps(_mm256_loadu_ps(p), sum));
                    }
                    i += 8;
                }
            }
            while i < body {
                // SAFETY: `i + 8 <= n`, and every used row and `out` hold `n` values.
                unsafe {
                    let mut acc = _mm256_loadu_ps(out.as_ptr().add(i));
                    for r in 0..used {
                        let v = T::load8(rows[r].as_ptr().add(i));
                        acc = _mm256_fmadd_ps(_mm256_set1_ps(c[r]), v, acc);
                    }
                    _mm256_storeu_ps(out.as_mut_ptr().add(i), acc);
                }
                i += 8;
            }
            for i in body..n {
                let mut sum = out[i];
                for r in 0..used {
                    sum += c[r] * rows[r][i].one();
                }
                out[i] = sum;
            }
        }
    }
}

/// Every half value as `f32`, indexed by its bits (256 KB, built once): decoding by
/// table lookup beats the arithmetic decode on targets without F16C.
fn half_table() -> &'static [f32; 65536] {
    static TABLE: std::sync::OnceLock<Box<[f32; 65536]>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = Box::new([0.0f32; 65536]);
        for (bits, v) in t.iter_mut().enumerate() {
            *v = half_to_f32(bits as u16);
        }
        t
    })
}

/// IEEE half bits to `f32`, branch-free so that it vectorises: normal halves by moving
/// the fields into place (exponent rebiased by 112), subnormal halves (and zero) as
/// `mantissa · 2⁻²⁴`, selected by a mask. (The shortcut of rescaling by 2¹¹² would
/// multiply denormal `f32`s for the many tiny deltas, which is slow.) The stored deltas
/// are finite, so infinities and NaN do not occur.
#[inline(always)]
fn half_to_f32(h: u16) -> f32 {
    let h = h as u32;
    let sign = (h & 0x8000) << 16;
    let exponent = (h >> 10) & 0x1f;
    let mantissa = h & 0x3ff;
    let normal = ((exponent + 112) << 23) | (mantissa << 13);
    // Through i32, which SSE2 converts in one instruction (u32 it does not).
    let subnormal = ((mantissa as i32) as f32 * f32::from_bits(0x3380_0000)).to_bits();
    let is_normal = 0u32.wrapping_sub((exponent != 0) as u32);
    f32::from_bits(sign | (normal & is_normal) | (subnormal & !is_normal))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every layout, through the portable loops and (where the processor has them) the
    /// AVX2 kernels, against an `f64` sum: a vertex count that leaves short chunks at the
    /// ends of the axes and of the vertex ranges, a shape count that leaves a partial
    /// block of eight, and sparse shapes with runs, short gaps, long gaps, isolated
    /// vertices and no moved vertex at all.
    #[test]
    fn every_layout_and_kernel_matches_an_f64_sum() {
        let n = 5003;
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32 - 0.5
        };
        let neutral: Vec<Vec3> = (0..n).map(|_| Vec3::new(next(), next(), next()) * 10.0).collect();
        let deltas: Vec<Vec<Vec3>> = (0..11)
            .map(|k| {
                (0..n)
                    .map(|i| {
                        let moved = match k {
                            0 => false,
                            1 => i % 97 == 0,
                            2 => (i / 5) % 4 == 0,
                            3 => (i / 40) % 3 != 1,
                            4 => i > 2040 && i < 2060,
                            _ => true,
                        };
                        if moved {
                            Vec3::new(next(), next(), next())
                        } else {
                            Vec3::ZERO
                        }
                    })
                    .collect()
            })
            .collect();
        let weights: Vec<f32> = (0..11).map(|k| if k == 6 { 0.0 } else { next() * 2.0 }).collect();
        let exact: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                std::array::from_fn(|a| {
                    neutral[i][a] as f64
                        + deltas
                            .iter()
                            .zip(&weights)
                            .map(|(d, &w)| w as f64 * d[i][a] as f64)
                            .sum::<f64>()
                })
            })
            .collect();
        #[cfg(target_arch = "x86_64")]
        let kernels = if simd::available() {
            vec![false, true]
        } else {
            vec![false]
        };
        #[cfg(not(target_arch = "x86_64"))]
        let kernels = vec![false];
        for layout in [Layout::Dense, Layout::Half, Layout::Quantized, Layout::Sparse] {
            let eval = Evaluator::from_deltas(&neutral, &deltas, layout);
            let bound = eval.error_bound(&weights) as f64 + 1e-4;
            for &simd in &kernels {
                let mut out = vec![f32::NAN; 3 * n];
                eval.evaluate_with(&weights, &mut out, simd);
                let got = from_soa(&out);
                for (i, (g, e)) in got.iter().zip(&exact).enumerate() {
                    for a in 0..3 {
                        let err = (g[a] as f64 - e[a]).abs();
                        assert!(
                            err <= bound,
                            "{layout:?} simd={simd} vertex {i} axis {a}: {err} > {bound}"
                        );
                    }
                }
            }
        }
        // The sparse layout reads fewer bytes than the dense one for these shapes.
        let dense = Evaluator::from_deltas(&neutral, &deltas, Layout::Dense).bytes_per_frame(&weights);
        let sparse = Evaluator::from_deltas(&neutral, &deltas, Layout::Sparse).bytes_per_frame(&weights);
        assert!(sparse < dense, "sparse {sparse} bytes, dense {dense}");
    }

    #[test]
    fn half_conversion_is_exact_for_every_finite_half() {
        for bits in 0..=u16::MAX {
            let h = f16::from_bits(bits);
            if h.is_finite() {
                assert_eq!(half_to_f32(bits).to_bits(), h.to_f32().to_bits(), "{bits:#06x}");
            }
        }
    }
}
