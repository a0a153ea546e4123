//! The (xc, yc) plane of the reference set, shared by the two-parameter tests:
//! the window, the two-parameter family, and 1-D studies along xc at one yc.

#![allow(dead_code)]

use continuation::arclength::{Point, Problem, Settings, Tracker};
use continuation::codim2::{CycleFoldCurve, CycleFoldPoint, HopfCurve, HopfCurvePoint};
use continuation::equilibrium::{equilibrium_branch, EquilibriumSettings, HopfPoint};
use continuation::periodic::{
    branch_from_hopf, FloquetMethod, PeriodicBranch, PeriodicSettings, PhaseCondition,
};
use continuation::plane::{
    trace_boundaries, Atlas, AtlasSettings, Plane, SeedLine, TraceSettings, Window,
};
use joint_model::family::{Coordinates, JointFamily2, Parameter};
use joint_model::{FixedPoint, NormalizedParams};

/// Harmonics of every cycle in these tests (the paper's n = 5).
pub const HARMONICS: usize = 5;

/// The window of the map: xc in [-3, 0], yc in [1.2, 3.2].
pub const XC: (f64, f64) = (-3.0, 0.0);
pub const YC: (f64, f64) = (1.2, 3.2);

pub fn plane() -> JointFamily2 {
    JointFamily2 {
        base: NormalizedParams::reference(),
        first: Parameter::Xc,
        second: Parameter::Yc,
        coordinates: Coordinates::Absolute,
    }
}

/// The curves `continuation::plane` traces through `seeds` over `window` in the
/// (xc, yc) plane of `base` (its default trace settings at the scale `base.ro`),
/// with their crossings of the seed lines and of `check_lines`.
pub fn trace_map(
    base: NormalizedParams,
    window: Window,
    seeds: &[SeedLine],
    check_lines: &[f64],
) -> Atlas {
    let equilibria = JointFamily2 { base, ..plane() };
    let cycles = JointFamily2 {
        coordinates: Coordinates::Relative,
        ..equilibria
    };
    let settings = AtlasSettings {
        trace: TraceSettings {
            scale: base.ro,
            ..TraceSettings::default()
        },
        check_lines: check_lines.to_vec(),
        ..AtlasSettings::default()
    };
    let plane = Plane {
        equilibria: &equilibria,
        cycles: &cycles,
    };
    trace_boundaries(plane, window, seeds, &settings)
}

pub fn ro() -> f64 {
    NormalizedParams::reference().ro
}

/// The Hopf points of the 1-D study along xc over the window at `yc`.
pub fn line_study(yc: f64) -> Vec<HopfPoint> {
    let x0 = FixedPoint::solve(&NormalizedParams::reference().with_tool(XC.0, yc))
        .unwrap()
        .z;
    let settings = EquilibriumSettings {
        arclength: Settings {
            max_step: 0.02,
            ..Settings::default()
        },
        lambda_min: XC.0,
        lambda_max: XC.1,
        max_points: 2000,
        scale: ro(),
        lambda_tolerance: 1e-11,
    };
    equilibrium_branch(&plane().line(yc), &x0, XC.0, true, &settings)
        .unwrap()
        .hopf
}

/// Whether the cycles born at `hopf` (a Hopf point of the line at `yc`) are
/// stable, read from the harmonic-balance branch started there (Hill multipliers
/// at its sixth point, amplitude ~0.05 ro).
pub fn hb_cycles_stable(yc: f64, hopf: &HopfPoint) -> bool {
    hb_branch(yc, hopf, 8, (0.002, 0.005)).points[5].stable
}

/// The cycle branch (n = 5, Hill multipliers) born at `hopf` on the line at `yc`,
/// up to `max_points` points, with the initial and largest arclength steps.
pub fn hb_branch(
    yc: f64,
    hopf: &HopfPoint,
    max_points: usize,
    steps: (f64, f64),
) -> PeriodicBranch {
    let family = JointFamily2 {
        coordinates: Coordinates::Relative,
        ..plane()
    }
    .line(yc);
    let settings = periodic_settings(
        max_points,
        Settings {
            initial_step: steps.0,
            max_step: steps.1,
            ..Settings::default()
        },
    );
    let relative = HopfPoint {
        x: vec![0.0; 2],
        ..hopf.clone()
    };
    branch_from_hopf(&family, &relative, &settings).unwrap()
}

/// The settings of every cycle branch of these tests: n = 5, Hill multipliers,
/// the window's xc, up to `max_points` points with the arclength steps `steps`.
pub fn periodic_settings(max_points: usize, steps: Settings) -> PeriodicSettings {
    PeriodicSettings {
        harmonics: HARMONICS,
        scale: ro(),
        phase: PhaseCondition::FirstSine,
        floquet: FloquetMethod::Hill,
        arclength: steps,
        lambda_min: XC.0,
        lambda_max: XC.1,
        max_points,
        start_amplitude: 0.01,
        lambda_tolerance: 1e-11,
    }
}

/// The arclength steps the curves of these tests are traced with.
pub fn curve_steps() -> Settings {
    Settings {
        initial_step: 0.01,
        max_step: 0.05,
        ..Settings::default()
    }
}

/// A tracker on the fold-of-cycles curve of `family` through `fold` (a fold of
/// the line at `yc`), leaving it towards growing (`up`) or falling yc.
pub fn fold_curve_tracker<'a>(
    family: &'a JointFamily2,
    fold: &continuation::periodic::CyclePoint,
    yc: f64,
    up: bool,
) -> Tracker<CycleFoldCurve<'a, JointFamily2>> {
    let (problem, x0, xc0) = CycleFoldCurve::start(family, fold, yc, HARMONICS, ro()).unwrap();
    let direction = problem.direction(up);
    Tracker::start(problem, curve_steps(), &x0, xc0, &direction).unwrap()
}

/// A curve problem whose tracker points read as curve points.
pub trait CurvePoints: Problem {
    /// The curve point type.
    type Point;
    /// The curve point of a tracker point.
    fn curve_point(&self, p: &Point) -> Self::Point;
}

impl CurvePoints for HopfCurve<'_, JointFamily2> {
    type Point = HopfCurvePoint;
    fn curve_point(&self, p: &Point) -> HopfCurvePoint {
        self.point(p)
    }
}

impl CurvePoints for CycleFoldCurve<'_, JointFamily2> {
    type Point = CycleFoldPoint;
    fn curve_point(&self, p: &Point) -> CycleFoldPoint {
        self.point(p)
    }
}

/// Bisection in the arclength step from `base` over `[0, h]` on the sign of
/// `test` (which differs at the two ends), to a bracket of 1e-13.
pub fn locate<P: CurvePoints>(
    tracker: &mut Tracker<P>,
    base: &Point,
    h: f64,
    test: impl Fn(&P::Point) -> f64,
) -> P::Point {
    let (mut lo, mut hi) = (0.0, h);
    let sign_lo = test(&tracker.problem_mut().curve_point(base)) > 0.0;
    let mut last = tracker.problem_mut().curve_point(base);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let p = tracker.probe_from(base, mid).unwrap();
        let c = tracker.problem_mut().curve_point(&p);
        if (test(&c) > 0.0) == sign_lo {
            lo = mid;
        } else {
            hi = mid;
        }
        last = c;
        if hi - lo < 1e-13 {
            break;
        }
    }
    last
}
