//! The driver on a toy problem with a toy event: how a new problem and a new
//! event are put on it.
//!
//! The curve `R(x, lambda) = x^3 - x - lambda = 0` has folds at `x = -+1/sqrt(3)`,
//! `lambda = +-2/(3 sqrt 3)`, and crosses `x = 0` at `lambda = 0`. Followed from
//! `x = -1.5` towards increasing `lambda`, it meets the first fold, the crossing,
//! the second fold, and leaves the range `[-2, 2]`.

use faer::MatMut;

use super::*;
use crate::arclength::ProblemError;

/// (a) A new problem: its residual and linearization (`arclength::Problem`) ...
struct Cubic;

impl Problem for Cubic {
    fn dim(&self) -> usize {
        1
    }
    fn residual(&mut self, x: &[f64], l: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        r[0] = x[0].powi(3) - x[0] - l;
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
        jx[(0, 0)] = 3.0 * x[0] * x[0] - 1.0;
        jl[0] = -1.0;
        Ok(())
    }
}

/// ... and its branch: what a point is evaluated to and what an event records.
struct CubicBranch;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Found {
    Fold { lambda: f64, x: f64 },
    Zero { lambda: f64, x: f64 },
}

impl Branch for CubicBranch {
    type Problem = Cubic;
    type Value = f64;
    type Found = Found;
    fn evaluate(&mut self, _: &mut Cubic, p: &Point) -> Result<f64, ProblemError> {
        Ok(p.x[0])
    }
}

fn record_fold(
    at: &mut Candidate<'_, CubicBranch>,
    _: f64,
    _: &Step<'_, f64>,
) -> Result<Found, LocateError> {
    let p = at.point();
    Ok(Found::Fold {
        lambda: p.lambda,
        x: p.x[0],
    })
}

/// (b) A new event: `x` changes sign (a continuous test function).
struct Zero;

impl Event<CubicBranch> for Zero {
    fn detect(&self, step: &Step<'_, f64>) -> Option<f64> {
        (step.before_value * step.after_value < 0.0).then_some(*step.before_value)
    }
    fn test(&self, at: &mut Candidate<'_, CubicBranch>) -> Result<f64, LocateError> {
        Ok(*at.value()?)
    }
    fn record(
        &self,
        at: &mut Candidate<'_, CubicBranch>,
        _: f64,
        _: &Step<'_, f64>,
    ) -> Result<Found, LocateError> {
        Ok(Found::Zero {
            lambda: at.point().lambda,
            x: *at.value()?,
        })
    }
}

#[test]
fn a_toy_problem_with_a_toy_event_finds_both_folds_and_the_zero() {
    let limits = Limits {
        lambda_min: -2.0,
        lambda_max: 2.0,
        max_points: 1000,
        lambda_tolerance: 1e-12,
    };
    let settings = Settings {
        max_step: 0.1,
        ..Settings::default()
    };
    let x0 = -1.5;
    let start = Start {
        x: &[x0 + 0.01],
        lambda: x0 * x0 * x0 - x0,
        direction: &[0.0, 1.0],
    };
    let mut heard = Vec::new();
    let mut observer = |p: &Progress| heard.push((p.points, p.lambda));
    let fold = Fold(record_fold);
    let run = follow(
        &mut CubicBranch,
        Cubic,
        start,
        settings,
        &limits,
        &[&fold, &Zero],
        &mut observer,
    )
    .unwrap();

    let lambda_end = match run.end {
        BranchEnd::ParameterRange { lambda } => lambda,
        ref other => panic!("{other:?}"),
    };
    assert!(lambda_end > 2.0);
    let (xf, lf) = (1.0 / 3.0_f64.sqrt(), 2.0 / (3.0 * 3.0_f64.sqrt()));
    assert_eq!(run.found.len(), 3, "{:?}", run.found);
    let close = |a: f64, b: f64, tol: f64| (a - b).abs() < tol;
    match run.found[..] {
        [Found::Fold { lambda: l1, x: x1 }, Found::Zero { lambda: l0, x: z }, Found::Fold { lambda: l2, x: x2 }] =>
        {
            // Folds located on dlambda/ds: lambda to its tolerance, x (where lambda
            // is quadratic in x) to about its square root.
            assert!(close(l1, lf, 1e-11) && close(x1, -xf, 1e-5), "{l1} {x1}");
            assert!(close(l2, -lf, 1e-11) && close(x2, xf, 1e-5), "{l2} {x2}");
            assert!(close(l0, 0.0, 1e-11) && close(z, 0.0, 1e-11), "{l0} {z}");
        }
        ref other => panic!("{other:?}"),
    }
    // The observer heard every point, the start first and the last one last.
    assert_eq!(heard.len(), run.points.len());
    assert_eq!(heard.first().map(|h| h.0), Some(1));
    assert_eq!(heard.last(), Some(&(run.points.len(), lambda_end)));
}
