//! The first Lyapunov coefficient `l1` of a Hopf point: the sign of the cubic
//! normal-form coefficient, which says whether the cycles born there are stable
//! (supercritical, `l1 < 0`) or unstable (subcritical, `l1 > 0`).
//!
//! Kuznetsov (3rd ed., eq. (3.20) and section 5.4): with `A q = i w q`,
//! `A^T p = -i w p`, `<p, q> = 1`,
//!
//! ```text
//! l1 = Re[ <p, C(q,q,qb)> - 2 <p, B(q, A^-1 B(q,qb))>
//!          + <p, B(qb, (2 i w - A)^-1 B(q,q))> ] / (2 w)
//! ```
//!
//! The value (not its sign) depends on the length of `q`; here `<q, q> = 1`, so
//! that the normal form `z' = (mu + i w) z + w l1 z |z|^2 + ...` with
//! `x = z q + conj(z q) + ...` puts the cycle at `|z|^2 = -mu / (w l1)`: the
//! first-harmonic amplitude of state component `k` is `2 |q_k| |z|`, so its
//! square grows as `-4 |q_k|^2 mu / (w l1)` with the real part `mu` of the
//! critical eigenvalue.

use faer::c64;

use super::expansion::{LocalExpansion, PolynomialExpansion};
use super::numeric::{critical_pair, eigenvector_near, inner, shifted, solve};
use super::Codim2Error;
use crate::polynomial::PolynomialSystem;

/// The normal-form data of a Hopf point.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstLyapunov {
    /// The first Lyapunov coefficient, for the normalization `<q, q> = 1`.
    pub l1: f64,
    /// The frequency `w` of the critical pair.
    pub omega: f64,
    /// The real part of the critical pair (the defining condition, ~0 at a Hopf
    /// point; the formula takes it as zero).
    pub real_part: f64,
    /// The critical eigenvector `q` (`A q = i w q`, `<q, q> = 1`).
    pub eigenvector: Vec<c64>,
}

impl FirstLyapunov {
    /// Whether the Hopf point is supercritical (stable cycles born, `l1 < 0`).
    pub fn supercritical(&self) -> bool {
        self.l1 < 0.0
    }

    /// The squared first-harmonic amplitude of state component `k` that the normal
    /// form predicts when the critical pair has real part `mu` (negative when no
    /// cycle exists on that side).
    pub fn squared_amplitude(&self, k: usize, mu: f64) -> f64 {
        -4.0 * self.eigenvector[k].norm_sqr() * mu / (self.omega * self.l1)
    }
}

/// `l1` of the first-order form of `system` at its rest point `rest` (physical
/// coordinates), from the critical pair of eigenvalues nearest the imaginary axis.
pub fn first_lyapunov_coefficient(
    system: &PolynomialSystem,
    rest: &[f64],
) -> Result<FirstLyapunov, Codim2Error> {
    lyapunov_of_expansion(&PolynomialExpansion::new(system, rest)?)
}

