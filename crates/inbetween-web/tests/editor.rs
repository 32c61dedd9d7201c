//! The editor's edits and queries, checked against computations of their own (de
//! Casteljau written out here, dense sampling for distances and lengths).

use glam::DVec2;
use inbetween::spline::HandleMode;
use inbetween_web::editor::{CurveKind, Editor, KeyMode};
use inbetween_web::ffi;

/// A cubic Bezier by de Casteljau, independent of the library.
fn bezier(p: &[DVec2], u: f64) -> DVec2 {
    let l = |a: DVec2, b: DVec2| a + (b - a) * u;
    let (a, b, c) = (l(p[0], p[1]), l(p[1], p[2]), l(p[2], p[3]));
    let (d, e) = (l(a, b), l(b, c));
    l(d, e)
}

/// Dense samples of the spline through its control points `P0, H, H, P1, …`.
fn samples(points: &[DVec2], per_segment: usize) -> Vec<DVec2> {
    let mut out = vec![points[0]];
    for seg in points.windows(4).step_by(3) {
        out.extend((1..=per_segment).map(|i| bezier(seg, i as f64 / per_segment as f64)));
    }
    out
}

fn distance_to_polyline(p: DVec2, poly: &[DVec2]) -> f64 {
    poly.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let ab = b - a;
            let u = if ab.length_squared() > 0.0 {
                ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            p.distance(a + ab * u)
        })
        .fold(f64::INFINITY, f64::min)
}

fn polyline_length(p: &[DVec2]) -> f64 {
    p.windows(2).map(|w| w[0].distance(w[1])).sum()
}

#[test]
fn aligned_handles_keep_the_joint_g1_and_the_other_handle_length() {
    let mut e = Editor::new();
    assert_eq!(e.mode(), HandleMode::Aligned);
    let before = e.points();
    let other = before[4].distance(before[3]);
    e.drag(2, DVec2::new(250.0, 40.0)).unwrap();
    let p = e.points();
    assert_eq!(p[2], DVec2::new(250.0, 40.0));
    let (a, b) = (p[3] - p[2], p[4] - p[3]);
    assert!(
        a.perp_dot(b).abs() < 1e-9 * a.length() * b.length(),
        "not collinear"
    );
    assert!(a.dot(b) > 0.0, "the handles point the same way through the joint");
    assert!((b.length() - other).abs() < 1e-9);
    assert_eq!(e.continuity(), ["G1"]);
}

#[test]
fn mirrored_handles_keep_the_joint_c1_and_free_ones_break_it() {
    let mut e = Editor::new();
    e.set_mode(HandleMode::Mirrored);
    assert_eq!(e.continuity(), ["C1"]);
    e.drag(4, DVec2::new(520.0, 300.0)).unwrap();
    let p = e.points();
    assert!(
        (p[3] - p[2] - (p[4] - p[3])).length() < 1e-9,
        "the handles mirror each other"
    );
    assert_eq!(e.continuity(), ["C1"]);
    e.set_mode(HandleMode::Free);
    e.drag(4, DVec2::new(600.0, 200.0)).unwrap();
    assert_eq!(e.points()[2], p[2], "a free handle moves alone");
    assert_eq!(e.continuity(), ["C0"]);
}

#[test]
fn a_joint_carries_its_handles() {
    let mut e = Editor::new();
    let before = e.points();
    let delta = DVec2::new(-30.0, 17.5);
    e.drag(3, before[3] + delta).unwrap();
    let after = e.points();
    for i in 0..before.len() {
        let moved = (2..=4).contains(&i);
        let expect = if moved { before[i] + delta } else { before[i] };
        assert!((after[i] - expect).length() < 1e-12, "point {i}");
    }
}

#[test]
fn bad_drags_are_refused_and_change_nothing() {
    let mut e = Editor::new();
    let before = e.points();
    assert!(e.drag(7, DVec2::ZERO).unwrap_err().contains("no control point 7"));
    assert!(e.drag(1, DVec2::new(f64::NAN, 0.0)).is_err());
    assert!(e.drag(3, DVec2::new(0.0, f64::INFINITY)).is_err());
    assert_eq!(e.points(), before);
}

