//! Periodic branches: pseudo-arclength continuation of harmonic-balance solutions,
//! Floquet multipliers at every point, location of folds, period doublings and
//! torus bifurcations between points, and the stop conditions.

use faer::Mat;
use nalgebra::Complex;

use super::problem::{Frequency, PeriodicProblem, PhaseCondition};
use crate::arclength::{Point, ProblemError, Settings, TrackError, Tracker};
use crate::equilibrium::{BranchEnd, HopfPoint};
use crate::family::SystemFamily;
use crate::floquet::{hill_multipliers, orbit_multipliers, Crossing, Multipliers};
use crate::hb::{HarmonicBalance, Part};
use crate::integrate::{Dopri5, Method};
use crate::locate::{bisect, Probe};

/// How Floquet multipliers are computed at each point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FloquetMethod {
    /// Eigenvalues of the monodromy matrix from the variational equations.
    Monodromy(Method),
    /// Hill's method on the HB Jacobian (no integration).
    Hill,
}

impl Default for FloquetMethod {
    /// Monodromy by DOPRI5 at `rtol = 1e-8`: multipliers to about 1e-8, far below
    /// the HB error of the accuracy norm anywhere but next to a Hopf point.
    fn default() -> Self {
        FloquetMethod::Monodromy(Method::Dopri5(Dopri5 {
            rtol: 1e-8,
            atol: 1e-10,
            ..Dopri5::default()
        }))
    }
}

/// Settings of a periodic branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodicSettings {
    /// Harmonics `n` of the ansatz (53).
    pub harmonics: usize,
    /// Amplitude scale of the unknowns (physical size of a typical amplitude).
    pub scale: f64,
    /// Phase condition of autonomous cycles.
    pub phase: PhaseCondition,
    /// Floquet multipliers by monodromy or by Hill's method.
    pub floquet: FloquetMethod,
    /// Step control.
    pub arclength: Settings,
    /// The branch stops outside `[lambda_min, lambda_max]`.
    pub lambda_min: f64,
    /// Upper end of the parameter range.
    pub lambda_max: f64,
    /// The branch stops after this many points.
    pub max_points: usize,
    /// First-harmonic amplitude of the trial solve that starts a branch at a Hopf
    /// point, in units of `scale`.
    pub start_amplitude: f64,
    /// Special points are located to this tolerance in the parameter.
    pub lambda_tolerance: f64,
}

/// One point of a periodic branch.
#[derive(Debug, Clone, PartialEq)]
pub struct CyclePoint {
    /// The parameter.
    pub lambda: f64,
    /// Fundamental frequency `w`.
    pub omega: f64,
    /// Fourier coefficients (physical units), layout of [`crate::hb::Layout`].
    pub coefficients: Vec<f64>,
    /// Radii `R_i` of (54).
    pub radii: Vec<f64>,
    /// Biases `B_i` of (54).
    pub biases: Vec<f64>,
    /// Floquet multipliers.
    pub multipliers: Multipliers,
    /// Whether the cycle is (orbitally) stable.
    pub stable: bool,
    /// Newton iterations of the corrector.
    pub iterations: usize,
    /// Arclength step that reached it.
    pub step: f64,
}

/// The kinds of special point of a periodic branch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpecialKind {
    /// The Hopf point the branch starts from.
    Hopf,
    /// Fold (saddle-node) of cycles: the parameter turns, a multiplier at +1.
    Fold,
    /// Period doubling: a multiplier through -1.
    PeriodDoubling,
    /// Neimark-Sacker (torus): a complex pair through the unit circle.
    Torus,
    /// A real multiplier through +1 without a turn in the parameter (branch point).
    BranchPoint,
    /// Where the branch returns to an equilibrium (amplitude zero: a Hopf point).
    ReturnToEquilibrium,
}

/// A located special point.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecialPoint {
    /// What it is.
    pub kind: SpecialKind,
    /// The parameter.
    pub lambda: f64,
    /// The frequency there.
    pub omega: f64,
    /// The multipliers there.
    pub multipliers: Vec<Complex<f64>>,
    /// Index of the branch point after which it lies.
    pub after_point: usize,
    /// The value of its defining condition there (e.g. `dlambda/ds` at a fold,
    /// `|rho| - 1` at a crossing).
    pub test: f64,
    /// The located cycle itself (`None` where the branch returned to an
    /// equilibrium, whose cycle has zero amplitude).
    pub point: Option<CyclePoint>,
}

