//! The first Lyapunov coefficient of the traveling joint's Hopf points (reference
//! set along xc at yc = 2) against the harmonic-balance cycles born there: near
//! each Hopf point the squared first-harmonic amplitude grows with xc at the
//! slope the normal form predicts from l1 and the speed of the critical
//! eigenvalue, the latter from joint-model's own linearization (independent of the
//! continuation's Jacobian); and the branch is stable where l1 < 0. (Measured:
//! the slopes agree to 3e-4 at both points and in both coordinates.)

mod common;

use common::{base, critical_pair, equilibria, family, periodic_settings, relative, YC};
use continuation::arclength::Settings;
use continuation::codim2::first_lyapunov_coefficient;
use continuation::equilibrium::HopfPoint;
use continuation::family::SystemFamily;
use continuation::hb::{Layout, Part};
use continuation::periodic::{branch_from_hopf, FloquetMethod, PeriodicSettings};
use joint_model::family::Coordinates;

fn hopf_points() -> Vec<HopfPoint> {
    let branch = equilibria(1e-11);
    assert_eq!(branch.hopf.len(), 2, "{:?}", branch.hopf);
    branch.hopf
}

/// The real part of the critical pair of joint-model's linearization at xc.
fn critical_real_part(xc: f64) -> f64 {
    critical_pair(&base().with_tool(xc, YC)).re
}

/// Least-squares `y = k1 d + k2 d^2`; returns `k1`.
fn linear_slope(samples: &[(f64, f64)]) -> f64 {
    let (mut s2, mut s3, mut s4, mut sy1, mut sy2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &(d, y) in samples {
        s2 += d * d;
        s3 += d * d * d;
        s4 += d * d * d * d;
        sy1 += y * d;
        sy2 += y * d * d;
    }
    (sy1 * s4 - sy2 * s3) / (s2 * s4 - s3 * s3)
}

#[test]
fn l1_predicts_the_amplitude_growth_of_the_hb_branch() {
    let ro = common::ro();
    for hopf in hopf_points() {
        let abs = family(Coordinates::Absolute).system(hopf.lambda).unwrap();
        let lyap = first_lyapunov_coefficient(&abs, &hopf.x).unwrap();
        assert!(lyap.real_part.abs() < 1e-8, "{}", lyap.real_part);
        assert!((lyap.omega - hopf.omega).abs() < 1e-8 * hopf.omega);
        // The relative form (rest point u = 0) is the same dynamics shifted.
        let rel = family(Coordinates::Relative).system(hopf.lambda).unwrap();
        let same = first_lyapunov_coefficient(&rel, &[0.0, 0.0]).unwrap();
        assert!(
            (same.l1 - lyap.l1).abs() < 1e-6 * lyap.l1.abs(),
            "{} vs {}",
            same.l1,
            lyap.l1
        );

        let h = 1e-5;
        let speed =
            (critical_real_part(hopf.lambda + h) - critical_real_part(hopf.lambda - h)) / (2.0 * h);
        // Small steps from a small first amplitude: many points where the
        // amplitude is still small.
        let settings = PeriodicSettings {
            arclength: Settings {
                initial_step: 0.0005,
                max_step: 0.002,
                ..Settings::default()
            },
            max_points: 40,
            start_amplitude: 0.005,
            ..periodic_settings(5, FloquetMethod::Hill)
        };
        let cycles =
            branch_from_hopf(&family(Coordinates::Relative), &relative(&hopf), &settings).unwrap();
        let layout = Layout {
            dofs: 2,
            harmonics: 5,
        };
        for dof in 0..2 {
            let samples: Vec<(f64, f64)> = cycles
                .points
                .iter()
                .map(|p| {
                    let a = p.coefficients[layout.index(dof, 1, Part::Cos)];
                    let b = p.coefficients[layout.index(dof, 1, Part::Sin)];
                    (p.lambda - hopf.lambda, (a * a + b * b) / (ro * ro))
                })
                .filter(|&(_, r2)| r2 < 0.04 * 0.04)
                .collect();
            assert!(samples.len() >= 8, "{} samples", samples.len());
            let measured = linear_slope(&samples);
            let predicted = lyap.squared_amplitude(dof, speed) / (ro * ro);
            let error = (measured - predicted).abs() / predicted.abs();
            assert!(
                error < 0.01,
                "xc {} dof {dof}: slope {measured:e} vs {predicted:e} (l1 {:e}, speed {speed:e})",
                hopf.lambda,
                lyap.l1
            );
        }
        // Criticality: the cycles near the Hopf point are stable exactly where l1 < 0.
        let near = &cycles.points[cycles.points.len().min(5)];
        assert_eq!(near.stable, lyap.supercritical(), "xc {}", hopf.lambda);
    }
}
