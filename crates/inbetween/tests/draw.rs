//! Drawing: the four polyline methods, the deviation measure, and the guaranteed
//! tolerance of the adaptive flattener on hard curves.

mod common;

use glam::{DVec2, DVec3};
use inbetween::draw::{self, Polyline};
use inbetween::measure::Nearest;
use inbetween::prelude::*;

/// Deterministic test curves: random cubics and quadratics in a 1000-unit box plus the
/// hard cases.
fn curves() -> Vec<(String, CubicBez<DVec2>)> {
    let mut next = common::uniform(0x2545_F491_4F6C_DD1Du64);
    let mut out: Vec<(String, CubicBez<DVec2>)> = (0..60)
        .map(|i| {
            let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
            (format!("random {i}"), CubicBez::new(p(), p(), p(), p()))
        })
        .collect();
    // Elevated quadratics, as TrueType outlines give them (the flattener places their
    // vertices in closed form).
    out.extend((0..20).map(|i| {
        let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
        (format!("quadratic {i}"), QuadBez::new(p(), p(), p()).elevate())
    }));
    let v = |x: f64, y: f64| DVec2::new(x, y);
    let quad = |a: DVec2, b: DVec2, c: DVec2| QuadBez::new(a, b, c).elevate();
    out.extend([
        (
            "sharp parabola".to_string(),
            quad(v(0.0, 0.0), v(500.0, 1000.0), v(1000.0, 0.0)),
        ),
        (
            "needle parabola".to_string(),
            quad(v(0.0, 0.0), v(1000.0, 1.0), v(0.0, 2.0)),
        ),
        (
            "flat parabola".to_string(),
            quad(v(0.0, 0.0), v(500.0, 1e-3), v(1000.0, 0.0)),
        ),
        (
            "folded parabola".to_string(),
            quad(v(0.0, 0.0), v(1000.0, 0.0), v(200.0, 0.0)),
        ),
        (
            "parabola at 1e6".to_string(),
            quad(v(1e6, 1e6), v(1e6 + 300.0, 1e6 + 900.0), v(1e6 + 1000.0, 1e6)),
        ),
        (
            "cusp".to_string(),
            CubicBez::new(v(0.0, 0.0), v(1000.0, 1000.0), v(0.0, 1000.0), v(1000.0, 0.0)),
        ),
        (
            "loop".to_string(),
            CubicBez::new(v(0.0, 0.0), v(1200.0, 1000.0), v(-200.0, 1000.0), v(1000.0, 0.0)),
        ),
        (
            "s-curve".to_string(),
            CubicBez::new(v(0.0, 0.0), v(1000.0, 0.0), v(0.0, 1000.0), v(1000.0, 1000.0)),
        ),
        (
            "near-degenerate".to_string(),
            CubicBez::new(v(0.0, 0.0), v(0.0, 0.0), v(1000.0, 1e-3), v(1000.0, 0.0)),
        ),
        (
            "doubling back".to_string(),
            CubicBez::new(v(0.0, 0.0), v(1000.0, 0.0), v(-500.0, 0.0), v(200.0, 0.0)),
        ),
        (
            "very short".to_string(),
            CubicBez::new(v(0.0, 0.0), v(1e-4, 2e-4), v(3e-4, 2e-4), v(4e-4, 0.0)),
        ),
        (
            "very long".to_string(),
            CubicBez::new(v(0.0, 0.0), v(1e6, 2e6), v(3e6, -2e6), v(4e6, 0.0)),
        ),
        (
            "offset 1e6".to_string(),
            CubicBez::new(
                v(1e6, 1e6),
                v(1e6 + 300.0, 1e6 + 900.0),
                v(1e6 + 700.0, 1e6 - 900.0),
                v(1e6 + 1000.0, 1e6),
            ),
        ),
    ]);
    out
}

#[test]
fn flattener_honours_every_tolerance_on_hard_curves() {
    let mut ratios = Vec::new();
    for tol in [0.1, 0.01, 0.001] {
        for (name, c) in curves() {
            let p = draw::flatten(&c, tol);
            let dev = draw::deviation(&c, &p).distance;
            assert!(
                dev <= tol * (1.0 + 1e-9),
                "{name} at {tol}: deviation {dev} ({} segments)",
                p.segments()
            );
            assert_eq!(p.points[0], c.p0);
            assert_eq!(*p.points.last().unwrap(), c.p3);
            assert!(
                p.params.windows(2).all(|w| w[0] < w[1]),
                "{name}: parameters must increase"
            );
            let opt = draw::optimal_segments(&c, tol);
            if opt > 20.0 {
                ratios.push(p.segments() as f64 / opt);
            }
        }
    }
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    let worst = ratios.iter().cloned().fold(0.0, f64::max);
    eprintln!(
        "segments / optimum: mean {mean:.3}, worst {worst:.3} over {} curves",
        ratios.len()
    );
    // The mean is the flattener's claim; a single curve of 20-40 segments also pays for
    // rounding its count up and for the odd split piece.
    assert!(mean <= 1.10, "mean ratio to the optimum {mean}");
    assert!(worst <= 1.2, "worst ratio to the optimum {worst}");
}

#[test]
fn flattener_works_in_3d_and_for_splines() {
    let c = CubicBez::new(
        DVec3::ZERO,
        DVec3::new(100.0, 0.0, 100.0),
        DVec3::new(0.0, 100.0, -100.0),
        DVec3::new(100.0, 100.0, 0.0),
    );
    for tol in [0.1, 0.01] {
        let p = draw::flatten(&c, tol);
        assert!(draw::deviation(&c, &p).distance <= tol * (1.0 + 1e-9));
    }
    let path = inbetween::spline::catmull_rom(
        &[
            DVec2::ZERO,
            DVec2::new(100.0, 50.0),
            DVec2::new(200.0, -50.0),
            DVec2::new(300.0, 0.0),
        ],
        inbetween::spline::Parameterization::Centripetal,
        inbetween::spline::EndCondition::Clamped,
    )
    .unwrap();
    let p = draw::flatten(&path, 0.05);
    assert!(draw::deviation(&path, &p).distance <= 0.05 * (1.0 + 1e-9));
    assert_eq!(*p.params.last().unwrap(), path.domain().1);
    let b = inbetween::spline::BSpline::clamped(
        3,
        vec![
            DVec2::ZERO,
            DVec2::new(50.0, 100.0),
            DVec2::new(100.0, -100.0),
            DVec2::new(150.0, 50.0),
            DVec2::new(200.0, 0.0),
        ],
    )
    .unwrap();
    let p = draw::flatten(&b, 0.05);
    assert!(draw::deviation(&b, &p).distance <= 0.05 * (1.0 + 1e-9));
    let quintic = Bezier::new(vec![
        DVec2::ZERO,
        DVec2::new(10.0, 30.0),
        DVec2::new(20.0, -30.0),
        DVec2::new(30.0, 30.0),
        DVec2::new(40.0, -30.0),
        DVec2::new(50.0, 0.0),
    ])
    .unwrap();
    let p = draw::flatten(&quintic, 0.01);
    assert!(draw::deviation(&quintic, &p).distance <= 0.01 * (1.0 + 1e-9));
}

#[test]
fn deviation_measures_a_known_distance() {
    // The parabola (0,0)-(1,2)-(2,0) peaks at height 1 above its chord.
    let q = QuadBez::new(DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0));
    let chord = Polyline {
        points: vec![q.p0, q.p2],
        params: vec![0.0, 1.0],
    };
    let d = draw::deviation(&q, &chord);
    assert!((d.distance - 1.0).abs() < 1e-12, "{d:?}");
    assert!((d.t - 0.5).abs() < 1e-6);
    // piece_deviation agrees with the sampled measure on random pieces.
    for (name, c) in curves().into_iter().take(20) {
        for (t0, t1) in [(0.0, 1.0), (0.1, 0.3), (0.45, 0.5)] {
            let exact = draw::piece_deviation(&c, t0, t1);
            let piece = Polyline {
                points: vec![c.eval(t0), c.eval(t1)],
                params: vec![t0, t1],
            };
            let sampled = draw::deviation(&c, &piece).distance;
            assert!(
                (exact - sampled).abs() <= 1e-9 * (1.0 + exact),
                "{name} [{t0}, {t1}]: {exact} vs {sampled}"
            );
        }
    }
}

