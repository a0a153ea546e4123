//! The harmonic-balance residual of a polynomial system and its analytic Jacobian.

use std::sync::OnceLock;

use faer::MatMut;

use super::aft::Grid;
use super::layout::{Layout, Part};
use super::phases::{self, displacement, harmonics, with_derivatives, PhaseTable};
use crate::polynomial::{PolynomialSystem, PowerTable};

/// Harmonic balance of a [`PolynomialSystem`] with `n` harmonics, scaled.
///
/// The unknowns are scaled coefficients `q^ = q / scale` (layout [`Layout`]); the
/// residual rows are the Fourier coefficients of
/// `(M u'' + C u' + K u + N(u) - f0 - F cos(nu w t)) / scale`, so a Newton solve sees
/// order-one numbers whatever the physical amplitude. Forcing, where present, acts
/// on harmonic `nu` ([`HarmonicBalance::forcing_harmonic`]): `nu = 1` for a response
/// at the forcing frequency, `nu = 2` for a period-doubled one.
///
/// All work buffers are allocated by [`HarmonicBalance::new`]; evaluations do not
/// allocate.
#[derive(Debug, Clone)]
pub struct HarmonicBalance {
    layout: Layout,
    grid: Grid,
    scale: f64,
    forcing_harmonic: usize,
    /// Displacement samples, `N x samples` (a coordinate's samples contiguous).
    u: Vec<f64>,
    /// Their powers, for the nonlinear terms at all samples at once.
    powers: PowerTable,
    /// Nonlinear force samples, `N x samples`.
    f: Vec<f64>,
    /// Nonlinear force Jacobian samples, `N x N x samples` (each entry's samples
    /// contiguous, for the projections).
    df: Vec<f64>,
    /// Fourier coefficients of one Jacobian entry `dN_il/du_l` up to harmonic 2n.
    wide: Vec<f64>,
    /// The harmonics at the phases [`HarmonicBalance::radii_and_biases`] samples,
    /// for the first resolution asked (every branch point asks the same).
    phases: OnceLock<PhaseTable>,
}

impl HarmonicBalance {
    /// Buffers for `dofs` degrees of freedom, `harmonics` harmonics, polynomial terms
    /// up to total degree `degree`, and unknowns scaled by `scale` (> 0).
    pub fn new(dofs: usize, harmonics: usize, degree: usize, scale: f64) -> Self {
        let grid = Grid::new(harmonics, degree);
        let s = grid.samples;
        Self {
            layout: Layout { dofs, harmonics },
            scale,
            forcing_harmonic: 1,
            u: vec![0.0; s * dofs],
            powers: PowerTable::default(),
            f: vec![0.0; s * dofs],
            df: vec![0.0; s * dofs * dofs],
            wide: vec![0.0; 4 * harmonics + 1],
            phases: OnceLock::new(),
            grid,
        }
    }

    /// Sets the harmonic `nu` of the fundamental `w` that the forcing acts on.
    pub fn with_forcing_harmonic(mut self, nu: usize) -> Self {
        self.forcing_harmonic = nu;
        self
    }

    /// The harmonic the forcing acts on.
    pub fn forcing_harmonic(&self) -> usize {
        self.forcing_harmonic
    }

    /// The coefficient layout.
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// The amplitude scale of the unknowns.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Number of AFT time samples.
    pub fn samples(&self) -> usize {
        self.grid.samples
    }

    /// Synthesizes the displacement samples and the nonlinear force there.
    fn sample(&mut self, sys: &PolynomialSystem, q: &[f64], with_jacobian: bool) {
        let (n, b, s) = (self.layout.dofs, self.grid.block, self.grid.samples);
        for (u, qi) in self.u.chunks_exact_mut(s).zip(q.chunks_exact(b)) {
            self.grid.synthesize(qi, self.scale, u);
        }
        self.powers.fill(&self.u, n, s);
        self.f.fill(0.0);
        sys.add_nonlinear_forces(&mut self.powers, &mut self.f);
        if with_jacobian {
            self.df.fill(0.0);
            sys.add_nonlinear_jacobians(&mut self.powers, &mut self.df);
        }
    }

