//! The ICT-FaceKit head (MIT License, USC Institute for Creative Technologies), embedded
//! so that the demo and the `face` commands work with no input.

use inbetween_face::gltf_io::{MorphModel, parse_gltf};

/// The GLB: 26,719 vertices, 53 ARKit-style expression shapes, a demo animation.
pub static ICT_GLB: &[u8] = include_bytes!("../../inbetween-face/data/ict-facekit/ict_face_arkit53.glb");

/// The credit line for anything made from the head.
pub const CREDIT: &str =
    "Face model: ICT-FaceKit (ICT Face Model Light), USC Institute for Creative Technologies, MIT License.";

/// The embedded head, parsed.
pub fn model() -> MorphModel {
    parse_gltf("ict_face_arkit53.glb (embedded)", "ict", ICT_GLB, None).expect("the embedded head parses")
}
