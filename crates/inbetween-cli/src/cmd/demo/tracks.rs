//! Demo figures for keyframe tracks: the interpolation modes and handle types on the
//! same keys, the easing gallery, colour spaces, an angle track against a position
//! track, and slerp against SQUAD.

use glam::{DQuat, DVec2, DVec3};
use inbetween_anim::easing::{CubicBezier, Easing, Penner, PennerFamily, PennerMode};
use inbetween_anim::rotation::{RotationMode, RotationTrack};
use inbetween_anim::values::{Color as Rgba, ColorSpace, HueMode, ValueKey, ValueTrack};
use inbetween_anim::{HandleType, Interpolation, Key, Track};
use inbetween_io::figure::{Anchor, Color, Figure, Item, Stroke, palette};

use super::{Entry, H, W, dots};
use crate::figures::label;

/// The keys every mode figure uses: a rise, a plateau, a dip and a rise.
const KEYS: [(f64, f64); 6] = [
    (0.0, 0.0),
    (1.0, 3.0),
    (2.0, 3.0),
    (3.0, 1.0),
    (4.5, 4.0),
    (5.0, 3.5),
];

fn track(mode: Interpolation, handles: HandleType) -> Track<f64> {
    Track::new(
        KEYS.iter()
            .map(|&(t, v)| {
                Key::new(t, v)
                    .with_interpolation(mode.clone())
                    .with_handle_type(handles)
            })
            .collect(),
    )
    .expect("valid keys")
}

fn graph(track: &Track<f64>) -> Vec<DVec2> {
    (0..=500)
        .map(|i| {
            let t = 5.0 * i as f64 / 500.0;
            DVec2::new(t, track.sample(t))
        })
        .collect()
}

/// The graph editor: every interpolation mode and handle type on the same keys.
pub fn modes_figure() -> Entry {
    let mut fig = Figure::new(W, H + 60.0);
    fig.equal_axes = false;
    fig.grid = true;
    let rows: [(&str, Interpolation, HandleType, Color, Stroke); 6] = [
        (
            "constant",
            Interpolation::Constant,
            HandleType::Free,
            palette::CONTROL,
            Stroke::dashed(palette::CONTROL, 1.5, 4.0),
        ),
        (
            "linear",
            Interpolation::Linear,
            HandleType::Free,
            palette::TEXT,
            Stroke::solid(palette::TEXT, 1.2),
        ),
        (
            "Catmull-Rom",
            Interpolation::CatmullRom { tension: 0.0 },
            HandleType::Free,
            palette::CURVE4,
            Stroke::solid(palette::CURVE4, 1.8),
        ),
        (
            "Bezier, auto",
            Interpolation::Bezier,
            HandleType::Auto,
            palette::CURVE2,
            Stroke::solid(palette::CURVE2, 2.0),
        ),
        (
            "Bezier, auto-clamped",
            Interpolation::Bezier,
            HandleType::AutoClamped,
            palette::CURVE,
            Stroke::solid(palette::CURVE, 2.5),
        ),
        (
            "Bezier, vector",
            Interpolation::Bezier,
            HandleType::Vector,
            palette::CURVE3,
            Stroke::dashed(palette::CURVE3, 1.5, 6.0),
        ),
    ];
    for (i, (name, mode, handles, color, stroke)) in rows.into_iter().enumerate() {
        let tr = track(mode, handles);
        fig.push(Item::Polyline {
            points: graph(&tr),
            stroke,
            closed: false,
        });
        fig.push(Item::Text {
            at: DVec2::new(0.0, 5.2),
            offset: DVec2::new(4.0 + 150.0 * (i % 3) as f64, 16.0 * (i / 3) as f64),
            text: name.to_string(),
            size: 12.0,
            color,
            anchor: Anchor::Start,
        });
    }
    // The auto-clamped handles, drawn as in a graph editor.
    let clamped = track(Interpolation::Bezier, HandleType::AutoClamped);
    for k in clamped.keys() {
        let p = DVec2::new(k.time, k.value);
        for (dt, dv) in [k.left_handle, k.right_handle] {
            let h = p + DVec2::new(dt, dv);
            fig.push(Item::Polyline {
                points: vec![p, h],
                stroke: Stroke::solid(palette::CURVE.alpha(160), 1.0),
                closed: false,
            });
            dots(&mut fig, &[h], palette::CURVE.alpha(160), 2.5);
        }
    }
    let keys: Vec<DVec2> = KEYS.iter().map(|&(t, v)| DVec2::new(t, v)).collect();
    dots(&mut fig, &keys, palette::TEXT, 4.0);
    Entry::new(
        "track-modes.svg",
        "Interpolation modes and handle types",
        "The same six keys (black) through each mode, value against time. Catmull-Rom and Blender's automatic handles overshoot the plateau between t = 1 and 2 and the peak at t = 4.5; auto-clamped handles (blue, drawn) are flat at the extremes and plateaus and never leave the range of their keys; vector handles make corners; constant holds each value. Each segment takes its left key's mode, so modes can mix in one track.",
        fig,
    )
}

