//! Degenerate and bad input: defined answers, never NaN, typed errors.

use glam::{DVec2, DVec3};
use inbetween::Error;
use inbetween::prelude::*;

#[test]
fn zero_length_start_tangent_falls_back_to_second_derivative() {
    let c = CubicBez::new(
        DVec2::ZERO,
        DVec2::ZERO,
        DVec2::new(1.0, 1.0),
        DVec2::new(2.0, 0.0),
    );
    assert_eq!(c.derivative(0.0, 1), DVec2::ZERO);
    let t = c.unit_tangent(0.0).unwrap();
    // Q''(0) = 6 (P2 - 2P1 + P0) = 6 (1, 1): the direction of travel.
    assert!((t - DVec2::new(1.0, 1.0).normalize()).length() < 1e-15);
    // And it is the limit of the tangent from the right.
    let near = c.unit_tangent(1e-9).unwrap();
    assert!((near - t).length() < 1e-6);
    assert_eq!(c.curvature(0.0), None);
    assert_eq!(c.normal(0.0).map(|n| n.dot(t).abs() < 1e-15), Some(true));
}

#[test]
fn zero_length_end_tangent_points_along_travel() {
    // P3 = P2: at u = 1 the tangent comes from -Q''(1), pointing from P1 towards P2.
    let c = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(1.0, 0.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(2.0, 1.0),
    );
    let t = c.unit_tangent(1.0).unwrap();
    assert!((t - DVec2::new(1.0, 1.0).normalize()).length() < 1e-15, "{t}");
    let near = c.unit_tangent(1.0 - 1e-9).unwrap();
    assert!((near - t).length() < 1e-6);
}

#[test]
fn double_degenerate_end_uses_third_derivative() {
    // P0 = P1 = P2: only Q''' is non-zero at u = 0.
    let c = CubicBez::new(DVec3::ZERO, DVec3::ZERO, DVec3::ZERO, DVec3::new(0.0, 0.0, 3.0));
    assert_eq!(c.unit_tangent(0.0), Some(DVec3::Z));
    // At u = 1 the first derivative is fine.
    assert_eq!(c.unit_tangent(1.0), Some(DVec3::Z));
}

#[test]
fn cusp_has_a_tangent_from_the_right_and_no_curvature() {
    // A cubic with a cusp at u = 0.5: P = (0,0), (1,1), (0,1), (1,0).
    let c = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
        DVec2::new(1.0, 0.0),
    );
    assert!(c.derivative(0.5, 1).length() < 1e-15);
    assert_eq!(c.curvature(0.5), None);
    let t = c.unit_tangent(0.5).unwrap();
    let after = (c.eval(0.5 + 1e-4) - c.eval(0.5)).normalize();
    assert!((t - after).length() < 1e-3, "{t} vs {after}");
}

#[test]
fn all_control_points_coincident() {
    let p = DVec3::new(1.0, 2.0, 3.0);
    let c = Bezier::new(vec![p; 5]).unwrap();
    assert_eq!(c.eval(0.3), p);
    assert_eq!(c.unit_tangent(0.3), None);
    assert_eq!(c.curvature(0.3), None);
    assert_eq!(c.frenet_frame(0.3), None);
    assert_eq!(c.torsion(0.3), None);
    assert_eq!(c.bounding_box(), Aabb::from_point(p));
    let hull = ConvexHull3::new(c.points());
    assert!(hull.contains(p, 0.0));
    let cubic = CubicBez::new(p, p, p, p);
    assert_eq!(cubic.unit_tangent(0.0), None);
    assert_eq!(cubic.unit_tangent(1.0), None);
}

#[test]
fn nan_parameters_are_rejected_by_try_eval_and_propagate_in_eval() {
    let c = CubicBez::new(0.0f64, 1.0, 2.0, 3.0);
    assert!(matches!(
        c.try_eval(f64::NAN),
        Err(Error::NonFiniteParameter { .. })
    ));
    assert!(matches!(
        c.try_eval(f64::INFINITY),
        Err(Error::NonFiniteParameter { .. })
    ));
    assert!(c.eval(f64::NAN).is_nan());
    assert_eq!(c.try_eval(0.5), Ok(1.5));
}

#[test]
fn constructors_reject_bad_input() {
    assert!(matches!(
        Bezier::<DVec2>::new(vec![]),
        Err(Error::TooFewPoints { needed: 1, got: 0 })
    ));
    assert!(matches!(
        Bezier::new(vec![DVec2::ZERO, DVec2::new(0.0, f64::INFINITY)]),
        Err(Error::NonFinitePoint { index: 1 })
    ));
    assert!(matches!(
        Polynomial::new(vec![1.0, f64::NAN]),
        Err(Error::NonFinitePoint { index: 1 })
    ));
    assert!(matches!(
        CubicHermite::try_new(0.0, 1.0, 0.0, f64::NAN),
        Err(Error::NonFinitePoint { index: 3 })
    ));
    assert!(matches!(
        Line::try_new(DVec2::NAN, DVec2::ZERO),
        Err(Error::NonFinitePoint { index: 0 })
    ));
    assert!(matches!(
        QuadBez::try_new(0.0, f64::NEG_INFINITY, 0.0),
        Err(Error::NonFinitePoint { index: 1 })
    ));
    assert!(matches!(
        Sine::between(0.0, f64::NAN),
        Err(Error::NonFinitePoint { index: 1 })
    ));
    assert!(matches!(
        Circle::new(DVec2::ZERO, f64::NAN),
        Err(Error::NonFiniteValue { name: "radius" })
    ));
    // Error messages name the problem.
    assert_eq!(
        Error::NonFinitePoint { index: 2 }.to_string(),
        "point 2 is not finite (NaN or infinite component)"
    );
}

#[test]
fn evaluation_outside_the_unit_interval_extrapolates() {
    let c = CubicBez::new(0.0f64, 1.0, 3.0, 2.0);
    let poly = c.to_poly();
    for u in [-2.0, -0.5, 1.5, 3.0] {
        assert!((c.eval(u) - poly.eval(u)).abs() < 1e-12);
        assert!((c.eval_de_casteljau(u) - poly.eval(u)).abs() < 1e-12);
        assert!((c.to_bezier().eval(u) - poly.eval(u)).abs() < 1e-12);
    }
    let line = Line::new(0.0f64, 2.0);
    assert_eq!(line.eval(1.5), 3.0);
    assert_eq!(line.eval(-1.0), -2.0);
}

#[test]
fn split_at_the_ends_is_defined() {
    let c = CubicBez::new(DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y);
    let (l, r) = c.split(0.0);
    assert_eq!(
        l,
        CubicBez::new(DVec2::ZERO, DVec2::ZERO, DVec2::ZERO, DVec2::ZERO)
    );
    assert_eq!(r, c);
    let (l, r) = c.split(1.0);
    assert_eq!(l, c);
    assert_eq!(r.p0, DVec2::Y);
}
