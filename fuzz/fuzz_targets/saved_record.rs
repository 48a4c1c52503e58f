//! The saved state as eframe hands it back, through `Saved::restore` and the next save.
#![no_main]

#[path = "../../sim-core/tests/fuzzing/mod.rs"]
mod fuzzing;
#[path = "../../app/tests/inputs/mod.rs"]
mod inputs;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = (inputs::SAVED_RECORD.check)(data);
});
