//! One-parameter families of polynomial systems: what a model hands the
//! continuation so that a branch can be followed in any of its parameters.

use thiserror::Error;

use crate::polynomial::PolynomialSystem;

/// The model could not be evaluated at a parameter value (for example no unique
/// fixed point there). The message is the model's own.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("the model cannot be evaluated at parameter {lambda}: {message}")]
pub struct FamilyError {
    /// The parameter value.
    pub lambda: f64,
    /// The model's reason.
    pub message: String,
}

/// A polynomial system depending on one continuation parameter `lambda`.
pub trait SystemFamily: Sync {
    /// The system at `lambda`.
    fn system(&self, lambda: f64) -> Result<PolynomialSystem, FamilyError>;

    /// A system at `lambda` whose static part (the stiffness `K`, the nonlinear
    /// terms and the load `f0`) is that of [`SystemFamily::system`], bit for bit;
    /// its mass and damping may be anything (e.g. a
    /// [`PolynomialSystem::statics`]). The equilibrium corrector's residuals and
    /// tangent stiffness use nothing else, and build some twelve systems a point:
    /// a model whose damping costs far more than its statics (the joint's depends
    /// on its fixed point) builds a cheaper one here. By default the whole system.
    fn statics(&self, lambda: f64) -> Result<PolynomialSystem, FamilyError> {
        self.system(lambda)
    }

    /// Turns `sys`, a system of [`SystemFamily::statics`] at another parameter,
    /// into the statics at `lambda`: the same system as `statics(lambda)` in its
    /// static part, bit for bit. A model whose statics change with the parameter
    /// in numbers only sets them in place
    /// ([`PolynomialSystem::set_statics`]) and saves the allocations of a new
    /// system at each of the corrector's parameter values. By default a new one.
    fn update_statics(&self, lambda: f64, sys: &mut PolynomialSystem) -> Result<(), FamilyError> {
        *sys = self.statics(lambda)?;
        Ok(())
    }

    /// Turns `sys`, a system of this family at another parameter (or of its
    /// [`SystemFamily::statics`]), into `system(lambda)`, bit for bit. A model
    /// whose system changes with the parameter in numbers only, its mass
    /// aside, sets them in place ([`PolynomialSystem::set_statics`],
    /// [`PolynomialSystem::set_dynamics`]) and saves building a system, and
    /// inverting its mass, at each parameter value a cycle corrector
    /// evaluates. By default a new one. On an error `sys` may be left half
    /// set: the caller drops it.
    fn update_system(&self, lambda: f64, sys: &mut PolynomialSystem) -> Result<(), FamilyError> {
        *sys = self.system(lambda)?;
        Ok(())
    }
}

impl<F: Fn(f64) -> Result<PolynomialSystem, FamilyError> + Sync> SystemFamily for F {
    fn system(&self, lambda: f64) -> Result<PolynomialSystem, FamilyError> {
        self(lambda)
    }
}
