//! The regions along the continuation parameter (docs/model.md section 5): intervals
//! bounded by every located change of stability (the Hopf points and folds of
//! the equilibrium branch; the folds, period doublings, tori and branch points of
//! the periodic branches), each described by the fixed point's stability and the
//! numbers of stable and unstable cycles, and named I-VI when the sequence is the
//! paper's (Figure 4).
//!
//! The structure is read from the branches cut into segments at their located
//! special points ([`segments`]), not from the nearest computed point: a region
//! narrower than one step still gets the stabilities of the segments that span
//! it.

use continuation::equilibrium::{BranchEnd, EquilibriumBranch, HopfPoint};
use continuation::periodic::{SpecialKind, SpecialPoint};
use serde::Serialize;

pub use joint_model::regions::Structure;

use crate::study::branches::{BranchStudy, CycleBranch};
use segments::{segments, Change, Segment, Stop};
use travel::{CycleStop, EquilibriumStop};

mod segments;
pub mod travel;

/// One region.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Region {
    /// Lower end in the parameter.
    pub start: f64,
    /// Upper end.
    pub end: f64,
    /// What coexists inside.
    pub structure: Structure,
    /// I-VI, or R1, R2, ... when the sequence is not the paper's.
    pub name: String,
}

/// The regions of `study` over `range`. Adjacent intervals with the same
/// structure are one region.
pub fn regions(study: &BranchStudy, range: [f64; 2]) -> Vec<Region> {
    let width = range[1] - range[0];
    let eq = &study.equilibrium;
    let mut bounds: Vec<f64> = eq
        .hopf
        .iter()
        .map(|h| h.lambda)
        .chain(eq.folds.iter().map(|f| f.lambda))
        .chain(study.cycles.iter().flat_map(|c| {
            c.branch
                .special
                .iter()
                .filter(|s| crossing(s.kind).is_some())
                .map(|s| s.lambda)
        }))
        .filter(|&l| l > range[0] && l < range[1])
        .collect();
    bounds.push(range[0]);
    bounds.push(range[1]);
    bounds.sort_by(f64::total_cmp);
    bounds.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * width);
    let fixed_point = equilibrium_segments(eq);
    let cycles: Vec<Segment> = study
        .cycles
        .iter()
        .flat_map(|c| cycle_segments(c, &eq.hopf))
        .collect();
    let mut regions: Vec<Region> = Vec::new();
    for w in bounds.windows(2) {
        let structure = structure_at(&fixed_point, &cycles, 0.5 * (w[0] + w[1]));
        match regions.last_mut() {
            Some(last) if last.structure == structure => last.end = w[1],
            _ => regions.push(Region {
                start: w[0],
                end: w[1],
                structure,
                name: String::new(),
            }),
        }
    }
    let structures: Vec<Structure> = regions.iter().map(|r| r.structure).collect();
    for (r, name) in regions
        .iter_mut()
        .zip(joint_model::regions::names(&structures))
    {
        r.name = name;
    }
    regions
}

/// The structure at `lambda`: the stability of the first equilibrium segment
/// through it, and every crossing of a cycle segment with the vertical line at
/// `lambda`, counted with that segment's stability.
fn structure_at(fixed_point: &[Segment], cycles: &[Segment], lambda: f64) -> Structure {
    let fixed_point_stable = fixed_point
        .iter()
        .find(|s| s.crossings(lambda) > 0)
        .map(|s| s.stable);
    let count = |stable: bool| -> usize {
        cycles
            .iter()
            .filter(|s| s.stable == stable)
            .map(|s| s.crossings(lambda))
            .sum()
    };
    Structure {
        fixed_point_stable,
        stable_cycles: count(true),
        unstable_cycles: count(false),
    }
}

/// The number of multipliers a special point of a cycle moves across the unit
/// circle; `None` for the kinds that change no stability (the Hopf point a
/// branch starts from, its return to an equilibrium).
fn crossing(kind: SpecialKind) -> Option<usize> {
    match kind {
        SpecialKind::Fold | SpecialKind::BranchPoint | SpecialKind::PeriodDoubling => Some(1),
        SpecialKind::Torus => Some(2),
        SpecialKind::Hopf | SpecialKind::ReturnToEquilibrium => None,
    }
}

fn count(n: usize) -> i64 {
    i64::try_from(n).unwrap_or(i64::MAX)
}

/// The change of a special point of a cycle: with its located cycle, the
/// multipliers outside the unit circle once the `k` nearest to it (the
/// crossing ones) are left out.
fn cycle_change(s: &SpecialPoint, k: usize) -> Change {
    let crossing = count(k);
    match &s.point {
        Some(p) => {
            let mut distance: Vec<f64> =
                p.multipliers.nontrivial().map(|m| m.norm() - 1.0).collect();
            distance.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
            let low = count(distance.iter().skip(k).filter(|d| **d > 0.0).count());
            Change::Between { low, crossing }
        }
        None => Change::Either(crossing),
    }
}

