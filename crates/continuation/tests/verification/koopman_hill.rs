//! The Koopman-Hill projection against independent multipliers: the closed-form
//! ones of the rotating flutter oscillator's exact cycles, and the monodromy
//! matrix's (time integration) on the forced Duffing oscillator's response curve,
//! with their convergence in the harmonics of the Hill matrix.

use continuation::integrate::Dop853;
use continuation::periodic::{
    branch_from_point, solve_cycle, CyclePoint, FloquetMethod, PeriodicBranch, PeriodicSettings,
};

use crate::problems::{multiplier_distance, settings, Duffing, RotatingFlutter};

const C: f64 = 0.1;

#[test]
fn flutter_multipliers_are_the_exact_ones() {
    for (gamma, kappa) in [(1.0, 0.15), (1.0, 0.3), (-1.0, 0.07)] {
        let model = RotatingFlutter { c: C, gamma };
        let family = |k: f64| model.system(k);
        let (r, omega) = model.cycle(kappa).unwrap();
        let mut guess = vec![0.0; 22];
        guess[1] = 0.9 * r; // a_11
        guess[11 + 2] = 1.1 * r; // b_21
        for floquet in [
            FloquetMethod::koopman_hill(5),
            FloquetMethod::KoopmanHill {
                extra_harmonics: 0,
                steps: 1,
            },
        ] {
            let ps = PeriodicSettings {
                floquet,
                ..settings(5, 0.0, 1.0)
            };
            let p = solve_cycle(&family, kappa, &guess, 1.05 * omega, &ps).unwrap();
            assert!((p.radii[0] - r).abs() < 1e-10 && (p.omega - omega).abs() < 1e-10);
            let d = multiplier_distance(&p.multipliers.values, &model.multipliers(kappa).unwrap());
            assert!(d < 1e-10, "gamma {gamma} kappa {kappa} {floquet:?}: {d:e}");
            assert_eq!(p.stable, gamma > 0.0);
            // The exact cycle's trivial multiplier is 1 to the projection's error.
            assert!(p.multipliers.accuracy().unwrap() < 1e-10);
        }
    }
}

const DUFFING: Duffing = Duffing {
    zeta: 0.05,
    gamma: 1.0,
    force: 0.1,
};

/// The response curve from Omega = 0.5 through both folds, n = 7, with `floquet`.
fn response(floquet: FloquetMethod) -> PeriodicBranch {
    let family = |w: f64| DUFFING.system(w);
    let ps = PeriodicSettings {
        floquet,
        ..settings(7, 0.4, 2.0)
    };
    let (a, b) = DUFFING.linear_guess(0.5);
    let mut guess = vec![0.0; 15];
    guess[1] = a;
    guess[2] = b;
    let start = solve_cycle(&family, 0.5, &guess, 0.0, &ps).unwrap();
    branch_from_point(&family, &start, true, &ps).unwrap()
}

#[test]
fn the_duffing_response_has_the_monodromy_multipliers_verdicts_and_folds() {
    let (monodromy, koopman) = (
        response(FloquetMethod::default()),
        response(FloquetMethod::koopman_hill(7)),
    );
    assert_eq!(monodromy.points.len(), koopman.points.len());
    let mut unstable = 0;
    for (m, k) in monodromy.points.iter().zip(&koopman.points) {
        assert_eq!(m.lambda, k.lambda);
        let d = multiplier_distance(&m.multipliers.values, &k.multipliers.values);
        // The monodromy integration's own error is about 1e-8.
        assert!(d < 1e-7, "Omega {}: {d:e}", m.lambda);
        assert_eq!(m.stable, k.stable, "Omega {}", m.lambda);
        unstable += usize::from(!k.stable);
    }
    assert!(unstable > 10, "the middle branch is unstable: {unstable}");
    let kinds = |b: &PeriodicBranch| b.special.iter().map(|s| s.kind).collect::<Vec<_>>();
    assert_eq!(kinds(&monodromy), kinds(&koopman));
    assert_eq!(monodromy.special.len(), 2);
    for (m, k) in monodromy.special.iter().zip(&koopman.special) {
        assert!(
            (m.lambda - k.lambda).abs() < 1e-9,
            "{} vs {}",
            m.lambda,
            k.lambda
        );
    }
}

/// Koopman-Hill multipliers at a point of the response for each Hill size, against
/// a tight monodromy integration: the worst distance for `extra` harmonics above
/// the HB's 7.
#[test]
fn duffing_multipliers_converge_with_the_hill_harmonics() {
    let br = response(FloquetMethod::default());
    let family = |w: f64| DUFFING.system(w);
    let tight = FloquetMethod::Monodromy(Dop853 {
        rtol: 1e-12,
        atol: 1e-14,
        ..Dop853::default()
    });
    let picks: Vec<&CyclePoint> = br.points.iter().step_by(br.points.len() / 6).collect();
    let at = |p: &CyclePoint, floquet| {
        let ps = PeriodicSettings {
            floquet,
            ..settings(7, 0.4, 2.0)
        };
        solve_cycle(&family, p.lambda, &p.coefficients, 0.0, &ps).unwrap()
    };
    let mut worst = Vec::new();
    for extra in [0, 1, 2, 4, 7] {
        let floquet = FloquetMethod::KoopmanHill {
            extra_harmonics: extra,
            steps: 1,
        };
        let d = picks
            .iter()
            .map(|p| {
                let (k, m) = (at(p, floquet), at(p, tight));
                multiplier_distance(&k.multipliers.values, &m.multipliers.values)
            })
            .fold(0.0, f64::max);
        eprintln!("Duffing, n = 7, Hill harmonics {}: {d:.2e}", 7 + extra);
        worst.push(d);
    }
    assert!(
        worst[0] > 1e-9,
        "the truncation shows at N_H = n: {worst:?}"
    );
    assert!(worst[4] < 1e-11 && worst[4] < worst[0] / 100.0, "{worst:?}");
}
