//! The plane cubic flattener in one pass on processors with AVX-512F, for the curves
//! that take the density cells (the cubics that are not nearly parabolas): every vertex
//! placed sixteen `f32` lanes at a time, then evaluated and proven eight `f64` lanes at
//! a time, without the batches and the cell-by-cell placement of the AVX2 path.
//!
//! * **Cells.** A vertex's cell is found once, not a cell's vertices in turn: each cell
//!   writes its index, and each vertex's place in it, over the slots of its vertices (a
//!   row of sixteen at a time; later cells overwrite what runs past), and the vertices
//!   then read their cell's density, slope and first integral target from registers
//!   (`vpermt2ps` over the 32 cells), whatever the cells' counts.
//! * **Proof.** The chord-error bound of `chord_bound_holds`, each vector's previous
//!   vertices its own lanes shifted by one (`valignq`); where the bound cannot decide,
//!   the largest distance in a form without a division (`Poly8::test8`); halving where
//!   that fails, in the same vectors. A curve with a piece whose halves fail too
//!   (needle-sharp turns, cusps) is left to the AVX2 path, which repairs it; nothing
//!   has been appended then.
//! * **Why only these curves.** 512-bit arithmetic lowers the core's clock (measured:
//!   a chain of scalar square roots runs 20 % slower beside it). Cell curves are bound
//!   by the throughput of their many vertices and gain more than that (0.001: 1.8 to 1.25
//!   µs a curve); outline pieces (parabolas of about ten segments) are bound by the
//!   latency of their plan, lost 18 % on this kernel, and stay on the AVX2 path.

use super::{BOUND_FLOOR, CUBIC_TERM, Cells, MAX_CELLS};
use std::arch::x86_64::*;

/// The most pieces a curve may have to be flattened here (longer ones take the AVX2
/// path's batches).
pub(super) const LIMIT: usize = 1024;

/// The most vertices a cell may hold here: the `f32` placement keeps its vertices in
/// order and within a part in 10³ of their spacing up to this many.
const CELL_LIMIT: i32 = 512;

/// The most halved pieces a curve may have here.
const MAX_SPLITS: usize = 64;

/// Slots of the per-curve arrays: vertices `0..=LIMIT` and the padding the last vectors
/// run into.
const SLOTS: usize = LIMIT + 33;

/// A curve's vertices (parameters and points, slot 0 its start, slot `count` its end)
/// and the pieces that were halved.
pub(super) struct Wide {
    pub(super) t: [f64; SLOTS],
    pub(super) x: [f64; SLOTS],
    pub(super) y: [f64; SLOTS],
    /// Per vertex, its cell (the low five bits) and its place in the cell (the rest).
    code: [i32; SLOTS + 16],
    /// Per cell, the floor of the integral at its start in vertex units.
    floor_at: [i32; MAX_CELLS + 8],
    /// The halved pieces in order: the piece (its end vertex) and the common vertex of
    /// its halves (parameter, x, y).
    pub(super) split_at: [usize; MAX_SPLITS],
    pub(super) split_mid: [[f64; 3]; MAX_SPLITS],
}

impl Wide {
    /// Empty arrays (every slot a curve reads it writes first).
    pub(super) const fn new() -> Self {
        Wide {
            t: [0.0; SLOTS],
            x: [0.0; SLOTS],
            y: [0.0; SLOTS],
            code: [0; SLOTS + 16],
            floor_at: [0; MAX_CELLS + 8],
            split_at: [0; MAX_SPLITS],
            split_mid: [[0.0; 3]; MAX_SPLITS],
        }
    }

