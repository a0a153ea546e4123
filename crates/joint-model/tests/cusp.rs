//! A cusp of the traveling joint's fold-of-cycles curves (reference set, (xc, yc)
//! plane): the fold curve through the first fold of the cycle branch at yc = 2
//! (xc ~ -1.488), followed down, turns back at a cusp near (xc, yc) ~ (-1.055,
//! 1.490), where the fold's quadratic normal-form coefficient (the `cusp` test of
//! `CycleFoldCurve::tests`) changes sign, and runs on up to the Bautin point on
//! the Hopf curve. Checked against 1-D harmonic-balance studies along xc at fixed
//! yc, started from the cusp's cycle, 0.01 above and below the cusp: every fold
//! they locate lies on a fold curve traced by `continuation::plane` from them
//! (within 1e-6 in xc), and those curves are identified. The curve through the
//! cusp (where the plane tracer locates a `cusp` within 1e-6 of the bisection
//! here) gives two folds above (the S-shape between its two branches leaving the
//! cusp, ~0.0008 apart) and none below. The other two folds on each line (xc ~
//! -1.039 and -1.026 above, -1.027 and -1.012 below) are the closed fold curve of
//! the map (an isola of folds that closes in the window, with its own two cusps
//! near (-1.3155, 1.9339) and (-0.8627, 1.2003)), not born at this cusp.

mod plane;

use continuation::arclength::{Point, Settings, Tracker};
use continuation::codim2::{CycleFoldCurve, CycleFoldPoint};
use continuation::periodic::{
    branch_from_point, solve_cycle, CyclePoint, FloquetMethod, PeriodicSettings, PhaseCondition,
    SpecialKind,
};
use continuation::plane::{Atlas, Boundary, Codim2Kind, CurveEnd, FoldSeed, SeedLine, Window};
use joint_model::family::{Coordinates, JointFamily2};
use joint_model::NormalizedParams;
use plane::{hb_branch, line_study, plane, ro, trace_map, HARMONICS, XC, YC};

fn relative() -> JointFamily2 {
    JointFamily2 {
        coordinates: Coordinates::Relative,
        ..plane()
    }
}

/// The curve point and its cusp test at a tracker point.
fn cusp_test(
    tracker: &mut Tracker<CycleFoldCurve<'_, JointFamily2>>,
    p: &Point,
) -> (CycleFoldPoint, f64) {
    let c = tracker.problem_mut().point(p);
    let t = tracker.problem_mut().tests(&c).unwrap().cusp;
    (c, t)
}

