//! The search of a branch task for cycles that none of its Hopf points gives birth
//! to (`[continuation.search]`): at each searched parameter value the fixed point
//! is kicked ([`joint_model::kicks`]), every kick settled by time integration and
//! its periodic attractor solved by harmonic balance
//! ([`continuation::periodic::search_cycles`]); a cycle on none of the task's
//! branches is continued both ways in the parameter (once around when its family
//! is closed), and its branches join the task's cycles, so the regions count it.

use crate::family::JointFamily;
use crate::kicks::{kicked_states, SECTION_COMPONENT};
use continuation::equilibrium::BranchEnd;
use continuation::forced::Plane;
use continuation::integrate::Dopri5;
use continuation::periodic::{
    observed_branch_from_point, search_cycles, Attractor, CyclePoint, PeriodicBranch,
    PeriodicSettings, SearchSettings, SettleSettings,
};
use serde::Serialize;

use super::cycles_at::{cycles_at, same_orbit};
use super::line::CycleBranch;
use super::listener::{self, Listener};
use super::Failure;

/// What the search looked for and what it found, for the manifest.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SearchReport {
    /// The parameter values searched.
    pub values: Vec<f64>,
    /// The kick amplitudes, in units of ro (each kicks u1' and u2' in turn).
    pub kick_amplitudes: Vec<f64>,
    /// The starts per value: `(u1, u2, u1', u2')`, relative to the fixed point.
    pub starts: Vec<Vec<f64>>,
    /// The time integrated from one start at most.
    pub max_time: f64,
    /// Per value, what was found.
    pub found: Vec<ValueReport>,
}

/// The search at one parameter value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValueReport {
    /// The parameter.
    pub value: f64,
    /// Per start: `rest`, `cycle K` (0-based among this value's cycles),
    /// `escaped`, `unsettled`, or why it failed.
    pub attractors: Vec<String>,
    /// The time integrated per start.
    pub times: Vec<f64>,
    /// The distinct cycles.
    pub cycles: Vec<CycleReport>,
}

/// One cycle found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CycleReport {
    /// The HB frequency.
    pub frequency: f64,
    /// The period measured on the integrated motion.
    pub integrated_period: f64,
    /// Radii R1, R2 (54) of the HB cycle.
    pub radii: Vec<f64>,
    /// Whether the HB cycle is stable by its multipliers.
    pub stable: bool,
    /// The starts that settled on it.
    pub starts: Vec<usize>,
    /// The id of the branch it lies on, when it lay on one already computed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub on_branch: Option<usize>,
    /// The ids of the branches continued from it.
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub branches: Vec<usize>,
}

/// What a search looks at: where, from which kicks, for how long.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleSearch {
    /// The parameter values searched.
    pub values: Vec<f64>,
    /// The kick amplitudes, in units of ro ([`kicked_states`]).
    pub kick_amplitudes: Vec<f64>,
    /// Time integrated from one start at most (units of 1/omega0).
    pub max_time: f64,
    /// Recurrence tolerance on the section, relative to the size of the motion.
    pub tolerance: f64,
}

/// The search settings of `s` for amplitudes of size `ro`.
fn settings(s: &CycleSearch, ro: f64) -> SearchSettings {
    SearchSettings {
        settle: SettleSettings {
            integrator: Dopri5 {
                rtol: 1e-9,
                atol: 1e-9 * ro,
                max_steps: 10_000_000,
                ..Dopri5::default()
            },
            section: Plane {
                component: SECTION_COMPONENT,
                level: 0.0,
                decreasing: true,
            },
            // Cycle periods are 3 to 4 time units on the reference set: a window
            // holds about a dozen, sampled 30 times each.
            window: 50.0,
            samples: 500,
            max_time: s.max_time,
            tolerance: s.tolerance,
            rest: 1e-4 * ro,
            escape: 1e3 * ro,
            max_crossings: 4,
        },
        samples_per_period: 64,
        same: 1e-6,
    }
}

/// The id of the first of `branches` that has the cycle `p` at its parameter:
/// solved there exactly from each bracketing interval ([`cycles_at`] with
/// `periodic`, the settings `p` was solved with), and the same orbit as `p`
/// ([`same_orbit`]). An interval that does not solve there (next to a fold)
/// says nothing, and neither does a branch of another harmonic count (another
/// truncation of the same cycles; a task's branches all have the search's).
fn on_branch<'a>(
    family: &JointFamily,
    p: &CyclePoint,
    branches: impl IntoIterator<Item = &'a CycleBranch>,
    periodic: &PeriodicSettings,
) -> Option<usize> {
    branches
        .into_iter()
        .filter(|c| c.harmonics == periodic.harmonics)
        .find_map(|c| {
            cycles_at(family, &c.branch, p.lambda, periodic)
                .any(|q| q.is_ok_and(|q| same_orbit(&q, p)))
                .then_some(c.id)
        })
}

fn describe(a: &Attractor) -> String {
    match a {
        Attractor::Rest => "rest".into(),
        Attractor::Cycle(k) => format!("cycle {k}"),
        Attractor::Escaped => "escaped".into(),
        Attractor::Unsettled => "unsettled".into(),
        Attractor::Unsolved { period, reason } => {
            format!("a cycle of period {period} whose HB solve failed: {reason}")
        }
        Attractor::Failed(e) => format!("failed: {e}"),
    }
}

