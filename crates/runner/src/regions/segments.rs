//! A branch cut at its located special points into segments, each with one
//! stability (docs/model.md section 5): the number of unstable directions (eigenvalues
//! with non-negative real part, multipliers outside the unit circle) changes
//! only at a located special point, so it is constant on a segment.
//!
//! A segment with computed points inside takes their count. A segment with none
//! (two special points closer than one step) takes the count that the special
//! points around it allow: a Hopf point of the equilibrium moves a pair across
//! the imaginary axis in a known direction (+-2); a fold of the equilibrium moves
//! one real eigenvalue (+-1); at a located special point of a cycle the
//! multipliers away from the unit circle give the count on one side, that plus
//! the crossing multipliers (1, or 2 at a torus) the count on the other. The
//! counts of the computed points on both sides of the step close the chain.

/// A piece of a branch between two located special points (or a branch end).
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// The parameter at its vertices in the order of travel: the special point
    /// it starts at, the computed points inside, the special point it ends at.
    pub path: Vec<f64>,
    /// Whether the solution is stable along it.
    pub stable: bool,
}

impl Segment {
    /// How many times the segment crosses the parameter value `lambda`.
    pub fn crossings(&self, lambda: f64) -> usize {
        self.path
            .windows(2)
            .filter(|w| w[0].min(w[1]) <= lambda && lambda < w[0].max(w[1]))
            .count()
    }
}

/// How a located special point changes the number of unstable directions,
/// from the segment before it to the one after it in the order of travel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Change {
    /// By exactly this (a Hopf point of the equilibrium).
    By(i64),
    /// By this many, up or down (a fold of the equilibrium, a special point of
    /// a cycle whose located cycle is not known).
    Either(i64),
    /// From one of `low`, `low + crossing` to the other (a located cycle:
    /// `low` multipliers outside the unit circle away from it).
    Between { low: i64, crossing: i64 },
}

impl Change {
    fn allows(self, before: i64, after: i64) -> bool {
        match self {
            Change::By(d) => after - before == d,
            Change::Either(k) => (after - before).abs() == k,
            Change::Between { low, crossing } => {
                (before, after) == (low, low + crossing) || (before, after) == (low + crossing, low)
            }
        }
    }

    /// The same change without what the located cycle says.
    fn relaxed(self) -> Self {
        match self {
            Change::Between { crossing, .. } => Change::Either(crossing),
            c => c,
        }
    }
}

/// One stop of a branch in the order of travel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop {
    /// A computed point and its number of unstable directions.
    Point { lambda: f64, unstable: i64 },
    /// A located special point.
    Special { lambda: f64, change: Change },
}

/// The branch `stops` cut into segments; `start` and `end` are the parameters
/// where it begins and ends when these are not computed points (a periodic
/// branch from a Hopf point, back to one).
pub fn segments(stops: &[Stop], start: Option<f64>, end: Option<f64>) -> Vec<Segment> {
    let mut paths: Vec<Vec<f64>> = vec![start.into_iter().collect()];
    let mut counts: Vec<Vec<i64>> = vec![Vec::new()];
    let mut changes: Vec<Change> = Vec::new();
    for stop in stops {
        let path = paths.last_mut().expect("one path from the start");
        match *stop {
            Stop::Point { lambda, unstable } => {
                path.push(lambda);
                counts.last_mut().expect("one per path").push(unstable);
            }
            Stop::Special { lambda, change } => {
                path.push(lambda);
                paths.push(vec![lambda]);
                counts.push(Vec::new());
                changes.push(change);
            }
        }
    }
    paths
        .last_mut()
        .expect("one path from the start")
        .extend(end);
    // The middle point of each segment speaks for it.
    let mut known: Vec<Option<i64>> = counts.iter().map(|c| c.get(c.len() / 2).copied()).collect();
    fill(&mut known, &changes);
    paths
        .into_iter()
        .zip(known)
        .map(|(path, count)| Segment {
            path,
            stable: count == Some(0),
        })
        .filter(|s| s.path.len() > 1)
        .collect()
}

/// Fills the segments without a count from the changes between them
/// (`changes[k]` lies between segments `k` and `k + 1`).
fn fill(counts: &mut [Option<i64>], changes: &[Change]) {
    let mut i = 0;
    while i < counts.len() {
        if counts[i].is_some() {
            i += 1;
            continue;
        }
        let j = (i..counts.len())
            .find(|&j| counts[j].is_some())
            .unwrap_or(counts.len());
        let before = i
            .checked_sub(1)
            .and_then(|k| counts[k].map(|c| (c, changes[k])));
        let after = counts
            .get(j)
            .copied()
            .flatten()
            .map(|c| (changes[j - 1], c));
        if before.is_none() && after.is_none() {
            return;
        }
        let inner = &changes[i..j - 1];
        let relax = |c: &Change| c.relaxed();
        let run = chain(before, inner, after)
            .or_else(|| {
                let inner: Vec<Change> = inner.iter().map(relax).collect();
                chain(
                    before.map(|(b, c)| (b, c.relaxed())),
                    &inner,
                    after.map(|(c, a)| (c.relaxed(), a)),
                )
            })
            .unwrap_or_else(|| {
                // Inconsistent counts (a special point was not located): the
                // nearer known side.
                let (b, a) = (before.map(|b| b.0), after.map(|a| a.1));
                (i..j)
                    .map(|k| {
                        if 2 * (k - i) < j - i {
                            b.or(a)
                        } else {
                            a.or(b)
                        }
                    })
                    .map(|c| c.unwrap_or(0))
                    .collect()
            });
        for (k, c) in (i..j).zip(run) {
            counts[k] = Some(c);
        }
        i = j;
    }
}

/// The largest number of unstable directions considered.
const MAX_UNSTABLE: i64 = 16;

/// Counts for a run of unknown segments: `before` is the count of the segment
/// before the run and the change into it, `inner` the changes between the
/// run's segments, `after` the change out of it and the count after. Where
/// several chains fit (only changes of unknown direction), the one with the
/// fewest unstable directions is taken.
fn chain(
    before: Option<(i64, Change)>,
    inner: &[Change],
    after: Option<(Change, i64)>,
) -> Option<Vec<i64>> {
    let states = || 0..=MAX_UNSTABLE;
    let index = |c: i64| usize::try_from(c).unwrap_or(0);
    // reach[k][c]: whether unknown segment k can hold c.
    let mut reach: Vec<Vec<bool>> = vec![states()
        .map(|c| before.is_none_or(|(b, ch)| ch.allows(b, c)))
        .collect()];
    for ch in inner {
        let prev = reach.last().expect("the first is pushed");
        let next = states()
            .map(|c| states().any(|p| prev[index(p)] && ch.allows(p, c)))
            .collect();
        reach.push(next);
    }
    let last = reach.last().expect("the first is pushed");
    let mut c =
        states().find(|&c| last[index(c)] && after.is_none_or(|(ch, a)| ch.allows(c, a)))?;
    let mut run = vec![c];
    for (k, ch) in inner.iter().enumerate().rev() {
        c = states().find(|&p| reach[k][index(p)] && ch.allows(p, c))?;
        run.push(c);
    }
    run.reverse();
    Some(run)
}
