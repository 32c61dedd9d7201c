//! The C ABI the page calls (`page/editor.js`), without a bindings generator: one
//! [`Editor`] per module instance, numbers in as arguments, arrays out through one
//! `f64` buffer and messages through one byte buffer.
//!
//! * A call that fills the buffer returns how many items it wrote; the page reads
//!   `ib_out_len()` numbers at `ib_out_ptr()` before its next call.
//! * A call that can fail returns `0` on success and `1` on failure, with the
//!   library's message at `ib_error_ptr()` (`ib_error_len()` bytes of UTF-8). Nothing
//!   changes on failure.
//! * Indices are those of the editor: control points `P0, H, H, P1, …`, joints `0..=n`,
//!   keys in time order.
//!
//! The functions take `f64` and `u32` only; they never panic on any input (a wrong
//! index or a NaN is an error the page shows).

use std::cell::RefCell;

use glam::DVec2;

use crate::editor::{CurveKind, Editor, KeyMode, handle_mode};

thread_local! {
    static EDITOR: RefCell<Editor> = RefCell::new(Editor::new());
    static OUT: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
    static ERROR: RefCell<String> = const { RefCell::new(String::new()) };
    static TEXT: RefCell<String> = const { RefCell::new(String::new()) };
    static INPUT: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
    static HISTORY: RefCell<Vec<Editor>> = const { RefCell::new(Vec::new()) };
}

/// The most states `ib_checkpoint` keeps (the oldest go first).
pub const HISTORY_LIMIT: usize = 200;

fn with_editor<R>(f: impl FnOnce(&mut Editor) -> R) -> R {
    EDITOR.with(|e| f(&mut e.borrow_mut()))
}

fn fill(values: impl IntoIterator<Item = f64>) {
    OUT.with(|o| {
        let mut o = o.borrow_mut();
        o.clear();
        o.extend(values);
    });
}

fn points_out(points: &[DVec2]) -> u32 {
    fill(points.iter().flat_map(|p| [p.x, p.y]));
    points.len() as u32
}

fn status(result: Result<(), String>) -> i32 {
    match result {
        Ok(()) => 0,
        Err(message) => {
            ERROR.with(|e| *e.borrow_mut() = message);
            1
        }
    }
}

fn index(i: u32) -> usize {
    i as usize
}

/// Back to the starting scene, with no history.
#[unsafe(no_mangle)]
pub extern "C" fn ib_reset() {
    with_editor(|e| *e = Editor::new());
    HISTORY.with(|h| h.borrow_mut().clear());
}

/// Remembers the current state for `ib_undo` (the page calls it as an edit begins: a
/// press on a point or key, a split, a merge, a menu, a load).
#[unsafe(no_mangle)]
pub extern "C" fn ib_checkpoint() {
    let now = with_editor(|e| e.clone());
    HISTORY.with(|h| {
        let mut h = h.borrow_mut();
        if h.len() == HISTORY_LIMIT {
            h.remove(0);
        }
        h.push(now);
    });
}

/// Drops the last remembered state without going back to it (the edit it was taken for
/// was refused, or changed nothing).
#[unsafe(no_mangle)]
pub extern "C" fn ib_forget() {
    HISTORY.with(|h| h.borrow_mut().pop());
}

/// Goes back to the last remembered state; 1 when there is none.
#[unsafe(no_mangle)]
pub extern "C" fn ib_undo() -> i32 {
    status(match HISTORY.with(|h| h.borrow_mut().pop()) {
        Some(state) => {
            with_editor(|e| *e = state);
            Ok(())
        }
        None => Err("nothing to undo".into()),
    })
}

/// The buffer the last filling call wrote.
#[unsafe(no_mangle)]
pub extern "C" fn ib_out_ptr() -> *const f64 {
    OUT.with(|o| o.borrow().as_ptr())
}

/// How many numbers the buffer holds.
#[unsafe(no_mangle)]
pub extern "C" fn ib_out_len() -> u32 {
    OUT.with(|o| o.borrow().len() as u32)
}

/// The last failure's message (UTF-8).
#[unsafe(no_mangle)]
pub extern "C" fn ib_error_ptr() -> *const u8 {
    ERROR.with(|e| e.borrow().as_ptr())
}

/// The message's length in bytes.
#[unsafe(no_mangle)]
pub extern "C" fn ib_error_len() -> u32 {
    ERROR.with(|e| e.borrow().len() as u32)
}

/// The last text a call wrote (UTF-8): the JSON or SVG export.
#[unsafe(no_mangle)]
pub extern "C" fn ib_text_ptr() -> *const u8 {
    TEXT.with(|t| t.borrow().as_ptr())
}

/// The text's length in bytes.
#[unsafe(no_mangle)]
pub extern "C" fn ib_text_len() -> u32 {
    TEXT.with(|t| t.borrow().len() as u32)
}

