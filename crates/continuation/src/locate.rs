//! Locating a special point between two accepted branch points: bisection in the
//! arclength step on a scalar test function that changes sign there. Every event
//! of every branch is located by [`locate`], through this one bisection.

use crate::arclength::Tracker;
use crate::driver::{Branch, Candidate, Event, Limits, LocateError, Step};

/// Locates `event` within `step` (detected there with the test `test_start` at
/// its start) by bisection on the arclength from `step.before`, and records it.
pub(crate) fn locate<B: Branch>(
    tracker: &mut Tracker<B::Problem>,
    branch: &mut B,
    event: &dyn Event<B>,
    step: &Step<'_, B::Value>,
    test_start: f64,
    limits: &Limits,
) -> Result<B::Found, LocateError> {
    let base = step.before;
    let located = bisect(test_start, step.after.step, limits.lambda_tolerance, |h| {
        let point = tracker.probe_from(base, h)?;
        let lambda = point.lambda;
        let mut at = Candidate::new(point, None, branch, tracker.problem_mut());
        let test = event.test(&mut at)?;
        Ok::<_, LocateError>(Probe {
            test,
            lambda,
            data: at.into_parts(),
        })
    })?;
    let (point, value) = located.data;
    let mut at = Candidate::new(point, value, branch, tracker.problem_mut());
    event.record(&mut at, located.test, step)
}

/// The outcome of evaluating a test function at step `h` from the base point.
pub struct Probe<T> {
    /// The test function's value (its zero is the special point).
    pub test: f64,
    /// The continuation parameter there.
    pub lambda: f64,
    /// Whatever the caller wants to keep of the located point.
    pub data: T,
}

/// Finds the zero of the test function on `[0, h_end]` by the Illinois variant of
/// regula falsi (superlinear, and safe because the bracket always shrinks), until
/// the parameter is pinned to `lambda_tolerance` or the bracket is below 1e-14.
/// `test_start` is the test at `h = 0`. Returns the probe at the end of the bracket
/// nearer the zero, or the probe's error.
pub fn bisect<T, E>(
    test_start: f64,
    h_end: f64,
    lambda_tolerance: f64,
    mut probe: impl FnMut(f64) -> Result<Probe<T>, E>,
) -> Result<Probe<T>, E> {
    let (mut lo, mut hi) = (0.0, h_end);
    let mut lo_test = test_start;
    let mut hi_probe = probe(h_end)?;
    let mut hi_test = hi_probe.test;
    let mut lo_lambda: Option<f64> = None;
    // Which end was kept last time: halving its weight is the Illinois step.
    let mut side = 0i8;
    for _ in 0..80 {
        let secant = hi - hi_test * (hi - lo) / (hi_test - lo_test);
        let inside = secant.is_finite() && secant > lo && secant < hi;
        let mid = if inside { secant } else { 0.5 * (lo + hi) };
        let p = probe(mid)?;
        if p.test == 0.0 {
            return Ok(p);
        }
        if (p.test > 0.0) == (lo_test > 0.0) {
            lo = mid;
            lo_test = p.test;
            lo_lambda = Some(p.lambda);
            if side == -1 {
                hi_test *= 0.5;
            }
            side = -1;
        } else {
            hi = mid;
            hi_test = p.test;
            hi_probe = p;
            if side == 1 {
                lo_test *= 0.5;
            }
            side = 1;
        }
        let pinned = lo_lambda.is_some_and(|l| (l - hi_probe.lambda).abs() < lambda_tolerance);
        if pinned || hi - lo < 1e-14 {
            break;
        }
    }
    Ok(hi_probe)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_root_to_tolerance() {
        let f = |h: f64| {
            Ok::<_, ()>(Probe {
                test: h * h - 0.3,
                lambda: h,
                data: h,
            })
        };
        let p = bisect(-0.3, 1.0, 1e-10, f).unwrap();
        assert!((p.data - 0.3_f64.sqrt()).abs() < 1e-9);
    }
}
