//! The system a [`SystemFamily`] built at the parameter of a problem's last
//! residual or linearization. A corrector's last linearization (for the tangent)
//! is at the point the branch then evaluates, which so builds no system of its
//! own; a model's system can cost far more than its use (the joint's solves its
//! fixed point).

use crate::arclength::ProblemError;
use crate::family::{FamilyError, SystemFamily};
use crate::polynomial::PolynomialSystem;

/// The last system built, with its parameter.
#[derive(Debug, Default)]
pub(crate) struct LastSystem(Option<(f64, PolynomialSystem)>);

impl LastSystem {
    /// The system of `family` at `lambda`: the kept one if it is at exactly this
    /// parameter, else a new one. Give it back with [`LastSystem::keep`].
    pub(crate) fn take<F: SystemFamily + ?Sized>(
        &mut self,
        family: &F,
        lambda: f64,
    ) -> Result<PolynomialSystem, ProblemError> {
        self.take_with(lambda, |l| family.system(l))
    }

    /// [`LastSystem::take`] with `build` in place of the family's `system`
    /// (e.g. its [`SystemFamily::statics`]); a cache holds one kind of system.
    pub(crate) fn take_with(
        &mut self,
        lambda: f64,
        build: impl FnOnce(f64) -> Result<PolynomialSystem, FamilyError>,
    ) -> Result<PolynomialSystem, ProblemError> {
        match self.0.take() {
            Some((at, sys)) if at.to_bits() == lambda.to_bits() => Ok(sys),
            _ => Ok(build(lambda)?),
        }
    }

    /// Keeps `sys`, the system at `lambda`.
    pub(crate) fn keep(&mut self, lambda: f64, sys: PolynomialSystem) {
        self.0 = Some((lambda, sys));
    }
}
