//! One task of a forced-branch job: the synchronous (period-1) forced response
//! followed in eps or Omega by harmonic balance with Floquet multipliers
//! (`continuation::periodic`), so that its folds, period doublings and torus
//! bifurcations are located rather than only simulated.
//!
//! The branch starts on a simulated steady state: the forced run of
//! [`super::forced`] at the model's value of the parameter, which must be period
//! 1; its Fourier coefficients over the last forcing period start the HB solve
//! there ([`solve_cycle`]), and the branch is followed from that solution both
//! ways ([`branch_from_point`]). In eps the continuation runs in eps / ro (of order
//! one, like the unknowns scaled by ro), and the branch is reported in eps.

use continuation::equilibrium::BranchEnd;
use continuation::family::{FamilyError, SystemFamily};
use continuation::forced::MotionKind;
use continuation::periodic::{
    observed_branch_from_point, solve_cycle, PeriodicBranch, PeriodicSettings, PhaseCondition,
};
use continuation::polynomial::PolynomialSystem;
use joint_model::family::{Coordinates, JointFamily, Parameter};
use joint_model::NormalizedParams;
use rayon::prelude::*;

use super::forced::{analyse_from, field, system};
use super::forced_start::{initial_state, InitialState};
use super::listener::{self, Listener, Prefixed};
use super::{settings, Failure};
use crate::job::forced::{Branch, Forced};

/// One forced response curve, followed one way from its start.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseBranch {
    /// 1-based id in the task (the tables' `branch`).
    pub id: usize,
    /// The start (index in `[[forced.start]]`) it was found from.
    pub start: usize,
    /// Harmonics of its HB ansatz.
    pub harmonics: usize,
    /// The branch, in the parameter itself (eps, not eps / ro).
    pub branch: PeriodicBranch,
}

/// Everything computed for one task of a forced-branch job.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedBranchStudy {
    /// The initial state of each start.
    pub initial: Vec<Option<InitialState>>,
    /// Two branches (increasing, then decreasing parameter) per start that
    /// reached a synchronous response, in start order.
    pub branches: Vec<ResponseBranch>,
    /// What did not complete.
    pub failures: Vec<Failure>,
}

/// The continuation variable's unit: ro for eps, 1 for omega.
fn unit(parameter: Parameter, params: &NormalizedParams) -> f64 {
    match parameter {
        Parameter::Eps => params.ro,
        _ => 1.0,
    }
}

/// The settings of a forced response curve; the parameter range and tolerance in
/// the continuation variable.
fn periodic_settings(b: &Branch, ro: f64, unit: f64) -> PeriodicSettings {
    PeriodicSettings {
        harmonics: b.harmonics,
        scale: ro,
        // A forced response has no free phase.
        phase: PhaseCondition::FirstSine,
        floquet: settings::floquet(b.floquet, b.harmonics),
        arclength: settings::arclength(&b.steps),
        lambda_min: b.range[0] / unit,
        lambda_max: b.range[1] / unit,
        max_points: b.steps.max_points,
        // Only a branch from a Hopf point starts with a trial amplitude.
        start_amplitude: 0.0,
        lambda_tolerance: b.lambda_tolerance / unit,
    }
}

/// `branch` with every parameter value multiplied by `unit`.
fn in_parameter(mut branch: PeriodicBranch, unit: f64) -> PeriodicBranch {
    for p in &mut branch.points {
        p.lambda *= unit;
    }
    for s in &mut branch.special {
        s.lambda *= unit;
    }
    branch.end = match branch.end {
        BranchEnd::ParameterRange { lambda } => BranchEnd::ParameterRange {
            lambda: lambda * unit,
        },
        BranchEnd::ReturnedToEquilibrium { lambda } => BranchEnd::ReturnedToEquilibrium {
            lambda: lambda * unit,
        },
        BranchEnd::Closed { lambda } => BranchEnd::Closed {
            lambda: lambda * unit,
        },
        BranchEnd::Failed { lambda, reason } => BranchEnd::Failed {
            lambda: lambda * unit,
            reason,
        },
        BranchEnd::MaxPoints => BranchEnd::MaxPoints,
    };
    branch
}

