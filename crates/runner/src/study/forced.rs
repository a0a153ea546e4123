//! One task of a forced job (docs/model.md section 6, the paper's Section 5): the
//! relative system (32) under its eccentricity forcing eps cos(Omega t), run from
//! each start through a transient and a record, then read: the stroboscopic
//! section, an optional plane section, the power spectra of u1 and u2 with their
//! dominant peaks, the largest Lyapunov exponent(s) with their convergence, and the
//! kind of motion (`continuation::forced`).

use continuation::forced::{
    analyse, plane_crossings, power_spectrum, Analysis, AnalysisSettings, ClassifySettings,
    Extension, ForcedError, LyapunovSettings, Peak, Plane, RunSettings, Section, Spectrum,
    Trajectory,
};
use continuation::integrate::Stats;
use continuation::polynomial::{FirstOrder, PolynomialSystem};
use joint_model::forced::{forcing_period, integrator};
use joint_model::NormalizedParams;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::forced_start::{initial_state, InitialState};
use super::listener::{Listener, Prefixed};
use super::Failure;
use crate::job::forced::{Direction, Forced, TransientChoice, AUTO_FIRST_TRANSIENT};

/// The reading of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedRun {
    /// Where it started.
    pub initial: InitialState,
    /// The record, stroboscopic section, exponents and kind.
    pub analysis: Analysis,
    /// The plane section of `[forced.section]`, if asked for.
    pub crossings: Option<Section>,
    /// The forcing frequency Omega.
    pub forcing: f64,
    /// The spectra of u1 and u2, up to `max_ratio` times Omega.
    pub spectra: Vec<Spectrum>,
    /// The dominant peaks of u1 and u2, strongest first.
    pub peaks: Vec<Vec<Peak>>,
}

/// Everything computed for one task of a forced job: one run per start.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedStudy {
    /// The runs, in the order of `[[forced.start]]`.
    pub runs: Vec<Result<ForcedRun, Failure>>,
}

/// The continuation crate's settings for `forced` at `params`: the absolute
/// tolerance scaled by ro (`joint_model::forced::integrator`), one
/// renormalization per forcing period, invariant curves ordered in (u1, u1'),
/// and an automatic transient's first block and cap.
fn analysis_settings(params: &NormalizedParams, forced: &Forced) -> AnalysisSettings {
    let integrator = integrator(params, forced.rtol, forced.max_steps);
    let c = forced.classify;
    let l = forced.lyapunov;
    let (transient_periods, extend) = match forced.transient_periods {
        TransientChoice::Fixed(n) => (n, None),
        TransientChoice::Auto => (
            AUTO_FIRST_TRANSIENT,
            forced
                .max_transient_periods
                .map(|max_transient_periods| Extension {
                    max_transient_periods,
                }),
        ),
    };
    AnalysisSettings {
        extend,
        run: RunSettings {
            integrator,
            transient_periods,
            periods: forced.periods,
            samples_per_period: forced.samples_per_period,
        },
        lyapunov: LyapunovSettings {
            integrator,
            exponents: l.exponents,
            interval: forcing_period(params),
            settle: l.settle,
            renormalizations: l.renormalizations,
            blocks: l.blocks,
        },
        classify: ClassifySettings {
            max_period: c.max_period,
            recurrence_tolerance: c.recurrence_tolerance,
            max_curves: c.max_curves,
            max_order_defects: c.max_order_defects,
            plane: [0, 2],
            significance: c.significance,
            zero_exponent: c.zero_exponent,
        },
    }
}

/// The relative system (32) of `params` with its forcing.
pub fn system(params: &NormalizedParams) -> Result<PolynomialSystem, Failure> {
    joint_model::motion::relative(params).map_err(|e| Failure::new("model", e.to_string()))
}

/// The first-order form of `system`.
pub fn field(system: &PolynomialSystem) -> Result<FirstOrder<'_>, Failure> {
    system
        .first_order()
        .ok_or_else(|| Failure::new("model", "the mass matrix is singular"))
}

/// Runs and analyses the forced motion of `field` (the system of `params`) from `x0`.
pub fn analyse_from(
    field: &FirstOrder<'_>,
    params: &NormalizedParams,
    x0: &[f64],
    forced: &Forced,
) -> Result<Analysis, Failure> {
    analyse(
        field,
        x0,
        forcing_period(params),
        &analysis_settings(params, forced),
    )
    .map_err(|e| Failure::new("run", e.to_string()))
}

