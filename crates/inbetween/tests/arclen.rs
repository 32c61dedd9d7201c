//! Arc length against 30-digit mpmath quadrature (tests/data/arclen.json, made by
//! tests/data/make_arclen.py), its inverse, and the arc-length parameterisation.

mod common;

use glam::{DVec2, DVec3};
use inbetween::measure::{ArcLength, ArcLengthParam};
use inbetween::prelude::*;
use serde_json::Value;

fn cases() -> Vec<Value> {
    let doc: Value = serde_json::from_str(include_str!("data/arclen.json")).unwrap();
    doc["cases"].as_array().unwrap().clone()
}

fn check<P: Vector<Scalar = f64>>(name: &str, q: &CubicBez<P>, want: f64, want_sub: f64) {
    for accuracy in [1e-3, 1e-6, 1e-9] {
        // Below the resolution of f64 at the curve's length the request is met to rounding.
        let floor = 64.0 * f64::EPSILON * want;
        let got = q.arclen(accuracy);
        assert!(
            (got - want).abs() <= accuracy + floor,
            "{name} @ {accuracy}: {got} vs {want} (err {:e})",
            (got - want).abs()
        );
        let sub = q.arclen_range(0.2, 0.7, accuracy);
        assert!(
            (sub - want_sub).abs() <= accuracy + floor,
            "{name} sub @ {accuracy}: {sub} vs {want_sub}"
        );
    }
}

#[test]
fn lengths_match_mpmath_at_three_accuracies() {
    let mut n = 0;
    for case in cases() {
        let name = case["name"].as_str().unwrap();
        let pts: Vec<Vec<f64>> = case["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                p.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            })
            .collect();
        let want: f64 = case["length"].as_str().unwrap().parse().unwrap();
        let want_sub: f64 = case["sub_length"].as_str().unwrap().parse().unwrap();
        if pts[0].len() == 2 {
            let p: Vec<DVec2> = pts.iter().map(|v| DVec2::new(v[0], v[1])).collect();
            check(name, &CubicBez::new(p[0], p[1], p[2], p[3]), want, want_sub);
        } else {
            let p: Vec<DVec3> = pts.iter().map(|v| DVec3::new(v[0], v[1], v[2])).collect();
            check(name, &CubicBez::new(p[0], p[1], p[2], p[3]), want, want_sub);
        }
        n += 1;
    }
    assert!(n >= 89);
}

#[test]
fn inverse_arclen_finds_the_parameter() {
    let q = CubicBez::new(
        DVec2::ZERO,
        DVec2::ZERO,
        DVec2::new(300.0, 400.0),
        DVec2::new(600.0, 0.0),
    );
    let total = q.arclen(1e-10);
    for i in 0..=20 {
        let s = total * i as f64 / 20.0;
        let t = q.inv_arclen(s, 1e-9);
        assert!((q.arclen_range(0.0, t, 1e-11) - s).abs() <= 1e-9, "s={s}");
    }
    assert_eq!(q.inv_arclen(-1.0, 1e-9), 0.0);
    assert_eq!(q.inv_arclen(total * 2.0, 1e-9), 1.0);
    // A cusp: the speed vanishes at t = 0.5 and the bracket keeps Newton safe.
    let cusp = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
        DVec2::new(1.0, 0.0),
    );
    let half = cusp.arclen_range(0.0, 0.5, 1e-12);
    assert!((cusp.inv_arclen(half, 1e-10) - 0.5).abs() < 1e-6);
}

