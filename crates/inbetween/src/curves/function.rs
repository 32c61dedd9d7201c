//! Parametric function curves: the sine oscillator, the circle, and closures.

use core::marker::PhantomData;

use crate::curve::{Curve, Differentiable, ScalarOf};
use crate::error::{Error, Result};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector, Vector2};

/// A sine oscillator: `Q(t) = centre + amplitude · sin(2π f t + φ)` for `0 ≤ t ≤ 1`.
///
/// The course maps `0 ≤ t ≤ 1` onto `0 ≤ θ ≤ 2π` (one full swing for `f = 1`), and onto
/// a chosen range `[min, max]` for an angle swinging between limits (a pendulum, a
/// wagging tail): [`between`](Sine::between) sets `centre = (min+max)/2`,
/// `amplitude = (max-min)/2`. The amplitude may be a vector (a 2-D bobbing motion).
///
/// # Interpolation
/// `Q(0) = centre + amplitude · sin φ`; the range `[centre - |A|, centre + |A|]` is
/// reached at the peaks.
///
/// # Tangency
/// `Q⁽ᵏ⁾(t) = amplitude · ω^k · sin(ω t + φ + kπ/2)`, `ω = 2π f`.
///
/// # Continuity
/// C^∞ and periodic with period `1/f`; defined for every `t`.
///
/// # Usage
/// ```
/// use inbetween::{Curve, Sine};
/// // A joint swinging between -30° and 60°.
/// let swing = Sine::between(-30.0f64, 60.0).unwrap();
/// assert!((swing.eval(0.25) - 60.0).abs() < 1e-12);
/// assert!((swing.eval(0.75) + 30.0).abs() < 1e-12);
/// assert!((swing.eval(0.0) - 15.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sine<P: Vector> {
    /// The value the oscillation swings around.
    pub center: P,
    /// Half the peak-to-peak swing.
    pub amplitude: P,
    /// Cycles per unit parameter `f`.
    pub frequency: P::Scalar,
    /// Phase offset `φ` in radians.
    pub phase: P::Scalar,
}

impl<P: Vector> Sine<P> {
    /// `center + amplitude · sin(2π frequency t + phase)`.
    ///
    /// # Errors
    /// `NonFinitePoint` (0 = centre, 1 = amplitude) or `NonFiniteValue` for the
    /// frequency or phase.
    pub fn new(center: P, amplitude: P, frequency: P::Scalar, phase: P::Scalar) -> Result<Self> {
        crate::error::check_finite(&[center, amplitude])?;
        if !frequency.is_finite() {
            return Err(Error::NonFiniteValue { name: "frequency" });
        }
        if !phase.is_finite() {
            return Err(Error::NonFiniteValue { name: "phase" });
        }
        Ok(Sine {
            center,
            amplitude,
            frequency,
            phase,
        })
    }

    /// One cycle of `sin 2πt`: `0 ≤ t ≤ 1` onto `0 ≤ θ ≤ 2π`, values in `[-1, 1]` (scaled
    /// by `amplitude`).
    ///
    /// # Errors
    /// `NonFinitePoint` when `amplitude` is not finite.
    pub fn unit(amplitude: P) -> Result<Self> {
        Self::new(P::ZERO, amplitude, P::Scalar::ONE, P::Scalar::ZERO)
    }

    /// One cycle swinging between `min` and `max` (starting at the middle, rising).
    ///
    /// # Errors
    /// `NonFinitePoint` for a non-finite limit.
    pub fn between(min: P, max: P) -> Result<Self> {
        let half = P::Scalar::from_f64(0.5);
        crate::error::check_finite(&[min, max])?;
        Self::new(
            (min + max) * half,
            (max - min) * half,
            P::Scalar::ONE,
            P::Scalar::ZERO,
        )
    }

    /// The angular frequency `ω = 2π f`.
    pub fn omega(&self) -> P::Scalar {
        P::Scalar::TAU() * self.frequency
    }
}

impl<P: Vector> Curve for Sine<P> {
    type Point = P;
    fn eval(&self, t: P::Scalar) -> P {
        self.center + self.amplitude * (self.omega() * t + self.phase).sin()
    }
}

impl<P: Vector> Differentiable for Sine<P> {
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        if order == 0 {
            return self.eval(t);
        }
        let w = self.omega();
        let angle = w * t + self.phase + P::Scalar::FRAC_PI_2() * P::Scalar::from_usize(order % 4);
        self.amplitude * (w.powi(order as i32) * angle.sin())
    }
    fn max_derivative_order(&self) -> usize {
        4
    }
}

