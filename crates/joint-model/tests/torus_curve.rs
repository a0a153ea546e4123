//! A torus (Neimark-Sacker) curve of the traveling joint's cycles in the (xc, yc)
//! plane, at the mass ratio mu = 0.3 (not the reference 1/3), where the cycle
//! branch along xc at yc = 2 from the second Hopf point (xc ~ -1.406) has a torus
//! point at xc ~ -1.3973 between two folds. The curve (`TorusCurve`, on Hill's
//! pencil) is traced by `continuation::plane` from that seed both ways in yc;
//! where it crosses the lines yc = 2 +- 0.02, independent 1-D harmonic-balance
//! studies along xc (Hill multipliers, the torus located where the modulus of
//! the complex pair goes through 1) find their torus point within 1e-6 in xc.
//! At the start the curve's multiplier angle theta is the 1-D study's.

mod plane;

use continuation::arclength::Settings;
use continuation::equilibrium::{equilibrium_branch, EquilibriumSettings, HopfPoint};
use continuation::periodic::{
    branch_from_hopf, FloquetMethod, PeriodicSettings, PhaseCondition, SpecialKind, SpecialPoint,
};
use continuation::plane::{
    Atlas, BoundaryKind, BoundaryPoint, FoldSeed, Measure, SeedLine, Window,
};
use joint_model::family::{Coordinates, JointFamily2, Parameter};
use joint_model::{FixedPoint, NormalizedParams};
use plane::{trace_map, HARMONICS};

/// The xc range of the 1-D studies: both Hopf points of the line and the torus.
const XC: (f64, f64) = (-1.62, -1.36);

fn params() -> NormalizedParams {
    Parameter::Mu.set(NormalizedParams::reference(), 0.3)
}

fn joint(coordinates: Coordinates) -> JointFamily2 {
    JointFamily2 {
        base: params(),
        first: Parameter::Xc,
        second: Parameter::Yc,
        coordinates,
    }
}

/// The torus points of the 1-D study along xc at `yc`: on the cycle branch from
/// the Hopf point of largest xc.
fn tori(yc: f64) -> Vec<SpecialPoint> {
    let ro = params().ro;
    let x0 = FixedPoint::solve(&params().with_tool(XC.0, yc)).unwrap().z;
    let equilibria = EquilibriumSettings {
        arclength: Settings {
            max_step: 0.005,
            ..Settings::default()
        },
        lambda_min: XC.0,
        lambda_max: XC.1,
        max_points: 2000,
        scale: ro,
        lambda_tolerance: 1e-11,
    };
    let absolute = joint(Coordinates::Absolute).line(yc);
    let hopf = equilibrium_branch(&absolute, &x0, XC.0, true, &equilibria)
        .unwrap()
        .hopf;
    let last = hopf.last().expect("a Hopf point on the line");
    let relative = HopfPoint {
        x: vec![0.0; 2],
        ..last.clone()
    };
    let settings = PeriodicSettings {
        harmonics: HARMONICS,
        scale: ro,
        phase: PhaseCondition::FirstSine,
        floquet: FloquetMethod::Hill,
        arclength: Settings {
            initial_step: 0.001,
            max_step: 0.005,
            ..Settings::default()
        },
        lambda_min: XC.0,
        lambda_max: XC.1,
        max_points: 1500,
        start_amplitude: 0.01,
        lambda_tolerance: 1e-11,
    };
    branch_from_hopf(&joint(Coordinates::Relative).line(yc), &relative, &settings)
        .unwrap()
        .special
        .into_iter()
        .filter(|s| s.kind == SpecialKind::Torus)
        .collect()
}

/// The torus curves traced by `continuation::plane` over `MAP` from the torus
/// points of the line `yc0`, with their crossings of `lines`.
fn torus_curves(yc0: f64, tori: &[SpecialPoint], lines: &[f64]) -> Atlas {
    let seed = SeedLine {
        second: yc0,
        tori: tori
            .iter()
            .map(|s| FoldSeed {
                cycle: s.point.clone().expect("the torus cycle"),
                harmonics: HARMONICS,
            })
            .collect(),
        ..SeedLine::default()
    };
    trace_map(params(), MAP, &[seed], lines)
}

/// The window the torus curve is traced over: the 1-D studies' xc range, yc
/// within 0.1 of the start.
const MAP: Window = Window {
    first: [XC.0, XC.1],
    second: [1.9, 2.1],
};

/// The angle in `[0, pi]` of the multiplier pair nearest the unit circle.
fn critical_angle(s: &SpecialPoint) -> f64 {
    s.multipliers
        .iter()
        .filter(|z| z.im.abs() > 1e-6)
        .min_by(|a, b| (a.norm() - 1.0).abs().total_cmp(&(b.norm() - 1.0).abs()))
        .map(|z| z.im.atan2(z.re).abs())
        .expect("a complex pair")
}

#[test]
fn the_torus_curve_meets_the_torus_points_of_lines_it_was_not_started_from() {
    let yc0 = 2.0;
    let start = tori(yc0);
    assert_eq!(start.len(), 1, "{start:?}");
    assert!(
        (start[0].lambda + 1.3973).abs() < 1e-3,
        "{}",
        start[0].lambda
    );
    let lines = [yc0 - 0.02, yc0 + 0.02];
    let atlas = torus_curves(yc0, &start, &lines);
    assert!(atlas.failures.is_empty(), "{:?}", atlas.failures);
    assert_eq!(atlas.curves.len(), 1);
    let curve = &atlas.curves[0];
    assert_eq!(curve.kind, BoundaryKind::Torus);
    // At the start the curve carries the 1-D study's critical multipliers.
    let from_seed = |p: &&BoundaryPoint| (p.first - curve.seed.0).hypot(p.second - curve.seed.1);
    let at_start = curve
        .points
        .iter()
        .min_by(|a, b| from_seed(a).total_cmp(&from_seed(b)))
        .expect("the start point");
    let Measure::Torus { angle, .. } = at_start.measure else {
        panic!("not a torus point: {at_start:?}");
    };
    assert!(
        (angle - critical_angle(&start[0])).abs() < 1e-6,
        "{angle} vs {}: {:?} at w {}",
        critical_angle(&start[0]),
        start[0].multipliers,
        start[0].omega
    );
    assert!(
        angle > 0.05 && angle < 3.09,
        "near a strong resonance: {angle}"
    );
    for yc in lines {
        let traced: Vec<f64> = curve
            .crossings
            .iter()
            .filter(|c| c.line == yc)
            .map(|c| c.first)
            .collect();
        let found: Vec<f64> = tori(yc).iter().map(|s| s.lambda).collect();
        eprintln!("yc = {yc}: traced {traced:?}, 1-D {found:?}");
        assert_eq!(traced.len(), 1, "yc = {yc}: {traced:?}");
        assert_eq!(found.len(), 1, "yc = {yc}: {found:?}");
        assert!((found[0] - traced[0]).abs() < 1e-6, "yc = {yc}");
    }
}
