//! `kind = "branches"`: the equilibrium branch along the continuation parameter,
//! the cycle branches from its Hopf points, and the regions read from them
//! ([`crate::study::branches`], [`crate::regions`]).

use joint_model::family::Parameter;

use super::{Outcome, Record, Section, Settings, Study};
use crate::figures::TaskFigures;
use crate::job::resolve::Checker;
use crate::job::resolved::{Job, Model, TableName};
use crate::job::schema::JobFile;
use crate::job::JobError;
use crate::manifest::{end, BranchRecord};
use crate::regions::{self, Region};
use crate::study::branches::{self, BranchStudy};
use crate::study::listener::Listener;
use crate::study::Failure;
use crate::tables::{self, Cell};
use crate::tasks::Task;

/// The study of a branch job.
pub struct Branches;

/// A branch task's branches and the regions read from them.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchOutcome {
    pub study: BranchStudy,
    pub regions: Vec<Region>,
}

const TABLES: [TableName; 4] = [
    TableName::EQUILIBRIA,
    TableName::CYCLES,
    TableName::SPECIAL_POINTS,
    TableName::REGIONS,
];

impl Study for Branches {
    fn sections(&self) -> &'static [Section] {
        &[Section::Continuation]
    }

    fn settings(&self, checker: &Checker, file: &JobFile, _: &Model) -> Result<Settings, JobError> {
        let c = file.continuation.as_ref().map(|c| c.get_ref());
        Ok(Settings {
            continuation: Some(checker.continuation(&c.cloned().unwrap_or_default())?),
            ..Settings::default()
        })
    }

    fn tables(&self) -> &'static [TableName] {
        &TABLES
    }

    fn starts_at(&self, job: &Job) -> Option<(Parameter, f64)> {
        job.continuation.as_ref().map(|c| (c.parameter, c.start))
    }

    fn run(&self, job: &Job, task: &Task, observer: &dyn Listener) -> Box<dyn Outcome> {
        let Some(c) = &job.continuation else {
            return super::no_settings();
        };
        match branches::run(task.params, &task.fixed_point, c, observer) {
            Ok(study) => {
                let regions = regions::regions(&study, c.range);
                Box::new(BranchOutcome { study, regions })
            }
            Err(f) => Box::new(super::Failed(f)),
        }
    }
}

impl Outcome for BranchOutcome {
    fn failures(&self) -> Vec<&Failure> {
        self.study.failures.iter().collect()
    }

    fn summary(&self) -> String {
        let names: Vec<&str> = self.regions.iter().map(|r| r.name.as_str()).collect();
        format!(
            "{} Hopf, {} cycle branch(es), regions {}",
            self.study.equilibrium.hopf.len(),
            self.study.cycles.len(),
            names.join(" ")
        )
    }

    fn rows(&self, _: &Job, task: &Task, table: TableName) -> Vec<Vec<Cell>> {
        let periodic: Vec<tables::Periodic> = self
            .study
            .cycles
            .iter()
            .map(|c| (c.id, c.harmonics, &c.branch))
            .collect();
        match table {
            TableName::EQUILIBRIA => tables::equilibria(task, &self.study),
            TableName::CYCLES => tables::cycles(task, &periodic),
            TableName::SPECIAL_POINTS => tables::special_points(task, Some(&self.study), &periodic),
            TableName::REGIONS => tables::regions(task, &self.regions),
            _ => Vec::new(),
        }
    }

    fn record(&self) -> Record<'_> {
        let study = &self.study;
        let eq = BranchRecord {
            id: 0,
            kind: "equilibrium",
            from_hopf: None,
            start: None,
            end: end(&study.equilibrium.end),
            points: study.equilibrium.points.len(),
        };
        let cycles = study.cycles.iter().map(|c| BranchRecord {
            id: c.id,
            kind: "periodic",
            from_hopf: c.hopf.map(|k| k + 1),
            start: Some(&c.branch.start),
            end: end(&c.branch.end),
            points: c.branch.points.len(),
        });
        Record {
            harmonics: Some(study.harmonics),
            harmonic_comparisons: &study.comparisons,
            branches: std::iter::once(eq).chain(cycles).collect(),
            forced: None,
            search: study.search.as_deref(),
            raster: None,
            fold_starts: &study.fold_starts,
        }
    }

    fn figures(&self, job: &Job, task: &Task) -> TaskFigures {
        TaskFigures::branches(job, task, &self.study, &self.regions)
    }
}
