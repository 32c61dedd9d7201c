//! The editor's state and edits, in plain Rust (the C ABI of [`crate::ffi`] only moves
//! numbers in and out): a Bezier spline edited by dragging its joints and handles, and
//! a keyframe track that sets how far along the spline a marker has travelled at each
//! time.

use glam::DVec2;
use inbetween::draw::{self, Flatten, Polyline};
use inbetween::measure::{ArcLengthParam, Nearest};
use inbetween::spline::{
    BSpline, BezierSpline, EndCondition, HandleMode, Homogeneous, Nurbs, Parameterization, Side, Spline,
    catmull_rom,
};
use inbetween::{CubicBez, Curve};
use inbetween_anim::easing::{Easing, Penner, PennerFamily, PennerMode};
use inbetween_anim::{HandleType, Interpolation, Key, Track};

/// How far apart the arc length may be from the true length (in canvas pixels) for the
/// equal-length dots and the marker.
const LENGTH_ACCURACY: f64 = 1e-9;

/// The continuity the editor checks joints against (canvas pixels, and their
/// derivatives per unit of the global parameter).
const CONTINUITY_TOLERANCE: f64 = 1e-9;

/// The closest a new joint may be to an existing one (canvas pixels).
pub const JOINT_SPACING: f64 = 2.0;

/// How far from the canvas's origin a point may be (pixels): far beyond any screen, well
/// within what every measurement of the library resolves.
pub const COORDINATE_LIMIT: f64 = 1e7;

fn check_bounds(points: &[DVec2]) -> Result<(), String> {
    match points
        .iter()
        .position(|p| !(p.abs().max_element() <= COORDINATE_LIMIT))
    {
        Some(i) => Err(format!(
            "point {i} would be at {}, beyond ±{COORDINATE_LIMIT:e} px",
            points[i]
        )),
        None => Ok(()),
    }
}

/// The B-spline's degree (cubic: C2 at every simple knot).
pub const DEGREE: usize = 3;

/// What the dragged points define.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveKind {
    /// Joined cubic Bezier segments: joints and their handles.
    Bezier,
    /// A centripetal Catmull-Rom spline through the points (clamped ends).
    CatmullRom,
    /// A clamped cubic B-spline of the control points, rational (a NURBS) once a weight
    /// is not 1.
    Nurbs,
}

impl CurveKind {
    /// The kind from its number in the page's menu (the order of the variants).
    pub fn from_index(i: u32) -> Option<CurveKind> {
        Some(match i {
            0 => CurveKind::Bezier,
            1 => CurveKind::CatmullRom,
            2 => CurveKind::Nurbs,
            _ => return None,
        })
    }
}

/// The interpolation every key of the track takes (one mode for the whole track, as a
/// menu sets it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyMode {
    /// Hold each key's value (a step).
    Constant,
    /// Straight lines between keys.
    Linear,
    /// Blender's Bezier keys with automatic clamped handles (no overshoot).
    Bezier,
    /// Catmull-Rom through the neighbouring keys.
    CatmullRom,
    /// Each segment eased in and out (Penner's cubic).
    EaseInOut,
}

impl KeyMode {
    /// The mode from its number in the page's menu (the order of the variants).
    pub fn from_index(i: u32) -> Option<KeyMode> {
        Some(match i {
            0 => KeyMode::Constant,
            1 => KeyMode::Linear,
            2 => KeyMode::Bezier,
            3 => KeyMode::CatmullRom,
            4 => KeyMode::EaseInOut,
            _ => return None,
        })
    }

    fn key(self, time: f64, value: f64) -> Key<f64> {
        let key = Key::new(time, value);
        match self {
            KeyMode::Constant => key.with_interpolation(Interpolation::Constant),
            KeyMode::Linear => key.with_interpolation(Interpolation::Linear),
            KeyMode::Bezier => key
                .with_interpolation(Interpolation::Bezier)
                .with_handle_type(HandleType::AutoClamped),
            KeyMode::CatmullRom => key.with_interpolation(Interpolation::CatmullRom { tension: 0.0 }),
            KeyMode::EaseInOut => key.with_interpolation(Interpolation::Eased(Easing::Penner(Penner {
                family: PennerFamily::Cubic,
                mode: PennerMode::InOut,
            }))),
        }
    }
}

