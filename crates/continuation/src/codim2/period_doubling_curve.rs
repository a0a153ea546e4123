//! Curves of period doublings (flips) of harmonic-balance cycles in two
//! parameters, by a minimally augmented system (Kuznetsov 3rd ed., section
//! 10.3.2). A perturbation of the cycle (period `T = 2 pi / w`) with multiplier
//! `-1` changes sign over one period, `p(t + T) = -p(t)`: it is a series of the
//! odd half-harmonics `cos((k + 1/2) w t)`, `sin((k + 1/2) w t)`. In that real
//! basis the linearization about the cycle is a real square matrix `A`: the HB
//! Jacobian of the period-`2T` problem (fundamental `w / 2`, the cycle's
//! harmonic `k` as harmonic `2k`) restricted to the odd harmonics of `w / 2`,
//! which the cycle's even harmonics do not couple to the even ones. A flip is
//! where `A` is singular; with borders `b`, `c` near its left and right null
//! vectors the real scalar `g` of
//!
//! ```text
//! [ A    b ] [v]   [0]
//! [ c^T  0 ] [g] = [1]
//! ```
//!
//! vanishes exactly there. The curve is the HB residual (53), the phase condition
//! `b_11 = 0` and `g = 0` in the `m + 2` unknowns `(q, w, second)` with the
//! tracked parameter `first`.

use faer::Mat;

use super::numeric::{bordered_last, second_parameter_direction, Differenced};
use super::{Codim2Error, TwoParameterFamily};
use crate::arclength::{unit, Point, ProblemError};
use crate::hb::{HarmonicBalance, Layout, Part};
use crate::linear::DenseLu;
use crate::periodic::CyclePoint;

/// The extended system of a period-doubling curve as an arclength
/// [`crate::arclength::Problem`].
pub struct PeriodDoublingCurve<'a, F: TwoParameterFamily + ?Sized> {
    family: &'a F,
    hb: HarmonicBalance,
    /// The period-`2T` harmonic balance: twice the harmonics at `w / 2`.
    doubled: HarmonicBalance,
    /// The positions of the odd harmonics in the doubled layout.
    odd: Vec<usize>,
    /// `b`, near the left null vector of `A` at the start.
    right_border: Vec<f64>,
    /// `c`, near the right null vector.
    left_border: Vec<f64>,
    lu: DenseLu,
    jq: Mat<f64>,
    jw: Vec<f64>,
    /// The doubled problem's Jacobian at the last fill, and its scratch.
    doubled_jq: Mat<f64>,
    doubled_q: Vec<f64>,
    doubled_r: Vec<f64>,
    doubled_jw: Vec<f64>,
}

/// One point of a period-doubling curve in physical terms.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodDoublingPoint {
    /// The tracked parameter.
    pub first: f64,
    /// The second parameter.
    pub second: f64,
    /// The cycle's frequency (the doubled cycle born there has half of it).
    pub omega: f64,
    /// Its Fourier coefficients (physical units, [`Layout`] order).
    pub coefficients: Vec<f64>,
    /// The tangent's components along `first` and `second`.
    pub turning: [f64; 2],
}

impl<'a, F: TwoParameterFamily + ?Sized> PeriodDoublingCurve<'a, F> {
    /// The problem through the flip cycle `flip` (located on a branch in `first`
    /// at `second`, with `harmonics` harmonics and amplitude `scale`), its
    /// starting unknowns and parameter.
    pub fn start(
        family: &'a F,
        flip: &CyclePoint,
        second: f64,
        harmonics: usize,
        scale: f64,
    ) -> Result<(Self, Vec<f64>, f64), Codim2Error> {
        let sys = family.system(flip.lambda, second)?;
        let hb = HarmonicBalance::new(sys.dofs(), harmonics, sys.degree(), scale);
        let doubled = HarmonicBalance::new(sys.dofs(), 2 * harmonics, sys.degree(), scale);
        let (m, big) = (hb.layout().len(), doubled.layout().len());
        let block = doubled.layout().block();
        let odd: Vec<usize> = (0..big)
            .filter(|&i| Layout::harmonic_of(i % block) % 2 == 1)
            .collect();
        let k = odd.len();
        let mut x: Vec<f64> = flip.coefficients.iter().map(|c| c / scale).collect();
        x.extend([flip.omega, second]);
        // Borders from generic ones: one bordered solve each way gives the null
        // vectors of A to the accuracy of the located flip.
        let generic: Vec<f64> = (0..k).map(|i| 1.0 + 0.1 * i as f64).collect();
        let mut curve = Self {
            family,
            hb,
            doubled,
            odd,
            right_border: generic.clone(),
            left_border: generic,
            lu: DenseLu::new(k + 1),
            jq: Mat::zeros(m, m),
            jw: vec![0.0; m],
            doubled_jq: Mat::zeros(big, big),
            doubled_q: vec![0.0; big],
            doubled_r: vec![0.0; big],
            doubled_jw: vec![0.0; big],
        };
        let mut r = vec![0.0; m + 2];
        curve
            .fill(&x, flip.lambda, &mut r)
            .map_err(Codim2Error::Start)?;
        let right = curve.bordered_solve(false).map_err(Codim2Error::Start)?;
        let left = curve.bordered_solve(true).map_err(Codim2Error::Start)?;
        curve.left_border = unit(&right[..k]);
        curve.right_border = unit(&left[..k]);
        Ok((curve, x, flip.lambda))
    }