/// The deviation is two-sided: a polyline point far from the curve counts even where
/// every curve point lies near the polyline. Checked against brute force: the curve
/// sampled 40,000 times against every segment, and 100 points a segment against the
/// cubic's exact global nearest point (the roots of its distance's derivative).
#[test]
fn deviation_measures_the_polyline_side_too() {
    let v = |x: f64, y: f64| DVec2::new(x, y);
    let line = Line::new(v(0.0, 0.0), v(10.0, 0.0));
    // A polyline running 2 past the curve's end: every curve point is on it.
    let over = Polyline {
        points: vec![v(0.0, 0.0), v(12.0, 0.0)],
        params: vec![0.0, 1.0],
    };
    let d = draw::deviation(&line, &over);
    assert!(d.from_curve < 1e-12 && (d.distance - 2.0).abs() < 1e-9, "{d:?}");
    assert!((d.t - 1.0).abs() < 1e-9, "{d:?}");
    // Bad polylines: a non-finite point measures NaN; arrays of different lengths are
    // measured over the shorter.
    let broken = Polyline {
        points: vec![v(0.0, 0.0), v(f64::NAN, 1.0), v(10.0, 0.0)],
        params: vec![0.0, 0.5, 1.0],
    };
    assert!(draw::deviation(&line, &broken).distance.is_nan());
    let uneven = Polyline {
        points: vec![v(0.0, 0.0), v(10.0, 0.0), v(20.0, 5.0)],
        params: vec![0.0, 1.0],
    };
    assert!(draw::deviation(&line, &uneven).distance < 1e-12);
    // The flattener's polylines have their vertices on the curve: no side is farther.
    for (name, c) in curves().into_iter().take(30) {
        let p = draw::flatten(&c, 0.1);
        let d = draw::deviation(&c, &p);
        assert_eq!(d.distance, d.from_curve, "{name}");
    }
    // Flattened polylines with their inner vertices moved up to 3 off the curve.
    let mut next = common::uniform(0x9E37_79B9_7F4A_7C15);
    let mut farther = 0;
    for (name, c) in curves().into_iter().take(12) {
        let mut p = draw::flatten(&c, 0.1);
        let n = p.points.len();
        for q in &mut p.points[1..n - 1] {
            *q += v(next() * 6.0 - 3.0, next() * 6.0 - 3.0);
        }
        let d = draw::deviation(&c, &p);
        let segment = |q: DVec2, a: DVec2, b: DVec2| {
            let ab = b - a;
            let s = ((q - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
            q.distance(a + ab * s)
        };
        let from_curve = (0..=40_000)
            .map(|k| {
                let q = c.eval(k as f64 / 40_000.0);
                p.points
                    .windows(2)
                    .map(|w| segment(q, w[0], w[1]))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max);
        let from_polyline = p
            .points
            .windows(2)
            .flat_map(|w| (0..=100).map(move |k| w[0].lerp(w[1], k as f64 / 100.0)))
            .map(|q| c.nearest(q).distance)
            .fold(0.0, f64::max);
        // Brute force misses a maximum between its samples by up to their spacing
        // (about 0.04 on the curve, 0.1 along a segment; the vertices are samples), from
        // below; measured, 0.0026 on the curve's side.
        let brute = from_curve.max(from_polyline);
        assert!(
            d.distance >= brute - 1e-9 && d.distance <= brute + 0.01,
            "{name}: {d:?} against {from_curve} and {from_polyline}"
        );
        assert!(
            d.from_curve >= from_curve - 1e-9 && d.from_curve <= from_curve + 0.01,
            "{name}: {d:?} against {from_curve}"
        );
        if from_polyline > from_curve + 0.05 {
            farther += 1;
            assert!(d.distance > d.from_curve, "{name}: {d:?}");
        }
    }
    // The polyline's side decides on most of these curves (11 of the 12).
    assert!(farther >= 8, "{farther}");
}

#[test]
fn the_course_methods() {
    let c = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(0.0, 100.0),
        DVec2::new(100.0, 100.0),
        DVec2::new(100.0, 0.0),
    );
    // Stepping: more steps, smaller deviation (quadratically).
    let d8 = draw::stats(&c, &draw::step(&c, 8));
    let d16 = draw::stats(&c, &draw::step(&c, 16));
    assert_eq!((d8.segments, d16.segments), (8, 16));
    assert!(d16.max_deviation < d8.max_deviation / 3.5);
    // Forward differencing gives the same points.
    let fd = draw::forward_differencing(&c, 16);
    for (a, b) in fd.points.iter().zip(&draw::step(&c, 16).points) {
        assert!((*a - *b).length() < 1e-10);
    }
    // Uniform subdivision: 2^depth pieces whose polygons join end to end.
    let sub = draw::subdivide_depth(&c.to_bezier(), 4);
    assert_eq!(sub.polygons.len(), 16);
    for w in sub.polygons.windows(2) {
        assert_eq!(w[0][3], w[1][0]);
    }
    // Flatness-test subdivision honours its tolerance, with more segments than the flattener.
    let flat = draw::subdivide_flat(&c.to_bezier(), 0.01);
    let dev = draw::deviation(&c, &flat.polyline).distance;
    assert!(dev <= 0.01);
    let adaptive = draw::flatten(&c, 0.01);
    assert!(
        adaptive.segments() < flat.polyline.segments(),
        "{} vs {}",
        adaptive.segments(),
        flat.polyline.segments()
    );
}

#[test]
fn nearest_point_is_global() {
    use inbetween::measure::{Nearest, nearest_sampled};
    for (name, c) in curves().into_iter().take(30) {
        for k in 0..8 {
            let p = DVec2::new(137.0 * k as f64 - 100.0, 1100.0 - 161.0 * k as f64);
            let n = c.nearest(p);
            // Dense sampling never finds anything closer.
            let dense = (0..=20_000)
                .map(|i| c.eval(i as f64 / 20_000.0).distance(p))
                .fold(f64::INFINITY, f64::min);
            assert!(
                n.distance <= dense + 1e-9,
                "{name}: {} vs dense {dense}",
                n.distance
            );
            assert!((c.eval(n.t) - n.point).length() < 1e-9);
            let s = nearest_sampled(&c, p, 64);
            assert!(
                (s.distance - n.distance).abs() < 1e-6 * (1.0 + n.distance),
                "{name}: sampled {} vs exact {}",
                s.distance,
                n.distance
            );
        }
    }
    let circle = Circle::new(DVec2::new(1.0, 1.0), 2.0).unwrap();
    let n = nearest_sampled(&circle, DVec2::new(5.0, 1.0), 32);
    assert!((n.distance - 2.0).abs() < 1e-12 && (n.point - DVec2::new(3.0, 1.0)).length() < 1e-9);
    let path = inbetween::spline::BezierSpline::from_points(&[
        DVec2::ZERO,
        DVec2::new(1.0, 1.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(3.0, 0.0),
        DVec2::new(4.0, -1.0),
        DVec2::new(5.0, -1.0),
        DVec2::new(6.0, 0.0),
    ])
    .unwrap();
    let n = path.nearest(DVec2::new(4.5, -3.0));
    assert!(n.t > 1.0 && n.t < 2.0);
}

/// B-splines and NURBS find their nearest point exactly, span by span (a circle in closed
/// form): never farther
/// than 40,000 samples of the curve find, at its own parameter, and equal to the sampled
/// search's refined answer; a circle's centre is its radius from every point of it.
#[test]
fn bspline_and_nurbs_nearest_points_are_global() {
    use inbetween::measure::{Nearest, NearestPoint, nearest_sampled};
    use inbetween::spline::{BSpline, Nurbs};
    let mut next = common::uniform(0x5EED_0FB5_917E_5000);
    fn check<C: Curve<Point = DVec2> + Nearest + inbetween::Differentiable>(name: &str, c: &C, p: DVec2) {
        let n: NearestPoint<DVec2> = c.nearest(p);
        let (a, b) = c.domain();
        let dense = (0..=40_000)
            .map(|i| c.eval(a + (b - a) * i as f64 / 40_000.0).distance(p))
            .fold(f64::INFINITY, f64::min);
        assert!(
            n.distance <= dense + 1e-9,
            "{name} at {p}: {} vs dense {dense}",
            n.distance
        );
        assert!((c.eval(n.t) - n.point).length() < 1e-9 && (n.point.distance(p) - n.distance).abs() < 1e-9);
        let s = nearest_sampled(c, p, 4_000);
        assert!(
            n.distance <= s.distance + 1e-9 && s.distance - n.distance < 1e-6 * (1.0 + n.distance),
            "{name} at {p}: sampled {} vs exact {}",
            s.distance,
            n.distance
        );
    }
    for round in 0..12 {
        let degree = 2 + round % 3;
        let count = 8 + 3 * round;
        let points: Vec<DVec2> = (0..count)
            .map(|_| DVec2::new(next() * 1000.0, next() * 1000.0))
            .collect();
        let mut knots = vec![0.0; degree + 1];
        let mut t = 0.0;
        for _ in 0..count - degree - 1 {
            t += 0.2 + next();
            knots.push(t);
        }
        knots.extend(std::iter::repeat_n(t + 0.2 + next(), degree + 1));
        let b = BSpline::new(degree, points.clone(), knots.clone()).unwrap();
        let weights: Vec<f64> = (0..count).map(|_| 0.2 + 4.8 * next()).collect();
        let n = Nurbs::new(degree, points, weights, knots).unwrap();
        for _ in 0..6 {
            let p = DVec2::new(next() * 1400.0 - 200.0, next() * 1400.0 - 200.0);
            check(&format!("B-spline {round}"), &b, p);
            check(&format!("NURBS {round}"), &n, p);
        }
    }
    // A circle's in closed form.
    let round = Circle::new(DVec2::new(3.0, -2.0), 5.0).unwrap();
    for _ in 0..20 {
        let p = DVec2::new(next() * 30.0 - 12.0, next() * 30.0 - 17.0);
        check("circle", &round, p);
        assert!((round.nearest(p).distance - (p.distance(round.center) - 5.0).abs()).abs() < 1e-12);
    }
    assert_eq!(round.nearest(round.center).t, 0.0);
    let circle = Nurbs::circle(DVec2::new(3.0, -2.0), 5.0).unwrap();
    let n = circle.nearest(DVec2::new(3.0, -2.0));
    assert!((n.distance - 5.0).abs() < 1e-12, "{n:?}");
    let n = circle.nearest(DVec2::new(3.0, 10.0));
    assert!(
        (n.distance - 7.0).abs() < 1e-12 && (n.point - DVec2::new(3.0, 3.0)).length() < 1e-9,
        "{n:?}"
    );
}

#[test]
fn inflections_of_plane_cubics() {
    let s = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(1000.0, 0.0),
        DVec2::new(0.0, 1000.0),
        DVec2::new(1000.0, 1000.0),
    );
    let inf = s.inflections();
    assert_eq!(inf.len(), 1);
    assert!((inf[0] - 0.5).abs() < 1e-12);
    // The signed curvature changes sign across it.
    let (a, b) = (
        s.signed_curvature(inf[0] - 1e-3).unwrap(),
        s.signed_curvature(inf[0] + 1e-3).unwrap(),
    );
    assert!(a * b < 0.0);
    let arch = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(0.0, 1.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(1.0, 0.0),
    );
    assert!(arch.inflections().is_empty());
}

#[test]
fn fitted_curves_stay_within_tolerance_of_every_point() {
    use inbetween::fit::fit_curve;
    use inbetween::measure::Nearest;
    // A sketched stroke: a spiral with a little deterministic wobble, and a sharp turn.
    let mut pts: Vec<DVec2> = (0..=200)
        .map(|i| {
            let a = i as f64 * 0.05;
            DVec2::new(a.cos(), a.sin()) * (20.0 + 8.0 * a)
                + DVec2::new((i as f64 * 1.7).sin(), (i as f64 * 2.3).cos()) * 0.3
        })
        .collect();
    let corner = pts[200];
    pts.extend((1..=30).map(|i| corner + DVec2::new(i as f64 * 3.0, -(i as f64) * 2.0)));
    for tol in [2.0, 0.5, 0.1] {
        let s = fit_curve(&pts, tol).unwrap();
        for (k, p) in pts.iter().enumerate() {
            let n = s.nearest(*p);
            assert!(
                n.distance <= tol * (1.0 + 1e-9),
                "tol {tol}: point {k} is {} away",
                n.distance
            );
        }
        for c in s.continuity_report(1e-9) {
            assert!(c.g1, "joint {} is not G1 at tol {tol}", c.joint);
        }
        if tol >= 2.0 {
            // Well above the wobble the fit smooths it out with few segments.
            assert!(
                s.len() < pts.len() / 8,
                "tol {tol}: {} segments for {} points",
                s.len(),
                pts.len()
            );
        }
    }
    // Samples of a single cubic fit with one segment.
    let q = CubicBez::new(
        DVec3::ZERO,
        DVec3::new(10.0, 30.0, 5.0),
        DVec3::new(40.0, 30.0, -5.0),
        DVec3::new(50.0, 0.0, 0.0),
    );
    let samples: Vec<DVec3> = (0..=40).map(|i| q.eval(i as f64 / 40.0)).collect();
    assert_eq!(fit_curve(&samples, 0.05).unwrap().len(), 1);
}

/// A five-component value (wider than the flattener's structure-of-arrays batches, so
/// it takes the one-piece-at-a-time path).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Five([f64; 5]);

impl std::ops::Add for Five {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Five(std::array::from_fn(|i| self.0[i] + o.0[i]))
    }
}
impl std::ops::Sub for Five {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Five(std::array::from_fn(|i| self.0[i] - o.0[i]))
    }
}
impl std::ops::Neg for Five {
    type Output = Self;
    fn neg(self) -> Self {
        Five(self.0.map(|x| -x))
    }
}
impl std::ops::Mul<f64> for Five {
    type Output = Self;
    fn mul(self, s: f64) -> Self {
        Five(self.0.map(|x| x * s))
    }
}
impl std::ops::Div<f64> for Five {
    type Output = Self;
    fn div(self, s: f64) -> Self {
        Five(self.0.map(|x| x / s))
    }
}
impl std::ops::AddAssign for Five {
    fn add_assign(&mut self, o: Self) {
        *self = *self + o
    }
}
impl std::ops::SubAssign for Five {
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o
    }
}
impl Vector for Five {
    type Scalar = f64;
    const DIM: usize = 5;
    const ZERO: Self = Five([0.0; 5]);
    fn component(self, axis: usize) -> f64 {
        self.0[axis]
    }
    fn with_component(mut self, axis: usize, v: f64) -> Self {
        self.0[axis] = v;
        self
    }
}

