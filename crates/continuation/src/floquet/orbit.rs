//! Floquet multipliers of a harmonic-balance solution from its monodromy matrix:
//! the variational equation linearized along the HB orbit itself,
//!
//! ```text
//! Phi' = [[0, I], [-M^-1 K_t(t), -M^-1 C]] Phi,   K_t(t) = K + dN/du(u_HB(t)),
//! ```
//!
//! integrated over one period from `Phi(0) = I`. This is the Floquet analysis of
//! the approximate solution, as in the paper: for an exact cycle the trivial
//! multiplier is 1, and its distance from 1 measures the HB error (the accuracy
//! norm). Linearizing along `u_HB(t)` rather than along a trajectory integrated from
//! `u_HB(0)` keeps unstable cycles well defined.
//!
//! `K_t(t)` is itself a trigonometric polynomial (degree `(d - 1) n` for terms of
//! degree `d`); its Fourier coefficients are computed once, so an evaluation of the
//! variational field is a short cosine series and a few small matrix products.

use std::cell::RefCell;
use std::f64::consts::PI;

use faer::{c64, Mat};

use crate::arclength::ProblemError;
use crate::hb::HarmonicBalance;
use crate::integrate::{Dop853, Dop853Work, GaussLegendre, IntegrateError, LinearSecondOrder};
use crate::polynomial::PolynomialSystem;
use crate::vector_field::VectorField;

/// The variational field along an HB orbit; the state is `Phi` (`2N x 2N`,
/// row-major).
struct AlongOrbit {
    dofs: usize,
    omega: f64,
    /// `M^-1 K_t` Fourier coefficients: `[h][i * N + j]` for the constant (h = 0),
    /// then cos and sin of each harmonic (h = 2k - 1, 2k).
    series: Vec<f64>,
    /// `M^-1 C`, row-major.
    minv_c: Vec<f64>,
    /// The last evaluation time and `M^-1 K_t` there: DOP853's twelfth stage and
    /// the evaluation at the new state both sit at the step's end, so the second
    /// finds it here.
    last: RefCell<(f64, Vec<f64>)>,
}

impl AlongOrbit {
    fn new(
        sys: &PolynomialSystem,
        hb: &HarmonicBalance,
        q: &[f64],
        omega: f64,
    ) -> Result<Self, IntegrateError> {
        let n = sys.dofs();
        let minv = sys.inverse_mass().ok_or(IntegrateError::InvalidInput {
            reason: "singular mass matrix",
        })?;
        let harmonics = (sys.degree().max(2) - 1) * hb.layout().harmonics;
        let samples = 2 * harmonics + 1;
        let block = 2 * harmonics + 1;
        let mut series = vec![0.0; block * n * n];
        let (mut x, mut kt, mut trig) = (vec![0.0; 2 * n], vec![0.0; n * n], vec![0.0; block]);
        let weight = 1.0 / samples as f64;
        // The sines and cosines of the sample phases 2 pi r / samples: harmonic k
        // at sample s is the phase of residue k s (mod samples).
        let unit: Vec<(f64, f64)> = (0..samples)
            .map(|r| (2.0 * PI * r as f64 / samples as f64).sin_cos())
            .collect();
        for s in 0..samples {
            let tau = 2.0 * PI * s as f64 / samples as f64;
            hb.state_at(q, 1.0, tau, &mut x);
            sys.tangent_stiffness(&x[..n], &mut kt);
            trig[0] = weight;
            for k in 1..=harmonics {
                let (sk, ck) = unit[(k * s) % samples];
                trig[2 * k - 1] = 2.0 * ck * weight;
                trig[2 * k] = 2.0 * sk * weight;
            }
            for i in 0..n {
                for j in 0..n {
                    let v: f64 = (0..n).map(|l| minv[(i, l)] * kt[l * n + j]).sum();
                    for (h, &w) in trig.iter().enumerate() {
                        series[h * n * n + i * n + j] += v * w;
                    }
                }
            }
        }
        let minv_c = minv * sys.damping();
        Ok(Self {
            dofs: n,
            omega,
            series,
            minv_c: (0..n * n).map(|k| minv_c[(k / n, k % n)]).collect(),
            last: RefCell::new((f64::NAN, vec![0.0; n * n])),
        })
    }

