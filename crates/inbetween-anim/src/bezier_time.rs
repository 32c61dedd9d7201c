//! The time solve of a Bezier segment: the `u ∈ [0, 1]` where the segment's monotone
//! time cubic `X(u)` reaches the normalised time `s`.
//!
//! A [`TimeMap`] is built once per segment. It splits `s ∈ [0, 1]` into `M` equal cells
//! (`M` = 1, 2, 4, …, 32, the fewest that serve) and stores, per cell, the cubic through
//! the exact `u(s)` at the cell's ends and thirds: the start for one Newton step
//!
//! ```text
//! u₁ = u₀ − (X(u₀) − s) / X'(u₀).
//! ```
//!
//! Each cell carries a proof, made when the map is built, that this one step lands within
//! the tolerance in time: with `ρ` a bound on the start's residual `|X(g(r)) − s(r)|`
//! (the degree-9 composition in Bernstein form, its largest coefficient), `m` and `M'`
//! the least and greatest `X'` and `K` the greatest `|X''|` on an interval `U` shown to
//! hold every start and every solution of the cell, the start is within `e = ρ / m` of
//! the solution and Newton's error formula gives
//!
//! ```text
//! |X(u₁) − s| ≤ M' · K e² / (2m)   (plus rounding slack).
//! ```
//!
//! Sampling is then one table lookup, one cubic, one Newton step and no test. A cell
//! without a proof (next to a point where `X'` vanishes, or for a tolerance below
//! rounding) is marked, and its samples take the bracketed Newton solve of
//! [`crate::easing`] instead, which always converges.

use crate::easing::{solve_monotone_cubic, solve_monotone_cubic_from};

/// The prepared inverse of a monotone time cubic (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TimeMap {
    /// `X(u) = ((x3 u + x2) u + x1) u` (power form, `X(0) = 0`, `X(1) = 1`).
    x: [f64; 4],
    /// `2 x2` and `3 x3`, for the slope `X'(u) = x1 + 2 x2 u + 3 x3 u²`.
    twice_x2: f64,
    thrice_x3: f64,
    /// The number of cells, as a float for the index computation.
    cells_f: f64,
    /// Per cell, the power coefficients of the start `u₀(r)` in the cell's own
    /// `r ∈ [0, 1]`; `NaN` in the first coefficient marks a cell without a proof.
    cells: Box<[[f64; 4]]>,
    /// The residual allowed, in `s`.
    tol: f64,
}

/// The cell counts tried, fewest first.
const CELL_COUNTS: [usize; 6] = [1, 2, 4, 8, 16, 32];

impl TimeMap {
    /// The map for the time cubic with Bernstein coefficients `0, x1, x2, 1` (monotone),
    /// solved to `tol` in `s`.
    pub(crate) fn new(x1: f64, x2: f64, tol: f64) -> Self {
        let x = [0.0, 3.0 * x1, 3.0 * (x2 - 2.0 * x1), 1.0 + 3.0 * (x1 - x2)];
        let mut best: Option<(f64, Box<[[f64; 4]]>)> = None;
        for m in CELL_COUNTS {
            // Below the largest count, the first cell without a proof rules the count out.
            let Some(cells) = build_cells(&x, x1, x2, m, tol, m < CELL_COUNTS[CELL_COUNTS.len() - 1]) else {
                continue;
            };
            // The share of the time range left to the bracketed solve.
            let unproven = cells.iter().filter(|c| c[0].is_nan()).count() as f64 / m as f64;
            if best.as_ref().is_none_or(|(u, _)| unproven < *u) {
                best = Some((unproven, cells));
            }
            if unproven == 0.0 {
                break;
            }
        }
        let (_, cells) = best.expect("the largest cell count always gives cells");
        TimeMap {
            x,
            twice_x2: 2.0 * x[2],
            thrice_x3: 3.0 * x[3],
            cells_f: cells.len() as f64,
            cells,
            tol,
        }
    }