/// Room for `n` numbers the page writes before `ib_load`; returns where (valid until the
/// next call).
#[unsafe(no_mangle)]
pub extern "C" fn ib_input(n: u32) -> *mut f64 {
    INPUT.with(|i| {
        let mut i = i.borrow_mut();
        i.clear();
        i.resize(n as usize, 0.0);
        i.as_mut_ptr()
    })
}

/// Loads a curve of `kind` (0 Bezier spline, 1 Catmull-Rom, 2 B-spline / NURBS) from
/// the input: `points` pairs `x, y`, then `weights` weights and `knots` knots (`0`: none
/// given, the kind's defaults), and shows it.
#[unsafe(no_mangle)]
pub extern "C" fn ib_load(kind: u32, points: u32, weights: u32, knots: u32) -> i32 {
    let Some(kind) = CurveKind::from_index(kind) else {
        return status(Err(format!(
            "no curve kind {kind}: 0 Bezier, 1 Catmull-Rom, 2 B-spline"
        )));
    };
    let input = INPUT.with(|i| i.borrow().clone());
    let (points, weights, knots) = (points as usize, weights as usize, knots as usize);
    if input.len() != 2 * points + weights + knots {
        return status(Err(format!(
            "the input holds {} numbers, not 2 × {points} coordinates, {weights} weights and {knots} knots",
            input.len()
        )));
    }
    let (coords, rest) = input.split_at(2 * points);
    let (weights_in, knots_in) = rest.split_at(weights);
    let pts: Vec<DVec2> = coords.chunks(2).map(|c| DVec2::new(c[0], c[1])).collect();
    let weights_in = (weights > 0).then_some(weights_in);
    let knots_in = (knots > 0).then_some(knots_in);
    status(with_editor(|e| e.load(kind, &pts, weights_in, knots_in)))
}

/// Shows and edits the curve of `kind`: 0 Bezier spline, 1 Catmull-Rom, 2 B-spline /
/// NURBS (each keeps its own points).
#[unsafe(no_mangle)]
pub extern "C" fn ib_set_kind(kind: u32) -> i32 {
    status(match CurveKind::from_index(kind) {
        Some(kind) => {
            with_editor(|e| e.set_kind(kind));
            Ok(())
        }
        None => Err(format!(
            "no curve kind {kind}: 0 Bezier, 1 Catmull-Rom, 2 B-spline"
        )),
    })
}

/// The kind shown: 0 Bezier spline, 1 Catmull-Rom, 2 B-spline / NURBS.
#[unsafe(no_mangle)]
pub extern "C" fn ib_kind() -> u32 {
    with_editor(|e| e.kind() as u32)
}

/// The points' weights (1 but for a NURBS); returns their count.
#[unsafe(no_mangle)]
pub extern "C" fn ib_weights() -> u32 {
    let w = with_editor(|e| e.weights());
    fill(w.iter().copied());
    w.len() as u32
}

/// Sets the weight of the B-spline's control point `i`.
#[unsafe(no_mangle)]
pub extern "C" fn ib_set_weight(i: u32, weight: f64) -> i32 {
    status(with_editor(|e| e.set_weight(index(i), weight)))
}

/// The curve in the `inbetween` command's curve format into the text buffer; returns
/// its length in bytes.
#[unsafe(no_mangle)]
pub extern "C" fn ib_export_json() -> u32 {
    let json = with_editor(|e| e.to_json());
    TEXT.with(|t| *t.borrow_mut() = json);
    ib_text_len()
}

/// The curve as SVG path data into the text buffer; returns its length in bytes.
#[unsafe(no_mangle)]
pub extern "C" fn ib_export_svg_path() -> u32 {
    let d = with_editor(|e| e.to_svg_path());
    TEXT.with(|t| *t.borrow_mut() = d);
    ib_text_len()
}

/// The control points as `x, y` pairs; returns their count.
#[unsafe(no_mangle)]
pub extern "C" fn ib_points() -> u32 {
    with_editor(|e| points_out(&e.points()))
}

/// The handle mode: 0 free (C0), 1 aligned (G1), 2 mirrored (C1).
#[unsafe(no_mangle)]
pub extern "C" fn ib_set_mode(mode: u32) -> i32 {
    status(match handle_mode(mode) {
        Some(mode) => {
            with_editor(|e| e.set_mode(mode));
            Ok(())
        }
        None => Err(format!("no handle mode {mode}: 0 free, 1 aligned, 2 mirrored")),
    })
}

/// Drags control point `i` to `(x, y)`.
#[unsafe(no_mangle)]
pub extern "C" fn ib_drag(i: u32, x: f64, y: f64) -> i32 {
    status(with_editor(|e| e.drag(index(i), DVec2::new(x, y))))
}

