//! Every boundary through the seeds of a window: a Hopf curve from every Hopf
//! point, a fold-of-cycles curve from every cycle fold, a torus curve from
//! every torus point and a period-doubling curve from every period-doubling
//! point of the seed lines,
//! each traced once (a seed that lies on a curve already traced is skipped), and
//! the codimension-two points of all of them with the curves that meet there.

use super::boundary::{Boundary, BoundaryKind, Codim2Kind, Codim2Point};
use super::curves::{fold_events, hopf_events, turn_events};
use super::seeds::SeedLine;
use super::trace::{trace, TraceError, TraceSettings, Traced};
use super::window::Window;
use crate::codim2::{
    CycleFoldCurve, HopfCurve, PeriodDoublingCurve, TorusCurve, TwoParameterFamily,
};

/// The model in the plane, in the two forms the curves need.
#[derive(Clone, Copy)]
pub struct Plane<'a> {
    /// The rest point among the unknowns (Hopf curves).
    pub equilibria: &'a dyn TwoParameterFamily,
    /// The rest point at the origin (cycles, fold-of-cycles curves).
    pub cycles: &'a dyn TwoParameterFamily,
}

/// How a map's curves are found.
#[derive(Debug, Clone, PartialEq)]
pub struct AtlasSettings {
    /// How each curve is traced.
    pub trace: TraceSettings,
    /// Lines of the second parameter (besides the seed lines) whose crossings
    /// are located on every curve.
    pub check_lines: Vec<f64>,
    /// A seed within this distance (in units of the first parameter's range)
    /// of a crossing of its line by a traced curve of its kind (and harmonics)
    /// lies on that curve.
    pub same_curve: f64,
    /// A fold-of-cycles curve's end on a Hopf curve meets a Bautin point of it
    /// within this distance (in units of the window's sides).
    pub meeting: f64,
}

impl Default for AtlasSettings {
    /// The default trace settings, no check lines, the same curve within 1e-6
    /// of the range, curves meeting within 0.02 of the window.
    fn default() -> Self {
        Self {
            trace: TraceSettings::default(),
            check_lines: Vec::new(),
            same_curve: 1e-6,
            meeting: 0.02,
        }
    }
}

/// A seed from which no curve could be traced.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedFailure {
    /// The kind of curve.
    pub kind: BoundaryKind,
    /// The seed: `(first, second)`.
    pub seed: (f64, f64),
    /// Why.
    pub error: TraceError,
}

/// The boundaries of a window.
#[derive(Debug, Clone, PartialEq)]
pub struct Atlas {
    /// The curves, ids 1, 2, ... in the order traced (seed lines in order, on
    /// each the Hopf points, then the folds, then the torus points, then the
    /// period-doubling points, each in increasing first parameter).
    pub curves: Vec<Boundary>,
    /// Their codimension-two points and turns, curve by curve in order along it.
    pub codim2: Vec<Codim2Point>,
    /// The seeds that started no curve.
    pub failures: Vec<SeedFailure>,
}

