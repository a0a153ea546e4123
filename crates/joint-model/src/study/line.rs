//! One task of a branch job (docs/model.md sections 3-5): the equilibrium branch in
//! absolute coordinates with its Hopf points, then a periodic branch of the
//! relative system (32) from the first Hopf point and from every further Hopf
//! point that no branch has returned to.

use continuation::codim2::first_lyapunov_coefficient;
use continuation::equilibrium::{
    observed_equilibrium_branch, BranchEnd, EquilibriumBranch, EquilibriumSettings, HopfPoint,
};
use continuation::family::SystemFamily;
use continuation::periodic::{
    observed_branch_from_hopf, FloquetMethod, PeriodicBranch, PeriodicSettings,
};
use serde::Serialize;

use super::fold_start::{self, FoldStartReport, FoldStarts};
use super::harmonics::{self, Comparison};
use super::listener::{self, Listener};
use super::search::{self, CycleSearch, SearchReport};
use super::Failure;
use crate::family::{Coordinates, JointFamily, Parameter};
use crate::{FixedPoint, NormalizedParams};

/// How a study along one parameter is run.
#[derive(Debug, Clone, PartialEq)]
pub struct LineSettings {
    /// The parameter followed.
    pub parameter: Parameter,
    /// Where the equilibrium branch starts; the range is the equilibrium
    /// settings' `lambda_min..lambda_max`.
    pub start: f64,
    /// The equilibrium branch.
    pub equilibrium: EquilibriumSettings,
    /// The periodic branches; `harmonics` is replaced by each branch's count
    /// (see [`LineSettings::periodic`]).
    pub periodic: PeriodicSettings,
    /// The harmonic count; `None` chooses it by convergence ([`harmonics::choose`]).
    pub harmonics: Option<usize>,
    /// The agreement of n with n + 2 that `harmonics = None` asks for.
    pub auto_tolerance: f64,
    /// The largest count `harmonics = None` tries.
    pub max_harmonics: usize,
    /// A cycle branch ends at a Hopf point when its end is this close to it in the parameter.
    pub return_tolerance: f64,
    /// The search for cycles no Hopf point gives birth to, when asked for.
    pub search: Option<CycleSearch>,
    /// The starts from given folds of cycles, when asked for.
    pub fold_starts: Option<FoldStarts>,
}

impl LineSettings {
    /// The periodic settings at `n` harmonics. The Koopman-Hill method takes as
    /// many extra harmonics as the branch has ([`FloquetMethod::koopman_hill`]).
    pub fn periodic(&self, n: usize) -> PeriodicSettings {
        let floquet = match self.periodic.floquet {
            FloquetMethod::KoopmanHill { .. } => FloquetMethod::koopman_hill(n),
            other => other,
        };
        PeriodicSettings {
            harmonics: n,
            floquet,
            ..self.periodic
        }
    }
}

/// A periodic branch and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleBranch {
    /// 1-based branch id (0 is the equilibrium branch in the tables).
    pub id: usize,
    /// Index of the Hopf point it starts from, in the equilibrium branch's list;
    /// `None` for a branch from a cycle found by the search ([`super::search`])
    /// or by a start from a given fold ([`super::fold_start`]).
    pub hopf: Option<usize>,
    /// Harmonics of its HB ansatz.
    pub harmonics: usize,
    /// The branch.
    pub branch: PeriodicBranch,
}

/// How the cycle born at a Hopf point behaves, read from the nearest computed
/// cycle: stable when supercritical, unstable when subcritical. (This reading
/// holds where the other eigenvalues of the equilibrium are stable, as along the
/// paper's xc study.)
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Criticality {
    Supercritical,
    Subcritical,
}

impl Criticality {
    /// The criticality the sign of the first Lyapunov coefficient implies:
    /// supercritical for `l1 < 0`, subcritical for `l1 > 0`, none for `l1 = 0`
    /// (a Bautin point, decided by the next coefficient) or NaN.
    pub fn of_l1(l1: f64) -> Option<Self> {
        if l1 < 0.0 {
            Some(Criticality::Supercritical)
        } else if l1 > 0.0 {
            Some(Criticality::Subcritical)
        } else {
            None
        }
    }

    /// The name in the tables.
    pub fn name(self) -> &'static str {
        match self {
            Criticality::Supercritical => "supercritical",
            Criticality::Subcritical => "subcritical",
        }
    }
}