/// The segments of a periodic branch, from the Hopf point it starts at to the
/// Hopf point it returns to (the located one nearest its return, which is only
/// extrapolated) or its last point.
fn cycle_segments(c: &CycleBranch, hopf: &[HopfPoint]) -> Vec<Segment> {
    let start = c.hopf.and_then(|k| hopf.get(k)).map(|h| h.lambda);
    let mut end = None;
    let mut stops = Vec::new();
    for stop in travel::cycle(&c.branch) {
        match stop {
            CycleStop::Point(p) => stops.push(Stop::Point {
                lambda: p.lambda,
                unstable: count(p.multipliers.signature().unstable()),
            }),
            CycleStop::Special(s) => match crossing(s.kind) {
                Some(k) => stops.push(Stop::Special {
                    lambda: s.lambda,
                    change: cycle_change(s, k),
                }),
                None if s.kind == SpecialKind::ReturnToEquilibrium => {
                    end = hopf
                        .iter()
                        .map(|h| h.lambda)
                        .min_by(|a, b| (a - s.lambda).abs().total_cmp(&(b - s.lambda).abs()))
                        .or(Some(s.lambda));
                }
                None => {}
            },
        }
    }
    // A closed family ends where it began: its last step, back to the first
    // point, belongs to it too.
    if let (BranchEnd::Closed { .. }, Some(p)) = (&c.branch.end, c.branch.points.first()) {
        stops.push(Stop::Point {
            lambda: p.lambda,
            unstable: count(p.multipliers.signature().unstable()),
        });
    }
    segments(&stops, start, end)
}

/// The segments of the equilibrium branch. A Hopf point moves its pair into the
/// right half plane along the travel when it is destabilizing (with growing
/// parameter) and the travel there goes up in the parameter.
fn equilibrium_segments(eq: &EquilibriumBranch) -> Vec<Segment> {
    let travel = travel::equilibrium(eq);
    // The nearest stop that is not a Hopf point (the travel turns only at one).
    fn lambda_near<'a, 'b: 'a>(
        mut stops: impl Iterator<Item = &'a EquilibriumStop<'b>>,
    ) -> Option<f64> {
        stops
            .find(|s| !matches!(s, EquilibriumStop::Hopf(_)))
            .map(EquilibriumStop::lambda)
    }
    let stops: Vec<Stop> = travel
        .iter()
        .enumerate()
        .map(|(k, stop)| match stop {
            EquilibriumStop::Point(p) => Stop::Point {
                lambda: p.lambda,
                unstable: count(p.eigenvalues.iter().filter(|l| l.re >= 0.0).count()),
            },
            EquilibriumStop::Hopf(h) => {
                let before = lambda_near(travel[..k].iter().rev()).unwrap_or(h.lambda);
                let after = lambda_near(travel[k + 1..].iter()).unwrap_or(h.lambda);
                let up = after > before;
                Stop::Special {
                    lambda: h.lambda,
                    change: Change::By(if h.destabilizing == up { 2 } else { -2 }),
                }
            }
            EquilibriumStop::Fold(f) => Stop::Special {
                lambda: f.lambda,
                change: Change::Either(1),
            },
        })
        .collect();
    segments(&stops, None, None)
}

#[cfg(test)]
mod tests {
    use continuation::equilibrium::{BranchEnd, EquilibriumBranch, EquilibriumPoint, HopfPoint};
    use continuation::floquet::Multipliers;
    use continuation::periodic::{CyclePoint, PeriodicBranch, SpecialPoint};
    use num_complex::Complex;

    use super::*;
    use crate::study::branches::CycleBranch;

    fn hopf(lambda: f64, destabilizing: bool) -> HopfPoint {
        HopfPoint {
            lambda,
            x: vec![0.0; 2],
            omega: 1.0,
            real_part: 0.0,
            eigenvector: Vec::new(),
            destabilizing,
        }
    }

    /// A cycle at `lambda` whose non-trivial multiplier is `rho`.
    fn cycle(lambda: f64, rho: f64) -> CyclePoint {
        let values = vec![Complex::new(1.0, 0.0), Complex::new(rho, 0.0)];
        CyclePoint {
            lambda,
            omega: 1.0,
            coefficients: Vec::new(),
            radii: vec![1.0; 2],
            biases: vec![0.0; 2],
            multipliers: Multipliers::autonomous(values, true),
            stable: rho < 1.0,
            iterations: 2,
            step: 0.1,
        }
    }

    /// A piece of a cycle branch: from, to, stable, and how many points inside.
    type Piece = (f64, f64, bool, u32);

