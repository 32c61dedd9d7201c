#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

/// An axis-aligned bounding box `[min, max]` in any dimension (for 3-D, the course's
/// axis-aligned parallelepiped).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Aabb<P> {
    /// The corner with the smallest coordinates.
    pub min: P,
    /// The corner with the largest coordinates.
    pub max: P,
}

impl<P: Vector> Aabb<P> {
    /// The box holding a single point.
    pub fn from_point(p: P) -> Self {
        Aabb { min: p, max: p }
    }

    /// The smallest box holding all `points`; `None` for an empty list.
    ///
    /// ```
    /// use inbetween::Aabb;
    /// use glam::DVec2;
    /// let b = Aabb::from_points(&[DVec2::new(1.0, 5.0), DVec2::new(-2.0, 3.0)]).unwrap();
    /// assert_eq!(b.min, DVec2::new(-2.0, 3.0));
    /// assert_eq!(b.max, DVec2::new(1.0, 5.0));
    /// ```
    pub fn from_points(points: &[P]) -> Option<Self> {
        let (&first, rest) = points.split_first()?;
        Some(rest.iter().fold(Self::from_point(first), |b, &p| b.including(p)))
    }

    /// The box grown to include `p`.
    #[must_use]
    pub fn including(self, p: P) -> Self {
        Aabb {
            min: self.min.min_by_component(p),
            max: self.max.max_by_component(p),
        }
    }

    /// The smallest box holding both boxes.
    #[must_use]
    pub fn union(self, other: Self) -> Self {
        Aabb {
            min: self.min.min_by_component(other.min),
            max: self.max.max_by_component(other.max),
        }
    }

    /// `max - min`.
    pub fn size(&self) -> P {
        self.max - self.min
    }

    /// The centre `(min + max) / 2`.
    pub fn center(&self) -> P {
        (self.min + self.max) * P::Scalar::from_f64(0.5)
    }

    /// The distance from `p` to the box (zero inside): no point in the box is nearer.
    ///
    /// ```
    /// use inbetween::Aabb;
    /// use glam::DVec2;
    /// let b = Aabb { min: DVec2::ZERO, max: DVec2::new(2.0, 1.0) };
    /// assert_eq!(b.distance(DVec2::new(5.0, 5.0)), 5.0);
    /// assert_eq!(b.distance(DVec2::new(1.0, 0.5)), 0.0);
    /// ```
    pub fn distance(&self, p: P) -> P::Scalar {
        p.distance(p.max_by_component(self.min).min_by_component(self.max))
    }

    /// `true` when `p` lies in the box grown by `tolerance` on every side.
    pub fn contains(&self, p: P, tolerance: P::Scalar) -> bool {
        (0..P::DIM).all(|axis| {
            let c = p.component(axis);
            c >= self.min.component(axis) - tolerance && c <= self.max.component(axis) + tolerance
        })
    }

    /// `true` when `other` lies inside this box grown by `tolerance`.
    pub fn contains_box(&self, other: &Self, tolerance: P::Scalar) -> bool {
        self.contains(other.min, tolerance) && self.contains(other.max, tolerance)
    }
}
