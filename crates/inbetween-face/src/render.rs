//! A small software renderer for faces: a z-buffered triangle rasteriser with flat or
//! smooth (per-pixel interpolated normal) Lambert shading, optional per-vertex colours
//! (for mask maps), 3×3 supersampling, from a fixed orthographic camera turned about the
//! vertical axis. Output is a `tiny-skia` pixmap, saved as PNG.

use std::path::Path;

use glam::{Vec2, Vec3};
pub use tiny_skia::Pixmap;

use crate::error::{Error, Result};
use crate::mesh::Mesh;

/// Flat (one normal per triangle) or smooth (vertex normals interpolated) shading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    /// One normal per triangle: facets visible.
    Flat,
    /// Area-weighted vertex normals, interpolated across each triangle.
    Smooth,
}

/// What and how to draw.
#[derive(Clone, Debug)]
pub struct View {
    /// Image width and height in pixels.
    pub size: (u32, u32),
    /// Shading.
    pub shading: Shading,
    /// Turn of the head about the vertical (y) axis, radians (positive: the head's left
    /// towards the viewer).
    pub yaw: f32,
    /// The world-space box framed (in the turned head's coordinates: x right, y up);
    /// `None` frames every drawn vertex.
    pub frame: Option<(Vec2, Vec2)>,
    /// Vertices whose triangles are not drawn (overlay geometry such as eye occlusion
    /// shells).
    pub hidden: Vec<std::ops::Range<usize>>,
    /// Per-vertex albedo (linear RGB in `[0, 1]`); a skin tone when `None`.
    pub colors: Option<Vec<Vec3>>,
}

impl Default for View {
    fn default() -> Self {
        View {
            size: (400, 480),
            shading: Shading::Smooth,
            yaw: 0.0,
            frame: None,
            hidden: Vec::new(),
            colors: None,
        }
    }
}

const SUPERSAMPLE: usize = 3;
const SKIN: Vec3 = Vec3::new(0.80, 0.64, 0.55);

/// Renders `mesh` in the pose `positions`.
pub fn render(mesh: &Mesh, positions: &[Vec3], view: &View) -> Result<Pixmap> {
    let n = mesh.positions().len();
    if positions.len() != n {
        return Err(Error::Mismatch {
            reference: mesh.name().to_string(),
            other: "the pose rendered".into(),
            what: format!("{} vertices, not {n}", positions.len()),
        });
    }
    if let Some(c) = &view.colors
        && c.len() != n
    {
        return Err(Error::Mismatch {
            reference: mesh.name().to_string(),
            other: "the vertex colours".into(),
            what: format!("{} colours for {n} vertices", c.len()),
        });
    }
    let (w, h) = view.size;
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        return Err(Error::Invalid(format!("image size {w}×{h} is not in 1..=8192")));
    }
    let hidden = |v: u32| view.hidden.iter().any(|r| r.contains(&(v as usize)));
    let (sin, cos) = view.yaw.sin_cos();
    let turned: Vec<Vec3> = positions
        .iter()
        .map(|p| Vec3::new(cos * p.x + sin * p.z, p.y, -sin * p.x + cos * p.z))
        .collect();
    let drawn: Vec<[u32; 3]> = mesh
        .triangles()
        .iter()
        .copied()
        .filter(|t| !t.iter().any(|&v| hidden(v)))
        .collect();
    let (lo, hi) = view.frame.unwrap_or_else(|| {
        drawn.iter().flatten().fold(
            (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY)),
            |(a, b), &v| {
                let p = turned[v as usize].truncate();
                (a.min(p), b.max(p))
            },
        )
    });
    let (sw, sh) = (w as usize * SUPERSAMPLE, h as usize * SUPERSAMPLE);
    let extent = (hi - lo).max(Vec2::splat(1e-6));
    let scale = 0.92 * (sw as f32 / extent.x).min(sh as f32 / extent.y);
    let centre = (lo + hi) / 2.0;
    let screen: Vec<Vec3> = turned
        .iter()
        .map(|p| {
            Vec3::new(
                sw as f32 / 2.0 + (p.x - centre.x) * scale,
                sh as f32 / 2.0 - (p.y - centre.y) * scale,
                p.z,
            )
        })
        .collect();
    let normals = mesh.normals(&turned);
    let light = Vec3::new(-0.35, 0.45, 1.0).normalize();
    let mut depth = vec![f32::NEG_INFINITY; sw * sh];
    let mut color = vec![Vec3::ONE; sw * sh];
    for t in &drawn {
        let [a, b, c] = t.map(|v| v as usize);
        let (pa, pb, pc) = (screen[a], screen[b], screen[c]);
        let area = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
        if area.abs() < 1e-12 {
            continue;
        }
        let face = (turned[b] - turned[a])
            .cross(turned[c] - turned[a])
            .normalize_or_zero();
        let albedo = |v: usize| view.colors.as_ref().map_or(SKIN, |c| c[v]);
        let x0 = pa.x.min(pb.x).min(pc.x).floor().max(0.0) as usize;
        let x1 = (pa.x.max(pb.x).max(pc.x).ceil() as usize).min(sw.saturating_sub(1));
        let y0 = pa.y.min(pb.y).min(pc.y).floor().max(0.0) as usize;
        let y1 = (pa.y.max(pb.y).max(pc.y).ceil() as usize).min(sh.saturating_sub(1));
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
                // Barycentric weights of the sample point.
                let wa = ((pb.x - px) * (pc.y - py) - (pb.y - py) * (pc.x - px)) / area;
                let wb = ((pc.x - px) * (pa.y - py) - (pc.y - py) * (pa.x - px)) / area;
                let wc = 1.0 - wa - wb;
                if wa < 0.0 || wb < 0.0 || wc < 0.0 {
                    continue;
                }
                let z = wa * pa.z + wb * pb.z + wc * pc.z;
                let i = y * sw + x;
                if z <= depth[i] {
                    continue;
                }
                depth[i] = z;
                let normal = match view.shading {
                    Shading::Flat => face,
                    Shading::Smooth => {
                        (normals[a] * wa + normals[b] * wb + normals[c] * wc).normalize_or(face)
                    }
                };
                // Two-sided Lambert with a little ambient light.
                let diffuse = normal.dot(light).abs();
                let base = albedo(a) * wa + albedo(b) * wb + albedo(c) * wc;
                color[i] = base * (0.22 + 0.78 * diffuse);
            }
        }
    }
    let mut pixmap = Pixmap::new(w, h).ok_or_else(|| Error::Invalid("cannot allocate the image".into()))?;
    let data = pixmap.data_mut();
    for y in 0..h as usize {
        for x in 0..w as usize {
            let mut sum = Vec3::ZERO;
            for dy in 0..SUPERSAMPLE {
                for dx in 0..SUPERSAMPLE {
                    sum += color[(y * SUPERSAMPLE + dy) * sw + x * SUPERSAMPLE + dx];
                }
            }
            let linear = sum / (SUPERSAMPLE * SUPERSAMPLE) as f32;
            let o = 4 * (y * w as usize + x);
            for (k, c) in linear.to_array().iter().enumerate() {
                data[o + k] = (to_srgb(*c) * 255.0 + 0.5) as u8;
            }
            data[o + 3] = 255;
        }
    }
    Ok(pixmap)
}

