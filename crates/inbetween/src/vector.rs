//! The values curves carry: a small vector-space trait over a float scalar.
//!
//! Every curve in this crate is generic over a [`Vector`]: a value that can be added,
//! subtracted and scaled by a [`Scalar`] (`f32` or `f64`). The same
//! [`CubicBez`](crate::CubicBez) type therefore serves a 1-D timing curve (`f64`), a 2-D
//! drawing (`DVec2`) and a 3-D flight path (`Vec3A`).
//!
//! Implemented for `f32`, `f64` and the glam types `Vec2`, `Vec3`, `Vec3A`, `Vec4`,
//! `DVec2`, `DVec3`, `DVec4`. Your own types (a colour, a pose) implement it in a few
//! lines:
//!
//! ```
//! use inbetween::{CubicBez, Curve, Vector};
//! use std::ops::{Add, Div, Mul, Neg, Sub, AddAssign, SubAssign};
//!
//! #[derive(Clone, Copy, Debug, Default, PartialEq)]
//! struct Rgb { r: f64, g: f64, b: f64 }
//! impl Add for Rgb { type Output = Self; fn add(self, o: Self) -> Self { Rgb { r: self.r + o.r, g: self.g + o.g, b: self.b + o.b } } }
//! impl Sub for Rgb { type Output = Self; fn sub(self, o: Self) -> Self { Rgb { r: self.r - o.r, g: self.g - o.g, b: self.b - o.b } } }
//! impl Neg for Rgb { type Output = Self; fn neg(self) -> Self { Rgb { r: -self.r, g: -self.g, b: -self.b } } }
//! impl Mul<f64> for Rgb { type Output = Self; fn mul(self, s: f64) -> Self { Rgb { r: self.r * s, g: self.g * s, b: self.b * s } } }
//! impl Div<f64> for Rgb { type Output = Self; fn div(self, s: f64) -> Self { Rgb { r: self.r / s, g: self.g / s, b: self.b / s } } }
//! impl AddAssign for Rgb { fn add_assign(&mut self, o: Self) { *self = *self + o } }
//! impl SubAssign for Rgb { fn sub_assign(&mut self, o: Self) { *self = *self - o } }
//! impl Vector for Rgb {
//!     type Scalar = f64;
//!     const DIM: usize = 3;
//!     const ZERO: Self = Rgb { r: 0.0, g: 0.0, b: 0.0 };
//!     fn component(self, axis: usize) -> f64 { [self.r, self.g, self.b][axis] }
//!     fn with_component(mut self, axis: usize, v: f64) -> Self {
//!         match axis { 0 => self.r = v, 1 => self.g = v, _ => self.b = v }
//!         self
//!     }
//! }
//!
//! let red = Rgb { r: 1.0, g: 0.0, b: 0.0 };
//! let blue = Rgb { r: 0.0, g: 0.0, b: 1.0 };
//! let fade = CubicBez::new(red, red, blue, blue);
//! assert_eq!(fade.eval(0.5), Rgb { r: 0.5, g: 0.0, b: 0.5 });
//! ```

use core::fmt::{Debug, Display};
use core::iter::Sum;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use glam::{DVec2, DVec3, DVec4, Vec2, Vec3, Vec3A, Vec4};
pub use num_traits::{Float, FloatConst, ToPrimitive};

/// A floating-point scalar: `f32` or `f64`.
///
/// The parameter of every curve and the field its points are scaled by.
pub trait Scalar:
    Float
    + FloatConst
    + Debug
    + Display
    + Default
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Sum
    + Send
    + Sync
    + 'static
{
    /// `0`, usable in const contexts.
    const ZERO: Self;
    /// `1`, usable in const contexts.
    const ONE: Self;
    /// Converts from `f64` (rounding to nearest for `f32`).
    fn from_f64(value: f64) -> Self;
    /// Converts to `f64` (exact for both `f32` and `f64`).
    fn to_f64(self) -> f64;
    /// Converts a count to a scalar (exact below 2^24 for `f32`, 2^53 for `f64`).
    fn from_usize(n: usize) -> Self {
        Self::from_f64(n as f64)
    }
}

impl Scalar for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    #[inline]
    fn from_f64(value: f64) -> Self {
        value as f32
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self as f64
    }
}

impl Scalar for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    #[inline]
    fn from_f64(value: f64) -> Self {
        value
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
}

