//! Equilibrium branches: pseudo-arclength continuation of the rest points of a
//! [`SystemFamily`] in one parameter, the eigenvalues of the first-order Jacobian
//! at every point, and the location of Hopf points (a complex pair crossing the
//! imaginary axis) and folds (a real eigenvalue through zero).

use faer::MatMut;
use nalgebra::{Complex, DMatrix, DVector};

use crate::arclength::{Point, Problem, ProblemError, Settings, TrackError, Tracker};
use crate::family::SystemFamily;
use crate::locate::{bisect, Probe};
use crate::polynomial::PolynomialSystem;
use crate::vector_field::VectorField;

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
    pub eigenvalues: Vec<Complex<f64>>,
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
    pub eigenvector: Vec<Complex<f64>>,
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

/// How a branch ended.
#[derive(Debug, Clone, PartialEq)]
pub enum BranchEnd {
    /// The parameter left its range.
    ParameterRange { lambda: f64 },
    /// The point budget was used.
    MaxPoints,
    /// A periodic branch shrank to zero amplitude: it returned to an equilibrium
    /// (a Hopf point).
    ReturnedToEquilibrium { lambda: f64 },
    /// The corrector failed.
    Failed { lambda: f64, reason: String },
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
struct StaticProblem<'a, F: SystemFamily + ?Sized> {
    family: &'a F,
    dofs: usize,
    scale: f64,
    u: Vec<f64>,
    r_aux: Vec<f64>,
    kt: Vec<f64>,
}

impl<F: SystemFamily + ?Sized> StaticProblem<'_, F> {
    fn system(&self, lambda: f64) -> Result<PolynomialSystem, ProblemError> {
        self.family
            .system(lambda)
            .map_err(|e| ProblemError(e.to_string()))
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
        let sys = self.system(lambda)?;
        self.eval(&sys, x, r);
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
        // dR/dlambda by central differences through the family (cheap here).
        // Every system is built before the auxiliary buffer is borrowed out of
        // `self`, so an error return cannot leave it empty.
        let h = 1e-7 * (1.0 + lambda.abs());
        let (plus, minus, sys) = (
            self.system(lambda + h)?,
            self.system(lambda - h)?,
            self.system(lambda)?,
        );
        let mut aux = std::mem::take(&mut self.r_aux);
        self.eval(&plus, x, jl);
        self.eval(&minus, x, &mut aux);
        for (j, a) in jl.iter_mut().zip(&aux) {
            *j = (*j - a) / (2.0 * h);
        }
        self.r_aux = aux;
        self.eval(&sys, x, r);
        sys.tangent_stiffness(&self.u, &mut self.kt);
        for i in 0..n {
            for j in 0..n {
                jx[(i, j)] = self.kt[i * n + j];
            }
        }
        Ok(())
    }
}

/// The first-order Jacobian at the rest point `x` of the system at `lambda`.
fn state_jacobian<F: SystemFamily + ?Sized>(
    family: &F,
    lambda: f64,
    x: &[f64],
) -> Result<DMatrix<f64>, ProblemError> {
    let sys = family
        .system(lambda)
        .map_err(|e| ProblemError(e.to_string()))?;
    let field = sys
        .first_order()
        .ok_or_else(|| ProblemError("singular mass matrix".into()))?;
    let n = field.dim();
    let mut state = vec![0.0; n];
    state[..x.len()].copy_from_slice(x);
    let mut jac = vec![0.0; n * n];
    field.jacobian(0.0, &state, &mut jac);
    Ok(DMatrix::from_row_slice(n, n, &jac))
}

fn sorted_eigenvalues(a: &DMatrix<f64>) -> Vec<Complex<f64>> {
    let mut ev: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
    ev.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
    ev
}

/// The largest real part among the complex (non-real) eigenvalues: its sign
/// change is a Hopf point. `-inf` when there is no complex pair.
fn hopf_test(ev: &[Complex<f64>]) -> f64 {
    let scale = ev.iter().map(|l| l.norm()).fold(0.0, f64::max);
    ev.iter()
        .filter(|l| l.im.abs() > 1e-8 * scale)
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The eigenvector of `a` for the eigenvalue nearest `i omega`, by inverse
/// iteration, normalized with a real first component of maximal modulus.
fn critical_eigenvector(a: &DMatrix<f64>, omega: f64) -> Vec<Complex<f64>> {
    let n = a.nrows();
    let shift = Complex::new(0.0, omega * (1.0 + 1e-9));
    let shifted = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(a[(i, j)], 0.0)
            - if i == j {
                shift
            } else {
                Complex::new(0.0, 0.0)
            }
    });
    let lu = shifted.lu();
    let mut v = DVector::from_fn(n, |i, _| Complex::new(1.0 + i as f64 * 0.1, 0.3));
    for _ in 0..3 {
        if let Some(next) = lu.solve(&v) {
            v = next.clone() / Complex::new(next.norm(), 0.0);
        }
    }
    let pivot = v[0];
    let phase = pivot.conj() / Complex::new(pivot.norm().max(1e-300), 0.0);
    v.iter().map(|c| c * phase).collect()
}

