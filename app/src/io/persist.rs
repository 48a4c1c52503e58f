//! The desktop keeps the app's own records (the session, exercise progress, copies of
//! unreadable records) in a file of its own, written atomically: eframe's `app.ron`
//! is rewritten in place, so a crash during its save cuts it and eframe then reads
//! none of it. Ours is written to a temporary file and renamed over, so it holds the
//! old records or the new, never half. eframe's file still keeps egui's memory and the
//! window's place, which are cheap to lose.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::io::files::disk::write_atomic;

/// The records of ours: anything under these keys is mirrored into the file.
fn ours(key: &str) -> bool {
    key == eframe::APP_KEY || key.starts_with("omnimod.")
}

/// Most bytes the file may have; a bigger one is not read (it is not ours).
const MAX_BYTES: u64 = 32 << 20;

/// The app's records as a file: a JSON object of key to record text.
#[derive(Debug)]
pub struct StateFile {
    path: PathBuf,
    records: BTreeMap<String, String>,
}

impl StateFile {
    /// The file in eframe's storage folder for this app, read if it is there.
    pub fn desktop(app_id: &str) -> Option<Self> {
        eframe::storage_dir(app_id).map(|dir| Self::at(dir.join("omnimod-state.json")))
    }

    /// The file at `path`; one that is missing, too big or unreadable holds nothing
    /// (and is replaced at the next save, after eframe's records are consulted).
    pub fn at(path: PathBuf) -> Self {
        let records = read(&path).unwrap_or_default();
        Self { path, records }
    }

    /// Where this session's records come from: the file's, over eframe's storage.
    pub(crate) fn layer<'a>(
        &'a mut self,
        inner: Option<&'a mut dyn eframe::Storage>,
    ) -> Layered<'a> {
        Layered { file: self, inner }
    }

    /// The records as a storage to restore from, over eframe's (read only).
    pub(crate) fn reading<'a>(&'a self, inner: Option<&'a dyn eframe::Storage>) -> Reading<'a> {
        Reading { file: self, inner }
    }

    /// Writes the records, all or nothing.
    pub fn flush(&self) -> std::io::Result<()> {
        if let Some(dir) = self.path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let text = serde_json::to_string_pretty(&self.records).unwrap_or_default();
        write_atomic(&self.path, text.as_bytes())
    }
}

fn read(path: &Path) -> Option<BTreeMap<String, String>> {
    if std::fs::metadata(path).ok()?.len() > MAX_BYTES {
        log::warn!("{} is too big to be ours; not read", path.display());
        return None;
    }
    let text = std::fs::read_to_string(path).ok()?;
    match serde_json::from_str(&text) {
        Ok(records) => Some(records),
        Err(e) => {
            log::warn!(
                "{} cannot be read ({e}); eframe's records are used",
                path.display()
            );
            None
        }
    }
}

/// A storage that reads our records from the file first and writes them to both.
pub(crate) struct Layered<'a> {
    file: &'a mut StateFile,
    inner: Option<&'a mut dyn eframe::Storage>,
}

impl eframe::Storage for Layered<'_> {
    fn get_string(&self, key: &str) -> Option<String> {
        if ours(key)
            && let Some(v) = self.file.records.get(key)
        {
            return Some(v.clone());
        }
        self.inner.as_ref().and_then(|s| s.get_string(key))
    }

    fn set_string(&mut self, key: &str, value: String) {
        if ours(key) {
            self.file.records.insert(key.to_owned(), value.clone());
        }
        if let Some(s) = self.inner.as_mut() {
            s.set_string(key, value);
        }
    }

    fn remove_string(&mut self, key: &str) {
        self.file.records.remove(key);
        if let Some(s) = self.inner.as_mut() {
            s.remove_string(key);
        }
    }

    fn flush(&mut self) {
        if let Err(e) = self.file.flush() {
            log::warn!("could not save {}: {e}", self.file.path.display());
        }
        if let Some(s) = self.inner.as_mut() {
            s.flush();
        }
    }
}

/// Our records from the file, others from eframe's storage; a restore only reads.
pub(crate) struct Reading<'a> {
    file: &'a StateFile,
    inner: Option<&'a dyn eframe::Storage>,
}

impl eframe::Storage for Reading<'_> {
    fn get_string(&self, key: &str) -> Option<String> {
        if ours(key)
            && let Some(v) = self.file.records.get(key)
        {
            return Some(v.clone());
        }
        self.inner.and_then(|s| s.get_string(key))
    }

    // Restoring writes nothing; the next save writes through `layer`.
    fn set_string(&mut self, _key: &str, _value: String) {}
    fn remove_string(&mut self, _key: &str) {}
    fn flush(&mut self) {}
}

#[cfg(test)]
mod tests {
    use eframe::Storage as _;

    use super::*;
    use crate::io::files::disk::TempFolder;

    use crate::io::memory_storage::MemoryStorage as Memory;

    #[test]
    fn our_records_survive_a_cut_eframe_file() {
        let dir = TempFolder::new("persist-cut");
        let path = dir.0.join("omnimod-state.json");
        let mut eframe_storage = Memory::default();
        {
            let mut file = StateFile::at(path.clone());
            let mut layered = file.layer(Some(&mut eframe_storage));
            layered.set_string(eframe::APP_KEY, "(version: 2)".to_owned());
            layered.set_string("omnimod.progress", "{\"version\":1}".to_owned());
            layered.set_string("egui", "memory".to_owned());
            layered.flush();
        }
        // eframe's file is lost (cut mid-save): ours still has our records.
        let mut file = StateFile::at(path.clone());
        let layered = file.layer(None);
        assert_eq!(
            layered.get_string(eframe::APP_KEY).as_deref(),
            Some("(version: 2)")
        );
        assert_eq!(
            layered.get_string("omnimod.progress").as_deref(),
            Some("{\"version\":1}")
        );
        assert_eq!(
            layered.get_string("egui"),
            None,
            "egui's memory is eframe's to keep"
        );
        // Writing replaces the file whole: no temporary files are left beside it.
        let left: Vec<_> = std::fs::read_dir(&dir.0)
            .map(Iterator::count)
            .into_iter()
            .collect();
        assert_eq!(left, [1]);
    }

    #[test]
    fn a_damaged_state_file_falls_back_to_eframes_records() {
        let dir = TempFolder::new("persist-damaged");
        let path = dir.file("omnimod-state.json", b"{\"app\": \"cut");
        let mut eframe_storage = Memory::default();
        eframe_storage.set_string(eframe::APP_KEY, "from eframe".to_owned());
        let mut file = StateFile::at(path);
        let layered = file.layer(Some(&mut eframe_storage));
        assert_eq!(
            layered.get_string(eframe::APP_KEY).as_deref(),
            Some("from eframe")
        );
    }
}
