//! The tables of a branch job (`equilibria`, `cycles`, `special_points`,
//! `regions`) read back per task for Figures 4-7: the fixed point with its
//! stability, the periodic branches cut into their segments (one stability
//! each, `results/README.md`), the special points placed where they sit on the
//! drawn curves, and the regions.

use joint_model::family::Parameter;

use super::data::{tasks, Row, TaskKey, View};
use crate::job::Job;
use crate::tables::Table;

/// The number of Floquet multipliers in `cycles.csv`.
const MULTIPLIERS: usize = 4;

/// One point of a periodic branch, amplitudes relative to the depth of cut ro.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CyclePoint {
    pub parameter: f64,
    pub frequency: f64,
    /// R1, R2 of (54) over ro.
    pub radii: [f64; 2],
    /// B1, B2 of (54) over ro.
    pub biases: [f64; 2],
    /// The Floquet multipliers as (re, im); NaN where the table has none.
    pub multipliers: [(f64, f64); MULTIPLIERS],
    pub accuracy: f64,
}

/// A segment of a periodic branch: the points between two special points.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    pub branch: i64,
    pub segment: i64,
    /// The stability of most of its points (all of them but at a crossing).
    pub stable: bool,
    pub points: Vec<CyclePoint>,
}

/// A special point and where it is drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct Special {
    /// H, LP, PD, NS or BP.
    pub label: &'static str,
    pub parameter: f64,
    /// The Hopf frequency, or the cycle's frequency there.
    pub frequency: f64,
    /// On a periodic branch: the pieces it joins (indices into `pieces`).
    pub joins: Option<(usize, usize)>,
}

/// A point of the equilibrium branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    pub parameter: f64,
    pub stable: bool,
    /// A located Hopf point or fold: where the stability changes (its own
    /// stability is not defined; it belongs to the pieces on both sides).
    pub special: bool,
    /// |Im| of the eigenvalue with the largest real part: the frequency of the
    /// linearization's critical pair.
    pub linear_frequency: f64,
}

/// A named region along the parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    pub start: f64,
    pub end: f64,
    pub name: String,
}

/// Everything Figures 4-7 draw of one task.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskBranches {
    pub key: TaskKey,
    pub equilibria: Vec<Equilibrium>,
    pub pieces: Vec<Piece>,
    pub special: Vec<Special>,
    pub regions: Vec<Band>,
}

/// A drawable curve: points in (parameter, value) and its stability.
pub type Curve = (bool, Vec<(f64, f64)>);

/// The tasks of a branch job that have any equilibrium or cycle rows.
pub fn read(job: &Job, tables: &[Table]) -> Vec<TaskBranches> {
    let equilibria = View::find(tables, "equilibria");
    let cycles = View::find(tables, "cycles");
    let special = View::find(tables, "special_points");
    let regions = View::find(tables, "regions");
    let ro_is_parameter = job
        .continuation
        .is_some_and(|c| c.parameter == Parameter::Ro);
    let mut keys: Vec<TaskKey> = Vec::new();
    for view in [equilibria, cycles].into_iter().flatten() {
        for k in tasks(job, view) {
            if !keys.iter().any(|have| have.id == k.id) {
                keys.push(k);
            }
        }
    }
    keys.sort_by_key(|k| k.id);
    keys.into_iter()
        .map(|key| {
            let pieces = cycles.map_or_else(Vec::new, |v| {
                pieces(v.task(key.id), |r| {
                    if ro_is_parameter {
                        r.num("parameter")
                    } else {
                        key.ro
                    }
                })
            });
            let special = special.map_or_else(Vec::new, |v| specials(v.task(key.id), &pieces));
            TaskBranches {
                equilibria: equilibria.map_or_else(Vec::new, |v| {
                    v.task(key.id).map(|r| equilibrium(&r, &special)).collect()
                }),
                special,
                regions: regions.map_or_else(Vec::new, |v| {
                    v.task(key.id)
                        .map(|r| Band {
                            start: r.num("start"),
                            end: r.num("end"),
                            name: r.text("name").to_string(),
                        })
                        .collect()
                }),
                pieces,
                key,
            }
        })
        .collect()
}

