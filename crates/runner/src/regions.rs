//! The regions along the continuation parameter (docs/model.md section 5): intervals
//! bounded by the Hopf points of the equilibrium branch and the folds of the
//! periodic branches, each described by the fixed point's stability and the
//! numbers of stable and unstable cycles at its midpoint, and named I-VI when the
//! sequence is the paper's (Figure 4).

use continuation::periodic::{CyclePoint, SpecialKind};
use serde::Serialize;

use crate::study::branches::BranchStudy;

/// What coexists at a parameter value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Structure {
    /// The fixed point's stability (`None` where the equilibrium branch has no point).
    pub fixed_point_stable: Option<bool>,
    /// Stable cycles.
    pub stable_cycles: usize,
    /// Unstable cycles.
    pub unstable_cycles: usize,
}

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

/// The paper's six regions in order of increasing xc (docs/model.md section 5 table).
const PAPER: [(bool, usize, usize); 6] = [
    (true, 0, 0),
    (true, 1, 1),
    (false, 2, 1),
    (false, 1, 0),
    (true, 1, 1),
    (true, 0, 0),
];
const NAMES: [&str; 6] = ["I", "II", "III", "IV", "V", "VI"];

/// The regions of `study` over `range`. Adjacent intervals with the same
/// structure are one region.
pub fn regions(study: &BranchStudy, range: [f64; 2]) -> Vec<Region> {
    let width = range[1] - range[0];
    let mut bounds: Vec<f64> = study
        .equilibrium
        .hopf
        .iter()
        .map(|h| h.lambda)
        .chain(study.cycles.iter().flat_map(|c| {
            c.branch
                .special
                .iter()
                .filter(|s| s.kind == SpecialKind::Fold)
                .map(|s| s.lambda)
        }))
        .filter(|&l| l > range[0] && l < range[1])
        .collect();
    bounds.push(range[0]);
    bounds.push(range[1]);
    bounds.sort_by(f64::total_cmp);
    bounds.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * width);
    let mut regions: Vec<Region> = Vec::new();
    for w in bounds.windows(2) {
        let structure = structure_at(study, 0.5 * (w[0] + w[1]));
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
    let paper = regions.len() == PAPER.len()
        && regions.iter().zip(PAPER).all(|(r, (fp, s, u))| {
            r.structure
                == Structure {
                    fixed_point_stable: Some(fp),
                    stable_cycles: s,
                    unstable_cycles: u,
                }
        });
    for (i, r) in regions.iter_mut().enumerate() {
        r.name = if paper {
            NAMES[i].to_string()
        } else {
            format!("R{}", i + 1)
        };
    }
    regions
}

/// Of two successive points spanning `lambda`, the one nearer to it.
fn spanning<'a, T>(
    points: &'a [T],
    lambda: f64,
    at: impl Fn(&T) -> f64 + 'a,
) -> impl Iterator<Item = &'a T> + 'a {
    points.windows(2).filter_map(move |w| {
        let (a, b) = (at(&w[0]), at(&w[1]));
        (a.min(b) <= lambda && lambda < a.max(b)).then(|| {
            if (a - lambda).abs() <= (b - lambda).abs() {
                &w[0]
            } else {
                &w[1]
            }
        })
    })
}

/// The structure at `lambda`: every crossing of a branch with the vertical line
/// at `lambda` counts once, with the stability of the nearer point.
pub fn structure_at(study: &BranchStudy, lambda: f64) -> Structure {
    let fixed_point_stable = spanning(&study.equilibrium.points, lambda, |p| p.lambda)
        .next()
        .map(|p| p.stable);
    let crossings: Vec<&CyclePoint> = study
        .cycles
        .iter()
        .flat_map(|c| spanning(&c.branch.points, lambda, |p| p.lambda))
        .collect();
    let stable_cycles = crossings.iter().filter(|p| p.stable).count();
    Structure {
        fixed_point_stable,
        stable_cycles,
        unstable_cycles: crossings.len() - stable_cycles,
    }
}

#[cfg(test)]
mod tests {
    use continuation::equilibrium::{BranchEnd, EquilibriumBranch, EquilibriumPoint, HopfPoint};
    use continuation::floquet::Multipliers;
    use continuation::periodic::{PeriodicBranch, SpecialPoint};