    /// Writes the residual for scaled coefficients `q` at fundamental frequency
    /// `omega` into `r` (length `N (2n + 1)`).
    pub fn residual(&mut self, sys: &PolynomialSystem, q: &[f64], omega: f64, r: &mut [f64]) {
        self.sample(sys, q, false);
        self.linear_and_projected(sys, q, omega, r);
    }

    /// The residual (into `r`), its Jacobian in the scaled coefficients (into `jq`,
    /// `N (2n+1)` square) and its derivative in `omega` (into `jw`).
    pub fn residual_and_jacobian(
        &mut self,
        sys: &PolynomialSystem,
        q: &[f64],
        omega: f64,
        r: &mut [f64],
        mut jq: MatMut<'_, f64>,
        jw: &mut [f64],
    ) {
        self.sample(sys, q, true);
        self.linear_and_projected(sys, q, omega, r);
        let (n, b, s) = (self.layout.dofs, self.grid.block, self.grid.samples);
        // Linear part: block (i, l) is diagonal in the harmonic except for the
        // cos/sin coupling of damping.
        jq.fill(0.0);
        jw.fill(0.0);
        for i in 0..n {
            for l in 0..n {
                let (m, c, k) = (
                    sys.mass()[(i, l)],
                    sys.damping()[(i, l)],
                    sys.stiffness()[(i, l)],
                );
                let (ri, cl) = (i * b, l * b);
                jq[(ri, cl)] = k;
                for h in 1..=self.layout.harmonics {
                    let kw = h as f64 * omega;
                    let (a, bb) = (2 * h - 1, 2 * h);
                    jq[(ri + a, cl + a)] = k - kw * kw * m;
                    jq[(ri + bb, cl + bb)] = k - kw * kw * m;
                    jq[(ri + a, cl + bb)] = kw * c;
                    jq[(ri + bb, cl + a)] = -kw * c;
                    let (qa, qb) = (q[cl + a], q[cl + bb]);
                    let hf = h as f64;
                    jw[ri + a] += -2.0 * hf * kw * m * qa + hf * c * qb;
                    jw[ri + bb] += -2.0 * hf * kw * m * qb - hf * c * qa;
                }
            }
        }
        // Nonlinear part P diag(g) E, g = dN_i/du_l, for every pair (i, l). In the
        // exponential basis it is the Toeplitz matrix of g's coefficients
        // G(m) = (gc_m - i gs_m) / 2; in the cos/sin basis it is that plus a Hankel
        // part, filled from g's coefficients up to harmonic 2n.
        let nh = self.layout.harmonics;
        for i in 0..n {
            for l in 0..n {
                let samples = &self.df[(i * n + l) * s..(i * n + l + 1) * s];
                self.grid.project(|j| samples[j], &mut self.wide);
                let g = &self.wide;
                let re = |m: isize| -> f64 {
                    match m.unsigned_abs() {
                        0 => g[0],
                        a => 0.5 * g[2 * a - 1],
                    }
                };
                let im = |m: isize| -> f64 {
                    match m.unsigned_abs() {
                        0 => 0.0,
                        a => -0.5 * m.signum() as f64 * g[2 * a],
                    }
                };
                let (ri, cl) = (i * b, l * b);
                jq[(ri, cl)] += g[0];
                for k in 1..=nh {
                    let (ck, sk) = (ri + 2 * k - 1, ri + 2 * k);
                    let kk = k as isize;
                    jq[(ri, cl + 2 * k - 1)] += re(kk);
                    jq[(ri, cl + 2 * k)] -= im(kk);
                    jq[(ck, cl)] += 2.0 * re(kk);
                    jq[(sk, cl)] -= 2.0 * im(kk);
                    for j in 1..=nh {
                        let (cj, sj) = (cl + 2 * j - 1, cl + 2 * j);
                        let (d, t) = (kk - j as isize, kk + j as isize);
                        jq[(ck, cj)] += re(d) + re(t);
                        jq[(sk, cj)] -= im(d) + im(t);
                        jq[(ck, sj)] += im(d) - im(t);
                        jq[(sk, sj)] += re(d) - re(t);
                    }
                }
            }
        }
    }

