//! The boundaries of the reference set's (xc, yc) window traced by
//! `continuation::plane` from five seed lines, against independent computations:
//! 1-D studies at lines that were not seeds (each Hopf point and cycle fold they
//! locate lies on a traced curve within 1e-6 in xc, and each traced curve that
//! crosses such a line is found there), the Routh-Hurwitz condition (41)-(43)
//! along every Hopf curve, and the fold-of-cycles curve that ends on a Hopf curve
//! at its Bautin point.

mod common;
mod plane;

use std::sync::OnceLock;

use common::hurwitz;
use continuation::equilibrium::{BranchEnd, HopfPoint};
use continuation::periodic::{PeriodicBranch, SpecialKind};
use continuation::plane::{Atlas, BoundaryKind, Codim2Kind, CurveEnd, FoldSeed, SeedLine, Window};
use joint_model::{Linearization, NormalizedParams};
use plane::{hb_branch, line_study, trace_map, HARMONICS, XC, YC};

/// The lines of yc that are not seeds, where 1-D studies check the map.
const CHECKS: [f64; 2] = [1.75, 2.5];

const WINDOW: Window = Window {
    first: [XC.0, XC.1],
    second: [YC.0, YC.1],
};

/// The 1-D study at `yc`: its Hopf points and the cycle branches from them (from
/// the first, and from the second only when the first does not return there).
fn study(yc: f64) -> (Vec<HopfPoint>, Vec<PeriodicBranch>) {
    let hopf = line_study(yc);
    let mut cycles: Vec<PeriodicBranch> = Vec::new();
    for h in &hopf {
        let returned = cycles.iter().any(|b| match b.end {
            BranchEnd::ReturnedToEquilibrium { lambda } => (lambda - h.lambda).abs() < 1e-3,
            _ => false,
        });
        if !returned {
            cycles.push(hb_branch(yc, h, 600, (0.005, 0.02)));
        }
    }
    (hopf, cycles)
}

/// The located folds of a study's cycle branches, in increasing xc.
fn folds(cycles: &[PeriodicBranch]) -> Vec<f64> {
    let mut xs: Vec<f64> = cycles
        .iter()
        .flat_map(|b| &b.special)
        .filter(|s| s.kind == SpecialKind::Fold)
        .map(|s| s.lambda)
        .collect();
    xs.sort_by(f64::total_cmp);
    xs
}

fn atlas() -> &'static Atlas {
    static ATLAS: OnceLock<Atlas> = OnceLock::new();
    ATLAS.get_or_init(|| {
        let seeds: Vec<SeedLine> = WINDOW
            .seed_lines(5)
            .into_iter()
            .map(|yc| {
                let (hopf, branches) = study(yc);
                let folds = branches
                    .iter()
                    .flat_map(|b| &b.special)
                    .filter(|s| s.kind == SpecialKind::Fold)
                    .filter_map(|s| s.point.clone())
                    .map(|cycle| FoldSeed {
                        cycle,
                        harmonics: HARMONICS,
                    })
                    .collect();
                SeedLine {
                    second: yc,
                    hopf,
                    folds,
                    tori: Vec::new(),
                    doublings: Vec::new(),
                }
            })
            .collect();
        trace_map(NormalizedParams::reference(), WINDOW, &seeds, &CHECKS)
    })
}

/// The crossings of the line `yc` by the curves of `kind`, in increasing xc.
fn crossings(atlas: &Atlas, kind: BoundaryKind, yc: f64) -> Vec<f64> {
    let mut xs: Vec<f64> = atlas
        .curves
        .iter()
        .filter(|c| c.kind == kind)
        .flat_map(|c| &c.crossings)
        .filter(|c| c.line == yc)
        .map(|c| c.first)
        .collect();
    xs.sort_by(f64::total_cmp);
    xs
}

/// Both lists have the same length and agree pairwise within 1e-6.
fn same_points(line: f64, what: &str, study: &[f64], map: &[f64]) {
    assert_eq!(
        study.len(),
        map.len(),
        "yc {line} {what}: {study:?} vs {map:?}"
    );
    for (a, b) in study.iter().zip(map) {
        assert!((a - b).abs() < 1e-6, "yc {line} {what}: {a} vs {b}");
    }
}