/// The sRGB encoding of a linear value in `[0, 1]`.
fn to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// A colour map for values in `[0, 1]` (dark blue through teal to yellow, after
/// viridis), linear RGB.
pub fn color_map(t: f32) -> Vec3 {
    let stops = [
        Vec3::new(0.267, 0.005, 0.329),
        Vec3::new(0.229, 0.322, 0.546),
        Vec3::new(0.128, 0.567, 0.551),
        Vec3::new(0.369, 0.789, 0.383),
        Vec3::new(0.993, 0.906, 0.144),
    ];
    let t = t.clamp(0.0, 1.0) * (stops.len() - 1) as f32;
    let i = (t as usize).min(stops.len() - 2);
    let f = t - i as f32;
    // The stops are sRGB; decode for the linear pipeline.
    let srgb = stops[i] * (1.0 - f) + stops[i + 1] * f;
    srgb.map(|c| {
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    })
}

/// The PNG bytes of a pixmap.
pub fn png_bytes(pixmap: &Pixmap) -> Result<Vec<u8>> {
    pixmap
        .encode_png()
        .map_err(|e| Error::Invalid(format!("PNG encoding failed: {e}")))
}

/// Writes a pixmap as PNG, atomically (a temporary file renamed into place).
pub fn save_png(pixmap: &Pixmap, path: &Path) -> Result<()> {
    let bytes = png_bytes(pixmap)?;
    inbetween_io::atomic::write_atomic(path, &bytes).map_err(|e| Error::Io {
        path: path.to_path_buf(),
        source: std::io::Error::other(e.to_string()),
    })
}

/// The ICT-FaceKit overlay shells (lacrimal fluid, eye blend and eye occlusion) that a
/// renderer without transparency should leave out.
pub fn ict_overlays() -> Vec<std::ops::Range<usize>> {
    // Lacrimal fluid 24,591–24,998, eye blend 24,999–25,046, eye occlusion 25,047–25,350.
    vec![24_591..24_999, 24_999..25_047, 25_047..25_351]
}

/// Images placed left to right on white, top-aligned, with `gap` pixels between.
pub fn side_by_side(images: &[Pixmap], gap: u32) -> Result<Pixmap> {
    let width = images.iter().map(|p| p.width()).sum::<u32>() + gap * images.len().saturating_sub(1) as u32;
    let height = images.iter().map(|p| p.height()).max().unwrap_or(0);
    let mut out = Pixmap::new(width.max(1), height.max(1))
        .ok_or_else(|| Error::Invalid("cannot allocate the image".into()))?;
    out.fill(tiny_skia::Color::WHITE);
    let mut x = 0;
    for image in images {
        out.draw_pixmap(
            x as i32,
            0,
            image.as_ref(),
            &tiny_skia::PixmapPaint::default(),
            tiny_skia::Transform::identity(),
            None,
        );
        x += image.width() + gap;
    }
    Ok(out)
}
