//! Basis functions and the conversions between bases.
//!
//! * [`bernstein`]: `Bᵢ,ₙ(u) = C(n, i) uⁱ (1-u)ⁿ⁻ⁱ`, the basis of Bezier curves;
//! * [`power`]: monomials `uᵏ`, exact Bezier ↔ power-basis conversion of any degree;
//! * [`matrix`]: the 4×4 characteristic matrices of the course (`Q(u) = U·M·G`) for
//!   the cubic Bezier and Hermite forms.

pub mod bernstein;
pub mod matrix;
pub mod power;

/// The binomial coefficient `C(n, k)` as a float: computed in 128-bit integers, so it is
/// the correctly rounded value whenever `C(n, k) < 2¹²⁸` (every `n ≤ 130`), and a
/// floating-point product beyond.
pub fn binomial<S: crate::Scalar>(n: usize, k: usize) -> S {
    if k > n {
        return S::ZERO;
    }
    let k = k.min(n - k);
    let mut exact: u128 = 1;
    for i in 0..k {
        // C(n, i+1) = C(n, i) (n - i) / (i + 1), an exact division.
        match exact.checked_mul((n - i) as u128) {
            Some(p) => exact = p / (i + 1) as u128,
            None => {
                let mut c = exact as f64;
                for j in i..k {
                    c = c * (n - j) as f64 / (j + 1) as f64;
                }
                return S::from_f64(c);
            }
        }
    }
    S::from_f64(exact as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binomial_matches_pascal() {
        let mut row = vec![1u64];
        for n in 0..60usize {
            for (k, &c) in row.iter().enumerate() {
                assert_eq!(binomial::<f64>(n, k), c as f64, "C({n},{k})");
            }
            let mut next = vec![1u64; n + 2];
            for k in 1..=n {
                next[k] = row[k - 1] + row[k];
            }
            row = next;
        }
        assert_eq!(binomial::<f64>(3, 4), 0.0);
    }
}
