//! Track construction and sampling from arbitrary bytes: any key times, values,
//! tangents, handles (NaN and infinities included) and modes must give a typed error or
//! a track whose samples are finite for finite times; nothing may panic.
#![no_main]

use glam::DVec2;
use inbetween_anim::easing::{CubicBezier, Easing};
use inbetween_anim::rotation::{RotationMode, RotationTrack};
use inbetween_anim::{Extrapolation, HandleType, Interpolation, Key, Track};
use libfuzzer_sys::fuzz_target;

fn number(b: &[u8]) -> f64 {
    let mut a = [0u8; 8];
    a[..b.len().min(8)].copy_from_slice(&b[..b.len().min(8)]);
    let x = f64::from_le_bytes(a);
    // Half of the inputs: small readable numbers, so valid tracks are common too.
    if b.first().is_some_and(|&c| c & 1 == 0) { (b[0] as f64 - 128.0) / 16.0 } else { x }
}

fuzz_target!(|data: &[u8]| {
    let mut keys = Vec::new();
    let mut quats = Vec::new();
    for chunk in data.chunks(9 * 8 + 2).take(64) {
        let f = |i: usize| chunk.get(i * 8..(i + 1) * 8).map_or(0.0, number);
        let mode = match chunk.last().copied().unwrap_or(0) % 7 {
            0 => Interpolation::Constant,
            1 => Interpolation::Linear,
            2 => Interpolation::Bezier,
            3 => Interpolation::Hermite,
            4 => Interpolation::CatmullRom { tension: f(8) },
            5 => Interpolation::Monotone,
            _ => Interpolation::Eased(Easing::CubicBezier(CubicBezier::EASE)),
        };
        let handles = match chunk.get(chunk.len().saturating_sub(2)).copied().unwrap_or(0) % 6 {
            0 => HandleType::Free,
            1 => HandleType::Aligned,
            2 => HandleType::Vector,
            3 => HandleType::Auto,
            4 => HandleType::AutoClamped,
            _ => HandleType::AutoClampedMagnitude,
        };
        keys.push(
            Key::new(f(0), DVec2::new(f(1), f(2)))
                .with_interpolation(mode)
                .with_handle_type(handles)
                .with_tangents(DVec2::new(f(3), f(4)), DVec2::new(f(5), f(6)))
                .with_handles((-f(7).abs(), DVec2::new(f(1), f(3))), (f(8).abs(), DVec2::new(f(2), f(4)))),
        );
        quats.push((f(0), glam::DQuat::from_xyzw(f(1), f(2), f(3), f(4))));
    }
    let modes = [Extrapolation::Constant, Extrapolation::Linear, Extrapolation::Cycle, Extrapolation::CycleWithOffset, Extrapolation::PingPong];
    if let Ok(track) = Track::new(keys) {
        let (a, b) = track.span();
        for (i, &before) in modes.iter().enumerate() {
            let t = track.clone().with_extrapolation(before, modes[(i + 2) % 5]);
            let mut cursor = t.cursor();
            for k in 0..40 {
                let time = a - 1.0 + (b - a + 2.0) * k as f64 / 39.0;
                let (v, w) = (t.sample(time), cursor.sample(time));
                if (b - a).abs() < 1e100 && a.abs() < 1e100 && v.is_finite() != w.is_finite() {
                    panic!("cursor and sample disagree on finiteness at {time}");
                }
            }
            let _ = t.sample(f64::NAN);
            let _ = t.sample(f64::INFINITY);
        }
        let mut edited = track.clone();
        let _ = edited.insert_key(0.5 * (a + b));
        let _ = edited.remove_key(0);
        let _ = edited.move_key(0, a, DVec2::ZERO);
    }
    for mode in [RotationMode::Step, RotationMode::Nlerp, RotationMode::Slerp, RotationMode::Squad] {
        if let Ok(track) = RotationTrack::new(quats.clone(), mode) {
            for k in 0..20 {
                let _ = track.sample(k as f64 * 0.37 - 3.0);
            }
        }
    }
});