#[test]
fn one_d_studies_off_the_seeds_find_exactly_the_traced_curves() {
    let atlas = atlas();
    assert!(atlas.failures.is_empty(), "{:?}", atlas.failures);
    for line in CHECKS {
        let (hopf, cycles) = study(line);
        let hopf: Vec<f64> = hopf.iter().map(|h| h.lambda).collect();
        same_points(
            line,
            "Hopf",
            &hopf,
            &crossings(atlas, BoundaryKind::Hopf, line),
        );
        let map = crossings(atlas, BoundaryKind::CycleFold, line);
        same_points(line, "folds", &folds(&cycles), &map);
    }
    // yc = 1.75: seven boundaries, eight regions (docs: the Hopf curve twice,
    // the fold curves from the Bautin point and of the large cycles, and the
    // closed fold curve twice).
    let at = |kind| crossings(atlas, kind, 1.75).len();
    assert_eq!(
        (at(BoundaryKind::Hopf), at(BoundaryKind::CycleFold)),
        (2, 5)
    );
}

#[test]
fn every_curve_is_traced_once() {
    let atlas = atlas();
    let count = |kind| atlas.curves.iter().filter(|c| c.kind == kind).count();
    // One Hopf curve; fold curves: from the Bautin point, the two flanks of the
    // large cycles' curve (joined below the window), and one closed curve.
    assert_eq!(count(BoundaryKind::Hopf), 1);
    assert_eq!(count(BoundaryKind::CycleFold), 4);
    let closed = atlas
        .curves
        .iter()
        .filter(|c| c.ends == [CurveEnd::Closed, CurveEnd::Closed])
        .count();
    assert_eq!(closed, 1);
    // No two curves of a kind cross a line at the same place.
    for a in &atlas.curves {
        for b in atlas
            .curves
            .iter()
            .filter(|b| b.id > a.id && b.kind == a.kind)
        {
            for c in &a.crossings {
                assert!(!b.passes(c.line, c.first, 1e-6), "{} and {}", a.id, b.id);
            }
        }
    }
}

#[test]
fn the_hopf_curve_satisfies_routh_hurwitz_along_its_length() {
    let atlas = atlas();
    let hopf = atlas
        .curves
        .iter()
        .find(|c| c.kind == BoundaryKind::Hopf)
        .unwrap();
    assert!(hopf.points.len() > 50, "{}", hopf.points.len());
    for p in &hopf.points {
        let at = NormalizedParams::reference().with_tool(p.first, p.second);
        // (43): a1 a2 a3 - a0 a3^2 - a1^2 = 0 on the boundary of (42).
        let (hurwitz, scale) = hurwitz(&at);
        assert!(
            hurwitz.abs() < 1e-9 * scale,
            "({}, {}): {hurwitz:e}",
            p.first,
            p.second
        );
    }
    // Its lowest point, a turn in yc.
    let lowest = atlas
        .codim2
        .iter()
        .find(|c| c.kind == Codim2Kind::TurnSecond && c.curves == [hopf.id])
        .unwrap();
    let min = hopf
        .points
        .iter()
        .map(|p| p.second)
        .fold(f64::INFINITY, f64::min);
    assert!(lowest.point.second <= min + 1e-12 && min - lowest.point.second < 1e-3);
}

/// The real part of the critical pair of joint-model's linearization.
fn critical_real_part(xc: f64, yc: f64) -> f64 {
    Linearization::at(&NormalizedParams::reference().with_tool(xc, yc))
        .unwrap()
        .critical()
        .re
}

#[test]
fn a_fold_curve_ends_at_the_bautin_point_of_the_hopf_curve() {
    let atlas = atlas();
    let bautin: Vec<_> = atlas
        .codim2
        .iter()
        .filter(|c| c.kind == Codim2Kind::Bautin)
        .collect();
    assert_eq!(bautin.len(), 1, "{bautin:?}");
    let b = bautin[0];
    let end = atlas
        .codim2
        .iter()
        .find(|c| c.kind == Codim2Kind::FoldMeetsHopf)
        .unwrap();
    // The fold curve and the Hopf curve meet there, each named at both points.
    assert_eq!(end.curves.len(), 2);
    assert!(b.curves.contains(&end.curves[0]) && b.curves.contains(&end.curves[1]));
    // The end lies on the Hopf curve (joint-model's eigenvalues) next to the
    // Bautin point, whose l1 vanishes between the sub- and supercritical parts.
    let re = critical_real_part(end.point.first, end.point.second);
    assert!(re.abs() < 1e-6, "{re:e}");
    let distance = (end.point.first - b.point.first).hypot(end.point.second - b.point.second);
    assert!(distance < 1e-3, "{distance:e}");
    assert!(critical_real_part(b.point.first, b.point.second).abs() < 1e-9);
}
