//! The drawing and measuring figures of the demo page.

use glam::DVec2;
use inbetween::draw;
use inbetween::measure::{ArcLength, ArcLengthParam};
use inbetween::prelude::*;
use inbetween_io::figure::{Anchor, Figure, Item, Stroke, palette};

use super::{Entry, H, W, dots};
use crate::figures::label;

fn demo_curve() -> CubicBez<DVec2> {
    CubicBez::new(
        DVec2::new(0.0, 0.0),
        DVec2::new(0.3, 3.0),
        DVec2::new(3.7, -1.0),
        DVec2::new(4.0, 2.0),
    )
}

/// The four methods on the same curve at the same tolerance.
pub(super) fn methods_figure() -> Entry {
    let c = demo_curve();
    let tol = 0.01;
    let mut fig = Figure::new(W, H);
    fig.grid = false;
    // Each method in its own band, offset vertically.
    let adaptive = draw::flatten(&c, tol);
    let flat = draw::subdivide_flat(&c.to_bezier(), tol).polyline;
    // Uniform stepping and forward differencing need this many steps to reach the tolerance.
    let mut n = 1;
    while draw::stats(&c, &draw::step(&c, n)).max_deviation > tol {
        n += 1;
    }
    let stepped = draw::step(&c, n);
    let fd = draw::forward_differencing(&c, n);
    let rows = [
        ("uniform steps", stepped),
        ("forward differencing", fd),
        ("subdivision, flatness test", flat),
        ("adaptive flattener", adaptive),
    ];
    for (i, (name, poly)) in rows.iter().enumerate() {
        let offset = DVec2::new(5.2 * (i % 2) as f64, -4.6 * (i / 2) as f64);
        let st = draw::stats(&c, poly);
        let pts: Vec<DVec2> = poly.points.iter().map(|&p| p + offset).collect();
        fig.push(Item::Polyline {
            points: pts.clone(),
            stroke: Stroke::solid(palette::CURVE, 1.5),
            closed: false,
        });
        dots(&mut fig, &pts, palette::CURVE2, 2.2);
        let stats = format!("{} segments, max deviation {:.4}", st.segments, st.max_deviation);
        for (line, text) in [(0.0, name.to_string()), (14.0, stats)] {
            fig.push(Item::Text {
                at: DVec2::new(2.0, -0.8) + offset,
                offset: DVec2::new(0.0, line),
                text,
                size: 11.0,
                color: palette::TEXT,
                anchor: Anchor::Middle,
            });
        }
    }
    Entry::new(
        "drawing-methods.svg",
        "Four ways to draw a curve at tolerance 0.01",
        "The same cubic drawn to within 0.01: uniform steps and forward differencing (same points, additions only) need the step that suits the tightest bend everywhere; de Casteljau subdivision with a flatness test on the control polygon adapts but is conservative; the adaptive flattener places vertices by the curvature density and checks each piece exactly. Counts and deviations are measured.",
        fig,
    )
}

