//! Power-basis polynomial curves of any degree, and the fixed cubic form.

use crate::basis::power;
use crate::curve::{BoundingBox, Curve, Differentiable, Hodograph, Transform};
use crate::error::{Error, Result, check_finite};
use crate::measure::Aabb;
use crate::transform::AffineMap;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::Bezier;
use super::bezier::bounding_box_of_power;

/// A polynomial curve in the power (monomial) basis, `Q(u) = Σₖ cₖ uᵏ`, of any degree,
/// evaluated by Horner's rule `(...(cₙ u + cₙ₋₁) u + ...) u + c₀`.
///
/// Coefficients are stored ascending (`coeffs()[k]` multiplies `uᵏ`); the course's
/// names `a u³ + b u² + c u + d` are the constructors [`cubic`](Polynomial::cubic),
/// [`quadratic`](Polynomial::quadratic) and [`linear`](Polynomial::linear).
///
/// # Interpolation
/// `Q(0) = c₀`; no other point is interpolated in general.
///
/// # Tangency
/// `Q'(0) = c₁`, `Q'(1) = Σ k cₖ`.
///
/// # Continuity
/// C^∞ everywhere; the domain is `[0, 1]` by convention and evaluation outside it is the
/// same polynomial (extrapolation).
///
/// # Usage
/// The course's table, `x(u) = -5u³ + 8u² - 3u + 3`:
/// ```
/// use inbetween::{Curve, Polynomial};
/// let x = Polynomial::cubic(-5.0, 8.0, -3.0, 3.0).unwrap();
/// let table: Vec<f64> = (0..=10).map(|i| x.eval(i as f64 / 10.0)).collect();
/// let course = [3.0, 2.775, 2.68, 2.685, 2.76, 2.875, 3.0, 3.105, 3.16, 3.135, 3.0];
/// for (got, want) in table.iter().zip(course) {
///     assert!((got - want).abs() < 1e-14);
/// }
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Polynomial<P> {
    coeffs: Vec<P>,
}

impl<P: Vector> Polynomial<P> {
    /// A polynomial from ascending coefficients `[c₀, c₁, ..., cₙ]`.
    ///
    /// # Errors
    /// `TooFewPoints` for an empty list, `NonFinitePoint` naming a non-finite coefficient.
    pub fn new(coeffs: Vec<P>) -> Result<Self> {
        if coeffs.is_empty() {
            return Err(Error::TooFewPoints { needed: 1, got: 0 });
        }
        check_finite(&coeffs)?;
        Ok(Polynomial { coeffs })
    }

    pub(crate) fn from_coeffs_unchecked(coeffs: Vec<P>) -> Self {
        debug_assert!(!coeffs.is_empty());
        Polynomial { coeffs }
    }

    /// The line `a u + b`.
    ///
    /// # Errors
    /// `NonFinitePoint` (index 0 is `a`, as written).
    pub fn linear(a: P, b: P) -> Result<Self> {
        check_finite(&[a, b])?;
        Ok(Polynomial { coeffs: vec![b, a] })
    }

    /// The parabola `a u² + b u + c`.
    ///
    /// # Errors
    /// `NonFinitePoint` (index 0 is `a`, as written).
    pub fn quadratic(a: P, b: P, c: P) -> Result<Self> {
        check_finite(&[a, b, c])?;
        Ok(Polynomial {
            coeffs: vec![c, b, a],
        })
    }

    /// The cubic `a u³ + b u² + c u + d`.
    ///
    /// # Errors
    /// `NonFinitePoint` (index 0 is `a`, as written).
    pub fn cubic(a: P, b: P, c: P, d: P) -> Result<Self> {
        check_finite(&[a, b, c, d])?;
        Ok(Polynomial {
            coeffs: vec![d, c, b, a],
        })
    }

    /// The ascending coefficients `[c₀, ..., cₙ]`.
    pub fn coeffs(&self) -> &[P] {
        &self.coeffs
    }

