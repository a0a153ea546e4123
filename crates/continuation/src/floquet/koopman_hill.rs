//! The Koopman-Hill projection: the monodromy matrix of a periodic solution from
//! its Hill matrix by one matrix exponential's action, without time integration and
//! without sorting eigenvectors (Bayer and Leine, "Sorting-free Hill-based
//! stability analysis of periodic solutions through Koopman analysis", Nonlinear
//! Dyn. 111, 2023; the real-valued form of Bayer et al., Int. J. Non-Linear Mech.
//! 167, 2024; the error bound of Bayer and Leine, 2025).
//!
//! The variational equation along the HB orbit, `y' = A(t) y` with
//! `A = [[0, I], [-M^-1 K_t(t), -M^-1 C]]` (the same as the monodromy path's), is
//! written for `y = e^(s t) p(t)` with `p` a truncated Fourier series of `N_H`
//! harmonics. In the coefficient layout of [`Layout`] (per degree of freedom
//! `[d, a_1, b_1, ..]`), `s p = H p` with the first-order Hill matrix
//!
//! ```text
//! H = [[ -D,                  I      ],
//!      [ -M^-1 (J - M D^2 - C D), -M^-1 C - D ]],
//! ```
//!
//! `J` the HB Jacobian (the Galerkin projection of `p -> M p'' + C p' + K_t p`)
//! and `D` the differentiation of a Fourier series. `exp(H t)` moves a
//! coefficient vector `Q(tau)` by `dQ/dt = A(tau) Q - dQ/dtau`, whose exact solution
//! is `Q(t, tau) = Phi(tau, tau - t) Q(0, tau - t)`: started from the constant
//! identity `W` (the identity in each state component's harmonic-0 coefficient),
//! it holds every transition matrix of length `t`, and the Fourier series summed
//! at `tau` (`C(tau)`) gives `Phi(tau, tau - t)`. Truncated,
//!
//! ```text
//! Phi(T) ~ C(0) exp(H T) W,
//! ```
//!
//! with an error that decays exponentially in `N_H` but grows like `exp(4 a T)`
//! (Bayer and Leine 2025). So the period is cut into `s >= ||H T||_1` parts:
//! one thin exponential action `Z = exp(H T / s) W` (a Taylor series, the part's
//! norm being at most 1) gives every part, `Phi(tau_j, tau_j - T/s) = C(tau_j) Z`
//! at `tau_j = j T / s`, and `Phi(T)` is their product. With `s = 1` this is the
//! paper's projection. The multipliers are the eigenvalues of the `2N x 2N`
//! matrix `Phi(T)`: no physical subset of Hill's `2N (2 N_H + 1)` exponents has
//! to be chosen.
//!
//! `K_t` along a cubic HB orbit of `n` harmonics has `2n` harmonics, so the
//! projection of the orbit's own Jacobian (`N_H = n`) leaves out part of the
//! linearization; with `N_H = 2n` the Hill matrix is the exact Galerkin matrix
//! of the linear periodic system the monodromy path integrates, and the two
//! agree to the truncation error (docs/floquet.md has the convergence tables).
//! The multipliers then carry the HB error in the trivial one, as the
//! monodromy's do.

use std::f64::consts::PI;

use faer::{c64, Mat};

use super::expm::{exp_times, norm_one, product, ExpmError};
use crate::hb::{HarmonicBalance, Layout};
use crate::periodic::{repad, LayoutMismatch};
use crate::polynomial::PolynomialSystem;

/// The most sub-periods: enough for `||H T||_1` of 10^4.
const MAX_STEPS: f64 = 1e4;