/// A periodic branch.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicBranch {
    /// The points in order of travel.
    pub points: Vec<CyclePoint>,
    /// Special points in order of travel.
    pub special: Vec<SpecialPoint>,
    /// How it ended.
    pub end: BranchEnd,
    /// How it was started (for the record).
    pub start: String,
}

/// Floquet analysis and the radii and biases (54) of one solution.
pub(crate) fn evaluate<F: SystemFamily + ?Sized>(
    problem: &mut PeriodicProblem<'_, F>,
    p: &Point,
    method: FloquetMethod,
) -> Result<CyclePoint, ProblemError> {
    let sys = problem.system(p.lambda)?;
    let omega = problem.omega(&sys, &p.x);
    let layout = problem.hb().layout();
    let m = layout.len();
    let q = &p.x[..m];
    let values = match method {
        FloquetMethod::Monodromy(integrator) => {
            orbit_multipliers(&sys, problem.hb(), q, omega, integrator)
                .map_err(|e| ProblemError(e.to_string()))?
        }
        FloquetMethod::Hill => {
            let mut r = vec![0.0; m];
            let mut jq = Mat::<f64>::zeros(m, m);
            let mut jw = vec![0.0; m];
            problem
                .hb_mut()
                .residual_and_jacobian(&sys, q, omega, &mut r, jq.as_mut(), &mut jw);
            hill_multipliers(&sys, layout, jq.as_ref(), omega)
                .map_err(|e| ProblemError(e.to_string()))?
        }
    };
    let multipliers = match problem.frequency() {
        Frequency::Free(_) => {
            Multipliers::autonomous(values, matches!(method, FloquetMethod::Monodromy(_)))
        }
        Frequency::Forced => Multipliers::forced(values),
    };
    let hb = problem.hb();
    let (radii, biases) = hb.radii_and_biases(q, 256);
    Ok(CyclePoint {
        lambda: p.lambda,
        omega,
        coefficients: q.iter().map(|v| v * hb.scale()).collect(),
        radii,
        biases,
        stable: multipliers.is_stable(),
        multipliers,
        iterations: p.iterations,
        step: p.step,
    })
}

/// The signed amplitude whose sign flip or decay marks a return to the
/// equilibrium: `a_11` (the first harmonic of the first coordinate).
fn first_harmonic(hb: &HarmonicBalance, x: &[f64]) -> f64 {
    x[hb.index(0, 1, Part::Cos)]
}

/// The amplitude of all harmonics `k >= 1` (scaled).
fn harmonic_amplitude(hb: &HarmonicBalance, x: &[f64]) -> f64 {
    let layout = hb.layout();
    let b = layout.block();
    (0..layout.dofs)
        .flat_map(|i| (1..b).map(move |h| i * b + h))
        .map(|k| x[k] * x[k])
        .sum::<f64>()
        .sqrt()
}

/// Starts a cycle branch at a Hopf point of `family` and follows it.
///
/// The start is a trial Newton solve: the first harmonic of the critical
/// eigenvector with amplitude `a_11 = start_amplitude * scale` held fixed, the
/// frequency and the parameter free. It works for super- and subcritical Hopf
/// points alike and needs no Lyapunov coefficient.
pub fn branch_from_hopf<F: SystemFamily + ?Sized>(
    family: &F,
    hopf: &HopfPoint,
    settings: &PeriodicSettings,
) -> Result<PeriodicBranch, TrackError> {
    let sys = family.system(hopf.lambda).map_err(|e| TrackError::Start {
        lambda: hopf.lambda,
        reason: e.to_string(),
    })?;
    let dofs = sys.dofs();
    let hb = HarmonicBalance::new(dofs, settings.harmonics, sys.degree(), settings.scale);
    let layout = hb.layout();
    let m = layout.len();
    let mut guess = vec![0.0; m + 1];
    let v = &hopf.eigenvector;
    let pivot = v[0];
    let a = settings.start_amplitude;
    for i in 0..dofs {
        guess[layout.index(i, 0, Part::Constant)] = hopf.x[i] / settings.scale;
        let c = v[i] / pivot; // first coordinate real and 1
        guess[layout.index(i, 1, Part::Cos)] = a * c.re;
        guess[layout.index(i, 1, Part::Sin)] = -a * c.im;
    }
    guess[m] = hopf.omega;
    let mut direction = vec![0.0; m + 2];
    direction[layout.index(0, 1, Part::Cos)] = 1.0;
    let start = format!(
        "trial Newton solve from the Hopf point at lambda = {:.10} (omega = {:.6}) with a11 = {a} x scale fixed",
        hopf.lambda, hopf.omega
    );
    follow(
        family,
        hb,
        guess,
        hopf.lambda,
        &direction,
        settings,
        start,
        true,
    )
}

