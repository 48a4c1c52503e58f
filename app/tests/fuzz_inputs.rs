//! Bounded fuzzing of the app's parsers of outside data: shared links (fragments and
//! query strings), the desktop command line, the saved state. Every input gets an
//! answer (a value in range, or a one-line error saying what is wrong) and none
//! panics. Deterministic; `OMNIMOD_FUZZ_CASES` and `OMNIMOD_FUZZ_SEED` run more or
//! others. The engine is sim-core's; counts and timings are in RELIABILITY.md.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

#[path = "../../sim-core/tests/fuzzing/mod.rs"]
mod fuzzing;
mod inputs;

fuzzing::fuzz_tests! {
    seed: 0x11_4b5;
    share_link_structured: inputs::SHARE_LINK, Structured, 20_000;
    share_link_raw_bytes: inputs::SHARE_LINK, Raw, 30_000;
    app_cli_arguments: inputs::APP_CLI, Raw, 30_000;
    saved_record_raw_bytes: inputs::SAVED_RECORD, Raw, 20_000;
}

/// Regression for a finding of this fuzzer: the app's command line quoted an unknown
/// argument as it is, so one holding a line break printed a broken error line.
#[test]
fn app_cli_error_escapes_a_line_break() {
    let stop = omnimod::platform::cli::parse(["--fast\nest"]).expect_err("unknown");
    let first = stop.text.lines().next().unwrap_or_default();
    assert!(first.contains("'--fast\\nest'"), "{}", stop.text);
    assert_eq!(stop.code, 2);
}