/// The handle mode from its number in the page's menu: 0 free (C0), 1 aligned (G1),
/// 2 mirrored (C1).
pub fn handle_mode(i: u32) -> Option<HandleMode> {
    Some(match i {
        0 => HandleMode::Free,
        1 => HandleMode::Aligned,
        2 => HandleMode::Mirrored,
        _ => return None,
    })
}

/// A polyline from the proven flattener and its measured deviation.
#[derive(Clone, Debug)]
pub struct Flattened {
    /// The vertices.
    pub points: Vec<DVec2>,
    /// The largest distance from the spline to the polyline, measured by
    /// [`draw::deviation`] (never above the tolerance).
    pub deviation: f64,
}

/// A clamped cubic B-spline's control points, weights and knots (the NURBS form; every
/// weight 1 is the plain B-spline).
#[derive(Clone, Debug)]
struct Rational {
    control: Vec<DVec2>,
    weights: Vec<f64>,
    knots: Vec<f64>,
}

impl Rational {
    /// Clamped uniform knots for `control`.
    fn clamped(control: Vec<DVec2>) -> Result<Rational, String> {
        let b = BSpline::clamped(DEGREE, control).map_err(|e| e.to_string())?;
        Ok(Rational {
            weights: vec![1.0; b.control().len()],
            knots: b.knots().to_vec(),
            control: b.control().to_vec(),
        })
    }

    fn is_polynomial(&self) -> bool {
        self.weights.iter().all(|&w| w == 1.0)
    }

    /// The curve: a B-spline while every weight is 1 (the polynomial flattener and
    /// arc length), a NURBS otherwise.
    fn curve(&self) -> Result<Drawn, String> {
        if self.weights.len() != self.control.len() {
            return Err(format!(
                "{} weights for {} control points: one weight per point",
                self.weights.len(),
                self.control.len()
            ));
        }
        if self.is_polynomial() {
            BSpline::new(DEGREE, self.control.clone(), self.knots.clone()).map(Drawn::BSpline)
        } else {
            Nurbs::new(
                DEGREE,
                self.control.clone(),
                self.weights.clone(),
                self.knots.clone(),
            )
            .map(Drawn::Nurbs)
        }
        .map_err(|e| e.to_string())
    }

    /// The same with a knot inserted at `u` (Boehm's algorithm on the weighted points):
    /// one more control point, the same curve.
    fn with_knot(&self, u: f64) -> Result<Rational, String> {
        let h = self
            .control
            .iter()
            .zip(&self.weights)
            .map(|(&p, &w)| Homogeneous::new(p, w))
            .collect();
        let mut b = BSpline::new(DEGREE, h, self.knots.clone()).map_err(|e| e.to_string())?;
        b.insert_knot(u).map_err(|e| e.to_string())?;
        Ok(Rational {
            control: b.control().iter().map(|h| h.project()).collect(),
            weights: b.control().iter().map(|h| h.w).collect(),
            knots: b.knots().to_vec(),
        })
    }
}

/// The curve being drawn, whatever the kind.
#[derive(Clone, Debug)]
enum Drawn {
    Spline(BezierSpline<DVec2>),
    BSpline(BSpline<DVec2>),
    Nurbs(Nurbs<DVec2>),
}

/// The curve by arc length.
#[derive(Clone, Debug)]
enum ByLength {
    Spline(ArcLengthParam<BezierSpline<DVec2>>),
    BSpline(ArcLengthParam<BSpline<DVec2>>),
    Nurbs(ArcLengthParam<Nurbs<DVec2>>),
}

impl ByLength {
    fn new(drawn: Drawn) -> ByLength {
        match drawn {
            Drawn::Spline(c) => ByLength::Spline(ArcLengthParam::new(c, LENGTH_ACCURACY)),
            Drawn::BSpline(c) => ByLength::BSpline(ArcLengthParam::new(c, LENGTH_ACCURACY)),
            Drawn::Nurbs(c) => ByLength::Nurbs(ArcLengthParam::new(c, LENGTH_ACCURACY)),
        }
    }

