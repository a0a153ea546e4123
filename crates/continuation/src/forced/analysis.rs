//! The whole reading of one steady forced motion: a run, its stroboscopic section,
//! the largest Lyapunov exponent along the orbit after the record, and the kind.

use super::{
    classify, lyapunov_exponents, simulate, stroboscopic, Classification, ClassifySettings,
    ForcedError, Lyapunov, LyapunovSettings, RunSettings, Section, Trajectory,
};
use crate::vector_field::Jacobian;

/// The settings of the three steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisSettings {
    /// The run (transient and record).
    pub run: RunSettings,
    /// The exponents, integrated on from the end of the record.
    pub lyapunov: LyapunovSettings,
    /// The classification.
    pub classify: ClassifySettings,
}

/// A steady forced motion and what kind it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The record.
    pub trajectory: Trajectory,
    /// Its stroboscopic section.
    pub section: Section,
    /// The exponents with their convergence record.
    pub lyapunov: Lyapunov,
    /// The kind, with the evidence.
    pub classification: Classification,
}

/// Runs `field` (forced with period `period`) from `x0` at time 0, then
/// computes the exponents from the end of the record and classifies the motion.
pub fn analyse<F: Jacobian + ?Sized>(
    field: &F,
    x0: &[f64],
    period: f64,
    settings: &AnalysisSettings,
) -> Result<Analysis, ForcedError> {
    let trajectory = simulate(field, x0, 0.0, period, &settings.run)?;
    let lyapunov = lyapunov_exponents(
        field,
        trajectory.last_state(),
        trajectory.end(),
        &settings.lyapunov,
    )?;
    let section = stroboscopic(&trajectory);
    let classification = classify(
        &section,
        trajectory.size(),
        Some(&lyapunov),
        &settings.classify,
    );
    Ok(Analysis {
        trajectory,
        section,
        lyapunov,
        classification,
    })
}
