//! From the job file to the job: every value checked against its admissible range
//! and reported with its place in the file, every default filled in. Nothing here
//! computes a branch; a job that passes can run.

use std::ops::Range;
use std::path::Path;

use joint_model::family::Parameter;
use joint_model::{ParamError, PhysicalParams};
use toml::Spanned;

mod fold_start;
mod forcing;
mod region_map;
mod search;
mod sections;

use super::error::JobError;
use super::forced::Forced;
use super::resolved::{
    Continuation, HarmonicsChoice, Job, JobKind, Map, MapPlane, Model, Output, Steps, Sweep,
};
use super::schema::{
    ContinuationFile, Field, JobFile, MapFile, ModelFile, PhysicalFile, StepsFile, SweepFile,
};
use crate::kinds::Settings;

/// Largest harmonic count accepted (the HB system has 4n + 2 unknowns).
const HARMONICS_LIMIT: usize = 64;
/// Largest grid side of a stability map.
const GRID_LIMIT: usize = 10_000;
/// Most cells of one stability map (a few hundred MB of rows at most).
const CELL_LIMIT: usize = 4_000_000;
/// Longest job name: a folder name (255 bytes on common file systems) with room
/// for the marks of a staging folder beside it.
const NAME_LIMIT: usize = 200;
/// Most tasks of one job.
const TASK_LIMIT: usize = 100_000;
/// Most points of one branch (a periodic point at 64 harmonics holds a few kB).
const POINTS_LIMIT: usize = 100_000;
/// Most Newton iterations of one corrector.
const ITERATIONS_LIMIT: usize = 100;

/// Parses and checks the job file `path` whose text is `source`.
pub fn resolve(path: &Path, source: &str) -> Result<Job, JobError> {
    let file: JobFile = toml::from_str(source).map_err(|e| {
        // A missing key has no place of its own: name it instead of its table.
        let missing = e
            .message()
            .strip_prefix("missing field `")
            .and_then(|rest| rest.split('`').next())
            .map(String::from);
        match e.span() {
            Some(span) => JobError::at(path, source, span, missing, e.message().to_string()),
            None => JobError::file(path, e.message().to_string()),
        }
    })?;
    Checker { path, source }.job(&file)
}

/// Checks values, knowing the file to point into.
pub struct Checker<'a> {
    path: &'a Path,
    source: &'a str,
}

type Check<T> = fn(T) -> Result<(), String>;

fn finite(v: f64) -> Result<(), String> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(format!("must be a finite number, got {v}"))
    }
}

fn positive(v: f64) -> Result<(), String> {
    finite(v)?;
    if v > 0.0 {
        Ok(())
    } else {
        Err(format!("must be positive, got {v}"))
    }
}

fn ratio(v: f64) -> Result<(), String> {
    finite(v)?;
    if v > 0.0 && v < 1.0 {
        Ok(())
    } else {
        Err(format!("must lie in (0, 1), got {v}"))
    }
}

fn angle(v: f64) -> Result<(), String> {
    finite(v)?;
    if v > 0.0 && v < std::f64::consts::PI {
        Ok(())
    } else {
        Err(format!("must lie in (0, pi) rad, got {v}"))
    }
}

fn at_least_one(v: usize) -> Result<(), String> {
    if v >= 1 {
        Ok(())
    } else {
        Err("must be at least 1".into())
    }
}

/// A count in `lo..=hi`.
fn count_in(v: usize, lo: usize, hi: usize) -> Result<(), String> {
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(format!("must lie in {lo}..={hi}, got {v}"))
    }
}

fn iterations(v: usize) -> Result<(), String> {
    count_in(v, 1, ITERATIONS_LIMIT)
}

fn at_least_two(v: usize) -> Result<(), String> {
    if v >= 2 {
        Ok(())
    } else {
        Err(format!("must be at least 2, got {v}"))
    }
}

fn grid_count(v: usize) -> Result<(), String> {
    at_least_two(v)?;
    if v <= GRID_LIMIT {
        Ok(())
    } else {
        Err(format!("must be at most {GRID_LIMIT}, got {v}"))
    }
}

/// The admissible values of a dimensionless parameter (docs/model.md sections 1, 7).
fn parameter_value(p: Parameter, v: f64) -> Result<(), String> {
    match p {
        Parameter::Xc | Parameter::Yc | Parameter::Fx => finite(v),
        Parameter::Fy => {
            finite(v)?;
            if v == 0.0 {
                Err("must not be 0 (the equilibrium equations (33) degenerate)".into())
            } else {
                Ok(())
            }
        }
        Parameter::Sigma | Parameter::Mu | Parameter::Ro => positive(v),
        Parameter::Zeta => ratio(v),
        Parameter::Eps | Parameter::Omega => {
            Err("is a forcing parameter; branch and map jobs are autonomous".into())
        }
    }
}

