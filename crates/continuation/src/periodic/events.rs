//! Cycles on the driver: each point evaluated by its Floquet analysis, the return
//! to an equilibrium as the branch's own stop, and the events of a periodic
//! branch — the fold, and the crossings of the unit circle by a multiplier at +1
//! (branch point), at -1 (period doubling) and as a complex pair (torus).

use std::marker::PhantomData;

use super::branch::{evaluate, CyclePoint, FloquetMethod, SpecialKind, SpecialPoint};
use super::problem::PeriodicProblem;
use crate::arclength::{Point, ProblemError};
use crate::driver::{Branch, BranchEnd, Candidate, Event, Fold, LocateError, Step, Stop};
use crate::family::SystemFamily;
use crate::floquet::Crossing;
use crate::hb::{HarmonicBalance, Part};

/// The periodic solutions of a [`PeriodicProblem`] of `F` as a branch of the
/// driver.
pub(crate) struct Cycles<'a, F: ?Sized> {
    hb: HarmonicBalance,
    method: FloquetMethod,
    /// Whether the branch ends where it returns to an equilibrium.
    from_equilibrium: bool,
    /// The harmonic amplitude of the start (read at the first step).
    start_amplitude: Option<f64>,
    /// Whether the amplitude has grown well beyond the start's.
    grown: bool,
    /// The first point `(x, lambda)` of a branch not from an equilibrium, and
    /// whether the branch has since gone further from it than two steps.
    origin: Option<(Vec<f64>, bool)>,
    family: PhantomData<&'a F>,
}

impl<F: SystemFamily + ?Sized> Cycles<'_, F> {
    pub(crate) fn new(hb: HarmonicBalance, method: FloquetMethod, from_equilibrium: bool) -> Self {
        Self {
            hb,
            method,
            from_equilibrium,
            start_amplitude: None,
            grown: false,
            origin: None,
            family: PhantomData,
        }
    }
}

/// Follows `problem` on the driver with the events of a periodic branch, in the
/// order they are recorded within a step.
pub(crate) fn events<'a, F: SystemFamily + ?Sized>() -> [Box<dyn Event<Cycles<'a, F>> + 'a>; 4] {
    [
        Box::new(Fold(record_fold::<F>)),
        Box::new(MultiplierCrossing::BRANCH_POINT),
        Box::new(MultiplierCrossing::PERIOD_DOUBLING),
        Box::new(MultiplierCrossing::TORUS),
    ]
}

impl<'a, F: SystemFamily + ?Sized> Branch for Cycles<'a, F> {
    type Problem = PeriodicProblem<'a, F>;
    type Value = CyclePoint;
    type Found = SpecialPoint;

    fn evaluate(
        &mut self,
        problem: &mut Self::Problem,
        point: &Point,
    ) -> Result<CyclePoint, ProblemError> {
        evaluate(problem, point, self.method)
    }

    /// The integral phase condition is taken against the last accepted point.
    fn accept(&mut self, problem: &mut Self::Problem, point: &Point) {
        problem.set_reference(&point.x);
    }

    /// A branch from an equilibrium ends when, after growing, its amplitude
    /// decays or its first harmonic flips sign: the step passed through (or next
    /// to) the Hopf point, where the branch meets its half-period-shifted copy;
    /// the turn there is no fold. A branch from a given cycle ends when, having
    /// gone away from its first point, a step passes by it again: its family
    /// is closed.
    fn stop(&mut self, step: &Step<'_, CyclePoint>) -> Option<Stop<SpecialPoint>> {
        if !self.from_equilibrium {
            return self.closed(step).then_some(Stop {
                end: BranchEnd::Closed {
                    lambda: step.after.lambda,
                },
                found: None,
            });
        }
        let hb = &self.hb;
        let start = *self
            .start_amplitude
            .get_or_insert_with(|| harmonic_amplitude(hb, &step.before.x));
        let amplitude = harmonic_amplitude(hb, &step.after.x);
        self.grown |= amplitude > 4.0 * start;
        let flipped = first_harmonic(hb, &step.before.x) * first_harmonic(hb, &step.after.x) < 0.0;
        if !(self.grown && (amplitude < 0.5 * start || flipped)) {
            return None;
        }
        let (lambda, omega) = return_point(hb, step.before, step.after);
        Some(Stop {
            end: BranchEnd::ReturnedToEquilibrium { lambda },
            found: Some(SpecialPoint {
                kind: SpecialKind::ReturnToEquilibrium,
                lambda,
                omega,
                multipliers: Vec::new(),
                after_point: step.index,
                test: 0.0,
                point: None,
            }),
        })
    }
}

