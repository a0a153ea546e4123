//! `[forced]` as it runs (kinds `forced`, `forced_map`, `forced_branch`): every
//! value checked and every default filled in, in the shape of the job file so that
//! `runner check` prints it back. The defaults are the joint's standard reading of
//! a forced motion, `joint_model::forced::analysis_settings` (docs/model.md section 6).

use std::fmt;

use continuation::forced::AnalysisSettings;
use joint_model::family::Parameter;
use joint_model::forced::analysis_settings;
use joint_model::NormalizedParams;
use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::resolved::{FloquetChoice, Steps};

/// The transient before the record: a fixed number of forcing periods, or
/// extended in blocks until the verdict holds (`continuation::forced::Extension`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TransientChoice {
    /// Exactly this many forcing periods.
    Fixed(usize),
    /// [`AUTO_FIRST_TRANSIENT`] periods, then blocks up to `max_transient_periods`.
    Auto,
}

impl Serialize for TransientChoice {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            TransientChoice::Fixed(n) => s.serialize_u64(*n as u64),
            TransientChoice::Auto => s.serialize_str("auto"),
        }
    }
}

impl<'de> Deserialize<'de> for TransientChoice {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Choice;
        impl Visitor<'_> for Choice {
            type Value = TransientChoice;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number of forcing periods (an integer >= 0) or \"auto\"")
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                usize::try_from(v)
                    .map(TransientChoice::Fixed)
                    .map_err(|_| E::invalid_value(de::Unexpected::Signed(v), &self))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                usize::try_from(v)
                    .map(TransientChoice::Fixed)
                    .map_err(|_| E::invalid_value(de::Unexpected::Unsigned(v), &self))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                if v == "auto" {
                    Ok(TransientChoice::Auto)
                } else {
                    Err(E::invalid_value(de::Unexpected::Str(v), &self))
                }
            }
        }
        d.deserialize_any(Choice)
    }
}

/// Where a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartFrom {
    /// Next to the fixed point.
    #[default]
    FixedPoint,
    /// On a self-excited cycle at the task's xc, computed by HB.
    Cycle,
    /// A given state.
    State,
}

/// Which self-excited cycle a run starts on (the machine's recipe).
pub use joint_model::study::forced_start::CycleChoice;

/// A component of the relative state `(u1, u2, u1', u2')` of (32).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StateComponent {
    U1,
    U2,
    /// u1'.
    V1,
    /// u2'.
    V2,
}

impl StateComponent {
    /// Its index in the state.
    pub fn index(self) -> usize {
        match self {
            StateComponent::U1 => 0,
            StateComponent::U2 => 1,
            StateComponent::V1 => 2,
            StateComponent::V2 => 3,
        }
    }
}

/// The direction of a plane crossing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// The component decreasing through the level (u1' = 0 with u1'' < 0: maxima of u1).
    #[default]
    Decreasing,
    Increasing,
}

/// One `[[forced.start]]`, resolved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "from", rename_all = "snake_case")]
pub enum Start {
    /// The fixed point displaced by `offset` (u1, u2, u1', u2') in units of ro.
    FixedPoint { offset: [f64; 4] },
    /// The stable cycle `cycle` of the unforced system at the task's xc, at
    /// `phase` (fraction of its period, from its b11 = 0 phase); the cycles are
    /// found by continuation in xc over `range` with `harmonics` harmonics.
    Cycle {
        cycle: CycleChoice,
        phase: f64,
        range: [f64; 2],
        harmonics: usize,
    },
    /// The relative state (u1, u2, u1', u2'), dimensionless.
    State { state: [f64; 4] },
}

/// The displacement of a fixed-point start by default: 0.01 ro in u1.
pub const DEFAULT_OFFSET: [f64; 4] = [0.01, 0.0, 0.0, 0.0];

impl Start {
    /// The default start, next to the fixed point.
    pub fn standard() -> Self {
        Start::FixedPoint {
            offset: DEFAULT_OFFSET,
        }
    }
}

/// `[forced.lyapunov]`, resolved: renormalized once per forcing period.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Lyapunov {
    pub exponents: usize,
    pub settle: usize,
    pub renormalizations: usize,
    pub blocks: usize,
}

/// `[forced.classify]`, resolved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Classify {
    pub max_period: usize,
    pub recurrence_tolerance: f64,
    pub max_curves: usize,
    pub max_order_defects: f64,
    pub significance: f64,
    pub zero_exponent: f64,
}

/// `[forced.section]`, resolved: a plane crossed in one direction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Section {
    pub component: StateComponent,
    pub level: f64,
    pub direction: Direction,
}

/// `[forced.spectrum]`, resolved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spectrum {
    /// Bins up to this multiple of the forcing frequency are written.
    pub max_ratio: f64,
    /// Dominant peaks listed per coordinate.
    pub peaks: usize,
}

/// One axis of a forced map: `count` values evenly from `range[0]` to `range[1]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Axis {
    pub range: [f64; 2],
    pub count: usize,
}