/// The flattener's guarantee in every dimension it handles: 1-D, `f32` and `f64` 2-D,
/// 3-D, 4-D and a 5-component type.
#[test]
fn flattener_honours_the_tolerance_in_every_dimension() {
    use glam::{DVec4, Vec2};
    let mut unit = common::uniform(0x9E37_79B9_7F4A_7C15u64);
    let mut next = move || unit() * 1000.0;
    fn check<P: Vector<Scalar = S>, S: Scalar>(c: &CubicBez<P>, tol: S, slack: f64) {
        let p = draw::flatten(c, tol);
        let dev = draw::deviation(c, &p).distance.to_f64();
        assert!(
            dev <= tol.to_f64() * (1.0 + slack),
            "{}: deviation {dev} over {tol:?} for {c:?}",
            std::any::type_name::<P>()
        );
        assert!(p.params.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(*p.points.last().unwrap(), c.p3);
    }
    for _ in 0..20 {
        let mut four = || [next(), next(), next(), next()];
        let (a, b, c, d) = (four(), four(), four(), four());
        for tol in [1.0, 0.1, 0.01] {
            check(&CubicBez::new(a[0], b[0], c[0], d[0]), tol, 1e-9);
            let v2 = |p: [f64; 4]| DVec2::new(p[0], p[1]);
            check(&CubicBez::new(v2(a), v2(b), v2(c), v2(d)), tol, 1e-9);
            let f2 = |p: [f64; 4]| Vec2::new(p[0] as f32, p[1] as f32);
            // In f32 the points (and the measure itself) round to 2⁻²⁴ of 1000 units,
            // 6e-5: allow a few of those.
            let rounding = 8.0 * 1000.0 * f32::EPSILON as f64 / tol;
            check(&CubicBez::new(f2(a), f2(b), f2(c), f2(d)), tol as f32, rounding);
            let v3 = |p: [f64; 4]| DVec3::new(p[0], p[1], p[2]);
            check(&CubicBez::new(v3(a), v3(b), v3(c), v3(d)), tol, 1e-9);
            let v4 = |p: [f64; 4]| DVec4::new(p[0], p[1], p[2], p[3]);
            check(&CubicBez::new(v4(a), v4(b), v4(c), v4(d)), tol, 1e-9);
            let v5 = |p: [f64; 4]| Five([p[0], p[1], p[2], p[3], p[0] - p[1]]);
            check(&CubicBez::new(v5(a), v5(b), v5(c), v5(d)), tol, 1e-9);
        }
    }
}

/// A tolerance far below the curve's scale (millions of vertices, well over 100,000 in
/// some density cells): the vertices stay in parameter order and each piece stays
/// within the tolerance of its chord (checked on a sample of pieces).
#[test]
fn flattening_to_millions_of_vertices_keeps_them_in_order() {
    let q = CubicBez::new(
        DVec2::new(0.0, 0.0),
        DVec2::new(300.0, 1000.0),
        DVec2::new(700.0, -1000.0),
        DVec2::new(1000.0, 0.0),
    );
    // 3·10⁻¹³ of the coordinates: just above the flattener's floor (1024 ε).
    let tol = 3e-10;
    let p = draw::flatten(&q, tol);
    assert!(p.points.len() > 1_500_000, "{} vertices", p.points.len());
    assert!(
        p.params.windows(2).all(|w| w[0] < w[1]),
        "parameters out of order"
    );
    for k in (0..p.params.len() - 1).step_by(9973) {
        let d = draw::piece_deviation(&q, p.params[k], p.params[k + 1]);
        assert!(d <= tol * (1.0 + 1e-6) + 1e-12, "piece {k}: {d}");
    }
}

/// The tolerance is relative to the curve: at every scale from 10⁻¹² to 10¹² (and for
/// cusps, coincident and collinear control points) a relative tolerance down to 10⁻¹⁰
/// is honoured, parameters stay in order, and a tolerance below what `f64` resolves at
/// the coordinates (or zero, or NaN) is raised to a floor the result honours (to its
/// rounding), instead
/// of an absolute `ε` that failed tiny curves (a curve 10⁻¹¹ across asked for 10⁻²⁰
/// used to get 2.2·10⁻¹⁶).
#[test]
fn flattener_tolerance_is_relative_to_the_curve() {
    let mut next = common::uniform(0x1234_5678_9ABC_DEF1);
    for i in 0..200 {
        let scale = 10f64.powf(next() * 24.0 - 12.0);
        let tol = scale * 10f64.powf(-(next() * 9.0) - 1.0);
        let mut p = || DVec2::new(next(), next()) * scale;
        let mut c = CubicBez::new(p(), p(), p(), p());
        match i % 5 {
            1 => c.p1 = c.p0,
            2 => c.p2 = c.p1,
            3 => (c.p1, c.p2) = (c.p0 + (c.p3 - c.p0) * 2.0, c.p0 - (c.p3 - c.p0)),
            4 => c = QuadBez::new(c.p0, c.p1, c.p3).elevate(),
            _ => {}
        }
        let out = draw::flatten(&c, tol);
        assert!(
            out.params.windows(2).all(|w| w[0] < w[1]),
            "case {i}: parameters out of order at scale {scale:e}, tolerance {tol:e}: {c:?}"
        );
        if out.points.len() < 1000 {
            let d = draw::deviation(&c, &out).distance;
            assert!(
                d <= tol * (1.0 + 1e-6),
                "case {i}: {d:e} over {tol:e} at scale {scale:e}"
            );
        }
    }
    // Below the floor: 1024 ε of the largest coordinate.
    let c = CubicBez::new(
        DVec2::new(0.0, 0.0),
        DVec2::new(0.3, 0.9),
        DVec2::new(0.7, -0.9),
        DVec2::new(1.0, 0.0),
    );
    let floor = 1024.0 * f64::EPSILON;
    let at_floor = draw::flatten(&c, floor);
    for tol in [0.0, 1e-300, f64::NAN] {
        assert_eq!(draw::flatten(&c, tol).points, at_floor.points, "tolerance {tol}");
    }
    let p = &at_floor.params;
    assert!(p.len() > 100_000 && p.windows(2).all(|w| w[0] < w[1]));
    for k in (0..p.len() - 1).step_by(997) {
        // Within the floor to its rounding (a part in a thousand).
        let d = draw::piece_deviation(&c, p[k], p[k + 1]);
        assert!(d <= floor * 1.01, "piece {k}: {d:e}");
    }
}

/// Coordinates near the ends of `f64`'s range (10⁻³⁰⁰ to 10³⁰⁰ across, where squares of
/// coordinates overflow or underflow): the tolerance is still honoured, measured on the
/// curve and polyline scaled back into range by the same power of two (exact), instead of
/// one segment passing an overflowed flat test (a curve 10³⁰⁰ across took one segment
/// 10²⁹⁹ off). Splines of such curves flatten the same way, and arc lengths (plane
/// cubics, the generic polynomial path, B-splines, NURBS) are the scaled curve's, scaled
/// back, instead of infinite or zero.
#[test]
fn extreme_coordinates_are_flattened_and_measured() {
    let mut next = common::uniform(0x5CA1_AB1E_0BAD_F00D);
    for i in 0..120 {
        let e = if i % 2 == 0 {
            400 + (next() * 620.0) as i32
        } else {
            -1000 + (next() * 600.0) as i32
        };
        let scale = 2f64.powi(e);
        let rel = 10f64.powf(-(next() * 7.0) - 2.0);
        let mut p = || DVec2::new(next() - 0.5, next() - 0.5) * scale;
        let mut c = CubicBez::new(p(), p(), p(), p());
        if i % 3 == 1 {
            c.p1 = c.p0; // a coincident pair
        }
        let tol = rel * scale;
        let out = draw::flatten(&c, tol);
        assert!(out.params.windows(2).all(|w| w[0] < w[1]), "case {i}");
        assert_eq!(*out.points.last().unwrap(), c.p3, "case {i}: the end exactly");
        assert!(
            out.points.len() > 2 && out.points.len() < 100_000,
            "case {i}: {} points",
            out.points.len()
        );
        // Measured in range: everything times 2^-e, which is exact.
        let back = 2f64.powi(-e);
        let unit = CubicBez::new(c.p0 * back, c.p1 * back, c.p2 * back, c.p3 * back);
        let line = draw::Polyline {
            points: out.points.iter().map(|&q| q * back).collect(),
            params: out.params.clone(),
        };
        let d = draw::deviation(&unit, &line).distance;
        assert!(d <= rel * (1.0 + 1e-6), "case {i} at 2^{e}: {d:e} over {rel:e}");
        assert!(d > 0.3 * rel, "case {i}: {d:e}, far inside {rel:e}");
    }
    // A spline (a run) with one extreme segment among ordinary ones.
    let at = DVec2::new;
    let big = 1e300;
    let segments = [
        CubicBez::new(at(0.0, 0.0), at(0.0, big), at(big, big), at(big, 0.0)),
        CubicBez::new(
            at(big, 0.0),
            at(big, -big),
            at(2.0 * big, -big),
            at(2.0 * big, 0.0),
        ),
    ];
    let run = draw::flatten_path(&segments, big * 1e-6);
    let one = draw::flatten(&segments[0], big * 1e-6);
    assert!(run.points.len() > 100 && run.points[..one.points.len()] == one.points[..]);
    // Degree five and a NURBS quarter circle (the high-degree flattener), both ways.
    for e in [900, -900] {
        let (scale, back) = (2f64.powi(e), 2f64.powi(-e));
        let unit: Vec<DVec2> = [
            (0.0, 0.0),
            (1.0, 0.5),
            (0.2, 0.2),
            (0.3, 0.0),
            (0.4, 1.0),
            (0.9, 0.1),
        ]
        .map(|(x, y)| DVec2::new(x, y))
        .to_vec();
        let big = inbetween::Bezier::new(unit.iter().map(|&p| p * scale).collect()).unwrap();
        let out = draw::flatten(&big, 1e-6 * scale);
        let line = draw::Polyline {
            points: out.points.iter().map(|&q| q * back).collect(),
            params: out.params.clone(),
        };
        let d = draw::deviation(&inbetween::Bezier::new(unit.clone()).unwrap(), &line).distance;
        assert!(d <= 1e-6 * (1.0 + 1e-6) && d > 3e-7, "degree 5 at 2^{e}: {d:e}");
        let conic = |s: f64| {
            let w = std::f64::consts::FRAC_1_SQRT_2;
            let p = [DVec2::new(s, 0.0), DVec2::new(s, s), DVec2::new(0.0, s)].to_vec();
            inbetween::spline::Nurbs::new(2, p, vec![1.0, w, 1.0], vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0])
                .unwrap()
        };
        let out = draw::flatten(&conic(scale), 1e-6 * scale);
        let line = draw::Polyline {
            points: out.points.iter().map(|&q| q * back).collect(),
            params: out.params.clone(),
        };
        let d = draw::deviation(&conic(1.0), &line).distance;
        assert!(d <= 1e-6 * (1.0 + 1e-6) && d > 3e-7, "NURBS at 2^{e}: {d:e}");
        // The plane cubic's arc length too (its speed polynomial's squares would
        // overflow or underflow).
        use inbetween::measure::ArcLength;
        let cubic = CubicBez::new(unit[0], unit[1], unit[2], unit[3]);
        let big = CubicBez::new(unit[0] * scale, unit[1] * scale, unit[2] * scale, unit[3] * scale);
        let (l, lb) = (cubic.arclen(1e-12), big.arclen(1e-12 * scale) * back);
        assert!((l - lb).abs() <= 1e-11, "arc length at 2^{e}: {lb} against {l}");
        // The arc lengths of the generic polynomial path (a degree-5 Bezier, a 3-D cubic,
        // a B-spline through its Bezier pieces) and of the NURBS's numerical one.
        let quintic = inbetween::Bezier::new(unit.clone()).unwrap();
        let space: Vec<DVec3> = unit[..4].iter().map(|p| p.extend(p.x * p.y)).collect();
        let space = inbetween::Bezier::new(space).unwrap();
        let spline = inbetween::spline::BSpline::clamped(3, unit.clone()).unwrap();
        let pairs: [(f64, f64); 4] = [
            (
                quintic.arclen(1e-12),
                inbetween::Bezier::new(unit.iter().map(|&p| p * scale).collect())
                    .unwrap()
                    .arclen(1e-12 * scale),
            ),
            (
                space.arclen(1e-12),
                inbetween::Bezier::new(space.points().iter().map(|&p| p * scale).collect())
                    .unwrap()
                    .arclen(1e-12 * scale),
            ),
            (
                spline.arclen(1e-12),
                inbetween::spline::BSpline::clamped(3, unit.iter().map(|&p| p * scale).collect())
                    .unwrap()
                    .arclen(1e-12 * scale),
            ),
            (conic(1.0).arclen(1e-12), conic(scale).arclen(1e-12 * scale)),
        ];
        for (k, (l, big)) in pairs.into_iter().enumerate() {
            assert!(
                l > 0.1 && (big * back - l).abs() <= 1e-11,
                "length {k} at 2^{e}: {} against {l}",
                big * back
            );
        }
        // And the deviation function itself measures in range: the same figure unscaled.
        let direct = draw::deviation(&conic(scale), &out).distance * back;
        assert!((direct - d).abs() <= 1e-9 * d, "{direct:e} against {d:e}");
    }
}

