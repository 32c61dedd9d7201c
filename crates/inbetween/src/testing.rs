//! Helpers shared by the unit tests and (through `#[path]` in `tests/common`) the
//! integration tests.

/// A deterministic xorshift generator of uniform `f64` in `[0, 1)` from `seed` (non-zero),
/// for tests that want many reproducible random curves without proptest's shrinking.
pub fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}
