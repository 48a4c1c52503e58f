//! The workspace as CI sees it.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use omnimod_tests::{locked_versions, workspace_root};

fn read(path: &str) -> String {
    std::fs::read_to_string(workspace_root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn lock_file_holds_exactly_one_egui_and_one_wgpu() {
    let lock = read("Cargo.lock");
    for name in ["egui", "wgpu", "eframe", "egui-wgpu", "winit", "glam"] {
        let versions = locked_versions(&lock, name);
        assert_eq!(
            versions.len(),
            1,
            "{name}: {versions:?} (two versions mean two incompatible sets of types)"
        );
    }
    assert!(locked_versions(&lock, "egui")[0].starts_with("0.37."));
    assert!(locked_versions(&lock, "wgpu")[0].starts_with("30."));
    assert!(locked_versions(&lock, "glam")[0].starts_with("0.34."));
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

#[test]
fn the_web_build_does_not_pull_cli_only_dependencies() {
    // The library's dependencies are maths and serde only; the CLI parses with std.
    let manifest = read("sim-core/Cargo.toml");
    let deps = manifest
        .split("[dependencies]")
        .nth(1)
        .unwrap()
        .split("\n[")
        .next()
        .unwrap();
    let names: Vec<&str> = deps
        .lines()
        .filter_map(|l| l.split(['.', '=']).next().map(str::trim))
        .filter(|n| !n.is_empty() && !n.starts_with('#'))
        .collect();
    assert_eq!(
        names,
        [
            "glam",
            "serde",
            "serde_json",
            "thiserror",
            "serde_path_to_error"
        ]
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
    assert!(kinds.contains(&("locked", true)), "{:?}", run.events);
    assert!(kinds.contains(&("separated", true)), "{:?}", run.events);
}