/// `f32` curves: the vertices are computed in `f64` and rounded to `f32`, and the pieces
/// are proven within the tolerance less that rounding, so the `f32` polyline (measured
/// exactly, in `f64`) honours tolerances of a few units in `f32`'s last place.
#[test]
fn f32_vertices_honour_the_tolerance_after_rounding() {
    let mut next = common::uniform(0x0DDB_1A5E_5BAD_5EED);
    for _ in 0..40 {
        let cubic = next() < 0.5;
        let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
        let c64 = if cubic {
            CubicBez::new(p(), p(), p(), p())
        } else {
            QuadBez::new(p(), p(), p()).elevate()
        };
        let c32 = CubicBez::new(
            c64.p0.as_vec2(),
            c64.p1.as_vec2(),
            c64.p2.as_vec2(),
            c64.p3.as_vec2(),
        );
        // The curve the f32 control points define, in f64.
        let exact = CubicBez::new(
            c32.p0.as_dvec2(),
            c32.p1.as_dvec2(),
            c32.p2.as_dvec2(),
            c32.p3.as_dvec2(),
        );
        for tol in [1e-3f32, 1e-2] {
            let out = draw::flatten(&c32, tol);
            let wide = Polyline {
                points: out.points.iter().map(|p| p.as_dvec2()).collect(),
                params: out.params.iter().map(|&t| t as f64).collect(),
            };
            let d = draw::deviation(&exact, &wide).distance;
            assert!(d <= tol as f64 * (1.0 + 1e-6), "{d:e} over {tol:e}");
        }
    }
}

