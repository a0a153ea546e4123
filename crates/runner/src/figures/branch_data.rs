//! A branch task's results as Figures 4-7 draw them: the fixed point with its
//! stability, the periodic branches cut into their segments (one stability
//! each; a special point ends a segment, as in `cycles.csv`), the special
//! points placed where they sit on the drawn curves, and the regions. Taken
//! from the typed study in the order of travel (the order of the tables).

use continuation::equilibrium::EquilibriumBranch;
use continuation::periodic::{self, SpecialKind};
use joint_model::family::Parameter;
use serde::{Deserialize, Serialize};

use super::data::TaskKey;
use crate::job::resolved::TableName;
use crate::job::Job;
use crate::regions::travel::{self, CycleStop, EquilibriumStop};
use crate::regions::Region;
use crate::study::branches::BranchStudy;

/// One point of a periodic branch, amplitudes relative to the depth of cut ro.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CyclePoint {
    pub parameter: f64,
    pub frequency: f64,
    /// R1, R2 of (54) over ro.
    pub radii: [f64; 2],
    /// B1, B2 of (54) over ro.
    pub biases: [f64; 2],
    /// The Floquet multipliers as (re, im).
    pub multipliers: Vec<(f64, f64)>,
    /// |rho0 - 1| of the trivial multiplier, when the multipliers measure it.
    pub accuracy: Option<f64>,
}

/// A segment of a periodic branch: the points between two special points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Piece {
    pub branch: usize,
    pub segment: usize,
    /// The stability of most of its points (all of them but at a crossing).
    pub stable: bool,
    pub points: Vec<CyclePoint>,
}

/// A special point and where it is drawn.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Special {
    /// H, LP, PD, NS or BP.
    pub label: String,
    pub parameter: f64,
    /// The Hopf frequency, or the cycle's frequency there.
    pub frequency: f64,
    /// On a periodic branch: the pieces it joins (indices into `pieces`).
    pub joins: Option<(usize, usize)>,
}

/// A point of the equilibrium branch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Equilibrium {
    pub parameter: f64,
    pub stable: bool,
    /// A located Hopf point or fold: where the stability changes (its own
    /// stability is not defined; it belongs to the pieces on both sides).
    pub special: bool,
    /// |Im| of the eigenvalue with the largest real part: the frequency of the
    /// linearization's critical pair (the Hopf frequency at a Hopf point).
    pub linear_frequency: f64,
}

/// A named region along the parameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Band {
    pub start: f64,
    pub end: f64,
    pub name: String,
}

/// Everything Figures 4-7 draw of one task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskBranches {
    pub key: TaskKey,
    pub equilibria: Vec<Equilibrium>,
    pub pieces: Vec<Piece>,
    pub special: Vec<Special>,
    pub regions: Vec<Band>,
}

/// A drawable curve: points in (parameter, value) and its stability.
pub type Curve = (bool, Vec<(f64, f64)>);

/// The marker label of a special point of a periodic branch; `None` for a
/// return onto a Hopf point (already marked H on the equilibrium branch).
fn label(kind: SpecialKind) -> Option<&'static str> {
    match kind {
        SpecialKind::Hopf => Some("H"),
        SpecialKind::Fold => Some("LP"),
        SpecialKind::PeriodDoubling => Some("PD"),
        SpecialKind::Torus => Some("NS"),
        SpecialKind::BranchPoint => Some("BP"),
        SpecialKind::ReturnToEquilibrium => None,
    }
}