/// The cusp: where the `cusp` test changes sign along the fold curve from the
/// fold at xc ~ -1.488 on the line yc = 2, followed down; bisection in the step.
fn cusp() -> CycleFoldPoint {
    let hopf = line_study(2.0);
    let fold = hopf
        .iter()
        .flat_map(|h| hb_branch(2.0, h, 400, (0.01, 0.05)).special)
        .filter(|s| s.kind == SpecialKind::Fold)
        .filter_map(|s| s.point)
        .find(|f| (f.lambda + 1.488).abs() < 0.01)
        .expect("the fold at xc ~ -1.488");
    let family = relative();
    let (problem, x0, xc0) = CycleFoldCurve::start(&family, &fold, 2.0, HARMONICS, ro()).unwrap();
    let direction = problem.direction(false);
    let settings = Settings {
        initial_step: 0.01,
        max_step: 0.05,
        ..Settings::default()
    };
    let mut tracker = Tracker::start(problem, settings, &x0, xc0, &direction).unwrap();
    let mut before = tracker.current().clone();
    let (_, mut test_before) = cusp_test(&mut tracker, &before);
    for _ in 0..100 {
        let after = tracker.step().cloned().unwrap();
        let (_, test_after) = cusp_test(&mut tracker, &after);
        if test_before * test_after < 0.0 {
            let (mut lo, mut hi) = (0.0, after.step);
            let mut last = None;
            while hi - lo > 1e-12 {
                let mid = 0.5 * (lo + hi);
                let p = tracker.probe_from(&before, mid).unwrap();
                let (c, t) = cusp_test(&mut tracker, &p);
                if (t > 0.0) == (test_before > 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
                last = Some(c);
            }
            return last.unwrap();
        }
        (before, test_before) = (after, test_after);
    }
    panic!("no sign change of the cusp test in 100 steps");
}

/// The folds within `WINDOW` in xc of `xc` of the 1-D branch along xc at `yc`
/// through the cycle solved at `xc + START` from the guess `guess` (both
/// directions), in increasing xc.
fn folds_near(yc: f64, xc: f64, guess: &CycleFoldPoint) -> Vec<CyclePoint> {
    let family = relative().line(yc);
    let settings = PeriodicSettings {
        harmonics: HARMONICS,
        scale: ro(),
        phase: PhaseCondition::FirstSine,
        floquet: FloquetMethod::Hill,
        arclength: Settings {
            initial_step: 0.0005,
            max_step: 0.002,
            ..Settings::default()
        },
        lambda_min: (xc - WINDOW).max(XC.0),
        lambda_max: xc + WINDOW,
        max_points: 2000,
        start_amplitude: 0.01,
        lambda_tolerance: 1e-11,
    };
    let start = solve_cycle(
        &family,
        xc + START,
        &guess.coefficients,
        guess.omega,
        &settings,
    )
    .unwrap();
    let mut folds: Vec<CyclePoint> = [false, true]
        .into_iter()
        .flat_map(|forward| {
            branch_from_point(&family, &start, forward, &settings)
                .unwrap()
                .special
        })
        .filter(|s| s.kind == SpecialKind::Fold)
        .filter_map(|s| s.point)
        .collect();
    folds.sort_by(|a, b| a.lambda.total_cmp(&b.lambda));
    folds
}

/// Half the xc window of the 1-D studies around the cusp: wide against the S
/// region above it (~0.01), narrow enough to leave out the fold curve of the
/// larger cycles, ~0.1 to the left at yc ~1.5.
const WINDOW: f64 = 0.05;

/// Where the 1-D studies start, from the cusp's xc: to the right of the S region
/// above the cusp (its folds lie ~0.01 to the left), so that the start is not
/// near a fold, where xc cannot parametrize the branch.
const START: f64 = 0.02;

/// The reference window of the map.
const MAP: Window = Window {
    first: [XC.0, XC.1],
    second: [YC.0, YC.1],
};

/// The fold curves through the folds of the 1-D studies on the lines `lines`
/// (each `(yc, folds)`), traced over the map's window with their crossings of
/// those lines located.
fn fold_curves(lines: &[(f64, Vec<CyclePoint>)]) -> Atlas {
    let seeds: Vec<SeedLine> = lines
        .iter()
        .map(|(yc, folds)| SeedLine {
            second: *yc,
            folds: folds
                .iter()
                .map(|cycle| FoldSeed {
                    cycle: cycle.clone(),
                    harmonics: HARMONICS,
                })
                .collect(),
            ..SeedLine::default()
        })
        .collect();
    trace_map(NormalizedParams::reference(), MAP, &seeds, &[])
}

/// The crossings of the line `yc` by `curve` within `WINDOW` of `xc`, in
/// increasing xc.
fn crossings_near(curve: &Boundary, yc: f64, xc: f64) -> Vec<f64> {
    let mut xs: Vec<f64> = curve
        .crossings
        .iter()
        .filter(|c| c.line == yc && (c.first - xc).abs() < WINDOW)
        .map(|c| c.first)
        .collect();
    xs.sort_by(f64::total_cmp);
    xs
}

/// The cusps located on `curve`.
fn cusps(atlas: &Atlas, curve: &Boundary) -> Vec<(f64, f64)> {
    atlas
        .codim2
        .iter()
        .filter(|c| c.kind == Codim2Kind::Cusp && c.curves == [curve.id])
        .map(|c| (c.point.first, c.point.second))
        .collect()
}

/// Both lists have the same length and agree pairwise within 1e-6.
fn assert_same(found: &[f64], traced: &[f64], what: &str) {
    assert_eq!(found.len(), traced.len(), "{what}: {found:?} vs {traced:?}");
    for (a, b) in found.iter().zip(traced) {
        assert!((a - b).abs() < 1e-6, "{what}: {found:?} vs {traced:?}");
    }
}

#[test]
fn two_folds_of_the_cusp_curve_above_the_cusp_and_none_below() {
    let c = cusp();
    // The quadratic coefficient vanishes where the curve's projection on the plane
    // turns back: its tangent there has (almost) no component in the plane.
    assert!(
        c.turning[0].hypot(c.turning[1]) < 0.05,
        "plane tangent {:?} at ({}, {})",
        c.turning,
        c.first,
        c.second
    );
    assert!((c.first + 1.055).abs() < 0.02 && (c.second - 1.49).abs() < 0.02);
    let delta = 0.01;
    let (up, down) = (c.second + delta, c.second - delta);
    let above = folds_near(up, c.first, &c);
    let below = folds_near(down, c.first, &c);
    let xs = |f: &[CyclePoint]| f.iter().map(|p| p.lambda).collect::<Vec<f64>>();
    let (above_xs, below_xs) = (xs(&above), xs(&below));
    eprintln!(
        "cusp at xc {} yc {}: folds above {above_xs:?}, below {below_xs:?}",
        c.first, c.second
    );
    let atlas = fold_curves(&[(up, above), (down, below)]);
    assert!(atlas.failures.is_empty(), "{:?}", atlas.failures);
    // Every fold the 1-D studies locate is a crossing of a traced curve, and
    // every traced crossing near the cusp is a located fold.
    for (yc, found) in [(up, &above_xs), (down, &below_xs)] {
        let mut traced: Vec<f64> = atlas
            .curves
            .iter()
            .flat_map(|curve| crossings_near(curve, yc, c.first))
            .collect();
        traced.sort_by(f64::total_cmp);
        assert_same(found, &traced, &format!("folds at yc = {yc}"));
    }
    // The curve through the cusp: the plane tracer locates it there too.
    let through = |curve: &&Boundary| {
        cusps(&atlas, curve)
            .iter()
            .any(|&(x, y)| (x - c.first).abs() < 1e-6 && (y - c.second).abs() < 1e-6)
    };
    let on_cusp: Vec<&Boundary> = atlas.curves.iter().filter(through).collect();
    assert_eq!(on_cusp.len(), 1, "cusps {:?}", atlas.codim2);
    let cusp_curve = on_cusp[0];
    let pair = crossings_near(cusp_curve, up, c.first);
    assert_eq!(pair.len(), 2, "above: {above_xs:?}, cusp curve {pair:?}");
    assert!(pair[1] - pair[0] < PAIR && (pair[0] - c.first).abs() < 0.02);
    let none = crossings_near(cusp_curve, down, c.first);
    assert!(none.is_empty(), "below: {below_xs:?}, cusp curve {none:?}");
    // The other folds: one closed fold curve, with two cusps of its own far away.
    let others: Vec<&Boundary> = atlas
        .curves
        .iter()
        .filter(|curve| curve.id != cusp_curve.id)
        .filter(|curve| {
            !crossings_near(curve, up, c.first).is_empty()
                || !crossings_near(curve, down, c.first).is_empty()
        })
        .collect();
    assert_eq!(others.len(), 1, "curves {:?}", atlas.curves.len());
    let isola = others[0];
    assert_eq!(isola.ends, [CurveEnd::Closed, CurveEnd::Closed]);
    assert_eq!(crossings_near(isola, up, c.first).len(), 2);
    assert_eq!(crossings_near(isola, down, c.first).len(), 2);
    let mut own = cusps(&atlas, isola);
    own.sort_by(|a, b| a.1.total_cmp(&b.1));
    eprintln!("the closed fold curve {}: cusps {own:?}", isola.id);
    assert_eq!(own.len(), 2, "{own:?}");
    for ((x, y), (x0, y0)) in own.iter().zip([(-0.8627, 1.2003), (-1.3155, 1.9339)]) {
        assert!((x - x0).abs() < 1e-3 && (y - y0).abs() < 1e-3, "{own:?}");
    }
}

/// Two folds closer than this in xc are the S-shape of a nearby cusp.
const PAIR: f64 = 0.005;