/// A path flattens to the same vertices as its curves one by one (the run only plans
/// each cubic one curve ahead), with segment `i`'s parameters shifted by `i`; on random
/// connected paths of cubics and elevated quadratics, in `f64` and `f32`.
#[test]
fn a_path_flattens_as_its_curves_do() {
    let mut next = common::uniform(0xFACE_B00C_1234_5678);
    for round in 0..40 {
        let mut at = DVec2::new(next() * 1000.0, next() * 1000.0);
        let path: Vec<CubicBez<DVec2>> = (0..12)
            .map(|k| {
                let mut p = || DVec2::new(next() * 1000.0, next() * 1000.0);
                let start = at;
                let c = if (round + k) % 3 == 0 {
                    QuadBez::new(start, p(), p()).elevate()
                } else if (round + k) % 3 == 1 {
                    let end = start + DVec2::new(next() * 50.0, next() * 50.0);
                    CubicBez::new(start, start.lerp(end, 1.0 / 3.0), start.lerp(end, 2.0 / 3.0), end)
                } else {
                    CubicBez::new(start, p(), p(), p())
                };
                at = c.p3;
                c
            })
            .collect();
        for tol in [0.1, 0.003] {
            let whole = draw::flatten_path(&path, tol);
            let mut points = vec![path[0].p0];
            let mut params = vec![0.0];
            for (i, c) in path.iter().enumerate() {
                let own = draw::flatten(c, tol);
                points.extend_from_slice(&own.points[1..]);
                params.extend(own.params[1..].iter().map(|u| u + i as f64));
            }
            assert_eq!(whole.points, points, "round {round} at {tol}");
            assert_eq!(whole.params, params, "round {round} at {tol}");
            let narrow: Vec<CubicBez<glam::Vec2>> = path
                .iter()
                .map(|c| CubicBez::new(c.p0.as_vec2(), c.p1.as_vec2(), c.p2.as_vec2(), c.p3.as_vec2()))
                .collect();
            let whole32 = draw::flatten_path(&narrow, tol as f32);
            let count32: usize = narrow
                .iter()
                .map(|c| draw::flatten(c, tol as f32).segments())
                .sum();
            assert_eq!(whole32.segments(), count32);
        }
    }
    assert!(draw::flatten_path::<CubicBez<DVec2>>(&[], 0.1).points.is_empty());
}

