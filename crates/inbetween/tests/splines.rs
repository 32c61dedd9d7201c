//! Splines: joins and continuity, constrained editing, Catmull-Rom, B-splines, NURBS.

mod common;

use common::polygon;
use glam::{DVec2, DVec3};
use inbetween::Error;
use inbetween::measure::{ArcLength, Nearest};
use inbetween::prelude::*;
use inbetween::spline::*;
use proptest::prelude::*;

fn path() -> BezierSpline<DVec2> {
    BezierSpline::from_points(&[
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(2.0, 2.0),
        DVec2::new(3.0, 1.0),
        DVec2::new(4.0, 0.0),
        DVec2::new(5.0, 1.0),
        DVec2::new(6.0, 0.0),
    ])
    .unwrap()
}

#[test]
fn spline_evaluates_across_joins_with_chain_rule() {
    let a = CubicBez::new(0.0f64, 1.0, 2.0, 3.0);
    let b = CubicBez::new(3.0f64, 5.0, 7.0, 9.0);
    let s = Spline::with_knots(vec![a, b], vec![0.0, 1.0, 3.0]).unwrap();
    assert_eq!(s.eval(0.5), a.eval(0.5));
    assert_eq!(s.eval(2.0), b.eval(0.5));
    // Second segment lasts 2: dQ/dt = (dS/du) / 2.
    assert!((s.derivative(2.0, 1) - b.derivative(0.5, 1) / 2.0).abs() < 1e-15);
    assert!((s.derivative(2.0, 2) - b.derivative(0.5, 2) / 4.0).abs() < 1e-15);
    // Extrapolation continues the end segments.
    assert_eq!(s.eval(-1.0), a.eval(-1.0));
    assert_eq!(s.eval(5.0), b.eval(2.0));
    // The cursor agrees with random access, forwards and backwards.
    let mut c = s.cursor();
    for i in (0..=60).chain((0..=60).rev()) {
        let t = -0.5 + i as f64 * 0.0625;
        assert_eq!(c.eval(t), s.eval(t), "t={t}");
    }
}

#[test]
fn uniform_and_searched_location_agree() {
    let segs = vec![CubicBez::new(0.0f64, 1.0, 2.0, 3.0); 7];
    let uniform = Spline::new(segs.clone()).unwrap();
    let searched = Spline::with_knots(
        segs,
        (0..=7)
            .map(|i| i as f64 + if i == 3 { 1e-9 } else { 0.0 })
            .collect(),
    )
    .unwrap();
    for i in 0..=700 {
        let t = i as f64 / 100.0;
        let (a, b) = (uniform.locate(t), searched.locate(t));
        if (t - 3.0).abs() > 1e-6 {
            assert_eq!(a.0, b.0, "t={t}");
        }
    }
    assert_eq!(uniform.locate(7.0), (6, 1.0));
    assert!(matches!(
        Spline::with_knots(vec![CubicBez::new(0.0f64, 1.0, 2.0, 3.0)], vec![0.0, 0.0]),
        Err(Error::UnsortedKnots { index: 1, .. })
    ));
    assert!(matches!(
        Spline::with_knots(vec![CubicBez::new(0.0f64, 1.0, 2.0, 3.0)], vec![0.0]),
        Err(Error::WrongCount { .. })
    ));
    assert!(matches!(
        Spline::<CubicBez<f64>>::new(vec![]),
        Err(Error::TooFewPoints { .. })
    ));
}

#[test]
fn insert_then_remove_a_joint_is_exact() {
    let s = path();
    let mut t = s.clone();
    let j = t.insert_joint(0.3).unwrap();
    assert_eq!(j, 1);
    assert_eq!(t.len(), 3);
    for i in 0..=40 {
        let u = i as f64 / 20.0;
        assert!((t.eval(u) - s.eval(u)).length() < 1e-14);
    }
    assert_eq!(t.continuity(1, 1e-12).unwrap().label(), "C2");
    t.remove_joint(1).unwrap();
    for (a, b) in t.points().iter().zip(s.points()) {
        assert!((*a - b).length() < 1e-13);
    }
    assert_eq!(t.insert_joint(1.0), None, "an existing knot");
    assert!(matches!(t.remove_joint(0), Err(Error::OutOfRange { .. })));
}

