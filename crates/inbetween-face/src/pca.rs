//! Principal components of a set of poses or animation frames (`faer` linear algebra).
//!
//! With the poses as the rows of `X` (`m × 3n`, each row a pose's coordinates) and
//! `X̄ = X − 1μᵀ` centred on the mean pose `μ`, the principal components are the right
//! singular vectors of `X̄`, `X̄ = U Σ Vᵀ`. [`Pca::fit`] finds them from the small Gram
//! matrix `G = X̄ X̄ᵀ = U Σ² Uᵀ` (`m × m`; its eigenvectors give `V = X̄ᵀ U Σ⁻¹`), which
//! costs `m²·3n` for the product and `m³` for the eigenvalues: fast when there are
//! fewer poses than coordinates, as there are for faces. [`Pca::fit_thin_svd`] takes the
//! thin SVD of `X̄` directly, for comparison. The variance along component `i` is
//! `σᵢ² / (m − 1)`.

use faer::{Mat, Side};
use glam::Vec3;

use crate::error::{Error, Result};

/// Mean pose and principal components.
#[derive(Clone, Debug)]
pub struct Pca {
    mean: Vec<f64>,
    /// Columns: orthonormal components, by decreasing variance (`3n × k`, each
    /// component contiguous).
    basis: Mat<f64>,
    /// Every singular value of the centred data, decreasing (also those of components
    /// not kept).
    singular: Vec<f64>,
    samples: usize,
}

/// How well a pose is reconstructed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReconstructionError {
    /// Root mean square distance over the vertices.
    pub rms: f64,
    /// The largest distance.
    pub worst: f64,
    /// The vertex with the largest distance.
    pub worst_vertex: usize,
}

/// `X̄ᵀ` (one centred pose per column) and the mean.
fn data_matrix(poses: &[Vec<Vec3>]) -> Result<(Mat<f64>, Vec<f64>)> {
    let m = poses.len();
    if m < 2 {
        return Err(Error::Empty(format!("PCA needs at least 2 poses, not {m}")));
    }
    let n = poses[0].len();
    if n == 0 {
        return Err(Error::Empty("PCA needs vertices".into()));
    }
    for (k, p) in poses.iter().enumerate() {
        if p.len() != n {
            return Err(Error::Mismatch {
                reference: "pose 0".into(),
                other: format!("pose {k}"),
                what: format!("{} vertices, not {n}", p.len()),
            });
        }
        crate::mesh::check_finite(&format!("pose {k}"), p)?;
    }
    let d = 3 * n;
    let mut mean = vec![0.0f64; d];
    for p in poses {
        for (i, v) in p.iter().enumerate() {
            mean[3 * i] += v.x as f64;
            mean[3 * i + 1] += v.y as f64;
            mean[3 * i + 2] += v.z as f64;
        }
    }
    for v in &mut mean {
        *v /= m as f64;
    }
    // Built as X̄ᵀ (3n × m, column-major: each pose one contiguous column, filled in
    // order) and used through its transpose.
    let mut xt = Mat::<f64>::zeros(d, m);
    for (r, p) in poses.iter().enumerate() {
        let column = xt.col_as_slice_mut(r);
        for (i, v) in p.iter().enumerate() {
            column[3 * i] = v.x as f64 - mean[3 * i];
            column[3 * i + 1] = v.y as f64 - mean[3 * i + 1];
            column[3 * i + 2] = v.z as f64 - mean[3 * i + 2];
        }
    }
    Ok((xt, mean))
}

