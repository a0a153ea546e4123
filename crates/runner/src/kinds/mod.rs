//! The job kinds. Each kind is one [`Study`]: its settings (the part of the job
//! file that belongs to it, checked), where its tasks start, what one task
//! computes, the tables and figures it writes. The rest of the runner (job
//! files, sweeps, the worker pool, parts, manifest, output folder) is the same
//! for every kind and reaches a kind only through [`JobKind::study`].
//!
//! Adding a kind: one module here implementing [`Study`] and [`Outcome`], and
//! one line in the list of [`JobKind`] (docs/extending.md, "A new job kind").

use std::fmt::Debug;
use std::path::Path;

use joint_model::family::Parameter;

use crate::figures::{FigureError, TaskFigures};
use crate::job::resolve::Checker;
use crate::job::resolved::{Job, Model, TableName};
use crate::job::schema::JobFile;
use crate::job::JobError;
use crate::manifest::BranchRecord;
use crate::study::harmonics::Comparison;
use crate::study::listener::Listener;
use crate::study::Failure;
use crate::tables::Cell;
use crate::tasks::Task;

pub mod branches;
pub mod forced;
pub mod forced_branch;
pub mod forced_kinds;
pub mod forced_map;
pub mod region_map;
pub mod stability_map;
#[cfg(test)]
pub mod toy;

/// A table of the job file that belongs to some kinds only; each [`Study`]
/// declares its own ([`Study::sections`]), and the checker refuses the others at
/// their place in the file before the kind's settings are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    Continuation,
    Map,
    Forced,
    RegionMap,
}

impl Section {
    /// Every section, in the order the checker looks for foreign ones.
    pub const ALL: [Section; 4] = [
        Section::Continuation,
        Section::Map,
        Section::Forced,
        Section::RegionMap,
    ];

    /// The table's name in the job file.
    pub fn key(self) -> &'static str {
        match self {
            Section::Continuation => "continuation",
            Section::Map => "map",
            Section::Forced => "forced",
            Section::RegionMap => "region_map",
        }
    }
}

/// The settings of a job that belong to its kind, as the job holds them: the
/// tables `[continuation]`, `[map]`, `[forced]` and `[region_map]` of the job
/// file, resolved.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Settings {
    pub continuation: Option<crate::job::resolved::Continuation>,
    pub map: Option<crate::job::resolved::Map>,
    pub forced: Option<crate::job::forced::Forced>,
    pub region_map: Option<crate::job::resolved::RegionMap>,
}

/// One job kind.
pub trait Study: Sync {
    /// The tables of the job file that are the kind's own: the checker refuses
    /// any other [`Section`] before [`Study::settings`] is called. A kind that
    /// takes [`Section::Forced`] is forced (its jobs set and sweep eps and
    /// Omega, docs/model.md section 6).
    fn sections(&self) -> &'static [Section];

    /// Resolves the kind's tables of `file` (none of the other kinds' is there),
    /// with `model` resolved already; errors name the key and its place in the
    /// file.
    fn settings(
        &self,
        checker: &Checker,
        file: &JobFile,
        model: &Model,
    ) -> Result<Settings, JobError>;

    /// The tables the kind can write, in their default order.
    fn tables(&self) -> &'static [TableName];

    /// The columns of `table` after `task` and the swept parameters: those of
    /// [`crate::tables::columns`] unless the kind writes a table of its own.
    fn columns(&self, job: &Job, table: TableName) -> Vec<String> {
        crate::tables::columns(job, table)
    }

    /// The continuation parameter and its value where a task starts, when the
    /// kind starts a task elsewhere than at the task's own parameters.
    fn starts_at(&self, _job: &Job) -> Option<(Parameter, f64)> {
        None
    }

    /// The numerics of one task; `observer` hears the stages and their progress.
    /// The task's fixed point, solved in the preflight, is `task.fixed_point`.
    fn run(&self, job: &Job, task: &Task, observer: &dyn Listener) -> Box<dyn Outcome>;

    /// Draws the figures of a finished run into `out` from what every task's
    /// [`Outcome::figures`] gave (in task order), in parallel on the current
    /// rayon pool; returns the files written.
    fn figures(
        &self,
        job: &Job,
        tasks: &[TaskFigures],
        out: &Path,
    ) -> Result<Vec<String>, FigureError> {
        crate::figures::draw(job, tasks, out)
    }
}

/// What one task of a kind produced: its results, before any table is made.
pub trait Outcome: Debug + Send + Sync {
    /// Everything that did not complete.
    fn failures(&self) -> Vec<&Failure>;

    /// What the task found, in a few words (the progress line of a finished
    /// task, before its time and failures).
    fn summary(&self) -> String;

