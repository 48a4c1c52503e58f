//! Students' attempt files through `Attempt::from_json`, then (when short) the checker against a built-in exercise.
#![no_main]

#[path = "../../sim-core/tests/fuzzing/mod.rs"]
mod fuzzing;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = (fuzzing::exercise_json::ATTEMPT.check)(data);
});
