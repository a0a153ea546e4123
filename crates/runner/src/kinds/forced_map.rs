//! `kind = "forced_map"`: the kind of forced motion on a grid of eps and/or
//! omega ([`crate::study::forced_map`]).

use joint_model::NormalizedParams;

use super::forced_kinds::Forcing;
use super::{Outcome, Record};
use crate::forced::{census, map_kinds, map_record, transients};
use crate::job::forced::Forced;
use crate::job::resolved::{Job, JobKind, TableName};
use crate::study::forced_map::{run, ForcedMapStudy};
use crate::study::listener::Listener;
use crate::study::Failure;
use crate::tables::{self, Cell};
use crate::tasks::Task;

/// What is the forced-map kind's own: `[forced.grid]`.
pub struct ForcedMap;

impl Forcing for ForcedMap {
    const KIND: JobKind = JobKind::ForcedMap;
    const TABLES: &'static [TableName] = &[TableName::CLASSIFICATION, TableName::POINCARE];
    type Outcome = ForcedMapStudy;

    fn run(
        forced: &Forced,
        params: NormalizedParams,
        observer: &dyn Listener,
    ) -> Option<ForcedMapStudy> {
        let grid = forced.grid?;
        Some(run(params, forced, &grid, observer))
    }
}

impl Outcome for ForcedMapStudy {
    /// The starts that could not be found, and the grid points that did not
    /// complete from a start that was.
    fn failures(&self) -> Vec<&Failure> {
        let starts = self.initial.iter().filter_map(|s| s.as_ref().err());
        let points =
            self.points
                .iter()
                .filter_map(|p| match (&self.initial[p.start], &p.reading) {
                    (Ok(_), Err(f)) => Some(f),
                    _ => None,
                });
        starts.chain(points).collect()
    }

    /// The grid runs of each kind, and how many reached their transient's
    /// cap or depend on their start.
    fn summary(&self) -> String {
        let counts = census(map_kinds(self));
        let parts: Vec<String> = counts.iter().map(|(k, n)| format!("{n} {k}")).collect();
        let t = transients(self);
        format!(
            "{} grid runs: {} ({} capped, {} start-dependent)",
            self.points.len(),
            parts.join(", "),
            t.capped.len(),
            t.start_dependent.len()
        )
    }

    fn rows(&self, job: &Job, task: &Task, table: TableName) -> Vec<Vec<Cell>> {
        tables::forced::map_rows(job, task, self, table)
    }

    fn record(&self) -> Record<'_> {
        Record::forced(map_record(self))
    }
}
