//! The spline entries of the curve format: Bezier paths, Catmull-Rom and its relatives,
//! B-splines, NURBS (with arcs and conics), and interpolation through keyframes.

use glam::DVec2;
use inbetween::spline::{
    BSpline, BezierSpline, CubicEnd, EndCondition, Nurbs, Parameterization, Spline, Tcb, akima, cardinal,
    catmull_rom, catmull_rom_keys, cubic_spline, kochanek_bartels, parameterize, pchip,
};
use inbetween::{Bezier, Curve, Error as CurveError};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{Coords, CurveKind, Loaded, Point};
use crate::{Error, Result};

/// Fields of a piecewise cubic Bezier path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BezierPathSpec {
    /// `3n + 1` points: a joint, two handles, a joint, … (`P0 H H P1 H H P2 …`).
    pub points: Vec<Point>,
    /// Optional knots, one per joint, strictly increasing (default `0, 1, …, n`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knots: Option<Vec<f64>>,
}

/// Knot spacing of a Catmull-Rom spline.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum ParamName {
    /// `α = 0`.
    Uniform,
    /// `α = 0.5` (the default: no cusps or self-intersections).
    #[default]
    Centripetal,
    /// `α = 1`.
    Chordal,
}

impl ParamName {
    fn get(self) -> Parameterization<f64> {
        match self {
            ParamName::Uniform => Parameterization::Uniform,
            ParamName::Centripetal => Parameterization::Centripetal,
            ParamName::Chordal => Parameterization::Chordal,
        }
    }
}

/// Fields of a Catmull-Rom spline through points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CatmullRomSpec {
    /// The points the curve passes through.
    pub points: Vec<Point>,
    /// Knot spacing (default centripetal).
    #[serde(default)]
    pub parameterization: ParamName,
    /// Any exponent `α ≥ 0` instead of a named spacing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
    /// Close the loop (default false: clamped ends with reflected phantom points).
    #[serde(default)]
    pub closed: bool,
}

/// Fields of a cardinal spline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CardinalSpec {
    /// The points the curve passes through.
    pub points: Vec<Point>,
    /// Tension `s`: tangents `(1 - s)(Pᵢ₊₁ - Pᵢ₋₁)/2` (default 0, Catmull-Rom).
    #[serde(default)]
    pub tension: f64,
    /// Close the loop.
    #[serde(default)]
    pub closed: bool,
}

/// Fields of a Kochanek-Bartels spline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct KochanekBartelsSpec {
    /// The points the curve passes through.
    pub points: Vec<Point>,
    /// Tension for every key (default 0).
    #[serde(default)]
    pub tension: f64,
    /// Continuity for every key (default 0).
    #[serde(default)]
    pub continuity: f64,
    /// Bias for every key (default 0).
    #[serde(default)]
    pub bias: f64,
    /// Per-key `[tension, continuity, bias]`, one per point (overrides the three above).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tcb: Option<Vec<[f64; 3]>>,
    /// Close the loop.
    #[serde(default)]
    pub closed: bool,
}

/// Named knot vectors of a B-spline.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum KnotKind {
    /// End knots repeated `degree + 1` times: the curve starts and ends at the end points.
    #[default]
    Clamped,
    /// `0, 1, 2, …`: the curve does not reach the end points.
    Uniform,
    /// A closed loop through the control points' cycle.
    Periodic,
}

/// Fields of a B-spline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BSplineSpec {
    /// The degree `p` (3 for cubic).
    pub degree: usize,
    /// Control points (at least `degree + 1`).
    pub points: Vec<Point>,
    /// Explicit knots (`points + degree + 1`, non-decreasing); overrides `knots_kind`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knots: Option<Vec<f64>>,
    /// Named knot vector when `knots` is absent (default clamped).
    #[serde(default)]
    pub knots_kind: KnotKind,
}

/// Fields of a NURBS curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct NurbsSpec {
    /// The degree.
    pub degree: usize,
    /// Control points.
    pub points: Vec<Point>,
    /// One positive weight per control point.
    pub weights: Vec<f64>,
    /// Knots (`points + degree + 1`); default clamped uniform.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knots: Option<Vec<f64>>,
}

/// Fields of an exact circular arc (a NURBS).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ArcSpec {
    /// The centre (2-D).
    pub center: Point,
    /// The radius.
    pub radius: f64,
    /// Start angle in radians from the +x axis (default 0).
    #[serde(default)]
    pub start: f64,
    /// Swept angle in radians, negative for clockwise (default 2π: the full circle).
    #[serde(default = "full_turn")]
    pub sweep: f64,
}

