//! The output folder is one whole run. For a target folder `DIR/NAME`:
//!
//! - `DIR/.NAME.lock` is locked (an advisory file lock) for the whole run, so a
//!   second run into the same folder fails at once and touches nothing; the lock
//!   file is removed when the run ends.
//! - Everything is written into the staging folder `DIR/.NAME.staging`; the
//!   finished folder replaces the target in one rename (Linux: an atomic
//!   exchange of the two folders, then the old one is removed). Until then the
//!   previous result is intact, also when the run is killed.
//! - The staging folder's name is fixed, so a killed run's finished parts are
//!   found by the next `--resume`; a run without `--resume` starts it afresh, and
//!   either way anything else a killed run left there is removed first.

use std::fs::{self, File, OpenOptions};
use std::io;
use std::path::{Path, PathBuf};

/// Why the output folder cannot be used or written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// Another live run holds the lock.
    #[error(
        "another run is writing into {target} (it holds {lock}); wait for it to end or use another --out"
    )]
    Busy { target: PathBuf, lock: PathBuf },
    /// The folder cannot be created or written (found before any work starts).
    #[error("cannot use {target} as the output folder: {why}")]
    Unusable { target: PathBuf, why: String },
    /// Writing failed during or after the work.
    #[error("cannot write {path}: {source}")]
    Io { path: PathBuf, source: io::Error },
}

