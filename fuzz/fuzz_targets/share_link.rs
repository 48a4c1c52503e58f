//! Shared links (a whole address, `#scenario=...`, or the fragment) through `share::from_link`.
#![no_main]

#[path = "../../sim-core/tests/fuzzing/mod.rs"]
mod fuzzing;
#[path = "../../app/tests/inputs/mod.rs"]
mod inputs;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = (inputs::SHARE_LINK.check)(data);
});