/// Everything computed for one task of a branch job.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchStudy {
    /// The equilibria over the whole range, in increasing parameter order when the
    /// branch has no fold.
    pub equilibrium: EquilibriumBranch,
    /// The periodic branches, in the order they were started.
    pub cycles: Vec<CycleBranch>,
    /// Per Hopf point, the criticality where a branch starts or ends there.
    pub criticality: Vec<Option<Criticality>>,
    /// Per Hopf point, its first Lyapunov coefficient (see [`lyapunov`]); `None`
    /// where it could not be computed (a failure says why).
    pub l1: Vec<Option<f64>>,
    /// The harmonics used (chosen by convergence when `harmonics = "auto"`).
    pub harmonics: usize,
    /// The comparisons of `harmonics = "auto"`.
    pub comparisons: Vec<Comparison>,
    /// What did not complete; the rest is still valid.
    pub failures: Vec<Failure>,
    /// What the search for cycles not born at a Hopf point did, when asked for.
    pub search: Option<Box<SearchReport>>,
    /// What each start from a given fold did, in the order asked.
    pub fold_starts: Vec<FoldStartReport>,
}

/// The point of a branch read for the criticality of the Hopf point it starts
/// from: not the trial solve (point 0), whose amplitude `start_amplitude` is so
/// small that its transverse multiplier is within the HB error of 1, but a few
/// steps on, still close to the Hopf point.
const CRITICALITY_POINT: usize = 3;

/// Runs the branches of one task from `start`, the fixed point at the
/// continuation's start value (solved once, in the task's preflight); `stage`
/// hears what is being computed and the progress of each branch.
pub fn run(
    params: NormalizedParams,
    start: &FixedPoint,
    c: &LineSettings,
    stage: &dyn Listener,
) -> Result<BranchStudy, Failure> {
    let absolute = JointFamily {
        base: params,
        parameter: c.parameter,
        coordinates: Coordinates::Absolute,
    };
    let relative = JointFamily {
        coordinates: Coordinates::Relative,
        ..absolute
    };
    let mut failures = Vec::new();
    let equilibrium = equilibria(&absolute, start, c, &mut failures, stage)?;
    let l1 = lyapunov(&absolute, &equilibrium.hopf, &mut failures);
    let mut cycles: Vec<CycleBranch> = Vec::new();
    let mut comparisons = Vec::new();
    let mut chosen = c.harmonics;
    let hopf = &equilibrium.hopf;
    let mut covered = vec![false; hopf.len()];
    for k in 0..hopf.len() {
        if covered[k] {
            continue;
        }
        covered[k] = true;
        // The cycles are followed in the relative system (32).
        let start = HopfPoint {
            x: relative.rest_point(&hopf[k].x),
            ..hopf[k].clone()
        };
        let label = format!("cycles from Hopf {}", k + 1);
        let settings = |n: usize| c.periodic(n);
        let (n, branch) = match chosen {
            Some(n) => {
                let what = format!("{label} (n = {n})");
                stage.stage(&what);
                let mut observer = listener::points(stage);
                match observed_branch_from_hopf(&relative, &start, &settings(n), &mut observer) {
                    Ok(b) => (n, b),
                    Err(e) => {
                        failures.push(Failure::new(label, e.to_string()));
                        continue;
                    }
                }
            }
            None => {
                let what = format!("{label}: harmonics");
                let picked = harmonics::choose(
                    &relative,
                    &start,
                    settings,
                    c.auto_tolerance,
                    c.max_harmonics,
                    (stage, &what),
                );
                let choice = match picked {
                    Ok(choice) => choice,
                    Err(failure) => {
                        failures.push(failure);
                        continue;
                    }
                };
                failures.extend(choice.unconverged);
                comparisons = choice.comparisons;
                chosen = Some(choice.harmonics);
                (choice.harmonics, choice.branch)
            }
        };
        match branch.end {
            BranchEnd::ReturnedToEquilibrium { lambda } => {
                for (j, h) in hopf.iter().enumerate() {
                    covered[j] |= (h.lambda - lambda).abs() < c.return_tolerance;
                }
            }
            BranchEnd::ParameterRange { .. } | BranchEnd::Closed { .. } => {}
            BranchEnd::MaxPoints => failures.push(Failure::new(
                label,
                format!(
                    "the point budget ({}) ran out before the branch ended",
                    c.periodic.max_points
                ),
            )),
            BranchEnd::Failed { lambda, ref reason } => failures.push(Failure::new(
                label,
                format!("at {} = {lambda}: {reason}", c.parameter),
            )),
        }
        cycles.push(CycleBranch {
            id: cycles.len() + 1,
            hopf: Some(k),
            harmonics: n,
            branch,
        });
    }
    let criticality = criticality(hopf, &cycles, c.return_tolerance);
    let ps = c.periodic(chosen.unwrap_or(harmonics::AUTO_START));
    let search = c.search.as_ref().map(|s| {
        let (more, report) = search::run(&relative, s, &ps, &cycles, &mut failures, stage);
        cycles.extend(more);
        Box::new(report)
    });
    let fold_starts = c.fold_starts.as_ref().map_or_else(Vec::new, |s| {
        let (more, reports) = fold_start::run(&relative, s, &ps, &cycles, &mut failures, stage);
        cycles.extend(more);
        reports
    });
    Ok(BranchStudy {
        equilibrium,
        cycles,
        criticality,
        l1,
        harmonics: chosen.unwrap_or(harmonics::AUTO_START),
        comparisons,
        failures,
        search,
        fold_starts,
    })
}

