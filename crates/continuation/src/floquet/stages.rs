//! The variational equation in the phase `tau = w t` over `[0, 2 pi]`,
//! integrated in equal DOP853 steps ([`Dop853::integrate_equal`]): the stage
//! phases then depend on the step count alone, the same at every point of a
//! branch. So the harmonics `cos k tau`, `sin k tau` at every stage phase are
//! tabulated once per step count ([`StageTable`]), and at a point `M^-1 K_t`
//! at every stage is one matrix product of the orbit's series with that table:
//! an evaluation of the field is then two small matrix products, with no sine,
//! no cosine and no series summed.

use std::cell::Cell;
use std::f64::consts::PI;

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};

use crate::hb::basis;
use crate::integrate::{Dop853, Dop853Work, IntegrateError};
use crate::vector_field::VectorField;

/// The stage phases of `steps` equal DOP853 steps over `[0, 2 pi]` and the
/// harmonics there.
#[derive(Debug, Clone)]
struct StageTable {
    steps: usize,
    /// The phases in the order the integration evaluates the field at them.
    phases: Vec<f64>,
    /// Row `h` of the basis `1, cos tau, sin tau, cos 2 tau, ...` (the layout of
    /// a series' coefficients), column `s` at `phases[s]`.
    harmonics: Mat<f64>,
}

impl StageTable {
    /// The table for `steps` steps and series of `harmonics` harmonics.
    fn new(steps: usize, harmonics: usize) -> Self {
        let phases = Dop853::equal_step_times(0.0, 2.0 * PI, steps);
        // Stored a basis function to a row, as the series' coefficients are.
        let table = basis(phases.iter().copied(), harmonics)
            .transpose()
            .to_owned();
        Self {
            steps,
            phases,
            harmonics: table,
        }
    }

    /// Whether it tabulates series of `harmonics` harmonics.
    fn fits(&self, harmonics: usize) -> bool {
        self.harmonics.nrows() == 2 * harmonics + 1
    }
}

/// The step count of the first equal-step monodromy of a branch: the joint's
/// cycles need 19 to 52 DOP853 steps at the default tolerances.
const FIRST_STEPS: usize = 24;

/// The most equal steps a monodromy takes (the solver's `max_steps` where that
/// is fewer): a table of that many steps' stage phases holds some 45 000
/// columns, a few megabytes, where a point that never meets the tolerance
/// would otherwise grow it to the solver's budget.
const MAX_EQUAL_STEPS: usize = 4096;

/// What the equal-step monodromy keeps from one point of a branch to the
/// next: the step count to start from, the table for the count last used,
/// and the buffers, so that a point allocates nothing of its own.
#[derive(Debug, Clone)]
pub(crate) struct EqualSteps {
    /// The count to start from (0: [`FIRST_STEPS`]).
    steps: usize,
    table: Option<StageTable>,
    stiffness: Mat<f64>,
    damping: Vec<f64>,
    work: Option<Dop853Work>,
    phi: Vec<f64>,
}

impl Default for EqualSteps {
    fn default() -> Self {
        Self {
            steps: 0,
            table: None,
            stiffness: Mat::new(),
            damping: Vec::new(),
            work: None,
            phi: Vec::new(),
        }
    }
}

