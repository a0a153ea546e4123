//! The traveling joint with the reference parameters (docs/model.md section 7) along xc
//! at yc = 2, checked against independent computations: the Hopf points against
//! the eigenvalues of the linearization and the Routh-Hurwitz sign change, the
//! absolute and relative equations against each other, the harmonic-balance
//! cycles against direct time integration (one period, and the attractor), Hill
//! against monodromy multipliers, and the paper's n = 5 against more harmonics.

mod common;

use std::f64::consts::PI;
use std::sync::OnceLock;

use common::{
    attractor, base, critical_pair, cycle_return_error, dopri, equilibria, family, hb_state,
    hurwitz_roots, paired_distance, relative, XC_RANGE, YC,
};
use continuation::convergence::harmonic_convergence;
use continuation::equilibrium::{BranchEnd, EquilibriumBranch};
use continuation::family::SystemFamily;
use continuation::hb::Layout;
use continuation::integrate::Dopri5Work;
use continuation::periodic::{
    branch_from_hopf, repad, solve_cycle, CyclePoint, FloquetMethod, PeriodicBranch,
    PeriodicSettings,
};
use continuation::vector_field::Jacobian;
use joint_model::family::Coordinates;
use joint_model::{motion, FixedPoint, Linearization};

fn periodic_settings(harmonics: usize) -> PeriodicSettings {
    common::periodic_settings(harmonics, FloquetMethod::default())
}

/// The equilibrium branch along xc and the cycle branch (n = 5) from its first
/// Hopf point, computed once for all tests.
struct Reference {
    equilibria: EquilibriumBranch,
    cycles: PeriodicBranch,
}

fn reference() -> &'static Reference {
    static REFERENCE: OnceLock<Reference> = OnceLock::new();
    REFERENCE.get_or_init(|| {
        let equilibria = equilibria(1e-10);
        assert_eq!(equilibria.hopf.len(), 2, "{:?}", equilibria.hopf);
        // In relative coordinates the equilibrium is u = 0.
        let cycles = branch_from_hopf(
            &family(Coordinates::Relative),
            &relative(&equilibria.hopf[0]),
            &periodic_settings(5),
        )
        .unwrap();
        Reference { equilibria, cycles }
    })
}

fn linearization(xc: f64) -> Linearization {
    Linearization::at(&base().with_tool(xc, YC)).unwrap()
}

#[test]
fn hopf_points_are_eigenvalue_crossings_and_routh_hurwitz_sign_changes() {
    let hopf = &reference().equilibria.hopf;
    // Independent: bisection on the Routh-Hurwitz determinant from a scan.
    let roots = hurwitz_roots(YC, XC_RANGE);
    assert_eq!(roots.len(), 2, "{roots:?}");
    for (h, root) in hopf.iter().zip(&roots) {
        assert!((h.lambda - root).abs() < 1e-9, "{} vs {root}", h.lambda);
        // The coefficients stay positive: the loss of stability is the Hopf one.
        assert!(linearization(h.lambda)
            .characteristic()
            .iter()
            .all(|&a| a > 0.0));
        // The defining condition: a pair +-i omega of the linearization there.
        let pair = critical_pair(&base().with_tool(h.lambda, YC));
        assert!(pair.re.abs() < 1e-9, "{pair}");
        assert!(
            (pair.im - h.omega).abs() < 1e-9 * h.omega,
            "{pair} {}",
            h.omega
        );
    }
    // Unstable (flutter) between the two, stable outside.
    assert!(hopf[0].destabilizing && !hopf[1].destabilizing);
    let mid = 0.5 * (roots[0] + roots[1]);
    assert!(!linearization(mid).routh_hurwitz());
    assert!(linearization(roots[0] - 0.01).routh_hurwitz());
    assert!(linearization(roots[1] + 0.01).routh_hurwitz());
}

