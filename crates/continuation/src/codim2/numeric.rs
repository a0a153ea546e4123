//! Small dense complex linear algebra for the normal-form reduction: solves,
//! the Hermitian inner product, and the eigenpair nearest the imaginary axis.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat, MatMut};

use crate::arclength::{Problem, ProblemError};
use crate::linear::DenseLu;

use super::Codim2Error;

/// `<p, q> = sum conj(p_i) q_i`, linear in the second argument (Kuznetsov's
/// convention).
pub(crate) fn inner(p: &[c64], q: &[c64]) -> c64 {
    p.iter().zip(q).map(|(a, b)| a.conj() * b).sum()
}

/// The solution of `a x = b`; fails when `a` is singular to working precision
/// (smallest over largest pivot below `1e-13`).
pub(crate) fn solve(a: &Mat<c64>, b: &[c64], what: &'static str) -> Result<Vec<c64>, Codim2Error> {
    let n = a.nrows();
    let lu = a.partial_piv_lu();
    let u = lu.U();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for i in 0..n {
        let d = u[(i, i)].norm();
        lo = lo.min(d);
        hi = hi.max(d);
    }
    if !(hi > 0.0 && lo / hi > 1e-13) {
        return Err(Codim2Error::Singular { what });
    }
    let rhs = Mat::from_fn(n, 1, |i, _| b[i]);
    let x = lu.solve(&rhs);
    Ok((0..n).map(|i| x[(i, 0)]).collect())
}

/// The real matrix `a` as a complex one, minus `shift` on the diagonal.
pub(crate) fn shifted(a: &Mat<f64>, shift: c64) -> Mat<c64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| {
        let d = if i == j { shift } else { c64::new(0.0, 0.0) };
        c64::new(a[(i, j)], 0.0) - d
    })
}

/// The eigenvalue of `a` with positive imaginary part nearest the imaginary axis,
/// and its eigenvector.
pub(crate) fn critical_pair(a: &Mat<f64>) -> Result<(c64, Vec<c64>), Codim2Error> {
    let evd = a.eigen().map_err(|_| Codim2Error::Eigen)?;
    let (s, u) = (evd.S(), evd.U());
    let n = a.nrows();
    let scale = (0..n).map(|k| s[k].norm()).fold(0.0, f64::max);
    let k = (0..n)
        .filter(|&k| s[k].im > 1e-8 * scale)
        .min_by(|&i, &j| s[i].re.abs().total_cmp(&s[j].re.abs()))
        .ok_or(Codim2Error::NoComplexPair)?;
    Ok((s[k], (0..n).map(|i| u[(i, k)]).collect()))
}

/// The eigenvector of `a` for the eigenvalue nearest `target`.
pub(crate) fn eigenvector_near(a: &Mat<f64>, target: c64) -> Result<Vec<c64>, Codim2Error> {
    let evd = a.eigen().map_err(|_| Codim2Error::Eigen)?;
    let (s, u) = (evd.S(), evd.U());
    let n = a.nrows();
    let k = (0..n)
        .min_by(|&i, &j| (s[i] - target).norm().total_cmp(&(s[j] - target).norm()))
        .ok_or(Codim2Error::NoComplexPair)?;
    Ok((0..n).map(|i| u[(i, k)]).collect())
}

/// An extended system whose residual is exact and whose derivatives are central
/// differences of it: for systems whose model is rebuilt at every parameter
/// value, where no closed form is at hand. Every such system is a [`Problem`].
pub(crate) trait Differenced {
    /// The number of unknowns (and of equations).
    fn dim(&self) -> usize;

    /// Writes `R(x, lambda)` into `r`.
    fn residual(&mut self, x: &[f64], lambda: f64, r: &mut [f64]) -> Result<(), ProblemError>;
}

impl<P: Differenced> Problem for P {
    fn dim(&self) -> usize {
        Differenced::dim(self)
    }

    fn residual(&mut self, x: &[f64], lambda: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        Differenced::residual(self, x, lambda, r)
    }

    /// `R` into `r`, and `dR/dx`, `dR/dlambda` by central differences (relative
    /// step `1e-7`).
    fn linearize(
        &mut self,
        x: &[f64],
        lambda: f64,
        r: &mut [f64],
        mut jx: MatMut<'_, f64>,
        jl: &mut [f64],
    ) -> Result<(), ProblemError> {
        Differenced::residual(self, x, lambda, r)?;
        let n = x.len();
        let (mut plus, mut minus, mut y) = (vec![0.0; n], vec![0.0; n], x.to_vec());
        for j in 0..=n {
            let base = if j < n { x[j] } else { lambda };
            let h = 1e-7 * (1.0 + base.abs());
            if j < n {
                y[j] = base + h;
                Differenced::residual(self, &y, lambda, &mut plus)?;
                y[j] = base - h;
                Differenced::residual(self, &y, lambda, &mut minus)?;
                y[j] = base;
            } else {
                Differenced::residual(self, &y, lambda + h, &mut plus)?;
                Differenced::residual(self, &y, lambda - h, &mut minus)?;
            }
            for i in 0..n {
                let d = (plus[i] - minus[i]) / (2.0 * h);
                if j < n {
                    jx[(i, j)] = d;
                } else {
                    jl[i] = d;
                }
            }
        }
        Ok(())
    }
}

/// The solution of a real bordered system `a` (`[[A, b], [c^T, 0]]`, or its
/// transpose) for the last unit vector, `(v, g)`, factored in `lu`: the scalar
/// `g` of a minimally augmented fold or period-doubling condition.
pub(crate) fn bordered_last(lu: &mut DenseLu, a: &Mat<f64>) -> Result<Vec<f64>, ProblemError> {
    let n = a.nrows();
    lu.matrix().copy_from(a);
    lu.factor().map_err(ProblemError::Singular)?;
    let mut rhs = vec![0.0; n];
    rhs[n - 1] = 1.0;
    lu.solve_in_place(&mut rhs);
    Ok(rhs)
}

/// The start direction of a curve whose unknowns (and tracked parameter) number
/// `len`, with the second parameter at `second`: a unit step in the second
/// parameter alone, so that [`crate::arclength::Tracker::start`] corrects at fixed
/// second parameter and heads towards growing (`up`) or falling values of it.
pub(crate) fn second_parameter_direction(len: usize, second: usize, up: bool) -> Vec<f64> {
    let mut d = vec![0.0; len];
    d[second] = if up { 1.0 } else { -1.0 };
    d
}
