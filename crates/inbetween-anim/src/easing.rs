//! Easing functions: maps of normalised time `x ∈ [0, 1]` to progress, as CSS, three.js
//! and Robert Penner's library define them.
//!
//! * [`CubicBezier`]: CSS `cubic-bezier(x1, y1, x2, y2)` and its keywords (`ease`,
//!   `ease-in`, `ease-out`, `ease-in-out`, `linear`), solved exactly (safeguarded Newton
//!   on `x(u) = x`, to 1e-14);
//! * [`Steps`]: CSS `steps(n, jump-start | jump-end | jump-none | jump-both)`;
//! * [`LinearStops`]: CSS `linear(...)` with optional stop positions;
//! * [`Penner`]: the sine, quad, cubic, quart, quint, expo, circ, back, elastic and
//!   bounce families, each in, out and in-out.
//!
//! [`Easing`] gathers them, so a track segment can carry any of them.

use crate::error::{Error, Result};

/// One easing function.
#[derive(Clone, Debug, PartialEq)]
pub enum Easing {
    /// Progress equals time.
    Linear,
    /// CSS `cubic-bezier`.
    CubicBezier(CubicBezier),
    /// CSS `steps`.
    Steps(Steps),
    /// CSS `linear()` with stops.
    LinearStops(LinearStops),
    /// A Penner easing.
    Penner(Penner),
}

impl Easing {
    /// The progress at normalised time `x` (values outside `[0, 1]` extend each function
    /// as CSS does: `cubic-bezier` and `linear()` linearly, `steps` clamp).
    pub fn eval(&self, x: f64) -> f64 {
        match self {
            Easing::Linear => x,
            Easing::CubicBezier(c) => c.eval(x),
            Easing::Steps(s) => s.eval(x),
            Easing::LinearStops(l) => l.eval(x),
            Easing::Penner(p) => p.eval(x),
        }
    }

