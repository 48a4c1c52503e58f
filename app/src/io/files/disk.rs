//! The desktop dialog's work on the disk, apart from its UI so that it can be
//! tested on a temporary folder.

use std::fs::{self, File, OpenOptions};
use std::io::{self, Read as _, Write as _};
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use omnimod_sim::limits;

/// Most entries a folder shows: a downloads folder of 50 000 files stays quick to draw.
pub const MAX_ENTRIES: usize = 2000;
/// Entries looked at in one folder, matching or not, so that a folder of millions
/// of other files cannot stall a frame.
const MAX_SCANNED: usize = 20 * MAX_ENTRIES;

/// A folder or file in a listing. `name` is for showing (lossy if the name is
/// not UTF-8); `path` is what opening it uses.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    pub name: String,
    pub path: PathBuf,
}

/// A folder's sub-folders and matching files, each sorted by name.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Listing {
    pub folders: Vec<Entry>,
    pub files: Vec<Entry>,
    /// Entries were left out to respect the caps.
    pub truncated: bool,
}

impl Listing {
    pub fn count(&self) -> usize {
        self.folders.len() + self.files.len()
    }
}

/// The visible sub-folders of `folder` and its files ending in `.extension`
/// (every file when `extension` is empty). Hidden entries (".git", our own
/// temporary files) are left out; an entry that cannot be inspected is skipped.
pub fn list_folder(folder: &Path, extension: &str) -> io::Result<Listing> {
    let mut listing = Listing::default();
    for (scanned, entry) in fs::read_dir(folder)?.enumerate() {
        if scanned == MAX_SCANNED || listing.count() == MAX_ENTRIES {
            listing.truncated = true;
            break;
        }
        let Ok(entry) = entry else { continue };
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') {
            continue;
        }
        let Ok(kind) = entry.file_type() else {
            continue;
        };
        let path = entry.path();
        // A link counts as what it points to; a broken one as neither.
        let (is_folder, is_file) = if kind.is_symlink() {
            (path.is_dir(), path.is_file())
        } else {
            (kind.is_dir(), kind.is_file())
        };
        if is_folder {
            listing.folders.push(Entry { name, path });
        } else if is_file && has_extension(&path, extension) {
            listing.files.push(Entry { name, path });
        }
    }
    for entries in [&mut listing.folders, &mut listing.files] {
        entries.sort_by_cached_key(|e| (e.name.to_lowercase(), e.name.clone()));
    }
    Ok(listing)
}

/// Whether `path` ends in `.extension`, ignoring case ("Run.JSON" is a scenario
/// too); an empty `extension` matches everything.
pub fn has_extension(path: &Path, extension: &str) -> bool {
    let extension = extension.trim_start_matches('.');
    extension.is_empty()
        || path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case(extension))
}

/// The file `name` (as typed) in `folder`, refusing what is not a plain file name.
pub fn file_in(folder: &Path, name: &str) -> Result<PathBuf, String> {
    let name = name.trim();
    if name.is_empty() {
        return Err("type a file name".to_owned());
    }
    if name.contains(['/', '\\', '\0']) {
        return Err(format!(
            "\"{name}\" is not a file name: it may not contain / or \\ (pick the folder above)"
        ));
    }
    if name == "." || name == ".." {
        return Err(format!("\"{name}\" is not a file name"));
    }
    Ok(folder.join(name))
}

/// Where a save of `name` in `folder` goes: `.extension` is added when missing,
/// so that the file shows up in the open dialog later.
pub fn save_path(folder: &Path, name: &str, extension: &str) -> Result<PathBuf, String> {
    let path = file_in(folder, name)?;
    let extension = extension.trim_start_matches('.');
    if has_extension(&path, extension) {
        return Ok(path);
    }
    let mut with_extension = path.into_os_string();
    with_extension.push(".");
    with_extension.push(extension);
    Ok(PathBuf::from(with_extension))
}

/// `folder` as an absolute path without `.` and `..`, for showing and for
/// walking up. Lexical, like a shell's `cd`: `link/..` is the folder holding `link`.
pub fn clean_folder(folder: &Path) -> PathBuf {
    let absolute = std::path::absolute(folder).unwrap_or_else(|_| folder.to_path_buf());
    let mut clean = PathBuf::new();
    for part in absolute.components() {
        match part {
            Component::CurDir => {}
            Component::ParentDir => {
                clean.pop();
            }
            other => clean.push(other),
        }
    }
    clean
}

/// The folder the dialog starts in when it has none remembered.
pub fn start_folder() -> PathBuf {
    std::env::current_dir().unwrap_or_else(|_| PathBuf::from(std::path::MAIN_SEPARATOR_STR))
}

/// The name to show for `path` in messages.
pub fn display_name(path: &Path) -> String {
    path.file_name()
        .unwrap_or(path.as_os_str())
        .to_string_lossy()
        .into_owned()
}

