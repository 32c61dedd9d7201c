//! Tracks and easing: CSS cubic-bezier against a 40-digit solve (tests/data/easing.json,
//! made by tests/data/make_easing.py), the glTF Hermite semantics by cubic reproduction,
//! the Bezier time solve against the curve itself, extrapolation seams, the cursor
//! against random access, and typed errors for bad keys.

use glam::DVec2;
use inbetween_anim::easing::{CubicBezier, Easing};
use inbetween_anim::{Error, Extrapolation, Interpolation, Key, Track};
use proptest::prelude::*;
use serde_json::Value;

#[test]
fn css_cubic_bezier_matches_a_high_precision_solve() {
    let data: Value = serde_json::from_str(include_str!("data/easing.json")).unwrap();
    let mut worst = 0.0f64;
    for curve in data.as_array().unwrap() {
        let p: Vec<f64> = curve["params"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let c = CubicBezier::new(p[0], p[1], p[2], p[3]).unwrap();
        for s in curve["samples"].as_array().unwrap() {
            let (x, want) = (s[0].as_f64().unwrap(), s[1].as_f64().unwrap());
            let got = c.eval(x);
            worst = worst.max((got - want).abs());
            assert!(
                (got - want).abs() < 1e-9,
                "{}: at {x} got {got}, want {want}",
                curve["name"]
            );
        }
    }
    eprintln!("worst cubic-bezier error {worst:e}");
}

#[test]
fn key_times_return_key_values_exactly() {
    let modes = [
        Interpolation::Constant,
        Interpolation::Linear,
        Interpolation::Bezier,
        Interpolation::Hermite,
        Interpolation::CatmullRom { tension: 0.0 },
        Interpolation::Eased(Easing::CubicBezier(CubicBezier::EASE_IN_OUT)),
    ];
    for mode in modes {
        let keys: Vec<Key<DVec2>> = [
            (0.0, (0.1, 0.7)),
            (0.3, (2.0, -1.0)),
            (1.7, (-3.0, 0.25)),
            (2.0, (1.0, 1.0)),
        ]
        .into_iter()
        .map(|(t, (x, y))| {
            Key::new(t, DVec2::new(x, y))
                .with_interpolation(mode.clone())
                .with_tangents(DVec2::new(1.0, -2.0), DVec2::new(0.5, 3.0))
                .with_handles((-0.05, DVec2::new(-0.1, 0.2)), (0.1, DVec2::new(0.3, 0.1)))
        })
        .collect();
        let track = Track::new(keys.clone()).unwrap();
        for k in &keys {
            assert_eq!(track.sample(k.time), k.value, "{mode:?} at {}", k.time);
        }
    }
}

/// glTF CUBICSPLINE: with each key's in and out tangents set to the derivative (per
/// second) of a cubic polynomial, the track reproduces that polynomial exactly, with
/// arbitrary key spacing (the tangents must be scaled by the key interval for that).
#[test]
fn hermite_tangents_are_per_second_as_in_gltf() {
    let f = |t: f64| 2.0 * t * t * t - 3.0 * t * t + 0.5 * t + 1.0;
    let df = |t: f64| 6.0 * t * t - 6.0 * t + 0.5;
    let times = [0.0, 0.1, 0.45, 1.3, 2.0];
    let keys = times
        .iter()
        .map(|&t| {
            Key::new(t, f(t))
                .with_interpolation(Interpolation::Hermite)
                .with_tangents(df(t), df(t))
        })
        .collect();
    let track = Track::new(keys).unwrap();
    for i in 0..=200 {
        let t = 2.0 * i as f64 / 200.0;
        assert!((track.sample(t) - f(t)).abs() < 1e-12, "at {t}");
    }
}

/// The Bezier segment: every point `(x(u), y(u))` of the (time, value) curve is what the
/// track returns at time `x(u)`, also when the handles overreach and are limited.
#[test]
fn bezier_segments_follow_their_curve_in_time() {
    for (right, left) in [
        ((0.3, 2.0), (-0.3, -1.0)),
        ((0.9, 5.0), (-0.8, 3.0)),
        ((1.8, -4.0), (-1.9, 6.0)),
        ((0.0, 0.0), (-1.0, 2.0)),
    ] {
        let keys = vec![
            Key::new(1.0, 0.0f64)
                .with_interpolation(Interpolation::Bezier)
                .with_handles((0.0, 0.0), right),
            Key::new(2.0, 1.0).with_handles(left, (0.0, 0.0)),
        ];
        let track = Track::new(keys).unwrap();
        // Reproduce the limiting rule to know the curve.
        let (mut a, mut da, mut b, mut db) = (right.0, right.1, -left.0, left.1);
        let (h, middle) = (1.0, 1.0 - a - b);
        if middle < 0.0 && middle * middle > a * b {
            let k = h / (a + b - (a * b).sqrt());
            (a, da, b, db) = (a * k, da * k, b * k, db * k);
        }
        let bez = |p: [f64; 4], u: f64| {
            let v = 1.0 - u;
            v * v * v * p[0] + 3.0 * u * v * v * p[1] + 3.0 * u * u * v * p[2] + u * u * u * p[3]
        };
        let (xs, ys) = ([1.0, 1.0 + a, 2.0 - b, 2.0], [0.0, da, 1.0 + db, 1.0]);
        let mut prev_x = 1.0;
        for i in 0..=400 {
            let u = i as f64 / 400.0;
            let (x, y) = (bez(xs, u), bez(ys, u));
            assert!(
                x >= prev_x - 1e-15,
                "time must not run backwards ({right:?}, {left:?})"
            );
            prev_x = x;
            let got = track.sample(x);
            // Where x' vanishes the value is sensitive to the time; compare on the slope.
            let tol = 1e-9 * (1.0 + ys.iter().map(|v| v.abs()).fold(0.0, f64::max));
            let near = [u - 1e-4, u + 1e-4].map(|w| bez(ys, w.clamp(0.0, 1.0)));
            let spread = (near[0] - near[1]).abs();
            assert!((got - y).abs() <= tol + spread, "u {u}: got {got}, want {y}");
        }
    }
}

#[test]
fn extrapolation_modes_and_their_seams() {
    let keys = vec![
        Key::new(1.0, DVec2::new(0.0, 0.0)),
        Key::new(2.0, DVec2::new(1.0, 4.0)),
        Key::new(3.0, DVec2::new(3.0, 4.0)),
    ];
    let track = |before, after| {
        Track::new(keys.clone())
            .unwrap()
            .with_extrapolation(before, after)
    };
    let constant = track(Extrapolation::Constant, Extrapolation::Constant);
    assert_eq!(constant.sample(-5.0), DVec2::ZERO);
    assert_eq!(constant.sample(10.0), DVec2::new(3.0, 4.0));
    let linear = track(Extrapolation::Linear, Extrapolation::Linear);
    assert!((linear.sample(0.5) - DVec2::new(-0.5, -2.0)).length() < 1e-9);
    assert!((linear.sample(4.0) - DVec2::new(5.0, 4.0)).length() < 1e-9);
    let cycle = track(Extrapolation::Cycle, Extrapolation::Cycle);
    for t in [1.25, 1.5, 2.75] {
        assert!((cycle.sample(t + 2.0) - cycle.sample(t)).length() < 1e-12);
        assert!((cycle.sample(t - 4.0) - cycle.sample(t)).length() < 1e-12);
    }
    let offset = track(Extrapolation::CycleWithOffset, Extrapolation::CycleWithOffset);
    assert!((offset.sample(3.5) - (offset.sample(1.5) + DVec2::new(3.0, 4.0))).length() < 1e-12);
    // The seam: continuous across the end of the span (the walk keeps going).
    assert!((offset.sample(3.0 + 1e-9) - offset.sample(3.0)).length() < 1e-6);
    let ping = track(Extrapolation::PingPong, Extrapolation::PingPong);
    assert!((ping.sample(3.5) - ping.sample(2.5)).length() < 1e-12);
    assert!((ping.sample(5.0) - ping.sample(1.0)).length() < 1e-12);
    assert!((ping.sample(3.0 + 1e-9) - ping.sample(3.0)).length() < 1e-6);
}

#[test]
fn jumps_steps_and_bake() {
    // Two keys at t = 1: a jump, continuous from the right.
    let track = Track::new(vec![
        Key::new(0.0, 0.0f64),
        Key::new(1.0, 1.0),
        Key::new(1.0, 5.0),
        Key::new(2.0, 5.0),
    ])
    .unwrap();
    assert!((track.sample(1.0 - 1e-9) - 1.0).abs() < 1e-6);
    assert_eq!(track.sample(1.0), 5.0);
    let baked = track.bake(4.0);
    assert_eq!(baked.len(), 9);
    assert_eq!(baked[4], (1.0, 5.0));
    assert_eq!(baked[2], (0.5, 0.5));
}

#[test]
fn bad_keys_are_typed_errors() {
    assert_eq!(Track::<f64>::new(vec![]).unwrap_err(), Error::EmptyTrack);
    assert!(matches!(
        Track::new(vec![Key::new(0.0, 0.0f64), Key::new(f64::NAN, 1.0)]),
        Err(Error::NonFiniteTime { index: 1, .. })
    ));
    assert!(matches!(
        Track::new(vec![Key::new(0.0, 0.0f64), Key::new(1.0, f64::INFINITY)]),
        Err(Error::NonFiniteValue {
            index: 1,
            what: "value"
        })
    ));
    assert!(matches!(
        Track::new(vec![Key::new(1.0, 0.0f64), Key::new(0.5, 1.0)]),
        Err(Error::UnsortedKeys { index: 1, .. })
    ));
    assert!(matches!(
        Track::new(vec![
            Key::new(1.0, 0.0f64),
            Key::new(1.0, 1.0),
            Key::new(1.0, 2.0)
        ]),
        Err(Error::TripleKey { index: 2, .. })
    ));
    assert!(matches!(
        Track::new(vec![Key::new(0.0, 0.0f64).with_handles((0.1, 0.0), (0.1, 0.0))]),
        Err(Error::HandleBackwards {
            index: 0,
            side: "left"
        })
    ));
    assert!(matches!(
        Track::new(vec![Key::new(0.0, 0.0f64).with_tangents(f64::NAN, 0.0)]),
        Err(Error::NonFiniteValue {
            index: 0,
            what: "in tangent"
        })
    ));
    let one = Track::new(vec![Key::new(3.0, 7.0f64)]).unwrap();
    assert_eq!(one.sample(-1.0), 7.0);
    assert_eq!(one.sample(9.0), 7.0);
    assert_eq!(
        Track::new(vec![Key::new(3.0, 7.0f64)])
            .unwrap()
            .with_extrapolation(Extrapolation::Cycle, Extrapolation::Linear)
            .sample(5.0),
        7.0
    );
}

proptest! {
    /// The cursor gives the same values as random access, playing forwards, backwards
    /// and jumping about.
    #[test]
    fn cursor_agrees_with_random_access(
        steps in prop::collection::vec(0.01f64..1.0, 2..30),
        values in prop::collection::vec(-100.0f64..100.0, 30),
        queries in prop::collection::vec(-2.0f64..40.0, 1..60),
    ) {
        let mut t = 0.0;
        let keys: Vec<Key<f64>> = steps.iter().enumerate().map(|(i, dt)| {
            t += dt;
            Key::new(t, values[i]).with_interpolation(match i % 4 {
                0 => Interpolation::Linear,
                1 => Interpolation::CatmullRom { tension: 0.2 },
                2 => Interpolation::Bezier,
                _ => Interpolation::Eased(Easing::CubicBezier(CubicBezier::EASE)),
            }).with_handles((-dt * 0.4, 1.0), (dt * 0.7, -2.0))
        }).collect();
        let track = Track::new(keys).unwrap().with_extrapolation(Extrapolation::PingPong, Extrapolation::Cycle);
        let mut cursor = track.cursor();
        let mut sorted = queries.clone();
        sorted.sort_by(f64::total_cmp);
        for q in sorted.iter().chain(sorted.iter().rev()).chain(queries.iter()) {
            let (a, b) = (cursor.sample(*q), track.sample(*q));
            prop_assert!(a == b || (a - b).abs() < 1e-12, "at {}: {} vs {}", q, a, b);
            prop_assert!(a.is_finite());
        }
    }
}

/// Blender's automatic handles on a worked example: keys (0, 0), (1, 1), (3, 0). At the
/// middle key the secants are 1 and -1/2, so the handles have slope 1/4 and reach
/// 2/5.1228 of their intervals: 0.3904 s to the left, 0.7808 s to the right.
#[test]
fn automatic_handles_follow_blender() {
    use inbetween_anim::HandleType;
    let keys = [(0.0, 0.0f64), (1.0, 1.0), (3.0, 0.0)].map(|(t, v): (f64, f64)| {
        Key::new(t, v)
            .with_interpolation(Interpolation::Bezier)
            .with_handle_type(HandleType::Auto)
    });
    let track = Track::new(keys.to_vec()).unwrap();
    let k = &track.keys()[1];
    let reach = 2.0 / (2.0 * 2.5614);
    assert!((k.left_handle.0 + reach).abs() < 1e-6 && (k.right_handle.0 - 2.0 * reach).abs() < 1e-6);
    assert!((k.left_handle.1 / k.left_handle.0 - 0.25).abs() < 1e-12);
    assert!((k.right_handle.1 / k.right_handle.0 - 0.25).abs() < 1e-12);
    // Auto-clamped: the middle key is a maximum, so its handles are flat; so are the
    // ends (constant extrapolation).
    let clamped = Track::new(
        keys.clone()
            .map(|k| k.with_handle_type(HandleType::AutoClamped))
            .to_vec(),
    )
    .unwrap();
    for k in clamped.keys() {
        assert_eq!((k.left_handle.1, k.right_handle.1), (0.0, 0.0));
    }
    // Vector handles point a third of the way to the neighbours.
    let vector = Track::new(keys.map(|k| k.with_handle_type(HandleType::Vector)).to_vec()).unwrap();
    let k = &vector.keys()[1];
    assert!((k.left_handle.0 + 1.0 / 3.0).abs() < 1e-15 && (k.left_handle.1 + 1.0 / 3.0).abs() < 1e-15);
    assert!((k.right_handle.0 - 2.0 / 3.0).abs() < 1e-15 && (k.right_handle.1 + 1.0 / 3.0).abs() < 1e-15);
    // Aligned: the left handle turns onto the right handle's line.
    let aligned = Track::new(vec![
        Key::new(0.0, 0.0f64)
            .with_interpolation(Interpolation::Bezier)
            .with_handle_type(HandleType::Aligned)
            .with_handles((-0.2, 5.0), (0.4, 0.2)),
        Key::new(1.0, 1.0),
    ])
    .unwrap();
    let k = &aligned.keys()[0];
    assert!((k.left_handle.1 / k.left_handle.0 - k.right_handle.1 / k.right_handle.0).abs() < 1e-15);
}

proptest! {
    /// Auto-clamped handles never overshoot: every segment stays between its keys'
    /// values, per component, for any key times and values.
    #[test]
    fn auto_clamped_handles_never_overshoot(
        steps in prop::collection::vec(0.05f64..3.0, 2..20),
        values in prop::collection::vec((-50.0f64..50.0, -50.0f64..50.0), 20),
    ) {
        use inbetween_anim::HandleType;
        let mut t = 0.0;
        let keys: Vec<Key<DVec2>> = steps.iter().enumerate().map(|(i, dt)| {
            t += dt;
            Key::new(t, DVec2::new(values[i].0, values[i].1))
                .with_interpolation(Interpolation::Bezier)
                .with_handle_type(HandleType::AutoClamped)
        }).collect();
        let track = Track::new(keys.clone()).unwrap();
        for w in keys.windows(2) {
            let (lo, hi) = (w[0].value.min(w[1].value), w[0].value.max(w[1].value));
            for j in 0..=50 {
                let t = w[0].time + (w[1].time - w[0].time) * j as f64 / 50.0;
                let v = track.sample(t);
                prop_assert!(v.cmpge(lo - 1e-9).all() && v.cmple(hi + 1e-9).all(), "at {}: {} outside {}..{}", t, v, lo, hi);
            }
        }
    }
}

proptest! {
    /// Auto-clamped in magnitude: every segment stays inside the ball whose diameter is
    /// its chord, in 3-D, with any extrapolation (the end keys are clamped against
    /// their one real neighbour).
    #[test]
    fn magnitude_clamped_handles_stay_in_the_chord_ball(
        steps in prop::collection::vec(0.05f64..3.0, 2..16),
        values in prop::collection::vec((-50.0f64..50.0, -50.0f64..50.0, -50.0f64..50.0), 16),
        linear_ends in any::<bool>(),
    ) {
        use glam::DVec3;
        use inbetween_anim::{Extrapolation, HandleType};
        let mut t = 0.0;
        let keys: Vec<Key<DVec3>> = steps.iter().enumerate().map(|(i, dt)| {
            t += dt;
            Key::new(t, DVec3::new(values[i].0, values[i].1, values[i].2))
                .with_interpolation(Interpolation::Bezier)
                .with_handle_type(HandleType::AutoClampedMagnitude)
        }).collect();
        let ends = if linear_ends { Extrapolation::Linear } else { Extrapolation::Constant };
        let track = Track::new(keys.clone()).unwrap().with_extrapolation(ends, ends);
        for w in keys.windows(2) {
            let centre = (w[0].value + w[1].value) / 2.0;
            let radius = w[0].value.distance(w[1].value) / 2.0;
            for j in 0..=50 {
                let t = w[0].time + (w[1].time - w[0].time) * j as f64 / 50.0;
                let d = track.sample(t).distance(centre);
                prop_assert!(d <= radius * (1.0 + 1e-12) + 1e-9, "at {}: {} from the centre, radius {}", t, d, radius);
            }
        }
    }

    /// For a scalar channel the magnitude rule is Blender's auto-clamped rule.
    #[test]
    fn magnitude_clamping_of_one_component_is_auto_clamped(
        steps in prop::collection::vec(0.05f64..3.0, 2..16),
        values in prop::collection::vec(-50.0f64..50.0, 16),
    ) {
        use inbetween_anim::HandleType;
        let make = |handles: HandleType| {
            let mut t = 0.0;
            let keys: Vec<Key<f64>> = steps.iter().enumerate().map(|(i, dt)| {
                t += dt;
                Key::new(t, values[i]).with_interpolation(Interpolation::Bezier).with_handle_type(handles)
            }).collect();
            Track::new(keys).unwrap()
        };
        let (a, b) = (make(HandleType::AutoClamped), make(HandleType::AutoClampedMagnitude));
        for (ka, kb) in a.keys().iter().zip(b.keys()) {
            prop_assert!((ka.left_handle.1 - kb.left_handle.1).abs() <= 1e-12 * (1.0 + ka.left_handle.1.abs()));
            prop_assert!((ka.right_handle.1 - kb.right_handle.1).abs() <= 1e-12 * (1.0 + ka.right_handle.1.abs()));
            prop_assert_eq!(ka.left_handle.0, kb.left_handle.0);
        }
    }
}

/// Magnitude clamping does not depend on the axes: rotating the keys rotates the curve.
/// Per-component clamping does depend on them (a component that peaks in one frame does
/// not peak in another), and on these keys it gives a different path.
#[test]
fn magnitude_clamping_is_rotation_invariant() {
    use inbetween_anim::HandleType;
    let points = [
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(1.0, 3.0),
        DVec2::new(4.0, 4.0),
    ];
    let make = |handles: HandleType, rotation: DVec2| {
        Track::new(
            points
                .iter()
                .enumerate()
                .map(|(i, &p)| {
                    Key::new(i as f64, rotation.rotate(p))
                        .with_interpolation(Interpolation::Bezier)
                        .with_handle_type(handles)
                })
                .collect(),
        )
        .unwrap()
    };
    let turn = DVec2::from_angle(0.7);
    let mut per_component_gap = 0.0f64;
    for handles in [HandleType::AutoClampedMagnitude, HandleType::AutoClamped] {
        let (plain, turned) = (make(handles, DVec2::X), make(handles, turn));
        let gap = (0..=300)
            .map(|j| {
                let t = 3.0 * j as f64 / 300.0;
                (turn.rotate(plain.sample(t)) - turned.sample(t)).length()
            })
            .fold(0.0, f64::max);
        if handles == HandleType::AutoClampedMagnitude {
            assert!(gap < 1e-12, "magnitude clamping moved by {gap} under a rotation");
        } else {
            per_component_gap = gap;
        }
    }
    assert!(per_component_gap > 0.01, "{per_component_gap}");
    // At the middle key the magnitude rule keeps the automatic direction.
    let (auto, mag) = (
        make(HandleType::Auto, DVec2::X),
        make(HandleType::AutoClampedMagnitude, DVec2::X),
    );
    let (a, m) = (auto.keys()[1].right_handle.1, mag.keys()[1].right_handle.1);
    assert!(m.perp_dot(a).abs() < 1e-12 && m.dot(a) > 0.0, "{m} not along {a}");
}

/// The monotone mode is SciPy's PCHIP: against the core's `pchip` interpolant, which is
/// tested against SciPy itself.
#[test]
fn monotone_mode_is_pchip() {
    let times = [0.0, 0.5, 1.7, 2.0, 3.5, 4.0, 6.0];
    let values = [0.0f64, 1.0, 1.0, 3.0, 2.0, 2.5, -1.0];
    let keys = times
        .iter()
        .zip(values)
        .map(|(&t, v)| Key::new(t, v).with_interpolation(Interpolation::Monotone))
        .collect();
    let track = Track::new(keys).unwrap();
    let reference = inbetween::spline::pchip(&times, &values).unwrap();
    use inbetween::Curve;
    for i in 0..=600 {
        let t = 6.0 * i as f64 / 600.0;
        let (a, b): (f64, f64) = (track.sample(t), reference.eval(t));
        assert!((a - b).abs() < 1e-12, "at {t}: {a} vs {b}");
    }
}

/// Inserting a key leaves the curve as it was, in every mode that can be split, and
/// removing it again or moving keys keeps the track valid.
#[test]
fn inserting_a_key_keeps_the_shape() {
    use inbetween_anim::HandleType;
    let modes = [
        (Interpolation::Constant, HandleType::Free),
        (Interpolation::Linear, HandleType::Free),
        (Interpolation::Hermite, HandleType::Free),
        (Interpolation::CatmullRom { tension: 0.3 }, HandleType::Free),
        (Interpolation::Monotone, HandleType::Free),
        (Interpolation::Bezier, HandleType::Auto),
        (Interpolation::Bezier, HandleType::AutoClamped),
    ];
    for (mode, handles) in modes {
        let keys: Vec<Key<DVec2>> = [
            (0.0, (0.0, 1.0)),
            (0.8, (2.0, -1.0)),
            (2.0, (1.0, 3.0)),
            (2.5, (4.0, 0.0)),
        ]
        .into_iter()
        .map(|(t, (x, y))| {
            Key::new(t, DVec2::new(x, y))
                .with_interpolation(mode.clone())
                .with_handle_type(handles)
                .with_tangents(DVec2::new(1.0, 2.0), DVec2::new(-1.0, 0.5))
        })
        .collect();
        let mut track = Track::new(keys).unwrap();
        let grid: Vec<f64> = (0..=250).map(|i| 2.5 * i as f64 / 250.0).collect();
        let before: Vec<DVec2> = grid.iter().map(|&t| track.sample(t)).collect();
        for t in [1.3, 0.1, 2.45] {
            track.insert_key(t).unwrap();
        }
        assert_eq!(track.keys().len(), 7);
        for (&t, b) in grid.iter().zip(&before) {
            let a = track.sample(t);
            assert!(
                (a - *b).length() < 1e-9,
                "{mode:?} {handles:?} at {t}: {a} vs {b}"
            );
        }
        // Keys cannot be inserted on an existing key or outside.
        assert!(track.insert_key(0.8).is_err() && track.insert_key(-1.0).is_err());
        track.remove_key(1).unwrap();
        assert_eq!(track.keys().len(), 6);
        assert!(
            track.move_key(2, 10.0, DVec2::ZERO).is_err(),
            "moving past a neighbour is rejected"
        );
        track
            .move_key(2, track.keys()[2].time + 0.01, DVec2::ZERO)
            .unwrap();
    }
    let eased = Track::new(vec![
        Key::new(0.0, 0.0f64)
            .with_interpolation(Interpolation::Eased(Easing::CubicBezier(CubicBezier::EASE))),
        Key::new(1.0, 1.0),
    ]);
    assert!(eased.unwrap().insert_key(0.5).is_err());
}

/// Found by the fuzzer: keys at subnormal times (a span of 3e-309) cycled to t = 0.54,
/// where the cycle count overflows; the cursor then disagreed with random access (NaN
/// against the end value). Both now hold the end, and a NaN time gives the first key.
#[test]
fn cycling_a_subnormal_span_holds_the_end() {
    let keys = vec![
        Key::new(5.7e-312, DVec2::splat(-8.0)),
        Key::new(2.78e-309, DVec2::new(-8.0, 0.0)),
    ];
    let track = Track::new(keys)
        .unwrap()
        .with_extrapolation(Extrapolation::Cycle, Extrapolation::Cycle);
    let mut cursor = track.cursor();
    for t in [0.54, 1.0, -3.0, f64::NAN] {
        let (a, b) = (track.sample(t), cursor.sample(t));
        assert!(a.is_finite() && a == b, "at {t}: {a} vs {b}");
    }
    assert_eq!(track.sample(f64::NAN), DVec2::splat(-8.0));
}

/// Kochanek-Bartels with t = c = b = 0 is Catmull-Rom, also with uneven key times;
/// continuity breaks the tangent at the keys; tension 1 flattens them.
#[test]
fn kochanek_bartels_generalises_catmull_rom() {
    let times = [0.0, 0.4, 1.5, 1.9, 3.0];
    let values = [0.0f64, 2.0, -1.0, 3.0, 1.0];
    let track = |mode: Interpolation| {
        Track::new(
            times
                .iter()
                .zip(values)
                .map(|(&t, v)| Key::new(t, v).with_interpolation(mode.clone()))
                .collect(),
        )
        .unwrap()
    };
    let kb = |t, c, b| {
        track(Interpolation::KochanekBartels {
            tension: t,
            continuity: c,
            bias: b,
        })
    };
    let (plain, cr) = (
        kb(0.0, 0.0, 0.0),
        track(Interpolation::CatmullRom { tension: 0.0 }),
    );
    for i in 0..=300 {
        let t = 3.0 * i as f64 / 300.0;
        assert!((plain.sample(t) - cr.sample(t)).abs() < 1e-12, "at {t}");
    }
    let slope = |tr: &Track<f64>, a: f64, b: f64| (tr.sample(b) - tr.sample(a)) / (b - a);
    let corner = kb(0.0, 0.8, 0.0);
    let (left, right) = (slope(&corner, 1.5 - 1e-7, 1.5), slope(&corner, 1.5, 1.5 + 1e-7));
    assert!(
        (left - right).abs() > 0.5,
        "continuity should break the tangent: {left} vs {right}"
    );
    let (l, r) = (slope(&plain, 1.5 - 1e-7, 1.5), slope(&plain, 1.5, 1.5 + 1e-7));
    assert!((l - r).abs() < 1e-5, "no break without continuity: {l} vs {r}");
    let flat = kb(1.0, 0.0, 0.0);
    assert!(slope(&flat, 1.5, 1.5 + 1e-7).abs() < 1e-5);
    // Inserting a key keeps the TCB shape.
    let mut edit = kb(0.2, -0.3, 0.4);
    let before: Vec<f64> = (0..=100).map(|i| edit.sample(0.03 * i as f64)).collect();
    edit.insert_key(1.0).unwrap();
    for (i, b) in before.iter().enumerate() {
        assert!((edit.sample(0.03 * i as f64) - b).abs() < 1e-9);
    }
}
