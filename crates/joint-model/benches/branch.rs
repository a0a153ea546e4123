//! The traveling joint's xc study with the reference parameters (docs/model.md
//! section 7): the equilibrium branch with its two Hopf points, and the whole
//! cycle branch from the first Hopf point back to the second, n = 5, with Floquet
//! multipliers at every point by monodromy (adaptive DOPRI5 and fixed-step
//! Gauss–Legendre collocation), by Hill's method and by the Koopman-Hill
//! projection. Target for a cycle branch: under 50 ms on one core.

use std::hint::black_box;

use continuation::arclength::Settings;
use continuation::equilibrium::{equilibrium_branch, EquilibriumSettings, HopfPoint};
use continuation::integrate::GaussLegendre;
use continuation::periodic::{branch_from_hopf, FloquetMethod, PeriodicSettings, PhaseCondition};
use criterion::{criterion_group, criterion_main, Criterion};
use joint_model::family::{Coordinates, JointFamily, Parameter};
use joint_model::{FixedPoint, NormalizedParams};

fn families() -> (JointFamily, JointFamily) {
    let absolute = JointFamily {
        base: NormalizedParams::reference(),
        parameter: Parameter::Xc,
        coordinates: Coordinates::Absolute,
    };
    let relative = JointFamily {
        coordinates: Coordinates::Relative,
        ..absolute
    };
    (absolute, relative)
}

fn equilibrium_settings(ro: f64) -> EquilibriumSettings {
    EquilibriumSettings {
        arclength: Settings {
            max_step: 0.02,
            ..Settings::default()
        },
        lambda_min: -1.8,
        lambda_max: -0.3,
        max_points: 1000,
        scale: ro,
        lambda_tolerance: 1e-10,
    }
}

fn cycle_settings(ro: f64, floquet: FloquetMethod) -> PeriodicSettings {
    PeriodicSettings {
        harmonics: 5,
        scale: ro,
        phase: PhaseCondition::FirstSine,
        floquet,
        arclength: Settings {
            initial_step: 0.01,
            max_step: 0.05,
            ..Settings::default()
        },
        lambda_min: -1.9,
        lambda_max: -0.2,
        max_points: 2000,
        start_amplitude: 0.01,
        lambda_tolerance: 1e-8,
    }
}

fn branches(c: &mut Criterion) {
    let (absolute, relative) = families();
    let base = absolute.base;
    let ro = base.ro;
    let x0 = FixedPoint::solve(&base.with_tool(-1.8, 2.0))
        .expect("the reference fixed point")
        .z;
    let es = equilibrium_settings(ro);
    let mut group = c.benchmark_group("traveling joint, xc at yc = 2");
    group.sample_size(10);
    group.bench_function("equilibrium branch with Hopf points", |b| {
        b.iter(|| equilibrium_branch(&absolute, black_box(&x0), -1.8, true, &es))
    });
    let eq = equilibrium_branch(&absolute, &x0, -1.8, true, &es).expect("equilibrium branch");
    let hopf = HopfPoint {
        x: vec![0.0; 2],
        ..eq.hopf[0].clone()
    };
    for (name, floquet) in [
        ("monodromy", FloquetMethod::default()),
        (
            "collocation",
            FloquetMethod::Collocation(GaussLegendre::default()),
        ),
        ("hill", FloquetMethod::Hill),
        ("koopman_hill", FloquetMethod::koopman_hill(5)),
    ] {
        let settings = cycle_settings(ro, floquet);
        let br = branch_from_hopf(&relative, &hopf, &settings).expect("cycle branch");
        eprintln!(
            "cycle branch ({name}): {} points, {} special points, end {:?}",
            br.points.len(),
            br.special.len(),
            br.end
        );
        group.bench_function(format!("cycle branch Hopf to Hopf, n = 5, {name}"), |b| {
            b.iter(|| branch_from_hopf(&relative, black_box(&hopf), &settings))
        });
    }
    group.finish();
}

criterion_group!(benches, branches);
criterion_main!(benches);
