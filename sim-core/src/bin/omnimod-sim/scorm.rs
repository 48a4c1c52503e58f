//! `omnimod-sim exercise scorm`: a set of built-in exercises and the built web app as a
//! SCORM 1.2 package, the zip an LMS (Moodle, Canvas, Blackboard) imports as one activity.

use std::fs::File;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use omnimod_sim::exercise::builtin;
use serde_json::{Value, json};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::args::{echo, shown};
use crate::manifest::{LAUNCH_PAGE, MANIFEST, Package};

/// The most exercises a package holds: the app reports the stars as SCORM 1.2's score,
/// which goes up to 100 (33 exercises, 99 stars; the app's set would take 50).
const MAX_SET: usize = 33;
/// SCORM 1.2 allows titles of at most 200 characters.
const MAX_TITLE: usize = 200;
/// The most files copied from the app's folder: a built app has a handful, so more means
/// a wrong folder.
const MAX_FILES: usize = 1000;

/// Writes the package and says what it holds.
pub fn run(set: &str, app: &Path, out: &Path, title: Option<&str>) -> Result<Value, String> {
    let (ids, titles) = set_ids(set)?;
    let title = match title {
        Some(t) if t.trim().is_empty() => return Err("--title: the title is empty".to_owned()),
        Some(t) if t.chars().count() > MAX_TITLE => {
            return Err(format!("--title: at most {MAX_TITLE} characters"));
        }
        Some(t) => t.trim().to_owned(),
        None => default_title(&titles),
    };
    let mut app_files = app_files(app)?;
    // A package written into the app's folder before is not part of the next one.
    if let Ok(written) = std::fs::canonicalize(out) {
        app_files.retain(|(_, path)| std::fs::canonicalize(path).ok().as_ref() != Some(&written));
    }
    let mut files: Vec<String> = app_files.iter().map(|(name, _)| name.clone()).collect();
    files.push(LAUNCH_PAGE.to_owned());
    files.sort();
    let package = Package {
        title: &title,
        ids: &ids,
        files: &files,
    };
    let bytes = write_zip(out, &package, &app_files)?;
    Ok(json!({
        "out": out.display().to_string(),
        "exercises": ids,
        "title": title,
        "identifier": package.identifier(),
        "launch": format!("{LAUNCH_PAGE} -> {}", package.app_query()),
        "files": files.len() + 1,
        "bytes": bytes,
    }))
}

/// The built-ins `--set` names, in its order, each once, with their titles.
fn set_ids(set: &str) -> Result<(Vec<String>, Vec<String>), String> {
    let mut ids: Vec<String> = Vec::new();
    let mut titles = Vec::new();
    let mut unknown = Vec::new();
    for id in set.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        if ids.iter().any(|i| i == id) {
            continue;
        }
        match builtin(id) {
            Some(e) => {
                ids.push(e.id);
                titles.push(e.title);
            }
            None => unknown.push(format!("'{}'", echo(id))),
        }
    }
    if !unknown.is_empty() {
        unknown.dedup();
        return Err(format!(
            "--set: no built-in exercise is called {} (see `omnimod-sim exercise list`)",
            unknown.join(", ")
        ));
    }
    if ids.is_empty() {
        return Err("--set: name at least one built-in exercise, e.g. --set lone-rank".to_owned());
    }
    if ids.len() > MAX_SET {
        return Err(format!(
            "--set: {} exercises; a package holds at most {MAX_SET} (SCORM 1.2 scores go up to 100, 3 stars each)",
            ids.len()
        ));
    }
    Ok((ids, titles))
}

/// "Omnimod: Drive a lone module, The rank of a lone module", cut to the title's limit.
fn default_title(titles: &[String]) -> String {
    let full = format!("Omnimod: {}", titles.join(", "));
    if full.chars().count() <= MAX_TITLE {
        return full;
    }
    let cut: String = full.chars().take(MAX_TITLE - 3).collect();
    format!("{}...", cut.trim_end())
}

/// Every file of the built app, by its name in the package; refuses a folder that is not
/// a built app.
fn app_files(app: &Path) -> Result<Vec<(String, PathBuf)>, String> {
    let hint = "build the web version first (bash scripts/web-build.sh writes dist/)";
    if !app.is_dir() {
        return Err(format!("--app {}: no such folder; {hint}", shown(app)));
    }
    if !app.join("index.html").is_file() {
        return Err(format!("--app {}: has no index.html; {hint}", shown(app)));
    }
    let mut files = Vec::new();
    collect(app, "", &mut files)?;
    if !files.iter().any(|(name, _)| name.ends_with(".wasm")) {
        return Err(format!(
            "--app {}: has no .wasm file (the app itself); {hint}",
            shown(app)
        ));
    }
    // The package's own files replace any a previous package left in the folder.
    files.retain(|(name, _)| name != MANIFEST && name != LAUNCH_PAGE);
    files.sort();
    Ok(files)
}

fn collect(dir: &Path, prefix: &str, out: &mut Vec<(String, PathBuf)>) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("--app {}: {e}", shown(dir)))?;
    for entry in entries {
        let entry = entry.map_err(|e| format!("--app {}: {e}", shown(dir)))?;
        let path = entry.path();
        let Some(name) = entry.file_name().to_str().map(str::to_owned) else {
            return Err(format!(
                "--app: {} has a name that is not UTF-8, which a package cannot hold",
                shown(&path)
            ));
        };
        let name = format!("{prefix}{name}");
        if path.is_dir() {
            collect(&path, &format!("{name}/"), out)?;
        } else if path.is_file() {
            out.push((name, path));
        }
        if out.len() > MAX_FILES {
            return Err(format!(
                "--app: more than {MAX_FILES} files; is this the built app's folder?"
            ));
        }
    }
    Ok(())
}

/// Writes the zip beside `out` and moves it there once whole, so a failure leaves no
/// half package. Returns its size.
fn write_zip(
    out: &Path,
    package: &Package<'_>,
    app_files: &[(String, PathBuf)],
) -> Result<u64, String> {
    let mut partial = out.as_os_str().to_owned();
    partial.push(".part");
    let partial = PathBuf::from(partial);
    let result = fill(&partial, package, app_files).and_then(|()| {
        std::fs::rename(&partial, out).map_err(|e| format!("--out {}: {e}", shown(out)))?;
        std::fs::metadata(out)
            .map(|m| m.len())
            .map_err(|e| format!("--out {}: {e}", shown(out)))
    });
    if result.is_err() {
        // Nothing useful is left in a partial package; a failure to remove it changes nothing.
        let _ = std::fs::remove_file(&partial);
    }
    result
}

fn fill(path: &Path, package: &Package<'_>, app_files: &[(String, PathBuf)]) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("--out {}: {e}", shown(path));
    let file = File::create(path).map_err(|e| fail(&e))?;
    let mut zip = ZipWriter::new(file);
    // The default time (1980-01-01) keeps the same inputs giving the same bytes.
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut add = |name: &str, bytes: &[u8]| -> Result<(), String> {
        zip.start_file(name, options).map_err(|e| fail(&e))?;
        zip.write_all(bytes).map_err(|e| fail(&e))
    };
    add(MANIFEST, package.manifest().as_bytes())?;
    add(LAUNCH_PAGE, package.launch_page().as_bytes())?;
    for (name, source) in app_files {
        let mut bytes = Vec::new();
        File::open(source)
            .and_then(|mut f| f.read_to_end(&mut bytes))
            .map_err(|e| format!("--app: {}: {e}", shown(source)))?;
        add(name, &bytes)?;
    }
    zip.finish().map_err(|e| fail(&e))?;
    Ok(())
}
