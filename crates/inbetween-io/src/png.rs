//! PNG output of a [`Figure`], anti-aliased by tiny-skia.
//!
//! Text labels are drawn from DejaVu Sans glyph outlines (shipped with the project), so
//! the PNG shows the same labels as the SVG.

use glam::DVec2;
use tiny_skia::{Paint, PathBuilder, Pixmap, Stroke as SkStroke, StrokeDash, Transform};

use crate::figure::{Color, Figure, Item, Stroke, Viewport, palette};
use crate::svg::arrow_head;

fn paint(c: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.0, c.1, c.2, c.3);
    p.anti_alias = true;
    p
}

fn sk_stroke(s: &Stroke) -> SkStroke {
    let mut st = SkStroke {
        width: s.width as f32,
        line_cap: tiny_skia::LineCap::Round,
        line_join: tiny_skia::LineJoin::Round,
        ..SkStroke::default()
    };
    if let Some(d) = s.dash {
        st.dash = StrokeDash::new(vec![d as f32, d as f32], 0.0);
        st.line_cap = tiny_skia::LineCap::Butt;
    }
    st
}

fn polyline(v: &Viewport, points: &[DVec2], closed: bool) -> Option<tiny_skia::Path> {
    let mut pb = PathBuilder::new();
    for (i, &p) in points.iter().enumerate() {
        let q = v.to_px(p);
        if i == 0 {
            pb.move_to(q.x as f32, q.y as f32);
        } else {
            pb.line_to(q.x as f32, q.y as f32);
        }
    }
    if closed {
        pb.close();
    }
    pb.finish()
}

/// Renders the figure to PNG bytes.
///
/// # Errors
/// A message when the canvas size is zero or too large, or encoding fails.
pub fn to_png(fig: &Figure) -> Result<Vec<u8>, String> {
    let mut pm = Pixmap::new(fig.width.round() as u32, fig.height.round() as u32)
        .ok_or_else(|| format!("cannot make a {}×{} canvas", fig.width, fig.height))?;
    pm.fill(tiny_skia::Color::WHITE);
    let v = fig.viewport();
    let id = Transform::identity();
    if fig.grid {
        let (lo, hi) = (v.world_min, v.world_max);
        let grid = Stroke::solid(palette::GRID, 1.0);
        let (xs, ys) = v.grid_lines();
        let segments = xs
            .iter()
            .map(|&x| [DVec2::new(x, lo.y), DVec2::new(x, hi.y)])
            .chain(ys.iter().map(|&y| [DVec2::new(lo.x, y), DVec2::new(hi.x, y)]));
        for seg in segments {
            if let Some(p) = polyline(&v, &seg, false) {
                pm.stroke_path(&p, &paint(grid.color), &sk_stroke(&grid), id, None);
            }
        }
        // Tick labels, as in the SVG.
        let ticks = v.tick_labels(fig.height);
        for (at, text, anchor) in ticks {
            if let Some(path) = text_path(&text, 10.0, at, anchor) {
                pm.fill_path(
                    &path,
                    &paint(palette::CONTROL),
                    tiny_skia::FillRule::Winding,
                    id,
                    None,
                );
            }
        }
    }
    for item in &fig.items {
        match item {
            Item::Polyline {
                points,
                stroke,
                closed,
            } => {
                if let Some(p) = polyline(&v, points, *closed) {
                    pm.stroke_path(&p, &paint(stroke.color), &sk_stroke(stroke), id, None);
                }
            }
            Item::Polygon { points, fill, stroke } => {
                if let Some(p) = polyline(&v, points, true) {
                    pm.fill_path(&p, &paint(*fill), tiny_skia::FillRule::Winding, id, None);
                    if let Some(st) = stroke {
                        pm.stroke_path(&p, &paint(st.color), &sk_stroke(st), id, None);
                    }
                }
            }
            Item::Cubic { points, stroke } => {
                let [a, b, c, d] = points.map(|p| v.to_px(p));
                let mut pb = PathBuilder::new();
                pb.move_to(a.x as f32, a.y as f32);
                pb.cubic_to(
                    b.x as f32, b.y as f32, c.x as f32, c.y as f32, d.x as f32, d.y as f32,
                );
                if let Some(p) = pb.finish() {
                    pm.stroke_path(&p, &paint(stroke.color), &sk_stroke(stroke), id, None);
                }
            }
            Item::Dot { at, radius, fill } => {
                let q = v.to_px(*at);
                if let Some(p) = PathBuilder::from_circle(q.x as f32, q.y as f32, *radius as f32) {
                    pm.fill_path(&p, &paint(*fill), tiny_skia::FillRule::Winding, id, None);
                }
            }
            Item::Arrow { from, to, stroke } => {
                let (a, b) = (v.to_px(*from), v.to_px(*to));
                let mut pb = PathBuilder::new();
                pb.move_to(a.x as f32, a.y as f32);
                pb.line_to(b.x as f32, b.y as f32);
                if let Some(p) = pb.finish() {
                    pm.stroke_path(&p, &paint(stroke.color), &sk_stroke(stroke), id, None);
                }
                if let Some([p, q, r]) = arrow_head(a, b, stroke.width) {
                    let mut pb = PathBuilder::new();
                    pb.move_to(p.x as f32, p.y as f32);
                    pb.line_to(q.x as f32, q.y as f32);
                    pb.line_to(r.x as f32, r.y as f32);
                    pb.close();
                    if let Some(path) = pb.finish() {
                        pm.fill_path(
                            &path,
                            &paint(stroke.color),
                            tiny_skia::FillRule::Winding,
                            id,
                            None,
                        );
                    }
                }
            }
            Item::Text {
                at,
                offset,
                text,
                size,
                color,
                anchor,
            } => {
                let q = crate::svg::keep_on_canvas(
                    v.to_px(*at) + *offset,
                    text,
                    *size,
                    *anchor,
                    fig.width,
                    fig.height,
                );
                if let Some(path) = text_path(text, *size, q, *anchor) {
                    pm.fill_path(&path, &paint(*color), tiny_skia::FillRule::Winding, id, None);
                }
            }
        }
    }
    pm.encode_png().map_err(|e| e.to_string())
}

