//! Fuzz target: arbitrary bytes -> text (lossy UTF-8) -> the unit-file reader
//! (`parse_unit`). Properties: never a panic, and every accepted parameter finite and
//! positive (the plausible ranges of the gyro's fields).
#![no_main]

use dtg_synth::format::yaml::parse_unit;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(u) = parse_unit("fuzz.yaml", &text) {
        let gains = u
            .angle_sensor_gain
            .iter()
            .chain(&u.torquer_gain)
            .chain(u.amplifier_gain.iter().flatten());
        for &x in [u.a, u.h].iter().chain(gains) {
            assert!(x.is_finite() && x > 0.0, "unit parameter {x} passed validation");
        }
    }
});
