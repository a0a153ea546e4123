//! Pseudo-arclength continuation of the zero set of `R(x, lambda) = 0`,
//! `R: R^(n+1) -> R^n`: tangent predictor, bordered Newton corrector, step-size
//! adaptation from the Newton iteration count and the angle between successive
//! tangents, step rejection and retry. Models, stop conditions and events live in
//! [`crate::driver`]; this module only walks the curve.

use faer::{Mat, MatMut};
use thiserror::Error;

use crate::family::FamilyError;
use crate::floquet::{HillError, KoopmanHillError};
use crate::integrate::IntegrateError;
use crate::linear::{DenseLu, Singular};

/// A residual, or the evaluation of a point (its eigenvalues or multipliers),
/// could not be computed at these unknowns.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProblemError {
    /// The model has no system at this parameter.
    #[error(transparent)]
    Family(#[from] FamilyError),
    /// The mass matrix cannot be inverted (no first-order form).
    #[error("singular mass matrix")]
    SingularMass,
    /// The eigenvalue solver did not converge.
    #[error("the eigenvalue solver did not converge")]
    Eigen,
    /// The monodromy integration failed.
    #[error(transparent)]
    Integrate(#[from] IntegrateError),
    /// Hill's eigenproblem failed.
    #[error(transparent)]
    Hill(#[from] HillError),
    /// The Koopman-Hill projection failed.
    #[error(transparent)]
    KoopmanHill(#[from] KoopmanHillError),
    /// A linear system inside the problem's residual is singular (e.g. the
    /// bordered system of a fold-of-cycles curve).
    #[error("singular linear system in the residual: {0}")]
    Singular(Singular),
}

/// Why a corrector (or the tangent after it) failed at one step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepFailure {
    /// The problem could not be evaluated.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// The bordered Jacobian is singular.
    #[error(transparent)]
    Singular(#[from] Singular),
    /// The Newton correction grew or became non-finite.
    #[error("Newton diverged (correction {correction:e})")]
    Diverged {
        /// The size (max-norm) of the last correction.
        correction: f64,
    },
    /// Newton used its iterations without reaching the tolerance.
    #[error("Newton did not converge in {iterations} iterations (last correction {correction:e})")]
    NotConverged {
        /// The iteration budget.
        iterations: usize,
        /// The size of the last correction.
        correction: f64,
    },
    /// The tangent turned by more than the largest angle allowed.
    #[error("tangent turned by {angle:.3} rad")]
    Turned {
        /// The angle (rad).
        angle: f64,
    },
}

/// A nonlinear system `R(x, lambda) = 0` with `n` equations in `n` unknowns `x`
/// plus the parameter `lambda`.
pub trait Problem {
    /// The number of unknowns `x` (and of equations).
    fn dim(&self) -> usize;

    /// Writes `R(x, lambda)` into `r`.
    fn residual(&mut self, x: &[f64], lambda: f64, r: &mut [f64]) -> Result<(), ProblemError>;

    /// Writes `R` into `r`, `dR/dx` into `jx` (`n x n`) and `dR/dlambda` into `jl`.
    fn linearize(
        &mut self,
        x: &[f64],
        lambda: f64,
        r: &mut [f64],
        jx: MatMut<'_, f64>,
        jl: &mut [f64],
    ) -> Result<(), ProblemError>;

    /// Whether the tangent at a corrected point may come from the corrector's
    /// last factorization, at the iterate before the last correction (which is
    /// below the tolerance), instead of a linearization at the point: the
    /// Jacobians differ by the order of that correction, and so do the
    /// tangents. A problem whose linearization is costly opts in; the default
    /// linearizes at the point.
    fn tangent_from_last_iterate(&self) -> bool {
        false
    }
}

/// The relative step of [`parameter_derivative`]: `h = PARAMETER_STEP (1 + |lambda|)`.
///
/// A central difference errs by `h^2 |R'''| / 6` (truncation) plus about
/// `eps |R| / h` (round-off); at `1e-7` the round-off, ~1e-9 of `|R|`, dominates the
/// truncation (~1e-15) by far, and both lie far below what the column is for: the
/// Newton corrector converges to the same point whatever its accuracy, and the
/// tangent, hence the predictor, moves by ~1e-9 of a step.
pub const PARAMETER_STEP: f64 = 1e-7;

/// `dR/dlambda` of `problem` at `(x, lambda)` into `jl`, by the central difference
/// `(R(x, lambda + h) - R(x, lambda - h)) / 2h`, `h` = [`PARAMETER_STEP`]
/// `(1 + |lambda|)`; `scratch` (length `dim`) holds the second residual.
///
/// The parameter column of every problem whose model is rebuilt at each
/// parameter value (equilibria and cycles of a [`crate::family::SystemFamily`]),
/// where no closed form of the derivative is at hand.
pub fn parameter_derivative<P: Problem + ?Sized>(
    problem: &mut P,
    x: &[f64],
    lambda: f64,
    jl: &mut [f64],
    scratch: &mut [f64],
) -> Result<(), ProblemError> {
    let h = PARAMETER_STEP * (1.0 + lambda.abs());
    problem.residual(x, lambda + h, jl)?;
    problem.residual(x, lambda - h, scratch)?;
    for (d, minus) in jl.iter_mut().zip(scratch.iter()) {
        *d = (*d - minus) / (2.0 * h);
    }
    Ok(())
}

/// Step and corrector settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// First step length (in the Euclidean norm of `(x, lambda)`).
    pub initial_step: f64,
    /// Smallest step before the branch is declared lost.
    pub min_step: f64,
    /// Largest step.
    pub max_step: f64,
    /// Newton converges when the max-norm of the correction is below this.
    pub tolerance: f64,
    /// Newton iterations before a corrector fails.
    pub max_iterations: usize,
    /// The iteration count the step adaptation aims at.
    pub target_iterations: usize,
    /// Largest angle between successive tangents (rad); a larger one rejects the
    /// step (it would skip structure).
    pub max_angle: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            initial_step: 1e-2,
            min_step: 1e-9,
            max_step: 5e-2,
            tolerance: 1e-10,
            max_iterations: 10,
            target_iterations: 4,
            max_angle: 0.15,
        }
    }
}

