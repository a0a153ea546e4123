//! Tracing one boundary curve on the one branch driver ([`crate::driver::follow`]):
//! the curve as a [`Branch`] whose points are [`BoundaryPoint`]s, its events
//! (codimension-two points and turns as sign changes of test functions, the
//! crossings of given lines, the exit from the window), its own stops (outside
//! the window, back at its start, shrunk onto a Hopf curve), and the walk in both
//! directions from a seed joined into one curve.

use std::marker::PhantomData;

use super::boundary::{
    Boundary, BoundaryKind, BoundaryPoint, Codim2Kind, Codim2Point, Crossing, CurveEnd, Measure,
};
use super::window::Window;
use crate::arclength::{Point, Problem, ProblemError, Settings, TrackError};
use crate::codim2::Codim2Error;
use crate::driver::{
    self, Branch, BranchEnd, Candidate, Event, Limits, LocateError, Start, Step, Stop,
};

/// How curves are traced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceSettings {
    /// Step control of the extended systems.
    pub arclength: Settings,
    /// Points per walk (each curve is walked twice, once each way).
    pub max_points: usize,
    /// Events are located to this tolerance in the first parameter.
    pub lambda_tolerance: f64,
    /// A typical displacement (the unknowns are scaled by it).
    pub scale: f64,
    /// A fold-of-cycles curve ends on a Hopf curve where its first-harmonic
    /// amplitude falls below this many `scale`s.
    pub shrink_amplitude: f64,
    /// A curve is closed when, after running at least ten times this far in
    /// the plane (in units of the window's sides), it passes its start within
    /// this distance in the space of its unknowns and first parameter.
    pub closure: f64,
}

impl Default for TraceSettings {
    /// Steps of 0.01 up to 0.05, 3000 points a walk, events to 1e-11, ends on a
    /// Hopf curve below 5e-3 of the scale, closure within 1e-3 of the window.
    fn default() -> Self {
        Self {
            arclength: Settings {
                initial_step: 0.01,
                max_step: 0.05,
                ..Settings::default()
            },
            max_points: 3000,
            lambda_tolerance: 1e-11,
            scale: 1.0,
            shrink_amplitude: 5e-3,
            closure: 1e-3,
        }
    }
}

/// An extended system of a boundary curve, read as plane points.
pub(crate) trait BoundaryProblem: Problem {
    /// The plane point of a tracker point, with the curve's test quantities.
    fn boundary_point(&mut self, p: &Point) -> Result<BoundaryPoint, ProblemError>;
    /// The start direction: towards growing (`up`) or falling second parameter.
    fn start_direction(&self, up: bool) -> Vec<f64>;
}

/// Why a curve could not be traced from its seed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TraceError {
    /// The extended system could not be set up at the seed.
    #[error(transparent)]
    Setup(#[from] Codim2Error),
    /// The start did not converge.
    #[error(transparent)]
    Start(#[from] TrackError),
}

/// What a walk locates.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Found {
    Codim2(Codim2Kind, BoundaryPoint, f64),
    Crossing(Crossing),
    Edge(BoundaryPoint),
    Closed,
    OnHopf(BoundaryPoint),
    /// A torus curve's end within the step after this point, where its critical
    /// pair meets at +1 or -1.
    Resonance(Codim2Kind, BoundaryPoint),
}

/// One walk of a curve as a [`Branch`].
pub(crate) struct Walk<'s, P> {
    window: Window,
    settings: &'s TraceSettings,
    /// The start: its unknowns and parameter (set at the first step).
    start: Option<(Vec<f64>, f64)>,
    /// The distance run so far (unit coordinates).
    travelled: f64,
    problem: PhantomData<P>,
}

/// A torus curve within this `|sin theta|` of a strong resonance has reached
/// it (theta grows as the square root of the distance from a 1:1 point, so
/// the point is within about 1e-6 of it along the curve).
const RESONANCE: f64 = 1e-3;

