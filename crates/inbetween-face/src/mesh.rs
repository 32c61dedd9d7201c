//! Polygon meshes in poses: positions over one fixed triangle list, with the
//! correspondence check that makes poses of one face interchangeable.

use glam::Vec3;

use crate::error::{Error, Result};

/// A triangle mesh: named, validated (finite coordinates, indices in range).
///
/// Poses of one face share the triangle list and differ only in positions; check that
/// with [`Mesh::corresponds`] before blending.
///
/// ```
/// use glam::Vec3;
/// use inbetween_face::Mesh;
/// let neutral = Mesh::new("neutral", vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![[0, 1, 2]]).unwrap();
/// let raised = Mesh::new("raised", vec![Vec3::Z, Vec3::X, Vec3::Y], vec![[0, 1, 2]]).unwrap();
/// neutral.corresponds(&raised).unwrap();
/// assert_eq!(neutral.lerp(&raised, 0.25)[0], Vec3::new(0.0, 0.0, 0.25));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    name: String,
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// A mesh from positions and triangles (indices into the positions).
    pub fn new(name: &str, positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Result<Self> {
        check_finite(name, &positions)?;
        for (t, tri) in triangles.iter().enumerate() {
            for &v in tri {
                if v as usize >= positions.len() {
                    return Err(Error::BadIndex {
                        mesh: name.to_string(),
                        triangle: t,
                        vertex: v,
                        count: positions.len(),
                    });
                }
            }
        }
        Ok(Mesh {
            name: name.to_string(),
            positions,
            triangles,
        })
    }

    /// The mesh's name (its file stem, or the pose or target name).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The vertex positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// The triangles, as indices into [`Mesh::positions`].
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The same mesh in another pose (same triangles), validated.
    pub fn with_positions(&self, name: &str, positions: Vec<Vec3>) -> Result<Self> {
        check_finite(name, &positions)?;
        if positions.len() != self.positions.len() {
            return Err(Error::Mismatch {
                reference: self.name.clone(),
                other: name.to_string(),
                what: format!("{} vertices, not {}", positions.len(), self.positions.len()),
            });
        }
        Ok(Mesh {
            name: name.to_string(),
            positions,
            triangles: self.triangles.clone(),
        })
    }

    /// Checks that `other` is a pose of this mesh: the same vertex count and the same
    /// triangles, naming the first difference.
    pub fn corresponds(&self, other: &Mesh) -> Result<()> {
        let mismatch = |what: String| Error::Mismatch {
            reference: self.name.clone(),
            other: other.name.clone(),
            what,
        };
        if self.positions.len() != other.positions.len() {
            return Err(mismatch(format!(
                "{} vertices, not {}",
                other.positions.len(),
                self.positions.len()
            )));
        }
        if self.triangles.len() != other.triangles.len() {
            return Err(mismatch(format!(
                "{} triangles, not {}",
                other.triangles.len(),
                self.triangles.len()
            )));
        }
        if let Some(t) = (0..self.triangles.len()).find(|&t| self.triangles[t] != other.triangles[t]) {
            return Err(mismatch(format!(
                "triangle {t} is {:?}, not {:?}",
                other.triangles[t], self.triangles[t]
            )));
        }
        Ok(())
    }

    /// The linear in-between `p = p₁(1 − t) + p₂ t` of every vertex (`other` must
    /// correspond; see [`Mesh::corresponds`]).
    pub fn lerp(&self, other: &Mesh, t: f32) -> Vec<Vec3> {
        self.positions
            .iter()
            .zip(&other.positions)
            .map(|(&a, &b)| a + (b - a) * t)
            .collect()
    }

    /// Area-weighted vertex normals of the mesh in the pose `positions` (unit length;
    /// zero for a vertex on no triangle of non-zero area).
    pub fn normals(&self, positions: &[Vec3]) -> Vec<Vec3> {
        let mut n = vec![Vec3::ZERO; positions.len()];
        for &[a, b, c] in &self.triangles {
            let (a, b, c) = (a as usize, b as usize, c as usize);
            let face = (positions[b] - positions[a]).cross(positions[c] - positions[a]);
            n[a] += face;
            n[b] += face;
            n[c] += face;
        }
        n.iter().map(|v| v.normalize_or_zero()).collect()
    }
}

/// Rejects NaN and infinite coordinates, naming the vertex.
pub(crate) fn check_finite(name: &str, positions: &[Vec3]) -> Result<()> {
    match positions.iter().position(|p| !p.is_finite()) {
        Some(vertex) => Err(Error::NonFinite {
            mesh: name.to_string(),
            vertex,
        }),
        None => Ok(()),
    }
}
