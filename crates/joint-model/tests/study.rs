//! The machine's study recipes (`joint_model::study`) on the reference set along
//! xc at yc = 2, each against a result computed another way: the line study's
//! Hopf points against the zeros of the Routh-Hurwitz determinant (43), its
//! criticalities against the sign of l1 and its cycles against one period of
//! direct integration; the harmonic count `auto` against the truncation error
//! that direct integration shows; the search's cycle against the period its own
//! time integration measured, and against the branch it lies on; the forced
//! starts' cycles against the attractors of direct integration.

mod common;

use std::f64::consts::TAU;
use std::sync::OnceLock;

use common::{
    attractor, base, cycle_return_error, equilibrium_settings, family, hb_state, hurwitz_roots,
    periodic_settings, relative, XC_RANGE, YC,
};
use continuation::equilibrium::{BranchEnd, EquilibriumSettings};
use continuation::forced::cycle_state;
use continuation::periodic::{FloquetMethod, PeriodicSettings, SpecialKind};
use joint_model::family::{Coordinates, Parameter};
use joint_model::study::forced_start::{on_cycle, stable_cycles_at, CycleChoice};
use joint_model::study::line::{self, BranchStudy, Criticality, LineSettings};
use joint_model::study::search::{self, CycleSearch};
use joint_model::study::{cycles_at, harmonics};
use joint_model::FixedPoint;

/// The study along xc over [`XC_RANGE`] with the reference steps, `harmonics`
/// harmonics (`None`: chosen) and `search`.
fn settings(harmonics: Option<usize>, search: Option<CycleSearch>) -> LineSettings {
    let [min, max] = XC_RANGE;
    LineSettings {
        parameter: Parameter::Xc,
        start: min,
        equilibrium: EquilibriumSettings {
            lambda_min: min,
            lambda_max: max,
            ..equilibrium_settings(1e-8)
        },
        periodic: PeriodicSettings {
            lambda_min: min,
            lambda_max: max,
            ..periodic_settings(0, FloquetMethod::default())
        },
        harmonics,
        auto_tolerance: 1e-4,
        max_harmonics: 15,
        return_tolerance: 1e-3,
        search,
        fold_starts: None,
    }
}

fn run(settings: &LineSettings) -> BranchStudy {
    let start = FixedPoint::solve(&base().with_tool(settings.start, YC)).unwrap();
    line::run(base(), &start, settings, &()).unwrap()
}

/// The line study at n = 5 without a search, computed once.
fn study() -> &'static BranchStudy {
    static STUDY: OnceLock<BranchStudy> = OnceLock::new();
    STUDY.get_or_init(|| run(&settings(Some(5), None)))
}

#[test]
fn the_line_study_has_the_routh_hurwitz_hopf_points_and_one_branch_between_them() {
    let study = study();
    assert!(study.failures.is_empty(), "{:?}", study.failures);
    let hopf = &study.equilibrium.hopf;
    let roots = hurwitz_roots(YC, XC_RANGE);
    assert_eq!(hopf.len(), 2, "{hopf:?}");
    assert_eq!(roots.len(), 2, "{roots:?}");
    for (h, root) in hopf.iter().zip(&roots) {
        assert!((h.lambda - root).abs() < 1e-8, "{} vs {root}", h.lambda);
    }
    // The branch born at the first Hopf point returns to the second, which so
    // starts no branch of its own.
    assert_eq!(study.cycles.len(), 1);
    let branch = &study.cycles[0];
    assert_eq!((branch.id, branch.hopf, branch.harmonics), (1, Some(0), 5));
    match branch.branch.end {
        BranchEnd::ReturnedToEquilibrium { lambda } => {
            assert!((lambda - hopf[1].lambda).abs() < 1e-3, "{lambda}")
        }
        ref end => panic!("{end:?}"),
    }
    // The criticality read from the cycles' multipliers is the one the sign of
    // the normal form's l1 implies, at both points.
    for (k, (c, l1)) in study.criticality.iter().zip(&study.l1).enumerate() {
        let from_l1 = Criticality::of_l1(l1.expect("l1"));
        assert_eq!(*c, from_l1, "Hopf {}", k + 1);
        assert!(c.is_some());
    }
    // Every 25th cycle closes on itself after one period of direct integration
    // to the HB truncation at n = 5.
    for p in branch.branch.points.iter().step_by(25) {
        let error = cycle_return_error(p, 5);
        assert!(error < 5e-3, "xc {}: {error:e}", p.lambda);
    }
}

