//! Submission with `sbatch --parsable`: the array first, then the merge with
//! `--dependency=afterok:ARRAY` (the cluster cancels it when a shard fails and
//! the cluster sets `kill_invalid_depend`, else it stays pending until the
//! failed shard is run again or it is cancelled).

use std::path::Path;
use std::process::Command;

use super::layout::Layout;
use super::SlurmError;

/// The ids of a submitted run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Submitted {
    /// The job array (its tasks are `ID_K`).
    pub array: u64,
    /// The merge job.
    pub merge: u64,
}

/// Submits the array and then the merge after it.
pub fn submit(layout: &Layout) -> Result<Submitted, SlurmError> {
    let array = sbatch(&[], &layout.array_script())?;
    let merge = sbatch(
        &[format!("--dependency=afterok:{array}")],
        &layout.merge_script(),
    )?;
    Ok(Submitted { array, merge })
}

/// Runs `sbatch --parsable OPTIONS SCRIPT` and reads the job id it prints.
fn sbatch(options: &[String], script: &Path) -> Result<u64, SlurmError> {
    let out = Command::new("sbatch")
        .arg("--parsable")
        .args(options)
        .arg(script)
        .output()
        .map_err(SlurmError::NoSbatch)?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        return Err(SlurmError::Sbatch {
            script: script.to_path_buf(),
            said: String::from_utf8_lossy(&out.stderr).trim().to_string(),
        });
    }
    job_id(&stdout).ok_or_else(|| SlurmError::Sbatch {
        script: script.to_path_buf(),
        said: format!("no job id in its output {:?}", stdout.trim()),
    })
}

/// The job id in `sbatch --parsable`'s output: `ID` or `ID;CLUSTER`.
fn job_id(stdout: &str) -> Option<u64> {
    let line = stdout.lines().map(str::trim).rfind(|l| !l.is_empty())?;
    line.split(';').next()?.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::job_id;

    #[test]
    fn parsable_output_gives_the_job_id() {
        assert_eq!(job_id("1234\n"), Some(1234));
        assert_eq!(job_id("77;cluster-a\n"), Some(77));
        assert_eq!(job_id("sbatch: warning: x\n88\n"), Some(88));
        assert_eq!(job_id(""), None);
        assert_eq!(job_id("Submitted batch job 5\n"), None);
    }
}