impl EqualSteps {
    /// The monodromy matrix (row-major, `2N x 2N`) of the orbit whose `M^-1 K_t`
    /// has the series `series` (rows: the basis `1, cos, sin, ...`; columns:
    /// the entries, row-major), with `M^-1 C` (`minv_c`) and frequency `omega`:
    /// DOP853 with `solver`'s tolerances in as many equal steps of the phase as
    /// every step's error estimate needs to meet them.
    ///
    /// The count starts from the last point's; where a step is over, the
    /// integration starts again with the count times `(2 err)^(1/8)` (at least
    /// a tenth more, at most four times): the error norm scales as `h^8`, so
    /// that aims at half the tolerance. The next point starts from a tenth
    /// fewer where that would still be within half of it. More than
    /// [`MAX_EQUAL_STEPS`] (or `solver.max_steps`) is
    /// [`IntegrateError::TooManySteps`].
    pub(crate) fn monodromy(
        &mut self,
        series: MatRef<'_, f64>,
        minv_c: &[f64],
        omega: f64,
        solver: Dop853,
    ) -> Result<&[f64], IntegrateError> {
        let n = 2 * minv_c.len().isqrt();
        let dim = n * n;
        let harmonics = series.nrows() / 2;
        let mut work = match self.work.take() {
            Some(w) if w.dim() == dim => w,
            _ => Dop853Work::new(dim),
        };
        self.phi.resize(dim, 0.0);
        let budget = Dop853 {
            max_steps: solver.max_steps.min(MAX_EQUAL_STEPS),
            ..solver
        };
        let mut count = if self.steps == 0 {
            FIRST_STEPS
        } else {
            self.steps
        }
        .min(budget.max_steps);
        let worst = loop {
            let table = match self.table.take() {
                Some(t) if t.steps == count && t.fits(harmonics) => t,
                _ => StageTable::new(count, harmonics),
            };
            let field = InPhase::new(
                (series, minv_c, omega),
                &table,
                &mut self.stiffness,
                &mut self.damping,
            );
            for (k, v) in self.phi.iter_mut().enumerate() {
                *v = if k % (n + 1) == 0 { 1.0 } else { 0.0 };
            }
            let worst =
                budget.integrate_equal(&field, 0.0, &mut self.phi, 2.0 * PI, count, &mut work);
            self.table = Some(table);
            match worst {
                Ok(worst) if worst <= 1.0 => break worst,
                Ok(worst) => {
                    let growth = (2.0 * worst).powf(0.125).clamp(1.1, 4.0);
                    count = ((count as f64 * growth).ceil() as usize)
                        .min(budget.max_steps.max(count + 1));
                }
                Err(e) => {
                    self.work = Some(work);
                    return Err(e);
                }
            }
        };
        self.work = Some(work);
        self.steps = if worst < 0.5 * 0.9_f64.powi(8) {
            ((count as f64 * 0.9).floor() as usize).max(2)
        } else {
            count
        };
        Ok(&self.phi)
    }

    /// The count the next point starts from.
    #[cfg(test)]
    pub(crate) fn steps(&self) -> usize {
        self.steps
    }

    /// Starts the next point from `steps` steps.
    #[cfg(test)]
    pub(crate) fn start_from(&mut self, steps: usize) {
        self.steps = steps;
    }
}

/// `dPhi/dtau = [[0, I], [-M^-1 K_t(tau), -M^-1 C]] Phi / w` with `M^-1 K_t`
/// read from its values at the stage phases of a [`StageTable`]; the state is
/// `Phi` (`2N x 2N`, row-major), as in physical time.
struct InPhase<'a> {
    dofs: usize,
    inv_omega: f64,
    phases: &'a [f64],
    /// Column `s`: `M^-1 K_t / w` at `phases[s]`, row-major `N x N`.
    stiffness: &'a Mat<f64>,
    /// `M^-1 C / w`, row-major.
    damping: &'a [f64],
    /// The index in `phases` of the next evaluation.
    next: Cell<usize>,
}

