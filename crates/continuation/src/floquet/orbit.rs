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
//! degree `d`); its Fourier coefficients are computed once per orbit. DOP853 in
//! equal steps of the phase takes it at the stage phases from one matrix
//! product with a table of harmonics (`stages`); Gauss–Legendre collocation
//! sums the series at its own nodes.

use std::f64::consts::PI;

use faer::{c64, Mat, MatRef};

use super::memo::FloquetMemo;
use crate::arclength::ProblemError;
use crate::hb::HarmonicBalance;
use crate::integrate::{Dop853, GaussLegendre, IntegrateError, LinearSecondOrder};
use crate::polynomial::PolynomialSystem;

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
        })
    }

    /// The series as a matrix: row `h` of the basis (1, cos, sin, cos 2, ...),
    /// column `i * N + j` of `M^-1 K_t`.
    fn series(&self) -> MatRef<'_, f64> {
        let nn = self.dofs * self.dofs;
        MatRef::from_row_major_slice(&self.series, self.series.len() / nn, nn)
    }
}

impl LinearSecondOrder for AlongOrbit {
    fn dofs(&self) -> usize {
        self.dofs
    }

    fn damping(&self) -> &[f64] {
        &self.minv_c
    }

    /// `M^-1 K_t(t)`: the series summed harmonic by harmonic in order, `cos k wt`
    /// and `sin k wt` from `cos wt`, `sin wt` by the angle-addition recurrence.
    fn stiffness(&self, t: f64, out: &mut [f64]) {
        let nn = self.dofs * self.dofs;
        let (constant, harmonics) = self.series.split_at(nn);
        out.copy_from_slice(constant);
        let (s1, c1) = (self.omega * t).sin_cos();
        let (mut s, mut c) = (s1, c1);
        for pair in harmonics.chunks_exact(2 * nn) {
            let (cos_k, sin_k) = pair.split_at(nn);
            for ((o, &a), &b) in out.iter_mut().zip(cos_k).zip(sin_k) {
                *o += c * a;
                *o += s * b;
            }
            (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
        }
    }
}

/// The Floquet multipliers of the HB solution `q` (scaled coefficients of `hb`)
/// with fundamental frequency `omega`, over its period `2 pi / omega`, by the
/// fixed-step Gauss–Legendre collocation `solver` of the variational equation
/// (in physical time; the default monodromy integrates the same equation in
/// the phase). `steps` is the step count to start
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
/// with fundamental frequency `omega`, over its period, by DOP853 (`solver`'s
/// tolerances) in equal steps of the phase: as many as every step's error
/// estimate needs to meet the tolerances (`stages::EqualSteps::monodromy`), the count
/// and the table of stage harmonics carried in `memo` from point to point.
///
/// Equal steps rather than the adaptive control: the count carries over from
/// point to point along a branch, and with it the stage phases and the table.
/// The adaptive run takes about as many evaluations (its start ramps up from a
/// small step, and it rejects one step in seven) but each costs a sine, a
/// cosine and the series summed.
pub(crate) fn orbit_multipliers(
    sys: &PolynomialSystem,
    hb: &HarmonicBalance,
    q: &[f64],
    omega: f64,
    solver: Dop853,
    memo: &mut FloquetMemo,
) -> Result<Vec<c64>, ProblemError> {
    let along = AlongOrbit::new(sys, hb, q, omega)?;
    let n = 2 * sys.dofs();
    let phi = memo
        .equal
        .monodromy(along.series(), &along.minv_c, omega, solver)?;
    let matrix = Mat::from_fn(n, n, |i, j| phi[i * n + j]);
    matrix.eigenvalues().map_err(|_| ProblemError::Eigen)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polynomial::Monomial;

    /// A 2-DOF system with a non-diagonal mass and cubic terms coupling both
    /// coordinates, and an orbit of three harmonics.
    fn orbit() -> (PolynomialSystem, HarmonicBalance, Vec<f64>) {
        let cubic = |equation, coefficient, powers: [u8; 2]| Monomial {
            equation,
            coefficient,
            powers: powers.to_vec(),
        };
        let sys = PolynomialSystem::new(
            faer::mat![[1.0, 0.2], [0.2, 0.5]],
            faer::mat![[0.1, 0.02], [0.02, 0.05]],
            faer::mat![[2.0, 0.3], [-0.4, 1.0]],
            vec![
                cubic(0, 1.3, [3, 0]),
                cubic(0, 0.4, [1, 2]),
                cubic(1, -0.7, [2, 1]),
            ],
            vec![0.0, 0.0],
            vec![0.0, 0.0],
            0.0,
        )
        .unwrap();
        let hb = HarmonicBalance::new(2, 3, 3, 1.0);
        let q = (0..hb.layout().len())
            .map(|k| 0.3 * (k as f64 * 1.37).sin())
            .collect();
        (sys, hb, q)
    }

    #[test]
    fn equal_steps_give_the_collocated_monodromy_and_carry_their_count() {
        // Independent: Gauss–Legendre collocation of the same variational
        // equation (implicit, its step count chosen by step doubling), tight.
        let (sys, hb, q) = orbit();
        let omega = 1.3;
        let solver = Dop853 {
            rtol: 1e-10,
            atol: 1e-12,
            ..Dop853::default()
        };
        let mut memo = FloquetMemo::default();
        let values = orbit_multipliers(&sys, &hb, &q, omega, solver, &mut memo).unwrap();
        let first = memo.equal.steps();
        assert!(first > 0);
        let tight = GaussLegendre {
            tolerance: 1e-13,
            ..GaussLegendre::default()
        };
        let reference = collocated_multipliers(&sys, &hb, &q, omega, tight, &mut 0).unwrap();
        let by_real = |mut v: Vec<c64>| {
            v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
            v
        };
        for (a, b) in by_real(values).iter().zip(&by_real(reference.clone())) {
            assert!((a - b).norm() < 1e-8, "{a} vs {b}");
        }
        // Started from too few steps, it starts again with as many as the
        // tolerance needs, and gives the same multipliers.
        memo.equal.start_from(3);
        let again = orbit_multipliers(&sys, &hb, &q, omega, solver, &mut memo).unwrap();
        let steps = memo.equal.steps();
        assert!(steps >= first * 9 / 10, "{steps} vs {first}");
        for (a, b) in by_real(again).iter().zip(&by_real(reference)) {
            assert!((a - b).norm() < 1e-8, "{a} vs {b}");
        }
    }
}