impl<P: BoundaryProblem> Branch for Walk<'_, P> {
    type Problem = P;
    type Value = BoundaryPoint;
    type Found = Found;

    fn evaluate(&mut self, problem: &mut P, point: &Point) -> Result<BoundaryPoint, ProblemError> {
        problem.boundary_point(point)
    }

    fn stop(&mut self, step: &Step<'_, BoundaryPoint>) -> Option<Stop<Found>> {
        let (b, a) = (step.before_value, step.after_value);
        let end = BranchEnd::ParameterRange { lambda: a.first };
        if !self.window.contains(b.first, b.second) {
            return Some(Stop { end, found: None });
        }
        if let Measure::CycleFold { amplitude, .. } = a.measure {
            if amplitude < self.settings.shrink_amplitude * self.settings.scale {
                let found = Some(Found::OnHopf(*a));
                return Some(Stop { end, found });
            }
        }
        // At a strong resonance the critical pair turns real: past it the
        // pencil's singular pair is the mirror of the curve already walked (beta
        // of the other sign). The torus system is singular there, so the point
        // cannot be located by bisection: the curve ends at its last point
        // before. A curve that comes at the resonance tangentially (along a
        // fold curve) stalls short of the sign change, its steps shrinking as
        // the system turns singular: within RESONANCE of it, it has arrived.
        if let (
            Measure::Torus {
                angle,
                resonance: r,
            },
            Measure::Torus { resonance: s, .. },
        ) = (b.measure, a.measure)
        {
            // The last point kept (`b`) is the end either way: past the sign
            // change, or within RESONANCE of it and still coming nearer.
            let near = r.abs() < RESONANCE && s.abs() < r.abs();
            if r * s < 0.0 || near {
                let kind = if angle.cos() > 0.0 {
                    Codim2Kind::Resonance1To1
                } else {
                    Codim2Kind::Resonance1To2
                };
                let found = Some(Found::Resonance(kind, *b));
                return Some(Stop { end, found });
            }
        }
        let (before, after) = (step.before, step.after);
        let start = self
            .start
            .get_or_insert_with(|| (before.x.clone(), before.lambda));
        let (p, q) = (
            self.window.unit(b.first, b.second),
            self.window.unit(a.first, a.second),
        );
        // Run far enough before this step: the first steps start at the start.
        let far = self.travelled > 10.0 * self.settings.closure;
        self.travelled += (q[0] - p[0]).hypot(q[1] - p[1]);
        if far && distance_to_segment(start, before, after) < self.settings.closure {
            let found = Some(Found::Closed);
            return Some(Stop { end, found });
        }
        None
    }
}

/// The distance from the point `x` to the chord `[p, q]` in the space of the
/// unknowns and the parameter: a closed curve passes its start to the chord's
/// sag, and two curves whose projections on the plane touch (the two branches at
/// a cusp) stay apart there.
fn distance_to_segment(x: &(Vec<f64>, f64), p: &Point, q: &Point) -> f64 {
    let coordinates = |v: &[f64], l: f64| v.iter().copied().chain(std::iter::once(l)).collect();
    let (x, p, q): (Vec<f64>, Vec<f64>, Vec<f64>) = (
        coordinates(&x.0, x.1),
        coordinates(&p.x, p.lambda),
        coordinates(&q.x, q.lambda),
    );
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(u, v)| u * v).sum::<f64>();
    let d: Vec<f64> = q.iter().zip(&p).map(|(a, b)| a - b).collect();
    let r: Vec<f64> = x.iter().zip(&p).map(|(a, b)| a - b).collect();
    let length = dot(&d, &d);
    let t = if length > 0.0 {
        (dot(&r, &d) / length).clamp(0.0, 1.0)
    } else {
        0.0
    };
    r.iter()
        .zip(&d)
        .map(|(a, b)| (a - t * b).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// A codimension-two point or turn: a test function of the curve point that
/// changes sign there (`None` where it is not defined).
pub(crate) struct SignChange {
    pub kind: Codim2Kind,
    pub test: fn(&BoundaryPoint) -> Option<f64>,
}

impl<P: BoundaryProblem> Event<Walk<'_, P>> for SignChange {
    fn detect(&self, step: &Step<'_, BoundaryPoint>) -> Option<f64> {
        let before = (self.test)(step.before_value)?;
        let after = (self.test)(step.after_value)?;
        (before * after < 0.0).then_some(before)
    }

    fn test(&self, at: &mut Candidate<'_, Walk<'_, P>>) -> Result<f64, LocateError> {
        (self.test)(at.value()?).ok_or(LocateError::Lost(self.kind.name()))
    }

    fn record(
        &self,
        at: &mut Candidate<'_, Walk<'_, P>>,
        test: f64,
        _: &Step<'_, BoundaryPoint>,
    ) -> Result<Found, LocateError> {
        Ok(Found::Codim2(self.kind, *at.value()?, test))
    }
}

