//! End-to-end tests of the `inbetween` binary.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_inbetween"))
}

fn run(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = bin()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary runs");
    if let Some(text) = stdin {
        // The command may exit (on a bad argument) before reading its input: a broken
        // pipe here is expected, not a failure.
        let _ = child.stdin.take().unwrap().write_all(text.as_bytes());
    } else {
        drop(child.stdin.take());
    }
    child.wait_with_output().unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}
fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

const COURSE_CUBIC: &str = r#"{"type": "cubic", "a": -5, "b": 8, "c": -3, "d": 3}"#;

#[test]
fn course_table_comes_out_of_the_tool() {
    let o = run(&["sample", "--table"], Some(COURSE_CUBIC));
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0].split_whitespace().collect::<Vec<_>>(),
        ["u", "u²", "u³", "x(u)"]
    );
    let xs: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split_whitespace().last().unwrap())
        .collect();
    assert_eq!(
        xs,
        [
            "3", "2.775", "2.68", "2.685", "2.76", "2.875", "3", "3.105", "3.16", "3.135", "3"
        ]
    );
    let row3: Vec<&str> = lines[4].split_whitespace().collect();
    assert_eq!(row3, ["0.3", "0.09", "0.027", "2.685"]);
}

#[test]
fn csv_samples_match_the_course_values() {
    let o = run(
        &["sample", "--steps", "10", "--format", "csv"],
        Some(COURSE_CUBIC),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,x"));
    let want = [3.0, 2.775, 2.68, 2.685, 2.76, 2.875, 3.0, 3.105, 3.16, 3.135, 3.0];
    for (line, w) in lines.zip(want) {
        let x: f64 = line.split(',').nth(1).unwrap().parse().unwrap();
        assert!((x - w).abs() < 1e-14, "{line}");
    }
}

#[test]
fn json_samples_with_derivatives_from_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("q.json");
    std::fs::write(
        &file,
        r#"{"type": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]}"#,
    )
    .unwrap();
    let o = run(
        &[
            "sample",
            file.to_str().unwrap(),
            "--at",
            "0,0.5,1",
            "--derivatives",
            "2",
            "--format",
            "json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["dimension"], 2);
    let s = &v["samples"];
    assert_eq!(s[1]["point"], serde_json::json!([2.0, 1.5]));
    // Q'(0) = 3 (P1 - P0) = (3, 6); Q''(0) = 6 (P2 - 2P1 + P0) = (6, -12).
    assert_eq!(s[0]["derivatives"][0], serde_json::json!([3.0, 6.0]));
    assert_eq!(s[0]["derivatives"][1], serde_json::json!([6.0, -12.0]));
}

#[test]
fn course_style_table_for_other_curves() {
    let o = run(
        &["sample", "--table", "--steps", "4"],
        Some(r#"{"type":"circle","center":[0,0],"radius":1}"#),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert_eq!(
        text.lines()
            .next()
            .unwrap()
            .split_whitespace()
            .collect::<Vec<_>>(),
        ["u", "x(u)", "y(u)"]
    );
    // t = π/2 → (1, 0) in the course's x = r sin t, y = r cos t.
    let row: Vec<f64> = text
        .lines()
        .nth(2)
        .unwrap()
        .split_whitespace()
        .map(|c| c.parse().unwrap())
        .collect();
    assert!(
        (row[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-11
            && (row[1] - 1.0).abs() < 1e-11
            && row[2].abs() < 1e-11,
        "{row:?}"
    );
}

#[test]
fn bad_input_is_one_line_naming_file_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.json");
    std::fs::write(&file, r#"{"type": "bezier", "points": [[0, 0], [1, "two"]]}"#).unwrap();
    let out = dir.path().join("out.csv");
    let o = run(
        &["sample", file.to_str().unwrap(), "-o", out.to_str().unwrap()],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("inbetween: error: "), "{err}");
    assert!(
        err.contains("bad.json: points[1][1]: invalid type: string \"two\""),
        "{err}"
    );
    assert!(!out.exists(), "a failed run must not write its output");

    for (input, needle) in [
        (
            r#"{"type": "bezier", "points": [[0, 0]], "colour": 1}"#,
            "<stdin>: colour: unknown field `colour`",
        ),
        (
            r#"{"type": "nurbz"}"#,
            "<stdin>: type: unknown curve type `nurbz`",
        ),
        (
            r#"{"type": "bezier", "points": [[0, 0], [1, 1, 1]]}"#,
            "<stdin>: points[1]: has 3 coordinates",
        ),
        (
            r#"{"type": "circle", "radius": -2}"#,
            "<stdin>: radius: radius must be positive",
        ),
        ("not json", "<stdin>: .: expected ident"),
    ] {
        let o = run(&["sample"], Some(input));
        assert_eq!(o.status.code(), Some(1), "{input}");
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{input}: {err}");
    }
}

#[test]
fn bad_arguments_are_rejected() {
    for (args, needle) in [
        (
            vec!["sample", "--at", "0.5,nan"],
            "--at: value 2 `nan` is not finite",
        ),
        (
            vec!["sample", "--at", "abc"],
            "--at: value 1 `abc` is not a number",
        ),
        (vec!["sample", "--steps", "0"], "--steps: must be between 1"),
        (vec!["plot"], "give --svg FILE and/or --png FILE"),
    ] {
        let o = run(&args, Some(COURSE_CUBIC));
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
    let missing = run(&["sample", "/nonexistent/curve.json"], None);
    assert_eq!(missing.status.code(), Some(1));
    assert!(stderr(&missing).contains("/nonexistent/curve.json"));
}

#[test]
fn schema_is_json_and_covers_every_type() {
    let o = run(&["schema"], None);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let text = v.to_string();
    for t in [
        "line",
        "polynomial",
        "cubic",
        "bezier",
        "hermite",
        "sine",
        "circle",
    ] {
        assert!(text.contains(&format!("\"{t}\"")), "{t}");
    }
}

fn is_png(path: &Path) -> bool {
    std::fs::read(path)
        .map(|b| b.starts_with(b"\x89PNG\r\n\x1a\n") && b.len() > 1000)
        .unwrap_or(false)
}

#[test]
fn plot_writes_svg_and_png_for_2d_and_3d() {
    let dir = tempfile::tempdir().unwrap();
    for (name, curve) in [
        (
            "bez2",
            r#"{"type": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]}"#,
        ),
        (
            "bez3",
            r#"{"type": "bezier", "points": [[0, 0, 0], [1, 2, 1], [3, 2, 3], [4, 0, 0]]}"#,
        ),
        (
            "quintic",
            r#"{"type": "bezier", "points": [[0, 0], [1, 2], [2, -1], [3, 3], [4, 1], [5, 0]]}"#,
        ),
        ("sine", r#"{"type": "sine", "min": -30, "max": 60}"#),
        ("circle", r#"{"type": "circle", "center": [1, 2], "radius": 3}"#),
        (
            "hermite",
            r#"{"type": "hermite", "p0": [0, 0], "p1": [4, 1], "m0": [3, 6], "m1": [6, -3]}"#,
        ),
    ] {
        let svg = dir.path().join(format!("{name}.svg"));
        let png = dir.path().join(format!("{name}.png"));
        let o = run(
            &[
                "plot",
                "--svg",
                svg.to_str().unwrap(),
                "--png",
                png.to_str().unwrap(),
            ],
            Some(curve),
        );
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let s = std::fs::read_to_string(&svg).unwrap();
        assert!(
            s.starts_with("<svg") && s.trim_end().ends_with("</svg>"),
            "{name}"
        );
        assert!(is_png(&png), "{name}");
    }
    // An exact cubic path for a 2-D cubic, with the control polygon and hull.
    let s = std::fs::read_to_string(dir.path().join("bez2.svg")).unwrap();
    assert!(s.contains("<path d=\"M") && s.contains("stroke-dasharray") && s.contains("fill-opacity"));
    let o = run(
        &["plot", "--svg", dir.path().join("x.svg").to_str().unwrap()],
        Some(r#"{"type":"bezier","points":[[0,0,0,0],[1,1,1,1]]}"#),
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("4-D curves cannot be drawn"));
    assert!(!dir.path().join("x.svg").exists());
}

#[test]
fn demo_writes_the_page_and_prints_its_path() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("demo");
    let o = run(&["demo", "--out", out.to_str().unwrap()], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let printed = stdout(&o).trim().to_string();
    assert!(printed.ends_with("index.html"), "{printed}");
    let html = std::fs::read_to_string(&printed).unwrap();
    for f in [
        "line.svg",
        "cubic.svg",
        "sine.svg",
        "circle.svg",
        "bezier.svg",
        "bernstein.svg",
        "de-casteljau.svg",
        "bezier-3d.svg",
        "affine.svg",
        "hermite.svg",
        "deviation.svg",
    ] {
        assert!(html.contains(f), "{f} missing from the page");
        let svg = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(svg.contains("<svg") && svg.len() > 1500, "{f}");
    }
    assert!(html.contains("<td>2.685</td>"));
    // The two-sided deviation: a vertex moved 0.5 along the curve's normal is 0.5 from it,
    // farther than any point of the curve is from the polyline.
    let deviation = std::fs::read_to_string(out.join("deviation.svg")).unwrap();
    assert!(deviation.contains("both ways 0.500"), "{deviation}");
}

#[test]
fn readme_examples_all_load() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md")).unwrap();
    let mut count = 0;
    let mut rest = readme.as_str();
    while let Some(start) = rest.find("```json\n") {
        let after = &rest[start + 8..];
        let end = after.find("```").unwrap();
        let block = &after[..end];
        // Track descriptions (with "keys") go through `track`, curves through `sample`.
        let o = if block.contains("\"keys\"") {
            run(&["track", "--rate", "4"], Some(block))
        } else {
            run(&["sample", "--steps", "4"], Some(block))
        };
        assert!(
            o.status.success(),
            "README example failed:\n{block}\n{}",
            stderr(&o)
        );
        count += 1;
        rest = &after[end..];
    }
    assert!(
        count >= 7,
        "README should show an example per curve type, found {count}"
    );
}

#[test]
fn splines_sample_plot_and_fail_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    for (name, curve) in [
        (
            "path",
            r#"{"type": "spline", "points": [[0, 0], [1, 2], [2, 2], [3, 1], [4, 0], [5, 1], [6, 0]]}"#,
        ),
        (
            "cr",
            r#"{"type": "catmull_rom", "points": [[0, 0], [1, 1], [1.1, 1], [2.1, 0]]}"#,
        ),
        (
            "bs3",
            r#"{"type": "bspline", "degree": 3, "points": [[0, 0, 0], [1, 2, 1], [3, 3, 0], [5, 1, 2], [6, 0, 0]]}"#,
        ),
        ("circle", r#"{"type": "arc", "center": [0, 0], "radius": 2}"#),
        (
            "keys",
            r#"{"type": "interpolate", "method": "pchip", "times": [0, 1, 2, 3, 4], "values": [0, 0, 0, 1, 1]}"#,
        ),
    ] {
        let svg = dir.path().join(format!("{name}.svg"));
        let o = run(&["plot", "--svg", svg.to_str().unwrap()], Some(curve));
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        assert!(std::fs::read_to_string(&svg).unwrap().len() > 1000);
    }
    // The NURBS circle samples at radius 2.
    let o = run(
        &["sample", "--steps", "8", "--format", "json"],
        Some(r#"{"type": "arc", "center": [0, 0], "radius": 2}"#),
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for s in v["samples"].as_array().unwrap() {
        let p = &s["point"];
        let r = (p[0].as_f64().unwrap().powi(2) + p[1].as_f64().unwrap().powi(2)).sqrt();
        assert!((r - 2.0).abs() < 1e-12, "{r}");
    }
    // PCHIP through the flat run stays flat between the flat keys.
    let o = run(
        &["sample", "--at", "0.5,1.5", "--format", "csv"],
        Some(
            r#"{"type": "interpolate", "method": "pchip", "times": [0, 1, 2, 3, 4], "values": [0, 0, 0, 1, 1]}"#,
        ),
    );
    assert_eq!(stdout(&o), "t,x\n0.5,0\n1.5,0\n");
    let o = run(
        &["sample"],
        Some(r#"{"type": "bspline", "degree": 3, "points": [0, 1, 2, 3], "knots": [0, 0, 1]}"#),
    );
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1);
    assert!(
        err.contains("<stdin>: knots: knots: expected 8 values, got 3"),
        "{err}"
    );
}

#[test]
fn length_and_flatten() {
    let circle = r#"{"type": "circle", "radius": 2}"#;
    let o = run(&["length"], Some(circle));
    let l: f64 = stdout(&o).trim().parse().unwrap();
    assert!((l - 4.0 * std::f64::consts::PI).abs() < 1e-9);
    let cubic = r#"{"type": "bezier", "points": [[0, 0], [0, 300], [400, 300], [400, 0]]}"#;
    let half = run(&["length", "--to", "0.5"], Some(cubic));
    let whole = run(&["length"], Some(cubic));
    let (h, w): (f64, f64) = (
        stdout(&half).trim().parse().unwrap(),
        stdout(&whole).trim().parse().unwrap(),
    );
    assert!((2.0 * h - w).abs() < 1e-6, "symmetric curve: {h} vs {w}");
    let t: f64 = stdout(&run(
        &["length", "--at-length", &(w / 2.0).to_string()],
        Some(cubic),
    ))
    .trim()
    .parse()
    .unwrap();
    assert!((t - 0.5).abs() < 1e-9);
    for method in ["adaptive", "step", "subdivide", "flat"] {
        let o = run(
            &["flatten", "--method", method, "--tolerance", "0.5"],
            Some(cubic),
        );
        assert!(o.status.success(), "{method}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(err.starts_with("segments: "), "{err}");
        let rows = stdout(&o).lines().count();
        assert!(rows > 3, "{method}");
        if method != "step" && method != "subdivide" {
            let dev: f64 = err.trim().rsplit(' ').next().unwrap().parse().unwrap();
            assert!(dev <= 0.5, "{method}: {dev}");
        }
    }
    // Circles, NURBS arcs and sines take their own proven flatteners: a circle of radius
    // 2 at 0.01 takes the fewest equal steps, ⌈π / acos(1 - 0.01/2)⌉ = 32, and a sine of
    // 2.5 cycles one segment per sweep between its five turns.
    let arc = r#"{"type": "arc", "center": [0, 0], "radius": 2}"#;
    let sine = r#"{"type": "sine", "center": [0, 0], "amplitude": [3, 1], "frequency": 2.5}"#;
    for (name, curve, segments) in [
        ("circle", circle, Some(32)),
        ("arc", arc, None),
        ("sine", sine, Some(6)),
    ] {
        let o = run(&["flatten", "--tolerance", "0.01"], Some(curve));
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let err = stderr(&o);
        let count: usize = err["segments: ".len()..]
            .split(',')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let dev: f64 = err.trim().rsplit(' ').next().unwrap().parse().unwrap();
        assert!(dev <= 0.01, "{name}: {dev}");
        assert_eq!(
            stdout(&o).lines().count(),
            count + 2,
            "{name}: a header and the vertices"
        );
        if let Some(segments) = segments {
            assert_eq!(count, segments, "{name}");
        }
    }
    let o = run(&["flatten", "--tolerance", "1e-15"], Some(circle));
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("more than 5000000"), "{}", stderr(&o));
    let o = run(&["flatten", "--method", "flat"], Some(circle));
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("needs a curve made of polynomial Bezier pieces"));
    let o = run(&["flatten", "--tolerance", "1e-12"], Some(cubic));
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("more than 5000000"), "{}", stderr(&o));
    let o = run(&["flatten", "--tolerance", "0"], Some(cubic));
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--tolerance: must be a positive number"));
}

#[test]
fn fit_points_into_a_spline_that_samples_back() {
    let mut csv = String::from("x,y\n");
    for i in 0..=80 {
        let a = i as f64 * 0.05;
        csv.push_str(&format!(
            "{},{}\n",
            a.cos() * (20.0 + 8.0 * a),
            a.sin() * (20.0 + 8.0 * a)
        ));
    }
    let o = run(&["fit", "--tolerance", "0.2"], Some(&csv));
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let worst: f64 = err.trim().rsplit(' ').next().unwrap().parse().unwrap();
    assert!(worst <= 0.2, "{err}");
    // The output is a curve description the other commands read.
    let back = run(&["sample", "--at", "0"], Some(&stdout(&o)));
    assert!(back.status.success(), "{}", stderr(&back));
    assert_eq!(stdout(&back), "t,x,y\n0,20,0\n");
    let bad = run(&["fit"], Some("x,y\n1,2\n3\n"));
    assert_eq!(bad.status.code(), Some(1));
    assert!(
        stderr(&bad).contains("<stdin>: line 3: expected 2 or 3 numbers, got 1"),
        "{}",
        stderr(&bad)
    );
    // Too few points to fit, said in those words, on one line.
    for (text, got) in [("x,y\n", 0), ("x,y\n1,2\n", 1)] {
        let few = run(&["fit"], Some(text));
        assert_eq!(few.status.code(), Some(1));
        assert_eq!(
            stderr(&few).trim(),
            format!("inbetween: error: <stdin>: needs at least 2 points to fit, got {got}")
        );
    }
}

#[test]
fn track_samples_keys_and_fails_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("track.json");
    std::fs::write(
        &file,
        r#"{"keys": [
            {"time": 0, "value": [0, 0], "interpolation": "bezier", "handles": "auto_clamped"},
            {"time": 1, "value": [10, 4], "interpolation": "eased", "easing": "steps(2, jump-end)"},
            {"time": 2, "value": [2, 8], "interpolation": "hermite", "in_tangent": [1, 1], "out_tangent": [0, 0]}
        ], "after": "cycle"}"#,
    )
    .unwrap();
    let f = file.to_str().unwrap();
    let o = run(&["track", f, "--rate", "4"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<String> = stdout(&o).lines().map(String::from).collect();
    assert_eq!(lines[0], "t,x,y");
    assert_eq!(lines.len(), 1 + 9);
    // Key values exactly; the steps easing holds the first value for half the segment.
    assert_eq!(lines[1], "0,0,0");
    assert_eq!(lines[5], "1,10,4");
    assert_eq!(lines[6], "1.25,10,4");
    assert_eq!(lines[7], "1.5,6,6");
    assert_eq!(lines[9], "2,2,8");
    // Cycling after the last key, as JSON.
    let o = run(&["track", f, "--at", "2.5,3", "--format", "json"], None);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let o = run(&["track", f, "--at", "0.5", "--format", "json"], None);
    let w: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["samples"][0]["value"], w["samples"][0]["value"]);
    assert_eq!(v["samples"][1]["value"], serde_json::json!([10.0, 4.0]));
    // An output file is written atomically and only on success.
    let out = dir.path().join("out.csv");
    let o = run(&["track", f, "-o", out.to_str().unwrap()], None);
    assert!(o.status.success() && out.exists());
    for (bad, says) in [
        (
            r#"{"keys": [{"time": 1, "value": 0}, {"time": 0.5, "value": 1}]}"#,
            "key 1: time 0.5 comes before",
        ),
        (r#"{"keys": []}"#, "keys: a track needs at least one key"),
        (
            r#"{"keys": [{"time": 0, "value": 0, "interpolation": "eased"}]}"#,
            "keys[0].easing: missing",
        ),
        (
            r#"{"keys": [{"time": 0, "value": 0, "interpolation": "eased", "easing": "wobbly"}]}"#,
            "keys[0].easing",
        ),
        (
            r#"{"keys": [{"time": 0, "value": [0, 1]}, {"time": 1, "value": 3}]}"#,
            "keys[1].value: expected 2 numbers",
        ),
        (
            r#"{"keys": [{"time": 0, "value": 0, "left_handle": [0.5, 1]}]}"#,
            "key 0: the left handle points backwards",
        ),
    ] {
        let o = run(&["track"], Some(bad));
        assert!(!o.status.success(), "{bad} should fail");
        let err = stderr(&o);
        assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
        assert!(err.contains(says), "{bad}: {err}");
    }
    let o = run(&["track", f, "--rate", "0"], None);
    assert!(!o.status.success() && stderr(&o).contains("--rate"));
}