impl<P: Vector> crate::curve::BoundingBox for Sine<P> {
    /// Exact: every coordinate follows the same `sin θ`, `θ = ωt + φ`, so the box is
    /// `center + amplitude · [min sin θ, max sin θ]` over the domain's range of `θ` (the
    /// ends, and the peaks `θ = π/2 + kπ` inside it).
    ///
    /// ```
    /// use inbetween::{BoundingBox, Sine};
    /// // A quarter cycle from the middle up to the peak.
    /// let s = Sine::new(1.0f64, 2.0, 0.25, 0.0).unwrap();
    /// let b = s.bounding_box();
    /// assert!((b.min - 1.0).abs() < 1e-15 && (b.max - 3.0).abs() < 1e-15);
    /// ```
    fn bounding_box(&self) -> crate::measure::Aabb<P> {
        let (t0, t1) = self.domain();
        let (w, phase) = (self.omega(), self.phase);
        let (a, b) = (w * t0 + phase, w * t1 + phase);
        let (lo_angle, hi_angle) = if a <= b { (a, b) } else { (b, a) };
        let (mut lo, mut hi) = (
            lo_angle.sin().min(hi_angle.sin()),
            lo_angle.sin().max(hi_angle.sin()),
        );
        let pi = P::Scalar::PI();
        if hi_angle - lo_angle >= P::Scalar::TAU() {
            lo = -P::Scalar::ONE;
            hi = P::Scalar::ONE;
        } else {
            // Peaks π/2 + kπ inside: sin is +1 for even k, -1 for odd k.
            let first = ((lo_angle - pi * P::Scalar::from_f64(0.5)) / pi).ceil();
            let mut k = first;
            while pi * P::Scalar::from_f64(0.5) + k * pi <= hi_angle {
                let even = (k.to_f64().rem_euclid(2.0)) < 0.5;
                if even {
                    hi = P::Scalar::ONE;
                } else {
                    lo = -P::Scalar::ONE;
                }
                k += P::Scalar::ONE;
            }
        }
        let (p, q) = (
            self.center + self.amplitude * lo,
            self.center + self.amplitude * hi,
        );
        crate::measure::Aabb {
            min: p.min_by_component(q),
            max: p.max_by_component(q),
        }
    }
}

/// A circle in the course's form `x = a + r sin t`, `y = b + r cos t`, `0 ≤ t ≤ 2π`.
///
/// Starts at the top `(a, b + r)` and runs clockwise (for y up).
///
/// # Interpolation
/// Every point is at distance `r` from the centre `(a, b)`.
///
/// # Tangency
/// `Q'(t) = (r cos t, -r sin t)`, of constant length `r` (uniform speed).
///
/// # Continuity
/// C^∞ and periodic with period `2π`.
///
/// # Usage
/// ```
/// use inbetween::{Circle, Curve};
/// use glam::DVec2;
/// let c = Circle::new(DVec2::new(1.0, 2.0), 3.0).unwrap();
/// assert_eq!(c.eval(0.0), DVec2::new(1.0, 5.0));
/// assert!((c.eval(std::f64::consts::FRAC_PI_2) - DVec2::new(4.0, 2.0)).length() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Circle<P: Vector> {
    /// The centre `(a, b)`.
    pub center: P,
    /// The radius `r`.
    pub radius: P::Scalar,
}

impl<P: Vector2> Circle<P> {
    /// The circle of `radius` about `center`.
    ///
    /// # Errors
    /// `NonFinitePoint` for the centre, `NonFiniteValue` or `NotPositive` for the radius
    /// (a zero radius is allowed: a point).
    pub fn new(center: P, radius: P::Scalar) -> Result<Self> {
        crate::error::check_finite(&[center])?;
        if !radius.is_finite() {
            return Err(Error::NonFiniteValue { name: "radius" });
        }
        if radius < P::Scalar::ZERO {
            return Err(Error::NotPositive {
                name: "radius",
                value: radius.to_f64(),
            });
        }
        Ok(Circle { center, radius })
    }
}

impl<P: Vector2> Curve for Circle<P> {
    type Point = P;
    fn eval(&self, t: P::Scalar) -> P {
        let (s, c) = t.sin_cos();
        self.center + P::new(s, c) * self.radius
    }
    fn domain(&self) -> (P::Scalar, P::Scalar) {
        (P::Scalar::ZERO, P::Scalar::TAU())
    }
}

impl<P: Vector2> Differentiable for Circle<P> {
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        if order == 0 {
            return self.eval(t);
        }
        let (s, c) = (t + P::Scalar::FRAC_PI_2() * P::Scalar::from_usize(order % 4)).sin_cos();
        P::new(s, c) * self.radius
    }
    fn max_derivative_order(&self) -> usize {
        4
    }
}

