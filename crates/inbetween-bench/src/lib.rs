//! Shared inputs for the benchmarks: deterministic random cubics.
//!
//! The generator is SplitMix64, so every run (and every library in one run) sees the
//! same curves.

use glam::DVec2;
use inbetween_anim::{HandleType, Interpolation, Key, Track};

/// SplitMix64: a tiny, well-mixed deterministic generator.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[-1, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// `n` random 2-D cubic Bezier control polygons with coordinates in `[-100, 100)`.
pub fn random_cubics(n: usize, seed: u64) -> Vec<[DVec2; 4]> {
    let mut rng = SplitMix64(seed);
    (0..n)
        .map(|_| std::array::from_fn(|_| DVec2::new(rng.unit() * 100.0, rng.unit() * 100.0)))
        .collect()
}

/// `n` random 2-D cubics in a 1000-unit box: control points anywhere in the box, so
/// loops, cusps and S-curves all occur.
pub fn box_cubics(n: usize, seed: u64) -> Vec<[DVec2; 4]> {
    random_cubics(n, seed)
        .into_iter()
        .map(|c| c.map(|p| (p + DVec2::splat(100.0)) * 5.0))
        .collect()
}

/// The glyph outlines of a pangram in DejaVu Sans at 1000 units per em, as cubics
/// (lines and quadratics elevated exactly).
pub fn glyph_cubics() -> Vec<[DVec2; 4]> {
    use inbetween_io::outline::{DEJAVU_SANS, text_outlines};
    let glyphs = text_outlines(
        DEJAVU_SANS,
        "Sphinx of black quartz, judge my vow",
        1000.0,
        "DejaVuSans.ttf",
    )
    .unwrap();
    let mut out = Vec::new();
    for piece in glyphs.iter().flatten().flat_map(|c| c.pieces.iter()) {
        let p = piece.points();
        let cubic = match p.len() {
            2 => inbetween::QuadBez::new(p[0], (p[0] + p[1]) * 0.5, p[1]).elevate(),
            3 => inbetween::QuadBez::new(p[0], p[1], p[2]).elevate(),
            _ => inbetween::CubicBez::new(p[0], p[1], p[2], p[3]),
        };
        if cubic.p0 != cubic.p3 || cubic.p1 != cubic.p0 {
            out.push(cubic.points());
        }
    }
    out
}

/// The tracks benchmark's keys: `n` key times with gaps in `[0.1, 2.1)` and values in
/// `[-10, 10)`, drawn from `rng` (which then goes on to shuffle the sample times).
pub fn track_keys(n: usize, rng: &mut SplitMix64) -> (Vec<f32>, Vec<f32>) {
    let mut t = 0.0f32;
    let times = (0..n)
        .map(|_| {
            t += 0.1 + (rng.unit() as f32 + 1.0);
            t
        })
        .collect();
    let values = (0..n).map(|_| rng.unit() as f32 * 10.0).collect();
    (times, values)
}

/// A track through `times` and `values`, every key with `mode` and `handles`.
pub fn keyed_track(times: &[f32], values: &[f32], mode: Interpolation, handles: HandleType) -> Track<f32> {
    let keys = times
        .iter()
        .zip(values)
        .map(|(&t, &v)| {
            Key::new(t, v)
                .with_interpolation(mode.clone())
                .with_handle_type(handles)
        })
        .collect();
    Track::new(keys).expect("the benchmark keys are valid")
}

/// `n` evenly spaced sample times from `lo` towards `hi`, in order and shuffled
/// (Fisher-Yates, drawing from `rng`).
pub fn sample_times(lo: f32, hi: f32, n: usize, rng: &mut SplitMix64) -> (Vec<f32>, Vec<f32>) {
    let step = (hi - lo) / n as f32;
    let sorted: Vec<f32> = (0..n).map(|i| lo + step * i as f32).collect();
    let mut shuffled = sorted.clone();
    for i in (1..shuffled.len()).rev() {
        let j = (rng.next_u64() % (i as u64 + 1)) as usize;
        shuffled.swap(i, j);
    }
    (sorted, shuffled)
}

/// The ICT head (26,719 vertices, 53 expression shapes) from the face crate's data.
pub fn ict_head() -> inbetween_face::Blendshapes {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../inbetween-face/data/ict-facekit/ict_face_arkit53.glb");
    let model = inbetween_face::gltf_io::read_gltf(&path).expect("the ICT head is in the face crate's data");
    inbetween_face::Blendshapes::from_morph_model(&model).expect("its targets fit")
}

/// A production-scale rig synthesised from the real head: `vertices` vertices (the
/// head's, then copies of its first vertices shifted sideways by 30 cm) and `shapes`
/// delta shapes, each `a·Δᵢ + b·Δⱼ` of two real expressions with random `a, b ∈ [0.5,
/// 1)` (so each moves the union of the two supports, like real shapes, sparse).
pub fn production_face(vertices: usize, shapes: usize, seed: u64) -> (Vec<glam::Vec3>, Vec<Vec<glam::Vec3>>) {
    let head = ict_head();
    let n0 = head.neutral().positions().len();
    let at = |v: usize| v % n0;
    let shift = |v: usize| glam::Vec3::new(30.0 * (v / n0) as f32, 0.0, 0.0);
    let neutral = (0..vertices)
        .map(|v| head.neutral().positions()[at(v)] + shift(v))
        .collect();
    let real = head.deltas();
    let mut rng = SplitMix64(seed);
    let deltas = (0..shapes)
        .map(|k| {
            let (i, j) = (k % real.len(), (rng.next_u64() % real.len() as u64) as usize);
            let (a, b) = (0.75 + 0.25 * rng.unit() as f32, 0.75 + 0.25 * rng.unit() as f32);
            (0..vertices)
                .map(|v| real[i][at(v)] * a + real[j][at(v)] * b)
                .collect()
        })
        .collect();
    (neutral, deltas)
}

/// Blendshape weights for the face benchmarks: every `every`-th of `count` shapes
/// active at a weight in `[0.1, 1)`, the others 0.
pub fn active_weights(count: usize, every: usize) -> Vec<f32> {
    let mut rng = SplitMix64(5);
    (0..count)
        .map(|k| {
            if k % every == 0 {
                0.1 + 0.9 * (rng.unit() as f32 * 0.5 + 0.5)
            } else {
                0.0
            }
        })
        .collect()
}

/// The STREAM triad `a = b + s·c` over rayon's current pool (12 bytes per element
/// moved).
pub fn triad(a: &mut [f32], b: &[f32], c: &[f32], s: f32) {
    use rayon::prelude::*;
    a.par_chunks_mut(1 << 16)
        .zip(b.par_chunks(1 << 16))
        .zip(c.par_chunks(1 << 16))
        .for_each(|((a, b), c)| {
            for i in 0..a.len() {
                a[i] = b[i] + s * c[i];
            }
        });
}

/// Thread pools of one thread and of all of them, with their sizes (the face
/// benchmarks measure both).
pub fn thread_pools() -> Vec<(usize, rayon::ThreadPool)> {
    [1, rayon::current_num_threads()]
        .into_iter()
        .map(|t| {
            (
                t,
                rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build()
                    .expect("a pool"),
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_in_range() {
        let a = random_cubics(100, 7);
        assert_eq!(a, random_cubics(100, 7));
        assert!(a.iter().flatten().all(|p| p.abs().max_element() <= 100.0));
        assert_ne!(a, random_cubics(100, 8));
    }
}