    /// A cycle branch from the Hopf point `hopf` drawn as straight pieces in the
    /// parameter, a located fold (multiplier at +1) between successive pieces.
    fn branch(hopf: usize, pieces: &[Piece]) -> CycleBranch {
        let mut points = Vec::new();
        let mut special = Vec::new();
        for &(from, to, stable, n) in pieces {
            if let Some(after_point) = points.len().checked_sub(1) {
                special.push(SpecialPoint {
                    kind: SpecialKind::Fold,
                    lambda: from,
                    omega: 1.0,
                    multipliers: Vec::new(),
                    after_point,
                    test: 0.0,
                    point: Some(cycle(from, 1.0)),
                });
            }
            for i in 0..n {
                let lambda = from + (to - from) * (f64::from(i) + 0.5) / f64::from(n);
                points.push(cycle(lambda, if stable { 0.5 } else { 1.5 }));
            }
        }
        CycleBranch {
            id: 1,
            hopf: Some(hopf),
            harmonics: 5,
            branch: PeriodicBranch {
                points,
                special,
                end: BranchEnd::ReturnedToEquilibrium { lambda: 7.0 },
                start: String::new(),
            },
        }
    }

    /// The equilibrium on [0, 12] computed every `step`, unstable between the
    /// Hopf points `h` (a pair at real part -+0.1), with `cycles`.
    fn study(h: [f64; 2], step: f64, cycles: Vec<CycleBranch>) -> BranchStudy {
        let count = (12.0 / step).round() as u32;
        let points = (0..=count)
            .map(|i| {
                let lambda = step * f64::from(i);
                let stable = !(h[0]..h[1]).contains(&lambda);
                let re = if stable { -0.1 } else { 0.1 };
                EquilibriumPoint {
                    lambda,
                    x: vec![0.0; 2],
                    eigenvalues: vec![Complex::new(re, 1.0), Complex::new(re, -1.0)],
                    stable,
                }
            })
            .collect();
        BranchStudy {
            equilibrium: EquilibriumBranch {
                points,
                hopf: vec![hopf(h[0], true), hopf(h[1], false)],
                folds: Vec::new(),
                end: BranchEnd::ParameterRange { lambda: 12.0 },
            },
            cycles,
            criticality: vec![None, None],
            l1: vec![None, None],
            harmonics: 5,
            comparisons: Vec::new(),
            failures: Vec::new(),
            search: None,
            fold_starts: Vec::new(),
        }
    }

    /// The paper's structure on [0, 12]: Hopf points at 4 and 7, folds at 5, 2
    /// and 10 on the branch between them.
    fn paper(pieces: &[Piece]) -> BranchStudy {
        study([4.0, 7.0], 0.1, vec![branch(0, pieces)])
    }

    const PAPER_BRANCH: [Piece; 4] = [
        (4.0, 5.0, true, 20),
        (5.0, 2.0, false, 20),
        (2.0, 10.0, true, 20),
        (10.0, 7.0, false, 20),
    ];

    fn structure(fixed_point: bool, stable: usize, unstable: usize) -> Structure {
        Structure {
            fixed_point_stable: Some(fixed_point),
            stable_cycles: stable,
            unstable_cycles: unstable,
        }
    }