fn given<T>(field: &Field<T>) -> Option<&Spanned<T>> {
    field.as_ref()
}

impl Checker<'_> {
    pub(crate) fn error(
        &self,
        span: Range<usize>,
        key: &str,
        message: impl Into<String>,
    ) -> JobError {
        JobError::at(
            self.path,
            self.source,
            span,
            Some(key.to_string()),
            message.into(),
        )
    }

    /// The value of `field`, checked, or `default` when absent.
    pub(crate) fn value<T: Copy>(
        &self,
        field: &Field<T>,
        key: &str,
        default: T,
        check: impl Fn(T) -> Result<(), String>,
    ) -> Result<T, JobError> {
        match given(field) {
            Some(v) => {
                check(*v.get_ref()).map_err(|m| self.error(v.span(), key, m))?;
                Ok(*v.get_ref())
            }
            None => Ok(default),
        }
    }

    /// A `[lo, hi]` range: finite, increasing, both ends admissible.
    fn range(
        &self,
        field: &Field<[f64; 2]>,
        key: &str,
        default: [f64; 2],
        ends: impl Fn(f64) -> Result<(), String>,
    ) -> Result<[f64; 2], JobError> {
        self.value(field, key, default, |[lo, hi]| {
            finite(lo)?;
            finite(hi)?;
            if lo > hi {
                return Err(format!(
                    "range is reversed: [{lo}, {hi}] (write [min, max])"
                ));
            }
            if lo == hi {
                return Err(format!("range is empty: [{lo}, {hi}]"));
            }
            ends(lo).map_err(|m| format!("lower end {m}"))?;
            ends(hi).map_err(|m| format!("upper end {m}"))
        })
    }

    fn job(&self, file: &JobFile) -> Result<Job, JobError> {
        let name = &file.name;
        let valid_name = |c: char| c.is_ascii_alphanumeric() || "_-.".contains(c);
        if name.get_ref().is_empty()
            || name.get_ref().starts_with('.')
            || !name.get_ref().chars().all(valid_name)
        {
            return Err(self.error(
                name.span(),
                "name",
                "must be a non-empty folder name of letters, digits, `_`, `-` and `.`",
            ));
        }
        if name.get_ref().len() > NAME_LIMIT {
            return Err(self.error(
                name.span(),
                "name",
                format!(
                    "must be at most {NAME_LIMIT} characters (a folder name), got {}",
                    name.get_ref().len()
                ),
            ));
        }
        let kind = file
            .kind
            .as_ref()
            .map_or(JobKind::default(), |k| *k.get_ref());
        let model = self.model(&file.model, kind)?;
        let study = kind.study();
        self.foreign_sections(file, kind, study)?;
        let Settings {
            continuation,
            map,
            forced,
            region_map,
        } = study.settings(self, file, &model)?;
        let sweep = self.sweep(
            &file.sweep,
            continuation.as_ref(),
            map.as_ref(),
            forced.as_ref(),
        )?;
        if let Some(m) = &region_map {
            self.region_sweep(&file.sweep, m)?;
        }
        if let Some(f) = &forced {
            self.frequency_given(file, &model, &sweep, f)?;
            self.cycle_starts_cover(file, &model, &sweep, f)?;
        }
        let output = self.output(file, kind)?;
        Ok(Job {
            name: name.get_ref().clone(),
            kind,
            model,
            continuation,
            map,
            forced,
            region_map,
            sweep,
            output,
        })
    }

    fn model(&self, file: &ModelFile, kind: JobKind) -> Result<Model, JobError> {
        let keys: [(&Field<f64>, Parameter); 10] = [
            (&file.sigma, Parameter::Sigma),
            (&file.mu, Parameter::Mu),
            (&file.fx, Parameter::Fx),
            (&file.fy, Parameter::Fy),
            (&file.xc, Parameter::Xc),
            (&file.yc, Parameter::Yc),
            (&file.zeta, Parameter::Zeta),
            (&file.ro, Parameter::Ro),
            (&file.eps, Parameter::Eps),
            (&file.omega, Parameter::Omega),
        ];
        if let Some(physical) = &file.physical {
            if let Some((f, p)) = keys.iter().find_map(|(f, p)| given(f).map(|f| (f, p))) {
                return Err(self.error(
                    f.span(),
                    &format!("model.{p}"),
                    "the dimensionless keys of [model] cannot be combined with [model.physical]",
                ));
            }
            return self.physical(physical, kind);
        }
        let d = Model::default();
        let get = |field: &Field<f64>, p: Parameter, default: f64| {
            self.value(field, &format!("model.{p}"), default, |v| {
                forcing::admissible(p, v, kind.is_forced())
            })
        };
        Ok(Model {
            sigma: get(&file.sigma, Parameter::Sigma, d.sigma)?,
            mu: get(&file.mu, Parameter::Mu, d.mu)?,
            fx: get(&file.fx, Parameter::Fx, d.fx)?,
            fy: get(&file.fy, Parameter::Fy, d.fy)?,
            xc: get(&file.xc, Parameter::Xc, d.xc)?,
            yc: get(&file.yc, Parameter::Yc, d.yc)?,
            zeta: get(&file.zeta, Parameter::Zeta, d.zeta)?,
            ro: get(&file.ro, Parameter::Ro, d.ro)?,
            eps: get(&file.eps, Parameter::Eps, d.eps)?,
            omega: get(&file.omega, Parameter::Omega, d.omega)?,
        })
    }

    fn physical(&self, table: &Spanned<PhysicalFile>, kind: JobKind) -> Result<Model, JobError> {
        let file = table.get_ref();
        let mut p = PhysicalParams::reference();
        let fields: [(&'static str, &Field<f64>, &mut f64); 14] = [
            ("m", &file.m, &mut p.m),
            ("j", &file.j, &mut p.j),
            ("l", &file.l, &mut p.l),
            ("b", &file.b, &mut p.b),
            ("c", &file.c, &mut p.c),
            ("q", &file.q, &mut p.q),
            ("r", &file.r, &mut p.r),
            ("e", &file.e, &mut p.e),
            ("spindle_hz", &file.spindle_hz, &mut p.spindle_hz),
            ("zeta", &file.zeta, &mut p.zeta),
            ("fx", &file.fx, &mut p.fx),
            ("fy", &file.fy, &mut p.fy),
            ("xc", &file.xc, &mut p.xc),
            ("yc", &file.yc, &mut p.yc),
        ];
        let mut spans = Vec::new();
        for (name, field, slot) in fields {
            if let Some(v) = given(field) {
                *slot = *v.get_ref();
                spans.push((name, v.span()));
            }
        }
        let locate = |name: &str, message: String| {
            let span = spans
                .iter()
                .find(|(n, _)| *n == name)
                .map_or(table.span(), |(_, s)| s.clone());
            self.error(span, &format!("model.physical.{name}"), message)
        };
        let dimensionless = p.dimensionless().map_err(|e| {
            let name = match &e {
                ParamError::NotFinite { name, .. }
                | ParamError::NotPositive { name, .. }
                | ParamError::OutOfRange { name, .. } => *name,
            };
            locate(name, e.to_string())
        })?;
        if p.e != 0.0 && !kind.is_forced() {
            return Err(locate(
                "e",
                format!("must be 0, got {}: branch and map jobs are autonomous", p.e),
            ));
        }
        if p.fy == 0.0 {
            return Err(locate(
                "fy",
                parameter_value(Parameter::Fy, 0.0).unwrap_err(),
            ));
        }
        Ok(Model::from_params(&dimensionless))
    }

    fn steps(&self, file: &StepsFile, key: &str, default: Steps) -> Result<Steps, JobError> {
        let k = |name: &str| format!("{key}.{name}");
        let initial_step = self.value(
            &file.initial_step,
            &k("initial_step"),
            default.initial_step,
            positive,
        )?;
        let min_step = self.value(&file.min_step, &k("min_step"), default.min_step, positive)?;
        let max_step = self.value(&file.max_step, &k("max_step"), default.max_step, positive)?;
        let ordered = |field: &Field<f64>, name: &str| -> Result<(), JobError> {
            if min_step <= initial_step && initial_step <= max_step {
                return Ok(());
            }
            let span = given(field).map(|f| f.span());
            let message = format!("steps must satisfy min_step <= initial_step <= max_step, got {min_step}, {initial_step}, {max_step}");
            Err(match span {
                Some(s) => self.error(s, &k(name), message),
                None => JobError::file(self.path, format!("[{key}]: {message}")),
            })
        };
        if given(&file.max_step).is_some() {
            ordered(&file.max_step, "max_step")?;
        } else if given(&file.min_step).is_some() {
            ordered(&file.min_step, "min_step")?;
        } else {
            ordered(&file.initial_step, "initial_step")?;
        }
        let start_amplitude =
            match default.start_amplitude {
                Some(a) => {
                    Some(self.value(&file.start_amplitude, &k("start_amplitude"), a, positive)?)
                }
                None => match given(&file.start_amplitude) {
                    Some(f) => return Err(self.error(
                        f.span(),
                        &k("start_amplitude"),
                        "only periodic branches start with an amplitude ([continuation.periodic])",
                    )),
                    None => None,
                },
            };
        Ok(Steps {
            initial_step,
            min_step,
            max_step,
            tolerance: self.value(
                &file.tolerance,
                &k("tolerance"),
                default.tolerance,
                positive,
            )?,
            max_iterations: self.value(
                &file.max_iterations,
                &k("max_iterations"),
                default.max_iterations,
                iterations,
            )?,
            target_iterations: self.value(
                &file.target_iterations,
                &k("target_iterations"),
                default.target_iterations,
                iterations,
            )?,
            max_angle: self.value(&file.max_angle, &k("max_angle"), default.max_angle, angle)?,
            max_points: self.value(
                &file.max_points,
                &k("max_points"),
                default.max_points,
                |n| count_in(n, 2, POINTS_LIMIT),
            )?,
            start_amplitude,
        })
    }

    pub(crate) fn continuation(&self, file: &ContinuationFile) -> Result<Continuation, JobError> {
        let d = Continuation::default();
        let parameter = self.value(
            &file.parameter,
            "continuation.parameter",
            d.parameter,
            |p| parameter_value(p, p.get(&Model::default().params())),
        )?;
        let default_range = match (Continuation::default_range(parameter), given(&file.range)) {
            (Some(r), _) => r,
            (None, Some(_)) => d.range,
            (None, None) => {
                let span = given(&file.parameter).map_or(0..0, |p| p.span());
                return Err(self.error(
                    span,
                    "continuation.range",
                    format!(
                        "parameter = \"{parameter}\" has no default range: give `range = [min, max]`"
                    ),
                ));
            }
        };
        let range = self.range(&file.range, "continuation.range", default_range, |v| {
            parameter_value(parameter, v)
        })?;
        let start = self.value(&file.start, "continuation.start", range[0], |v| {
            parameter_value(parameter, v)?;
            if v < range[0] || v > range[1] {
                Err(format!(
                    "must lie in the range [{}, {}], got {v}",
                    range[0], range[1]
                ))
            } else {
                Ok(())
            }
        })?;
        let harmonics = self.value(
            &file.harmonics,
            "continuation.harmonics",
            d.harmonics,
            |h| match h {
                HarmonicsChoice::Fixed(n) if !(1..=HARMONICS_LIMIT).contains(&n) => Err(format!(
                    "must be an integer in 1..={HARMONICS_LIMIT} or \"auto\", got {n}"
                )),
                _ => Ok(()),
            },
        )?;
        let max_harmonics = self.value(
            &file.max_harmonics,
            "continuation.max_harmonics",
            d.max_harmonics,
            |n| count_in(n, 5, HARMONICS_LIMIT),
        )?;
        Ok(Continuation {
            parameter,
            range,
            start,
            harmonics,
            auto_tolerance: self.value(
                &file.auto_tolerance,
                "continuation.auto_tolerance",
                d.auto_tolerance,
                positive,
            )?,
            max_harmonics,
            floquet: file.floquet.as_ref().map_or(d.floquet, |f| *f.get_ref()),
            phase: file.phase.as_ref().map_or(d.phase, |f| *f.get_ref()),
            lambda_tolerance: self.value(
                &file.lambda_tolerance,
                "continuation.lambda_tolerance",
                d.lambda_tolerance,
                positive,
            )?,
            return_tolerance: self.value(
                &file.return_tolerance,
                "continuation.return_tolerance",
                d.return_tolerance,
                positive,
            )?,
            equilibrium: self.steps(
                &file.equilibrium,
                "continuation.equilibrium",
                d.equilibrium,
            )?,
            periodic: self.steps(&file.periodic, "continuation.periodic", d.periodic)?,
            search: match &file.search {
                Some(s) => Some(self.search(s.get_ref())?),
                None => None,
            },
            fold_starts: match &file.fold_start {
                Some(list) => self.fold_starts(list, range)?,
                None => Vec::new(),
            },
        })
    }

    pub(crate) fn map(&self, file: &MapFile) -> Result<Map, JobError> {
        let plane = file
            .plane
            .as_ref()
            .map_or(MapPlane::default(), |p| *p.get_ref());
        let d = Map::default_for(plane);
        let (x_ends, y_ends): (Check<f64>, Check<f64>) = match plane {
            MapPlane::XcYc => (finite, finite),
            MapPlane::SRo => (positive, positive),
        };
        let x_count = self.value(&file.x_count, "map.x_count", d.x_count, grid_count)?;
        let y_count = self.value(&file.y_count, "map.y_count", d.y_count, grid_count)?;
        // On the counts as they run, defaults included; blamed on a count given.
        if x_count * y_count > CELL_LIMIT {
            let (key, span) = given(&file.y_count)
                .map(|f| ("map.y_count", f.span()))
                .or_else(|| given(&file.x_count).map(|f| ("map.x_count", f.span())))
                .unwrap_or(("map.y_count", 0..0));
            return Err(self.error(
                span,
                key,
                format!(
                    "x_count * y_count must be at most {CELL_LIMIT}, got {}",
                    x_count * y_count
                ),
            ));
        }
        Ok(Map {
            plane,
            x_range: self.range(&file.x_range, "map.x_range", d.x_range, x_ends)?,
            x_count,
            y_range: self.range(&file.y_range, "map.y_range", d.y_range, y_ends)?,
            y_count,
        })
    }

    fn sweep(
        &self,
        file: &SweepFile,
        continuation: Option<&Continuation>,
        map: Option<&Map>,
        forced: Option<&Forced>,
    ) -> Result<Sweep, JobError> {
        let mut sweep = Vec::new();
        for (p, list) in file.entries() {
            let key = format!("sweep.{p}");
            let clash = match (continuation, map) {
                _ if forced.is_some() => forced.and_then(|f| forcing::sweep_clash(f, p)),
                (Some(c), _) if c.parameter == p => Some("is the continuation parameter"),
                (_, Some(m)) => match (m.plane, p) {
                    (MapPlane::XcYc, Parameter::Xc | Parameter::Yc) => {
                        Some("is a coordinate of the map plane")
                    }
                    (MapPlane::SRo, Parameter::Sigma | Parameter::Ro) => {
                        Some("is a coordinate of the map plane (s, ro)")
                    }
                    _ => None,
                },
                _ => None,
            };
            if let Some(why) = clash {
                return Err(self.error(list.span(), &key, format!("cannot be swept: it {why}")));
            }
            if list.get_ref().is_empty() {
                return Err(self.error(list.span(), &key, "needs at least one value"));
            }
            let mut values = Vec::new();
            for v in list.get_ref() {
                forcing::admissible(p, *v.get_ref(), forced.is_some())
                    .map_err(|m| self.error(v.span(), &key, m))?;
                values.push(*v.get_ref());
            }
            sweep.push((p, values));
        }
        let count = sweep
            .iter()
            .try_fold(1_usize, |n, (_, v)| n.checked_mul(v.len()))
            .filter(|&n| n <= TASK_LIMIT);
        if let (None, Some((p, list))) = (count, file.entries().last()) {
            return Err(self.error(
                list.span(),
                &format!("sweep.{p}"),
                format!("the sweep makes more than {TASK_LIMIT} tasks"),
            ));
        }
        Ok(Sweep(sweep))
    }

    fn output(&self, file: &JobFile, kind: JobKind) -> Result<Output, JobError> {
        let allowed = kind.study().tables();
        let plots = file
            .output
            .plots
            .as_ref()
            .map(|p| *p.get_ref())
            .unwrap_or(true);
        let Some(list) = &file.output.tables else {
            return Ok(Output {
                tables: allowed.to_vec(),
                plots,
            });
        };
        let mut tables = Vec::new();
        for t in list.get_ref() {
            let table = allowed
                .iter()
                .copied()
                .find(|a| a.name() == t.get_ref())
                .ok_or_else(|| {
                    let names: Vec<&str> = allowed.iter().map(|a| a.name()).collect();
                    self.error(
                        t.span(),
                        "output.tables",
                        format!(
                            "unknown table `{}` for this kind of job (expected one of {})",
                            t.get_ref(),
                            names.join(", ")
                        ),
                    )
                })?;
            if !tables.contains(&table) {
                tables.push(table);
            }
        }
        Ok(Output { tables, plots })
    }
}