/// Traces every boundary through the seeds `lines` in `window`.
pub fn trace_boundaries(
    plane: Plane<'_>,
    window: Window,
    lines: &[SeedLine],
    settings: &AtlasSettings,
) -> Atlas {
    let mut crossing_lines: Vec<f64> = Vec::new();
    for &line in lines.iter().map(|l| &l.second).chain(&settings.check_lines) {
        if !crossing_lines.contains(&line) {
            crossing_lines.push(line);
        }
    }
    let tolerance = settings.same_curve * (window.first[1] - window.first[0]);
    let s = &settings.trace;
    let mut atlas = Atlas {
        curves: Vec::new(),
        codim2: Vec::new(),
        failures: Vec::new(),
    };
    let add = |atlas: &mut Atlas, kind, seed, traced: Result<Traced, TraceError>| match traced {
        Ok(Traced {
            mut boundary,
            codim2,
        }) => {
            boundary.id = atlas.curves.len() + 1;
            atlas.codim2.extend(codim2.into_iter().map(|c| Codim2Point {
                curves: vec![boundary.id],
                ..c
            }));
            atlas.curves.push(boundary);
        }
        Err(error) => atlas.failures.push(SeedFailure { kind, seed, error }),
    };
    let known = |atlas: &Atlas, kind, harmonics, line: f64, first: f64| {
        atlas
            .curves
            .iter()
            .any(|c| c.kind == kind && c.harmonics == harmonics && c.passes(line, first, tolerance))
    };
    let hopf_events = hopf_events();
    let fold_events = fold_events();
    let turn_events = turn_events();
    for line in lines {
        let second = line.second;
        for h in &line.hopf {
            if known(&atlas, BoundaryKind::Hopf, None, second, h.lambda) {
                continue;
            }
            let start = || Ok(HopfCurve::start(plane.equilibria, h, second, s.scale));
            let traced = trace(
                start,
                BoundaryKind::Hopf,
                None,
                window,
                &crossing_lines,
                &hopf_events,
                s,
            );
            add(&mut atlas, BoundaryKind::Hopf, (h.lambda, second), traced);
        }
        let cycle_seeds = [
            (BoundaryKind::CycleFold, &line.folds, &fold_events),
            (BoundaryKind::Torus, &line.tori, &turn_events),
            (BoundaryKind::PeriodDoubling, &line.doublings, &turn_events),
        ];
        for (kind, seeds, events) in cycle_seeds {
            for f in seeds {
                let harmonics = Some(f.harmonics);
                let first = f.cycle.lambda;
                if known(&atlas, kind, harmonics, second, first) {
                    continue;
                }
                let (cycle, n) = (&f.cycle, f.harmonics);
                let traced = match kind {
                    BoundaryKind::Torus => trace(
                        || TorusCurve::start(plane.cycles, cycle, second, n, s.scale),
                        kind,
                        harmonics,
                        window,
                        &crossing_lines,
                        events,
                        s,
                    ),
                    BoundaryKind::PeriodDoubling => trace(
                        || PeriodDoublingCurve::start(plane.cycles, cycle, second, n, s.scale),
                        kind,
                        harmonics,
                        window,
                        &crossing_lines,
                        events,
                        s,
                    ),
                    _ => trace(
                        || CycleFoldCurve::start(plane.cycles, cycle, second, n, s.scale),
                        kind,
                        harmonics,
                        window,
                        &crossing_lines,
                        events,
                        s,
                    ),
                };
                add(&mut atlas, kind, (first, second), traced);
            }
        }
    }
    meet(&mut atlas, window, settings.meeting);
    atlas
}

/// Joins each fold-of-cycles curve's end on a Hopf curve to the nearest Bautin
/// point within `distance`: both points then name both curves.
fn meet(atlas: &mut Atlas, window: Window, distance: f64) {
    let unit = |c: &Codim2Point| window.unit(c.point.first, c.point.second);
    let ends: Vec<usize> = (0..atlas.codim2.len())
        .filter(|&k| atlas.codim2[k].kind == Codim2Kind::FoldMeetsHopf)
        .collect();
    for k in ends {
        let e = unit(&atlas.codim2[k]);
        let nearest = (0..atlas.codim2.len())
            .filter(|&j| atlas.codim2[j].kind == Codim2Kind::Bautin)
            .map(|j| {
                let b = unit(&atlas.codim2[j]);
                (j, (b[0] - e[0]).hypot(b[1] - e[1]))
            })
            .filter(|&(_, d)| d < distance)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((j, _)) = nearest {
            let (fold, hopf) = (atlas.codim2[k].curves[0], atlas.codim2[j].curves[0]);
            atlas.codim2[k].curves.push(hopf);
            if !atlas.codim2[j].curves.contains(&fold) {
                atlas.codim2[j].curves.push(fold);
            }
        }
    }
}
