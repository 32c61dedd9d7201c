//! The plane cubic flattener in one pass on processors with AVX2 and FMA, for the curves
//! that take the density cells (the cubics that are not nearly parabolas): every vertex
//! placed eight `f32` lanes at a time, then evaluated and proven four `f64` lanes at a
//! time, without the batches and the cell-by-cell placement.
//!
//! * **Cells.** Each cell writes its data (density and twice its slope in vertex units,
//!   the integral target of each of its vertices, its index) over the slots of its
//!   vertices, eight at a time; later cells overwrite what runs past. The vertices then
//!   read their cell's data from those slots and are placed eight at a time, whatever
//!   the cells' counts. Cell by cell, a curve of 46 pieces in 22 cells (random cubics at
//!   0.1) filled 22 vectors of eight lanes for its 46 vertices; here it fills six.
//! * **Proof.** The chord-error bound of `chord_bound_holds` (`avx2::Poly4`), each
//!   vector's previous vertices its own lanes moved up by one. The vectors with pieces
//!   the bound cannot decide are noted without a branch and taken after the loop, from
//!   the arrays: the largest distance exactly, and halving where that fails, in the same
//!   vectors. A curve with a piece whose halves fail too (needle-sharp turns, cusps) is
//!   left to the batches, which repair it; nothing has been appended then.
//!
//! Measured on an AMD Zen 3 (2,000 random cubics at 0.1, fastest of 300 rounds): 90 to
//! 112 segments/µs against the batches, the same segments.
//!
//! This is the AVX-512 kernel of `avx512` in vectors of half the width, with the cells'
//! data stored per vertex instead of looked up in registers (AVX2 has no two-register
//! permutation).

use super::avx2::{Pieces4, Poly4, cell_offset, cells_in_units, pieces4};
use super::{Cells, MAX_CELLS};
use std::arch::x86_64::*;

/// The most pieces a curve may have to be flattened here (longer ones take the batches).
pub(super) const LIMIT: usize = 1024;

/// The most vertices a cell may hold here: the `f32` placement keeps its vertices in
/// order and within a part in 10³ of their spacing up to this many (as in `avx512`).
const CELL_LIMIT: i32 = 512;

/// The most vectors of four pieces a curve may have here.
const VECTORS: usize = LIMIT.div_ceil(4);

/// The most halved pieces a curve may have here.
const MAX_SPLITS: usize = 64;

/// Slots of the per-curve arrays: vertices `0..=LIMIT` and the padding the cells' rows
/// and the last vectors run into (up to slot `count + 7`).
const SLOTS: usize = LIMIT + 16;

/// A curve's vertices (parameters and points, slot 0 its start, slot `count` its end),
/// the cells' data per vertex, and the pieces that were halved.
pub(super) struct OnePass {
    pub(super) t: [f64; SLOTS],
    pub(super) x: [f64; SLOTS],
    pub(super) y: [f64; SLOTS],
    /// Per vertex, its cell's density at the cell's start and twice its slope (in vertex
    /// units), its integral target from the cell's start, and its cell.
    r0: [f32; SLOTS],
    sigma2: [f32; SLOTS],
    g: [f32; SLOTS],
    cell: [i32; SLOTS],
    /// Per cell, `ρ0`, twice the slope and the target of its first vertex (vertex
    /// units), and the floor of the integral at its start.
    table: [[f32; MAX_CELLS + 4]; 3],
    floor_at: [i32; MAX_CELLS + 8],
    /// The vectors of four pieces the bound could not prove: the first piece (its end
    /// vertex) shifted up by four, and the lanes.
    undecided: [u32; VECTORS],
    /// The halved pieces in order: the piece (its end vertex) and the common vertex of
    /// its halves (parameter, x, y).
    pub(super) split_at: [usize; MAX_SPLITS],
    pub(super) split_mid: [[f64; 3]; MAX_SPLITS],
}

