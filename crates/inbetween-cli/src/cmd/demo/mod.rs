//! `inbetween demo`: the gallery page, one figure per curve of the library.
//!
//! Everything is built from embedded data, so the command needs no input. Each figure is
//! an SVG file beside `index.html`; every file is written atomically.

use std::path::{Path, PathBuf};

use glam::{DAffine2, DMat2, DVec2, DVec3};
use inbetween::basis::bernstein::bernstein;
use inbetween::prelude::*;
use inbetween_io::figure::{Anchor, Color, Figure, Item, Stroke, palette};
use inbetween_io::projection::Camera;
use inbetween_io::svg::{escape, to_svg};

use crate::figures::{add_arrow, add_bezier, add_box, add_control_polygon, add_hull, label};

mod drawing;
mod faces;
mod splines;
mod tracks;

/// Options of `inbetween demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Folder to write the page into (created if missing).
    #[arg(long, default_value = "inbetween-demo")]
    out: PathBuf,
}

/// One figure of the page.
struct Entry {
    file: &'static str,
    title: &'static str,
    caption: String,
    figure: Figure,
    /// Extra HTML shown under the figure (the cubic's table).
    extra: Option<String>,
    /// A raster picture (PNG bytes) shown instead of the figure, which then only gives
    /// the size.
    png: Option<Vec<u8>>,
}

impl Entry {
    fn new(file: &'static str, title: &'static str, caption: &str, figure: Figure) -> Self {
        Entry {
            file,
            title,
            caption: caption.to_string(),
            figure,
            extra: None,
            png: None,
        }
    }

    /// An entry showing a PNG picture of `width × height` pixels.
    fn png(
        file: &'static str,
        title: &'static str,
        caption: &str,
        png: Vec<u8>,
        width: u32,
        height: u32,
    ) -> Self {
        Entry {
            png: Some(png),
            ..Entry::new(file, title, caption, Figure::new(width as f64, height as f64))
        }
    }
}

/// Writes the page and prints the path of `index.html`.
pub fn run(args: Args) -> Result<(), String> {
    let entries = entries();
    for e in &entries {
        match &e.png {
            Some(bytes) => write(&args.out.join(e.file), bytes)?,
            None => write(&args.out.join(e.file), to_svg(&e.figure).as_bytes())?,
        }
    }
    let index = args.out.join("index.html");
    let editor = args.out.join("editor").join("index.html").is_file();
    write(&index, page(&entries, editor).as_bytes())?;
    let shown = std::fs::canonicalize(&index).unwrap_or(index);
    println!("{}", shown.display());
    Ok(())
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    inbetween_io::atomic::write_atomic(path, bytes).map_err(|e| e.to_string())
}

pub(super) const W: f64 = 520.0;
pub(super) const H: f64 = 360.0;

fn entries() -> Vec<Entry> {
    vec![
        line_figure(),
        cubic_table_figure(),
        sine_figure(),
        circle_figure(),
        bezier_figure(),
        bernstein_figure(),
        de_casteljau_figure(),
        hermite_figure(),
        bezier_3d_figure(),
        affine_figure(),
        splines::joints_figure(),
        splines::editing_figure(),
        splines::catmull_rom_figure(),
        splines::local_control_figure(),
        splines::nurbs_circle_figure(),
        splines::weights_figure(),
        splines::overshoot_figure(),
        drawing::methods_figure(),
        drawing::subdivision_figure(),
        drawing::deviation_figure(),
        drawing::arclength_figure(),
        drawing::fit_figure(),
        drawing::glyphs_figure(),
        tracks::modes_figure(),
        tracks::vector_clamping_figure(),
        tracks::easing_figure(),
        tracks::colour_figure(),
        tracks::angle_figure(),
        tracks::rotation_figure(),
        faces::poses_figure(),
        faces::regional_figure(),
        faces::mask_figure(),
        faces::sequence_figure(),
        faces::controls_figure(),
        faces::pca_variance_figure(),
        faces::pca_reconstruction_figure(),
    ]
}

