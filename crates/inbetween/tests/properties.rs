//! Property tests of the curve kernel over random curves of degree 1 to 7 in 1-D to 4-D.

mod common;

use common::{TestPoint, polygon, scale_of};
use glam::{DAffine2, DAffine3, DMat2, DVec2, DVec3, DVec4};
use inbetween::basis::{bernstein, power};
use inbetween::prelude::*;
use inbetween::{Affine1, AffineMap};
use proptest::prelude::*;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 128,
        ..ProptestConfig::default()
    }
}

/// All four evaluation methods of a Bezier agree; de Casteljau and Bernstein to a few
/// ulps of the scale, Horner within its documented `3ⁿ` condition factor.
fn evaluation_methods_agree<P: TestPoint>(points: Vec<P>, u: f64) {
    let q = Bezier::new(points).unwrap();
    let scale = scale_of(q.points());
    let n = q.degree() as i32;
    let reference = q.eval_de_casteljau(u);
    let tol = 1e-14 * scale;
    let horner_tol = 4e-16 * 3f64.powi(n) * (n as f64 + 1.0) * scale;
    assert!((q.eval_bernstein(u) - reference).max_abs_component() <= tol);
    assert!((q.eval_matrix(u) - reference).max_abs_component() <= horner_tol);
    assert!((q.eval_horner(u) - reference).max_abs_component() <= horner_tol);
    assert!((q.to_polynomial().eval(u) - reference).max_abs_component() <= horner_tol);
    if q.degree() == 3 {
        let c = CubicBez::new(q.points()[0], q.points()[1], q.points()[2], q.points()[3]);
        assert!((c.eval(u) - reference).max_abs_component() <= tol);
        assert!((c.eval_matrix(u) - reference).max_abs_component() <= tol * 10.0);
        assert!((c.to_poly().eval(u) - reference).max_abs_component() <= tol * 10.0);
    }
    if q.degree() == 2 {
        let c = QuadBez::new(q.points()[0], q.points()[1], q.points()[2]);
        assert!((c.eval(u) - reference).max_abs_component() <= tol);
    }
}

/// The two halves of a split reproduce the curve, and meet at `Q(s)`.
fn split_reproduces<P: TestPoint>(points: Vec<P>, s: f64, t: f64) {
    let q = Bezier::new(points).unwrap();
    let tol = 1e-13 * scale_of(q.points());
    let (left, right) = q.split(s);
    assert_eq!(left.points()[left.degree()], right.points()[0]);
    let got = if t <= s {
        left.eval(t / s)
    } else {
        right.eval((t - s) / (1.0 - s))
    };
    assert!(
        (got - q.eval(t)).max_abs_component() <= tol,
        "split at {s}, t={t}"
    );
    let sub = q.subsegment(s, t);
    assert!((sub.eval(0.5) - q.eval(0.5 * (s + t))).max_abs_component() <= tol);
    let rev = q.reverse();
    assert!((rev.eval(t) - q.eval(1.0 - t)).max_abs_component() <= tol);
    let up = q.elevate();
    assert!((up.eval(t) - q.eval(t)).max_abs_component() <= tol);
}

/// Every derivative order agrees with a 5-point central difference of the order below.
fn derivatives_match_finite_differences<P: TestPoint>(points: Vec<P>, u: f64) {
    let q = Bezier::new(points).unwrap();
    let scale = scale_of(q.points());
    let h = 1e-3;
    for order in 1..=q.degree() + 1 {
        let f = |t: f64| q.derivative(t, order - 1);
        let fd = (f(u - 2.0 * h) - f(u - h) * 8.0 + f(u + h) * 8.0 - f(u + 2.0 * h)) / (12.0 * h);
        // Truncation h⁴ f⁽⁵⁾/30 plus rounding; derivatives grow like n!/(n-k)! 2ᵏ.
        let growth: f64 = (0..order)
            .map(|k| 2.0 * (q.degree().saturating_sub(k)) as f64)
            .product::<f64>()
            .max(1.0);
        let tol = 1e-7 * scale * growth * 2f64.powi(q.degree() as i32);
        let exact = q.derivative(u, order);
        assert!(
            (exact - fd).max_abs_component() <= tol,
            "order {order}: {exact:?} vs {fd:?}"
        );
        // The hodograph gives the same first derivative.
        if order == 1 {
            let hod = q.hodograph().eval(u);
            assert!((hod - exact).max_abs_component() <= 1e-12 * scale * q.degree() as f64);
        }
    }
    assert_eq!(q.derivative(u, q.degree() + 1), P::ZERO);
}

