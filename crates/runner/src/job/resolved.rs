//! The job as it runs: every value checked and every default filled in. It has the
//! shape of the job file, so `runner check` prints it as a job file and the
//! manifest records it as JSON. The defaults are the project's reference study
//! (docs/model.md section 7, the paper's Section 4).

use std::fmt;

use joint_model::family::Parameter;
use joint_model::params::REFERENCE_SIGMA;

use super::forced::Forced;
use joint_model::NormalizedParams;
use serde::de::{self, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

pub use crate::kinds::JobKind;

/// Harmonics of the HB ansatz (53): a fixed count, or chosen by convergence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HarmonicsChoice {
    /// Exactly this many.
    Fixed(usize),
    /// The smallest n (from 5, in steps of 2) whose folds and radii agree with n + 2.
    Auto,
}

impl Serialize for HarmonicsChoice {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            HarmonicsChoice::Fixed(n) => s.serialize_u64(*n as u64),
            HarmonicsChoice::Auto => s.serialize_str("auto"),
        }
    }
}

impl<'de> Deserialize<'de> for HarmonicsChoice {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Choice;
        impl Visitor<'_> for Choice {
            type Value = HarmonicsChoice;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number of harmonics (an integer) or \"auto\"")
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                // The upper limit is checked with the value's place in the file; a
                // negative count has no usize to carry it there, so say it here.
                usize::try_from(v).map(HarmonicsChoice::Fixed).map_err(|_| {
                    E::custom(format!("must be a positive integer or \"auto\", got {v}"))
                })
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                Ok(HarmonicsChoice::Fixed(
                    usize::try_from(v).unwrap_or(usize::MAX),
                ))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                if v == "auto" {
                    Ok(HarmonicsChoice::Auto)
                } else {
                    Err(E::invalid_value(de::Unexpected::Str(v), &self))
                }
            }
        }
        d.deserialize_any(Choice)
    }
}

/// How Floquet multipliers are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FloquetChoice {
    /// Monodromy matrix by DOP853 on the variational equations.
    #[default]
    Monodromy,
    /// Hill's method on the HB Jacobian.
    Hill,
    /// The Koopman-Hill projection of the Hill matrix's exponential.
    KoopmanHill,
    /// Monodromy matrix by fixed-step Gauss-Legendre collocation (order 6) with
    /// step doubling: tighter than the monodromy default, and slower.
    GaussLegendre,
}

/// The phase condition of the autonomous cycles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PhaseChoice {
    /// b11 = 0, as in the paper.
    #[default]
    B11,
    /// The integral condition against the previous point.
    Integral,
}

/// The plane of a stability map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MapPlane {
    /// Tool point (xc, yc), Figure 3a.
    #[default]
    XcYc,
    /// Contact stiffness s = S/Q and depth of cut ro, Figure 3b.
    SRo,
}

/// `"xc_yc"` or `"s_ro"`. A list of parameters is a region map's plane (its
/// `[region_map]` table), and is refused with a pointer there rather than serde's
/// bare type error.
impl<'de> Deserialize<'de> for MapPlane {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        const NAMES: &[&str] = &["xc_yc", "s_ro"];
        struct Plane;
        impl<'de> Visitor<'de> for Plane {
            type Value = MapPlane;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a stability map's plane, \"xc_yc\" or \"s_ro\"")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                match v {
                    "xc_yc" => Ok(MapPlane::XcYc),
                    "s_ro" => Ok(MapPlane::SRo),
                    _ => Err(E::unknown_variant(v, NAMES)),
                }
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, _: A) -> Result<Self::Value, A::Error> {
                Err(de::Error::custom(
                    "a stability map's plane is \"xc_yc\" or \"s_ro\"; a list of two \
                     parameters is a region map's plane, given as `plane` in [region_map] \
                     with kind = \"region_map\"",
                ))
            }
        }
        d.deserialize_any(Plane)
    }
}

/// A checked job.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Job {
    pub name: String,
    pub kind: JobKind,
    pub model: Model,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub continuation: Option<Continuation>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub map: Option<Map>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forced: Option<Forced>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub region_map: Option<RegionMap>,
    #[serde(skip_serializing_if = "Sweep::is_empty")]
    pub sweep: Sweep,
    pub output: Output,
}