/// The crossing of the line `second = line`.
struct LineCrossing(f64);

impl<P: BoundaryProblem> Event<Walk<'_, P>> for LineCrossing {
    fn detect(&self, step: &Step<'_, BoundaryPoint>) -> Option<f64> {
        let before = step.before_value.second - self.0;
        let after = step.after_value.second - self.0;
        (before * after < 0.0).then_some(before)
    }

    fn test(&self, at: &mut Candidate<'_, Walk<'_, P>>) -> Result<f64, LocateError> {
        Ok(at.value()?.second - self.0)
    }

    fn record(
        &self,
        at: &mut Candidate<'_, Walk<'_, P>>,
        _: f64,
        _: &Step<'_, BoundaryPoint>,
    ) -> Result<Found, LocateError> {
        Ok(Found::Crossing(Crossing {
            line: self.0,
            first: at.value()?.first,
        }))
    }
}

/// The exit from the window: [`Window::margin`] through zero.
struct Edge(Window);

impl<P: BoundaryProblem> Event<Walk<'_, P>> for Edge {
    fn detect(&self, step: &Step<'_, BoundaryPoint>) -> Option<f64> {
        let before = self
            .0
            .margin(step.before_value.first, step.before_value.second);
        let after = self
            .0
            .margin(step.after_value.first, step.after_value.second);
        (before > 0.0 && after <= 0.0).then_some(before)
    }

    fn test(&self, at: &mut Candidate<'_, Walk<'_, P>>) -> Result<f64, LocateError> {
        let v = at.value()?;
        Ok(self.0.margin(v.first, v.second))
    }

    fn record(
        &self,
        at: &mut Candidate<'_, Walk<'_, P>>,
        _: f64,
        _: &Step<'_, BoundaryPoint>,
    ) -> Result<Found, LocateError> {
        Ok(Found::Edge(*at.value()?))
    }
}

/// What one walk gave.
struct Walked {
    points: Vec<BoundaryPoint>,
    found: Vec<Found>,
    end: CurveEnd,
}

/// A traced curve before it gets its id: the curve, and its codimension-two
/// points in order along it.
pub(crate) struct Traced {
    pub boundary: Boundary,
    pub codim2: Vec<Codim2Point>,
}

/// What starts a curve: its extended system, unknowns and first parameter.
pub(crate) type Started<P> = Result<(P, Vec<f64>, f64), Codim2Error>;

