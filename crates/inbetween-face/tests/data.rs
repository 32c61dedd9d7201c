//! The real data: the ICT head as OBJ poses and as a GLB with 53 sparse morph targets,
//! and the Khronos morph test models.

use std::path::{Path, PathBuf};

use glam::Vec3;
use inbetween_face::gltf_io::read_gltf;
use inbetween_face::obj::read_obj;
use inbetween_face::{Blendshapes, Error, Evaluator, Layout};

fn data(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data").join(path)
}

#[test]
fn the_ict_head_corresponds_between_obj_and_glb() {
    let neutral = read_obj(&data("ict-facekit/obj/generic_neutral_mesh.obj")).unwrap();
    let jaw = read_obj(&data("ict-facekit/obj/jawOpen.obj")).unwrap();
    assert_eq!(neutral.positions().len(), 26_719);
    neutral.corresponds(&jaw).unwrap();
    let model = read_gltf(&data("ict-facekit/ict_face_arkit53.glb")).unwrap();
    assert_eq!(model.targets.len(), 53);
    assert_eq!(model.mesh.positions().len(), 26_719);
    assert_eq!(model.mesh.triangles().len(), 52_220);
    // GLB vertex i is OBJ vertex i: the base is the neutral OBJ, and base + jawOpen is
    // the jawOpen OBJ (to the 1e-4 cm the GLB's sparse targets drop).
    let worst_base = model
        .mesh
        .positions()
        .iter()
        .zip(neutral.positions())
        .map(|(a, b)| a.distance(*b))
        .fold(0.0f32, f32::max);
    assert!(worst_base < 1e-5, "{worst_base}");
    let shapes = Blendshapes::from_morph_model(&model).unwrap();
    let mut w = vec![0.0; 53];
    w[shapes.index("jawOpen").unwrap()] = 1.0;
    let posed = shapes.evaluate(&w).unwrap();
    let worst = posed
        .iter()
        .zip(jaw.positions())
        .map(|(a, b)| a.distance(*b))
        .fold(0.0f32, f32::max);
    assert!(worst < 2e-4, "jawOpen differs from its OBJ by {worst} cm");
    // The OBJ triangulation (fans of quads) and the GLB's agree as well.
    assert_eq!(neutral.triangles().len(), model.mesh.triangles().len());
    // The demo animation: 8 keys, smile at t = 1.
    let anim = &model.animations[0];
    assert_eq!(anim.name, "demo_expressions");
    let at_one = anim.sample(1.0);
    assert_eq!(at_one[shapes.index("mouthSmile_L").unwrap()], 1.0);
    assert_eq!(at_one[shapes.index("cheekSquint_L").unwrap()], 0.5);
    assert_eq!(anim.sample(1.5)[shapes.index("mouthSmile_L").unwrap()], 0.5);
}

#[test]
fn every_layout_matches_the_reference_evaluation() {
    let model = read_gltf(&data("ict-facekit/ict_face_arkit53.glb")).unwrap();
    let shapes = Blendshapes::from_morph_model(&model).unwrap();
    let weights: Vec<f32> = (0..53).map(|k| (k * 37 % 11) as f32 / 10.0).collect();
    let reference = shapes.evaluate(&weights).unwrap();
    let c = shapes.coefficients(&weights).unwrap();
    for layout in [Layout::Dense, Layout::Half, Layout::Quantized, Layout::Sparse] {
        let eval = Evaluator::new(&shapes, layout);
        let got = eval.evaluate(&c);
        let worst = got
            .iter()
            .zip(&reference)
            .map(|(a, b)| (*a - *b).abs().max_element())
            .fold(0.0f32, f32::max);
        // Rounding of the sums (53 terms of up to ~4 cm) plus the layout's own bound.
        let bound = eval.error_bound(&c) + 2e-5;
        assert!(worst <= bound, "{layout:?}: {worst} over {bound}");
        if matches!(layout, Layout::Half | Layout::Quantized) {
            assert!(eval.error_bound(&c) > 0.0);
        }
        eprintln!(
            "{layout:?}: worst {worst:.2e} cm, bound {bound:.2e}, {} bytes",
            eval.bytes_per_frame(&c)
        );
    }
}