#[test]
fn continuity_labels_and_ratio() {
    let s = path();
    // (2,2) → (3,1) → (4,0): collinear handles of equal length: C1 (and not C2).
    let c = s.continuity(1, 1e-12).unwrap();
    assert_eq!(c.label(), "C1");
    assert!((c.ratio.unwrap() - 1.0).abs() < 1e-12);
    // Longer outgoing handle: G1 with k = |S3 - S2| / |R1 - R0| = 1/2.
    let mut g = s.clone();
    g.move_handle(1, Side::Out, DVec2::new(5.0, -1.0), HandleMode::Free)
        .unwrap();
    let c = g.continuity(1, 1e-12).unwrap();
    assert_eq!(c.label(), "G1");
    assert!((c.ratio.unwrap() - 0.5).abs() < 1e-12);
    // A corner.
    g.move_handle(1, Side::Out, DVec2::new(5.0, 3.0), HandleMode::Free)
        .unwrap();
    assert_eq!(g.continuity(1, 1e-12).unwrap().label(), "C0");
    g.make_g1(1).unwrap();
    let c = g.continuity(1, 1e-12).unwrap();
    assert_eq!(c.label(), "G1");
    assert!((c.ratio.unwrap() - 0.5).abs() < 1e-12, "lengths kept: {c:?}");
    g.make_c1(1).unwrap();
    assert!(g.continuity(1, 1e-12).unwrap().c1);
    // A gap.
    let broken = Spline::new(vec![
        CubicBez::new(0.0f64, 1.0, 2.0, 3.0),
        CubicBez::new(4.0, 5.0, 6.0, 7.0),
    ])
    .unwrap();
    assert_eq!(broken.continuity(1, 1e-12).unwrap().label(), "none");
    // G2 without C2: a circle-like join traversed at different speeds.
    let report = path().continuity_report(1e-12);
    assert_eq!(report.len(), 1);
}

#[test]
fn moving_a_joint_carries_its_handles() {
    let mut s = path();
    let before = s.continuity(1, 1e-12).unwrap();
    s.move_joint(1, DVec2::new(3.5, 3.0)).unwrap();
    assert_eq!(s.joint(1), Some(DVec2::new(3.5, 3.0)));
    assert_eq!(s.segments()[0].p2, DVec2::new(2.5, 4.0));
    assert_eq!(s.segments()[1].p1, DVec2::new(4.5, 2.0));
    assert_eq!(s.continuity(1, 1e-12).unwrap().label(), before.label());
    assert!(s.move_joint(9, DVec2::ZERO).is_err());
    assert!(s.move_joint(1, DVec2::NAN).is_err());
    assert!(s.move_handle(0, Side::In, DVec2::ZERO, HandleMode::Free).is_err());
}

#[derive(Debug, Clone)]
enum Edit {
    Joint(usize, [f64; 2]),
    Handle(usize, bool, [f64; 2]),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let point = prop::array::uniform2(-10.0f64..10.0);
    let edit = prop_oneof![
        (1usize..4, point.clone()).prop_map(|(j, p)| Edit::Joint(j, p)),
        (1usize..4, any::<bool>(), point).prop_map(|(j, s, p)| Edit::Handle(j, s, p)),
    ];
    prop::collection::vec(edit, 1..30)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn edits_keep_the_joint_continuity(list in edits(), knots in prop::collection::vec(0.2f64..3.0, 4), mirrored in any::<bool>()) {
        // Four segments with random durations, made C1 first.
        let pts: Vec<DVec2> = (0..13).map(|i| DVec2::new(i as f64, ((i * 7) % 5) as f64)).collect();
        let base = BezierSpline::from_points(&pts).unwrap();
        let mut t = vec![0.0];
        for h in &knots { t.push(t[t.len() - 1] + h); }
        let mut s = Spline::with_knots(base.segments().to_vec(), t).unwrap();
        for j in 1..4 { s.make_c1(j).unwrap(); }
        let mode = if mirrored { HandleMode::Mirrored } else { HandleMode::Aligned };
        for e in list {
            match e {
                Edit::Joint(j, p) => s.move_joint(j, DVec2::from_array(p)).unwrap(),
                Edit::Handle(j, out, p) => {
                    let side = if out { Side::Out } else { Side::In };
                    s.move_handle(j, side, DVec2::from_array(p), mode).unwrap()
                }
            }
            for j in 1..4 {
                let c = s.continuity(j, 1e-12).unwrap();
                if mirrored {
                    prop_assert!(c.c1, "joint {j} lost C1: {c:?}");
                } else {
                    prop_assert!(c.g1, "joint {j} lost G1: {c:?}");
                }
            }
        }
    }
}