impl OnePass {
    /// Empty arrays (every slot a curve reads as a result it writes first).
    pub(super) const fn new() -> Self {
        OnePass {
            t: [0.0; SLOTS],
            x: [0.0; SLOTS],
            y: [0.0; SLOTS],
            r0: [0.0; SLOTS],
            sigma2: [0.0; SLOTS],
            g: [0.0; SLOTS],
            cell: [0; SLOTS],
            table: [[0.0; MAX_CELLS + 4]; 3],
            floor_at: [0; MAX_CELLS + 8],
            undecided: [0; VECTORS],
            split_at: [0; MAX_SPLITS],
            split_mid: [[0.0; 3]; MAX_SPLITS],
        }
    }

    /// Places, evaluates and proves the `count` pieces of the plane cubic with power
    /// coefficients `coef` (`[a, b, c, d]` per component) ending at `end`, at the squared
    /// tolerance `tol2`, returning the number of halved pieces (see `split_at`), or
    /// `None` where the curve is left to the batches (more than `LIMIT` pieces or
    /// `CELL_LIMIT` vertices in a cell, inconsistent cells from non-finite input, a
    /// piece whose halves fail, or more than `MAX_SPLITS` halved pieces).
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn run(
        &mut self,
        cells: &Cells,
        coef: &[[f64; 4]; 2],
        count: usize,
        end: [f64; 2],
        tol2: f64,
    ) -> Option<usize> {
        if !(1..=LIMIT).contains(&count) || !self.place_cells(cells, count) {
            return None;
        }
        // (`t[count] = 1` is set with the end point, in `prove_vector`.)
        self.t[0] = 0.0;
        self.x[0] = coef[0][3];
        self.y[0] = coef[1][3];
        self.evaluate_and_test(coef, count, end, tol2)
    }

    /// For the tests: evaluates and proves the pieces between the parameters `t` (from
    /// 0 to 1, the last point replaced by `end`), as `run` does after the placement.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA.
    #[cfg(test)]
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn test_pieces(
        &mut self,
        coef: &[[f64; 4]; 2],
        t: &[f64],
        end: [f64; 2],
        tol2: f64,
    ) -> Option<usize> {
        let m = t.len() - 1;
        assert!((1..=LIMIT).contains(&m));
        self.t[..=m].copy_from_slice(t);
        self.x[0] = coef[0][3];
        self.y[0] = coef[1][3];
        self.evaluate_and_test(coef, m, end, tol2)
    }