#[test]
fn khronos_morph_models_load() {
    // SimpleMorph: one triangle, two targets, default weights 0.5/0.5.
    let simple = read_gltf(&data("khronos/SimpleMorph.gltf")).unwrap();
    assert_eq!(simple.mesh.positions().len(), 3);
    assert_eq!(simple.targets.len(), 2);
    assert_eq!(simple.default_weights, vec![0.5, 0.5]);
    assert_eq!(simple.animations.len(), 1);
    // Two primitives with one target each, merged into one mesh and one target.
    let prims = read_gltf(&data("khronos/MorphPrimitivesTest.glb")).unwrap();
    assert_eq!(prims.mesh.positions().len(), 30);
    assert_eq!(prims.targets.len(), 1);
    assert_eq!(prims.default_weights, vec![0.5]);
    let cube = read_gltf(&data("khronos/AnimatedMorphCube.gltf")).unwrap();
    let names: Vec<&str> = cube.targets.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["thin", "angle"]);
    let (t0, t1) = cube.animations[0].span();
    assert!(t0 >= 0.0 && (t1 - 4.2).abs() < 0.05, "{t0}..{t1}");
}

#[test]
fn bad_files_give_errors_naming_file_and_element() {
    let dir = std::env::temp_dir().join(format!("inbetween-face-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A truncated OBJ: the last face names vertices that were cut off.
    let text = std::fs::read_to_string(data("mediapipe/canonical_face_model.obj")).unwrap();
    let cut: String = text
        .lines()
        .filter(|l| !l.starts_with("v ") || l.len() % 7 != 0)
        .collect::<Vec<_>>()
        .join("\n");
    let path = dir.join("cut.obj");
    std::fs::write(&path, &cut).unwrap();
    match read_obj(&path) {
        Err(Error::Obj { file, line, message }) => {
            assert_eq!(file, "cut");
            assert!(line > 0 && message.contains("outside"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    // NaN and a bad number.
    for (text, want) in [
        ("v 0 0 nan\n", "not finite"),
        ("v 0 0 x\n", "not a number"),
        ("v 0 0\n", "2 coordinates"),
    ] {
        let err = inbetween_face::obj::parse_obj("t", text).unwrap_err().to_string();
        assert!(err.contains(want) && err.starts_with("t: line 1"), "{err}");
    }
    // A truncated GLB.
    let glb = std::fs::read(data("khronos/MorphPrimitivesTest.glb")).unwrap();
    let path = dir.join("cut.glb");
    std::fs::write(&path, &glb[..glb.len() / 2]).unwrap();
    let err = read_gltf(&path).unwrap_err();
    assert!(matches!(err, Error::Gltf { .. }), "{err}");
    assert!(err.to_string().contains("cut.glb"), "{err}");
    // A GLB header declaring fewer bytes than itself (found by the fuzzer: the gltf
    // crate's reader would overflow).
    let mut bad = glb[..64].to_vec();
    bad[8..12].copy_from_slice(&3u32.to_le_bytes());
    let err = inbetween_face::gltf_io::parse_gltf("bad.glb", "bad", &bad, None).unwrap_err();
    assert!(err.to_string().contains("less than the header"), "{err}");
    // Meshes that do not correspond: MediaPipe's face against the ICT head.
    let mp = read_obj(&data("mediapipe/canonical_face_model.obj")).unwrap();
    assert_eq!(mp.positions().len(), 468);
    let small = inbetween_face::Mesh::new("small", vec![Vec3::ZERO; 3], vec![[0, 1, 2]]).unwrap();
    let err = mp.corresponds(&small).unwrap_err().to_string();
    assert_eq!(
        err,
        "small does not correspond to canonical_face_model: 3 vertices, not 468"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn masks_painted_as_vertex_attributes_round_trip_through_glb() {
    use inbetween_face::Mask;
    use inbetween_face::gltf_io::{glb_bytes, parse_gltf};
    let model = read_gltf(&data("ict-facekit/ict_face_arkit53.glb")).unwrap();
    let upper = Mask::plane("upper", &model.mesh, Vec3::new(0.0, 1.5, 0.0), Vec3::Y, 3.0).unwrap();
    let bytes = glb_bytes(
        &model.mesh,
        &model.targets[..2],
        &[("_MASK".into(), upper.values().to_vec())],
        None,
        "test",
    )
    .unwrap();
    let back = parse_gltf("painted.glb", "painted", &bytes, None).unwrap();
    let painted = Mask::from_attribute(&back, "_MASK").unwrap();
    assert_eq!(painted.values(), upper.values());
    assert_eq!(back.targets[1].1, model.targets[1].1);
    assert!(matches!(
        Mask::from_attribute(&back, "_NOPE"),
        Err(Error::UnknownName { .. })
    ));
    // Only custom (underscore) names, with one finite value per vertex.
    assert!(
        glb_bytes(
            &model.mesh,
            &[],
            &[("MASK".into(), upper.values().to_vec())],
            None,
            "t"
        )
        .is_err()
    );
    assert!(glb_bytes(&model.mesh, &[], &[("_M".into(), vec![0.5; 3])], None, "t").is_err());
}
