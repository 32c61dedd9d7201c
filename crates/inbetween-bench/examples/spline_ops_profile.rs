//! The per-call cost of a long B-spline's and NURBS's operations (1,000 control points,
//! degree three, in a 1000-unit box): evaluation and derivatives at 1,000 parameters,
//! the Bezier segments, arc length, the nearest point to 100 points (exact, and sampled),
//! flattening, and an arc-length view with 1,000 lookups. Fastest
//! of 20 rounds each, in µs.
//!
//! `cargo run --release -p inbetween-bench --example spline_ops_profile`
use glam::DVec2;
use inbetween::Differentiable;
use inbetween::draw::{self, Flatten};
use inbetween::measure::{ArcLength, ArcLengthParam, Nearest, nearest_sampled};
use inbetween::spline::{BSpline, Nurbs};
use std::hint::black_box;
use std::time::Instant;

/// One timed operation: what it returns is printed, so that none is optimised away.
type Operation<'a> = Box<dyn Fn() -> f64 + 'a>;

fn fastest(rounds: usize, mut f: impl FnMut() -> f64) -> (f64, f64) {
    let (mut best, mut value) = (f64::INFINITY, 0.0);
    for _ in 0..rounds {
        let start = Instant::now();
        value = black_box(f());
        best = best.min(start.elapsed().as_secs_f64());
    }
    (best * 1e6, value)
}

fn report<C: Differentiable<Point = DVec2> + ArcLength + Flatten + Nearest + Clone>(
    name: &str,
    c: &C,
    bezier: impl Fn(&C) -> usize,
) {
    let (a, b) = c.domain();
    let ts: Vec<f64> = (0..1000)
        .map(|i| a + (b - a) * (i as f64 + 0.5) / 1000.0)
        .collect();
    let sum = |f: &dyn Fn(f64) -> DVec2| ts.iter().map(|&t| f(t).x).sum::<f64>();
    let queries: Vec<DVec2> = (0..100)
        .map(|i| {
            DVec2::new(
                (i * 37 % 100) as f64 * 12.0 - 100.0,
                (i * 61 % 100) as f64 * 12.0 - 100.0,
            )
        })
        .collect();
    let rows: [(&str, Operation); 9] = [
        ("eval ×1000", Box::new(|| sum(&|t| c.eval(t)))),
        ("derivative 1 ×1000", Box::new(|| sum(&|t| c.derivative(t, 1)))),
        ("derivative 2 ×1000", Box::new(|| sum(&|t| c.derivative(t, 2)))),
        ("to_bezier", Box::new(|| bezier(c) as f64)),
        ("arclen 1e-6", Box::new(|| c.arclen(1e-6))),
        (
            "nearest ×100 (exact)",
            Box::new(|| queries.iter().map(|&p| c.nearest(p).distance).sum()),
        ),
        (
            "nearest_sampled(·, 4000) ×100",
            Box::new(|| {
                queries
                    .iter()
                    .map(|&p| nearest_sampled(c, p, 4000).distance)
                    .sum()
            }),
        ),
        (
            "draw::flatten at 0.1",
            Box::new(|| draw::flatten(c, 0.1).segments() as f64),
        ),
        (
            "ArcLengthParam::new + 1000 param_at",
            Box::new(|| {
                let view = ArcLengthParam::new(c.clone(), 1e-6);
                let l = view.length();
                (0..1000).map(|i| view.param_at(l * i as f64 / 1000.0)).sum()
            }),
        ),
    ];
    for (what, f) in rows {
        let (us, value) = fastest(if what.starts_with("ArcLength") { 3 } else { 20 }, f);
        println!("| {name} | {what} | {us:.1} | {value:.6e} |");
    }
}

fn main() {
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let points: Vec<DVec2> = (0..1000)
        .map(|_| DVec2::new(next() * 1000.0, next() * 1000.0))
        .collect();
    let weights: Vec<f64> = (0..1000).map(|_| 0.5 + 2.0 * next()).collect();
    let bspline = BSpline::clamped(3, points.clone()).expect("a valid B-spline");
    let knots = bspline.knots().to_vec();
    let nurbs = Nurbs::new(3, points, weights, knots).expect("a valid NURBS");
    println!("| curve | operation | µs | value |");
    println!("|---|---|---:|---:|");
    report("B-spline", &bspline, |c| c.to_bezier().segments().len());
    report("NURBS", &nurbs, |c| c.homogeneous().to_bezier().segments().len());
}
