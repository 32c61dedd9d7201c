//! Flattens 2,000 random cubics at a tolerance (default 0.01), for profilers such as
//! callgrind: `valgrind --tool=callgrind target/release/examples/flatten_profile 0.1`.
use glam::DVec2;
use inbetween::draw::{Flatten, Polyline};
use inbetween::{CubicBez, Curve};
fn main() {
    let tol: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(0.01);
    let curves: Vec<CubicBez<DVec2>> = inbetween_bench::box_cubics(2_000, 42)
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let mut out = Polyline {
        points: Vec::with_capacity(1 << 16),
        params: Vec::with_capacity(1 << 16),
    };
    let mut n = 0;
    for c in &curves {
        out.points.clear();
        out.params.clear();
        out.points.push(c.eval(0.0));
        out.params.push(0.0);
        c.flatten_into(tol, 0.0, 1.0, &mut out);
        n += out.points.len() - 1;
    }
    println!("{n} segments");
}
