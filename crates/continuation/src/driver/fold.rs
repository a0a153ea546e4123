//! The fold (limit point in the parameter), an event of every branch: the
//! parameter component of the unit tangent, `dlambda/ds`, changes sign. It is
//! located on the tangent alone; only the record may evaluate the point.

use super::{Branch, Candidate, Event, LocateError, Step};

/// How a branch records a located fold: from the point (evaluated on demand),
/// the test there (`dlambda/ds`, ~0) and the step it lies in.
pub type RecordFold<B> = fn(
    &mut Candidate<'_, B>,
    f64,
    &Step<'_, <B as Branch>::Value>,
) -> Result<<B as Branch>::Found, LocateError>;

/// The fold event of a branch of `B`, recorded by its function.
pub struct Fold<B: Branch>(pub RecordFold<B>);

impl<B: Branch> Event<B> for Fold<B> {
    fn detect(&self, step: &Step<'_, B::Value>) -> Option<f64> {
        step.folded().then(|| step.before.dlambda())
    }

    fn test(&self, at: &mut Candidate<'_, B>) -> Result<f64, LocateError> {
        Ok(at.point().dlambda())
    }

    fn record(
        &self,
        at: &mut Candidate<'_, B>,
        test: f64,
        step: &Step<'_, B::Value>,
    ) -> Result<B::Found, LocateError> {
        (self.0)(at, test, step)
    }
}