/// The dimensionless model parameters (m1 = 1, Q = 1; docs/model.md section 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Model {
    /// sigma = s ro^2.
    pub sigma: f64,
    /// mu = m2/m1.
    pub mu: f64,
    pub fx: f64,
    pub fy: f64,
    pub xc: f64,
    pub yc: f64,
    pub zeta: f64,
    pub ro: f64,
    /// Eccentricity eps = 2 e / L (forced kinds only).
    #[serde(skip_serializing_if = "is_zero")]
    pub eps: f64,
    /// Forcing frequency Omega, rad per time unit (forced kinds only).
    #[serde(skip_serializing_if = "is_zero")]
    pub omega: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl Default for Model {
    /// The reference set, with sigma as the exact constant of docs/model.md section 7.
    fn default() -> Self {
        Self {
            sigma: REFERENCE_SIGMA,
            ..Self::from_params(&NormalizedParams::reference())
        }
    }
}

impl Model {
    /// The keys of a dimensionless parameter set.
    pub fn from_params(p: &NormalizedParams) -> Self {
        Self {
            sigma: p.sigma(),
            mu: p.m2 / p.m1,
            fx: p.fx,
            fy: p.fy,
            xc: p.xc,
            yc: p.yc,
            zeta: p.zeta,
            ro: p.ro,
            eps: p.eps,
            omega: p.omega,
        }
    }

    /// The dimensionless parameter set, with its forcing (none outside the forced
    /// kinds).
    pub fn params(&self) -> NormalizedParams {
        let reference = NormalizedParams::reference();
        NormalizedParams {
            m2: self.mu * reference.m1,
            fx: self.fx,
            fy: self.fy,
            xc: self.xc,
            yc: self.yc,
            zeta: self.zeta,
            eps: self.eps,
            omega: self.omega,
            ..reference
        }
        .with_sigma(self.sigma, self.ro)
    }
}

/// Step control of one kind of branch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Steps {
    pub initial_step: f64,
    pub min_step: f64,
    pub max_step: f64,
    pub tolerance: f64,
    pub max_iterations: usize,
    pub target_iterations: usize,
    pub max_angle: f64,
    pub max_points: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start_amplitude: Option<f64>,
}

impl Steps {
    /// Equilibrium branches: the steps of the reference study.
    pub fn equilibrium() -> Self {
        Self {
            initial_step: 0.01,
            min_step: 1e-9,
            max_step: 0.02,
            tolerance: 1e-10,
            max_iterations: 10,
            target_iterations: 4,
            max_angle: 0.15,
            max_points: 1000,
            start_amplitude: None,
        }
    }

    /// Periodic branches: the steps of the reference study, first harmonic 0.01 ro
    /// for the trial solve at a Hopf point.
    pub fn periodic() -> Self {
        Self {
            max_step: 0.05,
            max_points: 2000,
            start_amplitude: Some(0.01),
            ..Self::equilibrium()
        }
    }
}

/// `[continuation]`, resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Continuation {
    pub parameter: Parameter,
    pub range: [f64; 2],
    pub start: f64,
    pub harmonics: HarmonicsChoice,
    pub auto_tolerance: f64,
    pub max_harmonics: usize,
    pub floquet: FloquetChoice,
    pub phase: PhaseChoice,
    pub lambda_tolerance: f64,
    pub return_tolerance: f64,
    pub equilibrium: Steps,
    pub periodic: Steps,
    /// The search for cycles no Hopf point gives birth to (off without the table).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub search: Option<super::search::CycleSearch>,
    /// The cycle branches started from given folds (`[[continuation.fold_start]]`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub fold_starts: Vec<joint_model::study::fold_start::FoldStart>,
}

impl Default for Continuation {
    fn default() -> Self {
        Self {
            parameter: Parameter::Xc,
            range: XC_RANGE,
            start: XC_RANGE[0],
            harmonics: HarmonicsChoice::Fixed(5),
            auto_tolerance: 1e-4,
            max_harmonics: 15,
            floquet: FloquetChoice::Monodromy,
            phase: PhaseChoice::B11,
            lambda_tolerance: 1e-8,
            return_tolerance: 1e-3,
            equilibrium: Steps::equilibrium(),
            periodic: Steps::periodic(),
            search: None,
            fold_starts: Vec::new(),
        }
    }
}

/// The default xc range: the paper's Figures 4-7.
const XC_RANGE: [f64; 2] = [-1.8, -0.3];

