//! The steady motion of a periodically forced system, and what kind it is.
//!
//! A weakly forced self-excited system (the traveling joint under eccentricity
//! forcing, Section 5 of Ravve et al. 1997) can settle on a periodic response of
//! one or several forcing periods, on a torus (quasiperiodic motion), or on a
//! strange attractor. This module takes such a system as a
//! [`VectorField`](crate::vector_field::VectorField) and provides:
//!
//! - [`simulate`]: a time-domain run with a discarded transient, sampled on a
//!   uniform grid whose every `samples_per_period`-th point is stroboscopic;
//! - [`stroboscopic`] and [`plane_crossings`]: Poincaré sections, at the forcing
//!   period or where a coordinate crosses a level;
//! - [`power_spectrum`]: the Hann-windowed one-sided power spectral density and its
//!   dominant peaks;
//! - [`lyapunov_exponents`]: the largest (or several) Lyapunov exponents by
//!   Benettin's renormalization of tangent vectors, with the running estimate and
//!   a block error;
//! - [`classify`]: period-k by recurrence of the stroboscopic points once they
//!   have settled ([`Settling`]), quasiperiodic by a closed invariant curve with a
//!   rotation number, chaotic by a positive largest exponent;
//! - [`analyse`]: all of it for one steady motion, with a fixed transient or one
//!   extended in blocks until the verdict holds ([`Extension`]).
//!
//! Forced periodic responses are continued in a parameter by the harmonic balance
//! of [`crate::periodic`]; [`Trajectory::fourier_coefficients`] turns a simulated
//! steady state into the starting coefficients.

mod analysis;
mod error;
mod lyapunov;
mod motion_kind;
mod poincare;
mod spectrum;
#[cfg(test)]
mod test_systems;
mod trajectory;

pub use analysis::{analyse, Analysis, AnalysisSettings, Extension};
pub use error::ForcedError;
pub use lyapunov::{lyapunov_exponents, Lyapunov, LyapunovSettings};
pub use motion_kind::{
    classify, recurrence_period, rotation_number, settling, Classification, ClassifySettings,
    MotionKind, Recurrence, Rotation, Settling,
};
pub use poincare::{plane_crossings, stroboscopic, Plane, Section};
pub use spectrum::{power_spectrum, Peak, Spectrum};
pub use trajectory::{cycle_state, simulate, RunSettings, Trajectory};