/// An element of a real vector space over [`Vector::Scalar`]: what a curve's points are.
///
/// Only [`component`](Vector::component) and [`with_component`](Vector::with_component)
/// are required beyond the arithmetic operators; the rest is derived and may be
/// overridden for speed.
pub trait Vector:
    Copy
    + Debug
    + PartialEq
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Neg<Output = Self>
    + Mul<<Self as Vector>::Scalar, Output = Self>
    + Div<<Self as Vector>::Scalar, Output = Self>
    + AddAssign
    + SubAssign
    + Send
    + Sync
    + 'static
{
    /// The scalar field.
    type Scalar: Scalar;
    /// Number of components (1 for scalars, 2 for `Vec2`, ...).
    const DIM: usize;
    /// The zero vector.
    const ZERO: Self;

    /// Component `axis` (`0 <= axis < DIM`).
    fn component(self, axis: usize) -> Self::Scalar;

    /// A copy with component `axis` replaced by `value`.
    fn with_component(self, axis: usize, value: Self::Scalar) -> Self;

    /// Euclidean inner product `Σ aᵢ bᵢ`.
    #[inline]
    fn dot(self, other: Self) -> Self::Scalar {
        let mut sum = <Self::Scalar as Scalar>::ZERO;
        for axis in 0..Self::DIM {
            sum += self.component(axis) * other.component(axis);
        }
        sum
    }

    /// `|v|²`.
    #[inline]
    fn length_squared(self) -> Self::Scalar {
        self.dot(self)
    }

    /// Euclidean length `|v|`, computed without overflow or underflow of the squares.
    #[inline]
    fn length(self) -> Self::Scalar {
        let m = self.max_abs_component();
        if m == <Self::Scalar as Scalar>::ZERO || !m.is_finite() {
            return m;
        }
        (self / m).length_squared().sqrt() * m
    }

    /// Largest absolute component, `max |vᵢ|` (the ∞-norm).
    #[inline]
    fn max_abs_component(self) -> Self::Scalar {
        let mut m = <Self::Scalar as Scalar>::ZERO;
        for axis in 0..Self::DIM {
            let c = self.component(axis).abs();
            // `max` ignores NaN; propagate it instead so non-finite input is visible.
            if c.is_nan() {
                return c;
            }
            m = m.max(c);
        }
        m
    }

    /// Distance `|self - other|`.
    #[inline]
    fn distance(self, other: Self) -> Self::Scalar {
        (self - other).length()
    }

    /// The unit vector `v / |v|`, or `None` when `v` is zero or not finite.
    ///
    /// Scales by the largest component first, so tiny (even subnormal) vectors still
    /// give an accurate direction instead of dividing by an underflowed length.
    #[inline]
    fn normalize_or_none(self) -> Option<Self> {
        let m = self.max_abs_component();
        if !(m > <Self::Scalar as Scalar>::ZERO) || !m.is_finite() {
            return None;
        }
        let w = self / m;
        Some(w / w.length_squared().sqrt())
    }

    /// `true` when every component is finite.
    #[inline]
    fn is_finite(self) -> bool {
        (0..Self::DIM).all(|axis| self.component(axis).is_finite())
    }

    /// Linear interpolation `self (1 - t) + other t`.
    #[inline]
    fn lerp(self, other: Self, t: Self::Scalar) -> Self {
        self + (other - self) * t
    }

    /// Component-wise minimum.
    #[inline]
    fn min_by_component(self, other: Self) -> Self {
        let mut out = self;
        for axis in 0..Self::DIM {
            out = out.with_component(axis, self.component(axis).min(other.component(axis)));
        }
        out
    }

    /// Component-wise maximum.
    #[inline]
    fn max_by_component(self, other: Self) -> Self {
        let mut out = self;
        for axis in 0..Self::DIM {
            out = out.with_component(axis, self.component(axis).max(other.component(axis)));
        }
        out
    }
}

macro_rules! impl_scalar_vector {
    ($s:ty) => {
        impl Vector for $s {
            type Scalar = $s;
            const DIM: usize = 1;
            const ZERO: Self = 0.0;

            #[inline]
            fn component(self, _axis: usize) -> $s {
                self
            }
            #[inline]
            fn with_component(self, _axis: usize, value: $s) -> $s {
                value
            }
            #[inline]
            fn dot(self, other: $s) -> $s {
                self * other
            }
            #[inline]
            fn length(self) -> $s {
                self.abs()
            }
            #[inline]
            fn max_abs_component(self) -> $s {
                self.abs()
            }
        }
    };
}
impl_scalar_vector!(f32);
impl_scalar_vector!(f64);

macro_rules! impl_glam_vector {
    ($ty:ty, $scalar:ty, $dim:expr, [$($axis:literal => $field:ident),+]) => {
        impl Vector for $ty {
            type Scalar = $scalar;
            const DIM: usize = $dim;
            const ZERO: Self = <$ty>::ZERO;

            #[inline]
            fn component(self, axis: usize) -> $scalar {
                match axis {
                    $($axis => self.$field,)+
                    _ => panic!("axis {axis} out of range for a {}-D vector", $dim),
                }
            }
            #[inline]
            fn with_component(mut self, axis: usize, value: $scalar) -> Self {
                match axis {
                    $($axis => self.$field = value,)+
                    _ => panic!("axis {axis} out of range for a {}-D vector", $dim),
                }
                self
            }
            #[inline]
            fn dot(self, other: Self) -> $scalar {
                <$ty>::dot(self, other)
            }
            #[inline]
            fn length_squared(self) -> $scalar {
                <$ty>::length_squared(self)
            }
            #[inline]
            fn max_abs_component(self) -> $scalar {
                let a = self.abs();
                if a.is_nan() { <$scalar>::NAN } else { a.max_element() }
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$ty>::is_finite(self)
            }
            #[inline]
            fn min_by_component(self, other: Self) -> Self {
                <$ty>::min(self, other)
            }
            #[inline]
            fn max_by_component(self, other: Self) -> Self {
                <$ty>::max(self, other)
            }
        }
    };
}