    fn length(&self) -> f64 {
        match self {
            ByLength::Spline(p) => p.length(),
            ByLength::BSpline(p) => p.length(),
            ByLength::Nurbs(p) => p.length(),
        }
    }

    /// The point at arc length `s` from the start.
    fn at(&self, s: f64) -> DVec2 {
        match self {
            ByLength::Spline(p) => p.eval(s),
            ByLength::BSpline(p) => p.eval(s),
            ByLength::Nurbs(p) => p.eval(s),
        }
    }
}

fn flatten_measured<C: Flatten<Point = DVec2>>(curve: &C, tolerance: f64) -> Flattened {
    let polyline: Polyline<DVec2> = draw::flatten(curve, tolerance);
    let deviation = draw::deviation(curve, &polyline).distance;
    Flattened {
        points: polyline.points,
        deviation,
    }
}

fn equal_u<C: Curve<Point = DVec2>>(curve: &C, n: usize) -> Vec<DVec2> {
    let (t0, t1) = curve.domain();
    (0..=n)
        .map(|i| curve.eval(t0 + (t1 - t0) * i as f64 / n as f64))
        .collect()
}

/// Whether `p` is within [`JOINT_SPACING`] of one of `points`.
fn too_close(mut points: impl Iterator<Item = DVec2>, p: DVec2) -> bool {
    points.any(|q| q.distance(p) < JOINT_SPACING)
}

fn centripetal(points: &[DVec2]) -> Result<BezierSpline<DVec2>, String> {
    catmull_rom(points, Parameterization::Centripetal, EndCondition::Clamped).map_err(|e| e.to_string())
}

/// The editor: a curve of one of three kinds, how Bezier handles move, and a track of
/// progress along the curve.
#[derive(Clone, Debug)]
pub struct Editor {
    kind: CurveKind,
    spline: BezierSpline<DVec2>,
    mode: HandleMode,
    /// The Catmull-Rom spline's points and the spline through them.
    through: Vec<DVec2>,
    through_spline: BezierSpline<DVec2>,
    rational: Rational,
    keys: Vec<(f64, f64)>,
    key_mode: KeyMode,
    track: Track<f64>,
    /// The curve by arc length, built on first use after an edit.
    by_length: Option<ByLength>,
}

impl Default for Editor {
    fn default() -> Self {
        Editor::new()
    }
}

impl Editor {
    /// The starting scene: an S-shaped Bezier spline of two segments in an 800 × 500
    /// canvas (y down), C1 at its joint, and four keys easing a marker along it over four
    /// seconds; the Catmull-Rom points and the B-spline's control points trace a similar
    /// S.
    pub fn new() -> Editor {
        let v = |p: &[(f64, f64)]| p.iter().map(|&(x, y)| DVec2::new(x, y)).collect::<Vec<_>>();
        let points = v(&[
            (90.0, 380.0),
            (160.0, 90.0),
            (330.0, 80.0),
            (400.0, 250.0),
            (470.0, 420.0),
            (640.0, 430.0),
            (710.0, 120.0),
        ]);
        let spline = BezierSpline::from_points(&points).expect("seven finite points");
        let through = v(&[
            (90.0, 380.0),
            (230.0, 160.0),
            (400.0, 250.0),
            (560.0, 390.0),
            (710.0, 120.0),
        ]);
        let through_spline = centripetal(&through).expect("distinct points");
        let control = v(&[
            (90.0, 380.0),
            (140.0, 100.0),
            (320.0, 90.0),
            (400.0, 250.0),
            (480.0, 420.0),
            (660.0, 430.0),
            (710.0, 120.0),
        ]);
        let rational = Rational::clamped(control).expect("seven finite points");
        let keys = vec![(0.0, 0.0), (1.2, 0.35), (2.6, 0.55), (4.0, 1.0)];
        let key_mode = KeyMode::Bezier;
        let track = build_track(&keys, key_mode).expect("sorted finite keys");
        Editor {
            kind: CurveKind::Bezier,
            spline,
            mode: HandleMode::Aligned,
            through,
            through_spline,
            rational,
            keys,
            key_mode,
            track,
            by_length: None,
        }
    }

