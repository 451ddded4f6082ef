//! Fuzz target: arbitrary bytes -> text (lossy UTF-8) -> the unit-file readers
//! (`parse_unit`, and `parse_unit_file`, which also reads calibrate's fitted unit.yaml
//! with its compensator). Properties: never a panic, every accepted parameter finite and
//! positive, and an accepted compensator within the design files' limits.
#![no_main]

use dtg_synth::format::yaml::{parse_unit, parse_unit_file, UnitFile};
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
    if let Ok(UnitFile::Fitted {
        log_params,
        compensator,
    }) = parse_unit_file("fuzz.yaml", &text)
    {
        assert!(log_params.iter().all(|x| x.is_finite()), "{log_params:?}");
        if let Some(Some(c)) = compensator {
            assert!(c.num.len() <= 33 && c.den.len() <= 33);
            for &x in c.num.iter().chain(&c.den) {
                assert!(
                    x == 0.0 || (1e-100..=1e100).contains(&x.abs()),
                    "compensator coefficient {x} passed validation"
                );
            }
        }
    }
});
