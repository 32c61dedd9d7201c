//! The spline figures of the demo page.

use glam::DVec2;
use inbetween::prelude::*;
use inbetween::spline::{
    BSpline, BezierSpline, CubicEnd, EndCondition, HandleMode, Nurbs, Parameterization, Side, catmull_rom,
    cubic_spline, pchip,
};
use inbetween_io::figure::{Anchor, Figure, Item, Stroke, palette};

use super::{Entry, H, W, dots};
use crate::figures::{add_bezier, add_control_polygon, label};

fn draw_path(fig: &mut Figure, s: &BezierSpline<DVec2>, color: inbetween_io::figure::Color, handles: bool) {
    for seg in s.segments() {
        if handles {
            for (a, b) in [(seg.p0, seg.p1), (seg.p3, seg.p2)] {
                fig.push(Item::Polyline {
                    points: vec![a, b],
                    stroke: Stroke::solid(palette::CONTROL, 1.0),
                    closed: false,
                });
                fig.push(Item::Dot {
                    at: b,
                    radius: 3.0,
                    fill: palette::CONTROL,
                });
            }
        }
        add_bezier(fig, &seg.to_bezier(), color, 64);
    }
    for j in 0..=s.len() {
        fig.push(Item::Dot {
            at: s.joint(j).expect("in range"),
            radius: 4.0,
            fill: color,
        });
    }
}

/// Four joined cubics with a C1, a G1 and a C0 joint, labelled by the continuity report.
pub(super) fn joints_figure() -> Entry {
    let pts = [
        (0.0, 0.0),
        (0.5, 1.5),
        (1.5, 2.0),
        (2.5, 2.0), // joint 1: C1 (equal, collinear handles)
        (3.5, 2.0),
        (4.0, 1.0),
        (4.5, 0.5), // joint 2: G1 (collinear, different lengths)
        (5.5, -0.5),
        (6.5, 0.0),
        (7.0, 1.0), // joint 3: C0 (a corner)
        (7.0, 2.0),
        (8.0, 2.5),
        (9.0, 1.5),
    ];
    let pts: Vec<DVec2> = pts.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let s = BezierSpline::from_points(&pts).expect("13 points");
    let mut fig = Figure::new(W, H);
    draw_path(&mut fig, &s, palette::CURVE, true);
    for c in s.continuity_report(1e-9) {
        let at = s.joint(c.joint).expect("in range");
        let text = match c.ratio {
            Some(k) if c.label() == "G1" => format!("G1 (k = {k:.2})"),
            _ => c.label().to_string(),
        };
        fig.push(label(at, &text, DVec2::new(0.0, 22.0), Anchor::Middle));
    }
    Entry::new(
        "spline-joints.svg",
        "Continuity at the joints",
        "Four cubic segments. Joint 1 has collinear handles of equal length (C1); joint 2 collinear handles of different lengths, S3 − S2 = k (R1 − R0) (G1); joint 3 is a corner (C0). The labels come from the library's continuity report.",
        fig,
    )
}

/// The same drag of one handle under the three editing modes.
pub(super) fn editing_figure() -> Entry {
    let base = BezierSpline::from_points(&[
        DVec2::new(0.0, 0.0),
        DVec2::new(0.3, 1.2),
        DVec2::new(1.2, 1.6),
        DVec2::new(2.0, 1.6),
        DVec2::new(2.8, 1.6),
        DVec2::new(3.4, 1.0),
        DVec2::new(3.6, 0.0),
    ])
    .expect("7 points");
    let mut fig = Figure::new(W, H);
    for (k, (mode, name)) in [
        (HandleMode::Free, "free"),
        (HandleMode::Aligned, "aligned"),
        (HandleMode::Mirrored, "mirrored"),
    ]
    .iter()
    .enumerate()
    {
        let offset = DVec2::new(4.5 * k as f64, 0.0);
        let shift = |s: &BezierSpline<DVec2>| {
            let p: Vec<DVec2> = s.points().iter().map(|&p| p + offset).collect();
            BezierSpline::from_points(&p).expect("same shape")
        };
        let mut after = base.clone();
        after
            .move_handle(1, Side::Out, DVec2::new(3.2, 2.6), *mode)
            .expect("valid edit");
        draw_path(&mut fig, &shift(&base), palette::GRID, false);
        draw_path(&mut fig, &shift(&after), palette::CURVE, true);
        fig.push(Item::Arrow {
            from: DVec2::new(2.8, 1.6) + offset,
            to: DVec2::new(3.2, 2.6) + offset,
            stroke: Stroke::dashed(palette::TANGENT, 1.5, 3.0),
        });
        let c = after.continuity(1, 1e-12).expect("inner joint");
        fig.push(label(
            DVec2::new(1.8, -0.6) + offset,
            &format!("{name}: {}", c.label()),
            DVec2::ZERO,
            Anchor::Middle,
        ));
    }
    Entry::new(
        "spline-editing.svg",
        "Editing a joint: free, aligned, mirrored",
        "The same drag of the outgoing handle (red dashes) in the three modes: free moves it alone (a corner, C0); aligned turns the opposite handle to stay collinear, keeping its length (G1); mirrored mirrors it (C1). Grey is the path before the drag.",
        fig,
    )
}

