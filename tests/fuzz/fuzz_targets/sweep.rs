//! Fuzz target: arbitrary bytes -> text (lossy UTF-8) -> the sweep-file readers
//! (`parse_sweep`, `plan_sweep`). Properties: never a panic, and a sweep that passes
//! holds at least one spec and no more than the documented limit.
#![no_main]

use dtg_synth::format::yaml::{parse_sweep, plan_sweep};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(plan) = plan_sweep("fuzz.yaml", &text) {
        drop(plan);
        if let Ok(def) = parse_sweep("fuzz.yaml", &text) {
            assert!(!def.points.is_empty(), "an empty sweep passed validation");
            assert!(def.points.len() <= dtg_synth::sweep::MAX_SWEEP_SPECS);
        }
    }
});
