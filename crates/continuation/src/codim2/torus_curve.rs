//! Curves of torus (Neimark-Sacker) points of harmonic-balance cycles in two
//! parameters, by a minimally augmented system on Hill's pencil. A perturbation
//! `e^(s t) p(t)` of the cycle (`p` with the cycle's harmonics) solves the
//! linearized equation where `P(s) p = 0`, `P(s) = J + s (C + 2 M D) + s^2 M`
//! (`J` the HB Jacobian in the coefficients, `D` the derivative of a Fourier
//! series, `C`, `M` acting on every harmonic position; see `floquet::hill`). A
//! torus point is a pair of Floquet exponents `s = +-i beta` on the imaginary axis,
//! multipliers `e^(+-i theta)` with `theta = 2 pi beta / w`: `P(i beta)` (complex,
//! square) is singular. With borders `b`, `c` near its left and right null vectors
//! the complex scalar `g` of
//!
//! ```text
//! [ P(i beta)  b ] [v]   [0]
//! [ c^T        0 ] [g] = [1]
//! ```
//!
//! vanishes exactly there. The curve is the HB residual (53), the phase condition
//! `b_11 = 0`, `Re g = 0` and `Im g = 0` in the `m + 3` unknowns
//! `(q, w, second, beta)` with the tracked parameter `first` (Kuznetsov 3rd ed.,
//! section 10.3.3, on the minimally augmented Neimark-Sacker system of a cycle).

use faer::{c64, Mat};

use super::numeric::{second_parameter_direction, Differenced};
use super::{Codim2Error, TwoParameterFamily};
use crate::arclength::{Point, ProblemError};
use crate::floquet::hill_multipliers;
use crate::hb::{HarmonicBalance, Layout, Part};
use crate::linear::DenseLu;
use crate::periodic::CyclePoint;
use crate::polynomial::PolynomialSystem;

/// The extended system of a torus curve as an arclength
/// [`crate::arclength::Problem`].
pub struct TorusCurve<'a, F: TwoParameterFamily + ?Sized> {
    family: &'a F,
    hb: HarmonicBalance,
    /// `b`, near the left null vector of `P(i beta)` at the start.
    right_border: Vec<c64>,
    /// `c`, near the right null vector.
    left_border: Vec<c64>,
    /// The bordered complex system in real form (`2 (m + 1)` square).
    lu: DenseLu,
    /// `J - beta^2 M` and `beta (C + 2 M D)`: the real and imaginary parts of
    /// `P(i beta)` at the last fill.
    real: Mat<f64>,
    imaginary: Mat<f64>,
    jq: Mat<f64>,
    jw: Vec<f64>,
}

/// One point of a torus curve in physical terms.
#[derive(Debug, Clone, PartialEq)]
pub struct TorusPoint {
    /// The tracked parameter.
    pub first: f64,
    /// The second parameter.
    pub second: f64,
    /// The cycle's frequency.
    pub omega: f64,
    /// The critical multipliers' angle `theta = 2 pi beta / w` in `[0, pi]`: the
    /// multipliers are `e^(+-i theta)` (0 and `pi` are the strong resonances 1:1
    /// and 1:2, where the curve meets a fold or a period-doubling curve).
    pub angle: f64,
    /// `sin` of the unfolded angle `2 pi beta / w`: changes sign where the
    /// curve passes a strong resonance (`beta` through 0 or `w / 2`).
    pub resonance: f64,
    /// Its Fourier coefficients (physical units, [`Layout`] order).
    pub coefficients: Vec<f64>,
    /// The tangent's components along `first` and `second`.
    pub turning: [f64; 2],
}

