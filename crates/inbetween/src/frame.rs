//! Differential geometry of plane and space curves: normals, signed curvature, torsion
//! and the Frenet frame.

use crate::curve::{Differentiable, ScalarOf};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector, Vector2, Vector3};

/// What a differentiable curve in the plane adds: a normal and signed curvature.
///
/// Implemented for every [`Differentiable`] curve whose points are [`Vector2`].
pub trait PlaneCurve: Differentiable
where
    Self::Point: Vector2,
{
    /// The unit normal: the unit tangent turned +90° (to the left of the direction of
    /// travel). `None` where the unit tangent is.
    fn normal(&self, t: ScalarOf<Self>) -> Option<Self::Point> {
        self.unit_tangent(t).map(Vector2::perp)
    }

    /// Signed curvature `κ = (x'y'' - y'x'') / |Q'|³`: positive when the curve turns left.
    /// `None` where `Q'(t) = 0`.
    fn signed_curvature(&self, t: ScalarOf<Self>) -> Option<ScalarOf<Self>> {
        let d1 = self.derivative(t, 1);
        let d2 = self.derivative(t, 2);
        let speed = d1.length();
        if !(speed > ScalarOf::<Self>::ZERO) || !speed.is_finite() {
            return None;
        }
        Some((d1 / speed).perp_dot(d2) / (speed * speed))
    }
}

impl<C: Differentiable + ?Sized> PlaneCurve for C where C::Point: Vector2 {}

/// The Frenet frame of a space curve at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrenetFrame<P: Vector> {
    /// The point `Q(t)`.
    pub origin: P,
    /// Unit tangent `T = Q' / |Q'|`.
    pub tangent: P,
    /// Principal normal `N = B × T`, towards the centre of curvature.
    pub normal: P,
    /// Binormal `B = (Q' × Q'') / |Q' × Q''|`.
    pub binormal: P,
    /// Curvature `κ = |Q' × Q''| / |Q'|³`.
    pub curvature: P::Scalar,
    /// Torsion `τ = (Q' × Q'') · Q''' / |Q' × Q''|²`.
    pub torsion: P::Scalar,
}

/// What a differentiable curve in space adds: binormal, torsion, Frenet frame.
///
/// Implemented for every [`Differentiable`] curve whose points are [`Vector3`].
pub trait SpaceCurve: Differentiable
where
    Self::Point: Vector3,
{
    /// The unit binormal `(Q' × Q'') / |Q' × Q''|`; `None` where the curve is locally
    /// straight (`Q' × Q'' = 0`).
    fn binormal(&self, t: ScalarOf<Self>) -> Option<Self::Point> {
        self.derivative(t, 1)
            .cross(self.derivative(t, 2))
            .normalize_or_none()
    }

    /// The principal normal `B × T`; `None` where the binormal is.
    fn principal_normal(&self, t: ScalarOf<Self>) -> Option<Self::Point> {
        let b = self.binormal(t)?;
        let tan = self.unit_tangent(t)?;
        b.cross(tan).normalize_or_none()
    }

    /// The torsion `τ = (Q' × Q'') · Q''' / |Q' × Q''|²`: how fast the curve twists out of
    /// its osculating plane. `None` where `Q' × Q'' = 0` (undefined there).
    fn torsion(&self, t: ScalarOf<Self>) -> Option<ScalarOf<Self>> {
        let d1 = self.derivative(t, 1);
        let d2 = self.derivative(t, 2);
        let d3 = self.derivative(t, 3);
        let c = d1.cross(d2);
        let m = c.max_abs_component();
        if !(m > ScalarOf::<Self>::ZERO) || !m.is_finite() {
            return None;
        }
        // Divide by m twice to avoid overflow of |c|².
        let cs = c / m;
        Some(cs.dot(d3) / m / cs.length_squared())
    }

    /// The Frenet frame `(T, N, B, κ, τ)`; `None` where the curve is locally straight
    /// or the speed vanishes (the frame is undefined there).
    fn frenet_frame(&self, t: ScalarOf<Self>) -> Option<FrenetFrame<Self::Point>> {
        let d1 = self.derivative(t, 1);
        let tangent = d1.normalize_or_none()?;
        let binormal = self.binormal(t)?;
        let normal = binormal.cross(tangent);
        Some(FrenetFrame {
            origin: self.eval(t),
            tangent,
            normal,
            binormal,
            curvature: self.curvature(t)?,
            torsion: self.torsion(t)?,
        })
    }
}

impl<C: Differentiable + ?Sized> SpaceCurve for C where C::Point: Vector3 {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Circle, CubicBez, FnCurve};
    use glam::{DVec2, DVec3};

    #[test]
    fn helix_has_known_curvature_and_torsion() {
        // (r cos t, r sin t, c t): κ = r/(r²+c²), τ = c/(r²+c²).
        let (r, c) = (2.0, 0.5);
        let helix = FnCurve::new((0.0, 10.0), move |t: f64| {
            DVec3::new(r * t.cos(), r * t.sin(), c * t)
        })
        .unwrap()
        .with_derivatives(move |t: f64, k| match k {
            0 => DVec3::new(r * t.cos(), r * t.sin(), c * t),
            1 => DVec3::new(-r * t.sin(), r * t.cos(), c),
            2 => DVec3::new(-r * t.cos(), -r * t.sin(), 0.0),
            3 => DVec3::new(r * t.sin(), -r * t.cos(), 0.0),
            _ => unreachable!(),
        });
        let f = helix.frenet_frame(1.3).unwrap();
        let d = r * r + c * c;
        assert!((f.curvature - r / d).abs() < 1e-14);
        assert!((f.torsion - c / d).abs() < 1e-14);
        assert!(f.tangent.dot(f.normal).abs() < 1e-15);
        assert!((f.tangent.cross(f.normal) - f.binormal).length() < 1e-15);
        // The normal points at the axis.
        let to_axis = DVec3::new(-f.origin.x, -f.origin.y, 0.0).normalize();
        assert!((f.normal - to_axis).length() < 1e-14);
    }

    #[test]
    fn straight_curve_has_no_frame_but_a_tangent() {
        let line = CubicBez::new(DVec3::ZERO, DVec3::X, DVec3::X * 2.0, DVec3::X * 3.0);
        assert_eq!(line.frenet_frame(0.5), None);
        assert_eq!(line.torsion(0.5), None);
        assert_eq!(line.unit_tangent(0.5), Some(DVec3::X));
        assert_eq!(line.curvature(0.5), Some(0.0));
    }

    #[test]
    fn circle_turns_right_in_the_course_orientation() {
        let c = Circle::new(DVec2::ZERO, 2.0).unwrap();
        // x = r sin t, y = r cos t runs clockwise: curvature -1/r.
        assert!((c.signed_curvature(0.7).unwrap() + 0.5).abs() < 1e-15);
        let n = c.normal(0.0).unwrap();
        assert!((n - DVec2::new(0.0, 1.0)).length() < 1e-15, "{n}");
    }
}