fn full_turn() -> f64 {
    std::f64::consts::TAU
}

/// Fields of a conic arc (a rational quadratic Bezier).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConicSpec {
    /// Start point.
    pub p0: Point,
    /// Middle control point.
    pub p1: Point,
    /// End point.
    pub p2: Point,
    /// Middle weight: < 1 ellipse, 1 parabola, > 1 hyperbola.
    pub weight: f64,
}

/// Interpolation methods for keyframes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Cubic spline, zero second derivative at the ends.
    Natural,
    /// Cubic spline with `start_slope` and `end_slope`.
    Clamped,
    /// Cubic spline, not-a-knot ends (SciPy's default).
    NotAKnot,
    /// Periodic cubic spline (first and last values equal).
    Periodic,
    /// Monotone piecewise cubic (no overshoot).
    Pchip,
    /// Akima.
    Akima,
    /// Modified Akima.
    Makima,
    /// Catmull-Rom through the timed keys.
    CatmullRom,
}

/// Fields of an interpolation through keyframes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InterpolateSpec {
    /// The method.
    pub method: Method,
    /// Key times, strictly increasing; when absent they come from `parameterization`
    /// of the values (points without times).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub times: Option<Vec<f64>>,
    /// Key values.
    pub values: Vec<Point>,
    /// Parameterisation for values without times (default centripetal).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parameterization: Option<ParamName>,
    /// First derivative at the first key (method `clamped`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_slope: Option<Point>,
    /// First derivative at the last key (method `clamped`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end_slope: Option<Point>,
}

/// Where in the description a kernel error points.
fn path_of(e: &CurveError, list: &str, knots: &str) -> String {
    match *e {
        CurveError::NonFinitePoint { index } | CurveError::CoincidentPoints { index, .. } => {
            format!("{list}[{index}]")
        }
        CurveError::TooFewPoints { .. } => list.to_string(),
        CurveError::UnsortedKnots { index, .. }
        | CurveError::DecreasingKnots { index, .. }
        | CurveError::KnotMultiplicity { index, .. } => format!("{knots}[{index}]"),
        CurveError::NonFiniteAt {
            name: "weight",
            index,
        }
        | CurveError::NonPositiveWeight { index, .. }
        | CurveError::WeightRatio { index, .. } => {
            format!("weights[{index}]")
        }
        CurveError::NonFiniteAt {
            name: "weighted control point",
            index,
        } => format!("{list}[{index}]"),
        CurveError::NonFiniteAt { index, .. } => format!("{knots}[{index}]"),
        CurveError::WrongCount { name, .. } => name
            .split_whitespace()
            .next()
            .map(|w| if w == "values" { list } else { w })
            .unwrap_or(".")
            .to_string(),
        CurveError::PeriodicMismatch => list.to_string(),
        CurveError::InvalidRange { .. } => knots.to_string(),
        _ => ".".to_string(),
    }
}

fn fail(file: &str, list: &str, knots: &str) -> impl Fn(CurveError) -> Error {
    let (file, list, knots) = (file.to_string(), list.to_string(), knots.to_string());
    move |source| Error::Curve {
        file: file.clone(),
        path: path_of(&source, &list, &knots),
        source,
    }
}

fn distinct(knots: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let mut k: Vec<f64> = knots.iter().copied().filter(|&t| t >= lo && t <= hi).collect();
    k.dedup();
    k
}

fn pieces<P: Coords>(s: &Spline<Bezier<P>>) -> Vec<(f64, f64, Bezier<P>)> {
    s.segments()
        .iter()
        .enumerate()
        .map(|(i, b)| (s.knots()[i], s.knots()[i + 1], b.clone()))
        .collect()
}

fn cubic_pieces<P: Coords>(s: &BezierSpline<P>) -> Vec<(f64, f64, Bezier<P>)> {
    s.segments()
        .iter()
        .enumerate()
        .map(|(i, c)| (s.knots()[i], s.knots()[i + 1], c.to_bezier()))
        .collect()
}

fn from_path<P: Coords>(kind: CurveKind, s: BezierSpline<P>, control: Option<Vec<P>>) -> Loaded<P> {
    Loaded {
        kind,
        beziers: cubic_pieces(&s),
        keys: s.knots().to_vec(),
        control_polygon: control,
        polynomial: None,
        curve: Box::new(s),
        flatten: None,
    }
}