    /// Writes `M^-1 K_t(t)` into `b`: the series summed harmonic by harmonic in
    /// order, `cos k wt` and `sin k wt` from `cos wt`, `sin wt` by the
    /// angle-addition recurrence (one `sin_cos` a call, no table).
    #[inline(always)]
    fn stiffness_at(&self, nn: usize, t: f64, b: &mut [f64]) {
        let (constant, harmonics) = self.series.split_at(nn);
        b.copy_from_slice(constant);
        let (s1, c1) = (self.omega * t).sin_cos();
        let (mut s, mut c) = (s1, c1);
        for pair in harmonics.chunks_exact(2 * nn) {
            let (cos_k, sin_k) = pair.split_at(nn);
            for ((out, &a), &bs) in b.iter_mut().zip(cos_k).zip(sin_k) {
                *out += c * a;
                *out += s * bs;
            }
            (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
        }
    }

    /// [`VectorField::eval`] for `n` degrees of freedom; inlined where `n` is a
    /// literal, so that the small loops over `n` and `2 n` are unrolled.
    #[inline(always)]
    fn eval_dofs(&self, n: usize, t: f64, phi: &[f64], dphi: &mut [f64]) {
        let cols = 2 * n;
        let mut last = self.last.borrow_mut();
        let (t_last, b) = &mut *last;
        let b = &mut b[..n * n];
        if t != *t_last {
            self.stiffness_at(n * n, t, b);
            *t_last = t;
        }
        let (top, bottom) = phi.split_at(n * cols);
        let (dtop, dbottom) = dphi.split_at_mut(n * cols);
        dtop.copy_from_slice(bottom);
        let rows = b.chunks_exact(n).zip(self.minv_c.chunks_exact(n));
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

impl VectorField for AlongOrbit {
    fn dim(&self) -> usize {
        4 * self.dofs * self.dofs
    }

    /// `Phi' = [[0, I], [-M^-1 K_t(t), -M^-1 C]] Phi`, specialized for the small
    /// systems (one to three degrees of freedom) this is the hot loop of.
    fn eval(&self, t: f64, phi: &[f64], dphi: &mut [f64]) {
        match self.dofs {
            1 => self.eval_dofs(1, t, phi, dphi),
            2 => self.eval_dofs(2, t, phi, dphi),
            3 => self.eval_dofs(3, t, phi, dphi),
            n => self.eval_dofs(n, t, phi, dphi),
        }
    }
}

impl LinearSecondOrder for AlongOrbit {
    fn dofs(&self) -> usize {
        self.dofs
    }

    fn damping(&self) -> &[f64] {
        &self.minv_c
    }

    fn stiffness(&self, t: f64, out: &mut [f64]) {
        self.stiffness_at(self.dofs * self.dofs, t, out);
    }
}

/// The Floquet multipliers of the HB solution `q` (scaled coefficients of `hb`)
/// with fundamental frequency `omega`, over its period `2 pi / omega`, by the
/// fixed-step Gauss–Legendre collocation `solver` of the variational equation
/// (same field as [`orbit_multipliers`]). `steps` is the step count to start
/// from, and on return the one to start the next point from (0 lets the
/// integrator choose).
pub fn collocated_multipliers(
    sys: &PolynomialSystem,
    hb: &HarmonicBalance,
    q: &[f64],
    omega: f64,
    solver: GaussLegendre,
    steps: &mut usize,
) -> Result<Vec<c64>, ProblemError> {
    let along = AlongOrbit::new(sys, hb, q, omega)?;
    let transition = solver.transition(&along, 0.0, 2.0 * PI / omega, *steps)?;
    *steps = transition.next_steps;
    let n = 2 * sys.dofs();
    let matrix = Mat::from_fn(n, n, |i, j| transition.matrix[i * n + j]);
    matrix.eigenvalues().map_err(|_| ProblemError::Eigen)
}

/// The Floquet multipliers of the HB solution `q` (scaled coefficients of `hb`)
/// with fundamental frequency `omega`, over its period `2 pi / omega`.
pub fn orbit_multipliers(
    sys: &PolynomialSystem,
    hb: &HarmonicBalance,
    q: &[f64],
    omega: f64,
    solver: Dop853,
) -> Result<Vec<c64>, ProblemError> {
    let along = AlongOrbit::new(sys, hb, q, omega)?;
    let n = 2 * sys.dofs();
    let mut phi: Vec<f64> = (0..n * n)
        .map(|k| if k / n == k % n { 1.0 } else { 0.0 })
        .collect();
    solver.integrate(
        &along,
        0.0,
        &mut phi,
        2.0 * PI / omega,
        &mut Dop853Work::new(n * n),
    )?;
    let matrix = Mat::from_fn(n, n, |i, j| phi[i * n + j]);
    matrix.eigenvalues().map_err(|_| ProblemError::Eigen)
}