    /// The `u` where `X(u) = s` to the map's tolerance (`0` for `s ≤ 0` or NaN, `1` for
    /// `s ≥ 1`).
    #[inline]
    pub(crate) fn solve(&self, s: f64) -> f64 {
        if !(s > 0.0) {
            return 0.0;
        }
        if !(s < 1.0) {
            return 1.0;
        }
        // The cell count is a power of two, so `s · M` is exact and below `M`.
        let scaled = s * self.cells_f;
        let j = scaled as usize;
        let r = scaled - j as f64;
        let c = &self.cells[j];
        if c[0].is_nan() {
            return self.solve_bracketed(s);
        }
        // Estrin's scheme throughout: shorter dependency chains than Horner, so that
        // consecutive samples overlap. The proof covers the unclamped start.
        let x = &self.x;
        let r2 = r * r;
        let u0 = (c[0] + c[1] * r) + (c[2] + c[3] * r) * r2;
        let u2 = u0 * u0;
        let f = (x[1] * u0 - s) + (x[2] + x[3] * u0) * u2;
        let d = (x[1] + self.twice_x2 * u0) + self.thrice_x3 * u2;
        (u0 - f / d).clamp(0.0, 1.0)
    }

    /// The bracketed Newton solve (always converges), for cells without a proof.
    #[cold]
    fn solve_bracketed(&self, s: f64) -> f64 {
        let b1 = self.x[1] / 3.0;
        // Half the tolerance, so that rounding in its own residual test cannot cross it.
        solve_monotone_cubic_from(0.0, b1, self.x[2] / 3.0 + 2.0 * b1, 1.0, s, 0.5 * self.tol, s)
    }

    /// How many cells the map uses and how many of them lack a proof (for tests).
    #[cfg(test)]
    fn census(&self) -> (usize, usize) {
        let unproven = self.cells.iter().filter(|c| c[0].is_nan()).count();
        (self.cells.len(), unproven)
    }
}

/// The `m` cells of the map for `X` (power form `x`, Bernstein inner points `x1`, `x2`);
/// `None` when `all_or_nothing` and a cell has no proof, else such cells marked `NaN`.
fn build_cells(
    x: &[f64; 4],
    x1: f64,
    x2: f64,
    m: usize,
    tol: f64,
    all_or_nothing: bool,
) -> Option<Box<[[f64; 4]]>> {
    // Accurate to about 1e-14: the proof is about the cubic through whatever these are.
    let solve = |s: f64| solve_monotone_cubic(0.0, x1, x2, 1.0, s, 1e-14);
    (0..m)
        .map(|j| {
            let at = |r: f64| (j as f64 + r) / m as f64;
            let u = CHEBYSHEV.map(|r| solve(at(r)));
            let c = cubic_through(&CHEBYSHEV, &u);
            let ends = (solve(at(0.0)), solve(at(1.0)));
            if proves_one_step(x, &c, ends, j, m, tol) {
                Some(c)
            } else if all_or_nothing {
                None
            } else {
                Some([f64::NAN; 4])
            }
        })
        .collect()
}

/// The Chebyshev points of `[0, 1]` for a cubic, `(1 − cos((2k + 1)π/8)) / 2`: the
/// interpolation nodes that make the worst error smallest.
const CHEBYSHEV: [f64; 4] = [
    0.038060233744356624,
    0.30865828381745514,
    0.6913417161825449,
    0.9619397662556434,
];

/// The power coefficients of the cubic through `(r[k], u[k])`: Newton's divided
/// differences, expanded.
fn cubic_through(r: &[f64; 4], u: &[f64; 4]) -> [f64; 4] {
    let mut d = *u;
    for level in 1..4 {
        for k in (level..4).rev() {
            d[k] = (d[k] - d[k - 1]) / (r[k] - r[k - level]);
        }
    }
    // Horner on the Newton form: c ← c·(t − r_k) + d_k, from the innermost term out.
    let mut c = [0.0; 4];
    for k in (0..4).rev() {
        let mut next = [0.0; 4];
        for i in 0..4 {
            if i + 1 < 4 {
                next[i + 1] += c[i];
            }
            next[i] -= c[i] * r[k];
        }
        next[0] += d[k];
        c = next;
    }
    c
}

