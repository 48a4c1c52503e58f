//! The workspace as CI sees it.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use omnimod_sim::FloorEventKind as Kind;
use omnimod_tests::{locked_versions, workspace_root};

fn read(path: &str) -> String {
    std::fs::read_to_string(workspace_root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn lock_file_holds_exactly_one_egui_and_one_wgpu() {
    let lock = read("Cargo.lock");
    for name in ["egui", "wgpu", "eframe", "egui-wgpu", "winit"] {
        let versions = locked_versions(&lock, name);
        assert_eq!(
            versions.len(),
            1,
            "{name}: {versions:?} (two versions mean two incompatible sets of types)"
        );
    }
    assert!(locked_versions(&lock, "egui")[0].starts_with("0.37."));
    assert!(locked_versions(&lock, "wgpu")[0].starts_with("30."));
    assert!(
        locked_versions(&lock, "glam")
            .iter()
            .any(|v| v.starts_with("0.34."))
    );
}

#[test]
fn the_app_builds_on_glam_034_and_only_rapier_brings_another() {
    // rapier 0.36 works in glam 0.33 (through nalgebra's conversions, whose other optional
    // glam versions the lock lists but nothing builds); floor/multibody converts at one
    // boundary. Any third glam, or 0.33 reaching past rapier, would be two sets of types.
    for target in [None, Some("wasm32-unknown-unknown")] {
        let mut args = vec!["-p", "omnimod", "--format", "{p}"];
        args.extend(target.iter().flat_map(|t| ["--target", *t]));
        let built = packages(&args);
        let glams: Vec<_> = built.iter().filter(|p| p.starts_with("glam v")).collect();
        assert_eq!(glams.len(), 2, "{target:?}: {glams:?}");
        assert!(
            glams.iter().any(|g| g.starts_with("glam v0.34.")),
            "{glams:?}"
        );
        // What uses glam 0.33 directly: rapier's maths crates, none of ours.
        let mut inverse = vec!["-p", "omnimod", "-i", "glam@0.33", "--depth", "1"];
        inverse.extend(["--format", "{p}"]);
        inverse.extend(target.iter().flat_map(|t| ["--target", *t]));
        let users = packages(&inverse);
        assert!(users.iter().any(|p| p.starts_with("glamx ")), "{users:?}");
        let ours: Vec<_> = users.iter().filter(|p| p.starts_with("omnimod")).collect();
        assert!(
            ours.is_empty(),
            "our crates use glam 0.33 directly: {ours:?}"
        );
    }
}

/// `cargo tree` lines for `args`, each "name vX.Y.Z" (with `--format {p}`), deduplicated.
fn packages(args: &[&str]) -> Vec<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let out = std::process::Command::new(cargo)
        .current_dir(workspace_root())
        .args([
            "tree",
            "--offline",
            "--locked",
            "-e",
            "normal",
            "--prefix",
            "none",
        ])
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "cargo tree {args:?}: {stderr}");
    let mut lines: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| l.trim_end_matches(" (*)").trim().to_owned())
        .collect();
    lines.sort();
    lines.dedup();
    lines
}

#[test]
fn ci_runs_the_readme_test_command() {
    let readme = read("README.md");
    let ci = read(".ci/run");
    let command = "bash scripts/check.sh";
    assert!(readme.contains(command), "README.md must give `{command}`");
    assert!(
        ci.lines().any(|l| l.trim_start().starts_with(command)),
        ".ci/run must call `{command}`"
    );
}

/// The packages in `cargo tree`'s normal-dependency tree for `args` (names only).
fn dependency_tree(args: &[&str]) -> Vec<String> {
    let mut names: Vec<String> = packages(args)
        .iter()
        .filter_map(|l| l.split_whitespace().next().map(str::to_owned))
        .collect();
    names.sort();
    names.dedup();
    names
}

/// Dependencies only omnimod-sim's command line needs (argument parsing, CSV output, SCORM zips).
const CLI_ONLY: [&str; 5] = ["clap", "clap_builder", "csv", "csv-core", "zip"];
/// What only the desktop binary needs: its command line, native dialogs, atomic saves.
/// (The page exports its run as CSV too, so `csv` is not among them.)
const DESKTOP_ONLY: [&str; 4] = ["clap", "clap_builder", "rfd", "tempfile"];

#[test]
fn the_web_build_does_not_pull_cli_only_dependencies() {
    // The app's wasm32 build: what the web page links.
    let web = dependency_tree(&["-p", "omnimod", "--target", "wasm32-unknown-unknown"]);
    assert!(web.iter().any(|n| n == "omnimod-sim"), "{web:?}");
    let found: Vec<_> = web
        .iter()
        .filter(|n| DESKTOP_ONLY.contains(&n.as_str()))
        .collect();
    assert!(found.is_empty(), "the web build pulls {found:?}");
    // The desktop has them, so the check above looks for the right names.
    let desktop = dependency_tree(&["-p", "omnimod"]);
    assert!(
        DESKTOP_ONLY.iter().all(|n| desktop.iter().any(|c| c == n)),
        "{desktop:?}"
    );
    // The model library as the workspace depends on it (no default features).
    let lib = dependency_tree(&["-p", "omnimod-sim", "--no-default-features"]);
    let found: Vec<_> = lib
        .iter()
        .filter(|n| CLI_ONLY.contains(&n.as_str()))
        .collect();
    assert!(
        found.is_empty(),
        "omnimod-sim without its CLI pulls {found:?}"
    );
    // The CLI itself has them, so the check above looks for the right names.
    let cli = dependency_tree(&["-p", "omnimod-sim"]);
    assert!(
        CLI_ONLY.iter().all(|n| cli.iter().any(|c| c == n)),
        "{cli:?}"
    );
}

#[test]
fn the_readmes_scenario_file_reads_and_its_events_all_happen() {
    let readme = read("README.md");
    let start = readme.find("```json\n").expect("a JSON example") + "```json\n".len();
    let text = &readme[start..start + readme[start..].find("```").expect("closed")];
    let scenario = omnimod_sim::Scenario::from_json(text).unwrap_or_else(|e| panic!("{e}"));
    let run = omnimod_sim::run_floor(&scenario, scenario.floor.model, |_, _| {}).unwrap();
    assert_eq!(run.unreached_events, 0);
    let kinds: Vec<_> = run.events.iter().map(|e| (e.kind, e.ok)).collect();
    assert!(kinds.contains(&(Kind::Locked, true)), "{:?}", run.events);
    assert!(kinds.contains(&(Kind::Separated, true)), "{:?}", run.events);
}