/// A Bezier path.
pub(super) fn bezier_path<P: Coords>(spec: &BezierPathSpec, file: &str) -> Result<Loaded<P>> {
    let pts: Vec<P> = spec.points.iter().map(|p| P::from_coords(&p.0)).collect();
    let mut s = BezierSpline::from_points(&pts).map_err(fail(file, "points", "knots"))?;
    if let Some(k) = &spec.knots {
        s = Spline::with_knots(s.segments().to_vec(), k.clone()).map_err(fail(file, "points", "knots"))?;
    }
    Ok(from_path(CurveKind::Spline, s, Some(pts)))
}

fn ends(closed: bool) -> EndCondition {
    if closed {
        EndCondition::Closed
    } else {
        EndCondition::Clamped
    }
}

/// Catmull-Rom through points.
pub(super) fn catmull<P: Coords>(spec: &CatmullRomSpec, file: &str) -> Result<Loaded<P>> {
    let pts: Vec<P> = spec.points.iter().map(|p| P::from_coords(&p.0)).collect();
    let param = spec
        .alpha
        .map(Parameterization::Alpha)
        .unwrap_or(spec.parameterization.get());
    let s = catmull_rom(&pts, param, ends(spec.closed)).map_err(fail(file, "points", "knots"))?;
    Ok(from_path(CurveKind::Spline, s, None))
}

/// A cardinal spline.
pub(super) fn cardinal_spline<P: Coords>(spec: &CardinalSpec, file: &str) -> Result<Loaded<P>> {
    let pts: Vec<P> = spec.points.iter().map(|p| P::from_coords(&p.0)).collect();
    let s = cardinal(&pts, spec.tension, ends(spec.closed)).map_err(fail(file, "points", "tension"))?;
    Ok(from_path(CurveKind::Spline, s, None))
}

/// A Kochanek-Bartels spline.
pub(super) fn tcb<P: Coords>(spec: &KochanekBartelsSpec, file: &str) -> Result<Loaded<P>> {
    let pts: Vec<P> = spec.points.iter().map(|p| P::from_coords(&p.0)).collect();
    let keys: Vec<Tcb<f64>> = match &spec.tcb {
        Some(list) => list
            .iter()
            .map(|&[tension, continuity, bias]| Tcb {
                tension,
                continuity,
                bias,
            })
            .collect(),
        None => vec![Tcb {
            tension: spec.tension,
            continuity: spec.continuity,
            bias: spec.bias,
        }],
    };
    let s = kochanek_bartels(&pts, &keys, ends(spec.closed)).map_err(fail(file, "points", "tcb"))?;
    Ok(from_path(CurveKind::Spline, s, None))
}

/// A B-spline.
pub(super) fn bspline<P: Coords>(spec: &BSplineSpec, file: &str) -> Result<Loaded<P>> {
    let pts: Vec<P> = spec.points.iter().map(|p| P::from_coords(&p.0)).collect();
    let f = fail(file, "points", "knots");
    let b = match (&spec.knots, spec.knots_kind) {
        (Some(k), _) => BSpline::new(spec.degree, pts, k.clone()),
        (None, KnotKind::Clamped) => BSpline::clamped(spec.degree, pts),
        (None, KnotKind::Uniform) => BSpline::uniform(spec.degree, pts),
        (None, KnotKind::Periodic) => BSpline::periodic(spec.degree, pts),
    }
    .map_err(f)?;
    let (lo, hi) = b.domain();
    Ok(Loaded {
        kind: CurveKind::BSpline,
        beziers: pieces(&b.to_bezier()),
        keys: distinct(b.knots(), lo, hi),
        control_polygon: Some(b.control().to_vec()),
        polynomial: None,
        curve: Box::new(b),
        flatten: None,
    })
}

fn from_nurbs<P: Coords>(n: Nurbs<P>) -> Loaded<P> {
    let (lo, hi) = n.domain();
    Loaded {
        kind: CurveKind::Nurbs,
        beziers: Vec::new(),
        keys: distinct(n.knots(), lo, hi),
        control_polygon: Some(n.control()),
        polynomial: None,
        curve: Box::new(n.clone()),
        flatten: Some(Box::new(move |tol| inbetween::draw::flatten(&n, tol))),
    }
}

