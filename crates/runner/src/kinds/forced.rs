//! `kind = "forced"`: forced time-domain runs from each start, their sections,
//! spectra, Lyapunov exponents and kind of motion ([`crate::study::forced`]).

use joint_model::NormalizedParams;

use super::forced_kinds::Forcing;
use super::{Outcome, Record};
use crate::figures::TaskFigures;
use crate::forced::{kind_label, run_record};
use crate::job::forced;
use crate::job::resolved::{Job, JobKind, TableName};
use crate::study::forced::{run, ForcedStudy};
use crate::study::listener::Listener;
use crate::study::Failure;
use crate::tables::{self, Cell};
use crate::tasks::Task;

/// What is the forced-run kind's own.
pub struct Forced;

impl Forcing for Forced {
    const KIND: JobKind = JobKind::Forced;
    const TABLES: &'static [TableName] = &[
        TableName::TIMESERIES,
        TableName::POINCARE,
        TableName::SPECTRUM,
        TableName::PEAKS,
        TableName::CLASSIFICATION,
        TableName::LYAPUNOV,
    ];
    type Outcome = ForcedStudy;

    fn run(
        forced: &forced::Forced,
        params: NormalizedParams,
        observer: &dyn Listener,
    ) -> Option<ForcedStudy> {
        Some(run(params, forced, observer))
    }
}

impl Outcome for ForcedStudy {
    /// The runs that did not complete.
    fn failures(&self) -> Vec<&Failure> {
        self.runs.iter().filter_map(|r| r.as_ref().err()).collect()
    }

    /// Each start's kind of motion and largest exponent.
    fn summary(&self) -> String {
        self.runs
            .iter()
            .enumerate()
            .map(|(i, r)| match r {
                Ok(run) => format!(
                    "start {i}: {}, lambda1 = {:.4} +- {:.1e}",
                    kind_label(run.analysis.classification.kind),
                    run.analysis.lyapunov.largest(),
                    run.analysis.lyapunov.largest_error()
                ),
                Err(_) => format!("start {i}: failed"),
            })
            .collect::<Vec<_>>()
            .join("; ")
    }

    fn rows(&self, job: &Job, task: &Task, table: TableName) -> Vec<Vec<Cell>> {
        tables::forced::run_rows(job, task, self, table)
    }

    fn record(&self) -> Record<'_> {
        Record::forced(run_record(self))
    }

    fn figures(&self, job: &Job, task: &Task) -> TaskFigures {
        TaskFigures::forced(job, task, self)
    }
}