    /// Parses an easing as CSS writes it (`ease-in`, `cubic-bezier(0.3, 1.4, 0.6, 1)`,
    /// `steps(4, jump-end)`, `linear(0, 0.25 75%, 1)`) or a Penner name
    /// `<family>-<in|out|in-out>` (`cubic-in-out`, `bounce-out`, `elastic-in`).
    ///
    /// # Errors
    /// `EasingParameter` naming what could not be read, or the parameter out of range.
    ///
    /// ```
    /// use inbetween_anim::easing::Easing;
    /// let e = Easing::parse("cubic-bezier(0.42, 0, 0.58, 1)").unwrap();
    /// assert_eq!(e, Easing::parse("ease-in-out").unwrap());
    /// assert_eq!(Easing::parse("steps(2, start)").unwrap().eval(0.1), 0.5);
    /// assert!((Easing::parse("quad-in").unwrap().eval(0.5) - 0.25).abs() < 1e-15);
    /// ```
    pub fn parse(text: &str) -> Result<Easing> {
        let text = text.trim();
        let bad = |expected: &'static str| Error::EasingParameter {
            name: "easing",
            value: f64::NAN,
            expected,
        };
        if let Some(e) = Easing::keyword(text) {
            return Ok(e);
        }
        let args = |prefix: &str| -> Option<Vec<String>> {
            let rest = text
                .strip_prefix(prefix)?
                .trim_start()
                .strip_prefix('(')?
                .strip_suffix(')')?;
            Some(rest.split(',').map(|a| a.trim().to_string()).collect())
        };
        let number = |a: &str| a.parse::<f64>().map_err(|_| bad("numbers in the parentheses"));
        if let Some(a) = args("cubic-bezier") {
            if a.len() != 4 {
                return Err(bad("cubic-bezier(x1, y1, x2, y2)"));
            }
            let v = a.iter().map(|x| number(x)).collect::<Result<Vec<f64>>>()?;
            return Ok(Easing::CubicBezier(CubicBezier::new(v[0], v[1], v[2], v[3])?));
        }
        if let Some(a) = args("steps") {
            let count: u32 = a[0]
                .parse()
                .map_err(|_| bad("steps(n[, position]) with a whole n"))?;
            let position = match a.get(1) {
                None => StepPosition::JumpEnd,
                Some(p) => StepPosition::from_keyword(p)
                    .ok_or(bad("jump-start, jump-end, jump-none, jump-both, start or end"))?,
            };
            return Ok(Easing::Steps(Steps::new(count, position)?));
        }
        if let Some(a) = args("linear") {
            let mut stops = Vec::new();
            for stop in &a {
                let mut parts = stop.split_whitespace();
                let output = number(parts.next().ok_or(bad("linear(output [input%], ...)"))?)?;
                let inputs: Vec<&str> = parts.collect();
                if inputs.is_empty() {
                    stops.push((output, None));
                }
                for input in inputs {
                    let pct = input.strip_suffix('%').ok_or(bad("stop positions in percent"))?;
                    stops.push((output, Some(number(pct)? / 100.0)));
                }
            }
            return Ok(Easing::LinearStops(LinearStops::new(&stops)?));
        }
        let (family, mode) = if let Some(f) = text.strip_suffix("-in-out") {
            (f, PennerMode::InOut)
        } else if let Some(f) = text.strip_suffix("-out") {
            (f, PennerMode::Out)
        } else if let Some(f) = text.strip_suffix("-in") {
            (f, PennerMode::In)
        } else {
            return Err(bad("a CSS easing or <family>-<in|out|in-out>"));
        };
        use PennerFamily::*;
        let family = match family {
            "sine" => Sine,
            "quad" => Quad,
            "cubic" => Cubic,
            "quart" => Quart,
            "quint" => Quint,
            "expo" => Expo,
            "circ" => Circ,
            "back" => Back,
            "elastic" => Elastic,
            "bounce" => Bounce,
            _ => {
                return Err(bad(
                    "a Penner family: sine, quad, cubic, quart, quint, expo, circ, back, elastic, bounce",
                ));
            }
        };
        Ok(Easing::Penner(Penner { family, mode }))
    }

    /// A CSS keyword: `linear`, `ease`, `ease-in`, `ease-out`, `ease-in-out`,
    /// `step-start`, `step-end`; `None` for anything else.
    pub fn keyword(name: &str) -> Option<Easing> {
        Some(match name {
            "linear" => Easing::Linear,
            "ease" => Easing::CubicBezier(CubicBezier::EASE),
            "ease-in" => Easing::CubicBezier(CubicBezier::EASE_IN),
            "ease-out" => Easing::CubicBezier(CubicBezier::EASE_OUT),
            "ease-in-out" => Easing::CubicBezier(CubicBezier::EASE_IN_OUT),
            "step-start" => Easing::Steps(Steps {
                count: 1,
                position: StepPosition::JumpStart,
            }),
            "step-end" => Easing::Steps(Steps {
                count: 1,
                position: StepPosition::JumpEnd,
            }),
            _ => return None,
        })
    }
}

/// CSS `cubic-bezier(x1, y1, x2, y2)`: the cubic Bezier from `(0, 0)` to `(1, 1)` with
/// inner control points `(x1, y1)`, `(x2, y2)`, read as progress `y` against time `x`.
///
/// With `x1, x2 ∈ [0, 1]` the time `x(u) = 3x1 u(1-u)² + 3x2 u²(1-u) + u³` is
/// non-decreasing, so each time has one `u`; it is found by Newton's method kept inside a
/// bracket (bisection where a step would leave it or `x'` vanishes) to 1e-14 in `x`, and
/// the progress is `y(u)`. `y1`, `y2` may lie outside `[0, 1]` (overshoot). Outside
/// `[0, 1]` in time the curve continues along its end tangents, as CSS specifies.
///
/// ```
/// use inbetween_anim::easing::CubicBezier;
/// let ease = CubicBezier::EASE;
/// assert_eq!(ease.eval(0.0), 0.0);
/// assert_eq!(ease.eval(1.0), 1.0);
/// // The 40-digit reference value (tests/data/easing.json).
/// assert!((ease.eval(0.5) - 0.802403387584857).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicBezier {
    x1: f64,
    y1: f64,
    x2: f64,
    y2: f64,
}

