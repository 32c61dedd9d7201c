//! Blendshapes, regions, rig controls, PCA and direct manipulation on the real ICT head.

use std::path::Path;
use std::sync::OnceLock;

use glam::Vec3;
use inbetween_face::gltf_io::{MorphModel, read_gltf};
use inbetween_face::manipulate::{Drag, Settings, solve};
use inbetween_face::{Blendshapes, Error, Mask, Mesh, Pca, Rig, WeightPolicy};

fn head() -> &'static MorphModel {
    static HEAD: OnceLock<MorphModel> = OnceLock::new();
    HEAD.get_or_init(|| {
        read_gltf(&Path::new(env!("CARGO_MANIFEST_DIR")).join("data/ict-facekit/ict_face_arkit53.glb"))
            .unwrap()
    })
}

fn shapes() -> Blendshapes {
    Blendshapes::from_morph_model(head()).unwrap()
}

fn weights(model: &Blendshapes, set: &[(&str, f32)]) -> Vec<f32> {
    model.weights_of(set).unwrap()
}

fn triangle() -> Mesh {
    Mesh::new("tri", vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![[0, 1, 2]]).unwrap()
}

#[test]
fn inbetweens_correctives_and_policies() {
    let mut m = Blendshapes::new(triangle());
    m.add_delta("a", vec![Vec3::X; 3]).unwrap();
    m.add_delta("b", vec![Vec3::Y; 3]).unwrap();
    m.add_inbetween("a", 0.25, vec![Vec3::new(0.5, 0.0, 0.5); 3])
        .unwrap();
    m.add_inbetween("a", 0.5, vec![Vec3::new(0.75, 0.0, 0.25); 3])
        .unwrap();
    m.add_corrective("a+b", &["a", "b"], vec![Vec3::Z; 3]).unwrap();
    // Piecewise linear through (0, 0), (0.25, Δ.25), (0.5, Δ.5), (1, Δ), extended past 1.
    let at = |w: [f32; 2]| m.evaluate(&w).unwrap()[0];
    let close = |a: Vec3, b: Vec3| (a - b).length() < 1e-6;
    assert!(close(at([0.125, 0.0]), Vec3::new(0.25, 0.0, 0.25)));
    assert!(close(at([0.25, 0.0]), Vec3::new(0.5, 0.0, 0.5)));
    assert!(close(at([0.375, 0.0]), Vec3::new(0.625, 0.0, 0.375)));
    assert!(close(at([0.75, 0.0]), Vec3::new(0.875, 0.0, 0.125)));
    assert!(close(at([1.0, 0.0]), Vec3::X));
    assert!(close(at([1.5, 0.0]), Vec3::new(1.25, 0.0, -0.25)));
    assert!(close(at([-0.25, 0.0]), Vec3::new(-0.5, 0.0, -0.5)));
    // The corrective adds Δ·w_a·w_b.
    let both = at([1.0, 0.5]);
    assert!(close(both, Vec3::new(1.0, 0.5, 0.5)), "{both}");
    // Policies.
    let clamped = m.clone().with_policy(WeightPolicy::Clamp(0.0, 1.0));
    assert!(close(clamped.evaluate(&[1.5, 0.0]).unwrap()[0], Vec3::X));
    let strict = m.clone().with_policy(WeightPolicy::Reject(0.0, 1.0));
    let err = strict.evaluate(&[1.5, 0.0]).unwrap_err();
    assert_eq!(err.to_string(), "weight of a = 1.5 is outside 0..=1");
    // Bad input.
    assert!(matches!(m.evaluate(&[0.0]), Err(Error::Mismatch { .. })));
    assert!(m.evaluate(&[f32::NAN, 0.0]).is_err());
    assert!(matches!(
        m.add_delta("c", vec![Vec3::X; 2]),
        Err(Error::Mismatch { .. })
    ));
    assert!(matches!(
        m.add_delta("c", vec![Vec3::NAN; 3]),
        Err(Error::NonFinite { vertex: 0, .. })
    ));
    assert!(m.add_delta("a", vec![Vec3::X; 3]).is_err());
    assert!(m.add_inbetween("a", 0.5, vec![Vec3::X; 3]).is_err());
    assert!(matches!(
        m.add_corrective("x", &["nope"], vec![Vec3::X; 3]),
        Err(Error::UnknownName { .. })
    ));
    // Absolute targets must correspond.
    let other = Mesh::new("quad", vec![Vec3::ZERO; 4], vec![[0, 1, 2], [0, 2, 3]]).unwrap();
    assert!(matches!(m.add_target("q", &other), Err(Error::Mismatch { .. })));
}

