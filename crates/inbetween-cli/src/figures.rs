//! Building figures of curves: the curve, its control polygon, convex hull and end
//! tangents, for `plot` and the demo page.

use std::path::Path;

use glam::{DVec2, DVec3};
use inbetween::{Bezier, ConvexHull2, Curve};
use inbetween_io::figure::{Anchor, Figure, Item, Stroke, palette};
use inbetween_io::projection::Camera;
use inbetween_io::spec::{Coords, CurveKind, Loaded, LoadedCurve};

/// How `plot` draws.
#[derive(Clone, Copy, Debug)]
pub struct PlotOptions {
    /// Canvas width, pixels.
    pub width: f64,
    /// Canvas height, pixels.
    pub height: f64,
    /// Camera for 3-D curves.
    pub camera: Camera,
    /// Sample count for curves without an exact cubic path.
    pub samples: usize,
}

/// Writes a figure as SVG and/or PNG, each atomically.
pub fn write_figure(fig: &Figure, svg: Option<&Path>, png: Option<&Path>) -> Result<(), String> {
    if let Some(p) = svg {
        inbetween_io::atomic::write_atomic(p, inbetween_io::svg::to_svg(fig).as_bytes())
            .map_err(|e| e.to_string())?;
    }
    if let Some(p) = png {
        let bytes = inbetween_io::png::to_png(fig).map_err(|e| format!("{}: {e}", p.display()))?;
        inbetween_io::atomic::write_atomic(p, &bytes).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The figure `plot` draws for any loaded curve.
pub fn curve_figure(curve: &LoadedCurve, opts: &PlotOptions) -> Result<Figure, String> {
    let mut fig = Figure::new(opts.width, opts.height);
    match curve {
        LoadedCurve::D1(c) => graph_1d(&mut fig, c, opts.samples),
        LoadedCurve::D2(c) => plane(&mut fig, c, |p| p, opts.samples),
        LoadedCurve::D3(c) => {
            // A grid in screen space would read as world coordinates; leave it out.
            fig.grid = false;
            let cam = opts.camera;
            if let Some(box3) = c
                .control_polygon
                .as_deref()
                .and_then(inbetween::Aabb::from_points)
            {
                add_box(&mut fig, &box3.min, &box3.max, &cam);
            }
            plane(&mut fig, c, |p| cam.project(p), opts.samples);
        }
        LoadedCurve::D4(_) => {
            return Err(
                "plot: 4-D curves cannot be drawn; plot one to three of their coordinates instead".into(),
            );
        }
    }
    Ok(fig)
}

/// A 1-D curve as the graph `(t, x(t))`. A 1-D Bezier piece over `[t0, t1]` has as
/// graph the 2-D Bezier with control points `(t0 + (t1 - t0) i/n, Pᵢ)`, drawn exactly;
/// a single piece also gets its (lifted) control polygon and hull.
fn graph_1d(fig: &mut Figure, c: &Loaded<f64>, samples: usize) {
    fig.equal_axes = false;
    let lifted: Vec<Bezier<DVec2>> = c
        .beziers
        .iter()
        .map(|(a, b, bez)| {
            let n = bez.degree().max(1) as f64;
            let pts = bez
                .points()
                .iter()
                .enumerate()
                .map(|(i, &p)| DVec2::new(a + (b - a) * i as f64 / n, p))
                .collect();
            Bezier::new(pts).expect("finite")
        })
        .collect();
    if lifted.len() == 1 && c.control_polygon.is_some() {
        add_hull(fig, lifted[0].points());
        add_control_polygon(fig, lifted[0].points(), true);
    }
    if !lifted.is_empty() && lifted.iter().all(|b| b.degree() <= 3) {
        for b in &lifted {
            add_bezier(fig, b, palette::CURVE, samples);
        }
    } else {
        add_sampled(fig, c, DVec2::new, samples);
    }
    add_keys(fig, c, DVec2::new);
}

/// The curve drawn as a polyline of `samples` points mapped to the figure by `to_2d`.
fn add_sampled<P: Coords>(fig: &mut Figure, c: &Loaded<P>, to_2d: impl Fn(f64, P) -> DVec2, samples: usize) {
    // Flattened to a thousandth of the curve's extent (at most `samples` segments' worth
    // of detail is ever needed on screen), so the drawing is within a fraction of a
    // pixel of the curve.
    let (t0, t1) = c.curve.domain();
    let probe: Vec<P> = (0..=32)
        .map(|i| c.curve.eval(t0 + (t1 - t0) * i as f64 / 32.0))
        .collect();
    let extent = inbetween::Aabb::from_points(&probe)
        .map_or(1.0, |b| b.size().max_abs_component())
        .max(1e-12);
    let curve = &*c.curve;
    let tol = extent / (samples as f64).max(1000.0);
    // (A 1-D curve is drawn as its graph, which its own flattening does not follow.)
    let poly = match &c.flatten {
        Some(flatten) if P::DIM >= 2 => flatten(tol),
        _ => inbetween::draw::flatten_sampled(&curve, tol),
    };
    let points = poly
        .points
        .iter()
        .zip(&poly.params)
        .map(|(&p, &t)| to_2d(t, p))
        .collect();
    fig.push(Item::Polyline {
        points,
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: false,
    });
}

/// Dots at the curve's keys or joints.
fn add_keys<P: Coords>(fig: &mut Figure, c: &Loaded<P>, to_2d: impl Fn(f64, P) -> DVec2) {
    for &t in &c.keys {
        fig.push(Item::Dot {
            at: to_2d(t, c.curve.eval(t)),
            radius: 3.5,
            fill: palette::CURVE2,
        });
    }
}

/// A 2-D (or projected 3-D) curve with control polygon, hull, keys and end tangents.
fn plane<P: Coords>(fig: &mut Figure, c: &Loaded<P>, to_2d: impl Fn(P) -> DVec2, samples: usize) {
    let (t0, t1) = c.curve.domain();
    if let Some(poly) = &c.control_polygon {
        let control: Vec<DVec2> = poly.iter().map(|&p| to_2d(p)).collect();
        add_hull(fig, &control);
        add_control_polygon(fig, &control, control.len() <= 12);
    }
    let exact = P::DIM == 2 && !c.beziers.is_empty() && c.beziers.iter().all(|(_, _, b)| b.degree() <= 3);
    if exact {
        for (_, _, b) in &c.beziers {
            let flat = Bezier::new(b.points().iter().map(|&p| to_2d(p)).collect()).expect("finite");
            add_bezier(fig, &flat, palette::CURVE, samples);
        }
    } else {
        add_sampled(fig, c, |_, p| to_2d(p), samples);
    }
    add_keys(fig, c, |_, p| to_2d(p));
    // End tangents as arrows of a fixed share of the figure's size.
    let (lo, hi) = fig.world_bounds();
    let len = (hi - lo).max_element() * 0.18;
    for (t, label) in [(t0, "Q′(start)"), (t1, "Q′(end)")] {
        if let Some(dir) = c.curve.unit_tangent(t) {
            let at = to_2d(c.curve.eval(t));
            let tip = to_2d(c.curve.eval(t) + dir * 1.0);
            if let Some(d2) = (tip - at).try_normalize() {
                add_arrow(fig, at, at + d2 * len, label);
            }
        }
    }
    if c.kind == CurveKind::Circle {
        let centre = to_2d(c.curve.eval(t0) * 0.5 + c.curve.eval((t0 + t1) * 0.5) * 0.5);
        fig.push(Item::Dot {
            at: centre,
            radius: 3.0,
            fill: palette::CONTROL,
        });
    }
}

/// Draws a Bezier: exact cubic path up to degree 3 (lower degrees elevated), sampled
/// polyline above.
pub fn add_bezier(fig: &mut Figure, b: &Bezier<DVec2>, color: inbetween_io::figure::Color, samples: usize) {
    let stroke = Stroke::solid(color, 2.5);
    let mut b = b.clone();
    while b.degree() < 3 {
        b = b.elevate();
    }
    if b.degree() == 3 {
        let p = b.points();
        fig.push(Item::Cubic {
            points: [p[0], p[1], p[2], p[3]],
            stroke,
        });
    } else {
        fig.push(Item::Polyline {
            points: b.sample_uniform(samples),
            stroke,
            closed: false,
        });
    }
}

/// The control polygon: dashed grey lines, dots and `P0 … Pn` labels.
pub fn add_control_polygon(fig: &mut Figure, points: &[DVec2], labels: bool) {
    fig.push(Item::Polyline {
        points: points.to_vec(),
        stroke: Stroke::dashed(palette::CONTROL, 1.2, 5.0),
        closed: false,
    });
    for (i, &p) in points.iter().enumerate() {
        fig.push(Item::Dot {
            at: p,
            radius: 4.0,
            fill: palette::CONTROL,
        });
        if labels {
            fig.push(label(p, &format!("P{i}"), DVec2::new(7.0, -7.0), Anchor::Start));
        }
    }
}

/// The convex hull of the control points, filled translucent.
pub fn add_hull(fig: &mut Figure, points: &[DVec2]) {
    let hull = ConvexHull2::new(points);
    if hull.vertices().len() >= 3 {
        fig.push(Item::Polygon {
            points: hull.vertices().to_vec(),
            fill: palette::HULL.alpha(60),
            stroke: Some(Stroke::solid(palette::HULL.alpha(160), 1.0)),
        });
    }
}

/// A red tangent arrow with a label at its tip.
pub fn add_arrow(fig: &mut Figure, from: DVec2, to: DVec2, text: &str) {
    fig.push(Item::Arrow {
        from,
        to,
        stroke: Stroke::solid(palette::TANGENT, 2.0),
    });
    fig.push(Item::Text {
        at: to,
        offset: DVec2::new(6.0, 4.0),
        text: text.into(),
        size: 12.0,
        color: palette::TANGENT,
        anchor: Anchor::Start,
    });
}

/// A text label.
pub fn label(at: DVec2, text: &str, offset: DVec2, anchor: Anchor) -> Item {
    Item::Text {
        at,
        offset,
        text: text.into(),
        size: 13.0,
        color: palette::TEXT,
        anchor,
    }
}

/// The 12 edges of an axis-aligned box in 3-D, projected.
pub fn add_box(fig: &mut Figure, lo: &DVec3, hi: &DVec3, cam: &Camera) {
    let corner = |i: usize| {
        DVec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    };
    for i in 0..8 {
        for bit in [1, 2, 4] {
            if i & bit == 0 {
                let (a, b) = (cam.project(corner(i)), cam.project(corner(i | bit)));
                fig.push(Item::Polyline {
                    points: vec![a, b],
                    stroke: Stroke::solid(palette::CURVE4.alpha(140), 1.0),
                    closed: false,
                });
            }
        }
    }
}
