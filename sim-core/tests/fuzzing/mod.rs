//! A small deterministic fuzzer for the parsers that read outside data, shared by the
//! test suites of `omnimod-sim` and `omnimod` (the app includes this file by path).
//!
//! cargo-fuzz (`fuzz/`) explores with coverage feedback but needs nightly and runs for
//! as long as one lets it; this runs a fixed number of cases on stable in every
//! `cargo test`, from a fixed seed, so a failure reproduces from its case number.
//! Its only feedback is the shape of the parser's error messages: an input that
//! gives a message of a new shape joins the corpus, so mutations reach past the
//! first check a parser makes.
//!
//! A parser is fuzzed by one [`Target`] value, listed in its suite's table.

// Each suite uses the parts its targets need.
#![allow(dead_code)]

pub mod exercise_json;
pub mod scenario_json;

use std::collections::HashSet;
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::time::{Duration, Instant};

/// The library's seeded generator: the same numbers on every machine.
pub use omnimod_sim::rng::Rng;

/// One parser under fuzz.
#[derive(Clone, Copy, Debug)]
pub struct Target {
    pub name: &'static str,
    /// Valid inputs the mutations start from.
    pub seeds: fn() -> Vec<Vec<u8>>,
    /// Words the parser gives meaning to; the mutator splices them in.
    pub dictionary: &'static [&'static str],
    /// A structure-aware input: valid-looking, with values near and past the limits.
    /// `None` when byte mutations of the seeds are all this parser needs.
    pub generate: Option<fn(&mut Rng) -> Vec<u8>>,
    /// Feeds one input to the parser and checks its answer; panics on a broken
    /// invariant. Returns the error message, if the input was refused.
    pub check: fn(&[u8]) -> Option<String>,
    /// The longest input made: somewhat past the parser's own size cap.
    pub max_len: usize,
}

/// How the cases of a run are made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    /// [`Target::generate`], then now and then a byte mutation on top.
    Structured,
    /// Byte mutations of the corpus (seeds and inputs that found a new message), and
    /// now and then plain random bytes.
    Raw,
}

/// What a run did, for the suite's output and RELIABILITY.md.
#[derive(Clone, Debug)]
pub struct Report {
    pub cases: usize,
    pub accepted: usize,
    /// Distinct shapes of error message seen (digits and quoted text stripped).
    pub shapes: usize,
    pub corpus: usize,
    pub slowest: Duration,
    /// The slowest case's input, to look into what made it slow.
    pub slowest_input: Vec<u8>,
    pub longest_input: usize,
    pub elapsed: Duration,
}

/// Cases per strategy: `default`, or `OMNIMOD_FUZZ_CASES` if set (a CI can raise it).
/// One test per parser and strategy, all from one seed: adding a parser is one line
/// in the table. The including test crate declares this module as `fuzzing` at its root.
macro_rules! fuzz_tests {
    (seed: $seed:expr; $($name:ident: $target:expr, $strategy:ident, $cases:expr;)*) => {$(
        #[test]
        fn $name() {
            let report = $crate::fuzzing::run(
                &$target,
                $crate::fuzzing::Strategy::$strategy,
                $crate::fuzzing::cases($cases),
                $crate::fuzzing::seed($seed),
            );
            assert_eq!(report.cases, $crate::fuzzing::cases($cases));
        }
    )*};
}
pub(crate) use fuzz_tests;