#[test]
fn absolute_and_relative_equations_give_the_same_motion() {
    let ro = base().ro;
    for xc in [-1.7, -1.5, -1.0] {
        let p = base().with_tool(xc, YC);
        let zf = FixedPoint::solve(&p).unwrap().z;
        let (abs, rel) = (motion::absolute(&p).unwrap(), motion::relative(&p).unwrap());
        let (fa, fr) = (abs.first_order().unwrap(), rel.first_order().unwrap());
        let u0 = [0.3 * ro, -0.2 * ro, 0.1 * ro, 0.4 * ro];
        let mut z = [zf[0] + u0[0], zf[1] + u0[1], u0[2], u0[3]];
        let mut u = u0;
        let times: Vec<f64> = (1..=40).map(|k| 0.5 * f64::from(k)).collect();
        let (mut zs, mut us) = (Vec::new(), Vec::new());
        let mut work = Dopri5Work::new(4);
        dopri(1e-12)
            .integrate_dense(
                &fa,
                0.0,
                &mut z,
                20.0,
                &times,
                |_, x| zs.push(x.to_vec()),
                &mut work,
            )
            .unwrap();
        dopri(1e-12)
            .integrate_dense(
                &fr,
                0.0,
                &mut u,
                20.0,
                &times,
                |_, x| us.push(x.to_vec()),
                &mut work,
            )
            .unwrap();
        let size = us.iter().flatten().fold(0.0_f64, |a, v| a.max(v.abs()));
        for (zt, ut) in zs.iter().zip(&us) {
            let shift = [zf[0], zf[1], 0.0, 0.0];
            for k in 0..4 {
                let d = (zt[k] - shift[k] - ut[k]).abs();
                assert!(d < 1e-8 * size, "xc {xc}: {d:e} of {size:e}");
            }
        }
    }
}

/// The branch point solved again with `harmonics` harmonics and `floquet`.
fn resolve(p: &CyclePoint, harmonics: usize, floquet: FloquetMethod) -> CyclePoint {
    let from = Layout {
        dofs: 2,
        harmonics: 5,
    };
    let guess = repad(&p.coefficients, from, Layout { harmonics, ..from }).unwrap();
    let settings = PeriodicSettings {
        floquet,
        ..periodic_settings(harmonics)
    };
    solve_cycle(
        &family(Coordinates::Relative),
        p.lambda,
        &guess,
        p.omega,
        &settings,
    )
    .unwrap()
}

/// Every 15th point of the branch: about fifteen, on every stretch.
fn sample() -> impl Iterator<Item = &'static CyclePoint> {
    reference().cycles.points.iter().step_by(15)
}

#[test]
fn one_period_from_the_hb_state_returns_to_it() {
    for p in sample() {
        let accuracy = p.multipliers.accuracy().expect("monodromy multipliers");
        let five = cycle_return_error(p, 5);
        // Within two orders of magnitude of the accuracy norm (above the floor of
        // the monodromy integration), and small.
        assert!(
            five < 100.0 * accuracy.max(1e-8),
            "xc {}: {five:e} vs {accuracy:e}",
            p.lambda
        );
        assert!(five < 5e-3, "xc {}: {five:e}", p.lambda);
        // It is the truncation: with n = 9 it is far smaller.
        let nine = cycle_return_error(&resolve(p, 9, FloquetMethod::default()), 9);
        assert!(
            nine < (five / 5.0).max(1e-8),
            "xc {}: {nine:e} vs {five:e}",
            p.lambda
        );
        assert!(nine < 3e-5, "xc {}: {nine:e}", p.lambda);
    }
}

#[test]
fn stable_cycles_are_the_attractors_of_direct_integration() {
    // Region IV (one stable cycle, unstable fixed point) and region V (the large
    // stable cycle around a stable fixed point).
    for xc in [-1.45, -1.0] {
        let near = reference()
            .cycles
            .points
            .iter()
            .filter(|p| p.stable)
            .min_by(|a, b| (a.lambda - xc).abs().total_cmp(&(b.lambda - xc).abs()))
            .unwrap();
        assert!((near.lambda - xc).abs() < 0.05);
        let settings = periodic_settings(5);
        let hb = solve_cycle(
            &family(Coordinates::Relative),
            xc,
            &near.coefficients,
            near.omega,
            &settings,
        )
        .unwrap();
        assert!(hb.stable);
        // Start nearby: the HB state, 10% larger in displacement, 5% smaller in
        // velocity.
        let mut x = hb_state(&hb, 2, 5);
        for (k, v) in x.iter_mut().enumerate() {
            *v *= if k < 2 { 1.1 } else { 0.95 };
        }
        let (radii, omega) = attractor(xc, &mut x, 2.0 * PI / hb.omega);
        for (r, h) in radii.iter().zip(&hb.radii) {
            assert!(
                (r - h).abs() < 1e-3 * h,
                "xc {xc}: radius {r:e} vs HB {h:e}"
            );
        }
        assert!(
            (omega - hb.omega).abs() < 1e-3 * hb.omega,
            "xc {xc}: {omega} vs {}",
            hb.omega
        );
    }
}

