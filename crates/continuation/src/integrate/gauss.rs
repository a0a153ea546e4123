//! Fixed-step Gauss–Legendre collocation (three stages, order 6) of a linear
//! second-order system `u'' + C u' + B(t) u = 0`, for its transition matrix over
//! an interval, with the number of steps chosen by step doubling.
//!
//! This is the monodromy matrix's integrator: the variational equation along a
//! periodic orbit is linear, its coefficients are known at any time, and one
//! period is always the interval. For a linear field the collocation's stage
//! equations are a linear system, and for a second-order field the position
//! stages can be eliminated: with `y = (u, v)`, `v = u'`, and the stage
//! derivatives `(Ku_i, Kv_i)`,
//!
//! ```text
//! Ku_i = V + h sum_j a_ij Kv_j,
//! Kv_i + h^2 B_i sum_l (a^2)_il Kv_l + h C sum_l a_il Kv_l = -B_i (U + h c_i V) - C V,
//! U+ = U + h V + h^2 sum_l (b a)_l Kv_l,      V+ = V + h sum_l b_l Kv_l,
//! ```
//!
//! `B_i = B(t + c_i h)`, so a step solves one `3 N x 3 N` system (not `6 N x 6 N`)
//! for all `2 N` columns of the transition matrix at once. Gauss collocation is
//! A-stable and of order 6 with a small error constant: on an oscillation the
//! error over one period falls like `N^-6` in the number of steps `N`.
//!
//! **Error control.** [`GaussLegendre::transition`] computes the matrix with
//! `N / 2` and `N` steps; their difference is `(1 - 2^-6)` times the error of the
//! coarse one, so the fine one's error is about `|Phi_N - Phi_(N/2)| / 63`.
//! Above the tolerance `N` doubles (the fine result becomes the coarse one).
//! The step count a call needed is the hint for the next call: along a branch
//! the orbit changes little from point to point, and so does the count.

use super::error::IntegrateError;

/// A linear second-order system `u'' + C u' + B(t) u = 0` of `N` degrees of
/// freedom (`C` constant).
pub trait LinearSecondOrder {
    /// `N`.
    fn dofs(&self) -> usize;
    /// `C`, `N x N` row-major.
    fn damping(&self) -> &[f64];
    /// Writes `B(t)` (`N x N`, row-major) into `out`.
    fn stiffness(&self, t: f64, out: &mut [f64]);
}

/// Settings of the step-doubling Gauss–Legendre integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussLegendre {
    /// Largest accepted error estimate of the transition matrix, relative to its
    /// largest entry (or absolute below 1).
    pub tolerance: f64,
    /// The fewest steps over the interval (also the first count tried).
    pub min_steps: usize,
    /// The most steps over the interval.
    pub max_steps: usize,
}

impl Default for GaussLegendre {
    /// `tolerance = 1e-10`, from 8 up to 8192 steps.
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            min_steps: 8,
            max_steps: 8192,
        }
    }
}

/// A transition matrix with what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// `Phi(t1, t0)` of the first-order state `(u, u')`, `2N x 2N` row-major.
    pub matrix: Vec<f64>,
    /// The steps of the accepted result.
    pub steps: usize,
    /// Its error estimate (relative, as [`GaussLegendre::tolerance`]).
    pub error: f64,
    /// The step count to start the next, similar, integration from.
    pub next_steps: usize,
}

const SQRT_15: f64 = 3.872_983_346_207_417;
/// Nodes of three-stage Gauss–Legendre collocation.
const C: [f64; 3] = [0.5 - SQRT_15 / 10.0, 0.5, 0.5 + SQRT_15 / 10.0];
/// Weights.
const B: [f64; 3] = [5.0 / 18.0, 4.0 / 9.0, 5.0 / 18.0];
/// The Butcher matrix.
const A: [[f64; 3]; 3] = [
    [
        5.0 / 36.0,
        2.0 / 9.0 - SQRT_15 / 15.0,
        5.0 / 36.0 - SQRT_15 / 30.0,
    ],
    [
        5.0 / 36.0 + SQRT_15 / 24.0,
        2.0 / 9.0,
        5.0 / 36.0 - SQRT_15 / 24.0,
    ],
    [
        5.0 / 36.0 + SQRT_15 / 30.0,
        2.0 / 9.0 + SQRT_15 / 15.0,
        5.0 / 36.0,
    ],
];
/// The order: the error ratio of step doubling is `2^ORDER`.
const ORDER: i32 = 6;

