use super::distance_to_segment;
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector, Vector2, Vector3};

/// The convex hull of a set of 2-D points (Andrew's monotone chain, `O(n log n)`).
///
/// A Bezier curve lies inside the convex hull of its control points, because its points
/// are convex combinations of them (the Bernstein weights are non-negative and sum to 1).
///
/// ```
/// use inbetween::ConvexHull2;
/// use glam::DVec2;
/// let hull = ConvexHull2::new(&[DVec2::ZERO, DVec2::new(2.0, 0.0), DVec2::new(1.0, 0.5), DVec2::new(1.0, 2.0)]);
/// assert_eq!(hull.vertices().len(), 3); // (1, 0.5) is inside
/// assert!(hull.contains(DVec2::new(1.0, 1.0), 0.0));
/// assert!(!hull.contains(DVec2::new(2.0, 2.0), 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexHull2<P> {
    vertices: Vec<P>,
}

impl<P: Vector2> ConvexHull2<P> {
    /// The hull of `points`, vertices counter-clockwise, collinear points dropped.
    /// Fewer than three distinct points, or all collinear, give a point or a segment.
    pub fn new(points: &[P]) -> Self {
        let mut pts: Vec<P> = points.to_vec();
        pts.sort_by(|a, b| {
            a.x()
                .partial_cmp(&b.x())
                .unwrap_or(core::cmp::Ordering::Equal)
                .then(a.y().partial_cmp(&b.y()).unwrap_or(core::cmp::Ordering::Equal))
        });
        pts.dedup();
        if pts.len() <= 2 {
            return ConvexHull2 { vertices: pts };
        }
        let cross = |o: P, a: P, b: P| (a - o).perp_dot(b - o);
        let mut hull: Vec<P> = Vec::with_capacity(pts.len() * 2);
        for pass in 0..2 {
            let start = hull.len();
            let iter: Box<dyn Iterator<Item = &P>> = if pass == 0 {
                Box::new(pts.iter())
            } else {
                Box::new(pts.iter().rev())
            };
            for &p in iter {
                while hull.len() >= start + 2
                    && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= P::Scalar::ZERO
                {
                    hull.pop();
                }
                hull.push(p);
            }
            hull.pop();
        }
        if hull.len() < 2 {
            // All points collinear: keep the two extremes as a segment.
            hull = vec![pts[0], pts[pts.len() - 1]];
        }
        ConvexHull2 { vertices: hull }
    }

    /// The hull's vertices, counter-clockwise (one or two for degenerate input).
    pub fn vertices(&self) -> &[P] {
        &self.vertices
    }

    /// `true` when `p` is inside the hull or within `tolerance` of it.
    pub fn contains(&self, p: P, tolerance: P::Scalar) -> bool {
        match self.vertices.len() {
            0 => false,
            1 => p.distance(self.vertices[0]) <= tolerance,
            2 => distance_to_segment(p, self.vertices[0], self.vertices[1]) <= tolerance,
            n => (0..n).all(|i| {
                let a = self.vertices[i];
                let b = self.vertices[(i + 1) % n];
                let edge = b - a;
                // Signed distance of p to the left of edge a→b.
                edge.perp_dot(p - a) >= -tolerance * edge.length()
            }),
        }
    }

    /// The enclosed area (shoelace formula).
    pub fn area(&self) -> P::Scalar {
        let n = self.vertices.len();
        if n < 3 {
            return P::Scalar::ZERO;
        }
        let twice: P::Scalar = (0..n)
            .map(|i| self.vertices[i].perp_dot(self.vertices[(i + 1) % n]))
            .sum();
        twice * P::Scalar::from_f64(0.5)
    }
}

/// The convex hull of a small set of 3-D points as an intersection of half-spaces,
/// for containment tests (a 3-D Bezier lies inside the hull of its control points).
///
/// Facets are found by testing every plane through three of the points (`O(n⁴)`, meant
/// for control polygons of a few dozen points). Coplanar and collinear point sets are
/// handled: the hull is then a flat polygon or a segment, and containment also checks
/// the distance to its plane or line.
///
/// ```
/// use inbetween::ConvexHull3;
/// use glam::DVec3;
/// let tetra = ConvexHull3::new(&[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z]);
/// assert!(tetra.contains(DVec3::splat(0.2), 0.0));
/// assert!(!tetra.contains(DVec3::splat(0.5), 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexHull3<P: Vector> {
    /// Half-spaces `n · x ≤ d` with unit normals.
    planes: Vec<(P, P::Scalar)>,
    points: Vec<P>,
    kind: HullKind,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum HullKind {
    Empty,
    Point,
    Segment,
    Solid,
}