impl CubicBezier {
    /// CSS `ease`: `cubic-bezier(0.25, 0.1, 0.25, 1)`.
    pub const EASE: CubicBezier = CubicBezier {
        x1: 0.25,
        y1: 0.1,
        x2: 0.25,
        y2: 1.0,
    };
    /// CSS `ease-in`: `cubic-bezier(0.42, 0, 1, 1)`.
    pub const EASE_IN: CubicBezier = CubicBezier {
        x1: 0.42,
        y1: 0.0,
        x2: 1.0,
        y2: 1.0,
    };
    /// CSS `ease-out`: `cubic-bezier(0, 0, 0.58, 1)`.
    pub const EASE_OUT: CubicBezier = CubicBezier {
        x1: 0.0,
        y1: 0.0,
        x2: 0.58,
        y2: 1.0,
    };
    /// CSS `ease-in-out`: `cubic-bezier(0.42, 0, 0.58, 1)`.
    pub const EASE_IN_OUT: CubicBezier = CubicBezier {
        x1: 0.42,
        y1: 0.0,
        x2: 0.58,
        y2: 1.0,
    };

    /// `cubic-bezier(x1, y1, x2, y2)`.
    ///
    /// # Errors
    /// `EasingParameter` when a value is not finite or `x1`, `x2` lie outside `[0, 1]`.
    pub fn new(x1: f64, y1: f64, x2: f64, y2: f64) -> Result<Self> {
        for (name, value) in [("x1", x1), ("x2", x2)] {
            if !(0.0..=1.0).contains(&value) {
                return Err(Error::EasingParameter {
                    name,
                    value,
                    expected: "0 ≤ x ≤ 1",
                });
            }
        }
        for (name, value) in [("y1", y1), ("y2", y2)] {
            if !value.is_finite() {
                return Err(Error::EasingParameter {
                    name,
                    value,
                    expected: "a finite number",
                });
            }
        }
        Ok(CubicBezier { x1, y1, x2, y2 })
    }

    /// The control values `(x1, y1, x2, y2)`.
    pub fn params(&self) -> (f64, f64, f64, f64) {
        (self.x1, self.y1, self.x2, self.y2)
    }

    /// The parameter `u ∈ [0, 1]` where the time component reaches `x ∈ [0, 1]`.
    pub fn solve_u(&self, x: f64) -> f64 {
        solve_monotone_cubic(0.0, self.x1, self.x2, 1.0, x, 1e-14)
    }

    /// The progress at time `x`.
    pub fn eval(&self, x: f64) -> f64 {
        if x <= 0.0 {
            // Before the start: along the start tangent (CSS: the slope of the first
            // control point that differs from the start in x, else 0).
            let slope = if self.x1 > 0.0 {
                self.y1 / self.x1
            } else if self.x2 > 0.0 {
                self.y2 / self.x2
            } else {
                0.0
            };
            return slope * x;
        }
        if x >= 1.0 {
            let slope = if self.x2 < 1.0 {
                (self.y2 - 1.0) / (self.x2 - 1.0)
            } else if self.x1 < 1.0 {
                (self.y1 - 1.0) / (self.x1 - 1.0)
            } else {
                0.0
            };
            return 1.0 + slope * (x - 1.0);
        }
        bezier1(0.0, self.y1, self.y2, 1.0, self.solve_u(x))
    }
}

/// The 1-D cubic Bezier with coefficients `p0..p3` at `u` (Bernstein form, so the end
/// values are exact at `u = 0` and `u = 1`).
#[inline]
pub(crate) fn bezier1(p0: f64, p1: f64, p2: f64, p3: f64, u: f64) -> f64 {
    let v = 1.0 - u;
    v * v * v * p0 + 3.0 * u * v * (v * p1 + u * p2) + u * u * u * p3
}

/// `d/du` of [`bezier1`].
#[inline]
fn bezier1_derivative(p0: f64, p1: f64, p2: f64, p3: f64, u: f64) -> f64 {
    let v = 1.0 - u;
    3.0 * (v * v * (p1 - p0) + 2.0 * u * v * (p2 - p1) + u * u * (p3 - p2))
}

