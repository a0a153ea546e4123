//! Curves of Hopf points in two parameters, by the standard extended system
//! (Kuznetsov 3rd ed., section 10.2.1) written in the second-order form of the
//! model: with the rest point `u`, the displacement part `phi` of the critical
//! eigenvector and the frequency `w`,
//!
//! ```text
//! K u + N(u) - f0                   = 0   (N equations: a rest point)
//! (K_t(u) - w^2 M + i w C) phi      = 0   (2N: A q = i w q with q = (phi, i w phi))
//! <c, phi> - 1                      = 0   (2: normalization, c fixed)
//! ```
//!
//! in the `3N + 2` unknowns `(u / scale, Re phi, Im phi, w, second)` and the tracked
//! parameter `first`. The curve may turn in either parameter; the tangent
//! components of `first` and `second` are the test functions of those turns.

use faer::c64;

use super::lyapunov::{first_lyapunov_coefficient, FirstLyapunov};
use super::numeric::{second_parameter_direction, Differenced};
use super::{Codim2Error, TwoParameterFamily};
use crate::arclength::{Point, ProblemError};
use crate::equilibrium::HopfPoint;
use crate::polynomial::PolynomialSystem;

/// The extended system of a Hopf curve as an arclength
/// [`crate::arclength::Problem`].
pub struct HopfCurve<'a, F: TwoParameterFamily + ?Sized> {
    family: &'a F,
    dofs: usize,
    scale: f64,
    /// The normalization vector `c` (`<c, phi> = 1`).
    reference: Vec<c64>,
}

/// One point of a Hopf curve in physical terms.
#[derive(Debug, Clone, PartialEq)]
pub struct HopfCurvePoint {
    /// The tracked parameter.
    pub first: f64,
    /// The second parameter.
    pub second: f64,
    /// The rest point (physical coordinates).
    pub rest: Vec<f64>,
    /// The Hopf frequency.
    pub omega: f64,
    /// The displacement part of the critical eigenvector (normalized by `<c, phi> = 1`).
    pub phi: Vec<c64>,
    /// The tangent's components along `first` and `second` (zero at a turning
    /// point in that parameter).
    pub turning: [f64; 2],
}

/// The test functions of the codimension-two points at a Hopf curve point; each
/// changes sign (or vanishes) at the point named.
#[derive(Debug, Clone, PartialEq)]
pub struct HopfCurveTests {
    /// The normal form there; `l1` changes sign at a generalized Hopf (Bautin) point.
    pub lyapunov: FirstLyapunov,
    /// `w`: goes to zero at a Bogdanov-Takens point (the pair merges at zero).
    pub bogdanov_takens: f64,
    /// `det K_t(u)`: a real eigenvalue through zero beside the pair, a zero-Hopf
    /// point (also zero at a Bogdanov-Takens point).
    pub zero_hopf: f64,
}

impl<'a, F: TwoParameterFamily + ?Sized> HopfCurve<'a, F> {
    /// The problem through the Hopf point `hopf`, located on a branch in `first`
    /// at `second`, and its starting unknowns and parameter. `scale` is the size of
    /// a typical displacement (the unknowns are `u / scale`).
    pub fn start(
        family: &'a F,
        hopf: &HopfPoint,
        second: f64,
        scale: f64,
    ) -> (Self, Vec<f64>, f64) {
        let n = hopf.x.len();
        let phi = &hopf.eigenvector[..n];
        let length: f64 = phi.iter().map(|z| z.norm_sqr()).sum();
        let reference: Vec<c64> = phi.iter().map(|z| z / length).collect();
        let mut x: Vec<f64> = hopf.x.iter().map(|u| u / scale).collect();
        x.extend(phi.iter().map(|z| z.re));
        x.extend(phi.iter().map(|z| z.im));
        x.extend([hopf.omega, second]);
        let problem = Self {
            family,
            dofs: n,
            scale,
            reference,
        };
        (problem, x, hopf.lambda)
    }

    /// The direction (length `3N + 3`) that makes [`crate::arclength::Tracker::start`]
    /// correct at fixed `second` and head towards growing (`up`) or falling `second`.
    pub fn direction(&self, up: bool) -> Vec<f64> {
        second_parameter_direction(3 * self.dofs + 3, 3 * self.dofs + 1, up)
    }

    /// The curve point of a tracker point.
    pub fn point(&self, p: &Point) -> HopfCurvePoint {
        let n = self.dofs;
        HopfCurvePoint {
            first: p.lambda,
            second: p.x[3 * n + 1],
            rest: p.x[..n].iter().map(|u| u * self.scale).collect(),
            omega: p.x[3 * n],
            phi: (0..n)
                .map(|i| c64::new(p.x[n + i], p.x[2 * n + i]))
                .collect(),
            turning: [p.tangent[3 * n + 2], p.tangent[3 * n + 1]],
        }
    }

    /// The test functions of the codimension-two points at `point`.
    pub fn tests(&self, point: &HopfCurvePoint) -> Result<HopfCurveTests, Codim2Error> {
        let sys = self.family.system(point.first, point.second)?;
        let n = self.dofs;
        let mut kt = vec![0.0; n * n];
        sys.tangent_stiffness(&point.rest, &mut kt);
        let zero_hopf = faer::MatRef::from_row_major_slice(&kt, n, n).determinant();
        Ok(HopfCurveTests {
            lyapunov: first_lyapunov_coefficient(&sys, &point.rest)?,
            bogdanov_takens: point.omega,
            zero_hopf,
        })
    }

    fn system(&self, first: f64, second: f64) -> Result<PolynomialSystem, ProblemError> {
        Ok(self.family.system(first, second)?)
    }

    /// The residual at `(x, first)` into `r`.
    fn evaluate(&self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let n = self.dofs;
        let sys = self.system(first, x[3 * n + 1])?;
        let u: Vec<f64> = x[..n].iter().map(|v| v * self.scale).collect();
        sys.static_residual(&u, &mut r[..n]);
        r[..n].iter_mut().for_each(|v| *v /= self.scale);
        let mut kt = vec![0.0; n * n];
        sys.tangent_stiffness(&u, &mut kt);
        let w = x[3 * n];
        let (pr, pi) = (&x[n..2 * n], &x[2 * n..3 * n]);
        for i in 0..n {
            let (mut re, mut im) = (0.0, 0.0);
            for j in 0..n {
                let real = kt[i * n + j] - w * w * sys.mass()[(i, j)];
                let imag = w * sys.damping()[(i, j)];
                re += real * pr[j] - imag * pi[j];
                im += real * pi[j] + imag * pr[j];
            }
            r[n + i] = re;
            r[2 * n + i] = im;
        }
        let phi: Vec<c64> = (0..n).map(|i| c64::new(pr[i], pi[i])).collect();
        let normal: c64 = self
            .reference
            .iter()
            .zip(&phi)
            .map(|(c, p)| c.conj() * p)
            .sum();
        r[3 * n] = normal.re - 1.0;
        r[3 * n + 1] = normal.im;
        Ok(())
    }
}

/// The exact residual; its derivatives by central differences (the model is
/// rebuilt at every parameter value, so there is no closed form to use).
impl<F: TwoParameterFamily + ?Sized> Differenced for HopfCurve<'_, F> {
    fn dim(&self) -> usize {
        3 * self.dofs + 2
    }

    fn residual(&mut self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        self.evaluate(x, first, r)
    }
}
