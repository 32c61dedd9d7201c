//! Rotation tracks: unit quaternions interpolated by slerp (the short way), nlerp, or
//! SQUAD, a C1 rotation spline, with non-uniform key times.

use glam::{DQuat, DVec3};

use crate::error::{Error, Result};
use crate::track::Extrapolation;

/// How a rotation track goes from key to key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RotationMode {
    /// Hold the key's rotation (a step).
    Step,
    /// Normalised linear interpolation: cheap, the right path, uneven speed.
    Nlerp,
    /// Spherical linear interpolation: constant angular speed along the great arc; C0
    /// at the keys.
    Slerp,
    /// Shoemake's spherical quadrangle interpolation with inner quaternions chosen so
    /// the angular velocity is continuous at every key for any key spacing (C1).
    Squad,
}

/// A track of rotations.
///
/// The keys are normalised (a non-unit quaternion is taken as the rotation it scales),
/// and each is flipped to the hemisphere of the previous one (`q` and `-q` are the same
/// rotation), so every segment takes the short way; a zero quaternion is an error.
///
/// ```
/// use inbetween_anim::rotation::{RotationMode, RotationTrack};
/// use glam::{DQuat, DVec3};
/// let track = RotationTrack::new(
///     vec![(0.0, DQuat::IDENTITY), (2.0, DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2))],
///     RotationMode::Slerp,
/// )
/// .unwrap();
/// let half = track.sample(1.0);
/// assert!(half.angle_between(DQuat::from_rotation_z(std::f64::consts::FRAC_PI_4)) < 1e-7);
/// ```
#[derive(Clone, Debug)]
pub struct RotationTrack {
    times: Vec<f64>,
    rotations: Vec<DQuat>,
    /// SQUAD's inner quaternions `(aᵢ, bᵢ)` per key.
    inner: Vec<(DQuat, DQuat)>,
    mode: RotationMode,
    before: Extrapolation,
    after: Extrapolation,
}

impl RotationTrack {
    /// A track from `(time, rotation)` keys in time order.
    ///
    /// # Errors
    /// `EmptyTrack`, `NonFiniteTime`, `UnsortedKeys`, `TripleKey` as for tracks;
    /// `NonFiniteValue` for a non-finite or zero quaternion.
    pub fn new(keys: Vec<(f64, DQuat)>, mode: RotationMode) -> Result<Self> {
        if keys.is_empty() {
            return Err(Error::EmptyTrack);
        }
        let mut times = Vec::with_capacity(keys.len());
        let mut rotations: Vec<DQuat> = Vec::with_capacity(keys.len());
        for (i, &(t, q)) in keys.iter().enumerate() {
            if !t.is_finite() {
                return Err(Error::NonFiniteTime { index: i, time: t });
            }
            if let Some(&prev) = times.last() {
                if t < prev {
                    return Err(Error::UnsortedKeys {
                        index: i,
                        time: t,
                        previous: prev,
                    });
                }
                if i > 1 && t == prev && times[i - 2] == prev {
                    return Err(Error::TripleKey { index: i, time: t });
                }
            }
            let len = q.length();
            if !q.is_finite() || !(len > 1e-300) {
                return Err(Error::NonFiniteValue {
                    index: i,
                    what: "rotation (zero or not finite)",
                });
            }
            let mut q = q / len;
            if let Some(&prev) = rotations.last()
                && prev.dot(q) < 0.0
            {
                q = -q;
            }
            times.push(t);
            rotations.push(q);
        }
        let inner = squad_inner(&times, &rotations);
        Ok(RotationTrack {
            times,
            rotations,
            inner,
            mode,
            before: Extrapolation::Constant,
            after: Extrapolation::Constant,
        })
    }

    /// The same track with extrapolation before the first and after the last key
    /// (`Linear` holds the end rotation, as there is no rotation velocity to continue
    /// by without choosing one; `CycleWithOffset` cycles).
    pub fn with_extrapolation(mut self, before: Extrapolation, after: Extrapolation) -> Self {
        self.before = before;
        self.after = after;
        self
    }

