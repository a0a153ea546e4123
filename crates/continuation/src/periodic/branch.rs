//! Periodic branches: pseudo-arclength continuation of harmonic-balance solutions,
//! Floquet multipliers at every point, location of folds, period doublings and
//! torus bifurcations between points, and the stop conditions.

use faer::c64 as Complex64;
use faer::Mat;

use super::events::{drop_fold_passages, events, Cycles};
use super::problem::{Frequency, PeriodicProblem, PhaseCondition};
use crate::arclength::{Point, ProblemError, Settings, TrackError};
use crate::driver::{self, BranchEnd, Limits, Observer, Start};
use crate::equilibrium::HopfPoint;
use crate::family::SystemFamily;
use crate::floquet::{
    collocated_multipliers, hill_multipliers, orbit_multipliers, Multipliers, Projection,
};
use crate::hb::{HarmonicBalance, Part};
use crate::integrate::{Dop853, GaussLegendre};

/// How Floquet multipliers are computed at each point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FloquetMethod {
    /// Eigenvalues of the monodromy matrix from the variational equations along
    /// the HB orbit, integrated with this solver's tolerances in equal steps,
    /// as many as every step's error estimate needs, the count carried from
    /// point to point (its `h_init` and `h_min` play no part).
    Monodromy(Dop853),
    /// The same monodromy matrix by fixed-step Gauss–Legendre collocation, the
    /// step count chosen by step doubling and carried from point to point.
    Collocation(GaussLegendre),
    /// Hill's method on the HB Jacobian (no integration).
    Hill,
    /// The Koopman-Hill projection: the monodromy matrix from the exponential of
    /// the Hill matrix with `extra_harmonics` harmonics more than the HB's, over
    /// at least `steps` sub-periods (no integration, no choice among Hill's
    /// exponents).
    KoopmanHill {
        /// Harmonics of the Hill matrix beyond those of the HB solution.
        extra_harmonics: usize,
        /// The fewest sub-periods (more where `||H T||_1` needs them).
        steps: usize,
    },
}

impl FloquetMethod {
    /// The Koopman-Hill projection for an HB solution of `harmonics` harmonics:
    /// the Hill matrix with twice as many (all those of `K_t` along a cubic
    /// orbit), over as many sub-periods as `||H T||_1` needs (each of 1-norm at
    /// most 1). On the traveling joint's branch its multipliers agree with a
    /// tight monodromy integration to about 1e-9 (docs/floquet.md).
    pub fn koopman_hill(harmonics: usize) -> Self {
        FloquetMethod::KoopmanHill {
            extra_harmonics: harmonics,
            steps: 1,
        }
    }
}