    /// The kind of curve the points define.
    pub fn kind(&self) -> CurveKind {
        self.kind
    }

    /// Switches to drawing and editing `kind` (each kind keeps its own points).
    pub fn set_kind(&mut self, kind: CurveKind) {
        self.kind = kind;
        self.by_length = None;
    }

    fn drawn(&self) -> Drawn {
        match self.kind {
            CurveKind::Bezier => Drawn::Spline(self.spline.clone()),
            CurveKind::CatmullRom => Drawn::Spline(self.through_spline.clone()),
            CurveKind::Nurbs => self
                .rational
                .curve()
                .expect("the control points and weights were checked when they were set"),
        }
    }

    /// The weights of the B-spline's control points (all 1 for the other kinds).
    pub fn weights(&self) -> Vec<f64> {
        match self.kind {
            CurveKind::Nurbs => self.rational.weights.clone(),
            _ => vec![1.0; self.points().len()],
        }
    }

    /// Sets the weight of the B-spline's control point `index` (a weight other than 1
    /// makes it a NURBS: the curve is pulled towards a point of larger weight).
    ///
    /// # Errors
    /// For the other kinds, an index past the last point, or the library's message for
    /// a weight that is not a positive finite number; nothing changes then.
    pub fn set_weight(&mut self, index: usize, weight: f64) -> Result<(), String> {
        if self.kind != CurveKind::Nurbs {
            return Err("only the B-spline's control points have weights".into());
        }
        let mut rational = self.rational.clone();
        let count = rational.weights.len();
        let Some(w) = rational.weights.get_mut(index) else {
            return Err(format!("no control point {index}: the B-spline has {count}"));
        };
        *w = weight;
        rational.curve()?;
        self.rational = rational;
        self.by_length = None;
        Ok(())
    }

    /// The points the user drags: for a Bezier spline its control points `P0, H, H, P1,
    /// …` (3n + 1 for n segments), for Catmull-Rom the points it passes through, for the
    /// B-spline its control points.
    pub fn points(&self) -> Vec<DVec2> {
        match self.kind {
            CurveKind::Bezier => self.spline.points(),
            CurveKind::CatmullRom => self.through.clone(),
            CurveKind::Nurbs => self.rational.control.clone(),
        }
    }

    /// The handle mode drags use.
    pub fn mode(&self) -> HandleMode {
        self.mode
    }

    /// Sets the handle mode; `Aligned` and `Mirrored` first make every inner joint that
    /// is not G1 or C1 already so (the library's `make_g1` / `make_c1`; a joint that is
    /// keeps its handles to the bit), so the spline has the continuity the mode keeps
    /// from then on.
    pub fn set_mode(&mut self, mode: HandleMode) {
        self.mode = mode;
        let report = self.spline.continuity_report(CONTINUITY_TOLERANCE);
        for joint in report {
            let j = joint.joint;
            let made = match mode {
                HandleMode::Aligned if !joint.g1 => self.spline.make_g1(j),
                HandleMode::Mirrored if !joint.c1 => self.spline.make_c1(j),
                _ => Ok(()),
            };
            made.expect("the report names inner joints 1..n");
        }
        self.by_length = None;
    }