/// Whether one Newton step from the start `c` (power form in the cell's `r`) provably
/// lands within `tol` of `X(u) = s` for every `s` of cell `j` of `m` (see the module
/// docs for the argument); `ends` are the solutions at the cell's ends.
fn proves_one_step(x: &[f64; 4], c: &[f64; 4], ends: (f64, f64), j: usize, m: usize, tol: f64) -> bool {
    let (s_lo, s_hi) = (j as f64 / m as f64, (j + 1) as f64 / m as f64);
    let eval = |u: f64| ((x[3] * u + x[2]) * u + x[1]) * u;
    let slope = |u: f64| (3.0 * x[3] * u + 2.0 * x[2]) * u + x[1];
    let bend = |u: f64| 6.0 * x[3] * u + 2.0 * x[2];
    // U: the starts' hull, widened to bracket the solutions of the cell's ends.
    let start = bernstein(c);
    let (mut lo, mut hi) = start
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    lo = lo.min(0.0f64.max(ends.0 - 1e-9));
    hi = hi.max(1.0f64.min(ends.1 + 1e-9));
    if lo < -0.5 || hi > 1.5 {
        return false;
    }
    // X is increasing on U (checked below through m > 0), so U holds u(s) for the whole
    // cell when it reaches below s_lo and above s_hi (or the curve's own ends).
    let slack = 1e-15;
    let brackets_low = lo <= 0.0 || eval(lo) <= s_lo - slack;
    let brackets_high = hi >= 1.0 || eval(hi) >= s_hi + slack;
    if !(brackets_low && brackets_high) {
        return false;
    }
    // The least and greatest slope on U (a quadratic: its ends and its vertex).
    let (mut least, mut greatest) = (slope(lo).min(slope(hi)), slope(lo).max(slope(hi)));
    if x[3] != 0.0 {
        let vertex = -x[2] / (3.0 * x[3]);
        if vertex > lo && vertex < hi {
            least = least.min(slope(vertex));
            greatest = greatest.max(slope(vertex));
        }
    }
    if !(least > 0.0) {
        return false;
    }
    let curvature = bend(lo).abs().max(bend(hi).abs());
    // ρ: the residual of the start, X(g(r)) − s(r), a degree-9 polynomial in r.
    let g2: [f64; 7] = multiply(c, c);
    let g3: [f64; 10] = multiply(&g2, c);
    let mut residual = [0.0; 10];
    for (k, r) in residual.iter_mut().enumerate() {
        let at = |p: &[f64]| p.get(k).copied().unwrap_or(0.0);
        *r = x[1] * at(c) + x[2] * at(&g2) + x[3] * at(&g3);
    }
    residual[0] -= s_lo;
    residual[1] -= s_hi - s_lo;
    let size: f64 = residual.iter().map(|v| v.abs()).sum();
    let rho = (0..PIECES)
        .map(|k| {
            let piece = shifted(&residual, k as f64 / PIECES as f64, 1.0 / PIECES as f64);
            bernstein(&piece).iter().fold(0.0f64, |a, v| a.max(v.abs()))
        })
        .fold(0.0f64, f64::max)
        + 1e-15 * (1.0 + size);
    let e = rho / least;

    // The step's own rounding: the residual evaluated to a few ulps of its terms, then
    // divided, and the new u rounded.
    let terms = 1.0 + x[1].abs() + x[2].abs() + x[3].abs();
    let rounding = 4e-16 * terms / least + 2.3e-16;
    let bound = greatest * (curvature * e * e / (2.0 * least) + rounding);

    bound <= tol
}

/// The pieces of a cell on which the start's residual is bounded (the Bernstein bound
/// tightens quadratically with the piece width).
const PIECES: usize = 8;

/// The power coefficients in `t` of `p(a + w t)`.
fn shifted<const N: usize>(p: &[f64; N], a: f64, w: f64) -> [f64; N] {
    // Horner in polynomials: q ← q·(a + w t) + p_k.
    let mut q = [0.0; N];
    for &c in p.iter().rev() {
        for i in (0..N).rev() {
            let lower = if i > 0 { q[i - 1] } else { 0.0 };
            q[i] = q[i] * a + lower * w;
        }
        q[0] += c;
    }
    q
}

/// The product of two polynomials in power form (`R = N + M − 1` coefficients).
fn multiply<const N: usize, const M: usize, const R: usize>(a: &[f64; N], b: &[f64; M]) -> [f64; R] {
    let mut out = [0.0; R];
    for (i, &p) in a.iter().enumerate() {
        for (k, &q) in b.iter().enumerate() {
            out[i + k] += p * q;
        }
    }
    out
}

/// Pascal's triangle to row 9 (the highest degree converted).
const PASCAL: [[f64; 10]; 10] = {
    let mut t = [[0.0; 10]; 10];
    let mut k = 0;
    while k < 10 {
        t[k][0] = 1.0;
        let mut i = 1;
        while i <= k {
            t[k][i] = t[k - 1][i - 1] + t[k - 1][i];
            i += 1;
        }
        k += 1;
    }
    t
};