pub fn cases(default: usize) -> usize {
    std::env::var("OMNIMOD_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The run's seed: fixed, or `OMNIMOD_FUZZ_SEED` (decimal or 0x hex) to explore further.
pub fn seed(default: u64) -> u64 {
    std::env::var("OMNIMOD_FUZZ_SEED")
        .ok()
        .and_then(|v| match v.strip_prefix("0x") {
            Some(hex) => u64::from_str_radix(hex, 16).ok(),
            None => v.parse().ok(),
        })
        .unwrap_or(default)
}

/// Runs `cases` inputs made by `strategy` through `target`. A broken invariant or a
/// panic fails the test, printing the case number, the seed and the input.
pub fn run(target: &Target, strategy: Strategy, cases: usize, seed: u64) -> Report {
    let started = Instant::now();
    let mut rng = Rng::new(seed ^ name_hash(target.name));
    let mut corpus: Vec<Vec<u8>> = (target.seeds)();
    let seeds = corpus.len();
    let mut shapes = HashSet::new();
    let mut report = Report {
        cases,
        accepted: 0,
        shapes: 0,
        corpus: 0,
        slowest: Duration::ZERO,
        slowest_input: Vec::new(),
        longest_input: 0,
        elapsed: Duration::ZERO,
    };
    for case in 0..cases {
        let input = match (strategy, target.generate) {
            (Strategy::Structured, Some(generate)) => {
                let mut input = generate(&mut rng);
                if rng.one_in(4) {
                    mutate(&mut rng, &mut input, &corpus, target);
                }
                input
            }
            _ if rng.one_in(50) => random_bytes(&mut rng, target.max_len),
            _ => {
                let mut input = rng.pick(&corpus).clone();
                mutate(&mut rng, &mut input, &corpus, target);
                input
            }
        };
        report.longest_input = report.longest_input.max(input.len());
        let t0 = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| (target.check)(&input)));
        let took = t0.elapsed();
        if took > report.slowest {
            report.slowest = took;
            report.slowest_input.clone_from(&input);
        }
        match outcome {
            Ok(None) => report.accepted += 1,
            Ok(Some(message)) => {
                // A new kind of refusal: keep the input that reached it. The corpus stays
                // small and its inputs short, so the run's time stays predictable.
                if shapes.insert(shape(&message))
                    && corpus.len() < seeds + MAX_CORPUS
                    && input.len() <= MAX_CORPUS_INPUT
                {
                    corpus.push(input);
                }
            }
            Err(panic) => {
                // The whole input goes to a file: it may be a megabyte.
                let file = std::env::temp_dir().join(format!("fuzz-{}-{case}.bin", target.name));
                let saved = match std::fs::write(&file, &input) {
                    Ok(()) => format!("written to {}", file.display()),
                    Err(e) => format!("not written to {}: {e}", file.display()),
                };
                eprintln!(
                    "fuzz target {} ({strategy:?}, seed {seed:#x}) failed at case {case} on {} bytes ({saved}): {}",
                    target.name,
                    input.len(),
                    escaped(&input, 2000),
                );
                resume_unwind(panic);
            }
        }
    }
    if report.slowest > SLOW / 20 {
        let file = std::env::temp_dir().join(format!("fuzz-{}-slowest.bin", target.name));
        match std::fs::write(&file, &report.slowest_input) {
            Ok(()) => eprintln!("the slowest input is in {}", file.display()),
            Err(e) => eprintln!("the slowest input could not be written: {e}"),
        }
    }
    // Nothing is that slow on purpose: the inputs are capped and every parser is linear.
    assert!(
        report.slowest < SLOW,
        "fuzz target {}: a {}-byte input took {:?}: {}",
        target.name,
        report.slowest_input.len(),
        report.slowest,
        escaped(&report.slowest_input, 2000)
    );
    report.shapes = shapes.len();
    report.corpus = corpus.len();
    report.elapsed = started.elapsed();
    eprintln!(
        "fuzz target {} ({strategy:?}): {} cases, {} accepted, {} message shapes, corpus {}, \
         longest input {} bytes, slowest case {:?} ({} bytes: {}), {:?} in all",
        target.name,
        report.cases,
        report.accepted,
        report.shapes,
        report.corpus,
        report.longest_input,
        report.slowest,
        report.slowest_input.len(),
        escaped(&report.slowest_input, 120),
        report.elapsed,
    );
    report
}

const MAX_CORPUS: usize = 512;
/// The most one case may take (a debug build on a slow, busy machine) before it counts as a hang.
const SLOW: Duration = Duration::from_secs(5);
const MAX_CORPUS_INPUT: usize = 1 << 16;

/// A message with the parts that vary (numbers, quoted text, positions) taken out.
fn shape(message: &str) -> String {
    let mut out = String::new();
    let mut quoted = false;
    for c in message.chars().take(200) {
        match c {
            '`' | '"' | '\'' => {
                quoted = !quoted;
                out.push('~');
            }
            _ if quoted => {}
            '0'..='9' => {
                if !out.ends_with('#') {
                    out.push('#');
                }
            }
            _ => out.push(c),
        }
    }
    out
}

