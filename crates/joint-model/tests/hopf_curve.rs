//! The Hopf curve of the traveling joint (reference set) in the (xc, yc) plane,
//! started from a Hopf point of the 1-D study along xc at yc = 2, against
//! independent computations: the Routh-Hurwitz determinant of (43) from
//! joint-model's characteristic polynomial (41) along the whole curve, 1-D studies
//! at lines that were not the start (their Hopf points lie on the curve, and the
//! curve crosses those lines nowhere else), and a line below the curve's lowest
//! point, where a 1-D study finds no Hopf point.

mod common;
mod plane;

use std::sync::OnceLock;

use common::{critical_pair, hurwitz};
use continuation::arclength::{Settings, Tracker};
use continuation::codim2::{
    first_lyapunov_coefficient, HopfCurve, HopfCurvePoint, HopfCurveTests, TwoParameterFamily,
};
use continuation::family::SystemFamily;
use joint_model::family::JointFamily2;
use joint_model::{Linearization, NormalizedParams};
use plane::{hb_cycles_stable, line_study, locate, plane, ro, XC, YC};

/// The lines of yc at which the curve's crossings are located (none of them is
/// the start, yc = 2).
const LINES: [f64; 3] = [1.75, 2.5, 3.0];

/// The curve walked both ways from the first Hopf point at yc = 2 to the window's
/// edge, with what was located on it.
struct Curve {
    /// Every accepted point, both walks.
    points: Vec<HopfCurvePoint>,
    /// The test functions at each point.
    tests: Vec<HopfCurveTests>,
    /// `(line, xc)` of every crossing of one of [`LINES`], located to 1e-12.
    crossings: Vec<(f64, f64)>,
    /// The points where the curve turns in yc (dyc/ds = 0), located.
    turns: Vec<HopfCurvePoint>,
    /// The generalized Hopf (Bautin) points: l1 = 0, located.
    bautin: Vec<HopfCurvePoint>,
}

/// l1 at a curve point (the Bautin test function).
fn plane_l1(plane: &JointFamily2, c: &HopfCurvePoint) -> f64 {
    let sys = plane.system(c.first, c.second).unwrap();
    first_lyapunov_coefficient(&sys, &c.rest).unwrap().l1
}

fn curve() -> &'static Curve {
    static CURVE: OnceLock<Curve> = OnceLock::new();
    CURVE.get_or_init(|| {
        let plane = plane();
        let start = line_study(2.0);
        assert_eq!(start.len(), 2, "{start:?}");
        let mut curve = Curve {
            points: Vec::new(),
            tests: Vec::new(),
            crossings: Vec::new(),
            turns: Vec::new(),
            bautin: Vec::new(),
        };
        for up in [false, true] {
            let (problem, x0, xc0) = HopfCurve::start(&plane, &start[0], 2.0, ro());
            let direction = problem.direction(up);
            let settings = Settings {
                initial_step: 0.01,
                max_step: 0.05,
                ..Settings::default()
            };
            let mut tracker = Tracker::start(problem, settings, &x0, xc0, &direction).unwrap();
            let mut previous = tracker.current().clone();
            let mut before = tracker.problem_mut().point(&previous);
            let first = tracker.problem_mut().tests(&before).unwrap();
            let mut l1_before = first.lyapunov.l1;
            curve.points.push(before.clone());
            curve.tests.push(first);
            for _ in 0..3000 {
                let p = tracker.step().unwrap().clone();
                let c = tracker.problem_mut().point(&p);
                let tests = tracker.problem_mut().tests(&c).unwrap();
                let l1 = tests.lyapunov.l1;
                curve.tests.push(tests);
                for line in LINES {
                    if (before.second - line) * (c.second - line) < 0.0 {
                        let x = locate(&mut tracker, &previous, p.step, |q: &HopfCurvePoint| {
                            q.second - line
                        });
                        curve.crossings.push((line, x.first));
                    }
                }
                if before.turning[1] * c.turning[1] < 0.0 {
                    let t = locate(&mut tracker, &previous, p.step, |q: &HopfCurvePoint| {
                        q.turning[1]
                    });
                    curve.turns.push(t);
                }
                if l1_before * l1 < 0.0 {
                    let b = locate(&mut tracker, &previous, p.step, |q| plane_l1(&plane, q));
                    curve.bautin.push(b);
                }
                let inside = (XC.0..=XC.1).contains(&c.first) && (YC.0..=YC.1).contains(&c.second);
                curve.points.push(c.clone());
                (previous, before, l1_before) = (p, c, l1);
                if !inside {
                    break;
                }
            }
        }
        curve
    })
}

