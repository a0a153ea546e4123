//! A fold-of-cycles curve of the traveling joint (reference set) in the (xc, yc)
//! plane, started from the fold of the cycle branch born at the subcritical Hopf
//! point of the line yc = 2, against 1-D studies at other lines: the folds their
//! cycle branches locate lie on the curve within 1e-6 in xc (same harmonics).

mod plane;

use continuation::arclength::{Point, Settings, Tracker};
use continuation::codim2::{first_lyapunov_coefficient, CycleFoldCurve, CycleFoldPoint};
use continuation::equilibrium::HopfPoint;
use continuation::family::SystemFamily;
use continuation::periodic::SpecialKind;
use joint_model::family::{Coordinates, JointFamily2};
use plane::{hb_branch, line_study, plane, ro, HARMONICS, XC, YC};

/// The lines where the curve's crossings are compared with 1-D studies.
const LINES: [f64; 2] = [1.75, 2.5];

fn relative() -> JointFamily2 {
    JointFamily2 {
        coordinates: Coordinates::Relative,
        ..plane()
    }
}

/// The subcritical Hopf point of the line at `yc` (l1 > 0).
fn subcritical(yc: f64) -> HopfPoint {
    line_study(yc)
        .into_iter()
        .find(|h| {
            let sys = plane().line(yc).system(h.lambda).unwrap();
            first_lyapunov_coefficient(&sys, &h.x).unwrap().l1 > 0.0
        })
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

fn locate(
    tracker: &mut Tracker<CycleFoldCurve<'_, JointFamily2>>,
    base: &Point,
    h: f64,
    test: impl Fn(&CycleFoldPoint) -> f64,
) -> CycleFoldPoint {
    let (mut lo, mut hi) = (0.0, h);
    let sign_lo = test(&tracker.problem_mut().point(base)) > 0.0;
    let mut last = tracker.problem_mut().point(base);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let p = tracker.probe_from(base, mid).unwrap();
        let c = tracker.problem_mut().point(&p);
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

#[test]
fn line_studies_find_their_cycle_folds_on_the_curve() {
    let folds = line_folds(2.0);
    assert!(!folds.is_empty(), "no fold at yc = 2");
    let family = relative();
    let mut crossings = Vec::new();
    for up in [false, true] {
        let (problem, x0, xc0) =
            CycleFoldCurve::start(&family, &folds[0], 2.0, HARMONICS, ro()).unwrap();
        let direction = problem.direction(up);
        let settings = Settings {
            initial_step: 0.01,
            max_step: 0.05,
            ..Settings::default()
        };
        let mut tracker = Tracker::start(problem, settings, &x0, xc0, &direction).unwrap();
        let mut previous = tracker.current().clone();
        let mut before = tracker.problem_mut().point(&previous);
        for _ in 0..2000 {
            let Ok(p) = tracker.step().cloned() else {
                eprintln!(
                    "stopped at {:?}",
                    (before.first, before.second, before.amplitude / ro())
                );
                break;
            };
            let c = tracker.problem_mut().point(&p);
            for line in LINES {
                if (before.second - line) * (c.second - line) < 0.0 {
                    let x = locate(&mut tracker, &previous, p.step, |q| q.second - line);
                    crossings.push((line, x.first));
                }
            }
            let inside = (XC.0..=XC.1).contains(&c.first) && (YC.0..=YC.1).contains(&c.second);
            (previous, before) = (p, c);
            if !inside || before.amplitude < 1e-3 * ro() {
                eprintln!(
                    "end at {:?}",
                    (before.first, before.second, before.amplitude / ro())
                );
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
    }
}
