//! Flattens 2,000 random cubics (or, with a third argument `many`, the benchmark's
//! 10,000; `glyphs`, the glyph outlines; `glyph-lines` or `glyph-curves` for their
//! straight or curved pieces alone) at a tolerance (default 0.01) for a number of rounds
//! (default 1), printing the segments, the fastest round's segments per µs (and the
//! median round's) and its time per curve (a fourth argument `path`:
//! the curves in one call of `draw::flatten_path_to`, as one run; `bspline2` or
//! `bspline3`: the 2,000 cubics' 8,000 control points as one uniform B-spline of that
//! degree, flattened by `draw::flatten_to`); for profilers such as
//! callgrind or perf:
//! `valgrind --tool=callgrind target/release/examples/flatten_profile 0.1`.
use glam::DVec2;
use inbetween::draw::{Flatten, Polyline};
use inbetween::{CubicBez, Curve};
use std::time::Instant;
fn main() {
    let mut args = std::env::args().skip(1);
    let tol: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0.01);
    let rounds: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let which = args.next().unwrap_or_default();
    let path = args.next().is_some_and(|a| a == "path");
    if let Some(degree) = which.strip_prefix("bspline").and_then(|d| d.parse().ok()) {
        spline(tol, rounds, degree);
        return;
    }
    let straight = |p: &[DVec2; 4]| {
        let chord = p[3] - p[0];
        (p[1] - p[0]).perp_dot(chord) == 0.0 && (p[2] - p[0]).perp_dot(chord) == 0.0
    };
    let source: Vec<[DVec2; 4]> = match which.as_str() {
        "glyphs" => inbetween_bench::glyph_cubics(),
        "glyph-lines" => inbetween_bench::glyph_cubics()
            .into_iter()
            .filter(straight)
            .collect(),
        "glyph-curves" => inbetween_bench::glyph_cubics()
            .into_iter()
            .filter(|p| !straight(p))
            .collect(),
        "many" => inbetween_bench::box_cubics(10_000, 42),
        _ => inbetween_bench::box_cubics(2_000, 42),
    };
    let curves: Vec<CubicBez<DVec2>> = source
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let mut out = Polyline {
        points: Vec::with_capacity(1 << 16),
        params: Vec::with_capacity(1 << 16),
    };
    let mut best = f64::INFINITY;
    let mut times = Vec::with_capacity(rounds);
    let mut n = 0;
    for _ in 0..rounds {
        n = 0;
        let start = Instant::now();
        if path {
            inbetween::draw::flatten_path_to(&curves, tol, &mut out);
            n = out.points.len() - 1;
            best = best.min(start.elapsed().as_secs_f64());
            times.push(start.elapsed().as_secs_f64());
            continue;
        }
        for c in &curves {
            out.points.clear();
            out.params.clear();
            out.points.push(c.eval(0.0));
            out.params.push(0.0);
            c.flatten_into(tol, 0.0, 1.0, &mut out);
            n += out.points.len() - 1;
        }
        best = best.min(start.elapsed().as_secs_f64());
        times.push(start.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    println!(
        "{n} segments, fastest round {:.3} ms, {:.1} segments/µs (median {:.1}), {:.1} ns a curve",
        best * 1e3,
        n as f64 / best / 1e6,
        n as f64 / median / 1e6,
        best * 1e9 / curves.len() as f64
    );
}

/// The `bspline2` and `bspline3` sets: the 2,000 random cubics' control points as one
/// uniform B-spline, converted to its Bezier segments once and flattened as a spline.
fn spline(tol: f64, rounds: usize, degree: usize) {
    let points: Vec<DVec2> = inbetween_bench::box_cubics(2_000, 42)
        .into_iter()
        .flatten()
        .collect();
    let spline = inbetween::spline::BSpline::uniform(degree, points)
        .expect("finite points")
        .to_bezier();
    let mut out = Polyline {
        points: Vec::with_capacity(1 << 16),
        params: Vec::with_capacity(1 << 16),
    };
    let (mut best, mut n) = (f64::INFINITY, 0);
    for _ in 0..rounds {
        let start = Instant::now();
        inbetween::draw::flatten_to(&spline, tol, &mut out);
        best = best.min(start.elapsed().as_secs_f64());
        n = out.points.len() - 1;
    }
    println!(
        "{n} segments, fastest round {:.3} ms, {:.1} segments/µs, {:.1} ns a curve",
        best * 1e3,
        n as f64 / best / 1e6,
        best * 1e9 / spline.segments().len() as f64
    );
}
