//! The Koopman-Hill projection and the fixed-step (Gauss–Legendre) monodromy on
//! the traveling joint's cycle branch (reference parameters, xc at yc = 2, n = 5)
//! against the monodromy matrix from time integration: the multipliers
//! at every point, the accuracy norm, the stability verdicts, and the located
//! folds and tori of the branch followed with each.

mod common;

use std::sync::OnceLock;

use common::{equilibria, family, paired_distance, relative};
use continuation::equilibrium::HopfPoint;
use continuation::integrate::{Dop853, GaussLegendre};
use continuation::periodic::{
    branch_from_hopf, solve_cycle, CyclePoint, FloquetMethod, PeriodicBranch, PeriodicSettings,
    SpecialKind,
};
use joint_model::family::Coordinates;

/// The reference cycle branches (n = 5) with the Floquet method `floquet`.
fn periodic_settings(floquet: FloquetMethod) -> PeriodicSettings {
    common::periodic_settings(5, floquet)
}

/// The first Hopf point of the equilibrium branch, in relative coordinates.
fn hopf() -> &'static HopfPoint {
    static HOPF: OnceLock<HopfPoint> = OnceLock::new();
    HOPF.get_or_init(|| relative(&equilibria(1e-10).hopf[0]))
}

fn branch(floquet: FloquetMethod) -> PeriodicBranch {
    branch_from_hopf(
        &family(Coordinates::Relative),
        hopf(),
        &periodic_settings(floquet),
    )
    .unwrap()
}

/// The monodromy branch (the default method), computed once.
fn monodromy_branch() -> &'static PeriodicBranch {
    static BRANCH: OnceLock<PeriodicBranch> = OnceLock::new();
    BRANCH.get_or_init(|| branch(FloquetMethod::default()))
}

/// A point solved again with `floquet`.
fn resolve(p: &CyclePoint, floquet: FloquetMethod) -> CyclePoint {
    solve_cycle(
        &family(Coordinates::Relative),
        p.lambda,
        &p.coefficients,
        p.omega,
        &periodic_settings(floquet),
    )
    .unwrap()
}

/// The largest distance between greedily paired multipliers.
fn distance(a: &CyclePoint, b: &CyclePoint) -> f64 {
    paired_distance(a.multipliers.values.clone(), b.multipliers.values.clone())
}

/// A tight monodromy integration, the reference.
fn tight() -> FloquetMethod {
    FloquetMethod::Monodromy(Dop853 {
        rtol: 1e-12,
        atol: 1e-14,
        ..Dop853::default()
    })
}

#[test]
fn multipliers_converge_to_the_monodromy_ones_with_the_hill_harmonics() {
    let points: Vec<&CyclePoint> = monodromy_branch().points.iter().step_by(30).collect();
    let references: Vec<CyclePoint> = points.iter().map(|p| resolve(p, tight())).collect();
    let worst = |floquet: FloquetMethod| {
        points
            .iter()
            .zip(&references)
            .map(|(p, r)| distance(&resolve(p, floquet), r))
            .fold(0.0, f64::max)
    };
    let mut table = Vec::new();
    for extra in [0, 1, 3, 5] {
        let d = worst(FloquetMethod::KoopmanHill {
            extra_harmonics: extra,
            steps: 1,
        });
        eprintln!("joint, n = 5, Hill harmonics {}: {d:.2e}", 5 + extra);
        table.push(d);
    }
    // With the HB's own 5 harmonics the Hill matrix lacks half of K_t's; with 10
    // it has them all and the projection meets the tight integration.
    assert!(table[0] > 1e-4, "{table:?}");
    assert!(
        table[1] < table[0] / 10.0 && table[2] < table[1] / 10.0,
        "{table:?}"
    );
    assert!(table[3] < 1e-8, "{table:?}");
    // As close as the default monodromy integration is.
    let default = worst(FloquetMethod::default());
    eprintln!("joint, n = 5, default monodromy: {default:.2e}");
    assert!(table[3] < default, "{table:?} vs {default:e}");
}

#[test]
fn collocated_multipliers_meet_the_tight_integration_at_every_point() {
    let collocation = FloquetMethod::Collocation(GaussLegendre::default());
    // The default monodromy (DOP853) is measured against tight collocation, the
    // collocation against tight DOP853: each against the other method.
    let tight_collocation = FloquetMethod::Collocation(GaussLegendre {
        tolerance: 1e-13,
        ..GaussLegendre::default()
    });
    let (mut worst, mut default) = (0.0_f64, 0.0_f64);
    for p in &monodromy_branch().points {
        worst = worst.max(distance(&resolve(p, collocation), &resolve(p, tight())));
        default = default.max(distance(p, &resolve(p, tight_collocation)));
    }
    eprintln!("joint, n = 5: collocation {worst:.2e}, default monodromy {default:.2e}");
    assert!(worst < 1e-8, "collocation {worst:e}");
    // The default (DOP853 in equal steps within rtol 3e-9, 2.2e-8 away) is as
    // close as the adaptive DOPRI5 at rtol 1e-8 it replaced, whose worst point
    // was 6.4e-8 away (the near-double multiplier pair at the fold xc =
    // -1.667); at rtol 1e-8 it would be 8.0e-8 away.
    assert!(default < 6.4e-8, "default monodromy {default:e}");
    assert!(
        worst < default,
        "collocation {worst:e} vs DOP853 {default:e}"
    );
}

#[test]
fn the_koopman_hill_branch_has_the_monodromy_verdicts_accuracy_folds_and_tori() {
    same_branch(&branch(FloquetMethod::koopman_hill(5)));
}

#[test]
fn the_collocated_branch_has_the_monodromy_verdicts_accuracy_folds_and_tori() {
    same_branch(&branch(
        FloquetMethod::Collocation(GaussLegendre::default()),
    ));
}

/// `other` has the monodromy branch's points, verdicts, multipliers and accuracy
/// norm (1e-7), and its special points (folds to 1e-9, the others to 1e-7).
fn same_branch(other: &PeriodicBranch) {
    let monodromy = monodromy_branch();
    assert_eq!(monodromy.points.len(), other.points.len());
    let (mut stable, mut unstable) = (0, 0);
    for (m, o) in monodromy.points.iter().zip(&other.points) {
        assert_eq!(m.lambda, o.lambda);
        assert_eq!(m.stable, o.stable, "xc {}", m.lambda);
        // Both within about 1e-8 of the exact multipliers of the HB orbit's
        // linearization; the accuracy norm is the same quantity from both.
        let d = distance(m, o);
        assert!(d < 1e-7, "xc {}: {d:e}", m.lambda);
        let (am, ao) = (m.multipliers.accuracy(), o.multipliers.accuracy());
        assert!((am.unwrap() - ao.unwrap()).abs() < 1e-7, "xc {}", m.lambda);
        if o.stable {
            stable += 1;
        } else {
            unstable += 1;
        }
    }
    assert!(
        stable > 10 && unstable > 10,
        "{stable} stable, {unstable} unstable"
    );
    let kinds = |b: &PeriodicBranch| b.special.iter().map(|s| s.kind).collect::<Vec<_>>();
    assert_eq!(kinds(monodromy), kinds(other));
    eprintln!("special points: {:?}", kinds(other));
    for (m, o) in monodromy.special.iter().zip(&other.special) {
        let tolerance = if m.kind == SpecialKind::Fold {
            1e-9
        } else {
            1e-7
        };
        assert!(
            (m.lambda - o.lambda).abs() < tolerance,
            "{:?}: {} vs {}",
            m.kind,
            m.lambda,
            o.lambda
        );
    }
}
