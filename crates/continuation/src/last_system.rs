//! The system a [`SystemFamily`] built at the parameter of a problem's last
//! residual or linearization, kept for the next one: a model's system can cost
//! far more than its use (the joint's solves its fixed point), and a corrector
//! asks for nearby parameters again and again, where the kept one is set in
//! place. An equilibrium corrector's last linearization (for the tangent) is at
//! the point the branch then evaluates, which so builds no system of its own; a
//! cycle's tangent comes from the last Newton iterate, one parameter before,
//! and its evaluation updates the system once.

use crate::arclength::ProblemError;
use crate::family::SystemFamily;
use crate::polynomial::PolynomialSystem;

/// The last system built, with its parameter.
#[derive(Debug, Default)]
pub(crate) struct LastSystem(Option<(f64, PolynomialSystem)>);

impl LastSystem {
    /// The system of `family` at `lambda`: the kept one if it is at exactly this
    /// parameter, else the kept one updated in place
    /// ([`SystemFamily::update_system`]), else a new one. Give it back with
    /// [`LastSystem::keep`].
    pub(crate) fn take<F: SystemFamily + ?Sized>(
        &mut self,
        family: &F,
        lambda: f64,
    ) -> Result<PolynomialSystem, ProblemError> {
        match self.0.take() {
            Some((at, sys)) if at.to_bits() == lambda.to_bits() => Ok(sys),
            Some((_, mut sys)) => {
                family.update_system(lambda, &mut sys)?;
                Ok(sys)
            }
            None => Ok(family.system(lambda)?),
        }
    }

    /// The [`SystemFamily::statics`] of `family` at `lambda`: the kept one if it
    /// is at exactly this parameter, else the kept one updated in place
    /// ([`SystemFamily::update_statics`]), else a new one; a cache holds one kind
    /// of system. Give it back with [`LastSystem::keep`].
    pub(crate) fn take_statics<F: SystemFamily + ?Sized>(
        &mut self,
        family: &F,
        lambda: f64,
    ) -> Result<PolynomialSystem, ProblemError> {
        match self.0.take() {
            Some((at, sys)) if at.to_bits() == lambda.to_bits() => Ok(sys),
            Some((_, mut sys)) => {
                family.update_statics(lambda, &mut sys)?;
                Ok(sys)
            }
            None => Ok(family.statics(lambda)?),
        }
    }

    /// Keeps `sys`, the system at `lambda`.
    pub(crate) fn keep(&mut self, lambda: f64, sys: PolynomialSystem) {
        self.0 = Some((lambda, sys));
    }
}
