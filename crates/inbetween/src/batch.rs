//! Batch evaluation: many points along cubic curves into a slice.
//!
//! Drawing and baking evaluate the same curve at many equally spaced parameters. Three
//! strategies, all over [`CubicPoly`] (the power form every cubic family converts to):
//!
//! * [`eval_uniform`]: Horner's rule at each `uᵢ = i/(n-1)`; every point independent,
//!   so the loop vectorises across points and the error stays at a few ulps.
//! * [`forward_difference`]: the course's forward differencing, three additions per
//!   component per point. To keep additions independent (for instruction-level
//!   parallelism) and bound error growth, it runs [`LANES`] interleaved difference
//!   chains, each restarted exactly from the polynomial.
//! * [`eval_uniform_many`]: many curves at once, with runtime dispatch to AVX2 code
//!   on x86-64 processors that have it.
//!
//! Benchmarks against kurbo and bevy are in `BENCHMARKS.md`.

use crate::curve::Curve;
use crate::curves::CubicPoly;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// Number of interleaved difference chains in [`forward_difference`] (fits the 16
/// SSE2 registers of the default x86-64 target).
pub const LANES: usize = 4;

/// Chains used by the AVX2 path of [`forward_difference_many`] (twice as wide registers).
pub const AVX2_LANES: usize = 8;

/// Writes `Q(uᵢ)` for `uᵢ = i / (n - 1)`, `i = 0..n`, `n = out.len()`, into `out`
/// (`n = 1` writes `Q(0)`). The last point is exactly `Q(1)`'s Horner value.
///
/// ```
/// use inbetween::{batch, CubicPoly, Curve};
/// let q = CubicPoly::new(-5.0f64, 8.0, -3.0, 3.0);
/// let mut out = [0.0f64; 11];
/// batch::eval_uniform(&q, &mut out);
/// assert!((out[3] - 2.685).abs() < 1e-14);
/// ```
#[inline(always)]
pub fn eval_uniform<P: Vector>(q: &CubicPoly<P>, out: &mut [P]) {
    let n = out.len();
    let step = P::Scalar::ONE / P::Scalar::from_usize(n.saturating_sub(1).max(1));
    let CubicPoly { a, b, c, d } = *q;
    for (i, o) in out.iter_mut().enumerate() {
        let u = P::Scalar::from_usize(i) * step;
        *o = ((a * u + b) * u + c) * u + d;
    }
    if n > 1 {
        out[n - 1] = q.eval(P::Scalar::ONE);
    }
}

/// Forward differencing of a cubic at `n = out.len()` equal steps over `[0, 1]`.
///
/// For step `h`, `Q(u + h) = Q(u) + Δ₁`, with `Δ₁ = a h³ + b h² + c h`,
/// `Δ₂ = 6a h³ + 2b h²` and `Δ₃ = 6a h³` updated by additions only. Runs
/// [`LANES`] chains with step `LANES·h` starting at `Q(0), Q(h), ...`, so the rounding
/// error grows over `n / LANES` steps instead of `n` (about `(n/LANES)³ ε` of the
/// coefficient scale in the worst case; below `1e-12` relative for `n ≤ 1000` in `f64`).
///
/// ```
/// use inbetween::{batch, CubicPoly, Curve};
/// let q = CubicPoly::new(1.0f64, -2.0, 0.5, 3.0);
/// let mut fd = vec![0.0f64; 64];
/// batch::forward_difference(&q, &mut fd);
/// for (i, p) in fd.iter().enumerate() {
///     assert!((p - q.eval(i as f64 / 63.0)).abs() < 1e-13);
/// }
/// ```
#[inline(always)]
pub fn forward_difference<P: Vector>(q: &CubicPoly<P>, out: &mut [P]) {
    forward_difference_chains::<P, LANES>(q, out);
}

/// [`forward_difference`] with `L` interleaved chains.
#[inline(always)]
fn forward_difference_chains<P: Vector, const L: usize>(q: &CubicPoly<P>, out: &mut [P]) {
    const { assert!(L > 0) };
    let n = out.len();
    if n < 2 * L {
        eval_uniform(q, out);
        return;
    }
    let h = P::Scalar::ONE / P::Scalar::from_usize(n - 1);
    let big = h * P::Scalar::from_usize(L);
    let (h2, h3) = (big * big, big * big * big);
    let six = P::Scalar::from_f64(6.0);
    let two = P::Scalar::from_f64(2.0);
    let three = P::Scalar::from_f64(3.0);
    let d3 = q.a * (six * h3);
    let mut p = [P::ZERO; L];
    let mut d1 = [P::ZERO; L];
    let mut d2 = [P::ZERO; L];
    for lane in 0..L {
        let u = P::Scalar::from_usize(lane) * h;
        // Differences of Q at u with step H: exact Taylor expansion of the cubic.
        let q1 = (q.a * (three * u) + q.b * two) * u + q.c; // Q'(u)
        let q2 = q.a * (six * u) + q.b * two; // Q''(u)
        p[lane] = q.eval(u);
        d1[lane] = q1 * big + q2 * (h2 / two) + q.a * h3;
        d2[lane] = q2 * h2 + d3;
    }
    let full = n / L;
    for chunk in out[..full * L].chunks_exact_mut(L) {
        chunk.copy_from_slice(&p);
        for lane in 0..L {
            p[lane] += d1[lane];
            d1[lane] += d2[lane];
            d2[lane] += d3;
        }
    }
    for (lane, o) in out[full * L..].iter_mut().enumerate() {
        *o = p[lane];
    }
    out[n - 1] = q.eval(P::Scalar::ONE);
}