/// Why tracking stopped.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TrackError {
    /// The corrector failed even at the smallest step.
    #[error("step size fell below {min_step:e} at lambda = {lambda}: {reason}")]
    StepTooSmall {
        /// The parameter of the last accepted point.
        lambda: f64,
        /// The smallest step allowed.
        min_step: f64,
        /// Why the last try failed.
        reason: StepFailure,
    },
    /// The starting point did not converge (or could not be evaluated).
    #[error("no solution near the starting point at lambda = {lambda}: {reason}")]
    Start {
        /// The parameter of the guess.
        lambda: f64,
        /// Why.
        reason: StartFailure,
    },
}

/// Why a branch could not start.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StartFailure {
    /// The corrector failed at the guess.
    #[error(transparent)]
    Corrector(#[from] StepFailure),
    /// The guess does not fit the discretization.
    #[error(transparent)]
    Layout(#[from] crate::periodic::LayoutMismatch),
    /// The corrected start could not be evaluated, or the model has no system there.
    #[error(transparent)]
    Problem(#[from] ProblemError),
}

/// A point of the branch with its unit tangent.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The unknowns `x`.
    pub x: Vec<f64>,
    /// The parameter.
    pub lambda: f64,
    /// Unit tangent `(dx, dlambda)`, length `n + 1`.
    pub tangent: Vec<f64>,
    /// Newton iterations of its corrector.
    pub iterations: usize,
    /// The step length that reached it.
    pub step: f64,
}

impl Point {
    /// The parameter component of the tangent (zero at a fold).
    pub fn dlambda(&self) -> f64 {
        self.tangent[self.x.len()]
    }
}

/// Walks a branch of a [`Problem`], one accepted point at a time.
pub struct Tracker<P: Problem> {
    problem: P,
    settings: Settings,
    lu: DenseLu,
    jx: Mat<f64>,
    r: Vec<f64>,
    jl: Vec<f64>,
    rhs: Vec<f64>,
    current: Point,
    step: f64,
}

impl<P: Problem> Tracker<P> {
    /// Corrects the guess `(x0, lambda0)` in the hyperplane through it normal to
    /// `direction` (length `n + 1`; e.g. `e_lambda` for a solve at fixed lambda),
    /// and orients the tangent along `direction`.
    pub fn start(
        problem: P,
        settings: Settings,
        x0: &[f64],
        lambda0: f64,
        direction: &[f64],
    ) -> Result<Self, TrackError> {
        let n = problem.dim();
        let mut tracker = Self {
            problem,
            settings,
            lu: DenseLu::new(n + 1),
            jx: Mat::zeros(n, n),
            r: vec![0.0; n],
            jl: vec![0.0; n],
            rhs: vec![0.0; n + 1],
            current: Point {
                x: x0.to_vec(),
                lambda: lambda0,
                tangent: unit(direction),
                iterations: 0,
                step: 0.0,
            },
            step: settings.initial_step,
        };
        let mut y: Vec<f64> = x0.iter().copied().chain([lambda0]).collect();
        let hint = unit(direction);
        let iterations = tracker
            .correct(&mut y, &hint)
            .map_err(|reason| TrackError::Start {
                lambda: lambda0,
                reason: reason.into(),
            })?;
        let tangent = tracker
            .tangent(&y, &hint)
            .map_err(|reason| TrackError::Start {
                lambda: lambda0,
                reason: reason.into(),
            })?;
        tracker.current = Point {
            x: y[..n].to_vec(),
            lambda: y[n],
            tangent,
            iterations,
            step: 0.0,
        };
        Ok(tracker)
    }

    /// The last accepted point.
    pub fn current(&self) -> &Point {
        &self.current
    }

    /// The problem being tracked, and the last accepted point.
    pub fn problem_and_current(&mut self) -> (&mut P, &Point) {
        (&mut self.problem, &self.current)
    }

    /// The problem being tracked.
    pub fn problem_mut(&mut self) -> &mut P {
        &mut self.problem
    }

    /// Takes one step: predicts along the tangent, corrects, checks the angle, and
    /// adapts the step; retries with half steps until one is accepted.
    pub fn step(&mut self) -> Result<&Point, TrackError> {
        loop {
            let h = self.step;
            let base = self.current.clone();
            match self.probe_from(&base, h) {
                Ok(point) => {
                    let cos = dot(&point.tangent, &self.current.tangent).clamp(-1.0, 1.0);
                    let angle = cos.acos();
                    if angle > self.settings.max_angle && h > self.settings.min_step {
                        self.shrink(StepFailure::Turned { angle })?;
                        continue;
                    }
                    let s = &self.settings;
                    let by_iterations = s.target_iterations as f64 / point.iterations.max(1) as f64;
                    let by_angle = if angle > 0.0 {
                        0.5 * s.max_angle / angle
                    } else {
                        2.0
                    };
                    let factor = by_iterations.min(by_angle).clamp(0.5, 1.5);
                    self.step = (h * factor).clamp(s.min_step, s.max_step);
                    self.current = point;
                    return Ok(&self.current);
                }
                Err(reason) => self.shrink(reason)?,
            }
        }
    }

    fn shrink(&mut self, reason: StepFailure) -> Result<(), TrackError> {
        self.step *= 0.5;
        if self.step < self.settings.min_step {
            return Err(TrackError::StepTooSmall {
                lambda: self.current.lambda,
                min_step: self.settings.min_step,
                reason,
            });
        }
        Ok(())
    }

    /// The point at arclength `h` from `base` along its tangent, corrected, with its
    /// tangent; the tracker's current point is unchanged (used to locate events
    /// between two accepted points).
    pub fn probe_from(&mut self, base: &Point, h: f64) -> Result<Point, StepFailure> {
        let n = base.x.len();
        let t = base.tangent.clone();
        let mut y: Vec<f64> = base
            .x
            .iter()
            .chain([&base.lambda])
            .zip(&t)
            .map(|(yi, ti)| yi + h * ti)
            .collect();
        let iterations = self.correct(&mut y, &t)?;
        let tangent = if self.problem.tangent_from_last_iterate() {
            self.solve_tangent()
        } else {
            self.tangent(&y, &t)?
        };
        Ok(Point {
            x: y[..n].to_vec(),
            lambda: y[n],
            tangent,
            iterations,
            step: h,
        })
    }

    /// Fills the bordered matrix `[[J_x, J_lambda], [t^T]]` at `y` and factors it;
    /// leaves `R(y)` in `self.r`.
    fn factor_bordered(&mut self, y: &[f64], t: &[f64]) -> Result<(), StepFailure> {
        let n = self.r.len();
        self.problem
            .linearize(&y[..n], y[n], &mut self.r, self.jx.as_mut(), &mut self.jl)?;
        let mut a = self.lu.matrix();
        for i in 0..n {
            for j in 0..n {
                a[(i, j)] = self.jx[(i, j)];
            }
            a[(i, n)] = self.jl[i];
        }
        for (j, &tj) in t.iter().enumerate() {
            a[(n, j)] = tj;
        }
        Ok(self.lu.factor()?)
    }

    /// Newton on `R(y) = 0`, `t . (y - y_pred) = 0` from `y = y_pred`.
    fn correct(&mut self, y: &mut [f64], t: &[f64]) -> Result<usize, StepFailure> {
        let n = self.r.len();
        let predicted = y.to_vec();
        let mut last = f64::INFINITY;
        for it in 1..=self.settings.max_iterations {
            self.factor_bordered(y, t)?;
            for i in 0..n {
                self.rhs[i] = -self.r[i];
            }
            self.rhs[n] = -(0..=n).map(|j| t[j] * (y[j] - predicted[j])).sum::<f64>();
            self.lu.solve_in_place(&mut self.rhs);
            let size = self.rhs.iter().fold(0.0_f64, |a, d| a.max(d.abs()));
            if !size.is_finite() || (it > 2 && size > 2.0 * last) {
                return Err(StepFailure::Diverged { correction: size });
            }
            for (yj, dj) in y.iter_mut().zip(&self.rhs) {
                *yj += dj;
            }
            last = size;
            if size <= self.settings.tolerance {
                return Ok(it);
            }
        }
        Err(StepFailure::NotConverged {
            iterations: self.settings.max_iterations,
            correction: last,
        })
    }

    /// The unit tangent at `y`, oriented so that its product with `t` is positive.
    fn tangent(&mut self, y: &[f64], t: &[f64]) -> Result<Vec<f64>, StepFailure> {
        self.factor_bordered(y, t)?;
        Ok(self.solve_tangent())
    }

    /// The unit tangent from the factored bordered matrix.
    fn solve_tangent(&mut self) -> Vec<f64> {
        let n = self.r.len();
        self.rhs.fill(0.0);
        self.rhs[n] = 1.0;
        self.lu.solve_in_place(&mut self.rhs);
        unit(&self.rhs)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `v` scaled to unit Euclidean length.
pub(crate) fn unit(v: &[f64]) -> Vec<f64> {
    let norm = dot(v, v).sqrt();
    v.iter().map(|x| x / norm).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The circle x^2 + lambda^2 = 1: two folds in lambda, at x = 0.
    struct Circle;

    impl Problem for Circle {
        fn dim(&self) -> usize {
            1
        }
        fn residual(&mut self, x: &[f64], l: f64, r: &mut [f64]) -> Result<(), ProblemError> {
            r[0] = x[0] * x[0] + l * l - 1.0;
            Ok(())
        }
        fn linearize(
            &mut self,
            x: &[f64],
            l: f64,
            r: &mut [f64],
            mut jx: MatMut<'_, f64>,
            jl: &mut [f64],
        ) -> Result<(), ProblemError> {
            self.residual(x, l, r)?;
            jx[(0, 0)] = 2.0 * x[0];
            jl[0] = 2.0 * l;
            Ok(())
        }
    }

    /// The central difference is exact on the circle's residual, quadratic in
    /// lambda, up to round-off (~1e-9 here); a forward difference would be off by
    /// `h = 1.6e-7`.
    #[test]
    fn parameter_derivative_is_central() {
        let (x, lambda) = (0.8, 0.6);
        let (mut jl, mut scratch) = ([0.0], [0.0]);
        parameter_derivative(&mut Circle, &[x], lambda, &mut jl, &mut scratch).unwrap();
        assert!((jl[0] - 2.0 * lambda).abs() < 1e-8, "{}", jl[0]);
    }

    #[test]
    fn follows_a_circle_through_both_folds() {
        let settings = Settings {
            max_step: 0.1,
            ..Settings::default()
        };
        let mut tr = Tracker::start(Circle, settings, &[1.01], 0.0, &[0.0, 1.0]).unwrap();
        assert!((tr.current().x[0] - 1.0).abs() < 1e-12);
        let mut arclength = 0.0;
        let mut sign_changes = 0;
        let mut last = tr.current().dlambda();
        while arclength < 2.0 * std::f64::consts::PI {
            let p = tr.step().unwrap();
            arclength += p.step;
            let r = p.x[0].hypot(p.lambda);
            assert!((r - 1.0).abs() < 1e-10);
            if p.dlambda() * last < 0.0 {
                sign_changes += 1;
            }
            last = p.dlambda();
        }
        assert_eq!(sign_changes, 2, "passes both folds");
    }
}