impl<'a, F: TwoParameterFamily + ?Sized> TorusCurve<'a, F> {
    /// The problem through the torus cycle `torus` (located on a branch in `first`
    /// at `second`, with `harmonics` harmonics and amplitude `scale`), its starting
    /// unknowns and parameter. The critical exponent `i beta` is read from Hill's
    /// multipliers there: the non-real pair nearest the unit circle.
    pub fn start(
        family: &'a F,
        torus: &CyclePoint,
        second: f64,
        harmonics: usize,
        scale: f64,
    ) -> Result<(Self, Vec<f64>, f64), Codim2Error> {
        let sys = family.system(torus.lambda, second)?;
        let mut hb = HarmonicBalance::new(sys.dofs(), harmonics, sys.degree(), scale);
        let m = hb.layout().len();
        let mut x: Vec<f64> = torus.coefficients.iter().map(|c| c / scale).collect();
        let (mut jq, mut jw, mut r) = (Mat::zeros(m, m), vec![0.0; m], vec![0.0; m]);
        hb.residual_and_jacobian(&sys, &x, torus.omega, &mut r, jq.as_mut(), &mut jw);
        let multipliers = hill_multipliers(&sys, hb.layout(), jq.as_ref(), torus.omega)
            .map_err(|e| Codim2Error::Start(e.into()))?;
        let theta = multipliers
            .iter()
            .filter(|z| z.im > 1e-6)
            .min_by(|a, b| (a.norm() - 1.0).abs().total_cmp(&(b.norm() - 1.0).abs()))
            .map(|z| z.im.atan2(z.re))
            .ok_or(Codim2Error::NoComplexPair)?;
        // The angle fixes beta only up to multiples of w; on the truncated pencil
        // the copies `beta + k w` are singular only to the truncation error. The
        // physical exponent (the one Hill's method selects) is the copy where
        // `P(i beta)` is most nearly singular at the located torus point: the
        // smallest bordered `|g|` (generic borders) over `|k| <= harmonics`.
        let generic: Vec<c64> = (0..m)
            .map(|k| c64::new(1.0 + 0.1 * k as f64, 0.0))
            .collect();
        let mut curve = Self {
            family,
            hb,
            right_border: generic.clone(),
            left_border: generic,
            lu: DenseLu::new(2 * (m + 1)),
            real: Mat::zeros(m, m),
            imaginary: Mat::zeros(m, m),
            jq,
            jw,
        };
        x.extend([torus.omega, second, 0.0]);
        let mut r = vec![0.0; m + 3];
        let mut smallest = (f64::INFINITY, 0.0);
        for k in -(harmonics as i32)..=harmonics as i32 {
            x[m + 2] = (theta / std::f64::consts::TAU + f64::from(k)) * torus.omega;
            curve
                .fill(&x, torus.lambda, &mut r)
                .map_err(Codim2Error::Start)?;
            let g = curve.bordered_solve(false).map_err(Codim2Error::Start)?[m].norm();
            if g < smallest.0 {
                smallest = (g, x[m + 2]);
            }
        }
        x[m + 2] = smallest.1;
        // Borders from the generic ones: one bordered solve each way gives the
        // null vectors of P(i beta) to the accuracy of the located torus point.
        curve
            .fill(&x, torus.lambda, &mut r)
            .map_err(Codim2Error::Start)?;
        let right = curve.bordered_solve(false).map_err(Codim2Error::Start)?;
        let left = curve.bordered_solve(true).map_err(Codim2Error::Start)?;
        curve.left_border = conjugate_unit(&right[..m]);
        curve.right_border = conjugate_unit(&left[..m]);
        Ok((curve, x, torus.lambda))
    }

    /// The direction (length `m + 4`) that makes [`crate::arclength::Tracker::start`]
    /// correct at fixed `second` and head towards growing (`up`) or falling `second`.
    pub fn direction(&self, up: bool) -> Vec<f64> {
        let m = self.hb.layout().len();
        second_parameter_direction(m + 4, m + 1, up)
    }

    /// The curve point of a tracker point.
    pub fn point(&self, p: &Point) -> TorusPoint {
        let (m, scale) = (self.hb.layout().len(), self.hb.scale());
        let omega = p.x[m];
        let theta = (std::f64::consts::TAU * p.x[m + 2] / omega).rem_euclid(std::f64::consts::TAU);
        TorusPoint {
            first: p.lambda,
            second: p.x[m + 1],
            omega,
            angle: theta.min(std::f64::consts::TAU - theta),
            resonance: theta.sin(),
            coefficients: p.x[..m].iter().map(|c| c * scale).collect(),
            turning: [p.tangent[m + 3], p.tangent[m + 1]],
        }
    }

