//! The computed points of a branch and its located special points merged in the
//! order of travel: the rows of `equilibria.csv` and `cycles.csv`, and the path
//! the regions are read from.
//!
//! A periodic branch records after which point each special point lies. The
//! equilibrium branch's Hopf points and folds carry only their parameter and rest
//! point, so each is placed on the chord of successive points nearest to it in
//! (parameter, rest point), scaled by the branch's extent: the located point lies
//! on the branch between the two points it was located between, and the chord
//! there is within the step's curvature error of it, while every other chord is
//! at least a step away.

use continuation::equilibrium::{EquilibriumBranch, EquilibriumPoint, FoldPoint, HopfPoint};
use continuation::periodic::{CyclePoint, PeriodicBranch, SpecialPoint};

/// One stop of the equilibrium branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EquilibriumStop<'a> {
    Point(&'a EquilibriumPoint),
    Hopf(&'a HopfPoint),
    Fold(&'a FoldPoint),
}

impl EquilibriumStop<'_> {
    /// The parameter.
    pub fn lambda(&self) -> f64 {
        match self {
            EquilibriumStop::Point(p) => p.lambda,
            EquilibriumStop::Hopf(h) => h.lambda,
            EquilibriumStop::Fold(f) => f.lambda,
        }
    }

    /// The rest point.
    pub fn x(&self) -> &[f64] {
        match self {
            EquilibriumStop::Point(p) => &p.x,
            EquilibriumStop::Hopf(h) => &h.x,
            EquilibriumStop::Fold(f) => &f.x,
        }
    }
}

/// One stop of a periodic branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CycleStop<'a> {
    Point(&'a CyclePoint),
    Special(&'a SpecialPoint),
}

/// The periodic branch's points with each special point after the point it
/// lies after, in the order they were found.
pub fn cycle(branch: &PeriodicBranch) -> Vec<CycleStop<'_>> {
    let mut stops = Vec::with_capacity(branch.points.len() + branch.special.len());
    let mut special = branch.special.iter().peekable();
    for (i, p) in branch.points.iter().enumerate() {
        stops.push(CycleStop::Point(p));
        while let Some(s) = special.next_if(|s| s.after_point <= i) {
            stops.push(CycleStop::Special(s));
        }
    }
    stops.extend(special.map(CycleStop::Special));
    stops
}

/// Coordinates of (parameter, rest point) scaled by the extent of the branch.
struct Scale {
    lambda: (f64, f64),
    x: Vec<(f64, f64)>,
}

impl Scale {
    fn of(points: &[EquilibriumPoint]) -> Self {
        let extent = |values: &mut dyn Iterator<Item = f64>| {
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
            let width = hi - lo;
            (lo, if width > 0.0 { width } else { 1.0 })
        };
        let dim = points.first().map_or(0, |p| p.x.len());
        Scale {
            lambda: extent(&mut points.iter().map(|p| p.lambda)),
            x: (0..dim)
                .map(|i| extent(&mut points.iter().map(|p| p.x[i])))
                .collect(),
        }
    }

    fn coordinates(&self, lambda: f64, x: &[f64]) -> Vec<f64> {
        std::iter::once((lambda - self.lambda.0) / self.lambda.1)
            .chain(self.x.iter().zip(x).map(|((lo, w), v)| (v - lo) / w))
            .collect()
    }
}

/// The chord `(g, t)` nearest to `q` among chords `from..` of `points` (scaled),
/// with `t` in [0, 1] the position of the foot on it.
fn nearest_chord(points: &[Vec<f64>], q: &[f64], from: usize) -> (usize, f64) {
    let mut best = (from, 0.0, f64::INFINITY);
    for (g, w) in points.windows(2).enumerate().skip(from) {
        let d: Vec<f64> = w[1].iter().zip(&w[0]).map(|(b, a)| b - a).collect();
        let r: Vec<f64> = q.iter().zip(&w[0]).map(|(q, a)| q - a).collect();
        let dd: f64 = d.iter().map(|v| v * v).sum();
        let t = if dd > 0.0 {
            (r.iter().zip(&d).map(|(r, d)| r * d).sum::<f64>() / dd).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let distance: f64 = r.iter().zip(&d).map(|(r, d)| (r - t * d).powi(2)).sum();
        if distance < best.2 {
            best = (g, t, distance);
        }
    }
    (best.0, best.1)
}

/// Each located point of `stops` with its chord and the foot on it. A list is in
/// the order of travel, so its chords do not decrease.
fn place<'a>(
    scale: &Scale,
    scaled: &[Vec<f64>],
    stops: impl Iterator<Item = EquilibriumStop<'a>>,
) -> Vec<(usize, f64, EquilibriumStop<'a>)> {
    let mut from = 0;
    stops
        .map(|s| {
            let (g, t) = nearest_chord(scaled, &scale.coordinates(s.lambda(), s.x()), from);
            from = g;
            (g, t, s)
        })
        .collect()
}

/// The equilibrium branch's points with its Hopf points and folds placed
/// between the points they lie between (module doc).
pub fn equilibrium(branch: &EquilibriumBranch) -> Vec<EquilibriumStop<'_>> {
    let scale = Scale::of(&branch.points);
    let scaled: Vec<Vec<f64>> = branch
        .points
        .iter()
        .map(|p| scale.coordinates(p.lambda, &p.x))
        .collect();
    let hopf = branch.hopf.iter().map(EquilibriumStop::Hopf);
    let folds = branch.folds.iter().map(EquilibriumStop::Fold);
    let mut located = place(&scale, &scaled, hopf);
    located.extend(place(&scale, &scaled, folds));
    located.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut located = located.into_iter().peekable();
    let mut stops =
        Vec::with_capacity(branch.points.len() + branch.hopf.len() + branch.folds.len());
    for (i, p) in branch.points.iter().enumerate() {
        stops.push(EquilibriumStop::Point(p));
        while let Some((_, _, s)) = located.next_if(|l| l.0 <= i) {
            stops.push(s);
        }
    }
    stops.extend(located.map(|l| l.2));
    stops
}
