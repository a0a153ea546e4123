//! The periodic-orbit problem for the continuation: harmonic-balance equations of a
//! [`SystemFamily`], the unknown frequency of an autonomous system with its phase
//! condition, and the parameter derivative.

use faer::MatMut;

use crate::arclength::{parameter_derivative, Problem, ProblemError};
use crate::family::SystemFamily;
use crate::floquet::FloquetMemo;
use crate::hb::{HarmonicBalance, Part};
use crate::last_system::LastSystem;
use crate::polynomial::PolynomialSystem;

/// How the free phase of an autonomous cycle is fixed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PhaseCondition {
    /// `b_11 = 0`: no sine term in the first harmonic of the first coordinate, as
    /// in the paper.
    #[default]
    FirstSine,
    /// The integral condition `int u . u'_ref dt = 0` against the previous point,
    /// `sum_ik k (a_ik b_ik^ref - b_ik a_ik^ref) = 0` (AUTO's choice).
    Integral,
}

/// Whether the frequency is an unknown (autonomous cycle) or set by the forcing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frequency {
    /// Self-excited: `w` is the last unknown, fixed in phase by the condition.
    Free(PhaseCondition),
    /// Forced: `w = Omega / nu` with `nu` the forcing harmonic of the HB.
    Forced,
}

/// `R(x, lambda)` for `x = (q^, w)` (free) or `x = q^` (forced).
pub struct PeriodicProblem<'a, F: SystemFamily + ?Sized> {
    family: &'a F,
    hb: HarmonicBalance,
    frequency: Frequency,
    reference: Vec<f64>,
    /// Scratch of length `dim`: the frequency column, then the second residual
    /// of the parameter derivative.
    aux: Vec<f64>,
    phase_gradient: Vec<f64>,
    last: LastSystem,
    /// What the last point's Floquet analysis leaves for the next.
    floquet: FloquetMemo,
}

impl<'a, F: SystemFamily + ?Sized> PeriodicProblem<'a, F> {
    /// The problem for `family` discretized by `hb`.
    pub fn new(family: &'a F, hb: HarmonicBalance, frequency: Frequency) -> Self {
        let m = hb.layout().len();
        Self {
            family,
            hb,
            frequency,
            reference: vec![0.0; m],
            aux: vec![0.0; m + 1],
            phase_gradient: vec![0.0; m],
            last: LastSystem::default(),
            floquet: FloquetMemo::default(),
        }
    }

    /// The discretization.
    pub fn hb(&self) -> &HarmonicBalance {
        &self.hb
    }

    /// The discretization, for evaluations outside the corrector.
    pub fn hb_mut(&mut self) -> &mut HarmonicBalance {
        &mut self.hb
    }

    /// The discretization with the Floquet analysis' memory along the branch.
    pub(crate) fn hb_and_floquet(&mut self) -> (&HarmonicBalance, &mut FloquetMemo) {
        (&self.hb, &mut self.floquet)
    }