    /// The rows of `table` for `task`, each starting with the task's
    /// [`crate::tables::key`].
    fn rows(&self, job: &Job, task: &Task, table: TableName) -> Vec<Vec<Cell>>;

    /// The kind's part of the task's record in `manifest.json`.
    fn record(&self) -> Record<'_> {
        Record::default()
    }

    /// What the figures draw of `task` (kept in its part, drawn by
    /// [`Study::figures`] when the run finishes); nothing by default.
    fn figures(&self, _job: &Job, _task: &Task) -> TaskFigures {
        TaskFigures::Nothing
    }
}

/// The kind's part of a task record in `manifest.json`.
#[derive(Debug, Default)]
pub struct Record<'a> {
    /// The harmonics used.
    pub harmonics: Option<usize>,
    /// The comparisons of `harmonics = "auto"`.
    pub harmonic_comparisons: &'a [Comparison],
    /// The branches followed.
    pub branches: Vec<BranchRecord<'a>>,
    /// The forced runs.
    pub forced: Option<crate::forced::ForcedRecord<'a>>,
    /// What the search for cycles not born at a Hopf point looked for and found.
    pub search: Option<&'a crate::study::search::SearchReport>,
    /// A region map's raster: its cells and the band between curves that set them.
    pub raster: Option<region_map::RasterRecord>,
    /// What each start from a given fold looked for and found.
    pub fold_starts: &'a [crate::study::search::FoldStartReport],
}

/// A task that produced nothing usable (its first stage failed, or it panicked).
#[derive(Debug, Clone, PartialEq)]
pub struct Failed(pub Failure);

impl Outcome for Failed {
    fn failures(&self) -> Vec<&Failure> {
        vec![&self.0]
    }

    fn summary(&self) -> String {
        "failed".into()
    }

    fn rows(&self, _: &Job, _: &Task, _: TableName) -> Vec<Vec<Cell>> {
        Vec::new()
    }
}

/// The list of kinds: the enum of job files (`kind = "..."`, the variant in
/// snake case) and the [`Study`] of each, one line per kind
/// (`Variant => module::Study,` after its doc comment; `#[cfg(test)]` for a kind
/// of the tests).
macro_rules! kinds {
    ($($(#[doc = $doc:expr])* $(#[cfg($cfg:meta)])? $variant:ident => $study:expr,)+) => {
        /// What a job computes.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
        #[serde(rename_all = "snake_case")]
        pub enum JobKind {
            $($(#[doc = $doc])* $(#[cfg($cfg)])? $variant,)+
        }

        impl JobKind {
            /// Every kind, in the order of the list.
            pub const ALL: &'static [JobKind] = &[$($(#[cfg($cfg)])? JobKind::$variant,)+];

            /// The study of this kind.
            pub fn study(self) -> &'static dyn Study {
                match self {
                    $($(#[cfg($cfg)])? JobKind::$variant => &$study,)+
                }
            }
        }
    };
}

kinds! {
    /// Equilibrium and periodic branches along one parameter, with regions.
    Branches => branches::Branches,
    /// Fixed-point stability on a grid (the paper's Figure 3).
    StabilityMap => stability_map::StabilityMap,
    /// Forced time-domain runs, their sections, spectra and kind of motion.
    Forced => forced_kinds::ForcedKind::<forced::Forced>::STUDY,
    /// The kind of forced motion on a grid of eps and/or omega.
    ForcedMap => forced_kinds::ForcedKind::<forced_map::ForcedMap>::STUDY,
    /// Forced harmonic-balance continuation in eps or omega.
    ForcedBranch => forced_kinds::ForcedKind::<forced_branch::ForcedBranch>::STUDY,
    /// The boundaries and named regions of a plane of two parameters.
    RegionMap => region_map::RegionMap,
    /// The example kind of docs/extending.md: the fixed point of every task.
    #[cfg(test)]
    Toy => toy::Toy,
}

impl Default for JobKind {
    /// A job without `kind` is a branch job.
    fn default() -> Self {
        JobKind::Branches
    }
}

impl JobKind {
    /// Whether the job is forced: its kind takes `[forced]` ([`Study::sections`]).
    pub fn is_forced(self) -> bool {
        self.study().sections().contains(&Section::Forced)
    }

    /// The name of the kind in job files (`kind = "..."`).
    pub fn name(self) -> String {
        match serde_json::to_value(self) {
            Ok(serde_json::Value::String(name)) => name,
            _ => format!("{self:?}"),
        }
    }
}

/// The outcome of a task whose job lacks its kind's settings (a job built by
/// hand, not resolved from a file).
fn no_settings() -> Box<dyn Outcome> {
    Box::new(Failed(Failure::new(
        "job",
        "the job has no settings for its kind",
    )))
}
