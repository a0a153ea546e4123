//! One task of a forced map: the forced motion on a grid of eps and/or Omega,
//! each grid point run from each start independently (no state carried from a
//! neighbour, so a point's result does not depend on the order or the thread
//! count), read as its kind, period or rotation number and largest Lyapunov
//! exponent; with the last stroboscopic points, a bifurcation diagram. With
//! `nearby_starts`, each point is also run from a few starts next to its own, the
//! j-th with Omega moved by j ulps, and the set of their verdicts says whether the
//! verdict depends on the start (transient chaos that settles at a time set by the
//! last bits of the start and the parameters).

use continuation::forced::{Classification, MotionKind, Section};
use joint_model::family::Parameter;
use joint_model::stability_map::linspace;
use joint_model::NormalizedParams;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::forced::{analyse_from, field, system};
use super::forced_start::{initial_state, InitialState};
use super::listener::{Listener, Prefixed};
use super::Failure;
use crate::job::forced::{nearby_offset, Axis, Forced, Grid};

/// What is kept of one grid point's run.
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    /// The kind and its evidence, with the largest exponent and its error.
    pub classification: Classification,
    /// The size of the motion (largest range of a coordinate over the record).
    pub size: f64,
    /// Integrator steps of the run and the exponents.
    pub steps: usize,
    /// The last `section_points` stroboscopic points.
    pub section: Section,
    /// The index of the first of them among the record's stroboscopic points
    /// (0 at the end of the transient).
    pub section_first: usize,
    /// Forcing periods integrated before the record.
    pub transient_periods: usize,
    /// Whether an automatic transient reached its cap before the verdict held.
    pub capped: bool,
    /// The verdicts from the nearby starts, in order (`None`: the run failed).
    pub nearby: Vec<Option<MotionKind>>,
}

/// One grid point from one start.
#[derive(Debug, Clone, PartialEq)]
pub struct MapPoint {
    pub eps: f64,
    pub omega: f64,
    /// The index of the start in `[[forced.start]]`.
    pub start: usize,
    pub reading: Result<Reading, Failure>,
}

/// The map of one task: grid points in order (eps outer, omega inner, start
/// innermost).
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedMapStudy {
    /// The initial state of each start (computed once per task: the grid does not
    /// change the unforced system), or why it could not be found.
    pub initial: Vec<Result<InitialState, Failure>>,
    pub points: Vec<MapPoint>,
}

/// The values of an axis, or the model's value when the grid has no such axis.
fn values(axis: Option<Axis>, model: f64) -> Vec<f64> {
    axis.map_or_else(
        || vec![model],
        |a| linspace(a.range[0], a.range[1], a.count),
    )
}

/// The grid points of `grid` around `params`: `(eps, omega)`, eps outer.
pub fn grid_points(params: &NormalizedParams, grid: &Grid) -> Vec<(f64, f64)> {
    let omegas = values(grid.omega, params.omega);
    values(grid.eps, params.eps)
        .into_iter()
        .flat_map(|e| omegas.iter().map(move |&w| (e, w)))
        .collect()
}

fn read(
    params: &NormalizedParams,
    x0: &[f64],
    forced: &Forced,
    section_points: usize,
) -> Result<Reading, Failure> {
    let system = system(params)?;
    let field = field(&system)?;
    let a = analyse_from(&field, params, x0, forced)?;
    let nearby = (1..=forced.nearby_starts)
        .map(|j| {
            // The j-th nearby run also moves Omega by j ulps (transient chaos
            // settles at a time set by the last bits of the parameters).
            let moved =
                Parameter::Omega.set(*params, f64::from_bits(params.omega.to_bits() + j as u64));
            let system = super::forced::system(&moved).ok()?;
            let field = super::forced::field(&system).ok()?;
            analyse_from(&field, &moved, &nearby_offset(x0, params.ro, j), forced)
                .ok()
                .map(|n| n.classification.kind)
        })
        .collect();
    let s = &a.section;
    let first = s.len().saturating_sub(section_points);
    Ok(Reading {
        classification: a.classification,
        size: a.trajectory.size(),
        steps: a.trajectory.stats.steps + a.lyapunov.stats.steps,
        section: Section {
            dim: s.dim,
            times: s.times[first..].to_vec(),
            states: s.states[first * s.dim..].to_vec(),
        },
        section_first: first,
        transient_periods: a.transient_periods,
        capped: a.capped,
        nearby,
    })
}

/// Runs the map of one task (grid points in parallel on the current rayon pool,
/// collected in order).
pub fn run(
    params: NormalizedParams,
    forced: &Forced,
    grid: &Grid,
    stage: &dyn Listener,
) -> ForcedMapStudy {
    let initial: Vec<Result<InitialState, Failure>> = forced
        .start
        .iter()
        .enumerate()
        .map(|(i, s)| {
            initial_state(params, s, &Prefixed::new(stage, format!("start {i}: ")))
                .map_err(|f| Failure::new(format!("start {i}: {}", f.stage), f.message))
        })
        .collect();
    let cases: Vec<(f64, f64, usize)> = grid_points(&params, grid)
        .into_iter()
        .flat_map(|(e, w)| (0..forced.start.len()).map(move |s| (e, w, s)))
        .collect();
    stage.stage(&format!("{} runs", cases.len()));
    let done = AtomicUsize::new(0);
    let points = cases
        .par_iter()
        .map(|&(eps, omega, start)| {
            let at = Parameter::Omega.set(Parameter::Eps.set(params, eps), omega);
            let reading = match &initial[start] {
                Ok(x0) => read(&at, &x0.state, forced, grid.section_points).map_err(|f| {
                    Failure::new(
                        format!("eps = {eps}, omega = {omega}, start {start}: {}", f.stage),
                        f.message,
                    )
                }),
                Err(f) => Err(f.clone()),
            };
            let point = MapPoint {
                eps,
                omega,
                start,
                reading,
            };
            let finished = done.fetch_add(1, Ordering::Relaxed) + 1;
            stage.work(finished, cases.len(), "grid points");
            point
        })
        .collect();
    ForcedMapStudy { initial, points }
}