/// The `u ∈ [0, 1]` where the non-decreasing cubic Bezier `x(u)` with coefficients
/// `x0 ≤ … ≤ x3` reaches `x` (clamped to the ends), to `tol` in `x`: Newton's method
/// from the linear guess, kept inside a shrinking bracket, bisecting whenever a step
/// would leave it or the slope vanishes. Always returns; never more than 100 steps.
pub(crate) fn solve_monotone_cubic(x0: f64, x1: f64, x2: f64, x3: f64, x: f64, tol: f64) -> f64 {
    solve_monotone_cubic_from(x0, x1, x2, x3, x, tol, (x - x0) / (x3 - x0))
}

/// [`solve_monotone_cubic`] from the start `u0` (clamped to `[0, 1]`).
pub(crate) fn solve_monotone_cubic_from(
    x0: f64,
    x1: f64,
    x2: f64,
    x3: f64,
    x: f64,
    tol: f64,
    u0: f64,
) -> f64 {
    if !(x > x0) {
        return 0.0;
    }
    if !(x < x3) {
        return 1.0;
    }
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let mut u = if (0.0..=1.0).contains(&u0) {
        u0
    } else {
        (x - x0) / (x3 - x0)
    };
    for _ in 0..100 {
        let f = bezier1(x0, x1, x2, x3, u) - x;
        if f.abs() <= tol {
            return u;
        }
        if f > 0.0 {
            hi = u;
        } else {
            lo = u;
        }
        let d = bezier1_derivative(x0, x1, x2, x3, u);
        let newton = u - f / d;
        u = if d > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if hi - lo <= f64::EPSILON {
            break;
        }
    }
    u
}

/// Where the jumps of [`Steps`] fall (CSS `<step-position>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepPosition {
    /// The first jump at the start (`jump-start`, also `start`).
    JumpStart,
    /// The last jump at the end (`jump-end`, also `end`, the default).
    JumpEnd,
    /// No jump at either end: `n` levels from 0 to 1 (`jump-none`).
    JumpNone,
    /// Jumps at both ends: `n + 1` jumps (`jump-both`).
    JumpBoth,
}

impl StepPosition {
    /// The CSS keyword (`start` and `end` are the older names of `jump-start` and
    /// `jump-end`).
    pub fn from_keyword(name: &str) -> Option<StepPosition> {
        Some(match name {
            "jump-start" | "start" => StepPosition::JumpStart,
            "jump-end" | "end" => StepPosition::JumpEnd,
            "jump-none" => StepPosition::JumpNone,
            "jump-both" => StepPosition::JumpBoth,
            _ => return None,
        })
    }
}

/// CSS `steps(count, position)`: progress in equal jumps.
///
/// ```
/// use inbetween_anim::easing::{StepPosition, Steps};
/// let s = Steps::new(4, StepPosition::JumpEnd).unwrap();
/// assert_eq!(s.eval(0.3), 0.25);
/// assert_eq!(s.eval(1.0), 1.0);
/// let both = Steps::new(3, StepPosition::JumpBoth).unwrap();
/// assert_eq!(both.eval(0.0), 0.25);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Steps {
    count: u32,
    position: StepPosition,
}

impl Steps {
    /// `steps(count, position)`.
    ///
    /// # Errors
    /// `EasingParameter` when `count` is 0, or below 2 for `jump-none`.
    pub fn new(count: u32, position: StepPosition) -> Result<Self> {
        let least = if position == StepPosition::JumpNone { 2 } else { 1 };
        if count < least {
            return Err(Error::EasingParameter {
                name: "steps",
                value: count as f64,
                expected: if least == 2 {
                    "at least 2 for jump-none"
                } else {
                    "at least 1"
                },
            });
        }
        Ok(Steps { count, position })
    }

    /// The step function of CSS Easing Level 1 (§ 3.2.1), for inputs in `[0, 1]` and
    /// clamped outside.
    pub fn eval(&self, x: f64) -> f64 {
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        let n = self.count as f64;
        let mut step = (x * n).floor();
        if matches!(self.position, StepPosition::JumpStart | StepPosition::JumpBoth) {
            step += 1.0;
        }
        let jumps = match self.position {
            StepPosition::JumpBoth => n + 1.0,
            StepPosition::JumpNone => n - 1.0,
            _ => n,
        };
        step.clamp(0.0, jumps) / jumps
    }
}