    /// Places, evaluates and proves the `count` pieces of the plane cubic with power
    /// coefficients `coef` (`[a, b, c, d]` per component) ending at `end`, at the squared
    /// tolerance `tol2`, returning the number of halved pieces (see `split_at`), or
    /// `None` where the curve is left to the AVX2 path (more than `LIMIT` pieces or
    /// `CELL_LIMIT` vertices in a cell, inconsistent cells from non-finite input, a
    /// piece whose halves fail, or more than `MAX_SPLITS` halved pieces).
    ///
    /// # Safety
    /// The processor must have AVX-512F, AVX2 and FMA.
    #[target_feature(enable = "avx512f,avx2,fma")]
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
        self.t[0] = 0.0;
        self.t[count] = 1.0;
        self.x[0] = coef[0][3];
        self.y[0] = coef[1][3];
        self.evaluate_and_test(coef, count, end, tol2)
    }

    /// For the tests: evaluates and proves the pieces between the parameters `t` (from
    /// 0 to 1, the last point replaced by `end`), as `run` does after the placement.
    ///
    /// # Safety
    /// The processor must have AVX-512F, AVX2 and FMA.
    #[cfg(test)]
    #[target_feature(enable = "avx512f,avx2,fma")]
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
    #[target_feature(enable = "avx512f,avx2,fma")]
    #[inline]
    fn place_cells(&mut self, cells: &Cells, count: usize) -> bool {
        let Cells {
            n,
            width,
            ref rho,
            ref cumulative,
            total,
        } = *cells;
        debug_assert!(n <= MAX_CELLS);
        // The vertex count over the integral (the integral in vertex units).
        let inv_step = if total > 0.0 { count as f64 / total } else { 0.0 };
        let splat = _mm512_set1_pd;
        let (scale, two_n, limit, one) = (
            splat(inv_step),
            splat(2.0 * n as f64),
            splat((count - 1) as f64),
            splat(1.0),
        );
        // The cells' data in vertex units, 32 lanes of f32 in two registers each, and
        // the floor of the integral at their starts (capped at `count - 1`).
        let floor_at = &mut self.floor_at;
        let mut rows = [[_mm256_setzero_ps(); 4]; 4];
        for (v, row) in rows.iter_mut().enumerate() {
            let k = 8 * v;
            // SAFETY: k + 9 <= MAX_CELLS + 1 < MAX_CELLS + 8 slots.
            let (r0, r1, c0) = unsafe {
                let at = |a: &[f64; MAX_CELLS + 8], i: usize| _mm512_loadu_pd(a.as_ptr().add(i));
                (
                    _mm512_mul_pd(at(rho, k), scale),
                    _mm512_mul_pd(at(rho, k + 1), scale),
                    _mm512_mul_pd(at(cumulative, k), scale),
                )
            };
            let l0 = _mm512_min_pd(_mm512_roundscale_pd(c0, _MM_FROUND_TO_NEG_INF), limit);
            let sigma2 = _mm512_mul_pd(_mm512_sub_pd(r1, r0), two_n);
            let g0 = _mm512_sub_pd(_mm512_add_pd(l0, one), c0);
            *row = [r0, _mm512_mul_pd(r0, r0), sigma2, g0].map(|v| _mm512_cvtpd_ps(v));
            // SAFETY: k + 8 <= MAX_CELLS + 8 slots.
            unsafe { _mm256_storeu_si256(floor_at.as_mut_ptr().add(k).cast(), _mm512_cvttpd_epi32(l0)) };
        }
        // The floor at the end of the last cell (the integral's total, `count`, capped).
        floor_at[n] = (count - 1) as i32;
        let join = |lo: __m256, hi: __m256| {
            _mm512_castpd_ps(_mm512_insertf64x4(
                _mm512_castpd256_pd512(_mm256_castps_pd(lo)),
                _mm256_castps_pd(hi),
                1,
            ))
        };
        let table: [[__m512; 2]; 4] =
            std::array::from_fn(|p| [join(rows[0][p], rows[1][p]), join(rows[2][p], rows[3][p])]);
        // Each cell's code over its vertices' slots.
        let lane = _mm512_slli_epi32(
            _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
            5,
        );
        let sixteen = _mm512_set1_epi32(16 << 5);
        let mut total = 0;
        for k in 0..n {
            let (lo, hi) = (self.floor_at[k], self.floor_at[k + 1]);
            let take = hi - lo;
            if !(0..=CELL_LIMIT).contains(&take) || lo < 0 {
                return false;
            }
            total += take;
            let mut code = _mm512_add_epi32(_mm512_set1_epi32(k as i32), lane);
            let mut s = 0;
            loop {
                // SAFETY: lo + 1 + s <= count (s < take unless take = 0, and lo + take <=
                // count - 1), so the sixteen slots end by count + 16 < SLOTS + 16.
                unsafe {
                    _mm512_storeu_si512(self.code.as_mut_ptr().add((lo + 1 + s) as usize).cast(), code);
                }
                s += 16;
                if s >= take {
                    break;
                }
                code = _mm512_add_epi32(code, sixteen);
            }
        }
        if total as usize != count - 1 {
            return false;
        }
        // The vertices, sixteen at a time (the last vector's extra lanes write slots
        // from `count` on, which are written again or never read as results).
        let (zero, half, three_halves, two) = (
            _mm512_setzero_ps(),
            _mm512_set1_ps(0.5),
            _mm512_set1_ps(1.5),
            _mm512_set1_ps(2.0),
        );
        let floor = _mm512_set1_ps(1e-30);
        let cell_mask = _mm512_set1_epi32(31);
        let w = splat(width);
        let mut i = 1;
        while i < count {
            // SAFETY: i + 15 < count + 16 <= SLOTS for the codes; i + 16 <= SLOTS for t.
            unsafe {
                let code = _mm512_loadu_si512(self.code.as_ptr().add(i).cast());
                let k = _mm512_and_si512(code, cell_mask);
                let local = _mm512_cvtepi32_ps(_mm512_srli_epi32(code, 5));
                let [r0, r0_squared, sigma2, g0] = table.map(|[lo, hi]| _mm512_permutex2var_ps(lo, k, hi));
                let g = _mm512_max_ps(_mm512_add_ps(g0, local), zero);
                let disc = _mm512_max_ps(_mm512_fmadd_ps(sigma2, g, r0_squared), floor);
                let r = _mm512_rsqrt14_ps(disc);
                let r = _mm512_mul_ps(
                    r,
                    _mm512_fnmadd_ps(_mm512_mul_ps(half, disc), _mm512_mul_ps(r, r), three_halves),
                );
                let denom = _mm512_fmadd_ps(disc, r, r0);
                let y = _mm512_rcp14_ps(denom);
                let y = _mm512_mul_ps(y, _mm512_fnmadd_ps(denom, y, two));
                let x = _mm512_mul_ps(_mm512_add_ps(g, g), y);
                for half_index in 0..2 {
                    let (xs, ks) = if half_index == 0 {
                        (_mm512_castps512_ps256(x), _mm512_castsi512_si256(k))
                    } else {
                        (
                            _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(x), 1)),
                            _mm512_extracti64x4_epi64(k, 1),
                        )
                    };
                    let start = _mm512_mul_pd(_mm512_cvtepi32_pd(ks), w);
                    let end = _mm512_add_pd(start, w);
                    let t = _mm512_min_pd(_mm512_add_pd(start, _mm512_cvtps_pd(xs)), end);
                    _mm512_storeu_pd(self.t.as_mut_ptr().add(i + 8 * half_index), t);
                }
            }
            i += 16;
        }
        true
    }

    /// Evaluates `Q` at the vertices `1..=m` (the last replaced by `end`) and proves the
    /// pieces, halving those the bound and the exact largest distance cannot prove (see
    /// `Wide::run`).
    #[target_feature(enable = "avx512f,avx2,fma")]
    #[inline]
    fn evaluate_and_test(
        &mut self,
        coef: &[[f64; 4]; 2],
        m: usize,
        end: [f64; 2],
        tol2: f64,
    ) -> Option<usize> {
        let poly = Poly8::new(coef);
        let tol2 = _mm512_set1_pd(tol2);
        let sub = _mm512_sub_pd;
        let shift = |now: __m512d, before: __m512d| {
            _mm512_castsi512_pd(_mm512_alignr_epi64(
                _mm512_castpd_si512(now),
                _mm512_castpd_si512(before),
                7,
            ))
        };
        let mut before = [self.t[0], self.x[0], self.y[0]].map(|v| _mm512_set1_pd(v));
        let mut splits = 0;
        let mut j = 1;
        while j <= m {
            // SAFETY: j + 7 <= m + 7 < SLOTS.
            let (tb, pxb, pyb) = unsafe {
                let tb = _mm512_loadu_pd(self.t.as_ptr().add(j));
                let [mut pxb, mut pyb] = poly.at(tb);
                if j + 7 >= m {
                    // The curve's end exactly, in the lane of slot m.
                    let last: __mmask8 = 1 << (m - j);
                    pxb = _mm512_mask_mov_pd(pxb, last, _mm512_set1_pd(end[0]));
                    pyb = _mm512_mask_mov_pd(pyb, last, _mm512_set1_pd(end[1]));
                }
                _mm512_storeu_pd(self.x.as_mut_ptr().add(j), pxb);
                _mm512_storeu_pd(self.y.as_mut_ptr().add(j), pyb);
                (tb, pxb, pyb)
            };
            let ta = shift(tb, before[0]);
            let (pxa, pya) = (shift(pxb, before[1]), shift(pyb, before[2]));
            before = [tb, pxb, pyb];
            // The lanes that hold pieces (j + lane <= m).
            let lanes: __mmask8 = if m + 1 - j >= 8 {
                0xff
            } else {
                ((1u32 << (m + 1 - j)) - 1) as u8
            };
            let (cx, cy) = (sub(pxb, pxa), sub(pyb, pya));
            let pass = poly.test8(ta, tb, cx, cy, tol2, false) & lanes;
            if pass != lanes {
                let refined = poly.test8(ta, tb, cx, cy, tol2, true) & lanes;
                let still = lanes & !refined;
                if still != 0 {
                    // Halve the pieces that fail and prove both halves.
                    let tm = _mm512_mul_pd(_mm512_set1_pd(0.5), _mm512_add_pd(ta, tb));
                    let [pxm, pym] = poly.at(tm);
                    let first = poly.test8(ta, tm, sub(pxm, pxa), sub(pym, pya), tol2, true);
                    let second = poly.test8(tm, tb, sub(pxb, pxm), sub(pyb, pym), tol2, true);
                    if first & second & still != still {
                        return None;
                    }
                    let mut mids = [[0.0; 8]; 3];
                    // SAFETY: eight lanes into arrays of eight.
                    unsafe {
                        _mm512_storeu_pd(mids[0].as_mut_ptr(), tm);
                        _mm512_storeu_pd(mids[1].as_mut_ptr(), pxm);
                        _mm512_storeu_pd(mids[2].as_mut_ptr(), pym);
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
            }
            j += 8;
        }
        Some(splits)
    }
}

/// For the tests: the piece `ta..tb` of the cubic with power coefficients `coef` by the
/// kernel's test, `[the bound alone, with the refinement]`.
///
/// # Safety
/// The processor must have AVX-512F.
#[cfg(test)]
#[target_feature(enable = "avx512f,avx2,fma")]
pub(super) unsafe fn passes(coef: &[[f64; 4]; 2], ta: f64, tb: f64, tol2: f64) -> [bool; 2] {
    let poly = Poly8::new(coef);
    let (ta, tb) = (_mm512_set1_pd(ta), _mm512_set1_pd(tb));
    let ([xa, ya], [xb, yb]) = (poly.at(ta), poly.at(tb));
    let (cx, cy) = (_mm512_sub_pd(xb, xa), _mm512_sub_pd(yb, ya));
    let tol2 = _mm512_set1_pd(tol2);
    [false, true].map(|refine| poly.test8(ta, tb, cx, cy, tol2, refine) & 1 == 1)
}

/// The cubic's power form as vectors of eight equal lanes, with `3a` for the
/// chord-error bound.
struct Poly8 {
    point: [[__m512d; 4]; 2],
    a3: [__m512d; 2],
}

impl Poly8 {
    /// From the power coefficients `[a, b, c, d]` per component.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn new(coef: &[[f64; 4]; 2]) -> Self {
        let s = _mm512_set1_pd;
        let [a, b] = coef;
        Poly8 {
            point: [
                [s(a[0]), s(a[1]), s(a[2]), s(a[3])],
                [s(b[0]), s(b[1]), s(b[2]), s(b[3])],
            ],
            a3: [s(3.0 * a[0]), s(3.0 * b[0])],
        }
    }

    /// `Q` at `t` (Horner): `(x, y)`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn at(&self, t: __m512d) -> [__m512d; 2] {
        let point = |[a, b, c, d]: [__m512d; 4]| {
            _mm512_fmadd_pd(_mm512_fmadd_pd(_mm512_fmadd_pd(a, t, b), t, c), t, d)
        };
        [point(self.point[0]), point(self.point[1])]
    }

    /// `chord_bound_holds` for eight pieces from `ta` to `tb` with chords `(cx, cy)`: the
    /// lanes that pass. The division-free bound `q(A + 2B/(3√3))` (as
    /// `avx2::Poly4::test4`) and (`refine`, where the bound fails in a lane on its
    /// chord) the largest distance itself, without a division or an exact square root: `q·g(x*)` for `g(x) = (1 - x²)(A + Bx)`
    /// with `A = |α|`, `B = |β|√q`, `q = h²/4` (`|(q - s²)(α + βs)|` at `s = x√q`), whose
    /// maximum on `[0, 1]` is at `x* = B/D`, `D = A + √(A² + 3B²)`, where
    /// `g = (D² - B²)(AD + B²)/D³`. The root is from the 14-bit estimate (relative error
    /// `δ < 2⁻¹⁴`): `D` is then off by at most `δD`, `x` by at most `0.578δ`, and as
    /// `g'(x*) = 0` and `|g''| ≤ 6B + 2A`, `g` by at most `(3B + A)·0.334δ² < (3B +
    /// A)·1.25·10⁻⁹`; the test adds `2·10⁻⁹ (3B + A)` and a relative `2⁻⁴⁰` for the
    /// rounding, and compares squares: `q²(P + mD³)² < τ²|c|² D⁶`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn test8(
        &self,
        ta: __m512d,
        tb: __m512d,
        cx: __m512d,
        cy: __m512d,
        tol2: __m512d,
        refine: bool,
    ) -> __mmask8 {
        let splat = _mm512_set1_pd;
        let abs = _mm512_abs_pd;
        let [[ax, bx, ..], [ay, by, ..]] = self.point;
        let h = _mm512_sub_pd(tb, ta);
        let tm = _mm512_mul_pd(splat(0.5), _mm512_add_pd(ta, tb));
        // W = Q''(tm)/2 = b + 3a tm.
        let wx = _mm512_fmadd_pd(self.a3[0], tm, bx);
        let wy = _mm512_fmadd_pd(self.a3[1], tm, by);
        let l2 = _mm512_fmadd_pd(cx, cx, _mm512_mul_pd(cy, cy));
        let cross = |vx, vy| abs(_mm512_fmsub_pd(vx, cy, _mm512_mul_pd(vy, cx)));
        let dot = |vx, vy| abs(_mm512_fmadd_pd(vx, cx, _mm512_mul_pd(vy, cy)));
        let (alpha, beta) = (cross(wx, wy), cross(ax, ay));
        let h2 = _mm512_mul_pd(h, h);
        let off = _mm512_mul_pd(
            h2,
            _mm512_fmadd_pd(
                _mm512_mul_pd(h, splat(CUBIC_TERM)),
                beta,
                _mm512_mul_pd(splat(0.25), alpha),
            ),
        );
        let along = _mm512_mul_pd(
            h2,
            _mm512_fmadd_pd(_mm512_mul_pd(splat(0.5), h), dot(ax, ay), dot(wx, wy)),
        );
        let rhs = _mm512_mul_pd(tol2, l2);
        let valid = _mm512_cmp_pd_mask(along, l2, _CMP_LT_OQ)
            & _mm512_cmp_pd_mask(rhs, splat(BOUND_FLOOR), _CMP_GE_OQ);
        let cheap = _mm512_cmp_pd_mask(_mm512_mul_pd(off, off), rhs, _CMP_LT_OQ);
        if !refine || valid & !cheap == 0 {
            return valid & cheap;
        }
        // The largest distance (see above); A = B = 0 gives NaN, which fails here and
        // passes the bound.
        let q = _mm512_mul_pd(splat(0.25), h2);
        let (a, b) = (alpha, _mm512_mul_pd(beta, _mm512_mul_pd(splat(0.5), h)));
        let b2 = _mm512_mul_pd(b, b);
        let m = _mm512_fmadd_pd(a, a, _mm512_mul_pd(splat(3.0), b2));
        let d = _mm512_fmadd_pd(m, _mm512_rsqrt14_pd(m), a);
        let d2 = _mm512_mul_pd(d, d);
        let d3 = _mm512_mul_pd(d2, d);
        let p = _mm512_mul_pd(_mm512_sub_pd(d2, b2), _mm512_fmadd_pd(a, d, b2));
        let margin = _mm512_mul_pd(_mm512_fmadd_pd(splat(3.0), b, a), splat(2e-9));
        let lhs = _mm512_mul_pd(
            _mm512_mul_pd(q, _mm512_fmadd_pd(margin, d3, p)),
            splat(1.0 + 1.0 / (1u64 << 40) as f64),
        );
        let exact = _mm512_cmp_pd_mask(
            _mm512_mul_pd(lhs, lhs),
            _mm512_mul_pd(rhs, _mm512_mul_pd(d3, d3)),
            _CMP_LT_OQ,
        );
        valid & (cheap | exact)
    }
}
