//! The adaptive step loop of the embedded Runge–Kutta pairs ([`super::Dopri5`],
//! [`super::Dop853`]), after Hairer's `DOPRI5` and `DOP853` (Hairer, Nørsett &
//! Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., Sections II.4
//! and II.10): the starting-step heuristic, the acceptance test on the scaled
//! error norm, the step-size controller (PI with Lund's `beta`) and the budget
//! and minimum-step guards. A pair brings its stages, its error norm and its
//! controller constants; the loop is the same for both.

use super::IntegrateError;
use crate::vector_field::VectorField;

/// What an integration cost.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Evaluations of the vector field.
    pub evaluations: usize,
}

/// Settings of an adaptive integration by the embedded pair `M`
/// ([`super::Dopri5`], [`super::Dop853`]).
///
/// A step is accepted when the pair's error norm, on components scaled by
/// `atol + rtol max(|x_i|, |x_new_i|)`, is at most one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Adaptive<M> {
    /// Relative tolerance per component.
    pub rtol: f64,
    /// Absolute tolerance per component.
    pub atol: f64,
    /// Magnitude of the first step; `None` lets Hairer's heuristic choose it.
    pub h_init: Option<f64>,
    /// Budget of attempted (accepted plus rejected) steps.
    pub max_steps: usize,
    /// Smallest step magnitude tried before giving up with
    /// [`IntegrateError::StepTooSmall`]; steps below the resolution of `t` are
    /// refused even when this is zero.
    pub h_min: f64,
    /// The pair (a marker type).
    pub pair: M,
}

impl<M: Default> Default for Adaptive<M> {
    /// `rtol = 1e-8`, `atol = 1e-10`, automatic first step, 100 000 steps, no minimum step.
    fn default() -> Self {
        Self {
            rtol: 1e-8,
            atol: 1e-10,
            h_init: None,
            max_steps: 100_000,
            h_min: 0.0,
            pair: M::default(),
        }
    }
}

impl<M> Adaptive<M> {
    /// Rejects tolerances, step settings and ends that cannot drive the control.
    pub(super) fn check(&self, t0: f64, t1: f64) -> Result<(), IntegrateError> {
        let invalid = |reason| Err(IntegrateError::InvalidInput { reason });
        let tolerances_valid = self.rtol.is_finite()
            && self.atol.is_finite()
            && self.rtol >= 0.0
            && self.atol >= 0.0
            && self.rtol + self.atol > 0.0;
        if !tolerances_valid {
            return invalid("rtol and atol must be finite, non-negative and not both zero");
        }
        if let Some(h) = self.h_init {
            if !(h.is_finite() && h > 0.0) {
                return invalid("h_init must be positive and finite");
            }
        }
        if self.h_min.is_nan() || self.h_min < 0.0 {
            return invalid("h_min must be non-negative");
        }
        if !(t0.is_finite() && t1.is_finite()) {
            return invalid("t0 and t1 must be finite");
        }
        Ok(())
    }

    /// The tolerance scale of a component with values `a` and `b` at the two ends of a step.
    pub(super) fn scale(&self, a: f64, b: f64) -> f64 {
        self.atol + self.rtol * a.abs().max(b.abs())
    }
}

/// A pair's step-size controller: the new step is the old one divided by
/// `err^exponent / err_old^beta / safety`, that ratio kept within
/// `[1 / max_factor, 1 / min_factor]`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Control {
    pub safety: f64,
    pub min_factor: f64,
    pub max_factor: f64,
    pub beta: f64,
    pub exponent: f64,
    /// `1 / q` for the order `q` of the method, which the starting step assumes.
    pub start_exponent: f64,
}

/// An embedded Runge–Kutta pair with its stage buffers, as the loop drives it.
pub(super) trait EmbeddedPair {
    /// Its controller.
    const CONTROL: Control;

    /// The dimension the buffers were made for.
    fn dim(&self) -> usize;
    /// The field at the start of the next step (`k1`), to be written.
    fn start(&mut self) -> &mut [f64];
    /// `k1` and two free buffers, for the Euler probe of the starting step.
    fn probe(&mut self) -> (&[f64], &mut [f64], &mut [f64]);
    /// Attempts the step `(t, x) -> t + h`: the stages and the new state, and the
    /// field there where the step is accepted (or the error estimate needs it).
    /// Returns the scaled error norm, NaN where the new state or the field there
    /// is not finite, and the field evaluations made (the first stage is the
    /// previous step's last evaluation).
    fn attempt<M, F: VectorField + ?Sized>(
        &mut self,
        tol: &Adaptive<M>,
        field: &F,
        t: f64,
        x: &[f64],
        h: f64,
    ) -> (f64, usize);
    /// The attempted step's end state.
    fn end(&self) -> &[f64];
    /// Makes the accepted step's last evaluation the next step's first.
    fn advance(&mut self);
}