impl<F: SystemFamily + ?Sized> Cycles<'_, F> {
    /// Whether `step`, on a branch that has gone further than two step lengths
    /// from its first point, passes that point within a quarter of its length (in
    /// the scaled unknowns and the parameter): the branch closed on itself.
    fn closed(&mut self, step: &Step<'_, CyclePoint>) -> bool {
        let y = |p: &crate::arclength::Point| -> Vec<f64> {
            p.x.iter().copied().chain([p.lambda]).collect()
        };
        let (a, b) = (y(step.before), y(step.after));
        let (origin, left) = self.origin.get_or_insert_with(|| (a.clone(), false));
        let d: Vec<f64> = b.iter().zip(&a).map(|(p, q)| p - q).collect();
        let h2: f64 = d.iter().map(|v| v * v).sum();
        let to_origin = |p: &[f64]| -> f64 {
            p.iter()
                .zip(origin.iter())
                .map(|(u, v)| (u - v).powi(2))
                .sum()
        };
        let far = to_origin(&b) > 4.0 * h2;
        if !*left {
            *left = far;
            return false;
        }
        // The point of the chord nearest the origin, and its distance.
        let along: f64 = d
            .iter()
            .zip(a.iter().zip(origin.iter()))
            .map(|(dv, (av, ov))| dv * (ov - av))
            .sum::<f64>()
            / h2;
        if !(0.0..=1.0).contains(&along) {
            return false;
        }
        let nearest: Vec<f64> = a.iter().zip(&d).map(|(av, dv)| av + along * dv).collect();
        to_origin(&nearest) <= 0.0625 * h2
    }
}

/// The signed amplitude whose sign flip or decay marks a return to the
/// equilibrium: `a_11` (the first harmonic of the first coordinate).
fn first_harmonic(hb: &HarmonicBalance, x: &[f64]) -> f64 {
    x[hb.index(0, 1, Part::Cos)]
}

/// The amplitude of all harmonics `k >= 1` (scaled).
fn harmonic_amplitude(hb: &HarmonicBalance, x: &[f64]) -> f64 {
    let layout = hb.layout();
    let b = layout.block();
    (0..layout.dofs)
        .flat_map(|i| (1..b).map(move |h| i * b + h))
        .map(|k| x[k] * x[k])
        .sum::<f64>()
        .sqrt()
}

/// Where the branch meets the equilibrium, `(lambda, omega)`, extrapolated from
/// two points near it: close to a Hopf point the parameter and the frequency are
/// linear in the squared amplitude `A^2` (the Hopf normal form), whichever side
/// of zero amplitude the points are on.
fn return_point(hb: &HarmonicBalance, a: &Point, b: &Point) -> (f64, f64) {
    let (sa, sb) = (
        harmonic_amplitude(hb, &a.x).powi(2),
        harmonic_amplitude(hb, &b.x).powi(2),
    );
    let t = if sa != sb { sa / (sa - sb) } else { 1.0 };
    let m = hb.layout().len();
    let extrapolate = |x: f64, y: f64| x + t * (y - x);
    let omega = if a.x.len() > m {
        extrapolate(a.x[m], b.x[m])
    } else {
        f64::NAN
    };
    (extrapolate(a.lambda, b.lambda), omega)
}

/// The record of a located special point of kind `kind`.
fn special(kind: SpecialKind, point: CyclePoint, test: f64, after_point: usize) -> SpecialPoint {
    SpecialPoint {
        kind,
        lambda: point.lambda,
        omega: point.omega,
        multipliers: point.multipliers.values.clone(),
        after_point,
        test,
        point: Some(point),
    }
}

/// A fold of cycles, located on the tangent, recorded with its Floquet analysis.
fn record_fold<F: SystemFamily + ?Sized>(
    at: &mut Candidate<'_, Cycles<'_, F>>,
    test: f64,
    step: &Step<'_, CyclePoint>,
) -> Result<SpecialPoint, LocateError> {
    let point = at.value()?.clone();
    Ok(special(SpecialKind::Fold, point, test, step.index))
}

