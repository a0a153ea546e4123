//! Linear stability of the fixed point (Section 3): the linearization of (32) at
//! u = 0, its characteristic polynomial (40)-(41), the four eigenvalues,
//! Routh-Hurwitz (43) and the classification of the loss of stability.

use nalgebra::{Complex, Matrix2, Matrix4};

use crate::damping::modal_damping2;
use crate::error::ModelError;
use crate::fixed_point::FixedPoint;
use crate::params::NormalizedParams;
use crate::stiffness;

/// How the fixed point behaves to first order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stability {
    /// All eigenvalues in the open left half plane.
    Stable,
    /// A complex pair in the right half plane: flutter, born at a Hopf point.
    Flutter,
    /// A real eigenvalue > 0: static (divergence) instability, born at a0 = 0.
    Static,
}

impl Stability {
    /// Whether the fixed point is asymptotically stable.
    pub fn is_stable(self) -> bool {
        self == Stability::Stable
    }
}

/// The linearized 2-DOF system at the fixed point: M u'' + C u' + K u = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearization {
    /// The fixed point it is taken at.
    pub fixed_point: FixedPoint,
    /// M = diag(m1, m2).
    pub mass: Matrix2<f64>,
    /// K_el, the contact-layer stiffness (55).
    pub elastic: Matrix2<f64>,
    /// K = K_el + K_in with entries k11..k22 of (42).
    pub stiffness: Matrix2<f64>,
    /// The modal damping matrix of the Appendix.
    pub damping: Matrix2<f64>,
}

impl Linearization {
    /// Solves the fixed point (checked unique) and linearizes there.
    pub fn at(p: &NormalizedParams) -> Result<Self, ModelError> {
        p.validate()?;
        Self::around(p, FixedPoint::solve(p)?)
    }

    /// Linearizes at a fixed point already solved for `p`.
    pub fn around(p: &NormalizedParams, fixed_point: FixedPoint) -> Result<Self, ModelError> {
        let mass = Matrix2::new(p.m1, 0.0, 0.0, p.m2);
        let elastic = stiffness::elastic(p, fixed_point.z);
        Ok(Self {
            fixed_point,
            mass,
            elastic,
            stiffness: elastic + stiffness::cutting(p),
            damping: modal_damping2(&mass, &elastic, p.zeta)?,
        })
    }

    /// The coefficients `[a0, a1, a2, a3]` of
    /// `lambda^4 + a3 lambda^3 + a2 lambda^2 + a1 lambda + a0` (41).
    pub fn characteristic(&self) -> [f64; 4] {
        let (k, c) = (&self.stiffness, &self.damping);
        let (m1, m2) = (self.mass[(0, 0)], self.mass[(1, 1)]);
        let mm = m1 * m2;
        [
            (k[(0, 0)] * k[(1, 1)] - k[(0, 1)] * k[(1, 0)]) / mm,
            (k[(0, 0)] * c[(1, 1)] + k[(1, 1)] * c[(0, 0)]
                - k[(0, 1)] * c[(1, 0)]
                - k[(1, 0)] * c[(0, 1)])
                / mm,
            k[(0, 0)] / m1 + k[(1, 1)] / m2 + (c[(0, 0)] * c[(1, 1)] - c[(0, 1)] * c[(1, 0)]) / mm,
            c[(0, 0)] / m1 + c[(1, 1)] / m2,
        ]
    }

    /// Routh-Hurwitz (43): all `a_i > 0` and `a1 a2 a3 - a0 a3^2 - a1^2 > 0`.
    pub fn routh_hurwitz(&self) -> bool {
        let [a0, a1, a2, a3] = self.characteristic();
        a0 > 0.0 && a1 > 0.0 && a2 > 0.0 && a3 > 0.0 && a1 * a2 * a3 - a0 * a3 * a3 - a1 * a1 > 0.0
    }

    /// The first-order state matrix `[[0, I], [-M^-1 K, -M^-1 C]]`.
    pub fn state_matrix(&self) -> Matrix4<f64> {
        let minv = self.mass.try_inverse().expect("positive masses");
        let (mk, mc) = (-minv * self.stiffness, -minv * self.damping);
        let mut a = Matrix4::zeros();
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        a.fixed_view_mut::<2, 2>(2, 0).copy_from(&mk);
        a.fixed_view_mut::<2, 2>(2, 2).copy_from(&mc);
        a
    }

