//! Exercise files through `Exercise::from_json`: an accepted one survives its own round trip; a refused one gets one line naming the field.
#![no_main]

#[path = "../../sim-core/tests/fuzzing/mod.rs"]
mod fuzzing;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = (fuzzing::exercise_json::EXERCISE.check)(data);
});
