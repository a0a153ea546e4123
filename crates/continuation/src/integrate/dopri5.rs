//! Adaptive Dormand–Prince 5(4) with dense output.
//!
//! The method, its step-size control and its continuous extension follow Hairer's
//! `DOPRI5` (Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*,
//! 2nd ed., Sections II.4–II.6): local extrapolation (the solution advances with
//! the 5th-order weights, the embedded 4th-order one only estimates the error),
//! FSAL (the last stage of an accepted step is the first of the next, so a step
//! costs six evaluations), the PI step controller with `beta = 0.04`, Hairer's
//! starting-step heuristic, and the 4th-order dense output. The dense output lets
//! a caller sample the solution at prescribed times, e.g. stroboscopically at
//! `t0 + k T`, while the step sequence stays the one the error control chose:
//! forcing steps onto the output times would waste steps and change the result
//! with the sampling.

use super::adaptive::{self, combine, Adaptive, Control, EmbeddedPair};
use super::{IntegrateError, Stats};
use crate::vector_field::VectorField;

// Nodes, coefficients, 5th-order weights (the 7th row of `A`, FSAL) and the error
// weights `e = b5 - b4` of the Dormand–Prince 5(4) pair.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Coefficients of the 4th-order continuous extension (Hairer's `D1`..`D7`).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

// Step-size control, Hairer's defaults: safety factor, the bounds on the ratio of
// new to old step, and the PI exponents `1/5 - 0.75 beta` and `beta`.
const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;
const BETA: f64 = 0.04;
const EXPONENT: f64 = 0.2 - 0.75 * BETA;

/// The Dormand–Prince 5(4) pair, the marker of [`Dopri5`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DormandPrince54;

/// Settings of the adaptive Dormand–Prince 5(4) integrator ([`Adaptive`]'s fields; the
/// default is `rtol = 1e-8`, `atol = 1e-10`, automatic first step, 100 000
/// steps, no minimum step).
pub type Dopri5 = Adaptive<DormandPrince54>;

/// The stage and state buffers of [`Dopri5`], allocated once so that stepping
/// never allocates.
#[derive(Debug, Clone)]
pub struct Dopri5Work {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    k5: Vec<f64>,
    k6: Vec<f64>,
    k7: Vec<f64>,
    /// The 5th-order solution at the end of the attempted step.
    x_new: Vec<f64>,
    /// Stage arguments during a step, dense-output values after it.
    scratch: Vec<f64>,
}

impl Dopri5Work {
    /// Buffers for a field of dimension `dim`.
    pub fn new(dim: usize) -> Self {
        let zeros = || vec![0.0; dim];
        Self {
            k1: zeros(),
            k2: zeros(),
            k3: zeros(),
            k4: zeros(),
            k5: zeros(),
            k6: zeros(),
            k7: zeros(),
            x_new: zeros(),
            scratch: zeros(),
        }
    }

    /// The dimension the buffers were made for.
    pub fn dim(&self) -> usize {
        self.k1.len()
    }

    /// Writes the continuous extension of the step `(t, x) -> (t + h, x_new)` at
    /// `t + theta h` into `scratch` (Hairer's `CONTD5`).
    fn interpolate(&mut self, x: &[f64], h: f64, theta: f64) {
        let theta1 = 1.0 - theta;
        for (i, out) in self.scratch.iter_mut().enumerate() {
            let dx = self.x_new[i] - x[i];
            let bspl = h * self.k1[i] - dx;
            let c4 = dx - h * self.k7[i] - bspl;
            let c5 = h
                * (D1 * self.k1[i]
                    + D3 * self.k3[i]
                    + D4 * self.k4[i]
                    + D5 * self.k5[i]
                    + D6 * self.k6[i]
                    + D7 * self.k7[i]);
            *out = x[i] + theta * (dx + theta1 * (bspl + theta * (c4 + theta1 * c5)));
        }
    }
}