/// Removes the branch points that are a fold's own multiplier through +1.
///
/// At a fold of cycles one multiplier passes through +1 as `dlambda/ds` changes
/// sign, and [`MultiplierCrossing::BRANCH_POINT`] leaves a passage within the
/// fold's step to the fold. But the multipliers are those of the truncated
/// harmonic-balance orbit (its variational equations, or its Hill matrix), so
/// their passage lies off the HB fold by the truncation error: 1.2e-7 in the
/// parameter on the hard-excitation job, 3e-3 for the Duffing response at one
/// harmonic. When accepted points fall between the two, the passage shows in
/// another step and was taken for a branch point beside the fold. So a fold
/// whose own step shows no passage through +1 owns the nearest step on either
/// side that does, within the stretch of the branch between its neighbouring
/// folds; a branch point located there (the nearer in points, then in the
/// parameter) is the fold's and is removed. A true branch point is another
/// multiplier's passage: the fold's own step then shows the fold's, and both
/// are kept.
pub(crate) fn drop_fold_passages(points: &[CyclePoint], found: &mut Vec<SpecialPoint>) {
    let above: Vec<usize> = points
        .iter()
        .map(|p| p.multipliers.signature().real_above_one)
        .collect();
    let passes = |step: usize| above.get(step) != above.get(step + 1);
    let steps = points.len().saturating_sub(1);
    let folds: Vec<(usize, f64)> = found
        .iter()
        .filter(|s| s.kind == SpecialKind::Fold)
        .map(|s| (s.after_point, s.lambda))
        .collect();
    let mut owned: Vec<usize> = Vec::new();
    for (k, &(step, lambda)) in folds.iter().enumerate() {
        if step >= steps || passes(step) {
            continue;
        }
        let low = k.checked_sub(1).map_or(0, |j| folds[j].0 + 1);
        let high = folds.get(k + 1).map_or(steps, |f| f.0);
        let before = (low..step).rev().find(|&s| passes(s));
        let after = (step + 1..high).find(|&s| passes(s));
        let nearest = [before, after]
            .into_iter()
            .flatten()
            .flat_map(|s| {
                found
                    .iter()
                    .enumerate()
                    .filter(move |(_, f)| f.kind == SpecialKind::BranchPoint && f.after_point == s)
            })
            .filter(|(i, _)| !owned.contains(i))
            .min_by(|(_, a), (_, b)| {
                let d =
                    |f: &SpecialPoint| (f.after_point.abs_diff(step), (f.lambda - lambda).abs());
                let (da, db) = (d(a), d(b));
                da.0.cmp(&db.0).then(da.1.total_cmp(&db.1))
            })
            .map(|(i, _)| i);
        owned.extend(nearest);
    }
    let mut index = 0;
    found.retain(|_| {
        index += 1;
        !owned.contains(&(index - 1))
    });
}

/// A non-trivial multiplier leaving or entering the unit circle: a discrete
/// event (the count outside, by where it crossed, changes), located on the
/// continuous test `|rho| - 1` of the crossing multiplier.
struct MultiplierCrossing {
    crossing: Crossing,
    kind: SpecialKind,
    /// Whether a crossing within the step of a fold is left to the fold: the
    /// multiplier through +1 there, and a complex pair it can form near +1 with
    /// its neighbour on one side of the fold.
    left_to_fold: bool,
}

impl MultiplierCrossing {
    const BRANCH_POINT: Self = Self {
        crossing: Crossing::PlusOne,
        kind: SpecialKind::BranchPoint,
        left_to_fold: true,
    };
    const PERIOD_DOUBLING: Self = Self {
        crossing: Crossing::MinusOne,
        kind: SpecialKind::PeriodDoubling,
        left_to_fold: false,
    };
    const TORUS: Self = Self {
        crossing: Crossing::Complex,
        kind: SpecialKind::Torus,
        left_to_fold: true,
    };
}