fn self_intersects(points: &[DVec2]) -> bool {
    let cross = |a: DVec2, b: DVec2| a.perp_dot(b);
    for i in 0..points.len() - 1 {
        for j in i + 2..points.len() - 1 {
            let (p, r) = (points[i], points[i + 1] - points[i]);
            let (q, s) = (points[j], points[j + 1] - points[j]);
            let d = cross(r, s);
            if d.abs() < 1e-300 {
                continue;
            }
            let t = cross(q - p, s) / d;
            let u = cross(q - p, r) / d;
            if (0.0..1.0).contains(&t) && (0.0..1.0).contains(&u) {
                return true;
            }
        }
    }
    false
}

#[test]
fn catmull_rom_interpolates_and_matches_barry_goldman() {
    let pts = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 3.0),
        DVec2::new(2.5, 2.8),
        DVec2::new(4.0, -1.0),
        DVec2::new(6.0, 0.5),
    ];
    for param in [
        Parameterization::Uniform,
        Parameterization::Centripetal,
        Parameterization::Chordal,
    ] {
        let s = catmull_rom(&pts, param, EndCondition::Clamped).unwrap();
        assert_eq!(s.len(), 4);
        for (i, p) in pts.iter().enumerate() {
            assert!((s.eval(s.knots()[i]) - *p).length() < 1e-12, "{param:?} key {i}");
        }
        for j in 1..4 {
            assert!(s.continuity(j, 1e-10).unwrap().c1, "{param:?} joint {j}");
        }
        // The Bezier conversion equals Barry and Goldman's pyramid on the inner segment.
        let alpha = param.alpha();
        let mut k = [0.0; 4];
        for i in 1..4 {
            k[i] = k[i - 1]
                + if alpha == 0.0 {
                    1.0
                } else {
                    pts[i].distance(pts[i - 1]).powf(alpha)
                };
        }
        for step in 0..=10 {
            let t = k[1] + (k[2] - k[1]) * step as f64 / 10.0;
            let bg = barry_goldman([pts[0], pts[1], pts[2], pts[3]], k, t);
            assert!((s.eval(t) - bg).length() < 1e-12, "{param:?} t={t}");
        }
    }
}

#[test]
fn uniform_catmull_rom_is_cardinal_zero_and_kochanek_bartels_zero() {
    let pts = [
        DVec3::ZERO,
        DVec3::new(1.0, 2.0, 0.5),
        DVec3::new(3.0, 1.0, -1.0),
        DVec3::new(4.0, 4.0, 2.0),
    ];
    let a = catmull_rom(&pts, Parameterization::Uniform, EndCondition::Clamped).unwrap();
    let b = cardinal(&pts, 0.0, EndCondition::Clamped).unwrap();
    let c = kochanek_bartels(&pts, &[Tcb::default()], EndCondition::Clamped).unwrap();
    for i in 0..=30 {
        let t = i as f64 / 10.0;
        assert!((a.eval(t) - b.eval(t)).length() < 1e-14);
        assert!((a.eval(t) - c.eval(t)).length() < 1e-14);
    }
    // Tension 1 flattens the tangents to zero at every key.
    let tight = cardinal(&pts, 1.0, EndCondition::Clamped).unwrap();
    assert!(tight.derivative(1.0, 1).length() < 1e-14);
    // Non-zero continuity breaks C1 at the keys.
    let corner = kochanek_bartels(
        &pts,
        &[Tcb {
            tension: 0.0,
            continuity: -0.8,
            bias: 0.0,
        }],
        EndCondition::Clamped,
    )
    .unwrap();
    assert!(!corner.continuity(1, 1e-9).unwrap().c1);
    assert!(matches!(
        kochanek_bartels(&pts, &[Tcb::default(); 2], EndCondition::Clamped),
        Err(Error::WrongCount { .. })
    ));
}

