//! Demo figures for facial animation on the ICT-FaceKit head (MIT, USC ICT; the GLB
//! is embedded in the binary so the demo needs no input): the face in its poses,
//! Pighin-style regional blends, the region mask as a colour map, an in-between sequence
//! driven by keyed rig controls, and PCA of the 53 expressions.

use std::sync::OnceLock;

use glam::{DVec2, Vec2, Vec3};
use inbetween_anim::{HandleType, Interpolation, Key, Track};
use inbetween_face::render::{
    Pixmap, Shading, View, color_map, ict_overlays, png_bytes, render, side_by_side,
};
use inbetween_face::{Blendshapes, Mask, Pca, Rig};
use inbetween_io::figure::{Anchor, Figure, Item, Stroke, palette};

use super::{Entry, H, W, dots};

use crate::ict::CREDIT;

fn head() -> &'static Blendshapes {
    static HEAD: OnceLock<Blendshapes> = OnceLock::new();
    HEAD.get_or_init(|| {
        let model = crate::ict::model();
        Blendshapes::from_morph_model(&model).expect("its targets fit its mesh")
    })
}

fn weights(set: &[(&str, f32)]) -> Vec<f32> {
    head().weights_of(set).expect("ICT shape names")
}

/// The face framed (cm: x right, y up).
fn face_view(size: (u32, u32)) -> View {
    View {
        size,
        frame: Some((Vec2::new(-8.5, -10.5), Vec2::new(8.5, 8.0))),
        hidden: ict_overlays(),
        ..View::default()
    }
}

fn panel(pose: &[Vec3], view: &View) -> Pixmap {
    render(head().neutral(), pose, view).expect("the head renders")
}

fn strip(poses: &[Vec<Vec3>], view: &View) -> (Vec<u8>, u32, u32) {
    let panels: Vec<_> = poses.iter().map(|p| panel(p, view)).collect();
    let image = side_by_side(&panels, 6).expect("the panels fit");
    (
        png_bytes(&image).expect("PNG encodes"),
        image.width(),
        image.height(),
    )
}

fn sad() -> Vec<f32> {
    weights(&[
        ("browInnerUp_L", 1.0),
        ("browInnerUp_R", 1.0),
        ("mouthFrown_L", 1.0),
        ("mouthFrown_R", 1.0),
    ])
}

fn surprised() -> Vec<f32> {
    weights(&[
        ("browInnerUp_L", 1.0),
        ("browInnerUp_R", 1.0),
        ("browOuterUp_L", 1.0),
        ("browOuterUp_R", 1.0),
        ("eyeWide_L", 1.0),
        ("eyeWide_R", 1.0),
        ("jawOpen", 0.5),
    ])
}

fn smile() -> Vec<f32> {
    weights(&[
        ("mouthSmile_L", 1.0),
        ("mouthSmile_R", 1.0),
        ("cheekSquint_L", 0.5),
        ("cheekSquint_R", 0.5),
    ])
}

/// The plane mask of the upper face: y above 1.5 cm, with a 3 cm smooth ramp.
fn upper_face() -> Mask {
    Mask::plane(
        "upper face",
        head().neutral(),
        Vec3::new(0.0, 1.5, 0.0),
        Vec3::Y,
        3.0,
    )
    .expect("a valid plane")
}