    /// The direction (length `m + 3`) that makes [`crate::arclength::Tracker::start`]
    /// correct at fixed `second` and head towards growing (`up`) or falling `second`.
    pub fn direction(&self, up: bool) -> Vec<f64> {
        let m = self.hb.layout().len();
        second_parameter_direction(m + 3, m + 1, up)
    }

    /// The curve point of a tracker point.
    pub fn point(&self, p: &Point) -> PeriodDoublingPoint {
        let (m, scale) = (self.hb.layout().len(), self.hb.scale());
        PeriodDoublingPoint {
            first: p.lambda,
            second: p.x[m + 1],
            omega: p.x[m],
            coefficients: p.x[..m].iter().map(|c| c * scale).collect(),
            turning: [p.tangent[m + 2], p.tangent[m + 1]],
        }
    }

    /// The HB residual and phase condition at `(x, first)` into `r[..=m]`;
    /// leaves the doubled problem's Jacobian (whose odd block is `A`) in
    /// `doubled_jq`.
    fn fill(&mut self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let layout = self.hb.layout();
        let m = layout.len();
        let sys = self.family.system(first, x[m + 1])?;
        let omega = x[m];
        self.hb.residual_and_jacobian(
            &sys,
            &x[..m],
            omega,
            &mut r[..m],
            self.jq.as_mut(),
            &mut self.jw,
        );
        r[m] = x[layout.index(0, 1, Part::Sin)];
        // The cycle's harmonic k is harmonic 2k of w / 2.
        let doubled = self.doubled.layout();
        self.doubled_q.fill(0.0);
        for i in 0..layout.dofs {
            let constant = Part::Constant;
            self.doubled_q[doubled.index(i, 0, constant)] = x[layout.index(i, 0, constant)];
            for k in 1..=layout.harmonics {
                for part in [Part::Cos, Part::Sin] {
                    self.doubled_q[doubled.index(i, 2 * k, part)] = x[layout.index(i, k, part)];
                }
            }
        }
        self.doubled.residual_and_jacobian(
            &sys,
            &self.doubled_q,
            0.5 * omega,
            &mut self.doubled_r,
            self.doubled_jq.as_mut(),
            &mut self.doubled_jw,
        );
        Ok(())
    }

    /// Entry `(i, j)` of the bordered matrix `[[A, b], [c^T, 0]]` from the last
    /// [`Self::fill`].
    fn entry(&self, i: usize, j: usize) -> f64 {
        let k = self.odd.len();
        match (i < k, j < k) {
            (true, true) => self.doubled_jq[(self.odd[i], self.odd[j])],
            (true, false) => self.right_border[i],
            (false, true) => self.left_border[j],
            (false, false) => 0.0,
        }
    }

    /// `(v, g)` solving the bordered system (or its transpose) at the last fill.
    fn bordered_solve(&mut self, transpose: bool) -> Result<Vec<f64>, ProblemError> {
        let n = self.odd.len() + 1;
        let a = Mat::from_fn(n, n, |i, j| {
            if transpose {
                self.entry(j, i)
            } else {
                self.entry(i, j)
            }
        });
        bordered_last(&mut self.lu, &a)
    }
}

/// The exact residual; its derivatives by central differences (`g` is a
/// bordered solve, whose derivative would need second derivatives of the HB).
impl<F: TwoParameterFamily + ?Sized> Differenced for PeriodDoublingCurve<'_, F> {
    fn dim(&self) -> usize {
        self.hb.layout().len() + 2
    }

    fn residual(&mut self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let m = self.hb.layout().len();
        self.fill(x, first, r)?;
        r[m + 1] = self.bordered_solve(false)?[self.odd.len()];
        Ok(())
    }
}
