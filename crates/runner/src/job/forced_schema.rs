//! The `[forced]` table of a job file as written (kinds `forced`, `forced_map` and
//! `forced_branch`): every key optional, every value with its place in the file,
//! unknown keys rejected. `jobs/README.md` documents each key; the defaults live
//! in [`super::forced`], the checks in `resolve::forced`.

use joint_model::family::Parameter;
use serde::Deserialize;
use toml::Spanned;

use super::forced::{CycleChoice, Direction, StartFrom, StateComponent, TransientChoice};
use super::resolved::FloquetChoice;
use super::schema::{exact, Field, StepsFile};

/// `[forced]`: the run, its initial states and its readings.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForcedFile {
    pub transient_periods: Field<TransientChoice>,
    pub max_transient_periods: Field<usize>,
    pub nearby_starts: Field<usize>,
    pub periods: Field<usize>,
    pub samples_per_period: Field<usize>,
    pub rtol: Field<f64>,
    pub max_steps: Field<usize>,
    pub timeseries_periods: Field<usize>,
    /// `[[forced.start]]`: one run per entry.
    pub start: Option<Spanned<Vec<Spanned<StartFile>>>>,
    #[serde(default)]
    pub lyapunov: LyapunovFile,
    #[serde(default)]
    pub classify: ClassifyFile,
    /// `[forced.section]`: a plane section besides the stroboscopic one.
    pub section: Option<Spanned<SectionFile>>,
    #[serde(default)]
    pub spectrum: SpectrumFile,
    /// `[forced.grid]`: kind `forced_map` only.
    pub grid: Option<Spanned<GridFile>>,
    /// `[forced.branch]`: kind `forced_branch` only.
    pub branch: Option<Spanned<BranchFile>>,
}

/// `[[forced.start]]`: where a run starts.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartFile {
    pub from: Field<StartFrom>,
    /// `fixed_point`: the displacement from it, in units of ro.
    #[serde(default, deserialize_with = "exact")]
    pub offset: Field<[f64; 4]>,
    /// `cycle`: which self-excited cycle.
    pub cycle: Field<CycleChoice>,
    /// `cycle`: where on it, as a fraction of its period.
    pub phase: Field<f64>,
    /// `cycle`: the xc range of the continuation that finds the cycles.
    #[serde(default, deserialize_with = "exact")]
    pub range: Field<[f64; 2]>,
    /// `cycle`: harmonics of the cycles' HB.
    pub harmonics: Field<usize>,
    /// `state`: the relative state (u1, u2, u1', u2').
    #[serde(default, deserialize_with = "exact")]
    pub state: Field<[f64; 4]>,
}

/// `[forced.lyapunov]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LyapunovFile {
    pub exponents: Field<usize>,
    pub settle: Field<usize>,
    pub renormalizations: Field<usize>,
    pub blocks: Field<usize>,
}

/// `[forced.classify]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClassifyFile {
    pub max_period: Field<usize>,
    pub recurrence_tolerance: Field<f64>,
    pub max_curves: Field<usize>,
    pub max_order_defects: Field<f64>,
    pub significance: Field<f64>,
    pub zero_exponent: Field<f64>,
}

/// `[forced.section]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionFile {
    pub component: Field<StateComponent>,
    pub level: Field<f64>,
    pub direction: Field<Direction>,
}

/// `[forced.spectrum]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectrumFile {
    pub max_ratio: Field<f64>,
    pub peaks: Field<usize>,
}

/// `[forced.grid]`: the axes of a forced map.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridFile {
    pub eps: Option<Spanned<AxisFile>>,
    pub omega: Option<Spanned<AxisFile>>,
    pub section_points: Field<usize>,
}

/// `[forced.grid.eps]`, `[forced.grid.omega]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisFile {
    #[serde(default, deserialize_with = "exact")]
    pub range: Field<[f64; 2]>,
    pub count: Field<usize>,
}

/// `[forced.branch]`: forced harmonic-balance continuation.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BranchFile {
    pub parameter: Field<Parameter>,
    #[serde(default, deserialize_with = "exact")]
    pub range: Field<[f64; 2]>,
    pub harmonics: Field<usize>,
    pub floquet: Field<FloquetChoice>,
    pub lambda_tolerance: Field<f64>,
    #[serde(default)]
    pub steps: StepsFile,
}