pub(super) fn dots(fig: &mut Figure, points: &[DVec2], color: Color, radius: f64) {
    for &p in points {
        fig.push(Item::Dot {
            at: p,
            radius,
            fill: color,
        });
    }
}

fn line_figure() -> Entry {
    let line = Line::new(DVec2::new(1.0, 1.0), DVec2::new(5.0, 3.0));
    let (a, b) = line.coefficients();
    let mut fig = Figure::new(W, H);
    fig.push(Item::Arrow {
        from: DVec2::ZERO,
        to: b,
        stroke: Stroke::dashed(palette::CONTROL, 1.5, 4.0),
    });
    fig.push(label(b * 0.5, "b = P0", DVec2::new(8.0, 4.0), Anchor::Start));
    fig.push(Item::Polyline {
        points: vec![line.p0, line.p1],
        stroke: Stroke::solid(palette::CURVE, 3.0),
        closed: false,
    });
    add_arrow(
        &mut fig,
        b + DVec2::new(0.0, 1.2),
        b + DVec2::new(0.0, 1.2) + a,
        "a = P1 − P0",
    );
    for i in 0..=4 {
        let t = i as f64 / 4.0;
        let p = line.eval(t);
        fig.push(Item::Dot {
            at: p,
            radius: 4.0,
            fill: palette::CURVE,
        });
        fig.push(label(
            p,
            &format!("t = {t}"),
            DVec2::new(6.0, 16.0),
            Anchor::Start,
        ));
    }
    fig.push(label(line.p0, "P0", DVec2::new(-8.0, -8.0), Anchor::End));
    fig.push(label(line.p1, "P1", DVec2::new(8.0, -8.0), Anchor::Start));
    Entry {
        file: "line.svg",
        title: "Line segment",
        caption: format!(
            "Q(t) = P0(1 − t) + P1 t is the same line as Q(t) = a t + b with a = P1 − P0 = ({}, {}) and b = P0 = ({}, {}); equal steps in t are equal steps along the line.",
            a.x, a.y, b.x, b.y
        ),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn cubic_table_figure() -> Entry {
    let x = Polynomial::cubic(-5.0, 8.0, -3.0, 3.0).expect("finite");
    let rows = x.table(10);
    let mut fig = Figure::new(W, H);
    fig.equal_axes = false;
    let curve: Vec<DVec2> = (0..=200)
        .map(|i| i as f64 / 200.0)
        .map(|u| DVec2::new(u, x.eval(u)))
        .collect();
    fig.push(Item::Polyline {
        points: curve,
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: false,
    });
    let table_pts: Vec<DVec2> = rows.iter().map(|(p, v)| DVec2::new(p[0], *v)).collect();
    dots(&mut fig, &table_pts, palette::CURVE2, 4.0);
    fig.push(label(
        DVec2::new(0.5, 2.6),
        "x(u) = −5u³ + 8u² − 3u + 3",
        DVec2::ZERO,
        Anchor::Middle,
    ));
    let mut html =
        String::from("<table><thead><tr><th>u</th><th>u²</th><th>u³</th><th>x(u)</th></tr></thead><tbody>");
    for (powers, value) in &rows {
        let cell = |v: f64| format!("{}", (v * 1e12).round() / 1e12);
        html.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            cell(powers[0]),
            cell(powers[1]),
            cell(powers[2]),
            cell(*value)
        ));
    }
    html.push_str("</tbody></table>");
    Entry {
        file: "cubic.svg",
        title: "Cubic polynomial and its table",
        caption: "The power-basis cubic x(u) = a u³ + b u² + c u + d with a = −5, b = 8, c = −3, d = 3, evaluated by Horner's rule at u = 0, 0.1, …, 1 (orange dots, the table below).".into(),
        figure: fig,
        extra: Some(html),
        png: None,
    }
}