/// The head in four of its poses.
pub fn poses_figure() -> Entry {
    let model = head();
    let poses: Vec<Vec<Vec3>> = [
        weights(&[]),
        weights(&[("jawOpen", 1.0)]),
        smile(),
        weights(&[
            ("browInnerUp_L", 1.0),
            ("browInnerUp_R", 1.0),
            ("browOuterUp_L", 1.0),
            ("browOuterUp_R", 1.0),
        ]),
    ]
    .iter()
    .map(|w| model.evaluate(w).expect("valid weights"))
    .collect();
    let view = View {
        size: (230, 280),
        hidden: ict_overlays(),
        ..View::default()
    };
    let mut panels: Vec<Pixmap> = poses.iter().map(|p| panel(p, &view)).collect();
    let flat = View {
        shading: Shading::Flat,
        yaw: 0.6,
        ..view.clone()
    };
    panels.push(panel(&poses[1], &flat));
    let image = side_by_side(&panels, 6).expect("fits");
    let (png, w, h) = (png_bytes(&image).expect("PNG"), image.width(), image.height());
    Entry::png(
        "face-poses.png",
        "A real face in its poses",
        &format!(
            "The ICT head (26,719 vertices, 53 expression blendshapes as sparse glTF morph targets), rendered by the crate's z-buffer rasteriser with smooth shading. Left to right: neutral; jawOpen = 1; smile (mouthSmile L and R = 1, cheekSquint = 0.5); brows raised (browInnerUp and browOuterUp = 1); and jawOpen again, turned 0.6 rad and flat shaded (one normal per triangle, so the facets of the mesh show). Every pose is neutral + Σ wₖ Δₖ. {CREDIT}"
        ),
        png,
        w,
        h,
    )
}

/// Pighin et al.'s blends: worried (global) and the fake smile (regional).
pub fn regional_figure() -> Entry {
    let model = head();
    let (sad, surprised, smile) = (sad(), surprised(), smile());
    let worried: Vec<f32> = sad.iter().zip(&surprised).map(|(a, b)| 0.5 * (a + b)).collect();
    let neutral = weights(&[]);
    let fake = upper_face()
        .blend_weights(model, &neutral, &smile)
        .expect("matching sizes");
    let poses = vec![
        model.evaluate(&sad).expect("valid"),
        model.evaluate(&surprised).expect("valid"),
        model.evaluate(&worried).expect("valid"),
        model.evaluate(&smile).expect("valid"),
        fake,
    ];
    let (png, w, h) = strip(&poses, &face_view((200, 220)));
    Entry::png(
        "face-regional.png",
        "Global and regional blends (after Pighin et al. 98)",
        &format!(
            "Left to right: sad; surprised; worried, their global half-and-half blend; a smile; and the fake smile, the upper face of neutral with the lower face of the smile through the mask of the next figure (y above 1.5 cm, a 3 cm C2 ramp). The eyes of the fake smile do not squint and no seam shows where the ramp runs across the cheeks: the largest edge strain of the blend is 0.195 against 0.807 for a hard split (measured in the tests). {CREDIT}"
        ),
        png,
        w,
        h,
    )
}

/// The region mask as a colour map.
pub fn mask_figure() -> Entry {
    let model = head();
    let mask = upper_face();
    let colors: Vec<Vec3> = mask.values().iter().map(|&m| color_map(m)).collect();
    let front = View {
        colors: Some(colors.clone()),
        size: (260, 300),
        hidden: ict_overlays(),
        ..View::default()
    };
    let side = View {
        yaw: 0.9,
        ..front.clone()
    };
    let pose = model.neutral().positions();
    let image = side_by_side(&[panel(pose, &front), panel(pose, &side)], 6).expect("fits");
    Entry::png(
        "face-mask.png",
        "A region mask as a colour map",
        &format!(
            "The upper-face mask of the fake smile: 1 (yellow) above y = 3 cm, 0 (purple) below y = 0, and the quintic smoothstep 6x⁵ − 15x⁴ + 10x³ between, so the blend is C2 across the border. Masks can also be painted (per-vertex values or listed indices in JSON), spheres with a falloff, or the ICT sub-mesh vertex ranges. {CREDIT}"
        ),
        png_bytes(&image).expect("PNG"),
        image.width(),
        image.height(),
    )
}

