//! The JSON curve format read by `inbetween sample` and `inbetween plot`.
//!
//! A file holds one curve object whose `"type"` names the curve; a point is a number
//! (1-D) or an array of 2 to 4 numbers, and all points of one curve have the same
//! dimension. Unknown fields are rejected. The format's JSON Schema comes from these
//! types ([`schema`]), so the two cannot drift apart.
//!
//! ```
//! use inbetween_io::spec::{parse, LoadedCurve};
//! let spec = parse(r#"{"type": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]}"#, "inline").unwrap();
//! let LoadedCurve::D2(curve) = spec.build("inline").unwrap() else { panic!("2-D") };
//! assert_eq!(curve.curve.eval(0.5), glam::DVec2::new(2.0, 1.5));
//! ```

use std::borrow::Cow;
use std::fmt;

use glam::{DVec2, DVec3, DVec4};
use inbetween::draw::{self, Polyline};
use inbetween::{Bezier, Circle, CubicHermite, Differentiable, Line, Polynomial, Sine, Vector};
use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize, Serializer};

use crate::{Error, Result};

mod splines;

pub use splines::{
    ArcSpec, BSplineSpec, BezierPathSpec, CardinalSpec, CatmullRomSpec, ConicSpec, InterpolateSpec, KnotKind,
    KochanekBartelsSpec, Method, NurbsSpec, ParamName,
};

/// A point or vector: one number for 1-D curves, an array of 2, 3 or 4 numbers otherwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Point(pub Vec<f64>);

impl Point {
    /// Number of coordinates.
    pub fn dim(&self) -> usize {
        self.0.len()
    }
}

impl Serialize for Point {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        if self.0.len() == 1 {
            s.serialize_f64(self.0[0])
        } else {
            self.0.serialize(s)
        }
    }
}

impl<'de> Deserialize<'de> for Point {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        struct PointVisitor;
        impl<'de> Visitor<'de> for PointVisitor {
            type Value = Point;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or an array of 2 to 4 numbers")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> core::result::Result<Point, E> {
                Ok(Point(vec![v]))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> core::result::Result<Point, E> {
                Ok(Point(vec![v as f64]))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> core::result::Result<Point, E> {
                Ok(Point(vec![v as f64]))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> core::result::Result<Point, A::Error> {
                let mut coords = Vec::with_capacity(4);
                while let Some(c) = seq.next_element::<f64>()? {
                    if coords.len() == 4 {
                        return Err(de::Error::invalid_length(5, &self));
                    }
                    coords.push(c);
                }
                if coords.len() < 2 {
                    return Err(de::Error::invalid_length(coords.len(), &self));
                }
                Ok(Point(coords))
            }
        }
        d.deserialize_any(PointVisitor)
    }
}

impl JsonSchema for Point {
    fn schema_name() -> Cow<'static, str> {
        "Point".into()
    }
    fn json_schema(_: &mut SchemaGenerator) -> Schema {
        json_schema!({
            "description": "A point or vector: a number (1-D) or an array of 2 to 4 numbers.",
            "oneOf": [
                { "type": "number" },
                { "type": "array", "items": { "type": "number" }, "minItems": 2, "maxItems": 4 }
            ]
        })
    }
}

/// One curve, tagged by `"type"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum CurveSpec {
    /// A line segment: `{"p0", "p1"}` (point form) or `{"a", "b"}` (`Q(t) = a t + b`).
    Line(LineSpec),
    /// A power-basis polynomial `Σ cₖ uᵏ`, coefficients ascending (`coefficients[k]`
    /// multiplies `uᵏ`).
    Polynomial(PolynomialSpec),
    /// The course's cubic `a u³ + b u² + c u + d`.
    Cubic(CubicSpec),
    /// A Bezier curve of any degree (`points.len() - 1`).
    Bezier(BezierSpec),
    /// A cubic Hermite segment: end points `p0`, `p1`, end tangents `m0`, `m1`.
    Hermite(HermiteSpec),
    /// A sine oscillator over `0 ≤ t ≤ 1`: `{"min", "max"}` or `{"center", "amplitude"}`,
    /// with optional `frequency` (cycles, default 1) and `phase` (radians, default 0).
    Sine(SineSpec),
    /// A circle `x = a + r sin t, y = b + r cos t`, `0 ≤ t ≤ 2π`.
    Circle(CircleSpec),
    /// A piecewise cubic Bezier path `P0 H H P1 H H P2 …`, optionally with knots.
    Spline(BezierPathSpec),
    /// A Catmull-Rom spline through points (uniform, centripetal or chordal).
    CatmullRom(CatmullRomSpec),
    /// A cardinal spline (Catmull-Rom with tension).
    Cardinal(CardinalSpec),
    /// A Kochanek-Bartels (TCB) spline.
    KochanekBartels(KochanekBartelsSpec),
    /// A B-spline of any degree.
    Bspline(BSplineSpec),
    /// A NURBS curve.
    Nurbs(NurbsSpec),
    /// An exact circular arc or full circle (a NURBS), 2-D.
    Arc(ArcSpec),
    /// A conic arc (rational quadratic Bezier).
    Conic(ConicSpec),
    /// A curve through keyframes: cubic spline, PCHIP, Akima or Catmull-Rom.
    Interpolate(InterpolateSpec),
}

