//! A fold is not also a branch point. At a fold of cycles a multiplier passes
//! through +1; Floquet multipliers by monodromy along the harmonic-balance orbit
//! put that passage a little off the HB fold (by the HB truncation error), so for
//! some step sizes it falls into a step next to the fold's. The forced Duffing
//! response has no branch point, only its two folds: followed with many step
//! sizes and few harmonics (a large truncation error), it must show exactly two
//! folds and no branch point every time.

use continuation::periodic::{branch_from_point, solve_cycle, SpecialKind};

use crate::problems::{settings, Duffing};

const MODEL: Duffing = Duffing {
    zeta: 0.05,
    gamma: 1.0,
    force: 0.1,
};

#[test]
fn the_duffing_response_has_its_two_folds_and_no_branch_point_at_any_step() {
    for harmonics in [1, 3] {
        for k in 0..24 {
            let mut ps = settings(harmonics, 0.4, 2.0);
            ps.arclength.initial_step = 0.004 + 0.002 * k as f64;
            ps.arclength.max_step = ps.arclength.initial_step * 1.5;
            let family = |w: f64| MODEL.system(w);
            let (a, b) = MODEL.linear_guess(0.5);
            let mut guess = vec![0.0; 2 * harmonics + 1];
            guess[1] = a;
            guess[2] = b;
            let start = solve_cycle(&family, 0.5, &guess, 0.0, &ps).unwrap();
            let br = branch_from_point(&family, &start, true, &ps).unwrap();
            let lambdas = |kind| -> Vec<f64> {
                br.special
                    .iter()
                    .filter(|s| s.kind == kind)
                    .map(|s| s.lambda)
                    .collect()
            };
            let h = ps.arclength.initial_step;
            let folds = lambdas(SpecialKind::Fold);
            assert_eq!(folds.len(), 2, "n = {harmonics}, h = {h}: {:?}", br.special);
            let branch_points = lambdas(SpecialKind::BranchPoint);
            assert!(
                branch_points.is_empty(),
                "n = {harmonics}, h = {h}: branch points {branch_points:?} beside the folds {folds:?}"
            );
            assert!(br.special.len() == 2, "{:?}", br.special);
        }
    }
}