#[test]
fn closed_catmull_rom_loops_smoothly() {
    let pts = [
        DVec2::new(1.0, 0.0),
        DVec2::new(0.0, 1.0),
        DVec2::new(-1.0, 0.0),
        DVec2::new(0.0, -1.0),
    ];
    let s = catmull_rom(&pts, Parameterization::Centripetal, EndCondition::Closed).unwrap();
    assert_eq!(s.len(), 4);
    let (t0, t1) = s.domain();
    assert!((s.eval(t0) - s.eval(t1)).length() < 1e-14);
    let (d0, d1) = (s.derivative(t0, 1), s.derivative(t1 - 1e-300, 1));
    assert!((d0 - d1).length() < 1e-12, "{d0} vs {d1}");
}

#[test]
fn centripetal_avoids_the_uniform_self_intersection() {
    // Two close middle points: uniform Catmull-Rom loops between them.
    let pts = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(1.1, 1.0),
        DVec2::new(2.1, 0.0),
    ];
    let uniform = catmull_rom(&pts, Parameterization::Uniform, EndCondition::Clamped).unwrap();
    let centripetal = catmull_rom(&pts, Parameterization::Centripetal, EndCondition::Clamped).unwrap();
    let middle = |s: &BezierSpline<DVec2>| {
        let (a, b) = (s.knots()[1], s.knots()[2]);
        (0..=400)
            .map(|i| s.eval(a + (b - a) * i as f64 / 400.0))
            .collect::<Vec<_>>()
    };
    assert!(
        self_intersects(&middle(&uniform)),
        "uniform should self-intersect here"
    );
    assert!(!self_intersects(&middle(&centripetal)), "centripetal must not");
    assert!(matches!(
        catmull_rom(
            &[DVec2::ZERO, DVec2::ZERO, DVec2::ONE],
            Parameterization::Centripetal,
            EndCondition::Clamped
        ),
        Err(Error::CoincidentPoints { index: 0, .. })
    ));
    assert!(matches!(
        catmull_rom(&[DVec2::ZERO], Parameterization::Uniform, EndCondition::Clamped),
        Err(Error::TooFewPoints { needed: 2, got: 1 })
    ));
}

