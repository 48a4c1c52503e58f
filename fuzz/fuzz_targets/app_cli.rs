//! The desktop command line (NUL-separated arguments) through `cli::parse`.
#![no_main]

#[path = "../../sim-core/tests/fuzzing/mod.rs"]
mod fuzzing;
#[path = "../../app/tests/inputs/mod.rs"]
mod inputs;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = (inputs::APP_CLI.check)(data);
});
