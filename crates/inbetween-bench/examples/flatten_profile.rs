//! Flattens 2,000 random cubics at tolerance 0.01 (for profilers such as callgrind).
use glam::DVec2;
use inbetween::{CubicBez, draw};
fn main() {
    let curves: Vec<CubicBez<DVec2>> = inbetween_bench::box_cubics(2_000, 42)
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let n: usize = curves.iter().map(|c| draw::flatten(c, 0.01).segments()).sum();
    println!("{n} segments");
}
