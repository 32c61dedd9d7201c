//! Rig controls: named, descriptive parameters with ranges ("jaw open", "smile",
//! "raise left brow"), each driving blendshape weights through driver curves, so that
//! animators key controls rather than raw weights.
//!
//! A shape's weight is the sum over the controls that drive it of `curve(value)`,
//! clamped to `[0, 1]`; a driver curve is a [`Track`] from the control's value to the
//! weight (any interpolation, so a control can ease a shape in or bring it in late).

use inbetween_anim::{HandleType, Interpolation, Key, Track};

use crate::blendshape::Blendshapes;
use crate::error::{Error, Result};

/// One shape driven by a control through a curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Driver {
    /// The shape's weight index in the model.
    pub shape: usize,
    /// The weight as a function of the control's value.
    pub curve: Track<f32>,
}

/// A named control with its range and drivers.
#[derive(Clone, Debug, PartialEq)]
pub struct Control {
    /// The descriptive name.
    pub name: String,
    /// The allowed values, `lo..=hi`.
    pub range: (f32, f32),
    /// The value at rest.
    pub rest: f32,
    /// The shapes it drives.
    pub drivers: Vec<Driver>,
}

/// A row of the ARKit rig table: control, range, and `(shape, from, to)` drivers.
type ControlRow = (&'static str, (f32, f32), &'static [(&'static str, f32, f32)]);

/// Controls over a blendshape model.
///
/// ```
/// use glam::Vec3;
/// use inbetween_face::{Blendshapes, Mesh, rig::Rig};
/// let neutral = Mesh::new("n", vec![Vec3::ZERO; 3], vec![[0, 1, 2]]).unwrap();
/// let mut model = Blendshapes::new(neutral);
/// model.add_delta("mouthSmile_L", vec![Vec3::X; 3]).unwrap();
/// model.add_delta("mouthFrown_L", vec![-Vec3::X; 3]).unwrap();
/// let mut rig = Rig::new(&model);
/// rig.add_linear("smile", (-1.0, 1.0), 0.0, &[("mouthSmile_L", 0.0, 1.0), ("mouthFrown_L", 0.0, -1.0)]).unwrap();
/// assert_eq!(rig.weights(&[("smile", 0.5)]).unwrap(), vec![0.5, 0.0]);
/// assert_eq!(rig.weights(&[("smile", -1.0)]).unwrap(), vec![0.0, 1.0]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Rig {
    shape_names: Vec<String>,
    controls: Vec<Control>,
}

impl Rig {
    /// A rig with no controls over `model`'s shapes.
    pub fn new(model: &Blendshapes) -> Self {
        Rig {
            shape_names: model.names().map(str::to_string).collect(),
            controls: Vec::new(),
        }
    }

    /// The controls.
    pub fn controls(&self) -> &[Control] {
        &self.controls
    }

    fn shape(&self, name: &str) -> Result<usize> {
        self.shape_names
            .iter()
            .position(|s| s == name)
            .ok_or_else(|| Error::UnknownName {
                kind: "shape",
                name: name.to_string(),
            })
    }

    /// Adds a control whose drivers are given as curves.
    pub fn add(
        &mut self,
        name: &str,
        range: (f32, f32),
        rest: f32,
        drivers: Vec<(&str, Track<f32>)>,
    ) -> Result<()> {
        if !(range.0 < range.1) || !(range.0..=range.1).contains(&rest) {
            return Err(Error::Invalid(format!(
                "control {name:?}: rest {rest} must lie in the range {range:?}"
            )));
        }
        if self.controls.iter().any(|c| c.name == name) {
            return Err(Error::Invalid(format!("a control named {name:?} exists already")));
        }
        let drivers = drivers
            .into_iter()
            .map(|(shape, curve)| {
                Ok(Driver {
                    shape: self.shape(shape)?,
                    curve,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        self.controls.push(Control {
            name: name.to_string(),
            range,
            rest,
            drivers,
        });
        Ok(())
    }

    /// Adds a control driving each shape linearly: `(shape, from, to)` means weight 0 at
    /// the control value `from` rising to 1 at `to` (0 on the far side of `from`).
    pub fn add_linear(
        &mut self,
        name: &str,
        range: (f32, f32),
        rest: f32,
        drivers: &[(&str, f32, f32)],
    ) -> Result<()> {
        let curves = drivers
            .iter()
            .map(|&(shape, from, to)| {
                let keys = if from < to {
                    vec![Key::new(from, 0.0), Key::new(to, 1.0)]
                } else {
                    vec![Key::new(to, 1.0), Key::new(from, 0.0)]
                };
                Track::named(&format!("{name} → {shape}"), keys)
                    .map(|t| (shape, t))
                    .map_err(|e| Error::Invalid(e.to_string()))
            })
            .collect::<Result<Vec<_>>>()?;
        self.add(name, range, rest, curves)
    }

    /// The ARKit-named shapes (as in ICT-FaceKit, Apple's names with `_L`/`_R`) under
    /// descriptive controls; shapes the model lacks are left out, controls with no shape
    /// at all are not made.
    pub fn arkit(model: &Blendshapes) -> Result<Rig> {
        let mut rig = Rig::new(model);
        let has = |s: &str| model.index(s).is_ok();
        // (control, range, [(shape, from, to)])
        let table: &[ControlRow] = &[
            ("jaw open", (0.0, 1.0), &[("jawOpen", 0.0, 1.0)]),
            (
                "jaw sideways",
                (-1.0, 1.0),
                &[("jawLeft", 0.0, -1.0), ("jawRight", 0.0, 1.0)],
            ),
            ("jaw forward", (0.0, 1.0), &[("jawForward", 0.0, 1.0)]),
            (
                "raise left brow",
                (0.0, 1.0),
                &[("browInnerUp_L", 0.0, 1.0), ("browOuterUp_L", 0.0, 1.0)],
            ),
            (
                "raise right brow",
                (0.0, 1.0),
                &[("browInnerUp_R", 0.0, 1.0), ("browOuterUp_R", 0.0, 1.0)],
            ),
            (
                "worry brows",
                (0.0, 1.0),
                &[("browInnerUp_L", 0.0, 1.0), ("browInnerUp_R", 0.0, 1.0)],
            ),
            (
                "frown brows",
                (0.0, 1.0),
                &[("browDown_L", 0.0, 1.0), ("browDown_R", 0.0, 1.0)],
            ),
            ("blink left", (0.0, 1.0), &[("eyeBlink_L", 0.0, 1.0)]),
            ("blink right", (0.0, 1.0), &[("eyeBlink_R", 0.0, 1.0)]),
            (
                "wide eyes",
                (0.0, 1.0),
                &[("eyeWide_L", 0.0, 1.0), ("eyeWide_R", 0.0, 1.0)],
            ),
            (
                "look left-right",
                (-1.0, 1.0),
                &[
                    ("eyeLookOut_L", 0.0, -1.0),
                    ("eyeLookIn_R", 0.0, -1.0),
                    ("eyeLookIn_L", 0.0, 1.0),
                    ("eyeLookOut_R", 0.0, 1.0),
                ],
            ),
            (
                "look up-down",
                (-1.0, 1.0),
                &[
                    ("eyeLookDown_L", 0.0, -1.0),
                    ("eyeLookDown_R", 0.0, -1.0),
                    ("eyeLookUp_L", 0.0, 1.0),
                    ("eyeLookUp_R", 0.0, 1.0),
                ],
            ),
            (
                "smile",
                (-1.0, 1.0),
                &[
                    ("mouthSmile_L", 0.0, 1.0),
                    ("mouthSmile_R", 0.0, 1.0),
                    ("mouthFrown_L", 0.0, -1.0),
                    ("mouthFrown_R", 0.0, -1.0),
                ],
            ),
            ("pucker", (0.0, 1.0), &[("mouthPucker", 0.0, 1.0)]),
            ("funnel", (0.0, 1.0), &[("mouthFunnel", 0.0, 1.0)]),
            (
                "sneer",
                (0.0, 1.0),
                &[("noseSneer_L", 0.0, 1.0), ("noseSneer_R", 0.0, 1.0)],
            ),
            (
                "cheek puff",
                (0.0, 1.0),
                &[("cheekPuff_L", 0.0, 1.0), ("cheekPuff_R", 0.0, 1.0)],
            ),
            (
                "mouth sideways",
                (-1.0, 1.0),
                &[("mouthLeft", 0.0, -1.0), ("mouthRight", 0.0, 1.0)],
            ),
        ];
        for (name, range, drivers) in table {
            let present: Vec<(&str, f32, f32)> = drivers.iter().copied().filter(|(s, _, _)| has(s)).collect();
            if !present.is_empty() {
                rig.add_linear(name, *range, 0.0, &present)?;
            }
        }
        // A smile squints the cheeks too, easing in late (from half a smile to half
        // the squint at a full smile), through auto-clamped Bezier driver curves.
        if let Some(smile) = rig.controls.iter().position(|c| c.name == "smile") {
            for side in ["cheekSquint_L", "cheekSquint_R"] {
                if let Ok(shape) = rig.shape(side) {
                    let keys = [(0.0, 0.0), (0.5, 0.0), (1.0, 0.5)]
                        .iter()
                        .map(|&(t, v)| {
                            Key::new(t, v)
                                .with_interpolation(Interpolation::Bezier)
                                .with_handle_type(HandleType::AutoClamped)
                        })
                        .collect();
                    let curve = Track::named(&format!("smile → {side}"), keys)
                        .map_err(|e| Error::Invalid(e.to_string()))?;
                    rig.controls[smile].drivers.push(Driver { shape, curve });
                }
            }
        }
        Ok(rig)
    }

    /// The control's index by name.
    pub fn index(&self, name: &str) -> Result<usize> {
        self.controls
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| Error::UnknownName {
                kind: "control",
                name: name.to_string(),
            })
    }

    /// The shape weights for control values given by name (the other controls at rest);
    /// a value outside its control's range is an error.
    pub fn weights(&self, values: &[(&str, f32)]) -> Result<Vec<f32>> {
        let mut all: Vec<f32> = self.controls.iter().map(|c| c.rest).collect();
        for &(name, v) in values {
            all[self.index(name)?] = v;
        }
        self.weights_of(&all)
    }

    /// The shape weights for one value per control, in control order.
    pub fn weights_of(&self, values: &[f32]) -> Result<Vec<f32>> {
        if values.len() != self.controls.len() {
            return Err(Error::Mismatch {
                reference: format!("{} controls", self.controls.len()),
                other: "the control values".into(),
                what: format!("{} values", values.len()),
            });
        }
        let mut w = vec![0.0f32; self.shape_names.len()];
        for (c, &v) in self.controls.iter().zip(values) {
            if !(c.range.0..=c.range.1).contains(&v) {
                return Err(Error::OutOfRange {
                    what: format!("control {:?}", c.name),
                    value: v as f64,
                    lo: c.range.0 as f64,
                    hi: c.range.1 as f64,
                });
            }
            for d in &c.drivers {
                w[d.shape] += d.curve.sample(v);
            }
        }
        Ok(w.into_iter().map(|x| x.clamp(0.0, 1.0)).collect())
    }

    /// The shape weights at time `t` of an animation that keys the controls: one track
    /// per keyed control (by name); unkeyed controls rest. Values are clamped into each
    /// control's range (a Bezier key may overshoot).
    pub fn animate(&self, tracks: &[(&str, Track<f32>)], t: f32) -> Result<Vec<f32>> {
        let keyed: Vec<(&str, f32)> = tracks
            .iter()
            .map(|(name, track)| (*name, track.sample(t)))
            .collect();
        self.weights_clamped(&keyed)
    }

    /// [`Rig::weights`] with each value clamped into its control's range first (for
    /// values from curves, which may overshoot a little).
    pub fn weights_clamped(&self, values: &[(&str, f32)]) -> Result<Vec<f32>> {
        let mut all: Vec<f32> = self.controls.iter().map(|c| c.rest).collect();
        for &(name, v) in values {
            let i = self.index(name)?;
            let (lo, hi) = self.controls[i].range;
            if v.is_nan() {
                return Err(Error::OutOfRange {
                    what: format!("control {name:?}"),
                    value: f64::NAN,
                    lo: lo as f64,
                    hi: hi as f64,
                });
            }
            all[i] = v.clamp(lo, hi);
        }
        self.weights_of(&all)
    }
}