/// Why the Koopman-Hill projection failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KoopmanHillError {
    /// The mass matrix is singular.
    #[error("singular mass matrix")]
    SingularMass,
    /// The exponential of the Hill matrix is not finite.
    #[error(transparent)]
    Exponential(#[from] ExpmError),
    /// The coefficients do not fit the layout of the discretization.
    #[error(transparent)]
    Layout(#[from] LayoutMismatch),
    /// The eigenvalue solver failed on the projected monodromy matrix.
    #[error("the eigenvalue solver did not converge")]
    Eigen,
}

/// One Koopman-Hill projection: the HB solution `q` (scaled coefficients of
/// `hb`) at fundamental frequency `omega`, projected with the Hill matrix of
/// `hill_harmonics` harmonics (at least those of `hb`) over at least `steps`
/// sub-periods.
pub(crate) struct Projection<'a> {
    /// The system the HB solution solves.
    pub sys: &'a PolynomialSystem,
    /// The discretization of `q`.
    pub hb: &'a HarmonicBalance,
    /// The scaled coefficients of the solution.
    pub q: &'a [f64],
    /// Its fundamental frequency.
    pub omega: f64,
    /// Harmonics of the Hill matrix.
    pub hill_harmonics: usize,
    /// The fewest sub-periods.
    pub steps: usize,
}

impl Projection<'_> {
    /// The `2 N` Floquet multipliers. The widened discretization is kept in
    /// `wide` between calls (built on the first, rebuilt only if its layout
    /// changes), as along a branch.
    pub(crate) fn multipliers(
        &self,
        wide: &mut Option<HarmonicBalance>,
    ) -> Result<Vec<c64>, KoopmanHillError> {
        self.monodromy(wide)?
            .eigenvalues()
            .map_err(|_| KoopmanHillError::Eigen)
    }

    /// The monodromy matrix `Phi(T)` (state `(u, u')`, `2N x 2N`) as the product
    /// of the projections `C(tau_j) exp(H T / s) W` over `s` sub-periods, `s` at
    /// least `steps` and at least `||H T||_1` (see the module documentation).
    fn monodromy(&self, wide: &mut Option<HarmonicBalance>) -> Result<Mat<f64>, KoopmanHillError> {
        let Projection {
            sys,
            hb,
            q,
            omega,
            hill_harmonics,
            steps,
        } = *self;
        let from = hb.layout();
        let layout = Layout {
            harmonics: hill_harmonics.max(from.harmonics),
            ..from
        };
        let fits = |w: &HarmonicBalance| {
            w.layout() == layout
                && w.scale() == hb.scale()
                && w.forcing_harmonic() == hb.forcing_harmonic()
        };
        if !wide.as_ref().is_some_and(fits) {
            *wide = Some(
                HarmonicBalance::new(layout.dofs, layout.harmonics, sys.degree(), hb.scale())
                    .with_forcing_harmonic(hb.forcing_harmonic()),
            );
        }
        let wide = wide.as_mut().expect("set above");
        let q = repad(q, from, layout)?;
        let m = layout.len();
        let (mut r, mut jq, mut jw) = (vec![0.0; m], Mat::<f64>::zeros(m, m), vec![0.0; m]);
        wide.residual_and_jacobian(sys, &q, omega, &mut r, jq.as_mut(), &mut jw);
        let period = 2.0 * PI / omega;
        let h = hill_matrix(sys, layout, &jq, omega, period)?;
        // Sub-periods short enough for the Taylor series of the exponential's action.
        let norm = norm_one(h.as_ref());
        if !norm.is_finite() {
            return Err(ExpmError::NotFinite.into());
        }
        let steps = steps.max(1).max(norm.ceil().min(MAX_STEPS) as usize);
        let h = Mat::from_fn(h.nrows(), h.ncols(), |i, j| h[(i, j)] / steps as f64);
        let (n, b) = (layout.dofs, layout.block());
        let state = 2 * n;
        // Component j of the state is p_j (j < n) or v_(j - n), at offset (j / n) m.
        let base = |j: usize| (j / n) * m + (j % n) * b;
        let w = Mat::from_fn(2 * m, state, |row, j| f64::from(row == base(j)));
        let z = exp_times(h.as_ref(), w.as_ref())?;
        let mut phi = Mat::<f64>::identity(state, state);
        let mut trig = vec![0.0; b];
        trig[0] = 1.0;
        for step in 1..=steps {
            // C(tau): the series' basis at tau, [1, cos tau, sin tau, .. sin N_H tau],
            // by the angle-addition recurrence from one sine and cosine.
            let (s1, c1) = (2.0 * PI * step as f64 / steps as f64).sin_cos();
            let (mut sin, mut cos) = (s1, c1);
            for k in 1..=layout.harmonics {
                (trig[2 * k - 1], trig[2 * k]) = (cos, sin);
                (sin, cos) = (sin * c1 + cos * s1, cos * c1 - sin * s1);
            }
            let part = Mat::from_fn(state, state, |j, c| {
                (0..b)
                    .map(|pos| trig[pos] * z[(base(j) + pos, c)])
                    .sum::<f64>()
            });
            phi = product(part.as_ref(), phi.as_ref());
        }
        if phi.col_iter().all(|c| c.iter().all(|v| v.is_finite())) {
            Ok(phi)
        } else {
            Err(ExpmError::NotFinite.into())
        }
    }
}