/// Traces the curve of `kind` through a seed both ways from the start that
/// `start` makes (called once per walk), locating `events` and the crossings of
/// `lines`; a curve that closes on its first walk is not walked back.
pub(crate) fn trace<P: BoundaryProblem>(
    start: impl Fn() -> Started<P>,
    kind: BoundaryKind,
    harmonics: Option<usize>,
    window: Window,
    lines: &[f64],
    events: &[SignChange],
    settings: &TraceSettings,
) -> Result<Traced, TraceError> {
    let crossings: Vec<LineCrossing> = lines.iter().map(|&l| LineCrossing(l)).collect();
    let edge = Edge(window);
    let mut list: Vec<&dyn Event<Walk<'_, P>>> = vec![&edge];
    list.extend(events.iter().map(|e| e as &dyn Event<Walk<'_, P>>));
    list.extend(crossings.iter().map(|e| e as &dyn Event<Walk<'_, P>>));
    let walk = |up: bool| -> Result<Walked, TraceError> {
        let (problem, x, lambda) = start()?;
        let direction = problem.start_direction(up);
        let mut branch = Walk {
            window,
            settings,
            start: None,
            travelled: 0.0,
            problem: PhantomData,
        };
        let limits = Limits {
            lambda_min: window.first[0],
            lambda_max: window.first[1],
            max_points: settings.max_points,
            lambda_tolerance: settings.lambda_tolerance,
        };
        let from = Start {
            x: &x,
            lambda,
            direction: &direction,
        };
        let run = driver::follow(
            &mut branch,
            problem,
            from,
            settings.arclength,
            &limits,
            &list,
            &mut (),
        )?;
        let end = curve_end(&run.end, &run.found, run.points.last());
        Ok(Walked {
            points: run.points,
            found: run.found,
            end,
        })
    };
    let forward = walk(true)?;
    let (backward, ends) = if forward.end == CurveEnd::Closed {
        (None, [CurveEnd::Closed, CurveEnd::Closed])
    } else {
        let back = walk(false)?;
        let ends = [back.end.clone(), forward.end.clone()];
        (Some(back), ends)
    };
    let seed = (forward.points[0].first, forward.points[0].second);
    let mut found = Vec::new();
    // A start on a line crosses it: no step there changes the line's sign.
    if lines.contains(&seed.1) {
        found.push(Found::Crossing(Crossing {
            line: seed.1,
            first: seed.0,
        }));
    }
    let mut points = Vec::new();
    if let Some(back) = backward {
        points.extend(back.points.into_iter().rev());
        points.pop();
        found.extend(back.found.into_iter().rev());
    }
    points.extend(forward.points);
    found.extend(forward.found);
    let mut crossings = Vec::new();
    let mut codim2 = Vec::new();
    for f in found {
        match f {
            Found::Crossing(c) => crossings.push(c),
            Found::Codim2(kind, point, coefficient)
                if window.contains(point.first, point.second) =>
            {
                codim2.push(Codim2Point {
                    kind,
                    point,
                    coefficient,
                    curves: Vec::new(),
                })
            }
            Found::Resonance(kind, point) => codim2.push(Codim2Point {
                kind,
                point,
                coefficient: match point.measure {
                    Measure::Torus { resonance, .. } => resonance,
                    _ => 0.0,
                },
                curves: Vec::new(),
            }),
            Found::OnHopf(point) => codim2.push(Codim2Point {
                kind: Codim2Kind::FoldMeetsHopf,
                point,
                coefficient: match point.measure {
                    Measure::CycleFold { amplitude, .. } => amplitude,
                    _ => 0.0,
                },
                curves: Vec::new(),
            }),
            _ => {}
        }
    }
    Ok(Traced {
        boundary: Boundary {
            id: 0,
            kind,
            harmonics,
            points,
            crossings,
            ends,
            seed,
        },
        codim2,
    })
}

/// The end of a walk from the driver's end and what the walk located.
fn curve_end(end: &BranchEnd, found: &[Found], last: Option<&BoundaryPoint>) -> CurveEnd {
    let at = |p: &BoundaryPoint| (p.first, p.second);
    match found.last() {
        Some(Found::Closed) => return CurveEnd::Closed,
        Some(Found::OnHopf(p)) => {
            let (first, second) = at(p);
            return CurveEnd::OnHopfCurve { first, second };
        }
        Some(Found::Resonance(_, p)) => {
            let (first, second) = at(p);
            return CurveEnd::Resonance { first, second };
        }
        _ => {}
    }
    let edge = found.iter().rev().find_map(|f| match f {
        Found::Edge(p) => Some(at(p)),
        _ => None,
    });
    match end {
        BranchEnd::MaxPoints => CurveEnd::MaxPoints,
        BranchEnd::Failed { reason, .. } => {
            let (first, second) = last.map_or((f64::NAN, f64::NAN), at);
            CurveEnd::Failed {
                first,
                second,
                reason: reason.to_string(),
            }
        }
        _ => {
            let (first, second) = edge.or(last.map(at)).unwrap_or((f64::NAN, f64::NAN));
            CurveEnd::Edge { first, second }
        }
    }
}
