//! Blendshapes: a neutral mesh plus weighted deltas,
//!
//! ```text
//! p = n + Σₖ cₖ(w) Δₖ,
//! ```
//!
//! where every stored delta `Δₖ` gets a coefficient `cₖ` from the user's weights `w`:
//! a plain shape its weight; a shape with in-between targets (Maya's and Blender's
//! in-betweens: a target that applies at an intermediate weight) the piecewise-linear
//! blend of its targets through `(0, 0)`, `(w₁, Δ₁)`, …, `(1, Δ)`; a corrective
//! (combination) shape the product of its drivers' weights. Weights outside a range can
//! be clamped or rejected ([`WeightPolicy`]).

use glam::Vec3;

use crate::error::{Error, Result};
use crate::gltf_io::MorphModel;
use crate::mesh::{Mesh, check_finite};

/// What happens to a weight outside the allowed range.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum WeightPolicy {
    /// Any finite weight is used as given (extrapolating shapes).
    #[default]
    Free,
    /// Weights are clamped into `lo..=hi`.
    Clamp(f32, f32),
    /// A weight outside `lo..=hi` is an error.
    Reject(f32, f32),
}

/// A user-facing shape: its targets, by the weight at which each applies fully.
#[derive(Clone, Debug, PartialEq)]
struct Shape {
    name: String,
    /// `(weight, delta index)`, sorted by weight; the main target is at 1.
    targets: Vec<(f32, usize)>,
}

/// A corrective shape, applied with the product of its drivers' weights.
#[derive(Clone, Debug, PartialEq)]
struct Corrective {
    name: String,
    drivers: Vec<usize>,
    delta: usize,
}

/// A blendshape model (see the [module docs](self)).
///
/// ```
/// use glam::Vec3;
/// use inbetween_face::{Blendshapes, Mesh};
/// let neutral = Mesh::new("neutral", vec![Vec3::ZERO; 3], vec![[0, 1, 2]]).unwrap();
/// let mut model = Blendshapes::new(neutral);
/// let up = model.add_delta("up", vec![Vec3::Y; 3]).unwrap();
/// // An in-between: at weight 0.5 the shape is already at 0.8 of the way, sideways.
/// model.add_inbetween("up", 0.5, vec![Vec3::new(0.3, 0.8, 0.0); 3]).unwrap();
/// let p = model.evaluate(&[0.5]).unwrap();
/// assert!((p[0] - Vec3::new(0.3, 0.8, 0.0)).length() < 1e-6);
/// let p = model.evaluate(&[1.0]).unwrap();
/// assert!((p[0] - Vec3::Y).length() < 1e-6);
/// # let _ = up;
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Blendshapes {
    neutral: Mesh,
    shapes: Vec<Shape>,
    correctives: Vec<Corrective>,
    deltas: Vec<Vec<Vec3>>,
    policy: WeightPolicy,
}

impl Blendshapes {
    /// A model with no shapes yet.
    pub fn new(neutral: Mesh) -> Self {
        Blendshapes {
            neutral,
            shapes: Vec::new(),
            correctives: Vec::new(),
            deltas: Vec::new(),
            policy: WeightPolicy::Free,
        }
    }

    /// The model of a glTF mesh's morph targets (delta form, as glTF stores them).
    pub fn from_morph_model(model: &MorphModel) -> Result<Self> {
        let mut out = Blendshapes::new(model.mesh.clone());
        for (name, delta) in &model.targets {
            out.add_delta(name, delta.clone())?;
        }
        Ok(out)
    }

    /// The same model with a weight policy.
    pub fn with_policy(mut self, policy: WeightPolicy) -> Self {
        self.policy = policy;
        self
    }

    /// The neutral mesh.
    pub fn neutral(&self) -> &Mesh {
        &self.neutral
    }