impl GaussLegendre {
    /// The transition matrix of `field` from `t0` to `t1`, starting the step
    /// count from `hint` (at least [`GaussLegendre::min_steps`]).
    pub fn transition<F: LinearSecondOrder + ?Sized>(
        &self,
        field: &F,
        t0: f64,
        t1: f64,
        hint: usize,
    ) -> Result<Transition, IntegrateError> {
        if self.tolerance.is_nan()
            || self.tolerance <= 0.0
            || self.min_steps < 2
            || self.max_steps < self.min_steps
        {
            return Err(IntegrateError::InvalidInput {
                reason: "Gauss-Legendre needs tolerance > 0 and 2 <= min_steps <= max_steps",
            });
        }
        if !(t0.is_finite() && t1.is_finite()) || t1 == t0 {
            return Err(IntegrateError::InvalidInput {
                reason: "the interval must be finite and not empty",
            });
        }
        let mut work = Work::new(field.dofs());
        let mut propagate = |steps: usize| work.propagate(field, t0, t1, steps);
        let mut steps = hint
            .clamp(self.min_steps, self.max_steps)
            .next_multiple_of(2);
        let mut coarse = propagate(steps / 2)?;
        loop {
            let fine = propagate(steps)?;
            let scale = fine.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            let difference = fine
                .iter()
                .zip(&coarse)
                .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
                / scale;
            let ratio = f64::from(2_i32.pow(ORDER as u32));
            let error = difference / (ratio - 1.0);
            if error <= self.tolerance {
                // The coarse result's error is `ratio` times the fine one's: where
                // it would have passed, the next integration tries half the steps.
                let next_steps = if difference * ratio / (ratio - 1.0) <= 0.5 * self.tolerance {
                    (steps / 2).max(self.min_steps)
                } else {
                    steps
                };
                return Ok(Transition {
                    matrix: fine,
                    steps,
                    error,
                    next_steps,
                });
            }
            if 2 * steps > self.max_steps {
                return Err(IntegrateError::TooManySteps {
                    t: t1,
                    max_steps: self.max_steps,
                });
            }
            coarse = fine;
            steps *= 2;
        }
    }
}

/// Buffers of one integration: `N` degrees of freedom, stage system `3N x 3N`.
struct Work {
    n: usize,
    /// `C`.
    damping: Vec<f64>,
    /// `B_i` of the three stages, each `N x N`.
    stiffness: Vec<f64>,
    /// The stage matrix, `3N x 3N` row-major.
    matrix: Vec<f64>,
    /// The right-hand sides and then the stage derivatives `Kv`, `3N x 2N`.
    rhs: Vec<f64>,
    /// `U + h c_i V`, `N x 2N`.
    shifted: Vec<f64>,
}

impl Work {
    fn new(n: usize) -> Self {
        Self {
            n,
            damping: vec![0.0; n * n],
            stiffness: vec![0.0; 3 * n * n],
            matrix: vec![0.0; 9 * n * n],
            rhs: vec![0.0; 6 * n * n],
            shifted: vec![0.0; 2 * n * n],
        }
    }

    /// The transition matrix over `[t0, t1]` in `steps` equal steps.
    fn propagate<F: LinearSecondOrder + ?Sized>(
        &mut self,
        field: &F,
        t0: f64,
        t1: f64,
        steps: usize,
    ) -> Result<Vec<f64>, IntegrateError> {
        let n = self.n;
        let d = 2 * n;
        self.damping.copy_from_slice(&field.damping()[..n * n]);
        let mut phi: Vec<f64> = (0..d * d).map(|k| f64::from(k / d == k % d)).collect();
        let h = (t1 - t0) / steps as f64;
        for step in 0..steps {
            let t = t0 + step as f64 * h;
            self.step(field, t, h, &mut phi)?;
        }
        if phi.iter().all(|v| v.is_finite()) {
            Ok(phi)
        } else {
            Err(IntegrateError::NonFinite { t: t1 })
        }
    }