/// CSS `linear(...)`: a piecewise-linear map through stops `(input, output)`.
///
/// Inputs may be omitted (`None`): the first defaults to 0 and the last to 1, a missing
/// input between two given ones is spread evenly, and every input is raised to at least
/// the largest one before it, as the CSS algorithm does. Between stops the output is
/// interpolated linearly (at a repeated input the later stop applies); outside the first
/// and last inputs it continues along the end segments.
///
/// ```
/// use inbetween_anim::easing::LinearStops;
/// // linear(0, 0.25 75%, 1)
/// let l = LinearStops::new(&[(0.0, None), (0.25, Some(0.75)), (1.0, None)]).unwrap();
/// assert!((l.eval(0.375) - 0.125).abs() < 1e-15);
/// assert!((l.eval(0.875) - 0.625).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct LinearStops {
    stops: Vec<(f64, f64)>,
}

impl LinearStops {
    /// The stops as `(output, input)` pairs, CSS order (`linear(0, 0.25 75%, 1)` is
    /// `[(0, None), (0.25, Some(0.75)), (1, None)]`).
    ///
    /// # Errors
    /// `EasingParameter` for fewer than two stops or a non-finite number.
    pub fn new(stops: &[(f64, Option<f64>)]) -> Result<Self> {
        if stops.len() < 2 {
            return Err(Error::EasingParameter {
                name: "linear() stops",
                value: stops.len() as f64,
                expected: "at least 2",
            });
        }
        for &(output, input) in stops {
            if !output.is_finite() || input.is_some_and(|x| !x.is_finite()) {
                return Err(Error::EasingParameter {
                    name: "linear() stop",
                    value: if output.is_finite() {
                        input.unwrap_or(0.0)
                    } else {
                        output
                    },
                    expected: "finite numbers",
                });
            }
        }
        let n = stops.len();
        let mut inputs: Vec<Option<f64>> = stops.iter().map(|s| s.1).collect();
        if inputs[0].is_none() {
            inputs[0] = Some(0.0);
        }
        if inputs[n - 1].is_none() {
            inputs[n - 1] = Some(inputs[..n - 1].iter().flatten().fold(1.0f64, |a, &b| a.max(b)));
        }
        // Raise each input to the largest before it.
        let mut largest = f64::NEG_INFINITY;
        for x in inputs.iter_mut().flatten() {
            largest = largest.max(*x);
            *x = largest;
        }
        // Spread runs of missing inputs evenly between their neighbours.
        let mut i = 0;
        while i < n {
            if inputs[i].is_none() {
                let start = i - 1;
                let mut end = i;
                while inputs[end].is_none() {
                    end += 1;
                }
                let (a, b) = (inputs[start].unwrap_or(0.0), inputs[end].unwrap_or(1.0));
                for k in start + 1..end {
                    inputs[k] = Some(a + (b - a) * (k - start) as f64 / (end - start) as f64);
                }
                i = end;
            }
            i += 1;
        }
        Ok(LinearStops {
            stops: stops
                .iter()
                .zip(inputs)
                .map(|(s, x)| (x.unwrap_or(0.0), s.0))
                .collect(),
        })
    }

    /// The stops as `(input, output)` after the CSS defaults are applied.
    pub fn stops(&self) -> &[(f64, f64)] {
        &self.stops
    }

    /// The output at input `x`.
    pub fn eval(&self, x: f64) -> f64 {
        let s = &self.stops;
        let n = s.len();
        // The last stop whose input is at most x (the later of equal inputs), clamped so
        // a segment exists; before the first stop, the first segment extended.
        let i = s.partition_point(|&(input, _)| input <= x).clamp(1, n - 1) - 1;
        let (a, b) = (s[i], s[i + 1]);
        if b.0 > a.0 {
            a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
        } else if x < a.0 {
            a.1
        } else {
            b.1
        }
    }
}