impl<F: SystemFamily + ?Sized> Event<Cycles<'_, F>> for MultiplierCrossing {
    fn detect(&self, step: &Step<'_, CyclePoint>) -> Option<f64> {
        let (before, after) = (
            &step.before_value.multipliers,
            &step.after_value.multipliers,
        );
        let (sb, sa) = (before.signature(), after.signature());
        let changed = match self.crossing {
            Crossing::PlusOne => sb.real_above_one != sa.real_above_one,
            Crossing::MinusOne => sb.real_below_minus_one != sa.real_below_minus_one,
            Crossing::Complex => sb.complex_outside != sa.complex_outside,
        };
        let kept = !(self.left_to_fold && step.folded());
        if changed && kept && sb.unstable() != sa.unstable() {
            before.crossing_test(self.crossing)
        } else {
            None
        }
    }

    fn test(&self, at: &mut Candidate<'_, Cycles<'_, F>>) -> Result<f64, LocateError> {
        at.value()?
            .multipliers
            .crossing_test(self.crossing)
            .ok_or(LocateError::Lost("the crossing multiplier"))
    }

    fn record(
        &self,
        at: &mut Candidate<'_, Cycles<'_, F>>,
        test: f64,
        step: &Step<'_, CyclePoint>,
    ) -> Result<SpecialPoint, LocateError> {
        let point = at.value()?.clone();
        Ok(special(self.kind, point, test, step.index))
    }
}

#[cfg(test)]
mod tests {
    use faer::c64;

    use super::*;
    use crate::floquet::Multipliers;

    /// A cycle at `lambda` with `above` real multipliers outside the unit circle
    /// at +1.5 and the others inside.
    fn point(lambda: f64, above: usize) -> CyclePoint {
        let values = (0..4)
            .map(|k| c64::new(if k < above { 1.5 } else { 0.5 }, 0.0))
            .collect();
        CyclePoint {
            lambda,
            omega: 1.0,
            coefficients: Vec::new(),
            radii: Vec::new(),
            biases: Vec::new(),
            multipliers: Multipliers::forced(values),
            stable: above == 0,
            iterations: 1,
            step: 0.1,
        }
    }

    fn found(kind: SpecialKind, lambda: f64, after_point: usize) -> SpecialPoint {
        SpecialPoint {
            kind,
            lambda,
            omega: 1.0,
            multipliers: Vec::new(),
            after_point,
            test: 0.0,
            point: None,
        }
    }

    fn kinds(found: &[SpecialPoint]) -> Vec<SpecialKind> {
        found.iter().map(|s| s.kind).collect()
    }

    #[test]
    fn a_passage_beside_a_fold_whose_step_shows_none_is_the_folds() {
        // The fold turns in step 1; the multiplier leaves the circle in step 2.
        let points: Vec<CyclePoint> = [(0.0, 0), (0.1, 0), (0.2, 0), (0.19, 1), (0.1, 1)]
            .map(|(l, a)| point(l, a))
            .to_vec();
        let mut special = vec![
            found(SpecialKind::Fold, 0.2, 1),
            found(SpecialKind::BranchPoint, 0.2 - 1e-7, 2),
        ];
        drop_fold_passages(&points, &mut special);
        assert_eq!(kinds(&special), [SpecialKind::Fold]);
    }

    #[test]
    fn a_branch_point_beside_a_fold_that_shows_its_own_passage_is_kept() {
        // The fold's multiplier leaves in the fold's step 1, a second in step 2.
        let points: Vec<CyclePoint> = [(0.0, 0), (0.1, 0), (0.2, 1), (0.19, 2), (0.1, 2)]
            .map(|(l, a)| point(l, a))
            .to_vec();
        let mut special = vec![
            found(SpecialKind::Fold, 0.2, 1),
            found(SpecialKind::BranchPoint, 0.195, 2),
        ];
        drop_fold_passages(&points, &mut special);
        assert_eq!(
            kinds(&special),
            [SpecialKind::Fold, SpecialKind::BranchPoint]
        );
    }

    #[test]
    fn a_fold_owns_no_passage_past_the_next_fold() {
        // The first fold (step 1) shows no passage; the second (step 3) shows its
        // own, and a branch point lies past it (step 4): out of the first fold's
        // stretch, so it is kept.
        let points: Vec<CyclePoint> =
            [(0.0, 0), (0.1, 0), (0.09, 0), (0.08, 0), (0.1, 1), (0.2, 2)]
                .map(|(l, a)| point(l, a))
                .to_vec();
        let mut special = vec![
            found(SpecialKind::Fold, 0.1, 1),
            found(SpecialKind::Fold, 0.08, 3),
            found(SpecialKind::BranchPoint, 0.15, 4),
        ];
        let all = kinds(&special);
        drop_fold_passages(&points, &mut special);
        assert_eq!(kinds(&special), all);
    }
}