    /// Drags point `index` of [`points`](Editor::points) to `to`. On a Bezier spline a
    /// joint carries its handles and a handle moves as the mode says (the opposite
    /// handle rotates with it for `Aligned`, mirrors it for `Mirrored`); a Catmull-Rom
    /// point or a B-spline control point moves alone and the curve follows.
    ///
    /// # Errors
    /// For an index past the last point or a point that would land beyond
    /// [`COORDINATE_LIMIT`], or the library's message for a non-finite target or a
    /// Catmull-Rom point on its neighbour; nothing changes then.
    pub fn drag(&mut self, index: usize, to: DVec2) -> Result<(), String> {
        let count = self.points().len();
        if index >= count {
            return Err(format!("no control point {index}: the curve has {count}"));
        }
        if !to.is_finite() {
            return Err(format!("point {index} cannot move to a non-finite position"));
        }
        match self.kind {
            CurveKind::Bezier => {
                let mut spline = self.spline.clone();
                let done = match index % 3 {
                    0 => spline.move_joint(index / 3, to),
                    1 => spline.move_handle(index / 3, Side::Out, to, self.mode),
                    _ => spline.move_handle(index / 3 + 1, Side::In, to, self.mode),
                };
                done.map_err(|e| e.to_string())?;
                // (A joint carries its handles, and a mirrored handle can land further.)
                check_bounds(&spline.points())?;
                self.spline = spline;
            }
            CurveKind::CatmullRom => {
                let mut through = self.through.clone();
                through[index] = to;
                check_bounds(&through)?;
                self.through_spline = centripetal(&through)?;
                self.through = through;
            }
            CurveKind::Nurbs => {
                let mut rational = self.rational.clone();
                rational.control[index] = to;
                check_bounds(&rational.control)?;
                rational.curve()?;
                self.rational = rational;
            }
        }
        self.by_length = None;
        Ok(())
    }

    /// Adds a point where the curve is nearest to `at`, and returns its index: a Bezier
    /// spline is split there (the shape does not change), a Catmull-Rom spline takes
    /// the curve's point there as a new point to pass through (the curve changes only
    /// near it), a B-spline takes a knot there (Boehm's insertion: one more control
    /// point, the same curve).
    ///
    /// # Errors
    /// When `at` is not finite or the nearest point is within [`JOINT_SPACING`] of an
    /// existing joint or point (a split there would leave a piece too short to drag).
    pub fn insert_joint_near(&mut self, at: DVec2) -> Result<usize, String> {
        if !at.is_finite() {
            return Err("the point to split at is not finite".into());
        }
        let added = match self.kind {
            CurveKind::Bezier => {
                let near = self.spline.nearest(at);
                let joints = (0..=self.spline.len()).filter_map(|j| self.spline.joint(j));
                if too_close(joints, near.point) {
                    return Err("the nearest point of the curve is a joint already".into());
                }
                self.spline
                    .insert_joint(near.t)
                    .ok_or_else(|| "the nearest point of the curve is a joint already".to_string())?
                    * 3
            }
            CurveKind::CatmullRom => {
                let near = self.through_spline.nearest(at);
                if too_close(self.through.iter().copied(), near.point) {
                    return Err("the nearest point of the curve is one of its points already".into());
                }
                // Segment i runs from point i to point i + 1.
                let (segment, _) = self.through_spline.locate(near.t);
                let mut through = self.through.clone();
                through.insert(segment + 1, near.point);
                self.through_spline = centripetal(&through)?;
                self.through = through;
                segment + 1
            }
            CurveKind::Nurbs => {
                let curve = self.rational.curve()?;
                let near = match &curve {
                    Drawn::BSpline(c) => c.nearest(at),
                    Drawn::Nurbs(c) => c.nearest(at),
                    Drawn::Spline(_) => unreachable!("a B-spline draws as a B-spline or a NURBS"),
                };
                let rational = self.rational.with_knot(near.t)?;
                // Boehm's insertion keeps the points before the knot's span and replaces
                // the next p by p + 1: the first point that differs is where it added one.
                let index = rational
                    .control
                    .iter()
                    .zip(&self.rational.control)
                    .take_while(|(a, b)| a == b)
                    .count();
                self.rational = rational;
                index
            }
        };
        self.by_length = None;
        Ok(added)
    }

