//! # inbetween-face
//!
//! Facial animation over [`inbetween_anim`]'s tracks: corresponding meshes in poses,
//! blendshapes, regional blends, rig controls, direct manipulation and PCA, at
//! production scale.
//!
//! * [`Mesh`]: a triangle mesh in a pose, the correspondence check between poses
//!   (vertex count and triangles, the first difference named) and linear in-betweens
//!   `p = p₁(1 − t) + p₂t`; [`obj`] reads and writes OBJ poses in file order, [`gltf_io`]
//!   reads glTF meshes with (sparse) morph targets and their weight animations.
//! * [`Blendshapes`]: `neutral + Σ cₖ(w) Δₖ` with in-between targets, corrective shapes
//!   driven by products of weights, and a [`WeightPolicy`]; [`Evaluator`] evaluates
//!   frames in parallel in dense, half, quantised or sparse [`Layout`]s.
//! * [`Mask`] and [`region`]: per-vertex regions (painted, or plane and sphere falloffs
//!   through a C2 smoothstep) and Pighin-style regional blends.
//! * [`Rig`]: descriptive controls ("jaw open", "smile") driving shapes through curves;
//!   [`Rig::arkit`] for the ARKit names.
//! * [`manipulate`]: drag vertices, solve for the weights (pins, bounds, selected motion
//!   attenuation).
//! * [`Pca`]: mean, components, variance, projection, reconstruction and its error.
//! * [`render`]: a z-buffer software renderer to PNG (flat or smooth shading).
//!
//! ```
//! use glam::Vec3;
//! use inbetween_face::{Blendshapes, Mask, Mesh};
//! let neutral = Mesh::new("n", vec![Vec3::ZERO, Vec3::Y, Vec3::X], vec![[0, 1, 2]]).unwrap();
//! let mut face = Blendshapes::new(neutral.clone());
//! face.add_delta("raise", vec![Vec3::Z; 3]).unwrap();
//! // The upper half (y > 0.5) keeps the neutral pose, the rest takes the shape.
//! let upper = Mask::plane("upper", &neutral, Vec3::new(0.0, 0.5, 0.0), Vec3::Y, 0.0).unwrap();
//! let posed = upper.blend_weights(&face, &[0.0], &[1.0]).unwrap();
//! assert_eq!(posed[1], Vec3::Y); // above the plane: neutral
//! assert_eq!(posed[0], Vec3::Z); // below: raised
//! ```

pub mod blendshape;
pub mod error;
pub mod eval;
pub mod gltf_io;
pub mod manipulate;
pub mod mesh;
pub mod obj;
pub mod pca;
pub mod region;
pub mod render;
pub mod rig;

pub use blendshape::{Blendshapes, WeightPolicy};
pub use error::{Error, Result};
pub use eval::{Evaluator, Layout};
pub use mesh::Mesh;
pub use pca::Pca;
pub use region::Mask;
pub use rig::Rig;