/// Fields of a line segment; give either `p0` and `p1`, or `a` and `b`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// Start point (point form).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub p0: Option<Point>,
    /// End point (point form).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub p1: Option<Point>,
    /// Direction `a = P1 - P0` (coefficient form).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub a: Option<Point>,
    /// Start `b = P0` (coefficient form).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub b: Option<Point>,
}

/// Fields of a power-basis polynomial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PolynomialSpec {
    /// Ascending coefficients `[c₀, c₁, ..., cₙ]`.
    pub coefficients: Vec<Point>,
}

/// Fields of the cubic `a u³ + b u² + c u + d`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CubicSpec {
    /// Coefficient of `u³`.
    pub a: Point,
    /// Coefficient of `u²`.
    pub b: Point,
    /// Coefficient of `u`.
    pub c: Point,
    /// Constant term.
    pub d: Point,
}

/// Fields of a Bezier curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BezierSpec {
    /// Control points `P0 ... Pn` (at least one).
    pub points: Vec<Point>,
}

/// Fields of a Hermite segment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HermiteSpec {
    /// Start point.
    pub p0: Point,
    /// End point.
    pub p1: Point,
    /// Tangent at the start.
    pub m0: Point,
    /// Tangent at the end.
    pub m1: Point,
}

/// Fields of a sine oscillator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SineSpec {
    /// Lower limit of the swing (with `max`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Point>,
    /// Upper limit of the swing (with `min`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Point>,
    /// Centre of the swing (with `amplitude`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<Point>,
    /// Half the peak-to-peak swing (with `center`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude: Option<Point>,
    /// Cycles over `0 ≤ t ≤ 1` (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frequency: Option<f64>,
    /// Phase in radians (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phase: Option<f64>,
}

/// Fields of a circle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CircleSpec {
    /// The centre `(a, b)`; default `(0, 0)`.
    #[serde(default = "origin")]
    pub center: Point,
    /// The radius `r ≥ 0`.
    pub radius: f64,
}

fn origin() -> Point {
    Point(vec![0.0, 0.0])
}

/// The JSON Schema of the format, pretty-printed.
pub fn schema() -> String {
    let schema = schemars::schema_for!(CurveSpec);
    serde_json::to_string_pretty(&schema).expect("schemas serialise")
}

/// The curve type names of the format, as written in `"type"`.
pub const TYPE_NAMES: [&str; 7] = [
    "line",
    "polynomial",
    "cubic",
    "bezier",
    "hermite",
    "sine",
    "circle",
];

