//! Time integration of first-order vector fields
//! ([`VectorField`](crate::vector_field::VectorField)): [`Dopri5`], the adaptive
//! Dormand–Prince 5(4) with error control and dense output, for accuracy set by
//! tolerances and for sampling at prescribed times (Poincaré and stroboscopic
//! maps) without constraining the steps. It integrates the monodromy matrix of a
//! harmonic-balance orbit ([`crate::floquet::orbit_multipliers`]), forced motions
//! and their Lyapunov tangent vectors ([`crate::forced`]).
//!
//! The work buffers ([`Dopri5Work`]) are allocated by the caller once, so that
//! integration loops never allocate.

mod dopri5;
mod error;
#[cfg(test)]
mod test_fields;

pub use dopri5::{Dopri5, Dopri5Work, Stats};
pub use error::IntegrateError;
