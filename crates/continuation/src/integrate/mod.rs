//! Time integration of first-order vector fields
//! ([`VectorField`](crate::vector_field::VectorField)): [`Dopri5`], the adaptive
//! Dormand–Prince 5(4) with error control and dense output, for accuracy set by
//! tolerances and for sampling at prescribed times (Poincaré and stroboscopic
//! maps) without constraining the steps. It integrates the monodromy matrix of a
//! harmonic-balance orbit ([`crate::floquet::orbit_multipliers`]), forced motions
//! and their Lyapunov tangent vectors ([`crate::forced`]).
//!
//! [`GaussLegendre`], fixed-step collocation of order 6 with the step count
//! chosen by step doubling, integrates the same monodromy matrix more cheaply:
//! the variational equation is linear and second order, which it exploits.
//!
//! The work buffers ([`Dopri5Work`]) are allocated by the caller once, so that
//! integration loops never allocate.

mod dopri5;
mod error;
mod gauss;
#[cfg(test)]
mod test_fields;

pub use dopri5::{Dopri5, Dopri5Work, Stats};
pub use error::IntegrateError;
pub use gauss::{GaussLegendre, LinearSecondOrder, Transition};