    /// The linear terms, the projected nonlinear force and the loads, into `r`.
    fn linear_and_projected(&self, sys: &PolynomialSystem, q: &[f64], omega: f64, r: &mut [f64]) {
        let (n, b, s) = (self.layout.dofs, self.grid.block, self.grid.samples);
        for i in 0..n {
            let row = &mut r[i * b..(i + 1) * b];
            self.grid.project(|j| self.f[i * s + j], row);
            for out in row.iter_mut() {
                *out /= self.scale;
            }
            row[0] -= sys.load()[i] / self.scale;
            let nu = self.forcing_harmonic;
            if nu <= self.layout.harmonics {
                row[2 * nu - 1] -= sys.forcing()[i] / self.scale;
            }
            for l in 0..n {
                let (m, c, k) = (
                    sys.mass()[(i, l)],
                    sys.damping()[(i, l)],
                    sys.stiffness()[(i, l)],
                );
                let ql = &q[l * b..(l + 1) * b];
                row[0] += k * ql[0];
                for h in 1..=self.layout.harmonics {
                    let kw = h as f64 * omega;
                    let (qa, qb) = (ql[2 * h - 1], ql[2 * h]);
                    row[2 * h - 1] += (k - kw * kw * m) * qa + kw * c * qb;
                    row[2 * h] += (k - kw * kw * m) * qb - kw * c * qa;
                }
            }
        }
    }

    /// Displacement and velocity (physical, unscaled) at time `t` of the solution
    /// with scaled coefficients `q` and frequency `omega`.
    pub fn state_at(&self, q: &[f64], omega: f64, t: f64, x: &mut [f64]) {
        let (n, b, nh) = (self.layout.dofs, self.grid.block, self.layout.harmonics);
        let (s1, c1) = (omega * t).sin_cos();
        for i in 0..n {
            let qi = &q[i * b..(i + 1) * b];
            let mut v = 0.0;
            for (h, (s, c)) in (1..=nh).zip(harmonics(s1, c1, nh)) {
                let kw = h as f64 * omega;
                v += kw * (qi[2 * h] * c - qi[2 * h - 1] * s);
            }
            x[i] = self.scale * displacement(qi, harmonics(s1, c1, nh));
            x[n + i] = self.scale * v;
        }
    }

    /// Radius `R_i = (max u_i - min u_i) / 2` and bias `B_i = (max + min) / 2` of each
    /// coordinate (54), physical units: the extremes of `resolution` samples of one
    /// period, each refined to rounding where the derivative vanishes between its
    /// neighbouring samples (the samples alone are off by up to
    /// `1 - cos(pi / resolution)` of the radius, 7.5e-5 for 256 samples).
    pub fn radii_and_biases(&self, q: &[f64], resolution: usize) -> (Vec<f64>, Vec<f64>) {
        let (n, b) = (self.layout.dofs, self.grid.block);
        let step = PhaseTable::step(resolution);
        let local;
        let nh = self.layout.harmonics;
        let table = match self.phases.get_or_init(|| PhaseTable::new(resolution, nh)) {
            kept if kept.resolution() == resolution => kept,
            _ => {
                local = PhaseTable::new(resolution, nh);
                &local
            }
        };
        // Phase only matters, so the samples are over 2 pi (unit frequency).
        let q = &q[..n * b];
        let samples = table.samples(q, self.scale);
        let (mut radii, mut biases) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for (i, block) in q.chunks_exact(b).enumerate() {
            let column = samples.col(i);
            let (mut lo, mut hi) = ((f64::INFINITY, 0), (f64::NEG_INFINITY, 0));
            for (j, &u) in column.iter().enumerate() {
                if u < lo.0 {
                    lo = (u, j);
                }
                if u > hi.0 {
                    hi = (u, j);
                }
            }
            let refined = |(u, j): (f64, usize), pick: fn(f64, f64) -> f64| {
                let phase = step * j as f64;
                pick(u, self.scale * extremum(block, nh, phase, step))
            };
            let (low, high) = (refined(lo, f64::min), refined(hi, f64::max));
            radii.push(0.5 * (high - low));
            biases.push(0.5 * (high + low));
        }
        (radii, biases)
    }

    /// The scaled coefficient index of `(dof, harmonic, part)`.
    pub fn index(&self, dof: usize, harmonic: usize, part: Part) -> usize {
        self.layout.index(dof, harmonic, part)
    }
}