/// The largest distance between paired multipliers, the trivial ones excluded.
fn nontrivial_distance(a: &CyclePoint, b: &CyclePoint) -> f64 {
    paired_distance(
        a.multipliers.nontrivial().collect(),
        b.multipliers.nontrivial().collect(),
    )
}

#[test]
fn monodromy_and_hill_multipliers_agree_on_stable_and_unstable_points() {
    let (mut stable, mut unstable) = (0, 0);
    for p in sample() {
        for harmonics in [5, 9] {
            let monodromy = resolve(p, harmonics, FloquetMethod::default());
            let hill = resolve(p, harmonics, FloquetMethod::Hill);
            assert_eq!(monodromy.stable, hill.stable, "xc {}", p.lambda);
            let d = nontrivial_distance(&monodromy, &hill);
            // With n = 5 they differ by the truncation, of the order of the
            // accuracy norm; with n = 9 both are converged.
            let bound = if harmonics == 5 {
                10.0 * monodromy
                    .multipliers
                    .accuracy()
                    .expect("monodromy multipliers")
                    + 1e-7
            } else {
                1e-6
            };
            assert!(d < bound, "xc {} n {harmonics}: {d:e}", p.lambda);
        }
        if p.stable {
            stable += 1;
        } else {
            unstable += 1;
        }
    }
    assert!(
        stable >= 3 && unstable >= 3,
        "{stable} stable, {unstable} unstable"
    );
}

#[test]
fn five_harmonics_give_radii_to_1e_3_and_seven_to_1e_4() {
    let points = &reference().cycles.points;
    let settings = periodic_settings(5);
    for k in [20, 45, 60, 90, 120, 150, 180] {
        let p = &points[k];
        let levels = harmonic_convergence(&family(Coordinates::Relative), p, &settings).unwrap();
        let (five, seven, nine) = (&levels[0], &levels[1], &levels[2]);
        assert!(seven.radii_change.unwrap() < 1e-3, "xc {}", p.lambda);
        assert!(seven.omega_change.unwrap() < 1e-4, "xc {}", p.lambda);
        assert!(nine.change() < 1e-4, "xc {}", p.lambda);
        assert!(nine.change() < seven.change() / 5.0, "xc {}", p.lambda);
        assert!(
            five.accuracy().is_some_and(|a| a < 1e-2) && nine.accuracy().is_some_and(|a| a < 1e-5),
            "xc {}",
            p.lambda
        );
    }
}

#[test]
fn the_cycle_branch_returns_to_the_second_hopf_point() {
    let r = reference();
    let second = r.equilibria.hopf[1].lambda;
    match r.cycles.end {
        BranchEnd::ReturnedToEquilibrium { lambda } => {
            assert!((lambda - second).abs() < 1e-3, "{lambda} vs {second}")
        }
        ref end => panic!("{end:?}"),
    }
    // The field at the cycles' end is the relative one at the Hopf point: the
    // state matrix eigenvalues there are those of the linearization.
    let sys = family(Coordinates::Relative).system(second).unwrap();
    let field = sys.first_order().unwrap();
    let mut jac = vec![0.0; 16];
    field.jacobian(0.0, &[0.0; 4], &mut jac);
    let a = linearization(second).state_matrix();
    for (k, v) in jac.iter().enumerate() {
        assert!((v - a[(k / 4, k % 4)]).abs() < 1e-12 * a.norm());
    }
}
