//! Accuracy against exact rational arithmetic (num-rational `BigRational`).
//!
//! Control points and parameters are binary floats, so they convert to rationals
//! exactly; the reference curve value is then computed with no rounding at all. The
//! `f64` result must be within 1e-12 of the control-point scale, at scales 1, 1e6 and
//! 1e-6.

mod common;

use common::{TestPoint, polygon, scale_of};
use glam::DVec3;
use inbetween::prelude::*;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};
use proptest::prelude::*;

fn q(x: f64) -> BigRational {
    BigRational::from_float(x).expect("finite")
}

/// Exact de Casteljau on one coordinate.
fn exact_bezier(points: &[f64], u: f64) -> BigRational {
    let u = q(u);
    let one_minus = BigRational::from_integer(BigInt::from(1)) - &u;
    let mut row: Vec<BigRational> = points.iter().map(|&p| q(p)).collect();
    while row.len() > 1 {
        row = row.windows(2).map(|w| &w[0] * &one_minus + &w[1] * &u).collect();
    }
    row.pop().unwrap()
}

/// Exact k-th derivative: n!/(n-k)! times the Bezier of the k-th forward differences.
fn exact_derivative(points: &[f64], u: f64, k: usize) -> BigRational {
    let n = points.len() - 1;
    if k > n {
        return BigRational::zero();
    }
    let mut d: Vec<BigRational> = points.iter().map(|&p| q(p)).collect();
    let mut factor = BigRational::from_integer(BigInt::from(1));
    for j in 0..k {
        factor *= BigRational::from_integer(BigInt::from(n - j));
        d = d.windows(2).map(|w| &w[1] - &w[0]).collect();
    }
    let uq = q(u);
    let one_minus = BigRational::from_integer(BigInt::from(1)) - &uq;
    while d.len() > 1 {
        d = d.windows(2).map(|w| &w[0] * &one_minus + &w[1] * &uq).collect();
    }
    d.pop().unwrap() * factor
}

/// |approx - exact| as f64, computed exactly then rounded.
fn error(approx: f64, exact: &BigRational) -> f64 {
    (q(approx) - exact).to_f64().unwrap().abs()
}

fn check_eval(points: Vec<DVec3>, u: f64) {
    let scale = scale_of(&points);
    let curve = Bezier::new(points.clone()).unwrap();
    let tol = 1e-12 * scale;
    for axis in 0..3 {
        let coords: Vec<f64> = points.iter().map(|p| p[axis]).collect();
        let exact = exact_bezier(&coords, u);
        assert!(
            error(curve.eval(u)[axis], &exact) <= tol,
            "de Casteljau axis {axis}"
        );
        assert!(
            error(curve.eval_bernstein(u)[axis], &exact) <= tol,
            "Bernstein axis {axis}"
        );
        match points.len() {
            4 => {
                let c = CubicBez::new(points[0], points[1], points[2], points[3]);
                assert!(error(c.eval(u)[axis], &exact) <= tol, "cubic axis {axis}");
                assert!(error(c.eval_matrix(u)[axis], &exact) <= tol, "matrix axis {axis}");
                assert!(
                    error(c.to_poly().eval(u)[axis], &exact) <= tol,
                    "Horner axis {axis}"
                );
                assert!(
                    error(c.to_hermite().eval(u)[axis], &exact) <= tol,
                    "Hermite axis {axis}"
                );
            }
            3 => {
                let c = QuadBez::new(points[0], points[1], points[2]);
                assert!(error(c.eval(u)[axis], &exact) <= tol, "quad axis {axis}");
            }
            2 => {
                let l = Line::new(points[0], points[1]);
                assert!(error(l.eval(u)[axis], &exact) <= tol, "line axis {axis}");
                assert!(
                    error(l.eval_coefficients(u)[axis], &exact) <= tol,
                    "line a t + b axis {axis}"
                );
            }
            _ => {}
        }
        // Derivatives: relative to their own natural scale n!/(n-k)! 2ᵏ · scale.
        let n = points.len() - 1;
        for k in 1..=n {
            let exact_d = exact_derivative(&coords, u, k);
            let dscale: f64 = (0..k).map(|j| 2.0 * (n - j) as f64).product::<f64>() * scale;
            assert!(
                error(curve.derivative(u, k)[axis], &exact_d) <= 1e-12 * dscale,
                "derivative {k} axis {axis}"
            );
        }
    }
}