/// The plane section of `[forced.section]` along the record of `analysis`.
///
/// The crossings are located one forcing period at a time, each period's samples
/// re-based to start at time 0 (the forcing is T-periodic, so the orbit is the
/// same) and the crossing times shifted back: `plane_crossings` refines a crossing
/// to 1e-12 of the sample spacing in time, finer than the resolution of a double
/// at the times of a long run (t ~ 2000 after a 1000-period transient).
fn crossings(
    field: &FirstOrder<'_>,
    params: &NormalizedParams,
    analysis: &Analysis,
    forced: &Forced,
) -> Result<Option<Section>, Failure> {
    let Some(s) = forced.section else {
        return Ok(None);
    };
    let plane = Plane {
        component: s.component.index(),
        level: s.level,
        decreasing: s.direction == Direction::Decreasing,
    };
    let integrator = integrator(params, forced.rtol, forced.max_steps);
    let run = &analysis.trajectory;
    let spp = run.samples_per_period;
    let mut period = Trajectory {
        dim: run.dim,
        period: run.period,
        start: 0.0,
        samples_per_period: spp,
        states: Vec::with_capacity((spp + 1) * run.dim),
        stats: Stats::default(),
    };
    let mut section = Section {
        dim: run.dim,
        times: Vec::new(),
        states: Vec::new(),
    };
    for first in (0..run.len() - 1).step_by(spp) {
        period.states.clear();
        period
            .states
            .extend_from_slice(&run.states[first * run.dim..(first + spp + 1) * run.dim]);
        let base = run.time(first);
        let found = plane_crossings(field, &period, plane, &integrator).map_err(|e| {
            let why = match e {
                ForcedError::Crossing { t } => ForcedError::Crossing { t: base + t },
                other => other,
            };
            Failure::new("section", why.to_string())
        })?;
        section.times.extend(found.times.iter().map(|t| base + t));
        section.states.extend_from_slice(&found.states);
    }
    Ok(Some(section))
}

/// The spectra of u1 and u2 over the whole recorded periods (the last sample,
/// which starts the next period, left out, so the forcing harmonics fall on
/// bins), their peaks, and the spectra cut at `max_ratio` times Omega.
fn spectra(
    params: &NormalizedParams,
    analysis: &Analysis,
    forced: &Forced,
) -> Result<(Vec<Spectrum>, Vec<Vec<Peak>>), Failure> {
    let run = &analysis.trajectory;
    let samples = run.len() - 1;
    let mut spectra = Vec::new();
    let mut peaks = Vec::new();
    for c in 0..2 {
        let signal = run.component(c);
        let full = power_spectrum(&signal[..samples], run.dt())
            .map_err(|e| Failure::new("spectrum", e.to_string()))?;
        peaks.push(full.peaks(forced.spectrum.peaks, params.omega));
        let kept = full
            .omega
            .iter()
            .take_while(|&&w| w / params.omega <= forced.spectrum.max_ratio)
            .count();
        spectra.push(Spectrum {
            omega: full.omega[..kept].to_vec(),
            psd: full.psd[..kept].to_vec(),
        });
    }
    Ok((spectra, peaks))
}

/// One run from `start` and its full reading.
fn run_one(
    params: &NormalizedParams,
    forced: &Forced,
    index: usize,
    stage: &dyn Listener,
) -> Result<ForcedRun, Failure> {
    let label = |f: Failure| Failure::new(format!("start {index}: {}", f.stage), f.message);
    let heard = Prefixed::new(stage, format!("start {index}: "));
    let initial = initial_state(*params, &forced.start[index], &heard).map_err(label)?;
    heard.stage("run and exponents");
    let system = system(params).map_err(label)?;
    let field = field(&system).map_err(label)?;
    let analysis = analyse_from(&field, params, &initial.state, forced).map_err(label)?;
    let crossings = crossings(&field, params, &analysis, forced).map_err(label)?;
    let (spectra, peaks) = spectra(params, &analysis, forced).map_err(label)?;
    Ok(ForcedRun {
        initial,
        analysis,
        crossings,
        forcing: params.omega,
        spectra,
        peaks,
    })
}

/// Runs every start of a forced task (in parallel on the current rayon pool,
/// collected in order).
pub fn run(params: NormalizedParams, forced: &Forced, stage: &dyn Listener) -> ForcedStudy {
    let total = forced.start.len();
    let done = AtomicUsize::new(0);
    ForcedStudy {
        runs: (0..total)
            .into_par_iter()
            .map(|i| {
                let run = run_one(&params, forced, i, stage);
                stage.work(done.fetch_add(1, Ordering::Relaxed) + 1, total, "starts");
                run
            })
            .collect(),
    }
}
