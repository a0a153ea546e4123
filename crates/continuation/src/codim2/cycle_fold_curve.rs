//! Curves of folds (saddle-nodes) of harmonic-balance cycles in two parameters, by
//! a minimally augmented system (Govaerts, *Numerical Methods for Bifurcations of
//! Dynamical Equilibria*, ch. 4; Kuznetsov 3rd ed., section 10.2.2). With
//! `G(y) = (HB residual (53) of q at w, b_11)` in `y = (q, w)` and its Jacobian
//! `G_y` (square, `m + 1`), a fold of the cycle branch in `first` is where `G_y` is
//! singular; the scalar `g` of the bordered solve
//!
//! ```text
//! [ G_y  b ] [v]   [0]
//! [ c^T  0 ] [g] = [1]
//! ```
//!
//! vanishes exactly there (and is regular nearby when `b`, `c` are close to the
//! left and right null vectors). The curve is `G = 0`, `g = 0` in the `m + 2`
//! unknowns `(q, w, second)` with the tracked parameter `first`. The phase
//! condition is the paper's `b_11 = 0`.

use faer::Mat;

use super::numeric::{bordered_last, second_parameter_direction, Differenced};
use super::{Codim2Error, TwoParameterFamily};
use crate::arclength::{unit, Point, ProblemError};
use crate::hb::{HarmonicBalance, Layout, Part};
use crate::linear::DenseLu;
use crate::periodic::CyclePoint;

/// The extended system of a fold-of-cycles curve as an arclength
/// [`crate::arclength::Problem`].
pub struct CycleFoldCurve<'a, F: TwoParameterFamily + ?Sized> {
    family: &'a F,
    hb: HarmonicBalance,
    /// `b`, near the left null vector of `G_y` at the start.
    right_border: Vec<f64>,
    /// `c`, near the right null vector.
    left_border: Vec<f64>,
    lu: DenseLu,
    jq: Mat<f64>,
    jw: Vec<f64>,
}

/// One point of a fold-of-cycles curve in physical terms.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleFoldPoint {
    /// The tracked parameter.
    pub first: f64,
    /// The second parameter.
    pub second: f64,
    /// The cycle's frequency.
    pub omega: f64,
    /// Its Fourier coefficients (physical units, [`Layout`] order).
    pub coefficients: Vec<f64>,
    /// The largest first-harmonic amplitude over the coordinates (zero where the
    /// curve ends on a Hopf curve, at a Bautin point).
    pub amplitude: f64,
    /// The tangent's components along `first` and `second`; both vanish at a cusp
    /// of the curve's projection on the plane.
    pub turning: [f64; 2],
}

/// The test functions of the codimension-two points at a fold-of-cycles curve
/// point; each changes sign (or vanishes) at the point named.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleFoldTests {
    /// The fold's quadratic normal-form coefficient `w^T G_yy[v, v]`, with `v`,
    /// `w` the right and left null vectors of `G_y` normalized by the borders
    /// (`c^T v = 1`, `b^T w = 1`, continuous along the curve): it changes sign
    /// at a cusp, where two fold curves meet (the branch's S-shape unfolds).
    pub cusp: f64,
    /// The largest first-harmonic amplitude: goes to zero where the curve ends on
    /// a Hopf curve (a Bautin point).
    pub amplitude: f64,
}

/// The relative step of the second difference along the null vector `v` in
/// [`CycleFoldCurve::tests`]: a second difference's truncation error `~h^2`
/// and rounding error `~eps / h^2` balance near `eps^(1/4)`.
const SECOND_DIFFERENCE_STEP: f64 = 1e-4;

impl<'a, F: TwoParameterFamily + ?Sized> CycleFoldCurve<'a, F> {
    /// The problem through the fold cycle `fold` (located on a branch in `first` at
    /// `second`, with `harmonics` harmonics and amplitude `scale`), its starting
    /// unknowns and parameter.
    pub fn start(
        family: &'a F,
        fold: &CyclePoint,
        second: f64,
        harmonics: usize,
        scale: f64,
    ) -> Result<(Self, Vec<f64>, f64), Codim2Error> {
        let sys = family.system(fold.lambda, second)?;
        let hb = HarmonicBalance::new(sys.dofs(), harmonics, sys.degree(), scale);
        let m = hb.layout().len();
        let mut x: Vec<f64> = fold.coefficients.iter().map(|c| c / scale).collect();
        x.extend([fold.omega, second]);
        // Borders from generic ones: one bordered solve each way gives the null
        // vectors of G_y to the accuracy of the located fold.
        let generic: Vec<f64> = (0..=m).map(|k| 1.0 + 0.1 * k as f64).collect();
        let mut curve = Self {
            family,
            hb,
            right_border: generic.clone(),
            left_border: generic,
            lu: DenseLu::new(m + 2),
            jq: Mat::zeros(m, m),
            jw: vec![0.0; m],
        };
        let mut r = vec![0.0; m + 2];
        curve
            .fill(&x, fold.lambda, &mut r)
            .map_err(Codim2Error::Start)?;
        let right = curve.bordered_solve(false).map_err(Codim2Error::Start)?;
        let left = curve.bordered_solve(true).map_err(Codim2Error::Start)?;
        curve.left_border = unit(&right[..=m]);
        curve.right_border = unit(&left[..=m]);
        Ok((curve, x, fold.lambda))
    }

