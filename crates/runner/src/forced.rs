//! What the forced kinds share in a run's output: the verdicts of forced runs,
//! their counts, and their records in `manifest.json`.

use std::collections::BTreeMap;

use continuation::forced::MotionKind;
use serde::Serialize;

use crate::study::forced_start::InitialState;
use crate::study::{forced, forced_branch, forced_map};

/// The name of a kind of motion, with its period or number of curves.
pub(crate) fn kind_label(kind: MotionKind) -> String {
    match kind {
        MotionKind::Quasiperiodic {
            curves,
            rotation_number,
        } => format!("quasiperiodic ({curves} curve(s), rotation {rotation_number:.4})"),
        k => verdict(Some(k)),
    }
}

/// The verdict of a run as counted and compared: the kind with its period or
/// number of curves (not the rotation number), `failed` for a failed run.
pub fn verdict(kind: Option<MotionKind>) -> String {
    match kind {
        Some(MotionKind::Periodic { period }) => format!("period {period}"),
        Some(MotionKind::Quasiperiodic { curves: 1, .. }) => "quasiperiodic".into(),
        Some(MotionKind::Quasiperiodic { curves, .. }) => {
            format!("quasiperiodic ({curves} curves)")
        }
        Some(MotionKind::Chaotic) => "chaotic".into(),
        Some(MotionKind::Transient { period }) => format!("unresolved (transient, {period})"),
        Some(MotionKind::Unresolved) => "unresolved".into(),
        None => "failed".into(),
    }
}

/// The distinct verdicts of a grid point from its start and its nearby starts,
/// in order of name.
pub fn verdict_set(reading: &forced_map::Reading) -> Vec<String> {
    let kinds = std::iter::once(Some(reading.classification.kind)).chain(reading.nearby.clone());
    let mut names: Vec<String> = kinds.map(verdict).collect();
    names.sort();
    names.dedup();
    names
}

/// How many grid points of each kind, `period` kinds counted by their period.
pub(crate) fn census<'a>(
    kinds: impl Iterator<Item = Option<MotionKind>> + 'a,
) -> BTreeMap<String, usize> {
    let mut counts = BTreeMap::new();
    for kind in kinds {
        *counts.entry(verdict(kind)).or_insert(0) += 1;
    }
    counts
}

pub(crate) fn map_kinds(
    map: &forced_map::ForcedMapStudy,
) -> impl Iterator<Item = Option<MotionKind>> + '_ {
    map.points
        .iter()
        .map(|p| p.reading.as_ref().ok().map(|r| r.classification.kind))
}

/// One run's record.
#[derive(Debug, Serialize)]
pub struct RunRecord<'a> {
    /// The index in `[[forced.start]]`.
    pub start: usize,
    /// The initial state, and the cycle it lies on for a cycle start.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub initial: Option<&'a InitialState>,
    /// The kind of motion (`period 2`, `chaotic`, ...).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    /// The Lyapunov exponents and their standard errors, per time unit.
    pub exponents: Vec<f64>,
    pub exponent_errors: Vec<f64>,
    /// Integrator steps (accepted, rejected) of the run and of the exponents.
    pub steps: [usize; 2],
    /// Forcing periods integrated before the record.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub transient_periods: Option<usize>,
    /// Whether an automatic transient reached its cap before the verdict held.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub capped: Option<bool>,
}

impl<'a> RunRecord<'a> {
    /// The record of a start alone (a map's or a branch's, or a failed run).
    fn initial(start: usize, initial: Option<&'a InitialState>) -> Self {
        Self {
            start,
            initial,
            kind: None,
            exponents: Vec::new(),
            exponent_errors: Vec::new(),
            steps: [0, 0],
            transient_periods: None,
            capped: None,
        }
    }
}

/// The forced part of a task's record in `manifest.json`.
#[derive(Debug, Serialize)]
pub struct ForcedRecord<'a> {
    /// Per start.
    pub runs: Vec<RunRecord<'a>>,
    /// A map: the number of grid runs of each kind.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kinds: Option<BTreeMap<String, usize>>,
    /// A map: how long each grid run ran.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub transients: Option<Transients>,
}

/// How long the grid runs of a map ran before their records, in the order of
/// `classification.csv` (0 for a failed run).
#[derive(Debug, Serialize)]
pub struct Transients {
    /// Forcing periods before the record, per grid run.
    pub periods: Vec<usize>,
    /// The indices of the grid runs whose automatic transient reached its cap.
    pub capped: Vec<usize>,
    /// The indices of the grid runs whose nearby starts gave another verdict.
    pub start_dependent: Vec<usize>,
}

pub(crate) fn transients(map: &forced_map::ForcedMapStudy) -> Transients {
    let readings: Vec<_> = map.points.iter().map(|p| p.reading.as_ref().ok()).collect();
    let indices = |keep: &dyn Fn(&forced_map::Reading) -> bool| {
        (0..readings.len())
            .filter(|&i| readings[i].is_some_and(keep))
            .collect()
    };
    Transients {
        periods: readings
            .iter()
            .map(|r| r.map_or(0, |r| r.transient_periods))
            .collect(),
        capped: indices(&|r| r.capped),
        start_dependent: indices(&|r| verdict_set(r).len() > 1),
    }
}

/// The record of a task of forced runs.
pub fn run_record(study: &forced::ForcedStudy) -> ForcedRecord<'_> {
    ForcedRecord {
        runs: study
            .runs
            .iter()
            .enumerate()
            .map(|(start, r)| match r {
                Ok(run) => {
                    let (a, l) = (&run.analysis.trajectory.stats, &run.analysis.lyapunov);
                    RunRecord {
                        start,
                        initial: Some(&run.initial),
                        kind: Some(kind_label(run.analysis.classification.kind)),
                        exponents: l.exponents.clone(),
                        exponent_errors: l.errors.clone(),
                        steps: [a.steps + l.stats.steps, a.rejected + l.stats.rejected],
                        transient_periods: Some(run.analysis.transient_periods),
                        capped: Some(run.analysis.capped),
                    }
                }
                Err(_) => RunRecord::initial(start, None),
            })
            .collect(),
        kinds: None,
        transients: None,
    }
}

/// The record of a forced-map task.
pub fn map_record(map: &forced_map::ForcedMapStudy) -> ForcedRecord<'_> {
    ForcedRecord {
        runs: map
            .initial
            .iter()
            .enumerate()
            .map(|(start, s)| RunRecord::initial(start, s.as_ref().ok()))
            .collect(),
        kinds: Some(census(map_kinds(map))),
        transients: Some(transients(map)),
    }
}

/// The record of a forced-branch task.
pub fn branch_record(study: &forced_branch::ForcedBranchStudy) -> ForcedRecord<'_> {
    ForcedRecord {
        runs: study
            .initial
            .iter()
            .enumerate()
            .map(|(start, s)| RunRecord::initial(start, s.as_ref()))
            .collect(),
        kinds: None,
        transients: None,
    }
}
