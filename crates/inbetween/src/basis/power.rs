//! The power (monomial) basis and exact conversion to and from the Bernstein basis.
//!
//! A degree-`n` Bezier curve `Σ Pⱼ Bⱼ,ₙ(u)` equals the polynomial `Σ cₖ uᵏ` with
//!
//! `cₖ = C(n, k) Σⱼ₌₀ᵏ (-1)ᵏ⁻ʲ C(k, j) Pⱼ`   (the k-th forward difference, scaled),
//!
//! and conversely `Pⱼ = Σₖ₌₀ʲ C(j, k) / C(n, k) · cₖ`. For the cubic this is the course's
//! `a = -P0+3P1-3P2+P3`, `b = 3P0-6P1+3P2`, `c = -3P0+3P1`, `d = P0`.
//!
//! Coefficients are stored in ascending order, `c[k]` multiplies `uᵏ`.

#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// Power-basis coefficients (ascending) of the Bezier curve with control points `points`.
///
/// ```
/// use inbetween::basis::power::bezier_to_power;
/// // P = (3, 2, 3, 1) → d = 3, c = -3, b = 6, a = -5... check against the course formula.
/// let p = [3.0f64, 2.0, 3.0, 1.0];
/// let c = bezier_to_power(&p);
/// assert_eq!(c, vec![p[0], -3.0 * p[0] + 3.0 * p[1], 3.0 * p[0] - 6.0 * p[1] + 3.0 * p[2],
///                    -p[0] + 3.0 * p[1] - 3.0 * p[2] + p[3]]);
/// ```
pub fn bezier_to_power<P: Vector>(points: &[P]) -> Vec<P> {
    let n = points.len().saturating_sub(1);
    // Forward differences Δᵏ P₀ computed in place; cₖ = C(n, k) Δᵏ P₀.
    let mut diff = points.to_vec();
    let mut coeffs = Vec::with_capacity(points.len());
    for k in 0..points.len() {
        coeffs.push(diff[0] * super::binomial::<P::Scalar>(n, k));
        for j in 0..diff.len().saturating_sub(k + 1) {
            diff[j] = diff[j + 1] - diff[j];
        }
    }
    coeffs
}

/// Control points of the Bezier curve equal to the polynomial `Σ cₖ uᵏ` (ascending
/// coefficients); the inverse of [`bezier_to_power`].
pub fn power_to_bezier<P: Vector>(coeffs: &[P]) -> Vec<P> {
    let n = coeffs.len().saturating_sub(1);
    (0..coeffs.len())
        .map(|j| {
            let mut p = P::ZERO;
            for (k, &c) in coeffs.iter().enumerate().take(j + 1) {
                let w = super::binomial::<P::Scalar>(j, k) / super::binomial::<P::Scalar>(n, k);
                p += c * w;
            }
            p
        })
        .collect()
}

/// Horner's rule: `Σ cₖ uᵏ` (ascending coefficients) as `(...(cₙ u + cₙ₋₁) u + ...) u + c₀`.
#[inline]
pub fn horner<P: Vector>(coeffs: &[P], u: P::Scalar) -> P {
    let mut acc = P::ZERO;
    for &c in coeffs.iter().rev() {
        acc = acc * u + c;
    }
    acc
}

/// Coefficients of the derivative `Σ k cₖ uᵏ⁻¹` (ascending); a constant gives `[0]`.
pub fn derivative_coeffs<P: Vector>(coeffs: &[P]) -> Vec<P> {
    if coeffs.len() <= 1 {
        return vec![P::ZERO];
    }
    coeffs
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, &c)| c * P::Scalar::from_usize(k))
        .collect()
}

/// The `order`-th derivative of `Σ cₖ uᵏ` at `u`, without allocating:
/// `Σₖ₌ₘ k!/(k-m)! cₖ uᵏ⁻ᵐ`.
pub fn horner_derivative<P: Vector>(coeffs: &[P], u: P::Scalar, order: usize) -> P {
    if order >= coeffs.len() {
        return P::ZERO;
    }
    let mut acc = P::ZERO;
    for k in (order..coeffs.len()).rev() {
        // falling factorial k (k-1) ... (k-order+1)
        let mut f = P::Scalar::ONE;
        for j in 0..order {
            f *= P::Scalar::from_usize(k - j);
        }
        acc = acc * u + coeffs[k] * f;
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_matches_course_formula() {
        let p = [1.0f64, 4.0, -2.0, 7.0];
        let c = bezier_to_power(&p);
        assert_eq!(c[3], -p[0] + 3.0 * p[1] - 3.0 * p[2] + p[3]);
        assert_eq!(c[2], 3.0 * p[0] - 6.0 * p[1] + 3.0 * p[2]);
        assert_eq!(c[1], -3.0 * p[0] + 3.0 * p[1]);
        assert_eq!(c[0], p[0]);
        assert_eq!(power_to_bezier(&c), p.to_vec());
    }

    #[test]
    fn derivative_orders_agree() {
        let c = [1.0f64, -2.0, 0.5, 3.0, 1.5];
        let d1 = derivative_coeffs(&c);
        let d2 = derivative_coeffs(&d1);
        for &u in &[-1.0, 0.0, 0.3, 1.0, 2.0] {
            assert!((horner_derivative(&c, u, 1) - horner(&d1, u)).abs() < 1e-12);
            assert!((horner_derivative(&c, u, 2) - horner(&d2, u)).abs() < 1e-12);
            assert_eq!(horner_derivative(&c, u, 5), 0.0);
        }
    }
}
