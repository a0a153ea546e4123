//! Equilibrium branches: pseudo-arclength continuation of the rest points of a
//! [`SystemFamily`] in one parameter, the eigenvalues of the first-order Jacobian
//! at every point, and the location of Hopf points (a complex pair crossing the
//! imaginary axis) and folds (a real eigenvalue through zero).

use std::marker::PhantomData;

use faer::MatMut;
use faer::{c64, Mat};

use crate::arclength::{parameter_derivative, Point, Problem, ProblemError, Settings, TrackError};
pub use crate::driver::BranchEnd;
use crate::driver::{
    follow, Branch, Candidate, Event, Fold, Limits, LocateError, Observer, Start, Step,
};
use crate::family::SystemFamily;
use crate::last_system::LastSystem;
use crate::polynomial::PolynomialSystem;
use crate::vector_field::{Jacobian, VectorField};

/// Settings of an equilibrium branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumSettings {
    /// Step control.
    pub arclength: Settings,
    /// The branch stops outside `[lambda_min, lambda_max]`.
    pub lambda_min: f64,
    /// Upper end of the parameter range.
    pub lambda_max: f64,
    /// The branch stops after this many points.
    pub max_points: usize,
    /// Amplitude scale of the unknowns (the size of a typical coordinate).
    pub scale: f64,
    /// Special points are located to this tolerance in the parameter.
    pub lambda_tolerance: f64,
}

/// One computed equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct EquilibriumPoint {
    /// The parameter.
    pub lambda: f64,
    /// The rest point (physical coordinates).
    pub x: Vec<f64>,
    /// Eigenvalues of the first-order Jacobian, by decreasing real part.
    pub eigenvalues: Vec<c64>,
    /// Whether all eigenvalues have negative real parts.
    pub stable: bool,
}

/// A Hopf point located on an equilibrium branch.
#[derive(Debug, Clone, PartialEq)]
pub struct HopfPoint {
    /// The parameter.
    pub lambda: f64,
    /// The rest point there.
    pub x: Vec<f64>,
    /// The Hopf frequency: the crossing pair is `+-i omega`.
    pub omega: f64,
    /// The real part of the crossing pair at the located point (the defining
    /// condition, ~0).
    pub real_part: f64,
    /// The critical eigenvector for `+i omega` (first-order state, length `2N`),
    /// normalized to unit length with its first component real.
    pub eigenvector: Vec<c64>,
    /// Whether the pair enters the right half plane with growing lambda.
    pub destabilizing: bool,
}

/// A fold (limit point in lambda) of an equilibrium branch.
#[derive(Debug, Clone, PartialEq)]
pub struct FoldPoint {
    /// The parameter.
    pub lambda: f64,
    /// The rest point there.
    pub x: Vec<f64>,
}

/// An equilibrium branch with its special points.
#[derive(Debug, Clone, PartialEq)]
pub struct EquilibriumBranch {
    /// The points in order of travel.
    pub points: Vec<EquilibriumPoint>,
    /// Hopf points, in order of travel.
    pub hopf: Vec<HopfPoint>,
    /// Folds, in order of travel.
    pub folds: Vec<FoldPoint>,
    /// Why the branch ended.
    pub end: BranchEnd,
}

/// `K(lambda) u + N(u) - f0(lambda) = 0`, scaled by `scale`.
///
/// The corrector's residuals and Jacobians take the family's
/// [`SystemFamily::statics`], the evaluation of a point its whole system: some
/// twelve static systems a point (three a Newton step, for the parameter
/// derivative), one kept system updated in place
/// ([`SystemFamily::update_statics`]), and one whole one.
struct StaticProblem<'a, F: SystemFamily + ?Sized> {
    family: &'a F,
    dofs: usize,
    scale: f64,
    u: Vec<f64>,
    r_aux: Vec<f64>,
    kt: Vec<f64>,
    /// The static system of the last residual or linearization.
    statics: LastSystem,
    /// The whole system of the last evaluated point.
    last: LastSystem,
}

impl<F: SystemFamily + ?Sized> StaticProblem<'_, F> {
    /// The static system at `lambda`, kept, updated or new; give it back to
    /// `self.statics`.
    fn take_statics(&mut self, lambda: f64) -> Result<PolynomialSystem, ProblemError> {
        self.statics.take_statics(self.family, lambda)
    }

    /// The scaled residual of `sys` at the scaled unknowns `x` (leaves `u = scale x`).
    fn eval(&mut self, sys: &PolynomialSystem, x: &[f64], r: &mut [f64]) {
        for (u, xi) in self.u.iter_mut().zip(x) {
            *u = xi * self.scale;
        }
        sys.static_residual(&self.u, r);
        r.iter_mut().for_each(|v| *v /= self.scale);
    }
}

