//! Verification of the continuation against independent answers: closed-form
//! cycles and multipliers, and direct time integration.

mod convergence;
mod duffing;
mod fold_crossing;
mod hopf;
mod koopman_hill;
mod level_event;
mod period_doubling;
mod problems;