#[test]
fn cycles_at_solves_the_branch_exactly_between_its_points() {
    let branch = &study().cycles[0];
    let relative = family(Coordinates::Relative);
    let ps = settings(Some(5), None).periodic(5);
    // Half-way between two stored points, where the interpolation alone is off.
    let (a, b) = (&branch.branch.points[40], &branch.branch.points[41]);
    let xc = 0.5 * (a.lambda + b.lambda);
    let solved: Vec<_> = cycles_at::cycles_at(&relative, &branch.branch, xc, &ps)
        .map(Result::unwrap)
        .collect();
    assert!(!solved.is_empty());
    let p = solved
        .iter()
        .min_by(|x, y| {
            let d = |q: &&continuation::periodic::CyclePoint| (q.radii[0] - a.radii[0]).abs();
            d(x).total_cmp(&d(y))
        })
        .unwrap();
    assert_eq!(p.lambda, xc);
    // Exact: the solved cycle closes after one period as well as the stored
    // points do, and the interpolation was further off than the solve.
    let error = cycle_return_error(p, 5);
    let stored = cycle_return_error(a, 5).max(cycle_return_error(b, 5));
    assert!(error < 2.0 * stored, "{error:e} vs {stored:e}");
    let interpolated = 0.5 * (a.radii[0] + b.radii[0]);
    assert!((interpolated - p.radii[0]).abs() > 1e-9 * p.radii[0]);
    // The cycles of one value are distinct orbits.
    assert!(solved
        .iter()
        .enumerate()
        .all(|(i, x)| solved[..i].iter().all(|y| !cycles_at::same_orbit(x, y))));
}

/// The agreement of n with n + 2 asked of the harmonic count: tighter than
/// n = 5 gives on this branch (its folds and largest radii move by about 1e-5
/// from n = 5 to 7).
const TOLERANCE: f64 = 1e-6;

#[test]
fn the_harmonic_count_auto_lowers_the_truncation_error_of_direct_integration() {
    let study = study();
    let s = settings(None, None);
    let hopf = relative(&study.equilibrium.hopf[0]);
    let choice = harmonics::choose(
        &family(Coordinates::Relative),
        &hopf,
        |n| s.periodic(n),
        TOLERANCE,
        15,
        (&(), "test"),
    )
    .unwrap();
    assert!(choice.unconverged.is_none());
    let n = choice.harmonics;
    assert!(n > 5, "n = {n}: {:?}", choice.comparisons);
    let last = choice.comparisons.last().unwrap();
    assert!(last.converged(TOLERANCE) && last.harmonics == n, "{last:?}");
    // n = 5 is not converged: its branch differs from n = 7's by more.
    assert!(!choice.comparisons[0].converged(TOLERANCE));
    // The truncation, measured by direct integration: one period from the HB
    // state misses it by far less at the chosen n than at n = 5, at the same
    // parameter values.
    let five = &study.cycles[0].branch;
    // (Next to the Hopf point the cycle is nearly harmonic at any n.)
    let grown = choice
        .branch
        .points
        .iter()
        .filter(|p| p.radii[0] > 0.1 * common::ro());
    for p in grown.step_by(40) {
        let q = cycles_at::cycles_at(
            &family(Coordinates::Relative),
            five,
            p.lambda,
            &s.periodic(5),
        )
        .filter_map(Result::ok)
        .min_by(|x, y| {
            let d = |c: &continuation::periodic::CyclePoint| (c.radii[0] - p.radii[0]).abs();
            d(x).total_cmp(&d(y))
        })
        .unwrap();
        let (at_n, at_five) = (cycle_return_error(p, n), cycle_return_error(&q, 5));
        assert!(
            at_n < at_five / 5.0 && at_n < 1e-4,
            "xc {}: n = {n} {at_n:e}, n = 5 {at_five:e}",
            p.lambda
        );
    }
}