/// `[forced.grid]`, resolved: eps outer, omega inner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Grid {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eps: Option<Axis>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega: Option<Axis>,
    /// The last stroboscopic points written per grid point (a bifurcation diagram).
    pub section_points: usize,
}

/// `[forced.branch]`, resolved: the synchronous response followed in eps or omega
/// from the model's value, both ways.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Branch {
    pub parameter: Parameter,
    pub range: [f64; 2],
    pub harmonics: usize,
    pub floquet: FloquetChoice,
    pub lambda_tolerance: f64,
    pub steps: Steps,
}

impl Branch {
    /// Step control of a forced response curve: the periodic defaults, with the
    /// steps in the frequency or eccentricity they follow.
    pub fn steps() -> Steps {
        Steps {
            start_amplitude: None,
            ..Steps::periodic()
        }
    }
}

/// `[forced]`, resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Forced {
    pub transient_periods: TransientChoice,
    /// The cap of an automatic transient (`None` with a fixed one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_transient_periods: Option<usize>,
    /// Runs per start and grid point beside the start itself, from nearby starts
    /// ([`nearby_offset`]; maps only, not printed when 0).
    #[serde(skip_serializing_if = "none")]
    pub nearby_starts: usize,
    pub periods: usize,
    pub samples_per_period: usize,
    pub rtol: f64,
    pub max_steps: usize,
    pub timeseries_periods: usize,
    pub start: Vec<Start>,
    pub lyapunov: Lyapunov,
    pub classify: Classify,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub section: Option<Section>,
    pub spectrum: Spectrum,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<Grid>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub branch: Option<Branch>,
}

/// No nearby starts.
fn none(n: &usize) -> bool {
    *n == 0
}

/// Defaults of the run: an automatic transient from 1000 forcing periods, 1000
/// recorded, at rtol 1e-9 (the reading the joint's forced cases were found with).
pub const DEFAULT_RTOL: f64 = 1e-9;
/// The first block's transient of an automatic transient, in forcing periods.
pub const AUTO_FIRST_TRANSIENT: usize = 1000;
/// The cap of an automatic transient by default, in forcing periods.
pub const DEFAULT_MAX_TRANSIENT: usize = 10_000;
/// The displacement of the `j`-th nearby start from its start: `j` times this,
/// in units of ro, in every coordinate.
pub const NEARBY_OFFSET: f64 = 1e-6;
/// Recorded periods by default.
pub const DEFAULT_PERIODS: usize = 1000;
/// Integrator steps allowed per integration call (the transient is one call).
pub const DEFAULT_MAX_STEPS: usize = 10_000_000;
/// Periods of the record written to `timeseries.csv` (the last ones).
pub const DEFAULT_TIMESERIES_PERIODS: usize = 100;
/// Harmonics of the self-excited cycles a run starts on (the paper's n = 5,
/// docs/model.md section 5).
pub const DEFAULT_CYCLE_HARMONICS: usize = 5;
/// Harmonics of a forced response curve.
pub const DEFAULT_BRANCH_HARMONICS: usize = 7;
/// Stroboscopic points written per grid point of a map (the last ones).
pub const DEFAULT_SECTION_POINTS: usize = 64;

/// The joint's standard reading at the default tolerance and lengths; every other
/// default is read from it.
fn standard() -> AnalysisSettings {
    analysis_settings(
        &NormalizedParams::reference(),
        DEFAULT_RTOL,
        AUTO_FIRST_TRANSIENT,
        DEFAULT_PERIODS,
    )
}

/// Samples per forcing period by default.
pub fn default_samples_per_period() -> usize {
    standard().run.samples_per_period
}

/// The `j`-th nearby start (`j >= 1`) of the initial state `x` of a system whose
/// depth of cut is `ro`: every coordinate moved by `j * NEARBY_OFFSET * ro`.
pub fn nearby_offset(x: &[f64], ro: f64, j: usize) -> Vec<f64> {
    let d = j as f64 * NEARBY_OFFSET * ro;
    x.iter().map(|v| v + d).collect()
}

impl Lyapunov {
    /// The standard exponent settings, averaged over `periods` renormalizations
    /// in at most the standard number of blocks.
    pub fn default_for(periods: usize) -> Self {
        let s = standard().lyapunov;
        Self {
            exponents: s.exponents,
            settle: s.settle,
            renormalizations: periods,
            blocks: s.blocks.min(periods),
        }
    }
}

impl Default for Classify {
    fn default() -> Self {
        let s = standard().classify;
        Self {
            max_period: s.max_period,
            recurrence_tolerance: s.recurrence_tolerance,
            max_curves: s.max_curves,
            max_order_defects: s.max_order_defects,
            significance: s.significance,
            zero_exponent: s.zero_exponent,
        }
    }
}

impl Default for Spectrum {
    fn default() -> Self {
        Self {
            max_ratio: 8.0,
            peaks: 8,
        }
    }
}