    /// The HB residual and phase condition at `(x, first)` into `r[..=m]`; leaves
    /// the parts of `P(i beta)` in `real`, `imaginary`.
    fn fill(&mut self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let layout = self.hb.layout();
        let m = layout.len();
        let sys = self.family.system(first, x[m + 1])?;
        let (omega, beta) = (x[m], x[m + 2]);
        self.hb.residual_and_jacobian(
            &sys,
            &x[..m],
            omega,
            &mut r[..m],
            self.jq.as_mut(),
            &mut self.jw,
        );
        r[m] = x[layout.index(0, 1, Part::Sin)];
        pencil_parts(
            &sys,
            layout,
            omega,
            beta,
            &self.jq,
            &mut self.real,
            &mut self.imaginary,
        );
        Ok(())
    }

    /// Entry `(i, j)` of the complex bordered matrix `[[P(i beta), b], [c^T, 0]]`.
    fn entry(&self, i: usize, j: usize) -> c64 {
        let m = self.hb.layout().len();
        match (i < m, j < m) {
            (true, true) => c64::new(self.real[(i, j)], self.imaginary[(i, j)]),
            (true, false) => self.right_border[i],
            (false, true) => self.left_border[j],
            (false, false) => c64::new(0.0, 0.0),
        }
    }

    /// `(v, g)` solving the bordered system (or its transpose, not conjugated) at
    /// the last fill, in real form `[[A_r, -A_i], [A_i, A_r]]`.
    fn bordered_solve(&mut self, transpose: bool) -> Result<Vec<c64>, ProblemError> {
        let n = self.hb.layout().len() + 1;
        let a = Mat::from_fn(n, n, |i, j| {
            if transpose {
                self.entry(j, i)
            } else {
                self.entry(i, j)
            }
        });
        let real = Mat::from_fn(2 * n, 2 * n, |i, j| {
            let z = a[(i % n, j % n)];
            match (i < n, j < n) {
                (true, true) | (false, false) => z.re,
                (true, false) => -z.im,
                (false, true) => z.im,
            }
        });
        self.lu.matrix().copy_from(&real);
        self.lu.factor().map_err(ProblemError::Singular)?;
        let mut rhs = vec![0.0; 2 * n];
        rhs[n - 1] = 1.0;
        self.lu.solve_in_place(&mut rhs);
        Ok((0..n).map(|k| c64::new(rhs[k], rhs[n + k])).collect())
    }
}

/// `conj(v) / |v|`: a border whose product `c^T v` with `v` is real and positive.
fn conjugate_unit(v: &[c64]) -> Vec<c64> {
    let norm = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    v.iter().map(|z| z.conj() / norm).collect()
}

/// The real and imaginary parts of Hill's pencil `P(i beta)`: `J - beta^2 M` and
/// `beta (C + 2 M D)`, with `M`, `C` acting on every harmonic position and `D`
/// taking a `sin k` coefficient to `k w` on `cos k` and a `cos k` one to `-k w`
/// on `sin k`.
fn pencil_parts(
    sys: &PolynomialSystem,
    layout: Layout,
    omega: f64,
    beta: f64,
    jq: &Mat<f64>,
    real: &mut Mat<f64>,
    imaginary: &mut Mat<f64>,
) {
    let (n, b) = (layout.dofs, layout.block());
    real.copy_from(jq);
    imaginary.as_mut().fill(0.0);
    for i in 0..n {
        for l in 0..n {
            let (mass, damping) = (sys.mass()[(i, l)], sys.damping()[(i, l)]);
            for h in 0..b {
                let (row, col) = (i * b + h, l * b + h);
                real[(row, col)] -= beta * beta * mass;
                imaginary[(row, col)] += beta * damping;
                let k = Layout::harmonic_of(h) as f64 * omega;
                if h > 0 && h % 2 == 1 {
                    imaginary[(row, col + 1)] += 2.0 * beta * mass * k;
                } else if h > 0 {
                    imaginary[(row, col - 1)] -= 2.0 * beta * mass * k;
                }
            }
        }
    }
}

/// The exact residual; its derivatives by central differences (`g` is a
/// bordered solve, whose derivative would need second derivatives of the HB).
impl<F: TwoParameterFamily + ?Sized> Differenced for TorusCurve<'_, F> {
    fn dim(&self) -> usize {
        self.hb.layout().len() + 3
    }

    fn residual(&mut self, x: &[f64], first: f64, r: &mut [f64]) -> Result<(), ProblemError> {
        let m = self.hb.layout().len();
        self.fill(x, first, r)?;
        let g = self.bordered_solve(false)?[m];
        r[m + 1] = g.re;
        r[m + 2] = g.im;
        Ok(())
    }
}