fn cases() -> ProptestConfig {
    ProptestConfig {
        cases: 48,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(cases())]

    #[test]
    fn unit_scale(p in polygon::<DVec3>(2, 8, 1.0), u in 0.0f64..=1.0) { check_eval(p, u) }
    #[test]
    fn scale_1e6(p in polygon::<DVec3>(2, 8, 1e6), u in 0.0f64..=1.0) { check_eval(p, u) }
    #[test]
    fn scale_1e_minus_6(p in polygon::<DVec3>(2, 8, 1e-6), u in 0.0f64..=1.0) { check_eval(p, u) }
    #[test]
    fn offset_far_from_origin(p in polygon::<DVec3>(2, 8, 1.0), u in 0.0f64..=1.0) {
        // Control points near (1e6, 1e6, 1e6) spread over 1: error relative to 1e6.
        check_eval(p.into_iter().map(|v| v + DVec3::splat(1e6)).collect(), u)
    }

    #[test]
    fn extrapolation_is_the_same_polynomial(p in polygon::<f64>(2, 6, 1.0), u in prop_oneof![-1.0f64..0.0, 1.0f64..2.0]) {
        // Outside [0, 1] de Casteljau keeps evaluating the polynomial; the error bound
        // grows with |u|ⁿ and the (no longer convex) combination weights.
        let curve = Bezier::new(p.clone()).unwrap();
        let exact = exact_bezier(&p, u);
        let n = p.len() as i32 - 1;
        let growth = (2.0 * u.abs() + 1.0).powi(n);
        prop_assert!(error(curve.eval(u), &exact) <= 1e-14 * growth * scale_of(&p) * 10.0);
    }
}

#[test]
fn course_table_is_exact() {
    // x(u) = -5u³ + 8u² - 3u + 3 at u = 0, 0.1, ..., 1 (the course's table), checked
    // first exactly in rationals, then against the f64 Horner evaluation.
    let published = [
        "3", "2.775", "2.68", "2.685", "2.76", "2.875", "3", "3.105", "3.16", "3.135", "3",
    ];
    let x = Polynomial::cubic(-5.0, 8.0, -3.0, 3.0).unwrap();
    for (i, text) in published.iter().enumerate() {
        let u = BigRational::new(BigInt::from(i), BigInt::from(10));
        let val = BigRational::from_integer(BigInt::from(-5)) * &u * &u * &u
            + BigRational::from_integer(BigInt::from(8)) * &u * &u
            - BigRational::from_integer(BigInt::from(3)) * &u
            + BigRational::from_integer(BigInt::from(3));
        let want: f64 = text.parse().unwrap();
        assert_eq!(val.to_f64().unwrap(), want, "exact value at u = {i}/10");
        assert!(
            (x.eval(i as f64 / 10.0) - want).abs() <= 1e-15 * 4.0,
            "f64 at u = {i}/10"
        );
    }
}

#[test]
fn points_of_every_dimension() {
    // f32 and f64 scalars and vectors all evaluate the same Bezier.
    let b64 = Bezier::new(vec![0.0f64, 1.0, 3.0, 2.0]).unwrap();
    let b32 = Bezier::new(vec![0.0f32, 1.0, 3.0, 2.0]).unwrap();
    let exact = exact_bezier(&[0.0, 1.0, 3.0, 2.0], 0.3);
    assert!(error(b64.eval(0.3), &exact) < 1e-15);
    assert!(
        error(
            b32.eval(0.3f32 as f64 as f32) as f64,
            &exact_bezier(&[0.0, 1.0, 3.0, 2.0], 0.3f32 as f64)
        ) < 1e-6
    );
    let mid = Bezier::new(vec![glam::Vec3A::ZERO, glam::Vec3A::ONE])
        .unwrap()
        .sample_uniform(3)[1];
    assert_eq!(mid, glam::Vec3A::splat(0.5));
    let mid =
        CubicBez::new(glam::Vec4::ZERO, glam::Vec4::X, glam::Vec4::Y, glam::Vec4::ONE).sample_uniform(3)[1];
    assert_eq!(mid, glam::Vec4::new(0.5, 0.5, 0.125, 0.125));
    let mid =
        CubicBez::new(glam::Vec2::ZERO, glam::Vec2::X, glam::Vec2::Y, glam::Vec2::ONE).sample_uniform(3)[1];
    assert_eq!(mid, glam::Vec2::new(0.5, 0.5));
    let mid = QuadBez::new(glam::DVec4::ZERO, glam::DVec4::X, glam::DVec4::ONE).sample_uniform(3)[1];
    assert_eq!(mid, glam::DVec4::new(0.75, 0.25, 0.25, 0.25));
}

#[allow(dead_code)]
fn _uses(_: impl TestPoint) {}
