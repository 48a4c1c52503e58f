//! Reading a text file of outside data (a scenario, an exercise, an attempt) with the
//! size cap every parser of this crate applies.

use std::io::Read;
use std::path::Path;

use crate::limits;

/// The text of the file at `path`, reading at most one byte past
/// [`limits::FILE_BYTES`]: an oversized file is then refused by its parser (which
/// names the cap) rather than truncated, and a device that never ends costs nothing.
pub fn read_capped(path: &Path) -> std::io::Result<String> {
    let file = std::fs::File::open(path)?;
    let mut text = String::new();
    file.take(limits::FILE_BYTES as u64 + 1)
        .read_to_string(&mut text)?;
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_read_up_to_one_byte_past_the_cap() {
        let dir = std::env::temp_dir().join(format!("omnimod-files-{}", std::process::id()));
        let Ok(()) = std::fs::create_dir_all(&dir) else {
            panic!("no temp dir");
        };
        let path = dir.join("big.json");
        let Ok(()) = std::fs::write(&path, vec![b' '; limits::FILE_BYTES + 10]) else {
            panic!("cannot write");
        };
        let Ok(text) = read_capped(&path) else {
            panic!("unreadable");
        };
        assert_eq!(text.len(), limits::FILE_BYTES + 1);
        let Ok(()) = std::fs::write(&path, [0xff, 0xfe]) else {
            panic!("cannot write");
        };
        assert!(read_capped(&path).is_err(), "not UTF-8");
        assert!(read_capped(&dir.join("missing.json")).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