/// The text of the file at `path`, refusing a file over `limits::FILE_BYTES` or
/// one that is not UTF-8 (nothing is loaded then). The message names the file.
pub fn read_text(path: &Path) -> Result<String, String> {
    let name = display_name(path);
    let cannot = |e: io::Error| format!("cannot open {name}: {e}");
    let file = File::open(path).map_err(cannot)?;
    let meta = file.metadata().map_err(cannot)?;
    if meta.is_dir() {
        return Err(format!("{name} is a folder, not a file"));
    }
    let too_large = |bytes: u64| {
        format!(
            "{name} has {bytes} bytes; a file may have at most {} bytes",
            limits::FILE_BYTES
        )
    };
    let max = u64::try_from(limits::FILE_BYTES).unwrap_or(u64::MAX);
    if meta.len() > max {
        return Err(too_large(meta.len()));
    }
    // The size can lie (a file still growing, a device): read one byte past the cap at most.
    let mut bytes = Vec::new();
    file.take(max.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() > limits::FILE_BYTES {
        return Err(too_large(meta.len().max(max.saturating_add(1))));
    }
    String::from_utf8(bytes).map_err(|_| format!("{name} is not a text file (UTF-8)"))
}

/// Writes `bytes` to `path` so that it holds either the old contents or the new,
/// never half of them (a crash, a full disk): a temporary file in the same folder
/// (so that the rename stays on one file system), flushed to disk, then renamed over.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "the path has no file name"))?;
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let (temp, mut file) = create_temp(folder, &name.to_string_lossy())?;
    let written = (|| {
        file.write_all(bytes)?;
        file.sync_all()?;
        // Replacing a file keeps its permissions (a read-only-to-others file stays so).
        if let Ok(old) = fs::metadata(path) {
            fs::set_permissions(&temp, old.permissions())?;
        }
        drop(file);
        fs::rename(&temp, path)
    })();
    if written.is_err() {
        // Best effort: the error that matters is the one returned.
        fs::remove_file(&temp).ok();
    }
    written
}

/// A new hidden file next to the target. Unique across threads and processes
/// (the process id and a counter), and `create_new` never reuses a leftover.
fn create_temp(folder: &Path, name: &str) -> io::Result<(PathBuf, File)> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let mut tries = 0;
    loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let temp = folder.join(format!(".{name}.{}-{n}.tmp", std::process::id()));
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(file) => return Ok((temp, file)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists && tries < 100 => tries += 1,
            Err(e) => return Err(e),
        }
    }
}

/// A fresh folder under the system's temporary folder, removed when dropped.
#[cfg(test)]
pub struct TempFolder(pub PathBuf);

#[cfg(test)]
impl TempFolder {
    pub fn new(test: &str) -> Self {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let path =
            std::env::temp_dir().join(format!("omnimod-files-{test}-{}-{n}", std::process::id()));
        fs::remove_dir_all(&path).ok();
        fs::create_dir_all(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Self(path)
    }

    pub fn file(&self, name: &str, contents: &[u8]) -> PathBuf {
        let path = self.0.join(name);
        fs::write(&path, contents).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        path
    }
}

#[cfg(test)]
impl Drop for TempFolder {
    fn drop(&mut self) {
        fs::remove_dir_all(&self.0).ok();
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn names(entries: &[Entry]) -> Vec<&str> {
        entries.iter().map(|e| e.name.as_str()).collect()
    }

    #[test]
    fn listing_puts_folders_first_sorted_and_filters_files() {
        let dir = TempFolder::new("listing");
        for folder in ["zeta", "Alpha", "beta", ".git"] {
            fs::create_dir(dir.0.join(folder)).unwrap();
        }
        for file in [
            "b.json",
            "A.JSON",
            "c.txt",
            "noext",
            ".hidden.json",
            "d.json.bak",
        ] {
            dir.file(file, b"{}");
        }
        let listing = list_folder(&dir.0, "json").unwrap();
        assert_eq!(names(&listing.folders), ["Alpha", "beta", "zeta"]);
        assert_eq!(names(&listing.files), ["A.JSON", "b.json"]);
        assert!(!listing.truncated);
        assert_eq!(listing.files[1].path, dir.0.join("b.json"));

        let every_file = list_folder(&dir.0, "").unwrap();
        assert_eq!(
            names(&every_file.files),
            ["A.JSON", "b.json", "c.txt", "d.json.bak", "noext"]
        );
        assert_eq!(list_folder(&dir.0, ".json").unwrap(), listing);
    }

    #[test]
    fn a_huge_folder_is_capped() {
        let dir = TempFolder::new("huge");
        for i in 0..MAX_ENTRIES + 10 {
            dir.file(&format!("{i:05}.json"), b"");
        }
        let listing = list_folder(&dir.0, "json").unwrap();
        assert_eq!(listing.count(), MAX_ENTRIES);
        assert!(listing.truncated);
    }

    #[test]
    fn a_missing_folder_is_an_error_not_a_panic() {
        let dir = TempFolder::new("missing");
        let err = list_folder(&dir.0.join("nowhere"), "json").unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::NotFound);
        let file = dir.file("plain.json", b"{}");
        assert!(list_folder(&file, "json").is_err());
    }

