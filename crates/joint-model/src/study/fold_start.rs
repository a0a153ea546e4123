//! A cycle branch started from a given fold of cycles (`[[continuation.fold_start]]`):
//! the user says only where the fold is, `at` (read off a region map's
//! cycle-fold curve, or by hand). Next to a fold of cycles a stable cycle exists
//! on one side, so the fixed point is kicked and settled by time integration
//! ([`super::search`]) at values growing away from `at` on both sides,
//! `at +- [0.1, 0.3, 1] tolerance` in turn; each cycle found is solved by
//! harmonic balance and continued both ways (or recognised on a branch already
//! computed), and the start succeeds once a branch through a cycle found has a
//! fold within `tolerance` of `at`. A guess of the fold's cycle from one
//! harmonic rarely converges there (the corrector's Jacobian is singular at the
//! fold); the settled motion is an exact cycle to start from.
//!
//! When no branch through the cycles found folds within `tolerance` of `at`,
//! the start is a failure naming where it looked and what it found; the
//! branches it continued are kept all the same (they are cycles of the task).

use continuation::periodic::{PeriodicSettings, SpecialKind};
use serde::Serialize;

use super::line::CycleBranch;
use super::listener::Listener;
use super::search::{CycleSearch, Searcher, ValueReport};
use super::Failure;
use crate::family::JointFamily;

/// The offsets from `at` searched, in units of the tolerance, each on the side
/// above `at` and then below it.
pub const OFFSETS: [f64; 3] = [0.1, 0.3, 1.0];

/// Where a fold is, as given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FoldStart {
    /// The parameter value of the fold.
    pub at: f64,
    /// How far from `at` the fold located may lie (parameter units).
    pub tolerance: f64,
}

/// The folds to start from and how their cycles are settled: as the search
/// settles (its `values` are not used).
#[derive(Debug, Clone, PartialEq)]
pub struct FoldStarts {
    /// The folds, in the order they are started.
    pub folds: Vec<FoldStart>,
    /// The kicks and the settling.
    pub settle: CycleSearch,
}

/// What one fold start looked for and found, for the manifest.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FoldStartReport {
    /// The fold as given.
    pub at: f64,
    /// The tolerance on its location.
    pub tolerance: f64,
    /// The starts at each value: `(u1, u2, u1', u2')`, relative to the fixed point.
    pub starts: Vec<Vec<f64>>,
    /// The values searched, in order, up to the one whose cycles gave the fold.
    pub searched: Vec<ValueReport>,
    /// The fold located nearest to `at` on the branches through the cycles
    /// found (within the tolerance when the start succeeded).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fold: Option<f64>,
    /// The id of the branch that has it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub branch: Option<usize>,
}

/// The values searched for the fold `f` inside `[lo, hi]`, in order.
fn values(f: &FoldStart, lo: f64, hi: f64) -> Vec<f64> {
    OFFSETS
        .iter()
        .flat_map(|k| [f.at + k * f.tolerance, f.at - k * f.tolerance])
        .filter(|v| (lo..=hi).contains(v))
        .collect()
}

/// The fold nearest to `at` of the branches `ids` among `branches`, with the
/// branch's id.
fn nearest_fold<'a>(
    at: f64,
    ids: impl IntoIterator<Item = usize>,
    branches: impl Iterator<Item = &'a CycleBranch> + Clone,
) -> Option<(f64, usize)> {
    ids.into_iter()
        .filter_map(|id| branches.clone().find(|c| c.id == id))
        .flat_map(|c| {
            c.branch
                .special
                .iter()
                .filter(|s| s.kind == SpecialKind::Fold)
                .map(move |s| (s.lambda, c.id))
        })
        .min_by(|a, b| (a.0 - at).abs().total_cmp(&(b.0 - at).abs()))
}

/// Starts a cycle branch from each fold of `s` on `family` (relative
/// coordinates): settled as `s` says, solved and
/// continued with `periodic`, recognised on `known` and on the branches of the
/// folds before. Returns the new branches (ids following `known`'s) and one
/// report per fold; a fold not located is a failure.
pub fn run(
    family: &JointFamily,
    s: &FoldStarts,
    periodic: &PeriodicSettings,
    known: &[CycleBranch],
    failures: &mut Vec<Failure>,
    stage: &dyn Listener,
) -> (Vec<CycleBranch>, Vec<FoldStartReport>) {
    let searcher = Searcher::new(family, &s.settle, periodic);
    let mut new = Vec::new();
    let mut reports = Vec::new();
    for f in &s.folds {
        let mut report = FoldStartReport {
            at: f.at,
            tolerance: f.tolerance,
            starts: searcher.starts().to_vec(),
            searched: Vec::new(),
            fold: None,
            branch: None,
        };
        for value in values(f, periodic.lambda_min, periodic.lambda_max) {
            let Some(found) = searcher.at(value, known, &mut new, failures, stage) else {
                continue;
            };
            let ids = found
                .cycles
                .iter()
                .flat_map(|c| c.on_branch.into_iter().chain(c.branches.iter().copied()));
            let nearest = nearest_fold(f.at, ids, known.iter().chain(&new));
            report.searched.push(found);
            if let Some((fold, id)) = nearest {
                if report
                    .fold
                    .is_none_or(|g| (fold - f.at).abs() < (g - f.at).abs())
                {
                    (report.fold, report.branch) = (Some(fold), Some(id));
                }
                if (fold - f.at).abs() <= f.tolerance {
                    break;
                }
            }
        }
        if let Some(message) = missed(family, f, &report) {
            failures.push(Failure::new(
                format!("fold start at {} = {}", family.parameter, f.at),
                message,
            ));
        }
        reports.push(report);
    }
    (new, reports)
}

/// Why the fold of `f` was not located, or `None` when it was.
fn missed(family: &JointFamily, f: &FoldStart, report: &FoldStartReport) -> Option<String> {
    let p = family.parameter;
    let searched: Vec<String> = report
        .searched
        .iter()
        .map(|v| v.value.to_string())
        .collect();
    let cycles: usize = report.searched.iter().map(|v| v.cycles.len()).sum();
    match report.fold {
        Some(fold) if (fold - f.at).abs() <= f.tolerance => None,
        _ if searched.is_empty() => Some(format!(
            "no value within {} of it could be searched inside the range",
            f.tolerance
        )),
        _ if cycles == 0 => Some(format!(
            "no stable cycle settled at {p} = {} (kicked, integrated), so no fold within {} of it",
            searched.join(", "),
            f.tolerance
        )),
        None => Some(format!(
            "the branches through the {cycles} cycle(s) found at {p} = {} have no fold",
            searched.join(", ")
        )),
        Some(fold) => Some(format!(
            "the fold nearest to it on the branches through the {cycles} cycle(s) found at \
             {p} = {} is at {fold}, farther than {}",
            searched.join(", "),
            f.tolerance
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_grow_away_from_the_fold_on_both_sides_inside_the_range() {
        let f = FoldStart {
            at: -1.0,
            tolerance: 0.1,
        };
        let v = values(&f, -1.05, 0.0);
        let want = [-0.99, -1.01, -0.97, -1.03, -0.9];
        assert_eq!(v.len(), want.len(), "{v:?}");
        for (got, want) in v.iter().zip(want) {
            assert!((got - want).abs() < 1e-12, "{v:?}");
        }
    }
}