fn random_knots(degree: usize, count: usize, gaps: &[f64], repeat: &[bool]) -> Vec<f64> {
    // Clamped ends, random interior spacing with occasional double knots.
    let mut knots = vec![0.0; degree + 1];
    let interior = count - 2 * (degree + 1);
    let mut t = 0.0;
    for i in 0..interior {
        if !(repeat[i]
            && i > 0
            && knots[knots.len() - 1] == t
            && knots.iter().filter(|&&k| k == t).count() < degree)
        {
            t += gaps[i];
        }
        knots.push(t);
    }
    t += gaps[interior];
    knots.extend(std::iter::repeat_n(t, degree + 1));
    knots
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn bspline_properties(degree in 1usize..=5, extra in 0usize..6, gaps in prop::collection::vec(0.1f64..2.0, 12),
                          repeat in prop::collection::vec(any::<bool>(), 12), pts in polygon::<DVec2>(12, 12, 10.0), s in 0.0f64..=1.0) {
        let n = degree + 1 + extra;
        let mut control = pts[..n].to_vec();
        if repeat[11] {
            // Coincident control points (a zero-length end tangent).
            control[1] = control[0];
        }
        let knots = random_knots(degree, n + degree + 1, &gaps, &repeat);
        let b = BSpline::new(degree, control.clone(), knots.clone()).unwrap();
        let (a, e) = b.domain();
        let t = a + (e - a) * s;
        // Partition of unity and non-negativity.
        let sum: f64 = (0..n).map(|i| b.basis(i, t)).sum();
        prop_assert!((sum - 1.0).abs() < 1e-12);
        prop_assert!((0..n).all(|i| b.basis(i, t) >= -1e-15));
        // de Boor equals the basis sum.
        let by_basis = (0..n).fold(DVec2::ZERO, |acc, i| acc + control[i] * b.basis(i, t));
        prop_assert!((b.eval(t) - by_basis).length() < 1e-11);
        // Convex hull of the span's p + 1 control points.
        let k = b.span(t);
        let hull = ConvexHull2::new(&control[k - degree..=k]);
        prop_assert!(hull.contains(b.eval(t), 1e-10));
        // Knot insertion leaves the curve unchanged.
        let mut c = b.clone();
        if c.insert_knot(a + (e - a) * 0.37).is_ok() {
            prop_assert!((c.eval(t) - b.eval(t)).length() < 1e-11);
        }
        // The Bezier segments reproduce the curve.
        let bez = b.to_bezier();
        prop_assert!((bez.eval(t) - b.eval(t)).length() < 1e-10, "{} vs {}", bez.eval(t), b.eval(t));
        // Derivative agrees with a central difference inside a span.
        let h = 1e-6;
        if t - h > b.knots()[k] && t + h < b.knots()[k + 1] {
            let fd = (b.eval(t + h) - b.eval(t - h)) / (2.0 * h);
            prop_assert!((b.derivative(t, 1) - fd).length() < 1e-5 * (1.0 + fd.length()));
        }
        // Every derivative, on the span alone, equals the whole derivative spline's value
        // (a spline of all the differenced control points).
        let mut whole = Some(b.clone());
        for order in 0..=degree + 1 {
            let expected = whole.as_ref().map_or(DVec2::ZERO, |d| d.eval(t));
            let ours = b.derivative(t, order);
            prop_assert!((ours - expected).length() <= 1e-9 * (1.0 + expected.length()),
                "order {order}: {ours} vs {expected}");
            whole = whole.and_then(|d| d.derivative_spline());
        }
        // Each span's Bezier segment is the curve there; a sub-range's length, from the
        // segments of the spans it meets, matches the speed of the derivative spline
        // integrated span by span.
        for span in degree..n {
            let (k0, k1) = (b.knots()[span], b.knots()[span + 1]);
            match b.bezier_segment(span) {
                Some(segment) => {
                    let u = 0.3;
                    let at = k0 + (k1 - k0) * u;
                    prop_assert!((segment.eval(u) - b.eval(at)).length() < 1e-10);
                }
                None => prop_assert!(k0 == k1),
            }
        }
        let velocity = b.derivative_spline().unwrap();
        let t0 = a + (e - a) * 0.13;
        let (lo, hi) = (t0.min(t), t0.max(t));
        let mut expected = 0.0;
        for span in degree..n {
            let (k0, k1) = (b.knots()[span].max(lo), b.knots()[span + 1].min(hi));
            if k1 > k0 {
                expected += inbetween::measure::integrate(&|x| velocity.eval(x).length(), k0, k1, 1e-12);
            }
        }
        let measured = b.arclen_range(lo, hi, 1e-9);
        prop_assert!((measured - expected).abs() <= 2e-9, "{measured} vs {expected}");
        // The nearest point, exact span by span (repeated knots and control points
        // included), is never farther than dense samples of the B-spline and of the NURBS
        // on the same points, and lies on the curve at its parameter.
        let query = control[extra] * 0.5 + DVec2::new(3.0, -7.0) * s;
        let weights: Vec<f64> = gaps.iter().cycle().take(n).map(|g| 0.2 + 2.0 * g).collect();
        let rational = Nurbs::new(degree, control.clone(), weights, knots.clone()).unwrap();
        for (name, near, dense) in [
            ("B-spline", b.nearest(query), (0..=4000).map(|i| b.eval(a + (e - a) * i as f64 / 4000.0).distance(query)).fold(f64::INFINITY, f64::min)),
            ("NURBS", rational.nearest(query), (0..=4000).map(|i| rational.eval(a + (e - a) * i as f64 / 4000.0).distance(query)).fold(f64::INFINITY, f64::min)),
        ] {
            prop_assert!(near.distance <= dense + 1e-9, "{name}: {} vs {dense}", near.distance);
            prop_assert!(near.t >= a && near.t <= e);
            let at = if name == "NURBS" { rational.eval(near.t) } else { b.eval(near.t) };
            prop_assert!((at - near.point).length() < 1e-9 && (near.point.distance(query) - near.distance).abs() < 1e-9);
        }
        // Local control: moving P_j changes nothing outside [t_j, t_{j+p+1}).
        let j = extra.min(n - 1);
        let mut moved = b.clone();
        moved.set_control(j, control[j] + DVec2::new(5.0, -3.0)).unwrap();
        let (lo, hi) = (knots[j], knots[j + degree + 1]);
        if t < lo || t >= hi {
            prop_assert!((moved.eval(t) - b.eval(t)).length() < 1e-12);
        }
    }
}

