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
pub mod mesh;
pub mod obj;

pub use blendshape::{Blendshapes, WeightPolicy};
pub use error::{Error, Result};
pub use eval::{Evaluator, Layout};
pub use mesh::Mesh;
