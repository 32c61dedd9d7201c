//! Point evaluation throughput, side by side: inbetween, kurbo and bevy.
//!
//! 10,000 random 2-D cubics × 64 points each (u = i/63), as in the issue. Throughput is
//! reported in points per second. Run with
//! `cargo bench -p inbetween-bench --bench eval`, then `scripts/bench-summary`.

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use glam::{DVec2, Vec2};
use inbetween::{CubicBez, CubicPoly, Curve, Scalar, Vector, batch};
use inbetween_bench::random_cubics;

const CURVES: usize = 10_000;
const POINTS: usize = 64;

/// The same five inbetween strategies for any point type.
fn bench_inbetween<P: Vector>(g: &mut BenchmarkGroup<'_, WallTime>, ours: &[CubicBez<P>], out: &mut [P]) {
    let polys: Vec<CubicPoly<P>> = ours.iter().map(|c| c.to_poly()).collect();
    let step = P::Scalar::ONE / P::Scalar::from_usize(POINTS - 1);
    g.bench_function("inbetween CubicBez::eval (single point)", |b| {
        b.iter(|| {
            for (curve, chunk) in ours.iter().zip(out.chunks_exact_mut(POINTS)) {
                for (i, o) in chunk.iter_mut().enumerate() {
                    *o = curve.eval(P::Scalar::from_usize(i) * step);
                }
            }
            black_box(&*out);
        })
    });
    g.bench_function("inbetween CubicPoly::eval (single point)", |b| {
        b.iter(|| {
            for (q, chunk) in polys.iter().zip(out.chunks_exact_mut(POINTS)) {
                for (i, o) in chunk.iter_mut().enumerate() {
                    *o = q.eval(P::Scalar::from_usize(i) * step);
                }
            }
            black_box(&*out);
        })
    });
    g.bench_function("inbetween batch::eval_uniform (Horner)", |b| {
        b.iter(|| {
            for (q, chunk) in polys.iter().zip(out.chunks_exact_mut(POINTS)) {
                batch::eval_uniform(q, chunk);
            }
            black_box(&*out);
        })
    });
    g.bench_function("inbetween batch::eval_uniform_many (AVX2 dispatch)", |b| {
        b.iter(|| {
            batch::eval_uniform_many(&polys, POINTS, out);
            black_box(&*out);
        })
    });
    g.bench_function("inbetween batch::forward_difference", |b| {
        b.iter(|| {
            for (q, chunk) in polys.iter().zip(out.chunks_exact_mut(POINTS)) {
                batch::forward_difference(q, chunk);
            }
            black_box(&*out);
        })
    });
    g.bench_function("inbetween batch::forward_difference_many (AVX2 dispatch)", |b| {
        b.iter(|| {
            batch::forward_difference_many(&polys, POINTS, out);
            black_box(&*out);
        })
    });
}

fn bench_f64(c: &mut Criterion) {
    let raw = random_cubics(CURVES, 42);
    let kurbo_curves: Vec<kurbo::CubicBez> = raw
        .iter()
        .map(|p| {
            kurbo::CubicBez::new(
                (p[0].x, p[0].y),
                (p[1].x, p[1].y),
                (p[2].x, p[2].y),
                (p[3].x, p[3].y),
            )
        })
        .collect();
    let ours: Vec<CubicBez<DVec2>> = raw
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let mut out = vec![DVec2::ZERO; CURVES * POINTS];
    let mut kout = vec![kurbo::Point::ZERO; CURVES * POINTS];
    let step = 1.0 / (POINTS - 1) as f64;

    let mut g = c.benchmark_group("eval_f64_2d");
    g.throughput(Throughput::Elements((CURVES * POINTS) as u64));
    g.bench_function("kurbo CubicBez::eval", |b| {
        use kurbo::ParamCurve;
        b.iter(|| {
            for (curve, chunk) in kurbo_curves.iter().zip(kout.chunks_exact_mut(POINTS)) {
                for (i, o) in chunk.iter_mut().enumerate() {
                    *o = curve.eval(i as f64 * step);
                }
            }
            black_box(&kout);
        })
    });
    bench_inbetween(&mut g, &ours, &mut out);
    g.finish();
}

fn bench_f32(c: &mut Criterion) {
    use bevy_curve::cubic_splines::{CubicBezier, CubicGenerator, CubicSegment};
    let raw = random_cubics(CURVES, 42);
    let pts32: Vec<[Vec2; 4]> = raw.iter().map(|p| p.map(|v| v.as_vec2())).collect();
    let bevy_curves: Vec<CubicSegment<Vec2>> = pts32
        .iter()
        .map(|p| CubicBezier::new([*p]).to_curve().expect("one segment").segments()[0])
        .collect();
    let ours: Vec<CubicBez<Vec2>> = pts32
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let mut out = vec![Vec2::ZERO; CURVES * POINTS];
    let step = 1.0 / (POINTS - 1) as f32;

    let mut g = c.benchmark_group("eval_f32_2d");
    g.throughput(Throughput::Elements((CURVES * POINTS) as u64));
    g.bench_function("bevy CubicSegment::position", |b| {
        b.iter(|| {
            for (seg, chunk) in bevy_curves.iter().zip(out.chunks_exact_mut(POINTS)) {
                for (i, o) in chunk.iter_mut().enumerate() {
                    *o = seg.position(i as f32 * step);
                }
            }
            black_box(&out);
        })
    });
    bench_inbetween(&mut g, &ours, &mut out);
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(30)
        .warm_up_time(std::time::Duration::from_secs(1))
        .measurement_time(std::time::Duration::from_secs(3));
    targets = bench_f64, bench_f32
}
criterion_main!(benches);
