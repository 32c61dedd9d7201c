//! Arc length of two NURBS (an exact circle of four quadratic spans, and a cubic of two
//! spans with weights from 0.5 to 3) at 1e-6 and 1e-9: the fastest of 200 calls each,
//! in µs.
//!
//! `cargo run --release -p inbetween-bench --example nurbs_arclen_profile`
use glam::DVec2;
use inbetween::measure::ArcLength;
use inbetween::spline::Nurbs;
use std::time::Instant;

fn main() {
    let circle = Nurbs::circle(DVec2::new(1.0, 2.0), 3.0).expect("a finite circle");
    let points = vec![
        DVec2::new(-3.0, 1.0),
        DVec2::new(40.0, 70.0),
        DVec2::new(90.0, -5.0),
        DVec2::new(120.0, 30.0),
        DVec2::new(150.0, 80.0),
    ];
    let weights = vec![1.0, 3.0, 0.5, 2.0, 1.0];
    let knots = vec![0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0];
    let cubic = Nurbs::new(3, points, weights, knots).expect("a valid NURBS");
    for accuracy in [1e-6, 1e-9] {
        for (name, curve) in [("circle", &circle), ("cubic NURBS", &cubic)] {
            let (mut best, mut length) = (f64::INFINITY, 0.0);
            for _ in 0..200 {
                let start = Instant::now();
                length = std::hint::black_box(curve).arclen(accuracy);
                best = best.min(start.elapsed().as_secs_f64());
            }
            println!("{name} at {accuracy:e}: {length} in {:.1} µs", best * 1e6);
        }
    }
}
