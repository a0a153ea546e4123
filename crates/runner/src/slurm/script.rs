//! The text of the two `sbatch` scripts. The array script runs shard
//! `$SLURM_ARRAY_TASK_ID` of N with `--resume` into its shard folder, so any one
//! array task can be submitted again alone (`sbatch --array=K`) and keeps the
//! tasks it had finished. The merge script, submitted with
//! `--dependency=afterok:ARRAY`, names the shard folders that are missing and
//! otherwise runs `runner merge`, which checks that the shards hold every task
//! exactly once.

use std::fmt::Write;
use std::path::Path;

use super::layout::Layout;
use super::resources::Resources;

/// `text` as one word for bash: in single quotes, each `'` written `'\''`.
fn quoted(text: &str) -> String {
    format!("'{}'", text.replace('\'', r"'\''"))
}

/// A path as one word for bash (the layout holds UTF-8 paths only).
fn word(path: &Path) -> String {
    quoted(&path.to_string_lossy())
}

/// The command line that submits the array and the merge after it; with
/// `shard = Some("K")` it runs array task K alone (again), then the merge.
pub fn submission(layout: &Layout, shard: Option<&str>) -> String {
    let only = shard.map(|k| format!("--array={k} ")).unwrap_or_default();
    format!(
        "id=$(sbatch --parsable {only}{}) && sbatch --dependency=afterok:${{id%%;*}} {}",
        word(&layout.array_script()),
        word(&layout.merge_script()),
    )
}

/// A job name Slurm shows as is: the job's name with anything other than
/// letters, digits, `_`, `.` and `-` made `_`.
fn job_name(name: &str, role: &str) -> String {
    let clean: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-') {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("{clean}-{role}")
}

/// The `#SBATCH` lines both scripts share.
fn directives(out: &mut String, name: String, log: &Path, cpus: u16, resources: &Resources) {
    let _ = writeln!(out, "#SBATCH --job-name={name}");
    let _ = writeln!(out, "#SBATCH --ntasks=1");
    let _ = writeln!(out, "#SBATCH --cpus-per-task={cpus}");
    let _ = writeln!(out, "#SBATCH --output={}", log.display());
    if let Some(p) = &resources.partition {
        let _ = writeln!(out, "#SBATCH --partition={}", p.as_str());
    }
    if let Some(t) = &resources.time {
        let _ = writeln!(out, "#SBATCH --time={}", t.as_str());
    }
    if let Some(m) = &resources.mem {
        let _ = writeln!(out, "#SBATCH --mem={}", m.as_str());
    }
}

/// The job-array script: N array tasks, task K runs shard K of N.
pub fn array(layout: &Layout, job_name_: &str, resources: &Resources) -> String {
    let n = layout.shards;
    let mut s = String::from("#!/bin/bash\n");
    let _ = writeln!(
        s,
        "# Written by `runner slurm`: shard K of {n} of the job {job}, one array task\n\
         # each, into {dir}/shard-K (merged by merge.sbatch).\n\
         # Every shard runs with --resume: a failed or pre-empted shard K can be run\n\
         # again alone, keeping the tasks it had finished, and merged after it:\n\
         #   {again}",
        job = layout.job.display(),
        dir = layout.dir.display(),
        again = submission(layout, Some("K")),
    );
    let _ = writeln!(s, "#SBATCH --array=0-{}", n - 1);
    let log = layout.logs().join("shard-%a.%A.log");
    directives(
        &mut s,
        job_name(job_name_, "shard"),
        &log,
        resources.cpus_per_task,
        resources,
    );
    let _ = writeln!(
        s,
        "set -euo pipefail\n\
         k=$SLURM_ARRAY_TASK_ID\n\
         exec {runner} {job} --shard \"$k/{n}\" --threads \"${{SLURM_CPUS_PER_TASK:-1}}\" \
         --resume --out {dir}/shard-\"$k\"",
        runner = word(&layout.runner),
        job = word(&layout.job),
        dir = word(&layout.dir),
    );
    s
}

