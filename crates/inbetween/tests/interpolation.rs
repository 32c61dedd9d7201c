//! Keyframe interpolation against SciPy (reference values in tests/data, made by
//! tests/data/make_interpolation.py): values and two derivatives to 1e-10, inside and
//! outside the key range.

use glam::DVec2;
use inbetween::prelude::*;
use inbetween::spline::{CubicEnd, Interpolant, akima, cubic_spline, pchip};
use serde_json::Value;

fn cases() -> Vec<Value> {
    let text = include_str!("data/interpolation.json");
    let doc: Value = serde_json::from_str(text).unwrap();
    doc["cases"].as_array().unwrap().clone()
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn build<P: Vector<Scalar = f64>>(
    case: &Value,
    x: &[f64],
    y: &[P],
    slope: impl Fn(&Value) -> P,
) -> Interpolant<P> {
    let method = case["method"].as_str().unwrap();
    let params = case["params"].as_str().unwrap();
    match (method, params) {
        ("cubic", "natural") => cubic_spline(x, y, CubicEnd::Natural),
        ("cubic", "not-a-knot") => cubic_spline(x, y, CubicEnd::NotAKnot),
        ("cubic", "periodic") => cubic_spline(x, y, CubicEnd::Periodic),
        ("cubic", "clamped") => cubic_spline(
            x,
            y,
            CubicEnd::Clamped(slope(&case["start_slope"]), slope(&case["end_slope"])),
        ),
        ("pchip", _) => pchip(x, y),
        ("akima", "akima") => akima(x, y, false),
        ("akima", "makima") => akima(x, y, true),
        other => panic!("unknown case {other:?}"),
    }
    .unwrap_or_else(|e| panic!("{method} {params}: {e}"))
}

fn check<P: Vector<Scalar = f64>>(
    case: &Value,
    interp: &Interpolant<P>,
    reference: impl Fn(&Value) -> P,
) -> f64 {
    let mut worst: f64 = 0.0;
    for (t, row) in nums(&case["t"]).iter().zip(case["values"].as_array().unwrap()) {
        for order in 0..3 {
            let want = reference(&row[order]);
            let got = interp.derivative(*t, order);
            let err = (got - want).max_abs_component() / want.max_abs_component().max(1.0);
            assert!(
                err <= 1e-10,
                "{} {} n={} t={t} order {order}: {got:?} vs SciPy {want:?}",
                case["method"],
                case["params"],
                nums(&case["x"]).len()
            );
            worst = worst.max(err);
        }
    }
    worst
}

#[test]
fn matches_scipy_in_1d_and_2d_including_extrapolation() {
    let mut count = 0;
    let mut worst: f64 = 0.0;
    for case in cases() {
        let x = nums(&case["x"]);
        let y = case["y"].as_array().unwrap();
        if y[0].is_number() {
            let y: Vec<f64> = y.iter().map(|v| v.as_f64().unwrap()).collect();
            let it = build(&case, &x, &y, |v| nums(v)[0]);
            worst = worst.max(check(&case, &it, |v| v.as_f64().unwrap()));
        } else {
            let y: Vec<DVec2> = y.iter().map(|v| DVec2::from_slice(&nums(v))).collect();
            let it = build(&case, &x, &y, |v| DVec2::from_slice(&nums(v)));
            worst = worst.max(check(&case, &it, |v| DVec2::from_slice(&nums(v))));
        }
        count += 1;
    }
    assert!(count >= 150, "{count} cases");
    eprintln!("{count} SciPy cases, worst relative error {worst:e}");
}

#[test]
fn pchip_does_not_overshoot_monotone_data_but_splines_do() {
    let t = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
    let y = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    let p = pchip(&t, &y).unwrap();
    let s = cubic_spline(&t, &y, CubicEnd::Natural).unwrap();
    let mut spline_overshoots = false;
    for i in 0..=500 {
        let u = i as f64 / 100.0;
        let v = p.eval(u);
        assert!(
            (-1e-15..=1.0 + 1e-15).contains(&v),
            "PCHIP left [0, 1] at {u}: {v}"
        );
        if i > 0 {
            assert!(v >= p.eval(u - 0.01) - 1e-15, "PCHIP not monotone at {u}");
        }
        let w = s.eval(u);
        spline_overshoots |= !(-1e-9..=1.0 + 1e-9).contains(&w);
    }
    assert!(
        spline_overshoots,
        "the natural spline should overshoot the flat run"
    );
}

#[test]
fn bad_keys_are_typed_errors() {
    use inbetween::Error;
    assert!(matches!(
        cubic_spline(&[0.0, 1.0, 1.0], &[0.0, 1.0, 2.0], CubicEnd::Natural),
        Err(Error::UnsortedKnots { index: 2, .. })
    ));
    assert!(matches!(
        cubic_spline(&[0.0, 2.0, 1.0], &[0.0, 1.0, 2.0], CubicEnd::Natural),
        Err(Error::UnsortedKnots { index: 2, .. })
    ));
    assert!(matches!(
        pchip(&[0.0], &[1.0]),
        Err(Error::TooFewPoints { needed: 2, got: 1 })
    ));
    assert!(matches!(
        pchip(&[0.0, 1.0], &[1.0]),
        Err(Error::WrongCount { .. })
    ));
    assert!(matches!(
        akima(&[0.0, f64::NAN], &[1.0, 2.0], false),
        Err(Error::NonFiniteAt {
            name: "time",
            index: 1
        })
    ));
    assert!(matches!(
        akima(&[0.0, 1.0], &[1.0, f64::INFINITY], false),
        Err(Error::NonFinitePoint { index: 1 })
    ));
    assert!(matches!(
        cubic_spline(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.5], CubicEnd::Periodic),
        Err(Error::PeriodicMismatch)
    ));
    assert_eq!(
        Error::TooFewPoints { needed: 2, got: 1 }.to_string(),
        "needs at least 2 control points or coefficients, got 1"
    );
}

#[test]
fn building_from_many_keys_is_linear() {
    // 100,000 keys: a dense O(n²) or O(n³) solve would not finish in a test.
    let n = 100_000;
    let t: Vec<f64> = (0..n)
        .map(|i| i as f64 * 0.01 + (i as f64 * 0.37).sin() * 0.001)
        .collect();
    let y: Vec<f64> = t.iter().map(|x| x.sin()).collect();
    let s = cubic_spline(&t, &y, CubicEnd::NotAKnot).unwrap();
    assert!((s.eval(500.005) - 500.005f64.sin()).abs() < 1e-8);
    let p = cubic_spline(
        &t,
        &y.iter().map(|v| v * 0.0 + 1.0).collect::<Vec<_>>(),
        CubicEnd::Periodic,
    )
    .unwrap();
    assert!((p.eval(123.4) - 1.0).abs() < 1e-12);
}