impl Default for FloquetMethod {
    /// Monodromy by DOP853 in equal steps, each within `rtol = 3e-9`: on the
    /// traveling joint's branch the multipliers are within 2.2e-8 of a tight
    /// integration at every point (the
    /// near-double pair at a fold being the worst), far below the HB error of the
    /// accuracy norm anywhere but next to a Hopf point (docs/floquet.md).
    fn default() -> Self {
        FloquetMethod::Monodromy(Dop853 {
            rtol: 3e-9,
            atol: 3e-11,
            ..Dop853::default()
        })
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
    pub multipliers: Vec<Complex64>,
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
    let sys = problem.take_system(p.lambda)?;
    let omega = problem.omega(&sys, &p.x);
    let layout = problem.hb().layout();
    let m = layout.len();
    let q = &p.x[..m];
    let values = match method {
        FloquetMethod::Monodromy(integrator) => {
            let (hb, memo) = problem.hb_and_floquet();
            orbit_multipliers(&sys, hb, q, omega, integrator, memo)?
        }
        FloquetMethod::Collocation(integrator) => {
            let (hb, memo) = problem.hb_and_floquet();
            collocated_multipliers(&sys, hb, q, omega, integrator, &mut memo.steps)?
        }
        FloquetMethod::Hill => {
            let mut r = vec![0.0; m];
            let mut jq = Mat::<f64>::zeros(m, m);
            let mut jw = vec![0.0; m];
            problem
                .hb_mut()
                .residual_and_jacobian(&sys, q, omega, &mut r, jq.as_mut(), &mut jw);
            hill_multipliers(&sys, layout, jq.as_ref(), omega)?
        }
        FloquetMethod::KoopmanHill {
            extra_harmonics,
            steps,
        } => {
            let (hb, memo) = problem.hb_and_floquet();
            Projection {
                sys: &sys,
                hb,
                q,
                omega,
                hill_harmonics: layout.harmonics + extra_harmonics,
                steps,
            }
            .multipliers(&mut memo.wide)?
        }
    };
    let multipliers = match problem.frequency() {
        Frequency::Free(_) => {
            Multipliers::autonomous(values, !matches!(method, FloquetMethod::Hill))
        }
        Frequency::Forced => Multipliers::forced(values),
    };
    problem.keep(p.lambda, sys);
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
    observed_branch_from_hopf(family, hopf, settings, &mut ())
}

/// [`branch_from_hopf`], telling `observer` of every point.
pub fn observed_branch_from_hopf<F: SystemFamily + ?Sized>(
    family: &F,
    hopf: &HopfPoint,
    settings: &PeriodicSettings,
    observer: &mut dyn Observer,
) -> Result<PeriodicBranch, TrackError> {
    let sys = family.system(hopf.lambda).map_err(|e| TrackError::Start {
        lambda: hopf.lambda,
        reason: ProblemError::from(e).into(),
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
    let origin = Origin {
        hb,
        guess,
        lambda: hopf.lambda,
        direction,
        start,
        from_equilibrium: true,
    };
    follow(family, origin, settings, observer)
}

/// Where a branch starts, and whether it ends where it returns to an equilibrium.
pub(crate) struct Origin {
    /// The discretization.
    pub hb: HarmonicBalance,
    /// The scaled unknowns of the guess.
    pub guess: Vec<f64>,
    /// Its parameter.
    pub lambda: f64,
    /// The normal of the hyperplane it is corrected in (length `dim + 1`).
    pub direction: Vec<f64>,
    /// How it was started (for the record).
    pub start: String,
    /// Whether the branch came from an equilibrium and ends on returning to one.
    pub from_equilibrium: bool,
}

/// Follows a branch from `origin` on the driver, with Floquet monitoring and the
/// location of folds, branch points, period doublings and torus bifurcations.
pub(crate) fn follow<F: SystemFamily + ?Sized>(
    family: &F,
    origin: Origin,
    settings: &PeriodicSettings,
    observer: &mut dyn Observer,
) -> Result<PeriodicBranch, TrackError> {
    let frequency = if origin.guess.len() > origin.hb.layout().len() {
        Frequency::Free(settings.phase)
    } else {
        Frequency::Forced
    };
    let mut problem = PeriodicProblem::new(family, origin.hb.clone(), frequency);
    problem.set_reference(&origin.guess);
    let mut cycles = Cycles::new(origin.hb, settings.floquet, origin.from_equilibrium);
    let events = events::<F>();
    let events = events.each_ref().map(|e| &**e);
    let run = driver::follow(
        &mut cycles,
        problem,
        Start {
            x: &origin.guess,
            lambda: origin.lambda,
            direction: &origin.direction,
        },
        settings.arclength,
        &Limits {
            lambda_min: settings.lambda_min,
            lambda_max: settings.lambda_max,
            max_points: settings.max_points,
            lambda_tolerance: settings.lambda_tolerance,
        },
        &events,
        observer,
    )?;
    let mut special = run.found;
    drop_fold_passages(&run.points, &mut special);
    Ok(PeriodicBranch {
        points: run.points,
        special,
        end: run.end,
        start: origin.start,
    })
}
