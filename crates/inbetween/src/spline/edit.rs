//! Editing joined cubic Bezier segments without breaking their continuity.

use crate::curves::CubicBez;
use crate::error::{Error, Result};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector};

use super::Spline;

/// How the two handles at a joint move together (the course's three cases).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HandleMode {
    /// Each handle moves alone; the joint may become a corner (C0 only).
    Free,
    /// Moving one handle rotates the other to stay collinear through the joint,
    /// keeping its length: tangent directions agree (G1).
    Aligned,
    /// The other handle mirrors the moved one (scaled by the ratio of the segments'
    /// parameter lengths, so with equal lengths it is the exact mirror): tangent vectors
    /// with respect to the global parameter agree (C1).
    Mirrored,
}

/// Which handle of a joint: the one on the incoming segment or the outgoing one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// `P2` of the segment ending at the joint.
    In,
    /// `P1` of the segment starting at the joint.
    Out,
}

/// A spline of cubic Bezier segments, the shape drawing programs edit.
pub type BezierSpline<P> = Spline<CubicBez<P>>;

impl<P: Vector> Spline<CubicBez<P>> {
    /// A Bezier spline from a point list `P0, H, H, P1, H, H, P2, …` (3n + 1 points:
    /// joints with two handles between each), at knots `0, 1, …, n`.
    ///
    /// # Errors
    /// `TooFewPoints` for fewer than 4 points, `WrongCount` when the count is not
    /// 3n + 1, `NonFinitePoint` naming a bad point.
    pub fn from_points(points: &[P]) -> Result<Self> {
        if points.len() < 4 {
            return Err(Error::TooFewPoints {
                needed: 4,
                got: points.len(),
            });
        }
        if !(points.len() - 1).is_multiple_of(3) {
            let n = (points.len() - 1) / 3;
            return Err(Error::WrongCount {
                name: "points (3n + 1 for n segments)",
                expected: 3 * n + 1,
                got: points.len(),
            });
        }
        crate::error::check_finite(points)?;
        let segments = points
            .windows(4)
            .step_by(3)
            .map(|w| CubicBez::new(w[0], w[1], w[2], w[3]))
            .collect();
        Spline::new(segments)
    }

    /// The point list `P0, H, H, P1, …` (inverse of [`from_points`](Spline::from_points)).
    pub fn points(&self) -> Vec<P> {
        let mut out = vec![self.segments()[0].p0];
        for s in self.segments() {
            out.extend([s.p1, s.p2, s.p3]);
        }
        out
    }

    /// The position of joint `j` (`0 ..= n`, ends included).
    pub fn joint(&self, j: usize) -> Option<P> {
        let segs = self.segments();
        if j < segs.len() {
            Some(segs[j].p0)
        } else if j == segs.len() {
            Some(segs[j - 1].p3)
        } else {
            None
        }
    }

    fn check_joint(&self, j: usize) -> Result<()> {
        if j > self.len() {
            return Err(Error::OutOfRange {
                name: "joint",
                index: j,
                len: self.len() + 1,
            });
        }
        Ok(())
    }

    /// Moves joint `j` to `to`, carrying both neighbouring handles with it (so every
    /// continuity the joint had is kept).
    ///
    /// # Errors
    /// `OutOfRange` for a joint index past the end; `NonFinitePoint` for a bad target.
    pub fn move_joint(&mut self, j: usize, to: P) -> Result<()> {
        self.check_joint(j)?;
        if !to.is_finite() {
            return Err(Error::NonFinitePoint { index: j });
        }
        let delta = to - self.joint(j).expect("checked");
        let n = self.len();
        let segs = self.segments_mut();
        if j > 0 {
            segs[j - 1].p3 = to;
            segs[j - 1].p2 += delta;
        }
        if j < n {
            segs[j].p0 = to;
            segs[j].p1 += delta;
        }
        Ok(())
    }