/// The nearest point of a polyline to `q`: on its nearest segment.
fn nearest_on_polyline(points: &[DVec2], q: DVec2) -> DVec2 {
    points
        .windows(2)
        .map(|w| {
            let ab = w[1] - w[0];
            let s = ((q - w[0]).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
            w[0] + ab * s
        })
        .min_by(|a, b| a.distance(q).total_cmp(&b.distance(q)))
        .unwrap_or(q)
}

/// The distance between a curve and a polyline, both ways: the flattener's polyline
/// (vertices on the curve), and the same with one vertex moved off it.
pub(super) fn deviation_figure() -> Entry {
    let c = demo_curve();
    let tol = 0.05;
    let mut fig = Figure::new(W, 252.0);
    fig.grid = false;
    let on = draw::flatten(&c, tol);
    let mut off = on.clone();
    let k = off.points.len() / 2;
    let normal = c.derivative(off.params[k], 1).perp().normalize();
    off.points[k] += normal * 0.5;
    let mut captions = Vec::new();
    for (i, poly) in [&on, &off].into_iter().enumerate() {
        let shift = DVec2::new(5.2 * i as f64, 0.0);
        let d = draw::deviation(&c, poly);
        add_bezier_shifted(&mut fig, &c, shift);
        let pts: Vec<DVec2> = poly.points.iter().map(|&p| p + shift).collect();
        fig.push(Item::Polyline {
            points: pts.clone(),
            stroke: Stroke::solid(palette::CURVE2, 1.5),
            closed: false,
        });
        dots(&mut fig, &pts, palette::CURVE2, 2.2);
        // Where the measure is taken: the curve point `C(t)` it reports, joined to the
        // farthest point (its nearest on the polyline where the curve's side decides,
        // the polyline point it is nearest to where the polyline's does).
        let on_curve = c.eval(d.t);
        let other = if d.distance > d.from_curve {
            poly.points[k]
        } else {
            nearest_on_polyline(&poly.points, on_curve)
        };
        fig.push(Item::Polyline {
            points: vec![on_curve + shift, other + shift],
            stroke: Stroke::solid(palette::TANGENT, 2.0),
            closed: false,
        });
        dots(
            &mut fig,
            &[on_curve + shift, other + shift],
            palette::TANGENT,
            3.0,
        );
        let lines = [
            if i == 0 {
                "flattened at 0.05".to_string()
            } else {
                "one vertex moved 0.5 off".to_string()
            },
            format!("curve to polyline {:.3}", d.from_curve),
            format!("both ways {:.3}", d.distance),
        ];
        for (row, text) in lines.into_iter().enumerate() {
            fig.push(Item::Text {
                at: DVec2::new(2.0, -1.0) + shift,
                offset: DVec2::new(0.0, 14.0 * row as f64),
                text,
                size: 11.0,
                color: palette::TEXT,
                anchor: Anchor::Middle,
            });
        }
        captions.push(d);
    }
    Entry::new(
        "deviation.svg",
        "How far a curve and a polyline are apart, both ways",
        &format!(
            "draw::deviation measures the largest distance from a point of the curve (blue) to the polyline and from a point of the polyline to the curve, each against the whole of the other, and reports the larger (red: where it is taken). Left: the adaptive flattener at 0.05, every vertex on the curve, both ways {:.3}. Right: the middle vertex moved 0.5 off the curve; every point of the curve stays within {:.3} of the polyline, but the vertex itself is {:.3} from the curve.",
            captions[0].distance, captions[1].from_curve, captions[1].distance
        ),
        fig,
    )
}

/// The cubic `c` drawn shifted by `shift`, as an exact cubic.
fn add_bezier_shifted(fig: &mut Figure, c: &CubicBez<DVec2>, shift: DVec2) {
    fig.push(Item::Cubic {
        points: [c.p0 + shift, c.p1 + shift, c.p2 + shift, c.p3 + shift],
        stroke: Stroke::solid(palette::CURVE, 2.0),
    });
}

/// De Casteljau subdivision at depths 1 to 4, with the control polygons at the limit.
pub(super) fn subdivision_figure() -> Entry {
    let c = demo_curve().to_bezier();
    let mut fig = Figure::new(W, H);
    fig.grid = false;
    for depth in 1..=4u32 {
        let offset = DVec2::new(5.0 * ((depth - 1) % 2) as f64, -4.5 * ((depth - 1) / 2) as f64);
        let sub = draw::subdivide_depth(&c, depth);
        let curve: Vec<DVec2> = c.sample_uniform(100).into_iter().map(|p| p + offset).collect();
        fig.push(Item::Polyline {
            points: curve,
            stroke: Stroke::solid(palette::CURVE.alpha(90), 3.0),
            closed: false,
        });
        for poly in &sub.polygons {
            let pts: Vec<DVec2> = poly.iter().map(|&p| p + offset).collect();
            fig.push(Item::Polyline {
                points: pts.clone(),
                stroke: Stroke::solid(palette::CURVE2, 1.2),
                closed: false,
            });
            dots(&mut fig, &pts, palette::CURVE2, 2.0);
        }
        fig.push(label(
            DVec2::new(2.0, -1.4) + offset,
            &format!("depth {depth}: {} pieces", sub.polygons.len()),
            DVec2::ZERO,
            Anchor::Middle,
        ));
    }
    Entry::new(
        "subdivision.svg",
        "de Casteljau subdivision, depths 1 to 4",
        "Splitting at u = ½ again and again: the control polygons of the pieces (orange) close in on the curve (blue) quickly, which is why drawing the polygons at the limit draws the curve.",
        fig,
    )
}

/// Equal steps in u against equal steps in arc length.
pub(super) fn arclength_figure() -> Entry {
    let c = CubicBez::new(
        DVec2::new(0.0, 0.0),
        DVec2::new(0.2, 2.5),
        DVec2::new(1.0, 2.5),
        DVec2::new(4.0, 0.5),
    );
    let mut fig = Figure::new(W, H);
    let n = 16;
    let r = ArcLengthParam::new(c, 1e-9);
    let l = r.length();
    let offset = DVec2::new(0.0, -3.2);
    for (shift, pts) in [
        (
            DVec2::ZERO,
            (0..=n).map(|i| c.eval(i as f64 / n as f64)).collect::<Vec<_>>(),
        ),
        (
            offset,
            (0..=n)
                .map(|i| r.eval(l * i as f64 / n as f64))
                .collect::<Vec<_>>(),
        ),
    ] {
        let curve: Vec<DVec2> = c.sample_uniform(200).into_iter().map(|p| p + shift).collect();
        fig.push(Item::Polyline {
            points: curve,
            stroke: Stroke::solid(palette::CURVE, 2.0),
            closed: false,
        });
        let moved: Vec<DVec2> = pts.iter().map(|&p| p + shift).collect();
        dots(&mut fig, &moved, palette::CURVE2, 3.5);
    }
    fig.grid = false;
    fig.push(label(
        DVec2::new(2.2, 2.3),
        "equal steps in u",
        DVec2::ZERO,
        Anchor::Start,
    ));
    fig.push(label(
        DVec2::new(2.2, 2.3) + offset,
        &format!("equal steps in arc length (L = {:.3})", c.arclen(1e-9)),
        DVec2::ZERO,
        Anchor::Start,
    ));
    Entry::new(
        "arc-length.svg",
        "Choose the right parameter: u against arc length",
        "Seventeen dots at equal steps of u bunch up where the curve is slow and spread where it is fast (top); at equal steps of arc length they are evenly spaced (bottom), the constant-speed motion an animator wants along a path.",
        fig,
    )
}

/// A sketched stroke fitted with a G1 Bezier path.
pub(super) fn fit_figure() -> Entry {
    use inbetween::fit::fit_curve;
    // A hand-drawn spiral: samples with a little wobble, as a pen or mouse would give.
    let pts: Vec<DVec2> = (0..=160)
        .map(|i| {
            let a = i as f64 * 0.06;
            DVec2::new(a.cos(), a.sin()) * (1.0 + 0.35 * a)
                + DVec2::new((i as f64 * 1.3).sin(), (i as f64 * 1.9).cos()) * 0.02
        })
        .collect();
    let tol = 0.05;
    let spline = fit_curve(&pts, tol).expect("distinct points");
    let mut fig = Figure::new(W, H);
    dots(&mut fig, &pts, palette::CONTROL, 1.6);
    for seg in spline.segments() {
        crate::figures::add_bezier(&mut fig, &seg.to_bezier(), palette::CURVE, 64);
        for (a, b) in [(seg.p0, seg.p1), (seg.p3, seg.p2)] {
            fig.push(Item::Polyline {
                points: vec![a, b],
                stroke: Stroke::solid(palette::CURVE2.alpha(160), 1.0),
                closed: false,
            });
        }
        fig.push(Item::Dot {
            at: seg.p0,
            radius: 3.5,
            fill: palette::CURVE2,
        });
    }
    Entry::new(
        "fit.svg",
        "Fitting a sketched stroke",
        &format!(
            "{} sampled points (grey) become {} cubic segments, G1 at every joint (orange handles), with every sample within {tol} of the curve (Schneider's algorithm with Newton reparameterisation).",
            pts.len(),
            spline.len()
        ),
        fig,
    )
}

/// A word from a real font through the flattener at two tolerances.
pub(super) fn glyphs_figure() -> Entry {
    use inbetween_io::outline::{DEJAVU_SANS, text_outlines};
    let word = "inbetween";
    let glyphs =
        text_outlines(DEJAVU_SANS, word, 100.0, "DejaVuSans.ttf").expect("the shipped font has these glyphs");
    let mut fig = Figure::new(W, H);
    fig.grid = false;
    let mut captions = Vec::new();
    for (row, tol) in [(0usize, 2.0f64), (1, 0.05)] {
        let offset = DVec2::new(0.0, -130.0 * row as f64);
        let mut segments = 0;
        for contour in glyphs.iter().flatten() {
            // The contour's pieces end to end, as one path.
            let poly = draw::flatten_path(&contour.pieces, tol);
            segments += poly.segments();
            let pts: Vec<DVec2> = poly.points.iter().map(|&p| p + offset).collect();
            fig.push(Item::Polyline {
                points: pts.clone(),
                stroke: Stroke::solid(palette::CURVE, 1.2),
                closed: true,
            });
            if row == 0 {
                dots(&mut fig, &pts, palette::CURVE2, 1.6);
            }
        }
        fig.push(label(
            DVec2::new(0.0, -35.0) + offset,
            &format!("tolerance {tol}: {segments} segments"),
            DVec2::ZERO,
            Anchor::Start,
        ));
        captions.push(format!("{segments} segments at tolerance {tol}"));
    }
    Entry::new(
        "glyphs.svg",
        "Scalable type: glyph outlines through the flattener",
        &format!(
            "The word “{word}” in DejaVu Sans at 100 units per em, its quadratic outlines flattened with a guaranteed tolerance: {} (top, vertices dotted) and {} (bottom). The same outlines serve every size; only the tolerance changes.",
            captions[0], captions[1]
        ),
        fig,
    )
}