/// A 2-D position track through the same keys with automatic handles, auto-clamped per
/// component, and auto-clamped in magnitude (with each segment's chord ball).
pub fn vector_clamping_figure() -> Entry {
    let keys = [
        DVec2::new(0.0, 0.0),
        DVec2::new(5.0, 0.5),
        DVec2::new(5.5, 2.0),
        DVec2::new(1.0, 2.5),
        DVec2::new(1.5, 4.5),
        DVec2::new(6.0, 5.0),
    ];
    let path = |handles: HandleType| {
        let track = Track::new(
            keys.iter()
                .enumerate()
                .map(|(i, &p)| {
                    Key::new(i as f64, p)
                        .with_interpolation(Interpolation::Bezier)
                        .with_handle_type(handles)
                })
                .collect(),
        )
        .expect("valid keys");
        let last = (keys.len() - 1) as f64;
        (0..=600)
            .map(|i| track.sample(last * i as f64 / 600.0))
            .collect::<Vec<_>>()
    };
    let mut fig = Figure::new(W, H + 40.0);
    fig.grid = true;
    for w in keys.windows(2) {
        let (centre, radius) = ((w[0] + w[1]) / 2.0, w[0].distance(w[1]) / 2.0);
        fig.push(Item::Polyline {
            points: (0..=96)
                .map(|i| centre + DVec2::from_angle(i as f64 / 96.0 * std::f64::consts::TAU) * radius)
                .collect(),
            stroke: Stroke::dashed(palette::CONTROL, 1.0, 3.0),
            closed: true,
        });
    }
    let rows = [
        ("auto", HandleType::Auto, Stroke::solid(palette::CURVE2, 1.6)),
        (
            "auto-clamped, per component",
            HandleType::AutoClamped,
            Stroke::dashed(palette::CURVE3, 1.8, 5.0),
        ),
        (
            "auto-clamped in magnitude",
            HandleType::AutoClampedMagnitude,
            Stroke::solid(palette::CURVE, 2.5),
        ),
    ];
    for (i, (name, handles, stroke)) in rows.into_iter().enumerate() {
        let color = stroke.color;
        fig.push(Item::Polyline {
            points: path(handles),
            stroke,
            closed: false,
        });
        fig.push(Item::Text {
            at: DVec2::new(-1.0, 6.6),
            offset: DVec2::new(4.0, 16.0 * i as f64),
            text: name.to_string(),
            size: 12.0,
            color,
            anchor: Anchor::Start,
        });
    }
    dots(&mut fig, &keys, palette::TEXT, 4.0);
    Entry::new(
        "vector-clamping.svg",
        "Clamping a vector channel: per component or in magnitude",
        "A 2-D position keyed at six points (black), one second apart, with Bezier handles. Automatic handles (orange) swing wide of the keys. Clamped per component (green, dashed), each coordinate is flattened where it peaks, so the path turns to the axes at those keys and the result depends on how the axes lie. Clamped in magnitude (blue), the automatic direction is kept and only shortened so that each handle stays inside the circle on its segment's chord (dashed): by the convex hull property every segment stays in its circle, whatever the axes.",
        fig,
    )
}

