//! A toy job kind, the example of docs/extending.md ("A new job kind"): every
//! task writes the fixed point where it starts, one row to a table of its own.
//! It is built for the tests only (`kinds!` lists it under `cfg(test)`); the
//! tests run it from a job file to the CSV like any other kind.

use super::{Outcome, Section, Settings, Study};
use crate::job::resolve::Checker;
use crate::job::resolved::{Job, Model, TableName};
use crate::job::schema::JobFile;
use crate::job::JobError;
use crate::study::listener::Listener;
use crate::study::Failure;
use crate::tables::{key, Cell};
use crate::tasks::Task;

/// The toy kind's study.
pub struct Toy;

/// Its one table, `fixed_point.csv`.
pub const FIXED_POINT: TableName = TableName::new("fixed_point");

const TABLES: [TableName; 1] = [FIXED_POINT];

impl Study for Toy {
    /// None of the job file's kind tables: the toy has no settings of its own.
    fn sections(&self) -> &'static [Section] {
        &[]
    }

    fn settings(&self, _: &Checker, _: &JobFile, _: &Model) -> Result<Settings, JobError> {
        Ok(Settings::default())
    }

    fn tables(&self) -> &'static [TableName] {
        &TABLES
    }

    fn columns(&self, _: &Job, _: TableName) -> Vec<String> {
        ["z1", "z2", "approx_error"].map(String::from).to_vec()
    }

    fn run(&self, _: &Job, task: &Task, observer: &dyn Listener) -> Box<dyn Outcome> {
        observer.stage("fixed point");
        Box::new(ToyOutcome(task.fixed_point))
    }
}

/// A toy task's result: its fixed point.
#[derive(Debug)]
pub struct ToyOutcome(joint_model::FixedPoint);

impl Outcome for ToyOutcome {
    fn failures(&self) -> Vec<&Failure> {
        Vec::new()
    }

    fn summary(&self) -> String {
        format!("z = ({:.6e}, {:.6e})", self.0.z[0], self.0.z[1])
    }

    fn rows(&self, _: &Job, task: &Task, _: TableName) -> Vec<Vec<Cell>> {
        let mut row = key(task);
        row.extend([self.0.z[0], self.0.z[1], self.0.approx_error].map(Cell::Float));
        vec![row]
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use crate::job::resolve::resolve;
    use crate::job::Plan;
    use crate::preflight::preflight;
    use crate::progress::Mode;
    use crate::run::{run, Options};

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("toy-kind-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    /// The toy kind runs like any kind: from a job file with a sweep to one row
    /// per task in task order, each a fixed point of the equations of motion
    /// (29) (their static residual, not the reduced equations (33) the
    /// preflight solved, vanishes there).
    #[test]
    fn a_toy_kind_runs_from_its_job_file_to_its_table() {
        let text = "name = \"toy\"\nkind = \"toy\"\n[sweep]\nyc = [1.5, 2.0, 2.5]\n";
        let job = resolve(Path::new("toy.toml"), text).unwrap();
        let plan = Plan {
            tasks: preflight(&job).unwrap(),
            job,
        };
        let out = scratch("run");
        let options = Options {
            threads: Some(2),
            out: Some(out.clone()),
            progress: Mode::Quiet,
            plots: true,
            resume: false,
            shard: None,
        };
        let summary = run(&plan, Path::new("toy.toml"), &options).unwrap();
        assert!(summary.failures.is_empty(), "{:?}", summary.failures);
        let csv = std::fs::read_to_string(out.join("fixed_point.csv")).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "task,yc,z1,z2,approx_error");
        assert_eq!(lines.len(), 4, "{csv}");
        for (i, (line, task)) in lines[1..].iter().zip(&plan.tasks).enumerate() {
            let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            assert_eq!(cells[0], i as f64);
            assert_eq!(cells[1], task.params.yc);
            let system = joint_model::motion::absolute(&task.params).unwrap();
            let mut residual = vec![0.0; 2];
            system.static_residual(&cells[2..4], &mut residual);
            let scale = task.params.ro;
            assert!(
                residual.iter().all(|r| r.abs() < 1e-9 * scale),
                "task {i}: residual {residual:?}"
            );
        }
        let _ = std::fs::remove_dir_all(&out);
    }

    /// A key of another kind is refused at its place in the file, like any bad
    /// value.
    #[test]
    fn a_toy_job_refuses_another_kinds_table() {
        let text = "name = \"toy\"\nkind = \"toy\"\n[continuation]\nstart = -1.0\n";
        let e = resolve(Path::new("toy.toml"), text)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("toy.toml:3:1") && e.contains("continuation"),
            "{e}"
        );
    }
}
