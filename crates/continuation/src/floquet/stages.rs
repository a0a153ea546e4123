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

use crate::integrate::Dop853;
use crate::vector_field::VectorField;

/// The stage phases of `steps` equal DOP853 steps over `[0, 2 pi]` and the
/// harmonics there.
#[derive(Debug, Clone)]
pub(crate) struct StageTable {
    steps: usize,
    /// The phases in the order the integration evaluates the field at them.
    phases: Vec<f64>,
    /// Row `h` of the basis `1, cos tau, sin tau, cos 2 tau, ...` (the layout of
    /// a series' coefficients), column `s` at `phases[s]`.
    harmonics: Mat<f64>,
}

impl StageTable {
    /// The table for `steps` steps and series of `harmonics` harmonics.
    pub(crate) fn new(steps: usize, harmonics: usize) -> Self {
        let phases = Dop853::equal_step_times(0.0, 2.0 * PI, steps);
        let mut table = Mat::zeros(2 * harmonics + 1, phases.len());
        for (s, &tau) in phases.iter().enumerate() {
            table[(0, s)] = 1.0;
            let (s1, c1) = tau.sin_cos();
            let (mut sk, mut ck) = (s1, c1);
            for k in 1..=harmonics {
                table[(2 * k - 1, s)] = ck;
                table[(2 * k, s)] = sk;
                (sk, ck) = (sk * c1 + ck * s1, ck * c1 - sk * s1);
            }
        }
        Self {
            steps,
            phases,
            harmonics: table,
        }
    }

    /// The step count it is for.
    pub(crate) fn steps(&self) -> usize {
        self.steps
    }

    /// Whether it tabulates series of `harmonics` harmonics.
    pub(crate) fn fits(&self, harmonics: usize) -> bool {
        self.harmonics.nrows() == 2 * harmonics + 1
    }
}

/// `dPhi/dtau = [[0, I], [-M^-1 K_t(tau), -M^-1 C]] Phi / w` with `M^-1 K_t`
/// read from its values at the stage phases of a [`StageTable`]; the state is
/// `Phi` (`2N x 2N`, row-major), as in physical time.
pub(crate) struct InPhase<'a> {
    dofs: usize,
    inv_omega: f64,
    phases: &'a [f64],
    /// Column `s`: `M^-1 K_t / w` at `phases[s]`, row-major `N x N`.
    stiffness: Mat<f64>,
    /// `M^-1 C / w`, row-major.
    damping: Vec<f64>,
    /// The index in `phases` of the next evaluation.
    next: Cell<usize>,
}

impl<'a> InPhase<'a> {
    /// The field of the series `series` (rows: the basis of `table`; columns:
    /// the entries of `M^-1 K_t`, row-major) and of `M^-1 C` (`minv_c`) at
    /// frequency `omega`.
    pub(crate) fn new(
        dofs: usize,
        series: MatRef<'_, f64>,
        minv_c: &[f64],
        omega: f64,
        table: &'a StageTable,
    ) -> Self {
        let inv_omega = 1.0 / omega;
        let mut stiffness = Mat::zeros(dofs * dofs, table.phases.len());
        matmul(
            stiffness.as_mut(),
            Accum::Replace,
            series.transpose(),
            table.harmonics.as_ref(),
            inv_omega,
            Par::Seq,
        );
        Self {
            dofs,
            inv_omega,
            phases: &table.phases,
            stiffness,
            damping: minv_c.iter().map(|c| c * inv_omega).collect(),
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
        let b = self
            .stiffness
            .col(s)
            .try_as_col_major()
            .map(|c| c.as_slice());
        let Some(b) = b else {
            dphi.fill(f64::NAN);
            return;
        };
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
