//! The keyframe track description: JSON read into an [`inbetween_anim::Track`].
//!
//! ```json
//! {
//!   "keys": [
//!     {"time": 0, "value": [0, 0], "interpolation": "bezier", "handles": "auto_clamped"},
//!     {"time": 1.5, "value": [10, 4], "interpolation": "eased", "easing": "ease-in-out"},
//!     {"time": 3, "value": [2, 8]}
//!   ],
//!   "before": "constant",
//!   "after": "cycle"
//! }
//! ```
//!
//! An optional `name` names the channel in every error. A key has `time`, `value` (a number or a list of up to 4), and optionally
//! `interpolation` (`constant`, `linear` (the default), `bezier`, `hermite`,
//! `catmull_rom`, `kochanek_bartels`, `monotone`, `eased`), `tension` (for `catmull_rom`
//! and `kochanek_bartels`, with `continuity` and `bias` for the latter), `easing` (for `eased`: a CSS
//! easing such as `ease-out`, `cubic-bezier(0.3, 1.4, 0.6, 1)`, `steps(4, jump-end)`,
//! `linear(0, 0.25 75%, 1)`, or a Penner name such as `bounce-out`), `handles` (`free`,
//! `aligned`, `vector`, `auto`, `auto_clamped`, `auto_clamped_magnitude`), `left_handle` and `right_handle`
//! (`[Δtime, Δvalue]` relative to the key, for free or aligned handles) and
//! `in_tangent`, `out_tangent` (value per second, for `hermite`). `before` and `after`
//! are `constant` (the default), `linear`, `cycle`, `cycle_with_offset` or `ping_pong`.

use glam::{DVec2, DVec3, DVec4};
use inbetween::Vector;
use inbetween_anim::easing::Easing;
use inbetween_anim::{Extrapolation, HandleType, Interpolation, Key, Track};
use serde::Deserialize;

use crate::error::{Error, Result};

/// A number or a list of numbers.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
enum Numbers {
    One(f64),
    Many(Vec<f64>),
}

impl Numbers {
    fn to_vec(&self) -> Vec<f64> {
        match self {
            Numbers::One(x) => vec![*x],
            Numbers::Many(v) => v.clone(),
        }
    }
}

#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
enum InterpolationName {
    Constant,
    #[default]
    Linear,
    Bezier,
    Hermite,
    CatmullRom,
    KochanekBartels,
    Monotone,
    Eased,
}

#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
enum HandleName {
    #[default]
    Free,
    Aligned,
    Vector,
    Auto,
    AutoClamped,
    AutoClampedMagnitude,
}