impl Pca {
    /// PCA by the Gram matrix, keeping at most `max_components` components (all with
    /// non-negligible variance when `None`).
    pub fn fit(poses: &[Vec<Vec3>], max_components: Option<usize>) -> Result<Pca> {
        let (xt, mean) = data_matrix(poses)?;
        let x = xt.transpose();
        let m = x.nrows();
        // Only the lower half of the symmetric Gram matrix is computed (and read).
        let mut gram = Mat::<f64>::zeros(m, m);
        faer::linalg::matmul::triangular::matmul(
            gram.as_mut(),
            faer::linalg::matmul::triangular::BlockStructure::TriangularLower,
            faer::Accum::Replace,
            x,
            faer::linalg::matmul::triangular::BlockStructure::Rectangular,
            xt.as_ref(),
            faer::linalg::matmul::triangular::BlockStructure::Rectangular,
            1.0,
            faer::get_global_parallelism(),
        );
        let eigen = gram
            .self_adjoint_eigen(Side::Lower)
            .map_err(|e| Error::Invalid(format!("the eigendecomposition failed: {e:?}")))?;
        // Ascending eigenvalues: reverse, and clip the rounding below zero.
        let s = eigen.S().column_vector();
        let u = eigen.U();
        let order: Vec<usize> = (0..m).rev().collect();
        let singular: Vec<f64> = order.iter().map(|&i| s[i].max(0.0).sqrt()).collect();
        // The Gram matrix squares the condition: eigenvalues below about ε·λ₀·m are
        // rounding, so components are kept down to σ = 1e-6 σ₀ (the f32 data's own
        // precision is 6e-8).
        let keep = kept(&singular, 1e-6, max_components);
        // V_kᵀ = Σ_k⁻¹ U_kᵀ X̄, then one Cholesky QR pass (V ← L⁻¹V with LLᵀ = VVᵀ)
        // to make the rows orthonormal to rounding.
        let ut = Mat::from_fn(keep, m, |r, c| u[(c, order[r])] / singular[r]);
        let mut components = &ut * x;
        if keep > 0 {
            let c = &components * components.transpose();
            if let Ok(llt) = c.llt(Side::Lower) {
                let l = llt.L();
                faer::linalg::triangular_solve::solve_lower_triangular_in_place(
                    l,
                    components.as_mut(),
                    faer::Par::rayon(0),
                );
            }
        }
        Ok(Pca {
            mean,
            basis: components.transpose().to_owned(),
            singular,
            samples: m,
        })
    }

    /// PCA by the thin SVD of the centred data (the reference [`Pca::fit`] is compared
    /// with).
    pub fn fit_thin_svd(poses: &[Vec<Vec3>], max_components: Option<usize>) -> Result<Pca> {
        let (x, mean) = data_matrix(poses)?;
        let svd = x
            .thin_svd()
            .map_err(|e| Error::Invalid(format!("the SVD failed: {e:?}")))?;
        let s = svd.S().column_vector();
        let singular: Vec<f64> = (0..s.nrows()).map(|i| s[i]).collect();
        let keep = kept(&singular, 1e-9, max_components);
        let basis = svd.V().subcols(0, keep).to_owned();
        Ok(Pca {
            mean,
            basis,
            singular,
            samples: x.nrows(),
        })
    }