#[test]
fn clamped_bspline_interpolates_its_ends_and_periodic_closes() {
    let ctrl = vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 3.0),
        DVec2::new(5.0, 1.0),
        DVec2::new(6.0, 0.0),
    ];
    let b = BSpline::clamped(3, ctrl.clone()).unwrap();
    assert_eq!(b.domain(), (0.0, 2.0));
    assert!((b.eval(0.0) - ctrl[0]).length() < 1e-15);
    assert!((b.eval(2.0) - ctrl[4]).length() < 1e-15);
    // End tangent p (P1 - P0) / (t_{p+1} - t_1).
    assert!((b.derivative(0.0, 1) - (ctrl[1] - ctrl[0]) * 3.0).length() < 1e-12);
    let p = BSpline::periodic(3, ctrl.clone()).unwrap();
    let (a, e) = p.domain();
    for k in 0..3 {
        assert!(
            (p.derivative(a, k) - p.derivative(e - 1e-12, k)).length() < 1e-8,
            "order {k}"
        );
    }
    assert!(matches!(
        BSpline::new(3, ctrl.clone(), vec![0.0; 5]),
        Err(Error::WrongCount {
            expected: 9,
            got: 5,
            ..
        })
    ));
    assert!(matches!(
        BSpline::new(2, ctrl.clone(), vec![0.0, 0.0, 0.0, 1.0, 0.5, 2.0, 2.0, 2.0]),
        Err(Error::DecreasingKnots { index: 4, .. })
    ));
    assert!(matches!(
        BSpline::new(1, ctrl.clone(), vec![0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0]),
        Err(Error::KnotMultiplicity { .. })
    ));
    assert!(matches!(
        BSpline::new(3, ctrl[..2].to_vec(), vec![0.0; 6]),
        Err(Error::TooFewPoints { needed: 4, got: 2 })
    ));
}

#[test]
fn nurbs_circle_and_arcs_are_exact() {
    let c = DVec2::new(-2.0, 3.5);
    for r in [1e-6, 1.0, 7.5, 1e6] {
        let circle = Nurbs::circle(c, r).unwrap();
        for i in 0..=1000 {
            let p = circle.eval(i as f64 / 1000.0);
            assert!(
                (p.distance(c) - r).abs() <= 1e-12 * r.max(c.length()),
                "r={r} i={i}"
            );
        }
        // The speed never vanishes, the tangent is perpendicular to the radius.
        for i in 0..=16 {
            let t = i as f64 / 16.0;
            let d = circle.derivative(t, 1);
            assert!(d.length() > 0.0);
            // p - c loses digits when r is small against |c|.
            let tol = 1e-12 * (c.length() / r).max(1.0);
            assert!(d.normalize().dot((circle.eval(t) - c).normalize()).abs() < tol);
        }
    }
    let arc = Nurbs::arc(DVec2::ZERO, 2.0, 0.3, 2.0).unwrap();
    assert!((arc.eval(0.0) - DVec2::new(0.3f64.cos(), 0.3f64.sin()) * 2.0).length() < 1e-14);
    assert!((arc.eval(1.0) - DVec2::new(2.3f64.cos(), 2.3f64.sin()) * 2.0).length() < 1e-14);
    for i in 0..=100 {
        assert!((arc.eval(i as f64 / 100.0).length() - 2.0).abs() < 1e-13);
    }
    assert!(matches!(
        Nurbs::arc(DVec2::ZERO, 0.0, 0.0, 1.0),
        Err(Error::NotPositive { .. })
    ));
    assert!(matches!(
        Nurbs::arc(DVec2::ZERO, 1.0, 0.0, 0.0),
        Err(Error::InvalidRange { .. })
    ));
}

