//! Values with their own interpolation rule: angles (shortest path or unwrapped) and
//! colours (interpolated in sRGB, linear sRGB, OKLab or OKLCh, alpha premultiplied), on
//! top of an ordinary [`Track`] of a vector representation. The [`Animatable`] trait
//! lets users add their own.

use glam::{DVec2, DVec4};
use inbetween::Vector;

use crate::error::Result;
use crate::track::{HandleType, Interpolation, Key, Track};

/// A value animated through a vector representation.
///
/// `encode` sees the whole key sequence, so it can make the representation continuous
/// (unwrap angles, choose hue directions); `decode` maps an interpolated representation
/// back to a value.
pub trait Animatable: Clone {
    /// The representation the track interpolates.
    type Rep: Vector<Scalar = f64>;
    /// How a key sequence interpolates (a colour space, an angle mode).
    type Settings: Clone;
    /// The representations of the keys' values, in order.
    fn encode(values: &[Self], settings: &Self::Settings) -> Vec<Self::Rep>;
    /// The value of an interpolated representation.
    fn decode(rep: Self::Rep, settings: &Self::Settings) -> Self;
}

/// A track of [`Animatable`] values: the keys' values encoded once, interpolated as
/// vectors, decoded per sample.
///
/// ```
/// use inbetween_anim::values::{Angle, AngleMode, ValueKey, ValueTrack};
/// // From 170° to -170°: the short way is through 180°, not back through 0°.
/// let keys = vec![ValueKey::new(0.0, Angle::degrees(170.0)), ValueKey::new(1.0, Angle::degrees(-170.0))];
/// let track = ValueTrack::new(keys, AngleMode::Shortest).unwrap();
/// assert!((track.sample(0.5).to_degrees().abs() - 180.0).abs() < 1e-9);
/// ```
#[derive(Clone, Debug)]
pub struct ValueTrack<V: Animatable> {
    track: Track<V::Rep>,
    settings: V::Settings,
}

impl<V: Animatable> ValueTrack<V> {
    /// Builds the track; the keys' interpolation and handle types apply to the
    /// representation.
    ///
    /// # Errors
    /// As [`Track::new`].
    pub fn new(keys: Vec<ValueKey<V>>, settings: V::Settings) -> Result<Self> {
        let values: Vec<V> = keys.iter().map(|k| k.value.clone()).collect();
        let reps = V::encode(&values, &settings);
        let rep_keys = keys
            .into_iter()
            .zip(reps)
            .map(|(k, rep)| {
                Key::new(k.time, rep)
                    .with_interpolation(k.interpolation)
                    .with_handle_type(k.handle_type)
            })
            .collect();
        Ok(ValueTrack {
            track: Track::new(rep_keys)?,
            settings,
        })
    }

    /// The value at time `t`.
    pub fn sample(&self, t: f64) -> V {
        V::decode(self.track.sample(t), &self.settings)
    }

    /// The track of representations.
    pub fn representation(&self) -> &Track<V::Rep> {
        &self.track
    }
}

/// A key of a [`ValueTrack`]: a time, a value, and the interpolation and handle type
/// of the segment after it (applied to the representation).
#[derive(Clone, Debug, PartialEq)]
pub struct ValueKey<V> {
    /// When.
    pub time: f64,
    /// The value.
    pub value: V,
    /// The mode of the segment to the next key.
    pub interpolation: Interpolation,
    /// How Bezier handles are computed (free handles are zero-length here).
    pub handle_type: HandleType,
}

impl<V> ValueKey<V> {
    /// A key with linear interpolation.
    pub fn new(time: f64, value: V) -> Self {
        ValueKey {
            time,
            value,
            interpolation: Interpolation::Linear,
            handle_type: HandleType::Free,
        }
    }
    /// The same key with another interpolation mode.
    pub fn with_interpolation(mut self, interpolation: Interpolation) -> Self {
        self.interpolation = interpolation;
        self
    }
    /// The same key with computed handles.
    pub fn with_handle_type(mut self, handle_type: HandleType) -> Self {
        self.handle_type = handle_type;
        self
    }
}

/// An angle in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angle {
    /// The angle in radians.
    pub radians: f64,
}

impl Angle {
    /// An angle in radians.
    pub fn radians(radians: f64) -> Self {
        Angle { radians }
    }
    /// An angle in degrees.
    pub fn degrees(degrees: f64) -> Self {
        Angle {
            radians: degrees.to_radians(),
        }
    }
    /// In degrees.
    pub fn to_degrees(self) -> f64 {
        self.radians.to_degrees()
    }
}

