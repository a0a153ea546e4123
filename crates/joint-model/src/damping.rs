//! The modal damping matrix of the Appendix, (56)-(63): from the mass matrix and the
//! contact stiffness at the fixed point, the same damping ratio on every undamped
//! mode. Because K_el depends on the fixed point, C changes with the parameters.

use nalgebra::{DMatrix, Matrix2};
use thiserror::Error;

/// Why no modal damping matrix could be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DampingError {
    /// The mass matrix is not diagonal with positive entries.
    #[error("the mass matrix must be diagonal and positive")]
    Mass,
    /// The elastic stiffness has a non-positive eigenvalue, so a mode has no
    /// undamped frequency.
    #[error(
        "the elastic stiffness is not positive definite (smallest modal stiffness {smallest:e})"
    )]
    NotPositiveDefinite { smallest: f64 },
}

/// `C = M N Cp N^T M` with `N^T M N = I`, `N^T K_el N = diag(w_i^2)` and
/// `Cp = diag(2 zeta w_i)`, eq. (63).
///
/// `mass` must be diagonal (as M = diag(m1, m2[, m1]) is here), which makes
/// `M^-1/2 K_el M^-1/2` the symmetric problem whose eigenvectors give N.
pub fn modal_damping(
    mass: &DMatrix<f64>,
    elastic: &DMatrix<f64>,
    zeta: f64,
) -> Result<DMatrix<f64>, DampingError> {
    let n = mass.nrows();
    let diagonal = (0..n).all(|i| (0..n).all(|j| i == j || mass[(i, j)] == 0.0));
    if !diagonal || (0..n).any(|i| mass[(i, i)] <= 0.0) {
        return Err(DampingError::Mass);
    }
    let root = DMatrix::from_fn(n, n, |i, j| if i == j { mass[(i, i)].sqrt() } else { 0.0 });
    let inv_root = DMatrix::from_fn(n, n, |i, j| if i == j { 1.0 / root[(i, i)] } else { 0.0 });
    let symmetric = &inv_root * elastic * &inv_root;
    let symmetric = (&symmetric + symmetric.transpose()) * 0.5;
    let eigen = symmetric.symmetric_eigen();
    let smallest = eigen.eigenvalues.min();
    if smallest <= 0.0 || !smallest.is_finite() {
        return Err(DampingError::NotPositiveDefinite { smallest });
    }
    let modes = &inv_root * &eigen.eigenvectors; // N, mass-normalized
    let principal = DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            2.0 * zeta * eigen.eigenvalues[i].sqrt()
        } else {
            0.0
        }
    });
    let c = mass * &modes * principal * modes.transpose() * mass;
    Ok((&c + c.transpose()) * 0.5)
}