/// Uniform, centripetal and chordal Catmull-Rom through the same points.
pub(super) fn catmull_rom_figure() -> Entry {
    let pts = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(1.25, 2.05),
        DVec2::new(3.0, 0.0),
        DVec2::new(4.0, 2.0),
    ];
    let mut fig = Figure::new(W, H);
    let curves = [
        (Parameterization::Uniform, palette::CURVE2, "uniform (α = 0)"),
        (
            Parameterization::Centripetal,
            palette::CURVE,
            "centripetal (α = 0.5)",
        ),
        (Parameterization::Chordal, palette::CURVE3, "chordal (α = 1)"),
    ];
    for (i, (param, color, name)) in curves.iter().enumerate() {
        let s = catmull_rom(&pts, *param, EndCondition::Clamped).expect("distinct points");
        for seg in s.segments() {
            add_bezier(&mut fig, &seg.to_bezier(), *color, 64);
        }
        fig.push(Item::Text {
            at: DVec2::new(2.6, 2.6 - 0.3 * i as f64),
            offset: DVec2::ZERO,
            text: name.to_string(),
            size: 12.0,
            color: *color,
            anchor: Anchor::Start,
        });
    }
    dots(&mut fig, &pts, palette::TEXT, 4.0);
    Entry::new(
        "catmull-rom.svg",
        "Catmull-Rom: uniform, centripetal, chordal",
        "The same five points. With uniform knots the curve loops between the two close points (a self-intersection) and overshoots; centripetal knots (α = 0.5) cannot form cusps or self-intersections within a segment; chordal (α = 1) hugs the chords. Each is converted exactly to cubic Beziers.",
        fig,
    )
}