    /// The direction (length `m + 3`) that makes [`crate::arclength::Tracker::start`]
    /// correct at fixed `second` and head towards growing (`up`) or falling `second`.
    pub fn direction(&self, up: bool) -> Vec<f64> {
        let m = self.hb.layout().len();
        second_parameter_direction(m + 3, m + 1, up)
    }

    /// The curve point of a tracker point.
    pub fn point(&self, p: &Point) -> CycleFoldPoint {
        let layout = self.hb.layout();
        let (m, scale) = (layout.len(), self.hb.scale());
        let coefficients: Vec<f64> = p.x[..m].iter().map(|c| c * scale).collect();
        CycleFoldPoint {
            first: p.lambda,
            second: p.x[m + 1],
            omega: p.x[m],
            amplitude: first_harmonic(layout, &coefficients),
            coefficients,
            turning: [p.tangent[m + 2], p.tangent[m + 1]],
        }
    }

    /// The test functions of the codimension-two points at `point` (see
    /// [`CycleFoldTests`]). `G_yy[v, v]` is the central second difference of `G`
    /// along `v`; the phase condition is linear and drops out.
    pub fn tests(&mut self, point: &CycleFoldPoint) -> Result<CycleFoldTests, Codim2Error> {
        let m = self.hb.layout().len();
        let scale = self.hb.scale();
        let mut x: Vec<f64> = point.coefficients.iter().map(|c| c / scale).collect();
        x.extend([point.omega, point.second]);
        let mut r = vec![0.0; m + 2];
        self.fill(&x, point.first, &mut r)
            .map_err(Codim2Error::Tests)?;
        let v = self.bordered_solve(false).map_err(Codim2Error::Tests)?;
        let w = self.bordered_solve(true).map_err(Codim2Error::Tests)?;
        let norm = v[..=m].iter().map(|a| a * a).sum::<f64>().sqrt();
        let h = SECOND_DIFFERENCE_STEP / norm;
        let center = r[..m].to_vec();
        let mut second = vec![0.0; m];
        for sign in [1.0, -1.0] {
            let shifted: Vec<f64> = x
                .iter()
                .enumerate()
                .map(|(i, xi)| if i <= m { xi + sign * h * v[i] } else { *xi })
                .collect();
            self.fill(&shifted, point.first, &mut r)
                .map_err(Codim2Error::Tests)?;
            for (s, ri) in second.iter_mut().zip(&r) {
                *s += ri;
            }
        }
        let cusp = (0..m)
            .map(|i| w[i] * (second[i] - 2.0 * center[i]) / (h * h))
            .sum();
        Ok(CycleFoldTests {
            cusp,
            amplitude: point.amplitude,
        })
    }

    /// `G` at `(x, first)` into `r[..=m]`; leaves the HB Jacobian in `jq`, `jw`.
    fn fill(&mut self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let m = self.hb.layout().len();
        let sys = self.family.system(first, x[m + 1])?;
        self.hb.residual_and_jacobian(
            &sys,
            &x[..m],
            x[m],
            &mut r[..m],
            self.jq.as_mut(),
            &mut self.jw,
        );
        r[m] = x[self.hb.layout().index(0, 1, Part::Sin)];
        Ok(())
    }

    /// Entry `(i, j)` of the bordered matrix `[[G_y, b], [c^T, 0]]` from the last
    /// [`Self::fill`].
    fn entry(&self, i: usize, j: usize) -> f64 {
        let m = self.hb.layout().len();
        let phase = self.hb.layout().index(0, 1, Part::Sin);
        match (i, j) {
            (i, j) if i < m && j < m => self.jq[(i, j)],
            (i, j) if i < m && j == m => self.jw[i],
            (i, j) if i == m && j <= m => f64::from(u8::from(j == phase)),
            (i, j) if j == m + 1 && i <= m => self.right_border[i],
            (i, j) if i == m + 1 && j <= m => self.left_border[j],
            _ => 0.0,
        }
    }

    /// `(v, g)` solving the bordered system (or its transpose) at the last fill.
    fn bordered_solve(&mut self, transpose: bool) -> Result<Vec<f64>, ProblemError> {
        let n = self.hb.layout().len() + 2;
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

/// The largest first-harmonic amplitude `sqrt(a_1^2 + b_1^2)` over the coordinates.
fn first_harmonic(layout: Layout, coefficients: &[f64]) -> f64 {
    (0..layout.dofs)
        .map(|i| {
            let a = coefficients[layout.index(i, 1, Part::Cos)];
            let b = coefficients[layout.index(i, 1, Part::Sin)];
            a.hypot(b)
        })
        .fold(0.0, f64::max)
}

/// The exact residual; its derivatives by central differences (`g` is a
/// bordered solve, whose derivative would need second derivatives of the HB).
impl<F: TwoParameterFamily + ?Sized> Differenced for CycleFoldCurve<'_, F> {
    fn dim(&self) -> usize {
        self.hb.layout().len() + 2
    }

    fn residual(&mut self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let m = self.hb.layout().len();
        self.fill(x, first, r)?;
        r[m + 1] = self.bordered_solve(false)?[m + 1];
        Ok(())
    }
}