/// `l1` of any local expansion (see the module documentation).
pub fn lyapunov_of_expansion<E: LocalExpansion + ?Sized>(
    expansion: &E,
) -> Result<FirstLyapunov, Codim2Error> {
    let n = expansion.dim();
    let a = expansion.jacobian();
    let (lambda, q) = critical_pair(&a)?;
    let omega = lambda.im;
    let norm = inner(&q, &q).re.sqrt();
    let q: Vec<c64> = q.iter().map(|z| z / norm).collect();
    let p = eigenvector_near(&a.transpose().to_owned(), lambda.conj())?;
    let pq = inner(&p, &q);
    let p: Vec<c64> = p.iter().map(|z| z / pq.conj()).collect();
    let qb: Vec<c64> = q.iter().map(|z| z.conj()).collect();
    let zero = c64::new(0.0, 0.0);
    let (mut bqqb, mut bqq, mut cqqqb, mut t1, mut t2) = (
        vec![zero; n],
        vec![zero; n],
        vec![zero; n],
        vec![zero; n],
        vec![zero; n],
    );
    expansion.quadratic(&q, &qb, &mut bqqb);
    expansion.quadratic(&q, &q, &mut bqq);
    expansion.cubic(&q, &q, &qb, &mut cqqqb);
    let r1 = solve(&shifted(&a, zero), &bqqb, "Jacobian A")?;
    let r2 = solve(&shifted(&a, c64::new(0.0, 2.0 * omega)), &bqq, "2 i w - A")?;
    // solve gives (A - 2 i w)^-1 B(q, q); the formula has (2 i w - A)^-1.
    expansion.quadratic(&q, &r1, &mut t1);
    expansion.quadratic(&qb, &r2, &mut t2);
    let value = inner(&p, &cqqqb) - 2.0 * inner(&p, &t1) - inner(&p, &t2);
    Ok(FirstLyapunov {
        l1: value.re / (2.0 * omega),
        omega,
        real_part: lambda.re,
        eigenvector: q,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::Mat;

    /// A planar field with linear part `[[mu, -w], [w, mu]]` and cubic terms,
    /// its forms written out by hand.
    struct Planar {
        w: f64,
        /// `(x^2 + y^2) (a x - b y, a y + b x)`: the Bautin normal form
        /// `z' = i w z + (a + i b) z |z|^2` in Cartesian coordinates.
        a: f64,
        b: f64,
    }

    impl LocalExpansion for Planar {
        fn dim(&self) -> usize {
            2
        }
        fn jacobian(&self) -> Mat<f64> {
            Mat::from_fn(2, 2, |i, j| [[0.0, -self.w], [self.w, 0.0]][i][j])
        }
        fn quadratic(&self, _: &[c64], _: &[c64], out: &mut [c64]) {
            out.fill(c64::new(0.0, 0.0));
        }
        fn cubic(&self, u: &[c64], v: &[c64], s: &[c64], out: &mut [c64]) {
            // The symmetric trilinear form of g(x) = |x|^2 (a x - b y, a y + b x):
            // D3 g [u,v,s] = 2 sum over the 3 pairings of (u.v) (a s - b J s).
            let dot = |p: &[c64], q: &[c64]| p[0] * q[0] + p[1] * q[1];
            let rot = |p: &[c64]| [p[0] * self.a - p[1] * self.b, p[1] * self.a + p[0] * self.b];
            let (ru, rv, rs) = (rot(u), rot(v), rot(s));
            for k in 0..2 {
                out[k] = 2.0 * (dot(u, v) * rs[k] + dot(u, s) * rv[k] + dot(v, s) * ru[k]);
            }
        }
    }

    /// In polar form the normal form gives `r' = a r^3`, so `z` with
    /// `x = z q + conj(z q)`, `q = (1, -i)/sqrt 2`, has `|z| = r / sqrt 2` and
    /// `Re c1 = 2 a`: `l1 = 2 a / w`.
    #[test]
    fn bautin_normal_form_in_cartesian_coordinates() {
        for (w, a, b) in [(1.0, -1.0, 0.0), (2.5, 0.3, 1.7), (0.7, -0.2, -3.0)] {
            let l = lyapunov_of_expansion(&Planar { w, a, b }).unwrap();
            assert!((l.omega - w).abs() < 1e-12);
            assert!(
                (l.l1 - 2.0 * a / w).abs() < 1e-12,
                "{} vs {}",
                l.l1,
                2.0 * a / w
            );
        }
    }

    /// Van der Pol `x'' - (mu - x^2) x' + x = 0` at `mu = 0`: averaging gives the
    /// cycle `x = 2 sqrt(mu) cos t`, with `Re lambda = mu / 2`; the prediction
    /// `R^2 = -4 |q_x|^2 (mu/2) / (w l1) = 4 mu` with `|q_x|^2 = 1/2` needs
    /// `l1 = -1/4`. A quadratic term `x^2` added to `y'` (which the averaging at
    /// first order ignores) must change nothing but through the `B` terms, so the
    /// pure case is the check.
    struct VanDerPol;

    impl LocalExpansion for VanDerPol {
        fn dim(&self) -> usize {
            2
        }
        fn jacobian(&self) -> Mat<f64> {
            Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-1.0, 0.0]][i][j])
        }
        fn quadratic(&self, _: &[c64], _: &[c64], out: &mut [c64]) {
            out.fill(c64::new(0.0, 0.0));
        }
        fn cubic(&self, u: &[c64], v: &[c64], s: &[c64], out: &mut [c64]) {
            // -x^2 y: D3 [u,v,s] = -2 (u_x v_x s_y + u_x s_x v_y + v_x s_x u_y).
            out[0] = c64::new(0.0, 0.0);
            out[1] = -2.0 * (u[0] * v[0] * s[1] + u[0] * s[0] * v[1] + v[0] * s[0] * u[1]);
        }
    }

    #[test]
    fn van_der_pol_amplitude_from_averaging() {
        let l = lyapunov_of_expansion(&VanDerPol).unwrap();
        assert!((l.omega - 1.0).abs() < 1e-12);
        assert!((l.l1 + 0.25).abs() < 1e-12, "{}", l.l1);
        assert!((l.squared_amplitude(0, 0.5 * 0.01) - 0.04).abs() < 1e-12);
    }
}
