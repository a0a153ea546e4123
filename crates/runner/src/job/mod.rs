//! Job files: the schema as written, the checks, and the job as it runs.
//! Data flows one way: file text -> [`schema::JobFile`] -> [`resolved::Job`]
//! -> its tasks ([`Plan`]).

pub mod error;
pub mod fold_start;
pub mod forced;
pub mod forced_schema;
pub mod resolve;
pub mod resolved;
pub mod schema;
pub mod search;

use std::path::Path;

pub use error::JobError;
pub use resolved::Job;

use crate::tasks::Task;

/// A checked job and its tasks, each with the fixed point where it starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub job: Job,
    pub tasks: Vec<Task>,
}

/// Reads, parses and checks the job file at `path`: every value, then every check
/// a run makes before work starts ([`crate::preflight`]), located in the file.
pub fn load(path: &Path) -> Result<Plan, JobError> {
    let source = std::fs::read_to_string(path)
        .map_err(|e| JobError::file(path, format!("cannot read the job file: {e}")))?;
    let job = resolve::resolve(path, &source)?;
    let tasks = crate::preflight::preflight(&job)
        .map_err(|e| JobError::at_key(path, &source, &e.key, e.element, e.message))?;
    Ok(Plan { job, tasks })
}
