//! Renders the ICT head in a few poses to PNG files in a folder (default `/tmp`).
//!
//! `cargo run --release -p inbetween-face --example render_head [folder]`

use std::path::{Path, PathBuf};

use inbetween_face::gltf_io::read_gltf;
use inbetween_face::render::{Shading, View, ict_overlays, render, save_png};
use inbetween_face::{Blendshapes, Result};

fn main() -> Result<()> {
    let out = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "/tmp".into()));
    let model =
        read_gltf(&Path::new(env!("CARGO_MANIFEST_DIR")).join("data/ict-facekit/ict_face_arkit53.glb"))?;
    let shapes = Blendshapes::from_morph_model(&model)?;
    let mut w = vec![0.0; shapes.len()];
    w[shapes.index("jawOpen")?] = 0.6;
    w[shapes.index("mouthSmile_L")?] = 1.0;
    for (name, shading, yaw) in [
        ("head-smooth.png", Shading::Smooth, 0.0),
        ("head-flat.png", Shading::Flat, 0.5),
    ] {
        let view = View {
            shading,
            yaw,
            hidden: ict_overlays(),
            ..View::default()
        };
        let start = std::time::Instant::now();
        let image = render(shapes.neutral(), &shapes.evaluate(&w)?, &view)?;
        println!("{name}: {:?}", start.elapsed());
        save_png(&image, &out.join(name))?;
    }
    Ok(())
}