fn sine_figure() -> Entry {
    let (lo, hi) = (-30.0, 60.0);
    let swing = Sine::between(lo, hi).expect("finite");
    let mut fig = Figure::new(W, H);
    fig.equal_axes = false;
    for (v, name) in [(lo, "min −30°"), (hi, "max 60°")] {
        fig.push(Item::Polyline {
            points: vec![DVec2::new(0.0, v), DVec2::new(1.0, v)],
            stroke: Stroke::dashed(palette::CONTROL, 1.2, 5.0),
            closed: false,
        });
        fig.push(label(
            DVec2::new(1.0, v),
            name,
            DVec2::new(-4.0, if v > 0.0 { -6.0 } else { 16.0 }),
            Anchor::End,
        ));
    }
    let pts: Vec<DVec2> = (0..=200)
        .map(|i| i as f64 / 200.0)
        .map(|t| DVec2::new(t, swing.eval(t)))
        .collect();
    fig.push(Item::Polyline {
        points: pts,
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: false,
    });
    let unit = Sine::unit(45.0).expect("finite");
    let pts: Vec<DVec2> = (0..=200)
        .map(|i| i as f64 / 200.0)
        .map(|t| DVec2::new(t, unit.eval(t)))
        .collect();
    fig.push(Item::Polyline {
        points: pts,
        stroke: Stroke::dashed(palette::CURVE2, 1.5, 3.0),
        closed: false,
    });
    fig.push(label(
        DVec2::new(0.02, 45.0),
        "45° · sin 2πt",
        DVec2::new(4.0, -8.0),
        Anchor::Start,
    ));
    Entry {
        file: "sine.svg",
        title: "Sine oscillator",
        caption: "0 ≤ t ≤ 1 is mapped onto 0 ≤ θ ≤ 2π; a joint angle swinging between −30° and 60° is 15° + 45° · sin 2πt (blue); dashed orange is the unit sine scaled by 45°.".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn circle_figure() -> Entry {
    let c = Circle::new(DVec2::new(1.0, 2.0), 2.0).expect("finite");
    let mut fig = Figure::new(W, H);
    let pts = c.sample_uniform(200);
    fig.push(Item::Polyline {
        points: pts,
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: true,
    });
    fig.push(Item::Dot {
        at: c.center,
        radius: 4.0,
        fill: palette::CONTROL,
    });
    fig.push(label(
        c.center,
        "(a, b) = (1, 2)",
        DVec2::new(8.0, 16.0),
        Anchor::Start,
    ));
    for k in 0..8 {
        let t = k as f64 * std::f64::consts::FRAC_PI_4;
        let p = c.eval(t);
        fig.push(Item::Dot {
            at: p,
            radius: 3.5,
            fill: palette::CURVE2,
        });
        let out = (p - c.center).normalize() * 16.0;
        let names = ["t = 0", "π/4", "π/2", "3π/4", "π", "5π/4", "3π/2", "7π/4"];
        fig.push(label(
            p,
            names[k],
            DVec2::new(out.x, -out.y + 4.0),
            if out.x < -1.0 {
                Anchor::End
            } else if out.x > 1.0 {
                Anchor::Start
            } else {
                Anchor::Middle
            },
        ));
    }
    let start = c.eval(0.0);
    add_arrow(
        &mut fig,
        start,
        start + c.unit_tangent(0.0).expect("moving") * 1.2,
        "Q′(0)",
    );
    Entry {
        file: "circle.svg",
        title: "Circle",
        caption: "x = a + r sin t, y = b + r cos t for 0 ≤ t ≤ 2π: it starts at the top and runs clockwise at constant speed r.".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn demo_cubic() -> CubicBez<DVec2> {
    CubicBez::new(
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.5),
        DVec2::new(3.5, 3.0),
        DVec2::new(4.5, 0.5),
    )
}

fn bezier_figure() -> Entry {
    let q = demo_cubic();
    let mut fig = Figure::new(W, H);
    add_hull(&mut fig, &q.points());
    add_control_polygon(&mut fig, &q.points(), true);
    add_bezier(&mut fig, &q.to_bezier(), palette::CURVE, 100);
    add_arrow(
        &mut fig,
        q.p0,
        q.p0 + q.start_tangent() * 0.15,
        "Q′(0) = 3(P1 − P0)",
    );
    add_arrow(
        &mut fig,
        q.p3,
        q.p3 + q.end_tangent() * 0.15,
        "Q′(1) = 3(P3 − P2)",
    );
    let b = q.bounding_box();
    fig.push(Item::Polyline {
        points: vec![
            b.min,
            DVec2::new(b.max.x, b.min.y),
            b.max,
            DVec2::new(b.min.x, b.max.y),
        ],
        stroke: Stroke::dashed(palette::CURVE3, 1.0, 2.0),
        closed: true,
    });
    Entry {
        file: "bezier.svg",
        title: "Cubic Bezier curve",
        caption: "Q(u) = Σ Pᵢ Bᵢ(u): the curve (blue) interpolates P0 and P3, its end tangents are 3(P1 − P0) and 3(P3 − P2) (red, drawn at 0.15×), and it stays inside the convex hull of the control points (yellow); green dashes are its exact tight bounding box from the roots of Q′.".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn bernstein_figure() -> Entry {
    let mut fig = Figure::new(W, H);
    fig.equal_axes = false;
    let colors = [palette::CURVE, palette::CURVE2, palette::CURVE3, palette::CURVE4];
    let names = [
        "B₀(u) = (1−u)³",
        "B₁(u) = 3u(1−u)²",
        "B₂(u) = 3u²(1−u)",
        "B₃(u) = u³",
    ];
    let peaks = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0];
    for i in 0..4 {
        let pts: Vec<DVec2> = (0..=200)
            .map(|k| k as f64 / 200.0)
            .map(|u| DVec2::new(u, bernstein(3, i, u)))
            .collect();
        fig.push(Item::Polyline {
            points: pts,
            stroke: Stroke::solid(colors[i], 2.5),
            closed: false,
        });
        let at = DVec2::new(peaks[i], bernstein(3, i, peaks[i]));
        let (dx, anchor) = match i {
            0 => (8.0, Anchor::Start),
            3 => (-8.0, Anchor::End),
            _ => (0.0, Anchor::Middle),
        };
        fig.push(Item::Text {
            at,
            offset: DVec2::new(dx, -8.0),
            text: names[i].into(),
            size: 12.0,
            color: colors[i],
            anchor,
        });
    }
    let sum: Vec<DVec2> = (0..=50)
        .map(|k| k as f64 / 50.0)
        .map(|u| DVec2::new(u, (0..4).map(|i| bernstein(3, i, u)).sum()))
        .collect();
    fig.push(Item::Polyline {
        points: sum,
        stroke: Stroke::dashed(palette::CONTROL, 1.5, 4.0),
        closed: false,
    });
    fig.push(label(
        DVec2::new(0.5, 1.0),
        "Σ Bᵢ(u) = 1",
        DVec2::new(0.0, -8.0),
        Anchor::Middle,
    ));
    Entry {
        file: "bernstein.svg",
        title: "Bernstein basis functions",
        caption: "The cubic Bernstein polynomials Bᵢ(u) = C(3, i) uⁱ (1 − u)³⁻ⁱ are non-negative on [0, 1] and sum to one (dashed): every curve point is a weighted average of the control points.".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn de_casteljau_figure() -> Entry {
    let q = demo_cubic().to_bezier();
    let u = 0.5;
    let tri = q.de_casteljau(u);
    let mut fig = Figure::new(W, H);
    add_bezier(&mut fig, &q, palette::CURVE.alpha(110), 100);
    add_control_polygon(&mut fig, q.points(), true);
    let colors = [palette::CURVE3, palette::CURVE2];
    for (k, row) in tri.rows.iter().enumerate().skip(1) {
        if row.len() >= 2 {
            fig.push(Item::Polyline {
                points: row.clone(),
                stroke: Stroke::solid(colors[(k - 1) % 2], 1.8),
                closed: false,
            });
        }
        dots(
            &mut fig,
            row,
            if row.len() == 1 {
                palette::TANGENT
            } else {
                colors[(k - 1) % 2]
            },
            if row.len() == 1 { 5.5 } else { 4.0 },
        );
    }
    fig.push(label(
        tri.point(),
        "Q(0.5)",
        DVec2::new(0.0, 20.0),
        Anchor::Middle,
    ));
    Entry {
        file: "de-casteljau.svg",
        title: "de Casteljau construction at u = 0.5",
        caption: "Repeated linear interpolation at u = 0.5: the control polygon (grey), its midpoints (green), their midpoints (orange) and the point Q(0.5) (red). The left and right edges of the triangle are the control polygons of the two halves.".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn hermite_figure() -> Entry {
    let h = CubicHermite::new(
        DVec2::new(0.0, 0.0),
        DVec2::new(4.0, 1.0),
        DVec2::new(3.0, 6.0),
        DVec2::new(6.0, -3.0),
    );
    let mut fig = Figure::new(W, H);
    let b = h.to_bezier();
    add_control_polygon(&mut fig, &b.points(), false);
    add_bezier(&mut fig, &b.to_bezier(), palette::CURVE, 100);
    add_arrow(&mut fig, h.p0, h.p0 + h.m0 / 3.0, "R0/3");
    add_arrow(&mut fig, h.p1, h.p1 + h.m1 / 3.0, "R1/3");
    fig.push(label(h.p0, "P0", DVec2::new(-8.0, 14.0), Anchor::End));
    fig.push(label(h.p1, "P1", DVec2::new(8.0, 16.0), Anchor::Start));
    Entry {
        file: "hermite.svg",
        title: "Hermite segment",
        caption: "Q(u) = U · M_H · [P0 P1 R0 R1]ᵀ: two points and two tangents. The same curve as the cubic Bezier with handles P0 + R0/3 and P1 − R1/3 (grey dots).".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn demo_cubic_3d() -> CubicBez<DVec3> {
    CubicBez::new(
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(3.0, 0.5, 2.5),
        DVec3::new(0.5, 3.0, 3.0),
        DVec3::new(3.0, 3.0, 0.5),
    )
}

fn bezier_3d_figure() -> Entry {
    let q = demo_cubic_3d();
    let cam = Camera::default();
    let mut fig = Figure::new(W, H);
    fig.grid = false;
    let bx = q.control_box();
    add_box(&mut fig, &bx.min, &bx.max, &cam);
    let control: Vec<DVec2> = q.points().iter().map(|&p| cam.project(p)).collect();
    add_hull(&mut fig, &control);
    add_control_polygon(&mut fig, &control, true);
    let pts: Vec<DVec2> = q
        .sample_uniform(200)
        .into_iter()
        .map(|p| cam.project(p))
        .collect();
    fig.push(Item::Polyline {
        points: pts,
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: false,
    });
    // Shadow on the floor of the box, to read depth.
    let shadow: Vec<DVec2> = q
        .sample_uniform(100)
        .into_iter()
        .map(|p| cam.project(DVec3::new(p.x, p.y, bx.min.z)))
        .collect();
    fig.push(Item::Polyline {
        points: shadow,
        stroke: Stroke::dashed(palette::CURVE.alpha(90), 1.2, 3.0),
        closed: false,
    });
    for (axis, name) in [(DVec3::X, "x"), (DVec3::Y, "y"), (DVec3::Z, "z")] {
        let a = cam.project(bx.min);
        let b = cam.project(bx.min + axis * 0.8);
        fig.push(Item::Arrow {
            from: a,
            to: b,
            stroke: Stroke::solid(palette::CONTROL, 1.2),
        });
        fig.push(label(b, name, DVec2::new(4.0, -4.0), Anchor::Start));
    }
    Entry {
        file: "bezier-3d.svg",
        title: "3-D Bezier inside its parallelepiped",
        caption: "A space curve lies inside the convex hull of its control points, and so inside their axis-aligned box (the parallelepiped, purple); orthographic camera at azimuth −60°, elevation 25°, with the curve's shadow on the box floor dashed.".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

fn affine_figure() -> Entry {
    let q = demo_cubic();
    let a = DAffine2::from_mat2_translation(
        DMat2::from_angle(0.6) * DMat2::from_cols(DVec2::new(1.0, 0.0), DVec2::new(0.6, 0.8)),
        DVec2::new(5.5, -1.0),
    );
    let moved = q.transform(&a);
    let mut fig = Figure::new(W, H);
    add_control_polygon(&mut fig, &q.points(), false);
    add_bezier(&mut fig, &q.to_bezier(), palette::CURVE, 100);
    add_control_polygon(&mut fig, &moved.points(), false);
    add_bezier(&mut fig, &moved.to_bezier(), palette::CURVE2, 100);
    // Transformed samples of the original fall on the curve of transformed control points.
    let mapped: Vec<DVec2> = q
        .sample_uniform(11)
        .into_iter()
        .map(|p| a.transform_point2(p))
        .collect();
    dots(&mut fig, &mapped, palette::TANGENT, 3.5);
    fig.push(label(q.p0, "original", DVec2::new(-6.0, 16.0), Anchor::Start));
    fig.push(label(
        moved.p0,
        "A(P0 … P3)",
        DVec2::new(10.0, 4.0),
        Anchor::Start,
    ));
    Entry {
        file: "affine.svg",
        title: "Affine transform",
        caption: "Affine invariance: the curve of the transformed control points (orange) passes through the transformed points of the original curve (red dots) — here a rotation by 0.6 rad, a shear and a translation.".into(),
        figure: fig,
        extra: None,
        png: None,
    }
}

/// The page; `editor`: the browser editor (`scripts/web`) is in the folder's `editor/`,
/// and the page links to it.
fn page(entries: &[Entry], editor: bool) -> String {
    let editor = if editor {
        r#"<p class="lead">Drag the curves and keys yourself in the <a href="editor/index.html">browser editor</a>: the library compiled to WebAssembly.</p>"#
    } else {
        r#"<p class="lead">The browser editor is not in this folder: <code>scripts/demo</code> (or <code>scripts/web DIR/editor</code>) builds it.</p>"#
    };
    let mut cards = String::new();
    for e in entries {
        cards.push_str(&format!(
            "<figure><h2>{}</h2><img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{}\"><figcaption>{}</figcaption>{}</figure>\n",
            escape(e.title),
            e.file,
            e.figure.width,
            e.figure.height,
            escape(e.title),
            escape(&e.caption),
            e.extra.as_deref().unwrap_or("")
        ));
    }
    format!(
        r#"<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>inbetween: the curves</title>
<style>
body {{ font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 24px; color: #111827; background: #f9fafb; }}
h1 {{ font-size: 24px; margin: 0 0 4px; }} p.lead {{ margin: 0 0 20px; color: #4b5563; }}
main {{ display: grid; grid-template-columns: repeat(auto-fill, minmax(540px, 1fr)); gap: 18px; }}
figure {{ margin: 0; background: white; border: 1px solid #e5e7eb; border-radius: 8px; padding: 10px; }}
figure img {{ max-width: 100%; height: auto; }}
figure h2 {{ font-size: 16px; margin: 0 0 6px; }}
figcaption {{ font-size: 13px; color: #374151; margin-top: 6px; line-height: 1.4; }}
table {{ border-collapse: collapse; margin-top: 8px; font-size: 12px; }}
td, th {{ border: 1px solid #e5e7eb; padding: 2px 8px; text-align: right; }}
</style></head><body>
<h1>inbetween: the curves</h1>
<p class="lead">Every figure is computed by the library; regenerate with <code>inbetween demo</code>.</p>
{editor}
<main>
{cards}</main>
</body></html>
"#
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_entry_has_a_figure_and_a_caption() {
        let entries = entries();
        assert!(entries.len() >= 20);
        for e in &entries {
            match &e.png {
                // A rendered picture: PNG bytes of the size the page states.
                Some(png) => {
                    assert!(
                        e.file.ends_with(".png") && png.starts_with(b"\x89PNG"),
                        "{}",
                        e.file
                    );
                    let width = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
                    assert_eq!(width as f64, e.figure.width, "{}", e.file);
                }
                None => assert!(!e.figure.items.is_empty(), "{}", e.file),
            }
            assert!(e.caption.len() > 40, "{}", e.file);
        }
        let html = page(&entries, false);
        for e in &entries {
            assert!(html.contains(e.file));
        }
        assert!(html.contains("<td>2.685</td>"));
        assert!(!html.contains("href=\"editor/index.html\""));
        assert!(page(&entries, true).contains("<a href=\"editor/index.html\">browser editor</a>"));
    }
}
