//! Blendshape evaluation against the machine's memory bandwidth: a STREAM-style triad
//! with the same thread count in the same run, then the real ICT head (53 shapes, all
//! and 5 active) and a production-scale rig (30,000 vertices, 946 shapes synthesised
//! from the real ones; all and 10 % active) in the dense, half, quantised and sparse
//! layouts, on one thread and on all of them.
//!
//! `cargo bench -p inbetween-bench --bench face`
//!
//! Criterion reports time per frame; `face_report` turns the same cases into GB/s and
//! the ratio to the triad.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use inbetween_bench::{active_weights, ict_head, production_face, thread_pools, triad};
use inbetween_face::{Evaluator, Layout};

/// Floats per triad array: 3 × 256 MB, beyond the caches.
const TRIAD: usize = 64 << 20;

fn bench_face(c: &mut Criterion) {
    let (threads, pools): (Vec<usize>, Vec<rayon::ThreadPool>) = thread_pools().into_iter().unzip();
    let mut g = c.benchmark_group("face");
    g.sample_size(10);
    let (mut a, b, cc) = (vec![0.0f32; TRIAD], vec![1.0f32; TRIAD], vec![2.0f32; TRIAD]);
    for (pool, t) in pools.iter().zip(threads.iter().copied()) {
        g.bench_function(format!("triad {t} thread(s), 768 MB"), |bench| {
            bench.iter(|| pool.install(|| triad(&mut a, &b, &cc, 0.5)))
        });
    }
    drop((a, b, cc));
    let head = ict_head();
    let n = head.neutral().positions().len();
    for (label, every) in [("53 active", 1), ("5 active", 11)] {
        let w = active_weights(head.len(), every);
        let coefficients = head.coefficients(&w).expect("valid");
        for layout in [Layout::Dense, Layout::Sparse] {
            let eval = Evaluator::new(&head, layout);
            let mut out = vec![0.0f32; 3 * n];
            for (pool, t) in pools.iter().zip(threads.iter().copied()) {
                g.bench_function(format!("ICT head, {label}, {layout:?}, {t} thread(s)"), |bench| {
                    bench.iter(|| pool.install(|| eval.evaluate_into(black_box(&coefficients), &mut out)))
                });
            }
        }
    }
    let (neutral, deltas) = production_face(30_000, 946, 9);
    for layout in [Layout::Dense, Layout::Half, Layout::Quantized, Layout::Sparse] {
        let eval = Evaluator::from_deltas(&neutral, &deltas, layout);
        let mut out = vec![0.0f32; 3 * neutral.len()];
        for (label, every) in [("all 946 active", 1), ("10% active", 10)] {
            let coefficients = active_weights(deltas.len(), every);
            for (pool, t) in pools.iter().zip(threads.iter().copied()) {
                g.bench_function(
                    format!("946 shapes, {label}, {layout:?}, {t} thread(s)"),
                    |bench| {
                        bench.iter(|| pool.install(|| eval.evaluate_into(black_box(&coefficients), &mut out)))
                    },
                );
            }
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = bench_face
}
criterion_main!(benches);
