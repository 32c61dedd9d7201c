//! Flattening quality, side by side: segments, ratio to the asymptotic optimum, worst
//! deviation / tolerance and the share of curves over tolerance, for inbetween, kurbo
//! and lyon_geom on 10,000 seeded random cubics in a 1000-unit box.
//!
//! `cargo run --release -p inbetween-bench --example flatten_report [glyphs]`

use glam::DVec2;
use inbetween::draw::{self, Polyline};
use inbetween::{CubicBez, Curve, Differentiable};
use inbetween_bench::{box_cubics, glyph_cubics};

fn kurbo_flatten(c: &[DVec2; 4], tol: f64) -> Vec<DVec2> {
    let mut path = kurbo::BezPath::new();
    path.move_to((c[0].x, c[0].y));
    path.curve_to((c[1].x, c[1].y), (c[2].x, c[2].y), (c[3].x, c[3].y));
    let mut out = Vec::new();
    kurbo::flatten(path.iter(), tol, |el| match el {
        kurbo::PathEl::MoveTo(p) | kurbo::PathEl::LineTo(p) => out.push(DVec2::new(p.x, p.y)),
        _ => {}
    });
    out
}

fn lyon_flatten(c: &[DVec2; 4], tol: f64) -> Vec<DVec2> {
    let p = |v: DVec2| lyon_geom::point(v.x, v.y);
    let seg = lyon_geom::CubicBezierSegment {
        from: p(c[0]),
        ctrl1: p(c[1]),
        ctrl2: p(c[2]),
        to: p(c[3]),
    };
    let mut out = vec![c[0]];
    seg.for_each_flattened(tol, &mut |l: &lyon_geom::LineSegment<f64>| {
        out.push(DVec2::new(l.to.x, l.to.y))
    });
    out
}

/// Polyline for a peer's output. Its vertices lie on (lyon) or within the tolerance of
/// (kurbo) the curve, in order; each one's
/// parameter is recovered by scanning forward from the previous vertex's parameter on a
/// fine grid to the first sample near it (so a self-intersection cannot send it to the
/// other pass), then golden-section refinement.
fn with_params(curve: &CubicBez<DVec2>, points: Vec<DVec2>, slack: f64) -> Polyline<DVec2> {
    let n = 1 << 15;
    let h = 1.0 / n as f64;
    let mut params = Vec::with_capacity(points.len());
    let mut k = 0usize;
    for (idx, p) in points.iter().enumerate() {
        if idx == 0 {
            params.push(0.0);
            continue;
        }
        if idx == points.len() - 1 {
            params.push(1.0);
            break;
        }
        let mut j = k;
        loop {
            let t = j as f64 * h;
            // kurbo's vertices lie on approximating parabolas, within the tolerance of the curve.
            let reach = curve.derivative(t, 1).length() * h * 2.0 + slack;
            if curve.eval(t).distance(*p) <= reach || j >= n {
                break;
            }
            j += 1;
        }
        let (mut a, mut b) = (((j as f64) - 2.0).max(0.0) * h, ((j + 64) as f64 * h).min(1.0));
        for _ in 0..60 {
            let (c, d) = (b - (b - a) * 0.618_033_988_75, a + (b - a) * 0.618_033_988_75);
            if curve.eval(c).distance(*p) < curve.eval(d).distance(*p) {
                b = d;
            } else {
                a = c;
            }
        }
        let t = (0.5 * (a + b)).max(params[params.len() - 1]);
        params.push(t);
        k = j;
    }
    for i in 1..params.len() {
        if params[i] <= params[i - 1] {
            params[i] = (params[i - 1] + 1e-15).min(1.0);
        }
    }
    Polyline { points, params }
}

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let curves = if which == "glyphs" {
        glyph_cubics()
    } else {
        box_cubics(10_000, 42)
    };
    println!(
        "{} curves ({})",
        curves.len(),
        if which == "glyphs" {
            "glyph outlines"
        } else {
            "random cubics in a 1000-unit box"
        }
    );
    println!("| tolerance | method | segments | vs optimum | worst deviation / tol | curves over tol |");
    println!("|---|---|---:|---:|---:|---:|");
    for tol in [0.1, 0.01, 0.001] {
        let beziers: Vec<CubicBez<DVec2>> = curves
            .iter()
            .map(|c| CubicBez::new(c[0], c[1], c[2], c[3]))
            .collect();
        let optimum: f64 = beziers.iter().map(|b| draw::optimal_segments(b, tol)).sum();
        // No polyline can do better than a whole number of segments per curve, at least
        // one: the optimum rounded up curve by curve.
        let rounded: f64 = beziers
            .iter()
            .map(|b| draw::optimal_segments(b, tol).ceil().max(1.0))
            .sum();
        println!(
            "| {tol} | (optimum rounded up per curve) | {rounded} | {:.3}× | | |",
            rounded / optimum
        );
        for method in ["inbetween", "kurbo", "lyon_geom"] {
            let (mut segs, mut worst, mut over) = (0usize, 0.0f64, 0usize);
            for (c, b) in curves.iter().zip(&beziers) {
                let poly = match method {
                    "inbetween" => draw::flatten(b, tol),
                    "kurbo" => with_params(b, kurbo_flatten(c, tol), 2.0 * tol),
                    _ => with_params(b, lyon_flatten(c, tol), 1e-9),
                };
                segs += poly.segments();
                // The deviation is measured against neighbouring segments too, so an
                // imperfect parameter recovery for the peers cannot inflate it.
                let d = draw::deviation(b, &poly).distance / tol;
                worst = worst.max(d);
                if d > 1.0 + 1e-9 {
                    over += 1;
                }
            }
            println!(
                "| {tol} | {method} | {segs} | {:.3}× | {worst:.3} | {:.1} % |",
                segs as f64 / optimum,
                over as f64 * 100.0 / curves.len() as f64
            );
        }
    }
}
