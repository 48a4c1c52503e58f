//! The checker's worst case per built-in exercise: a driving goal's longest attempt
//! (one moving segment lasting the exercise's whole time limit, then the wait for
//! rest), a question's reference answer. Each must stay well under a second: the page
//! and the grader run checks while a student waits.
#![allow(clippy::unwrap_used)]

use omnimod_sim::Attempt;
use omnimod_sim::exercise::{BUILTIN, Goal, builtin, check};

fn main() {
    divan::main();
}

fn ids() -> Vec<&'static str> {
    BUILTIN.iter().map(|(id, _)| *id).collect()
}

/// What costs the checker most for `id`.
fn worst(id: &str) -> (omnimod_sim::Exercise, Attempt) {
    let e = builtin(id).unwrap();
    let attempt = match e.goal {
        Goal::Reach(_) => Attempt::from_json(&format!(
            r#"{{"routine": [{{"twist": {{"vx": 40, "vy": 10, "omega": 0.05}}, "duration": {}}}]}}"#,
            e.time_limit()
        ))
        .unwrap(),
        Goal::Question(_) => e.solution.clone(),
    };
    (e, attempt)
}

#[divan::bench(args = ids(), sample_count = 5, sample_size = 1)]
fn check_longest_attempt(bencher: divan::Bencher<'_, '_>, id: &str) {
    let (e, attempt) = worst(id);
    bencher.bench_local(|| check(divan::black_box(&e), divan::black_box(&attempt)));
}