#[test]
fn the_polyline_is_within_the_tolerance_of_the_curve() {
    let mut e = Editor::new();
    e.drag(5, DVec2::new(200.0, 480.0)).unwrap();
    for tol in [5.0, 0.5, 0.05] {
        let flat = e.flatten(tol).unwrap();
        assert!(flat.deviation <= tol, "measured {} over {tol}", flat.deviation);
        let worst = samples(&e.points(), 4000)
            .iter()
            .map(|&p| distance_to_polyline(p, &flat.points))
            .fold(0.0, f64::max);
        assert!(worst <= tol, "sampled {worst} over {tol}");
        // Not trivially many segments: at least half the tolerance is used somewhere.
        assert!(worst > 0.5 * tol, "sampled {worst} at {tol}");
    }
    assert!(e.flatten(0.0).is_err());
    assert!(e.flatten(f64::NAN).is_err());
}

#[test]
fn equal_length_dots_are_evenly_spaced_and_equal_parameter_ones_are_not() {
    let mut e = Editor::new();
    let dense = samples(&e.points(), 20_000);
    let length = polyline_length(&dense);
    assert!(
        (e.length() - length).abs() < 1e-3,
        "{} against {length}",
        e.length()
    );
    let n = 40;
    let spacing = |dots: &[DVec2]| {
        let d: Vec<f64> = dots.windows(2).map(|w| w[0].distance(w[1])).collect();
        let (lo, hi) = d
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| (lo.min(x), hi.max(x)));
        hi / lo
    };
    let even = e.dots(n, true);
    assert_eq!(even.len(), n + 1);
    // Chords of equal arcs differ only by the curvature's sagitta.
    assert!(spacing(&even) < 1.01, "{}", spacing(&even));
    let by_u = e.dots(n, false);
    assert!(spacing(&by_u) > 1.3, "{}", spacing(&by_u));
    assert_eq!(even[0], by_u[0]);
    assert!(even[n].distance(by_u[n]) < 1e-9);
}

#[test]
fn splitting_at_a_click_keeps_the_shape_and_merging_undoes_it() {
    let mut e = Editor::new();
    let before = e.points();
    let spline = e.spline().clone();
    let joint = e.insert_joint_near(DVec2::new(200.0, 100.0)).unwrap();
    assert_eq!(joint, 3, "the new joint is point 3");
    assert_eq!(e.points().len(), before.len() + 3);
    let after = samples(&e.points(), 200);
    for p in samples(&before, 200) {
        assert!(distance_to_polyline(p, &after) < 0.05, "{p}");
    }
    let knots = e.spline().knots().to_vec();
    for i in 0..=100 {
        let t = knots[knots.len() - 1] * i as f64 / 100.0;
        use inbetween::Curve;
        assert!(e.spline().eval(t).distance(spline.eval(t)) < 1e-9);
    }
    e.remove_point(joint).unwrap();
    for (a, b) in e.points().iter().zip(&before) {
        assert!(a.distance(*b) < 1e-9, "{a} against {b}");
    }
    assert!(e.remove_point(0).is_err(), "an end joint");
    assert!(e.remove_point(1).is_err(), "a handle");
    assert!(e.insert_joint_near(DVec2::new(f64::NAN, 0.0)).is_err());
}

#[test]
fn keys_move_within_their_neighbours_only() {
    let mut e = Editor::new();
    let keys = e.keys().to_vec();
    e.move_key(1, 1.5, 0.2).unwrap();
    assert_eq!(e.keys()[1], (1.5, 0.2));
    let moved = e.keys().to_vec();
    let err = e.move_key(1, 3.0, 0.2).unwrap_err();
    assert!(!err.is_empty());
    assert!(e.move_key(2, 2.0, f64::NAN).is_err());
    assert!(e.move_key(9, 2.0, 0.0).is_err());
    assert_eq!(e.keys(), moved);
    assert_ne!(e.keys(), keys);
}