/// Integrates `x' = field(t, x)` from `t0` to `t1` (backwards if `t1 < t0`)
/// with `pair`, overwriting `x` with the state at `t1`; `tol` is checked.
/// After each accepted step, before `x` moves on, `on_step(t, t_new, h, x,
/// pair)` sees the step.
///
/// On error `x` holds the state at the time the error reports.
///
/// The caller checks the dimensions first ([`check_dimensions`]).
pub(super) fn run<M, F, P, S>(
    tol: &Adaptive<M>,
    field: &F,
    t0: f64,
    x: &mut [f64],
    t1: f64,
    pair: &mut P,
    mut on_step: S,
) -> Result<Stats, IntegrateError>
where
    F: VectorField + ?Sized,
    P: EmbeddedPair,
    S: FnMut(f64, f64, f64, &[f64], &mut P),
{
    let control = P::CONTROL;
    let mut stats = Stats::default();
    if t0 == t1 {
        return Ok(stats);
    }
    if !x.iter().all(|v| v.is_finite()) {
        return Err(IntegrateError::NonFinite { t: t0 });
    }
    field.eval(t0, x, pair.start());
    stats.evaluations += 1;
    if !pair.start().iter().all(|v| v.is_finite()) {
        return Err(IntegrateError::NonFinite { t: t0 });
    }

    let direction = if t1 >= t0 { 1.0 } else { -1.0 };
    let span = (t1 - t0).abs();
    let mut h = direction
        * match tol.h_init {
            Some(h) => h.min(span),
            None => {
                stats.evaluations += 1;
                initial_step(tol, control, field, t0, x, direction, span, pair)
            }
        };
    let mut t = t0;
    let mut err_old: f64 = 1e-4;
    let mut last_rejected = false;
    let mut last_non_finite = false;
    loop {
        if stats.steps + stats.rejected >= tol.max_steps {
            return Err(IntegrateError::TooManySteps {
                t,
                max_steps: tol.max_steps,
            });
        }
        if h.abs() < tol.h_min || 0.1 * h.abs() <= t.abs() * f64::EPSILON {
            return Err(if last_non_finite {
                IntegrateError::NonFinite { t }
            } else {
                IntegrateError::StepTooSmall { t, h }
            });
        }
        // Stretch the step onto t1 rather than leave a sliver for the last one.
        let last = (t + 1.01 * h - t1) * direction >= 0.0;
        if last {
            h = t1 - t;
        }

        let (err, evaluations) = pair.attempt(tol, field, t, x, h);
        stats.evaluations += evaluations;

        if !err.is_finite() {
            // Too long a step can overflow a polynomial field: shrink hard and retry.
            h *= control.min_factor;
            stats.rejected += 1;
            last_rejected = true;
            last_non_finite = true;
            continue;
        }
        last_non_finite = false;
        let err_factor = err.powf(control.exponent);
        if err > 1.0 {
            h /= (err_factor / control.safety).min(1.0 / control.min_factor);
            stats.rejected += 1;
            last_rejected = true;
            continue;
        }

        stats.steps += 1;
        let t_new = if last { t1 } else { t + h };
        on_step(t, t_new, h, x, pair);
        x.copy_from_slice(pair.end());
        pair.advance();
        t = t_new;
        if last {
            return Ok(stats);
        }

        // PI control: the ratio old/new step is err^exponent / err_old^beta / safety.
        let ratio = (err_factor / err_old.powf(control.beta) / control.safety)
            .clamp(1.0 / control.max_factor, 1.0 / control.min_factor);
        err_old = err.max(1e-4);
        let mut h_new = h / ratio;
        if last_rejected {
            // Do not grow right after a rejection.
            h_new = direction * h_new.abs().min(h.abs());
        }
        last_rejected = false;
        h = h_new;
    }
}

