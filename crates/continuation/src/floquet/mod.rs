//! Floquet analysis of periodic solutions: multipliers from the monodromy matrix
//! (time integration of the variational equations) or from Hill's method (the
//! harmonic-balance Jacobian), and their reading: stability, the accuracy norm,
//! and the kind of unit-circle crossing.

mod expm;
mod hill;
mod koopman_hill;
mod memo;
mod multipliers;
mod orbit;
mod stages;

pub use hill::{hill_multipliers, HillError};
pub use koopman_hill::KoopmanHillError;
pub(crate) use koopman_hill::Projection;
pub(crate) use memo::FloquetMemo;
pub use multipliers::{Crossing, Multipliers, Signature};
pub use orbit::collocated_multipliers;
pub(crate) use orbit::orbit_multipliers;