/// The families of Robert Penner's easing equations (as in easings.net and three.js'
/// `Easing`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PennerFamily {
    /// `1 - cos(πx/2)`.
    Sine,
    /// `x²`.
    Quad,
    /// `x³`.
    Cubic,
    /// `x⁴`.
    Quart,
    /// `x⁵`.
    Quint,
    /// `2^(10x - 10)` (exactly 0 at 0).
    Expo,
    /// `1 - √(1 - x²)`.
    Circ,
    /// `c3 x³ - c1 x²` with the overshoot `c1 = 1.70158`, `c3 = c1 + 1`.
    Back,
    /// `-2^(10x - 10) sin((10x - 10.75) 2π/3)`.
    Elastic,
    /// A ball bouncing to rest (the out form is the four-parabola bounce).
    Bounce,
}

/// Which end a Penner easing shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PennerMode {
    /// Slow start (the family's base function).
    In,
    /// Slow end: `1 - f(1 - x)`.
    Out,
    /// Both: `f(2x)/2` then `1 - f(2 - 2x)/2`.
    InOut,
}

/// A Penner easing: a family and a mode.
///
/// ```
/// use inbetween_anim::easing::{Penner, PennerFamily, PennerMode};
/// let e = Penner { family: PennerFamily::Cubic, mode: PennerMode::InOut };
/// assert_eq!(e.eval(0.25), 0.0625);
/// assert_eq!(e.eval(0.5), 0.5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Penner {
    /// The shape.
    pub family: PennerFamily,
    /// Which end it shapes.
    pub mode: PennerMode,
}

impl Penner {
    /// The progress at `x`, clamped to `[0, 1]` first (the formulas are defined there).
    pub fn eval(&self, x: f64) -> f64 {
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        let f = |x: f64| ease_in(self.family, x);
        match self.mode {
            PennerMode::In => f(x),
            PennerMode::Out => 1.0 - f(1.0 - x),
            PennerMode::InOut => {
                if x < 0.5 {
                    0.5 * f(2.0 * x)
                } else {
                    1.0 - 0.5 * f(2.0 - 2.0 * x)
                }
            }
        }
    }
}

/// The "in" form of each family.
fn ease_in(family: PennerFamily, x: f64) -> f64 {
    use std::f64::consts::PI;
    match family {
        PennerFamily::Sine => 1.0 - (x * PI / 2.0).cos(),
        PennerFamily::Quad => x * x,
        PennerFamily::Cubic => x * x * x,
        PennerFamily::Quart => x * x * x * x,
        PennerFamily::Quint => x * x * x * x * x,
        PennerFamily::Expo => {
            if x == 0.0 {
                0.0
            } else {
                (10.0 * x - 10.0).exp2()
            }
        }
        PennerFamily::Circ => 1.0 - (1.0 - x * x).max(0.0).sqrt(),
        PennerFamily::Back => {
            let c1 = 1.70158;
            let c3 = c1 + 1.0;
            c3 * x * x * x - c1 * x * x
        }
        PennerFamily::Elastic => {
            if x == 0.0 || x == 1.0 {
                x
            } else {
                -(10.0 * x - 10.0).exp2() * ((10.0 * x - 10.75) * (2.0 * PI / 3.0)).sin()
            }
        }
        PennerFamily::Bounce => 1.0 - bounce_out(1.0 - x),
    }
}