#[test]
fn linear_keys_sample_as_straight_lines_and_inserting_keeps_the_curve() {
    let mut e = Editor::new();
    e.set_key_mode(KeyMode::Linear);
    assert_eq!(e.key_mode(), KeyMode::Linear);
    let keys = e.keys().to_vec();
    for (t, v) in e.sample_track(400) {
        let i = keys.partition_point(|k| k.0 <= t).clamp(1, keys.len() - 1);
        let ((t0, v0), (t1, v1)) = (keys[i - 1], keys[i]);
        let expect = v0 + (v1 - v0) * (t - t0) / (t1 - t0);
        assert!((v - expect).abs() < 1e-12, "at {t}: {v} against {expect}");
    }
    let before = e.sample_track(400);
    assert_eq!(e.insert_key(2.0).unwrap(), 2);
    for ((_, a), (_, b)) in before.iter().zip(e.sample_track(400)) {
        assert!((a - b).abs() < 1e-12);
    }
    assert!(e.insert_key(2.0).is_err(), "already a key");
    assert!(e.insert_key(9.0).is_err(), "outside the span");
    e.remove_key(2).unwrap();
    e.remove_key(2).unwrap();
    e.remove_key(1).unwrap();
    assert_eq!(e.remove_key(0).unwrap_err(), "a track needs at least two keys");
}

#[test]
fn the_marker_travels_the_fraction_of_the_length_the_track_gives() {
    let mut e = Editor::new();
    let p = e.points();
    assert!(e.marker(0.0).distance(p[0]) < 1e-9);
    assert!(e.marker(4.0).distance(p[6]) < 1e-6);
    let dense = samples(&p, 20_000);
    let total = polyline_length(&dense);
    for (time, progress) in e.sample_track(8) {
        let m = e.marker(time);
        // The arc length from the start to the dense sample nearest the marker.
        let nearest = (0..dense.len())
            .min_by(|&a, &b| dense[a].distance(m).total_cmp(&dense[b].distance(m)))
            .unwrap();
        let s = polyline_length(&dense[..=nearest]);
        assert!((s / total - progress.clamp(0.0, 1.0)).abs() < 1e-3, "at {time}");
    }
}

#[test]
fn the_c_abi_reports_every_refusal_with_a_message() {
    let message = || {
        let bytes = unsafe { std::slice::from_raw_parts(ffi::ib_error_ptr(), ffi::ib_error_len() as usize) };
        String::from_utf8(bytes.to_vec()).unwrap()
    };
    let out =
        || unsafe { std::slice::from_raw_parts(ffi::ib_out_ptr(), ffi::ib_out_len() as usize) }.to_vec();
    ffi::ib_reset();
    assert_eq!(ffi::ib_points(), 7);
    assert_eq!(out().len(), 14);
    assert_eq!(ffi::ib_drag(99, 0.0, 0.0), 1);
    assert!(message().contains("no control point 99"));
    assert_eq!(ffi::ib_set_mode(7), 1);
    assert!(message().contains("no handle mode 7"));
    assert_eq!(ffi::ib_flatten(-1.0), 1);
    assert!(message().contains("positive"));
    assert_eq!(ffi::ib_flatten(0.5), 0);
    let flat = out();
    assert!(flat[0] <= 0.5 && flat.len() % 2 == 1 && flat.len() > 10);
    assert_eq!(ffi::ib_move_key(1, f64::NAN, 0.0), 1);
    assert_eq!(ffi::ib_set_key_mode(5), 1);
    assert_eq!(ffi::ib_continuity(), 1);
    assert_eq!(out(), [3.0], "the starting joint's handles mirror each other: C1");
    assert_eq!(ffi::ib_dots(10, 1), 11);
    assert_eq!(ffi::ib_marker(0.0), 1);
    assert_eq!(out(), [90.0, 380.0]);
    assert_eq!(ffi::ib_insert_joint_near(400.0, 250.0), 1, "the joint itself");
    assert_eq!(ffi::ib_remove_point(0), 1);
    assert_eq!(ffi::ib_set_kind(3), 1);
    assert_eq!(ffi::ib_set_weight(0, 2.0), 1, "a Bezier spline has no weights");
    assert!(message().contains("weights"));
    assert_eq!(ffi::ib_set_kind(2), 0);
    assert_eq!(ffi::ib_kind(), 2);
    assert_eq!(ffi::ib_set_weight(0, -1.0), 1);
    assert_eq!(ffi::ib_set_weight(0, 2.0), 0);
    assert_eq!(ffi::ib_weights(), 7);
    assert_eq!(out()[0], 2.0);
    assert_eq!(ffi::ib_load(2, 1, 0, 0), 1, "the input is empty");
    ffi::ib_set_kind(0);
    assert_eq!(ffi::ib_keys(), 4);
    assert_eq!(ffi::ib_sample_track(4), 5);
}

