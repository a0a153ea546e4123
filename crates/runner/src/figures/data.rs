//! What the figures draw of one task, taken from its typed results (its
//! kind's [`crate::kinds::Outcome::figures`]) when the task finishes, and kept
//! in the task's part as `figures.cbor` next to its table rows: so a run, a resumed run and a merge
//! of shards draw the same figures, and no figure depends on a table's column
//! names. CBOR keeps every `f64` exactly (NaN too), so a figure shows the very
//! numbers of the tables. What a figure shows still follows from which tables
//! the job writes: a table left out of `[output] tables` is left out of the
//! figures too.

use serde::{Deserialize, Serialize};

use super::branch_data::TaskBranches;
use super::forced::ForcedResponse;
use super::region_map::RegionMapFigure;
use super::stability_map::StabilityMap;
use crate::job::resolved::TableName;
use crate::job::Job;
use crate::regions::Region;
use crate::study::branches::BranchStudy;
use crate::study::forced::ForcedStudy;
use crate::study::map::MapStudy;
use crate::study::region_map::RegionMapStudy;
use crate::tasks::Task;

/// The file of a part that holds its task's [`TaskFigures`].
pub const FILE: &str = "figures.cbor";

/// One task of a job as the figures see it: its id, a legend label from its
/// swept values, and the depth of cut ro that amplitudes are shown relative to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskKey {
    pub id: usize,
    /// `yc = 2.25, zeta = 0.04`, or empty without a sweep.
    pub label: String,
    /// ro of this task (a swept value, or the model's).
    pub ro: f64,
}

/// What one task gives the figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TaskFigures {
    /// Figures 4-7: a branch task's branches, special points and regions.
    Branches(TaskBranches),
    /// Figure 3: a stability-map task's cells and boundaries.
    Map(StabilityMap),
    /// Figures 8-11: a forced task's runs that finished.
    Forced(Vec<ForcedResponse>),
    /// A region-map task's regions, curves and codimension-two points.
    RegionMap(RegionMapFigure),
    /// A task that draws nothing (failed, or of a kind without figures).
    Nothing,
}

/// Why a part's figure data cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    #[error("cannot encode the figure data: {0}")]
    Encode(String),
    #[error("unreadable figure data (figures.cbor; a part of an older runner? run again without --resume): {0}")]
    Decode(String),
}

impl TaskKey {
    /// The key of `task`.
    fn of(task: &Task) -> Self {
        TaskKey {
            id: task.id,
            label: task
                .values
                .iter()
                .map(|(p, v)| format!("{p} = {v}"))
                .collect::<Vec<_>>()
                .join(", "),
            ro: task.params.ro,
        }
    }
}

/// Whether `job` writes `table` (a figure shows only what the tables hold).
fn writes(job: &Job) -> impl Fn(TableName) -> bool + '_ {
    |name| job.output.tables.contains(&name)
}

impl TaskFigures {
    /// What the figures draw of a branch task: its branches and `regions`.
    pub fn branches(job: &Job, task: &Task, study: &BranchStudy, regions: &[Region]) -> Self {
        let key = TaskKey::of(task);
        Self::Branches(TaskBranches::of(job, key, study, regions, writes(job)))
    }

    /// What the figures draw of a stability-map task (nothing without the
    /// `stability_map` table, or without cells on a grid).
    pub fn map(job: &Job, task: &Task, map: &MapStudy) -> Self {
        if !writes(job)(TableName::STABILITY_MAP) {
            return Self::Nothing;
        }
        StabilityMap::of(job, TaskKey::of(task), task, map, writes(job))
            .map_or(Self::Nothing, Self::Map)
    }

    /// What the figures draw of a forced task: its runs that finished
    /// (nothing without the `timeseries` table).
    pub fn forced(job: &Job, task: &Task, study: &ForcedStudy) -> Self {
        if !writes(job)(TableName::TIMESERIES) {
            return Self::Nothing;
        }
        let key = TaskKey::of(task);
        Self::Forced(ForcedResponse::of(job, &key, task, study, writes(job)))
    }

    /// What the figures draw of a region-map task (nothing when the job
    /// writes none of `plane_regions`, `curves`, `codim2_points`).
    pub fn region_map(job: &Job, task: &Task, study: &RegionMapStudy) -> Self {
        RegionMapFigure::of(job, TaskKey::of(task), task, study, writes(job))
            .map_or(Self::Nothing, Self::RegionMap)
    }

    /// The CBOR bytes of `figures.cbor`.
    pub fn to_bytes(&self) -> Result<Vec<u8>, DataError> {
        let mut out = Vec::new();
        ciborium::into_writer(self, &mut out).map_err(|e| DataError::Encode(e.to_string()))?;
        Ok(out)
    }

    /// Reads back what [`TaskFigures::to_bytes`] wrote.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, DataError> {
        ciborium::from_reader(bytes).map_err(|e| DataError::Decode(e.to_string()))
    }
}
