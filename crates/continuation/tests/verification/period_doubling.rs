//! A curve of period doublings of cycles in two parameters, against direct time
//! integration: the flutter oscillator driving a damped Mathieu oscillator
//! ([`FlutterMathieu`]), whose cycle doubles its period on the boundary of the
//! Mathieu equation's principal instability tongue. A 1-D branch along kappa at
//! epsilon = 0.3 locates both period doublings (the tongue's two sides) where
//! the Mathieu monodromy from direct integration has a multiplier -1; the curve
//! `continuation::plane` traces from them (`PeriodDoublingCurve`) is one U
//! through both, turning in epsilon at the tongue's tip, with a multiplier -1
//! of the integrated monodromy at its points; and 1-D branches at two other
//! values of epsilon locate their period doublings on it within 1e-6.

use continuation::arclength::Settings;
use continuation::equilibrium::{equilibrium_branch, EquilibriumSettings};
use continuation::periodic::{branch_from_hopf, CyclePoint, PeriodicSettings, SpecialKind};
use continuation::plane::{
    trace_boundaries, AtlasSettings, BoundaryKind, Codim2Kind, FoldSeed, Plane, SeedLine, Window,
};

use crate::problems::{settings, FlutterMathieu, RotatingFlutter};

const MODEL: FlutterMathieu = FlutterMathieu {
    flutter: RotatingFlutter { c: 0.1, gamma: 1.0 },
    zeta: 0.05,
};

const HARMONICS: usize = 5;

/// The window: the tongue's sides for epsilon up to 0.5.
const WINDOW: Window = Window {
    first: [0.12, 0.3],
    second: [0.05, 0.5],
};

/// The period-doubling cycles of the 1-D study along kappa at `epsilon`, on the
/// cycle branch from the flutter's Hopf point (kappa = 0.1).
fn doublings(epsilon: f64) -> Vec<CyclePoint> {
    let family = |kappa: f64| MODEL.system(kappa, epsilon);
    let equilibria = EquilibriumSettings {
        arclength: Settings::default(),
        lambda_min: 0.0,
        lambda_max: 0.3,
        max_points: 200,
        scale: 1.0,
        lambda_tolerance: 1e-12,
    };
    let hopf = equilibrium_branch(&family, &[0.0; 3], 0.02, true, &equilibria)
        .unwrap()
        .hopf;
    assert_eq!(hopf.len(), 1, "{hopf:?}");
    // The default steps: where the tongue is wide the complex pair meets on the
    // negative axis just before a multiplier passes -1, so one step can hold
    // both, with no real multiplier before it (the pair stands in for the test).
    let cycles = PeriodicSettings {
        lambda_tolerance: 1e-12,
        max_points: 5000,
        ..settings(HARMONICS, 0.05, WINDOW.first[1])
    };
    branch_from_hopf(&family, &hopf[0], &cycles)
        .unwrap()
        .special
        .into_iter()
        .filter(|s| s.kind == SpecialKind::PeriodDoubling)
        .map(|s| s.point.expect("the period-doubling cycle"))
        .collect()
}

/// The distance of the integrated Mathieu multipliers at `(kappa, epsilon)`
/// from -1.
fn from_minus_one(kappa: f64, epsilon: f64) -> f64 {
    let rho = MODEL
        .mathieu_multipliers(kappa, epsilon)
        .expect("a cycle and its monodromy");
    rho.iter()
        .map(|z| (z + 1.0).norm())
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_period_doubling_curve_is_the_mathieu_tongue_and_meets_other_lines() {
    let epsilon = 0.3;
    let seeds = doublings(epsilon);
    assert_eq!(seeds.len(), 2, "{seeds:?}");
    for s in &seeds {
        let d = from_minus_one(s.lambda, epsilon);
        assert!(d < 1e-6, "{d} at kappa = {}", s.lambda);
    }
    let lines = [0.2, 0.4];
    let family = |kappa: f64, epsilon: f64| MODEL.system(kappa, epsilon);
    let plane = Plane {
        equilibria: &family,
        cycles: &family,
    };
    let seed = SeedLine {
        second: epsilon,
        doublings: seeds
            .iter()
            .map(|cycle| FoldSeed {
                cycle: cycle.clone(),
                harmonics: HARMONICS,
            })
            .collect(),
        ..SeedLine::default()
    };
    let atlas_settings = AtlasSettings {
        check_lines: lines.to_vec(),
        ..AtlasSettings::default()
    };
    let atlas = trace_boundaries(plane, WINDOW, &[seed], &atlas_settings);
    assert!(atlas.failures.is_empty(), "{:?}", atlas.failures);
    // Both sides of the tongue are one curve: the second seed lies on it.
    assert_eq!(atlas.curves.len(), 1, "{:?}", atlas.curves.len());
    let curve = &atlas.curves[0];
    assert_eq!(curve.kind, BoundaryKind::PeriodDoubling);
    assert_eq!(curve.harmonics, Some(HARMONICS));
    for s in &seeds {
        assert!(
            curve.passes(epsilon, s.lambda, 1e-6),
            "{:?}",
            curve.crossings
        );
    }
    // Along it: the exact cycle's frequency, and a multiplier -1 of the
    // integrated monodromy.
    assert!(curve.points.len() > 20, "{}", curve.points.len());
    let c = MODEL.flutter.c;
    for p in curve.points.iter().step_by(5) {
        if !WINDOW.contains(p.first, p.second) {
            continue;
        }
        assert!((p.omega - p.first / c).abs() < 1e-8, "{p:?}");
        let d = from_minus_one(p.first, p.second);
        assert!(d < 1e-6, "{d} at {p:?}");
    }
    // The tongue's tip: the curve turns in epsilon, below the seed line.
    let tips: Vec<_> = atlas
        .codim2
        .iter()
        .filter(|t| t.kind == Codim2Kind::TurnSecond)
        .collect();
    assert_eq!(tips.len(), 1, "{tips:?}");
    let lowest = curve
        .points
        .iter()
        .map(|p| p.second)
        .fold(f64::INFINITY, f64::min);
    assert!(tips[0].point.second <= lowest + 1e-9 && lowest < epsilon);
    // Lines the curve was not started from: their own period doublings lie on it.
    for line in lines {
        let found = doublings(line);
        assert_eq!(found.len(), 2, "at epsilon = {line}: {found:?}");
        for s in &found {
            assert!(
                curve.passes(line, s.lambda, 1e-6),
                "kappa = {} at epsilon = {line}: {:?}",
                s.lambda,
                curve.crossings
            );
        }
    }
}
