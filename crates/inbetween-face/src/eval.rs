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
use half::slice::HalfFloatSliceExt;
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
const CHUNK: usize = 4096;

enum Store {
    Dense(Vec<Vec<f32>>),
    Half(Vec<Vec<f16>>),
    Quantized(Vec<(Vec<i16>, [f32; 3])>),
    /// Per delta: vertex indices, then x, y, z deltas of those vertices.
    Sparse(Vec<(Vec<u32>, [Vec<f32>; 3])>),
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
                    .map(|d| d.iter().map(|&v| f16::from_f32(v)).collect())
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
                        let axis = |f: fn(&Vec3) -> f32| moved.iter().map(|&i| f(&d[i as usize])).collect();
                        let xyz = [axis(|p| p.x), axis(|p| p.y), axis(|p| p.z)];
                        (moved, xyz)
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
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(chunk, slice)| {
            let start = chunk * CHUNK;
            slice.copy_from_slice(&self.neutral[start..start + slice.len()]);
            self.accumulate(&active, start, slice);
        });
    }

    /// The frame as points.
    pub fn evaluate(&self, coefficients: &[f32]) -> Vec<Vec3> {
        let mut out = vec![0.0; 3 * self.n];
        self.evaluate_into(coefficients, &mut out);
        from_soa(&out)
    }

    /// Adds the active deltas to `slice`, the floats `start..` of the output.
    fn accumulate(&self, active: &[(usize, f32)], start: usize, slice: &mut [f32]) {
        let len = slice.len();
        let range = start..start + len;
        match &self.store {
            Store::Dense(d) => {
                for block in active.chunks(4) {
                    match block {
                        [a, b, c, e] => axpy4(
                            slice,
                            [a.1, b.1, c.1, e.1],
                            [
                                &d[a.0][range.clone()],
                                &d[b.0][range.clone()],
                                &d[c.0][range.clone()],
                                &d[e.0][range.clone()],
                            ],
                        ),
                        rest => {
                            for &(k, c) in rest {
                                axpy(slice, c, &d[k][range.clone()]);
                            }
                        }
                    }
                }
            }
            Store::Half(h) => {
                let mut buf = vec![[0.0f32; CHUNK]; 4];
                for block in active.chunks(4) {
                    for (b, &(k, _)) in buf.iter_mut().zip(block) {
                        h[k][range.clone()].convert_to_f32_slice(&mut b[..len]);
                    }
                    if let [a, b, c, e] = block {
                        axpy4(
                            slice,
                            [a.1, b.1, c.1, e.1],
                            [&buf[0][..len], &buf[1][..len], &buf[2][..len], &buf[3][..len]],
                        );
                    } else {
                        for (b, &(_, c)) in buf.iter().zip(block) {
                            axpy(slice, c, &b[..len]);
                        }
                    }
                }
            }
            Store::Quantized(q) => {
                for &(k, c) in active {
                    let (values, scale) = &q[k];
                    // The chunk may straddle an axis boundary: split at it.
                    let mut j = start;
                    while j < start + len {
                        let axis = j / self.n;
                        let end = ((axis + 1) * self.n).min(start + len);
                        let f = c * scale[axis];
                        for (o, &v) in slice[j - start..end - start].iter_mut().zip(&values[j..end]) {
                            *o += f * v as f32;
                        }
                        j = end;
                    }
                }
            }
            Store::Sparse(s) => {
                for &(k, c) in active {
                    let (indices, xyz) = &s[k];
                    let mut j = start;
                    while j < start + len {
                        let axis = j / self.n;
                        let end = ((axis + 1) * self.n).min(start + len);
                        let (v0, v1) = ((j - axis * self.n) as u32, (end - axis * self.n) as u32);
                        let from = indices.partition_point(|&i| i < v0);
                        let to = indices.partition_point(|&i| i < v1);
                        let base = axis * self.n;
                        for (&i, &d) in indices[from..to].iter().zip(&xyz[axis][from..to]) {
                            slice[base + i as usize - start] += c * d;
                        }
                        j = end;
                    }
                }
            }
        }
    }
}

#[inline]
fn axpy(out: &mut [f32], c: f32, d: &[f32]) {
    for (o, &v) in out.iter_mut().zip(d) {
        *o += c * v;
    }
}

#[inline]
fn axpy4(out: &mut [f32], c: [f32; 4], d: [&[f32]; 4]) {
    let n = out.len();
    let (d0, d1, d2, d3) = (&d[0][..n], &d[1][..n], &d[2][..n], &d[3][..n]);
    for i in 0..n {
        out[i] += c[0] * d0[i] + c[1] * d1[i] + c[2] * d2[i] + c[3] * d3[i];
    }
}