/// Moving one B-spline control point changes only p + 1 spans.
pub(super) fn local_control_figure() -> Entry {
    let ctrl: Vec<DVec2> = [
        (0.0, 0.0),
        (1.0, 1.5),
        (2.0, -0.5),
        (3.0, 1.5),
        (4.0, -0.5),
        (5.0, 1.5),
        (6.0, 0.0),
        (7.0, 1.0),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    let before = BSpline::clamped(3, ctrl.clone()).expect("8 points");
    let mut after = before.clone();
    let j = 4;
    after
        .set_control(j, ctrl[j] + DVec2::new(0.0, 2.0))
        .expect("in range");
    let mut fig = Figure::new(W, H);
    add_control_polygon(&mut fig, after.control(), false);
    let sample = |b: &BSpline<DVec2>, lo: f64, hi: f64| {
        (0..=200)
            .map(|i| b.eval(lo + (hi - lo) * i as f64 / 200.0))
            .collect::<Vec<_>>()
    };
    let (a, e) = before.domain();
    fig.push(Item::Polyline {
        points: sample(&before, a, e),
        stroke: Stroke::solid(palette::CONTROL.alpha(140), 2.5),
        closed: false,
    });
    // The influence of P_j: [t_j, t_{j+p+1}).
    let (lo, hi) = (before.knots()[j].max(a), before.knots()[j + 4].min(e));
    fig.push(Item::Polyline {
        points: sample(&after, a, lo),
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: false,
    });
    fig.push(Item::Polyline {
        points: sample(&after, lo, hi),
        stroke: Stroke::solid(palette::CURVE2, 3.0),
        closed: false,
    });
    fig.push(Item::Polyline {
        points: sample(&after, hi, e),
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: false,
    });
    fig.push(Item::Arrow {
        from: ctrl[j],
        to: ctrl[j] + DVec2::new(0.0, 1.9),
        stroke: Stroke::dashed(palette::TANGENT, 1.5, 3.0),
    });
    fig.push(label(
        ctrl[j] + DVec2::new(0.0, 2.0),
        "P4 moved",
        DVec2::new(8.0, -6.0),
        Anchor::Start,
    ));
    Entry::new(
        "bspline-local.svg",
        "B-spline local control",
        "A clamped cubic B-spline before (grey) and after moving P4 up: only the spans in [t₄, t₈) change (orange); the rest of the curve (blue) is untouched.",
        fig,
    )
}

/// The NURBS circle with its control polygon and weights.
pub(super) fn nurbs_circle_figure() -> Entry {
    let circle = Nurbs::circle(DVec2::ZERO, 2.0).expect("valid");
    let mut fig = Figure::new(W, H);
    let control = circle.control();
    add_control_polygon(&mut fig, &control, false);
    for (p, w) in control.iter().zip(circle.weights()).take(8) {
        let text = if (w - 1.0).abs() < 1e-12 {
            "w = 1".to_string()
        } else {
            "w = √2/2".to_string()
        };
        let out = p.normalize_or_zero() * 14.0;
        fig.push(label(
            *p,
            &text,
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
    fig.push(Item::Polyline {
        points: circle.sample_uniform(400),
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: true,
    });
    let err = (0..=10_000)
        .map(|i| (circle.eval(i as f64 / 10_000.0).length() - 2.0).abs())
        .fold(0.0, f64::max);
    Entry::new(
        "nurbs-circle.svg",
        "NURBS circle",
        &format!(
            "An exact circle: a degree-2 NURBS on 9 control points of a square, corner weights √2/2, knots 0, 0, 0, ¼, ¼, ½, ½, ¾, ¾, 1, 1, 1. Largest radius error over 10,001 samples: {err:.1e}."
        ),
        fig,
    )
}

/// One middle weight, several values: ellipse, parabola, hyperbola.
pub(super) fn weights_figure() -> Entry {
    let (p0, p1, p2) = (DVec2::new(0.0, 0.0), DVec2::new(2.0, 3.0), DVec2::new(4.0, 0.0));
    let mut fig = Figure::new(W, H);
    add_control_polygon(&mut fig, &[p0, p1, p2], true);
    let colors = [
        palette::CURVE4,
        palette::CURVE3,
        palette::CURVE,
        palette::CURVE2,
        palette::TANGENT,
    ];
    for (i, w) in [0.0001, 0.5, 1.0, 2.0, 6.0].iter().enumerate() {
        let mut c = Nurbs::conic(p0, p1, p2, 1.0).expect("valid");
        c.set_weight(1, *w).expect("positive");
        fig.push(Item::Polyline {
            points: c.sample_uniform(200),
            stroke: Stroke::solid(colors[i], 2.2),
            closed: false,
        });
        let name = match i {
            0 => "w → 0: the chord".to_string(),
            2 => "w = 1: parabola".to_string(),
            1 => "w = 0.5: ellipse".to_string(),
            _ => format!("w = {w}: hyperbola"),
        };
        fig.push(Item::Text {
            at: DVec2::new(3.1, 3.0 - 0.28 * i as f64),
            offset: DVec2::ZERO,
            text: name,
            size: 12.0,
            color: colors[i],
            anchor: Anchor::Start,
        });
    }
    Entry::new(
        "nurbs-weights.svg",
        "Editing a NURBS weight",
        "The conic through P0 and P2 with control point P1, as its middle weight grows: below 1 an ellipse, 1 a parabola, above 1 a hyperbola pulled towards P1.",
        fig,
    )
}

/// Natural spline against PCHIP through data with a flat run.
pub(super) fn overshoot_figure() -> Entry {
    let t = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    let y = [0.0, 0.2, 0.2, 0.2, 1.0, 1.0, 1.3];
    let natural = cubic_spline(&t, &y, CubicEnd::Natural).expect("sorted keys");
    let mono = pchip(&t, &y).expect("sorted keys");
    let mut fig = Figure::new(W, H);
    fig.equal_axes = false;
    let graph = |f: &dyn Fn(f64) -> f64| {
        (0..=300)
            .map(|i| i as f64 * 0.02)
            .map(|u| DVec2::new(u, f(u)))
            .collect::<Vec<_>>()
    };
    fig.push(Item::Polyline {
        points: graph(&|u| natural.eval(u)),
        stroke: Stroke::solid(palette::CURVE2, 2.2),
        closed: false,
    });
    fig.push(Item::Polyline {
        points: graph(&|u| mono.eval(u)),
        stroke: Stroke::solid(palette::CURVE, 2.5),
        closed: false,
    });
    let keys: Vec<DVec2> = t.iter().zip(&y).map(|(&a, &b)| DVec2::new(a, b)).collect();
    dots(&mut fig, &keys, palette::TEXT, 4.0);
    fig.push(Item::Text {
        at: DVec2::new(0.1, 1.25),
        offset: DVec2::ZERO,
        text: "natural cubic spline".into(),
        size: 12.0,
        color: palette::CURVE2,
        anchor: Anchor::Start,
    });
    fig.push(Item::Text {
        at: DVec2::new(0.1, 1.12),
        offset: DVec2::ZERO,
        text: "PCHIP (monotone)".into(),
        size: 12.0,
        color: palette::CURVE,
        anchor: Anchor::Start,
    });
    Entry::new(
        "interpolation-overshoot.svg",
        "Natural spline against PCHIP",
        "Keyframes with a flat run: the C2 natural spline (orange) dips below and rises above the flat keys, which on an animation channel is a visible wobble; PCHIP (blue) stays flat and never overshoots monotone data.",
        fig,
    )
}
