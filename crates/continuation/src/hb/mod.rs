//! Harmonic balance: periodic solutions as truncated Fourier series, eq. (53) of
//! Ravve et al. (1997), `u_i(t) = d_i + sum_j (a_ij cos j w t + b_ij sin j w t)`.
//!
//! The residual of a [`crate::polynomial::PolynomialSystem`] is balanced harmonic
//! by harmonic; linear terms analytically, polynomial terms by alternating
//! frequency-time (AFT) with enough samples to be exact for the system's degree.
//! The unknowns are scaled by a fixed amplitude so that solutions of 1e-5 and of 1
//! condition the Newton solve alike.

mod aft;
mod balance;
mod layout;
mod phases;

pub use balance::HarmonicBalance;
pub use layout::{Layout, Part};
pub(crate) use phases::basis;