/// Integrates `x' = field(t, x)` from `t0` to `t1` in `steps` equal steps with
/// `pair`, no step control, overwriting `x` with the state at `t1`; returns the
/// largest of the steps' scaled error norms (`tol`'s), at most one when every
/// step meets the tolerances. It stops at the first step whose norm exceeds
/// one and returns that norm, `x` then holding the state where that step
/// began. Step `j` spans `t0 + (t1 - t0) j / steps` to the next such time, so
/// the stage times are the same whatever the state.
///
/// The caller checks the dimensions first ([`check_dimensions`]).
pub(super) fn run_equal<M, F, P>(
    tol: &Adaptive<M>,
    field: &F,
    t0: f64,
    x: &mut [f64],
    t1: f64,
    steps: usize,
    pair: &mut P,
) -> Result<f64, IntegrateError>
where
    F: VectorField + ?Sized,
    P: EmbeddedPair,
{
    if steps == 0 {
        return Err(IntegrateError::InvalidInput {
            reason: "an integration in equal steps needs at least one",
        });
    }
    if steps > tol.max_steps {
        return Err(IntegrateError::TooManySteps {
            t: t0,
            max_steps: tol.max_steps,
        });
    }
    if !x.iter().all(|v| v.is_finite()) {
        return Err(IntegrateError::NonFinite { t: t0 });
    }
    field.eval(t0, x, pair.start());
    let mut worst = 0.0_f64;
    for j in 0..steps {
        let (t, h) = equal_step(t0, t1, steps, j);
        let (err, _) = pair.attempt(tol, field, t, x, h);
        if err.is_nan() {
            return Err(IntegrateError::NonFinite { t });
        }
        worst = worst.max(err);
        if err > 1.0 {
            return Ok(err);
        }
        x.copy_from_slice(pair.end());
        pair.advance();
    }
    Ok(worst)
}

/// The start and length of step `j` of `steps` equal steps from `t0` to `t1`
/// ([`run_equal`]); the last ends on `t1` exactly.
pub(super) fn equal_step(t0: f64, t1: f64, steps: usize, j: usize) -> (f64, f64) {
    let at = |j: usize| t0 + (t1 - t0) * (j as f64 / steps as f64);
    let t = at(j);
    (t, if j + 1 == steps { t1 } else { at(j + 1) } - t)
}

/// Panics unless `x` and the pair's buffers have the field's dimension: a
/// caller's mistake, checked before anything else.
pub(super) fn check_dimensions<F: VectorField + ?Sized, P: EmbeddedPair>(
    field: &F,
    x: &[f64],
    pair: &P,
) {
    assert_eq!(
        x.len(),
        field.dim(),
        "state length differs from the field's dimension"
    );
    assert_eq!(
        pair.dim(),
        field.dim(),
        "work buffers differ from the field's dimension"
    );
}

/// Hairer's starting step (`HINIT`): a step from the size of `x` and `f`,
/// corrected by an explicit Euler estimate of the second derivative so that
/// the local error of the first step is about the tolerance. Uses `k1 = f(t0,
/// x)` and costs one evaluation.
#[allow(clippy::too_many_arguments)]
fn initial_step<M, F: VectorField + ?Sized, P: EmbeddedPair>(
    tol: &Adaptive<M>,
    control: Control,
    field: &F,
    t0: f64,
    x: &[f64],
    direction: f64,
    span: f64,
    pair: &mut P,
) -> f64 {
    let (k1, euler, k2) = pair.probe();
    let d0 = rms(x.iter().map(|&v| v / tol.scale(v, v)));
    let d1 = rms(x.iter().zip(k1).map(|(&v, &f)| f / tol.scale(v, v)));
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(span);

    for ((s, &v), &f) in euler.iter_mut().zip(x).zip(k1) {
        *s = v + direction * h0 * f;
    }
    field.eval(t0 + direction * h0, euler, k2);
    let d2 = rms(x
        .iter()
        .zip(k1.iter().zip(k2.iter()))
        .map(|(&v, (&f0, &f1))| (f1 - f0) / tol.scale(v, v)))
        / h0;

    let derivative = d1.max(d2);
    let h1 = if derivative <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / derivative).powf(control.start_exponent)
    };
    // A NaN estimate (non-finite f at the Euler point) falls back to 100 h0;
    // the step control then deals with the field.
    (100.0 * h0).min(h1).min(span)
}

/// The root mean square of `values`, zero if there are none.
fn rms(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(sum, n), v| (sum + v * v, n + 1));
    (sum / n.max(1) as f64).sqrt()
}

/// `out = x + h sum_j a_j k_j`, the terms added in order. One pass over the
/// components with all `N` stages at once rather than a pass per stage.
pub(super) fn combine<const N: usize>(
    out: &mut [f64],
    x: &[f64],
    h: f64,
    terms: [(f64, &[f64]); N],
) {
    let n = out.len();
    let ha = terms.map(|(a, _)| h * a);
    let ks = terms.map(|(_, k)| &k[..n]);
    for (i, (o, &xi)) in out.iter_mut().zip(&x[..n]).enumerate() {
        let mut acc = xi;
        for (&a, k) in ha.iter().zip(&ks) {
            acc += a * k[i];
        }
        *o = acc;
    }
}
