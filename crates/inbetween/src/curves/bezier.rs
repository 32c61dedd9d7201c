//! Bezier curves of any degree.

use crate::basis::{bernstein, binomial, power};
use crate::curve::{BoundingBox, ControlPoints, Curve, Differentiable, Hodograph, Split, Transform};
use crate::error::{Result, check_finite};
use crate::measure::{Aabb, roots};
use crate::transform::{AffineMap, map_points};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::Polynomial;

/// Largest degree evaluated with a stack buffer; higher degrees allocate.
const STACK_POINTS: usize = 16;

/// A Bezier curve of any degree `n` with control points `P0 ... Pn`:
///
/// `Q(u) = Σᵢ₌₀ⁿ Pᵢ Bᵢ,ₙ(u)`,   `Bᵢ,ₙ(u) = C(n, i) uⁱ (1-u)ⁿ⁻ⁱ`,   `0 ≤ u ≤ 1`.
///
/// # Interpolation
/// Passes through `P0` (at `u = 0`) and `Pn` (at `u = 1`); the inner points attract
/// the curve without being interpolated.
///
/// # Tangency
/// `Q'(0) = n (P1 - P0)` and `Q'(1) = n (Pn - Pn-1)`.
///
/// # Continuity
/// A single polynomial: C^∞ on its domain. Outside `[0, 1]` it extrapolates the same
/// polynomial (the de Casteljau recurrence is polynomial in `u`).
///
/// # Usage
/// ```
/// use inbetween::{Bezier, Curve, Differentiable};
/// use glam::DVec2;
/// let q = Bezier::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0)]).unwrap();
/// assert_eq!(q.degree(), 3);
/// assert_eq!(q.eval(0.5), DVec2::new(2.0, 1.5));
/// assert_eq!(q.derivative(0.0, 1), DVec2::new(3.0, 6.0)); // 3 (P1 - P0)
/// ```
///
/// Every evaluation method gives the same curve: [`eval`](Curve::eval) is de Casteljau
/// (the most stable), [`eval_bernstein`](Bezier::eval_bernstein) sums the basis,
/// [`eval_horner`](Bezier::eval_horner) uses the power basis and
/// [`eval_matrix`](Bezier::eval_matrix) the matrix form `U·M·P`.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Bezier<P> {
    points: Vec<P>,
}

/// The triangle of intermediate points of de Casteljau's algorithm at one `u`.
///
/// Row 0 is the control polygon, row `k` holds `n + 1 - k` points
/// `Pᵢᵏ = (1-u) Pᵢᵏ⁻¹ + u Pᵢ₊₁ᵏ⁻¹`, and the last row is the single point `Q(u)`.
/// The left edge (first point of each row) is the control polygon of `[0, u]`, the
/// right edge reversed that of `[u, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct DeCasteljau<P> {
    /// The rows of the construction, `rows[0]` being the control polygon.
    pub rows: Vec<Vec<P>>,
}

impl<P: Vector> DeCasteljau<P> {
    /// The point on the curve, the apex of the triangle.
    pub fn point(&self) -> P {
        self.rows[self.rows.len() - 1][0]
    }
    /// Control points of the left piece `[0, u]`.
    pub fn left(&self) -> Vec<P> {
        self.rows.iter().map(|r| r[0]).collect()
    }
    /// Control points of the right piece `[u, 1]`.
    pub fn right(&self) -> Vec<P> {
        self.rows.iter().rev().map(|r| r[r.len() - 1]).collect()
    }
}

impl<P: Vector> Bezier<P> {
    /// A Bezier curve through the given control points (degree `points.len() - 1`).
    ///
    /// # Errors
    /// [`Error::TooFewPoints`](crate::Error::TooFewPoints) for an empty list,
    /// [`Error::NonFinitePoint`](crate::Error::NonFinitePoint) naming the first point with
    /// a NaN or infinite component.
    pub fn new(points: Vec<P>) -> Result<Self> {
        if points.is_empty() {
            return Err(crate::Error::TooFewPoints { needed: 1, got: 0 });
        }
        check_finite(&points)?;
        Ok(Bezier { points })
    }

