//! Maps in a plane of two parameters: every boundary curve that crosses a window
//! (Hopf curves of the fixed point, fold-of-cycles, torus and period-doubling
//! curves of cycles),
//! traced from the special points of a few 1-D studies (the seed lines) on the
//! one branch driver, with their crossings of given lines, their
//! codimension-two points (Bautin, Bogdanov-Takens, zero-Hopf, cusps), their
//! turns, and their ends (the window's edge, closure, a fold curve shrinking
//! onto a Hopf curve); and the regions of the window between them ([`Raster`]),
//! in cells fine enough for the narrowest band between them ([`Resolution`]).
//!
//! Model-agnostic: the model is a [`crate::codim2::TwoParameterFamily`] in two
//! forms ([`Plane`]), the seeds the special points of the caller's 1-D studies.

mod atlas;
mod boundary;
mod curves;
#[cfg(test)]
mod fixtures;
mod raster;
mod resolution;
mod seeds;
mod trace;
mod walls;
mod window;

pub use atlas::{trace_boundaries, Atlas, AtlasSettings, Plane, SeedFailure};
pub use boundary::{
    Boundary, BoundaryKind, BoundaryPoint, Codim2Kind, Codim2Point, Crossing, CurveEnd, Measure,
};
pub use raster::Raster;
pub use resolution::{Channel, Resolution};
pub use seeds::{FoldSeed, SeedLine};
pub use trace::{TraceError, TraceSettings};
pub use window::Window;
