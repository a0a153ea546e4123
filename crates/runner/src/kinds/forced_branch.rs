//! `kind = "forced_branch"`: forced response curves by harmonic-balance
//! continuation in eps or omega ([`crate::study::forced_branch`]).

use joint_model::NormalizedParams;

use super::forced_kinds::Forcing;
use super::{Outcome, Record};
use crate::job::forced::Forced;
use crate::job::resolved::{Job, JobKind, TableName};
use crate::manifest::{end, BranchRecord};
use crate::study::forced_branch::{run, ForcedBranchStudy};
use crate::study::listener::Listener;
use crate::study::Failure;
use crate::tables::{self, Cell};
use crate::tasks::Task;

/// What is the forced-branch kind's own: `[forced.branch]`.
pub struct ForcedBranch;

impl Forcing for ForcedBranch {
    const KIND: JobKind = JobKind::ForcedBranch;
    const TABLES: &'static [TableName] = &[TableName::CYCLES, TableName::SPECIAL_POINTS];
    type Outcome = ForcedBranchStudy;

    fn run(
        forced: &Forced,
        params: NormalizedParams,
        observer: &dyn Listener,
    ) -> Option<ForcedBranchStudy> {
        let branch = forced.branch?;
        Some(run(params, forced, &branch, observer))
    }
}

impl Outcome for ForcedBranchStudy {
    fn failures(&self) -> Vec<&Failure> {
        self.failures.iter().collect()
    }

    /// The branches, their points and special points.
    fn summary(&self) -> String {
        let special: usize = self.branches.iter().map(|b| b.branch.special.len()).sum();
        let points: usize = self.branches.iter().map(|b| b.branch.points.len()).sum();
        format!(
            "{} response branch(es), {points} points, {special} special point(s)",
            self.branches.len()
        )
    }

    fn rows(&self, _: &Job, task: &Task, table: TableName) -> Vec<Vec<Cell>> {
        let periodic: Vec<tables::Periodic> = self
            .branches
            .iter()
            .map(|b| (b.id, b.harmonics, &b.branch))
            .collect();
        match table {
            TableName::CYCLES => tables::cycles(task, &periodic),
            TableName::SPECIAL_POINTS => tables::special_points(task, None, &periodic),
            _ => Vec::new(),
        }
    }

    fn record(&self) -> Record<'_> {
        Record {
            branches: self
                .branches
                .iter()
                .map(|b| BranchRecord {
                    id: b.id,
                    kind: "forced_response",
                    from_hopf: None,
                    start: Some(&b.branch.start),
                    end: end(&b.branch.end),
                    points: b.branch.points.len(),
                })
                .collect(),
            forced: Some(crate::forced::branch_record(self)),
            ..Record::default()
        }
    }
}
