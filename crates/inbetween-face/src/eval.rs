//! Fast blendshape evaluation: structure-of-arrays `f32`, shapes blocked four per pass,
//! vertex ranges in parallel (rayon), in four storage layouts.
//!
//! A frame is `out = n + Σₖ cₖ Δₖ` over the stored deltas with non-zero coefficient
//! (the active-shape list). Positions are stored as one array `[x₀…xₙ₋₁ y₀…yₙ₋₁ z₀…zₙ₋₁]`,
//! so the sum is one long `f32` axpy per shape that the compiler vectorises; each
//! parallel task owns a slice of that array short enough to stay in the L1 cache while
//! four shapes at a time stream past it. The layouts trade bytes read per frame for
//! precision:
//!
//! | layout | bytes per delta component | error |
//! |---|---|---|
//! | [`Layout::Dense`] | 4 | none |
//! | [`Layout::Half`] | 2 | IEEE half: relative 2⁻¹¹ of each component |
//! | [`Layout::Quantized`] | 2 | `i16` with a per-shape scale: `max |Δ| / 32767` |
//! | [`Layout::Sparse`] | 16 per moved vertex (index and 3 `f32`) | none |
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

/// The floats each parallel task owns: 16 KB, with four shapes' 16 KB streaming past.
const CHUNK: usize = 2048;

enum Store {
    Dense(Vec<Vec<f32>>),
    /// IEEE half bits.
    Half(Vec<Vec<u16>>),
    Quantized(Vec<(Vec<i16>, [f32; 3])>),
    /// Per delta: the moved vertices' indices (sorted) and their deltas.
    Sparse(Vec<(Vec<u32>, Vec<[f32; 3]>)>),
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
        let store = match layout {
            Layout::Dense => Store::Dense(soa),
            Layout::Half => Store::Half(
                soa.iter()
                    .map(|d| {
                        d.iter()
                            .map(|&v| f16::from_f32(v.clamp(-65504.0, 65504.0)).to_bits())
                            .collect()
                    })
                    .collect(),
            ),
            Layout::Quantized => Store::Quantized(
                soa.iter()
                    .map(|d| {
                        let mut scale = [0.0f32; 3];
                        for (c, s) in scale.iter_mut().enumerate() {
                            let m = d[c * n..(c + 1) * n].iter().fold(0.0f32, |a, v| a.max(v.abs()));
                            *s = if m > 0.0 { m / 32767.0 } else { 1.0 };
                        }
                        let q = (0..3 * n)
                            .map(|j| (d[j] / scale[j / n.max(1)]).round() as i16)
                            .collect();
                        (q, scale)
                    })
                    .collect(),
            ),
            Layout::Sparse => Store::Sparse(
                deltas
                    .iter()
                    .map(|d| {
                        let moved: Vec<u32> =
                            (0..n as u32).filter(|&i| d[i as usize] != Vec3::ZERO).collect();
                        let values = moved.iter().map(|&i| d[i as usize].to_array()).collect();
                        (moved, values)
                    })
                    .collect(),
            ),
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
            Store::Half(_) | Store::Quantized(_) => active.count() * 3 * self.n * 2,
            Store::Sparse(s) => active.map(|k| s[k].0.len() * 16).sum(),
        };
        deltas + 2 * 3 * self.n * 4
    }

    /// A bound on the position error of this layout against exact `f32` deltas, for
    /// these coefficients (per component; 0 for dense and sparse).
    pub fn error_bound(&self, coefficients: &[f32]) -> f32 {
        let per = |k: usize| match &self.store {
            Store::Dense(_) | Store::Sparse(_) => 0.0,
            Store::Half(_) => self.largest[k] * 2f32.powi(-11),
            Store::Quantized(q) => q[k].1.iter().fold(0.0f32, |a, &s| a.max(s)) / 2.0,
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
                        let (indices, values) = &sparse[k];
                        let from = indices.partition_point(|&i| (i as usize) < v0);
                        let to = indices.partition_point(|&i| (i as usize) < v1);
                        for (&i, d) in indices[from..to].iter().zip(&values[from..to]) {
                            let i = i as usize - v0;
                            x[i] += c * d[0];
                            y[i] += c * d[1];
                            z[i] += c * d[2];
                        }
                    }
                });
            return;
        }
        // Per axis, the coefficients as the kernel reads them (for i16 deltas, times the
        // shape's scale on that axis), computed once per frame.
        let per_axis: [Vec<(usize, f32)>; 3] = std::array::from_fn(|axis| match &self.store {
            Store::Quantized(q) => active.iter().map(|&(k, c)| (k, c * q[k].1[axis])).collect(),
            _ => active.clone(),
        });
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(chunk, slice)| {
            let start = chunk * CHUNK;
            slice.copy_from_slice(&self.neutral[start..start + slice.len()]);
            self.accumulate(&per_axis, start, slice);
        });
    }

    /// The frame as points.
    pub fn evaluate(&self, coefficients: &[f32]) -> Vec<Vec3> {
        let mut out = vec![0.0; 3 * self.n];
        self.evaluate_into(coefficients, &mut out);
        from_soa(&out)
    }

    /// Adds the active deltas to `slice`, the floats `start..` of the output, axis
    /// segment by axis segment (a chunk may straddle the end of the x or y part).
    fn accumulate(&self, per_axis: &[Vec<(usize, f32)>; 3], start: usize, slice: &mut [f32]) {
        let mut j = start;
        while j < start + slice.len() {
            let axis = j / self.n;
            let end = ((axis + 1) * self.n).min(start + slice.len());
            let out = &mut slice[j - start..end - start];
            let active = &per_axis[axis];
            match &self.store {
                Store::Dense(d) => blocked(out, active, |k| &d[k][j..end], |v: f32| v),
                Store::Half(h) => {
                    let table = half_table();
                    blocked(out, active, |k| &h[k][j..end], |v: u16| table[v as usize])
                }
                Store::Quantized(q) => blocked(out, active, |k| &q[k].0[j..end], |v: i16| v as f32),
                Store::Sparse(_) => unreachable!("sparse frames are evaluated by vertex range"),
            }
            j = end;
        }
    }
}

/// `out += Σ cₖ·conv(rowₖ)` over the active rows, eight rows per pass (then four, then
/// one), so each pass reads and writes `out` once for many rows.
#[inline]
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