impl<'a> InPhase<'a> {
    /// The field of the series `series` (rows: the basis of `table`; columns:
    /// the entries of `M^-1 K_t`, row-major) and of `M^-1 C` (`minv_c`) at
    /// frequency `omega`, its values written into the buffers it borrows.
    fn new(
        (series, minv_c, omega): (MatRef<'_, f64>, &[f64], f64),
        table: &'a StageTable,
        stiffness: &'a mut Mat<f64>,
        damping: &'a mut Vec<f64>,
    ) -> Self {
        let inv_omega = 1.0 / omega;
        stiffness.resize_with(series.ncols(), table.phases.len(), |_, _| 0.0);
        matmul(
            stiffness.as_mut(),
            Accum::Replace,
            series.transpose(),
            table.harmonics.as_ref(),
            inv_omega,
            Par::Seq,
        );
        damping.clear();
        damping.extend(minv_c.iter().map(|c| c * inv_omega));
        Self {
            dofs: minv_c.len().isqrt(),
            inv_omega,
            phases: &table.phases,
            stiffness,
            damping,
            next: Cell::new(0),
        }
    }

    /// The column of `phase`: the next one in evaluation order, or the one
    /// before it (the step's end, evaluated at its last stage and again at the
    /// new state). `None` for a phase off the table.
    fn column(&self, phase: f64) -> Option<usize> {
        let next = self.next.get();
        if self.phases.get(next) == Some(&phase) {
            self.next.set(next + 1);
            Some(next)
        } else {
            next.checked_sub(1).filter(|&s| self.phases[s] == phase)
        }
    }

    /// [`VectorField::eval`] for `n` degrees of freedom; inlined where `n` is a
    /// literal, so that the small loops over `n` and `2 n` are unrolled.
    #[inline(always)]
    fn eval_dofs(&self, n: usize, phase: f64, phi: &[f64], dphi: &mut [f64]) {
        let cols = 2 * n;
        let (top, bottom) = phi.split_at(n * cols);
        let (dtop, dbottom) = dphi.split_at_mut(n * cols);
        let Some(s) = self.column(phase) else {
            // Only the integration the table was made for evaluates this field.
            dphi.fill(f64::NAN);
            return;
        };
        let b = self.stiffness.col_as_slice(s);
        for (d, &v) in dtop.iter_mut().zip(bottom) {
            *d = v * self.inv_omega;
        }
        let rows = b.chunks_exact(n).zip(self.damping.chunks_exact(n));
        for (out, (b_row, c_row)) in dbottom.chunks_exact_mut(cols).zip(rows) {
            out.fill(0.0);
            let columns = top.chunks_exact(cols).zip(bottom.chunks_exact(cols));
            for ((&bk, &bc), (pu, pv)) in b_row.iter().zip(c_row).zip(columns) {
                for ((o, &u), &v) in out.iter_mut().zip(pu).zip(pv) {
                    *o -= bk * u + bc * v;
                }
            }
        }
    }
}

impl VectorField for InPhase<'_> {
    fn dim(&self) -> usize {
        4 * self.dofs * self.dofs
    }

    /// Specialized for the small systems (one to three degrees of freedom) this
    /// is the hot loop of.
    fn eval(&self, phase: f64, phi: &[f64], dphi: &mut [f64]) {
        match self.dofs {
            1 => self.eval_dofs(1, phase, phi, dphi),
            2 => self.eval_dofs(2, phase, phi, dphi),
            3 => self.eval_dofs(3, phase, phi, dphi),
            n => self.eval_dofs(n, phase, phi, dphi),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stage_table_gives_the_series_at_every_stage_phase() {
        // Phi = [I 0; 0 0] isolates dV/dtau = -M^-1 K_t(tau) / w: at each
        // listed phase, in the integration's order, against the series summed
        // there term by term with each harmonic's own sine and cosine.
        let (harmonics, omega) = (4, 1.3);
        let series = Mat::from_fn(2 * harmonics + 1, 4, |h, e| {
            ((h * 4 + e) as f64 * 0.37).sin() / (1 + h) as f64
        });
        let minv_c = [0.1, 0.02, 0.03, 0.05];
        let table = StageTable::new(5, harmonics);
        let (mut stiffness, mut damping) = (Mat::new(), Vec::new());
        let field = InPhase::new(
            (series.as_ref(), &minv_c, omega),
            &table,
            &mut stiffness,
            &mut damping,
        );
        let mut phi = vec![0.0; 16];
        phi[0] = 1.0;
        phi[5] = 1.0;
        let mut dphi = vec![0.0; 16];
        let phases = Dop853::equal_step_times(0.0, 2.0 * PI, 5);
        for &tau in &phases {
            field.eval(tau, &phi, &mut dphi);
            for e in 0..4 {
                let mut want = series[(0, e)];
                for k in 1..=harmonics {
                    let (s, c) = (k as f64 * tau).sin_cos();
                    want += series[(2 * k - 1, e)] * c + series[(2 * k, e)] * s;
                }
                let got = -dphi[(2 + e / 2) * 4 + e % 2] * omega;
                assert!((got - want).abs() < 1e-13, "{tau}: {got} vs {want}");
            }
            assert!(dphi[..8].iter().all(|&v| v == 0.0));
        }
        // The step's end again (the new state's evaluation) is still found; a
        // phase off the table gives no number.
        field.eval(*phases.last().unwrap(), &phi, &mut dphi);
        assert!(dphi.iter().all(|v| v.is_finite()));
        field.eval(0.5, &phi, &mut dphi);
        assert!(dphi.iter().all(|v| v.is_nan()));
    }
}
