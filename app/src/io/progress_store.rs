//! The exercise progress in eframe's storage (the browser's localStorage on the web),
//! under its own key beside the session's record.

use crate::state::exercises::progress::{KEY, Progress, UNREADABLE_KEY};

/// The progress saved in `storage`, and why it could not be read when there was one.
pub fn restore(storage: Option<&dyn eframe::Storage>) -> (Progress, Option<String>) {
    let Some(text) = storage.and_then(|s| s.get_string(KEY)) else {
        return (Progress::default(), None);
    };
    match Progress::read(&text) {
        Ok(p) => (p, None),
        Err(why) => {
            log::warn!("ignoring the saved progress ({why}); it is kept under {UNREADABLE_KEY}");
            (Progress::default(), Some(why))
        }
    }
}

/// Writes the record, first keeping aside the one it replaces if this build could not read it.
pub fn store(progress: &Progress, storage: &mut dyn eframe::Storage) {
    if let Some(old) = storage.get_string(KEY)
        && Progress::read(&old).is_err()
    {
        storage.set_string(UNREADABLE_KEY, old);
    }
    storage.set_string(KEY, progress.to_text());
}

#[cfg(test)]
mod tests {
    use eframe::Storage as _;

    use super::*;
    use crate::io::memory_storage::MemoryStorage;

    #[test]
    fn progress_survives_a_save_and_restore() {
        let mut p = Progress::default();
        p.checked("lone-rank", true, 3);
        p.answer_shown("lone-drive");
        p.set_name("Grace Hopper");
        let mut storage = MemoryStorage::default();
        store(&p, &mut storage);
        let (back, why) = restore(Some(&storage));
        assert_eq!(back.name(), "Grace Hopper");
        assert_eq!((back, why), (p, None));
        assert_eq!(restore(None), (Progress::default(), None));
        assert!(!storage.0.contains_key(UNREADABLE_KEY));
    }

    #[test]
    fn an_unreadable_record_starts_empty_and_is_kept_aside() {
        for (text, says) in [
            (
                "{\"version\": 1, \"clock\": 3, \"exercises\": {\"a\": {\"attempts\": -1",
                "damaged",
            ),
            ("not json at all", "damaged"),
            (
                "{\"version\": 7, \"clock\": 0, \"exercises\": {}, \"badges\": []}",
                "version 7",
            ),
            (
                "{\"version\": 1, \"clock\": 0, \"exercises\": {\"x\": {\"attempts\": 1, \"stars\": 9, \"solved\": true, \"answer_shown\": false, \"touched\": 1}}}",
                "out of range",
            ),
        ] {
            let mut storage = MemoryStorage::default();
            storage.set_string(KEY, text.to_owned());
            let (p, why) = restore(Some(&storage));
            assert!(p.is_empty());
            let why = why.unwrap_or_default();
            assert!(why.contains(says), "{text}: {why}");
            // The first save keeps the old text aside, then replaces it.
            store(&p, &mut storage);
            assert_eq!(storage.get_string(UNREADABLE_KEY).as_deref(), Some(text));
            assert_eq!(Progress::read(&storage.0[KEY]), Ok(Progress::default()));
            // A second save leaves the copy alone.
            store(&p, &mut storage);
            assert_eq!(storage.get_string(UNREADABLE_KEY).as_deref(), Some(text));
        }
    }
}