/// The label as a filled path of DejaVu Sans glyph outlines, baseline at `at` (pixels).
fn text_path(text: &str, size: f64, at: DVec2, anchor: crate::figure::Anchor) -> Option<tiny_skia::Path> {
    use crate::outline::{DEJAVU_SANS, text_outlines};
    let glyphs = text_outlines(DEJAVU_SANS, text, size, "DejaVuSans.ttf").ok()?;
    let width = glyphs
        .iter()
        .flatten()
        .flat_map(|c| c.pieces.iter().flat_map(|p| p.points().iter().map(|q| q.x)))
        .fold(0.0f64, f64::max);
    let shift = match anchor {
        crate::figure::Anchor::Start => 0.0,
        crate::figure::Anchor::Middle => width / 2.0,
        crate::figure::Anchor::End => width,
    };
    // Font units are y up; pixels are y down.
    let px = |p: DVec2| ((at.x + p.x - shift) as f32, (at.y - p.y) as f32);
    let mut pb = PathBuilder::new();
    for contour in glyphs.iter().flatten() {
        let Some(first) = contour.pieces.first() else {
            continue;
        };
        let (x, y) = px(first.points()[0]);
        pb.move_to(x, y);
        for piece in &contour.pieces {
            let p = piece.points();
            match p.len() {
                2 => {
                    let (x, y) = px(p[1]);
                    pb.line_to(x, y);
                }
                3 => {
                    let ((x1, y1), (x, y)) = (px(p[1]), px(p[2]));
                    pb.quad_to(x1, y1, x, y);
                }
                _ => {
                    let ((x1, y1), (x2, y2), (x, y)) = (px(p[1]), px(p[2]), px(p[3]));
                    pb.cubic_to(x1, y1, x2, y2, x, y);
                }
            }
        }
        pb.close();
    }
    pb.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_something_where_the_curve_is() {
        let mut f = Figure::new(120.0, 80.0);
        f.grid = false;
        f.push(Item::Polyline {
            points: vec![DVec2::ZERO, DVec2::new(1.0, 0.0)],
            stroke: Stroke::solid(Color::rgb(255, 0, 0), 4.0),
            closed: false,
        });
        let bytes = to_png(&f).unwrap();
        let pm = Pixmap::decode_png(&bytes).unwrap();
        let v = f.viewport();
        let mid = v.to_px(DVec2::new(0.5, 0.0));
        let px = pm.pixel(mid.x as u32, mid.y as u32).unwrap();
        assert!(px.red() > 200 && px.green() < 50, "{px:?}");
        let corner = pm.pixel(2, 2).unwrap();
        assert_eq!((corner.red(), corner.green(), corner.blue()), (255, 255, 255));
    }

    #[test]
    fn labels_are_rasterised() {
        use crate::figure::Anchor;
        let mut f = Figure::new(200.0, 100.0);
        f.grid = false;
        f.push(Item::Text {
            at: DVec2::ZERO,
            offset: DVec2::ZERO,
            text: "HHHH".into(),
            size: 40.0,
            color: Color::rgb(0, 0, 0),
            anchor: Anchor::Middle,
        });
        let pm = Pixmap::decode_png(&to_png(&f).unwrap()).unwrap();
        let dark = pm.pixels().iter().filter(|p| p.red() < 100).count();
        assert!(dark > 300, "{dark} dark pixels");
    }
}