impl<P: Vector2> crate::curve::BoundingBox for Circle<P> {
    /// The whole circle: `center ± r` on each axis (exact, the domain being `[0, 2π]`).
    fn bounding_box(&self) -> crate::measure::Aabb<P> {
        let r = P::new(self.radius, self.radius);
        crate::measure::Aabb {
            min: self.center - r,
            max: self.center + r,
        }
    }
}

/// A curve given by a user function `t ↦ Q(t)` over a domain.
///
/// Attach exact derivatives with [`with_derivatives`](FnCurve::with_derivatives) to make
/// it [`Differentiable`]; without them it only evaluates (no silent finite differences).
///
/// # Usage
/// ```
/// use inbetween::{Curve, Differentiable, FnCurve};
/// use glam::DVec2;
/// // A parabola with its exact derivatives.
/// let f = FnCurve::new((-1.0, 1.0), |t: f64| DVec2::new(t, t * t)).unwrap()
///     .with_derivatives(|t: f64, k| match k {
///         0 => DVec2::new(t, t * t),
///         1 => DVec2::new(1.0, 2.0 * t),
///         2 => DVec2::new(0.0, 2.0),
///         _ => DVec2::ZERO,
///     });
/// assert_eq!(f.domain(), (-1.0, 1.0));
/// assert_eq!(f.derivative(0.5, 1), DVec2::new(1.0, 1.0));
/// assert_eq!(f.curvature(0.0), Some(2.0));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct FnCurve<P: Vector, F, D = ()> {
    domain: (P::Scalar, P::Scalar),
    f: F,
    derivatives: D,
    _point: PhantomData<fn() -> P>,
}

impl<P: Vector, F: Fn(P::Scalar) -> P> FnCurve<P, F, ()> {
    /// The curve `f` over `domain = (start, end)`.
    ///
    /// # Errors
    /// `InvalidRange` when the domain is not finite or `start > end`.
    pub fn new(domain: (P::Scalar, P::Scalar), f: F) -> Result<Self> {
        let (a, b) = domain;
        if !(a.is_finite() && b.is_finite() && a <= b) {
            return Err(Error::InvalidRange {
                start: a.to_f64(),
                end: b.to_f64(),
            });
        }
        Ok(FnCurve {
            domain,
            f,
            derivatives: (),
            _point: PhantomData,
        })
    }

    /// Adds the derivative function `(t, order) ↦ dᵏQ/dtᵏ` (order 0 is the point).
    pub fn with_derivatives<D: Fn(P::Scalar, usize) -> P>(self, derivatives: D) -> FnCurve<P, F, D> {
        FnCurve {
            domain: self.domain,
            f: self.f,
            derivatives,
            _point: PhantomData,
        }
    }
}

impl<P: Vector, F: Fn(P::Scalar) -> P, D> Curve for FnCurve<P, F, D> {
    type Point = P;
    fn eval(&self, t: ScalarOf<Self>) -> P {
        (self.f)(t)
    }
    fn domain(&self) -> (P::Scalar, P::Scalar) {
        self.domain
    }
}

impl<P: Vector, F: Fn(P::Scalar) -> P, D: Fn(P::Scalar, usize) -> P> Differentiable for FnCurve<P, F, D> {
    fn derivative(&self, t: P::Scalar, order: usize) -> P {
        if order == 0 {
            (self.f)(t)
        } else {
            (self.derivatives)(t, order)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn unit_sine_maps_the_unit_interval_onto_a_full_turn() {
        let s = Sine::unit(1.0f64).unwrap();
        for i in 0..=8 {
            let t = i as f64 / 8.0;
            assert!((s.eval(t) - (t * std::f64::consts::TAU).sin()).abs() < 1e-15);
        }
        assert!(Sine::new(0.0, 1.0, f64::NAN, 0.0).is_err());
    }

    #[test]
    fn circle_points_are_on_the_circle_and_speed_is_r() {
        let c = Circle::new(DVec2::new(-2.0, 5.0), 1.5).unwrap();
        for i in 0..32 {
            let t = i as f64 * 0.2;
            assert!((c.eval(t).distance(c.center) - 1.5).abs() < 1e-14);
            assert!((c.speed(t) - 1.5).abs() < 1e-14);
            assert!((c.curvature(t).unwrap() - 1.0 / 1.5).abs() < 1e-14);
        }
        assert_eq!(
            Circle::new(DVec2::ZERO, -1.0),
            Err(Error::NotPositive {
                name: "radius",
                value: -1.0
            })
        );
        assert!(Circle::new(DVec2::ZERO, f64::INFINITY).is_err());
    }

    #[test]
    fn fn_curve_rejects_bad_domains() {
        assert!(FnCurve::new((1.0, 0.0), |t: f64| t).is_err());
        assert!(FnCurve::new((0.0, f64::NAN), |t: f64| t).is_err());
    }
}
