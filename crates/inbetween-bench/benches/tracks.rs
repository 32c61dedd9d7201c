//! Keyframe tracks: a 1,000-key `f32` track with arbitrary key times, sampled 1,000,000
//! times in order and in random order, side by side with the `splines` crate (Catmull-Rom
//! keys) and bevy's uniform-knot Catmull-Rom curve; and Bezier-handle segments (with the
//! time solve) against Hermite segments.
//!
//! `cargo bench -p inbetween-bench --bench tracks`

use std::hint::black_box;

use bevy_curve::cubic_splines::{CubicCardinalSpline, CubicGenerator};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use inbetween_anim::{HandleType, Interpolation};
use inbetween_bench::{SplitMix64, keyed_track, sample_times, track_keys};

const KEYS: usize = 1_000;
const SAMPLES: usize = 1_000_000;

fn bench_tracks(c: &mut Criterion) {
    let mut rng = SplitMix64(23);
    let (times, values) = track_keys(KEYS, &mut rng);
    let theirs = splines::Spline::from_vec(
        times
            .iter()
            .zip(&values)
            .map(|(&t, &v)| splines::Key::new(t, v, splines::Interpolation::CatmullRom))
            .collect(),
    );
    let track = |mode, handles| keyed_track(&times, &values, mode, handles);
    let catmull = track(Interpolation::CatmullRom { tension: 0.0 }, HandleType::Free);
    let bezier = track(Interpolation::Bezier, HandleType::Auto);
    let bevy = CubicCardinalSpline::new_catmull_rom(values.clone())
        .to_curve()
        .unwrap();
    let bevy_step = bevy.segments().len() as f32 / SAMPLES as f32;
    // The splines crate samples Catmull-Rom only between the second and second-to-last keys.
    let (lo, hi) = (times[1], times[KEYS - 2]);
    let (sorted, shuffled) = sample_times(lo, hi, SAMPLES, &mut rng);

    let mut g = c.benchmark_group("track_1000_keys_f32");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    g.bench_function("splines crate, in order", |b| {
        b.iter(|| {
            black_box(
                sorted
                    .iter()
                    .map(|&t| theirs.sample(t).unwrap_or(0.0))
                    .sum::<f32>(),
            )
        })
    });
    g.bench_function("bevy uniform-knot CubicCurve, in order", |b| {
        b.iter(|| {
            black_box(
                (0..SAMPLES)
                    .map(|i| bevy.position(bevy_step * i as f32))
                    .sum::<f32>(),
            )
        })
    });
    g.bench_function("inbetween Catmull-Rom, cursor, in order", |b| {
        b.iter(|| {
            let mut cursor = catmull.cursor();
            black_box(sorted.iter().map(|&t| cursor.sample(t)).sum::<f32>())
        })
    });
    g.bench_function("inbetween Bezier handles, cursor, in order", |b| {
        b.iter(|| {
            let mut cursor = bezier.cursor();
            black_box(sorted.iter().map(|&t| cursor.sample(t)).sum::<f32>())
        })
    });
    g.bench_function("splines crate, random order", |b| {
        b.iter(|| {
            black_box(
                shuffled
                    .iter()
                    .map(|&t| theirs.sample(t).unwrap_or(0.0))
                    .sum::<f32>(),
            )
        })
    });
    g.bench_function("inbetween Catmull-Rom, random order", |b| {
        b.iter(|| black_box(shuffled.iter().map(|&t| catmull.sample(t)).sum::<f32>()))
    });
    g.bench_function("inbetween Bezier handles, random order", |b| {
        b.iter(|| black_box(shuffled.iter().map(|&t| bezier.sample(t)).sum::<f32>()))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(std::time::Duration::from_secs(1))
        .measurement_time(std::time::Duration::from_secs(3));
    targets = bench_tracks
}
criterion_main!(benches);