/// Adds a point where the curve is nearest to `(x, y)` (a Bezier spline is split
/// there).
#[unsafe(no_mangle)]
pub extern "C" fn ib_insert_joint_near(x: f64, y: f64) -> i32 {
    status(with_editor(|e| e.insert_joint_near(DVec2::new(x, y)).map(|_| ())))
}

/// Removes point `i` (of a Bezier spline: an inner joint, merging its segments).
#[unsafe(no_mangle)]
pub extern "C" fn ib_remove_point(i: u32) -> i32 {
    status(with_editor(|e| e.remove_point(index(i))))
}

/// The inner joints' continuity as codes: 0 none, 1 C0, 2 G1, 3 C1, 4 G2, 5 C2; returns
/// their count.
#[unsafe(no_mangle)]
pub extern "C" fn ib_continuity() -> u32 {
    let labels = with_editor(|e| e.continuity());
    let code = |label: &str| match label {
        "C0" => 1.0,
        "G1" => 2.0,
        "C1" => 3.0,
        "G2" => 4.0,
        "C2" => 5.0,
        _ => 0.0,
    };
    fill(labels.iter().map(|l| code(l)));
    labels.len() as u32
}

/// Flattens the spline within `tolerance`: the buffer holds the measured deviation,
/// then the vertices as `x, y` pairs. Returns 0, or 1 for a tolerance that is not a
/// positive number.
#[unsafe(no_mangle)]
pub extern "C" fn ib_flatten(tolerance: f64) -> i32 {
    status(with_editor(|e| e.flatten(tolerance)).map(|f| {
        fill(std::iter::once(f.deviation).chain(f.points.iter().flat_map(|p| [p.x, p.y])));
    }))
}

/// The spline's arc length.
#[unsafe(no_mangle)]
pub extern "C" fn ib_length() -> f64 {
    with_editor(|e| e.length())
}

/// `n + 1` dots at equal arc length (`equal_length` non-zero) or equal parameter steps,
/// as `x, y` pairs; returns their count.
#[unsafe(no_mangle)]
pub extern "C" fn ib_dots(n: u32, equal_length: u32) -> u32 {
    let dots = with_editor(|e| e.dots(index(n).min(10_000), equal_length != 0));
    points_out(&dots)
}

/// The keys as `time, progress` pairs; returns their count.
#[unsafe(no_mangle)]
pub extern "C" fn ib_keys() -> u32 {
    with_editor(|e| {
        fill(e.keys().iter().flat_map(|&(t, v)| [t, v]));
        e.keys().len() as u32
    })
}

/// The keys' interpolation: 0 constant, 1 linear, 2 Bezier (auto clamped), 3
/// Catmull-Rom, 4 ease in-out.
#[unsafe(no_mangle)]
pub extern "C" fn ib_set_key_mode(mode: u32) -> i32 {
    status(match KeyMode::from_index(mode) {
        Some(mode) => {
            with_editor(|e| e.set_key_mode(mode));
            Ok(())
        }
        None => Err(format!(
            "no interpolation {mode}: 0 constant, 1 linear, 2 Bezier, 3 Catmull-Rom, 4 ease in-out"
        )),
    })
}

/// Moves key `i` to `(time, value)`.
#[unsafe(no_mangle)]
pub extern "C" fn ib_move_key(i: u32, time: f64, value: f64) -> i32 {
    status(with_editor(|e| e.move_key(index(i), time, value)))
}

/// Inserts a key at `time` on the current curve.
#[unsafe(no_mangle)]
pub extern "C" fn ib_insert_key(time: f64) -> i32 {
    status(with_editor(|e| e.insert_key(time).map(|_| ())))
}

/// Removes key `i`.
#[unsafe(no_mangle)]
pub extern "C" fn ib_remove_key(i: u32) -> i32 {
    status(with_editor(|e| e.remove_key(index(i))))
}

/// The track at `n + 1` equal time steps as `time, progress` pairs; returns their count.
#[unsafe(no_mangle)]
pub extern "C" fn ib_sample_track(n: u32) -> u32 {
    let samples = with_editor(|e| e.sample_track(index(n).min(10_000)));
    fill(samples.iter().flat_map(|&(t, v)| [t, v]));
    samples.len() as u32
}

/// The track's value (progress along the spline, unclamped) at `time`.
#[unsafe(no_mangle)]
pub extern "C" fn ib_track_value(time: f64) -> f64 {
    with_editor(|e| e.track_value(time))
}

/// The marker's position at `time` as one `x, y` pair.
#[unsafe(no_mangle)]
pub extern "C" fn ib_marker(time: f64) -> u32 {
    let p = with_editor(|e| e.marker(time));
    points_out(&[p])
}
