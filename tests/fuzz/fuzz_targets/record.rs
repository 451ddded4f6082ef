//! Fuzz target: arbitrary bytes -> text (lossy UTF-8) -> the bench-record reader
//! (`parse_record`). Property: never a panic (a record either reads or is refused with a
//! message naming its line).
#![no_main]

use dtg_synth::format::record::parse_record;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = parse_record("fuzz.txt", &text);
});