/// Follows a branch from a guess `(x, lambda)` corrected in the hyperplane normal
/// to `direction` (length `dim + 1`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn follow<F: SystemFamily + ?Sized>(
    family: &F,
    hb: HarmonicBalance,
    guess: Vec<f64>,
    lambda: f64,
    direction: &[f64],
    settings: &PeriodicSettings,
    start: String,
    from_equilibrium: bool,
) -> Result<PeriodicBranch, TrackError> {
    let frequency = if guess.len() > hb.layout().len() {
        Frequency::Free(settings.phase)
    } else {
        Frequency::Forced
    };
    let mut problem = PeriodicProblem::new(family, hb.clone(), frequency);
    problem.set_reference(&guess);
    let mut tracker = Tracker::start(problem, settings.arclength, &guess, lambda, direction)?;
    let start_point = tracker.current().clone();
    let first = evaluate(tracker.problem_mut(), &start_point, settings.floquet).map_err(|e| {
        TrackError::Start {
            lambda,
            reason: e.0,
        }
    })?;
    let mut branch = PeriodicBranch {
        points: vec![first],
        special: Vec::new(),
        end: BranchEnd::MaxPoints,
        start,
    };
    let start_amplitude = harmonic_amplitude(&hb, &tracker.current().x);
    let mut grown = false;
    while branch.points.len() < settings.max_points {
        let previous = tracker.current().clone();
        let current = match tracker.step() {
            Ok(p) => p.clone(),
            Err(e) => {
                branch.end = BranchEnd::Failed {
                    lambda: previous.lambda,
                    reason: e.to_string(),
                };
                return Ok(branch);
            }
        };
        tracker.problem_mut().set_reference(&current.x);
        let evaluated = match evaluate(tracker.problem_mut(), &current, settings.floquet) {
            Ok(e) => e,
            Err(e) => {
                branch.end = BranchEnd::Failed {
                    lambda: current.lambda,
                    reason: e.0,
                };
                return Ok(branch);
            }
        };
        let index = branch.points.len() - 1;
        let amplitude = harmonic_amplitude(&hb, &current.x);
        grown |= amplitude > 4.0 * start_amplitude;
        let flipped = first_harmonic(&hb, &previous.x) * first_harmonic(&hb, &current.x) < 0.0;
        if from_equilibrium && grown && (amplitude < 0.5 * start_amplitude || flipped) {
            // Back at an equilibrium: the step passed through (or next to) the
            // Hopf point, where the branch meets its half-period-shifted copy; the
            // turn there is no fold.
            let end = return_point(&hb, &previous, &current);
            branch.special.push(SpecialPoint {
                kind: SpecialKind::ReturnToEquilibrium,
                lambda: end.0,
                omega: end.1,
                multipliers: Vec::new(),
                after_point: index,
                test: 0.0,
                point: None,
            });
            branch.end = BranchEnd::ReturnedToEquilibrium { lambda: end.0 };
            return Ok(branch);
        }
        let before = branch.points[index].multipliers.clone();
        detect(
            &mut tracker,
            &mut branch,
            &previous,
            &current,
            &before,
            &evaluated.multipliers,
            settings,
        );
        let lambda = evaluated.lambda;
        branch.points.push(evaluated);
        if lambda < settings.lambda_min || lambda > settings.lambda_max {
            branch.end = BranchEnd::ParameterRange { lambda };
            return Ok(branch);
        }
    }
    Ok(branch)
}