/// Parses a curve description; `file` names the source in error messages.
///
/// Syntax errors report the line and column; everything else the JSON path of the
/// offending field (`points[2][1]`). The `"type"` tag is dispatched by hand rather than
/// by serde's internally tagged enums, which buffer the content and lose the path.
///
/// # Errors
/// [`Error::Format`] with the JSON path of the offending field.
pub fn parse(text: &str, file: &str) -> Result<CurveSpec> {
    let fail = |path: &str, message: String| Error::Format {
        file: file.into(),
        path: path.into(),
        message,
    };
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| fail(".", e.to_string()))?;
    let serde_json::Value::Object(mut fields) = value else {
        return Err(fail(
            ".",
            "expected a curve object such as {\"type\": \"bezier\", \"points\": [...]}".into(),
        ));
    };
    let ty = match fields.remove("type") {
        Some(serde_json::Value::String(t)) => t,
        Some(_) => return Err(fail("type", "expected a string naming the curve type".into())),
        None => {
            return Err(fail(
                "type",
                format!("missing; expected one of {}", TYPE_NAMES.join(", ")),
            ));
        }
    };
    let rest = serde_json::Value::Object(fields);
    fn typed<T: serde::de::DeserializeOwned>(
        v: serde_json::Value,
    ) -> core::result::Result<T, (String, String)> {
        serde_path_to_error::deserialize(v).map_err(|e| (e.path().to_string(), e.into_inner().to_string()))
    }
    let spec = match ty.as_str() {
        "line" => typed(rest).map(CurveSpec::Line),
        "polynomial" => typed(rest).map(CurveSpec::Polynomial),
        "cubic" => typed(rest).map(CurveSpec::Cubic),
        "bezier" => typed(rest).map(CurveSpec::Bezier),
        "hermite" => typed(rest).map(CurveSpec::Hermite),
        "sine" => typed(rest).map(CurveSpec::Sine),
        "circle" => typed(rest).map(CurveSpec::Circle),
        "spline" => typed(rest).map(CurveSpec::Spline),
        "catmull_rom" => typed(rest).map(CurveSpec::CatmullRom),
        "cardinal" => typed(rest).map(CurveSpec::Cardinal),
        "kochanek_bartels" => typed(rest).map(CurveSpec::KochanekBartels),
        "bspline" => typed(rest).map(CurveSpec::Bspline),
        "nurbs" => typed(rest).map(CurveSpec::Nurbs),
        "arc" => typed(rest).map(CurveSpec::Arc),
        "conic" => typed(rest).map(CurveSpec::Conic),
        "interpolate" => typed(rest).map(CurveSpec::Interpolate),
        other => {
            return Err(fail(
                "type",
                format!(
                    "unknown curve type `{other}`, expected one of {}",
                    TYPE_NAMES.join(", ")
                ),
            ));
        }
    };
    spec.map_err(|(path, message)| fail(&path, message))
}

/// The kind of curve a description holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveKind {
    /// `"line"`.
    Line,
    /// `"polynomial"` or `"cubic"`.
    Polynomial,
    /// `"bezier"`.
    Bezier,
    /// `"hermite"`.
    Hermite,
    /// `"sine"`.
    Sine,
    /// `"circle"`.
    Circle,
    /// `"spline"`, `"catmull_rom"`, `"cardinal"`, `"kochanek_bartels"`: cubic Bezier paths.
    Spline,
    /// `"bspline"`.
    BSpline,
    /// `"nurbs"`, `"arc"`, `"conic"`.
    Nurbs,
    /// `"interpolate"`.
    Interpolation,
}

/// A point type curves can be loaded into: built from and read back as coordinates.
pub trait Coords: Vector<Scalar = f64> {
    /// Builds the point from exactly `DIM` coordinates.
    fn from_coords(c: &[f64]) -> Self;
    /// The coordinates.
    fn coords(self) -> Vec<f64> {
        (0..Self::DIM).map(|a| self.component(a)).collect()
    }
}
impl Coords for f64 {
    fn from_coords(c: &[f64]) -> Self {
        c[0]
    }
}
impl Coords for DVec2 {
    fn from_coords(c: &[f64]) -> Self {
        DVec2::new(c[0], c[1])
    }
}
impl Coords for DVec3 {
    fn from_coords(c: &[f64]) -> Self {
        DVec3::new(c[0], c[1], c[2])
    }
}
impl Coords for DVec4 {
    fn from_coords(c: &[f64]) -> Self {
        DVec4::new(c[0], c[1], c[2], c[3])
    }
}

/// A validated curve of a known dimension, ready to evaluate and draw.
pub struct Loaded<P: Coords> {
    /// What the description held.
    pub kind: CurveKind,
    /// The curve itself.
    pub curve: Box<dyn Differentiable<Point = P>>,
    /// The control polygon to draw (its convex hull contains the curve).
    pub control_polygon: Option<Vec<P>>,
    /// The curve as exact polynomial Bezier pieces with their parameter ranges
    /// `(t0, t1, piece)`, where it has such a form (for exact SVG paths).
    pub beziers: Vec<(f64, f64, Bezier<P>)>,
    /// Parameters of the keys or joints, marked as dots when drawn.
    pub keys: Vec<f64>,
    /// The power form, for polynomials (the course's `u, u², u³, x(u)` table).
    pub polynomial: Option<Polynomial<P>>,
    /// `draw::flatten` of the curve (the adaptive flattener with a guaranteed tolerance)
    /// for the curves that have one but no polynomial Bezier pieces: circles, sines and
    /// NURBS (the others flatten through `beziers`).
    pub flatten: Option<Flattener<P>>,
}

/// A curve's adaptive flattener: the tolerance in, the polyline out.
pub type Flattener<P> = Box<dyn Fn(f64) -> Polyline<P>>;