/// The seam measure of a blend: the largest strain of an edge, how far its length leaves
/// the range of its lengths in the two poses blended, relative to that length.
fn seam(mesh: &Mesh, blend: &[Vec3], a: &[Vec3], b: &[Vec3]) -> f32 {
    let mut worst = 0.0f32;
    for t in mesh.triangles() {
        for (i, j) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let (i, j) = (i as usize, j as usize);
            let len = |p: &[Vec3]| p[i].distance(p[j]);
            let (la, lb, l) = (len(a), len(b), len(blend));
            let out = (l - la.max(lb)).max(la.min(lb) - l).max(0.0);
            worst = worst.max(out / la.min(lb).max(1e-6));
        }
    }
    worst
}

#[test]
fn regional_blends_after_pighin() {
    let model = shapes();
    let mesh = model.neutral();
    let sad = weights(
        &model,
        &[
            ("browInnerUp_L", 1.0),
            ("browInnerUp_R", 1.0),
            ("mouthFrown_L", 1.0),
            ("mouthFrown_R", 1.0),
        ],
    );
    let surprised = weights(
        &model,
        &[
            ("browInnerUp_L", 1.0),
            ("browInnerUp_R", 1.0),
            ("browOuterUp_L", 1.0),
            ("browOuterUp_R", 1.0),
            ("eyeWide_L", 1.0),
            ("eyeWide_R", 1.0),
            ("jawOpen", 0.5),
        ],
    );
    // "Worried": the global half-and-half blend is the blend of the two poses.
    let worried_w: Vec<f32> = sad.iter().zip(&surprised).map(|(a, b)| 0.5 * (a + b)).collect();
    let worried = model.evaluate(&worried_w).unwrap();
    let (p_sad, p_sur) = (model.evaluate(&sad).unwrap(), model.evaluate(&surprised).unwrap());
    for i in (0..worried.len()).step_by(97) {
        assert!((worried[i] - (p_sad[i] + p_sur[i]) * 0.5).length() < 1e-4);
    }
    // "Fake smile": the upper face neutral, the lower face smiling, split at y = 1.5 cm
    // with a 3 cm smooth ramp.
    let smile = weights(
        &model,
        &[
            ("mouthSmile_L", 1.0),
            ("mouthSmile_R", 1.0),
            ("cheekSquint_L", 0.5),
            ("cheekSquint_R", 0.5),
        ],
    );
    let neutral_w = vec![0.0; model.len()];
    let upper = Mask::plane("upper face", mesh, Vec3::new(0.0, 1.5, 0.0), Vec3::Y, 3.0).unwrap();
    let fake = upper.blend_weights(&model, &neutral_w, &smile).unwrap();
    let p_smile = model.evaluate(&smile).unwrap();
    for (i, p) in mesh.positions().iter().enumerate() {
        if p.y > 3.0 {
            assert_eq!(fake[i], mesh.positions()[i], "vertex {i} above the ramp moved");
        }
        if p.y < 0.0 {
            assert!(
                (fake[i] - p_smile[i]).length() < 1e-6,
                "vertex {i} below the ramp is not the smile"
            );
        }
    }
    // No seam: with the ramp, edges strain by a bounded share; a hard split tears the
    // edges that cross it.
    let smooth = seam(mesh, &fake, mesh.positions(), &p_smile);
    let hard_mask = Mask::plane("hard", mesh, Vec3::new(0.0, 1.5, 0.0), Vec3::Y, 0.0).unwrap();
    let hard = hard_mask.blend_weights(&model, &neutral_w, &smile).unwrap();
    let torn = seam(mesh, &hard, mesh.positions(), &p_smile);
    eprintln!("largest edge strain: smooth {smooth:.3}, hard {torn:.3}");
    assert!(smooth < torn / 4.0, "smooth {smooth}, hard {torn}");
    // Masks: inverted, sphere, painted, and bad ones.
    let lower = upper.inverted();
    assert!(
        upper
            .values()
            .iter()
            .zip(lower.values())
            .all(|(a, b)| (a + b - 1.0).abs() < 1e-6)
    );
    let ball = Mask::sphere("left eye", mesh, mesh.positions()[21_451], 2.0, 1.0).unwrap();
    assert_eq!(ball.values()[21_451], 1.0);
    let painted =
        Mask::from_json("jaw", mesh, r#"{"indices": [0, 5, 7], "values": [1, 0.5, 0.25]}"#).unwrap();
    assert_eq!((painted.values()[5], painted.values()[6]), (0.5, 0.0));
    assert!(matches!(
        Mask::new("short", mesh, vec![0.0; 10]),
        Err(Error::Mismatch { .. })
    ));
    assert!(Mask::new("nan", mesh, vec![f32::NAN; mesh.positions().len()]).is_err());
    assert!(Mask::from_json("bad", mesh, r#"{"indices": [99999999]}"#).is_err());
    assert!(Mask::plane("zero", mesh, Vec3::ZERO, Vec3::ZERO, 1.0).is_err());
    assert!(Mask::vertex_range("face", mesh, 0, 9408).is_ok());
}

#[test]
fn rig_controls_drive_the_arkit_shapes() {
    let model = shapes();
    let rig = Rig::arkit(&model).unwrap();
    assert!(rig.controls().len() >= 15, "{}", rig.controls().len());
    let w = rig
        .weights(&[("jaw open", 0.6), ("smile", 1.0), ("raise left brow", 0.5)])
        .unwrap();
    assert_eq!(w[model.index("jawOpen").unwrap()], 0.6);
    assert_eq!(w[model.index("mouthSmile_L").unwrap()], 1.0);
    assert_eq!(w[model.index("mouthFrown_L").unwrap()], 0.0);
    assert_eq!(w[model.index("browOuterUp_L").unwrap()], 0.5);
    assert!((w[model.index("cheekSquint_L").unwrap()] - 0.5).abs() < 1e-6);
    // Half a smile has not started the squint (its driver eases in from 0.5).
    let half = rig.weights(&[("smile", 0.5)]).unwrap();
    assert_eq!(half[model.index("cheekSquint_L").unwrap()], 0.0);
    let frown = rig.weights(&[("smile", -0.5)]).unwrap();
    assert_eq!(frown[model.index("mouthFrown_R").unwrap()], 0.5);
    assert_eq!(frown[model.index("mouthSmile_R").unwrap()], 0.0);
    // Errors: out of range, unknown control.
    let err = rig.weights(&[("jaw open", 1.5)]).unwrap_err().to_string();
    assert_eq!(err, "control \"jaw open\" = 1.5 is outside 0..=1");
    assert!(matches!(
        rig.weights(&[("wink", 1.0)]),
        Err(Error::UnknownName { .. })
    ));
    // An animation keys controls: the jaw opens along a smooth curve.
    use inbetween_anim::{HandleType, Interpolation, Key, Track};
    let jaw = Track::new(vec![
        Key::new(0.0, 0.0)
            .with_interpolation(Interpolation::Bezier)
            .with_handle_type(HandleType::AutoClamped),
        Key::new(1.0, 1.0)
            .with_interpolation(Interpolation::Bezier)
            .with_handle_type(HandleType::AutoClamped),
        Key::new(2.0, 0.0),
    ])
    .unwrap();
    let at = |t: f32| rig.animate(&[("jaw open", jaw.clone())], t).unwrap()[model.index("jawOpen").unwrap()];
    assert_eq!(at(1.0), 1.0);
    assert!(at(0.25) > 0.0 && at(0.25) < 0.25, "eased in: {}", at(0.25));
}

#[test]
fn pca_of_the_expressions() {
    let model = shapes();
    let neutral = model.neutral().positions();
    // The 53 expressions as poses.
    let poses: Vec<Vec<Vec3>> = model
        .deltas()
        .iter()
        .map(|d| neutral.iter().zip(d).map(|(n, d)| *n + *d).collect())
        .collect();
    let pca = Pca::fit(&poses, None).unwrap();
    // Counts for 80 / 90 / 95 / 99 % of the variance, as measured independently with
    // numpy on the same deltas (data README): 4 / 7 / 11 / 23.
    let counts: Vec<usize> = [0.8, 0.9, 0.95, 0.99]
        .iter()
        .map(|&f| pca.components_for(f))
        .collect();
    assert_eq!(counts, vec![4, 7, 11, 23]);
    // Orthonormal components.
    assert!(
        pca.orthonormality_error() < 1e-9,
        "{}",
        pca.orthonormality_error()
    );
    let c3 = pca.component_coordinates(3);
    assert!((c3.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-9);
    // With every component a pose comes back exactly; the error falls with k.
    let pose = &poses[26];
    let scale = pose.iter().map(|p| p.length() as f64).fold(0.0, f64::max);
    let full = pca.reconstruction_error(pose, pca.len()).unwrap();
    assert!(full.worst / scale < 1e-6, "{full:?}");
    let errors: Vec<f64> = [1, 4, 11, 23, 40]
        .iter()
        .map(|&k| pca.reconstruction_error(pose, k).unwrap().rms)
        .collect();
    assert!(errors.windows(2).all(|w| w[1] <= w[0] + 1e-12), "{errors:?}");
    // The Gram route agrees with the thin SVD of the same data.
    let svd = Pca::fit_thin_svd(&poses, None).unwrap();
    for (a, b) in pca.singular_values().iter().zip(svd.singular_values()).take(40) {
        assert!((a - b).abs() <= 1e-9 * pca.singular_values()[0], "{a} vs {b}");
    }
    // Interpolation in PCA space with all components is the linear in-between.
    let mid = pca.interpolate(&poses[0], &poses[26], 0.5, pca.len()).unwrap();
    let lerp: Vec<Vec3> = poses[0]
        .iter()
        .zip(&poses[26])
        .map(|(a, b)| (*a + *b) * 0.5)
        .collect();
    let worst = mid
        .iter()
        .zip(&lerp)
        .map(|(a, b)| a.distance(*b))
        .fold(0.0f32, f32::max);
    assert!(worst < 1e-4, "{worst}");
    assert!(Pca::fit(&poses[..1], None).is_err());
}

#[test]
fn pca_reconstruction_is_exact_to_1e9() {
    // Small exact-arithmetic friendly data: 6 poses of 40 vertices in f64-representable
    // values; all components reconstruct to 1e-9 relative.
    let poses: Vec<Vec<Vec3>> = (0..6)
        .map(|k| {
            (0..40)
                .map(|i| Vec3::new((i * k % 7) as f32, (i + k) as f32 * 0.5, ((i * i + k) % 5) as f32))
                .collect()
        })
        .collect();
    let pca = Pca::fit(&poses, None).unwrap();
    for pose in &poses {
        let back = pca.reconstruct(&pca.project(pose).unwrap());
        let scale = pose.iter().map(|p| p.length()).fold(0.0, f32::max) as f64;
        let worst = back
            .iter()
            .zip(pose)
            .map(|(a, b)| a.distance(*b) as f64)
            .fold(0.0, f64::max);
        // f32 output of f64 arithmetic: the rounding of the stored pose itself.
        assert!(worst / scale < 1e-7, "{worst}");
        let e = pca.reconstruction_error(pose, pca.len()).unwrap();
        assert!(e.worst / scale < 1e-9, "{e:?}");
    }
}

#[test]
fn dragging_the_mouth_corner_finds_the_smile() {
    let model = shapes();
    let smile = weights(&model, &[("mouthSmile_L", 0.8)]);
    let posed = model.evaluate(&smile).unwrap();
    // The vertex the left smile moves most.
    let d = &model.deltas()[model.index("mouthSmile_L").unwrap()];
    let corner = (0..d.len())
        .max_by(|&a, &b| d[a].length().total_cmp(&d[b].length()))
        .unwrap();
    // Pin a brow vertex (the one browInnerUp_L moves most).
    let brow_d = &model.deltas()[model.index("browInnerUp_L").unwrap()];
    let brow = (0..brow_d.len())
        .max_by(|&a, &b| brow_d[a].length().total_cmp(&brow_d[b].length()))
        .unwrap();
    let settings = Settings {
        pins: vec![brow],
        ..Settings::default()
    };
    let zero = vec![0.0; model.len()];
    let drag = [Drag {
        vertex: corner,
        target: posed[corner],
    }];
    let sol = solve(&model, &zero, &drag, &settings).unwrap();
    eprintln!(
        "residual {} cm, pinned motion {} cm, {} sweeps",
        sol.residual, sol.pinned_motion, sol.sweeps
    );
    assert!(sol.residual < 0.02, "residual {}", sol.residual);
    assert!(
        sol.pinned_motion < 0.01,
        "the pinned brow moved {}",
        sol.pinned_motion
    );
    assert!(sol.weights.iter().all(|w| (0.0..=1.0).contains(w)));
    // Bad input.
    assert!(solve(&model, &zero, &[], &settings).is_err());
    assert!(
        solve(
            &model,
            &zero,
            &[Drag {
                vertex: 10_000_000,
                target: Vec3::ZERO
            }],
            &settings
        )
        .is_err()
    );
    assert!(
        solve(
            &model,
            &zero,
            &[Drag {
                vertex: 0,
                target: Vec3::NAN
            }],
            &settings
        )
        .is_err()
    );
}

/// PCA recovers ICT's identity model: faces sampled as the neutral plus the 10 identity
/// modes with N(0, 1) weights have exactly 10 significant components, and every mode
/// lies in their span.
#[test]
fn pca_recovers_the_ict_identity_modes() {
    let model = read_gltf(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("data/ict-facekit/ict_face_identity_pca10.glb"),
    )
    .unwrap();
    assert_eq!(model.targets.len(), 10);
    assert_eq!(model.targets[0].0, "identity000");
    let neutral = model.mesh.positions();
    // Standard normal weights by Box-Muller from a fixed stream.
    let mut state = 12345u64;
    let mut uniform = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let poses: Vec<Vec<Vec3>> = (0..60)
        .map(|_| {
            let w: Vec<f32> = (0..10)
                .map(|_| ((-2.0 * uniform().ln()).sqrt() * (std::f64::consts::TAU * uniform()).cos()) as f32)
                .collect();
            neutral
                .iter()
                .enumerate()
                .map(|(v, n)| {
                    *n + model
                        .targets
                        .iter()
                        .zip(&w)
                        .map(|((_, d), w)| d[v] * *w)
                        .sum::<Vec3>()
                })
                .collect()
        })
        .collect();
    let pca = Pca::fit(&poses, None).unwrap();
    assert_eq!(
        pca.len(),
        10,
        "singular values {:?}",
        &pca.singular_values()[..12]
    );
    // Every identity mode lies in the span of the 10 components.
    for (name, mode) in &model.targets {
        let m: Vec<f64> = mode
            .iter()
            .flat_map(|p| [p.x as f64, p.y as f64, p.z as f64])
            .collect();
        let norm2: f64 = m.iter().map(|x| x * x).sum();
        let captured: f64 = (0..pca.len())
            .map(|i| {
                pca.component_coordinates(i)
                    .iter()
                    .zip(&m)
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    .powi(2)
            })
            .sum();
        assert!(
            (1.0 - captured / norm2).abs() < 1e-6,
            "{name}: {captured} of {norm2}"
        );
    }
}
