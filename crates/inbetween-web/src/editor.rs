//! The editor's state and edits, in plain Rust (the C ABI of [`crate::ffi`] only moves
//! numbers in and out): a Bezier spline edited by dragging its joints and handles, and
//! a keyframe track that sets how far along the spline a marker has travelled at each
//! time.

use glam::DVec2;
use inbetween::draw::{self, Polyline};
use inbetween::measure::{ArcLengthParam, Nearest};
use inbetween::spline::{BezierSpline, HandleMode, Side, Spline};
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

/// The editor: a spline, how its handles move, and a track of progress along it.
#[derive(Clone, Debug)]
pub struct Editor {
    spline: BezierSpline<DVec2>,
    mode: HandleMode,
    keys: Vec<(f64, f64)>,
    key_mode: KeyMode,
    track: Track<f64>,
    /// The spline by arc length, built on first use after an edit.
    by_length: Option<ArcLengthParam<BezierSpline<DVec2>>>,
}

impl Default for Editor {
    fn default() -> Self {
        Editor::new()
    }
}

impl Editor {
    /// The starting scene: an S-shaped spline of two segments in an 800 × 500 canvas
    /// (y down), G1 at its joint, and four keys easing a marker along it over four
    /// seconds.
    pub fn new() -> Editor {
        let points = [
            (90.0, 380.0),
            (160.0, 90.0),
            (330.0, 80.0),
            (400.0, 250.0),
            (470.0, 420.0),
            (640.0, 430.0),
            (710.0, 120.0),
        ]
        .map(|(x, y)| DVec2::new(x, y));
        let spline = BezierSpline::from_points(&points).expect("seven finite points");
        let keys = vec![(0.0, 0.0), (1.2, 0.35), (2.6, 0.55), (4.0, 1.0)];
        let key_mode = KeyMode::Bezier;
        let track = build_track(&keys, key_mode).expect("sorted finite keys");
        Editor {
            spline,
            mode: HandleMode::Aligned,
            keys,
            key_mode,
            track,
            by_length: None,
        }
    }

    /// The control points `P0, H, H, P1, H, H, P2, …` (3n + 1 for n segments).
    pub fn points(&self) -> Vec<DVec2> {
        self.spline.points()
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

    /// Drags control point `index` of [`points`](Editor::points) to `to`: a joint
    /// carries its handles; a handle moves as the mode says (the opposite handle rotates
    /// with it for `Aligned`, mirrors it for `Mirrored`).
    ///
    /// # Errors
    /// The library's message for an index past the last point or a non-finite target;
    /// the spline is unchanged then.
    pub fn drag(&mut self, index: usize, to: DVec2) -> Result<(), String> {
        let count = 3 * self.spline.len() + 1;
        if index >= count {
            return Err(format!("no control point {index}: the spline has {count}"));
        }
        let done = match index % 3 {
            0 => self.spline.move_joint(index / 3, to),
            1 => self.spline.move_handle(index / 3, Side::Out, to, self.mode),
            _ => self.spline.move_handle(index / 3 + 1, Side::In, to, self.mode),
        };
        done.map_err(|e| e.to_string())?;
        self.by_length = None;
        Ok(())
    }

    /// Splits the segment nearest to `at` at its nearest point (the shape does not
    /// change), returning the new joint's index.
    ///
    /// # Errors
    /// When `at` is not finite or the nearest point is within [`JOINT_SPACING`] of an
    /// existing joint (a split there would leave a segment too short to drag).
    pub fn insert_joint_near(&mut self, at: DVec2) -> Result<usize, String> {
        if !at.is_finite() {
            return Err("the point to split at is not finite".into());
        }
        let near = self.spline.nearest(at);
        let joints = (0..=self.spline.len()).filter_map(|j| self.spline.joint(j));
        if joints.into_iter().any(|j| j.distance(near.point) < JOINT_SPACING) {
            return Err("the nearest point of the curve is a joint already".into());
        }
        let joint = self
            .spline
            .insert_joint(near.t)
            .ok_or_else(|| "the nearest point of the curve is a joint already".to_string())?;
        self.by_length = None;
        Ok(joint)
    }

    /// Removes inner joint `j`, merging its two segments into one cubic with the same
    /// ends and end tangents.
    ///
    /// # Errors
    /// The library's message unless `1 ≤ j ≤ n - 1`.
    pub fn remove_joint(&mut self, j: usize) -> Result<(), String> {
        self.spline.remove_joint(j).map_err(|e| e.to_string())?;
        self.by_length = None;
        Ok(())
    }

    /// The strongest continuity of each inner joint, as the library labels it (`C2`,
    /// `C1`, `G2`, `G1`, `C0` or `none`).
    pub fn continuity(&self) -> Vec<&'static str> {
        self.spline
            .continuity_report(CONTINUITY_TOLERANCE)
            .iter()
            .map(|c| c.label())
            .collect()
    }