    /// One collocation step of size `h` from `t`, on every column of `phi`.
    // The stage indices address the Butcher table, the stages' `B_i` and the
    // blocks of the stage system together.
    #[allow(clippy::needless_range_loop)]
    fn step<F: LinearSecondOrder + ?Sized>(
        &mut self,
        field: &F,
        t: f64,
        h: f64,
        phi: &mut [f64],
    ) -> Result<(), IntegrateError> {
        let (n, d) = (self.n, 2 * self.n);
        let nn = n * n;
        let m = 3 * n;
        for (i, c) in C.iter().enumerate() {
            field.stiffness(t + c * h, &mut self.stiffness[i * nn..(i + 1) * nn]);
        }
        let (u, v) = phi.split_at_mut(n * d);
        // Stage matrix: I + h^2 (a^2)_il B_i + h a_il C in block (i, l).
        for i in 0..3 {
            let bi = &self.stiffness[i * nn..(i + 1) * nn];
            for l in 0..3 {
                let a2: f64 = (0..3).map(|j| A[i][j] * A[j][l]).sum();
                let (wb, wc) = (h * h * a2, h * A[i][l]);
                for p in 0..n {
                    let row =
                        &mut self.matrix[(i * n + p) * m + l * n..(i * n + p) * m + l * n + n];
                    for (q, out) in row.iter_mut().enumerate() {
                        *out = wb * bi[p * n + q] + wc * self.damping[p * n + q];
                        if i == l && p == q {
                            *out += 1.0;
                        }
                    }
                }
            }
        }
        // Right-hand sides: -B_i (U + h c_i V) - C V.
        for i in 0..3 {
            let bi = &self.stiffness[i * nn..(i + 1) * nn];
            for (s, (&a, &b)) in self.shifted.iter_mut().zip(u.iter().zip(v.iter())) {
                *s = a + h * C[i] * b;
            }
            for p in 0..n {
                let out = &mut self.rhs[(i * n + p) * d..(i * n + p + 1) * d];
                out.fill(0.0);
                for q in 0..n {
                    let (bq, cq) = (bi[p * n + q], self.damping[p * n + q]);
                    let (sq, vq) = (&self.shifted[q * d..(q + 1) * d], &v[q * d..(q + 1) * d]);
                    for ((o, &s), &w) in out.iter_mut().zip(sq).zip(vq) {
                        *o -= bq * s + cq * w;
                    }
                }
            }
        }
        solve_in_place(&mut self.matrix, &mut self.rhs, m, d)
            .ok_or(IntegrateError::NonFinite { t })?;
        // U += h V + h^2 sum_l (b a)_l Kv_l, V += h sum_l b_l Kv_l.
        for (uk, &vk) in u.iter_mut().zip(v.iter()) {
            *uk += h * vk;
        }
        for l in 0..3 {
            let ba: f64 = (0..3).map(|i| B[i] * A[i][l]).sum();
            let (wu, wv) = (h * h * ba, h * B[l]);
            let kv = &self.rhs[l * n * d..(l + 1) * n * d];
            for ((uk, vk), &k) in u.iter_mut().zip(v.iter_mut()).zip(kv) {
                *uk += wu * k;
                *vk += wv * k;
            }
        }
        Ok(())
    }
}

