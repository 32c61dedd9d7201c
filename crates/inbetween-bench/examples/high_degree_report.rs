//! Flattening Bezier curves of degree four and more: for 200 random plane curves per
//! degree (control points uniform in ±500, `SplitMix64(7)`), the segments of
//! `draw::flatten` against the asymptotic optimum, the worst deviation / tolerance
//! (`draw::deviation`), and the fastest of a number of rounds (default 20), as µs a
//! curve and segments per µs; the same for `draw::subdivide_flat`, the subdivision the
//! flattener replaced, where a fourth argument is `flat`. With `rational` instead, 200
//! random NURBS per degree (one rational Bezier segment, weights `5^u` for `u` uniform
//! in ±1), `draw::flatten` against `draw::flatten_sampled`, the measured bisection they
//! took before.
//!
//! `cargo run --release -p inbetween-bench --example high_degree_report [rounds] [degrees,...] [tols,...] [flat|rational]`
use glam::DVec2;
use inbetween::Bezier;
use inbetween::draw::{self, Polyline};
use inbetween::spline::Nurbs;
use inbetween_bench::SplitMix64;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let rounds: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(20);
    let list = |a: Option<String>, default: &str| -> Vec<f64> {
        a.unwrap_or_else(|| default.to_string())
            .split(',')
            .filter_map(|s| s.parse().ok())
            .collect()
    };
    let degrees = list(args.next(), "4,5,7");
    let tols = list(args.next(), "0.1,0.01,0.001");
    let mode = args.next().unwrap_or_default();
    if mode == "rational" {
        rational(rounds, &degrees, &tols);
        return;
    }
    let flat = mode == "flat";
    println!(
        "| degree | tolerance | segments | vs optimum | worst deviation / tol | µs a curve | segments/µs |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    for &degree in &degrees {
        let degree = degree as usize;
        let mut rng = SplitMix64(7);
        let curves: Vec<Bezier<DVec2>> = (0..200)
            .map(|_| {
                let points = (0..=degree)
                    .map(|_| DVec2::new(rng.unit(), rng.unit()) * 500.0)
                    .collect();
                Bezier::new(points).expect("finite control points")
            })
            .collect();
        for &tol in &tols {
            let run = |c: &Bezier<DVec2>| -> Polyline<DVec2> {
                if flat {
                    let s = draw::subdivide_flat(c, tol);
                    s.polyline
                } else {
                    draw::flatten(c, tol)
                }
            };
            let (mut segments, mut optimum, mut worst) = (0, 0.0, 0.0f64);
            for c in &curves {
                let p = run(c);
                segments += p.segments();
                optimum += draw::optimal_segments(c, tol);
                worst = worst.max(draw::deviation(c, &p).distance / tol);
            }
            let mut best = f64::INFINITY;
            for _ in 0..rounds {
                let start = Instant::now();
                let mut n = 0;
                for c in &curves {
                    n += std::hint::black_box(run(c)).segments();
                }
                assert_eq!(n, segments);
                best = best.min(start.elapsed().as_secs_f64());
            }
            println!(
                "| {degree} | {tol} | {segments} | {:.3}× | {worst:.3} | {:.2} | {:.2} |",
                segments as f64 / optimum,
                best * 1e6 / curves.len() as f64,
                segments as f64 / (best * 1e6)
            );
        }
    }
}

/// The `rational` table: random one-segment NURBS, proven and sampled.
fn rational(rounds: usize, degrees: &[f64], tols: &[f64]) {
    println!("| degree | tolerance | method | segments | vs optimum | worst deviation / tol | µs a curve |");
    println!("|---|---:|---|---:|---:|---:|---:|");
    for &degree in degrees {
        let degree = degree as usize;
        let mut rng = SplitMix64(7);
        let curves: Vec<Nurbs<DVec2>> = (0..200)
            .map(|_| {
                let points = (0..=degree)
                    .map(|_| DVec2::new(rng.unit(), rng.unit()) * 500.0)
                    .collect();
                let weights = (0..=degree).map(|_| 5f64.powf(rng.unit())).collect();
                let mut knots = vec![0.0; degree + 1];
                knots.extend(vec![1.0; degree + 1]);
                Nurbs::new(degree, points, weights, knots).expect("valid NURBS")
            })
            .collect();
        for &tol in tols {
            for (name, sampled) in [("flatten", false), ("flatten_sampled", true)] {
                let run = |c: &Nurbs<DVec2>| {
                    if sampled {
                        draw::flatten_sampled(c, tol)
                    } else {
                        draw::flatten(c, tol)
                    }
                };
                let (mut segments, mut optimum, mut worst) = (0, 0.0, 0.0f64);
                for c in &curves {
                    let p = run(c);
                    segments += p.segments();
                    optimum += draw::optimal_segments(c, tol);
                    worst = worst.max(draw::deviation(c, &p).distance / tol);
                }
                let mut best = f64::INFINITY;
                for _ in 0..rounds {
                    let start = Instant::now();
                    for c in &curves {
                        std::hint::black_box(run(c));
                    }
                    best = best.min(start.elapsed().as_secs_f64());
                }
                println!(
                    "| {degree} | {tol} | {name} | {segments} | {:.3}× | {worst:.3} | {:.2} |",
                    segments as f64 / optimum,
                    best * 1e6 / curves.len() as f64
                );
            }
        }
    }
}