/// Bezier → power → Bezier, cubic ↔ Hermite ↔ power all round-trip.
fn conversions_round_trip<P: TestPoint>(points: Vec<P>) {
    let q = Bezier::new(points).unwrap();
    let scale = scale_of(q.points());
    let n = q.degree() as i32;
    let back = q.to_polynomial().to_bezier();
    for (a, b) in q.points().iter().zip(back.points()) {
        assert!((*a - *b).max_abs_component() <= 1e-15 * 4f64.powi(n) * scale);
    }
    let c = power::bezier_to_power(q.points());
    let p = power::power_to_bezier(&c);
    assert_eq!(p.len(), q.points().len());
    if q.degree() == 3 {
        let cubic = CubicBez::new(q.points()[0], q.points()[1], q.points()[2], q.points()[3]);
        let h = cubic.to_hermite();
        let from_h = CubicBez::from_hermite(&h);
        let from_p = CubicBez::from_poly(&cubic.to_poly());
        let from_hp = CubicBez::from_poly(&h.to_poly());
        for other in [from_h, from_p, from_hp] {
            for (a, b) in cubic.points().iter().zip(other.points().iter()) {
                assert!((*a - *b).max_abs_component() <= 1e-14 * scale);
            }
        }
    }
}

fn hull_contains_curve_2d(points: Vec<DVec2>, u: f64) {
    let q = Bezier::new(points).unwrap();
    let hull = ConvexHull2::new(q.points());
    let p = q.eval(u);
    assert!(
        hull.contains(p, 1e-12 * scale_of(q.points())),
        "{p} outside hull {:?}",
        hull.vertices()
    );
}