    /// The family being followed.
    pub fn family(&self) -> &'a F {
        self.family
    }

    /// How the frequency is treated.
    pub fn frequency(&self) -> Frequency {
        self.frequency
    }

    /// The reference solution of the integral phase condition (the last point).
    pub fn set_reference(&mut self, x: &[f64]) {
        let m = self.reference.len();
        self.reference.copy_from_slice(&x[..m]);
    }

    /// The system at `lambda`.
    pub fn system(&self, lambda: f64) -> Result<PolynomialSystem, ProblemError> {
        Ok(self.family.system(lambda)?)
    }

    /// The system at `lambda`: the one of the last residual or linearization if
    /// that was at the same parameter, else that one set to `lambda` in place
    /// (`SystemFamily::update_system`); give it back with
    /// [`PeriodicProblem::keep`].
    pub(crate) fn take_system(&mut self, lambda: f64) -> Result<PolynomialSystem, ProblemError> {
        self.last.take(self.family, lambda)
    }

    /// Keeps `sys`, the system at `lambda`, for the next [`PeriodicProblem::take_system`].
    pub(crate) fn keep(&mut self, lambda: f64, sys: PolynomialSystem) {
        self.last.keep(lambda, sys);
    }

    /// The fundamental frequency of the unknowns `x` for the system `sys`.
    pub fn omega(&self, sys: &PolynomialSystem, x: &[f64]) -> f64 {
        match self.frequency {
            Frequency::Free(_) => x[self.reference.len()],
            Frequency::Forced => sys.forcing_frequency() / self.hb.forcing_harmonic() as f64,
        }
    }

    fn phase_row(&self, q: &[f64], grad: Option<&mut [f64]>) -> f64 {
        let Frequency::Free(condition) = self.frequency else {
            return 0.0;
        };
        let layout = self.hb.layout();
        match condition {
            PhaseCondition::FirstSine => {
                let k = layout.index(0, 1, Part::Sin);
                if let Some(g) = grad {
                    g.fill(0.0);
                    g[k] = 1.0;
                }
                q[k]
            }
            PhaseCondition::Integral => {
                let mut value = 0.0;
                let mut g = grad;
                if let Some(g) = g.as_deref_mut() {
                    g.fill(0.0);
                }
                for i in 0..layout.dofs {
                    for k in 1..=layout.harmonics {
                        let (ia, ib) =
                            (layout.index(i, k, Part::Cos), layout.index(i, k, Part::Sin));
                        let kf = k as f64;
                        value += kf * (q[ia] * self.reference[ib] - q[ib] * self.reference[ia]);
                        if let Some(g) = g.as_deref_mut() {
                            g[ia] = kf * self.reference[ib];
                            g[ib] = -kf * self.reference[ia];
                        }
                    }
                }
                value
            }
        }
    }

    fn residual_with(&mut self, sys: &PolynomialSystem, x: &[f64], r: &mut [f64]) {
        let m = self.reference.len();
        let omega = self.omega(sys, x);
        self.hb.residual(sys, &x[..m], omega, &mut r[..m]);
        if matches!(self.frequency, Frequency::Free(_)) {
            r[m] = self.phase_row(&x[..m], None);
        }
    }
}

impl<F: SystemFamily + ?Sized> Problem for PeriodicProblem<'_, F> {
    fn dim(&self) -> usize {
        self.reference.len() + usize::from(matches!(self.frequency, Frequency::Free(_)))
    }

    fn residual(&mut self, x: &[f64], lambda: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let sys = self.take_system(lambda)?;
        self.residual_with(&sys, x, r);
        self.keep(lambda, sys);
        Ok(())
    }

    /// A linearization is a quarter of a cycle point's corrector (two rebuilt
    /// systems for the parameter column, the HB Jacobian, the LU). On the
    /// joint's branch the tangent from the last iterate leaves the verdicts
    /// and the located folds as they were (to 1e-14).
    fn tangent_from_last_iterate(&self) -> bool {
        true
    }

    fn linearize(
        &mut self,
        x: &[f64],
        lambda: f64,
        r: &mut [f64],
        mut jx: MatMut<'_, f64>,
        jl: &mut [f64],
    ) -> Result<(), ProblemError> {
        let m = self.reference.len();
        let n = self.dim();
        // The parameter derivative first: its residuals at lambda +- h take the
        // kept system there in place (`SystemFamily::update_system`), and the
        // Jacobian's takes it back to lambda; the buffer goes back into `self`
        // before an error is returned.
        let mut scratch = std::mem::take(&mut self.aux);
        let derivative = parameter_derivative(self, x, lambda, jl, &mut scratch[..n]);
        self.aux = scratch;
        derivative?;
        let sys = self.take_system(lambda)?;
        let omega = self.omega(&sys, x);
        {
            let (top, _) = jx.as_mut().split_at_row_mut(m);
            let (jq, mut jw) = top.split_at_col_mut(m);
            let mut dw = std::mem::take(&mut self.aux);
            self.hb
                .residual_and_jacobian(&sys, &x[..m], omega, &mut r[..m], jq, &mut dw[..m]);
            if n > m {
                for i in 0..m {
                    jw[(i, 0)] = dw[i];
                }
            }
            self.aux = dw;
        }
        if n > m {
            let mut grad = std::mem::take(&mut self.phase_gradient);
            r[m] = self.phase_row(&x[..m], Some(&mut grad));
            for (j, g) in grad.iter().enumerate() {
                jx[(m, j)] = *g;
            }
            jx[(m, m)] = 0.0;
            self.phase_gradient = grad;
        }
        self.keep(lambda, sys);
        Ok(())
    }
}
