//! The cycles a computed branch has at one parameter value, solved exactly.
//!
//! A branch stores its points at the arclength steps the continuation took, so
//! a given parameter value falls between two of them. Every interval between
//! neighbouring points that brackets the value gives a guess by linear
//! interpolation, good to about 1e-2 over one step. Newton's method on the
//! branch's own harmonic-balance system, in the hyperplane where the parameter
//! equals the value, then solves the cycle to the corrector's tolerance
//! ([`continuation::periodic::solve_cycle`]). Its Floquet multipliers are
//! computed as at a branch point.
//!
//! Two recipes use it: the start of a forced run on a self-excited cycle
//! ([`super::forced_start`]), and the search's test of whether a cycle it found
//! already lies on a branch ([`super::search`]).

use continuation::arclength::TrackError;
use continuation::periodic::{solve_cycle, CyclePoint, PeriodicBranch, PeriodicSettings};

use crate::family::JointFamily;

/// Two cycles at one parameter value are the same orbit when their frequencies
/// agree to this (relative) and their radii and biases to this times the
/// largest radius. Two solves of one cycle agree to the corrector's tolerance
/// (1e-10); distinct cycles of this model at one value differ by far more.
pub const SAME_ORBIT: f64 = 1e-6;

/// The cycles of `branch` at `lambda`, one for each interval between stored
/// points that brackets `lambda`, solved with `settings` (which must have the
/// branch's harmonic count). An interval whose solve fails (next to a fold,
/// where the parameter does not parametrize the branch) gives its error. An
/// interval ending exactly at `lambda` is bracketed twice, so one cycle may
/// come twice; [`same_orbit`] tells.
pub fn cycles_at<'a>(
    family: &'a JointFamily,
    branch: &'a PeriodicBranch,
    lambda: f64,
    settings: &'a PeriodicSettings,
) -> impl Iterator<Item = Result<CyclePoint, TrackError>> + 'a {
    branch.points.windows(2).filter_map(move |pair| {
        let (a, b) = (&pair[0], &pair[1]);
        if (a.lambda - lambda) * (b.lambda - lambda) > 0.0 || a.lambda == b.lambda {
            return None;
        }
        let w = (lambda - a.lambda) / (b.lambda - a.lambda);
        let lerp = |x: f64, y: f64| x + w * (y - x);
        let guess: Vec<f64> = a
            .coefficients
            .iter()
            .zip(&b.coefficients)
            .map(|(&x, &y)| lerp(x, y))
            .collect();
        Some(solve_cycle(
            family,
            lambda,
            &guess,
            lerp(a.omega, b.omega),
            settings,
        ))
    })
}

/// Whether `a` and `b`, cycles at the same parameter value, are the same orbit
/// to [`SAME_ORBIT`]: compared on the frequency, the radii and the biases of
/// (54), which do not depend on the phase the two solves fixed.
pub fn same_orbit(a: &CyclePoint, b: &CyclePoint) -> bool {
    let size = a
        .radii
        .iter()
        .chain(&b.radii)
        .fold(0.0_f64, |m, r| m.max(*r));
    let near = |x: &[f64], y: &[f64]| {
        x.len() == y.len()
            && x.iter()
                .zip(y)
                .all(|(p, q)| (p - q).abs() <= SAME_ORBIT * size)
    };
    (a.omega - b.omega).abs() <= SAME_ORBIT * a.omega.abs()
        && near(&a.radii, &b.radii)
        && near(&a.biases, &b.biases)
}