    /// Moves the `side` handle of joint `j` to `to`, and the opposite handle as `mode`
    /// says. End joints have one handle; asking for the missing one is an error.
    ///
    /// # Errors
    /// `OutOfRange` for a joint or handle that does not exist; `NonFinitePoint` for a bad
    /// target.
    pub fn move_handle(&mut self, j: usize, side: Side, to: P, mode: HandleMode) -> Result<()> {
        self.check_joint(j)?;
        let n = self.len();
        if (side == Side::In && j == 0) || (side == Side::Out && j == n) {
            return Err(Error::OutOfRange {
                name: "handle of joint",
                index: j,
                len: n + 1,
            });
        }
        if !to.is_finite() {
            return Err(Error::NonFinitePoint { index: j });
        }
        let joint = self.joint(j).expect("checked");
        let knots = self.knots().to_vec();
        let segs = self.segments_mut();
        match side {
            Side::In => segs[j - 1].p2 = to,
            Side::Out => segs[j].p1 = to,
        }
        if j == 0 || j == n || mode == HandleMode::Free {
            return Ok(());
        }
        let (h_in, h_out) = (knots[j] - knots[j - 1], knots[j + 1] - knots[j]);
        let moved = to - joint;
        let opposite = match side {
            Side::In => segs[j].p1,
            Side::Out => segs[j - 1].p2,
        };
        let new_opposite = match mode {
            HandleMode::Free => unreachable!("returned above"),
            HandleMode::Aligned => match moved.normalize_or_none() {
                Some(dir) => joint - dir * (opposite - joint).length(),
                None => opposite,
            },
            HandleMode::Mirrored => {
                // C1 in t: (P1 - J)/h_out = (J - P2)/h_in.
                let scale = match side {
                    Side::In => h_out / h_in,
                    Side::Out => h_in / h_out,
                };
                joint - moved * scale
            }
        };
        match side {
            Side::In => segs[j].p1 = new_opposite,
            Side::Out => segs[j - 1].p2 = new_opposite,
        }
        Ok(())
    }

    /// Makes joint `j` C1 by replacing both handles' tangents with their average (with
    /// respect to the global parameter).
    ///
    /// # Errors
    /// `OutOfRange` unless `1 ≤ j ≤ n - 1`.
    pub fn make_c1(&mut self, j: usize) -> Result<()> {
        self.check_inner(j)?;
        let knots = self.knots().to_vec();
        let (h_in, h_out) = (knots[j] - knots[j - 1], knots[j + 1] - knots[j]);
        let segs = self.segments_mut();
        let joint = segs[j].p0;
        let d_in = (joint - segs[j - 1].p2) / h_in;
        let d_out = (segs[j].p1 - joint) / h_out;
        let d = (d_in + d_out) * P::Scalar::from_f64(0.5);
        segs[j - 1].p2 = joint - d * h_in;
        segs[j].p1 = joint + d * h_out;
        Ok(())
    }

    /// Makes joint `j` G1: both handles turn to the average direction of the two
    /// tangents, keeping their lengths. A zero-length handle takes the other's direction.
    ///
    /// # Errors
    /// `OutOfRange` unless `1 ≤ j ≤ n - 1`.
    pub fn make_g1(&mut self, j: usize) -> Result<()> {
        self.check_inner(j)?;
        let segs = self.segments_mut();
        let joint = segs[j].p0;
        let (a, b) = (joint - segs[j - 1].p2, segs[j].p1 - joint);
        let dir = match (a.normalize_or_none(), b.normalize_or_none()) {
            (Some(u), Some(v)) => (u + v).normalize_or_none().unwrap_or(v),
            (Some(u), None) => u,
            (None, Some(v)) => v,
            (None, None) => return Ok(()),
        };
        segs[j - 1].p2 = joint - dir * a.length();
        segs[j].p1 = joint + dir * b.length();
        Ok(())
    }

    fn check_inner(&self, j: usize) -> Result<()> {
        if j == 0 || j >= self.len() {
            return Err(Error::OutOfRange {
                name: "inner joint",
                index: j,
                len: self.len().saturating_sub(1),
            });
        }
        Ok(())
    }

    /// Removes inner joint `j`, merging its two segments into one cubic that keeps the
    /// outer end points and end tangents (with respect to the global parameter). A pair
    /// made by splitting one cubic merges back to it exactly.
    ///
    /// # Errors
    /// `OutOfRange` unless `1 ≤ j ≤ n - 1`.
    pub fn remove_joint(&mut self, j: usize) -> Result<()> {
        self.check_inner(j)?;
        let knots = self.knots().to_vec();
        let (h_a, h_b) = (knots[j] - knots[j - 1], knots[j + 1] - knots[j]);
        let total = h_a + h_b;
        let (a, b) = (self.segments()[j - 1], self.segments()[j]);
        let merged = CubicBez::new(
            a.p0,
            a.p0 + (a.p1 - a.p0) * (total / h_a),
            b.p3 - (b.p3 - b.p2) * (total / h_b),
            b.p3,
        );
        let mut segments = self.segments().to_vec();
        segments[j - 1] = merged;
        segments.remove(j);
        let mut new_knots = knots;
        new_knots.remove(j);
        *self = Spline::with_knots(segments, new_knots)?;
        Ok(())
    }
}