    /// Removes point `index` of [`points`](Editor::points): an inner joint of a Bezier
    /// spline merges its two segments into one cubic with the same ends and end
    /// tangents; a Catmull-Rom point is no longer passed through; a B-spline control
    /// point goes with one knot (the curve is rebuilt on clamped uniform knots).
    ///
    /// # Errors
    /// The library's message for an index that is not an inner joint of a Bezier spline,
    /// past the last point, or that would leave too few points (2 for Catmull-Rom, 4
    /// for the cubic B-spline).
    pub fn remove_point(&mut self, index: usize) -> Result<(), String> {
        let count = self.points().len();
        if index >= count {
            return Err(format!("no control point {index}: the curve has {count}"));
        }
        match self.kind {
            CurveKind::Bezier => {
                if !index.is_multiple_of(3) {
                    return Err("only a joint can be removed from a Bezier spline".into());
                }
                self.spline.remove_joint(index / 3).map_err(|e| e.to_string())?;
            }
            CurveKind::CatmullRom => {
                let mut through = self.through.clone();
                through.remove(index);
                self.through_spline = centripetal(&through)?;
                self.through = through;
            }
            CurveKind::Nurbs => {
                let mut control = self.rational.control.clone();
                let mut weights = self.rational.weights.clone();
                control.remove(index);
                weights.remove(index);
                let mut rational = Rational::clamped(control)?;
                rational.weights = weights;
                rational.curve()?;
                self.rational = rational;
            }
        }
        self.by_length = None;
        Ok(())
    }