/// Every easing as a small plot.
pub fn easing_figure() -> Entry {
    use PennerFamily::*;
    let mut easings: Vec<(String, Easing)> = vec![
        ("ease".into(), Easing::CubicBezier(CubicBezier::EASE)),
        ("ease-in".into(), Easing::CubicBezier(CubicBezier::EASE_IN)),
        ("ease-out".into(), Easing::CubicBezier(CubicBezier::EASE_OUT)),
        (
            "ease-in-out".into(),
            Easing::CubicBezier(CubicBezier::EASE_IN_OUT),
        ),
        (
            "overshoot bezier".into(),
            Easing::parse("cubic-bezier(0.3, 1.5, 0.6, 1)").expect("valid"),
        ),
        (
            "steps(4, end)".into(),
            Easing::parse("steps(4, jump-end)").expect("valid"),
        ),
        (
            "steps(4, both)".into(),
            Easing::parse("steps(4, jump-both)").expect("valid"),
        ),
        (
            "linear() stops".into(),
            Easing::parse("linear(0, 0.25 75%, 1)").expect("valid"),
        ),
    ];
    for family in [Sine, Quad, Cubic, Quart, Quint, Expo, Circ, Back, Elastic, Bounce] {
        for (mode, suffix) in [
            (PennerMode::In, "in"),
            (PennerMode::Out, "out"),
            (PennerMode::InOut, "in-out"),
        ] {
            easings.push((
                format!("{family:?}-{suffix}").to_lowercase(),
                Easing::Penner(Penner { family, mode }),
            ));
        }
    }
    let cols = 6;
    let rows = easings.len().div_ceil(cols);
    let (cell_w, cell_h) = (1.8, 1.9);
    let mut fig = Figure::new(W + 140.0, 110.0 * rows as f64);
    fig.equal_axes = true;
    fig.grid = false;
    for (i, (name, e)) in easings.iter().enumerate() {
        let (c, r) = ((i % cols) as f64, (rows - 1 - i / cols) as f64);
        let origin = DVec2::new(c * cell_w, r * cell_h);
        fig.push(Item::Polygon {
            points: vec![origin, origin + DVec2::X, origin + DVec2::ONE, origin + DVec2::Y],
            fill: palette::GRID.alpha(120),
            stroke: None,
        });
        let pts: Vec<DVec2> = (0..=200)
            .map(|k| {
                let x = k as f64 / 200.0;
                origin + DVec2::new(x, e.eval(x))
            })
            .collect();
        fig.push(Item::Polyline {
            points: pts,
            stroke: Stroke::solid(if i < 8 { palette::CURVE2 } else { palette::CURVE }, 1.6),
            closed: false,
        });
        fig.push(Item::Text {
            at: origin,
            offset: DVec2::new(0.0, 14.0),
            text: name.clone(),
            size: 10.0,
            color: palette::TEXT,
            anchor: Anchor::Start,
        });
    }
    Entry::new(
        "easing.svg",
        "Easing gallery",
        "Progress against time on the unit square (grey) for the CSS easings (orange: the keywords, cubic-bezier(0.3, 1.5, 0.6, 1) with overshoot, steps(4, jump-end) and steps(4, jump-both), linear(0, 0.25 75%, 1)) and Robert Penner's ten families in, out and in-out (blue). back and elastic leave the square on purpose; the cubic-bezier curves are solved exactly for each time.",
        fig,
    )
}

/// Red to blue through each colour space.
pub fn colour_figure() -> Entry {
    let (from, to) = (Rgba::rgb(0.9, 0.1, 0.1), Rgba::rgb(0.1, 0.3, 0.95));
    let spaces = [
        ("sRGB", ColorSpace::Srgb),
        ("linear sRGB", ColorSpace::LinearSrgb),
        ("OKLab", ColorSpace::Oklab),
        ("OKLCh, shorter hue", ColorSpace::Oklch(HueMode::Shorter)),
        ("OKLCh, longer hue", ColorSpace::Oklch(HueMode::Longer)),
    ];
    let mut fig = Figure::new(W, H);
    fig.grid = false;
    let n = 60;
    for (row, (name, space)) in spaces.iter().enumerate() {
        let track =
            ValueTrack::new(vec![ValueKey::new(0.0, from), ValueKey::new(1.0, to)], *space).expect("valid");
        let y = -(row as f64) * 1.3;
        for k in 0..n {
            let c = track.sample((k as f64 + 0.5) / n as f64);
            let byte = |x: f64| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
            let x0 = 6.0 * k as f64 / n as f64;
            fig.push(Item::Polygon {
                points: vec![
                    DVec2::new(x0, y),
                    DVec2::new(x0 + 6.0 / n as f64 + 0.04, y),
                    DVec2::new(x0 + 6.0 / n as f64 + 0.04, y + 1.0),
                    DVec2::new(x0, y + 1.0),
                ],
                fill: Color::rgb(byte(c.r), byte(c.g), byte(c.b)),
                stroke: None,
            });
        }
        fig.push(label(
            DVec2::new(6.0, y + 0.5),
            name,
            DVec2::new(6.0, 4.0),
            Anchor::Start,
        ));
    }
    fig.push(Item::Dot {
        at: DVec2::new(8.8, 0.5),
        radius: 0.1,
        fill: Color::rgb(255, 255, 255).alpha(0),
    });
    Entry::new(
        "colour.svg",
        "Colour tracks in each space",
        "One track from red to blue, sampled in five spaces. Averaging sRGB-encoded values darkens the middle; linear light brightens it; OKLab keeps lightness even; OKLCh keeps chroma, its hue going the shorter way (through magenta) or the longer (through yellow and green).",
        fig,
    )
}

