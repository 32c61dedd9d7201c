//! # inbetween-face
//!
//! Facial animation over [`inbetween_anim`]'s tracks.
//!
//! * [`Mesh`]: a triangle mesh in a pose, the correspondence check between poses, and
//!   linear in-betweens; [`obj`] and [`gltf_io`] read OBJ poses and glTF morph targets.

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