    /// The shape names, in weight order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.shapes.iter().map(|s| s.name.as_str())
    }

    /// The number of shapes (the length of a weight vector).
    pub fn len(&self) -> usize {
        self.shapes.len()
    }

    /// Whether the model has no shapes.
    pub fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }

    /// The index of the shape called `name`.
    pub fn index(&self, name: &str) -> Result<usize> {
        self.shapes
            .iter()
            .position(|s| s.name == name)
            .ok_or_else(|| Error::UnknownName {
                kind: "shape",
                name: name.to_string(),
            })
    }

    /// A weight vector from `(shape name, weight)` pairs, the other shapes at 0.
    ///
    /// # Errors
    /// `UnknownName` for a name the model does not have.
    pub fn weights_of(&self, set: &[(&str, f32)]) -> Result<Vec<f32>> {
        let mut w = vec![0.0; self.shapes.len()];
        for &(name, v) in set {
            w[self.index(name)?] = v;
        }
        Ok(w)
    }

    /// The stored deltas (main targets, in-betweens and correctives, in the order
    /// [`Blendshapes::coefficients`] weighs them).
    pub fn deltas(&self) -> &[Vec<Vec3>] {
        &self.deltas
    }

    fn store(&mut self, name: &str, delta: Vec<Vec3>) -> Result<usize> {
        check_finite(name, &delta)?;
        let n = self.neutral.positions().len();
        if delta.len() != n {
            return Err(Error::Mismatch {
                reference: self.neutral.name().to_string(),
                other: name.to_string(),
                what: format!("{} deltas for {n} vertices", delta.len()),
            });
        }
        self.deltas.push(delta);
        Ok(self.deltas.len() - 1)
    }

    /// Adds a shape from its per-vertex displacement; returns its weight index.
    pub fn add_delta(&mut self, name: &str, delta: Vec<Vec3>) -> Result<usize> {
        if self.shapes.iter().any(|s| s.name == name) {
            return Err(Error::Invalid(format!("a shape named {name:?} exists already")));
        }
        let d = self.store(name, delta)?;
        self.shapes.push(Shape {
            name: name.to_string(),
            targets: vec![(1.0, d)],
        });
        Ok(self.shapes.len() - 1)
    }

    /// Adds a shape from an absolute target pose (which must correspond to the neutral
    /// mesh); the stored delta is `target − neutral`.
    pub fn add_target(&mut self, name: &str, target: &Mesh) -> Result<usize> {
        self.neutral.corresponds(target)?;
        let delta = self.difference(target);
        self.add_delta(name, delta)
    }

    fn difference(&self, target: &Mesh) -> Vec<Vec3> {
        target
            .positions()
            .iter()
            .zip(self.neutral.positions())
            .map(|(&t, &n)| t - n)
            .collect()
    }

    /// Adds an in-between target to the shape `name`: the displacement it has at
    /// `weight` (positive, not 1 and not a weight it has already).
    pub fn add_inbetween(&mut self, name: &str, weight: f32, delta: Vec<Vec3>) -> Result<()> {
        let s = self.index(name)?;
        if !(weight > 0.0) || !weight.is_finite() || self.shapes[s].targets.iter().any(|&(w, _)| w == weight)
        {
            return Err(Error::Invalid(format!(
                "{name}: an in-between needs a new positive weight, not {weight}"
            )));
        }
        let d = self.store(&format!("{name} at {weight}"), delta)?;
        let targets = &mut self.shapes[s].targets;
        targets.push((weight, d));
        targets.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(())
    }

    /// Adds an in-between from an absolute pose (see [`Blendshapes::add_inbetween`]).
    pub fn add_inbetween_target(&mut self, name: &str, weight: f32, target: &Mesh) -> Result<()> {
        self.neutral.corresponds(target)?;
        let delta = self.difference(target);
        self.add_inbetween(name, weight, delta)
    }

    /// Adds a corrective (combination) shape, applied with the product of the weights of
    /// the shapes it names: it fixes what the drivers do wrong together.
    pub fn add_corrective(&mut self, name: &str, drivers: &[&str], delta: Vec<Vec3>) -> Result<()> {
        if drivers.is_empty() {
            return Err(Error::Empty(format!("corrective {name:?} has no drivers")));
        }
        let drivers = drivers
            .iter()
            .map(|d| self.index(d))
            .collect::<Result<Vec<_>>>()?;
        let delta = self.store(name, delta)?;
        self.correctives.push(Corrective {
            name: name.to_string(),
            drivers,
            delta,
        });
        Ok(())
    }

    /// The names of the corrective shapes.
    pub fn corrective_names(&self) -> impl Iterator<Item = &str> {
        self.correctives.iter().map(|c| c.name.as_str())
    }

    /// The weights after the policy: validated (one per shape, finite) and clamped or
    /// rejected by range.
    pub fn checked_weights(&self, weights: &[f32]) -> Result<Vec<f32>> {
        if weights.len() != self.shapes.len() {
            return Err(Error::Mismatch {
                reference: format!("{} shapes", self.shapes.len()),
                other: "the weight vector".into(),
                what: format!("{} weights", weights.len()),
            });
        }
        weights
            .iter()
            .enumerate()
            .map(|(k, &w)| {
                let out_of = |lo: f32, hi: f32| Error::OutOfRange {
                    what: format!("weight of {}", self.shapes[k].name),
                    value: w as f64,
                    lo: lo as f64,
                    hi: hi as f64,
                };
                if !w.is_finite() {
                    return Err(out_of(f32::MIN, f32::MAX));
                }
                match self.policy {
                    WeightPolicy::Free => Ok(w),
                    WeightPolicy::Clamp(lo, hi) => Ok(w.clamp(lo, hi)),
                    WeightPolicy::Reject(lo, hi) if w < lo || w > hi => Err(out_of(lo, hi)),
                    WeightPolicy::Reject(..) => Ok(w),
                }
            })
            .collect()
    }

    /// The coefficient of every stored delta for the shape weights `weights`.
    pub fn coefficients(&self, weights: &[f32]) -> Result<Vec<f32>> {
        let w = self.checked_weights(weights)?;
        let mut c = vec![0.0; self.deltas.len()];
        for (shape, &weight) in self.shapes.iter().zip(&w) {
            inbetween_coefficients(&shape.targets, weight, &mut c);
        }
        for corrective in &self.correctives {
            c[corrective.delta] = corrective.drivers.iter().map(|&d| w[d]).product();
        }
        Ok(c)
    }

    /// The mesh positions for the shape weights `weights` (one per shape).
    pub fn evaluate(&self, weights: &[f32]) -> Result<Vec<Vec3>> {
        let c = self.coefficients(weights)?;
        let mut out = self.neutral.positions().to_vec();
        for (delta, &ck) in self.deltas.iter().zip(&c) {
            if ck != 0.0 {
                for (p, d) in out.iter_mut().zip(delta) {
                    *p += *d * ck;
                }
            }
        }
        Ok(out)
    }
}

/// Adds the coefficients of a shape's targets at `weight`: the piecewise-linear blend
/// through `(0, 0)` and `(wᵢ, Δᵢ)`, extended linearly past the last and below zero.
fn inbetween_coefficients(targets: &[(f32, usize)], weight: f32, c: &mut [f32]) {
    if weight == 0.0 {
        return;
    }
    // The piece [a, b] holding the weight, with a = 0 (no delta) below the first target.
    let k = targets
        .iter()
        .position(|&(w, _)| weight <= w)
        .unwrap_or(targets.len() - 1);
    let (wb, db) = targets[k];
    let (wa, da) = if k == 0 {
        (0.0, None)
    } else {
        (targets[k - 1].0, Some(targets[k - 1].1))
    };
    let f = (weight - wa) / (wb - wa);
    c[db] += f;
    if let Some(da) = da {
        c[da] += 1.0 - f;
    }
}
