//! The checks of the forced kinds: `[forced]` with its starts, readings, grid and
//! branch, the forcing keys eps and omega of `[model]` and `[sweep]`, and that
//! every task has a forcing frequency.

use std::ops::Range;

use joint_model::family::Parameter;
use toml::Spanned;

use super::{
    at_least_one, at_least_two, finite, given, grid_count, parameter_value, positive, ratio,
    Checker, HARMONICS_LIMIT,
};
use crate::job::error::JobError;
use crate::job::forced::{
    default_samples_per_period, Axis, Branch, Classify, Forced, Grid, Lyapunov, Section, Spectrum,
    Start, StartFrom, TransientChoice, AUTO_FIRST_TRANSIENT, DEFAULT_BRANCH_HARMONICS,
    DEFAULT_CYCLE_HARMONICS, DEFAULT_MAX_STEPS, DEFAULT_MAX_TRANSIENT, DEFAULT_OFFSET,
    DEFAULT_PERIODS, DEFAULT_RTOL, DEFAULT_SECTION_POINTS, DEFAULT_TIMESERIES_PERIODS,
};
use crate::job::forced_schema::{
    AxisFile, BranchFile, ClassifyFile, ForcedFile, GridFile, LyapunovFile, SectionFile, StartFile,
};
use crate::job::resolved::{Continuation, JobKind, Model, Sweep};
use crate::job::schema::JobFile;

/// Most points of one forced map (each is a run of thousands of periods).
const POINT_LIMIT: usize = 100_000;
/// Most samples of one record (four doubles each).
const SAMPLE_LIMIT: usize = 10_000_000;
/// The fewest samples per forcing period: the size of the motion and the plane
/// crossings are read between the stroboscopic points.
const MIN_SAMPLES_PER_PERIOD: usize = 4;
/// Most forcing periods of any one count (transient, record, exponents' settle and
/// renormalizations): each is integrated, about a hundred steps a period.
const PERIOD_LIMIT: usize = 1_000_000;
/// Most integrator steps allowed per integration call.
const STEP_LIMIT: usize = 1_000_000_000;
/// The longest period tried (the recurrence test costs points x periods).
const MAX_PERIOD_LIMIT: usize = 1000;
/// Most closed curves tried (each a sort of the points).
const CURVE_LIMIT: usize = 64;
/// Most spectral peaks listed per coordinate.
const PEAK_LIMIT: usize = 1000;
/// Most `[[forced.start]]` entries.
const START_LIMIT: usize = 64;
/// Most nearby starts per start.
const NEARBY_LIMIT: usize = 16;

/// `n <= limit`.
fn at_most(limit: usize) -> impl Fn(usize) -> Result<(), String> {
    move |n| {
        if n <= limit {
            Ok(())
        } else {
            Err(format!("must be at most {limit}, got {n}"))
        }
    }
}

/// `1 <= n <= limit`.
fn count_up_to(limit: usize) -> impl Fn(usize) -> Result<(), String> {
    move |n| at_least_one(n).and_then(|()| at_most(limit)(n))
}

/// The admissible values of a parameter in a job of this kind: the forcing
/// parameters only in forced jobs, eps >= 0 and omega > 0 there.
pub(super) fn admissible(p: Parameter, v: f64, forced: bool) -> Result<(), String> {
    match (p, forced) {
        (Parameter::Eps, true) => {
            finite(v)?;
            if v >= 0.0 {
                Ok(())
            } else {
                Err(format!("must be >= 0, got {v}"))
            }
        }
        (Parameter::Omega, true) => positive(v),
        _ => parameter_value(p, v),
    }
}

/// Why `p` cannot be swept in a forced job, if it cannot.
pub(super) fn sweep_clash(forced: &Forced, p: Parameter) -> Option<&'static str> {
    let on_grid = forced.grid.is_some_and(|g| match p {
        Parameter::Eps => g.eps.is_some(),
        Parameter::Omega => g.omega.is_some(),
        _ => false,
    });
    if on_grid {
        return Some("is an axis of the forced map's grid");
    }
    forced
        .branch
        .filter(|b| b.parameter == p)
        .map(|_| "is the forced branch's continuation parameter")
}

