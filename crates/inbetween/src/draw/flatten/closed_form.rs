//! Circles and sines, whose fewest-segment polylines (with vertices on the curve) have
//! closed forms.
//!
//! * **Circle** of radius `r`: a chord spanning an angle `θ <= π` lies at most `r(1 -
//!   cos(θ/2))` from its arc, so `n = ⌈2π / θ⌉` equal steps with `θ = 2 acos(1 - τ/r)`
//!   hold the tolerance `τ`, and no polyline with its vertices on the circle holds it
//!   with fewer (each of its chords spans at most `θ`). A circle within `τ` of a point
//!   takes one segment, one within `τ` of a diameter two.
//! * **Sine** `c + A sin(ωt + φ)`: its points lie on the line through `c` along `A`, and
//!   between two turns (where the sine is `±1`) it runs along it one way, so the
//!   polyline through its ends and its turns is its own path: within the tolerance of
//!   rounding, with the fewest vertices that trace every sweep.
//!
//! Both take the tolerance less a margin for the rounding of their vertices (`8 ε` of
//! the curve's size, the tolerance itself raised to `64 ε` of it).

use super::{Flatten, Polyline};
use crate::curve::Curve;
use crate::curves::{Circle, Sine};
#[allow(unused_imports)]
use crate::vector::{Float, FloatConst};
use crate::vector::{Scalar, Vector, Vector2};

/// The most segments a circle takes (its tolerance is raised until that holds, at about
/// `5·10⁻¹⁵` of its radius).
const MAX_CIRCLE_SEGMENTS: usize = 1 << 25;

/// The most turns of a sine drawn one by one; a sine with more in its domain is drawn
/// through its first turn, a turn the other way, its last turn and its end, whose chords
/// span its whole path (so still within the tolerance).
const MAX_TURNS: usize = 1 << 20;

/// The tolerance raised to `64 ε` of `size`, less the rounding margin `8 ε size`.
fn room<S: Scalar>(tol: S, size: S) -> S {
    let eps = S::epsilon() * size;
    tol.max(S::from_f64(64.0) * eps) - S::from_f64(8.0) * eps
}

impl<P: Vector2> Flatten for Circle<P> {
    /// Equal steps of the angle, the fewest that hold the tolerance (see the module's
    /// notes).
    fn flatten_into(&self, tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        let one = P::Scalar::ONE;
        let r = self.radius;
        let size = self.center.component(0).abs().max(self.center.component(1).abs()) + r;
        let room = room(tol, size);
        let n = if r + r <= room {
            1
        } else if r <= room {
            2
        } else {
            let theta = (one - room / r).acos() * P::Scalar::from_f64(2.0);
            let n = (P::Scalar::TAU() / theta).ceil().to_f64();
            // (At least 3 here, as θ < π; NaN cannot occur for finite circles.)
            (n.min(MAX_CIRCLE_SEGMENTS as f64) as usize).max(3)
        };
        let (_, end) = self.domain();
        let inv = one / P::Scalar::from_usize(n);
        for k in 1..n {
            let u = P::Scalar::from_usize(k) * inv;
            out.points.push(self.eval(end * u));
            out.params.push(offset + scale * u);
        }
        out.points.push(self.eval(end));
        out.params.push(offset + scale);
    }
}

impl<P: Vector> Flatten for Sine<P> {
    /// Its turns and its end (see the module's notes).
    fn flatten_into(&self, _tol: P::Scalar, offset: P::Scalar, scale: P::Scalar, out: &mut Polyline<P>) {
        let (a, b) = self.domain();
        let (w, phase) = (self.omega(), self.phase);
        let pi = P::Scalar::PI();
        let half_pi = P::Scalar::FRAC_PI_2();
        let push = |t: P::Scalar, out: &mut Polyline<P>| {
            out.points.push(self.eval(t));
            out.params.push(offset + scale * (t - a) / (b - a));
        };
        // The turns ωt + φ = π/2 + kπ strictly inside (a, b), k from `first` to `last`.
        let (x0, x1) = (w * a + phase, w * b + phase);
        let (lo, hi) = (x0.min(x1), x0.max(x1));
        let first = ((lo - half_pi) / pi).floor() + P::Scalar::ONE;
        let last = ((hi - half_pi) / pi).ceil() - P::Scalar::ONE;
        let turns = (last - first + P::Scalar::ONE).to_f64();
        if w != P::Scalar::ZERO && turns >= 1.0 {
            let at = |k: P::Scalar| (half_pi + k * pi - phase) / w;
            // In the order of t: k rising where ω > 0, falling where ω < 0.
            let (from, step) = if w > P::Scalar::ZERO {
                (first, P::Scalar::ONE)
            } else {
                (last, -P::Scalar::ONE)
            };
            if turns <= MAX_TURNS as f64 {
                for i in 0..turns as usize {
                    push(at(from + step * P::Scalar::from_usize(i)), out);
                }
            } else {
                // The first turn, the next (the other way), and the last turn, or the
                // one before it where the last goes the same way as the next: a chord
                // from one extreme to the other spans the whole path. (In floats: the
                // count may exceed the integers.)
                let to = if w > P::Scalar::ZERO { last } else { first };
                let odd = (last - first) % P::Scalar::from_f64(2.0) != P::Scalar::ZERO;
                let end = if odd { to - step } else { to };
                for k in [from, from + step, end] {
                    push(at(k), out);
                }
                if odd {
                    push(at(to), out);
                }
            }
        }
        out.points.push(self.eval(b));
        out.params.push(offset + scale);
    }
}