    /// The degree `n` (number of control points minus one).
    pub fn degree(&self) -> usize {
        self.points.len() - 1
    }

    /// The control points `P0 ... Pn`.
    pub fn points(&self) -> &[P] {
        &self.points
    }

    /// Replaces control point `i`, keeping the curve valid.
    ///
    /// # Errors
    /// `NonFinitePoint` when `p` is not finite; `TooFewPoints` when `i` is out of range.
    pub fn set_point(&mut self, i: usize, p: P) -> Result<()> {
        if i >= self.points.len() {
            return Err(crate::Error::TooFewPoints {
                needed: i + 1,
                got: self.points.len(),
            });
        }
        if !p.is_finite() {
            return Err(crate::Error::NonFinitePoint { index: i });
        }
        self.points[i] = p;
        Ok(())
    }

    /// De Casteljau evaluation: repeated linear interpolation of the control polygon,
    /// `O(n²)`, every step a convex combination for `u ∈ [0, 1]`.
    pub fn eval_de_casteljau(&self, u: P::Scalar) -> P {
        let n = self.points.len();
        if n <= STACK_POINTS {
            let mut buf = [P::ZERO; STACK_POINTS];
            buf[..n].copy_from_slice(&self.points);
            de_casteljau_in_place(&mut buf[..n], u)
        } else {
            de_casteljau_in_place(&mut self.points.clone(), u)
        }
    }

    /// The full de Casteljau triangle at `u` (for drawing the construction and splitting).
    pub fn de_casteljau(&self, u: P::Scalar) -> DeCasteljau<P> {
        let mut rows = vec![self.points.clone()];
        while rows[rows.len() - 1].len() > 1 {
            let last = &rows[rows.len() - 1];
            let next = last.windows(2).map(|w| w[0].lerp(w[1], u)).collect();
            rows.push(next);
        }
        DeCasteljau { rows }
    }

    /// Bernstein evaluation `Σ Pᵢ Bᵢ,ₙ(u)` with the basis from the triangular recurrence.
    pub fn eval_bernstein(&self, u: P::Scalar) -> P {
        let n = self.degree();
        let mut sum = P::ZERO;
        if n < STACK_POINTS {
            let mut b = [P::Scalar::ZERO; STACK_POINTS];
            bernstein::bernstein_all(n, u, &mut b);
            for (p, w) in self.points.iter().zip(b.iter()) {
                sum += *p * *w;
            }
        } else {
            let mut b = vec![P::Scalar::ZERO; n + 1];
            bernstein::bernstein_all(n, u, &mut b);
            for (p, w) in self.points.iter().zip(b.iter()) {
                sum += *p * *w;
            }
        }
        sum
    }

    /// Horner evaluation of the equivalent power-basis polynomial. Fast, but the
    /// conversion's coefficients grow like `2ⁿ`, so for high degrees it loses accuracy
    /// relative to de Casteljau (about `3ⁿ` ulps of the control-point scale).
    pub fn eval_horner(&self, u: P::Scalar) -> P {
        power::horner(&power::bezier_to_power(&self.points), u)
    }

    /// The matrix form `Q(u) = U · M · P` with `U = [uⁿ ... u 1]` and `M` the degree-`n`
    /// Bezier characteristic matrix (see [`characteristic_matrix`](Bezier::characteristic_matrix)).
    pub fn eval_matrix(&self, u: P::Scalar) -> P {
        let m = Self::characteristic_matrix(self.degree());
        let n = self.degree();
        let mut q = P::ZERO;
        for (col, &p) in self.points.iter().enumerate() {
            let mut w = P::Scalar::ZERO;
            for (row, m_row) in m.iter().enumerate() {
                // row 0 multiplies uⁿ
                w += u.powi((n - row) as i32) * P::Scalar::from_f64(m_row[col]);
            }
            q += p * w;
        }
        q
    }