/// A validated curve, by dimension.
pub enum LoadedCurve {
    /// Scalar-valued.
    D1(Loaded<f64>),
    /// In the plane.
    D2(Loaded<DVec2>),
    /// In space.
    D3(Loaded<DVec3>),
    /// Four components.
    D4(Loaded<DVec4>),
}

impl LoadedCurve {
    /// The dimension of the curve's points.
    pub fn dim(&self) -> usize {
        match self {
            LoadedCurve::D1(_) => 1,
            LoadedCurve::D2(_) => 2,
            LoadedCurve::D3(_) => 3,
            LoadedCurve::D4(_) => 4,
        }
    }
}

impl CurveSpec {
    /// The points of the description with their JSON paths, in order.
    fn fields(&self) -> Vec<(String, &Point)> {
        fn list<'a>(field: &str, points: &'a [Point]) -> Vec<(String, &'a Point)> {
            points
                .iter()
                .enumerate()
                .map(|(i, c)| (format!("{field}[{i}]"), c))
                .collect()
        }
        fn named<'a>(list: &[(&str, &'a Option<Point>)]) -> Vec<(String, &'a Point)> {
            list.iter()
                .filter_map(|(name, p)| p.as_ref().map(|p| (name.to_string(), p)))
                .collect()
        }
        match self {
            CurveSpec::Line(l) => named(&[("p0", &l.p0), ("p1", &l.p1), ("a", &l.a), ("b", &l.b)]),
            CurveSpec::Polynomial(p) => p
                .coefficients
                .iter()
                .enumerate()
                .map(|(i, c)| (format!("coefficients[{i}]"), c))
                .collect(),
            CurveSpec::Cubic(c) => vec![
                ("a".into(), &c.a),
                ("b".into(), &c.b),
                ("c".into(), &c.c),
                ("d".into(), &c.d),
            ],
            CurveSpec::Bezier(b) => b
                .points
                .iter()
                .enumerate()
                .map(|(i, c)| (format!("points[{i}]"), c))
                .collect(),
            CurveSpec::Hermite(h) => {
                vec![
                    ("p0".into(), &h.p0),
                    ("p1".into(), &h.p1),
                    ("m0".into(), &h.m0),
                    ("m1".into(), &h.m1),
                ]
            }
            CurveSpec::Sine(s) => named(&[
                ("min", &s.min),
                ("max", &s.max),
                ("center", &s.center),
                ("amplitude", &s.amplitude),
            ]),
            CurveSpec::Circle(c) => vec![("center".into(), &c.center)],
            CurveSpec::Spline(b) => list("points", &b.points),
            CurveSpec::CatmullRom(b) => list("points", &b.points),
            CurveSpec::Cardinal(b) => list("points", &b.points),
            CurveSpec::KochanekBartels(b) => list("points", &b.points),
            CurveSpec::Bspline(b) => list("points", &b.points),
            CurveSpec::Nurbs(b) => list("points", &b.points),
            CurveSpec::Arc(a) => vec![("center".into(), &a.center)],
            CurveSpec::Conic(c) => vec![("p0".into(), &c.p0), ("p1".into(), &c.p1), ("p2".into(), &c.p2)],
            CurveSpec::Interpolate(i) => {
                let mut v = list("values", &i.values);
                v.extend(named(&[
                    ("start_slope", &i.start_slope),
                    ("end_slope", &i.end_slope),
                ]));
                v
            }
        }
    }

    /// Validates the description and builds the curve at its dimension.
    ///
    /// # Errors
    /// [`Error::Format`] naming the field for mixed dimensions, missing or conflicting
    /// fields and empty lists; [`Error::Curve`] for the kernel's own validation.
    pub fn build(&self, file: &str) -> Result<LoadedCurve> {
        let fail = |path: &str, message: String| Error::Format {
            file: file.into(),
            path: path.into(),
            message,
        };
        let fields = self.fields();
        let Some((first_name, first)) = fields.first() else {
            return Err(match self {
                CurveSpec::Polynomial(_) => {
                    fail("coefficients", "needs at least 1 coefficient, got 0".into())
                }
                CurveSpec::Bezier(_) => fail("points", "needs at least 1 control point, got 0".into()),
                CurveSpec::Interpolate(_) => fail("values", "needs at least 2 keys, got 0".into()),
                CurveSpec::Spline(_)
                | CurveSpec::CatmullRom(_)
                | CurveSpec::Cardinal(_)
                | CurveSpec::KochanekBartels(_)
                | CurveSpec::Bspline(_)
                | CurveSpec::Nurbs(_) => fail("points", "needs control points, got none".into()),
                CurveSpec::Line(_) => fail(".", "a line needs either p0 and p1, or a and b".into()),
                _ => fail(
                    ".",
                    "a sine needs either min and max, or center and amplitude".into(),
                ),
            });
        };
        let dim = first.dim();
        for (name, p) in &fields {
            if p.dim() != dim {
                return Err(fail(
                    name,
                    format!(
                        "has {} coordinates, but {first_name} has {dim}; all points of a curve need the same dimension",
                        p.dim()
                    ),
                ));
            }
        }
        if let CurveSpec::Circle(c) = self
            && dim == 2
        {
            return build_circle(c, file).map(LoadedCurve::D2);
        }
        if let CurveSpec::Arc(a) = self
            && dim == 2
        {
            return splines::arc(a, file).map(LoadedCurve::D2);
        }
        match dim {
            1 => self.build_at::<f64>(file).map(LoadedCurve::D1),
            2 => self.build_at::<DVec2>(file).map(LoadedCurve::D2),
            3 => self.build_at::<DVec3>(file).map(LoadedCurve::D3),
            _ => self.build_at::<DVec4>(file).map(LoadedCurve::D4),
        }
    }

    fn build_at<P: Coords>(&self, file: &str) -> Result<Loaded<P>> {
        let fail = |path: &str, message: &str| Error::Format {
            file: file.into(),
            path: path.into(),
            message: message.into(),
        };
        let curve_err = |path: String| {
            move |source| Error::Curve {
                file: file.into(),
                path,
                source,
            }
        };
        let pt = |p: &Point| P::from_coords(&p.0);
        let indexed = |field: &'static str| {
            move |e: inbetween::Error| match e {
                inbetween::Error::NonFinitePoint { index } => format!("{field}[{index}]"),
                _ => field.to_string(),
            }
        };
        let named = |names: [&'static str; 4]| {
            move |e: inbetween::Error| match e {
                inbetween::Error::NonFinitePoint { index } if index < 4 => names[index].to_string(),
                _ => ".".to_string(),
            }
        };
        let loaded =
            |kind, curve: Box<dyn Differentiable<Point = P>>, bezier: Option<Bezier<P>>, polynomial| Loaded {
                kind,
                curve,
                control_polygon: bezier.as_ref().map(|b| b.points().to_vec()),
                beziers: bezier.into_iter().map(|b| (0.0, 1.0, b)).collect(),
                keys: Vec::new(),
                polynomial,
                flatten: None,
            };
        match self {
            CurveSpec::Line(l) => {
                let line = match (&l.p0, &l.p1, &l.a, &l.b) {
                    (Some(p0), Some(p1), None, None) => Line::try_new(pt(p0), pt(p1))
                        .map_err(|e| curve_err(named(["p0", "p1", "", ""])(e.clone()))(e))?,
                    (None, None, Some(a), Some(b)) => {
                        let (a, b) = (pt(a), pt(b));
                        Line::try_new(b, a + b).map_err(|e| curve_err("a".into())(e))?
                    }
                    _ => return Err(fail(".", "a line needs either p0 and p1, or a and b (not a mix)")),
                };
                let bez = Bezier::new(vec![line.p0, line.p1]).ok();
                Ok(loaded(CurveKind::Line, Box::new(line), bez, None))
            }
            CurveSpec::Polynomial(p) => {
                let coeffs: Vec<P> = p.coefficients.iter().map(pt).collect();
                let poly =
                    Polynomial::new(coeffs).map_err(|e| curve_err(indexed("coefficients")(e.clone()))(e))?;
                let bez = Some(poly.to_bezier());
                Ok(loaded(
                    CurveKind::Polynomial,
                    Box::new(poly.clone()),
                    bez,
                    Some(poly),
                ))
            }
            CurveSpec::Cubic(c) => {
                let poly = Polynomial::cubic(pt(&c.a), pt(&c.b), pt(&c.c), pt(&c.d))
                    .map_err(|e| curve_err(named(["a", "b", "c", "d"])(e.clone()))(e))?;
                let bez = Some(poly.to_bezier());
                Ok(loaded(
                    CurveKind::Polynomial,
                    Box::new(poly.clone()),
                    bez,
                    Some(poly),
                ))
            }
            CurveSpec::Bezier(b) => {
                let bez = Bezier::new(b.points.iter().map(pt).collect())
                    .map_err(|e| curve_err(indexed("points")(e.clone()))(e))?;
                Ok(loaded(CurveKind::Bezier, Box::new(bez.clone()), Some(bez), None))
            }
            CurveSpec::Hermite(h) => {
                let seg = CubicHermite::try_new(pt(&h.p0), pt(&h.p1), pt(&h.m0), pt(&h.m1))
                    .map_err(|e| curve_err(named(["p0", "p1", "m0", "m1"])(e.clone()))(e))?;
                let bez = Some(seg.to_bezier().to_bezier());
                Ok(loaded(CurveKind::Hermite, Box::new(seg), bez, None))
            }
            CurveSpec::Sine(s) => {
                let freq = s.frequency.unwrap_or(1.0);
                let phase = s.phase.unwrap_or(0.0);
                let (center, amplitude) = match (&s.min, &s.max, &s.center, &s.amplitude) {
                    (Some(lo), Some(hi), None, None) => {
                        let (lo, hi) = (pt(lo), pt(hi));
                        ((lo + hi) * 0.5, (hi - lo) * 0.5)
                    }
                    (None, None, Some(c), Some(a)) => (pt(c), pt(a)),
                    _ => {
                        return Err(fail(
                            ".",
                            "a sine needs either min and max, or center and amplitude (not a mix)",
                        ));
                    }
                };
                let sine = Sine::new(center, amplitude, freq, phase).map_err(|e| {
                    let path = match e {
                        inbetween::Error::NonFiniteValue { name } => name.to_string(),
                        _ => ".".into(),
                    };
                    curve_err(path)(e)
                })?;
                let mut l = loaded(CurveKind::Sine, Box::new(sine), None, None);
                l.flatten = Some(Box::new(move |tol| draw::flatten(&sine, tol)));
                Ok(l)
            }
            CurveSpec::Circle(_) => Err(fail("center", "a circle needs a 2-D centre [a, b]")),
            CurveSpec::Arc(_) => Err(fail("center", "an arc needs a 2-D centre [a, b]")),
            CurveSpec::Spline(b) => splines::bezier_path(b, file),
            CurveSpec::CatmullRom(b) => splines::catmull(b, file),
            CurveSpec::Cardinal(b) => splines::cardinal_spline(b, file),
            CurveSpec::KochanekBartels(b) => splines::tcb(b, file),
            CurveSpec::Bspline(b) => splines::bspline(b, file),
            CurveSpec::Nurbs(b) => splines::nurbs(b, file),
            CurveSpec::Conic(c) => splines::conic(c, file),
            CurveSpec::Interpolate(i) => splines::interpolate(i, file),
        }
    }
}

