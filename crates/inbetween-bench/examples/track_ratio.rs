//! The cost of Bezier-handle segments (with the time solve) against Hermite
//! (Catmull-Rom) segments on the tracks benchmark's 1,000 keys, robust to a noisy
//! machine: both passes alternate for many rounds and the fastest round of each counts.
//!
//! `cargo run --release -p inbetween-bench --example track_ratio [rounds]`

use std::hint::black_box;
use std::time::Instant;

use inbetween_anim::{HandleType, Interpolation};
use inbetween_bench::{SplitMix64, keyed_track, sample_times, track_keys};

fn main() {
    let rounds: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(40);
    let mut rng = SplitMix64(23);
    let (times, values) = track_keys(1_000, &mut rng);
    let track = |mode, handles| keyed_track(&times, &values, mode, handles);
    let hermite = track(Interpolation::CatmullRom { tension: 0.0 }, HandleType::Free);
    let start = Instant::now();
    let bezier = track(Interpolation::Bezier, HandleType::Auto);
    let build = start.elapsed().as_secs_f64() * 1e3;
    let (lo, hi) = (times[1], times[times.len() - 2]);
    let n = 1_000_000;
    let (sorted, shuffled) = sample_times(lo, hi, n, &mut rng);
    let time = |f: &dyn Fn() -> f32| {
        let start = Instant::now();
        black_box(f());
        start.elapsed().as_secs_f64() * 1e9 / n as f64
    };
    let mut best = [f64::INFINITY; 4];
    for _ in 0..rounds {
        let runs: [&dyn Fn() -> f32; 4] = [
            &|| {
                let mut c = hermite.cursor();
                sorted.iter().map(|&t| c.sample(t)).sum()
            },
            &|| {
                let mut c = bezier.cursor();
                sorted.iter().map(|&t| c.sample(t)).sum()
            },
            &|| shuffled.iter().map(|&t| hermite.sample(t)).sum(),
            &|| shuffled.iter().map(|&t| bezier.sample(t)).sum(),
        ];
        for (b, run) in best.iter_mut().zip(runs) {
            *b = b.min(time(run));
        }
    }
    println!("building the 1,000-key Bezier track: {build:.2} ms");
    println!("fastest of {rounds} rounds, ns per sample:");
    println!(
        "in order:     Hermite {:.2}, Bezier {:.2}: {:.2}x",
        best[0],
        best[1],
        best[1] / best[0]
    );
    println!(
        "random order: Hermite {:.2}, Bezier {:.2}: {:.2}x",
        best[2],
        best[3],
        best[3] / best[2]
    );
}