/// [`modal_damping`] of two degrees of freedom (`mass` diagonal and positive)
/// in closed form, with no eigenvectors: with `S = M^-1/2 K_el M^-1/2 = V diag(w_i^2) V^T` and
/// `N = M^-1/2 V`, (63) is `C = 2 zeta M^1/2 S^1/2 M^1/2`, and the square root of
/// a 2 x 2 positive definite `S` is `(S + sqrt(det S) I) / sqrt(tr S + 2 sqrt(det S))`
/// (Cayley-Hamilton), so `C = 2 zeta (K_el + sqrt(det S) M) / sqrt(tr S + 2 sqrt(det S))`,
/// symmetric by construction. The joint's linearization builds one at every
/// parameter value a corrector evaluates.
pub fn modal_damping2(
    mass: &Matrix2<f64>,
    elastic: &Matrix2<f64>,
    zeta: f64,
) -> Result<Matrix2<f64>, DampingError> {
    let (m1, m2) = (mass[(0, 0)], mass[(1, 1)]);
    if mass[(0, 1)] != 0.0 || mass[(1, 0)] != 0.0 || m1 <= 0.0 || m2 <= 0.0 {
        return Err(DampingError::Mass);
    }
    // K_el symmetrized, and S = M^-1/2 K_el M^-1/2.
    let k12 = 0.5 * (elastic[(0, 1)] + elastic[(1, 0)]);
    let (s11, s22, s12) = (
        elastic[(0, 0)] / m1,
        elastic[(1, 1)] / m2,
        k12 / (m1 * m2).sqrt(),
    );
    let (trace, det) = (s11 + s22, s11 * s22 - s12 * s12);
    // The eigenvalues of S: the larger without cancellation, the smaller as
    // det / larger.
    let larger = 0.5 * (trace + (trace * trace - 4.0 * det).max(0.0).sqrt());
    let smallest = if larger > 0.0 { det / larger } else { larger };
    if !(det > 0.0 && trace > 0.0 && smallest.is_finite()) {
        return Err(DampingError::NotPositiveDefinite { smallest });
    }
    // M^1/2 (S + sqrt(det S) I) M^1/2 = K_el + sqrt(det S) M.
    let d = det.sqrt();
    let scale = 2.0 * zeta / (trace + 2.0 * d).sqrt();
    let c12 = scale * k12;
    Ok(Matrix2::new(
        scale * (elastic[(0, 0)] + d * m1),
        c12,
        c12,
        scale * (elastic[(1, 1)] + d * m2),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modal_damping_ratio_on_every_mode() {
        let mass = DMatrix::from_diagonal(&nalgebra::dvector![1.0, 1.0 / 3.0, 1.0]);
        let k = DMatrix::from_row_slice(3, 3, &[4.0, 0.7, 0.0, 0.7, 1.3, -0.2, 0.0, -0.2, 2.5]);
        let zeta = 0.05;
        let c = modal_damping(&mass, &k, zeta).unwrap();
        assert!((&c - c.transpose()).norm() < 1e-15);
        assert!(c.clone().cholesky().is_some(), "C is positive definite");
        // Independent: the complex eigenvalues of the damped system are
        // -zeta w +- i w sqrt(1 - zeta^2) for each undamped frequency w.
        let minv = mass.clone().try_inverse().unwrap();
        let mut a = DMatrix::zeros(6, 6);
        a.view_mut((0, 3), (3, 3))
            .copy_from(&DMatrix::identity(3, 3));
        a.view_mut((3, 0), (3, 3)).copy_from(&(-&minv * &k));
        a.view_mut((3, 3), (3, 3)).copy_from(&(-&minv * &c));
        for l in a.complex_eigenvalues().iter() {
            let ratio = -l.re / l.norm();
            assert!((ratio - zeta).abs() < 1e-12, "{l}");
        }
    }

    /// The closed form against the eigenvector construction, on stiffnesses
    /// from nearly equal to widely separated modal frequencies.
    #[test]
    fn the_two_dof_closed_form_is_the_modal_construction() {
        let mass = Matrix2::new(1.0, 0.0, 0.0, 1.0 / 3.0);
        for k in [
            [4.0, 0.7, 0.7, 1.3],
            [1.0, 0.0, 0.0, 1.0 / 3.0 + 1e-9],
            [250.0, -1.0, -1.0, 0.02],
            [1.3, 0.45, 0.4, 0.6],
        ] {
            let elastic = Matrix2::new(k[0], k[1], k[2], k[3]);
            let closed = modal_damping2(&mass, &elastic, 0.05).unwrap();
            let dynamic = |m: &Matrix2<f64>| DMatrix::from_fn(2, 2, |i, j| m[(i, j)]);
            let modal = modal_damping(&dynamic(&mass), &dynamic(&elastic), 0.05).unwrap();
            let error = (0..2)
                .flat_map(|i| (0..2).map(move |j| (i, j)))
                .map(|(i, j)| (closed[(i, j)] - modal[(i, j)]).abs())
                .fold(0.0, f64::max);
            assert!(error < 1e-13 * modal.norm(), "{k:?}: {closed} vs {modal}");
        }
        let indefinite = Matrix2::new(1.0, 2.0, 2.0, 1.0);
        assert!(matches!(
            modal_damping2(&mass, &indefinite, 0.05),
            Err(DampingError::NotPositiveDefinite { .. })
        ));
    }

    #[test]
    fn indefinite_stiffness_is_an_error() {
        let mass = DMatrix::identity(2, 2);
        let k = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        assert!(matches!(
            modal_damping(&mass, &k, 0.05),
            Err(DampingError::NotPositiveDefinite { .. })
        ));
    }
}