    /// The `(n+1) × (n+1)` Bezier characteristic matrix `M`, rows multiplying
    /// `[uⁿ ... u 1]`: `M[n-k][j] = C(n, j) C(n-j, k-j) (-1)ᵏ⁻ʲ` for `j ≤ k`. For `n = 3`
    /// it is the course's `[[-1 3 -3 1] [3 -6 3 0] [-3 3 0 0] [1 0 0 0]]`.
    pub fn characteristic_matrix(n: usize) -> Vec<Vec<f64>> {
        let mut m = vec![vec![0.0; n + 1]; n + 1];
        for k in 0..=n {
            for j in 0..=k {
                let sign = if (k - j) % 2 == 0 { 1.0 } else { -1.0 };
                m[n - k][j] = binomial::<f64>(n, j) * binomial::<f64>(n - j, k - j) * sign;
            }
        }
        m
    }

    /// The equivalent power-basis polynomial (exact up to rounding).
    pub fn to_polynomial(&self) -> Polynomial<P> {
        Polynomial::from_coeffs_unchecked(power::bezier_to_power(&self.points))
    }

    /// The hodograph: the derivative curve, a Bezier of degree `n - 1` with control
    /// points `n (Pᵢ₊₁ - Pᵢ)`. A degree-0 curve gives the zero curve.
    pub fn hodograph(&self) -> Bezier<P> {
        let n = self.degree();
        if n == 0 {
            return Bezier {
                points: vec![P::ZERO],
            };
        }
        let scale = P::Scalar::from_usize(n);
        Bezier {
            points: self.points.windows(2).map(|w| (w[1] - w[0]) * scale).collect(),
        }
    }

    /// The tangent at the start, `Q'(0) = n (P1 - P0)`.
    pub fn start_tangent(&self) -> P {
        match self.points.len() {
            1 => P::ZERO,
            _ => (self.points[1] - self.points[0]) * P::Scalar::from_usize(self.degree()),
        }
    }

    /// The tangent at the end, `Q'(1) = n (Pn - Pn-1)`.
    pub fn end_tangent(&self) -> P {
        let n = self.degree();
        match n {
            0 => P::ZERO,
            _ => (self.points[n] - self.points[n - 1]) * P::Scalar::from_usize(n),
        }
    }

    /// Degree elevation: the same curve as a Bezier of degree `n + 1`, with
    /// `P'ᵢ = i/(n+1) Pᵢ₋₁ + (1 - i/(n+1)) Pᵢ`.
    pub fn elevate(&self) -> Bezier<P> {
        let n = self.degree();
        let m = P::Scalar::from_usize(n + 1);
        let mut out = Vec::with_capacity(n + 2);
        out.push(self.points[0]);
        for i in 1..=n {
            let a = P::Scalar::from_usize(i) / m;
            out.push(self.points[i - 1] * a + self.points[i] * (P::Scalar::ONE - a));
        }
        out.push(self.points[n]);
        Bezier { points: out }
    }

    /// The axis-aligned box of the control points (contains the curve on `[0, 1]`).
    pub fn control_box(&self) -> Aabb<P> {
        Aabb::from_points(&self.points).expect("a Bezier has at least one point")
    }
}

/// Runs de Casteljau's recurrence in place over `buf`, returning the apex; `buf` is
/// left holding the control points of the part after `u` (`buf[0]` the apex).
#[inline]
pub(crate) fn de_casteljau_in_place<P: Vector>(buf: &mut [P], u: P::Scalar) -> P {
    let n = buf.len();
    for k in 1..n {
        for i in 0..n - k {
            buf[i] = buf[i].lerp(buf[i + 1], u);
        }
    }
    buf[0]
}