/// Evaluates every curve at `points_per_curve` equal steps: curve `k`'s points go to
/// `out[k * points_per_curve ..][.. points_per_curve]`.
///
/// Uses Horner per point ([`eval_uniform`]); on x86-64 with AVX2 it runs a copy of the
/// same loop compiled for AVX2, chosen at run time (results are identical: no fused
/// multiply-add is introduced).
///
/// # Panics
/// If `out.len() != curves.len() * points_per_curve`.
pub fn eval_uniform_many<P: Vector>(curves: &[CubicPoly<P>], points_per_curve: usize, out: &mut [P]) {
    many(curves, points_per_curve, out, Method::Horner);
}

/// Forward differencing of every curve at `points_per_curve` equal steps (see
/// [`forward_difference`]); curve `k`'s points go to
/// `out[k * points_per_curve ..][.. points_per_curve]`. Dispatches at run time to a copy
/// compiled for AVX2 where the processor has it, which runs [`AVX2_LANES`] chains
/// (results then differ from [`forward_difference`] by rounding only).
///
/// # Panics
/// If `out.len() != curves.len() * points_per_curve`.
pub fn forward_difference_many<P: Vector>(curves: &[CubicPoly<P>], points_per_curve: usize, out: &mut [P]) {
    many(curves, points_per_curve, out, Method::ForwardDifference);
}

/// How the `_many` functions evaluate each curve.
#[derive(Clone, Copy)]
enum Method {
    Horner,
    ForwardDifference,
}

/// Checks the output length and dispatches to AVX2 code where the processor has it.
fn many<P: Vector>(curves: &[CubicPoly<P>], m: usize, out: &mut [P], method: Method) {
    assert_eq!(out.len(), curves.len() * m, "output slice has the wrong length");
    if m == 0 {
        return;
    }
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { many_avx2(curves, m, out, method) };
            return;
        }
    }
    many_with::<P, LANES>(curves, m, out, method);
}

#[inline(always)]
fn many_with<P: Vector, const L: usize>(curves: &[CubicPoly<P>], m: usize, out: &mut [P], method: Method) {
    for (q, chunk) in curves.iter().zip(out.chunks_exact_mut(m)) {
        match method {
            Method::Horner => eval_uniform(q, chunk),
            Method::ForwardDifference => forward_difference_chains::<P, L>(q, chunk),
        }
    }
}

/// The same loops compiled for AVX2 (wider registers, so more difference chains).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn many_avx2<P: Vector>(curves: &[CubicPoly<P>], m: usize, out: &mut [P], method: Method) {
    many_with::<P, AVX2_LANES>(curves, m, out, method);
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec2, Vec2};

    #[test]
    fn all_strategies_agree() {
        let q = CubicPoly::new(
            DVec2::new(-5.0, 1.0),
            DVec2::new(8.0, -2.0),
            DVec2::new(-3.0, 0.5),
            DVec2::new(3.0, 1.0),
        );
        for n in [1, 2, 3, 7, 8, 9, 64, 65, 1000] {
            let mut h = vec![DVec2::ZERO; n];
            let mut f = vec![DVec2::ZERO; n];
            let mut wide = vec![DVec2::ZERO; n];
            eval_uniform(&q, &mut h);
            forward_difference(&q, &mut f);
            forward_difference_many(std::slice::from_ref(&q), n, &mut wide);
            for i in 0..n {
                let u = if n == 1 { 0.0 } else { i as f64 / (n - 1) as f64 };
                let exact = q.eval(u);
                assert!((h[i] - exact).length() < 1e-13, "horner n={n} i={i}");
                assert!(
                    (f[i] - exact).length() < 1e-11,
                    "fd n={n} i={i}: {} vs {}",
                    f[i],
                    exact
                );
                assert!((wide[i] - exact).length() < 1e-11, "fd many n={n} i={i}");
            }
        }
    }

    #[test]
    fn many_curves_match_one_at_a_time() {
        let curves: Vec<CubicPoly<Vec2>> = (0..5)
            .map(|k| {
                let k = k as f32;
                CubicPoly::new(
                    Vec2::new(k, 1.0),
                    Vec2::new(-k, 2.0),
                    Vec2::new(0.5, k),
                    Vec2::new(k * k, 0.0),
                )
            })
            .collect();
        let mut out = vec![Vec2::ZERO; 5 * 17];
        let mut fd = vec![Vec2::ZERO; 5 * 17];
        eval_uniform_many(&curves, 17, &mut out);
        forward_difference_many(&curves, 17, &mut fd);
        for (k, q) in curves.iter().enumerate() {
            let mut one = vec![Vec2::ZERO; 17];
            eval_uniform(q, &mut one);
            assert_eq!(&out[k * 17..(k + 1) * 17], &one[..]);
            forward_difference(q, &mut one);
            for (a, b) in fd[k * 17..(k + 1) * 17].iter().zip(&one) {
                assert!((*a - *b).length() <= 1e-5 * (1.0 + b.length()), "{a} vs {b}");
            }
        }
    }
}