impl<F: SystemFamily + ?Sized> Problem for StaticProblem<'_, F> {
    fn dim(&self) -> usize {
        self.dofs
    }

    fn residual(&mut self, x: &[f64], lambda: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let sys = self.take_statics(lambda)?;
        self.eval(&sys, x, r);
        self.statics.keep(lambda, sys);
        Ok(())
    }

    fn linearize(
        &mut self,
        x: &[f64],
        lambda: f64,
        r: &mut [f64],
        mut jx: MatMut<'_, f64>,
        jl: &mut [f64],
    ) -> Result<(), ProblemError> {
        let n = self.dofs;
        let sys = self.take_statics(lambda)?;
        // The buffer goes back into `self` before an error is returned.
        let mut aux = std::mem::take(&mut self.r_aux);
        let derivative = parameter_derivative(self, x, lambda, jl, &mut aux);
        self.r_aux = aux;
        derivative?;
        self.eval(&sys, x, r);
        sys.tangent_stiffness(&self.u, &mut self.kt);
        for i in 0..n {
            for j in 0..n {
                jx[(i, j)] = self.kt[i * n + j];
            }
        }
        self.statics.keep(lambda, sys);
        Ok(())
    }
}

/// The first-order Jacobian of `sys` at its rest point `x`.
fn state_jacobian(sys: &PolynomialSystem, x: &[f64]) -> Result<Mat<f64>, ProblemError> {
    let field = sys.first_order().ok_or(ProblemError::SingularMass)?;
    let n = field.dim();
    let mut state = vec![0.0; n];
    state[..x.len()].copy_from_slice(x);
    let mut jac = vec![0.0; n * n];
    field.jacobian(0.0, &state, &mut jac);
    Ok(Mat::from_fn(n, n, |i, j| jac[i * n + j]))
}

/// The eigenvalues of `a` by decreasing real part, then imaginary part.
fn sorted_eigenvalues(a: &Mat<f64>) -> Result<Vec<c64>, ProblemError> {
    let mut ev = a.eigenvalues().map_err(|_| ProblemError::Eigen)?;
    ev.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
    Ok(ev)
}

/// The largest real part among the complex (non-real) eigenvalues: its sign
/// change is a Hopf point. `-inf` when there is no complex pair.
fn hopf_test(ev: &[c64]) -> f64 {
    let scale = ev.iter().map(|l| l.norm()).fold(0.0, f64::max);
    ev.iter()
        .filter(|l| l.im.abs() > 1e-8 * scale)
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The eigenvector of `a` for its eigenvalue nearest `i omega`, from the
/// eigendecomposition, normalized to unit length with a real positive first
/// component.
fn critical_eigenvector(a: &Mat<f64>, omega: f64) -> Result<Vec<c64>, ProblemError> {
    let evd = a.eigen().map_err(|_| ProblemError::Eigen)?;
    let (s, u) = (evd.S(), evd.U());
    let target = c64::new(0.0, omega);
    let k = (0..a.nrows())
        .min_by(|&i, &j| (s[i] - target).norm().total_cmp(&(s[j] - target).norm()))
        .ok_or(ProblemError::Eigen)?;
    let v: Vec<c64> = (0..a.nrows()).map(|i| u[(i, k)]).collect();
    let norm = v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    let pivot = v[0];
    let phase = pivot.conj() / (pivot.norm().max(1e-300) * norm);
    Ok(v.iter().map(|c| c * phase).collect())
}

/// An equilibrium with the first-order Jacobian its eigenvalues are of.
struct Evaluated {
    point: EquilibriumPoint,
    jacobian: Mat<f64>,
}

/// What is found on an equilibrium branch.
enum Found {
    Hopf(HopfPoint),
    Fold(FoldPoint),
}

/// Equilibria of a family on the driver: each point evaluated to its eigenvalues,
/// of the system its [`StaticProblem`] built there.
struct Equilibria<'a, F: SystemFamily + ?Sized> {
    scale: f64,
    family: PhantomData<&'a F>,
}

impl<'a, F: SystemFamily + ?Sized> Branch for Equilibria<'a, F> {
    type Problem = StaticProblem<'a, F>;
    type Value = Evaluated;
    type Found = Found;

    /// Physical coordinates and the eigenvalues of the first-order Jacobian.
    fn evaluate(
        &mut self,
        problem: &mut Self::Problem,
        p: &Point,
    ) -> Result<Evaluated, ProblemError> {
        let x: Vec<f64> = p.x.iter().map(|v| v * self.scale).collect();
        let sys = problem.last.take(problem.family, p.lambda)?;
        let jacobian = state_jacobian(&sys, &x);
        problem.last.keep(p.lambda, sys);
        let jacobian = jacobian?;
        let eigenvalues = sorted_eigenvalues(&jacobian)?;
        let stable = eigenvalues.iter().all(|l| l.re < 0.0);
        Ok(Evaluated {
            point: EquilibriumPoint {
                lambda: p.lambda,
                x,
                eigenvalues,
                stable,
            },
            jacobian,
        })
    }
}

