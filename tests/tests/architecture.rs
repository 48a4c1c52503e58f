//! The layout ARCHITECTURE.md describes, checked: no crate has an import cycle
//! between its files, and the app's `state/` knows no egui, no panel and no shell.

use omnimod_tests::imports::{Crate, code_of, cycles};
use omnimod_tests::workspace_root;

/// Every crate of the workspace with a `src/` folder.
const CRATES: [&str; 5] = ["sim-core", "shaders", "scene", "app", "tests"];

#[test]
fn no_crate_has_an_import_cycle() {
    let root = workspace_root();
    let mut read = 0;
    let mut found = Vec::new();
    for name in CRATES {
        let src = root.join(name).join("src");
        if !src.is_dir() {
            continue;
        }
        let krate = match Crate::read(&src) {
            Ok(k) => k,
            Err(e) => panic!("cannot read {}: {e}", src.display()),
        };
        read += krate.files.len();
        for cycle in cycles(&krate.edges()) {
            let files: Vec<String> = cycle
                .iter()
                .map(|m| format!("{name}::{}", m.join("::")))
                .collect();
            found.push(files.join(" <-> "));
        }
    }
    assert!(read > 100, "only {read} source files were read");
    assert!(found.is_empty(), "import cycles:\n{}", found.join("\n"));
}

#[test]
fn the_apps_state_knows_no_egui_panel_or_shell() {
    let src = workspace_root().join("app/src");
    let krate = match Crate::read(&src) {
        Ok(k) => k,
        Err(e) => panic!("cannot read {}: {e}", src.display()),
    };
    let forbidden = [
        "egui",
        "eframe",
        "egui_plot",
        "crate::panels",
        "crate::widgets",
        "crate::app",
        "crate::io",
        "crate::platform",
        "crate::command",
    ];
    let mut state_files = 0;
    let mut offences = Vec::new();
    for (module, text) in &krate.files {
        if module.first().map(String::as_str) != Some("state") {
            continue;
        }
        state_files += 1;
        let code = code_of(text);
        for word in forbidden {
            let named = code.match_indices(word).any(|(i, _)| {
                let before = code[..i].chars().next_back();
                let after = code[i + word.len()..].chars().next();
                let boundary =
                    |c: Option<char>| c.is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
                boundary(before) && boundary(after)
            });
            if named {
                offences.push(format!("state::{} names {word}", module.join("::")));
            }
        }
    }
    assert!(
        state_files >= 10,
        "only {state_files} files under app/src/state"
    );
    assert!(offences.is_empty(), "{}", offences.join("\n"));
}

/// True when `word` appears in `code` as a whole identifier.
fn names(code: &str, word: &str) -> bool {
    code.match_indices(word).any(|(i, _)| {
        let before = code[..i].chars().next_back();
        let after = code[i + word.len()..].chars().next();
        let boundary = |c: Option<char>| c.is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        boundary(before) && boundary(after)
    })
}

#[test]
fn only_the_multibody_model_knows_rapier() {
    // rapier's types (and the nalgebra and glam 0.33 it brings) stop at floor/multibody:
    // the rest of the model core, the scene and the app read glam 0.34 snapshots.
    let mut rapier_files = 0;
    let mut offences = Vec::new();
    for name in CRATES {
        let src = workspace_root().join(name).join("src");
        let krate = match Crate::read(&src) {
            Ok(k) => k,
            Err(e) => panic!("cannot read {}: {e}", src.display()),
        };
        for (module, text) in &krate.files {
            let code = code_of(text);
            let knows = ["rapier3d_f64", "nalgebra", "parry3d_f64"]
                .iter()
                .any(|w| names(&code, w));
            let inside =
                name == "sim-core" && module.starts_with(&["floor".into(), "multibody".into()]);
            if knows && inside {
                rapier_files += 1;
            } else if knows {
                offences.push(format!("{name}::{}", module.join("::")));
            }
        }
    }
    assert!(
        rapier_files >= 1,
        "the multibody model names rapier nowhere"
    );
    assert!(
        offences.is_empty(),
        "rapier outside floor/multibody: {}",
        offences.join(", ")
    );
}