#[test]
fn undo_goes_back_through_the_checkpoints_and_stops_at_the_first() {
    let points = || {
        ffi::ib_points();
        unsafe { std::slice::from_raw_parts(ffi::ib_out_ptr(), ffi::ib_out_len() as usize) }.to_vec()
    };
    ffi::ib_reset();
    let start = points();
    ffi::ib_checkpoint();
    assert_eq!(ffi::ib_drag(3, 420.0, 260.0), 0);
    let moved = points();
    ffi::ib_checkpoint();
    assert_eq!(ffi::ib_insert_joint_near(200.0, 100.0), 0);
    assert_eq!(points().len(), start.len() + 6);
    assert_eq!(ffi::ib_undo(), 0);
    assert_eq!(points(), moved);
    assert_eq!(ffi::ib_undo(), 0);
    assert_eq!(points(), start);
    assert_eq!(ffi::ib_undo(), 1, "nothing left to undo");
    assert_eq!(points(), start);
    for _ in 0..ffi::HISTORY_LIMIT + 5 {
        ffi::ib_checkpoint();
    }
    let undone = (0..).take_while(|_| ffi::ib_undo() == 0).count();
    assert_eq!(undone, ffi::HISTORY_LIMIT);
}

#[test]
fn the_json_export_reads_back_through_the_command_line_reader() {
    use inbetween::Curve;
    use inbetween_io::spec::{LoadedCurve, load};
    let mut e = Editor::new();
    e.drag(2, DVec2::new(301.25, 61.0625)).unwrap();
    e.insert_joint_near(DVec2::new(600.0, 420.0)).unwrap();
    let LoadedCurve::D2(loaded) = load(&e.to_json(), "editor.json").unwrap() else {
        panic!("a plane curve")
    };
    assert_eq!(
        loaded.control_polygon.as_deref(),
        Some(&e.points()[..]),
        "every number exact"
    );
    let (t0, t1) = e.spline().domain();
    assert_eq!(loaded.curve.domain(), (t0, t1));
    for i in 0..=50 {
        let t = t0 + (t1 - t0) * i as f64 / 50.0;
        assert!(
            loaded.curve.eval(t).distance(e.spline().eval(t)) < 1e-12,
            "at {t}"
        );
    }
}

#[test]
fn the_svg_path_is_the_control_points_exactly() {
    let e = Editor::new();
    let contours = inbetween_io::outline::svg_path(&e.to_svg_path(), "editor.svg").unwrap();
    assert_eq!(contours.len(), 1);
    let pieces: Vec<Vec<DVec2>> = contours[0].pieces.iter().map(|b| b.points().to_vec()).collect();
    let expect: Vec<Vec<DVec2>> = e.points().windows(4).step_by(3).map(|w| w.to_vec()).collect();
    assert_eq!(pieces, expect);
}

