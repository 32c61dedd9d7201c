//! Angles, colours and rotations: shortest and unwrapped angles, colour spaces against
//! known conversions, quaternion tracks (hemisphere, zero, non-unit, slerp, SQUAD's C1
//! continuity with uneven key times).

use glam::{DQuat, DVec3};
use inbetween_anim::Error;
use inbetween_anim::rotation::{RotationMode, RotationTrack};
use inbetween_anim::values::{Angle, AngleMode, Color, ColorSpace, HueMode, ValueKey, ValueTrack};
use std::f64::consts::{FRAC_PI_2, PI};

#[test]
fn angles_take_the_short_way_or_spin() {
    let keys = || {
        vec![
            ValueKey::new(0.0, Angle::degrees(350.0)),
            ValueKey::new(1.0, Angle::degrees(10.0)),
        ]
    };
    let short = ValueTrack::new(keys(), AngleMode::Shortest).unwrap();
    // 350° to 10° the short way passes 360° (= 0°), not 180°.
    assert!((short.sample(0.5).to_degrees() - 360.0).abs() < 1e-9);
    let spin = ValueTrack::new(keys(), AngleMode::Unwrapped).unwrap();
    assert!((spin.sample(0.5).to_degrees() - 180.0).abs() < 1e-9);
    // A joint spinning 720° between two keys, unwrapped.
    let two_turns = ValueTrack::new(
        vec![
            ValueKey::new(0.0, Angle::degrees(0.0)),
            ValueKey::new(2.0, Angle::degrees(720.0)),
        ],
        AngleMode::Unwrapped,
    )
    .unwrap();
    assert!((two_turns.sample(1.0).to_degrees() - 360.0).abs() < 1e-9);
}

#[test]
fn colours_in_each_space() {
    let red = Color::rgb(1.0, 0.0, 0.0);
    let blue = Color::rgb(0.0, 0.0, 1.0);
    let mid = |space| {
        ValueTrack::new(vec![ValueKey::new(0.0, red), ValueKey::new(1.0, blue)], space)
            .unwrap()
            .sample(0.5)
    };
    // sRGB: the encoded values average.
    let s = mid(ColorSpace::Srgb);
    assert!((s.r - 0.5).abs() < 1e-12 && (s.b - 0.5).abs() < 1e-12);
    // Linear light: 0.5 linear is 0.7354 encoded.
    let l = mid(ColorSpace::LinearSrgb);
    assert!((l.r - 0.735_356_983_052_449_1).abs() < 1e-9, "{l:?}");
    // Ends are reproduced exactly enough in every space (round trip through OKLab).
    for space in [ColorSpace::Oklab, ColorSpace::Oklch(HueMode::Shorter)] {
        let t = ValueTrack::new(vec![ValueKey::new(0.0, red), ValueKey::new(1.0, blue)], space).unwrap();
        let (a, b) = (t.sample(0.0), t.sample(1.0));
        assert!(
            (a.r - 1.0).abs() < 1e-6 && a.g.abs() < 1e-6 && a.b.abs() < 1e-6,
            "{space:?}: {a:?}"
        );
        assert!(
            b.r.abs() < 1e-6 && b.g.abs() < 1e-6 && (b.b - 1.0).abs() < 1e-6,
            "{space:?}: {b:?}"
        );
    }
    // OKLab of pure red (Ottosson's reference value L = 0.627955, a = 0.224863, b = 0.125846).
    let t = ValueTrack::new(vec![ValueKey::new(0.0, red)], ColorSpace::Oklab).unwrap();
    let rep = t.representation().sample(0.0);
    assert!(
        (rep.x - 0.627_955).abs() < 1e-5
            && (rep.y - 0.224_863).abs() < 1e-5
            && (rep.z - 0.125_846).abs() < 1e-5,
        "{rep:?}"
    );
    // Hue modes: red (h ≈ 29°) to blue (h ≈ 264°): shorter goes down through magenta,
    // longer and increasing go up through yellow and green.
    let hue_mid = |mode| {
        let t = ValueTrack::new(
            vec![ValueKey::new(0.0, red), ValueKey::new(1.0, blue)],
            ColorSpace::Oklch(mode),
        )
        .unwrap();
        t.representation().sample(0.5).z.to_degrees()
    };
    let (h_red, h_blue) = (29.23, 264.05);
    assert!((hue_mid(HueMode::Shorter) - (h_red + (h_blue - 360.0 - h_red) / 2.0)).abs() < 0.5);
    assert!((hue_mid(HueMode::Increasing) - (h_red + h_blue) / 2.0).abs() < 0.5);
    assert!((hue_mid(HueMode::Longer) - (h_red + h_blue) / 2.0).abs() < 0.5);
    assert!((hue_mid(HueMode::Decreasing) - hue_mid(HueMode::Shorter)).abs() < 1e-9);
    // Premultiplied alpha: fading red to transparent blue keeps no blue tint while red.
    let fade = ValueTrack::new(
        vec![
            ValueKey::new(0.0, red),
            ValueKey::new(
                1.0,
                Color {
                    r: 0.0,
                    g: 0.0,
                    b: 1.0,
                    a: 0.0,
                },
            ),
        ],
        ColorSpace::LinearSrgb,
    )
    .unwrap();
    let c = fade.sample(0.5);
    assert!(
        (c.a - 0.5).abs() < 1e-12 && c.b.abs() < 1e-12 && (c.r - 1.0).abs() < 1e-12,
        "{c:?}"
    );
}