/// The control curves of the sequence: jaw, smile and brows keyed with auto-clamped
/// Bezier handles.
fn control_tracks() -> Vec<(&'static str, Track<f32>)> {
    let keyed = |keys: &[(f32, f32)]| {
        Track::new(
            keys.iter()
                .map(|&(t, v)| {
                    Key::new(t, v)
                        .with_interpolation(Interpolation::Bezier)
                        .with_handle_type(HandleType::AutoClamped)
                })
                .collect(),
        )
        .expect("valid keys")
    };
    vec![
        ("smile", keyed(&[(0.0, 0.0), (1.0, 1.0), (2.5, 0.2), (4.0, -0.6)])),
        (
            "jaw open",
            keyed(&[(0.0, 0.0), (1.5, 0.1), (2.5, 0.8), (4.0, 0.1)]),
        ),
        (
            "worry brows",
            keyed(&[(0.0, 0.0), (2.0, 0.0), (3.0, 1.0), (4.0, 0.9)]),
        ),
    ]
}

const FRAMES: [f32; 6] = [0.0, 0.8, 1.6, 2.4, 3.2, 4.0];

/// An in-between sequence along keyed control curves.
pub fn sequence_figure() -> Entry {
    let model = head();
    let rig = Rig::arkit(model).expect("the ICT names");
    let tracks = control_tracks();
    let poses: Vec<Vec<Vec3>> = FRAMES
        .iter()
        .map(|&t| {
            model
                .evaluate(&rig.animate(&tracks, t).expect("valid controls"))
                .expect("valid weights")
        })
        .collect();
    let (png, w, h) = strip(&poses, &face_view((150, 170)));
    Entry::png(
        "face-sequence.png",
        "In-betweens along keyed control curves",
        &format!(
            "Frames at t = 0, 0.8, 1.6, 2.4, 3.2 and 4 s of an animation that keys three rig controls (smile, jaw open, worry brows; curves in the next figure) rather than raw weights: the ARKit rig maps each control to its shapes through driver curves (a full smile also squints the cheeks, easing in from half a smile). The face moves through the expressions along smooth curves, not straight cuts between poses. {CREDIT}"
        ),
        png,
        w,
        h,
    )
}

/// The control curves of the sequence, with its frames marked.
pub fn controls_figure() -> Entry {
    let mut fig = Figure::new(W, H);
    fig.equal_axes = false;
    fig.grid = true;
    let colors = [palette::CURVE, palette::CURVE2, palette::CURVE3];
    for (i, (name, track)) in control_tracks().iter().enumerate() {
        let points: Vec<DVec2> = (0..=400)
            .map(|j| {
                let t = 4.0 * j as f32 / 400.0;
                DVec2::new(t as f64, track.sample(t) as f64)
            })
            .collect();
        fig.push(Item::Polyline {
            points,
            stroke: Stroke::solid(colors[i], 2.2),
            closed: false,
        });
        let keys: Vec<DVec2> = track
            .keys()
            .iter()
            .map(|k| DVec2::new(k.time as f64, k.value as f64))
            .collect();
        dots(&mut fig, &keys, colors[i], 3.5);
        fig.push(Item::Text {
            at: DVec2::new(0.0, 1.25),
            offset: DVec2::new(4.0 + 120.0 * i as f64, 0.0),
            text: name.to_string(),
            size: 12.0,
            color: colors[i],
            anchor: Anchor::Start,
        });
    }
    for &t in &FRAMES {
        fig.push(Item::Polyline {
            points: vec![DVec2::new(t as f64, -0.7), DVec2::new(t as f64, 1.1)],
            stroke: Stroke::dashed(palette::CONTROL, 1.0, 3.0),
            closed: false,
        });
    }
    Entry::new(
        "face-controls.svg",
        "The keyed controls of the sequence",
        "Control value against time for the sequence above: each control keyed at four times with auto-clamped Bezier handles (flat at the extremes, no overshoot past a key), dashed lines at the rendered frames. The smile runs from -1 (a frown) to 1.",
        fig,
    )
}

fn expression_pca() -> (Pca, Vec<Vec<Vec3>>) {
    let model = head();
    let neutral = model.neutral().positions();
    let poses: Vec<Vec<Vec3>> = model
        .deltas()
        .iter()
        .map(|d| neutral.iter().zip(d).map(|(n, d)| *n + *d).collect())
        .collect();
    (Pca::fit(&poses, None).expect("53 poses"), poses)
}

