//! Direct manipulation: drag vertices to targets and solve for the blendshape weights
//! that move them there (Lewis and Anjyo's direct-manipulation blendshapes, as surveyed
//! by Lewis et al., *Practice and Theory of Blendshape Facial Models*, 2014), with
//! pinned vertices that should stay put and a per-shape attenuation after Lewis, Mooser,
//! Deng and Neumann's *selected motion attenuation* (2005).
//!
//! With `Bᵥ` the `3 × K` matrix of the shapes' deltas at vertex `v`, `w₀` the current
//! weights, dragged vertices `d` with targets `tᵈ` and pinned vertices `p`, the weights
//! minimise
//!
//! ```text
//! Σ_d |n_d + B_d w − t_d|² + μ Σ_p |B_p (w − w₀)|² + Σₖ λₖ (wₖ − w₀ₖ)²
//! ```
//!
//! within the weight bounds. `λₖ = λ (1 + α·sₖ)` where `sₖ ∈ [0, 1]` is the share of
//! shape `k`'s motion outside the dragged and pinned vertices' neighbourhood: shapes that
//! would mostly move the rest of the face are damped, so a drag at the mouth corner does
//! not pull the brows along through interfering shapes. The problem is a convex
//! quadratic: the normal equations (assembled and Cholesky-factored with `faer` for the
//! unconstrained start) are then solved within the bounds by projected Gauss–Seidel,
//! which converges for a positive definite matrix.

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use glam::Vec3;

use crate::blendshape::Blendshapes;
use crate::error::{Error, Result};

/// A vertex dragged to a target position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    /// The vertex.
    pub vertex: usize,
    /// Where it should go.
    pub target: Vec3,
}

/// The settings of a solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// Vertices that should not move.
    pub pins: Vec<usize>,
    /// `μ`: how strongly pins hold.
    pub pin_strength: f32,
    /// `λ`: the pull towards the current weights.
    pub regularisation: f32,
    /// `α`: the extra damping of shapes that move the rest of the face.
    pub attenuation: f32,
    /// The neighbourhood radius around dragged and pinned vertices for `sₖ`.
    pub radius: f32,
    /// The weight bounds.
    pub bounds: (f32, f32),
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            pins: Vec::new(),
            pin_strength: 10.0,
            regularisation: 1e-3,
            attenuation: 10.0,
            radius: 2.0,
            bounds: (0.0, 1.0),
        }
    }
}

/// The result of a solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The new weights.
    pub weights: Vec<f32>,
    /// The root mean square distance of the dragged vertices to their targets.
    pub residual: f32,
    /// How far the pinned vertices moved (the largest).
    pub pinned_motion: f32,
    /// Gauss–Seidel sweeps taken.
    pub sweeps: usize,
}

