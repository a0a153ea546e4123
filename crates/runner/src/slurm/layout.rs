//! Where a Slurm run keeps its files. Beside the output folder `OUT` (the merged
//! tables) sits the Slurm folder `OUT.slurm`: the two scripts `array.sbatch` and
//! `merge.sbatch`, one shard folder `shard-K` of parts per array task, and
//! `logs/`. Every path is absolute, so the scripts run from any working
//! directory on any node that sees the same file system.

use std::path::{Path, PathBuf};

use super::SlurmError;

/// The absolute paths of one Slurm run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Layout {
    /// The `runner` executable the scripts call.
    pub runner: PathBuf,
    /// The job file.
    pub job: PathBuf,
    /// The merged tables, manifest and figures.
    pub out: PathBuf,
    /// The Slurm folder `OUT.slurm`.
    pub dir: PathBuf,
    /// The number of shards (array tasks).
    pub shards: u16,
}

impl Layout {
    /// The layout of `shards` shards of the job file `job` (made absolute, and
    /// required to exist) merged into `out`, relative paths taken from `cwd`.
    pub fn new(
        runner: PathBuf,
        job: &Path,
        out: &Path,
        cwd: &Path,
        shards: u16,
    ) -> Result<Self, SlurmError> {
        let job = std::fs::canonicalize(job).map_err(|e| SlurmError::Path {
            path: job.to_path_buf(),
            why: format!("cannot make the job file's path absolute: {e}"),
        })?;
        let out = cwd.join(out);
        let Some(name) = out.file_name().and_then(|n| n.to_str()) else {
            return Err(SlurmError::Path {
                path: out,
                why: "the output folder needs a last component in UTF-8 (not `/` or `..`)".into(),
            });
        };
        let dir = out.with_file_name(format!("{name}.slurm"));
        for path in [&runner, &job, &out, &dir] {
            if path.to_str().is_none() {
                return Err(SlurmError::Path {
                    path: path.clone(),
                    why: "a path in a Slurm script must be UTF-8".into(),
                });
            }
        }
        // `#SBATCH --output=` takes the log path unquoted, with `%` patterns.
        let log_safe = |c: char| !(c.is_whitespace() || matches!(c, '%' | '"' | '\'' | '\\'));
        if !dir.to_string_lossy().chars().all(log_safe) {
            return Err(SlurmError::Path {
                path: dir,
                why: "Slurm's log paths cannot hold whitespace, quotes, `\\` or `%`; \
                      choose another --out"
                    .into(),
            });
        }
        Ok(Self {
            runner,
            job,
            out,
            dir,
            shards,
        })
    }

    /// The job-array script.
    pub fn array_script(&self) -> PathBuf {
        self.dir.join("array.sbatch")
    }

    /// The merge script.
    pub fn merge_script(&self) -> PathBuf {
        self.dir.join("merge.sbatch")
    }

    /// The folder of the array tasks' and the merge's logs.
    pub fn logs(&self) -> PathBuf {
        self.dir.join("logs")
    }

    /// The folder of shard `k`'s parts.
    pub fn shard(&self, k: u16) -> PathBuf {
        self.dir.join(format!("shard-{k}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(out: &str) -> Result<Layout, SlurmError> {
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        Layout::new(
            "/opt/bin/runner".into(),
            &repo.join("jobs/yc_family.toml"),
            Path::new(out),
            Path::new("/scratch/me"),
            3,
        )
    }

    #[test]
    fn the_slurm_folder_sits_beside_the_output_folder() {
        let l = layout("results/yc/").unwrap();
        assert_eq!(l.out, Path::new("/scratch/me/results/yc"));
        assert_eq!(l.dir, Path::new("/scratch/me/results/yc.slurm"));
        assert_eq!(
            l.shard(2),
            Path::new("/scratch/me/results/yc.slurm/shard-2")
        );
        assert!(l.job.is_absolute() && l.job.ends_with("jobs/yc_family.toml"));
        assert_eq!(layout("/abs/out").unwrap().dir, Path::new("/abs/out.slurm"));
    }

    #[test]
    fn paths_slurm_cannot_take_are_refused() {
        for out in ["/", "results/..", "my results", "out%j", "it's"] {
            assert!(matches!(layout(out), Err(SlurmError::Path { .. })), "{out}");
        }
    }
}