#[test]
fn loading_validates_counts_knots_and_numbers() {
    let mut e = Editor::new();
    let before = e.points();
    let p = |x: f64| DVec2::new(x, x * 0.5);
    let b = CurveKind::Bezier;
    assert!(
        e.load(b, &[p(0.0), p(1.0), p(2.0)], None, None)
            .unwrap_err()
            .contains("4")
    );
    assert!(
        e.load(b, &[p(0.0), p(1.0), p(2.0), p(3.0), p(4.0)], None, None)
            .is_err(),
        "not 3n + 1"
    );
    assert!(
        e.load(b, &[p(0.0), p(f64::NAN), p(2.0), p(3.0)], None, None)
            .is_err()
    );
    let seven: Vec<DVec2> = (0..7).map(|i| p(i as f64)).collect();
    assert!(
        e.load(b, &seven, None, Some(&[0.0, 2.0, 1.0])).is_err(),
        "knots not increasing"
    );
    assert!(
        e.load(b, &seven, None, Some(&[0.0, 1.0])).is_err(),
        "one knot short"
    );
    assert!(e.load(b, &seven, Some(&[1.0; 7]), None).is_err(), "weights");
    let n = CurveKind::Nurbs;
    assert!(
        e.load(n, &seven[..3], None, None).is_err(),
        "a cubic B-spline needs 4 points"
    );
    assert!(
        e.load(n, &seven, Some(&[1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0]), None)
            .is_err(),
        "a zero weight"
    );
    assert!(
        e.load(n, &seven, Some(&[1.0; 6]), None).is_err(),
        "one weight short"
    );
    let c = CurveKind::CatmullRom;
    assert!(
        e.load(c, &[p(0.0), p(1.0), p(1.0), p(2.0)], None, None).is_err(),
        "coincident points"
    );
    assert_eq!(e.kind(), CurveKind::Bezier);
    assert_eq!(e.points(), before, "nothing loaded");
    e.load(b, &seven, None, Some(&[0.0, 0.5, 2.0])).unwrap();
    assert_eq!(e.points(), seven);
    assert_eq!(e.spline().knots(), [0.0, 0.5, 2.0]);
}

#[test]
fn choosing_a_mode_leaves_joints_that_have_its_continuity_alone() {
    let mut e = Editor::new();
    // G1 with unequal handle lengths at uneven knots: aligned keeps it to the bit,
    // mirrored makes it C1.
    let p = [
        (100.0, 400.0),
        (150.0, 100.0),
        (300.0, 100.0),
        (400.0, 250.0),
        (500.0, 400.0),
        (650.0, 400.0),
        (700.0, 150.0),
    ]
    .map(|(x, y)| DVec2::new(x, y));
    e.load(CurveKind::Bezier, &p, None, Some(&[0.0, 1.0, 3.0]))
        .unwrap();
    assert_eq!(e.continuity(), ["G1"]);
    e.set_mode(HandleMode::Aligned);
    assert_eq!(e.points(), p);
    e.set_mode(HandleMode::Mirrored);
    assert_eq!(e.continuity(), ["C1"]);
    assert_ne!(e.points(), p);
}

/// The second derivative by central differences (step `h`), to check continuity without
/// the library's derivatives.
fn second_difference(points: &[DVec2], t: f64, h: f64, f: impl Fn(&[DVec2], f64) -> DVec2) -> DVec2 {
    (f(points, t + h) - f(points, t) * 2.0 + f(points, t - h)) / (h * h)
}

/// A clamped cubic B-spline by de Boor's algorithm, written out here.
fn de_boor(control: &[DVec2], t: f64) -> DVec2 {
    let n = control.len();
    let spans = (n - 3) as f64;
    let mut knots = vec![0.0; 4];
    knots.extend((1..n - 3).map(|i| i as f64));
    knots.extend([spans; 4]);
    let t = t.clamp(0.0, spans);
    let k = (3..n).rev().find(|&k| knots[k] <= t).unwrap_or(3);
    let mut d: Vec<DVec2> = (0..4).map(|j| control[j + k - 3]).collect();
    for r in 1..4 {
        for j in (r..4).rev() {
            let i = j + k - 3;
            let alpha = (t - knots[i]) / (knots[i + 4 - r] - knots[i]);
            d[j] = d[j - 1] * (1.0 - alpha) + d[j] * alpha;
        }
    }
    d[3]
}