/// The Bernstein coefficients on `[0, 1]` of a polynomial in power form (degree
/// `N − 1 ≤ 9`): `b_k = Σ_{i ≤ k} C(k, i) / C(n, i) · a_i`.
fn bernstein<const N: usize>(a: &[f64; N]) -> [f64; N] {
    let n = N - 1;
    let mut scaled = [0.0; N];
    for i in 0..N {
        scaled[i] = a[i] / PASCAL[n][i];
    }
    let mut b = [0.0; N];
    for k in 0..N {
        for i in 0..=k {
            b[k] += PASCAL[k][i] * scaled[i];
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic stream of numbers in `[0, 1)`.
    fn stream(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn residual(map: &TimeMap, u: f64, s: f64) -> f64 {
        let x = &map.x;
        (((x[3] * u + x[2]) * u + x[1]) * u - s).abs()
    }

    #[test]
    fn every_sample_meets_the_tolerance() {
        let mut next = stream(7);
        let mut worst = 0.0f64;
        for case in 0..500 {
            // Monotone inner points: x1, x2 in [0, 1] (and some at the edges, where X'
            // vanishes at an end).
            let (mut x1, mut x2) = (next(), next());
            if case % 10 == 0 {
                x1 = 0.0;
            }
            if case % 10 == 1 {
                x2 = 1.0;
            }
            let tol = 1e-12;
            let map = TimeMap::new(x1, x2, tol);
            for k in 0..=500 {
                let s = k as f64 / 500.0 + (next() - 0.5) * 1e-3;
                let u = map.solve(s);
                assert!((0.0..=1.0).contains(&u));
                let want = s.clamp(0.0, 1.0);
                let r = residual(&map, u, want);
                worst = worst.max(r / tol);
                assert!(r <= tol, "x1 {x1}, x2 {x2}, s {s}: residual {r}");
            }
        }
        assert!(worst <= 1.0);
    }

    #[test]
    fn ordinary_segments_rarely_fall_back() {
        // Blender's automatic handles reach 0.39 of the neighbouring intervals in time:
        // inner points near 0.39 and 0.61 for even keys, spread by uneven ones.
        let mut next = stream(11);
        let mut share = 0.0;
        let count = 400;
        for _ in 0..count {
            let (x1, x2) = (0.1 + 0.4 * next(), 0.5 + 0.4 * next());
            let (cells, unproven) = TimeMap::new(x1, x2, 1e-12).census();
            assert!(cells <= 32);
            share += unproven as f64 / cells as f64 / count as f64;
        }
        eprintln!("share of time left to the bracketed solve: {share:.4}");
        assert!(share < 0.03, "{share}");
        // Even keys: proven everywhere with 8 cells; uniform time (a linear X): 1 cell.
        assert_eq!(TimeMap::new(0.39, 0.61, 1e-12).census(), (8, 0));
        assert_eq!(TimeMap::new(1.0 / 3.0, 2.0 / 3.0, 1e-12).census(), (1, 0));
    }

    #[test]
    fn flat_spots_fall_back_and_still_converge() {
        // X'(0) = 0 and X'(1) = 0: u(s) has infinite slope at both ends.
        let map = TimeMap::new(0.0, 1.0, 1e-12);
        let (_, unproven) = map.census();
        assert!(unproven > 0);
        for k in 0..=1000 {
            let s = k as f64 / 1000.0;
            assert!(residual(&map, map.solve(s), s) <= 1e-12);
        }
        // The limited pair: the middle Bernstein coefficient of X' is −√(ab), so X'
        // touches zero inside.
        let (a, b) = (0.9f64, 0.9f64);
        let k = 1.0 / (a + b - (a * b).sqrt());
        let map = TimeMap::new(a * k, 1.0 - b * k, 1e-12);
        for k in 0..=1000 {
            let s = k as f64 / 1000.0;
            assert!(residual(&map, map.solve(s), s) <= 1e-12, "s {s}");
        }
    }

    #[test]
    fn bernstein_conversion_matches_the_definition() {
        // 1 + 2r − r³ on [0, 1]: Bernstein coefficients 1, 5/3, 7/3, 2.
        let b = bernstein(&[1.0, 2.0, 0.0, -1.0]);
        for (got, want) in b.iter().zip([1.0, 5.0 / 3.0, 7.0 / 3.0, 2.0]) {
            assert!((got - want).abs() < 1e-15);
        }
        let c = cubic_through(&CHEBYSHEV, &CHEBYSHEV.map(|r| r * r * r));
        for (got, want) in c.iter().zip([0.0, 0.0, 0.0, 1.0]) {
            assert!((got - want).abs() < 1e-14, "{c:?}");
        }
    }
}