/// A pendulum keyed as an angle against the same keys as bob positions.
pub fn angle_figure() -> Entry {
    let (len, swing) = (3.0, 70f64.to_radians());
    let angle = Track::new(vec![Key::new(0.0, -swing), Key::new(1.0, swing)]).expect("valid");
    let bob = |a: f64| DVec2::new(len * a.sin(), -len * a.cos());
    let position = Track::new(vec![Key::new(0.0, bob(-swing)), Key::new(1.0, bob(swing))]).expect("valid");
    let mut fig = Figure::new(W, H);
    fig.grid = false;
    let pivot = DVec2::ZERO;
    let arc: Vec<DVec2> = (0..=100)
        .map(|i| bob(-swing + 2.0 * swing * i as f64 / 100.0))
        .collect();
    fig.push(Item::Polyline {
        points: arc,
        stroke: Stroke::dashed(palette::CONTROL, 1.0, 4.0),
        closed: false,
    });
    for i in 0..=10 {
        let t = i as f64 / 10.0;
        let by_angle = bob(angle.sample(t));
        let by_position = position.sample(t);
        fig.push(Item::Polyline {
            points: vec![pivot, by_angle],
            stroke: Stroke::solid(palette::CURVE.alpha(90), 1.0),
            closed: false,
        });
        dots(&mut fig, &[by_angle], palette::CURVE, 4.0);
        dots(&mut fig, &[by_position], palette::CURVE2, 3.5);
    }
    dots(&mut fig, &[pivot], palette::TEXT, 3.0);
    fig.push(label(
        bob(0.0),
        "angle track: the bob stays on the arc",
        DVec2::new(0.0, 22.0),
        Anchor::Middle,
    ));
    fig.push(label(
        position.sample(0.5),
        "position track: cuts the chord",
        DVec2::new(0.0, -10.0),
        Anchor::Middle,
    ));
    Entry::new(
        "angle-vs-position.svg",
        "Choose the right parameter: an angle, not a position",
        "A pendulum swinging from -70° to 70° in one second, sampled at tenths. Keyed as an angle (blue), every sample is a rotation of the rod, so the bob stays at its length; keyed as the bob's position (orange), the same two keys interpolate along the chord and the pendulum shrinks in the middle.",
        fig,
    )
}

/// The tip of a rotated vector under slerp and SQUAD through the same keys.
pub fn rotation_figure() -> Entry {
    let keys = vec![
        (0.0, DQuat::IDENTITY),
        (0.7, DQuat::from_euler(glam::EulerRot::ZYX, 0.9, 0.3, 0.0)),
        (1.2, DQuat::from_euler(glam::EulerRot::ZYX, 1.6, -0.4, 0.2)),
        (2.4, DQuat::from_euler(glam::EulerRot::ZYX, 2.6, 0.5, 0.0)),
        (3.0, DQuat::from_euler(glam::EulerRot::ZYX, 3.1, -0.2, 0.1)),
    ];
    let mut fig = Figure::new(W, H);
    // The tip of the x axis, seen from above (x, y); the rotations mostly turn about z.
    let tip = |q: DQuat| {
        let v = q * DVec3::X;
        DVec2::new(v.x, v.y)
    };
    for (mode, color, width) in [
        (RotationMode::Slerp, palette::CURVE2, 1.6),
        (RotationMode::Squad, palette::CURVE, 2.4),
    ] {
        let track = RotationTrack::new(keys.clone(), mode).expect("valid");
        let pts: Vec<DVec2> = (0..=600)
            .map(|i| tip(track.sample(3.0 * i as f64 / 600.0)))
            .collect();
        fig.push(Item::Polyline {
            points: pts,
            stroke: Stroke::solid(color, width),
            closed: false,
        });
    }
    let key_tips: Vec<DVec2> = keys.iter().map(|&(_, q)| tip(q)).collect();
    dots(&mut fig, &key_tips, palette::TEXT, 4.0);
    fig.push(label(
        DVec2::new(1.0, 0.0),
        "slerp: kinks at the keys",
        DVec2::new(-6.0, 16.0),
        Anchor::End,
    ));
    fig.push(label(
        key_tips[2],
        "SQUAD: smooth",
        DVec2::new(8.0, -8.0),
        Anchor::Start,
    ));
    Entry::new(
        "slerp-vs-squad.svg",
        "Rotations: slerp against SQUAD",
        "Five rotation keys at uneven times (0, 0.7, 1.2, 2.4, 3 s); the curve is the tip of the rotated x axis seen from above. Slerp (orange) runs along great arcs at constant speed per segment and turns sharply at each key; SQUAD (blue) passes through the same keys with continuous angular velocity.",
        fig,
    )
}