#[test]
fn routh_hurwitz_vanishes_along_the_curve() {
    let curve = curve();
    for c in &curve.points {
        let at = NormalizedParams::reference().with_tool(c.first, c.second);
        let (hurwitz, scale) = hurwitz(&at);
        assert!(
            hurwitz.abs() < 1e-9 * scale,
            "({}, {}): {hurwitz:e}",
            c.first,
            c.second
        );
        // And it is the Hopf pair: the coefficients stay positive.
        let coefficients = Linearization::at(&at).unwrap().characteristic();
        assert!(coefficients.iter().all(|&a| a > 0.0));
    }
}

#[test]
fn frequency_and_zero_hopf_test_agree_with_the_linearization() {
    let curve = curve();
    for (c, t) in curve.points.iter().zip(&curve.tests) {
        let p = NormalizedParams::reference().with_tool(c.first, c.second);
        let lin = Linearization::at(&p).unwrap();
        // The pair +-i w of (41) (w is also the Bogdanov-Takens test: no such
        // point while it stays away from zero).
        let pair = critical_pair(&p);
        assert!(
            (pair.im - c.omega).abs() < 1e-8 * c.omega,
            "{pair} {}",
            c.omega
        );
        // det K_t = a0 m1 m2 by (41): no zero-Hopf point in the window.
        let [a0, ..] = lin.characteristic();
        let det = a0 * p.m1 * p.m2;
        assert!(
            (t.zero_hopf - det).abs() < 1e-8 * det.abs(),
            "{} {det}",
            t.zero_hopf
        );
        assert!((t.lyapunov.omega - c.omega).abs() < 1e-8 * c.omega);
    }
    assert!(curve.points.len() > 20, "{} points", curve.points.len());
}

#[test]
fn line_studies_find_their_hopf_points_on_the_curve() {
    let curve = curve();
    for line in LINES {
        let study = line_study(line);
        let on_curve: Vec<f64> = curve
            .crossings
            .iter()
            .filter(|c| c.0 == line)
            .map(|c| c.1)
            .collect();
        assert_eq!(
            study.len(),
            on_curve.len(),
            "yc {line}: {study:?} vs {on_curve:?}"
        );
        for h in &study {
            let nearest = on_curve
                .iter()
                .map(|x| (x - h.lambda).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-6,
                "yc {line}: xc {} off the curve by {nearest:e}",
                h.lambda
            );
        }
    }
}

#[test]
fn no_hopf_point_below_the_lowest_point_of_the_curve() {
    let curve = curve();
    let lowest = curve
        .turns
        .iter()
        .map(|t| t.second)
        .fold(f64::INFINITY, f64::min);
    let min_point = curve
        .points
        .iter()
        .map(|c| c.second)
        .fold(f64::INFINITY, f64::min);
    assert!(
        lowest.is_finite() && (lowest - min_point).abs() < 1e-3,
        "{lowest} {min_point}"
    );
    assert!(lowest > 1.5, "{lowest}");
    assert!(line_study(1.5).is_empty());
}

#[test]
fn a_bautin_point_separates_sub_and_supercritical_hopf_points() {
    let curve = curve();
    let plane = plane();
    assert_eq!(curve.bautin.len(), 1, "{:?}", curve.bautin);
    let b = &curve.bautin[0];
    let typical = curve
        .points
        .iter()
        .map(|c| plane_l1(&plane, c).abs())
        .fold(0.0, f64::max);
    assert!(plane_l1(&plane, b).abs() < 1e-6 * typical);
    // Just above the curve's lowest point: a codimension-two point of the window.
    assert!(
        b.second > curve.turns[0].second && b.second < 1.75,
        "{}",
        b.second
    );
    // On lines above it, the two Hopf points have opposite criticality, each
    // confirmed by the stability of the harmonic-balance cycles born there.
    for line in [1.75, 2.5] {
        let study = line_study(line);
        let mut supercritical = Vec::new();
        for h in &study {
            let sys = plane.line(line).system(h.lambda).unwrap();
            let l1 = first_lyapunov_coefficient(&sys, &h.x).unwrap().l1;
            assert_eq!(
                hb_cycles_stable(line, h),
                l1 < 0.0,
                "yc {line} xc {}",
                h.lambda
            );
            supercritical.push(l1 < 0.0);
        }
        assert_eq!(supercritical.len(), 2);
        assert_ne!(supercritical[0], supercritical[1], "yc {line}");
    }
}
