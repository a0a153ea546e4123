//! The traveling joint's xc study with the reference parameters (docs/model.md
//! section 7): the equilibrium branch with its two Hopf points, and the whole
//! cycle branch from the first Hopf point back to the second, n = 5, with Floquet
//! multipliers at every point by monodromy (adaptive DOP853 and fixed-step
//! Gauss–Legendre collocation), by Hill's method and by the Koopman-Hill
//! projection. Target for a cycle branch: under 50 ms on one core.

use std::hint::black_box;

use continuation::equilibrium::equilibrium_branch;
use continuation::integrate::GaussLegendre;
use continuation::periodic::{branch_from_hopf, FloquetMethod};
use criterion::{criterion_group, criterion_main, Criterion};
use joint_model::family::Coordinates;
use joint_model::FixedPoint;

/// The reference study's family and settings, shared with the tests.
#[path = "../tests/common/mod.rs"]
mod common;

fn branches(c: &mut Criterion) {
    let (absolute, relative) = (
        common::family(Coordinates::Absolute),
        common::family(Coordinates::Relative),
    );
    let start = common::XC_RANGE[0];
    let x0 = FixedPoint::solve(&common::base().with_tool(start, common::YC))
        .expect("the reference fixed point")
        .z;
    let es = common::equilibrium_settings(1e-10);
    let mut group = c.benchmark_group("traveling joint, xc at yc = 2");
    group.sample_size(10);
    group.bench_function("equilibrium branch with Hopf points", |b| {
        b.iter(|| equilibrium_branch(&absolute, black_box(&x0), start, true, &es))
    });
    let eq = equilibrium_branch(&absolute, &x0, start, true, &es).expect("equilibrium branch");
    let hopf = common::relative(&eq.hopf[0]);
    for (name, floquet) in [
        ("monodromy", FloquetMethod::default()),
        (
            "collocation",
            FloquetMethod::Collocation(GaussLegendre::default()),
        ),
        ("hill", FloquetMethod::Hill),
        ("koopman_hill", FloquetMethod::koopman_hill(5)),
    ] {
        let settings = common::periodic_settings(5, floquet);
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