impl TaskBranches {
    /// The figures' view of a branch study; `wrote` tells which tables the job
    /// writes (the figures show only what they hold).
    pub fn of(
        job: &Job,
        key: TaskKey,
        study: &BranchStudy,
        regions: &[Region],
        wrote: impl Fn(TableName) -> bool,
    ) -> Self {
        let ro_is_parameter = job
            .continuation
            .as_ref()
            .is_some_and(|c| c.parameter == Parameter::Ro);
        let mut pieces = Vec::new();
        let mut special = Vec::new();
        if wrote(TableName::SPECIAL_POINTS) {
            special.extend(hopf_and_folds(&study.equilibrium));
        }
        if wrote(TableName::CYCLES) {
            for c in &study.cycles {
                let ro = |p: &periodic::CyclePoint| if ro_is_parameter { p.lambda } else { key.ro };
                let (branch_pieces, marks) = cut(c.id, &c.branch, pieces.len(), ro);
                pieces.extend(branch_pieces);
                if wrote(TableName::SPECIAL_POINTS) {
                    special.extend(marks);
                }
            }
        }
        let equilibria = if wrote(TableName::EQUILIBRIA) {
            travel::equilibrium(&study.equilibrium)
                .iter()
                .map(equilibrium)
                .collect()
        } else {
            Vec::new()
        };
        let regions = if wrote(TableName::REGIONS) {
            regions
                .iter()
                .map(|r| Band {
                    start: r.start,
                    end: r.end,
                    name: r.name.clone(),
                })
                .collect()
        } else {
            Vec::new()
        };
        Self {
            key,
            equilibria,
            pieces,
            special,
            regions,
        }
    }
}

/// The Hopf points (H) and folds (LP) of the equilibrium branch, in the order
/// of `special_points.csv`; a fold has no frequency.
fn hopf_and_folds(eq: &EquilibriumBranch) -> impl Iterator<Item = Special> + '_ {
    let hopf = eq.hopf.iter().map(|h| ("H", h.lambda, h.omega));
    let folds = eq.folds.iter().map(|f| ("LP", f.lambda, f64::NAN));
    hopf.chain(folds)
        .map(|(label, parameter, frequency)| Special {
            label: label.into(),
            parameter,
            frequency,
            joins: None,
        })
}

/// A stop of the equilibrium branch. At a Hopf point the linear frequency is
/// the Hopf frequency; at a fold (a real eigenvalue at zero) it is not defined.
fn equilibrium(stop: &EquilibriumStop) -> Equilibrium {
    let (stable, special, linear_frequency) = match stop {
        EquilibriumStop::Point(p) => (
            p.stable,
            false,
            p.eigenvalues.first().map_or(f64::NAN, |l| l.im.abs()),
        ),
        EquilibriumStop::Hopf(h) => (false, true, h.omega),
        EquilibriumStop::Fold(_) => (false, true, f64::NAN),
    };
    Equilibrium {
        parameter: stop.lambda(),
        stable,
        special,
        linear_frequency,
    }
}

/// The first two of a cycle's amplitudes (R1, R2 or B1, B2 of (54)) over `scale`.
fn pair(values: &[f64], scale: f64) -> [f64; 2] {
    std::array::from_fn(|i| values.get(i).map_or(f64::NAN, |v| v / scale))
}

/// The segment of a periodic branch being cut.
#[derive(Default)]
struct Segment {
    points: Vec<CyclePoint>,
    /// How many points are its own (not carried over from the special point
    /// before it).
    own: usize,
    /// Its stable points, and its points that vote (not special points).
    stable: usize,
    voting: usize,
}

impl Segment {
    /// The piece it makes, if it has a point of its own.
    fn close(self, branch: usize, segment: usize) -> Option<Piece> {
        (self.own > 0).then(|| Piece {
            branch,
            segment,
            stable: 2 * self.stable > self.voting,
            points: self.points,
        })
    }
}