impl Adaptive<DormandPrince54> {
    /// Integrates `x' = field(t, x)` from `t0` to `t1` (backwards if `t1 < t0`),
    /// overwriting `x` with the state at `t1`.
    ///
    /// On error `x` holds the state at the time the error reports.
    ///
    /// # Panics
    ///
    /// If `x` or `work` do not have the field's dimension.
    pub fn integrate<F: VectorField + ?Sized>(
        &self,
        field: &F,
        t0: f64,
        x: &mut [f64],
        t1: f64,
        work: &mut Dopri5Work,
    ) -> Result<Stats, IntegrateError> {
        self.integrate_dense(field, t0, x, t1, &[], |_, _| {}, work)
    }

    /// As [`Dopri5::integrate`], and calls `on_output(t, x(t))` for each time of
    /// `outputs`, in order.
    ///
    /// `outputs` must lie in the closed interval between `t0` and `t1` and be
    /// ordered in the direction of integration (repeats allowed). Times between
    /// step ends come from the 4th-order dense output, whose error is of the order
    /// of the tolerances; times that coincide with `t0`, `t1` or a step end get the
    /// integrated state itself. The steps taken do not depend on `outputs`.
    ///
    /// # Panics
    ///
    /// If `x` or `work` do not have the field's dimension.
    #[allow(clippy::too_many_arguments)]
    pub fn integrate_dense<F, O>(
        &self,
        field: &F,
        t0: f64,
        x: &mut [f64],
        t1: f64,
        outputs: &[f64],
        mut on_output: O,
        work: &mut Dopri5Work,
    ) -> Result<Stats, IntegrateError>
    where
        F: VectorField + ?Sized,
        O: FnMut(f64, &[f64]),
    {
        adaptive::check_dimensions(field, x, work);
        self.check(t0, t1)?;
        let direction = if t1 >= t0 { 1.0 } else { -1.0 };
        check_outputs(t0, t1, direction, outputs)?;
        let mut next = outputs.iter().take_while(|&&t| t == t0).count();
        for _ in 0..next {
            on_output(t0, x);
        }
        let dense = |t: f64, t_new: f64, h: f64, x: &[f64], work: &mut Dopri5Work| {
            while let Some(&t_out) = outputs.get(next) {
                if (t_out - t_new) * direction > 0.0 {
                    break;
                }
                if t_out == t_new {
                    on_output(t_out, &work.x_new);
                } else {
                    work.interpolate(x, h, (t_out - t) / h);
                    on_output(t_out, &work.scratch);
                }
                next += 1;
            }
        };
        adaptive::run(self, field, t0, x, t1, work, dense)
    }
}

impl EmbeddedPair for Dopri5Work {
    const CONTROL: Control = Control {
        safety: SAFETY,
        min_factor: MIN_FACTOR,
        max_factor: MAX_FACTOR,
        beta: BETA,
        exponent: EXPONENT,
        start_exponent: 0.2,
    };

    fn dim(&self) -> usize {
        Dopri5Work::dim(self)
    }

    fn start(&mut self) -> &mut [f64] {
        &mut self.k1
    }

    fn probe(&mut self) -> (&[f64], &mut [f64], &mut [f64]) {
        (&self.k1, &mut self.scratch, &mut self.k2)
    }

    /// Evaluates stages 2 to 7 of a step of size `h` from `(t, x)`, `k1` given,
    /// leaving the 5th-order solution in `x_new` and `f(t + h, x_new)` in `k7`,
    /// and returns the RMS of the scaled local error estimate.
    fn attempt<M, F: VectorField + ?Sized>(
        &mut self,
        tol: &Adaptive<M>,
        field: &F,
        t: f64,
        x: &[f64],
        h: f64,
    ) -> (f64, usize) {
        self.stages(field, t, x, h);
        (self.error_norm(tol, x, h), 6)
    }

    fn end(&self) -> &[f64] {
        &self.x_new
    }

    fn advance(&mut self) {
        std::mem::swap(&mut self.k1, &mut self.k7);
    }
}