    /// The spline flattened within `tolerance` by the proven adaptive flattener, with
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
        let polyline: Polyline<DVec2> = draw::flatten(&self.spline, tolerance);
        let deviation = draw::deviation(&self.spline, &polyline).distance;
        Ok(Flattened {
            points: polyline.points,
            deviation,
        })
    }

    fn by_length(&mut self) -> &ArcLengthParam<BezierSpline<DVec2>> {
        self.by_length
            .get_or_insert_with(|| ArcLengthParam::new(self.spline.clone(), LENGTH_ACCURACY))
    }

    /// The spline's arc length.
    pub fn length(&mut self) -> f64 {
        self.by_length().length()
    }

    /// `n + 1` dots along the spline: at equal steps of arc length (`equal_length`) or
    /// of the parameter, the course's comparison of the two.
    pub fn dots(&mut self, n: usize, equal_length: bool) -> Vec<DVec2> {
        let n = n.max(1);
        if equal_length {
            let path = self.by_length();
            let length = path.length();
            (0..=n).map(|i| path.eval(length * i as f64 / n as f64)).collect()
        } else {
            let (t0, t1) = self.spline.domain();
            (0..=n)
                .map(|i| self.spline.eval(t0 + (t1 - t0) * i as f64 / n as f64))
                .collect()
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

    /// The marker at `time`: the point at the fraction `track(time)` of the spline's arc
    /// length (clamped to the spline where the track overshoots).
    pub fn marker(&mut self, time: f64) -> DVec2 {
        let progress = self.track_value(time);
        let progress = if progress.is_finite() {
            progress.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let path = self.by_length();
        path.eval(path.length() * progress)
    }

    /// The spline itself.
    pub fn spline(&self) -> &Spline<CubicBez<DVec2>> {
        &self.spline
    }

    /// The spline in the curve format the `inbetween` command reads (a `spline` entry
    /// with its knots), every number written so it reads back to the same `f64`.
    ///
    /// ```
    /// let e = inbetween_web::editor::Editor::new();
    /// assert!(e.to_json().starts_with(r#"{"type": "spline", "points": [[90, 380], [160, 90]"#));
    /// ```
    pub fn to_json(&self) -> String {
        let number = |x: f64| format!("{x}");
        let points: Vec<String> = self
            .points()
            .iter()
            .map(|p| format!("[{}, {}]", number(p.x), number(p.y)))
            .collect();
        let knots: Vec<String> = self.spline.knots().iter().map(|&k| number(k)).collect();
        format!(
            r#"{{"type": "spline", "points": [{}], "knots": [{}]}}"#,
            points.join(", "),
            knots.join(", ")
        )
    }

    /// The spline as SVG path data, exactly: `M P0 C H H P1 C …` (canvas pixels, y down,
    /// as SVG's own coordinates).
    pub fn to_svg_path(&self) -> String {
        let p = self.points();
        let mut d = format!("M {} {}", p[0].x, p[0].y);
        for s in p[1..].chunks(3) {
            d.push_str(&format!(
                " C {} {} {} {} {} {}",
                s[0].x, s[0].y, s[1].x, s[1].y, s[2].x, s[2].y
            ));
        }
        d
    }

    /// Replaces the spline by one through `points` (`P0, H, H, P1, …`) at `knots` (one
    /// per joint, increasing; `None`: `0, 1, …, n`), keeping the handle mode without
    /// applying it (a loaded corner stays a corner until the mode is chosen again).
    ///
    /// # Errors
    /// The library's message for fewer than 4 points, a count other than 3n + 1, a
    /// non-finite point, or knots of the wrong count, not increasing or not finite; the
    /// spline is unchanged then.
    pub fn load(&mut self, points: &[DVec2], knots: Option<&[f64]>) -> Result<(), String> {
        let spline = BezierSpline::from_points(points).map_err(|e| e.to_string())?;
        let spline = match knots {
            Some(knots) => {
                Spline::with_knots(spline.segments().to_vec(), knots.to_vec()).map_err(|e| e.to_string())?
            }
            None => spline,
        };
        self.spline = spline;
        self.by_length = None;
        Ok(())
    }
}

fn build_track(keys: &[(f64, f64)], mode: KeyMode) -> Result<Track<f64>, String> {
    Track::new(keys.iter().map(|&(t, v)| mode.key(t, v)).collect()).map_err(|e| e.to_string())
}