/// The Hopf point: a complex pair crosses the imaginary axis, [`hopf_test`]
/// changes sign.
struct Hopf;

impl<F: SystemFamily + ?Sized> Event<Equilibria<'_, F>> for Hopf {
    fn detect(&self, step: &Step<'_, Evaluated>) -> Option<f64> {
        let before = hopf_test(&step.before_value.point.eigenvalues);
        let after = hopf_test(&step.after_value.point.eigenvalues);
        let crossed = before.is_finite() && after.is_finite() && (before > 0.0) != (after > 0.0);
        crossed.then_some(before)
    }

    fn test(&self, at: &mut Candidate<'_, Equilibria<'_, F>>) -> Result<f64, LocateError> {
        Ok(hopf_test(&at.value()?.point.eigenvalues))
    }

    fn record(
        &self,
        at: &mut Candidate<'_, Equilibria<'_, F>>,
        _: f64,
        step: &Step<'_, Evaluated>,
    ) -> Result<Found, LocateError> {
        let located = at.value()?;
        let point = &located.point;
        let pair = point
            .eigenvalues
            .iter()
            .copied()
            .filter(|l| l.im > 0.0)
            .min_by(|x, y| x.re.abs().total_cmp(&y.re.abs()))
            .ok_or(LocateError::Lost("a complex pair"))?;
        let test_start = hopf_test(&step.before_value.point.eigenvalues);
        Ok(Found::Hopf(HopfPoint {
            lambda: point.lambda,
            omega: pair.im,
            real_part: pair.re,
            eigenvector: critical_eigenvector(&located.jacobian, pair.im)?,
            destabilizing: (test_start < 0.0) == (step.before.dlambda() > 0.0),
            x: point.x.clone(),
        }))
    }
}

/// A fold of equilibria, recorded without eigenvalues.
fn record_fold<F: SystemFamily + ?Sized>(
    at: &mut Candidate<'_, Equilibria<'_, F>>,
    _: f64,
    _: &Step<'_, Evaluated>,
) -> Result<Found, LocateError> {
    let p = at.point();
    Ok(Found::Fold(FoldPoint {
        lambda: p.lambda,
        x: p.x.iter().map(|v| v * at.branch().scale).collect(),
    }))
}

/// Follows the equilibria of `family` from the guess `x0` at `lambda0` in the
/// direction of increasing (`forward`) or decreasing lambda.
pub fn equilibrium_branch<F: SystemFamily + ?Sized>(
    family: &F,
    x0: &[f64],
    lambda0: f64,
    forward: bool,
    settings: &EquilibriumSettings,
) -> Result<EquilibriumBranch, TrackError> {
    observed_equilibrium_branch(family, x0, lambda0, forward, settings, &mut ())
}

/// [`equilibrium_branch`], telling `observer` of every point.
pub fn observed_equilibrium_branch<F: SystemFamily + ?Sized>(
    family: &F,
    x0: &[f64],
    lambda0: f64,
    forward: bool,
    settings: &EquilibriumSettings,
    observer: &mut dyn Observer,
) -> Result<EquilibriumBranch, TrackError> {
    let n = x0.len();
    let problem = StaticProblem {
        family,
        dofs: n,
        scale: settings.scale,
        u: vec![0.0; n],
        r_aux: vec![0.0; n],
        kt: vec![0.0; n * n],
        statics: LastSystem::default(),
        last: LastSystem::default(),
    };
    let mut direction = vec![0.0; n + 1];
    direction[n] = if forward { 1.0 } else { -1.0 };
    let guess: Vec<f64> = x0.iter().map(|v| v / settings.scale).collect();
    let mut branch = Equilibria {
        scale: settings.scale,
        family: PhantomData,
    };
    let fold = Fold(record_fold);
    let run = follow(
        &mut branch,
        problem,
        Start {
            x: &guess,
            lambda: lambda0,
            direction: &direction,
        },
        settings.arclength,
        &settings.limits(),
        &[&Hopf, &fold],
        observer,
    )?;
    let (mut hopf, mut folds) = (Vec::new(), Vec::new());
    for found in run.found {
        match found {
            Found::Hopf(h) => hopf.push(h),
            Found::Fold(f) => folds.push(f),
        }
    }
    Ok(EquilibriumBranch {
        points: run.points.into_iter().map(|e| e.point).collect(),
        hopf,
        folds,
        end: run.end,
    })
}

impl EquilibriumSettings {
    /// The driver's stop conditions.
    fn limits(&self) -> Limits {
        Limits {
            lambda_min: self.lambda_min,
            lambda_max: self.lambda_max,
            max_points: self.max_points,
            lambda_tolerance: self.lambda_tolerance,
        }
    }
}