impl Dopri5Work {
    /// Stages 2 to 7 of a step of size `h` from `(t, x)`, `k1` given.
    fn stages<F: VectorField + ?Sized>(&mut self, field: &F, t: f64, x: &[f64], h: f64) {
        combine(&mut self.scratch, x, h, [(A21, &self.k1)]);
        field.eval(t + C2 * h, &self.scratch, &mut self.k2);
        combine(&mut self.scratch, x, h, [(A31, &self.k1), (A32, &self.k2)]);
        field.eval(t + C3 * h, &self.scratch, &mut self.k3);
        combine(
            &mut self.scratch,
            x,
            h,
            [(A41, &self.k1), (A42, &self.k2), (A43, &self.k3)],
        );
        field.eval(t + C4 * h, &self.scratch, &mut self.k4);
        combine(
            &mut self.scratch,
            x,
            h,
            [
                (A51, &self.k1),
                (A52, &self.k2),
                (A53, &self.k3),
                (A54, &self.k4),
            ],
        );
        field.eval(t + C5 * h, &self.scratch, &mut self.k5);
        combine(
            &mut self.scratch,
            x,
            h,
            [
                (A61, &self.k1),
                (A62, &self.k2),
                (A63, &self.k3),
                (A64, &self.k4),
                (A65, &self.k5),
            ],
        );
        field.eval(t + h, &self.scratch, &mut self.k6);
        combine(
            &mut self.x_new,
            x,
            h,
            [
                (A71, &self.k1),
                (A73, &self.k3),
                (A74, &self.k4),
                (A75, &self.k5),
                (A76, &self.k6),
            ],
        );
        field.eval(t + h, &self.x_new, &mut self.k7);
    }

    /// The RMS of the scaled local error estimate of the step just computed; NaN
    /// if the new state is not finite.
    fn error_norm<M>(&self, tol: &Adaptive<M>, x: &[f64], h: f64) -> f64 {
        if !self.x_new.iter().all(|v| v.is_finite()) {
            return f64::NAN;
        }
        let stages = self
            .k1
            .iter()
            .zip(&self.k3)
            .zip(self.k4.iter().zip(&self.k5));
        let last = self.k6.iter().zip(&self.k7);
        let mut sum = 0.0;
        for ((&x0, &x1), (((k1, k3), (k4, k5)), (k6, k7))) in
            x.iter().zip(&self.x_new).zip(stages.zip(last))
        {
            let err = h * (E1 * k1 + E3 * k3 + E4 * k4 + E5 * k5 + E6 * k6 + E7 * k7);
            let scaled = err / tol.scale(x0, x1);
            sum += scaled * scaled;
        }
        (sum / x.len().max(1) as f64).sqrt()
    }
}