impl<P: Vector3> ConvexHull3<P> {
    /// The hull of `points`.
    pub fn new(points: &[P]) -> Self {
        let mut pts: Vec<P> = Vec::new();
        for &p in points {
            if !pts.contains(&p) {
                pts.push(p);
            }
        }
        let scale = pts
            .iter()
            .map(|&p| (p - pts[0]).max_abs_component())
            .fold(P::Scalar::ZERO, |a, b| a.max(b));
        let kind = match pts.len() {
            0 => HullKind::Empty,
            1 => HullKind::Point,
            _ if !(scale > P::Scalar::ZERO) => HullKind::Point,
            _ => HullKind::Solid,
        };
        let mut hull = ConvexHull3 {
            planes: Vec::new(),
            points: pts,
            kind,
        };
        if kind != HullKind::Solid {
            return hull;
        }
        let eps = P::Scalar::epsilon() * P::Scalar::from_f64(64.0) * scale;
        let n = hull.points.len();
        let mut any_plane = false;
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let (a, b, c) = (hull.points[i], hull.points[j], hull.points[k]);
                    let Some(normal) = (b - a).cross(c - a).normalize_or_none() else {
                        continue;
                    };
                    any_plane = true;
                    let d = normal.dot(a);
                    let (mut above, mut below) = (false, false);
                    for &q in &hull.points {
                        let s = normal.dot(q) - d;
                        above |= s > eps;
                        below |= s < -eps;
                    }
                    if !above {
                        hull.push_plane(normal, d, eps);
                    }
                    if !below {
                        hull.push_plane(-normal, -d, eps);
                    }
                    if !above && !below {
                        // Coplanar set: the in-plane edges bound the polygon.
                        hull.add_in_plane_edges(normal, eps);
                    }
                }
            }
        }
        if !any_plane {
            hull.kind = HullKind::Segment;
        }
        hull
    }

    fn push_plane(&mut self, normal: P, d: P::Scalar, eps: P::Scalar) {
        let dup = self.planes.iter().any(|&(m, e)| {
            (m - normal).max_abs_component() <= P::Scalar::from_f64(1e-12) && (e - d).abs() <= eps
        });
        if !dup {
            self.planes.push((normal, d));
        }
    }

    fn add_in_plane_edges(&mut self, plane_normal: P, eps: P::Scalar) {
        let n = self.points.len();
        for i in 0..n {
            for j in 0..n {
                if i == j {
                    continue;
                }
                let (a, b) = (self.points[i], self.points[j]);
                let Some(m) = plane_normal.cross(b - a).normalize_or_none() else {
                    continue;
                };
                let d = m.dot(a);
                if self.points.iter().all(|&q| m.dot(q) - d <= eps) {
                    self.push_plane(m, d, eps);
                }
            }
        }
    }

    /// The distinct input points.
    pub fn points(&self) -> &[P] {
        &self.points
    }

    /// `true` when `p` is inside the hull or within `tolerance` of it.
    pub fn contains(&self, p: P, tolerance: P::Scalar) -> bool {
        match self.kind {
            HullKind::Empty => false,
            HullKind::Point => p.distance(self.points[0]) <= tolerance,
            HullKind::Segment => {
                // Collinear: the segment between the two extreme points.
                let dir = self.points[1] - self.points[0];
                let proj = |q: P| (q - self.points[0]).dot(dir);
                let lo = self
                    .points
                    .iter()
                    .copied()
                    .fold(self.points[0], |m, q| if proj(q) < proj(m) { q } else { m });
                let hi = self
                    .points
                    .iter()
                    .copied()
                    .fold(self.points[0], |m, q| if proj(q) > proj(m) { q } else { m });
                distance_to_segment(p, lo, hi) <= tolerance
            }
            HullKind::Solid => self.planes.iter().all(|&(n, d)| n.dot(p) - d <= tolerance),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec2, DVec3};

    #[test]
    fn square_with_interior_and_collinear_points() {
        let pts = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.5, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
            DVec2::new(0.5, 0.5),
        ];
        let hull = ConvexHull2::new(&pts);
        assert_eq!(hull.vertices().len(), 4);
        assert!((hull.area() - 1.0).abs() < 1e-15);
        assert!(hull.contains(DVec2::new(0.5, 0.0), 0.0));
        assert!(!hull.contains(DVec2::new(0.5, -1e-9), 1e-12));
    }

    #[test]
    fn degenerate_2d_hulls() {
        let seg = ConvexHull2::new(&[DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 2.0)]);
        assert_eq!(seg.vertices().len(), 2);
        assert!(seg.contains(DVec2::new(1.5, 1.5), 1e-12));
        assert!(!seg.contains(DVec2::new(1.5, 1.6), 1e-12));
        let pt = ConvexHull2::new(&[DVec2::ONE, DVec2::ONE]);
        assert!(pt.contains(DVec2::ONE, 0.0));
    }

    #[test]
    fn flat_and_linear_3d_hulls() {
        let flat = ConvexHull3::new(&[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 0.0)]);
        assert!(flat.contains(DVec3::new(0.5, 0.5, 0.0), 1e-12));
        assert!(!flat.contains(DVec3::new(0.5, 0.5, 1e-6), 1e-12));
        assert!(!flat.contains(DVec3::new(1.5, 0.5, 0.0), 1e-12));
        let line = ConvexHull3::new(&[DVec3::ZERO, DVec3::ONE, DVec3::splat(0.5)]);
        assert!(line.contains(DVec3::splat(0.7), 1e-12));
        assert!(!line.contains(DVec3::splat(1.1), 1e-12));
    }
}