/// The equilibrium branch over the range from the fixed point `start` at
/// `c.start`: forward to the upper end and, when `c.start` is inside, backward
/// to the lower end; joined in increasing order of travel.
fn equilibria(
    family: &JointFamily,
    start: &FixedPoint,
    c: &LineSettings,
    failures: &mut Vec<Failure>,
    stage: &dyn Listener,
) -> Result<EquilibriumBranch, Failure> {
    let x0 = start.z;
    let es = &c.equilibrium;
    let follow = |forward: bool| {
        let what = if forward {
            "equilibria forward"
        } else {
            "equilibria backward"
        };
        stage.stage(what);
        let mut observer = listener::points(stage);
        observed_equilibrium_branch(family, &x0, c.start, forward, es, &mut observer)
            .map_err(|e| Failure::new("equilibria", e.to_string()))
    };
    let mut branch = follow(true)?;
    check_end(&branch.end, c, failures);
    if c.start > es.lambda_min {
        let mut back = follow(false)?;
        check_end(&back.end, c, failures);
        back.points.remove(0);
        back.points.reverse();
        back.hopf.reverse();
        back.folds.reverse();
        back.points.append(&mut branch.points);
        back.hopf.append(&mut branch.hopf);
        back.folds.append(&mut branch.folds);
        back.end = branch.end;
        branch = back;
    }
    Ok(branch)
}

/// The first Lyapunov coefficient `l1` of each Hopf point (Kuznetsov's normal-form
/// coefficient, `continuation::codim2`) from the Taylor expansion of the absolute
/// system (29) at its fixed point there, for the critical eigenvector `q` of the
/// first-order state `(z1, z2, z1', z2')` normalized to `<q, q> = 1`. Its sign
/// predicts the criticality independently of the cycle branch: the cycle born
/// there has squared first-harmonic amplitude `-4 |q_k|^2 Re(lambda) / (w l1)`
/// in component `k`.
fn lyapunov(
    family: &JointFamily,
    hopf: &[HopfPoint],
    failures: &mut Vec<Failure>,
) -> Vec<Option<f64>> {
    hopf.iter()
        .enumerate()
        .map(|(k, h)| {
            let l1 = family
                .system(h.lambda)
                .map_err(|e| e.to_string())
                .and_then(|s| first_lyapunov_coefficient(&s, &h.x).map_err(|e| e.to_string()));
            match l1 {
                Ok(l) => Some(l.l1),
                Err(e) => {
                    failures.push(Failure::new(format!("l1 at Hopf {}", k + 1), e));
                    None
                }
            }
        })
        .collect()
}

fn check_end(end: &BranchEnd, c: &LineSettings, failures: &mut Vec<Failure>) {
    let message = match end {
        BranchEnd::MaxPoints => format!(
            "the point budget ({}) ran out before the range end",
            c.equilibrium.max_points
        ),
        BranchEnd::Failed { lambda, reason } => format!("at {} = {lambda}: {reason}", c.parameter),
        _ => return,
    };
    failures.push(Failure::new("equilibria", message));
}

/// The criticality of each Hopf point from the cycle branch that starts there
/// (its point [`CRITICALITY_POINT`]) or returns there (its last point).
fn criticality(
    hopf: &[HopfPoint],
    cycles: &[CycleBranch],
    tolerance: f64,
) -> Vec<Option<Criticality>> {
    let read = |stable: bool| {
        if stable {
            Criticality::Supercritical
        } else {
            Criticality::Subcritical
        }
    };
    (0..hopf.len())
        .map(|k| {
            let started = cycles.iter().find(|c| c.hopf == Some(k)).and_then(|c| {
                let points = &c.branch.points;
                points.get(CRITICALITY_POINT.min(points.len().saturating_sub(1)))
            });
            let returned = cycles.iter().find_map(|c| match c.branch.end {
                BranchEnd::ReturnedToEquilibrium { lambda }
                    if (lambda - hopf[k].lambda).abs() < tolerance =>
                {
                    c.branch.points.last()
                }
                _ => None,
            });
            started.or(returned).map(|p| read(p.stable))
        })
        .collect()
}