    /// The rotation at time `t`.
    pub fn sample(&self, t: f64) -> DQuat {
        let t = self.wrap(t);
        let n = self.times.len();
        let i = self.times.partition_point(|&k| k <= t);
        if i == 0 {
            return self.rotations[0];
        }
        if i >= n {
            return self.rotations[n - 1];
        }
        let (t0, t1) = (self.times[i - 1], self.times[i]);
        let (q0, q1) = (self.rotations[i - 1], self.rotations[i]);
        if t == t0 || !(t1 > t0) {
            return q0;
        }
        let s = (t - t0) / (t1 - t0);
        match self.mode {
            RotationMode::Step => q0,
            RotationMode::Nlerp => (q0 * (1.0 - s) + q1 * s).normalize(),
            RotationMode::Slerp => slerp(q0, q1, s),
            RotationMode::Squad => {
                let (a, b) = (self.inner[i - 1].0, self.inner[i].1);
                slerp(slerp(q0, q1, s), slerp(a, b, s), 2.0 * s * (1.0 - s))
            }
        }
    }

    fn wrap(&self, t: f64) -> f64 {
        let (a, b) = (self.times[0], self.times[self.times.len() - 1]);
        let len = b - a;
        let mode = if t < a {
            self.before
        } else if t > b {
            self.after
        } else {
            return t;
        };
        if !(len > 0.0) {
            return t;
        }
        match mode {
            Extrapolation::Constant | Extrapolation::Linear => t,
            Extrapolation::Cycle | Extrapolation::CycleWithOffset => a + (t - a).rem_euclid(len),
            Extrapolation::PingPong => {
                let x = (t - a).rem_euclid(2.0 * len);
                a + if x > len { 2.0 * len - x } else { x }
            }
        }
    }
}

/// Slerp along the arc from `q0` towards `q1` as given (the keys are already in one
/// hemisphere; the inner quaternions need their own sign).
fn slerp(q0: DQuat, q1: DQuat, s: f64) -> DQuat {
    let dot = q0.dot(q1).clamp(-1.0, 1.0);
    if dot > 0.9995 {
        return (q0 * (1.0 - s) + q1 * s).normalize();
    }
    let theta = dot.acos();
    let sin = theta.sin();
    (q0 * (((1.0 - s) * theta).sin() / sin) + q1 * ((s * theta).sin() / sin)).normalize()
}

/// The rotation vector (axis times angle) of `q0⁻¹ q1`.
fn relative(q0: DQuat, q1: DQuat) -> DVec3 {
    let r = q0.conjugate() * q1;
    let r = if r.w < 0.0 { -r } else { r };
    r.to_scaled_axis()
}

/// SQUAD's inner quaternions for non-uniform times. With `φ₋`, `φ₊` the rotation vectors
/// to the previous and next keys and `h₋`, `h₊` the intervals, the angular velocity at a
/// key is the interval-weighted mean of the secants, `ω = (h₊ φ₋/h₋ + h₋ φ₊/h₊)/(h₋ + h₊)`
/// (one-sided at the ends); the segment's start derivative `φ₊ + 2 log(q⁻¹a)` must equal
/// `h₊ ω` and the previous one's end derivative `φ₋ - 2 log(q⁻¹b)` must equal `h₋ ω`, so
/// `a = q exp((h₊ω - φ₊)/2)` and `b = q exp(-(h₋ω - φ₋)/2)` (rotation vectors; with equal
/// intervals this is Shoemake's `q exp(-(log(q⁻¹q₊) + log(q⁻¹q₋))/4)`).
fn squad_inner(times: &[f64], q: &[DQuat]) -> Vec<(DQuat, DQuat)> {
    let n = q.len();
    (0..n)
        .map(|i| {
            let h_minus = if i > 0 { times[i] - times[i - 1] } else { 0.0 };
            let h_plus = if i + 1 < n { times[i + 1] - times[i] } else { 0.0 };
            let phi_minus = if i > 0 {
                relative(q[i - 1], q[i])
            } else {
                DVec3::ZERO
            };
            let phi_plus = if i + 1 < n {
                relative(q[i], q[i + 1])
            } else {
                DVec3::ZERO
            };
            let omega = match (h_minus > 0.0, h_plus > 0.0) {
                (true, true) => {
                    (phi_minus * (h_plus / h_minus) + phi_plus * (h_minus / h_plus)) / (h_minus + h_plus)
                }
                (true, false) => phi_minus / h_minus,
                (false, true) => phi_plus / h_plus,
                (false, false) => DVec3::ZERO,
            };
            let a = q[i] * DQuat::from_scaled_axis((omega * h_plus - phi_plus) * 0.5);
            let b = q[i] * DQuat::from_scaled_axis(-(omega * h_minus - phi_minus) * 0.5);
            (a, b)
        })
        .collect()
}
