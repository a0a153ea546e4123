//! Lyapunov exponents by Benettin's method: tangent vectors integrated with the
//! state through the variational equation `v' = J(t, x) v`, re-orthonormalized by
//! Gram-Schmidt at fixed intervals, the exponents the time averages of the logarithms
//! of the stretch factors (Benettin, Galgani, Giorgilli & Strelcyn, Meccanica 15,
//! 1980; Shimada & Nagashima, Prog. Theor. Phys. 61, 1979).
//!
//! With one vector this is the largest exponent, which decides between a periodic
//! or quasiperiodic attractor (largest exponent negative or zero) and a chaotic
//! one (positive). With `k` vectors the `k` largest come out, and with all of them
//! their sum is the mean divergence of the field (Liouville), a check.

use std::cell::RefCell;

use super::ForcedError;
use crate::integrate::{Dopri5, Dopri5Work, Stats};
use crate::vector_field::{Jacobian, VectorField};

/// A field of dimension `n` with `k` tangent vectors: the state `z = (x, V)`,
/// `V` the `n x k` matrix of the vectors (row-major after `x`), and
/// `x' = f(t, x)`, `V' = J(t, x) V`.
///
/// The wrapped field's Jacobian goes into interior scratch space so that `eval`
/// does not allocate; in exchange the type is not `Sync`.
#[derive(Debug)]
pub struct Tangent<'a, F: ?Sized> {
    field: &'a F,
    vectors: usize,
    jac: RefCell<Vec<f64>>,
}

impl<'a, F: Jacobian + ?Sized> Tangent<'a, F> {
    /// `field` with `vectors` tangent vectors.
    pub fn new(field: &'a F, vectors: usize) -> Self {
        let n = field.dim();
        Self {
            field,
            vectors,
            jac: RefCell::new(vec![0.0; n * n]),
        }
    }

    /// Adds `J(t, x) V` for the `n x k` row-major `v` to `out` after zeroing it, with
    /// `J` from the wrapped field (written into `jac`).
    fn apply(&self, t: f64, x: &[f64], v: &[f64], jac: &mut [f64], out: &mut [f64]) {
        let (n, k) = (self.field.dim(), self.vectors);
        self.field.jacobian(t, x, jac);
        for (out_row, jac_row) in out.chunks_exact_mut(k).zip(jac.chunks_exact(n)) {
            out_row.fill(0.0);
            for (&j_il, v_row) in jac_row.iter().zip(v.chunks_exact(k)) {
                for (o, &v_lc) in out_row.iter_mut().zip(v_row) {
                    *o += j_il * v_lc;
                }
            }
        }
    }
}

impl<F: Jacobian + ?Sized> VectorField for Tangent<'_, F> {
    fn dim(&self) -> usize {
        let n = self.field.dim();
        n + n * self.vectors
    }

    fn eval(&self, t: f64, z: &[f64], dz: &mut [f64]) {
        let n = self.field.dim();
        let (x, v) = z.split_at(n);
        let (dx, dv) = dz.split_at_mut(n);
        self.field.eval(t, x, dx);
        self.apply(t, x, v, &mut self.jac.borrow_mut(), dv);
    }
}

/// What [`lyapunov_exponents`] integrates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LyapunovSettings {
    /// The integrator of state and tangent vectors (its tolerances cover both; the
    /// vectors have unit length after each renormalization).
    pub integrator: Dopri5,
    /// How many exponents (tangent vectors), from 1 to the dimension.
    pub exponents: usize,
    /// Time between renormalizations (for a forced system, the forcing period).
    pub interval: f64,
    /// Renormalizations discarded first, while the vectors align with the most
    /// expanding directions.
    pub settle: usize,
    /// Renormalizations averaged after those.
    pub renormalizations: usize,
    /// Consecutive blocks the averaged renormalizations are split into for the
    /// error (at least 2).
    pub blocks: usize,
}

/// The exponents, their errors and their running estimates.
#[derive(Debug, Clone, PartialEq)]
pub struct Lyapunov {
    /// The exponents in decreasing order (the Gram-Schmidt order), per time unit.
    pub exponents: Vec<f64>,
    /// The standard error of each, from the spread of the block averages:
    /// `sd(block exponents) / sqrt(blocks)`.
    pub errors: Vec<f64>,
    /// The time of each averaged renormalization.
    pub times: Vec<f64>,
    /// The running estimate after each averaged renormalization, row-major
    /// (`times.len() x exponents`): the convergence record.
    pub running: Vec<f64>,
    /// The state at the end.
    pub state: Vec<f64>,
    /// The integrator's cost.
    pub stats: Stats,
}

