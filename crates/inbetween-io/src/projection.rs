//! The camera used to draw 3-D curves: an orthographic view from a direction given by
//! azimuth and elevation.
//!
//! With `z` up, the camera sits in direction
//! `d = (cos e cos a, cos e sin a, sin e)` from the origin and looks back along `-d`.
//! The screen's right vector is `r = (-sin a, cos a, 0)` and its up vector `u = d × r`,
//! so a point `p` lands at `(p · r, p · u)`. Orthographic: parallel lines stay parallel,
//! which keeps the parallelepiped of a 3-D Bezier recognisable.

use glam::{DVec2, DVec3};

/// An orthographic camera looking at the origin from azimuth/elevation (degrees).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Rotation about the `z` axis, degrees (0 looks from `+x`).
    pub azimuth: f64,
    /// Angle above the `xy` plane, degrees.
    pub elevation: f64,
}

impl Default for Camera {
    /// Azimuth -60°, elevation 25°: `x` to the right and towards the viewer, `y` away,
    /// `z` up.
    fn default() -> Self {
        Camera {
            azimuth: -60.0,
            elevation: 25.0,
        }
    }
}

impl Camera {
    /// The screen's right and up vectors in world space.
    pub fn axes(&self) -> (DVec3, DVec3) {
        let (a, e) = (self.azimuth.to_radians(), self.elevation.to_radians());
        let d = DVec3::new(e.cos() * a.cos(), e.cos() * a.sin(), e.sin());
        let r = DVec3::new(-a.sin(), a.cos(), 0.0);
        (r, d.cross(r))
    }

    /// Projects a world point to screen coordinates.
    pub fn project(&self, p: DVec3) -> DVec2 {
        let (r, u) = self.axes();
        DVec2::new(p.dot(r), p.dot(u))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_are_orthonormal_and_z_is_up() {
        let cam = Camera::default();
        let (r, u) = cam.axes();
        assert!((r.length() - 1.0).abs() < 1e-15 && (u.length() - 1.0).abs() < 1e-15);
        assert!(r.dot(u).abs() < 1e-15);
        assert!(cam.project(DVec3::Z).y > 0.9);
        let front = Camera {
            azimuth: 0.0,
            elevation: 0.0,
        };
        assert_eq!(front.project(DVec3::new(5.0, 1.0, 2.0)), DVec2::new(1.0, 2.0));
    }
}
