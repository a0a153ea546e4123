//! Where curves start: the special points that 1-D studies along the first
//! parameter locate at a few values of the second (the seed lines, see
//! [`super::Window::seed_lines`]). The 1-D studies themselves are the caller's
//! (an equilibrium branch and the cycle branches from its Hopf points, or
//! whatever else its study follows), so that the map and the line study read the
//! same points.

use crate::equilibrium::{EquilibriumBranch, HopfPoint};
use crate::periodic::{CyclePoint, PeriodicBranch, SpecialKind};

/// A fold (or a torus or period-doubling point) of a cycle branch, with the
/// harmonics of that branch.
#[derive(Debug, Clone, PartialEq)]
pub struct FoldSeed {
    /// The located fold cycle (coordinates of the cycles' family).
    pub cycle: CyclePoint,
    /// Harmonics of its branch.
    pub harmonics: usize,
}

/// The special points of one seed line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SeedLine {
    /// The value of the second parameter.
    pub second: f64,
    /// The Hopf points of the equilibrium branch (rest point in the equilibria's
    /// coordinates).
    pub hopf: Vec<HopfPoint>,
    /// The folds of its cycle branches.
    pub folds: Vec<FoldSeed>,
    /// The torus points of its cycle branches.
    pub tori: Vec<FoldSeed>,
    /// The period-doubling points of its cycle branches.
    pub doublings: Vec<FoldSeed>,
}

impl SeedLine {
    /// The seeds of a line study at `second`: the Hopf points of `equilibrium`
    /// and the located folds, torus and period-doubling points of `cycles` (each
    /// branch with its harmonics).
    pub fn from_branches<'a>(
        second: f64,
        equilibrium: &EquilibriumBranch,
        cycles: impl IntoIterator<Item = (usize, &'a PeriodicBranch)> + Clone,
    ) -> Self {
        let of_kind = |kind: SpecialKind| -> Vec<FoldSeed> {
            cycles
                .clone()
                .into_iter()
                .flat_map(|(harmonics, branch)| {
                    branch
                        .special
                        .iter()
                        .filter(move |s| s.kind == kind)
                        .filter_map(move |s| {
                            s.point.clone().map(|cycle| FoldSeed { cycle, harmonics })
                        })
                })
                .collect()
        };
        Self {
            second,
            hopf: equilibrium.hopf.clone(),
            folds: of_kind(SpecialKind::Fold),
            tori: of_kind(SpecialKind::Torus),
            doublings: of_kind(SpecialKind::PeriodDoubling),
        }
    }
}