impl Lyapunov {
    /// The largest exponent.
    pub fn largest(&self) -> f64 {
        self.exponents[0]
    }

    /// The standard error of the largest exponent.
    pub fn largest_error(&self) -> f64 {
        self.errors[0]
    }

    /// The running estimate of the largest exponent, `(time, estimate)`.
    pub fn largest_running(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let k = self.exponents.len();
        self.times
            .iter()
            .zip(self.running.iter().step_by(k))
            .map(|(&t, &l)| (t, l))
    }
}

/// The `settings.exponents` largest Lyapunov exponents of `field` along the orbit
/// from `x0` at `t0`.
pub fn lyapunov_exponents<F: Jacobian + ?Sized>(
    field: &F,
    x0: &[f64],
    t0: f64,
    settings: &LyapunovSettings,
) -> Result<Lyapunov, ForcedError> {
    let n = field.dim();
    let k = settings.exponents;
    let valid = x0.len() == n
        && (1..=n).contains(&k)
        && settings.interval.is_finite()
        && settings.interval > 0.0
        && t0.is_finite()
        && settings.blocks >= 2
        && settings.renormalizations >= settings.blocks;
    if !valid {
        return Err(ForcedError::InvalidInput(
            "Lyapunov exponents need a state of the field's dimension, 1..=dim vectors, \
             a positive interval and at least as many renormalizations as blocks (>= 2)",
        ));
    }
    let tangent = Tangent::new(field, k);
    let mut z = vec![0.0; n + n * k];
    z[..n].copy_from_slice(x0);
    // A fixed full-rank start, orthonormalized by the first renormalization.
    for i in 0..n {
        for c in 0..k {
            z[n + i * k + c] =
                f64::from(u8::from(i == c)) + 0.3 * (1.0 + 2.0 * i as f64 + 3.0 * c as f64).sin();
        }
    }
    let mut logs = vec![0.0; k];
    orthonormalize(&mut z[n..], n, k, &mut logs)?;

    let total = settings.settle + settings.renormalizations;
    let mut work = Dopri5Work::new(z.len());
    let mut solver = settings.integrator;
    let mut stats = Stats::default();
    let mut sums = vec![0.0; k];
    let mut block_sums = vec![0.0; settings.blocks * k];
    let mut times = Vec::with_capacity(settings.renormalizations);
    let mut running = Vec::with_capacity(settings.renormalizations * k);
    let per_block = settings.renormalizations / settings.blocks;
    let mut t = t0;
    for m in 0..total {
        let t_next = t0 + (m + 1) as f64 * settings.interval;
        let s = solver.integrate(&tangent, t, &mut z, t_next, &mut work)?;
        // Restart each interval with the step the last one averaged.
        solver.h_init = Some(settings.interval / s.steps.max(1) as f64);
        stats.steps += s.steps;
        stats.rejected += s.rejected;
        stats.evaluations += s.evaluations;
        t = t_next;
        orthonormalize(&mut z[n..], n, k, &mut logs)?;
        let Some(averaged) = m.checked_sub(settings.settle) else {
            continue;
        };
        let block = (averaged / per_block).min(settings.blocks - 1);
        for c in 0..k {
            sums[c] += logs[c];
            block_sums[block * k + c] += logs[c];
        }
        let elapsed = (averaged + 1) as f64 * settings.interval;
        times.push(t);
        running.extend(sums.iter().map(|s| s / elapsed));
    }

    let elapsed = settings.renormalizations as f64 * settings.interval;
    let exponents: Vec<f64> = sums.iter().map(|s| s / elapsed).collect();
    let errors = (0..k)
        .map(|c| {
            let b = settings.blocks;
            let values: Vec<f64> = (0..b)
                .map(|i| {
                    let count = if i + 1 == b {
                        settings.renormalizations - per_block * (b - 1)
                    } else {
                        per_block
                    };
                    block_sums[i * k + c] / (count as f64 * settings.interval)
                })
                .collect();
            let mean = values.iter().sum::<f64>() / b as f64;
            let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (b - 1) as f64;
            (var / b as f64).sqrt()
        })
        .collect();
    Ok(Lyapunov {
        exponents,
        errors,
        times,
        running,
        state: z[..n].to_vec(),
        stats,
    })
}