/// Checks that the output times lie between `t0` and `t1` in the direction of integration.
fn check_outputs(t0: f64, t1: f64, direction: f64, outputs: &[f64]) -> Result<(), IntegrateError> {
    let mut previous = t0;
    for (index, &t) in outputs.iter().enumerate() {
        let in_order = (t - previous) * direction >= 0.0 && (t1 - t) * direction >= 0.0;
        if !in_order {
            return Err(IntegrateError::InvalidOutput { index, t });
        }
        previous = t;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::test_fields::{
        oscillator_at_two_tolerances, DampedOscillator, Relaxation, VanDerPol,
        VAN_DER_POL_PERIOD_MU1,
    };

    /// The Butcher tableau `(c, A, b5, b4)` assembled from the constants.
    fn tableau() -> ([f64; 7], [[f64; 7]; 7], [f64; 7], [f64; 7]) {
        let c = [0.0, C2, C3, C4, C5, 1.0, 1.0];
        let a = [
            [0.0; 7],
            [A21, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [A31, A32, 0.0, 0.0, 0.0, 0.0, 0.0],
            [A41, A42, A43, 0.0, 0.0, 0.0, 0.0],
            [A51, A52, A53, A54, 0.0, 0.0, 0.0],
            [A61, A62, A63, A64, A65, 0.0, 0.0],
            [A71, 0.0, A73, A74, A75, A76, 0.0],
        ];
        let b5 = a[6];
        let e = [E1, 0.0, E3, E4, E5, E6, E7];
        let b4: [f64; 7] = std::array::from_fn(|i| b5[i] - e[i]);
        (c, a, b5, b4)
    }

    #[test]
    fn tableau_satisfies_the_order_conditions() {
        let (c, a, b5, b4) = tableau();
        let dot = |u: &[f64; 7], v: &[f64; 7]| u.iter().zip(v).map(|(x, y)| x * y).sum::<f64>();
        let apply = |v: &[f64; 7]| -> [f64; 7] { std::array::from_fn(|i| dot(&a[i], v)) };
        let power = |q: i32| -> [f64; 7] { std::array::from_fn(|i| c[i].powi(q)) };
        let close = |value: f64, expected: f64| {
            assert!((value - expected).abs() < 1e-14, "{value} != {expected}")
        };
        let ones = [1.0; 7];
        for (ai, ci) in a.iter().zip(&c) {
            close(dot(ai, &ones), *ci);
        }
        // Bushy trees sum b c^(q-1) = 1/q, to order 5 for b5 and order 4 for b4.
        for q in 1..=5 {
            close(dot(&b5, &power(q - 1)), 1.0 / f64::from(q));
        }
        for q in 1..=4 {
            close(dot(&b4, &power(q - 1)), 1.0 / f64::from(q));
        }
        for b in [&b5, &b4] {
            close(dot(b, &apply(&c)), 1.0 / 6.0);
            close(dot(b, &apply(&power(2))), 1.0 / 12.0);
            close(
                dot(&std::array::from_fn(|i| b[i] * c[i]), &apply(&c)),
                1.0 / 8.0,
            );
            close(dot(b, &apply(&apply(&c))), 1.0 / 24.0);
        }
        // Two of the fifth-order trees, which the embedded formula need not satisfy.
        close(dot(&b5, &apply(&power(3))), 1.0 / 20.0);
        close(dot(&b5, &apply(&apply(&power(2)))), 1.0 / 60.0);
    }

    fn max_error(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn damped_oscillator_matches_closed_form_at_tight_tolerance() {
        let (stats, loose) = oscillator_at_two_tolerances((1e-10, 1e-12), |osc, rtol, atol, x| {
            let solver = Dopri5 {
                rtol,
                atol,
                ..Dopri5::default()
            };
            let mut work = Dopri5Work::new(2);
            solver.integrate(osc, 0.0, x, 10.0, &mut work).unwrap()
        });
        // Fifth-order local error: 1e5 times tighter tolerances need about
        // (1e5)^(1/5) = 10 times as many steps.
        let ratio = stats.steps as f64 / loose.steps as f64;
        assert!((8.0..12.5).contains(&ratio), "{stats:?} vs {loose:?}");
        assert_eq!(stats.evaluations, 2 + 6 * (stats.steps + stats.rejected));
    }

    #[test]
    fn dense_output_matches_closed_form_without_changing_the_steps() {
        let osc = DampedOscillator {
            omega: 2.0,
            zeta: 0.05,
        };
        let solver = Dopri5 {
            rtol: 1e-8,
            atol: 1e-10,
            ..Dopri5::default()
        };
        let x0 = [1.0, 0.5];
        let mut work = Dopri5Work::new(2);

        let mut plain = x0;
        let plain_stats = solver
            .integrate(&osc, 0.0, &mut plain, 10.0, &mut work)
            .unwrap();

        let outputs: Vec<f64> = (0..=27)
            .map(|k| 0.37 * f64::from(k))
            .chain([10.0, 10.0])
            .collect();
        let mut seen = Vec::new();
        let mut x = x0;
        let stats = solver
            .integrate_dense(
                &osc,
                0.0,
                &mut x,
                10.0,
                &outputs,
                |t, y| seen.push((t, [y[0], y[1]])),
                &mut work,
            )
            .unwrap();

        assert_eq!(stats, plain_stats);
        assert_eq!(x, plain);
        assert_eq!(seen.iter().map(|s| s.0).collect::<Vec<_>>(), outputs);
        assert_eq!(seen[0].1, x0);
        assert_eq!(seen[seen.len() - 1].1, x);
        let worst = seen
            .iter()
            .map(|(t, y)| max_error(y, &osc.solution(&x0, *t)))
            .fold(0.0, f64::max);
        assert!(worst < 1e-7, "dense output error {worst:e}");
    }

    #[test]
    fn stroboscopic_samples_of_a_forced_relaxation_match_closed_form() {
        let relax = Relaxation { k: 0.5 };
        let solver = Dopri5 {
            rtol: 1e-9,
            atol: 1e-12,
            ..Dopri5::default()
        };
        let period = std::f64::consts::TAU;
        let t0 = 0.3;
        let times: Vec<f64> = (0..=6).map(|k| t0 + f64::from(k) * period).collect();
        let mut x = [2.0];
        let mut worst: f64 = 0.0;
        solver
            .integrate_dense(
                &relax,
                t0,
                &mut x,
                times[6],
                &times,
                |t, y| worst = worst.max((y[0] - relax.solution(2.0, t0, t)).abs()),
                &mut Dopri5Work::new(1),
            )
            .unwrap();
        assert!(worst < 1e-8, "error {worst:e}");
    }

    #[test]
    fn backward_integration_with_descending_outputs() {
        let osc = DampedOscillator {
            omega: 1.0,
            zeta: 0.1,
        };
        let x0 = [0.2, -1.0];
        let mut x = osc.solution(&x0, 3.0);
        let mut seen = Vec::new();
        Dopri5 {
            rtol: 1e-10,
            atol: 1e-12,
            ..Dopri5::default()
        }
        .integrate_dense(
            &osc,
            3.0,
            &mut x,
            0.0,
            &[2.5, 1.0, 0.0],
            |t, y| seen.push((t, y.to_vec())),
            &mut Dopri5Work::new(2),
        )
        .unwrap();
        assert!(max_error(&x, &x0) < 1e-9);
        for (t, y) in &seen {
            assert!(max_error(y, &osc.solution(&x0, *t)) < 1e-8, "at t = {t}");
        }
    }

    #[test]
    fn van_der_pol_limit_cycle_has_the_published_period() {
        let crossings = VanDerPol { mu: 1.0 }.section_crossings(3);
        for pair in crossings.windows(2) {
            let period = pair[1].0 - pair[0].0;
            assert!(
                (period - VAN_DER_POL_PERIOD_MU1).abs() < 1e-10,
                "period {period}"
            );
        }
    }

    #[test]
    fn an_oversized_first_step_on_a_fast_transient_is_rejected_and_recovered() {
        let relax = Relaxation { k: 50.0 };
        let solver = Dopri5 {
            rtol: 1e-8,
            atol: 1e-10,
            h_init: Some(0.5),
            ..Dopri5::default()
        };
        let mut x = [3.0];
        let stats = solver
            .integrate(&relax, 0.0, &mut x, 2.0, &mut Dopri5Work::new(1))
            .unwrap();
        assert!(stats.rejected > 0, "{stats:?}");
        assert!((x[0] - relax.solution(3.0, 0.0, 2.0)).abs() < 1e-8);
    }

    /// `x' = -x` until `t = 0.5`, NaN after it; NaN everywhere with `from = -inf`.
    struct NanAfter {
        from: f64,
    }

    impl VectorField for NanAfter {
        fn dim(&self) -> usize {
            1
        }
        fn eval(&self, t: f64, x: &[f64], dx: &mut [f64]) {
            dx[0] = if t > self.from { f64::NAN } else { -x[0] };
        }
    }

    #[test]
    fn non_finite_field_is_an_error() {
        let solver = Dopri5::default();
        let mut work = Dopri5Work::new(1);
        let mut x = [1.0];
        let everywhere = solver.integrate(
            &NanAfter {
                from: f64::NEG_INFINITY,
            },
            0.0,
            &mut x,
            1.0,
            &mut work,
        );
        assert_eq!(everywhere, Err(IntegrateError::NonFinite { t: 0.0 }));

        let mut x = [1.0];
        match solver.integrate(&NanAfter { from: 0.5 }, 0.0, &mut x, 1.0, &mut work) {
            Err(IntegrateError::NonFinite { t }) => {
                assert!(t > 0.49 && t <= 0.5, "t = {t}");
                assert!((x[0] - (-t).exp()).abs() < 1e-8);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn step_budget_and_minimum_step_are_enforced() {
        let osc = DampedOscillator {
            omega: 2.0,
            zeta: 0.05,
        };
        let solver = Dopri5 {
            max_steps: 10,
            ..Dopri5::default()
        };
        let mut x = [1.0, 0.0];
        match solver.integrate(&osc, 0.0, &mut x, 100.0, &mut Dopri5Work::new(2)) {
            Err(IntegrateError::TooManySteps { t, max_steps: 10 }) => assert!(t > 0.0 && t < 100.0),
            other => panic!("{other:?}"),
        }

        // Explicit stability limits the step to about 3.3 / k = 3.3e-4.
        let stiff = Relaxation { k: 1e4 };
        let solver = Dopri5 {
            h_min: 1e-2,
            ..Dopri5::default()
        };
        let mut x = [1.0];
        let result = solver.integrate(&stiff, 0.0, &mut x, 1.0, &mut Dopri5Work::new(1));
        assert!(
            matches!(result, Err(IntegrateError::StepTooSmall { h, .. }) if h.abs() < 1e-2),
            "{result:?}"
        );
    }

    /// `x' = x^2`, `x(0) = 1`: `x = 1 / (1 - t)` blows up at `t = 1`.
    struct BlowUp;

    impl VectorField for BlowUp {
        fn dim(&self) -> usize {
            1
        }
        fn eval(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
            dx[0] = x[0] * x[0];
        }
    }

    #[test]
    fn finite_time_blow_up_stops_at_the_singularity() {
        let mut x = [1.0];
        let result =
            Dopri5::default().integrate(&BlowUp, 0.0, &mut x, 2.0, &mut Dopri5Work::new(1));
        let t = match result {
            Err(IntegrateError::StepTooSmall { t, .. } | IntegrateError::NonFinite { t }) => t,
            other => panic!("{other:?}"),
        };
        assert!((t - 1.0).abs() < 1e-6, "t = {t}");
    }

    #[test]
    fn invalid_settings_and_outputs_are_rejected() {
        let osc = DampedOscillator {
            omega: 1.0,
            zeta: 0.0,
        };
        let mut work = Dopri5Work::new(2);
        let mut x = [1.0, 0.0];
        let ignore = |_: f64, _: &[f64]| {};
        let solver = Dopri5::default();
        assert_eq!(
            solver.integrate_dense(&osc, 0.0, &mut x, 1.0, &[0.5, 0.2], ignore, &mut work),
            Err(IntegrateError::InvalidOutput { index: 1, t: 0.2 })
        );
        assert_eq!(
            solver.integrate_dense(&osc, 0.0, &mut x, 1.0, &[1.5], ignore, &mut work),
            Err(IntegrateError::InvalidOutput { index: 0, t: 1.5 })
        );
        assert_eq!(
            solver.integrate_dense(&osc, 1.0, &mut x, 0.0, &[0.2, 0.5], ignore, &mut work),
            Err(IntegrateError::InvalidOutput { index: 1, t: 0.5 })
        );
        for bad in [
            Dopri5 {
                rtol: 0.0,
                atol: 0.0,
                ..solver
            },
            Dopri5 {
                rtol: f64::NAN,
                ..solver
            },
            Dopri5 {
                h_init: Some(0.0),
                ..solver
            },
            Dopri5 {
                h_min: -1.0,
                ..solver
            },
        ] {
            assert!(matches!(
                bad.integrate(&osc, 0.0, &mut x, 1.0, &mut work),
                Err(IntegrateError::InvalidInput { .. })
            ));
        }
        assert_eq!(x, [1.0, 0.0]);
    }
}
