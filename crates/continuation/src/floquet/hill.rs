//! Hill's method: Floquet exponents from the harmonic-balance Jacobian, without
//! time integration.
//!
//! A perturbation `e^(s t) p(t)` of the periodic solution, `p` with the same
//! harmonics, turns the linearized equation into the quadratic eigenproblem
//! `(J + s (C + 2 M D) + s^2 M) p = 0`, where `J` is the HB Jacobian (the operator
//! `p -> M p'' + C p' + K_t(t) p` in Fourier coefficients) and `D` differentiates a
//! Fourier series. Of its `2 N (2n+1)` exponents only `2 N` are physical (the others
//! are copies shifted by `i k w`). Each physical exponent has exactly one copy in
//! the fundamental strip `-w/2 < Im s <= w/2`, and the copies nearest the strip
//! are the ones the truncation resolves best, so the `2 N` exponents of the strip
//! are taken (the imaginary-part criterion of Lazarus and Thomas, 2010). Only the
//! eigenvalues are computed: no eigenvector and no eigenvector weight is needed.
//! The strip is shifted up by a small fraction of `w`, so that the two copies
//! `a +- i w/2` of a real negative multiplier (whose imaginary parts tie in
//! modulus) give one exponent, not two.

use faer::c64 as Complex64;
use faer::{Mat, MatRef};

use crate::hb::Layout;
use crate::polynomial::PolynomialSystem;

/// How far the fundamental strip is shifted up, as a fraction of `w`: more than
/// the truncation's error in the imaginary part of a real negative multiplier's
/// exponent, less than the distance of a complex pair near `-1` from it.
const STRIP_SHIFT: f64 = 1e-6;

/// Why Hill's eigenproblem could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HillError {
    /// The mass matrix is singular.
    #[error("singular mass matrix")]
    SingularMass,
    /// The eigenvalue solver failed.
    #[error("the eigenvalue solver did not converge")]
    Eigen,
}

/// The `2 N` physical Floquet multipliers `exp(s T)` of the solution whose HB
/// Jacobian (in the coefficients, scaled or not: the scaling cancels) is `jq`.
pub fn hill_multipliers(
    sys: &PolynomialSystem,
    layout: Layout,
    jq: MatRef<'_, f64>,
    omega: f64,
) -> Result<Vec<Complex64>, HillError> {
    let (n, b, m) = (layout.dofs, layout.block(), layout.len());
    let minv = sys.inverse_mass().ok_or(HillError::SingularMass)?;
    // Companion form [[0, I], [-M^-1 J, -M^-1 (C + 2 M D)]] acting on (p, s p).
    let mut a = Mat::<f64>::zeros(2 * m, 2 * m);
    for r in 0..m {
        a[(r, m + r)] = 1.0;
    }
    // M^-1 applied block-wise (same for every harmonic position).
    for i in 0..n {
        for h in 0..b {
            let row = m + i * b + h;
            for col in 0..m {
                let v: f64 = (0..n).map(|l| minv[(i, l)] * jq[(l * b + h, col)]).sum();
                a[(row, col)] = -v;
            }
            for l in 0..n {
                // -M^-1 C on the same harmonic position
                let c: f64 = (0..n).map(|k| minv[(i, k)] * sys.damping()[(k, l)]).sum();
                a[(row, m + l * b + h)] -= c;
            }
            // -M^-1 (2 M D) = -2 D on dof i
            if h > 0 {
                let k = Layout::harmonic_of(h) as f64 * omega;
                if h % 2 == 1 {
                    // cos row: derivative's cos coefficient is k w b_k
                    a[(row, m + i * b + h + 1)] -= 2.0 * k;
                } else {
                    a[(row, m + i * b + h - 1)] += 2.0 * k;
                }
            }
        }
    }
    let mut exponents = a.eigenvalues().map_err(|_| HillError::Eigen)?;
    // By distance from the centre of the strip (-w/2 + delta, w/2 + delta].
    let shift = STRIP_SHIFT * omega;
    exponents.sort_by(|x, y| (x.im - shift).abs().total_cmp(&(y.im - shift).abs()));
    let period = 2.0 * std::f64::consts::PI / omega;
    Ok(exponents
        .into_iter()
        .take(2 * n)
        .map(|s| (s * period).exp())
        .collect())
}
