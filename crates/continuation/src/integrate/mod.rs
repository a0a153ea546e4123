//! Time integration of first-order vector fields
//! ([`VectorField`](crate::vector_field::VectorField)), by two adaptive embedded
//! Runge–Kutta pairs sharing one step loop (`adaptive`):
//!
//! - [`Dopri5`], Dormand–Prince 5(4) with error control and dense output, for
//!   accuracy set by tolerances and for sampling at prescribed times (Poincaré
//!   and stroboscopic maps) without constraining the steps. It integrates forced
//!   motions and their Lyapunov tangent vectors ([`crate::forced`]).
//! - [`Dop853`], Dormand–Prince 8(5,3) without dense output: the monodromy
//!   matrix of a harmonic-balance orbit (the default
//!   [`crate::periodic::FloquetMethod::Monodromy`]), where its eighth order
//!   takes half of DOPRI5's evaluations for the same accuracy. It also runs in
//!   equal steps without step control, reporting the worst step's error
//!   norm ([`Dop853::integrate_equal`]), which the monodromy uses.
//!
//! [`GaussLegendre`], fixed-step collocation of order 6 with the step count
//! chosen by step doubling, integrates the same monodromy matrix: the
//! variational equation is linear and second order, which it exploits.
//!
//! The work buffers ([`Dopri5Work`], [`Dop853Work`]) are allocated by the caller
//! once, so that integration loops never allocate.

mod adaptive;
mod dop853;
mod dopri5;
mod error;
mod gauss;
#[cfg(test)]
pub(crate) mod test_fields;

pub use adaptive::{Adaptive, Stats};
pub use dop853::{Dop853, Dop853Work, DormandPrince853};
pub use dopri5::{Dopri5, Dopri5Work, DormandPrince54};
pub use error::IntegrateError;
pub use gauss::{GaussLegendre, LinearSecondOrder, Transition};
