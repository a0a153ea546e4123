//! Two-parameter (codimension-two) numerics: the first Lyapunov coefficient of a
//! Hopf point, and curves of Hopf points followed in two parameters, with the test
//! functions of the codimension-two points met along them (Bautin, Bogdanov-Takens,
//! zero-Hopf) and of the curve's turning points in either parameter; and curves
//! of folds of harmonic-balance cycles, with the test functions of their cusps
//! (the fold's quadratic normal-form coefficient) and of their ends at Bautin
//! points (zero amplitude); and curves of torus (Neimark-Sacker) points of
//! harmonic-balance cycles, on Hill's pencil; and curves of period doublings
//! of harmonic-balance cycles, on the period-doubled problem's odd harmonics.
//!
//! The curves are [`crate::arclength::Problem`]s: the first parameter is the
//! tracked one, the second is an unknown, so a curve turns freely in both.
//! Kuznetsov, *Elements of Applied Bifurcation Theory* (3rd ed., sections 3.5, 5.4,
//! 10.2 and 10.3), is the reference for the formulas and their conventions.

mod cycle_fold_curve;
mod error;
mod expansion;
mod hopf_curve;
mod lyapunov;
mod numeric;
mod period_doubling_curve;
mod torus_curve;

pub use cycle_fold_curve::{CycleFoldCurve, CycleFoldPoint, CycleFoldTests};
pub use error::Codim2Error;
pub use expansion::{LocalExpansion, PolynomialExpansion};
pub use hopf_curve::{HopfCurve, HopfCurvePoint, HopfCurveTests};
pub use lyapunov::{first_lyapunov_coefficient, lyapunov_of_expansion, FirstLyapunov};
pub use period_doubling_curve::{PeriodDoublingCurve, PeriodDoublingPoint};
pub use torus_curve::{TorusCurve, TorusPoint};

use crate::family::FamilyError;
use crate::polynomial::PolynomialSystem;

/// A polynomial system depending on two parameters `(first, second)`: what a model
/// hands the continuation so that a boundary can be followed in a plane.
pub trait TwoParameterFamily: Sync {
    /// The system at `(first, second)`.
    fn system(&self, first: f64, second: f64) -> Result<PolynomialSystem, FamilyError>;
}

impl<F: Fn(f64, f64) -> Result<PolynomialSystem, FamilyError> + Sync> TwoParameterFamily for F {
    fn system(&self, first: f64, second: f64) -> Result<PolynomialSystem, FamilyError> {
        self(first, second)
    }
}