impl Continuation {
    /// The range a continuation in `p` takes when the job gives none: only xc has
    /// one, the paper's Section 4 study (regions I-VI at yc = 2). The other
    /// parameters have no range that suits every job, so a job must give it.
    pub fn default_range(p: Parameter) -> Option<[f64; 2]> {
        (p == Parameter::Xc).then_some(XC_RANGE)
    }
}

/// `[map]`, resolved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Map {
    pub plane: MapPlane,
    pub x_range: [f64; 2],
    pub x_count: usize,
    pub y_range: [f64; 2],
    pub y_count: usize,
}

impl Map {
    /// The default grid of a plane: Figure 3a spans the tool point over three
    /// half-lengths each way; Figure 3b spans s and ro around the reference set.
    pub fn default_for(plane: MapPlane) -> Self {
        match plane {
            MapPlane::XcYc => Self {
                plane,
                x_range: [-3.0, 3.0],
                x_count: 121,
                y_range: [-3.0, 3.0],
                y_count: 121,
            },
            MapPlane::SRo => Self {
                plane,
                x_range: [1e8, 4e9],
                x_count: 121,
                y_range: [1e-6, 2e-4],
                y_count: 121,
            },
        }
    }
}

/// `[region_map]`, resolved: the plane `[first, second]`, its window, the
/// number of seed lines, the check lines, the raster `[columns, rows]` of the
/// regions (at least: finer where a band between curves is narrower) and the
/// cap on its cells, whether the seed lines search for cycles no Hopf point gives birth
/// to (the search itself is the continuation's), and the steps of the curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RegionMap {
    pub plane: [Parameter; 2],
    pub x_range: [f64; 2],
    pub y_range: [f64; 2],
    pub seed_lines: usize,
    pub check_lines: Vec<f64>,
    pub raster: [usize; 2],
    pub max_cells: usize,
    pub search: bool,
    pub steps: Steps,
}

impl RegionMap {
    /// The window of the reference plane (xc, yc): the paper's study line yc = 2
    /// inside, the Hopf curve's lowest point (yc ~ 1.59) and the lines (46),
    /// (49) crossing it.
    pub const XC_YC: ([f64; 2], [f64; 2]) = ([-3.0, 0.0], [1.2, 3.2]);
    /// Five seed lines.
    pub const SEED_LINES: usize = 5;
    /// A raster of 300 x 200 cells.
    pub const RASTER: [usize; 2] = [300, 200];
    /// At most 4 million cells (64 MB of raster).
    pub const MAX_CELLS: usize = 4_000_000;

    /// The steps of the curves: 0.01 up to 0.05, 3000 points each way.
    pub fn steps() -> Steps {
        Steps {
            initial_step: 0.01,
            max_step: 0.05,
            max_points: 3000,
            ..Steps::equilibrium()
        }
    }
}

/// The swept parameters in order, each with its values.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Sweep(pub Vec<(Parameter, Vec<f64>)>);

impl Sweep {
    /// No sweep: one task.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

impl Serialize for Sweep {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (p, values) in &self.0 {
            map.serialize_entry(p.name(), values)?;
        }
        map.end()
    }
}

/// A table a job can write: its name in job files (`[output] tables`), the file
/// `<name>.csv`. The shared tables are the constants here; a kind with a table
/// of its own names it in its module.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(transparent)]
pub struct TableName(&'static str);

impl TableName {
    pub const EQUILIBRIA: TableName = TableName::new("equilibria");
    pub const CYCLES: TableName = TableName::new("cycles");
    pub const SPECIAL_POINTS: TableName = TableName::new("special_points");
    pub const REGIONS: TableName = TableName::new("regions");
    pub const STABILITY_MAP: TableName = TableName::new("stability_map");
    pub const BOUNDARIES: TableName = TableName::new("boundaries");
    pub const TIMESERIES: TableName = TableName::new("timeseries");
    pub const POINCARE: TableName = TableName::new("poincare");
    pub const SPECTRUM: TableName = TableName::new("spectrum");
    pub const PEAKS: TableName = TableName::new("peaks");
    pub const CLASSIFICATION: TableName = TableName::new("classification");
    pub const LYAPUNOV: TableName = TableName::new("lyapunov");

    /// The table named `name`.
    pub const fn new(name: &'static str) -> Self {
        Self(name)
    }

    /// The name in job files; the file is `<name>.csv`.
    pub fn name(self) -> &'static str {
        self.0
    }
}

/// `[output]`, resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Output {
    pub tables: Vec<TableName>,
    /// Draw the figures next to the tables.
    pub plots: bool,
}