    /// The strongest continuity of each inner joint, as the library labels it (`C2`,
    /// `C1`, `G2`, `G1`, `C0` or `none`): the Bezier spline's joints, the Catmull-Rom
    /// spline's points, the B-spline's inner knots (of its Bezier pieces). Empty for a
    /// NURBS, whose joints are smooth in homogeneous space rather than in the plane.
    pub fn continuity(&self) -> Vec<&'static str> {
        let labels =
            |report: Vec<inbetween::spline::JointContinuity<f64>>| report.iter().map(|c| c.label()).collect();
        match self.drawn() {
            Drawn::Spline(s) => labels(s.continuity_report(CONTINUITY_TOLERANCE)),
            Drawn::BSpline(b) => labels(b.to_bezier().continuity_report(CONTINUITY_TOLERANCE)),
            Drawn::Nurbs(_) => Vec::new(),
        }
    }

    /// The curve flattened within `tolerance` by the proven adaptive flattener, with
    /// the deviation measured.
    ///
    /// # Errors
    /// When the tolerance is not a positive finite number.
    pub fn flatten(&self, tolerance: f64) -> Result<Flattened, String> {
        if !(tolerance > 0.0 && tolerance.is_finite()) {
            return Err(format!(
                "the tolerance must be a positive number, not {tolerance}"
            ));
        }
        Ok(match self.drawn() {
            Drawn::Spline(c) => flatten_measured(&c, tolerance),
            Drawn::BSpline(c) => flatten_measured(&c, tolerance),
            Drawn::Nurbs(c) => flatten_measured(&c, tolerance),
        })
    }

    fn by_length(&mut self) -> &ByLength {
        if self.by_length.is_none() {
            self.by_length = Some(ByLength::new(self.drawn()));
        }
        self.by_length.as_ref().expect("just built")
    }

    /// The curve's arc length.
    pub fn length(&mut self) -> f64 {
        self.by_length().length()
    }

    /// `n + 1` dots along the curve: at equal steps of arc length (`equal_length`) or
    /// of the parameter, the course's comparison of the two.
    pub fn dots(&mut self, n: usize, equal_length: bool) -> Vec<DVec2> {
        let n = n.max(1);
        if equal_length {
            let path = self.by_length();
            let length = path.length();
            (0..=n).map(|i| path.at(length * i as f64 / n as f64)).collect()
        } else {
            match self.drawn() {
                Drawn::Spline(c) => equal_u(&c, n),
                Drawn::BSpline(c) => equal_u(&c, n),
                Drawn::Nurbs(c) => equal_u(&c, n),
            }
        }
    }

    /// The keys `(time, progress)`.
    pub fn keys(&self) -> &[(f64, f64)] {
        &self.keys
    }

    /// The interpolation the keys take.
    pub fn key_mode(&self) -> KeyMode {
        self.key_mode
    }

    /// Gives every key the interpolation `mode`.
    pub fn set_key_mode(&mut self, mode: KeyMode) {
        self.key_mode = mode;
        self.track = build_track(&self.keys, mode).expect("the keys were valid already");
    }

    /// Moves key `index` to `(time, value)`.
    ///
    /// # Errors
    /// The library's message when the key would pass a neighbour or a number is not
    /// finite (the track is unchanged then), or for an index past the last key.
    pub fn move_key(&mut self, index: usize, time: f64, value: f64) -> Result<(), String> {
        if index >= self.keys.len() {
            return Err(format!("no key {index}: the track has {}", self.keys.len()));
        }
        let mut keys = self.keys.clone();
        keys[index] = (time, value);
        self.track = build_track(&keys, self.key_mode)?;
        self.keys = keys;
        Ok(())
    }

    /// Inserts a key at `time` on the current curve (its value the track's there), and
    /// returns its index.
    ///
    /// # Errors
    /// When `time` is not strictly inside the keys' span or is already a key's time.
    pub fn insert_key(&mut self, time: f64) -> Result<usize, String> {
        if !time.is_finite() {
            return Err("the key time is not finite".into());
        }
        let i = self.keys.partition_point(|&(t, _)| t < time);
        if i == 0 || i == self.keys.len() || self.keys[i].0 == time {
            return Err(format!(
                "a key can be inserted only strictly between two keys' times, not at {time}"
            ));
        }
        let mut keys = self.keys.clone();
        keys.insert(i, (time, self.track.sample(time)));
        self.track = build_track(&keys, self.key_mode)?;
        self.keys = keys;
        Ok(i)
    }

    /// Removes key `index`.
    ///
    /// # Errors
    /// For an index past the last key, or when only two keys are left.
    pub fn remove_key(&mut self, index: usize) -> Result<(), String> {
        if index >= self.keys.len() {
            return Err(format!("no key {index}: the track has {}", self.keys.len()));
        }
        if self.keys.len() <= 2 {
            return Err("a track needs at least two keys".into());
        }
        let mut keys = self.keys.clone();
        keys.remove(index);
        self.track = build_track(&keys, self.key_mode)?;
        self.keys = keys;
        Ok(())
    }

    /// The track sampled at `n + 1` equal steps over its keys' span: `(time, progress)`.
    pub fn sample_track(&self, n: usize) -> Vec<(f64, f64)> {
        let n = n.max(1);
        let (t0, t1) = self.track.span();
        let mut cursor = self.track.cursor();
        (0..=n)
            .map(|i| {
                let t = t0 + (t1 - t0) * i as f64 / n as f64;
                (t, cursor.sample(t))
            })
            .collect()
    }

    /// The track's value at `time`: the progress along the spline, not clamped (a
    /// Catmull-Rom track may overshoot past 0 or 1 between keys).
    pub fn track_value(&self, time: f64) -> f64 {
        self.track.sample(time)
    }

    /// The marker at `time`: the point at the fraction `track(time)` of the curve's arc
    /// length (clamped to the curve where the track overshoots).
    pub fn marker(&mut self, time: f64) -> DVec2 {
        let progress = self.track_value(time);
        let progress = if progress.is_finite() {
            progress.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let path = self.by_length();
        path.at(path.length() * progress)
    }

    /// The Bezier spline (whichever kind is shown).
    pub fn spline(&self) -> &Spline<CubicBez<DVec2>> {
        &self.spline
    }

    /// The curve in the format the `inbetween` command reads, every number written so
    /// it reads back to the same `f64`: a `spline` with its knots, a centripetal
    /// `catmull_rom`, or a cubic `nurbs` with its weights and knots.
    ///
    /// ```
    /// let e = inbetween_web::editor::Editor::new();
    /// assert!(e.to_json().starts_with(r#"{"type": "spline", "points": [[90, 380], [160, 90]"#));
    /// ```
    pub fn to_json(&self) -> String {
        let numbers = |v: &[f64]| v.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(", ");
        let points = self
            .points()
            .iter()
            .map(|p| format!("[{}, {}]", p.x, p.y))
            .collect::<Vec<_>>()
            .join(", ");
        match self.kind {
            CurveKind::Bezier => format!(
                r#"{{"type": "spline", "points": [{points}], "knots": [{}]}}"#,
                numbers(self.spline.knots())
            ),
            CurveKind::CatmullRom => {
                format!(
                    r#"{{"type": "catmull_rom", "points": [{points}], "parameterization": "centripetal"}}"#
                )
            }
            CurveKind::Nurbs => format!(
                r#"{{"type": "nurbs", "degree": {DEGREE}, "points": [{points}], "weights": [{}], "knots": [{}]}}"#,
                numbers(&self.rational.weights),
                numbers(&self.rational.knots)
            ),
        }
    }

    /// The curve as SVG path data (canvas pixels, y down, as SVG's own coordinates):
    /// exact cubic pieces `M P0 C H H P1 C …` for the polynomial curves, and for a NURBS
    /// (which SVG cannot draw exactly) the flattener's polyline within 0.01 px.
    pub fn to_svg_path(&self) -> String {
        let cubics: Vec<[DVec2; 4]> = match self.drawn() {
            Drawn::Spline(s) => s.segments().iter().map(|c| [c.p0, c.p1, c.p2, c.p3]).collect(),
            Drawn::BSpline(b) => b
                .to_bezier()
                .segments()
                .iter()
                .map(|c| {
                    let p = c.points();
                    [p[0], p[1], p[2], p[3]]
                })
                .collect(),
            Drawn::Nurbs(c) => {
                let line: Polyline<DVec2> = draw::flatten(&c, 0.01);
                let p = &line.points;
                let mut d = format!("M {} {}", p[0].x, p[0].y);
                for q in &p[1..] {
                    d.push_str(&format!(" L {} {}", q.x, q.y));
                }
                return d;
            }
        };
        let mut d = format!("M {} {}", cubics[0][0].x, cubics[0][0].y);
        for [_, a, b, c] in cubics {
            d.push_str(&format!(" C {} {} {} {} {} {}", a.x, a.y, b.x, b.y, c.x, c.y));
        }
        d
    }

    /// Replaces the curve of `kind` and shows it: a Bezier spline through `points` (`P0,
    /// H, H, P1, …`) at `knots` (one per joint; `None`: `0, 1, …, n`), keeping the
    /// handle mode without applying it (a loaded corner stays a corner until the mode is
    /// chosen again); a centripetal Catmull-Rom spline through `points`; or a cubic
    /// B-spline of the control `points` with `weights` (`None`: all 1) and `knots`
    /// (`None`: clamped uniform).
    ///
    /// # Errors
    /// For a point beyond [`COORDINATE_LIMIT`]; the library's message for too few
    /// points, a count other than 3n + 1 (Bezier), a
    /// non-finite point, coincident Catmull-Rom points, weights or knots of the wrong
    /// count, not positive, not increasing or not finite; nothing changes then.
    pub fn load(
        &mut self,
        kind: CurveKind,
        points: &[DVec2],
        weights: Option<&[f64]>,
        knots: Option<&[f64]>,
    ) -> Result<(), String> {
        check_bounds(points)?;
        match kind {
            CurveKind::Bezier => {
                if weights.is_some() {
                    return Err("a Bezier spline has no weights".into());
                }
                let spline = BezierSpline::from_points(points).map_err(|e| e.to_string())?;
                self.spline = match knots {
                    Some(knots) => Spline::with_knots(spline.segments().to_vec(), knots.to_vec())
                        .map_err(|e| e.to_string())?,
                    None => spline,
                };
            }
            CurveKind::CatmullRom => {
                if weights.is_some() || knots.is_some() {
                    return Err(
                        "a Catmull-Rom spline takes its knots from its points, and has no weights".into(),
                    );
                }
                self.through_spline = centripetal(points)?;
                self.through = points.to_vec();
            }
            CurveKind::Nurbs => {
                let mut rational = Rational::clamped(points.to_vec())?;
                if let Some(w) = weights {
                    rational.weights = w.to_vec();
                }
                if let Some(k) = knots {
                    rational.knots = k.to_vec();
                }
                rational.curve()?;
                self.rational = rational;
            }
        }
        self.kind = kind;
        self.by_length = None;
        Ok(())
    }
}

fn build_track(keys: &[(f64, f64)], mode: KeyMode) -> Result<Track<f64>, String> {
    Track::new(keys.iter().map(|&(t, v)| mode.key(t, v)).collect()).map_err(|e| e.to_string())
}