/// A NURBS curve.
pub(super) fn nurbs<P: Coords>(spec: &NurbsSpec, file: &str) -> Result<Loaded<P>> {
    let pts: Vec<P> = spec.points.iter().map(|p| P::from_coords(&p.0)).collect();
    let knots = match &spec.knots {
        Some(k) => k.clone(),
        None => {
            let n = pts.len();
            if n < spec.degree + 1 {
                return Err(fail(file, "points", "knots")(CurveError::TooFewPoints {
                    needed: spec.degree + 1,
                    got: n,
                }));
            }
            let spans = n - spec.degree;
            let mut k = vec![0.0; spec.degree + 1];
            k.extend((1..spans).map(|i| i as f64));
            k.extend(std::iter::repeat_n(spans as f64, spec.degree + 1));
            k
        }
    };
    let n =
        Nurbs::new(spec.degree, pts, spec.weights.clone(), knots).map_err(fail(file, "points", "knots"))?;
    Ok(from_nurbs(n))
}

/// An exact arc or circle.
pub(super) fn arc(spec: &ArcSpec, file: &str) -> Result<Loaded<DVec2>> {
    let n = Nurbs::arc(
        DVec2::from_coords(&spec.center.0),
        spec.radius,
        spec.start,
        spec.sweep,
    )
    .map_err(|source| {
        let path = match source {
            CurveError::NotPositive { .. } => "radius",
            CurveError::InvalidRange { .. } => "sweep",
            _ => ".",
        };
        Error::Curve {
            file: file.into(),
            path: path.into(),
            source,
        }
    })?;
    Ok(from_nurbs(n))
}

/// A conic arc.
pub(super) fn conic<P: Coords>(spec: &ConicSpec, file: &str) -> Result<Loaded<P>> {
    let pt = |p: &Point| P::from_coords(&p.0);
    let n = Nurbs::conic(pt(&spec.p0), pt(&spec.p1), pt(&spec.p2), spec.weight).map_err(|source| {
        let path = match source {
            CurveError::NonFiniteAt {
                name: "weighted control point",
                index,
            } => ["p0", "p1", "p2"].get(index).copied().unwrap_or("."),
            CurveError::NonPositiveWeight { .. }
            | CurveError::NonFiniteAt { .. }
            | CurveError::WeightRatio { .. } => "weight",
            _ => ".",
        };
        Error::Curve {
            file: file.into(),
            path: path.into(),
            source,
        }
    })?;
    Ok(from_nurbs(n))
}

/// Interpolation through keyframes.
pub(super) fn interpolate<P: Coords>(spec: &InterpolateSpec, file: &str) -> Result<Loaded<P>> {
    let values: Vec<P> = spec.values.iter().map(|p| P::from_coords(&p.0)).collect();
    let f = fail(file, "values", "times");
    let times = match &spec.times {
        Some(t) => t.clone(),
        None => parameterize(&values, spec.parameterization.unwrap_or_default().get()).map_err(&f)?,
    };
    let slope = |p: &Option<Point>, name: &str| -> Result<P> {
        match p {
            Some(p) => Ok(P::from_coords(&p.0)),
            None => Err(Error::Format {
                file: file.into(),
                path: name.into(),
                message: "method clamped needs start_slope and end_slope".into(),
            }),
        }
    };
    let it = match spec.method {
        Method::Natural => cubic_spline(&times, &values, CubicEnd::Natural),
        Method::NotAKnot => cubic_spline(&times, &values, CubicEnd::NotAKnot),
        Method::Periodic => cubic_spline(&times, &values, CubicEnd::Periodic),
        Method::Clamped => {
            let (a, b) = (
                slope(&spec.start_slope, "start_slope")?,
                slope(&spec.end_slope, "end_slope")?,
            );
            cubic_spline(&times, &values, CubicEnd::Clamped(a, b))
        }
        Method::Pchip => pchip(&times, &values),
        Method::Akima => akima(&times, &values, false),
        Method::Makima => akima(&times, &values, true),
        Method::CatmullRom => catmull_rom_keys(&times, &values),
    }
    .map_err(&f)?;
    let s = it.spline();
    let beziers = s
        .segments()
        .iter()
        .enumerate()
        .map(|(i, h)| (s.knots()[i], s.knots()[i + 1], h.to_bezier().to_bezier()))
        .collect();
    Ok(Loaded {
        kind: CurveKind::Interpolation,
        beziers,
        keys: times,
        control_polygon: None,
        polynomial: None,
        curve: Box::new(it),
        flatten: None,
    })
}
