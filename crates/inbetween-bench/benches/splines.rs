//! Spline sampling and construction, side by side with bevy_curve and the splines crate.
//!
//! 1,000 points, 1,000,000 samples in order over the whole curve. Uniform knots: bevy's
//! `CubicCardinalSpline` (Catmull-Rom) and `CubicBSpline` against ours, scalars and 3-D
//! (`f32`, as bevy). Arbitrary key times: the `splines` crate's Catmull-Rom keys against
//! our Catmull-Rom through timed keys, sampled with a cursor and by random access.
//! Construction: natural cubic splines through 10,000 and 100,000 keys (linear time).
//! Run with `cargo bench -p inbetween-bench --bench splines`.

use std::hint::black_box;

use bevy_curve::cubic_splines::{CubicBSpline, CubicCardinalSpline, CubicGenerator};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use inbetween::spline::{
    BSpline, CubicEnd, EndCondition, Parameterization, Spline, catmull_rom, catmull_rom_keys, cubic_spline,
};
use inbetween::{CubicBez, CubicPoly, Curve, Vector};
use inbetween_bench::SplitMix64;

const POINTS: usize = 1_000;
const SAMPLES: usize = 1_000_000;

fn scalars(rng: &mut SplitMix64, n: usize) -> Vec<f32> {
    (0..n).map(|_| rng.unit() as f32 * 10.0).collect()
}

fn vectors(rng: &mut SplitMix64, n: usize) -> Vec<Vec3> {
    (0..n)
        .map(|_| Vec3::new(rng.unit() as f32, rng.unit() as f32, rng.unit() as f32) * 10.0)
        .collect()
}

/// Our uniform Catmull-Rom and B-spline in power form (what sampling runs on).
fn ours_uniform<P: Vector<Scalar = f32>>(points: &[P]) -> (Spline<CubicPoly<P>>, Spline<CubicPoly<P>>) {
    let cr = catmull_rom(points, Parameterization::Uniform, EndCondition::Clamped)
        .unwrap()
        .map_segments(|c| c.to_poly());
    let bs = BSpline::uniform(3, points.to_vec()).unwrap().to_bezier();
    let bs = bs.map_segments(|b| {
        CubicBez::new(b.points()[0], b.points()[1], b.points()[2], b.points()[3]).to_poly()
    });
    (cr, bs)
}

fn sample_all<P: Vector<Scalar = f32>>(s: &Spline<CubicPoly<P>>) -> P {
    let (a, b) = s.domain();
    let step = (b - a) / SAMPLES as f32;
    let mut acc = P::ZERO;
    for i in 0..SAMPLES {
        acc += s.eval(a + step * i as f32);
    }
    acc
}

fn bench_uniform(c: &mut Criterion) {
    let mut rng = SplitMix64(7);
    let xs = scalars(&mut rng, POINTS);
    let vs = vectors(&mut rng, POINTS);

    let mut g = c.benchmark_group("spline_uniform_1d_f32");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    let bevy_cr = CubicCardinalSpline::new_catmull_rom(xs.clone())
        .to_curve()
        .unwrap();
    let bevy_bs = CubicBSpline::new(xs.clone()).to_curve().unwrap();
    let (ours_cr, ours_bs) = ours_uniform(&xs);
    let bevy_n = bevy_cr.segments().len() as f32;
    g.bench_function("bevy CubicCardinalSpline (Catmull-Rom)", |b| {
        b.iter(|| {
            let step = bevy_n / SAMPLES as f32;
            black_box(
                (0..SAMPLES)
                    .map(|i| bevy_cr.position(step * i as f32))
                    .sum::<f32>(),
            )
        })
    });
    let bevy_bn = bevy_bs.segments().len() as f32;
    g.bench_function("bevy CubicBSpline", |b| {
        b.iter(|| {
            let step = bevy_bn / SAMPLES as f32;
            black_box(
                (0..SAMPLES)
                    .map(|i| bevy_bs.position(step * i as f32))
                    .sum::<f32>(),
            )
        })
    });
    g.bench_function("inbetween catmull_rom (uniform)", |b| {
        b.iter(|| black_box(sample_all(&ours_cr)))
    });
    g.bench_function("inbetween BSpline (uniform, cubic)", |b| {
        b.iter(|| black_box(sample_all(&ours_bs)))
    });
    g.finish();

    let mut g = c.benchmark_group("spline_uniform_3d_f32");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    let bevy_cr = CubicCardinalSpline::new_catmull_rom(vs.clone())
        .to_curve()
        .unwrap();
    let bevy_bs = CubicBSpline::new(vs.clone()).to_curve().unwrap();
    let (ours_cr, ours_bs) = ours_uniform(&vs);
    g.bench_function("bevy CubicCardinalSpline (Catmull-Rom)", |b| {
        b.iter(|| {
            let step = bevy_cr.segments().len() as f32 / SAMPLES as f32;
            black_box((0..SAMPLES).fold(Vec3::ZERO, |acc, i| acc + bevy_cr.position(step * i as f32)))
        })
    });
    g.bench_function("bevy CubicBSpline", |b| {
        b.iter(|| {
            let step = bevy_bs.segments().len() as f32 / SAMPLES as f32;
            black_box((0..SAMPLES).fold(Vec3::ZERO, |acc, i| acc + bevy_bs.position(step * i as f32)))
        })
    });
    g.bench_function("inbetween catmull_rom (uniform)", |b| {
        b.iter(|| black_box(sample_all(&ours_cr)))
    });
    g.bench_function("inbetween BSpline (uniform, cubic)", |b| {
        b.iter(|| black_box(sample_all(&ours_bs)))
    });
    g.finish();
}