#[test]
fn conics_and_weights() {
    let (p0, p1, p2) = (DVec2::new(-1.0, 0.0), DVec2::new(0.0, 2.0), DVec2::new(1.0, 0.0));
    // w = 1 is the ordinary quadratic Bezier (a parabola).
    let parabola = Nurbs::conic(p0, p1, p2, 1.0).unwrap();
    let q = QuadBez::new(p0, p1, p2);
    for i in 0..=10 {
        let t = i as f64 / 10.0;
        assert!((parabola.eval(t) - q.eval(t)).length() < 1e-15);
    }
    // Raising the middle weight pulls the curve towards P1.
    let mut heavy = parabola.clone();
    heavy.set_weight(1, 4.0).unwrap();
    assert!(heavy.eval(0.5).distance(p1) < parabola.eval(0.5).distance(p1));
    assert!(matches!(
        heavy.set_weight(1, 0.0),
        Err(Error::NonPositiveWeight { index: 1, .. })
    ));
    assert!(matches!(
        Nurbs::conic(p0, p1, p2, -1.0),
        Err(Error::NonPositiveWeight { index: 1, .. })
    ));
    assert!(matches!(
        Nurbs::new(
            2,
            vec![p0, p1, p2],
            vec![1.0, 1.0],
            vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0]
        ),
        Err(Error::WrongCount { .. })
    ));
    // Rational derivatives agree with finite differences, up to order 3.
    let e = Nurbs::conic(p0, p1, p2, 0.4).unwrap();
    for order in 1..=3 {
        let h = 1e-3;
        let f = |t: f64| e.derivative(t, order - 1);
        let fd = (f(0.4 - 2.0 * h) - f(0.4 - h) * 8.0 + f(0.4 + h) * 8.0 - f(0.4 + 2.0 * h)) / (12.0 * h);
        assert!(
            (e.derivative(0.4, order) - fd).length() < 1e-6 * (1.0 + fd.length()),
            "order {order}"
        );
    }
    // An ellipse (w < 1): the quarter ellipse x²/a² + y²/b² = 1 from (a,0) to (0,b).
    let (a, b) = (3.0, 2.0);
    let quarter = Nurbs::conic(
        DVec2::new(a, 0.0),
        DVec2::new(a, b),
        DVec2::new(0.0, b),
        std::f64::consts::FRAC_1_SQRT_2,
    )
    .unwrap();
    for i in 0..=20 {
        let p = quarter.eval(i as f64 / 20.0);
        assert!(((p.x / a).powi(2) + (p.y / b).powi(2) - 1.0).abs() < 1e-14);
    }
}

#[test]
fn spline_bounding_boxes_are_tight() {
    let b = BSpline::clamped(
        3,
        vec![
            DVec2::ZERO,
            DVec2::new(1.0, 3.0),
            DVec2::new(3.0, -2.0),
            DVec2::new(5.0, 2.0),
            DVec2::new(6.0, 0.0),
        ],
    )
    .unwrap();
    assert_tight("b-spline", &b);
    let path = catmull_rom(
        &[DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, -1.0)],
        Parameterization::Centripetal,
        EndCondition::Clamped,
    )
    .unwrap();
    let pb = path.bounding_box();
    assert!(pb.max.y > 2.0 - 1e-12 && pb.min.y < -1.0 + 1e-12);
}

/// The box holds every sample and touches the samples' extremes (to the sampling step).
fn assert_tight<C: Curve<Point = DVec2> + BoundingBox>(name: &str, c: &C) {
    let bb = c.bounding_box();
    let (lo, hi) = c.domain();
    let samples: Vec<DVec2> = (0..=20000)
        .map(|i| c.eval(lo + (hi - lo) * i as f64 / 20000.0))
        .collect();
    let seen = Aabb::from_points(&samples).unwrap();
    assert!(bb.contains_box(&seen, 1e-9), "{name}: {bb:?} misses {seen:?}");
    let slack = (bb.max - bb.min).max_element() * 1e-6;
    assert!(
        (bb.min - seen.min).abs().max_element() < slack && (bb.max - seen.max).abs().max_element() < slack,
        "{name}: {bb:?} is loose around {seen:?}"
    );
}

