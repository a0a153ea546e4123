//! Events of a branch: special points (Hopf, folds, multiplier crossings) that
//! lie between two accepted points, each with a test function that vanishes or
//! changes sign there, and how the located point is recorded.
//!
//! An event is continuous (its test is a smooth function of the point, e.g.
//! `dlambda/ds` at a fold) or discrete (a count changes, e.g. the number of
//! multipliers outside the unit circle; then the test is the distance of the
//! crossing multiplier from the circle). Either way [`Event::detect`] says from the
//! two ends of a step whether the event lies within it, and the one bisection of
//! [`crate::locate`] finds the zero of [`Event::test`].

use thiserror::Error;

use super::Branch;
use crate::arclength::{Point, ProblemError, StepFailure};

/// One accepted step of a branch: its two ends, corrected and evaluated.
pub struct Step<'a, V> {
    /// The point the step started from.
    pub before: &'a Point,
    /// The point it reached.
    pub after: &'a Point,
    /// The evaluation of `before`.
    pub before_value: &'a V,
    /// The evaluation of `after`.
    pub after_value: &'a V,
    /// The index of `before` on the branch.
    pub index: usize,
}

impl<V> Step<'_, V> {
    /// Whether the parameter turned within the step (`dlambda/ds` changed sign):
    /// a fold lies in it.
    pub fn folded(&self) -> bool {
        self.before.dlambda() * self.after.dlambda() < 0.0
    }
}

/// A corrected point inside a step, evaluated only when an event asks for it
/// (a fold is located on the tangent alone; a multiplier crossing needs the
/// Floquet analysis of every probe).
pub struct Candidate<'a, B: Branch> {
    point: Point,
    value: Option<B::Value>,
    branch: &'a mut B,
    problem: &'a mut B::Problem,
}

impl<'a, B: Branch> Candidate<'a, B> {
    pub(crate) fn new(
        point: Point,
        value: Option<B::Value>,
        branch: &'a mut B,
        problem: &'a mut B::Problem,
    ) -> Self {
        Self {
            point,
            value,
            branch,
            problem,
        }
    }

    /// The corrected point with its tangent.
    pub fn point(&self) -> &Point {
        &self.point
    }

    /// The branch it belongs to.
    pub fn branch(&self) -> &B {
        self.branch
    }

    /// Its evaluation (computed on the first call).
    pub fn value(&mut self) -> Result<&B::Value, ProblemError> {
        if self.value.is_none() {
            self.value = Some(self.branch.evaluate(self.problem, &self.point)?);
        }
        Ok(self.value.as_ref().expect("evaluated above"))
    }

    pub(crate) fn into_parts(self) -> (Point, Option<B::Value>) {
        (self.point, self.value)
    }
}

/// Why an event detected in a step could not be located or recorded (the event
/// is then left out; the branch goes on).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LocateError {
    /// A probe inside the step did not converge.
    #[error(transparent)]
    Corrector(#[from] StepFailure),
    /// A probe could not be evaluated.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// The quantity the event follows is absent at a probe (e.g. no complex pair
    /// at a located Hopf point).
    #[error("{0} is absent at the located point")]
    Lost(&'static str),
}

/// A special point of a branch of `B`: a test function, and the record of where
/// it vanishes.
pub trait Event<B: Branch> {
    /// Whether the event lies within `step`; if so, the test function at its
    /// start (`step.before`), whose sign differs from that at the end.
    fn detect(&self, step: &Step<'_, B::Value>) -> Option<f64>;

    /// The test function at a corrected point of the step.
    fn test(&self, at: &mut Candidate<'_, B>) -> Result<f64, LocateError>;

    /// The record of the event at the located point `at`, whose test is `test`.
    fn record(
        &self,
        at: &mut Candidate<'_, B>,
        test: f64,
        step: &Step<'_, B::Value>,
    ) -> Result<B::Found, LocateError>;
}