#[test]
fn arc_length_parameterisation_has_unit_speed() {
    let q = CubicBez::new(
        DVec3::ZERO,
        DVec3::new(0.0, 3.0, 1.0),
        DVec3::new(4.0, 3.0, -1.0),
        DVec3::new(4.0, 0.0, 0.0),
    );
    let r = ArcLengthParam::new(q, 1e-10);
    let l = r.length();
    assert!((l - q.arclen(1e-12)).abs() < 1e-9);
    // Equal steps in s are equal lengths along the curve.
    let n = 50;
    let ts: Vec<f64> = (0..=n).map(|i| r.param_at(l * i as f64 / n as f64)).collect();
    for w in ts.windows(2) {
        assert!((q.arclen_range(w[0], w[1], 1e-12) - l / n as f64).abs() < 1e-9);
    }
    // While equal steps in u are not.
    let uneven = (0..n)
        .map(|i| q.arclen_range(i as f64 / n as f64, (i + 1) as f64 / n as f64, 1e-12))
        .fold((f64::MAX, 0.0f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
    assert!(uneven.1 / uneven.0 > 1.2);
    // Eased motion: smoothstep starts and ends slowly.
    let smooth = |x: f64| x * x * (3.0 - 2.0 * x);
    let first = r.eval_eased(0.01, smooth).distance(r.eval_eased(0.0, smooth));
    let middle = r.eval_eased(0.51, smooth).distance(r.eval_eased(0.5, smooth));
    assert!(first < middle / 10.0);
    assert!((r.tangent_at(0.0).unwrap() - DVec3::new(0.0, 3.0, 1.0).normalize()).length() < 1e-12);
}

/// A long path (a 300-point B-spline over non-uniform knots, and the NURBS on it) has a
/// table entry per span, and its arc-length view still puts equal steps of `s` at equal
/// lengths: measured between the parameters it returns, each of 60 steps is its share of
/// the length to 10⁻⁷, and the whole length agrees with the sum of the spans.
#[test]
fn long_splines_have_unit_speed_views() {
    let mut next = common::uniform(0xA11C_E5EE_D5C0_FFEE);
    let count = 300;
    let points: Vec<DVec2> = (0..count)
        .map(|_| DVec2::new(next() * 1000.0, next() * 1000.0))
        .collect();
    let mut knots = vec![0.0; 4];
    let mut t = 0.0;
    for _ in 0..count - 4 {
        t += 0.5 + next();
        knots.push(t);
    }
    knots.extend([t + 1.0; 4]);
    let b = inbetween::spline::BSpline::new(3, points.clone(), knots.clone()).unwrap();
    assert_eq!(b.smooth_pieces(), count - 3);
    let weights: Vec<f64> = (0..count).map(|_| 0.5 + 2.0 * next()).collect();
    let n = inbetween::spline::Nurbs::new(3, points, weights, knots).unwrap();
    fn check<C: Differentiable<Point = DVec2> + Clone>(name: &str, c: &C) {
        let view = ArcLengthParam::new(c.clone(), 1e-8);
        let l = view.length();
        let (a, b) = c.domain();
        assert!((l - c.arclen_range(a, b, 1e-9)).abs() < 1e-7, "{name}");
        let steps = 60;
        let ts: Vec<f64> = (0..=steps)
            .map(|i| view.param_at(l * i as f64 / steps as f64))
            .collect();
        for w in ts.windows(2) {
            let d = c.arclen_range(w[0], w[1], 1e-10);
            assert!(
                (d - l / steps as f64).abs() < 1e-7,
                "{name}: {d} vs {}",
                l / steps as f64
            );
        }
    }
    check("B-spline", &b);
    check("NURBS", &n);
}

#[test]
fn arclen_of_every_curve_type() {
    let c = Circle::new(DVec2::new(3.0, -1.0), 2.5).unwrap();
    assert!((c.arclen(1e-12) - 5.0 * std::f64::consts::PI).abs() < 1e-11);
    let line = Line::new(DVec3::ZERO, DVec3::new(1.0, 2.0, 2.0));
    assert!((line.arclen(1e-12) - 3.0).abs() < 1e-14);
    let nurbs = inbetween::spline::Nurbs::circle(DVec2::ZERO, 1.0).unwrap();
    assert!((nurbs.arclen(1e-10) - std::f64::consts::TAU).abs() < 1e-10);
    let path = inbetween::spline::BezierSpline::from_points(&[
        DVec2::ZERO,
        DVec2::X,
        DVec2::X * 2.0,
        DVec2::X * 3.0,
        DVec2::X * 4.0,
        DVec2::X * 5.0,
        DVec2::X * 6.0,
    ])
    .unwrap();
    assert!((path.arclen(1e-12) - 6.0).abs() < 1e-12);
    let degenerate = CubicBez::new(DVec2::ONE, DVec2::ONE, DVec2::ONE, DVec2::ONE);
    assert_eq!(degenerate.arclen(1e-9), 0.0);
}

/// The parabola `(t, t²)` from 0 to `x` has the closed-form length
/// `(x√(1+4x²))/2 + asinh(2x)/4`: the polynomial path (a quadratic) against it.
#[test]
fn parabola_length_matches_its_closed_form() {
    for x in [0.1f64, 1.0, 3.0, 25.0] {
        let q = QuadBez::new(DVec2::ZERO, DVec2::new(x / 2.0, 0.0), DVec2::new(x, x * x));
        let want = x * (1.0 + 4.0 * x * x).sqrt() / 2.0 + (2.0 * x).asinh() / 4.0;
        for acc in [1e-6, 1e-12] {
            let got = q.arclen(acc);
            assert!((got - want).abs() <= acc + 1e-13 * want, "x {x}: {got} vs {want}");
        }
        // Also as f32, to its precision.
        let f = |v: DVec2| glam::Vec2::new(v.x as f32, v.y as f32);
        let q32 = QuadBez::new(f(q.p0), f(q.p1), f(q.p2));
        assert!(((q32.arclen(1e-3) as f64) - want).abs() <= 1e-3 + 1e-5 * want);
    }
}

/// Every polynomial type and splines of them, against the independent adaptive
/// Gauss-Kronrod integration of the speed at 1e-13: quintic Bezier (the general-degree
/// path), a 4-D cubic, a Catmull-Rom spline (segment by segment), a B-spline, a
/// sub-range and a reversed range.
#[test]
fn polynomial_lengths_agree_with_gauss_kronrod() {
    use inbetween::measure::integrate;
    fn reference<C: Differentiable<Point = P>, P: Vector<Scalar = f64>>(c: &C, t0: f64, t1: f64) -> f64 {
        // Split at a fine grid so knots and cusps fall on piece ends.
        let n = 64;
        (0..n)
            .map(|i| {
                let (a, b) = (
                    t0 + (t1 - t0) * i as f64 / n as f64,
                    t0 + (t1 - t0) * (i + 1) as f64 / n as f64,
                );
                integrate(&|t| c.derivative(t, 1).length(), a, b, 1e-15)
            })
            .sum()
    }
    fn check<C: Differentiable<Point = P>, P: Vector<Scalar = f64>>(name: &str, c: &C) {
        let (a, b) = c.domain();
        let mid = a + (b - a) * 0.37;
        for (t0, t1) in [(a, b), (mid, b), (b, mid)] {
            let want = reference(c, t0, t1);
            for acc in [1e-3, 1e-6, 1e-9] {
                let got = c.arclen_range(t0, t1, acc);
                assert!(
                    (got - want).abs() <= acc,
                    "{name} {t0}..{t1} at {acc}: {got} vs {want}"
                );
            }
        }
    }
    let quintic = Bezier::new(vec![
        DVec2::ZERO,
        DVec2::new(10.0, 30.0),
        DVec2::new(20.0, -30.0),
        DVec2::new(30.0, 30.0),
        DVec2::new(40.0, -30.0),
        DVec2::new(50.0, 0.0),
    ])
    .unwrap();
    check("quintic", &quintic);
    let v4 = |x: f64, y: f64, z: f64, w: f64| glam::DVec4::new(x, y, z, w);
    check(
        "4-D cubic",
        &CubicBez::new(
            v4(0.0, 0.0, 0.0, 0.0),
            v4(5.0, 1.0, -2.0, 3.0),
            v4(-1.0, 4.0, 2.0, 0.0),
            v4(3.0, 3.0, 1.0, -1.0),
        ),
    );
    let keys = [
        DVec2::ZERO,
        DVec2::new(100.0, 50.0),
        DVec2::new(200.0, -50.0),
        DVec2::new(300.0, 0.0),
        DVec2::new(250.0, 80.0),
    ];
    let cr = inbetween::spline::catmull_rom(
        &keys,
        inbetween::spline::Parameterization::Centripetal,
        inbetween::spline::EndCondition::Clamped,
    )
    .unwrap();
    check("catmull-rom", &cr);
    let b = inbetween::spline::BSpline::clamped(3, keys.to_vec()).unwrap();
    check("b-spline", &b);
    // A cusp exactly at the middle of the domain.
    let cusp = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
        DVec2::new(1.0, 0.0),
    );
    check("cusp", &cusp);
}

/// The plane-cubic path (`CubicBez::arclen_range` in 2-D, the bound computed from the
/// power form) and the general polynomial routine are both within the accuracy, so they
/// agree within twice it: random cubics with loops and cusps, coincident and collinear
/// control points, elevated quadratics, sub-ranges, reversed and empty ranges, in `f64`
/// and `f32`.
#[test]
fn plane_cubic_path_agrees_with_the_general_routine() {
    let mut next = common::uniform(0x853C_49E6_748F_EA9Bu64);
    for i in 0..600 {
        let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
        let (a, b, c, d) = (p(), p(), p(), p());
        let q = match i % 6 {
            0 => CubicBez::new(a, b, c, d),
            1 => CubicBez::new(a, a, d, d),
            2 => CubicBez::new(a, b, b, a),
            3 => CubicBez::new(a, a.lerp(d, 0.3), a.lerp(d, 0.6), d),
            4 => QuadBez::new(a, b, c).elevate(),
            // A cusp: the crossed control polygon (0,0), (1,1), (0,1), (1,0), scaled.
            _ => {
                let s = 1.0 + next() * 500.0;
                let at = |x: f64, y: f64| a + DVec2::new(x, y) * s;
                CubicBez::new(at(0.0, 0.0), at(1.0, 1.0), at(0.0, 1.0), at(1.0, 0.0))
            }
        };
        let (t0, t1) = match i % 4 {
            0 => (0.0, 1.0),
            1 => (next() * 0.5, 0.5 + next() * 0.5),
            2 => (0.9, 0.1),
            _ => (0.4, 0.4),
        };
        for accuracy in [1e-3, 1e-6, 1e-9] {
            let fast = q.arclen_range(t0, t1, accuracy);
            let general = inbetween::measure::polynomial_speed_integral(&q, 3, t0, t1, accuracy);
            let floor = 128.0 * f64::EPSILON * general.abs().max(1.0);
            assert!(
                (fast - general).abs() <= 2.0 * accuracy + floor,
                "case {i} [{t0}, {t1}] @ {accuracy}: {fast} vs {general}"
            );
        }
        let q32 = CubicBez::new(q.p0.as_vec2(), q.p1.as_vec2(), q.p2.as_vec2(), q.p3.as_vec2());
        let fast = q32.arclen_range(t0 as f32, t1 as f32, 1e-2);
        let general = inbetween::measure::polynomial_speed_integral(&q32, 3, t0 as f32, t1 as f32, 1e-2);
        let floor = 256.0 * f32::EPSILON * general.abs().max(1.0);
        assert!(
            (fast - general).abs() <= 2e-2 + floor,
            "f32 case {i}: {fast} vs {general}"
        );
    }
}

/// Rational quadratics (conics) against 30-digit quadrature (tests/data/conic_arclen.json,
/// made by tests/data/make_conic_arclen.py), middle weights from 1e-5 to 1e12: a heavy
/// weight runs most of each leg within about 1/w of an end, where the nodes of a
/// quadrature over the whole range see a still curve (weights of 1e12 used to measure
/// half the length, and of 1e8 missed 1e-9 by 30 times), and the end near t = 1 is only
/// resolved in a parameter measured from it.
#[test]
fn conic_lengths_match_mpmath_for_light_and_heavy_weights() {
    use inbetween::spline::Nurbs;
    let doc: Value = serde_json::from_str(include_str!("data/conic_arclen.json")).unwrap();
    let cases = doc["cases"].as_array().unwrap();
    assert!(cases.len() >= 20);
    for case in cases {
        let name = case["name"].as_str().unwrap();
        let w = case["weight"].as_f64().unwrap();
        let p: Vec<Vec<f64>> = serde_json::from_value(case["points"].clone()).unwrap();
        let want: f64 = case["length"].as_str().unwrap().parse().unwrap();
        let want_sub: f64 = case["sub_length"].as_str().unwrap().parse().unwrap();
        let (t0, t1) = (case["t0"].as_f64().unwrap(), case["t1"].as_f64().unwrap());
        let lengths: Box<dyn Fn(f64) -> (f64, f64)> = if p[0].len() == 2 {
            let q: Vec<DVec2> = p.iter().map(|v| DVec2::new(v[0], v[1])).collect();
            let n = Nurbs::conic(q[0], q[1], q[2], w).unwrap();
            Box::new(move |acc| (n.arclen(acc), n.arclen_range(t0, t1, acc)))
        } else {
            let q: Vec<DVec3> = p.iter().map(|v| DVec3::new(v[0], v[1], v[2])).collect();
            let n = Nurbs::conic(q[0], q[1], q[2], w).unwrap();
            Box::new(move |acc| (n.arclen(acc), n.arclen_range(t0, t1, acc)))
        };
        for accuracy in [1e-3, 1e-6, 1e-9] {
            let floor = 64.0 * f64::EPSILON * want;
            let (got, sub) = lengths(accuracy);
            assert!(
                (got - want).abs() <= accuracy + floor,
                "{name} @ {accuracy}: {got} vs {want} (err {:e})",
                (got - want).abs()
            );
            assert!(
                (sub - want_sub).abs() <= accuracy + floor,
                "{name} {t0}..{t1} @ {accuracy}: {sub} vs {want_sub} (err {:e})",
                (sub - want_sub).abs()
            );
        }
    }
}

/// The same conic, its weights scaled by 2^±530 (beyond the square root of the largest
/// `f64`), measures as it does unscaled: the stored weights are brought to about 1.
#[test]
fn nurbs_length_does_not_depend_on_the_weights_scale() {
    use inbetween::spline::Nurbs;
    let p = vec![
        DVec2::new(-3.0, 1.0),
        DVec2::new(40.0, 70.0),
        DVec2::new(90.0, -5.0),
        DVec2::new(120.0, 30.0),
    ];
    let knots = vec![0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0];
    let base = Nurbs::new(2, p.clone(), vec![1.0, 3.0, 0.5, 1.0], knots.clone()).unwrap();
    let want = base.arclen(1e-10);
    for scale in [2f64.powi(530), 2f64.powi(-530), 1e300, 1e-300, 1e160] {
        let weights: Vec<f64> = [1.0, 3.0, 0.5, 1.0].iter().map(|w| w * scale).collect();
        let n = Nurbs::new(2, p.clone(), weights.clone(), knots.clone()).unwrap();
        assert_eq!(n.weights(), weights, "the weights read back as given");
        let got = n.arclen(1e-10);
        assert!((got - want).abs() < 1e-9, "scale {scale:e}: {got} vs {want}");
    }
}