#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
enum ExtrapolationName {
    #[default]
    Constant,
    Linear,
    Cycle,
    CycleWithOffset,
    PingPong,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct KeySpec {
    time: f64,
    value: Numbers,
    #[serde(default)]
    interpolation: InterpolationName,
    #[serde(default)]
    tension: f64,
    #[serde(default)]
    continuity: f64,
    #[serde(default)]
    bias: f64,
    easing: Option<String>,
    #[serde(default)]
    handles: HandleName,
    left_handle: Option<(f64, Numbers)>,
    right_handle: Option<(f64, Numbers)>,
    in_tangent: Option<Numbers>,
    out_tangent: Option<Numbers>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrackSpec {
    /// A name for the channel, carried by every error.
    name: Option<String>,
    keys: Vec<KeySpec>,
    #[serde(default)]
    before: ExtrapolationName,
    #[serde(default)]
    after: ExtrapolationName,
}

/// A validated track of the dimension its values have.
#[derive(Clone, Debug)]
pub enum LoadedTrack {
    /// Scalar values.
    D1(Track<f64>),
    /// 2-component values.
    D2(Track<DVec2>),
    /// 3-component values.
    D3(Track<DVec3>),
    /// 4-component values.
    D4(Track<DVec4>),
}

impl LoadedTrack {
    /// The number of components of each value.
    pub fn dimension(&self) -> usize {
        match self {
            LoadedTrack::D1(_) => 1,
            LoadedTrack::D2(_) => 2,
            LoadedTrack::D3(_) => 3,
            LoadedTrack::D4(_) => 4,
        }
    }

    /// The time span `(first key, last key)`.
    pub fn span(&self) -> (f64, f64) {
        match self {
            LoadedTrack::D1(t) => t.span(),
            LoadedTrack::D2(t) => t.span(),
            LoadedTrack::D3(t) => t.span(),
            LoadedTrack::D4(t) => t.span(),
        }
    }

    /// The value at `t`, as its components.
    pub fn sample(&self, t: f64) -> Vec<f64> {
        fn comps<P: Vector<Scalar = f64>>(p: P) -> Vec<f64> {
            (0..P::DIM).map(|d| p.component(d)).collect()
        }
        match self {
            LoadedTrack::D1(tr) => vec![tr.sample(t)],
            LoadedTrack::D2(tr) => comps(tr.sample(t)),
            LoadedTrack::D3(tr) => comps(tr.sample(t)),
            LoadedTrack::D4(tr) => comps(tr.sample(t)),
        }
    }
}

/// Parses and validates a track description; `file` names the source in error messages
/// (the JSON path of the offending field, `keys[2].easing`, and what is wrong there).
///
/// # Errors
/// [`Error::Format`] for malformed JSON, an unknown field, values of mixed dimension, a
/// bad easing; [`Error::Track`] for keys the track rejects (unsorted, non-finite, ...).
///
/// ```
/// let t = inbetween_io::track::load(r#"{"keys": [{"time": 0, "value": 0}, {"time": 2, "value": 10}]}"#, "t.json").unwrap();
/// assert_eq!(t.sample(0.5), vec![2.5]);
/// ```
pub fn load(text: &str, file: &str) -> Result<LoadedTrack> {
    let fail = |path: String, message: String| Error::Format {
        file: file.into(),
        path,
        message,
    };
    let mut de = serde_json::Deserializer::from_str(text);
    let spec: TrackSpec = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        fail(
            if path.is_empty() { ".".into() } else { path },
            e.into_inner().to_string(),
        )
    })?;
    if spec.keys.is_empty() {
        return Err(fail("keys".into(), "a track needs at least one key".into()));
    }
    let dim = spec.keys[0].value.to_vec().len();
    if !(1..=4).contains(&dim) {
        return Err(fail(
            "keys[0].value".into(),
            format!("expected 1 to 4 numbers, got {dim}"),
        ));
    }
    for (i, k) in spec.keys.iter().enumerate() {
        let check = |name: &str, n: &Numbers| {
            let got = n.to_vec().len();
            if got == dim {
                Ok(())
            } else {
                Err(fail(
                    format!("keys[{i}].{name}"),
                    format!("expected {dim} numbers like keys[0].value, got {got}"),
                ))
            }
        };
        check("value", &k.value)?;
        for (name, n) in [("in_tangent", &k.in_tangent), ("out_tangent", &k.out_tangent)] {
            if let Some(n) = n {
                check(name, n)?;
            }
        }
        for (name, h) in [("left_handle", &k.left_handle), ("right_handle", &k.right_handle)] {
            if let Some((_, n)) = h {
                check(name, n)?;
            }
        }
        if matches!(k.interpolation, InterpolationName::Eased) && k.easing.is_none() {
            return Err(fail(
                format!("keys[{i}].easing"),
                "missing; `eased` needs an easing such as \"ease-in-out\"".into(),
            ));
        }
    }
    let extrapolation = |e: ExtrapolationName| match e {
        ExtrapolationName::Constant => Extrapolation::Constant,
        ExtrapolationName::Linear => Extrapolation::Linear,
        ExtrapolationName::Cycle => Extrapolation::Cycle,
        ExtrapolationName::CycleWithOffset => Extrapolation::CycleWithOffset,
        ExtrapolationName::PingPong => Extrapolation::PingPong,
    };
    let (before, after) = (extrapolation(spec.before), extrapolation(spec.after));
    fn build<P: Vector<Scalar = f64>>(
        spec: &TrackSpec,
        file: &str,
        before: Extrapolation,
        after: Extrapolation,
    ) -> Result<Track<P>> {
        let point = |n: &Numbers| {
            let v = n.to_vec();
            (0..P::DIM).fold(P::ZERO, |p, d| p.with_component(d, v[d]))
        };
        let mut keys = Vec::with_capacity(spec.keys.len());
        for (i, k) in spec.keys.iter().enumerate() {
            let interpolation = match k.interpolation {
                InterpolationName::Constant => Interpolation::Constant,
                InterpolationName::Linear => Interpolation::Linear,
                InterpolationName::Bezier => Interpolation::Bezier,
                InterpolationName::Hermite => Interpolation::Hermite,
                InterpolationName::CatmullRom => Interpolation::CatmullRom { tension: k.tension },
                InterpolationName::Monotone => Interpolation::Monotone,
                InterpolationName::KochanekBartels => Interpolation::KochanekBartels {
                    tension: k.tension,
                    continuity: k.continuity,
                    bias: k.bias,
                },
                InterpolationName::Eased => {
                    let text = k.easing.as_deref().unwrap_or("linear");
                    Interpolation::Eased(Easing::parse(text).map_err(|e| Error::Format {
                        file: file.into(),
                        path: format!("keys[{i}].easing"),
                        message: e.to_string(),
                    })?)
                }
            };
            let handles = match k.handles {
                HandleName::Free => HandleType::Free,
                HandleName::Aligned => HandleType::Aligned,
                HandleName::Vector => HandleType::Vector,
                HandleName::Auto => HandleType::Auto,
                HandleName::AutoClamped => HandleType::AutoClamped,
                HandleName::AutoClampedMagnitude => HandleType::AutoClampedMagnitude,
            };
            let zero = (0.0, P::ZERO);
            let mut key = Key::new(k.time, point(&k.value))
                .with_interpolation(interpolation)
                .with_handle_type(handles)
                .with_tangents(
                    k.in_tangent.as_ref().map_or(P::ZERO, point),
                    k.out_tangent.as_ref().map_or(P::ZERO, point),
                );
            key = key.with_handles(
                k.left_handle.as_ref().map_or(zero, |(dt, v)| (*dt, point(v))),
                k.right_handle.as_ref().map_or(zero, |(dt, v)| (*dt, point(v))),
            );
            keys.push(key);
        }
        let track = match &spec.name {
            Some(name) => Track::named(name, keys),
            None => Track::new(keys),
        };
        track
            .map(|t| t.with_extrapolation(before, after))
            .map_err(|source| Error::Track {
                file: file.into(),
                source,
            })
    }
    Ok(match dim {
        1 => LoadedTrack::D1(build(&spec, file, before, after)?),
        2 => LoadedTrack::D2(build(&spec, file, before, after)?),
        3 => LoadedTrack::D3(build(&spec, file, before, after)?),
        _ => LoadedTrack::D4(build(&spec, file, before, after)?),
    })
}
