//! The desktop's reads and writes of the files a dialog picked: capped and named
//! on the way in, atomic on the way out.

use std::fs::File;
use std::io::{self, Write as _};
use std::path::{Path, PathBuf};

use omnimod_sim::limits;

/// The name to show for `path` in messages.
pub fn display_name(path: &Path) -> String {
    path.file_name()
        .unwrap_or(path.as_os_str())
        .to_string_lossy()
        .into_owned()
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

/// `path` with `.extension` added when it does not end in it, so that a typed
/// "run" is saved where the open dialog's filter shows it later.
pub fn with_extension(path: PathBuf, extension: &str) -> PathBuf {
    let extension = extension.trim_start_matches('.');
    if has_extension(&path, extension) {
        return path;
    }
    let mut with = path.into_os_string();
    with.push(".");
    with.push(extension);
    PathBuf::from(with)
}

/// The text of the file at `path`, refusing a file over `limits::FILE_BYTES` or
/// one that is not UTF-8 (nothing is loaded then). The message names the file.
pub fn read_text(path: &Path) -> Result<String, String> {
    let name = display_name(path);
    if path.is_dir() {
        return Err(format!("{name} is a folder, not a file"));
    }
    // sim-core's reader, as every file of outside data is read: one byte past the cap at most.
    let text = omnimod_sim::files::read_capped(path).map_err(|e| match e.kind() {
        io::ErrorKind::InvalidData => format!("{name} is not a text file (UTF-8)"),
        _ => format!("cannot open {name}: {e}"),
    })?;
    if text.len() > limits::FILE_BYTES {
        let bytes = std::fs::metadata(path).map_or(text.len() as u64, |m| m.len());
        return Err(format!(
            "{name} has {bytes} bytes; a file may have at most {} bytes",
            limits::FILE_BYTES
        ));
    }
    Ok(text)
}

/// Writes `bytes` to `path` so that it holds either the old contents or the new,
/// never half of them (a crash, a full disk, a power cut): a temporary file in the
/// same folder (a rename stays on one file system), synced, renamed over the
/// target, and then the folder synced so that the rename itself is on the disk.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    if path.file_name().is_none() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            "the path has no file name",
        ));
    }
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    // Hidden, so that a listing of the folder does not show it while it exists.
    let mut builder = tempfile::Builder::new();
    builder.prefix(".omnimod-").suffix(".tmp");
    // tempfile makes its files private (0600); a saved file gets the usual mode,
    // as any other program's would (the umask still applies).
    #[cfg(unix)]
    let usual = <std::fs::Permissions as std::os::unix::fs::PermissionsExt>::from_mode(0o666);
    #[cfg(unix)]
    builder.permissions(usual);
    // Dropping the temporary file on an error removes it.
    let mut temp = builder.tempfile_in(folder)?;
    temp.write_all(bytes)?;
    // Replacing a file keeps its permissions (a read-only-to-others file stays so).
    if let Ok(old) = std::fs::metadata(path) {
        temp.as_file().set_permissions(old.permissions())?;
    }
    temp.as_file().sync_all()?;
    temp.persist(path).map_err(|e| e.error)?;
    sync_folder(folder)
}

/// The rename lives in the folder's entries: on unix those reach the disk only
/// when the folder itself is synced.
#[cfg(unix)]
fn sync_folder(folder: &Path) -> io::Result<()> {
    File::open(folder)?.sync_all()
}

/// Windows has no handle to sync a folder by; its rename is journalled.
#[cfg(not(unix))]
fn sync_folder(_folder: &Path) -> io::Result<()> {
    Ok(())
}

/// A fresh folder under the system's temporary folder, removed when dropped.
#[cfg(test)]
pub struct TempFolder(
    pub PathBuf,
    #[expect(dead_code, reason = "kept to remove the folder when dropped")] tempfile::TempDir,
);

#[cfg(test)]
impl TempFolder {
    pub fn new(test: &str) -> Self {
        let dir = tempfile::Builder::new()
            .prefix(&format!("omnimod-files-{test}-"))
            .tempdir()
            .unwrap_or_else(|e| panic!("a temporary folder for {test}: {e}"));
        Self(dir.path().to_path_buf(), dir)
    }

    pub fn file(&self, name: &str, contents: &[u8]) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, contents).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        path
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use std::fs;

    use super::*;

    #[test]
    fn extensions_are_matched_and_added() {
        let folder = Path::new("/data");
        assert!(has_extension(&folder.join("Run.JSON"), ".json"));
        assert!(!has_extension(&folder.join("run.json.bak"), "json"));
        assert!(has_extension(&folder.join("noext"), ""));
        assert_eq!(
            with_extension(folder.join("run"), "json"),
            folder.join("run.json")
        );
        assert_eq!(
            with_extension(folder.join("run.JSON"), "json"),
            folder.join("run.JSON")
        );
        assert_eq!(
            with_extension(folder.join("run.v2"), ".json"),
            folder.join("run.v2.json")
        );
        assert_eq!(with_extension(folder.join("run"), ""), folder.join("run"));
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

        assert!(read_text(&dir.0).unwrap_err().contains("is a folder"));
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
        fs::write(dir.0.join("taken.json").join("inside"), b"kept").unwrap();
        assert!(write_atomic(&dir.0.join("taken.json"), b"x").is_err());
        assert!(dir.0.join("taken.json").is_dir());
        assert_eq!(fs::read_dir(&dir.0).unwrap().count(), 1);
    }

    #[cfg(unix)]
    #[test]
    fn new_files_get_the_usual_mode_and_replacing_keeps_the_old_one() {
        use std::os::unix::fs::PermissionsExt as _;
        let dir = TempFolder::new("perm");
        let fresh = dir.0.join("fresh.json");
        write_atomic(&fresh, b"new").unwrap();
        // The mode any program's new file gets under this umask, not tempfile's 0600.
        let usual = dir.file("usual", b"");
        let mode = |p: &Path| fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&fresh), mode(&usual));

        let path = dir.file("p.json", b"old");
        fs::set_permissions(&path, fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&path, b"new").unwrap();
        assert_eq!(mode(&path), 0o640);
    }
}