/// `H T` for the HB Jacobian `jq` in `layout` (see the module documentation):
/// unknowns `(p, v)`, each in `layout`.
fn hill_matrix(
    sys: &PolynomialSystem,
    layout: Layout,
    jq: &Mat<f64>,
    omega: f64,
    period: f64,
) -> Result<Mat<f64>, KoopmanHillError> {
    let (n, b, m) = (layout.dofs, layout.block(), layout.len());
    let mass = Mat::from_fn(n, n, |i, j| sys.mass()[(i, j)]);
    let damping = Mat::from_fn(n, n, |i, j| sys.damping()[(i, j)]);
    let lu = mass.partial_piv_lu();
    let minv = {
        use faer::linalg::solvers::Solve;
        lu.solve(Mat::<f64>::identity(n, n))
    };
    if minv.col_iter().any(|c| c.iter().any(|v| !v.is_finite())) {
        return Err(KoopmanHillError::SingularMass);
    }
    let minv_c = product(minv.as_ref(), damping.as_ref());
    let mut h = Mat::<f64>::zeros(2 * m, 2 * m);
    // (D x)_{2k-1} = k w x_{2k}, (D x)_{2k} = -k w x_{2k-1}: (column, value) of
    // the one non-zero of row `pos` of the block's D.
    let derivative = |pos: usize| -> Option<(usize, f64)> {
        let k = Layout::harmonic_of(pos) as f64 * omega;
        match pos {
            0 => None,
            _ if pos % 2 == 1 => Some((pos + 1, k)),
            _ => Some((pos - 1, -k)),
        }
    };
    for i in 0..n {
        for pos in 0..b {
            let row = i * b + pos;
            // p' = v - D p
            h[(row, m + row)] = 1.0;
            // v' = -M^-1 J p + D^2 p + M^-1 C D p - M^-1 C v - D v
            for col in 0..m {
                let g: f64 = (0..n).map(|l| minv[(i, l)] * jq[(l * b + pos, col)]).sum();
                h[(m + row, col)] = -g;
            }
            let k = Layout::harmonic_of(pos) as f64 * omega;
            h[(m + row, row)] -= k * k;
            for l in 0..n {
                h[(m + row, m + l * b + pos)] -= minv_c[(i, l)];
            }
            if let Some((to, d)) = derivative(pos) {
                h[(row, i * b + to)] -= d;
                h[(m + row, m + i * b + to)] -= d;
                for l in 0..n {
                    h[(m + row, l * b + to)] += minv_c[(i, l)] * d;
                }
            }
        }
    }
    Ok(Mat::from_fn(2 * m, 2 * m, |i, j| period * h[(i, j)]))
}