#[test]
fn nurbs_circle_and_sine_bounding_boxes_are_tight() {
    use inbetween::{Circle, Sine};
    // Rational curves: a heavy-weighted conic, arcs, a general NURBS.
    assert_tight(
        "conic",
        &Nurbs::conic(DVec2::ZERO, DVec2::new(2.0, 5.0), DVec2::new(4.0, 0.0), 3.0).unwrap(),
    );
    assert_tight("arc", &Nurbs::arc(DVec2::new(1.0, -2.0), 3.0, 0.3, 4.0).unwrap());
    assert_tight("nurbs circle", &Nurbs::circle(DVec2::new(5.0, 5.0), 2.0).unwrap());
    let general = Nurbs::new(
        3,
        vec![
            DVec2::ZERO,
            DVec2::new(1.0, 4.0),
            DVec2::new(3.0, -3.0),
            DVec2::new(5.0, 3.0),
            DVec2::new(7.0, -1.0),
            DVec2::new(8.0, 2.0),
        ],
        vec![1.0, 0.5, 4.0, 1.0, 0.2, 1.0],
        vec![0.0, 0.0, 0.0, 0.0, 0.3, 0.7, 1.0, 1.0, 1.0, 1.0],
    )
    .unwrap();
    assert_tight("general nurbs", &general);
    assert_tight("circle", &Circle::new(DVec2::new(-1.0, 2.0), 0.5).unwrap());
    // Sines: part of a cycle, several cycles, a phase, a negative amplitude component.
    for (f, phase) in [(0.3, 0.0), (0.8, 1.0), (2.5, -0.4), (0.1, 2.0)] {
        let s = Sine::new(DVec2::new(1.0, -1.0), DVec2::new(2.0, -0.5), f, phase).unwrap();
        assert_tight(&format!("sine f={f} φ={phase}"), &s);
    }
}

/// Weights of any scale: kept exactly as given, the curve the same as at scale 1 (to
/// rounding), `set_weight` moving the scale without touching the other points, and
/// clear errors where the ratio of two weights or `w·P` leave the `f64` range.
#[test]
fn nurbs_weights_of_any_scale() {
    let p = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(100.0, 0.0),
        DVec2::new(100.0, 100.0),
    ];
    let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    let base = Nurbs::new(2, p.clone(), vec![1.0, 0.5, 1.0], knots.clone()).unwrap();
    for scale in [1e300, 1e-300, 1e160, 2f64.powi(-1020), 5e-324 / 0.5] {
        let weights = vec![scale, 0.5 * scale, scale];
        let n = Nurbs::new(2, p.clone(), weights.clone(), knots.clone()).unwrap();
        assert_eq!(n.weights(), weights, "scale {scale:e}");
        // (w·P / w rounds, as at any weight that is not a power of two.)
        for (a, b) in n.control().iter().zip(&p) {
            assert!(a.distance(*b) <= 1e-13, "scale {scale:e}: {a} against {b}");
        }
        for i in 0..=16 {
            let t = i as f64 / 16.0;
            assert!(n.eval(t).distance(base.eval(t)) < 1e-12, "scale {scale:e} at {t}");
            let d = n.derivative(t, 1) - base.derivative(t, 1);
            assert!(d.length() < 1e-10, "scale {scale:e} at {t}");
        }
    }
    // A weight set far above the others rescales the rest exactly; setting it back
    // gives the curve it started as.
    let mut n = base.clone();
    n.set_weight(1, 1e250).unwrap();
    assert_eq!(n.weights(), vec![1.0, 1e250, 1.0]);
    assert_eq!(n.control(), p);
    assert!(n.eval(0.5).distance(DVec2::new(100.0, 0.0)) < 1e-200);
    n.set_weight(1, 0.5).unwrap();
    assert_eq!(n, base);
    // A ratio beyond the range, and w·P past the largest f64: errors, the curve unchanged.
    assert!(matches!(
        Nurbs::new(2, p.clone(), vec![1e300, 1.0, 1e-300], knots.clone()),
        Err(Error::WeightRatio { index: 2, .. })
    ));
    assert!(matches!(
        n.set_weight(0, 1e-310),
        Err(Error::WeightRatio { index: 0, .. })
    ));
    assert!(matches!(
        n.set_weight(1, 1e-310),
        Err(Error::WeightRatio { index: 1, .. })
    ));
    assert_eq!(n, base);
    let far = vec![DVec2::new(1.5e308, 0.0), DVec2::ZERO, DVec2::ONE];
    assert!(matches!(
        Nurbs::new(2, far.clone(), vec![1.5, 1.0, 1.0], knots.clone()),
        Err(Error::NonFiniteAt { index: 0, .. })
    ));
    assert!(Nurbs::new(2, far, vec![1.0, 1.0, 1.0], knots).is_ok());
}