/// Where the branch meets the equilibrium, `(lambda, omega)`, extrapolated from
/// two points near it: close to a Hopf point the parameter and the frequency are
/// linear in the squared amplitude `A^2` (the Hopf normal form), whichever side
/// of zero amplitude the points are on.
fn return_point(hb: &HarmonicBalance, a: &Point, b: &Point) -> (f64, f64) {
    let (sa, sb) = (
        harmonic_amplitude(hb, &a.x).powi(2),
        harmonic_amplitude(hb, &b.x).powi(2),
    );
    let t = if sa != sb { sa / (sa - sb) } else { 1.0 };
    let m = hb.layout().len();
    let extrapolate = |x: f64, y: f64| x + t * (y - x);
    let omega = if a.x.len() > m {
        extrapolate(a.x[m], b.x[m])
    } else {
        f64::NAN
    };
    (extrapolate(a.lambda, b.lambda), omega)
}

/// Compares two successive points and locates what lies between them.
fn detect<F: SystemFamily + ?Sized>(
    tracker: &mut Tracker<PeriodicProblem<'_, F>>,
    branch: &mut PeriodicBranch,
    previous: &Point,
    current: &Point,
    before: &Multipliers,
    after: &Multipliers,
    settings: &PeriodicSettings,
) {
    let index = branch.points.len() - 1;
    let (sb, sa) = (before.signature(), after.signature());
    let folded = previous.dlambda() * current.dlambda() < 0.0;
    if folded {
        if let Ok(p) = locate(tracker, previous, current.step, settings, None) {
            branch.special.push(special(SpecialKind::Fold, p, index));
        }
    }
    let crossings = [
        (
            sb.real_above_one != sa.real_above_one && !folded,
            Crossing::PlusOne,
            SpecialKind::BranchPoint,
        ),
        (
            sb.real_below_minus_one != sa.real_below_minus_one,
            Crossing::MinusOne,
            SpecialKind::PeriodDoubling,
        ),
        // At a fold the multiplier through +1 and its neighbour near +1 can meet
        // as a complex pair on one side of it; within the fold's step that pair
        // belongs to the fold, not to a torus.
        (
            sb.complex_outside != sa.complex_outside && !folded,
            Crossing::Complex,
            SpecialKind::Torus,
        ),
    ];
    let total_changed = sb.unstable() != sa.unstable();
    for (changed, crossing, kind) in crossings {
        if !(changed && total_changed) {
            continue;
        }
        if let Ok(p) = locate(
            tracker,
            previous,
            current.step,
            settings,
            Some((crossing, before)),
        ) {
            branch.special.push(special(kind, p, index));
        }
    }
}

fn special(kind: SpecialKind, p: Probe<CyclePoint>, after_point: usize) -> SpecialPoint {
    SpecialPoint {
        kind,
        lambda: p.data.lambda,
        omega: p.data.omega,
        multipliers: p.data.multipliers.values.clone(),
        after_point,
        test: p.test,
        point: Some(p.data),
    }
}

/// Bisection between `base` and the step `h_end` on `dlambda/ds` (a fold, when
/// `crossing` is `None`) or on the crossing's test function `|rho| - 1`.
fn locate<F: SystemFamily + ?Sized>(
    tracker: &mut Tracker<PeriodicProblem<'_, F>>,
    base: &Point,
    h_end: f64,
    settings: &PeriodicSettings,
    crossing: Option<(Crossing, &Multipliers)>,
) -> Result<Probe<CyclePoint>, ProblemError> {
    let test_start = match crossing {
        None => base.dlambda(),
        Some((kind, before)) => before
            .crossing_test(kind)
            .ok_or_else(|| ProblemError("no multiplier of that kind before the crossing".into()))?,
    };
    let method = settings.floquet;
    let located = bisect(test_start, h_end, settings.lambda_tolerance, |h| {
        let p = tracker.probe_from(base, h).map_err(ProblemError)?;
        let test = match crossing {
            // A fold is located on the tangent alone; Floquet only at the end.
            None => p.dlambda(),
            Some((kind, _)) => evaluate(tracker.problem_mut(), &p, method)?
                .multipliers
                .crossing_test(kind)
                .ok_or_else(|| ProblemError("the crossing multiplier was lost".into()))?,
        };
        Ok(Probe {
            test,
            lambda: p.lambda,
            data: p,
        })
    })?;
    let point = evaluate(tracker.problem_mut(), &located.data, method)?;
    Ok(Probe {
        test: located.test,
        lambda: located.lambda,
        data: point,
    })
}
