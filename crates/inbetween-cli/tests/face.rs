//! `inbetween face`: blend, PCA and bake on the embedded ICT head.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_inbetween"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("inbetween-face-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn blend_writes_obj_and_png() {
    let obj = temp("smile.obj");
    let o = run(&[
        "face",
        "blend",
        "--controls",
        "smile=1,jaw open=0.3",
        "-o",
        obj.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&obj).unwrap();
    assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), 26_719);
    assert_eq!(text.lines().filter(|l| l.starts_with("f ")).count(), 52_220);
    assert!(
        text.contains("ICT-FaceKit"),
        "the licence notice travels with the pose"
    );
    // The OBJ reads back as a pose of the head.
    let back = inbetween_face::obj::read_obj(&obj).unwrap();
    assert_eq!(back.positions().len(), 26_719);
    // A regional blend to PNG.
    let png = temp("fake-smile.png");
    let o = run(&[
        "face",
        "blend",
        "--weights",
        "mouthSmile_L=1,mouthSmile_R=1",
        "--plane",
        "0,1.5,0,0,1,0,3",
        "--inside",
        "",
        "--shading",
        "flat",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
}

#[test]
fn pca_reports_the_counts() {
    let o = run(&["face", "pca", "--show", "3"]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("components for 95%: 11"), "{out}");
    assert!(out.contains("53 poses of 26719 vertices"), "{out}");
}

#[test]
fn bake_writes_one_obj_per_frame() {
    let dir = temp("bake");
    let o = run(&["face", "bake", "--rate", "2", "-o", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // demo_expressions runs 0..7 s: 15 frames at 2 per second.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 15);
    // Keyed controls.
    let controls = temp("controls.json");
    std::fs::write(
        &controls,
        r#"{"jaw open": {"keys": [{"time": 0, "value": 0, "interpolation": "bezier", "handles": "auto_clamped"}, {"time": 1, "value": 1}]}}"#,
    )
    .unwrap();
    let dir2 = temp("bake2");
    let o = run(&[
        "face",
        "bake",
        "--controls",
        controls.to_str().unwrap(),
        "--rate",
        "4",
        "-o",
        dir2.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_dir(&dir2).unwrap().count(), 5);
}

#[test]
fn bake_to_glb_round_trips() {
    let glb = temp("baked.glb");
    let o = run(&["face", "bake", "--rate", "3", "-o", glb.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let back = inbetween_face::gltf_io::read_gltf(&glb).unwrap();
    assert_eq!(back.targets.len(), 53);
    assert_eq!(back.targets[26].0, "jawOpen");
    assert_eq!(back.mesh.positions().len(), 26_719);
    let anim = &back.animations[0];
    assert_eq!(anim.span(), (0.0, 7.0));
    // The demo animation has the smile at t = 1 s and jawOpen at 3 s, both sampled
    // frames at 3 frames per second.
    let w = anim.sample(1.0);
    assert!((w[45] - 1.0).abs() < 1e-6, "mouthSmile_L {}", w[45]);
    assert!((anim.sample(3.0)[26] - 1.0).abs() < 1e-6);
    // The targets survive exactly.
    let original = inbetween_face::gltf_io::parse_gltf(
        "ict",
        "ict",
        &std::fs::read(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../inbetween-face/data/ict-facekit/ict_face_arkit53.glb"),
        )
        .unwrap(),
        None,
    )
    .unwrap();
    assert_eq!(original.targets[26].1, back.targets[26].1);
}

#[test]
fn bad_input_is_one_line() {
    for (args, want) in [
        (
            vec!["face", "blend", "--weights", "nope=1", "-o", "x.png"],
            "no shape named \"nope\"",
        ),
        (
            vec!["face", "blend", "--controls", "jaw open=2", "-o", "x.png"],
            "is outside 0..=1",
        ),
        (
            vec!["face", "blend", "--weights", "jawOpen=x", "-o", "x.png"],
            "is not a number",
        ),
        (
            vec!["face", "blend", "--weights", "jawOpen=1", "-o", "x.txt"],
            "must end in .obj or .png",
        ),
        (
            vec![
                "face",
                "blend",
                "--weights",
                "jawOpen=1",
                "--plane",
                "1,2",
                "-o",
                "x.png",
            ],
            "7 numbers",
        ),
        (
            vec![
                "face",
                "blend",
                "--model",
                "/no/such.glb",
                "--weights",
                "a=1",
                "-o",
                "x.png",
            ],
            "/no/such.glb",
        ),
        (
            vec!["face", "bake", "--animation", "foo", "-o", "/tmp/never"],
            "no animation named \"foo\"",
        ),
        (vec!["face", "bake", "--rate=0", "-o", "/tmp/never"], "--rate"),
    ] {
        let o = run(&args);
        assert!(!o.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    assert!(!std::path::Path::new("x.png").exists());
}