/// The two branches from start `index`, or why there are none.
fn from_start(
    params: &NormalizedParams,
    forced: &Forced,
    b: &Branch,
    index: usize,
    initial: &InitialState,
    stage: &dyn Listener,
) -> Result<Vec<PeriodicBranch>, Failure> {
    let heard = Prefixed::new(stage, format!("start {index}: "));
    heard.stage("steady state");
    let system = system(params)?;
    let field = field(&system)?;
    let steady = analyse_from(&field, params, &initial.state, forced)?;
    let value = b.parameter.get(params);
    if steady.classification.kind != (MotionKind::Periodic { period: 1 }) {
        return Err(Failure::new(
            "start",
            format!(
                "the response at {} = {value} is {:?}, not synchronous: a forced branch \
                 starts on a period-1 response",
                b.parameter, steady.classification.kind
            ),
        ));
    }
    let guess = steady
        .trajectory
        .fourier_coefficients(2, 1, b.harmonics)
        .map_err(|e| Failure::new("start", e.to_string()))?;
    let unit = unit(b.parameter, params);
    let joint = JointFamily {
        base: *params,
        parameter: b.parameter,
        coordinates: Coordinates::Relative,
    };
    let family =
        |lambda: f64| -> Result<PolynomialSystem, FamilyError> { joint.system(lambda * unit) };
    let ps = periodic_settings(b, params.ro, unit);
    heard.stage("HB solve");
    let point = solve_cycle(&family, value / unit, &guess, 0.0, &ps)
        .map_err(|e| Failure::new("HB solve", e.to_string()))?;
    [true, false]
        .into_iter()
        .map(|forward| {
            heard.stage(if forward {
                "branch forward"
            } else {
                "branch backward"
            });
            let mut observer = listener::points(&heard);
            observed_branch_from_point(&family, &point, forward, &ps, &mut observer)
                .map(|branch| in_parameter(branch, unit))
                .map_err(|e| Failure::new("branch", e.to_string()))
        })
        .collect()
}

/// What a start gave: its initial state, and its two branches or why not.
type StartResult = (Option<InitialState>, Result<Vec<PeriodicBranch>, Failure>);

/// Runs the forced branches of one task (starts in parallel on the current rayon
/// pool, collected in order).
pub fn run(
    params: NormalizedParams,
    forced: &Forced,
    b: &Branch,
    stage: &dyn Listener,
) -> ForcedBranchStudy {
    let results: Vec<StartResult> = (0..forced.start.len())
        .into_par_iter()
        .map(|i| {
            let heard = Prefixed::new(stage, format!("start {i}: "));
            let prefixed = |f: Failure| Failure::new(format!("start {i}: {}", f.stage), f.message);
            match initial_state(params, &forced.start[i], &heard) {
                Ok(initial) => {
                    let branches = from_start(&params, forced, b, i, &initial, stage);
                    (Some(initial), branches.map_err(prefixed))
                }
                Err(f) => (None, Err(prefixed(f))),
            }
        })
        .collect();
    let mut study = ForcedBranchStudy {
        initial: Vec::new(),
        branches: Vec::new(),
        failures: Vec::new(),
    };
    for (start, (initial, branches)) in results.into_iter().enumerate() {
        study.initial.push(initial);
        match branches {
            Ok(branches) => {
                for branch in branches {
                    if let BranchEnd::Failed { lambda, reason } = &branch.end {
                        study.failures.push(Failure::new(
                            format!("start {start}: branch"),
                            format!("at {} = {lambda}: {reason}", b.parameter),
                        ));
                    }
                    if branch.end == BranchEnd::MaxPoints {
                        study.failures.push(Failure::new(
                            format!("start {start}: branch"),
                            format!(
                                "the point budget ({}) ran out before the branch ended",
                                b.steps.max_points
                            ),
                        ));
                    }
                    study.branches.push(ResponseBranch {
                        id: study.branches.len() + 1,
                        start,
                        harmonics: b.harmonics,
                        branch,
                    });
                }
            }
            Err(f) => study.failures.push(f),
        }
    }
    study
}