    #[cfg(unix)]
    #[test]
    fn links_count_as_what_they_point_to() {
        let dir = TempFolder::new("links");
        fs::create_dir(dir.0.join("real")).unwrap();
        dir.file("real.json", b"{}");
        std::os::unix::fs::symlink(dir.0.join("real"), dir.0.join("to-folder")).unwrap();
        std::os::unix::fs::symlink(dir.0.join("real.json"), dir.0.join("to-file.json")).unwrap();
        std::os::unix::fs::symlink(dir.0.join("gone"), dir.0.join("broken.json")).unwrap();
        let listing = list_folder(&dir.0, "json").unwrap();
        assert_eq!(names(&listing.folders), ["real", "to-folder"]);
        assert_eq!(names(&listing.files), ["real.json", "to-file.json"]);
    }

    #[test]
    fn save_paths_get_the_extension_and_refuse_bad_names() {
        let folder = Path::new("/data");
        assert_eq!(
            save_path(folder, " run ", "json").unwrap(),
            folder.join("run.json")
        );
        assert_eq!(
            save_path(folder, "run.JSON", "json").unwrap(),
            folder.join("run.JSON")
        );
        assert_eq!(
            save_path(folder, "run.v2", ".json").unwrap(),
            folder.join("run.v2.json")
        );
        assert_eq!(save_path(folder, "run", "").unwrap(), folder.join("run"));
        for bad in ["", "  ", "a/b", "..\\x", ".", "..", "a\0b"] {
            let err = save_path(folder, bad, "json").unwrap_err();
            assert!(!err.contains('\n'), "{err}");
        }
        assert_eq!(file_in(folder, "x.json").unwrap(), folder.join("x.json"));
    }

    #[test]
    fn folders_are_cleaned_for_walking_up() {
        let dir = TempFolder::new("clean");
        let messy = dir.0.join("a").join("..").join(".").join("b");
        assert_eq!(clean_folder(&messy), dir.0.join("b"));
        assert!(clean_folder(Path::new(".")).is_absolute());
        assert!(start_folder().is_absolute());
    }

    #[test]
    fn reading_refuses_large_binary_and_missing_files() {
        let dir = TempFolder::new("read");
        let good = dir.file("good.json", "{\"name\": \"Émile\"}".as_bytes());
        assert_eq!(read_text(&good).unwrap(), "{\"name\": \"Émile\"}");

        let exact = dir.file("exact.json", &vec![b' '; limits::FILE_BYTES]);
        assert_eq!(read_text(&exact).unwrap().len(), limits::FILE_BYTES);

        let large = dir.file("large.json", &vec![b' '; limits::FILE_BYTES + 1]);
        let err = read_text(&large).unwrap_err();
        assert!(
            err.contains("large.json") && err.contains("at most"),
            "{err}"
        );

        let binary = dir.file("binary.json", &[b'{', 0xff, 0xfe, b'}']);
        let err = read_text(&binary).unwrap_err();
        assert!(err.contains("not a text file"), "{err}");

        let err = read_text(&dir.0.join("missing.json")).unwrap_err();
        assert!(err.starts_with("cannot open missing.json"), "{err}");

        assert!(read_text(&dir.0).is_err());
    }

    #[test]
    fn atomic_write_creates_replaces_and_leaves_no_temporary_file() {
        let dir = TempFolder::new("write");
        let path = dir.0.join("out.json");
        write_atomic(&path, b"first").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"first");
        write_atomic(&path, b"second, longer").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"second, longer");
        write_atomic(&path, b"").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"");
        let left: Vec<_> = fs::read_dir(&dir.0).unwrap().collect();
        assert_eq!(left.len(), 1, "{left:?}");
    }

    #[test]
    fn a_failed_write_is_an_error_and_keeps_the_old_file() {
        let dir = TempFolder::new("fail");
        let err = write_atomic(&dir.0.join("nowhere").join("out.json"), b"x").unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::NotFound);
        assert!(write_atomic(Path::new("/"), b"x").is_err());

        // Renaming a file over a folder fails: the folder stays, no temporary is left.
        fs::create_dir(dir.0.join("taken.json")).unwrap();
        assert!(write_atomic(&dir.0.join("taken.json"), b"x").is_err());
        assert!(dir.0.join("taken.json").is_dir());
        assert_eq!(fs::read_dir(&dir.0).unwrap().count(), 1);
    }

    #[cfg(unix)]
    #[test]
    fn replacing_keeps_the_permissions() {
        use std::os::unix::fs::PermissionsExt as _;
        let dir = TempFolder::new("perm");
        let path = dir.file("p.json", b"old");
        fs::set_permissions(&path, fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&path, b"new").unwrap();
        let mode = fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
    }
}