/// The point from a tracker point: physical coordinates and eigenvalues.
fn evaluate<F: SystemFamily + ?Sized>(
    family: &F,
    p: &Point,
    scale: f64,
) -> Result<(EquilibriumPoint, DMatrix<f64>), ProblemError> {
    let x: Vec<f64> = p.x.iter().map(|v| v * scale).collect();
    let a = state_jacobian(family, p.lambda, &x)?;
    let eigenvalues = sorted_eigenvalues(&a);
    let stable = eigenvalues.iter().all(|l| l.re < 0.0);
    Ok((
        EquilibriumPoint {
            lambda: p.lambda,
            x,
            eigenvalues,
            stable,
        },
        a,
    ))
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
    let n = x0.len();
    let problem = StaticProblem {
        family,
        dofs: n,
        scale: settings.scale,
        u: vec![0.0; n],
        r_aux: vec![0.0; n],
        kt: vec![0.0; n * n],
    };
    let mut direction = vec![0.0; n + 1];
    direction[n] = if forward { 1.0 } else { -1.0 };
    let guess: Vec<f64> = x0.iter().map(|v| v / settings.scale).collect();
    let mut tracker = Tracker::start(problem, settings.arclength, &guess, lambda0, &direction)?;
    let fail = |lambda: f64, e: ProblemError| BranchEnd::Failed {
        lambda,
        reason: e.0,
    };
    let mut branch = EquilibriumBranch {
        points: Vec::new(),
        hopf: Vec::new(),
        folds: Vec::new(),
        end: BranchEnd::MaxPoints,
    };
    let (first, _) =
        evaluate(family, tracker.current(), settings.scale).map_err(|e| TrackError::Start {
            lambda: lambda0,
            reason: e.0,
        })?;
    branch.points.push(first);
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
        let point = match evaluate(family, &current, settings.scale) {
            Ok((p, _)) => p,
            Err(e) => {
                branch.end = fail(current.lambda, e);
                return Ok(branch);
            }
        };
        let last = branch.points.last().expect("the first point is pushed");
        let (before, after) = (hopf_test(&last.eigenvalues), hopf_test(&point.eigenvalues));
        if before.is_finite() && after.is_finite() && (before > 0.0) != (after > 0.0) {
            if let Ok(h) = locate_hopf(&mut tracker, &previous, current.step, before, settings) {
                branch.hopf.push(h);
            }
        }
        if previous.dlambda() * current.dlambda() < 0.0 {
            if let Ok(f) = locate_fold(&mut tracker, &previous, current.step, settings) {
                branch.folds.push(f);
            }
        }
        let outside = point.lambda < settings.lambda_min || point.lambda > settings.lambda_max;
        branch.points.push(point);
        if outside {
            branch.end = BranchEnd::ParameterRange {
                lambda: current.lambda,
            };
            break;
        }
    }
    Ok(branch)
}

fn locate_hopf<F: SystemFamily + ?Sized>(
    tracker: &mut Tracker<StaticProblem<'_, F>>,
    base: &Point,
    h_end: f64,
    test_start: f64,
    settings: &EquilibriumSettings,
) -> Result<HopfPoint, ProblemError> {
    let family = tracker.problem_mut().family;
    let scale = settings.scale;
    let located = bisect(test_start, h_end, settings.lambda_tolerance, |h| {
        let p = tracker.probe_from(base, h).map_err(ProblemError)?;
        let (point, a) = evaluate(family, &p, scale)?;
        Ok::<_, ProblemError>(Probe {
            test: hopf_test(&point.eigenvalues),
            lambda: p.lambda,
            data: (point, a),
        })
    })?;
    let (point, a) = located.data;
    let pair = point
        .eigenvalues
        .iter()
        .copied()
        .filter(|l| l.im > 0.0)
        .min_by(|x, y| x.re.abs().total_cmp(&y.re.abs()))
        .ok_or_else(|| ProblemError("no complex pair at the located Hopf point".into()))?;
    Ok(HopfPoint {
        lambda: point.lambda,
        omega: pair.im,
        real_part: pair.re,
        eigenvector: critical_eigenvector(&a, pair.im),
        destabilizing: (test_start < 0.0) == (base.dlambda() > 0.0),
        x: point.x,
    })
}

fn locate_fold<F: SystemFamily + ?Sized>(
    tracker: &mut Tracker<StaticProblem<'_, F>>,
    base: &Point,
    h_end: f64,
    settings: &EquilibriumSettings,
) -> Result<FoldPoint, ProblemError> {
    let scale = settings.scale;
    let p = bisect(base.dlambda(), h_end, settings.lambda_tolerance, |h| {
        let p = tracker.probe_from(base, h).map_err(ProblemError)?;
        Ok::<_, ProblemError>(Probe {
            test: p.dlambda(),
            lambda: p.lambda,
            data: p,
        })
    })?;
    Ok(FoldPoint {
        lambda: p.lambda,
        x: p.data.x.iter().map(|v| v * scale).collect(),
    })
}
