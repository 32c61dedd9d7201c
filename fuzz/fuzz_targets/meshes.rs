//! The mesh readers on arbitrary input: OBJ text and glTF/GLB bytes must give a mesh or
//! a typed error, never a panic; a mesh that loads must evaluate and check
//! correspondence against itself.
#![no_main]

use inbetween_face::Blendshapes;
use inbetween_face::gltf_io::parse_gltf;
use inbetween_face::obj::parse_obj;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(mesh) = parse_obj("fuzz", &text) {
        mesh.corresponds(&mesh).expect("a mesh corresponds to itself");
        let _ = mesh.normals(mesh.positions());
    }
    if let Ok(model) = parse_gltf("fuzz.glb", "fuzz", data, None) {
        if let Ok(shapes) = Blendshapes::from_morph_model(&model) {
            let _ = shapes.evaluate(&model.default_weights);
        }
        for animation in &model.animations {
            let (a, b) = animation.span();
            let _ = animation.sample((a + b) / 2.0);
        }
    }
});