    /// The nominal degree (number of coefficients minus one; leading zeros count).
    pub fn degree(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// The derivative polynomial `Σ k cₖ uᵏ⁻¹`.
    pub fn derivative_polynomial(&self) -> Polynomial<P> {
        Polynomial {
            coeffs: power::derivative_coeffs(&self.coeffs),
        }
    }

    /// The same curve as a Bezier of the same degree (exact up to rounding).
    pub fn to_bezier(&self) -> Bezier<P> {
        Bezier::new(power::power_to_bezier(&self.coeffs)).expect("finite coefficients give finite points")
    }

    /// The course's table: one row per `u = i/steps`, with the powers of `u` and the
    /// value, `[u, u², u³, ..., uⁿ, Q(u)]`.
    pub fn table(&self, steps: usize) -> Vec<(Vec<P::Scalar>, P)> {
        let steps = steps.max(1);
        (0..=steps)
            .map(|i| {
                let u = P::Scalar::from_usize(i) / P::Scalar::from_usize(steps);
                let powers = (1..=self.degree().max(1)).map(|k| u.powi(k as i32)).collect();
                (powers, self.eval(u))
            })
            .collect()
    }
}

impl<P: Vector> Curve for Polynomial<P> {
    type Point = P;
    fn eval(&self, u: P::Scalar) -> P {
        power::horner(&self.coeffs, u)
    }
}

impl<P: Vector> Differentiable for Polynomial<P> {
    fn derivative(&self, u: P::Scalar, order: usize) -> P {
        power::horner_derivative(&self.coeffs, u, order)
    }
    fn max_derivative_order(&self) -> usize {
        self.degree()
    }
    fn polynomial_degree(&self) -> Option<usize> {
        Some(self.degree())
    }
}

impl<P: Vector> Hodograph for Polynomial<P> {
    type Derivative = Polynomial<P>;
    fn hodograph(&self) -> Polynomial<P> {
        self.derivative_polynomial()
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for Polynomial<P> {
    /// The constant term is a point, every other coefficient a difference vector.
    fn transform(&self, affine: &A) -> Self {
        let coeffs = self
            .coeffs
            .iter()
            .enumerate()
            .map(|(k, &c)| {
                if k == 0 {
                    affine.apply_point(c)
                } else {
                    affine.apply_vector(c)
                }
            })
            .collect();
        Polynomial { coeffs }
    }
}

impl<P: Vector> BoundingBox for Polynomial<P> {
    fn bounding_box(&self) -> Aabb<P> {
        bounding_box_of_power(&self.coeffs, |u| self.eval(u))
    }
}

/// The cubic `Q(u) = a u³ + b u² + c u + d` with fixed fields: the form every cubic
/// family converts to for fast evaluation (Horner: three multiply-adds per component),
/// and the input of the batch evaluators in [`batch`](crate::batch).
///
/// # Usage
/// ```
/// use inbetween::{CubicBez, CubicPoly, Curve};
/// use glam::DVec2;
/// let bez = CubicBez::new(DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0));
/// let poly = bez.to_poly();
/// assert_eq!(poly.d, bez.p0);
/// assert_eq!(poly.eval(0.5), bez.eval(0.5));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CubicPoly<P> {
    /// Coefficient of `u³`.
    pub a: P,
    /// Coefficient of `u²`.
    pub b: P,
    /// Coefficient of `u`.
    pub c: P,
    /// Constant term, `Q(0)`.
    pub d: P,
}

impl<P: Vector> CubicPoly<P> {
    /// The cubic `a u³ + b u² + c u + d`.
    pub fn new(a: P, b: P, c: P, d: P) -> Self {
        CubicPoly { a, b, c, d }
    }

    /// As a general [`Polynomial`].
    pub fn to_polynomial(&self) -> Polynomial<P> {
        Polynomial {
            coeffs: vec![self.d, self.c, self.b, self.a],
        }
    }
}

impl<P: Vector> Curve for CubicPoly<P> {
    type Point = P;
    #[inline]
    fn eval(&self, u: P::Scalar) -> P {
        ((self.a * u + self.b) * u + self.c) * u + self.d
    }
}

impl<P: Vector> Differentiable for CubicPoly<P> {
    #[inline]
    fn derivative(&self, u: P::Scalar, order: usize) -> P {
        let two = P::Scalar::from_f64(2.0);
        let three = P::Scalar::from_f64(3.0);
        let six = P::Scalar::from_f64(6.0);
        match order {
            0 => self.eval(u),
            1 => (self.a * (three * u) + self.b * two) * u + self.c,
            2 => self.a * (six * u) + self.b * two,
            3 => self.a * six,
            _ => P::ZERO,
        }
    }
    fn max_derivative_order(&self) -> usize {
        3
    }
    fn polynomial_degree(&self) -> Option<usize> {
        Some(3)
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for CubicPoly<P> {
    fn transform(&self, affine: &A) -> Self {
        CubicPoly {
            a: affine.apply_vector(self.a),
            b: affine.apply_vector(self.b),
            c: affine.apply_vector(self.c),
            d: affine.apply_point(self.d),
        }
    }
}

impl<P: Vector> BoundingBox for CubicPoly<P> {
    fn bounding_box(&self) -> Aabb<P> {
        bounding_box_of_power(&[self.d, self.c, self.b, self.a], |u| self.eval(u))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constructors_order_coefficients_as_written() {
        let p = Polynomial::quadratic(1.0, 2.0, 3.0).unwrap();
        assert_eq!(p.coeffs(), &[3.0, 2.0, 1.0]);
        assert_eq!(p.eval(2.0), 4.0 + 4.0 + 3.0);
        assert_eq!(Polynomial::linear(2.0, 1.0).unwrap().eval(3.0), 7.0);
        assert_eq!(
            Polynomial::cubic(f64::NAN, 0.0, 0.0, 0.0),
            Err(Error::NonFinitePoint { index: 0 })
        );
        assert_eq!(
            Polynomial::<f64>::new(vec![]),
            Err(Error::TooFewPoints { needed: 1, got: 0 })
        );
    }

    #[test]
    fn course_table_rows() {
        let x = Polynomial::cubic(-5.0f64, 8.0, -3.0, 3.0).unwrap();
        let rows = x.table(10);
        assert_eq!(rows.len(), 11);
        let (powers, value) = &rows[3];
        assert!((powers[0] - 0.3).abs() < 1e-15);
        assert!((powers[1] - 0.09).abs() < 1e-15);
        assert!((powers[2] - 0.027).abs() < 1e-15);
        assert!((value - 2.685).abs() < 1e-14);
    }

    #[test]
    fn extrapolates_outside_the_unit_interval() {
        let x = Polynomial::cubic(-5.0, 8.0, -3.0, 3.0).unwrap();
        // -5(8) + 8(4) - 3(2) + 3 = -11
        assert_eq!(x.eval(2.0), -11.0);
        assert_eq!(x.eval(-1.0), 5.0 + 8.0 + 3.0 + 3.0);
    }
}
