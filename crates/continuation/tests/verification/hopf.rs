//! Cycles born at a Hopf point, against the exact circular cycles of the
//! rotating flutter oscillator: Hopf point, amplitude, frequency, and stability
//! (super- and subcritical), with monodromy and Hill multipliers against the
//! closed-form ones.

use continuation::arclength::Settings;
use continuation::equilibrium::{equilibrium_branch, BranchEnd, EquilibriumSettings, HopfPoint};
use continuation::integrate::GaussLegendre;
use continuation::periodic::{
    branch_from_hopf, solve_cycle, FloquetMethod, PeriodicBranch, PhaseCondition,
};

use crate::problems::{multiplier_distance, settings, RotatingFlutter};

const C: f64 = 0.1;

fn hopf_point(model: &RotatingFlutter) -> HopfPoint {
    let family = |k: f64| model.system(k);
    let es = EquilibriumSettings {
        arclength: Settings::default(),
        lambda_min: 0.0,
        lambda_max: 0.3,
        max_points: 200,
        scale: 1.0,
        lambda_tolerance: 1e-12,
    };
    let eq = equilibrium_branch(&family, &[0.0, 0.0], 0.02, true, &es).unwrap();
    assert_eq!(eq.hopf.len(), 1, "{:?}", eq.hopf);
    eq.hopf[0].clone()
}

fn branch(model: &RotatingFlutter, phase: PhaseCondition) -> PeriodicBranch {
    let family = |k: f64| model.system(k);
    let hopf = hopf_point(model);
    // Hopf point: kappa = c, omega = 1 exactly, destabilizing with growing kappa.
    assert!((hopf.lambda - C).abs() < 1e-10, "{}", hopf.lambda);
    assert!((hopf.omega - 1.0).abs() < 1e-9, "{}", hopf.omega);
    assert!(hopf.destabilizing);
    let ps = continuation::periodic::PeriodicSettings {
        phase,
        ..settings(5, 0.05, 0.2)
    };
    branch_from_hopf(&family, &hopf, &ps).unwrap()
}

/// Every point's radii and frequency against the exact cycle, and its stability.
fn check_against_exact(model: &RotatingFlutter, br: &PeriodicBranch, stable: bool) {
    assert!(
        matches!(br.end, BranchEnd::ParameterRange { .. }),
        "{:?}",
        br.end
    );
    assert!(br.points.len() > 10);
    for p in &br.points {
        let (r, omega) = model.cycle(p.lambda).expect("a cycle exists on this side");
        for ri in &p.radii {
            assert!(
                (ri - r).abs() < 1e-8 * r.max(1e-2),
                "{ri} vs {r} at {}",
                p.lambda
            );
        }
        assert!((p.omega - omega).abs() < 1e-9, "{} vs {omega}", p.omega);
        assert_eq!(p.stable, stable, "at kappa = {}", p.lambda);
    }
    let last = br.points.last().unwrap();
    assert!(last.radii[0] > 0.5, "the branch grows to a large cycle");
}

#[test]
fn supercritical_cycles_are_exact_and_stable() {
    let model = RotatingFlutter { c: C, gamma: 1.0 };
    let br = branch(&model, PhaseCondition::FirstSine);
    check_against_exact(&model, &br, true);
    assert!(br.points.iter().all(|p| p.lambda > C));
}

#[test]
fn subcritical_cycles_are_exact_and_unstable() {
    let model = RotatingFlutter { c: C, gamma: -1.0 };
    let br = branch(&model, PhaseCondition::Integral);
    check_against_exact(&model, &br, false);
    assert!(br.points.iter().all(|p| p.lambda < C));
}

#[test]
fn monodromy_and_hill_multipliers_are_the_exact_ones() {
    for (gamma, kappa) in [(1.0, 0.15), (-1.0, 0.07)] {
        let model = RotatingFlutter { c: C, gamma };
        let family = |k: f64| model.system(k);
        let (r, omega) = model.cycle(kappa).unwrap();
        let exact = model.multipliers(kappa).unwrap();
        // Guess: the circle, perturbed.
        let ps = settings(5, 0.0, 1.0);
        let mut guess = vec![0.0; 22];
        guess[1] = 0.9 * r; // a_11
        guess[11 + 2] = 1.1 * r; // b_21
        guess[11 + 3] = 0.01; // a_22
        let collocation = FloquetMethod::Collocation(GaussLegendre::default());
        for floquet in [FloquetMethod::default(), FloquetMethod::Hill, collocation] {
            let s = continuation::periodic::PeriodicSettings { floquet, ..ps };
            let p = solve_cycle(&family, kappa, &guess, 1.05 * omega, &s).unwrap();
            assert!((p.radii[0] - r).abs() < 1e-10 && (p.omega - omega).abs() < 1e-10);
            let d = multiplier_distance(&p.multipliers.values, &exact);
            assert!(d < 1e-7, "gamma {gamma} {floquet:?}: {d:e}");
            // The collocation's error is controlled to 1e-10 of the matrix.
            if floquet == collocation {
                assert!(d < 1e-9, "gamma {gamma} collocation: {d:e}");
            }
            assert_eq!(p.stable, gamma > 0.0);
        }
    }
}