/// Modified Gram-Schmidt on the `k` columns of the `n x k` row-major `v`, in place;
/// `logs[c]` receives the logarithm of column `c`'s length before normalization.
fn orthonormalize(v: &mut [f64], n: usize, k: usize, logs: &mut [f64]) -> Result<(), ForcedError> {
    for c in 0..k {
        for p in 0..c {
            let projection: f64 = (0..n).map(|i| v[i * k + c] * v[i * k + p]).sum();
            for i in 0..n {
                v[i * k + c] -= projection * v[i * k + p];
            }
        }
        let norm = (0..n).map(|i| v[i * k + c].powi(2)).sum::<f64>().sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(ForcedError::InvalidInput(
                "the tangent vectors became degenerate or non-finite",
            ));
        }
        for i in 0..n {
            v[i * k + c] /= norm;
        }
        logs[c] = norm.ln();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forced::test_systems::{duffing, forced_linear, Lorenz};

    fn settings(exponents: usize, interval: f64, renormalizations: usize) -> LyapunovSettings {
        LyapunovSettings {
            integrator: Dopri5 {
                rtol: 1e-9,
                atol: 1e-11,
                max_steps: 1_000_000,
                ..Dopri5::default()
            },
            exponents,
            interval,
            settle: 20,
            renormalizations,
            blocks: 10,
        }
    }

    #[test]
    fn damped_linear_oscillator_decays_at_zeta_omega() {
        // Both exponents of an underdamped oscillator are -zeta omega.
        let (omega, zeta) = (1.7, 0.06);
        let sys = forced_linear(omega, zeta, 0.0, 0.0);
        let field = sys.first_order().unwrap();
        let l = lyapunov_exponents(&field, &[1.0, 0.0], 0.0, &settings(2, 1.0, 400)).unwrap();
        for (value, error) in l.exponents.iter().zip(&l.errors) {
            // The rotating ellipse of the linear flow adds an oscillation of order
            // 1 / (total time) to the estimate.
            assert!((value + zeta * omega).abs() < 2e-3, "{l:?}");
            assert!(error.is_finite());
        }
        assert_eq!(l.times.len(), 400);
        assert_eq!(l.running.len(), 800);
        let last = l.largest_running().last().unwrap();
        assert_eq!(last, (420.0, l.largest()));
    }

    #[test]
    fn lorenz_spectrum_matches_the_published_exponents() {
        // Published (Sprott 2003; Wolf et al. 1985): 0.9056, 0, -14.5723.
        let mut x = [1.0, 1.0, 20.0];
        Dopri5::default()
            .integrate(&Lorenz, 0.0, &mut x, 50.0, &mut Dopri5Work::new(3))
            .unwrap();
        let l = lyapunov_exponents(&Lorenz, &x, 0.0, &settings(3, 0.5, 2000)).unwrap();
        let [l1, l2, l3] = [l.exponents[0], l.exponents[1], l.exponents[2]];
        assert!(
            (l1 - 0.9056).abs() < 0.04,
            "{:?} +- {:?}",
            l.exponents,
            l.errors
        );
        assert!(l2.abs() < 0.02, "{:?}", l.exponents);
        assert!((l3 + 14.5723).abs() < 0.05, "{:?}", l.exponents);
        // Liouville: the sum is the constant divergence, to the integration error.
        assert!((l1 + l2 + l3 - Lorenz::DIVERGENCE).abs() < 1e-6);
        assert!(l.errors[0] < 0.04 && l.errors[0] > 0.0, "{:?}", l.errors);
    }

    #[test]
    fn ueda_attractor_has_the_published_exponent() {
        // x'' + 0.05 x' + x^3 = 7.5 cos t (Ueda 1979): exponents 0.0999 and -0.1499
        // per time unit (their sum is -0.05, the damping).
        let sys = duffing(0.05, 0.0, 1.0, 7.5, 1.0);
        let field = sys.first_order().unwrap();
        let period = std::f64::consts::TAU;
        let mut x = [2.5, 0.0];
        Dopri5::default()
            .integrate(&field, 0.0, &mut x, 100.0 * period, &mut Dopri5Work::new(2))
            .unwrap();
        let l = lyapunov_exponents(&field, &x, 100.0 * period, &settings(2, period, 2000)).unwrap();
        assert!(
            (l.largest() - 0.0999).abs() < 0.01,
            "{:?} +- {:?}",
            l.exponents,
            l.errors
        );
        assert!((l.exponents[0] + l.exponents[1] + 0.05).abs() < 1e-6);
        assert!(l.largest() > 5.0 * l.largest_error());
    }

    #[test]
    fn invalid_settings_are_rejected() {
        let s = settings(4, 0.5, 100);
        assert!(lyapunov_exponents(&Lorenz, &[1.0, 1.0, 1.0], 0.0, &s).is_err());
        let s = LyapunovSettings {
            exponents: 1,
            blocks: 1,
            ..s
        };
        assert!(lyapunov_exponents(&Lorenz, &[1.0, 1.0, 1.0], 0.0, &s).is_err());
    }
}