/// The series of `block` (`harmonics` harmonics) where its derivative vanishes in
/// `[phase - step, phase + step]`: Newton on the derivative, kept inside the
/// bracket where the derivative changes sign (a bisection where a Newton step
/// would leave it), until the step is below 1e-10 (the series is flat there,
/// so its value is then exact to rounding). At `phase` where the derivative
/// keeps its sign over the bracket.
fn extremum(block: &[f64], harmonics: usize, phase: f64, step: f64) -> f64 {
    let at = |p: f64| {
        let (s1, c1) = p.sin_cos();
        with_derivatives(block, phases::harmonics(s1, c1, harmonics))
    };
    let (mut a, mut b) = (phase - step, phase + step);
    let (fa, fb) = (at(a)[1], at(b)[1]);
    // Not of opposite signs (NaN included): no bracket.
    let bracketed = fa * fb < 0.0;
    if !bracketed {
        return at(phase)[0];
    }
    // Orient the bracket so that the derivative is negative at `a`.
    if fa > 0.0 {
        (a, b) = (b, a);
    }
    let mut p = phase;
    for _ in 0..100 {
        let [_, slope, curvature] = at(p);
        if slope == 0.0 {
            break;
        }
        if slope < 0.0 {
            a = p;
        } else {
            b = p;
        }
        let newton = p - slope / curvature;
        let next = if newton > a.min(b) && newton < a.max(b) {
            newton
        } else {
            0.5 * (a + b)
        };
        let done = (next - p).abs() < 1e-10;
        p = next;
        if done {
            break;
        }
    }
    at(p)[0]
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;
    use crate::polynomial::Monomial;

    /// A 2-DOF system with quadratic and cubic terms and forcing.
    fn system() -> PolynomialSystem {
        PolynomialSystem::new(
            faer::mat![[1.0, 0.0], [0.0, 0.5]],
            faer::mat![[0.1, 0.02], [0.02, 0.05]],
            faer::mat![[2.0, 0.3], [-0.4, 1.0]],
            vec![
                Monomial {
                    equation: 0,
                    coefficient: 0.7,
                    powers: vec![2, 0],
                },
                Monomial {
                    equation: 0,
                    coefficient: 1.3,
                    powers: vec![1, 2],
                },
                Monomial {
                    equation: 1,
                    coefficient: -0.4,
                    powers: vec![1, 1],
                },
                Monomial {
                    equation: 1,
                    coefficient: 0.9,
                    powers: vec![0, 3],
                },
            ],
            vec![0.1, -0.05],
            vec![0.2, 0.1],
            1.3,
        )
        .unwrap()
    }

    fn coefficients(len: usize) -> Vec<f64> {
        (0..len).map(|k| 0.3 * ((k as f64) * 1.37).sin()).collect()
    }

    #[test]
    fn residual_matches_direct_quadrature_of_the_time_residual() {
        // Independent: evaluate the ODE residual on a fine grid of 400 points by
        // direct differentiation of the series, and project by the rectangle rule.
        let sys = system();
        let (n, scale, omega) = (4, 1e-3, 1.3);
        let mut hb = HarmonicBalance::new(2, n, 3, scale);
        let q = coefficients(hb.layout().len());
        let mut r = vec![0.0; q.len()];
        hb.residual(&sys, &q, omega, &mut r);
        let fine = 400;
        let mut expected = vec![0.0; q.len()];
        let b = 2 * n + 1;
        for j in 0..fine {
            let t = 2.0 * PI * j as f64 / (fine as f64 * omega);
            let mut x = [0.0; 4];
            hb.state_at(&q, omega, t, &mut x);
            // acceleration from the series
            let mut acc = [0.0; 2];
            for i in 0..2 {
                for h in 1..=n {
                    let kw = h as f64 * omega;
                    let (s, c) = (kw * t).sin_cos();
                    acc[i] -= scale * kw * kw * (q[i * b + 2 * h - 1] * c + q[i * b + 2 * h] * s);
                }
            }
            let mut res = [0.0; 2];
            sys.add_nonlinear_force(&x[..2], &mut res);
            for (i, ri) in res.iter_mut().enumerate() {
                for l in 0..2 {
                    *ri += sys.mass()[(i, l)] * acc[l]
                        + sys.damping()[(i, l)] * x[2 + l]
                        + sys.stiffness()[(i, l)] * x[l];
                }
                *ri -= sys.load()[i] + sys.forcing()[i] * (omega * t).cos();
            }
            let tau = omega * t;
            for i in 0..2 {
                expected[i * b] += res[i] / fine as f64 / scale;
                for h in 1..=n {
                    let (s, c) = (h as f64 * tau).sin_cos();
                    expected[i * b + 2 * h - 1] += 2.0 * res[i] * c / fine as f64 / scale;
                    expected[i * b + 2 * h] += 2.0 * res[i] * s / fine as f64 / scale;
                }
            }
        }
        for (a, e) in r.iter().zip(&expected) {
            assert!((a - e).abs() < 1e-12, "{a} {e}");
        }
    }

    #[test]
    fn radii_and_biases_find_the_extremes_between_samples() {
        // u1 = 0.2 + f(t + 0.3), f(s) = cos s + 0.1 cos 3s: extremes f(0) = 1.1 and
        // f(pi) = -1.1, between the samples; u2 = -sin(t - 1). Scale 2.
        let hb = HarmonicBalance::new(2, 3, 3, 2.0);
        let mut q = vec![0.0; hb.layout().len()];
        let b = hb.layout().block();
        let half = |v: f64| 0.5 * v;
        q[0] = half(0.2);
        q[1] = half(0.3_f64.cos());
        q[2] = half(-0.3_f64.sin());
        q[5] = half(0.1 * 0.9_f64.cos());
        q[6] = half(-0.1 * 0.9_f64.sin());
        q[b + 1] = half(1.0_f64.sin());
        q[b + 2] = half(-1.0_f64.cos());
        let (radii, biases) = hb.radii_and_biases(&q, 16);
        for (got, want) in radii
            .iter()
            .zip([1.1, 1.0])
            .chain(biases.iter().zip([0.2, 0.0]))
        {
            assert!((got - want).abs() < 1e-14, "{got} vs {want}");
        }
    }

    #[test]
    fn forcing_on_a_higher_harmonic_is_balanced_there() {
        // u'' + c u' + k u = F cos(Omega t) solved with fundamental w = Omega / 2 and
        // the forcing on harmonic 2: the exact response lives on harmonic 2 alone.
        let (c, k, f, big_omega) = (0.1, 2.0, 0.3, 1.7);
        let sys = PolynomialSystem::new(
            faer::mat![[1.0]],
            faer::mat![[c]],
            faer::mat![[k]],
            Vec::new(),
            vec![0.0],
            vec![f],
            big_omega,
        )
        .unwrap();
        let mut hb = HarmonicBalance::new(1, 4, 1, 1.0).with_forcing_harmonic(2);
        let d = (k - big_omega * big_omega).powi(2) + (c * big_omega).powi(2);
        let mut q = vec![0.0; 9];
        q[3] = f * (k - big_omega * big_omega) / d;
        q[4] = f * c * big_omega / d;
        let mut r = vec![1.0; 9];
        hb.residual(&sys, &q, big_omega / 2.0, &mut r);
        assert!(r.iter().all(|v| v.abs() < 1e-15), "{r:?}");
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let sys = system();
        let mut hb = HarmonicBalance::new(2, 3, 3, 0.5);
        let q = coefficients(hb.layout().len());
        let m = q.len();
        let omega = 0.9;
        let mut r = vec![0.0; m];
        let mut jq = faer::Mat::<f64>::zeros(m, m);
        let mut jw = vec![0.0; m];
        hb.residual_and_jacobian(&sys, &q, omega, &mut r, jq.as_mut(), &mut jw);
        let (mut rp, mut rm) = (vec![0.0; m], vec![0.0; m]);
        let h = 1e-6;
        for c in 0..=m {
            let (mut qp, mut qm, mut wp, mut wm) = (q.clone(), q.clone(), omega, omega);
            if c < m {
                qp[c] += h;
                qm[c] -= h;
            } else {
                wp += h;
                wm -= h;
            }
            hb.residual(&sys, &qp, wp, &mut rp);
            hb.residual(&sys, &qm, wm, &mut rm);
            for i in 0..m {
                let fd = (rp[i] - rm[i]) / (2.0 * h);
                let an = if c < m { jq[(i, c)] } else { jw[i] };
                assert!((fd - an).abs() < 1e-7, "row {i} col {c}: {fd} vs {an}");
            }
        }
    }
}
