//! Flattening and arc length speed, side by side with kurbo and lyon_geom, on 10,000
//! seeded random cubics in a 1000-unit box (and, for flattening, the glyph outlines of
//! a pangram in DejaVu Sans). Segments per µs for flattening (the output
//! counts differ: see `examples/flatten_report.rs` for counts and deviations), ns per
//! curve for arc length.
//!
//! `cargo bench -p inbetween-bench --bench measure`

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use inbetween::measure::ArcLength;
use inbetween::{CubicBez, draw};
use inbetween_bench::{box_cubics, glyph_cubics};
use kurbo::ParamCurveArclen;

fn bench_flatten(c: &mut Criterion) {
    flatten_set(c, "flatten", box_cubics(10_000, 42));
    flatten_set(c, "flatten_glyphs", glyph_cubics());
}

fn flatten_set(c: &mut Criterion, name: &str, raw: Vec<[DVec2; 4]>) {
    let ours: Vec<CubicBez<DVec2>> = raw
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let paths: Vec<kurbo::BezPath> = raw
        .iter()
        .map(|p| {
            let mut b = kurbo::BezPath::new();
            b.move_to((p[0].x, p[0].y));
            b.curve_to((p[1].x, p[1].y), (p[2].x, p[2].y), (p[3].x, p[3].y));
            b
        })
        .collect();
    let mut whole = kurbo::BezPath::new();
    for p in &paths {
        whole.extend(p.iter());
    }
    let lyon: Vec<lyon_geom::CubicBezierSegment<f64>> = raw
        .iter()
        .map(|p| {
            let q = |v: DVec2| lyon_geom::point(v.x, v.y);
            lyon_geom::CubicBezierSegment {
                from: q(p[0]),
                ctrl1: q(p[1]),
                ctrl2: q(p[2]),
                to: q(p[3]),
            }
        })
        .collect();
    for tol in [0.1, 0.01, 0.001] {
        let mut g = c.benchmark_group(format!("{name}_tol_{tol}"));
        let count = |f: &dyn Fn() -> usize| f();
        let ours_segments = count(&|| ours.iter().map(|b| draw::flatten(b, tol).segments()).sum());
        g.throughput(Throughput::Elements(ours_segments as u64));
        g.bench_function(BenchmarkId::new("inbetween flatten_to", ours_segments), |b| {
            // One polyline reused across curves, as the peers stream to a callback.
            let mut out = draw::Polyline::default();
            b.iter(|| {
                let mut n = 0;
                for q in &ours {
                    draw::flatten_to(q, tol, &mut out);
                    n += out.points.len();
                }
                black_box(n)
            })
        });
        g.bench_function(
            BenchmarkId::new("inbetween flatten_path_to", ours_segments),
            |b| {
                // All the curves in one call, as one run (the vertices of each curve are the
                // same as `flatten_to`'s; the random curves are not joined end to end, which
                // the flattener does not need).
                let mut out = draw::Polyline::default();
                b.iter(|| {
                    draw::flatten_path_to(&ours, tol, &mut out);
                    black_box(out.points.len())
                })
            },
        );
        g.bench_function(BenchmarkId::new("inbetween flatten", ours_segments), |b| {
            b.iter(|| {
                black_box(
                    ours.iter()
                        .map(|q| draw::flatten(q, tol).points.len())
                        .sum::<usize>(),
                )
            })
        });
        let kurbo_segments = count(&|| {
            let mut n = 0;
            for p in &paths {
                kurbo::flatten(p.iter(), tol, |_| n += 1);
            }
            n - paths.len()
        });
        g.throughput(Throughput::Elements(kurbo_segments as u64));
        g.bench_function(BenchmarkId::new("kurbo flatten one path", kurbo_segments), |b| {
            // The curves as the subpaths of one path, in one call.
            b.iter(|| {
                let mut n = 0usize;
                kurbo::flatten(whole.iter(), tol, |el| {
                    if let kurbo::PathEl::LineTo(q) = el {
                        n += black_box(q.x) as usize & 1;
                    }
                });
                n
            })
        });
        g.bench_function(BenchmarkId::new("kurbo flatten", kurbo_segments), |b| {
            b.iter(|| {
                let mut n = 0usize;
                for p in &paths {
                    kurbo::flatten(p.iter(), tol, |el| {
                        if let kurbo::PathEl::LineTo(q) = el {
                            n += black_box(q.x) as usize & 1;
                        }
                    });
                }
                n
            })
        });
        let lyon_segments = count(&|| {
            let mut n = 0;
            for s in &lyon {
                s.for_each_flattened(tol, &mut |_| n += 1);
            }
            n
        });
        g.throughput(Throughput::Elements(lyon_segments as u64));
        g.bench_function(
            BenchmarkId::new("lyon_geom for_each_flattened", lyon_segments),
            |b| {
                b.iter(|| {
                    let mut n = 0usize;
                    for s in &lyon {
                        s.for_each_flattened(tol, &mut |l| n += black_box(l.to.x) as usize & 1);
                    }
                    n
                })
            },
        );
        g.finish();
    }
}

fn bench_arclen(c: &mut Criterion) {
    let raw = box_cubics(10_000, 42);
    let ours: Vec<CubicBez<DVec2>> = raw
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let theirs: Vec<kurbo::CubicBez> = raw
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
    for accuracy in [1e-6, 1e-9] {
        let mut g = c.benchmark_group(format!("arclen_{accuracy:e}"));
        g.throughput(Throughput::Elements(ours.len() as u64));
        g.bench_function("kurbo arclen", |b| {
            b.iter(|| black_box(theirs.iter().map(|q| q.arclen(accuracy)).sum::<f64>()))
        });
        g.bench_function("inbetween arclen", |b| {
            b.iter(|| black_box(ours.iter().map(|q| q.arclen(accuracy)).sum::<f64>()))
        });
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(std::time::Duration::from_secs(1))
        .measurement_time(std::time::Duration::from_secs(3));
    targets = bench_flatten, bench_arclen
}
criterion_main!(benches);
