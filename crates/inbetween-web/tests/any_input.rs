//! Any sequence of calls through the C ABI, with any numbers (NaN, infinities, huge,
//! tiny, negative, indices past the end): no call panics (in the browser a panic would
//! stop the module), every refusal leaves a message, and the state stays valid.

use inbetween_web::ffi;
use proptest::prelude::*;

fn out() -> Vec<f64> {
    unsafe { std::slice::from_raw_parts(ffi::ib_out_ptr(), ffi::ib_out_len() as usize) }.to_vec()
}

fn message() -> String {
    let bytes = unsafe { std::slice::from_raw_parts(ffi::ib_error_ptr(), ffi::ib_error_len() as usize) };
    String::from_utf8(bytes.to_vec()).expect("UTF-8")
}

/// Numbers a page could pass: ordinary canvas coordinates, and the ones that break
/// careless code.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -100.0..900.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(-1e-300),
        1 => Just(0.0),
        1 => -5.0..10.0f64,
    ]
}

#[derive(Clone, Debug)]
enum Call {
    Drag(u32, f64, f64),
    Insert(f64, f64),
    Remove(u32),
    Kind(u32),
    Mode(u32),
    Weight(u32, f64),
    KeyMode(u32),
    MoveKey(u32, f64, f64),
    InsertKey(f64),
    RemoveKey(u32),
    Load(u32, Vec<f64>, u32, u32),
    Checkpoint,
    Undo,
}

fn call() -> impl Strategy<Value = Call> {
    let index = 0..12u32;
    prop_oneof![
        4 => (index.clone(), number(), number()).prop_map(|(i, x, y)| Call::Drag(i, x, y)),
        2 => (number(), number()).prop_map(|(x, y)| Call::Insert(x, y)),
        1 => index.clone().prop_map(Call::Remove),
        2 => (0..4u32).prop_map(Call::Kind),
        1 => (0..4u32).prop_map(Call::Mode),
        2 => (index.clone(), number()).prop_map(|(i, w)| Call::Weight(i, w)),
        1 => (0..6u32).prop_map(Call::KeyMode),
        2 => (0..6u32, number(), number()).prop_map(|(i, t, v)| Call::MoveKey(i, t, v)),
        1 => number().prop_map(Call::InsertKey),
        1 => (0..6u32).prop_map(Call::RemoveKey),
        1 => (0..4u32, prop::collection::vec(number(), 0..30), 0..12u32, 0..12u32)
            .prop_map(|(k, v, w, n)| Call::Load(k, v, w, n)),
        1 => Just(Call::Checkpoint),
        1 => Just(Call::Undo),
    ]
}

fn run(c: &Call) -> Option<i32> {
    Some(match *c {
        Call::Drag(i, x, y) => ffi::ib_drag(i, x, y),
        Call::Insert(x, y) => ffi::ib_insert_joint_near(x, y),
        Call::Remove(i) => ffi::ib_remove_point(i),
        Call::Kind(k) => ffi::ib_set_kind(k),
        Call::Mode(m) => ffi::ib_set_mode(m),
        Call::Weight(i, w) => ffi::ib_set_weight(i, w),
        Call::KeyMode(m) => ffi::ib_set_key_mode(m),
        Call::MoveKey(i, t, v) => ffi::ib_move_key(i, t, v),
        Call::InsertKey(t) => ffi::ib_insert_key(t),
        Call::RemoveKey(i) => ffi::ib_remove_key(i),
        Call::Load(kind, ref numbers, weights, knots) => {
            let ptr = ffi::ib_input(numbers.len() as u32);
            unsafe { std::slice::from_raw_parts_mut(ptr, numbers.len()) }.copy_from_slice(numbers);
            let points = (numbers.len() as u32).saturating_sub(weights + knots) / 2;
            ffi::ib_load(kind, points, weights, knots)
        }
        Call::Checkpoint => {
            ffi::ib_checkpoint();
            return None;
        }
        Call::Undo => ffi::ib_undo(),
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn no_call_panics_and_the_state_stays_valid(calls in prop::collection::vec(call(), 1..25)) {
        ffi::ib_reset();
        for c in &calls {
            if let Some(code) = run(c) {
                prop_assert!(code == 0 || code == 1, "{c:?} returned {code}");
                if code == 1 {
                    prop_assert!(!message().is_empty(), "{c:?} refused without a message");
                }
            }
            // The state the page reads after every call.
            let n = ffi::ib_points() as usize;
            let points = out();
            prop_assert_eq!(points.len(), 2 * n);
            prop_assert!(points.iter().all(|v| v.is_finite()), "{c:?} left {points:?}");
            prop_assert_eq!(ffi::ib_weights() as usize, n);
            prop_assert!(out().iter().all(|&w| w > 0.0 && w.is_finite()));
            let keys = ffi::ib_keys() as usize;
            let k = out();
            prop_assert!(keys >= 2);
            // In order; two keys may share a time (a jump, as the track allows), never three.
            let times: Vec<f64> = k.chunks(2).map(|p| p[0]).collect();
            prop_assert!(times.windows(2).all(|w| w[0] <= w[1]), "keys out of order: {k:?}");
            prop_assert!(times.windows(3).all(|w| w[0] < w[2]), "three keys at one time: {k:?}");
            prop_assert_eq!(ffi::ib_flatten(0.5), 0);
            let flat = out();
            prop_assert!(flat[0].is_finite() && flat[0] <= 0.5 * (1.0 + 1e-9), "deviation {}", flat[0]);
            prop_assert!(ffi::ib_length().is_finite());
            ffi::ib_dots(8, 1);
            prop_assert!(out().iter().all(|v| v.is_finite()));
            ffi::ib_marker(1.0);
            prop_assert!(out().iter().all(|v| v.is_finite()));
            ffi::ib_continuity();
            ffi::ib_export_json();
            ffi::ib_export_svg_path();
        }
    }
}