/// The merge script: refuses with the resubmission commands when a shard folder
/// is missing, else merges every shard into the output folder.
pub fn merge(layout: &Layout, job_name_: &str, resources: &Resources) -> String {
    let last = layout.shards - 1;
    let n = layout.shards;
    let mut s = String::from("#!/bin/bash\n");
    let _ = writeln!(
        s,
        "# Written by `runner slurm`: merges the {n} shards of the job {job} into\n\
         # {out}. Submit it with --dependency=afterok:ARRAY_JOB_ID so that it runs\n\
         # once every array task of array.sbatch has succeeded.",
        job = layout.job.display(),
        out = layout.out.display(),
    );
    let log = layout.logs().join("merge.%j.log");
    directives(&mut s, job_name(job_name_, "merge"), &log, 1, resources);
    let _ = writeln!(
        s,
        "set -euo pipefail\n\
         dir={dir}\n\
         missing=()\n\
         for k in {{0..{last}}}; do\n  \
           [[ -d $dir/shard-$k ]] || missing+=(\"$k\")\n\
         done\n\
         if ((${{#missing[@]}} > 0)); then\n  \
           echo \"merge: shard(s) ${{missing[*]}} of {n} missing in $dir; run each again alone:\" >&2\n  \
           for k in \"${{missing[@]}}\"; do\n    \
             echo \"  sbatch --array=$k $dir/array.sbatch\" >&2\n  \
           done\n  \
           echo \"then this merge: sbatch --dependency=afterok:ID $dir/merge.sbatch\" >&2\n  \
           exit 1\n\
         fi\n\
         exec {runner} merge {out} \"$dir\"/shard-{{0..{last}}}",
        dir = word(&layout.dir),
        runner = word(&layout.runner),
        out = word(&layout.out),
    );
    s
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use super::super::resources::{Memory, Partition, TimeLimit};
    use super::*;

    fn layout(shards: u16) -> Layout {
        Layout {
            runner: "/opt/it's/runner".into(),
            job: "/home/me/jobs/yc.toml".into(),
            out: "/scratch/yc".into(),
            dir: "/scratch/yc.slurm".into(),
            shards,
        }
    }

    fn resources() -> Resources {
        Resources {
            partition: Some(Partition::parse("long").unwrap()),
            time: Some(TimeLimit::parse("1-2:00").unwrap()),
            cpus_per_task: 4,
            mem: Some(Memory::parse("8G").unwrap()),
        }
    }

    /// The `#SBATCH` option lines of a script, in order.
    fn directives_of(script: &str) -> Vec<&str> {
        script
            .lines()
            .filter_map(|l| l.strip_prefix("#SBATCH "))
            .collect()
    }

    /// The lines after the `#SBATCH` block: sbatch reads no directive after the
    /// first command, so every directive must come before it.
    fn commands_of(script: &str) -> Vec<&str> {
        script.lines().filter(|l| !l.starts_with('#')).collect()
    }

    #[test]
    fn the_array_runs_shard_k_of_n_with_resume_into_its_own_folder() {
        let s = array(&layout(3), "yc family", &resources());
        assert_eq!(
            directives_of(&s),
            [
                "--array=0-2",
                "--job-name=yc_family-shard",
                "--ntasks=1",
                "--cpus-per-task=4",
                "--output=/scratch/yc.slurm/logs/shard-%a.%A.log",
                "--partition=long",
                "--time=1-2:00",
                "--mem=8G",
            ]
        );
        assert_eq!(
            commands_of(&s),
            [
                "set -euo pipefail",
                "k=$SLURM_ARRAY_TASK_ID",
                "exec '/opt/it'\\''s/runner' '/home/me/jobs/yc.toml' --shard \"$k/3\" \
                 --threads \"${SLURM_CPUS_PER_TASK:-1}\" --resume \
                 --out '/scratch/yc.slurm'/shard-\"$k\"",
            ]
        );
        assert!(s.contains(
            "#   id=$(sbatch --parsable --array=K '/scratch/yc.slurm/array.sbatch') && \
             sbatch --dependency=afterok:${id%%;*} '/scratch/yc.slurm/merge.sbatch'\n"
        ));
    }

    #[test]
    fn the_merge_takes_every_shard_folder_and_one_cpu() {
        let s = merge(&layout(1), "yc", &resources());
        let d = directives_of(&s);
        assert!(d.contains(&"--cpus-per-task=1") && d.contains(&"--time=1-2:00"));
        assert!(!d.iter().any(|l| l.starts_with("--array")));
        assert!(s.contains("for k in {0..0}; do"));
        assert!(
            s.ends_with("exec '/opt/it'\\''s/runner' merge '/scratch/yc' \"$dir\"/shard-{0..0}\n")
        );
    }

    /// Runs the merge script's shard check with bash on a folder where shards 0
    /// and 2 of 3 exist and a stand-in for the runner, and reads what it says.
    #[test]
    fn the_merge_names_the_missing_shards_and_how_to_run_them() {
        let Ok(bash) = which_bash() else {
            eprintln!("skipped: no bash on this machine");
            return;
        };
        let root = std::env::temp_dir().join(format!("runner-slurm-merge-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let dir = root.join("yc.slurm");
        for k in [0, 2] {
            std::fs::create_dir_all(dir.join(format!("shard-{k}"))).unwrap();
        }
        let l = Layout {
            runner: "/bin/echo".into(),
            job: root.join("yc.toml"),
            out: root.join("yc"),
            dir: dir.clone(),
            shards: 3,
        };
        let run = |s: &str| {
            std::process::Command::new(&bash)
                .arg("-c")
                .arg(s)
                .output()
                .unwrap()
        };
        let r = run(&merge(&l, "yc", &resources()));
        let said = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{said}");
        assert!(said.contains("shard(s) 1 of 3 missing"), "{said}");
        assert!(said.contains(&format!("sbatch --array=1 {}/array.sbatch", dir.display())));
        std::fs::create_dir_all(dir.join("shard-1")).unwrap();
        let r = run(&merge(&l, "yc", &resources()));
        let d = dir.display();
        assert_eq!(
            String::from_utf8_lossy(&r.stdout),
            format!(
                "merge {} {d}/shard-0 {d}/shard-1 {d}/shard-2\n",
                l.out.display()
            )
        );
        std::fs::remove_dir_all(&root).unwrap();
    }

    fn which_bash() -> Result<PathBuf, ()> {
        ["/bin/bash", "/usr/bin/bash"]
            .iter()
            .map(PathBuf::from)
            .find(|p| p.exists())
            .ok_or(())
    }
}
