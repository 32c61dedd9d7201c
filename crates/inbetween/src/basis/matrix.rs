//! The characteristic matrices of the course's matrix form `Q(u) = U · M · G`.
//!
//! `U = [u³ u² u 1]`, `M` is the 4×4 basis matrix and `G` the geometry vector:
//!
//! * Bezier: `G = [P0 P1 P2 P3]ᵀ`,
//!   `M_B = [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]]`;
//! * Hermite: `G = [P0 P1 R0 R1]ᵀ` (end points then end tangents),
//!   `M_H = [[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]]`.
//!
//! `M · G` are the power-basis coefficients `[a b c d]` of `a u³ + b u² + c u + d`.

#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// A 4×4 basis matrix, row-major, rows multiplying `[u³ u² u 1]`.
pub type Matrix4 = [[f64; 4]; 4];

/// The cubic Bezier characteristic matrix `M_B`.
pub const BEZIER: Matrix4 = [
    [-1.0, 3.0, -3.0, 1.0],
    [3.0, -6.0, 3.0, 0.0],
    [-3.0, 3.0, 0.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
];

/// The cubic Hermite characteristic matrix `M_H`.
pub const HERMITE: Matrix4 = [
    [2.0, -2.0, 1.0, 1.0],
    [-3.0, 3.0, -2.0, -1.0],
    [0.0, 0.0, 1.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
];

/// `M · G`: the power coefficients `[a, b, c, d]` (descending, as in the course).
pub fn apply<P: Vector>(m: &Matrix4, g: [P; 4]) -> [P; 4] {
    let mut out = [P::ZERO; 4];
    for (row, o) in m.iter().zip(out.iter_mut()) {
        for (&w, &p) in row.iter().zip(g.iter()) {
            if w != 0.0 {
                *o += p * P::Scalar::from_f64(w);
            }
        }
    }
    out
}

/// Evaluates `U · M · G` literally (the course's matrix form).
///
/// ```
/// use inbetween::basis::matrix::{eval, BEZIER};
/// let q = eval(&BEZIER, [0.0f64, 1.0, 1.0, 0.0], 0.5);
/// assert_eq!(q, 0.75);
/// ```
pub fn eval<P: Vector>(m: &Matrix4, g: [P; 4], u: P::Scalar) -> P {
    let uu = [u * u * u, u * u, u, P::Scalar::ONE];
    // U · M is a row of four basis weights, then (U · M) · G.
    let mut q = P::ZERO;
    for col in 0..4 {
        let mut w = P::Scalar::ZERO;
        for row in 0..4 {
            w += uu[row] * P::Scalar::from_f64(m[row][col]);
        }
        q += g[col] * w;
    }
    q
}

/// The product `a · b` of two 4×4 matrices.
pub fn multiply(a: &Matrix4, b: &Matrix4) -> Matrix4 {
    let mut out = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            out[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// Converts a cubic geometry from one basis to another: `G₂ = M₂⁻¹ M₁ G₁`, given the
/// already-multiplied conversion matrix `M₂⁻¹ M₁`.
pub fn convert<P: Vector>(conversion: &Matrix4, g: [P; 4]) -> [P; 4] {
    apply(conversion, g)
}

/// The matrix taking Hermite geometry `[P0 P1 R0 R1]` to Bezier control points:
/// `P1ᴮ = P0 + R0/3`, `P2ᴮ = P1 - R1/3` (`M_B⁻¹ M_H`).
pub const HERMITE_TO_BEZIER: Matrix4 = [
    [1.0, 0.0, 0.0, 0.0],
    [1.0, 0.0, 1.0 / 3.0, 0.0],
    [0.0, 1.0, 0.0, -1.0 / 3.0],
    [0.0, 1.0, 0.0, 0.0],
];

/// The matrix taking Bezier control points to Hermite geometry `[P0 P3 R0 R1]` with
/// `R0 = 3(P1 - P0)`, `R1 = 3(P3 - P2)` (`M_H⁻¹ M_B`).
pub const BEZIER_TO_HERMITE: Matrix4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
    [-3.0, 3.0, 0.0, 0.0],
    [0.0, 0.0, -3.0, 3.0],
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_matrices_are_consistent() {
        // M_B · (M_B⁻¹ M_H) = M_H
        assert_eq!(
            multiply(&BEZIER, &HERMITE_TO_BEZIER).map(|r| r.map(|x| (x * 3.0).round() / 3.0)),
            HERMITE
        );
        // M_H · (M_H⁻¹ M_B) = M_B
        assert_eq!(multiply(&HERMITE, &BEZIER_TO_HERMITE), BEZIER);
        // The two conversions are inverse.
        let id = multiply(&HERMITE_TO_BEZIER, &BEZIER_TO_HERMITE);
        for i in 0..4 {
            for j in 0..4 {
                assert!((id[i][j] - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15);
            }
        }
    }
}