/// One search's fixed inputs: the family, the kicked starts, how they are
/// settled, and how the cycles found are solved and continued. Shared by the
/// search over the range ([`run`]) and the start from a given fold
/// ([`super::fold_start`]).
pub(super) struct Searcher<'a> {
    family: &'a JointFamily,
    starts: Vec<Vec<f64>>,
    settings: SearchSettings,
    periodic: &'a PeriodicSettings,
}

impl<'a> Searcher<'a> {
    /// The searcher of `s` on `family` (relative coordinates), solving and
    /// continuing with `periodic`.
    pub(super) fn new(
        family: &'a JointFamily,
        s: &CycleSearch,
        periodic: &'a PeriodicSettings,
    ) -> Self {
        let ro = family.base.ro;
        Self {
            family,
            starts: kicked_states(ro, &s.kick_amplitudes),
            settings: settings(s, ro),
            periodic,
        }
    }

    /// The kicked states every value starts from: `(u1, u2, u1', u2')`.
    pub(super) fn starts(&self) -> &[Vec<f64>] {
        &self.starts
    }

    /// Searches at `value`: each cycle found on none of `known` and `new` is
    /// continued both ways and its branches appended to `new` (ids following
    /// theirs). `None` (with a failure) when no search could be made there.
    pub(super) fn at(
        &self,
        value: f64,
        known: &[CycleBranch],
        new: &mut Vec<CycleBranch>,
        failures: &mut Vec<Failure>,
        stage: &dyn Listener,
    ) -> Option<ValueReport> {
        let family = self.family;
        let label = format!("search at {} = {value}", family.parameter);
        stage.stage(&label);
        let found = match search_cycles(family, value, &self.starts, &self.settings, self.periodic)
        {
            Ok(f) => f,
            Err(e) => {
                failures.push(Failure::new(label, e.to_string()));
                return None;
            }
        };
        let mut cycles = Vec::new();
        for f in &found.cycles {
            let on = on_branch(
                family,
                &f.cycle,
                known.iter().chain(new.iter()),
                self.periodic,
            );
            let mut ids = Vec::new();
            if on.is_none() {
                let what = format!("cycles from the search at {value}");
                for branch in self.continued(&f.cycle, &what, failures, stage) {
                    let id = known.len() + new.len() + 1;
                    ids.push(id);
                    new.push(CycleBranch {
                        id,
                        hopf: None,
                        harmonics: self.periodic.harmonics,
                        branch,
                    });
                }
            }
            cycles.push(CycleReport {
                frequency: f.cycle.omega,
                integrated_period: f.integrated_period,
                radii: f.cycle.radii.clone(),
                stable: f.cycle.stable,
                starts: f.starts.clone(),
                on_branch: on,
                branches: ids,
            });
        }
        Some(ValueReport {
            value,
            attractors: found
                .starts
                .iter()
                .map(|r| describe(&r.attractor))
                .collect(),
            times: found.starts.iter().map(|r| r.time).collect(),
            cycles,
        })
    }

    /// The branches through `cycle`, forward then backward (only forward when
    /// the family is closed); a branch that did not end at the range or on
    /// itself is kept with a failure at `what`.
    fn continued(
        &self,
        cycle: &CyclePoint,
        what: &str,
        failures: &mut Vec<Failure>,
        stage: &dyn Listener,
    ) -> Vec<PeriodicBranch> {
        let mut branches = Vec::new();
        for forward in [true, false] {
            stage.stage(what);
            let mut observer = listener::points(stage);
            match observed_branch_from_point(
                self.family,
                cycle,
                forward,
                self.periodic,
                &mut observer,
            ) {
                Ok(branch) => {
                    let closed = matches!(branch.end, BranchEnd::Closed { .. });
                    let failed = match branch.end {
                        BranchEnd::Failed { lambda, ref reason } => {
                            Some(format!("at {} = {lambda}: {reason}", self.family.parameter))
                        }
                        BranchEnd::MaxPoints => Some(format!(
                            "the point budget ({}) ran out before the branch ended",
                            self.periodic.max_points
                        )),
                        _ => None,
                    };
                    if let Some(message) = failed {
                        failures.push(Failure::new(what, message));
                    }
                    branches.push(branch);
                    if closed {
                        break;
                    }
                }
                Err(e) => failures.push(Failure::new(what, e.to_string())),
            }
        }
        branches
    }
}

/// Searches the task of `family` (relative coordinates) for cycles on none of
/// `known`, continues each new one with `periodic`, and returns the new branches
/// (ids following `known`'s) and the report.
pub fn run(
    family: &JointFamily,
    s: &CycleSearch,
    periodic: &PeriodicSettings,
    known: &[CycleBranch],
    failures: &mut Vec<Failure>,
    stage: &dyn Listener,
) -> (Vec<CycleBranch>, SearchReport) {
    let searcher = Searcher::new(family, s, periodic);
    let mut new = Vec::new();
    let found = s
        .values
        .iter()
        .filter_map(|&value| searcher.at(value, known, &mut new, failures, stage))
        .collect();
    let report = SearchReport {
        values: s.values.clone(),
        kick_amplitudes: s.kick_amplitudes.clone(),
        starts: searcher.starts,
        max_time: s.max_time,
        found,
    };
    (new, report)
}