impl_glam_vector!(Vec2, f32, 2, [0 => x, 1 => y]);
impl_glam_vector!(Vec3, f32, 3, [0 => x, 1 => y, 2 => z]);
impl_glam_vector!(Vec3A, f32, 3, [0 => x, 1 => y, 2 => z]);
impl_glam_vector!(Vec4, f32, 4, [0 => x, 1 => y, 2 => z, 3 => w]);
impl_glam_vector!(DVec2, f64, 2, [0 => x, 1 => y]);
impl_glam_vector!(DVec3, f64, 3, [0 => x, 1 => y, 2 => z]);
impl_glam_vector!(DVec4, f64, 4, [0 => x, 1 => y, 2 => z, 3 => w]);

/// A 2-D vector: adds the coordinates and the perpendicular (2-D cross) product.
pub trait Vector2: Vector {
    /// Builds `(x, y)`.
    fn new(x: Self::Scalar, y: Self::Scalar) -> Self;
    /// The x coordinate.
    #[inline]
    fn x(self) -> Self::Scalar {
        self.component(0)
    }
    /// The y coordinate.
    #[inline]
    fn y(self) -> Self::Scalar {
        self.component(1)
    }
    /// `a.x b.y - a.y b.x`: twice the signed area of the triangle (0, a, b).
    #[inline]
    fn perp_dot(self, other: Self) -> Self::Scalar {
        self.x() * other.y() - self.y() * other.x()
    }
    /// The vector rotated by +90°: `(-y, x)`.
    #[inline]
    fn perp(self) -> Self {
        Self::new(-self.y(), self.x())
    }
}

/// A 3-D vector: adds the coordinates and the cross product.
pub trait Vector3: Vector {
    /// Builds `(x, y, z)`.
    fn new(x: Self::Scalar, y: Self::Scalar, z: Self::Scalar) -> Self;
    /// The cross product `a × b`.
    fn cross(self, other: Self) -> Self;
}

impl Vector2 for Vec2 {
    #[inline]
    fn new(x: f32, y: f32) -> Self {
        Vec2::new(x, y)
    }
}
impl Vector2 for DVec2 {
    #[inline]
    fn new(x: f64, y: f64) -> Self {
        DVec2::new(x, y)
    }
}

macro_rules! impl_vector3 {
    ($ty:ty, $s:ty) => {
        impl Vector3 for $ty {
            #[inline]
            fn new(x: $s, y: $s, z: $s) -> Self {
                <$ty>::new(x, y, z)
            }
            #[inline]
            fn cross(self, other: Self) -> Self {
                <$ty>::cross(self, other)
            }
        }
    };
}
impl_vector3!(Vec3, f32);
impl_vector3!(Vec3A, f32);
impl_vector3!(DVec3, f64);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scalar_zero_is_positive_zero() {
        assert_eq!(<f64 as Vector>::ZERO.to_bits(), 0);
        assert_eq!(<f64 as Scalar>::ONE, 1.0);
        assert_eq!(<f32 as Vector>::ZERO.to_bits(), 0);
    }

    #[test]
    fn length_does_not_overflow_or_underflow() {
        let big = DVec2::new(3e200, 4e200);
        assert!((Vector::length(big) / 5e200 - 1.0).abs() < 1e-15);
        let tiny = DVec2::new(3e-310, 4e-310);
        assert!((Vector::length(tiny) / 5e-310 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn normalize_subnormal_gives_direction() {
        let tiny = DVec2::new(3e-320, 4e-320);
        let u = tiny.normalize_or_none().unwrap();
        assert!((u - DVec2::new(0.6, 0.8)).length() < 1e-2);
        assert_eq!(DVec2::ZERO.normalize_or_none(), None);
        assert_eq!(DVec2::new(f64::NAN, 1.0).normalize_or_none(), None);
        assert_eq!(DVec2::new(f64::INFINITY, 1.0).normalize_or_none(), None);
    }

    #[test]
    fn components_round_trip() {
        let v = DVec4::new(1.0, 2.0, 3.0, 4.0);
        for axis in 0..4 {
            assert_eq!(v.component(axis), (axis + 1) as f64);
            assert_eq!(v.with_component(axis, 9.0).component(axis), 9.0);
        }
        assert_eq!(2.5f64.component(0), 2.5);
        assert!(!DVec3::new(1.0, f64::NAN, 0.0).is_finite());
        assert!(Vector::max_abs_component(DVec3::new(1.0, f64::NAN, 0.0)).is_nan());
    }
}