    /// The mean pose.
    pub fn mean(&self) -> Vec<Vec3> {
        self.mean
            .chunks(3)
            .map(|c| Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32))
            .collect()
    }

    /// The number of components kept.
    pub fn len(&self) -> usize {
        self.basis.ncols()
    }

    /// Whether no component was kept (all poses equal).
    pub fn is_empty(&self) -> bool {
        self.basis.ncols() == 0
    }

    /// Component `i` as coordinates `[x₀, y₀, z₀, x₁, …]` (unit length).
    pub fn component_coordinates(&self, i: usize) -> &[f64] {
        self.basis.col_as_slice(i)
    }

    /// Component `i` as per-vertex directions (unit length as a whole).
    pub fn component(&self, i: usize) -> Vec<Vec3> {
        self.basis
            .col_as_slice(i)
            .chunks(3)
            .map(|c| Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32))
            .collect()
    }

    /// The largest entry of `VᵀV − I` over the kept components: how far from
    /// orthonormal they are.
    pub fn orthonormality_error(&self) -> f64 {
        let gram = self.basis.transpose() * &self.basis;
        let k = self.len();
        (0..k)
            .flat_map(|i| (0..k).map(move |j| (i, j)))
            .map(|(i, j)| (gram[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs())
            .fold(0.0, f64::max)
    }

    /// The singular values of the centred data, decreasing.
    pub fn singular_values(&self) -> &[f64] {
        &self.singular
    }

    /// The variance along each component, `σᵢ² / (m − 1)`.
    pub fn variances(&self) -> Vec<f64> {
        self.singular
            .iter()
            .map(|s| s * s / (self.samples - 1) as f64)
            .collect()
    }

    /// The share of the total variance each component explains.
    pub fn variance_explained(&self) -> Vec<f64> {
        let total: f64 = self.singular.iter().map(|s| s * s).sum();
        self.singular
            .iter()
            .map(|s| if total > 0.0 { s * s / total } else { 0.0 })
            .collect()
    }

    /// The fewest components that explain at least `fraction` of the variance.
    pub fn components_for(&self, fraction: f64) -> usize {
        let mut sum = 0.0;
        for (i, share) in self.variance_explained().iter().enumerate() {
            sum += share;
            if sum >= fraction - 1e-12 {
                return i + 1;
            }
        }
        self.singular.len()
    }

    /// The coordinates of `pose` along every kept component.
    pub fn project(&self, pose: &[Vec3]) -> Result<Vec<f64>> {
        if 3 * pose.len() != self.mean.len() {
            return Err(Error::Mismatch {
                reference: "the PCA's poses".into(),
                other: "the pose".into(),
                what: format!("{} vertices, not {}", pose.len(), self.mean.len() / 3),
            });
        }
        let centred: Vec<f64> = pose
            .iter()
            .flat_map(|p| [p.x, p.y, p.z])
            .zip(&self.mean)
            .map(|(x, m)| x as f64 - m)
            .collect();
        Ok((0..self.len())
            .map(|i| {
                self.basis
                    .col_as_slice(i)
                    .iter()
                    .zip(&centred)
                    .map(|(a, b)| a * b)
                    .sum()
            })
            .collect())
    }

    /// The pose `μ + Σᵢ cᵢ vᵢ` for the first `coordinates.len()` components.
    pub fn reconstruct(&self, coordinates: &[f64]) -> Vec<Vec3> {
        let out = self.sum(coordinates);
        out.chunks(3)
            .map(|c| Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32))
            .collect()
    }

    /// `μ + Σᵢ cᵢ vᵢ` as coordinates.
    fn sum(&self, coordinates: &[f64]) -> Vec<f64> {
        let mut out = self.mean.clone();
        for (i, &c) in coordinates.iter().enumerate().take(self.len()) {
            for (o, v) in out.iter_mut().zip(self.basis.col_as_slice(i)) {
                *o += c * v;
            }
        }
        out
    }

    /// The error of reconstructing `pose` from its first `k` coordinates.
    pub fn reconstruction_error(&self, pose: &[Vec3], k: usize) -> Result<ReconstructionError> {
        let coordinates = self.project(pose)?;
        let out = self.sum(&coordinates[..k.min(coordinates.len())]);
        let mut sum = 0.0;
        let (mut worst, mut worst_vertex) = (0.0f64, 0);
        for (v, p) in pose.iter().enumerate() {
            let d2: f64 = (0..3).map(|j| (p[j] as f64 - out[3 * v + j]).powi(2)).sum();
            sum += d2;
            if d2.sqrt() > worst {
                worst = d2.sqrt();
                worst_vertex = v;
            }
        }
        Ok(ReconstructionError {
            rms: (sum / pose.len() as f64).sqrt(),
            worst,
            worst_vertex,
        })
    }

    /// The pose a fraction `t` of the way from `a` to `b` in PCA coordinates (with `k`
    /// components): equal to the linear in-between of their reconstructions.
    pub fn interpolate(&self, a: &[Vec3], b: &[Vec3], t: f64, k: usize) -> Result<Vec<Vec3>> {
        let (ca, cb) = (self.project(a)?, self.project(b)?);
        let c: Vec<f64> = ca.iter().zip(&cb).take(k).map(|(x, y)| x + (y - x) * t).collect();
        Ok(self.reconstruct(&c))
    }
}

/// How many components to keep: those above rounding (`σ > floor·σ₀`), at most `max`.
fn kept(singular: &[f64], floor: f64, max: Option<usize>) -> usize {
    let top = singular.first().copied().unwrap_or(0.0);
    let significant = singular
        .iter()
        .take_while(|&&s| s > floor * top && s > 0.0)
        .count();
    max.map_or(significant, |m| m.min(significant))
}
