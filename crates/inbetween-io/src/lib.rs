//! # inbetween-io: files in and out of the curve kernel
//!
//! * [`spec`]: the documented JSON curve format (serde), its JSON Schema generated from
//!   the same types, and validation into library curves with errors that name the field;
//! * [`figure`]: a small drawing model (polylines, exact cubic paths, arrows, labels) in
//!   world coordinates, written out by [`svg`] and [`png`] (tiny-skia, anti-aliased);
//! * [`projection`]: the documented orthographic camera for drawing 3-D curves;
//! * [`samples`]: evaluated samples as CSV or JSON;
//! * [`atomic`]: every file is written to a temporary file and renamed into place.

pub mod atomic;
mod error;
pub mod figure;
pub mod outline;
pub mod png;
pub mod projection;
pub mod samples;
pub mod spec;
pub mod svg;
pub mod track;

pub use error::{Error, Result};
