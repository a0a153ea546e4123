//! The job file as written: every key optional, every value with its place in the
//! file, unknown keys rejected. `jobs/README.md` documents each key; the defaults
//! live in [`super::resolved`], the checks in [`super::resolve`].

use joint_model::family::Parameter;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer};
use toml::Spanned;

use super::forced_schema::ForcedFile;
use super::resolved::{FloquetChoice, HarmonicsChoice, JobKind, MapPlane, PhaseChoice};

/// A value with its byte span in the job file.
pub type Field<T> = Option<Spanned<T>>;

/// Reads an optional array of exactly `N` numbers (a range, a state). Serde reads
/// a fixed-length array as its first `N` elements and drops the rest; a list of
/// another length is refused here instead, at the list's place in the file. Use as
/// `#[serde(default, deserialize_with = "exact")]` on a `Field<[f64; N]>`.
pub fn exact<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<Field<[f64; N]>, D::Error> {
    let Some(list) = Option::<Spanned<Vec<f64>>>::deserialize(d)? else {
        return Ok(None);
    };
    let span = list.span();
    let values = list.into_inner();
    let given = values.len();
    <[f64; N]>::try_from(values)
        .map(|a| Some(Spanned::new(span, a)))
        .map_err(|_| D::Error::custom(format!("expected an array of {N} numbers, got {given}")))
}

/// The whole job file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JobFile {
    /// The job's name: the results folder `results/<name>/`.
    pub name: Spanned<String>,
    /// `branches` (default), `stability_map`, `forced`, `forced_map` or `forced_branch`.
    pub kind: Field<JobKind>,
    /// The model parameters.
    #[serde(default)]
    pub model: ModelFile,
    /// The continuation (branch jobs only).
    pub continuation: Option<Spanned<ContinuationFile>>,
    /// The grid (stability-map jobs only).
    pub map: Option<Spanned<MapFile>>,
    /// The forced runs (forced kinds only).
    pub forced: Option<Spanned<ForcedFile>>,
    /// The plane of a region map (region-map jobs only).
    pub region_map: Option<Spanned<RegionMapFile>>,
    /// Other parameters to repeat the job over.
    #[serde(default)]
    pub sweep: SweepFile,
    /// Which tables to write.
    #[serde(default)]
    pub output: OutputFile,
}

/// `[model]`: the dimensionless parameters, or `[model.physical]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    pub sigma: Field<f64>,
    pub mu: Field<f64>,
    pub fx: Field<f64>,
    pub fy: Field<f64>,
    pub xc: Field<f64>,
    pub yc: Field<f64>,
    pub zeta: Field<f64>,
    pub ro: Field<f64>,
    /// Forced kinds only: eccentricity and forcing frequency.
    pub eps: Field<f64>,
    pub omega: Field<f64>,
    /// The SI set, converted; excludes the keys above.
    pub physical: Option<Spanned<PhysicalFile>>,
}

/// `[model.physical]`: the SI parameters of `joint_model::PhysicalParams`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalFile {
    pub m: Field<f64>,
    pub j: Field<f64>,
    pub l: Field<f64>,
    pub b: Field<f64>,
    pub c: Field<f64>,
    pub q: Field<f64>,
    pub r: Field<f64>,
    pub e: Field<f64>,
    pub spindle_hz: Field<f64>,
    pub zeta: Field<f64>,
    pub fx: Field<f64>,
    pub fy: Field<f64>,
    pub xc: Field<f64>,
    pub yc: Field<f64>,
}

