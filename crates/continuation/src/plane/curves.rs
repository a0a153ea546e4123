//! The kinds of boundary on the plane tracer: the codim2 module's extended
//! systems ([`HopfCurve`], [`CycleFoldCurve`], [`TorusCurve`],
//! [`PeriodDoublingCurve`]) read as plane
//! points, and the test functions of the codimension-two points (Bautin,
//! Bogdanov-Takens, zero-Hopf; cusps of fold curves) and turns met along each.

use super::boundary::{BoundaryPoint, Codim2Kind, Measure};
use super::trace::{BoundaryProblem, SignChange};
use crate::arclength::{Point, ProblemError};
use crate::codim2::{
    Codim2Error, CycleFoldCurve, HopfCurve, PeriodDoublingCurve, TorusCurve, TwoParameterFamily,
};

impl<F: TwoParameterFamily + ?Sized> BoundaryProblem for HopfCurve<'_, F> {
    /// The point with `l1` and `det K_t`; a failing normal form leaves them
    /// out (the curve goes on), a model failing at the parameters ends it.
    fn boundary_point(&mut self, p: &Point) -> Result<BoundaryPoint, ProblemError> {
        let c = self.point(p);
        let measure = match self.tests(&c) {
            Ok(t) => Measure::Hopf {
                l1: Some(t.lyapunov.l1),
                zero_hopf: Some(t.zero_hopf),
            },
            Err(Codim2Error::Family(e)) => return Err(e.into()),
            Err(_) => Measure::Hopf {
                l1: None,
                zero_hopf: None,
            },
        };
        Ok(BoundaryPoint {
            first: c.first,
            second: c.second,
            omega: c.omega,
            turning: c.turning,
            measure,
        })
    }

    fn start_direction(&self, up: bool) -> Vec<f64> {
        self.direction(up)
    }
}

impl<F: TwoParameterFamily + ?Sized> BoundaryProblem for CycleFoldCurve<'_, F> {
    /// The point with its amplitude and cusp coefficient; a failing cusp
    /// coefficient is left out (the curve goes on), a model failing at the
    /// parameters ends it.
    fn boundary_point(&mut self, p: &Point) -> Result<BoundaryPoint, ProblemError> {
        let c = self.point(p);
        let cusp = match self.tests(&c) {
            Ok(t) => Some(t.cusp),
            Err(Codim2Error::Family(e)) => return Err(e.into()),
            Err(_) => None,
        };
        Ok(BoundaryPoint {
            first: c.first,
            second: c.second,
            omega: c.omega,
            turning: c.turning,
            measure: Measure::CycleFold {
                amplitude: c.amplitude,
                cusp,
            },
        })
    }

    fn start_direction(&self, up: bool) -> Vec<f64> {
        self.direction(up)
    }
}

impl<F: TwoParameterFamily + ?Sized> BoundaryProblem for TorusCurve<'_, F> {
    fn boundary_point(&mut self, p: &Point) -> Result<BoundaryPoint, ProblemError> {
        let c = self.point(p);
        Ok(BoundaryPoint {
            first: c.first,
            second: c.second,
            omega: c.omega,
            turning: c.turning,
            measure: Measure::Torus {
                angle: c.angle,
                resonance: c.resonance,
            },
        })
    }

    fn start_direction(&self, up: bool) -> Vec<f64> {
        self.direction(up)
    }
}

impl<F: TwoParameterFamily + ?Sized> BoundaryProblem for PeriodDoublingCurve<'_, F> {
    fn boundary_point(&mut self, p: &Point) -> Result<BoundaryPoint, ProblemError> {
        let c = self.point(p);
        Ok(BoundaryPoint {
            first: c.first,
            second: c.second,
            omega: c.omega,
            turning: c.turning,
            measure: Measure::PeriodDoubling,
        })
    }

    fn start_direction(&self, up: bool) -> Vec<f64> {
        self.direction(up)
    }
}

fn turn_first(p: &BoundaryPoint) -> Option<f64> {
    Some(p.turning[0])
}

fn turn_second(p: &BoundaryPoint) -> Option<f64> {
    Some(p.turning[1])
}

/// The turns of every curve in either parameter.
const TURNS: [SignChange; 2] = [
    SignChange {
        kind: Codim2Kind::TurnFirst,
        test: turn_first,
    },
    SignChange {
        kind: Codim2Kind::TurnSecond,
        test: turn_second,
    },
];

/// The events of a Hopf curve: Bautin (`l1` through zero), Bogdanov-Takens (`w`
/// through zero), zero-Hopf (`det K_t` through zero), and the turns.
pub(crate) fn hopf_events() -> Vec<SignChange> {
    let mut events = vec![
        SignChange {
            kind: Codim2Kind::Bautin,
            test: |p| match p.measure {
                Measure::Hopf { l1, .. } => l1,
                _ => None,
            },
        },
        SignChange {
            kind: Codim2Kind::BogdanovTakens,
            test: |p| Some(p.omega),
        },
        SignChange {
            kind: Codim2Kind::ZeroHopf,
            test: |p| match p.measure {
                Measure::Hopf { zero_hopf, .. } => zero_hopf,
                _ => None,
            },
        },
    ];
    events.extend(TURNS);
    events
}

/// The events of a fold-of-cycles curve: its cusps (the quadratic coefficient
/// through zero) and its turns (its end on a Hopf curve is a stop of the walk).
pub(crate) fn fold_events() -> Vec<SignChange> {
    let mut events = vec![SignChange {
        kind: Codim2Kind::Cusp,
        test: |p| match p.measure {
            Measure::CycleFold { cusp, .. } => cusp,
            _ => None,
        },
    }];
    events.extend(TURNS);
    events
}

/// The events of a torus or period-doubling curve: its turns (a torus curve's
/// strong resonances end its walk, [`super::trace`]).
pub(crate) fn turn_events() -> Vec<SignChange> {
    TURNS.into()
}