/// Variance explained by each principal component of the 53 expressions.
pub fn pca_variance_figure() -> Entry {
    let (pca, _) = expression_pca();
    let shares = pca.variance_explained();
    let mut fig = Figure::new(W, H);
    fig.equal_axes = false;
    fig.grid = true;
    let shown = 30;
    let mut cumulative = 0.0;
    let mut curve = Vec::new();
    for (i, s) in shares.iter().take(shown).enumerate() {
        let x = i as f64 + 1.0;
        fig.push(Item::Polygon {
            points: vec![
                DVec2::new(x - 0.35, 0.0),
                DVec2::new(x + 0.35, 0.0),
                DVec2::new(x + 0.35, *s),
                DVec2::new(x - 0.35, *s),
            ],
            fill: palette::CURVE.alpha(200),
            stroke: None,
        });
        cumulative += s;
        curve.push(DVec2::new(x, cumulative));
    }
    fig.push(Item::Polyline {
        points: curve.clone(),
        stroke: Stroke::solid(palette::CURVE2, 2.0),
        closed: false,
    });
    dots(&mut fig, &curve, palette::CURVE2, 2.5);
    let counts: Vec<usize> = [0.8, 0.9, 0.95, 0.99]
        .iter()
        .map(|&f| pca.components_for(f))
        .collect();
    for (&k, label) in counts.iter().zip(["80%", "90%", "95%", "99%"]) {
        fig.push(Item::Text {
            at: curve[(k - 1).min(shown - 1)],
            offset: DVec2::new(0.0, 14.0),
            text: format!("{label}: {k}"),
            size: 11.0,
            color: palette::TEXT,
            anchor: Anchor::Middle,
        });
    }
    Entry::new(
        "face-pca-variance.svg",
        "Principal components of the 53 expressions",
        &format!(
            "Share of the variance per component (bars) and cumulative (orange), PCA of the 53 expression poses by the Gram matrix (faer). {} / {} / {} / {} components explain 80 / 90 / 95 / 99 % — the same counts as an independent numpy computation on these shapes. The shapes are far from independent: 53 sliders hold about 11 degrees of freedom at 95 %.",
            counts[0], counts[1], counts[2], counts[3]
        ),
        fig,
    )
}

/// A pose reconstructed from few components.
pub fn pca_reconstruction_figure() -> Entry {
    let (pca, _) = expression_pca();
    let model = head();
    let target = model
        .evaluate(&weights(&[
            ("jawOpen", 0.6),
            ("mouthSmile_L", 0.8),
            ("browInnerUp_R", 0.7),
            ("eyeBlink_L", 0.5),
            ("noseSneer_R", 0.4),
        ]))
        .expect("valid");
    let ks = [1usize, 4, 11];
    let coords = pca.project(&target).expect("same mesh");
    let mut poses: Vec<Vec<Vec3>> = ks.iter().map(|&k| pca.reconstruct(&coords[..k])).collect();
    poses.push(target.clone());
    let errors: Vec<String> = ks
        .iter()
        .map(|&k| {
            let e = pca.reconstruction_error(&target, k).expect("same mesh");
            format!("k = {k}: RMS {:.3} cm, worst {:.2} cm", e.rms, e.worst)
        })
        .collect();
    let (png, w, h) = strip(&poses, &face_view((200, 220)));
    Entry::png(
        "face-pca-reconstruction.png",
        "Reconstruction from a few principal components",
        &format!(
            "A five-shape mix (right: jawOpen 0.6, mouthSmile_L 0.8, browInnerUp_R 0.7, eyeBlink_L 0.5, noseSneer_R 0.4) projected onto the expressions' principal components and rebuilt from the first 1, 4 and 11 (left to right). Errors over the 26,719 vertices: {}. {CREDIT}",
            errors.join("; ")
        ),
        png,
        w,
        h,
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_embedded_head_loads() {
        assert_eq!(super::head().len(), 53);
    }
}