#[test]
fn catmull_rom_passes_through_its_points_and_follows_a_dragged_one() {
    let mut e = Editor::new();
    e.set_kind(CurveKind::CatmullRom);
    assert_eq!(e.continuity(), ["C1", "C1", "C1"]);
    e.drag(2, DVec2::new(420.0, 300.0)).unwrap();
    let flat = e.flatten(0.05).unwrap();
    for p in e.points() {
        assert!(
            distance_to_polyline(p, &flat.points) <= 0.05,
            "{p} is passed through"
        );
    }
    let before = e.points();
    assert!(
        e.drag(3, before[2]).is_err(),
        "onto its neighbour: the centripetal knots would repeat"
    );
    assert_eq!(e.points(), before);
    let added = e.insert_joint_near(DVec2::new(300.0, 150.0)).unwrap();
    assert_eq!(e.points().len(), 6);
    assert!(
        distance_to_polyline(e.points()[added], &flat.points) <= 0.05,
        "the new point was on the curve"
    );
    e.remove_point(added).unwrap();
    assert_eq!(e.points(), before);
}

#[test]
fn the_cubic_b_spline_is_c2_and_a_knot_insertion_keeps_its_shape() {
    let mut e = Editor::new();
    e.set_kind(CurveKind::Nurbs);
    let control = e.points();
    assert_eq!(e.continuity(), ["C2", "C2", "C2"]);
    // C2 by de Boor's algorithm here: second differences agree across each inner knot.
    // Within a span the curve is cubic, so the second difference is exact and linear
    // in t: extrapolated to the knot from each side, the two must meet.
    let mut jumps: Vec<f64> = Vec::new();
    for knot in [1.0, 2.0, 3.0] {
        let h = 1e-3;
        let at = |t: f64| second_difference(&control, t, h, de_boor);
        let left = at(knot - 2.0 * h) * 2.0 - at(knot - 4.0 * h);
        let right = at(knot + 2.0 * h) * 2.0 - at(knot + 4.0 * h);
        assert!(
            (left - right).length() < 1e-5 * left.length(),
            "at {knot}: {left} against {right}"
        );
        let jerk_left = (at(knot - 2.0 * h) - at(knot - 4.0 * h)) / (2.0 * h);
        let jerk_right = (at(knot + 4.0 * h) - at(knot + 2.0 * h)) / (2.0 * h);
        jumps.push((jerk_left - jerk_right).length());
    }
    // (The third derivative jumps: the spline is C2, not C3, and the check can tell.)
    assert!(jumps.iter().any(|&j| j > 100.0), "{jumps:?}");
    let flat = e.flatten(0.05).unwrap();
    let worst = (0..=4000)
        .map(|i| distance_to_polyline(de_boor(&control, 4.0 * i as f64 / 4000.0), &flat.points))
        .fold(0.0, f64::max);
    assert!(
        worst <= 0.05,
        "the flattened B-spline is de Boor's curve: {worst}"
    );
    let length = e.length();
    let added = e.insert_joint_near(DVec2::new(250.0, 140.0)).unwrap();
    assert_eq!(e.points().len(), 8);
    assert!((1..7).contains(&added));
    assert!((e.length() - length).abs() < 1e-6, "the same curve");
    assert_eq!(e.continuity().len(), 4);
}

