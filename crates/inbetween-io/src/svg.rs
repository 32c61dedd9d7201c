//! SVG output of a [`Figure`].

use std::fmt::Write;

use glam::DVec2;

use crate::figure::{Anchor, Figure, Item, Stroke, Viewport, palette};

/// Escapes text for XML content and attribute values.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn stroke_attrs(s: &Stroke) -> String {
    let mut out = format!(
        r#"fill="none" stroke="{}" stroke-width="{}" stroke-linecap="round" stroke-linejoin="round""#,
        s.color.hex(),
        s.width
    );
    if s.color.3 != 255 {
        let _ = write!(out, r#" stroke-opacity="{:.3}""#, s.color.opacity());
    }
    if let Some(d) = s.dash {
        let _ = write!(out, r#" stroke-dasharray="{d} {d}""#);
    }
    out
}

fn pt(v: &Viewport, p: DVec2) -> String {
    let q = v.to_px(p);
    format!("{:.2},{:.2}", q.x, q.y)
}

/// The figure as a standalone SVG document.
pub fn to_svg(fig: &Figure) -> String {
    let v = fig.viewport();
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">"#,
        w = fig.width,
        h = fig.height
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    if fig.grid {
        write_grid(&mut s, fig, &v);
    }
    for item in &fig.items {
        match item {
            Item::Polyline {
                points,
                stroke,
                closed,
            } => {
                let tag = if *closed { "polygon" } else { "polyline" };
                let pts: Vec<String> = points.iter().map(|&p| pt(&v, p)).collect();
                let _ = writeln!(
                    s,
                    r#"<{tag} points="{}" {}/>"#,
                    pts.join(" "),
                    stroke_attrs(stroke)
                );
            }
            Item::Polygon { points, fill, stroke } => {
                let pts: Vec<String> = points.iter().map(|&p| pt(&v, p)).collect();
                let outline = stroke
                    .map(|st| stroke_attrs(&st).replacen(r#"fill="none" "#, "", 1))
                    .unwrap_or_default();
                let _ = writeln!(
                    s,
                    r#"<polygon points="{}" fill="{}" fill-opacity="{:.3}" {outline}/>"#,
                    pts.join(" "),
                    fill.hex(),
                    fill.opacity()
                );
            }
            Item::Cubic { points, stroke } => {
                let [a, b, c, d] = points.map(|p| pt(&v, p));
                let _ = writeln!(s, r#"<path d="M{a} C{b} {c} {d}" {}/>"#, stroke_attrs(stroke));
            }
            Item::Dot { at, radius, fill } => {
                let q = v.to_px(*at);
                let _ = writeln!(
                    s,
                    r#"<circle cx="{:.2}" cy="{:.2}" r="{radius}" fill="{}"/>"#,
                    q.x,
                    q.y,
                    fill.hex()
                );
            }
            Item::Arrow { from, to, stroke } => {
                let (a, b) = (v.to_px(*from), v.to_px(*to));
                let head = arrow_head(a, b, stroke.width);
                let _ = writeln!(
                    s,
                    r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" {}/>"#,
                    a.x,
                    a.y,
                    b.x,
                    b.y,
                    stroke_attrs(stroke)
                );
                if let Some([p, q, r]) = head {
                    let _ = writeln!(
                        s,
                        r#"<polygon points="{:.2},{:.2} {:.2},{:.2} {:.2},{:.2}" fill="{}"/>"#,
                        p.x,
                        p.y,
                        q.x,
                        q.y,
                        r.x,
                        r.y,
                        stroke.color.hex()
                    );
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
                let q = keep_on_canvas(
                    v.to_px(*at) + *offset,
                    text,
                    *size,
                    *anchor,
                    fig.width,
                    fig.height,
                );
                let anchor = match anchor {
                    Anchor::Start => "start",
                    Anchor::Middle => "middle",
                    Anchor::End => "end",
                };
                let _ = writeln!(
                    s,
                    r#"<text x="{:.2}" y="{:.2}" font-size="{size}" fill="{}" text-anchor="{anchor}">{}</text>"#,
                    q.x,
                    q.y,
                    color.hex(),
                    escape(text)
                );
            }
        }
    }
    s.push_str("</svg>\n");
    s
}

/// Moves a label's anchor so its (estimated) extent stays inside the canvas.
pub(crate) fn keep_on_canvas(
    q: DVec2,
    text: &str,
    size: f64,
    anchor: Anchor,
    width: f64,
    height: f64,
) -> DVec2 {
    // Average glyph advance of a sans-serif face is about 0.6 em.
    let w = 0.6 * size * text.chars().count() as f64;
    let (left, right) = match anchor {
        Anchor::Start => (0.0, w),
        Anchor::Middle => (w / 2.0, w / 2.0),
        Anchor::End => (w, 0.0),
    };
    let x = q.x.min(width - 4.0 - right).max(4.0 + left);
    let y = q.y.clamp(size + 2.0, height - 4.0);
    DVec2::new(x, y)
}

/// The filled triangle of an arrow head at `b` (pixel coordinates), or `None` for a
/// zero-length arrow.
pub fn arrow_head(a: DVec2, b: DVec2, width: f64) -> Option<[DVec2; 3]> {
    let dir = (b - a).try_normalize()?;
    let len = (4.0 + 3.0 * width).min((b - a).length());
    let side = dir.perp() * len * 0.45;
    let base = b - dir * len;
    Some([b, base + side, base - side])
}

/// Grid lines at round values inside the visible world box, labelled along the edges;
/// the lines through zero are drawn heavier.
fn write_grid(s: &mut String, fig: &Figure, v: &Viewport) {
    let (lo, hi) = (v.world_min, v.world_max);
    let step = v.grid_steps();
    let (xs, ys) = v.grid_lines();
    let grid = palette::GRID.hex();
    let line = |s: &mut String, a: DVec2, b: DVec2, value: f64, step: f64| {
        let (a, b) = (v.to_px(a), v.to_px(b));
        let w = if value.abs() < 1e-9 * step { 1.5 } else { 1.0 };
        let _ = writeln!(
            s,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{grid}" stroke-width="{w}"/>"#,
            a.x, a.y, b.x, b.y
        );
        (a, b)
    };
    for x in xs {
        line(s, DVec2::new(x, lo.y), DVec2::new(x, hi.y), x, step.x);
    }
    for y in ys {
        line(s, DVec2::new(lo.x, y), DVec2::new(hi.x, y), y, step.y);
    }
    let label = palette::CONTROL.hex();
    for (at, text, anchor) in v.tick_labels(fig.height) {
        let anchor = if anchor == Anchor::End { "end" } else { "middle" };
        let _ = writeln!(
            s,
            r#"<text x="{:.2}" y="{:.2}" font-size="10" fill="{label}" text-anchor="{anchor}">{text}</text>"#,
            at.x, at.y
        );
    }
}

pub use crate::figure::fmt_tick;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::{Color, Figure};

    #[test]
    fn svg_has_exact_cubic_path_and_escaped_text() {
        let mut f = Figure::new(200.0, 100.0);
        f.push(Item::Cubic {
            points: [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y],
            stroke: Stroke::solid(palette::CURVE, 2.0),
        });
        f.push(Item::Text {
            at: DVec2::ZERO,
            offset: DVec2::ZERO,
            text: "a < b & c".into(),
            size: 12.0,
            color: Color::rgb(0, 0, 0),
            anchor: Anchor::Start,
        });
        let s = to_svg(&f);
        assert!(s.starts_with("<svg"));
        assert!(s.contains(r#"<path d="M"#) && s.contains(" C"));
        assert!(s.contains("a &lt; b &amp; c"));
        assert!(s.trim_end().ends_with("</svg>"));
    }

    #[test]
    fn ticks() {
        assert_eq!(fmt_tick(0.30000000000000004, 0.1), "0.3");
        assert_eq!(fmt_tick(-1e-17, 0.1), "0.0");
        assert_eq!(fmt_tick(20.0, 10.0), "20");
    }
}