fn hull_contains_curve_3d(points: Vec<DVec3>, u: f64) {
    let q = Bezier::new(points).unwrap();
    let hull = ConvexHull3::new(q.points());
    let p = q.eval(u);
    assert!(hull.contains(p, 1e-12 * scale_of(q.points())));
    assert!(q.control_box().contains(p, 1e-12 * scale_of(q.points())));
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn bernstein_is_a_partition_of_unity(n in 0usize..=20, u in 0.0f64..=1.0) {
        let mut b = vec![0.0; n + 1];
        bernstein::bernstein_all(n, u, &mut b);
        let mut sum = 0.0;
        for i in 0..=n {
            let closed = bernstein::bernstein(n, i, u);
            prop_assert!(closed >= 0.0);
            prop_assert!(b[i] >= 0.0);
            prop_assert!((closed - b[i]).abs() <= 1e-14);
            sum += b[i];
        }
        prop_assert!((sum - 1.0).abs() <= 1e-14);
    }

    #[test]
    fn methods_agree_1d(p in polygon::<f64>(2, 8, 10.0), u in 0.0f64..=1.0) { evaluation_methods_agree(p, u) }
    #[test]
    fn methods_agree_2d(p in polygon::<DVec2>(2, 8, 10.0), u in 0.0f64..=1.0) { evaluation_methods_agree(p, u) }
    #[test]
    fn methods_agree_3d(p in polygon::<DVec3>(2, 8, 1e6), u in 0.0f64..=1.0) { evaluation_methods_agree(p, u) }
    #[test]
    fn methods_agree_4d(p in polygon::<DVec4>(2, 8, 1e-6), u in 0.0f64..=1.0) { evaluation_methods_agree(p, u) }

    #[test]
    fn split_1d(p in polygon::<f64>(2, 8, 10.0), s in 0.01f64..0.99, t in 0.0f64..=1.0) { split_reproduces(p, s, t) }
    #[test]
    fn split_2d(p in polygon::<DVec2>(2, 8, 10.0), s in 0.01f64..0.99, t in 0.0f64..=1.0) { split_reproduces(p, s, t) }
    #[test]
    fn split_3d(p in polygon::<DVec3>(2, 8, 10.0), s in 0.01f64..0.99, t in 0.0f64..=1.0) { split_reproduces(p, s, t) }
    #[test]
    fn split_4d(p in polygon::<DVec4>(2, 8, 10.0), s in 0.01f64..0.99, t in 0.0f64..=1.0) { split_reproduces(p, s, t) }

    #[test]
    fn derivatives_1d(p in polygon::<f64>(2, 8, 10.0), u in 0.0f64..=1.0) { derivatives_match_finite_differences(p, u) }
    #[test]
    fn derivatives_2d(p in polygon::<DVec2>(2, 8, 10.0), u in 0.0f64..=1.0) { derivatives_match_finite_differences(p, u) }
    #[test]
    fn derivatives_3d(p in polygon::<DVec3>(2, 8, 10.0), u in 0.0f64..=1.0) { derivatives_match_finite_differences(p, u) }
    #[test]
    fn derivatives_4d(p in polygon::<DVec4>(2, 8, 10.0), u in 0.0f64..=1.0) { derivatives_match_finite_differences(p, u) }

    #[test]
    fn conversions_1d(p in polygon::<f64>(2, 8, 10.0)) { conversions_round_trip(p) }
    #[test]
    fn conversions_2d(p in polygon::<DVec2>(2, 8, 10.0)) { conversions_round_trip(p) }
    #[test]
    fn conversions_3d(p in polygon::<DVec3>(2, 8, 1e6)) { conversions_round_trip(p) }
    #[test]
    fn conversions_4d(p in polygon::<DVec4>(2, 8, 1e-6)) { conversions_round_trip(p) }

    #[test]
    fn curve_inside_interval_1d(p in polygon::<f64>(2, 8, 10.0), u in 0.0f64..=1.0) {
        let q = Bezier::new(p).unwrap();
        let v = q.eval(u);
        let lo = q.points().iter().copied().fold(f64::INFINITY, f64::min);
        let hi = q.points().iter().copied().fold(f64::NEG_INFINITY, f64::max);
        prop_assert!(v >= lo - 1e-12 * 10.0 && v <= hi + 1e-12 * 10.0);
    }
    #[test]
    fn curve_inside_hull_2d(p in polygon::<DVec2>(2, 8, 10.0), u in 0.0f64..=1.0) { hull_contains_curve_2d(p, u) }
    #[test]
    fn curve_inside_hull_3d(p in polygon::<DVec3>(2, 8, 10.0), u in 0.0f64..=1.0) { hull_contains_curve_3d(p, u) }
    #[test]
    fn curve_inside_hull_4d_projections(p in polygon::<DVec4>(2, 8, 10.0), u in 0.0f64..=1.0) {
        // Every projection to three of the four axes is a 3-D Bezier of the projected
        // points, so it must lie in their hull.
        let q = Bezier::new(p).unwrap();
        let x = q.eval(u);
        for drop in 0..4 {
            let keep: Vec<usize> = (0..4).filter(|&a| a != drop).collect();
            let proj = |v: DVec4| DVec3::new(v[keep[0]], v[keep[1]], v[keep[2]]);
            let hull = ConvexHull3::new(&q.points().iter().map(|&v| proj(v)).collect::<Vec<_>>());
            prop_assert!(hull.contains(proj(x), 1e-11));
        }
    }

    #[test]
    fn affine_invariance_2d(p in polygon::<DVec2>(2, 8, 10.0), u in 0.0f64..=1.0,
                            m in prop::array::uniform4(-3.0f64..3.0), o in prop::array::uniform2(-5.0f64..5.0)) {
        let a = DAffine2::from_mat2_translation(DMat2::from_cols_array(&m), DVec2::from_array(o));
        let q = Bezier::new(p).unwrap();
        let tol = 1e-12 * 100.0;
        prop_assert!((q.transform(&a).eval(u) - a.apply_point(q.eval(u))).length() <= tol);
        let poly = q.to_polynomial();
        prop_assert!((poly.transform(&a).eval(u) - a.apply_point(poly.eval(u))).length() <= tol * 10.0);
        if q.degree() == 3 {
            let c = CubicBez::new(q.points()[0], q.points()[1], q.points()[2], q.points()[3]);
            prop_assert!((c.transform(&a).eval(u) - a.apply_point(c.eval(u))).length() <= tol);
            let h = c.to_hermite();
            prop_assert!((h.transform(&a).eval(u) - a.apply_point(h.eval(u))).length() <= tol);
            prop_assert!((h.transform(&a).derivative(u, 1) - a.apply_vector(h.derivative(u, 1))).length() <= tol);
        }
        let line = Line::new(q.points()[0], q.points()[1]);
        prop_assert!((line.transform(&a).eval(u) - a.apply_point(line.eval(u))).length() <= tol);
        let circle = Circle::new(q.points()[0], 2.0).unwrap();
        let t = u * std::f64::consts::TAU;
        let ellipse = Transformed::new(circle, a);
        prop_assert!((ellipse.eval(t) - a.apply_point(circle.eval(t))).length() <= tol);
        prop_assert!((ellipse.derivative(t, 1) - a.apply_vector(circle.derivative(t, 1))).length() <= tol);
    }

    #[test]
    fn affine_invariance_3d_and_1d(p in polygon::<DVec3>(2, 8, 10.0), u in 0.0f64..=1.0,
                                   axis in prop::array::uniform3(-1.0f64..1.0), angle in -3.0f64..3.0,
                                   s in 0.1f64..3.0, o in prop::array::uniform3(-5.0f64..5.0)) {
        let axis = DVec3::from_array(axis).try_normalize().unwrap_or(DVec3::Z);
        let a = DAffine3::from_scale_rotation_translation(DVec3::new(s, 1.0, 2.0 - s * 0.5), glam::DQuat::from_axis_angle(axis, angle), DVec3::from_array(o));
        let q = Bezier::new(p).unwrap();
        prop_assert!((q.transform(&a).eval(u) - a.apply_point(q.eval(u))).length() <= 1e-11);
        let xs: Vec<f64> = q.points().iter().map(|v| v.x).collect();
        let q1 = Bezier::new(xs).unwrap();
        let a1 = Affine1 { scale: s, offset: o[0] };
        prop_assert!((q1.transform(&a1).eval(u) - a1.apply_point(q1.eval(u))).abs() <= 1e-11);
    }

    #[test]
    fn tight_bounding_box(p in polygon::<DVec2>(2, 8, 10.0)) {
        let q = Bezier::new(p).unwrap();
        let b = q.bounding_box();
        prop_assert!(q.control_box().contains_box(&b, 1e-12));
        // Dense sampling stays inside, and comes within the sampling error of each side.
        let samples = q.sample_uniform(4001);
        let mut seen = Aabb::from_point(samples[0]);
        for &s in &samples {
            prop_assert!(b.contains(s, 1e-12 * 10.0));
            seen = seen.including(s);
        }
        let speed_bound: f64 = q.hodograph().points().iter().map(|v| v.length()).fold(0.0, f64::max);
        let gap = speed_bound / 4000.0;
        prop_assert!((seen.min - b.min).max_element() <= gap && (b.max - seen.max).max_element() <= gap);
    }

    #[test]
    fn degenerate_points_never_give_nan(p in polygon::<DVec3>(1, 6, 10.0), dup in prop::collection::vec(any::<bool>(), 6), u in 0.0f64..=1.0) {
        // Make runs of coincident control points.
        let mut pts = p.clone();
        for i in 1..pts.len() {
            if dup[i] { pts[i] = pts[i - 1]; }
        }
        let q = Bezier::new(pts).unwrap();
        for t in [0.0, u, 1.0] {
            prop_assert!(q.eval(t).is_finite());
            if let Some(tan) = q.unit_tangent(t) {
                prop_assert!(tan.is_finite() && (tan.length() - 1.0).abs() < 1e-12);
            }
            if let Some(k) = q.curvature(t) { prop_assert!(k.is_finite() && k >= 0.0); }
            if let Some(f) = q.frenet_frame(t) {
                prop_assert!(f.tangent.is_finite() && f.normal.is_finite() && f.binormal.is_finite());
                prop_assert!(f.curvature.is_finite() && f.torsion.is_finite());
            }
            if let Some(tau) = q.torsion(t) { prop_assert!(tau.is_finite()); }
        }
        let b = q.bounding_box();
        prop_assert!(b.min.is_finite() && b.max.is_finite());
    }

    #[test]
    fn polynomial_bezier_round_trip(c in prop::collection::vec(-10.0f64..10.0, 1..=8), u in -1.0f64..2.0) {
        let p = Polynomial::new(c).unwrap();
        let b = p.to_bezier();
        // Extrapolation outside [0, 1] is the same polynomial in both forms.
        let tol = 1e-12 * 4f64.powi(p.degree() as i32) * 2f64.powi(p.degree() as i32);
        prop_assert!((b.eval(u) - p.eval(u)).abs() <= tol, "{} vs {}", b.eval(u), p.eval(u));
    }
}