/// Runs de Casteljau's recurrence in place over `buf` from its far end, returning the
/// apex; `buf` is left holding the control points of the part before `u` (`buf[n]` the
/// apex): round `k` writes `buf[j] = lerp(buf[j - 1], buf[j], u)` for `j` from `n` down
/// to `k`, after which `buf[k]` is final.
#[inline]
pub(crate) fn de_casteljau_left_in_place<P: Vector>(buf: &mut [P], u: P::Scalar) -> P {
    let n = buf.len();
    for k in 1..n {
        for j in (k..n).rev() {
            buf[j] = buf[j - 1].lerp(buf[j], u);
        }
    }
    buf[n - 1]
}

impl<P: Vector> Curve for Bezier<P> {
    type Point = P;
    fn eval(&self, u: P::Scalar) -> P {
        self.eval_de_casteljau(u)
    }
}

impl<P: Vector> Differentiable for Bezier<P> {
    /// The `k`-th derivative: `n!/(n-k)!` times the degree-`(n-k)` Bezier of the `k`-th
    /// forward differences of the control points, evaluated by de Casteljau.
    fn derivative(&self, u: P::Scalar, order: usize) -> P {
        let n = self.degree();
        if order == 0 {
            return self.eval(u);
        }
        if order > n {
            return P::ZERO;
        }
        let differenced = |diff: &mut [P]| {
            let mut factor = P::Scalar::ONE;
            for k in 0..order {
                factor *= P::Scalar::from_usize(n - k);
                for i in 0..n - k {
                    diff[i] = diff[i + 1] - diff[i];
                }
            }
            de_casteljau_in_place(&mut diff[..=n - order], u) * factor
        };
        // (On the stack up to `STACK_POINTS` points, as `eval_de_casteljau`.)
        if n < STACK_POINTS {
            let mut buf = [P::ZERO; STACK_POINTS];
            buf[..=n].copy_from_slice(&self.points);
            differenced(&mut buf[..=n])
        } else {
            differenced(&mut self.points.clone())
        }
    }

    fn max_derivative_order(&self) -> usize {
        self.degree()
    }
    fn polynomial_degree(&self) -> Option<usize> {
        Some(self.degree())
    }
}

impl<P: Vector> Hodograph for Bezier<P> {
    type Derivative = Bezier<P>;
    fn hodograph(&self) -> Bezier<P> {
        Bezier::hodograph(self)
    }
}

impl<P: Vector> ControlPoints for Bezier<P> {
    fn control_points(&self) -> Vec<P> {
        self.points.clone()
    }
}

impl<P: Vector, A: AffineMap<P>> Transform<A> for Bezier<P> {
    fn transform(&self, affine: &A) -> Self {
        Bezier {
            points: map_points(&self.points, affine),
        }
    }
}

impl<P: Vector> Split for Bezier<P> {
    fn split(&self, u: P::Scalar) -> (Self, Self) {
        let tri = self.de_casteljau(u);
        (Bezier { points: tri.left() }, Bezier { points: tri.right() })
    }

    fn subsegment(&self, u0: P::Scalar, u1: P::Scalar) -> Self {
        // Blossoming: the control points of [u0, u1] are the blossom values
        // b(u0, ..., u0, u1, ..., u1), computed by de Casteljau at u0 then u1.
        let n = self.degree();
        let points = (0..=n)
            .map(|i| {
                let mut buf = self.points.clone();
                for k in 1..=n {
                    let t = if k <= n - i { u0 } else { u1 };
                    for j in 0..=n - k {
                        buf[j] = buf[j].lerp(buf[j + 1], t);
                    }
                }
                buf[0]
            })
            .collect();
        Bezier { points }
    }

    fn reverse(&self) -> Self {
        let mut points = self.points.clone();
        points.reverse();
        Bezier { points }
    }
}

impl<P: Vector> BoundingBox for Bezier<P> {
    fn bounding_box(&self) -> Aabb<P> {
        bounding_box_of_power(&power::bezier_to_power(&self.points), |u| self.eval(u))
    }
}

