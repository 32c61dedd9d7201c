//! Bernstein polynomials, the basis of Bezier curves.
//!
//! `Bᵢ,ₙ(u) = C(n, i) uⁱ (1 - u)ⁿ⁻ⁱ` for `i = 0..=n`. On `[0, 1]` they are non-negative
//! and sum to one (partition of unity), which is why a Bezier curve stays inside the
//! convex hull of its control points.

use crate::vector::Scalar;

/// The Bernstein polynomial `Bᵢ,ₙ(u)` (zero when `i > n`).
///
/// ```
/// use inbetween::basis::bernstein::bernstein;
/// // B₁,₃(u) = 3u(1-u)²
/// assert!((bernstein(3, 1, 0.25f64) - 3.0 * 0.25 * 0.75 * 0.75).abs() < 1e-16);
/// ```
pub fn bernstein<S: Scalar>(n: usize, i: usize, u: S) -> S {
    if i > n {
        return S::ZERO;
    }
    super::binomial::<S>(n, i) * u.powi(i as i32) * (S::ONE - u).powi((n - i) as i32)
}

/// All `n + 1` Bernstein polynomials of degree `n` at `u`, written to `out[0..=n]`.
///
/// Uses the triangular recurrence `Bᵢ,ₖ = (1-u) Bᵢ,ₖ₋₁ + u Bᵢ₋₁,ₖ₋₁`, which costs
/// `O(n²)` but involves only convex combinations: every value is non-negative on
/// `[0, 1]` and the sum is one to rounding.
///
/// # Panics
/// If `out.len() < n + 1`.
pub fn bernstein_all<S: Scalar>(n: usize, u: S, out: &mut [S]) {
    let out = &mut out[..=n];
    let v = S::ONE - u;
    out[0] = S::ONE;
    for k in 1..=n {
        let mut saved = S::ZERO;
        for i in 0..k {
            let tmp = out[i];
            out[i] = saved + v * tmp;
            saved = u * tmp;
        }
        out[k] = saved;
    }
}

/// The derivative `B'ᵢ,ₙ(u) = n (Bᵢ₋₁,ₙ₋₁(u) - Bᵢ,ₙ₋₁(u))`.
pub fn bernstein_derivative<S: Scalar>(n: usize, i: usize, u: S) -> S {
    if n == 0 {
        return S::ZERO;
    }
    let left = if i == 0 {
        S::ZERO
    } else {
        bernstein(n - 1, i - 1, u)
    };
    S::from_usize(n) * (left - bernstein(n - 1, i, u))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recurrence_matches_closed_form() {
        let mut all = [0.0f64; 9];
        for n in 0..=8 {
            for step in 0..=20 {
                let u = step as f64 / 20.0;
                bernstein_all(n, u, &mut all);
                for i in 0..=n {
                    assert!((all[i] - bernstein(n, i, u)).abs() < 1e-15, "n={n} i={i} u={u}");
                }
            }
        }
    }

    #[test]
    fn derivative_matches_central_difference() {
        for n in 1..=7 {
            for i in 0..=n {
                for &u in &[0.1, 0.37, 0.5, 0.9] {
                    let h = 1e-5f64;
                    let fd = (bernstein(n, i, u + h) - bernstein(n, i, u - h)) / (2.0 * h);
                    assert!((bernstein_derivative(n, i, u) - fd).abs() < 1e-8);
                }
            }
        }
    }
}
