//! NURBS whose weights lie far apart (up to 24 decades in one curve, as an editor's
//! slider or a file may give them): the flattener keeps its tolerance and a sane number
//! of segments, and arc length agrees with the proven polylines.

mod common;

use glam::DVec2;
use inbetween::draw;
use inbetween::measure::ArcLength;
use inbetween::spline::Nurbs;

/// Random NURBS of degree 2 to 5 with 3 to 11 control points in a box `1000·scale`
/// across (`scale` from 10⁻⁴ to 10⁴), weights `10^x` with `x` spread over up to 24
/// decades, and knots on eighths (some repeated). Found by such curves, before the fixes
/// they test: pieces emitted unproven after 24 cuts, 1,000 tolerances off; 10 million
/// segments (1.8 s) from a density spike at an end; 75 million at a parameter near 1;
/// lengths short of a proven polyline by 7·10⁻⁵.
#[test]
fn random_nurbs_with_weights_far_apart() {
    let mut next = common::uniform(0x0DDB_A11C_0FFE_E123);
    let mut checked = 0;
    for case in 0..400 {
        let degree = 2 + (next() * 4.0) as usize;
        let n = degree + 1 + (next() * 5.0) as usize;
        let scale = 10f64.powf(next() * 8.0 - 4.0);
        let points: Vec<DVec2> = (0..n)
            .map(|_| DVec2::new(next() - 0.5, next() - 0.5) * (1000.0 * scale))
            .collect();
        let spread = next() * 24.0;
        let weights: Vec<f64> = (0..n).map(|_| 10f64.powf((next() - 0.5) * spread)).collect();
        let mut knots = vec![0.0; degree + 1];
        let mut inner: Vec<f64> = (0..n - degree - 1)
            .map(|_| (next() * 8.0).floor() / 8.0 + 0.01)
            .collect();
        inner.sort_by(f64::total_cmp);
        for k in inner {
            let repeated = knots.iter().filter(|&&x| x == k).count();
            knots.push(if repeated < degree { k } else { k + 0.003 });
        }
        knots.sort_by(f64::total_cmp);
        knots.extend(vec![1.0; degree + 1]);
        let curve = Nurbs::new(degree, points, weights.clone(), knots).unwrap();
        let tol = 0.1 * scale;
        let out = draw::flatten(&curve, tol);
        let d = draw::deviation(&curve, &out).distance;
        assert!(
            d <= tol,
            "case {case}: deviation {} tolerances, weights {weights:?}",
            d / tol
        );
        assert!(
            out.points.len() < 20_000,
            "case {case}: {} segments",
            out.points.len() - 1
        );
        if case % 4 == 0 {
            // A proven polyline's vertices lie on the curve, in order: its length is at
            // most the curve's, and within a few tolerances of it at a fine one.
            let fine = draw::flatten(&curve, 1e-7 * scale);
            let below: f64 = fine.points.windows(2).map(|p| p[0].distance(p[1])).sum();
            let accuracy = 1e-6 * scale;
            let length = curve.arclen(accuracy);
            assert!(
                length >= below - accuracy - 1e-12 * below && length <= below * (1.0 + 1e-6) + accuracy,
                "case {case}: length {length} against the polyline's {below}, weights {weights:?}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 100);
}