/// The tight box of a polynomial curve: end points plus, per axis, the points where that
/// coordinate's derivative vanishes inside `(0, 1)`.
pub(crate) fn bounding_box_of_power<P: Vector>(coeffs: &[P], eval: impl Fn(P::Scalar) -> P) -> Aabb<P> {
    let mut bbox = Aabb::from_point(eval(P::Scalar::ZERO)).including(eval(P::Scalar::ONE));
    let deriv = power::derivative_coeffs(coeffs);
    let mut axis_coeffs = Vec::with_capacity(deriv.len());
    for axis in 0..P::DIM {
        axis_coeffs.clear();
        axis_coeffs.extend(deriv.iter().map(|c| c.component(axis)));
        for u in roots::roots_in(&axis_coeffs, P::Scalar::ZERO, P::Scalar::ONE) {
            let q = eval(u);
            // Only this coordinate has an extremum here; the others are inside already.
            bbox.min = bbox
                .min
                .with_component(axis, bbox.min.component(axis).min(q.component(axis)));
            bbox.max = bbox
                .max
                .with_component(axis, bbox.max.component(axis).max(q.component(axis)));
        }
    }
    bbox
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn curve() -> Bezier<DVec2> {
        Bezier::new(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 3.0),
            DVec2::new(2.0, -1.0),
            DVec2::new(4.0, 2.0),
            DVec2::new(5.0, 0.0),
        ])
        .unwrap()
    }

    #[test]
    fn rejects_empty_and_non_finite() {
        assert_eq!(
            Bezier::<f64>::new(vec![]),
            Err(crate::Error::TooFewPoints { needed: 1, got: 0 })
        );
        assert_eq!(
            Bezier::new(vec![DVec2::ZERO, DVec2::new(f64::NAN, 0.0)]),
            Err(crate::Error::NonFinitePoint { index: 1 })
        );
        let mut c = curve();
        assert!(c.set_point(2, DVec2::INFINITY).is_err());
        assert!(c.set_point(9, DVec2::ZERO).is_err());
        assert_eq!(c, curve());
    }

    #[test]
    fn characteristic_matrix_of_cubic_is_the_course_matrix() {
        let m = Bezier::<f64>::characteristic_matrix(3);
        let expect = crate::basis::matrix::BEZIER;
        for i in 0..4 {
            assert_eq!(m[i], expect[i].to_vec());
        }
    }

    #[test]
    fn subsegment_matches_the_curve() {
        let c = curve();
        let s = c.subsegment(0.2, 0.7);
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            assert!((s.eval(t) - c.eval(0.2 + 0.5 * t)).length() < 1e-14);
        }
        let r = c.subsegment(0.7, 0.2);
        assert!((r.eval(0.0) - c.eval(0.7)).length() < 1e-14);
    }

    #[test]
    fn in_place_recurrences_leave_the_split_parts() {
        let c = curve();
        for u in [0.0, 0.3, 0.5, 1.0] {
            let (left, right) = c.split(u);
            let mut buf = c.points().to_vec();
            let apex = de_casteljau_left_in_place(&mut buf, u);
            assert_eq!(buf, left.points());
            assert_eq!(apex, *left.points().last().unwrap());
            let mut buf = c.points().to_vec();
            let apex = de_casteljau_in_place(&mut buf, u);
            assert_eq!(buf, right.points());
            assert_eq!(apex, right.points()[0]);
        }
    }

    #[test]
    fn degree_zero_curve_is_constant() {
        let c = Bezier::new(vec![DVec2::new(1.0, 2.0)]).unwrap();
        assert_eq!(c.eval(0.3), DVec2::new(1.0, 2.0));
        assert_eq!(c.derivative(0.3, 1), DVec2::ZERO);
        assert_eq!(c.unit_tangent(0.3), None);
        assert_eq!(c.curvature(0.3), None);
        assert_eq!(c.bounding_box(), Aabb::from_point(DVec2::new(1.0, 2.0)));
    }
}