#[test]
fn a_heavier_weight_pulls_the_nurbs_towards_its_point() {
    let mut e = Editor::new();
    e.set_kind(CurveKind::Nurbs);
    let p = e.points()[2];
    let gap = |e: &Editor| {
        e.flatten(0.01)
            .unwrap()
            .points
            .iter()
            .map(|q| q.distance(p))
            .fold(f64::INFINITY, f64::min)
    };
    let plain = gap(&e);
    e.set_weight(2, 4.0).unwrap();
    assert_eq!(e.weights()[2], 4.0);
    assert!(gap(&e) < 0.6 * plain, "{} against {plain}", gap(&e));
    assert!(
        e.continuity().is_empty(),
        "rational: no polynomial joints to report"
    );
    let flat = e.flatten(0.1).unwrap();
    assert!(flat.deviation <= 0.1);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(e.set_weight(2, bad).is_err(), "{bad}");
    }
    assert!(e.set_weight(9, 2.0).is_err());
    assert_eq!(e.weights()[2], 4.0);
    e.set_weight(2, 1.0).unwrap();
    assert!((gap(&e) - plain).abs() < 1e-9, "weight 1 is the B-spline again");
    for _ in 0..3 {
        e.remove_point(1).unwrap();
    }
    assert_eq!(e.points().len(), 4);
    assert!(e.remove_point(1).is_err(), "a cubic needs four control points");
}

#[test]
fn every_kind_exports_json_that_the_command_line_reader_measures_the_same() {
    use inbetween::measure::ArcLength;
    use inbetween_io::spec::{LoadedCurve, load};
    let mut e = Editor::new();
    for kind in [CurveKind::Bezier, CurveKind::CatmullRom, CurveKind::Nurbs] {
        e.set_kind(kind);
        if kind == CurveKind::Nurbs {
            e.set_weight(3, 2.5).unwrap();
        }
        let LoadedCurve::D2(loaded) = load(&e.to_json(), "editor.json").unwrap() else {
            panic!("a plane curve")
        };
        let native = loaded.curve.arclen(1e-9);
        assert!(
            (native - e.length()).abs() < 1e-6,
            "{kind:?}: {native} against {}",
            e.length()
        );
        // The SVG path reads back as the same curve, exactly or (NURBS) within 0.01.
        let contours = inbetween_io::outline::svg_path(&e.to_svg_path(), "editor.svg").unwrap();
        let flat = e.flatten(0.001).unwrap();
        for piece in &contours[0].pieces {
            for i in 0..=20 {
                use inbetween::Curve;
                let q = piece.eval(i as f64 / 20.0);
                assert!(distance_to_polyline(q, &flat.points) < 0.0111, "{kind:?}: {q}");
            }
        }
    }
}

#[test]
fn points_stay_within_the_coordinate_limit() {
    use inbetween_web::editor::COORDINATE_LIMIT;
    let mut e = Editor::new();
    let before = e.points();
    let far = DVec2::new(COORDINATE_LIMIT * 2.0, 0.0);
    assert!(e.drag(3, far).unwrap_err().contains("beyond"));
    // A mirrored handle lands as far from the joint as the dragged one, on the other side:
    // within the limit itself, it can put the other beyond it.
    e.set_mode(HandleMode::Mirrored);
    let joint = e.points()[3];
    let reach = COORDINATE_LIMIT - joint.x / 2.0; // the dragged handle within, its mirror beyond
    assert!((joint.x - reach).abs() < COORDINATE_LIMIT && joint.x + reach > COORDINATE_LIMIT);
    assert!(
        e.drag(2, DVec2::new(joint.x - reach, joint.y))
            .unwrap_err()
            .contains("beyond")
    );
    e.set_kind(CurveKind::Nurbs);
    assert!(e.drag(0, DVec2::new(0.0, -1e300)).is_err());
    let p = DVec2::splat(1e8);
    assert!(
        e.load(CurveKind::CatmullRom, &[DVec2::ZERO, p, DVec2::ONE], None, None)
            .is_err()
    );
    e.set_kind(CurveKind::Bezier);
    assert_eq!(e.points(), e.spline().points());
    assert_eq!(e.points(), before, "every refused edit left the spline as it was");
}