/// Solves `a x = b` (`a` is `m x m`, `b` is `m x cols`, both row-major) by
/// Gaussian elimination with partial pivoting, leaving `x` in `b`; `None` when
/// `a` is singular or not finite.
fn solve_in_place(a: &mut [f64], b: &mut [f64], m: usize, cols: usize) -> Option<()> {
    for k in 0..m {
        let pivot = (k..m).max_by(|&i, &j| a[i * m + k].abs().total_cmp(&a[j * m + k].abs()))?;
        let p = a[pivot * m + k];
        if p == 0.0 || !p.is_finite() {
            return None;
        }
        if pivot != k {
            for c in 0..m {
                a.swap(k * m + c, pivot * m + c);
            }
            for c in 0..cols {
                b.swap(k * cols + c, pivot * cols + c);
            }
        }
        for i in k + 1..m {
            let f = a[i * m + k] / p;
            if f == 0.0 {
                continue;
            }
            for c in k + 1..m {
                a[i * m + c] -= f * a[k * m + c];
            }
            for c in 0..cols {
                b[i * cols + c] -= f * b[k * cols + c];
            }
        }
    }
    for k in (0..m).rev() {
        for c in 0..cols {
            let mut x = b[k * cols + c];
            for j in k + 1..m {
                x -= a[k * m + j] * b[j * cols + c];
            }
            b[k * cols + c] = x / a[k * m + k];
        }
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `u'' + 2 zeta w u' + w^2 u = 0`, one degree of freedom, constant.
    struct Damped {
        w: f64,
        c: [f64; 1],
    }

    impl LinearSecondOrder for Damped {
        fn dofs(&self) -> usize {
            1
        }
        fn damping(&self) -> &[f64] {
            &self.c
        }
        fn stiffness(&self, _t: f64, out: &mut [f64]) {
            out[0] = self.w * self.w;
        }
    }

    /// The damped oscillator's transition matrix in closed form (underdamped):
    /// `u = e^(-a t) (u0 cos(wd t) + (v0 + a u0) sin(wd t) / wd)`.
    fn exact(w: f64, c: f64, t: f64) -> [f64; 4] {
        let a = c / 2.0;
        let wd = (w * w - a * a).sqrt();
        let (s, co) = (wd * t).sin_cos();
        let e = (-a * t).exp();
        [
            e * (co + a * s / wd),
            e * s / wd,
            -e * w * w * s / wd,
            e * (co - a * s / wd),
        ]
    }

    fn max_difference(a: &[f64], b: &[f64]) -> f64 {
        a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
    }

    #[test]
    fn coefficients_satisfy_the_order_conditions_of_gauss_collocation() {
        // C(3): sum_j a_ij c_j^(k-1) = c_i^k / k; B(6): sum_i b_i c_i^(k-1) = 1 / k.
        for i in 0..3 {
            for k in 1..=3 {
                let lhs: f64 = (0..3).map(|j| A[i][j] * C[j].powi(k - 1)).sum();
                assert!(
                    (lhs - C[i].powi(k) / f64::from(k)).abs() < 1e-15,
                    "C({k}) row {i}"
                );
            }
        }
        for k in 1..=6 {
            let lhs: f64 = (0..3).map(|i| B[i] * C[i].powi(k - 1)).sum();
            assert!((lhs - 1.0 / f64::from(k)).abs() < 1e-15, "B({k})");
        }
    }

    #[test]
    fn damped_oscillator_matches_the_closed_form_with_sixth_order_convergence() {
        let field = Damped { w: 2.0, c: [0.3] };
        let t1 = 2.0 * std::f64::consts::PI;
        let truth = exact(2.0, 0.3, t1);
        let mut work = Work::new(1);
        let errors: Vec<f64> = [16, 32, 64]
            .iter()
            .map(|&s| max_difference(&work.propagate(&field, 0.0, t1, s).unwrap(), &truth))
            .collect();
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!(
                (50.0..80.0).contains(&ratio),
                "error ratio {ratio} on halving h: {errors:?}"
            );
        }
        let controlled = GaussLegendre::default()
            .transition(&field, 0.0, t1, 1)
            .unwrap();
        let error = max_difference(&controlled.matrix, &truth);
        assert!(
            error < 1e-10,
            "controlled error {error:e} at {} steps",
            controlled.steps
        );
        assert!(controlled.error < 1e-10);
        assert!(
            error < 10.0 * controlled.error.max(1e-14),
            "estimate {:e} vs {error:e}",
            controlled.error
        );
    }

    #[test]
    fn the_hint_is_kept_halved_or_raised_to_what_the_tolerance_needs() {
        let field = Damped { w: 2.0, c: [0.3] };
        let t1 = 2.0 * std::f64::consts::PI;
        let gauss = GaussLegendre::default();
        let fresh = gauss.transition(&field, 0.0, t1, 1).unwrap();
        let from_large = gauss.transition(&field, 0.0, t1, 4096).unwrap();
        assert_eq!(from_large.next_steps, 2048);
        let again = gauss.transition(&field, 0.0, t1, fresh.next_steps).unwrap();
        assert_eq!(again.steps, fresh.steps);
        let tight = GaussLegendre {
            tolerance: 1e-13,
            ..gauss
        };
        assert!(tight.transition(&field, 0.0, t1, 1).unwrap().steps > fresh.steps);
    }

    #[test]
    fn refuses_bad_settings_and_reports_a_step_budget_too_small() {
        let field = Damped { w: 2.0, c: [0.3] };
        let bad = GaussLegendre {
            tolerance: 0.0,
            ..GaussLegendre::default()
        };
        assert!(matches!(
            bad.transition(&field, 0.0, 1.0, 8),
            Err(IntegrateError::InvalidInput { .. })
        ));
        let short = GaussLegendre {
            tolerance: 1e-15,
            min_steps: 2,
            max_steps: 4,
        };
        assert!(matches!(
            short.transition(&field, 0.0, 20.0, 2),
            Err(IntegrateError::TooManySteps { .. })
        ));
        assert!(matches!(
            GaussLegendre::default().transition(&field, 1.0, 1.0, 8),
            Err(IntegrateError::InvalidInput { .. })
        ));
    }
}