    #[test]
    fn the_papers_structure_is_named_i_to_vi() {
        let r = regions(&paper(&PAPER_BRANCH), [0.0, 12.0]);
        let names: Vec<&str> = r.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, joint_model::regions::NAMES);
        let ends: Vec<f64> = r.iter().map(|r| r.end).collect();
        assert_eq!(ends, [2.0, 4.0, 5.0, 7.0, 10.0, 12.0]);
        assert_eq!(r[2].structure, structure(false, 2, 1));
    }

    #[test]
    fn another_structure_gets_neutral_labels_and_equal_neighbours_merge() {
        // Without the fold at 10 the large cycle persists to the end: no region VI.
        let r = regions(&paper(&PAPER_BRANCH[..3]), [0.0, 12.0]);
        let names: Vec<&str> = r.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["R1", "R2", "R3", "R4", "R5"]);
        // A range inside region V is one region, though it holds no boundary.
        let inside = regions(&paper(&PAPER_BRANCH), [7.5, 9.5]);
        assert_eq!(inside.len(), 1);
        assert_eq!((inside[0].start, inside[0].end), (7.5, 9.5));
        assert_eq!(inside[0].structure.stable_cycles, 1);
        assert_eq!(inside[0].structure.unstable_cycles, 1);
    }

    /// The first Hopf point at 4.048 with the first fold 0.001 above it, both
    /// between the equilibria computed at 4.0 and 4.1, one cycle computed
    /// between them: region III is 0.001 wide and the nearest computed
    /// equilibrium (at 4.0) is stable, but the segments give it its structure.
    #[test]
    fn a_region_narrower_than_a_step_gets_the_structure_of_its_segments() {
        let pieces = [
            (4.048, 4.049, true, 1),
            (4.049, 2.0, false, 20),
            (2.0, 10.0, true, 20),
            (10.0, 7.0, false, 20),
        ];
        let coarse = regions(
            &study([4.048, 7.0], 0.1, vec![branch(0, &pieces)]),
            [0.0, 12.0],
        );
        let names: Vec<&str> = coarse.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, joint_model::regions::NAMES);
        assert_eq!((coarse[2].start, coarse[2].end), (4.048, 4.049));
        assert_eq!(coarse[2].structure, structure(false, 2, 1));
        // The same with every step 100 times smaller gives the same regions.
        let fine_pieces = pieces.map(|(a, b, s, n)| (a, b, s, 100 * n));
        let fine = regions(
            &study([4.048, 7.0], 0.001, vec![branch(0, &fine_pieces)]),
            [0.0, 12.0],
        );
        assert_eq!(fine, coarse);
    }

    /// A torus bifurcation changes the count of stable cycles: it bounds a
    /// region, and a cycle segment with no computed point between a fold and a
    /// torus point takes its stability from the located cycles around it.
    #[test]
    fn a_torus_point_bounds_a_region() {
        let mut c = branch(0, &PAPER_BRANCH);
        // The stable piece from 2 to 10 loses stability at 8.5 (a pair through
        // the unit circle), 0.0005 after the points at 8.4995 and before 8.5005.
        let points = &mut c.branch.points;
        let at = points.iter().position(|p| p.lambda > 8.5).unwrap();
        for p in &mut points[at..60] {
            *p = cycle(p.lambda, 1.5);
        }
        let torus = SpecialPoint {
            kind: SpecialKind::Torus,
            lambda: 8.5,
            omega: 1.0,
            multipliers: Vec::new(),
            after_point: at - 1,
            test: 0.0,
            point: Some(CyclePoint {
                multipliers: Multipliers::autonomous(
                    vec![
                        Complex::new(1.0, 0.0),
                        Complex::from_polar(1.0, 1.0),
                        Complex::from_polar(1.0, -1.0),
                    ],
                    true,
                ),
                ..cycle(8.5, 1.0)
            }),
        };
        let k = c
            .branch
            .special
            .iter()
            .position(|s| s.after_point >= at)
            .unwrap();
        c.branch.special.insert(k, torus);
        let r = regions(&study([4.0, 7.0], 0.1, vec![c]), [0.0, 12.0]);
        let ends: Vec<f64> = r.iter().map(|r| r.end).collect();
        assert_eq!(ends, [2.0, 4.0, 5.0, 7.0, 8.5, 10.0, 12.0]);
        assert_eq!(r[4].structure, structure(true, 1, 1));
        assert_eq!(r[5].structure, structure(true, 0, 2));
    }

    #[test]
    fn a_chain_of_special_points_within_one_step_takes_the_counts_they_allow() {
        use segments::{segments, Change, Stop};
        let point = |lambda: f64, unstable: i64| Stop::Point { lambda, unstable };
        let special = |lambda: f64, change: Change| Stop::Special { lambda, change };
        // A Hopf point destabilizes a stable equilibrium, a fold and another
        // Hopf point follow within the same step: 0 -> 2 -> 1 or 3 -> 1.
        let s = segments(
            &[
                point(0.0, 0),
                special(0.1, Change::By(2)),
                special(0.2, Change::Either(1)),
                special(0.3, Change::By(-2)),
                point(0.4, 1),
            ],
            None,
            None,
        );
        let stable: Vec<bool> = s.iter().map(|s| s.stable).collect();
        assert_eq!(stable, [true, false, false, false]);
        assert_eq!(s[1].path, [0.1, 0.2]);
        // A fold then a torus point of a cycle: the located cycles say 0 | 1 | 3.
        let s = segments(
            &[
                point(0.0, 0),
                special(
                    0.1,
                    Change::Between {
                        low: 0,
                        crossing: 1,
                    },
                ),
                special(
                    0.2,
                    Change::Between {
                        low: 1,
                        crossing: 2,
                    },
                ),
                point(0.3, 3),
            ],
            Some(-0.1),
            Some(0.4),
        );
        let stable: Vec<bool> = s.iter().map(|s| s.stable).collect();
        assert_eq!(stable, [true, false, false]);
        assert_eq!(s[0].path, [-0.1, 0.0, 0.1]);
        assert_eq!(s[2].path, [0.2, 0.3, 0.4]);
        assert_eq!(s[0].crossings(0.05), 1);
    }
}