/// A row of `equilibria.csv`. A Hopf point's row has no eigenvalues: its
/// linear frequency is the Hopf frequency of `special_points.csv`.
fn equilibrium(r: &Row, special: &[Special]) -> Equilibrium {
    let parameter = r.num("parameter");
    let hopf = special
        .iter()
        .find(|s| s.joins.is_none() && s.label == "H" && s.parameter == parameter);
    Equilibrium {
        parameter,
        stable: r.flag("stable"),
        special: !r.text("special").is_empty(),
        linear_frequency: hopf.map_or_else(|| r.num("im1").abs(), |h| h.frequency),
    }
}

/// The rows of one task's cycles cut at every change of branch or segment;
/// `ro` gives the depth of cut of a row. A special point's row (it ends its
/// segment) also starts the next segment of its branch, so the pieces meet
/// there, and it takes no part in either piece's stability.
fn pieces<'a>(rows: impl Iterator<Item = Row<'a>>, ro: impl Fn(&Row) -> f64) -> Vec<Piece> {
    let mut pieces: Vec<Piece> = Vec::new();
    // Per piece: its stable points and its points that are not special.
    let mut votes: Vec<(usize, usize)> = Vec::new();
    let mut junction: Option<(i64, CyclePoint)> = None;
    for r in rows {
        let (branch, segment) = (r.int("branch"), r.int("segment"));
        let same = pieces
            .last()
            .is_some_and(|p| p.branch == branch && p.segment == segment);
        if !same {
            let points = match junction.take() {
                Some((b, p)) if b == branch => vec![p],
                _ => Vec::new(),
            };
            pieces.push(Piece {
                branch,
                segment,
                stable: false,
                points,
            });
            votes.push((0, 0));
        }
        let scale = ro(&r);
        let multiplier = |i: usize| {
            let (m, a) = (r.num(&format!("mod{i}")), r.num(&format!("arg{i}")));
            (m * a.cos(), m * a.sin())
        };
        let point = CyclePoint {
            parameter: r.num("parameter"),
            frequency: r.num("frequency"),
            radii: [r.num("r1") / scale, r.num("r2") / scale],
            biases: [r.num("b1") / scale, r.num("b2") / scale],
            multipliers: std::array::from_fn(|i| multiplier(i + 1)),
            accuracy: r.num("accuracy"),
        };
        if let (Some(piece), Some((stable, all))) = (pieces.last_mut(), votes.last_mut()) {
            piece.points.push(point);
            if r.text("special").is_empty() {
                *stable += usize::from(r.flag("stable"));
                *all += 1;
            } else {
                junction = Some((branch, point));
            }
        }
    }
    for (p, (stable, all)) in pieces.iter_mut().zip(votes) {
        p.stable = 2 * stable > all;
    }
    pieces
}

/// The marker label of a special-point kind; `None` for the rows that are not
/// drawn as points (branch ends, a return onto a Hopf point already marked H).
fn label(kind: &str) -> Option<&'static str> {
    match kind {
        "hopf" => Some("H"),
        "fold" => Some("LP"),
        "period_doubling" => Some("PD"),
        "torus" => Some("NS"),
        "branch_point" => Some("BP"),
        _ => None,
    }
}

/// The special points of one task. The j-th special point of a periodic branch
/// ends its segment j (`cycles.csv`), so it joins that segment to the next.
fn specials<'a>(rows: impl Iterator<Item = Row<'a>>, pieces: &[Piece]) -> Vec<Special> {
    let mut seen: Vec<(i64, i64)> = Vec::new();
    let mut out = Vec::new();
    for r in rows {
        let branch = r.int("branch");
        let kind = r.text("kind");
        let Some(label) = label(kind) else {
            continue;
        };
        let joins = if branch > 0 {
            let count = match seen.iter_mut().find(|(b, _)| *b == branch) {
                Some((_, n)) => {
                    *n += 1;
                    *n - 1
                }
                None => {
                    seen.push((branch, 1));
                    0
                }
            };
            let find = |segment: i64| {
                pieces
                    .iter()
                    .position(|p| p.branch == branch && p.segment == segment)
            };
            find(count).zip(find(count + 1))
        } else {
            None
        };
        out.push(Special {
            label,
            parameter: r.num("parameter"),
            frequency: r.num("frequency"),
            joins,
        });
    }
    out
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