    use super::*;
    use crate::study::branches::CycleBranch;

    fn hopf(lambda: f64) -> HopfPoint {
        HopfPoint {
            lambda,
            x: vec![0.0; 2],
            omega: 1.0,
            real_part: 0.0,
            eigenvector: Vec::new(),
            destabilizing: lambda < 5.0,
        }
    }

    /// A cycle branch drawn as straight pieces `(from, to, stable)` in the
    /// parameter, a fold between successive pieces.
    fn branch(pieces: &[(f64, f64, bool)]) -> CycleBranch {
        let mut points = Vec::new();
        let mut special = Vec::new();
        for &(from, to, stable) in pieces {
            if !points.is_empty() {
                special.push(SpecialPoint {
                    kind: SpecialKind::Fold,
                    lambda: from,
                    omega: 1.0,
                    multipliers: Vec::new(),
                    after_point: points.len() - 1,
                    test: 0.0,
                    point: None,
                });
            }
            for i in 0..20 {
                points.push(CyclePoint {
                    lambda: from + (to - from) * (f64::from(i) + 0.5) / 20.0,
                    omega: 1.0,
                    coefficients: Vec::new(),
                    radii: vec![1.0; 2],
                    biases: vec![0.0; 2],
                    multipliers: Multipliers::autonomous(Vec::new(), true),
                    stable,
                    iterations: 2,
                    step: 0.1,
                });
            }
        }
        CycleBranch {
            id: 1,
            hopf: 0,
            harmonics: 5,
            branch: PeriodicBranch {
                points,
                special,
                end: BranchEnd::ReturnedToEquilibrium { lambda: 7.0 },
                start: String::new(),
            },
        }
    }

    /// The paper's structure on [0, 12]: Hopf points at 4 and 7, folds at 5, 2
    /// and 10 on the branch between them.
    fn study(pieces: &[(f64, f64, bool)]) -> BranchStudy {
        let points = (0..=120)
            .map(|i| {
                let lambda = 0.1 * f64::from(i);
                EquilibriumPoint {
                    lambda,
                    x: vec![0.0; 2],
                    eigenvalues: Vec::new(),
                    stable: !(4.0..7.0).contains(&lambda),
                }
            })
            .collect();
        BranchStudy {
            equilibrium: EquilibriumBranch {
                points,
                hopf: vec![hopf(4.0), hopf(7.0)],
                folds: Vec::new(),
                end: BranchEnd::ParameterRange { lambda: 12.0 },
            },
            cycles: vec![branch(pieces)],
            criticality: vec![None, None],
            harmonics: 5,
            comparisons: Vec::new(),
            failures: Vec::new(),
        }
    }

    const PAPER_BRANCH: [(f64, f64, bool); 4] = [
        (4.0, 5.0, true),
        (5.0, 2.0, false),
        (2.0, 10.0, true),
        (10.0, 7.0, false),
    ];

    #[test]
    fn the_papers_structure_is_named_i_to_vi() {
        let r = regions(&study(&PAPER_BRANCH), [0.0, 12.0]);
        let names: Vec<&str> = r.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, NAMES);
        let ends: Vec<f64> = r.iter().map(|r| r.end).collect();
        assert_eq!(ends, [2.0, 4.0, 5.0, 7.0, 10.0, 12.0]);
        assert_eq!(
            r[2].structure,
            Structure {
                fixed_point_stable: Some(false),
                stable_cycles: 2,
                unstable_cycles: 1,
            }
        );
    }

    #[test]
    fn another_structure_gets_neutral_labels_and_equal_neighbours_merge() {
        // Without the fold at 10 the large cycle persists to the end: no region VI.
        let r = regions(&study(&PAPER_BRANCH[..3]), [0.0, 12.0]);
        let names: Vec<&str> = r.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["R1", "R2", "R3", "R4", "R5"]);
        // A range inside region V is one region, though it holds no boundary.
        let inside = regions(&study(&PAPER_BRANCH), [7.5, 9.5]);
        assert_eq!(inside.len(), 1);
        assert_eq!((inside[0].start, inside[0].end), (7.5, 9.5));
        assert_eq!(inside[0].structure.stable_cycles, 1);
        assert_eq!(inside[0].structure.unstable_cycles, 1);
    }
}