/// Splines whose segments convert exactly to cubics flatten as runs of cubics, to the
/// same vertices as their segments one by one (segment `i` mapped to its knots): uniform
/// B-splines of degree 2 and 3 (Bezier segments), a natural cubic spline (Hermite
/// segments) and a spline of mixed degrees (one by one).
#[test]
fn splines_flatten_as_runs_to_their_segments_vertices() {
    use inbetween::spline::{BSpline, CubicEnd, Spline, cubic_spline};
    fn one_by_one<C: draw::Flatten<Point = DVec2>>(spline: &Spline<C>, tol: f64) -> Polyline<DVec2> {
        let (segments, knots) = (spline.segments(), spline.knots());
        let mut out = Polyline {
            points: vec![segments[0].eval(0.0)],
            params: vec![knots[0]],
        };
        for (i, c) in segments.iter().enumerate() {
            c.flatten_into(tol, knots[i], knots[i + 1] - knots[i], &mut out);
        }
        out
    }
    let mut next = common::uniform(0x0B5E_55ED_5EED_F00D);
    let points: Vec<DVec2> = (0..40).map(|_| DVec2::new(next(), next()) * 500.0).collect();
    for tol in [0.1, 0.003] {
        for degree in [2, 3, 4] {
            let beziers = BSpline::uniform(degree, points.clone()).unwrap().to_bezier();
            let whole = draw::flatten(&beziers, tol);
            let own = one_by_one(&beziers, tol);
            assert_eq!(whole.points, own.points, "degree {degree} at {tol}");
            assert_eq!(whole.params, own.params, "degree {degree} at {tol}");
            assert!(draw::deviation(&beziers, &whole).distance <= tol * (1.0 + 1e-9));
        }
        let times: Vec<f64> = (0..points.len()).map(|i| i as f64 * 0.5).collect();
        let natural = cubic_spline(&times, &points, CubicEnd::Natural).unwrap();
        let whole = draw::flatten(natural.spline(), tol);
        let own = one_by_one(natural.spline(), tol);
        assert_eq!(whole.points, own.points, "natural spline at {tol}");
        assert_eq!(whole.params, own.params, "natural spline at {tol}");
        // Mixed degrees (not one B-spline's) take the segments one by one.
        let mixed = Spline::new(vec![
            Bezier::new(vec![points[0], points[1], points[2], points[3]]).unwrap(),
            Bezier::new(points[3..9].to_vec()).unwrap(),
        ])
        .unwrap();
        assert_eq!(draw::flatten(&mixed, tol).points, one_by_one(&mixed, tol).points);
    }
}

/// `flatten_sampled` honours tolerances relative to the curve at every scale: circles
/// from 10⁻²⁰ to 10⁶ across at a tolerance of 10⁻³ of their radius (an absolute floor of
/// `ε` once left the smallest at eight segments, 10⁷ times the tolerance off), and a
/// tolerance far below the coordinates' resolution is raised to it instead of halving
/// every piece to the depth limit.
#[test]
fn sampled_flattening_is_relative_to_the_curve() {
    for e in [-20, -12, -6, 0, 6] {
        let r = 10f64.powi(e);
        let circle = Circle::new(DVec2::new(0.5 * r, -2.0 * r), r).unwrap();
        let tol = 1e-3 * r;
        let p = draw::flatten_sampled(&circle, tol);
        let d = draw::deviation(&circle, &p).distance;
        assert!(d <= tol, "radius {r}: deviation {d} over {tol}");
        // Close to the fewest: a circle needs π/√(2τ/r) segments at τ.
        let fewest = std::f64::consts::PI / (2.0 * tol / r).sqrt();
        let n = p.points.len() - 1;
        assert!(
            n as f64 >= fewest && (n as f64) < 2.5 * fewest,
            "radius {r}: {n} segments, fewest {fewest}"
        );
    }
    // A line 10⁶ from the origin at a tolerance of 10⁻³⁰: the deviation measured on it
    // is rounding (about ε·10⁶), which the floor (64 ε times its largest coordinate)
    // covers, so its 8 starting pieces stand instead of each being halved to the depth
    // limit (65,536 segments).
    let line = Line::new(DVec2::new(1e6, 1e6), DVec2::new(1e6 + 3.0, 1e6 - 7.0));
    let p = draw::flatten_sampled(&line, 1e-30);
    assert_eq!(p.points.len() - 1, 8);
    assert!(draw::deviation(&line, &p).distance <= 64.0 * f64::EPSILON * 1e6);
}

/// Bezier curves of degree four and more (and the polynomials that convert to them)
/// flatten within the tolerance on every curve and close to the fewest segments: on
/// random curves of degree 4 to 10 in the plane and in space, at three tolerances, the
/// total stays within 1.12× the asymptotic optimum (subdivision until each control
/// polygon was flat took 1.54× to 1.68×), with the ends exact and the parameters in
/// order.
#[test]
fn high_degree_beziers_flatten_within_the_tolerance_close_to_the_fewest() {
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    fn check<P: Vector<Scalar = f64>>(b: &Bezier<P>, tol: f64) -> (usize, f64) {
        let p = draw::flatten(b, tol);
        let dev = draw::deviation(b, &p).distance;
        assert!(
            dev <= tol * (1.0 + 1e-9),
            "degree {}: {dev} over {tol}",
            b.degree()
        );
        assert_eq!(p.points[0], b.points()[0]);
        assert_eq!(p.points.last(), b.points().last());
        assert!(
            p.params.windows(2).all(|w| w[0] < w[1]),
            "parameters out of order"
        );
        (p.segments(), draw::optimal_segments(b, tol))
    }
    for degree in [4, 5, 7, 10] {
        for tol in [0.1, 0.01, 0.001] {
            let (mut segments, mut optimum) = (0, 0.0);
            for _ in 0..8 {
                let plane: Vec<DVec2> = (0..=degree).map(|_| DVec2::new(next(), next()) * 500.0).collect();
                let (s, o) = check(&Bezier::new(plane).unwrap(), tol);
                let space: Vec<DVec3> = (0..=degree)
                    .map(|_| DVec3::new(next(), next(), next()) * 500.0)
                    .collect();
                let (s3, o3) = check(&Bezier::new(space).unwrap(), tol);
                segments += s + s3;
                optimum += o + o3;
            }
            let ratio = segments as f64 / optimum;
            assert!(
                ratio <= 1.12,
                "degree {degree} at {tol}: {ratio} times the optimum"
            );
        }
    }
    // A power-basis quintic flattens the same way.
    let poly = Polynomial::new(vec![
        DVec2::ZERO,
        DVec2::new(300.0, -100.0),
        DVec2::new(-900.0, 700.0),
        DVec2::new(1200.0, -900.0),
        DVec2::new(-600.0, 400.0),
        DVec2::new(100.0, 50.0),
    ])
    .unwrap();
    let p = draw::flatten(&poly, 0.01);
    assert!(draw::deviation(&poly, &p).distance <= 0.01 * (1.0 + 1e-9));
}