fn from_name(from: StartFrom) -> &'static str {
    match from {
        StartFrom::FixedPoint => "fixed_point",
        StartFrom::Cycle => "cycle",
        StartFrom::State => "state",
    }
}

fn finite_all<const N: usize>(v: [f64; N]) -> Result<(), String> {
    v.into_iter().try_for_each(finite)
}

fn phase(v: f64) -> Result<(), String> {
    finite(v)?;
    if (0.0..1.0).contains(&v) {
        Ok(())
    } else {
        Err(format!(
            "must lie in [0, 1) (a fraction of the period), got {v}"
        ))
    }
}

fn harmonics(n: usize) -> Result<(), String> {
    if (1..=HARMONICS_LIMIT).contains(&n) {
        Ok(())
    } else {
        Err(format!(
            "must be an integer in 1..={HARMONICS_LIMIT}, got {n}"
        ))
    }
}

fn span<T>(field: &Option<Spanned<T>>) -> Option<Range<usize>> {
    field.as_ref().map(Spanned::span)
}

impl Checker<'_> {
    /// `[forced]` of a job of the forced `kind`, resolved (its defaults when the
    /// file has none).
    pub(crate) fn forced(
        &self,
        file: &JobFile,
        kind: JobKind,
        model: &Model,
    ) -> Result<Forced, JobError> {
        let empty = Spanned::new(0..0, ForcedFile::default());
        let table = file.forced.as_ref().unwrap_or(&empty);
        let f = table.get_ref();
        let kind_span = file.kind.as_ref().map_or(0..0, Spanned::span);
        let periods = self.value(&f.periods, "forced.periods", DEFAULT_PERIODS, |n| {
            at_least_two(n)?;
            at_most(PERIOD_LIMIT)(n)
        })?;
        let samples_per_period = self.value(
            &f.samples_per_period,
            "forced.samples_per_period",
            default_samples_per_period(),
            |n| {
                if n < MIN_SAMPLES_PER_PERIOD {
                    return Err(format!(
                        "must be at least {MIN_SAMPLES_PER_PERIOD}, got {n}"
                    ));
                }
                Ok(())
            },
        )?;
        // The record's size, with the defaults filled in: named by the key given.
        if periods.saturating_mul(samples_per_period) > SAMPLE_LIMIT {
            let (place, key) = match (span(&f.samples_per_period), span(&f.periods)) {
                (Some(s), _) => (s, "forced.samples_per_period"),
                (None, Some(p)) => (p, "forced.periods"),
                (None, None) => (table.span(), "forced.periods"),
            };
            return Err(self.error(
                place,
                key,
                format!(
                    "periods * samples_per_period = {periods} * {samples_per_period} must be \
                     at most {SAMPLE_LIMIT}"
                ),
            ));
        }
        let up_to_periods = |n: usize| {
            if n <= periods {
                Ok(())
            } else {
                Err(format!(
                    "must be at most forced.periods = {periods}, got {n}"
                ))
            }
        };
        let grid = self.own_part(
            &f.grid,
            (kind, JobKind::ForcedMap),
            ("forced.grid", kind_span.clone(), "an `eps` or `omega` axis"),
            |g| self.grid(g, periods),
        )?;
        let branch = self.own_part(
            &f.branch,
            (kind, JobKind::ForcedBranch),
            ("forced.branch", kind_span, "its `parameter` and `range`"),
            |b| self.branch(b, model, samples_per_period),
        )?;
        let start = match &f.start {
            Some(list) if list.get_ref().is_empty() => {
                return Err(self.error(list.span(), "forced.start", "needs at least one start"))
            }
            Some(list) if list.get_ref().len() > START_LIMIT => {
                return Err(self.error(
                    list.span(),
                    "forced.start",
                    format!("has {} starts, at most {START_LIMIT}", list.get_ref().len()),
                ))
            }
            Some(list) => list
                .get_ref()
                .iter()
                .map(|s| self.start(s))
                .collect::<Result<_, _>>()?,
            None => vec![Start::standard()],
        };
        let transient_periods = self.value(
            &f.transient_periods,
            "forced.transient_periods",
            TransientChoice::Auto,
            |t| match t {
                TransientChoice::Fixed(n) => at_most(PERIOD_LIMIT)(n),
                TransientChoice::Auto => Ok(()),
            },
        )?;
        let max_transient_periods = match (transient_periods, given(&f.max_transient_periods)) {
            (TransientChoice::Fixed(_), Some(m)) => {
                return Err(self.error(
                    m.span(),
                    "forced.max_transient_periods",
                    "belongs to transient_periods = \"auto\"",
                ))
            }
            (TransientChoice::Fixed(_), None) => None,
            (TransientChoice::Auto, _) => Some(self.value(
                &f.max_transient_periods,
                "forced.max_transient_periods",
                DEFAULT_MAX_TRANSIENT,
                |n| {
                    if n < AUTO_FIRST_TRANSIENT {
                        return Err(format!(
                            "must be at least the first block's {AUTO_FIRST_TRANSIENT}, got {n}"
                        ));
                    }
                    at_most(PERIOD_LIMIT)(n)
                },
            )?),
        };
        if let (Some(n), false) = (given(&f.nearby_starts), kind == JobKind::ForcedMap) {
            return Err(self.error(
                n.span(),
                "forced.nearby_starts",
                "belongs to kind = \"forced_map\"",
            ));
        }
        Ok(Forced {
            transient_periods,
            max_transient_periods,
            nearby_starts: self.value(
                &f.nearby_starts,
                "forced.nearby_starts",
                0,
                at_most(NEARBY_LIMIT),
            )?,
            periods,
            samples_per_period,
            rtol: self.value(&f.rtol, "forced.rtol", DEFAULT_RTOL, ratio)?,
            max_steps: self.value(
                &f.max_steps,
                "forced.max_steps",
                DEFAULT_MAX_STEPS,
                count_up_to(STEP_LIMIT),
            )?,
            timeseries_periods: self.value(
                &f.timeseries_periods,
                "forced.timeseries_periods",
                DEFAULT_TIMESERIES_PERIODS.min(periods),
                up_to_periods,
            )?,
            start,
            lyapunov: self.lyapunov(&f.lyapunov, periods)?,
            classify: self.classify(&f.classify)?,
            section: f.section.as_ref().map(|s| self.section(s)).transpose()?,
            spectrum: self.spectrum(f)?,
            grid,
            branch,
        })
    }

    /// The sub-table `[key]` of `[forced]` that one forced kind, `owner`, needs
    /// and no other takes: resolved by `resolve` in a job of that kind (refused
    /// at `kind_span` when absent, saying it needs `what`), refused at its place
    /// in a job of another.
    fn own_part<F, T>(
        &self,
        table: &Option<Spanned<F>>,
        (kind, owner): (JobKind, JobKind),
        (key, kind_span, what): (&str, Range<usize>, &str),
        resolve: impl FnOnce(&Spanned<F>) -> Result<T, JobError>,
    ) -> Result<Option<T>, JobError> {
        match (table, kind == owner) {
            (Some(t), true) => resolve(t).map(Some),
            (None, true) => Err(self.error(
                kind_span,
                key,
                format!("kind = \"{}\" needs [{key}] with {what}", owner.name()),
            )),
            (Some(t), false) => Err(self.error(
                t.span(),
                key,
                format!("[{key}] belongs to kind = \"{}\"", owner.name()),
            )),
            (None, false) => Ok(None),
        }
    }

    fn start(&self, table: &Spanned<StartFile>) -> Result<Start, JobError> {
        let s = table.get_ref();
        let from = s
            .from
            .as_ref()
            .map_or(StartFrom::default(), |f| *f.get_ref());
        let owned = [
            ("offset", span(&s.offset), StartFrom::FixedPoint),
            ("cycle", span(&s.cycle), StartFrom::Cycle),
            ("phase", span(&s.phase), StartFrom::Cycle),
            ("range", span(&s.range), StartFrom::Cycle),
            ("harmonics", span(&s.harmonics), StartFrom::Cycle),
            ("state", span(&s.state), StartFrom::State),
        ];
        for (key, place, owner) in owned {
            if let (Some(place), true) = (place, owner != from) {
                return Err(self.error(
                    place,
                    &format!("forced.start.{key}"),
                    format!(
                        "belongs to from = \"{}\" starts, this one is from = \"{}\"",
                        from_name(owner),
                        from_name(from)
                    ),
                ));
            }
        }
        let required = |key: &str, what: &str| {
            self.error(
                table.span(),
                &format!("forced.start.{key}"),
                format!("a from = \"{}\" start needs {what}", from_name(from)),
            )
        };
        Ok(match from {
            StartFrom::FixedPoint => Start::FixedPoint {
                offset: self.value(&s.offset, "forced.start.offset", DEFAULT_OFFSET, finite_all)?,
            },
            StartFrom::Cycle => {
                let c = Continuation::default();
                let cycle = given(&s.cycle)
                    .map(|c| *c.get_ref())
                    .ok_or_else(|| required("cycle", "`cycle = \"small\"` or `\"large\"`"))?;
                Start::Cycle {
                    cycle,
                    phase: self.value(&s.phase, "forced.start.phase", 0.0, phase)?,
                    range: self.range(&s.range, "forced.start.range", c.range, finite)?,
                    harmonics: self.value(
                        &s.harmonics,
                        "forced.start.harmonics",
                        DEFAULT_CYCLE_HARMONICS,
                        harmonics,
                    )?,
                }
            }
            StartFrom::State => Start::State {
                state: given(&s.state)
                    .map(|v| {
                        finite_all(*v.get_ref())
                            .map(|()| *v.get_ref())
                            .map_err(|m| self.error(v.span(), "forced.start.state", m))
                    })
                    .ok_or_else(|| required("state", "`state = [u1, u2, u1', u2']`"))??,
            },
        })
    }

    /// `[forced.lyapunov]`: the blocks' default is the standard count but at most
    /// the renormalizations, and the two are checked together once resolved.
    fn lyapunov(&self, f: &LyapunovFile, periods: usize) -> Result<Lyapunov, JobError> {
        let d = Lyapunov::default_for(periods);
        let renormalizations = self.value(
            &f.renormalizations,
            "forced.lyapunov.renormalizations",
            d.renormalizations,
            |n| {
                at_least_two(n)?;
                at_most(PERIOD_LIMIT)(n)
            },
        )?;
        let blocks = self.value(
            &f.blocks,
            "forced.lyapunov.blocks",
            Lyapunov::default_for(renormalizations).blocks,
            |n| {
                at_least_two(n)?;
                if n <= renormalizations {
                    Ok(())
                } else {
                    Err(format!(
                        "must be at most forced.lyapunov.renormalizations = {renormalizations}, \
                         got {n}"
                    ))
                }
            },
        )?;
        Ok(Lyapunov {
            exponents: self.value(
                &f.exponents,
                "forced.lyapunov.exponents",
                d.exponents,
                |n| {
                    if (1..=4).contains(&n) {
                        Ok(())
                    } else {
                        Err(format!("must lie in 1..=4 (the state dimension), got {n}"))
                    }
                },
            )?,
            settle: self.value(
                &f.settle,
                "forced.lyapunov.settle",
                d.settle,
                at_most(PERIOD_LIMIT),
            )?,
            renormalizations,
            blocks,
        })
    }

    fn classify(&self, f: &ClassifyFile) -> Result<Classify, JobError> {
        let d = Classify::default();
        let k = |name: &str| format!("forced.classify.{name}");
        Ok(Classify {
            max_period: self.value(
                &f.max_period,
                &k("max_period"),
                d.max_period,
                count_up_to(MAX_PERIOD_LIMIT),
            )?,
            recurrence_tolerance: self.value(
                &f.recurrence_tolerance,
                &k("recurrence_tolerance"),
                d.recurrence_tolerance,
                positive,
            )?,
            max_curves: self.value(
                &f.max_curves,
                &k("max_curves"),
                d.max_curves,
                count_up_to(CURVE_LIMIT),
            )?,
            max_order_defects: self.value(
                &f.max_order_defects,
                &k("max_order_defects"),
                d.max_order_defects,
                ratio,
            )?,
            significance: self.value(
                &f.significance,
                &k("significance"),
                d.significance,
                positive,
            )?,
            zero_exponent: self.value(
                &f.zero_exponent,
                &k("zero_exponent"),
                d.zero_exponent,
                positive,
            )?,
        })
    }

    fn section(&self, table: &Spanned<SectionFile>) -> Result<Section, JobError> {
        let f = table.get_ref();
        Ok(Section {
            component: f
                .component
                .as_ref()
                .map_or(crate::job::forced::StateComponent::V1, |c| *c.get_ref()),
            level: self.value(&f.level, "forced.section.level", 0.0, finite)?,
            direction: f
                .direction
                .as_ref()
                .map_or_else(Default::default, |d| *d.get_ref()),
        })
    }

    fn spectrum(&self, f: &ForcedFile) -> Result<Spectrum, JobError> {
        let d = Spectrum::default();
        Ok(Spectrum {
            max_ratio: self.value(
                &f.spectrum.max_ratio,
                "forced.spectrum.max_ratio",
                d.max_ratio,
                positive,
            )?,
            peaks: self.value(
                &f.spectrum.peaks,
                "forced.spectrum.peaks",
                d.peaks,
                at_most(PEAK_LIMIT),
            )?,
        })
    }

    fn axis(&self, table: &Spanned<AxisFile>, p: Parameter) -> Result<Axis, JobError> {
        let key = |name: &str| format!("forced.grid.{p}.{name}");
        let f = table.get_ref();
        let needs = |name: &str| {
            self.error(
                table.span(),
                &key(name),
                "an axis needs its `range` and `count`",
            )
        };
        let range = given(&f.range).ok_or_else(|| needs("range"))?;
        let count = given(&f.count).ok_or_else(|| needs("count"))?;
        Ok(Axis {
            range: self.range(&f.range, &key("range"), *range.get_ref(), |v| {
                admissible(p, v, true)
            })?,
            count: self.value(&f.count, &key("count"), *count.get_ref(), grid_count)?,
        })
    }

    fn grid(&self, table: &Spanned<GridFile>, periods: usize) -> Result<Grid, JobError> {
        let f = table.get_ref();
        let eps = f
            .eps
            .as_ref()
            .map(|a| self.axis(a, Parameter::Eps))
            .transpose()?;
        let omega = f
            .omega
            .as_ref()
            .map(|a| self.axis(a, Parameter::Omega))
            .transpose()?;
        let count = |a: Option<Axis>| a.map_or(1, |a| a.count);
        if eps.is_none() && omega.is_none() {
            return Err(self.error(
                table.span(),
                "forced.grid",
                "needs an axis: [forced.grid.eps] or [forced.grid.omega]",
            ));
        }
        if count(eps).saturating_mul(count(omega)) > POINT_LIMIT {
            return Err(self.error(
                table.span(),
                "forced.grid",
                format!("the grid has more than {POINT_LIMIT} points"),
            ));
        }
        Ok(Grid {
            eps,
            omega,
            section_points: self.value(
                &f.section_points,
                "forced.grid.section_points",
                DEFAULT_SECTION_POINTS.min(periods),
                |n| {
                    if n <= periods {
                        Ok(())
                    } else {
                        Err(format!(
                            "must be at most forced.periods = {periods}, got {n}"
                        ))
                    }
                },
            )?,
        })
    }

    fn branch(
        &self,
        table: &Spanned<BranchFile>,
        model: &Model,
        samples_per_period: usize,
    ) -> Result<Branch, JobError> {
        let f = table.get_ref();
        let parameter = given(&f.parameter).ok_or_else(|| {
            self.error(
                table.span(),
                "forced.branch.parameter",
                "a forced branch needs `parameter = \"omega\"` or `\"eps\"`",
            )
        })?;
        let p = *parameter.get_ref();
        let value = match p {
            Parameter::Eps => model.eps,
            Parameter::Omega => model.omega,
            _ => {
                return Err(self.error(
                    parameter.span(),
                    "forced.branch.parameter",
                    format!("must be \"omega\" or \"eps\", got \"{p}\""),
                ))
            }
        };
        let range = given(&f.range).ok_or_else(|| {
            self.error(
                table.span(),
                "forced.branch.range",
                "a forced branch needs its `range`",
            )
        })?;
        let range = self.range(&f.range, "forced.branch.range", *range.get_ref(), |v| {
            admissible(p, v, true)
        })?;
        if value < range[0] || value > range[1] {
            return Err(self.error(
                f.range.as_ref().map_or(table.span(), Spanned::span),
                "forced.branch.range",
                format!("must contain the model's {p} = {value}, where the branch starts"),
            ));
        }
        let d = Continuation::default();
        Ok(Branch {
            parameter: p,
            range,
            harmonics: self.value(
                &f.harmonics,
                "forced.branch.harmonics",
                DEFAULT_BRANCH_HARMONICS,
                |n| {
                    harmonics(n)?;
                    // The start's coefficients are read from the samples of one period.
                    if 2 * n < samples_per_period {
                        Ok(())
                    } else {
                        Err(format!(
                            "must be below forced.samples_per_period / 2 = {}, got {n}",
                            samples_per_period / 2
                        ))
                    }
                },
            )?,
            floquet: f.floquet.as_ref().map_or(d.floquet, |v| *v.get_ref()),
            lambda_tolerance: self.value(
                &f.lambda_tolerance,
                "forced.branch.lambda_tolerance",
                d.lambda_tolerance,
                positive,
            )?,
            steps: self.steps(&f.steps, "forced.branch.steps", Branch::steps())?,
        })
    }

    /// Every task's xc lies inside the continuation range of every cycle start
    /// (the cycles are found by continuation in xc over it), the model's or each
    /// swept value.
    pub(super) fn cycle_starts_cover(
        &self,
        file: &JobFile,
        model: &Model,
        sweep: &Sweep,
        forced: &Forced,
    ) -> Result<(), JobError> {
        let xcs = sweep
            .0
            .iter()
            .find(|(p, _)| *p == Parameter::Xc)
            .map_or_else(|| vec![model.xc], |(_, v)| v.clone());
        let tables = file
            .forced
            .as_ref()
            .and_then(|f| f.get_ref().start.as_ref())
            .map(|list| list.get_ref().as_slice())
            .unwrap_or_default();
        for (i, start) in forced.start.iter().enumerate() {
            let Start::Cycle { range, .. } = start else {
                continue;
            };
            if let Some(xc) = xcs.iter().find(|&&x| x < range[0] || x > range[1]) {
                let place = tables.get(i).map_or(0..0, |t| {
                    span(&t.get_ref().range).unwrap_or_else(|| t.span())
                });
                return Err(self.error(
                    place,
                    "forced.start.range",
                    format!(
                        "start {i}: xc = {xc} lies outside the cycle continuation's range \
                         [{}, {}]",
                        range[0], range[1]
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Every task of a forced job needs a forcing frequency: from the model, a
    /// sweep, the grid or the branch.
    pub(super) fn frequency_given(
        &self,
        file: &JobFile,
        model: &Model,
        sweep: &Sweep,
        forced: &Forced,
    ) -> Result<(), JobError> {
        let swept = sweep.0.iter().any(|(p, _)| *p == Parameter::Omega);
        let gridded = forced.grid.is_some_and(|g| g.omega.is_some());
        if model.omega > 0.0 || swept || gridded {
            return Ok(());
        }
        let physical = file.model.physical.as_ref();
        let (place, key) = match (physical, &file.model.omega) {
            (Some(p), _) => (
                span(&p.get_ref().spindle_hz).unwrap_or(p.span()),
                "model.physical.spindle_hz",
            ),
            (None, Some(o)) => (o.span(), "model.omega"),
            (None, None) => (
                file.kind.as_ref().map_or(0..0, Spanned::span),
                "model.omega",
            ),
        };
        Err(self.error(
            place,
            key,
            "a forced job needs a forcing frequency > 0: set model.omega (or \
             model.physical.spindle_hz), or sweep it, or make it a grid axis",
        ))
    }
}
