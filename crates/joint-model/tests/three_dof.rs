//! The 3-DOF system (27) against the 2-DOF one (29): with the screw on the axis
//! (ys = 0) the lateral and rotational motions decouple from the longitudinal one,
//! so a forced time-domain run of (27) must reproduce the run of (29) in (z1, z2),
//! and z3 must follow (30) driven by it. The same decoupling checks (27) taken as
//! a new machine model through the whole continuation path (docs/extending.md).

mod common;

use common::{critical_pair, equilibrium_settings, hb_state, periodic_settings, return_error};
use continuation::equilibrium::equilibrium_branch;
use continuation::family::FamilyError;
use continuation::forced::{simulate, RunSettings};
use continuation::periodic::{branch_from_hopf, CyclePoint, FloquetMethod, PeriodicSettings};
use continuation::polynomial::PolynomialSystem;
use continuation::vector_field::VectorField;
use joint_model::forced::{forcing_period, integrator, PAPER_CASES};
use joint_model::motion::{absolute, three_dof, three_dof_equilibrium};
use joint_model::{FixedPoint, NormalizedParams};

#[test]
fn three_dof_run_with_the_screw_on_axis_is_the_two_dof_run() {
    // The paper's Figure 8 case (xc = -1.7, e = 12 um, 500 Hz) with a stiff screw.
    let mut p = PAPER_CASES[0].params().unwrap();
    p.cs = 3.0;
    p.ys = 0.0;
    let period = forcing_period(&p);
    let settings = RunSettings {
        integrator: integrator(&p, 1e-11, 1_000_000),
        transient_periods: 0,
        periods: 40,
        samples_per_period: 16,
    };
    let planar = absolute(&p).unwrap();
    let spatial = three_dof(&p).unwrap();
    let (f2, f3) = (
        planar.first_order().unwrap(),
        spatial.first_order().unwrap(),
    );
    assert_eq!((f2.dim(), f3.dim()), (4, 6));
    // Start next to the equilibrium of each, with the same lateral offset.
    let z = FixedPoint::solve(&p).unwrap().z;
    let z3 = three_dof_equilibrium(&p).unwrap();
    assert!((z3[0] - z[0]).abs() < 1e-15 && (z3[1] - z[1]).abs() < 1e-15);
    let kick = 0.2 * p.ro;
    let x2 = [z[0] + kick, z[1], 0.0, 0.0];
    let x3 = [z3[0] + kick, z3[1], z3[2], 0.0, 0.0, 0.0];
    let a = simulate(&f2, &x2, 0.0, period, &settings).unwrap();
    let b = simulate(&f3, &x3, 0.0, period, &settings).unwrap();
    let mut moved = 0.0_f64;
    for j in 0..a.len() {
        let (s2, s3) = (a.state(j), b.state(j));
        for (u2, u3) in [
            (s2[0], s3[0]),
            (s2[1], s3[1]),
            (s2[2], s3[3]),
            (s2[3], s3[4]),
        ] {
            assert!((u2 - u3).abs() < 1e-8 * p.ro, "sample {j}: {u2} vs {u3}");
        }
        moved = moved.max((s3[2] - z3[2]).abs());
    }
    // The longitudinal motion is driven (30), not at rest.
    assert!(moved > 1e-3 * p.ro, "z3 moved by {moved}");
}

const YC: f64 = 2.0;

/// The reference machine at tool point `(xc, yc = 2)` with a stiff screw on the
/// axis (`ys = 0`), unforced.
fn on_axis(xc: f64) -> NormalizedParams {
    NormalizedParams {
        cs: 3.0,
        ys: 0.0,
        ..NormalizedParams::reference().with_tool(xc, YC)
    }
}

/// The 3-DOF system (27) as a family in xc: a closure is a `SystemFamily`.
fn three_dof_in_xc(xc: f64) -> Result<PolynomialSystem, FamilyError> {
    three_dof(&on_axis(xc)).map_err(|e| FamilyError {
        lambda: xc,
        message: e.to_string(),
    })
}

/// `|x(T) - x(0)|` over the cycle's amplitude `|x(0) - (z_rest, 0)|`, along the
/// 3-DOF field from the harmonic-balance state of `p` at t = 0.
fn cycle_return_error(p: &CyclePoint, harmonics: usize) -> f64 {
    let sys = three_dof_in_xc(p.lambda).unwrap();
    let field = sys.first_order().unwrap();
    let z = three_dof_equilibrium(&on_axis(p.lambda)).unwrap();
    let rest = [z[0], z[1], z[2], 0.0, 0.0, 0.0];
    let period = std::f64::consts::TAU / p.omega;
    return_error(&field, &hb_state(p, 3, harmonics), &rest, period)
}

/// A polynomial machine model through the whole path, on the 3-DOF system (27):
/// model -> `PolynomialSystem` (`three_dof`) -> family in xc -> equilibrium
/// branch -> Hopf points -> the cycle branch born at the first. With the screw on
/// the axis the lateral block is the 2-DOF system (29), so the Hopf points must
/// be pair crossings of the 2-DOF linearization (the closed-form 4x4 state
/// matrix, not the continuation's 6x6 one); each sampled cycle, integrated over
/// one period from its harmonic-balance state, must return to it.
#[test]
fn three_dof_model_from_equilibria_to_hopf_to_cycles() {
    let ro = NormalizedParams::reference().ro;
    let start = three_dof_equilibrium(&on_axis(-1.8)).unwrap();
    let es = equilibrium_settings(1e-10);
    let equilibria = equilibrium_branch(&three_dof_in_xc, &start, -1.8, true, &es).unwrap();
    assert_eq!(equilibria.hopf.len(), 2, "{:?}", equilibria.hopf);
    for h in &equilibria.hopf {
        let pair = critical_pair(&on_axis(h.lambda));
        assert!(pair.re.abs() < 1e-8, "xc {}: {pair}", h.lambda);
        assert!(
            (pair.im - h.omega).abs() < 1e-8 * h.omega,
            "xc {}: {pair} vs {}",
            h.lambda,
            h.omega
        );
    }
    assert!(equilibria.hopf[0].destabilizing && !equilibria.hopf[1].destabilizing);

    let settings = PeriodicSettings {
        max_points: 40,
        ..periodic_settings(5, FloquetMethod::Hill)
    };
    let cycles = branch_from_hopf(&three_dof_in_xc, &equilibria.hopf[0], &settings).unwrap();
    assert_eq!(cycles.points.len(), 40, "{:?}", cycles.end);
    for p in cycles.points.iter().step_by(13) {
        // The cycle has grown off the Hopf point and drives the screw (30).
        assert!(p.radii[0] > 1e-3 * ro && p.radii[2] > 0.0, "{:?}", p.radii);
        let error = cycle_return_error(p, 5);
        assert!(error < 5e-3, "xc {}: {error:e}", p.lambda);
    }
}
