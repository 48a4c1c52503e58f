//! Workspace-level checks that no single crate can make: the lock file holds one
//! egui and one wgpu, CI runs the test command the README gives, and the crates'
//! import graphs have no cycle (`imports`).
//!
//! The helpers here read files relative to the workspace root.

use std::path::{Path, PathBuf};

pub mod imports;

/// The workspace root (this crate lives in `tests/`).
#[must_use]
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// Every version of package `name` recorded in a `Cargo.lock` text.
#[must_use]
pub fn locked_versions(lock: &str, name: &str) -> Vec<String> {
    let mut versions = Vec::new();
    let mut lines = lock.lines().peekable();
    while let Some(line) = lines.next() {
        if line.trim() == format!("name = \"{name}\"")
            && let Some(v) = lines
                .peek()
                .and_then(|l| l.trim().strip_prefix("version = \""))
        {
            versions.push(v.trim_end_matches('"').to_owned());
        }
    }
    versions
}

#[cfg(test)]
mod tests {
    use super::locked_versions;

    #[test]
    fn finds_each_locked_version() {
        let lock = "[[package]]\nname = \"wgpu\"\nversion = \"30.0.2\"\n\n[[package]]\nname = \"wgpu\"\nversion = \"31.0.0\"\n\n[[package]]\nname = \"wgpu-core\"\nversion = \"30.0.2\"\n";
        assert_eq!(locked_versions(lock, "wgpu"), ["30.0.2", "31.0.0"]);
        assert!(locked_versions(lock, "egui").is_empty());
    }
}