impl OutputError {
    /// An I/O error at `path`.
    pub fn io(path: &Path) -> impl FnOnce(io::Error) -> Self + '_ {
        move |source| Self::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// The sub-folder of the parts, one per finished task.
pub const PARTS: &str = "parts";

/// A locked output folder being built in its staging folder.
#[derive(Debug)]
pub struct Folder {
    target: PathBuf,
    staging: PathBuf,
    lock_path: PathBuf,
    /// Held until the folder is dropped; closing it releases the lock.
    _lock: File,
}

/// `DIR/.NAME<suffix>` next to `target`.
fn beside(target: &Path, suffix: &str) -> Option<PathBuf> {
    let name = target.file_name()?.to_string_lossy().into_owned();
    Some(target.with_file_name(format!(".{name}{suffix}")))
}

fn remove_dir_if_present(path: &Path) -> io::Result<()> {
    match fs::remove_dir_all(path) {
        Err(e) if e.kind() != io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

/// Opens and locks `path`; `Ok(None)` when another process holds the lock. The
/// lock counts only if the file is still the one at `path` (a run that ends
/// removes it, and a run that opened it just before must not take a stale one).
fn lock(path: &Path) -> io::Result<Option<File>> {
    for _ in 0..8 {
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(path)?;
        match fs4::FileExt::try_lock(&file) {
            Ok(()) => {}
            Err(fs4::TryLockError::WouldBlock) => return Ok(None),
            Err(fs4::TryLockError::Error(e)) => return Err(e),
        }
        if same_file(&file, path)? {
            return Ok(Some(file));
        }
    }
    Ok(None)
}

#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> io::Result<bool> {
    use std::os::unix::fs::MetadataExt;
    let (open, named) = (file.metadata()?, fs::metadata(path));
    Ok(named.is_ok_and(|n| n.dev() == open.dev() && n.ino() == open.ino()))
}

#[cfg(not(unix))]
fn same_file(_: &File, path: &Path) -> io::Result<bool> {
    Ok(path.exists())
}

impl Folder {
    /// Locks `target` and prepares its staging folder: empty, or with `resume`
    /// holding the parts a killed run left in it (or, when there is none, the
    /// parts of the target itself, e.g. a finished shard folder). Checks before
    /// any work that the target can be created and written.
    pub fn open(target: &Path, resume: bool) -> Result<Self, OutputError> {
        let unusable = |why: String| OutputError::Unusable {
            target: target.to_path_buf(),
            why,
        };
        let absolute = std::path::absolute(target).map_err(|e| unusable(e.to_string()))?;
        let (Some(parent), Some(lock_path), Some(staging), Some(old)) = (
            absolute.parent(),
            beside(&absolute, ".lock"),
            beside(&absolute, ".staging"),
            beside(&absolute, ".old"),
        ) else {
            return Err(unusable("it names no folder".into()));
        };
        if matches!(
            absolute.file_name().and_then(|n| n.to_str()),
            Some("." | "..")
        ) {
            return Err(unusable("it names no folder".into()));
        }
        fs::create_dir_all(parent)
            .map_err(|e| unusable(format!("cannot create {}: {e}", parent.display())))?;
        if absolute.exists() && !absolute.is_dir() {
            return Err(unusable("it exists and is not a folder".into()));
        }
        let file = lock(&lock_path)
            .map_err(|e| unusable(format!("cannot create {}: {e}", lock_path.display())))?
            .ok_or_else(|| OutputError::Busy {
                target: target.to_path_buf(),
                lock: lock_path.clone(),
            })?;
        let folder = Self {
            target: absolute,
            staging,
            lock_path,
            _lock: file,
        };
        folder
            .prepare(&old, resume)
            .map_err(|e| unusable(format!("cannot prepare {}: {e}", folder.staging.display())))?;
        Ok(folder)
    }

    /// Removes what killed runs left (but with `resume` their parts) and makes
    /// the staging folder with its parts folder.
    fn prepare(&self, old: &Path, resume: bool) -> io::Result<()> {
        remove_dir_if_present(old)?;
        let parts = self.parts();
        if !resume {
            remove_dir_if_present(&self.staging)?;
        } else if self.staging.is_dir() {
            for entry in fs::read_dir(&self.staging)? {
                let entry = entry?;
                if entry.file_name() != PARTS {
                    remove_any(&entry.path())?;
                }
            }
        }
        let import = resume && !parts.is_dir();
        fs::create_dir_all(&parts)?;
        if import {
            let finished = self.target.join(PARTS);
            if finished.is_dir() {
                copy_dir(&finished, &parts)?;
            }
        }
        // Half-written parts (hidden temporary folders) of a killed run.
        for entry in fs::read_dir(&parts)? {
            let entry = entry?;
            if entry.file_name().to_string_lossy().starts_with('.') {
                remove_any(&entry.path())?;
            }
        }
        Ok(())
    }

    /// The staging folder, where everything is written.
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// The parts folder inside the staging folder.
    pub fn parts(&self) -> PathBuf {
        self.staging.join(PARTS)
    }

    /// The target folder (absolute).
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Replaces the target by the staging folder, removes the previous result
    /// and the lock file; returns the target.
    pub fn commit(self) -> Result<PathBuf, OutputError> {
        if self.target.exists() {
            swap(&self.staging, &self.target).map_err(OutputError::io(&self.target))?;
            // The staging folder's name now holds the previous result.
            remove_dir_if_present(&self.staging).map_err(OutputError::io(&self.staging))?;
        } else {
            fs::rename(&self.staging, &self.target).map_err(OutputError::io(&self.target))?;
        }
        // Removed while still locked: a run that opened it meanwhile sees that
        // the file it locked is no longer the one at this path, and retries.
        fs::remove_file(&self.lock_path).map_err(OutputError::io(&self.lock_path))?;
        Ok(self.target)
    }
}

fn remove_any(path: &Path) -> io::Result<()> {
    if path.is_dir() {
        fs::remove_dir_all(path)
    } else {
        fs::remove_file(path)
    }
}

/// Copies the folder `from` into the existing folder `to`.
fn copy_dir(from: &Path, to: &Path) -> io::Result<()> {
    for entry in fs::read_dir(from)? {
        let entry = entry?;
        let dest = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            fs::create_dir_all(&dest)?;
            copy_dir(&entry.path(), &dest)?;
        } else {
            fs::copy(entry.path(), dest)?;
        }
    }
    Ok(())
}

/// Exchanges the folders `staging` and `target` in one step where the system
/// can (Linux `renameat2(RENAME_EXCHANGE)`); else moves the target aside
/// (`.NAME.old`, removed by the next run if this one dies here) and renames.
fn swap(staging: &Path, target: &Path) -> io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use rustix::fs::{renameat_with, RenameFlags, CWD};
        if renameat_with(CWD, staging, CWD, target, RenameFlags::EXCHANGE).is_ok() {
            return Ok(());
        }
    }
    let old = beside(target, ".old").ok_or_else(|| io::Error::other("no folder name"))?;
    fs::rename(target, &old)?;
    fs::rename(staging, target)?;
    fs::rename(&old, staging)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("runner-folder-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut n: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    }

    #[test]
    fn a_second_open_is_refused_and_a_commit_replaces_the_whole_folder() {
        let dir = scratch("commit");
        let target = dir.join("out");
        fs::create_dir_all(&target).unwrap();
        fs::write(target.join("stale.csv"), "old").unwrap();
        let folder = Folder::open(&target, false).unwrap();
        assert!(matches!(
            Folder::open(&target, false),
            Err(OutputError::Busy { .. })
        ));
        fs::write(folder.staging().join("new.csv"), "new").unwrap();
        // The previous result is intact until the commit.
        assert_eq!(names(&target), ["stale.csv"]);
        folder.commit().unwrap();
        assert_eq!(names(&target), ["new.csv", "parts"]);
        assert_eq!(names(&dir), ["out"]);
        // Unlocked again.
        Folder::open(&target, false).unwrap();
    }

    #[test]
    fn resume_keeps_only_the_finished_parts() {
        let dir = scratch("resume");
        let target = dir.join("out");
        let folder = Folder::open(&target, false).unwrap();
        fs::create_dir_all(folder.parts().join("task-000001")).unwrap();
        fs::create_dir_all(folder.parts().join(".task-000002.tmp")).unwrap();
        fs::write(folder.staging().join("half.csv"), "x").unwrap();
        drop(folder); // as if killed
        let folder = Folder::open(&target, true).unwrap();
        assert_eq!(names(folder.staging()), ["parts"]);
        assert_eq!(names(&folder.parts()), ["task-000001"]);
        drop(folder);
        let folder = Folder::open(&target, false).unwrap();
        assert!(names(&folder.parts()).is_empty());
    }

    #[test]
    fn impossible_targets_are_refused_before_any_work() {
        let dir = scratch("impossible");
        let file = dir.join("file");
        fs::write(&file, "x").unwrap();
        let long = dir.join("x".repeat(300));
        for target in [
            file.clone(),
            file.join("below"),
            long,
            PathBuf::from("/proc/x"),
        ] {
            assert!(
                matches!(
                    Folder::open(&target, false),
                    Err(OutputError::Unusable { .. })
                ),
                "{}",
                target.display()
            );
        }
        assert_eq!(names(&dir), ["file"]);
    }
}