/// One periodic branch cut at its special points into pieces (indices from
/// `first` on among the task's pieces), with its special points' marks; `ro`
/// gives the depth of cut of a point. A special point's cycle ends its segment
/// and also starts the next one, so the pieces meet there, and it takes no
/// part in either piece's stability. A segment without a point of its own (a
/// return to an equilibrium ends the branch) makes no piece.
fn cut(
    branch: usize,
    cycle: &periodic::PeriodicBranch,
    first: usize,
    ro: impl Fn(&periodic::CyclePoint) -> f64,
) -> (Vec<Piece>, Vec<Special>) {
    let point = |p: &periodic::CyclePoint| {
        let scale = ro(p);
        CyclePoint {
            parameter: p.lambda,
            frequency: p.omega,
            radii: pair(&p.radii, scale),
            biases: pair(&p.biases, scale),
            multipliers: p.multipliers.values.iter().map(|m| (m.re, m.im)).collect(),
            accuracy: p.multipliers.accuracy(),
        }
    };
    let mut pieces: Vec<Piece> = Vec::new();
    let mut open = Segment::default();
    let mut segment = 0;
    // Each special point with a mark: its label and the segment it ends.
    let mut ends: Vec<(&'static str, &periodic::SpecialPoint, usize)> = Vec::new();
    for stop in travel::cycle(cycle) {
        match stop {
            CycleStop::Point(p) => {
                open.points.push(point(p));
                open.own += 1;
                open.stable += usize::from(p.stable);
                open.voting += 1;
            }
            CycleStop::Special(s) => {
                let junction = s.point.as_ref().map(point);
                open.points.extend(junction.clone());
                open.own += usize::from(junction.is_some());
                pieces.extend(std::mem::take(&mut open).close(branch, segment));
                if let Some(l) = label(s.kind) {
                    ends.push((l, s, segment));
                }
                open.points.extend(junction);
                segment += 1;
            }
        }
    }
    pieces.extend(open.close(branch, segment));
    let find = |segment: usize| {
        pieces
            .iter()
            .position(|p| p.segment == segment)
            .map(|i| first + i)
    };
    let marks = ends
        .into_iter()
        .map(|(label, s, segment)| Special {
            label: label.into(),
            parameter: s.lambda,
            frequency: s.omega,
            joins: find(segment).zip(find(segment + 1)),
        })
        .collect();
    (pieces, marks)
}

impl TaskBranches {
    /// Where special point `s` sits on the curve of `value`: midway between the
    /// two branch points around it, at its own parameter. `None` off the
    /// periodic branches.
    pub fn junction(&self, s: &Special, value: impl Fn(&CyclePoint) -> f64) -> Option<(f64, f64)> {
        let (a, b) = s.joins?;
        let last = self.pieces[a].points.last()?;
        let first = self.pieces[b].points.first()?;
        Some((s.parameter, 0.5 * (value(last) + value(first))))
    }

    /// The periodic branches as curves of `value`, one per segment, each running
    /// through the special points at its ends so that the pieces meet.
    pub fn curves(&self, value: impl Fn(&CyclePoint) -> f64) -> Vec<Curve> {
        let mut curves: Vec<Curve> = self
            .pieces
            .iter()
            .map(|p| {
                let points = p.points.iter().map(|c| (c.parameter, value(c))).collect();
                (p.stable, points)
            })
            .collect();
        for s in &self.special {
            if let (Some((a, b)), Some(j)) = (s.joins, self.junction(s, &value)) {
                // Pieces that already meet at a special point's row need no joint.
                if curves[a].1.last() != Some(&j) {
                    curves[a].1.push(j);
                }
                if curves[b].1.first() != Some(&j) {
                    curves[b].1.insert(0, j);
                }
            }
        }
        curves
    }

    /// The equilibrium branch as curves of `value`, cut where its stability
    /// changes (the cut point belongs to both pieces).
    pub fn fixed_point(&self, value: impl Fn(&Equilibrium) -> f64) -> Vec<Curve> {
        let mut curves: Vec<Curve> = Vec::new();
        for e in &self.equilibria {
            let p = (e.parameter, value(e));
            match curves.last_mut() {
                Some((stable, points)) if *stable == e.stable || e.special => points.push(p),
                Some((_, points)) => {
                    let joint = points.last().copied();
                    curves.push((e.stable, joint.into_iter().chain([p]).collect()));
                }
                None => curves.push((e.stable, vec![p])),
            }
        }
        curves
    }
}
