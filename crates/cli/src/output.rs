//! Everything the tool writes: standard output that reports its failures,
//! files written atomically, and run folders written whole or not at all.
//!
//! - [`outln!`] prints a line on stdout and returns an error when stdout
//!   fails (a full disk, a closed pipe) instead of panicking as `println!`
//!   does; a closed pipe ends the command quietly ([`ClosedPipe`]).
//! - [`write_file`] writes to a temporary name in the destination's folder
//!   and renames it into place, so that a reader sees the old file or the
//!   new one, never a file cut mid-row.
//! - [`RunFolder`] collects a run's files in a staging folder beside the
//!   destination and swaps it in when every file is written: no folder ever
//!   mixes two runs.

use anyhow::{bail, Context, Result};
use std::fmt;
use std::io::Write;
use std::path::{Path, PathBuf};
use trackability_geometry::io::sibling_path;

/// Standard output was closed by its reader (`trackability ... | head`):
/// the command stops quietly, as Unix tools do.
#[derive(Debug)]
pub(crate) struct ClosedPipe;

impl fmt::Display for ClosedPipe {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "standard output was closed")
    }
}

impl std::error::Error for ClosedPipe {}

/// Writes formatted text and a newline to stdout, reporting failure (see
/// [`stdout_bytes`]).
///
/// # Errors
/// As [`stdout_bytes`].
pub(crate) fn stdout_line(args: fmt::Arguments<'_>) -> Result<()> {
    stdout_bytes(format!("{args}\n").as_bytes())
}

/// `println!` that returns a `Result` (see [`stdout_line`]).
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::output::stdout_line(format_args!($($arg)*))
    };
}
pub(crate) use outln;

/// Writes raw bytes to stdout and flushes, reporting failure.
///
/// # Errors
/// [`ClosedPipe`] when the reader went away, else the I/O error with the
/// context "cannot write to standard output".
pub(crate) fn stdout_bytes(bytes: &[u8]) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(ClosedPipe.into()),
        Err(e) => Err(anyhow::Error::new(e).context("cannot write to standard output")),
    }
}

/// Writes `bytes` to `path` atomically: a temporary file in the same folder
/// (made if missing), flushed to disk, then renamed over `path`. On failure
/// the temporary file is removed and `path` is untouched.
///
/// # Errors
/// The I/O error, naming `path`.
pub(crate) fn write_file(path: &Path, bytes: impl AsRef<[u8]>) -> Result<()> {
    write_file_with(path, |f| f.write_all(bytes.as_ref()))
}

/// As [`write_file`], the content written by `fill` (for a file too large
/// to hold twice, streamed through a buffer).
///
/// # Errors
/// As [`write_file`].
pub(crate) fn write_file_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    // A missing folder is made, as run folders are (`--out out/x.csv` in a
    // fresh checkout).
    trackability_geometry::io::write_atomically(path, fill)
        .map_err(|e| anyhow::Error::new(e).context(format!("{}: cannot write", path.display())))
}

/// Files that mark a folder as one of this tool's run folders (a previous
/// run's output may be replaced; any other folder is refused).
const RUN_MARKERS: [&str; 3] = ["summary.json", "rows.json", "runs.csv"];

/// A run folder under construction: files go to a staging folder beside the
/// destination; [`RunFolder::commit`] swaps it in whole. Dropped without a
/// commit (an error on the way), the staging folder is removed and the
/// destination keeps the previous run.
pub(crate) struct RunFolder {
    dest: PathBuf,
    staging: PathBuf,
    committed: bool,
}