/// How an angle track goes from key to key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AngleMode {
    /// The shorter way round (each key moved by whole turns to within half a turn of the
    /// previous one), for orientations given modulo a turn.
    Shortest,
    /// The angles as given, so a joint can spin more than half a turn between keys.
    Unwrapped,
}

impl Animatable for Angle {
    type Rep = f64;
    type Settings = AngleMode;
    fn encode(values: &[Self], mode: &AngleMode) -> Vec<f64> {
        let tau = std::f64::consts::TAU;
        let mut out: Vec<f64> = Vec::with_capacity(values.len());
        for v in values {
            let a = v.radians;
            let a = match (mode, out.last()) {
                (AngleMode::Shortest, Some(&prev)) => {
                    let d = (a - prev).rem_euclid(tau);
                    prev + if d > std::f64::consts::PI { d - tau } else { d }
                }
                _ => a,
            };
            out.push(a);
        }
        out
    }
    fn decode(rep: f64, _: &AngleMode) -> Self {
        Angle { radians: rep }
    }
}

/// A colour: sRGB-encoded red, green, blue in `[0, 1]` and straight (unpremultiplied)
/// alpha.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Color {
    /// sRGB red.
    pub r: f64,
    /// sRGB green.
    pub g: f64,
    /// sRGB blue.
    pub b: f64,
    /// Opacity.
    pub a: f64,
}

impl Color {
    /// An opaque sRGB colour.
    pub fn rgb(r: f64, g: f64, b: f64) -> Self {
        Color { r, g, b, a: 1.0 }
    }
}

/// The space a colour track interpolates in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorSpace {
    /// The sRGB-encoded values (what CSS did before Color 4; darkens mixtures).
    Srgb,
    /// Linear-light sRGB (physically additive light).
    LinearSrgb,
    /// OKLab (perceptually even; CSS Color 4's default for gradients).
    Oklab,
    /// OKLCh, lightness, chroma and hue, the hue going the way the mode says.
    Oklch(HueMode),
}

/// Which way a hue goes round (CSS Color 4 `hue-interpolation-method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HueMode {
    /// The shorter arc.
    Shorter,
    /// The longer arc.
    Longer,
    /// Always increasing.
    Increasing,
    /// Always decreasing.
    Decreasing,
}

fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn linear_to_srgb(c: f64) -> f64 {
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Linear sRGB to OKLab (Björn Ottosson's matrices).
fn linear_to_oklab(r: f64, g: f64, b: f64) -> [f64; 3] {
    let l = 0.412_221_470_8 * r + 0.536_332_536_3 * g + 0.051_445_992_9 * b;
    let m = 0.211_903_498_2 * r + 0.680_699_545_1 * g + 0.107_396_956_6 * b;
    let s = 0.088_302_461_9 * r + 0.281_718_837_6 * g + 0.629_978_700_5 * b;
    let (l, m, s) = (l.cbrt(), m.cbrt(), s.cbrt());
    [
        0.210_454_255_3 * l + 0.793_617_785_0 * m - 0.004_072_046_8 * s,
        1.977_998_495_1 * l - 2.428_592_205_0 * m + 0.450_593_709_9 * s,
        0.025_904_037_1 * l + 0.782_771_766_2 * m - 0.808_675_766_0 * s,
    ]
}

fn oklab_to_linear(lab: [f64; 3]) -> [f64; 3] {
    let [l, a, b] = lab;
    let l_ = l + 0.396_337_777_4 * a + 0.215_803_757_3 * b;
    let m_ = l - 0.105_561_345_8 * a - 0.063_854_172_8 * b;
    let s_ = l - 0.089_484_177_5 * a - 1.291_485_548_0 * b;
    let (l, m, s) = (l_ * l_ * l_, m_ * m_ * m_, s_ * s_ * s_);
    [
        4.076_741_662_1 * l - 3.307_711_591_3 * m + 0.230_969_929_2 * s,
        -1.268_438_004_6 * l + 2.609_757_401_1 * m - 0.341_319_396_5 * s,
        -0.004_196_086_3 * l - 0.703_418_614_7 * m + 1.707_614_701_0 * s,
    ]
}

impl Animatable for Color {
    /// `(c1, c2, c3, alpha)` with the colour premultiplied by alpha in the Cartesian
    /// spaces (so a fade to transparent does not tint), hue in radians for OKLCh.
    type Rep = DVec4;
    type Settings = ColorSpace;
    fn encode(values: &[Self], space: &ColorSpace) -> Vec<DVec4> {
        let mut out: Vec<DVec4> = Vec::with_capacity(values.len());
        for c in values {
            let lin = [srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)];
            let rep = match space {
                ColorSpace::Srgb => DVec4::new(c.r * c.a, c.g * c.a, c.b * c.a, c.a),
                ColorSpace::LinearSrgb => DVec4::new(lin[0] * c.a, lin[1] * c.a, lin[2] * c.a, c.a),
                ColorSpace::Oklab => {
                    let [l, a, b] = linear_to_oklab(lin[0], lin[1], lin[2]);
                    DVec4::new(l * c.a, a * c.a, b * c.a, c.a)
                }
                ColorSpace::Oklch(mode) => {
                    let [l, a, b] = linear_to_oklab(lin[0], lin[1], lin[2]);
                    let chroma = DVec2::new(a, b).length();
                    let mut hue = b.atan2(a);
                    if let Some(prev) = out.last() {
                        hue = next_hue(prev.z, hue, *mode);
                    }
                    DVec4::new(l, chroma, hue, c.a)
                }
            };
            out.push(rep);
        }
        out
    }
    fn decode(rep: DVec4, space: &ColorSpace) -> Self {
        let alpha = rep.w.clamp(0.0, 1.0);
        let unpremultiply = |x: f64| if rep.w > 0.0 { x / rep.w } else { 0.0 };
        let lin = match space {
            ColorSpace::Srgb => {
                return Color {
                    r: unpremultiply(rep.x),
                    g: unpremultiply(rep.y),
                    b: unpremultiply(rep.z),
                    a: alpha,
                };
            }
            ColorSpace::LinearSrgb => [unpremultiply(rep.x), unpremultiply(rep.y), unpremultiply(rep.z)],
            ColorSpace::Oklab => {
                oklab_to_linear([unpremultiply(rep.x), unpremultiply(rep.y), unpremultiply(rep.z)])
            }
            ColorSpace::Oklch(_) => oklab_to_linear([rep.x, rep.y * rep.z.cos(), rep.y * rep.z.sin()]),
        };
        Color {
            r: linear_to_srgb(lin[0]),
            g: linear_to_srgb(lin[1]),
            b: linear_to_srgb(lin[2]),
            a: alpha,
        }
    }
}

/// The hue `h` (radians) moved by whole turns to go from `prev` the way `mode` says.
fn next_hue(prev: f64, h: f64, mode: HueMode) -> f64 {
    use std::f64::consts::{PI, TAU};
    let d = (h - prev).rem_euclid(TAU); // in [0, 2π)
    let step = match mode {
        HueMode::Shorter => {
            if d > PI {
                d - TAU
            } else {
                d
            }
        }
        HueMode::Longer => {
            if d == 0.0 {
                0.0
            } else if d <= PI {
                d - TAU
            } else {
                d
            }
        }
        HueMode::Increasing => d,
        HueMode::Decreasing => {
            if d == 0.0 {
                0.0
            } else {
                d - TAU
            }
        }
    };
    prev + step
}

/// Euler angles (radians) in a rotation order, animated per axis with each angle
/// unwrapped to within half a turn of the previous key's (so a track never spins the
/// long way round an axis), and turned into a quaternion when asked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Euler {
    /// The three angles, in the order's axis sequence.
    pub angles: glam::DVec3,
    /// The rotation order.
    pub order: glam::EulerRot,
}

impl Euler {
    /// The rotation as a quaternion.
    pub fn to_quat(self) -> glam::DQuat {
        glam::DQuat::from_euler(self.order, self.angles.x, self.angles.y, self.angles.z)
    }
}

impl Animatable for Euler {
    type Rep = glam::DVec3;
    type Settings = glam::EulerRot;
    fn encode(values: &[Self], _: &glam::EulerRot) -> Vec<glam::DVec3> {
        let mut out: Vec<glam::DVec3> = Vec::with_capacity(values.len());
        for v in values {
            let a = v.angles;
            let rep = match out.last() {
                Some(prev) => {
                    let unwrap = |a: f64, p: f64| {
                        let tau = std::f64::consts::TAU;
                        let d = (a - p).rem_euclid(tau);
                        p + if d > std::f64::consts::PI { d - tau } else { d }
                    };
                    glam::DVec3::new(unwrap(a.x, prev.x), unwrap(a.y, prev.y), unwrap(a.z, prev.z))
                }
                None => a,
            };
            out.push(rep);
        }
        out
    }
    fn decode(rep: glam::DVec3, order: &glam::EulerRot) -> Self {
        Euler {
            angles: rep,
            order: *order,
        }
    }
}