fn name_hash(name: &str) -> u64 {
    name.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn random_bytes(rng: &mut Rng, max_len: usize) -> Vec<u8> {
    // Mostly short, now and then up to the cap.
    let len = if rng.one_in(100) {
        rng.below(max_len + 1)
    } else {
        rng.below(256)
    };
    (0..len).map(|_| rng.byte()).collect()
}

/// Bytes that end strings, numbers, escapes and UTF-8 sequences early.
const INTERESTING: &[u8] = b"\0\x7f\x80\xbf\xc3\xe2\xf0\xff\"\\{}[],:=#&?%+-_./0 \n\t";

/// One to eight stacked byte edits (AFL's "havoc"), keeping the input at most `max_len`.
fn mutate(rng: &mut Rng, input: &mut Vec<u8>, corpus: &[Vec<u8>], target: &Target) {
    for _ in 0..=rng.below(8) {
        let len = input.len();
        match rng.below(10) {
            0 if len > 0 => {
                let i = rng.below(len);
                input[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                input[i] = *rng.pick(INTERESTING);
            }
            2 | 3 if !target.dictionary.is_empty() => {
                let word = rng.pick(target.dictionary).as_bytes();
                let at = rng.below(len + 1);
                input.splice(at..at, word.iter().copied());
            }
            4 if len > 0 => {
                let at = rng.below(len);
                let end = (at + 1 + rng.below(16)).min(len);
                input.drain(at..end);
            }
            5 => input.truncate(rng.below(len + 1)),
            6 if len > 0 => {
                // A run repeated many times: long numbers, deep nesting, huge arrays.
                let at = rng.below(len);
                let end = (at + 1 + rng.below(32)).min(len);
                let piece = input[at..end].to_vec();
                let times = if rng.one_in(500) {
                    target.max_len / piece.len().max(1)
                } else {
                    1 + rng.below(64)
                };
                let extra: Vec<u8> = piece
                    .iter()
                    .copied()
                    .cycle()
                    .take(piece.len() * times)
                    .collect();
                input.splice(end..end, extra);
            }
            7 if !corpus.is_empty() => {
                // Splice: this input's head onto another's tail.
                let other = rng.pick(corpus);
                let cut = rng.below(len + 1);
                let from = rng.below(other.len() + 1);
                input.truncate(cut);
                input.extend_from_slice(&other[from..]);
            }
            8 => {
                let at = rng.below(len + 1);
                input.insert(at, rng.byte());
            }
            _ if len > 1 => {
                let (a, b) = (rng.below(len), rng.below(len));
                input.swap(a, b);
            }
            _ => input.push(rng.byte()),
        }
        input.truncate(target.max_len);
    }
}

/// The input as a Rust byte string, cut at `max` bytes, for the failure message.
pub fn escaped(input: &[u8], max: usize) -> String {
    let shown: String = input
        .iter()
        .take(max)
        .flat_map(|b| std::ascii::escape_default(*b))
        .map(char::from)
        .collect();
    if input.len() > max {
        format!("b\"{shown}\"... ({} more bytes)", input.len() - max)
    } else {
        format!("b\"{shown}\"")
    }
}

/// Checks every refusal message the same way: one non-empty line.
pub fn one_line(message: &str) {
    assert!(!message.trim().is_empty(), "an empty error message");
    assert!(
        !message.contains(['\n', '\r']),
        "an error message of more than one line: {message:?}"
    );
}

/// Checks that a refusal names a field (`name`) and a problem (`why`). The one known
/// exception, until it is fixed: an unknown key that is blank is its own path, so the
/// message names no field (tests/fuzz.rs, `scenario_error_for_an_empty_key_names_no_field`).
pub fn names_the_problem(name: &str, why: &str) {
    let blank_key = name.trim().is_empty() && why.starts_with("unknown field `");
    assert!(
        (blank_key || !name.trim().is_empty()) && !why.trim().is_empty(),
        "a refusal that names no field or no problem: {name:?}: {why:?}"
    );
}
