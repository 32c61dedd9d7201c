//! Blendshape evaluation in GB/s against a STREAM-style triad on the same thread count,
//! in one run (the fastest of several repetitions of each), and PCA of 1,000 poses of
//! the 30,000-vertex rig by the Gram matrix and by a dense thin SVD.
//!
//! `cargo run --release -p inbetween-bench --example face_report [--no-pca | --pca-only]`

use std::time::Instant;

use inbetween_bench::{SplitMix64, active_weights, ict_head, production_face, thread_pools, triad};
use inbetween_face::{Evaluator, Layout, Pca};

fn best(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn triad_gbs(pool: &rayon::ThreadPool) -> f64 {
    let n = 64 << 20;
    let (mut a, b, c) = (vec![0.0f32; n], vec![1.0f32; n], vec![2.0f32; n]);
    let t = best(5, || pool.install(|| triad(&mut a, &b, &c, 0.5)));
    (12 * n) as f64 / t / 1e9
}

fn main() {
    let pca = !std::env::args().any(|a| a == "--no-pca");
    let frames = !std::env::args().any(|a| a == "--pca-only");
    let (threads, pools): (Vec<usize>, Vec<rayon::ThreadPool>) = thread_pools().into_iter().unzip();
    let triads: Vec<f64> = pools.iter().map(triad_gbs).collect();
    for (t, g) in threads.iter().zip(&triads) {
        println!("triad, {t} thread(s): {g:.1} GB/s");
    }
    println!("case | layout | threads | ms/frame | GB/s | × triad | max error (cm)");
    let report = |name: &str, eval: &Evaluator, coefficients: &[f32], layout: Layout| {
        let bytes = eval.bytes_per_frame(coefficients) as f64;
        let mut out = vec![0.0f32; 3 * eval.vertices()];
        for ((pool, t), triad) in pools.iter().zip(threads.iter().copied()).zip(&triads) {
            let secs = best(7, || pool.install(|| eval.evaluate_into(coefficients, &mut out)));
            let gbs = bytes / secs / 1e9;
            println!(
                "{name} | {layout:?} | {t} | {:.3} | {gbs:.1} | {:.2} | {:.1e}",
                secs * 1e3,
                gbs / triad,
                eval.error_bound(coefficients)
            );
        }
    };
    let head = ict_head();
    for (label, every) in if frames {
        &[("ICT head, 53 active", 1), ("ICT head, 5 active", 11)][..]
    } else {
        &[][..]
    } {
        let every = *every;
        let c = head
            .coefficients(&active_weights(head.len(), every))
            .expect("valid");
        for layout in [Layout::Dense, Layout::Sparse] {
            report(label, &Evaluator::new(&head, layout), &c, layout);
        }
    }
    let (neutral, deltas) = production_face(30_000, 946, 9);
    for layout in if frames {
        &[Layout::Dense, Layout::Half, Layout::Quantized, Layout::Sparse][..]
    } else {
        &[][..]
    } {
        let layout = *layout;
        let eval = Evaluator::from_deltas(&neutral, &deltas, layout);
        for (label, every) in [("946 shapes, all active", 1), ("946 shapes, 10% active", 10)] {
            report(label, &eval, &active_weights(deltas.len(), every), layout);
        }
    }
    if pca {
        // 1,000 poses: each the neutral plus five random shapes at random weights.
        let mut rng = SplitMix64(17);
        let poses: Vec<Vec<glam::Vec3>> = (0..1_000)
            .map(|_| {
                let mut p = neutral.clone();
                for _ in 0..5 {
                    let k = (rng.next_u64() % deltas.len() as u64) as usize;
                    let w = (rng.unit() as f32 + 1.0) * 0.5;
                    for (x, d) in p.iter_mut().zip(&deltas[k]) {
                        *x += *d * w;
                    }
                }
                p
            })
            .collect();
        let start = Instant::now();
        let gram = Pca::fit(&poses, Some(100)).expect("PCA");
        let gram_time = start.elapsed().as_secs_f64();
        println!("PCA of 1,000 × 90,000 by the Gram matrix (100 components kept): {gram_time:.2} s");
        let start = Instant::now();
        let svd = Pca::fit_thin_svd(&poses, Some(100)).expect("SVD");
        let svd_time = start.elapsed().as_secs_f64();
        let worst = gram
            .singular_values()
            .iter()
            .zip(svd.singular_values())
            .take(100)
            .map(|(a, b)| (a - b).abs() / svd.singular_values()[0])
            .fold(0.0, f64::max);
        println!(
            "PCA by a dense thin SVD of the same matrix: {svd_time:.2} s ({:.1}× the Gram route); top 100 singular values agree to {worst:.1e} of the largest",
            svd_time / gram_time
        );
        println!("components for 95 %: {}", gram.components_for(0.95));
    }
}
