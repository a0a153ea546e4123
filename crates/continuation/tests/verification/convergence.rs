//! Harmonic convergence against the true steady state from time integration: the
//! change from n to n + 2 harmonics is an estimate of the error of n, and the
//! chosen n meets the tolerance.

use continuation::convergence::harmonic_convergence;
use continuation::hb::{HarmonicBalance, Layout};
use continuation::integrate::Dopri5Work;
use continuation::periodic::{branch_from_point, repad, solve_cycle, CyclePoint};

use crate::problems::{settings, settle, Duffing};

/// A strongly nonlinear resonant response: the upper branch at Omega = 1.6.
const MODEL: Duffing = Duffing {
    zeta: 0.05,
    gamma: 1.0,
    force: 0.3,
};
const OMEGA: f64 = 1.6;

/// The 7-harmonic solution at `OMEGA` on the upper (resonant) branch, reached by
/// continuation from Omega = 0.5, and the radius of the steady state that direct
/// integration converges to from it.
fn resonant() -> (CyclePoint, f64) {
    let family = |w: f64| MODEL.system(w);
    let ps = settings(7, 0.4, OMEGA);
    let (a, b) = MODEL.linear_guess(0.5);
    let mut guess = vec![0.0; 15];
    guess[1] = a;
    guess[2] = b;
    let start = solve_cycle(&family, 0.5, &guess, 0.0, &ps).unwrap();
    let br = branch_from_point(&family, &start, true, &ps).unwrap();
    assert!(
        br.special.is_empty(),
        "below the upper fold: {:?}",
        br.special
    );
    let last = br.points.iter().rev().find(|p| p.lambda <= OMEGA).unwrap();
    let point = solve_cycle(&family, OMEGA, &last.coefficients, 0.0, &ps).unwrap();
    assert!(point.stable && point.radii[0] > 1.4);
    let sys = MODEL.system(OMEGA).unwrap();
    let field = sys.first_order().unwrap();
    let mut x = vec![0.0; 2];
    HarmonicBalance::new(1, 7, 3, 1.0).state_at(&point.coefficients, OMEGA, 0.0, &mut x);
    let truth = settle(
        &field,
        OMEGA,
        &mut x,
        5000,
        1 << 14,
        &mut Dopri5Work::new(2),
    );
    (point, truth)
}

fn relative_error(point: &CyclePoint, truth: f64) -> f64 {
    (point.radii[0] - truth).abs() / truth
}

#[test]
fn the_change_to_n_plus_2_estimates_the_error_of_n() {
    let family = |w: f64| MODEL.system(w);
    let (point, truth) = resonant();
    let seven = Layout {
        dofs: 1,
        harmonics: 7,
    };
    let one = repad(
        &point.coefficients,
        seven,
        Layout {
            harmonics: 1,
            ..seven
        },
    )
    .unwrap();
    let one = solve_cycle(&family, OMEGA, &one, 0.0, &settings(1, 0.0, 2.0)).unwrap();
    let ps = settings(7, 0.0, 2.0);
    let low = harmonic_convergence(&family, &one, &ps).unwrap();
    let high = harmonic_convergence(&family, &low[2].point, &ps).unwrap();
    let harmonics: Vec<usize> = low.iter().chain(&high).map(|l| l.harmonics).collect();
    assert_eq!(harmonics, [1, 3, 5, 5, 7, 9]);
    assert!(low[0].radii_change.is_none() && high[0].radii_change.is_none());
    // n = 1, 3 from the first study, 5, 7 from the second (the truth is good to
    // about 1e-8, below the error of n = 7).
    let pairs = [
        (&low[0], &low[1]),
        (&low[1], &low[2]),
        (&high[0], &high[1]),
        (&high[1], &high[2]),
    ];
    for (level, next) in pairs {
        let error = relative_error(&level.point, truth);
        let estimate = next.radii_change.unwrap();
        assert!(
            (0.5..2.0).contains(&(error / estimate)),
            "n = {}: error {error:e}, change to n + 2 {estimate:e}",
            level.harmonics
        );
    }
    assert!(relative_error(&high[1].point, truth) < 1e-5);
}