/// `[continuation]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContinuationFile {
    pub parameter: Field<Parameter>,
    #[serde(default, deserialize_with = "exact")]
    pub range: Field<[f64; 2]>,
    pub start: Field<f64>,
    pub harmonics: Field<HarmonicsChoice>,
    pub auto_tolerance: Field<f64>,
    pub max_harmonics: Field<usize>,
    pub floquet: Field<FloquetChoice>,
    pub phase: Field<PhaseChoice>,
    pub lambda_tolerance: Field<f64>,
    pub return_tolerance: Field<f64>,
    #[serde(default)]
    pub equilibrium: StepsFile,
    #[serde(default)]
    pub periodic: StepsFile,
    /// `[continuation.search]`: cycles not born at a Hopf point.
    pub search: Option<Spanned<super::search::SearchFile>>,
    /// `[[continuation.fold_start]]`: cycle branches from given folds.
    pub fold_start: Option<Spanned<Vec<Spanned<super::fold_start::FoldStartFile>>>>,
}

/// `[continuation.equilibrium]` and `[continuation.periodic]`: step control.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepsFile {
    pub initial_step: Field<f64>,
    pub min_step: Field<f64>,
    pub max_step: Field<f64>,
    pub tolerance: Field<f64>,
    pub max_iterations: Field<usize>,
    pub target_iterations: Field<usize>,
    pub max_angle: Field<f64>,
    pub max_points: Field<usize>,
    /// Periodic branches only.
    pub start_amplitude: Field<f64>,
}

/// `[map]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapFile {
    pub plane: Field<MapPlane>,
    #[serde(default, deserialize_with = "exact")]
    pub x_range: Field<[f64; 2]>,
    pub x_count: Field<usize>,
    #[serde(default, deserialize_with = "exact")]
    pub y_range: Field<[f64; 2]>,
    pub y_count: Field<usize>,
}

/// `[region_map]`: the plane, its window, the seed and check lines, the raster
/// of the regions and its cap, whether the seed lines search for cycles, and
/// `[region_map.steps]` of the curves.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionMapFile {
    pub plane: Field<Vec<Spanned<Parameter>>>,
    #[serde(default, deserialize_with = "exact")]
    pub x_range: Field<[f64; 2]>,
    #[serde(default, deserialize_with = "exact")]
    pub y_range: Field<[f64; 2]>,
    pub seed_lines: Field<usize>,
    pub check_lines: Field<Vec<Spanned<f64>>>,
    pub raster: Field<Vec<Spanned<usize>>>,
    pub max_cells: Field<usize>,
    pub search: Field<bool>,
    #[serde(default)]
    pub steps: StepsFile,
}

/// `[sweep]`: a list of values per parameter; several keys make a grid.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    pub xc: Field<Vec<Spanned<f64>>>,
    pub yc: Field<Vec<Spanned<f64>>>,
    pub sigma: Field<Vec<Spanned<f64>>>,
    pub zeta: Field<Vec<Spanned<f64>>>,
    pub mu: Field<Vec<Spanned<f64>>>,
    pub fx: Field<Vec<Spanned<f64>>>,
    pub fy: Field<Vec<Spanned<f64>>>,
    pub ro: Field<Vec<Spanned<f64>>>,
    pub eps: Field<Vec<Spanned<f64>>>,
    pub omega: Field<Vec<Spanned<f64>>>,
}

impl SweepFile {
    /// The given keys in the fixed order xc, yc, sigma, zeta, mu, fx, fy, ro, eps,
    /// omega.
    pub fn entries(&self) -> Vec<(Parameter, &Spanned<Vec<Spanned<f64>>>)> {
        [
            (Parameter::Xc, &self.xc),
            (Parameter::Yc, &self.yc),
            (Parameter::Sigma, &self.sigma),
            (Parameter::Zeta, &self.zeta),
            (Parameter::Mu, &self.mu),
            (Parameter::Fx, &self.fx),
            (Parameter::Fy, &self.fy),
            (Parameter::Ro, &self.ro),
            (Parameter::Eps, &self.eps),
            (Parameter::Omega, &self.omega),
        ]
        .into_iter()
        .filter_map(|(p, v)| v.as_ref().map(|v| (p, v)))
        .collect()
    }
}

/// `[output]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputFile {
    pub tables: Field<Vec<Spanned<String>>>,
    /// Whether to draw the figures (default true).
    pub plots: Field<bool>,
}