fn bench_keys(c: &mut Criterion) {
    let mut rng = SplitMix64(11);
    let mut t = 0.0f32;
    let times: Vec<f32> = (0..POINTS)
        .map(|_| {
            t += 0.1 + (rng.unit() as f32 + 1.0);
            t
        })
        .collect();
    let values = scalars(&mut rng, POINTS);
    let keys: Vec<splines::Key<f32, f32>> = times
        .iter()
        .zip(&values)
        .map(|(&t, &v)| splines::Key::new(t, v, splines::Interpolation::CatmullRom))
        .collect();
    let theirs = splines::Spline::from_vec(keys);
    let ours = catmull_rom_keys(&times, &values).unwrap();
    let ours_poly = ours.spline().map_segments(|h| h.to_poly());
    // The splines crate samples Catmull-Rom only between the second and second-to-last keys.
    let (lo, hi) = (times[1], times[POINTS - 2]);
    let step = (hi - lo) / SAMPLES as f32;

    let mut g = c.benchmark_group("spline_keys_1d_f32");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    g.bench_function("splines crate Catmull-Rom sample", |b| {
        b.iter(|| {
            black_box(
                (0..SAMPLES)
                    .map(|i| theirs.sample(lo + step * i as f32).unwrap_or(0.0))
                    .sum::<f32>(),
            )
        })
    });
    g.bench_function("inbetween catmull_rom_keys (cursor)", |b| {
        b.iter(|| {
            let mut cur = ours_poly.cursor();
            black_box((0..SAMPLES).map(|i| cur.eval(lo + step * i as f32)).sum::<f32>())
        })
    });
    g.bench_function("inbetween catmull_rom_keys (random access)", |b| {
        b.iter(|| {
            black_box(
                (0..SAMPLES)
                    .map(|i| ours_poly.eval(lo + step * i as f32))
                    .sum::<f32>(),
            )
        })
    });
    g.bench_function("inbetween Interpolant::eval (Hermite form)", |b| {
        b.iter(|| black_box((0..SAMPLES).map(|i| ours.eval(lo + step * i as f32)).sum::<f32>()))
    });
    g.finish();
}

fn bench_construction(c: &mut Criterion) {
    let mut g = c.benchmark_group("spline_construction_natural_f64");
    for n in [10_000usize, 100_000] {
        let mut rng = SplitMix64(n as u64);
        let mut t = 0.0;
        let times: Vec<f64> = (0..n)
            .map(|_| {
                t += 0.5 + rng.unit().abs();
                t
            })
            .collect();
        let values: Vec<f64> = (0..n).map(|_| rng.unit()).collect();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| black_box(cubic_spline(&times, &values, CubicEnd::Natural).unwrap()))
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(std::time::Duration::from_secs(1))
        .measurement_time(std::time::Duration::from_secs(3));
    targets = bench_uniform, bench_keys, bench_construction
}
criterion_main!(benches);