impl RunFolder {
    /// Starts a run folder for `dest`. `dest` may be missing, empty, or a
    /// previous run's folder (it holds `summary.json`, `rows.json` or
    /// `runs.csv`); anything else is refused rather than replaced.
    ///
    /// # Errors
    /// `dest` is a file or a folder that is not a run's, or the staging
    /// folder cannot be created.
    pub(crate) fn create(dest: &Path) -> Result<Self> {
        if dest.exists() {
            if !dest.is_dir() {
                bail!("{}: --out names a file, not a folder", dest.display());
            }
            let mut entries = std::fs::read_dir(dest)
                .with_context(|| format!("{}: cannot read", dest.display()))?;
            let empty = entries.next().is_none();
            if !empty && !RUN_MARKERS.iter().any(|m| dest.join(m).exists()) {
                bail!(
                    "{}: refusing to replace a folder that is not a run folder (it holds none of {}); name a new or empty folder",
                    dest.display(),
                    RUN_MARKERS.join(", ")
                );
            }
        }
        if let Some(parent) = dest.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("{}: cannot create", parent.display()))?;
        }
        let staging = sibling_path(dest, "staging");
        if staging.exists() {
            std::fs::remove_dir_all(&staging)
                .with_context(|| format!("{}: cannot remove", staging.display()))?;
        }
        std::fs::create_dir(&staging)
            .with_context(|| format!("{}: cannot create", staging.display()))?;
        Ok(Self {
            dest: dest.to_path_buf(),
            staging,
            committed: false,
        })
    }

    /// The staging folder: where the run's files are written before the
    /// swap.
    pub(crate) fn dir(&self) -> &Path {
        &self.staging
    }

    /// Where a file of the run is staged (its name inside the folder).
    pub(crate) fn path(&self, name: &str) -> PathBuf {
        self.staging.join(name)
    }

    /// Writes one file of the run (see [`write_file`]).
    ///
    /// # Errors
    /// The I/O error, naming the file.
    pub(crate) fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> Result<()> {
        write_file(&self.path(name), bytes)
    }

    /// Swaps the staged folder in for the destination.
    ///
    /// # Errors
    /// A rename failed; the destination then holds the previous run (or
    /// nothing, if there was none).
    pub(crate) fn commit(mut self) -> Result<PathBuf> {
        let old = sibling_path(&self.dest, "previous");
        if self.dest.exists() {
            std::fs::rename(&self.dest, &old)
                .with_context(|| format!("{}: cannot replace", self.dest.display()))?;
        }
        if let Err(e) = std::fs::rename(&self.staging, &self.dest) {
            if old.exists() {
                let _ = std::fs::rename(&old, &self.dest);
            }
            return Err(anyhow::Error::new(e).context(format!(
                "{}: cannot write the run folder",
                self.dest.display()
            )));
        }
        self.committed = true;
        if old.exists() {
            std::fs::remove_dir_all(&old)
                .with_context(|| format!("{}: cannot remove", old.display()))?;
        }
        Ok(self.dest.clone())
    }
}

impl Drop for RunFolder {
    fn drop(&mut self) {
        if !self.committed {
            // Best effort: an unfinished run leaves nothing behind.
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// A progress bar over a game's steps on stderr, shown only for games of
/// at least [`StepProgress::MIN_STEPS`] steps and only on a terminal
/// (indicatif hides it otherwise); cleared when dropped.
#[derive(Default)]
pub(crate) struct StepProgress {
    bar: Option<indicatif::ProgressBar>,
}

impl StepProgress {
    /// Games shorter than this (about a second) get no bar.
    pub(crate) const MIN_STEPS: u64 = 1 << 20;

    /// Records `done` of `total` steps (the simulators' progress callback).
    pub(crate) fn update(&mut self, done: u64, total: u64) {
        if total < Self::MIN_STEPS {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let bar = indicatif::ProgressBar::new(total);
            bar.set_style(
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps (eta {eta})")
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            bar
        });
        bar.set_position(done);
    }
}

impl Drop for StepProgress {
    fn drop(&mut self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn write_file_replaces_whole_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.csv");
        write_file(&p, "one\n").unwrap();
        write_file(&p, "two\n").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "two\n");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn write_file_makes_a_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out").join("deeper").join("a.csv");
        write_file(&p, "one\n").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "one\n");
    }

    #[test]
    fn run_folder_is_swapped_in_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let dest = dir.path().join("run");
        let run = RunFolder::create(&dest).unwrap();
        run.write("summary.json", "{}").unwrap();
        run.write("trajectory.csv", "t\n").unwrap();
        run.commit().unwrap();
        // A second run that fails half-way leaves the first one intact.
        let run = RunFolder::create(&dest).unwrap();
        run.write("summary.json", "{\"second\":1}").unwrap();
        drop(run);
        assert_eq!(
            std::fs::read_to_string(dest.join("summary.json")).unwrap(),
            "{}"
        );
        assert!(dest.join("trajectory.csv").exists());
        // A finished second run replaces every file of the first.
        let run = RunFolder::create(&dest).unwrap();
        run.write("summary.json", "{\"third\":1}").unwrap();
        run.commit().unwrap();
        assert!(!dest.join("trajectory.csv").exists());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn run_folder_refuses_a_folder_that_is_not_a_run() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("thesis.tex"), "x").unwrap();
        let err = RunFolder::create(dir.path()).err().unwrap();
        assert!(err.to_string().contains("not a run folder"), "{err}");
        assert!(dir.path().join("thesis.tex").exists());
    }
}
