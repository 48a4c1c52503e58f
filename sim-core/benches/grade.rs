//! Grading a class: 30 hand-ins of 10 built-in exercises each, every attempt the
//! student's own variant's answer key, graded through `HandIn::grade` as
//! `omnimod-sim exercise grade` grades them. The mix holds driving goals in the
//! kinematic model (walls, docking) and in the contact model (`slippery-floor`), and
//! questions, one of which runs its routine in the contact model (`encoder-odometry`).
//! The issue asks for a class under 10 s on the 2-core development VM.
#![allow(clippy::unwrap_used)]

use std::collections::BTreeMap;

use omnimod_sim::Exercise;
use omnimod_sim::exercise::{HAND_IN_KIND, HAND_IN_VERSION, HandIn, Handed, builtins};

fn main() {
    divan::main();
}

const STUDENTS: usize = 30;

const EXERCISES: [&str; 10] = [
    "lone-drive",
    "parallel-park",
    "tight-slot",
    "couple-and-strafe",
    "motor-limit",
    "dock-alignment",
    "slippery-floor",
    "lone-rank",
    "encoder-odometry",
    "singular-pitch",
];

/// The built-ins by id, parsed once, as the command does before grading.
fn library() -> BTreeMap<String, Exercise> {
    builtins().into_iter().map(|e| (e.id.clone(), e)).collect()
}

/// Each student's hand-in: their variant's solution of every exercise, claimed honestly.
fn class(library: &BTreeMap<String, Exercise>) -> Vec<HandIn> {
    (1..=STUDENTS)
        .map(|i| {
            let student = format!("Student {i}");
            let exercises = EXERCISES
                .iter()
                .map(|id| {
                    let e = library[*id].for_student(&student).unwrap();
                    Handed {
                        id: (*id).to_owned(),
                        seed: Some(e.variant),
                        attempt: e.solution,
                        tries: 1,
                        hints: 0,
                        answer_shown: false,
                        passed: true,
                        stars: 3,
                    }
                })
                .collect();
            HandIn {
                version: HAND_IN_VERSION,
                kind: HAND_IN_KIND.to_owned(),
                student,
                set: None,
                app_version: env!("CARGO_PKG_VERSION").to_owned(),
                exercises,
            }
        })
        .collect()
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn grade_a_class_of_30_hand_ins_of_10_exercises(bencher: divan::Bencher<'_, '_>) {
    let library = library();
    let class = class(&library);
    // A failing attempt may stop early: the figure is only honest if every one passes.
    let passed = class
        .iter()
        .flat_map(|h| h.grade(|id| library.get(id).cloned()))
        .filter(|g| g.passed && !g.tampered)
        .count();
    assert_eq!(passed, STUDENTS * EXERCISES.len());
    bencher.bench_local(|| {
        divan::black_box(&class)
            .iter()
            .map(|h| h.grade(|id| library.get(id).cloned()))
            .collect::<Vec<_>>()
    });
}

/// The same class, one exercise at a time: where the class's time goes.
#[divan::bench(args = EXERCISES, sample_count = 5, sample_size = 1)]
fn grade_one_exercise_for_30_students(bencher: divan::Bencher<'_, '_>, id: &str) {
    let library = library();
    let class: Vec<HandIn> = class(&library)
        .into_iter()
        .map(|mut h| {
            h.exercises.retain(|e| e.id == id);
            h
        })
        .collect();
    bencher.bench_local(|| {
        divan::black_box(&class)
            .iter()
            .map(|h| h.grade(|id| library.get(id).cloned()))
            .collect::<Vec<_>>()
    });
}
