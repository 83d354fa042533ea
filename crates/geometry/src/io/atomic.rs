//! Files written whole or not at all: the command line's output files and
//! the Python package's index files go through [`write_atomically`].

use std::io::Write;
use std::path::{Path, PathBuf};

/// A hidden name beside `path` for a file or folder in the making:
/// `.NAME.TAG-PID` in the same folder (so that the final rename stays on
/// one file system).
pub fn sibling_path(path: &Path, tag: &str) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    path.with_file_name(format!(".{name}.{tag}-{}", std::process::id()))
}

/// Writes what `fill` writes to `path` atomically: a temporary file in the
/// same folder (the folder made if missing), flushed to disk, then renamed
/// over `path`. On failure the temporary file is removed and `path` is
/// untouched.
///
/// # Errors
/// The first I/O error (of `fill` or of the file system).
pub fn write_atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let tmp = sibling_path(path, "partial");
    let result = (|| -> std::io::Result<()> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        let mut f = std::io::BufWriter::new(std::fs::File::create(&tmp)?);
        fill(&mut f)?;
        let f = f
            .into_inner()
            .map_err(std::io::IntoInnerError::into_error)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        // Best effort: the temporary file may not exist.
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
