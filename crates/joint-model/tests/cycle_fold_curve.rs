//! A fold-of-cycles curve of the traveling joint (reference set) in the (xc, yc)
//! plane, started from the fold of the cycle branch born at the subcritical Hopf
//! point of the line yc = 2, against 1-D studies at other lines: the folds their
//! cycle branches locate lie on the curve within 1e-6 in xc (same harmonics).
//! (That curve runs from the bottom of the window, below the Hopf curve's lowest
//! point, to its top.) And a second fold curve, of small cycles, that ends on the
//! Hopf curve at its Bautin point.

mod common;
mod plane;

use common::critical_pair;
use continuation::codim2::{first_lyapunov_coefficient, CycleFoldPoint};
use continuation::equilibrium::HopfPoint;
use continuation::family::SystemFamily;
use continuation::periodic::SpecialKind;
use joint_model::family::{Coordinates, JointFamily2};
use joint_model::{FixedPoint, NormalizedParams};
use plane::{fold_curve_tracker, hb_branch, line_study, locate, plane, ro, XC, YC};

/// The lines where the curve's crossings are compared with 1-D studies.
const LINES: [f64; 2] = [1.75, 2.5];

fn relative() -> JointFamily2 {
    JointFamily2 {
        coordinates: Coordinates::Relative,
        ..plane()
    }
}

/// l1 at the Hopf point `h` of the line at `yc`.
fn l1_at(yc: f64, h: &HopfPoint) -> f64 {
    let sys = plane().line(yc).system(h.lambda).unwrap();
    first_lyapunov_coefficient(&sys, &h.x).unwrap().l1
}

/// The subcritical Hopf point of the line at `yc` (l1 > 0).
fn subcritical(yc: f64) -> HopfPoint {
    line_study(yc)
        .into_iter()
        .find(|h| l1_at(yc, h) > 0.0)
        .expect("a subcritical Hopf point")
}

/// The folds of the cycle branch born at the subcritical Hopf point at `yc`.
fn line_folds(yc: f64) -> Vec<continuation::periodic::CyclePoint> {
    hb_branch(yc, &subcritical(yc), 400, (0.01, 0.05))
        .special
        .into_iter()
        .filter(|s| s.kind == SpecialKind::Fold)
        .filter_map(|s| s.point)
        .collect()
}

#[test]
fn line_studies_find_their_cycle_folds_on_the_curve() {
    let folds = line_folds(2.0);
    assert!(!folds.is_empty(), "no fold at yc = 2");
    let family = relative();
    let mut crossings = Vec::new();
    for up in [false, true] {
        let mut tracker = fold_curve_tracker(&family, &folds[0], 2.0, up);
        let mut previous = tracker.current().clone();
        let mut before = tracker.problem_mut().point(&previous);
        for _ in 0..2000 {
            let p = tracker.step().cloned().unwrap();
            let c = tracker.problem_mut().point(&p);
            for line in LINES {
                if (before.second - line) * (c.second - line) < 0.0 {
                    let x = locate(&mut tracker, &previous, p.step, |q: &CycleFoldPoint| {
                        q.second - line
                    });
                    crossings.push((line, x.first));
                }
            }
            let inside = (XC.0..=XC.1).contains(&c.first) && (YC.0..=YC.1).contains(&c.second);
            (previous, before) = (p, c);
            if !inside {
                break;
            }
        }
    }
    for line in LINES {
        let found: Vec<f64> = line_folds(line).iter().map(|f| f.lambda).collect();
        for &(_, xc) in crossings.iter().filter(|c| c.0 == line) {
            let nearest = found
                .iter()
                .map(|f| (f - xc).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-6,
                "yc {line}: curve at xc {xc}, 1-D folds {found:?}"
            );
        }
        // The curve crosses every line.
        assert!(crossings.iter().any(|c| c.0 == line), "yc {line}");
    }
}

/// The real part of the critical pair of joint-model's linearization.
fn critical_real_part(xc: f64, yc: f64) -> f64 {
    critical_pair(&NormalizedParams::reference().with_tool(xc, yc)).re
}

/// The small cycles of the Hopf point with the smaller |l1| at yc = 1.65 (just
/// above the curve's Bautin point) turn at a fold; the fold curve through it,
/// followed down, shrinks to zero amplitude on the Hopf curve where l1 = 0.
#[test]
fn the_small_fold_curve_ends_at_a_bautin_point() {
    let yc = 1.65;
    let near_bautin = line_study(yc)
        .into_iter()
        .min_by(|a, b| l1_at(yc, a).abs().total_cmp(&l1_at(yc, b).abs()))
        .unwrap();
    let fold = hb_branch(yc, &near_bautin, 300, (0.001, 0.005))
        .special
        .into_iter()
        .find(|s| s.kind == SpecialKind::Fold)
        .and_then(|s| s.point)
        .unwrap();
    let family = relative();
    let mut tracker = fold_curve_tracker(&family, &fold, yc, false);
    let start = tracker.current().clone();
    let mut end = tracker.problem_mut().point(&start);
    for _ in 0..150 {
        let p = tracker.step().cloned().unwrap();
        end = tracker.problem_mut().point(&p);
        if end.amplitude < 5e-3 * ro() {
            break;
        }
    }
    assert!(end.amplitude < 5e-3 * ro(), "{:?}", (end.first, end.second));
    // On the Hopf curve (joint-model's eigenvalues) ...
    let re = critical_real_part(end.first, end.second);
    assert!(re.abs() < 1e-6, "{re:e}");
    // ... where l1 vanishes: a Bautin point, below the start line.
    let sys = plane().line(end.second).system(end.first).unwrap();
    let rest = FixedPoint::solve(&NormalizedParams::reference().with_tool(end.first, end.second))
        .unwrap()
        .z;
    let l1 = first_lyapunov_coefficient(&sys, &rest).unwrap().l1;
    assert!(l1.abs() < 1e-2 * l1_at(yc, &near_bautin).abs(), "{l1:e}");
    assert!(end.second < yc && end.second > 1.5, "{}", end.second);
}
