//! Arc length of 2,000 random cubics at an accuracy (default 1e-6), for profilers such
//! as callgrind: `valgrind --tool=callgrind target/release/examples/arclen_profile 1e-9`.
use glam::DVec2;
use inbetween::CubicBez;
use inbetween::measure::ArcLength;
fn main() {
    let acc: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1e-6);
    let curves: Vec<CubicBez<DVec2>> = inbetween_bench::box_cubics(2_000, 42)
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let total: f64 = curves.iter().map(|c| c.arclen(acc)).sum();
    println!("{total}");
}
