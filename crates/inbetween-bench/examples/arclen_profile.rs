//! Arc length of 2,000 random cubics at an accuracy (default 1e-6) for a number of rounds
//! (default 1), ours and kurbo's alternately, printing the fastest round of each in ns
//! per curve; for profilers such as callgrind or perf (`kurbo` as a third argument skips
//! ours): `valgrind --tool=callgrind target/release/examples/arclen_profile 1e-9`.
use glam::DVec2;
use inbetween::CubicBez;
use inbetween::measure::ArcLength;
use kurbo::ParamCurveArclen;
use std::hint::black_box;
use std::time::Instant;
fn main() {
    let mut args = std::env::args().skip(1);
    let acc: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(1e-6);
    let rounds: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let only_kurbo = args.next().is_some_and(|a| a == "kurbo");
    let raw = inbetween_bench::box_cubics(2_000, 42);
    let ours: Vec<CubicBez<DVec2>> = raw
        .iter()
        .map(|p| CubicBez::new(p[0], p[1], p[2], p[3]))
        .collect();
    let pt = |p: DVec2| kurbo::Point::new(p.x, p.y);
    let theirs: Vec<kurbo::CubicBez> = raw
        .iter()
        .map(|p| kurbo::CubicBez::new(pt(p[0]), pt(p[1]), pt(p[2]), pt(p[3])))
        .collect();
    let (mut best_ours, mut best_kurbo) = (f64::INFINITY, f64::INFINITY);
    let (mut total_ours, mut total_kurbo) = (0.0, 0.0);
    for _ in 0..rounds {
        if !only_kurbo {
            let start = Instant::now();
            total_ours = black_box(ours.iter().map(|c| c.arclen(acc)).sum::<f64>());
            best_ours = best_ours.min(start.elapsed().as_secs_f64());
        }
        let start = Instant::now();
        total_kurbo = black_box(theirs.iter().map(|c| c.arclen(acc)).sum::<f64>());
        best_kurbo = best_kurbo.min(start.elapsed().as_secs_f64());
    }
    let per = |t: f64| t / ours.len() as f64 * 1e9;
    println!(
        "total length: ours {total_ours}, kurbo {total_kurbo}; fastest round: ours {:.1} ns, kurbo {:.1} ns per curve ({:.2}x)",
        per(best_ours),
        per(best_kurbo),
        best_ours / best_kurbo
    );
}