/// Hard high-degree curves: every control point the same (a point), a straight curve
/// that doubles back on itself (zero density, the chord too short), a cusp from
/// coincident control points, a loop, a curve 10⁶ from the origin and one 10⁻⁹ across;
/// and tolerances of zero and NaN, raised to the floor (`1024 ε` of the largest
/// coordinate) with a bounded count.
#[test]
fn high_degree_beziers_flatten_hard_curves() {
    let at = DVec2::new;
    let within = |b: &Bezier<DVec2>, tol: f64| {
        let p = draw::flatten(b, tol);
        let dev = draw::deviation(b, &p).distance;
        assert!(dev <= tol * (1.0 + 1e-9), "{:?}: {dev} over {tol}", b.points());
        assert!(p.params.windows(2).all(|w| w[0] < w[1]));
        p
    };
    let point = Bezier::new(vec![at(3.0, 4.0); 6]).unwrap();
    assert_eq!(within(&point, 0.1).segments(), 1);
    // Along the x axis from 0 out to about 6, back past 0 and out to 8.
    let back = Bezier::new([0.0, 20.0, -10.0, -10.0, 25.0, 8.0].map(|x| at(x, 0.0)).to_vec()).unwrap();
    let p = within(&back, 0.01);
    assert!(p.segments() > 1);
    let cusp = Bezier::new(vec![
        at(0.0, 0.0),
        at(100.0, 100.0),
        at(100.0, 100.0),
        at(100.0, 100.0),
        at(0.0, 100.0),
    ])
    .unwrap();
    for tol in [0.1, 0.001] {
        within(&cusp, tol);
    }
    let looped = Bezier::new(vec![
        at(0.0, 0.0),
        at(300.0, 200.0),
        at(-200.0, 300.0),
        at(-100.0, -200.0),
        at(200.0, 0.0),
    ])
    .unwrap();
    within(&looped, 0.05);
    let far = Bezier::new(looped.points().iter().map(|&p| p + at(1e6, -1e6)).collect()).unwrap();
    within(&far, 0.05);
    let tiny = Bezier::new(looped.points().iter().map(|&p| p * 1e-11).collect()).unwrap();
    within(&tiny, 1e-14);
    // (A gentle curve, so that the count at the floor stays small enough to measure.)
    let gentle = Bezier::new((0..6).map(|i| at(i as f64, 0.001 * (i % 2) as f64)).collect()).unwrap();
    for tol in [0.0, f64::NAN] {
        let p = draw::flatten(&gentle, tol);
        let floor = 1024.0 * f64::EPSILON * 5.0;
        assert!(draw::deviation(&gentle, &p).distance <= floor, "{tol}");
        assert!(
            p.segments() > 1 && p.segments() < 100_000,
            "{} segments at {tol}",
            p.segments()
        );
    }
}

/// A circle flattens at equal steps of its angle, the fewest with vertices on it: `n =
/// ⌈π / acos(1 - τ/r)⌉` (one fewer would leave a chord more than `τ` from its arc), at
/// radii from 10⁻⁹ to 10⁶ and centres up to 10⁶ away; within `τ` of a point it takes
/// one segment, within `τ` of a diameter two.
#[test]
fn circles_flatten_at_the_fewest_equal_steps() {
    for (r, off) in [(1.0, 0.0), (1e-9, 0.0), (1e6, 0.0), (3.0, 1e6), (250.0, -40.0)] {
        for rel in [0.3, 1e-2, 1e-4, 1e-7] {
            let tol = r * rel;
            let circle = Circle::new(DVec2::new(off, -off), r).unwrap();
            let p = draw::flatten(&circle, tol);
            let n = p.segments();
            let dev = draw::deviation(&circle, &p).distance;
            assert!(dev <= tol, "r {r} at {rel}: {dev:e} over {tol:e}");
            // The tolerance less the documented margin for rounding, 8 ε of the size.
            let room = tol - 8.0 * f64::EPSILON * (off.abs() + r);
            let fewest = (std::f64::consts::PI / (1.0 - room / r).acos()).ceil() as usize;
            assert!(
                n == fewest || n == fewest + 1,
                "r {r} at {rel}: {n} against {fewest}"
            );
            let chord = |m: usize| r * (1.0 - (std::f64::consts::PI / m as f64).cos());
            assert!(
                chord(n - 1) > room * (1.0 - 1e-6),
                "r {r} at {rel}: {n} is not the fewest"
            );
            assert_eq!(p.points.last(), Some(&circle.eval(std::f64::consts::TAU)));
            assert!(p.params.windows(2).all(|w| w[0] < w[1]));
        }
    }
    let c = Circle::new(DVec2::new(5.0, 5.0), 1.0).unwrap();
    assert_eq!(draw::flatten(&c, 2.5).segments(), 1);
    assert_eq!(draw::flatten(&c, 1.5).segments(), 2);
    assert_eq!(
        draw::flatten(&Circle::new(DVec2::ZERO, 0.0).unwrap(), 0.1).segments(),
        1
    );
}

/// A sine flattens through its turns: its path within rounding (the deviation below
/// 10⁻⁹ of its amplitude at any tolerance), one segment per sweep, in 1-D and 2-D, for
/// rising and falling frequencies; one with more turns than are drawn one by one keeps
/// chords that span its whole path.
#[test]
fn sines_flatten_through_their_turns() {
    let sweeps = |s: &Sine<f64>| -> usize {
        // Sign changes of the derivative on a fine grid, plus the first sweep.
        let d: Vec<f64> = (0..=20_000)
            .map(|i| s.derivative(i as f64 / 20_000.0, 1))
            .collect();
        1 + d.windows(2).filter(|w| w[0].signum() != w[1].signum()).count()
    };
    for (f, phase) in [
        (1.0, 0.0),
        (3.5, 0.3),
        (-2.25, 1.0),
        (0.1, 0.2),
        (40.0, -2.0),
        (0.0, 0.5),
    ] {
        let s = Sine::new(2.0, 3.0, f, phase).unwrap();
        for tol in [0.5, 1e-6] {
            let p = draw::flatten(&s, tol);
            assert_eq!(p.segments(), sweeps(&s), "f {f}, φ {phase}");
            assert!(draw::deviation(&s, &p).distance <= 3e-9, "f {f}, φ {phase}");
            assert!(p.params.windows(2).all(|w| w[0] < w[1]));
        }
        let plane = Sine::new(DVec2::new(1.0, 2.0), DVec2::new(-4.0, 3.0), f, phase).unwrap();
        let p = draw::flatten(&plane, 0.01);
        assert_eq!(p.segments(), sweeps(&s));
        assert!(draw::deviation(&plane, &p).distance <= 5e-9);
    }
    // 10⁷ cycles (an even and an odd count of turns, rising and falling): five chords at
    // most, still on its path.
    for (f, phase) in [(1e7, 0.1), (1e7 + 0.5, 0.1), (-1e7, 0.3), (-1e7 - 0.5, 2.0)] {
        let fast = Sine::new(DVec2::ZERO, DVec2::new(1.0, 1.0), f, phase).unwrap();
        let p = draw::flatten(&fast, 0.01);
        assert!(p.segments() <= 5, "{} segments", p.segments());
        let ends = [p.points[1], p.points[2]];
        assert!(
            (ends[0] + ends[1]).length() < 1e-6,
            "the first two turns are not opposite: {ends:?}"
        );
        assert!(p.params.windows(2).all(|w| w[0] < w[1]));
        let dev = draw::deviation(&fast, &p).distance;
        assert!(dev <= 0.01, "f {f}: {dev}");
    }
}