/// Circles exist only in the plane; `CurveSpec::build` routes 2-D circles here.
fn build_circle(c: &CircleSpec, file: &str) -> Result<Loaded<DVec2>> {
    let circle = Circle::new(DVec2::from_coords(&c.center.0), c.radius).map_err(|source| Error::Curve {
        file: file.into(),
        path: "radius".into(),
        source,
    })?;
    Ok(Loaded {
        kind: CurveKind::Circle,
        curve: Box::new(circle),
        control_polygon: None,
        beziers: Vec::new(),
        keys: Vec::new(),
        polynomial: None,
        flatten: Some(Box::new(move |tol| draw::flatten(&circle, tol))),
    })
}

/// Parses and validates a curve description in one step.
///
/// # Errors
/// As [`parse`] and [`CurveSpec::build`].
pub fn load(text: &str, file: &str) -> Result<LoadedCurve> {
    parse(text, file)?.build(file)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        load(text, "c.json").err().expect("should fail").to_string()
    }

    #[test]
    fn every_type_loads() {
        let cases = [
            (r#"{"type":"line","p0":[0,0],"p1":[1,1]}"#, 2),
            (r#"{"type":"line","a":[1,1,1],"b":[0,0,0]}"#, 3),
            (r#"{"type":"polynomial","coefficients":[3,-3,8,-5]}"#, 1),
            (r#"{"type":"cubic","a":-5,"b":8,"c":-3,"d":3}"#, 1),
            (r#"{"type":"bezier","points":[[0,0,0,0],[1,1,1,1]]}"#, 4),
            (r#"{"type":"hermite","p0":0,"p1":1,"m0":0,"m1":0}"#, 1),
            (r#"{"type":"sine","min":-30,"max":60}"#, 1),
            (
                r#"{"type":"sine","center":[0,0],"amplitude":[1,2],"frequency":2,"phase":0.5}"#,
                2,
            ),
            (r#"{"type":"circle","center":[1,2],"radius":3}"#, 2),
            (r#"{"type":"circle","radius":3}"#, 2),
        ];
        for (text, dim) in cases {
            let c = load(text, "c.json").unwrap_or_else(|e| panic!("{text}: {e}"));
            assert_eq!(c.dim(), dim, "{text}");
        }
    }

    #[test]
    fn cubic_and_polynomial_agree() {
        let LoadedCurve::D1(a) = load(r#"{"type":"cubic","a":-5,"b":8,"c":-3,"d":3}"#, "x").unwrap() else {
            panic!()
        };
        let LoadedCurve::D1(b) = load(r#"{"type":"polynomial","coefficients":[3,-3,8,-5]}"#, "x").unwrap()
        else {
            panic!()
        };
        assert_eq!(a.curve.eval(0.3), b.curve.eval(0.3));
        assert!((a.curve.eval(0.3) - 2.685).abs() < 1e-14);
    }

    #[test]
    fn errors_name_the_field() {
        assert_eq!(
            err(r#"{"type":"bezier","points":[[0,0],[1,"x"]]}"#),
            "c.json: points[1][1]: invalid type: string \"x\", expected f64"
        );
        assert_eq!(err(r#"{"type":"bezier"}"#), "c.json: .: missing field `points`");
        assert!(err(r#"[1, 2]"#).starts_with("c.json: .: expected a curve object"));
        assert!(err(r#"{"points": []}"#).starts_with("c.json: type: missing"));
        let e = err(r#"{"type":"bezier","points":[[0,0],[1,1]],"weight":2}"#);
        assert!(e.starts_with("c.json: weight: unknown field `weight`"), "{e}");
        assert!(
            err(r#"{"type":"bezier","points":[[0,0],[1,1,1]]}"#)
                .starts_with("c.json: points[1]: has 3 coordinates, but points[0] has 2")
        );
        assert!(err(r#"{"type":"bezier","points":[]}"#).starts_with("c.json: points: needs at least 1"));
        assert!(
            err(r#"{"type":"splein"}"#)
                .starts_with("c.json: type: unknown curve type `splein`, expected one of line,")
        );
        assert!(
            err(r#"{"type":"bezier","points":[[1,2,3,4,5]]}"#)
                .starts_with("c.json: points[0]: invalid length 5")
        );
        assert!(
            err(r#"{"type":"bezier","points":[[1]]}"#).starts_with("c.json: points[0]: invalid length 1")
        );
        assert!(err(r#"{"type":"line","p0":[0,0],"a":[1,1]}"#).contains("either p0 and p1, or a and b"));
        assert!(
            err(r#"{"type":"circle","center":[0,0,0],"radius":1}"#)
                .starts_with("c.json: center: a circle needs a 2-D centre")
        );
        assert!(
            err(r#"{"type":"circle","radius":-1}"#).starts_with("c.json: radius: radius must be positive")
        );
        assert!(err(r#"{"type":"bezier","points":[[1e999,0]]}"#).contains("number out of range"));
        assert!(err(r#"{"type":"bezier","points":[[0,0]"#).contains("EOF"));
    }

    #[test]
    fn spline_errors_name_the_field() {
        let cases = [
            (
                r#"{"type":"bspline","degree":3,"points":[[0,0],[1,1],[2,0],[3,1]],"knots":[0,0,0,1]}"#,
                "c.json: knots: knots: expected 8 values, got 4",
            ),
            (
                r#"{"type":"bspline","degree":1,"points":[0,1,2],"knots":[0,0,2,1,3]}"#,
                "c.json: knots[3]: knot 3 (1) is smaller",
            ),
            (
                r#"{"type":"bspline","degree":3,"points":[0,1]}"#,
                "c.json: points: needs at least 4",
            ),
            (
                r#"{"type":"nurbs","degree":2,"points":[0,1,2],"weights":[1,-1,1]}"#,
                "c.json: weights[1]: weight 1 must be positive, got -1",
            ),
            (
                r#"{"type":"nurbs","degree":2,"points":[0,1,2],"weights":[1,1]}"#,
                "c.json: weights: weights: expected 3 values, got 2",
            ),
            (
                r#"{"type":"interpolate","method":"natural","times":[0,1,1],"values":[0,1,2]}"#,
                "c.json: times[2]: knot 2 (1) is not greater",
            ),
            (
                r#"{"type":"interpolate","method":"pchip","times":[0,1],"values":[0,1,2]}"#,
                "c.json: values: values (one per time): expected 2 values, got 3",
            ),
            (
                r#"{"type":"interpolate","method":"periodic","times":[0,1,2],"values":[0,1,2]}"#,
                "c.json: values: periodic data must end",
            ),
            (
                r#"{"type":"interpolate","method":"clamped","times":[0,1],"values":[0,1]}"#,
                "c.json: start_slope: method clamped needs",
            ),
            (
                r#"{"type":"interpolate","method":"cubic","times":[0,1],"values":[0,1]}"#,
                "c.json: method: unknown variant `cubic`",
            ),
            (
                r#"{"type":"catmull_rom","points":[[0,0],[0,0],[1,1]]}"#,
                "c.json: points[0]: points 0 and 1 coincide",
            ),
            (
                r#"{"type":"catmull_rom","points":[[0,0]]}"#,
                "c.json: points: needs at least 2",
            ),
            (
                r#"{"type":"spline","points":[[0,0],[1,1],[2,2],[3,3],[4,4]]}"#,
                "c.json: points: points (3n + 1 for n segments): expected 4",
            ),
            (
                r#"{"type":"spline","points":[[0,0],[1,1],[2,2],[3,3]],"knots":[1,0]}"#,
                "c.json: knots[1]: knot 1 (0) is not greater",
            ),
            (
                r#"{"type":"arc","center":[0,0],"radius":1,"sweep":0}"#,
                "c.json: sweep: invalid parameter range",
            ),
            (
                r#"{"type":"conic","p0":0,"p1":1,"p2":0,"weight":0}"#,
                "c.json: weight: weight 1 must be positive",
            ),
            (
                r#"{"type":"kochanek_bartels","points":[0,1,2],"tcb":[[0,0,0],[0,0,0]]}"#,
                "c.json: tcb: tcb keys: expected 3 values, got 2",
            ),
        ];
        for (text, want) in cases {
            let e = err(text);
            assert!(e.starts_with(want), "{text}\n  got:  {e}\n  want: {want}");
        }
    }

    #[test]
    fn every_spline_type_loads_and_evaluates() {
        let cases = [
            r#"{"type":"spline","points":[[0,0],[1,2],[2,2],[3,1],[4,0],[5,1],[6,0]]}"#,
            r#"{"type":"catmull_rom","points":[[0,0],[1,1],[2,0]],"closed":true}"#,
            r#"{"type":"catmull_rom","points":[0,1,0.5],"alpha":0.25}"#,
            r#"{"type":"cardinal","points":[[0,0,0],[1,1,1],[2,0,1]],"tension":0.3}"#,
            r#"{"type":"kochanek_bartels","points":[0,1,0.5,2],"tcb":[[0,0,0],[0.5,0,0],[0,0.5,0],[0,0,0.5]]}"#,
            r#"{"type":"bspline","degree":2,"points":[[0,0],[1,2],[3,3],[5,1]],"knots_kind":"uniform"}"#,
            r#"{"type":"nurbs","degree":2,"points":[[1,0],[1,1],[0,1]],"weights":[1,0.7,1]}"#,
            r#"{"type":"arc","center":[1,1],"radius":2}"#,
            r#"{"type":"conic","p0":[0,0],"p1":[1,1],"p2":[2,0],"weight":2}"#,
            r#"{"type":"interpolate","method":"makima","times":[0,1,2,3],"values":[[0,1],[1,0],[0,2],[3,3]]}"#,
            r#"{"type":"interpolate","method":"catmull-rom","values":[[0,0,0],[1,1,0],[2,0,1]]}"#,
        ];
        for text in cases {
            let c = load(text, "c.json").unwrap_or_else(|e| panic!("{text}: {e}"));
            let ok = match &c {
                LoadedCurve::D1(l) => l.curve.eval(l.curve.domain().1).is_finite(),
                LoadedCurve::D2(l) => l.curve.eval(l.curve.domain().1).is_finite(),
                LoadedCurve::D3(l) => l.curve.eval(l.curve.domain().1).is_finite(),
                LoadedCurve::D4(l) => l.curve.eval(l.curve.domain().1).is_finite(),
            };
            assert!(ok, "{text}");
        }
    }

    #[test]
    fn schema_lists_every_type() {
        let s = schema();
        for name in [
            "line",
            "polynomial",
            "cubic",
            "bezier",
            "hermite",
            "sine",
            "circle",
        ] {
            assert!(s.contains(&format!("\"{name}\"")), "schema lacks {name}");
        }
        let v: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert!(v.get("oneOf").is_some() || v.get("anyOf").is_some(), "{s}");
    }
}
