//! `kind = "stability_map"`: the fixed point's stability on a grid of two
//! parameters with the analytic boundaries, the paper's Figure 3
//! ([`crate::study::map`]).

use super::{Outcome, Section, Settings, Study};
use crate::figures::TaskFigures;
use crate::job::resolve::Checker;
use crate::job::resolved::{Job, Model, TableName};
use crate::job::schema::JobFile;
use crate::job::JobError;
use crate::study::listener::Listener;
use crate::study::map::{self, MapStudy};
use crate::study::Failure;
use crate::tables::{self, Cell};
use crate::tasks::Task;

/// The study of a stability-map job.
pub struct StabilityMap;

const TABLES: [TableName; 2] = [TableName::STABILITY_MAP, TableName::BOUNDARIES];

impl Study for StabilityMap {
    fn sections(&self) -> &'static [Section] {
        &[Section::Map]
    }

    fn settings(&self, checker: &Checker, file: &JobFile, _: &Model) -> Result<Settings, JobError> {
        let m = file.map.as_ref().map(|m| m.get_ref());
        Ok(Settings {
            map: Some(checker.map(&m.cloned().unwrap_or_default())?),
            ..Settings::default()
        })
    }

    fn tables(&self) -> &'static [TableName] {
        &TABLES
    }

    fn run(&self, job: &Job, task: &Task, observer: &dyn Listener) -> Box<dyn Outcome> {
        let Some(m) = &job.map else {
            return super::no_settings();
        };
        observer.stage("stability map");
        Box::new(map::run(task.params, m))
    }
}

impl Outcome for MapStudy {
    fn failures(&self) -> Vec<&Failure> {
        Vec::new()
    }

    fn summary(&self) -> String {
        format!("{} cells", self.cells.len())
    }

    fn rows(&self, _: &Job, task: &Task, table: TableName) -> Vec<Vec<Cell>> {
        match table {
            TableName::STABILITY_MAP => tables::stability_map(task, self),
            TableName::BOUNDARIES => tables::boundaries(task, self),
            _ => Vec::new(),
        }
    }

    fn figures(&self, job: &Job, task: &Task) -> TaskFigures {
        TaskFigures::map(job, task, self)
    }
}