/// NURBS flatten within the tolerance close to the fewest segments, proven piece by
/// piece: the rational circle (non-uniform speed) and random rational curves of degree
/// 2 to 5 with weights from 0.2 to 5, in the plane and in space.
#[test]
fn nurbs_flatten_within_the_tolerance_close_to_the_fewest() {
    use inbetween::spline::Nurbs;
    for tol in [0.1, 1e-3, 1e-5] {
        let circle = Nurbs::circle(DVec2::new(3.0, -1.0), 100.0).unwrap();
        let p = draw::flatten(&circle, tol);
        let dev = draw::deviation(&circle, &p).distance;
        assert!(dev <= tol * (1.0 + 1e-9), "circle at {tol}: {dev:e}");
        let fewest = (std::f64::consts::PI / (1.0 - tol / 100.0).acos()).ceil();
        let ratio = p.segments() as f64 / fewest;
        assert!(ratio <= 1.15, "circle at {tol}: {ratio} times the fewest");
    }
    let mut next = common::uniform(0x7A5E_0F0F_1234_9876);
    let (mut segments, mut optimum, mut sampled) = (0, 0.0, 0);
    for round in 0..12 {
        let degree = 2 + round % 4;
        let count = degree + 1 + round % 3;
        let weights: Vec<f64> = (0..count).map(|_| 5f64.powf(next())).collect();
        let plane: Vec<DVec2> = (0..count).map(|_| DVec2::new(next(), next()) * 500.0).collect();
        let space: Vec<DVec3> = plane.iter().map(|p| p.extend(next() * 500.0)).collect();
        let mut knots = vec![0.0; degree + 1];
        knots.extend((1..count - degree).map(|i| i as f64));
        knots.extend(vec![(count - degree) as f64; degree + 1]);
        for tol in [0.1, 0.003] {
            let n2 = Nurbs::new(degree, plane.clone(), weights.clone(), knots.clone()).unwrap();
            let p = draw::flatten(&n2, tol);
            let dev = draw::deviation(&n2, &p).distance;
            assert!(dev <= tol * (1.0 + 1e-9), "degree {degree} at {tol}: {dev:e}");
            assert!(p.params.windows(2).all(|w| w[0] < w[1]));
            assert_eq!(p.points.last(), Some(&n2.eval(n2.domain().1)));
            segments += p.segments();
            optimum += draw::optimal_segments(&n2, tol);
            sampled += draw::flatten_sampled(&n2, tol).segments();
            let n3 = Nurbs::new(degree, space.clone(), weights.clone(), knots.clone()).unwrap();
            let p3 = draw::flatten(&n3, tol);
            let dev3 = draw::deviation(&n3, &p3).distance;
            assert!(
                dev3 <= tol * (1.0 + 1e-9),
                "space, degree {degree} at {tol}: {dev3:e}"
            );
        }
    }
    let ratio = segments as f64 / optimum;
    assert!(ratio <= 1.15, "{ratio} times the optimum");
    // The measured bisection of `flatten_sampled`, no proof, takes about a third more.
    assert!(segments < sampled, "{segments} against {sampled} by sampling");
}

/// Hard NURBS: conics with middle weights from 10⁻⁶ (nearly the chord) to 10⁶ (nearly
/// the control polygon's corner), coincident control points (a point, and a cubic that
/// is a straight segment with uneven weights), and a conic 10⁶ from the origin at a
/// tolerance of 10⁻⁶: always within the tolerance, never NaN.
#[test]
fn nurbs_flatten_hard_curves() {
    use inbetween::spline::Nurbs;
    let k2 = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    let conic = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(50.0, 100.0),
        DVec2::new(100.0, 0.0),
    ];
    for w in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
        let n = Nurbs::new(2, conic.clone(), vec![1.0, w, 1.0], k2.clone()).unwrap();
        for tol in [0.1, 1e-4] {
            let p = draw::flatten(&n, tol);
            let d = draw::deviation(&n, &p).distance;
            assert!(d <= tol * (1.0 + 1e-9), "w {w} at {tol}: {d:e}");
            assert!(p.points.iter().all(|q| q.is_finite()));
        }
    }
    let point = Nurbs::new(2, vec![DVec2::ONE; 3], vec![1.0, 2.0, 1.0], k2.clone()).unwrap();
    assert_eq!(draw::flatten(&point, 0.1).points, vec![DVec2::ONE; 2]);
    let (a, b) = (DVec2::ZERO, DVec2::new(10.0, 0.0));
    let k3 = vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    let straight = Nurbs::new(3, vec![a, a, b, b], vec![1.0, 3.0, 0.5, 1.0], k3).unwrap();
    let p = draw::flatten(&straight, 0.1);
    assert_eq!(p.points, vec![a, b]);
    let far: Vec<DVec2> = conic.iter().map(|p| *p + DVec2::splat(1e6)).collect();
    let far = Nurbs::new(2, far, vec![1.0, 5.0, 1.0], k2).unwrap();
    let p = draw::flatten(&far, 1e-6);
    assert!(draw::deviation(&far, &p).distance <= 1e-6);
}

/// A NURBS's weights are defined up to a common factor, and any factor flattens as 1
/// does: weights of 10¹⁶⁰ and more used to overflow the proof's products of `w·P`
/// (one segment, 29 units off at a tolerance of 0.1); now each flattening keeps its
/// tolerance and takes the segments of the unscaled curve.
#[test]
fn nurbs_of_any_weight_scale_flatten_within_the_tolerance() {
    use inbetween::spline::Nurbs;
    let p = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(100.0, 0.0),
        DVec2::new(100.0, 100.0),
        DVec2::new(-40.0, 160.0),
    ];
    let knots = vec![0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0];
    let weights = [1.0, 0.7, 4.0, 1.0];
    let segments = |scale: f64| {
        let w = weights.iter().map(|w| w * scale).collect();
        let n = Nurbs::new(2, p.clone(), w, knots.clone()).unwrap();
        let out = draw::flatten(&n, 0.1);
        let d = draw::deviation(&n, &out).distance;
        assert!(d <= 0.1, "scale {scale:e}: deviation {d}");
        out.points.len() - 1
    };
    let base = segments(1.0);
    assert!(base > 10);
    for scale in [1e160, 1e200, 1e300, 1e-160, 1e-300, 2f64.powi(-1000)] {
        assert_eq!(segments(scale), base, "scale {scale:e}");
    }
    // One weight far above the rest (the editor's property test found 10³⁰⁰): the others
    // are then stored near 10⁻³⁰⁰, where the flat test's squares of weights underflowed
    // on both of its sides and passed a span 80 units off as one segment.
    for heavy in [1e100, 1e200, 1e300] {
        let w = vec![heavy, 1.0, 1.0, 1.0];
        let n = Nurbs::new(2, p.clone(), w, knots.clone()).unwrap();
        let out = draw::flatten(&n, 0.1);
        let d = draw::deviation(&n, &out).distance;
        assert!(
            d <= 0.1 && out.points.len() > 10,
            "heavy {heavy:e}: deviation {d}"
        );
    }
    // An end weight far below the rest: the curve leaves its end within about that
    // fraction of `t`, a spike of density one cell end sampled (10⁷ segments for 1e-20,
    // where 1 takes a few dozen).
    for light in [1e-5, 1e-20, 1e-21, 1e-300] {
        for end in [0, 3] {
            let mut w = vec![1.0; 4];
            w[end] = light;
            let n = Nurbs::new(2, p.clone(), w, knots.clone()).unwrap();
            let out = draw::flatten(&n, 0.1);
            let d = draw::deviation(&n, &out).distance;
            let count = out.points.len() - 1;
            assert!(
                d <= 0.1 && count <= 2 * base,
                "light {light:e} at {end}: {count} segments, deviation {d}"
            );
        }
    }
}