#[test]
fn the_search_finds_the_large_cycle_and_knows_its_branch() {
    // xc = -1.0 (region V): the fixed point is stable and a large stable cycle
    // surrounds it; a kick of 4 ro reaches the cycle.
    let xc = -1.0;
    let s = CycleSearch {
        values: vec![xc],
        kick_amplitudes: vec![4.0],
        max_time: 3000.0,
        tolerance: 1e-6,
    };
    let with = run(&settings(Some(5), Some(s.clone())));
    let report = with.search.as_ref().unwrap();
    let found = &report.found[0];
    let stable: Vec<_> = found.cycles.iter().filter(|c| c.stable).collect();
    assert_eq!(stable.len(), 1, "{found:?}");
    let cycle = stable[0];
    // The HB frequency is the one the time integration measured.
    let period = TAU / cycle.frequency;
    assert!(
        (cycle.integrated_period - period).abs() < 1e-3 * period,
        "{} vs {period}",
        cycle.integrated_period
    );
    // It lies on the branch born at the first Hopf point: nothing new is
    // continued.
    assert_eq!(cycle.on_branch, Some(1));
    assert!(cycle.branches.is_empty());
    assert_eq!(with.cycles.len(), study().cycles.len());

    // Without that branch it is new: continued both ways, it folds where the
    // branch from the Hopf point folds.
    let ps = settings(Some(5), None).periodic(5);
    let mut failures = Vec::new();
    let (new, report) = search::run(
        &family(Coordinates::Relative),
        &s,
        &ps,
        &[],
        &mut failures,
        &(),
    );
    assert_eq!(
        report.found[0]
            .cycles
            .iter()
            .filter(|c| c.on_branch.is_some())
            .count(),
        0
    );
    assert!(!new.is_empty(), "{failures:?}");
    let folds = |b: &continuation::periodic::PeriodicBranch| -> Vec<f64> {
        b.special
            .iter()
            .filter(|s| s.kind == SpecialKind::Fold)
            .map(|s| s.lambda)
            .collect()
    };
    let reference = folds(&study().cycles[0].branch);
    let continued: Vec<f64> = new.iter().flat_map(|b| folds(&b.branch)).collect();
    assert!(!continued.is_empty());
    for f in &continued {
        assert!(
            reference.iter().any(|r| (r - f).abs() < 1e-6),
            "fold {f} not in {reference:?}"
        );
    }
}

#[test]
fn the_forced_starts_are_the_attractors_of_direct_integration() {
    // xc = -1.5 (region III): two stable cycles around the unstable fixed point,
    // an unstable one between them.
    let xc = -1.5;
    let params = base().with_tool(xc, YC);
    let s = settings(Some(5), None);
    let cycles = stable_cycles_at(params, &s, &()).unwrap();
    assert_eq!(cycles.len(), 2, "{cycles:?}");
    assert!(cycles[0].radii[0] < 0.5 * cycles[1].radii[0]);
    for c in &cycles {
        assert_eq!(c.lambda, xc);
        assert!(c.stable);
        // Direct integration from next to the HB state settles on it.
        let mut x = hb_state(c, 2, 5);
        for v in x.iter_mut() {
            *v *= 1.02;
        }
        let (radii, omega) = attractor(xc, &mut x, TAU / c.omega);
        for (r, h) in radii.iter().zip(&c.radii) {
            assert!((r - h).abs() < 1e-3 * h, "radius {r:e} vs HB {h:e}");
        }
        assert!((omega - c.omega).abs() < 1e-3 * c.omega);
    }
    // The start on each: its state at the phase, and the count.
    for (choice, c) in [
        (CycleChoice::Small, &cycles[0]),
        (CycleChoice::Large, &cycles[1]),
    ] {
        let start = on_cycle(params, choice, 0.25, &s, &()).unwrap();
        let cycle = start.cycle.unwrap();
        assert_eq!((cycle.frequency, cycle.stable_cycles), (c.omega, 2));
        let state = cycle_state(c, 2, 0.25 * TAU / c.omega).unwrap();
        assert_eq!(start.state, state);
    }
    // In region I (xc = -1.75, before the first Hopf point) there is none.
    let none = on_cycle(
        base().with_tool(-1.75, YC),
        CycleChoice::Small,
        0.0,
        &s,
        &(),
    );
    assert!(none
        .unwrap_err()
        .message
        .contains("no stable self-excited cycle"));
}
