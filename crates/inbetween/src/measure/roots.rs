//! Real roots of scalar polynomials on an interval.
//!
//! The method is derivative isolation: the roots of `p'` split `[lo, hi]` into pieces on
//! which `p` is monotone, so each piece holds at most one root, found by safeguarded
//! Newton iteration inside a shrinking bracket. It needs no closed-form cubic or quartic
//! formula (and none of their cancellation), works for any degree, and also reports
//! roots of even multiplicity (where `p` touches zero at a critical point).

use crate::vector::Scalar;

/// The real roots of `Σ cₖ xᵏ` (ascending coefficients) in `[lo, hi]`, sorted, each
/// accurate to a few ulps. Returns an empty list for the zero polynomial (every point is
/// a root; callers treat that case themselves) and for an empty interval.
///
/// ```
/// use inbetween::measure::roots::roots_in;
/// // (x - 0.25)(x - 0.5)(x - 2) = x³ - 2.75x² + 1.625x - 0.25
/// let r = roots_in(&[-0.25f64, 1.625, -2.75, 1.0], 0.0, 1.0);
/// assert_eq!(r.len(), 2);
/// assert!((r[0] - 0.25).abs() < 1e-15 && (r[1] - 0.5).abs() < 1e-15);
/// ```
pub fn roots_in<S: Scalar>(coeffs: &[S], lo: S, hi: S) -> Vec<S> {
    let mut out = Vec::new();
    if !(lo <= hi) {
        return out;
    }
    let degree = match coeffs.iter().rposition(|&c| c != S::ZERO) {
        Some(d) => d,
        None => return out,
    };
    let coeffs = &coeffs[..=degree];
    match degree {
        0 => {}
        1 => {
            let r = -coeffs[0] / coeffs[1];
            if r >= lo && r <= hi {
                out.push(r);
            }
        }
        _ => {
            let deriv: Vec<S> = coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, &c)| c * S::from_usize(k))
                .collect();
            let mut knots = vec![lo];
            knots.extend(roots_in(&deriv, lo, hi));
            knots.push(hi);
            let mut prev_val = eval(coeffs, lo);
            for w in knots.windows(2) {
                let (a, b) = (w[0], w[1]);
                let fa = prev_val;
                let fb = eval(coeffs, b);
                prev_val = fb;
                if is_zero(coeffs, a, fa) {
                    push_unique(&mut out, a);
                } else if fa.signum() != fb.signum() && !is_zero(coeffs, b, fb) {
                    push_unique(&mut out, solve_monotone(coeffs, &deriv, a, b, fa));
                }
            }
            if is_zero(coeffs, hi, prev_val) {
                push_unique(&mut out, hi);
            }
        }
    }
    out
}

/// Horner evaluation of `Σ cₖ xᵏ`.
#[inline]
pub fn eval<S: Scalar>(coeffs: &[S], x: S) -> S {
    coeffs.iter().rev().fold(S::ZERO, |acc, &c| acc * x + c)
}

/// `|p(x)|` below the rounding error bound of Horner's rule at `x`.
fn is_zero<S: Scalar>(coeffs: &[S], x: S, value: S) -> bool {
    let ax = x.abs();
    let bound = coeffs.iter().rev().fold(S::ZERO, |acc, &c| acc * ax + c.abs());
    value.abs() <= bound * S::epsilon() * S::from_usize(2 * coeffs.len())
}

fn push_unique<S: Scalar>(out: &mut Vec<S>, r: S) {
    if out.last().is_none_or(|&last| r > last) {
        out.push(r);
    }
}

/// The single root of a polynomial monotone on `[a, b]` with `p(a) = fa` and a sign
/// change across the interval.
fn solve_monotone<S: Scalar>(coeffs: &[S], deriv: &[S], mut a: S, mut b: S, fa: S) -> S {
    let sign_a = fa.signum();
    let half = S::from_f64(0.5);
    let mut x = a + (b - a) * half;
    for _ in 0..200 {
        let fx = eval(coeffs, x);
        if fx == S::ZERO {
            return x;
        }
        if fx.signum() == sign_a {
            a = x;
        } else {
            b = x;
        }
        let mid = a + (b - a) * half;
        if !(mid > a && mid < b) {
            // The bracket is down to adjacent floats.
            return if eval(coeffs, a).abs() <= eval(coeffs, b).abs() {
                a
            } else {
                b
            };
        }
        let dfx = eval(deriv, x);
        let newton = x - fx / dfx;
        x = if newton > a && newton < b && newton.is_finite() {
            newton
        } else {
            mid
        };
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(roots: &[f64]) -> Vec<f64> {
        let mut c = vec![1.0];
        for &r in roots {
            let mut next = vec![0.0; c.len() + 1];
            for (k, &ck) in c.iter().enumerate() {
                next[k + 1] += ck;
                next[k] -= r * ck;
            }
            c = next;
        }
        c
    }

    #[test]
    fn finds_all_simple_roots_of_degree_six() {
        let roots = [0.05, 0.2, 0.33, 0.5, 0.71, 0.97];
        let found = roots_in(&from_roots(&roots), 0.0, 1.0);
        assert_eq!(found.len(), 6, "{found:?}");
        for (f, r) in found.iter().zip(roots) {
            assert!((f - r).abs() < 1e-12, "{f} vs {r}");
        }
    }

    #[test]
    fn double_root_is_reported_once() {
        let found = roots_in(&from_roots(&[0.5, 0.5, 0.9]), 0.0, 1.0);
        assert_eq!(found.len(), 2, "{found:?}");
        assert!((found[0] - 0.5).abs() < 1e-7);
        assert!((found[1] - 0.9).abs() < 1e-12);
    }

    #[test]
    fn roots_at_the_ends_and_degenerate_leading_terms() {
        let found = roots_in(&from_roots(&[0.0, 1.0]), 0.0, 1.0);
        assert_eq!(found, vec![0.0, 1.0]);
        // A "cubic" with a vanishing leading coefficient is a quadratic.
        assert_eq!(roots_in(&[-0.25, 0.0, 1.0, 0.0], 0.0, 1.0), vec![0.5]);
        assert!(roots_in(&[0.0, 0.0], 0.0, 1.0).is_empty());
        assert!(roots_in(&[1.0, 0.0, 1.0], -5.0, 5.0).is_empty());
    }
}
