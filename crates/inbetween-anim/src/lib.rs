//! # inbetween-anim
//!
//! Keyframe animation over [`inbetween`]'s curves: a parametric curve gives the value of
//! any parameter as it changes over time from a few keyframes (a camera position, an
//! object's size, a colour, a joint angle, a facial pose).
//!
//! * [`Track`]: keys `(time, value)` for any [`inbetween::Vector`] value (`f32`, `f64`,
//!   glam vectors, your own types); each segment interpolated by its left key's
//!   [`Interpolation`] (constant, linear, Blender-style Bezier handles with an exact time
//!   solve, glTF `CUBICSPLINE` Hermite, Catmull-Rom/cardinal, or any easing), with
//!   [`Extrapolation`] before and after the keys, `O(log n)` random access and an
//!   amortised `O(1)` [`TrackCursor`] for playback;
//! * [`easing`]: CSS `cubic-bezier` and its keywords, `steps`, `linear()` with stops,
//!   and the Penner families;
//! * [`values`]: angles (shortest path or unwrapped), Euler angles (unwrapped per axis)
//!   and colours (sRGB, linear sRGB,
//!   OKLab, OKLCh with a hue mode; premultiplied alpha) through [`values::Animatable`],
//!   which users implement for their own types;
//! * [`weights`]: `Weights<N>`, blendshape weights interpolated as one value;
//! * [`rotation`]: quaternion tracks by slerp, nlerp or SQUAD (C1 with uneven key
//!   times), hemisphere-fixed and normalised.
//!
//! ```
//! use inbetween_anim::{Extrapolation, Interpolation, Key, Track};
//! use inbetween_anim::easing::{CubicBezier, Easing};
//! use glam::DVec2;
//! let track = Track::new(vec![
//!     Key::new(0.0, DVec2::ZERO).with_interpolation(Interpolation::Eased(Easing::CubicBezier(CubicBezier::EASE))),
//!     Key::new(2.0, DVec2::new(100.0, 50.0)),
//! ])
//! .unwrap()
//! .with_extrapolation(Extrapolation::Constant, Extrapolation::PingPong);
//! assert_eq!(track.sample(2.0), DVec2::new(100.0, 50.0));
//! assert_eq!(track.sample(4.0), DVec2::ZERO); // back again
//! ```

mod bezier_time;
pub mod easing;
mod error;
pub mod rotation;
mod track;
pub mod values;
pub mod weights;

pub use error::{Error, Result};
pub use track::{Extrapolation, HandleType, Interpolation, Key, Track, TrackCursor};