#[test]
fn rotation_keys_are_validated_and_fixed() {
    assert!(matches!(
        RotationTrack::new(vec![], RotationMode::Slerp),
        Err(Error::EmptyTrack)
    ));
    assert!(matches!(
        RotationTrack::new(
            vec![
                (0.0, DQuat::IDENTITY),
                (1.0, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0))
            ],
            RotationMode::Slerp
        ),
        Err(Error::NonFiniteValue { index: 1, .. })
    ));
    assert!(matches!(
        RotationTrack::new(
            vec![(1.0, DQuat::IDENTITY), (0.0, DQuat::IDENTITY)],
            RotationMode::Slerp
        ),
        Err(Error::UnsortedKeys { index: 1, .. })
    ));
    // A non-unit key is the rotation it scales; -q is flipped to take the short way.
    let q = DQuat::from_rotation_y(1.0);
    let t = RotationTrack::new(vec![(0.0, DQuat::IDENTITY * 3.0), (1.0, -q)], RotationMode::Slerp).unwrap();
    assert!(t.sample(0.0).angle_between(DQuat::IDENTITY) < 1e-7);
    assert!(t.sample(0.5).angle_between(DQuat::from_rotation_y(0.5)) < 1e-7);
    let n = RotationTrack::new(vec![(0.0, DQuat::IDENTITY), (1.0, q)], RotationMode::Nlerp).unwrap();
    assert!(
        n.sample(0.5).angle_between(DQuat::from_rotation_y(0.5)) < 1e-7,
        "nlerp is on the arc"
    );
}

/// SQUAD passes through its keys and its angular velocity is continuous across every
/// key, with uneven key times; slerp's is not.
#[test]
fn squad_is_c1_with_uneven_times() {
    let keys = vec![
        (0.0, DQuat::IDENTITY),
        (0.4, DQuat::from_euler(glam::EulerRot::XYZ, 0.6, 0.2, 0.0)),
        (1.5, DQuat::from_euler(glam::EulerRot::XYZ, 0.3, 1.2, -0.4)),
        (1.9, DQuat::from_euler(glam::EulerRot::XYZ, -0.5, 1.0, 0.9)),
        (3.0, DQuat::from_rotation_z(PI * 0.9)),
    ];
    let squad = RotationTrack::new(keys.clone(), RotationMode::Squad).unwrap();
    let slerp = RotationTrack::new(keys.clone(), RotationMode::Slerp).unwrap();
    // Angular velocity (rotation vector per second) by one-sided differences.
    let velocity = |t: &RotationTrack, a: f64, b: f64| -> DVec3 {
        let (qa, qb) = (t.sample(a), t.sample(b));
        let r = qa.conjugate() * qb;
        let r = if r.w < 0.0 { -r } else { r };
        r.to_scaled_axis() / (b - a)
    };
    let h = 1e-6;
    let mut slerp_jump = 0.0f64;
    for &(k, q) in &keys[1..keys.len() - 1] {
        assert!(squad.sample(k).angle_between(q) < 1e-7);
        let (left, right) = (velocity(&squad, k - h, k), velocity(&squad, k, k + h));
        assert!(
            (left - right).length() < 1e-4 * (1.0 + left.length()),
            "at {k}: {left} vs {right}"
        );
        slerp_jump = slerp_jump.max((velocity(&slerp, k - h, k) - velocity(&slerp, k, k + h)).length());
    }
    assert!(slerp_jump > 0.1, "slerp should kink at the keys");
    // Quarter turn halfway for two keys: squad reduces to slerp.
    let two = RotationTrack::new(
        vec![(0.0, DQuat::IDENTITY), (1.0, DQuat::from_rotation_x(FRAC_PI_2))],
        RotationMode::Squad,
    )
    .unwrap();
    assert!(
        two.sample(0.5)
            .angle_between(DQuat::from_rotation_x(FRAC_PI_2 / 2.0))
            < 1e-7
    );
}

#[test]
fn euler_tracks_unwrap_each_axis_and_weights_move_together() {
    use inbetween_anim::values::Euler;
    use inbetween_anim::weights::Weights;
    use inbetween_anim::{HandleType, Interpolation, Key, Track};
    let e = |x: f64, y: f64, z: f64| Euler {
        angles: DVec3::new(x.to_radians(), y.to_radians(), z.to_radians()),
        order: glam::EulerRot::XYZ,
    };
    let track = ValueTrack::new(
        vec![
            ValueKey::new(0.0, e(10.0, 0.0, 350.0)),
            ValueKey::new(1.0, e(-10.0, 90.0, 10.0)),
        ],
        glam::EulerRot::XYZ,
    )
    .unwrap();
    let mid = track.sample(0.5);
    // z goes 350° → 370° (through 360°), not back through 180°.
    assert!((mid.angles.z.to_degrees() - 360.0).abs() < 1e-9, "{mid:?}");
    assert!((mid.angles.y.to_degrees() - 45.0).abs() < 1e-9);
    assert!(
        mid.to_quat().angle_between(DQuat::from_euler(
            glam::EulerRot::XYZ,
            0.0,
            45f64.to_radians(),
            0.0
        )) < 1e-7
    );
    // Eight blendshape weights as one value, auto-clamped: no weight leaves [0, 1].
    let w = |x: f64| Weights([x, 1.0 - x, 0.5, x * x, 0.0, 1.0, x, 0.25]);
    let keys = [0.0, 0.3, 1.0, 0.6, 0.0]
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            Key::new(i as f64 * 0.5, w(x))
                .with_interpolation(Interpolation::Bezier)
                .with_handle_type(HandleType::AutoClamped)
        })
        .collect();
    let weights = Track::new(keys).unwrap();
    for i in 0..=100 {
        let v = weights.sample(2.0 * i as f64 / 100.0);
        assert!(v.0.iter().all(|&x| (-1e-12..=1.0 + 1e-12).contains(&x)), "{v:?}");
    }
}