    /// The four eigenvalues of the state matrix, sorted by decreasing real part.
    pub fn eigenvalues(&self) -> [Complex<f64>; 4] {
        let ev = self.state_matrix().complex_eigenvalues();
        let mut out = [ev[0], ev[1], ev[2], ev[3]];
        out.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
        out
    }

    /// The eigenvalue of largest real part (the critical one).
    pub fn critical(&self) -> Complex<f64> {
        self.eigenvalues()[0]
    }

    /// Stable, flutter (complex pair with Re > 0) or static (real root > 0).
    pub fn classify(&self) -> Stability {
        let ev = self.eigenvalues();
        let scale = ev.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let unstable = ev.iter().filter(|l| l.re > 0.0);
        let mut flutter = false;
        for l in unstable {
            if l.im.abs() <= 1e-9 * scale {
                return Stability::Static;
            }
            flutter = true;
        }
        if flutter {
            Stability::Flutter
        } else {
            Stability::Stable
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(xc: f64, yc: f64) -> Linearization {
        Linearization::at(&NormalizedParams::reference().with_tool(xc, yc)).unwrap()
    }

    #[test]
    fn damping_gives_zeta_on_both_modes() {
        let lin = at(-1.5, 2.0);
        let c = lin.damping;
        assert!((c - c.transpose()).norm() == 0.0);
        assert!(c.cholesky().is_some());
        // Modal coordinates of (K_el, M), computed here from the generalized
        // eigenproblem's closed form for 2x2 matrices.
        let (m1, m2) = (lin.mass[(0, 0)], lin.mass[(1, 1)]);
        let k = lin.elastic;
        let tr = k[(0, 0)] / m1 + k[(1, 1)] / m2;
        let det = (k[(0, 0)] * k[(1, 1)] - k[(0, 1)] * k[(1, 0)]) / (m1 * m2);
        for w2 in [
            tr / 2.0 + (tr * tr / 4.0 - det).sqrt(),
            tr / 2.0 - (tr * tr / 4.0 - det).sqrt(),
        ] {
            // mode shape phi with (K - w^2 M) phi = 0
            let phi = nalgebra::Vector2::new(k[(0, 1)], w2 * m1 - k[(0, 0)]);
            let mass = (phi.transpose() * lin.mass * phi)[0];
            let damp = (phi.transpose() * c * phi)[0];
            let ratio = damp / (2.0 * w2.sqrt() * mass);
            assert!((ratio - 0.05).abs() < 1e-12, "{ratio}");
        }
    }

    #[test]
    fn routh_hurwitz_agrees_with_eigenvalues_on_a_dense_grid() {
        let mut unstable = 0;
        for i in 0..121 {
            for j in 0..41 {
                let xc = -3.0 + 0.025 * f64::from(i);
                let yc = 0.0 + 0.1 * f64::from(j);
                let lin = at(xc, yc);
                let by_eigen = lin.eigenvalues().iter().all(|l| l.re < 0.0);
                if by_eigen != lin.routh_hurwitz() {
                    // Only allowed at the boundary itself.
                    assert!(lin.critical().re.abs() < 1e-9, "xc {xc} yc {yc}");
                }
                if !by_eigen {
                    unstable += 1;
                }
            }
        }
        assert!(unstable > 10, "the grid must cross the unstable region");
    }

    #[test]
    fn characteristic_polynomial_roots_are_the_eigenvalues() {
        let lin = at(-1.5, 2.0);
        let [a0, a1, a2, a3] = lin.characteristic();
        let mut roots = crate::roots::roots(&[a0, a1, a2, a3, 1.0]);
        roots.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
        for (r, l) in roots.iter().zip(lin.eigenvalues()) {
            assert!((r - l).norm() < 1e-9 * l.norm(), "{r} {l}");
        }
    }

    #[test]
    fn reference_set_along_xc_at_yc_2() {
        // docs/model.md section 7: unstable on one interval of xc, stable at -1.7.
        assert_eq!(at(-1.7, 2.0).classify(), Stability::Stable);
        let states: Vec<bool> = (0..=400)
            .map(|i| at(-2.0 + 0.005 * f64::from(i), 2.0).classify().is_stable())
            .collect();
        let switches = states.windows(2).filter(|w| w[0] != w[1]).count();
        assert_eq!(switches, 2, "one unstable interval");
        assert_eq!(at(-1.5, 2.0).classify(), Stability::Flutter);
    }
}
