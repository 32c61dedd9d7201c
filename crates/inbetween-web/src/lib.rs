//! # inbetween-web
//!
//! The engine of the browser editor (`page/`): the inbetween library compiled to
//! WebAssembly (`wasm32-unknown-unknown`), with a small C ABI the page calls directly
//! (no bindings generator, no JavaScript build step).
//!
//! * [`editor`]: the state and its edits in plain Rust: a [`BezierSpline`] whose
//!   joints and handles are dragged (free, aligned or mirrored handles, so the joints
//!   stay C0, G1 or C1), split at the point nearest a click and merged again; its
//!   polyline from the proven flattener with the deviation measured; dots at equal arc
//!   length against equal parameter steps; and a keyframe [`Track`] of progress along
//!   the spline that moves a marker at eased speed.
//! * [`ffi`]: the exported functions (`ib_*`), numbers in and arrays out through one
//!   buffer, a message for every refused edit.
//!
//! `scripts/web` builds the module and the page; `browser-tests/editor.test.mjs` drives it
//! in headless Chromium.
//!
//! ```
//! use inbetween_web::editor::Editor;
//! use glam::DVec2;
//! let mut editor = Editor::new();
//! editor.drag(2, DVec2::new(300.0, 60.0)).unwrap();     // a handle; the joint stays G1
//! assert_eq!(editor.continuity(), ["G1"]);
//! let flat = editor.flatten(0.25).unwrap();
//! assert!(flat.deviation <= 0.25);
//! assert!(editor.move_key(1, 9.0, 0.5).is_err());       // past the last key: refused
//! ```
//!
//! [`BezierSpline`]: inbetween::spline::BezierSpline
//! [`Track`]: inbetween_anim::Track

pub mod editor;
pub mod ffi;
