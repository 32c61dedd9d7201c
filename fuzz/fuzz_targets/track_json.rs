//! The track reader on arbitrary text: a typed error or a track, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(track) = inbetween_io::track::load(&text, "fuzz.json") {
        let (a, b) = track.span();
        for k in 0..10 {
            let _ = track.sample(a + (b - a) * k as f64 / 9.0);
        }
    }
});
