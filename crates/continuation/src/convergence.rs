//! Harmonic convergence of a periodic solution: the same cycle recomputed with more
//! harmonics in the ansatz (53), and how much its radii (54), frequency and
//! accuracy norm change. The paper found n = 5 harmonics enough for the traveling
//! joint; this is how that claim is checked rather than assumed. (The runner
//! chooses n by comparing whole branches, in its harmonic study.)

use thiserror::Error;

use crate::arclength::TrackError;
use crate::family::SystemFamily;
use crate::hb::Layout;
use crate::periodic::{repad, solve_cycle, CyclePoint, LayoutMismatch, PeriodicSettings};

/// Why a convergence study could not be made.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConvergenceError {
    /// The given solution's coefficients do not fit a harmonic layout.
    #[error(transparent)]
    Layout(#[from] LayoutMismatch),
    /// The Newton solve with this many harmonics failed.
    #[error("the solve with {harmonics} harmonics failed: {source}")]
    Solve {
        /// The harmonics of the failed solve.
        harmonics: usize,
        /// The corrector's error.
        source: TrackError,
    },
}

/// One solution of a convergence study.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicLevel {
    /// The harmonics `n` of the ansatz.
    pub harmonics: usize,
    /// The solution with `n` harmonics (radii, frequency, multipliers).
    pub point: CyclePoint,
    /// `max_i |R_i - R_i'| / max_i R_i` against the previous level `R'`.
    pub radii_change: Option<f64>,
    /// `|w - w'| / w` against the previous level.
    pub omega_change: Option<f64>,
}

impl HarmonicLevel {
    /// The accuracy norm of the solution (the trivial multiplier's distance from 1;
    /// `None` with Hill's method or a forced response).
    pub fn accuracy(&self) -> Option<f64> {
        self.point.multipliers.accuracy()
    }

    /// The larger of the two relative changes (zero for the first level).
    pub fn change(&self) -> f64 {
        self.radii_change
            .unwrap_or(0.0)
            .max(self.omega_change.unwrap_or(0.0))
    }
}

/// The layout of a solution's coefficients, from its number of coordinates.
fn layout_of(point: &CyclePoint) -> Result<Layout, LayoutMismatch> {
    let dofs = point.radii.len();
    let len = point.coefficients.len();
    let mismatch = LayoutMismatch {
        len,
        dofs,
        harmonics: 0,
    };
    if dofs == 0 || !len.is_multiple_of(dofs) || (len / dofs).is_multiple_of(2) {
        return Err(mismatch);
    }
    Ok(Layout {
        dofs,
        harmonics: (len / dofs - 1) / 2,
    })
}

/// The solution with `harmonics` harmonics, started from `from` (any harmonics),
/// and its change against `previous`.
fn level<F: SystemFamily + ?Sized>(
    family: &F,
    from: &CyclePoint,
    harmonics: usize,
    previous: Option<&CyclePoint>,
    settings: &PeriodicSettings,
) -> Result<HarmonicLevel, ConvergenceError> {
    let source = layout_of(from)?;
    let target = Layout {
        harmonics,
        ..source
    };
    let guess = repad(&from.coefficients, source, target)?;
    let settings = PeriodicSettings {
        harmonics,
        ..*settings
    };
    let point = solve_cycle(family, from.lambda, &guess, from.omega, &settings)
        .map_err(|source| ConvergenceError::Solve { harmonics, source })?;
    let (radii_change, omega_change) = match previous {
        None => (None, None),
        Some(p) => {
            let largest = point.radii.iter().fold(0.0_f64, |a, r| a.max(r.abs()));
            let moved = point
                .radii
                .iter()
                .zip(&p.radii)
                .fold(0.0_f64, |a, (r, q)| a.max((r - q).abs()));
            (
                Some(moved / largest.max(f64::MIN_POSITIVE)),
                Some((point.omega - p.omega).abs() / point.omega.abs()),
            )
        }
    };
    Ok(HarmonicLevel {
        harmonics,
        point,
        radii_change,
        omega_change,
    })
}

/// Recomputes the solution `point` (computed with `n` harmonics, read from its
/// coefficients) at its parameter with `n`, `n + 2` and `n + 4` harmonics, each
/// started from the previous one, with the Newton and Floquet settings of
/// `settings`. Returns the three levels; the changes are against the level before.
pub fn harmonic_convergence<F: SystemFamily + ?Sized>(
    family: &F,
    point: &CyclePoint,
    settings: &PeriodicSettings,
) -> Result<Vec<HarmonicLevel>, ConvergenceError> {
    let n = layout_of(point)?.harmonics;
    let mut levels: Vec<HarmonicLevel> = Vec::with_capacity(3);
    for harmonics in [n, n + 2, n + 4] {
        let previous = levels.last().map(|l| &l.point);
        let from = previous.unwrap_or(point);
        let next = level(family, from, harmonics, previous, settings)?;
        levels.push(next);
    }
    Ok(levels)
}
