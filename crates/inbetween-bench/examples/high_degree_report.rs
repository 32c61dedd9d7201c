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
use inbetween::draw::{self, Polyline};
use inbetween::spline::Nurbs;
use inbetween::{Bezier, Differentiable};
use inbetween_bench::SplitMix64;
use std::time::Instant;

/// What `measure` finds for one method on a set of curves at one tolerance.
struct Measured {
    segments: usize,
    /// Segments over the sum of `draw::optimal_segments`.
    ratio: f64,
    /// The worst deviation over the tolerance.
    worst: f64,
    /// The fastest round, µs a curve.
    micros: f64,
}

/// Flattens `curves` by `run` at `tol`: the segments, their ratio to the optimum and
/// the worst deviation once, then the fastest of `rounds` rounds.
fn measure<C>(curves: &[C], tol: f64, rounds: usize, run: impl Fn(&C) -> Polyline<DVec2>) -> Measured
where
    C: Differentiable<Point = DVec2>,
{
    let (mut segments, mut optimum, mut worst) = (0, 0.0, 0.0f64);
    for c in curves {
        let p = run(c);
        segments += p.segments();
        optimum += draw::optimal_segments(c, tol);
        worst = worst.max(draw::deviation(c, &p).distance / tol);
    }
    let mut best = f64::INFINITY;
    for _ in 0..rounds {
        let start = Instant::now();
        let mut n = 0;
        for c in curves {
            n += std::hint::black_box(run(c)).segments();
        }
        assert_eq!(n, segments, "the same segments every round");
        best = best.min(start.elapsed().as_secs_f64());
    }
    Measured {
        segments,
        ratio: segments as f64 / optimum,
        worst,
        micros: best * 1e6 / curves.len() as f64,
    }
}

/// 200 random plane curves of `degree` (control points uniform in ±500), built by
/// `make` from the control points and the generator.
fn random_curves<C>(degree: usize, make: impl Fn(Vec<DVec2>, &mut SplitMix64) -> C) -> Vec<C> {
    let mut rng = SplitMix64(7);
    (0..200)
        .map(|_| {
            let points = (0..=degree)
                .map(|_| DVec2::new(rng.unit(), rng.unit()) * 500.0)
                .collect();
            make(points, &mut rng)
        })
        .collect()
}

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
        let curves = random_curves(degree, |points, _| {
            Bezier::new(points).expect("finite control points")
        });
        for &tol in &tols {
            let m = measure(&curves, tol, rounds, |c| {
                if flat {
                    draw::subdivide_flat(c, tol).polyline
                } else {
                    draw::flatten(c, tol)
                }
            });
            println!(
                "| {degree} | {tol} | {} | {:.3}× | {:.3} | {:.2} | {:.2} |",
                m.segments,
                m.ratio,
                m.worst,
                m.micros,
                m.segments as f64 / (m.micros * curves.len() as f64)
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
        let curves = random_curves(degree, |points, rng| {
            let weights = (0..=degree).map(|_| 5f64.powf(rng.unit())).collect();
            let mut knots = vec![0.0; degree + 1];
            knots.extend(vec![1.0; degree + 1]);
            Nurbs::new(degree, points, weights, knots).expect("valid NURBS")
        });
        for &tol in tols {
            for (name, sampled) in [("flatten", false), ("flatten_sampled", true)] {
                let m = measure(&curves, tol, rounds, |c| {
                    if sampled {
                        draw::flatten_sampled(c, tol)
                    } else {
                        draw::flatten(c, tol)
                    }
                });
                println!(
                    "| {degree} | {tol} | {name} | {} | {:.3}× | {:.3} | {:.2} |",
                    m.segments, m.ratio, m.worst, m.micros
                );
            }
        }
    }
}
