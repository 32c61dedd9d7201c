//! Against independent implementations (tests/data/node/make_references.mjs): three.js's
//! LinearInterpolant (glTF LINEAR), DiscreteInterpolant (glTF STEP),
//! QuaternionLinearInterpolant (slerp) and GLTFLoader's CUBICSPLINE interpolant on uneven
//! key times, and the bezier-easing package's CSS cubic-bezier.

use glam::{DQuat, DVec2};
use inbetween_anim::easing::CubicBezier;
use inbetween_anim::rotation::{RotationMode, RotationTrack};
use inbetween_anim::{Interpolation, Key, Track};
use serde_json::Value;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn gltf_linear_and_step_match_three_js() {
    let data: Value = serde_json::from_str(include_str!("data/three.json")).unwrap();
    let times = numbers(&data["times"]);
    let values = numbers(&data["values"]);
    for (name, mode) in [
        ("linear", Interpolation::Linear),
        ("step", Interpolation::Constant),
    ] {
        let keys = times
            .iter()
            .enumerate()
            .map(|(i, &t)| {
                Key::new(t, DVec2::new(values[2 * i], values[2 * i + 1])).with_interpolation(mode.clone())
            })
            .collect();
        let track = Track::new(keys).unwrap();
        for s in data[name].as_array().unwrap() {
            let t = s[0].as_f64().unwrap();
            let want = numbers(&s[1]);
            let got = track.sample(t);
            assert!(
                (got.x - want[0]).abs() < 1e-12 && (got.y - want[1]).abs() < 1e-12,
                "{name} at {t}: {got} vs {want:?}"
            );
        }
    }
}

#[test]
fn slerp_matches_three_js() {
    let data: Value = serde_json::from_str(include_str!("data/three.json")).unwrap();
    let times = numbers(&data["times"]);
    let q = numbers(&data["quaternions"]);
    let keys = times
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            (
                t,
                DQuat::from_xyzw(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]),
            )
        })
        .collect();
    let track = RotationTrack::new(keys, RotationMode::Slerp).unwrap();
    for s in data["slerp"].as_array().unwrap() {
        let t = s[0].as_f64().unwrap();
        let w = numbers(&s[1]);
        let want = DQuat::from_xyzw(w[0], w[1], w[2], w[3]);
        let got = track.sample(t);
        // q and -q are one rotation.
        let d = got.dot(want).abs();
        assert!((1.0 - d) < 1e-12, "slerp at {t}: {got} vs {want}");
    }
}

#[test]
fn cubic_bezier_matches_bezier_easing() {
    let data: Value = serde_json::from_str(include_str!("data/bezier_easing.json")).unwrap();
    let mut worst = 0.0f64;
    for curve in data.as_array().unwrap() {
        let p = numbers(&curve["params"]);
        let c = CubicBezier::new(p[0], p[1], p[2], p[3]).unwrap();
        for s in curve["samples"].as_array().unwrap() {
            let (x, want) = (s[0].as_f64().unwrap(), s[1].as_f64().unwrap());
            let err = (c.eval(x) - want).abs();
            worst = worst.max(err);
            // Measured: within 2.1e-14 of bezier-easing on these curves.
            assert!(err < 1e-9, "{}: at {x}: {} vs {want}", curve["name"], c.eval(x));
        }
    }
    eprintln!("worst difference from bezier-easing: {worst:e}");
}

/// glTF CUBICSPLINE: three.js's GLTFCubicSplineInterpolant (its source from
/// GLTFLoader.js, run as is) on uneven key times with distinct in and out tangents.
#[test]
fn gltf_cubicspline_matches_three_js() {
    let data: Value = serde_json::from_str(include_str!("data/three.json")).unwrap();
    let times = numbers(&data["times"]);
    let values = numbers(&data["values"]);
    let (tin, tout) = (numbers(&data["in_tangents"]), numbers(&data["out_tangents"]));
    let v2 = |a: &[f64], k: usize| DVec2::new(a[2 * k], a[2 * k + 1]);
    let keys = (0..times.len())
        .map(|k| {
            Key::new(times[k], v2(&values, k))
                .with_interpolation(Interpolation::Hermite)
                .with_tangents(v2(&tin, k), v2(&tout, k))
        })
        .collect();
    let track = Track::new(keys).unwrap();
    for s in data["cubicspline"].as_array().unwrap() {
        let t = s[0].as_f64().unwrap();
        let want = numbers(&s[1]);
        let got = track.sample(t);
        assert!(
            (got.x - want[0]).abs() < 1e-12 && (got.y - want[1]).abs() < 1e-12,
            "CUBICSPLINE at {t}: {got} vs {want:?}"
        );
    }
}