/// Solves for the weights that move the dragged vertices to their targets (see the
/// [module docs](self)); `current` are the weights now. Uses the shapes' main targets
/// (in-betweens and correctives are left out of the linear model).
pub fn solve(model: &Blendshapes, current: &[f32], drags: &[Drag], settings: &Settings) -> Result<Solution> {
    let k = model.len();
    let w0 = model.checked_weights(current)?;
    let n = model.neutral().positions().len();
    if drags.is_empty() {
        return Err(Error::Empty("no vertex is dragged".into()));
    }
    for &v in drags.iter().map(|d| &d.vertex).chain(&settings.pins) {
        if v >= n {
            return Err(Error::Invalid(format!("vertex {v} is not one of the {n}")));
        }
    }
    if let Some(d) = drags.iter().find(|d| !d.target.is_finite()) {
        return Err(Error::NonFinite {
            mesh: "drag target".into(),
            vertex: d.vertex,
        });
    }
    let (lo, hi) = settings.bounds;
    if !(lo < hi) || !settings.pin_strength.is_finite() || !(settings.regularisation > 0.0) {
        return Err(Error::Invalid(
            "bounds must be lo < hi and the regularisation positive".into(),
        ));
    }
    // The main target of each shape (coefficient index = shape index for plain shapes).
    let mut unit = vec![0.0f32; k];
    let deltas: Vec<&Vec<Vec3>> = (0..k)
        .map(|s| {
            unit.iter_mut().for_each(|u| *u = 0.0);
            unit[s] = 1.0;
            let c = model.coefficients(&unit).expect("unit weights are valid");
            let main = c.iter().position(|&x| x == 1.0).unwrap_or(s);
            &model.deltas()[main]
        })
        .collect();
    let neutral = model.neutral().positions();
    let current_pose = model.evaluate(&w0)?;
    // sₖ: the share of each shape's motion far from the handled vertices.
    let handled: Vec<Vec3> = drags
        .iter()
        .map(|d| neutral[d.vertex])
        .chain(settings.pins.iter().map(|&p| neutral[p]))
        .collect();
    let near: Vec<bool> = neutral
        .iter()
        .map(|p| handled.iter().any(|h| h.distance(*p) <= settings.radius))
        .collect();
    let share: Vec<f64> = deltas
        .iter()
        .map(|d| {
            let (mut far, mut all) = (0.0f64, 0.0f64);
            for (v, dv) in d.iter().enumerate() {
                let m = dv.length_squared() as f64;
                all += m;
                if !near[v] {
                    far += m;
                }
            }
            if all > 0.0 { far / all } else { 0.0 }
        })
        .collect();
    // Normal equations A w = b.
    let mut a = Mat::<f64>::zeros(k, k);
    let mut b = vec![0.0f64; k];
    let mut add_vertex = |v: usize, scale: f64, rhs: Vec3| {
        for i in 0..k {
            let di = deltas[i][v];
            for j in 0..k {
                let dj = deltas[j][v];
                a[(i, j)] += scale * di.dot(dj) as f64;
            }
            b[i] += scale * di.dot(rhs) as f64;
        }
    };
    for d in drags {
        add_vertex(d.vertex, 1.0, d.target - neutral[d.vertex]);
    }
    let mu = settings.pin_strength as f64;
    for &p in &settings.pins {
        // μ |B_p w − B_p w₀|²: the pinned vertex's current displacement is the target.
        add_vertex(p, mu, current_pose[p] - neutral[p]);
    }
    for i in 0..k {
        let lambda = settings.regularisation as f64 * (1.0 + settings.attenuation as f64 * share[i]);
        a[(i, i)] += lambda;
        b[i] += lambda * w0[i] as f64;
    }
    // The unconstrained minimum as the start, then projected Gauss–Seidel.
    let rhs = Mat::from_fn(k, 1, |i, _| b[i]);
    let start = a
        .llt(Side::Lower)
        .map(|llt| llt.solve(&rhs))
        .map_err(|e| Error::Invalid(format!("the normal equations are not positive definite: {e:?}")))?;
    let mut w: Vec<f64> = (0..k)
        .map(|i| start[(i, 0)].clamp(lo as f64, hi as f64))
        .collect();
    let mut sweeps = 0;
    for sweep in 1..=10_000 {
        sweeps = sweep;
        let mut change = 0.0f64;
        for i in 0..k {
            let sum: f64 = (0..k).filter(|&j| j != i).map(|j| a[(i, j)] * w[j]).sum();
            let new = ((b[i] - sum) / a[(i, i)]).clamp(lo as f64, hi as f64);
            change = change.max((new - w[i]).abs());
            w[i] = new;
        }
        if change < 1e-9 {
            break;
        }
    }
    let weights: Vec<f32> = w.iter().map(|&x| x as f32).collect();
    let posed = model.evaluate(&weights)?;
    let residual = (drags
        .iter()
        .map(|d| posed[d.vertex].distance_squared(d.target))
        .sum::<f32>()
        / drags.len() as f32)
        .sqrt();
    let pinned_motion = settings
        .pins
        .iter()
        .map(|&p| posed[p].distance(current_pose[p]))
        .fold(0.0f32, f32::max);
    Ok(Solution {
        weights,
        residual,
        pinned_motion,
        sweeps,
    })
}