/// The classic four-parabola bounce (the "out" form).
fn bounce_out(x: f64) -> f64 {
    let (n1, d1) = (7.5625, 2.75);
    if x < 1.0 / d1 {
        n1 * x * x
    } else if x < 2.0 / d1 {
        let x = x - 1.5 / d1;
        n1 * x * x + 0.75
    } else if x < 2.5 / d1 {
        let x = x - 2.25 / d1;
        n1 * x * x + 0.9375
    } else {
        let x = x - 2.625 / d1;
        n1 * x * x + 0.984375
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keywords_and_bad_parameters() {
        assert!(matches!(Easing::keyword("ease"), Some(Easing::CubicBezier(c)) if c == CubicBezier::EASE));
        assert!(Easing::keyword("bouncy").is_none());
        assert!(CubicBezier::new(1.2, 0.0, 0.5, 1.0).is_err());
        assert!(CubicBezier::new(0.2, f64::NAN, 0.5, 1.0).is_err());
        assert!(CubicBezier::new(f64::NAN, 0.0, 0.5, 1.0).is_err());
        assert!(Steps::new(0, StepPosition::JumpEnd).is_err());
        assert!(Steps::new(1, StepPosition::JumpNone).is_err());
        assert!(LinearStops::new(&[(0.0, None)]).is_err());
        assert!(LinearStops::new(&[(0.0, None), (f64::INFINITY, None)]).is_err());
    }

    #[test]
    fn steps_follow_the_css_examples() {
        // CSS Easing Level 1, figure 5: steps(3, ...) at x = 0, 0.5, 1.
        let at = |p, x| Steps::new(3, p).unwrap().eval(x);
        assert_eq!(
            [0.0, 0.5, 1.0].map(|x| at(StepPosition::JumpStart, x)),
            [1.0 / 3.0, 2.0 / 3.0, 1.0]
        );
        assert_eq!(
            [0.0, 0.5, 1.0].map(|x| at(StepPosition::JumpEnd, x)),
            [0.0, 1.0 / 3.0, 1.0]
        );
        assert_eq!(
            [0.0, 0.5, 1.0].map(|x| at(StepPosition::JumpNone, x)),
            [0.0, 0.5, 1.0]
        );
        assert_eq!(
            [0.0, 0.5, 1.0].map(|x| at(StepPosition::JumpBoth, x)),
            [0.25, 0.5, 1.0]
        );
        assert_eq!(Easing::keyword("step-start").unwrap().eval(0.0), 1.0);
        assert_eq!(Easing::keyword("step-end").unwrap().eval(0.99), 0.0);
    }

    #[test]
    fn linear_stops_follow_the_css_defaults() {
        // linear(0, 0.1, 0.9, 1): the missing inputs are 1/3 and 2/3.
        let l = LinearStops::new(&[(0.0, None), (0.1, None), (0.9, None), (1.0, None)]).unwrap();
        let xs: Vec<f64> = l.stops().iter().map(|s| s.0).collect();
        assert!((xs[1] - 1.0 / 3.0).abs() < 1e-15 && (xs[2] - 2.0 / 3.0).abs() < 1e-15);
        // A decreasing input is raised to the largest before it: a jump.
        let j = LinearStops::new(&[(0.0, None), (0.0, Some(0.5)), (1.0, Some(0.25)), (1.0, None)]).unwrap();
        assert_eq!(j.stops()[2].0, 0.5);
        assert_eq!(j.eval(0.49), 0.0);
        assert_eq!(j.eval(0.5), 1.0);
        // Extrapolation along the end segments.
        let l = LinearStops::new(&[(0.0, None), (1.0, None)]).unwrap();
        assert_eq!(l.eval(1.5), 1.5);
        assert_eq!(l.eval(-0.5), -0.5);
    }

    #[test]
    fn penner_families_are_continuous_and_anchored() {
        use PennerFamily::*;
        for family in [Sine, Quad, Cubic, Quart, Quint, Expo, Circ, Back, Elastic, Bounce] {
            for mode in [PennerMode::In, PennerMode::Out, PennerMode::InOut] {
                let e = Penner { family, mode };
                assert!(e.eval(0.0).abs() < 1e-3, "{family:?} {mode:?} at 0");
                assert!((e.eval(1.0) - 1.0).abs() < 1e-3, "{family:?} {mode:?} at 1");
                // No jumps: neighbouring samples stay close.
                let mut prev = e.eval(0.0);
                for i in 1..=10_000 {
                    let y = e.eval(i as f64 / 10_000.0);
                    // (circ has an infinite slope at its end: √ behaviour, 0.014 per step.)
                    assert!((y - prev).abs() < 0.02, "{family:?} {mode:?} jumps at {i}");
                    prev = y;
                }
            }
        }
        // Spot values from easings.net's formulas.
        let back_in = Penner {
            family: Back,
            mode: PennerMode::In,
        };
        assert!((back_in.eval(0.5) - (2.70158 * 0.125 - 1.70158 * 0.25)).abs() < 1e-15);
        let bounce_out = Penner {
            family: Bounce,
            mode: PennerMode::Out,
        };
        assert!((bounce_out.eval(0.5) - 0.765625).abs() < 1e-12);
    }
}