    /// The vertices `1..count` from the density cells (see the module's notes): vertex
    /// `i` of cell `k` at `t = k·width + x`, `x = 2g / (ρ0 + √(ρ0² + 2σg))` with `g` its
    /// integral target from the cell's start, in vertex units, in `f32` from the
    /// reciprocal and reciprocal-square-root estimates refined by one Newton step each
    /// (as `avx2::place_row`). Returns `false` where a cell holds more than
    /// `CELL_LIMIT` vertices or the cells do not hold `count - 1` (non-finite input).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn place_cells(&mut self, cells: &Cells, count: usize) -> bool {
        let Cells {
            n,
            width,
            ref rho,
            ref cumulative,
            total,
        } = *cells;
        // (`n <= MAX_CELLS` always; the bound lets the compiler drop the index checks.)
        let n = n.min(MAX_CELLS);
        // The vertex count over the integral (the integral in vertex units).
        let inv_step = if total > 0.0 { count as f64 / total } else { 0.0 };
        let splat = _mm256_set1_pd;
        let (scale, two_n, limit) = (splat(inv_step), splat(2.0 * n as f64), splat((count - 1) as f64));
        // The cells' data in vertex units, four cells at a time (as the batches table
        // them), and the floor of the integral at their starts.
        let mut k = 0;
        while k < n {
            // SAFETY: k + 4 <= MAX_CELLS + 3 < MAX_CELLS + 8 slots of the inputs and of
            // `floor_at`, and k + 3 < MAX_CELLS + 4 slots of the table.
            unsafe {
                let [r0, sigma2, g0, l0] = cells_in_units(rho, cumulative, k, scale, two_n, limit);
                for (row, value) in self.table.iter_mut().zip([r0, sigma2, g0]) {
                    _mm_storeu_ps(row.as_mut_ptr().add(k), _mm256_cvtpd_ps(value));
                }
                _mm_storeu_si128(self.floor_at.as_mut_ptr().add(k).cast(), _mm256_cvttpd_epi32(l0));
            }
            k += 4;
        }
        // The floor at the end of the last cell (the integral's total, `count`, capped).
        self.floor_at[n] = (count - 1) as i32;
        // Each cell's data over its vertices' slots, eight at a time.
        let ramp = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
        let eight = _mm256_set1_ps(8.0);
        let mut placed = 0;
        for k in 0..n {
            let (lo, hi) = (self.floor_at[k], self.floor_at[k + 1]);
            let take = hi - lo;
            if !(0..=CELL_LIMIT).contains(&take) || lo < 0 {
                return false;
            }
            placed += take;
            let [r0, sigma2, g0] = [0, 1, 2].map(|row| _mm256_broadcast_ss(&self.table[row][k]));
            let cell = _mm256_set1_epi32(k as i32);
            let mut g = _mm256_add_ps(g0, ramp);
            let mut s = 0;
            loop {
                let at = (lo + 1 + s) as usize;
                // SAFETY: `hi <= count - 1` (the floors are capped), so a row of a cell
                // with vertices starts by slot `lo + take = hi` and one of a cell without
                // by `lo + 1 <= count`: the eight slots end by `count + 7 < SLOTS`.
                unsafe {
                    _mm256_storeu_ps(self.r0.as_mut_ptr().add(at), r0);
                    _mm256_storeu_ps(self.sigma2.as_mut_ptr().add(at), sigma2);
                    _mm256_storeu_ps(self.g.as_mut_ptr().add(at), g);
                    _mm256_storeu_si256(self.cell.as_mut_ptr().add(at).cast(), cell);
                }
                s += 8;
                if s >= take {
                    break;
                }
                g = _mm256_add_ps(g, eight);
            }
        }
        if placed as usize != count - 1 {
            return false;
        }
        // The vertices, eight at a time (the last vector's extra lanes write slots from
        // `count` on, which are written again or never read as results).
        let w = splat(width);
        let mut i = 1;
        while i < count {
            // SAFETY: i + 7 < count + 7 < SLOTS.
            unsafe {
                let load = |a: &[f32; SLOTS]| _mm256_loadu_ps(a.as_ptr().add(i));
                let (r0, sigma2, g) = (load(&self.r0), load(&self.sigma2), load(&self.g));
                let cell = _mm256_loadu_si256(self.cell.as_ptr().add(i).cast());
                let x = cell_offset(r0, _mm256_mul_ps(r0, r0), sigma2, g);
                let halves = [
                    (_mm256_castps256_ps128(x), _mm256_castsi256_si128(cell)),
                    (_mm256_extractf128_ps(x, 1), _mm256_extracti128_si256(cell, 1)),
                ];
                for (h, (xs, ks)) in halves.into_iter().enumerate() {
                    let start = _mm256_mul_pd(_mm256_cvtepi32_pd(ks), w);
                    let end = _mm256_add_pd(start, w);
                    let t = _mm256_min_pd(_mm256_add_pd(start, _mm256_cvtps_pd(xs)), end);
                    _mm256_storeu_pd(self.t.as_mut_ptr().add(i + 4 * h), t);
                }
            }
            i += 8;
        }
        true
    }

    /// Evaluates `Q` at the vertices `1..=m` (the last replaced by `end`) and proves the
    /// pieces, halving those the bound and the exact largest distance cannot prove (see
    /// `OnePass::run`).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn evaluate_and_test(
        &mut self,
        coef: &[[f64; 4]; 2],
        m: usize,
        end: [f64; 2],
        tol2: f64,
    ) -> Option<usize> {
        let poly = Poly4::new(coef);
        let tol2 = _mm256_set1_pd(tol2);
        let sub = _mm256_sub_pd;
        let mut before = [self.t[0], self.x[0], self.y[0]].map(|v| _mm256_set1_pd(v));
        // The vectors with pieces the bound cannot prove (their first vertex, and the
        // lanes), written for every vector and kept where there are any (no branch, and
        // no values kept for the rare refinement, which reads the arrays back after).
        let mut failed = 0;
        // The vectors before the one that holds the end (every lane a piece), then that
        // one: no test in the loop for the end and the lanes.
        let mut j = 1;
        while j + 3 < m {
            self.prove_vector::<false>(&poly, j, m, end, tol2, &mut before, &mut failed);
            j += 4;
        }
        self.prove_vector::<true>(&poly, j, m, end, tol2, &mut before, &mut failed);
        // The undecided pieces: the exact largest distance, then halving.
        let mut splits = 0;
        for &entry in &self.undecided[..failed] {
            let (j, lanes) = ((entry >> 4) as usize, u64::from(entry & 0xf));
            // SAFETY: 1 <= j <= m, so j - 1 >= 0 and j + 3 < SLOTS.
            let at = |a: &[f64; SLOTS], k: usize| unsafe { _mm256_loadu_pd(a.as_ptr().add(k)) };
            let (ta, tb) = (at(&self.t, j - 1), at(&self.t, j));
            let (pxa, pya, pxb, pyb) = (
                at(&self.x, j - 1),
                at(&self.y, j - 1),
                at(&self.x, j),
                at(&self.y, j),
            );
            let refined =
                _mm256_movemask_pd(poly.chord4(ta, tb, sub(pxb, pxa), sub(pyb, pya), tol2, lanes)) as u64;
            let still = lanes & !refined;
            if still == 0 {
                continue;
            }
            // Halve the pieces that fail and prove both halves.
            let tm = _mm256_mul_pd(_mm256_set1_pd(0.5), _mm256_add_pd(ta, tb));
            let [pxm, pym] = poly.at(tm);
            let first = poly.chord4(ta, tm, sub(pxm, pxa), sub(pym, pya), tol2, still);
            let second = poly.chord4(tm, tb, sub(pxb, pxm), sub(pyb, pym), tol2, still);
            let both = _mm256_movemask_pd(_mm256_and_pd(first, second)) as u64;
            if both & still != still {
                return None;
            }
            let mut mids = [[0.0; 4]; 3];
            // SAFETY: four lanes into arrays of four.
            unsafe {
                _mm256_storeu_pd(mids[0].as_mut_ptr(), tm);
                _mm256_storeu_pd(mids[1].as_mut_ptr(), pxm);
                _mm256_storeu_pd(mids[2].as_mut_ptr(), pym);
            }
            let mut bits = still;
            while bits != 0 {
                let lane = bits.trailing_zeros() as usize;
                if splits == MAX_SPLITS {
                    return None;
                }
                self.split_at[splits] = j + lane;
                self.split_mid[splits] = [mids[0][lane], mids[1][lane], mids[2][lane]];
                splits += 1;
                bits &= bits - 1;
            }
        }
        Some(splits)
    }

    /// Evaluates the vertices `j..j + 4` and proves the pieces that end there with the
    /// chord-error bound, noting the vector in `undecided` where some are not proven
    /// (`LAST`: the vector holds vertex `m`, the curve's end, which is replaced by `end`
    /// at `t = 1`, and lanes past it hold no pieces). `before` holds the previous
    /// vector's vertices (lane 3 is the first piece's start).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn prove_vector<const LAST: bool>(
        &mut self,
        poly: &Poly4,
        j: usize,
        m: usize,
        end: [f64; 2],
        tol2: __m256d,
        before: &mut [__m256d; 3],
        failed: &mut usize,
    ) {
        // SAFETY: j + 3 <= m + 3 < SLOTS, and j <= m <= j + 3 where `LAST`.
        let Pieces4 {
            ta,
            tb,
            cx,
            cy,
            lanes,
        } = unsafe {
            pieces4::<LAST>(
                poly,
                &self.t[..],
                [&mut self.x[..], &mut self.y[..]],
                j,
                m,
                end,
                before,
            )
        };
        if LAST {
            // The end's `t = 1` into its slot, for the append.
            // SAFETY: as above.
            unsafe { _mm256_storeu_pd(self.t.as_mut_ptr().add(j), tb) };
        }
        let pass = _mm256_movemask_pd(poly.bound4(ta, tb, cx, cy, tol2)) as u32;
        let open = lanes & !pass;
        // SAFETY: at most one entry per vector, m.div_ceil(4) <= VECTORS.
        unsafe { *self.undecided.get_unchecked_mut(*failed) = (j as u32) << 4 | open };
        *failed += (open != 0) as usize;
    }
}
