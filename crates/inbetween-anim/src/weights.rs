//! Blendshape weights animated as one value: `Weights<N>` is a vector of `N` weights, so
//! a single track interpolates all of them together (one key time, one mode).

use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use inbetween::Vector;

/// `N` weights (for example blendshape or morph-target weights) as one vector value.
///
/// ```
/// use inbetween_anim::weights::Weights;
/// use inbetween_anim::{Key, Track};
/// let track = Track::new(vec![
///     Key::new(0.0, Weights([0.0, 1.0, 0.5])),
///     Key::new(2.0, Weights([1.0, 0.0, 0.5])),
/// ])
/// .unwrap();
/// assert_eq!(track.sample(1.0), Weights([0.5, 0.5, 0.5]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weights<const N: usize>(pub [f64; N]);

impl<const N: usize> Default for Weights<N> {
    fn default() -> Self {
        Weights([0.0; N])
    }
}

impl<const N: usize> Add for Weights<N> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Weights(core::array::from_fn(|i| self.0[i] + o.0[i]))
    }
}

impl<const N: usize> Sub for Weights<N> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Weights(core::array::from_fn(|i| self.0[i] - o.0[i]))
    }
}

impl<const N: usize> Neg for Weights<N> {
    type Output = Self;
    fn neg(self) -> Self {
        Weights(self.0.map(|x| -x))
    }
}

impl<const N: usize> Mul<f64> for Weights<N> {
    type Output = Self;
    fn mul(self, s: f64) -> Self {
        Weights(self.0.map(|x| x * s))
    }
}

impl<const N: usize> Div<f64> for Weights<N> {
    type Output = Self;
    fn div(self, s: f64) -> Self {
        Weights(self.0.map(|x| x / s))
    }
}

impl<const N: usize> AddAssign for Weights<N> {
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<const N: usize> SubAssign for Weights<N> {
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<const N: usize> Vector for Weights<N> {
    type Scalar = f64;
    const DIM: usize = N;
    const ZERO: Self = Weights([0.0; N]);
    fn component(self, axis: usize) -> f64 {
        self.0[axis]
    }
    fn with_component(mut self, axis: usize, value: f64) -> Self {
        self.0[axis] = value;
        self
    }
}
