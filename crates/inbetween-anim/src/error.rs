//! The one error type of the animation crate.

/// What can be wrong with keys, tracks and easing parameters. Every variant names the
/// offending key (by index) or parameter.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// A track needs at least one key.
    #[error("a track needs at least one key")]
    EmptyTrack,
    /// A key time is NaN or infinite.
    #[error("key {index}: time {time} is not finite")]
    NonFiniteTime {
        /// The key.
        index: usize,
        /// Its time.
        time: f64,
    },
    /// A key value (or tangent, or handle) has a NaN or infinite component.
    #[error("key {index}: {what} is not finite")]
    NonFiniteValue {
        /// The key.
        index: usize,
        /// Which part: "value", "in tangent", "left handle", ...
        what: &'static str,
    },
    /// Key times must not decrease.
    #[error("key {index}: time {time} comes before the previous key's {previous}")]
    UnsortedKeys {
        /// The key out of order.
        index: usize,
        /// Its time.
        time: f64,
        /// The previous key's time.
        previous: f64,
    },
    /// Two keys at one time make a jump; a third at the same time has no meaning.
    #[error("key {index}: three keys at time {time} (two make a jump, three are ambiguous)")]
    TripleKey {
        /// The third key at that time.
        index: usize,
        /// The shared time.
        time: f64,
    },
    /// A Bezier handle points backwards in time (a left handle after its key, or a right
    /// handle before it).
    #[error("key {index}: the {side} handle points backwards in time")]
    HandleBackwards {
        /// The key.
        index: usize,
        /// "left" or "right".
        side: &'static str,
    },
    /// An edit needs a time strictly inside a segment that can be split exactly (not an
    /// eased one), or a key index that exists.
    #[error("time {time}: not inside a segment that can be split exactly (or no such key)")]
    NotInside {
        /// The time asked for.
        time: f64,
    },
    /// An error of the named track (see [`Track::named`](crate::Track::named)).
    #[error("track `{name}`: {source}")]
    InTrack {
        /// The track's name.
        name: String,
        /// What is wrong with it.
        source: Box<Error>,
    },
    /// An easing parameter is out of its range (CSS `cubic-bezier` needs `x1`, `x2` in
    /// `[0, 1]`; `steps` needs at least one step, two for `jump-none`).
    #[error("easing: {name} = {value} is out of range ({expected})")]
    EasingParameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        expected: &'static str,
    },
}

impl Error {
    /// The same error naming the track it came from.
    pub fn in_track(self, name: &str) -> Error {
        match self {
            Error::InTrack { .. } => self,
            other => Error::InTrack {
                name: name.to_string(),
                source: Box::new(other),
            },
        }
    }
}

/// `Result` with this crate's [`Error`].
pub type Result<T> = core::result::Result<T, Error>;
