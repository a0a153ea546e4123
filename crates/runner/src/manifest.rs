//! `manifest.json`: the job as resolved, the program, per task what ran, how it
//! ended and how long it took, the overall status, and every file of the folder
//! with its size and SHA-256.

use std::collections::BTreeMap;
use std::path::Path;

use continuation::equilibrium::BranchEnd;
use serde::Serialize;

use crate::job::Job;
use crate::outcome::TaskOutcome;
use crate::study::harmonics::Comparison;
use crate::study::Failure;

/// The record of a run, before its files are listed.
#[derive(Debug, Serialize)]
pub struct Manifest<'a> {
    pub program: &'static str,
    pub version: &'static str,
    pub job_file: String,
    pub job: &'a Job,
    /// SHA-256 of the resolved job, as in every part.
    pub job_sha256: &'a str,
    /// `K/N` for a shard folder.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shard: Option<String>,
    /// The shard folders a merge read.
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub merged_from: Vec<String>,
    pub threads: usize,
    /// `ok` when every task completed, `failed` when one or more did not.
    pub status: &'static str,
    pub total_seconds: f64,
    /// Tasks taken from the parts of an earlier run (`--resume`), not run again.
    pub resumed_tasks: usize,
    /// Each task's record ([`TaskRecord`]), in task order.
    pub tasks: Vec<serde_json::Value>,
}

/// One task's record.
#[derive(Debug, Serialize)]
pub struct TaskRecord<'a> {
    pub id: usize,
    pub values: BTreeMap<&'static str, f64>,
    pub status: &'static str,
    pub failures: Vec<&'a Failure>,
    pub seconds: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub harmonics: Option<usize>,
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub harmonic_comparisons: &'a [Comparison],
    pub branches: Vec<BranchRecord<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forced: Option<crate::forced::ForcedRecord<'a>>,
    /// What the search for cycles not born at a Hopf point looked for and found.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub search: Option<&'a crate::study::search::SearchReport>,
    /// A region map's raster: its cells and the band between curves that set them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub raster: Option<crate::kinds::region_map::RasterRecord>,
    /// What each start from a given fold looked for and found.
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub fold_starts: &'a [crate::study::search::FoldStartReport],
}

/// One branch of a task.
#[derive(Debug, Serialize)]
pub struct BranchRecord<'a> {
    pub id: usize,
    pub kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub from_hopf: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start: Option<&'a str>,
    pub end: String,
    pub points: usize,
}

/// How a branch ended, in words.
pub fn end(e: &BranchEnd) -> String {
    match e {
        BranchEnd::ParameterRange { lambda } => format!("left the range at {lambda}"),
        BranchEnd::MaxPoints => "point budget used".into(),
        BranchEnd::ReturnedToEquilibrium { lambda } => {
            format!("returned to an equilibrium at {lambda}")
        }
        BranchEnd::Closed { lambda } => format!("closed on itself at {lambda}"),
        BranchEnd::Failed { lambda, reason } => format!("failed at {lambda}: {reason}"),
    }
}

fn task(t: &TaskOutcome) -> TaskRecord<'_> {
    let failures = t.failures();
    let record = t.outcome.record();
    TaskRecord {
        id: t.task.id,
        values: t.task.values.iter().map(|(p, v)| (p.name(), *v)).collect(),
        status: if failures.is_empty() { "ok" } else { "failed" },
        failures,
        seconds: t.seconds,
        harmonics: record.harmonics,
        harmonic_comparisons: record.harmonic_comparisons,
        branches: record.branches,
        forced: record.forced,
        search: record.search,
        raster: record.raster,
        fold_starts: record.fold_starts,
    }
}

/// Task `t`'s record, as kept in its part and listed in the manifest.
pub fn record(t: &TaskOutcome) -> serde_json::Value {
    serde_json::to_value(task(t)).unwrap_or_else(|e| {
        serde_json::json!({
            "id": t.task.id,
            "status": "failed",
            "failures": [{"stage": "manifest", "message": e.to_string()}],
        })
    })
}

/// Whether a task record says the task completed.
pub fn record_ok(record: &serde_json::Value) -> bool {
    record["status"] == "ok"
}

/// The overall status of a run of tasks with these records.
pub fn status(records: &[serde_json::Value]) -> &'static str {
    if records.iter().all(record_ok) {
        "ok"
    } else {
        "failed"
    }
}

/// Lists every file of `dir` (but the manifest itself) with its size and
/// SHA-256 under `files` and writes `dir/manifest.json`.
pub fn write(dir: &Path, mut manifest: serde_json::Value) -> std::io::Result<()> {
    let files = crate::checksum::listing(dir, NAME)?;
    manifest["files"] = serde_json::to_value(files)?;
    crate::write::json(dir, NAME, &manifest)
}

/// The manifest's file name.
pub const NAME: &str = "manifest.json";
