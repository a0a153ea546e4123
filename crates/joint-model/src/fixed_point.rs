//! The fixed point of the traveling joint: the exact equilibrium (33), its
//! approximation (34)-(38) and the enumeration of all real equilibria that checks the
//! paper's uniqueness claim (39).
//!
//! Everything is solved in the scaled coordinates `w = z / ro`, in which the
//! equations depend on `sigma = s ro^2` only and the unknowns are of order one.

use thiserror::Error;

use crate::params::NormalizedParams;
use crate::roots::real_roots;

/// Why no unique fixed point could be returned.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FixedPointError {
    /// Damped Newton on (33) did not converge from the approximate solution.
    #[error("Newton on the equilibrium equations (33) did not converge (residual {residual:e} after {iterations} iterations)")]
    NoConvergence { residual: f64, iterations: usize },
    /// Equation (33) has no real solution or more than one.
    #[error("equation (33) has {count} real solutions, not one")]
    NotUnique { count: usize },
    /// fy = 0 makes the equilibrium equations degenerate.
    #[error("fy = 0: the equilibrium equations (33) are degenerate")]
    Degenerate,
}

/// The equilibrium `(z~1, z~2)` with its approximation and the checks made on it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedPoint {
    /// The exact equilibrium of (33), normalized coordinates.
    pub z: [f64; 2],
    /// The approximate solution (37)-(38).
    pub approx: [f64; 2],
    /// `|approx - z| / |z|`.
    pub approx_error: f64,
    /// The discriminant (39) of the cubic (37), in the scaled variable `Y / ro^3`.
    pub discriminant: f64,
    /// Newton iterations from the approximate to the exact solution.
    pub iterations: usize,
}

/// The residual of (33) divided by ro, in `w = z / ro`.
pub fn residual(p: &NormalizedParams, w: [f64; 2]) -> [f64; 2] {
    let (sigma, fa) = (p.sigma(), p.fa());
    let depth = 1.0 + w[0] + p.xc * w[1];
    [
        p.fy * depth + sigma * (5.0 * w[0].powi(3) + 5.0 * w[0] * w[1] * w[1]),
        fa * depth + sigma * (5.0 * w[0] * w[0] * w[1] + w[1].powi(3)),
    ]
}

/// The Jacobian of [`residual`]: the linearized stiffness (42) divided by Q.
fn jacobian(p: &NormalizedParams, w: [f64; 2]) -> [[f64; 2]; 2] {
    let (sigma, fa) = (p.sigma(), p.fa());
    [
        [
            p.fy + sigma * (15.0 * w[0] * w[0] + 5.0 * w[1] * w[1]),
            p.fy * p.xc + 10.0 * sigma * w[0] * w[1],
        ],
        [
            fa + 10.0 * sigma * w[0] * w[1],
            fa * p.xc + sigma * (5.0 * w[0] * w[0] + 3.0 * w[1] * w[1]),
        ],
    ]
}

/// The Euclidean norm, without `hypot`'s guard against overflow, which the
/// scaled residuals and displacements here (far from 1e+-150) do not need: a
/// cycle branch solves the fixed point at every residual, and `hypot` was the
/// costliest part of that.
fn norm(r: [f64; 2]) -> f64 {
    (r[0] * r[0] + r[1] * r[1]).sqrt()
}

/// Damped Newton on (33) in `w` from `w0`; returns the solution and the iterations.
fn newton(p: &NormalizedParams, mut w: [f64; 2]) -> Result<([f64; 2], usize), FixedPointError> {
    const MAX_ITERATIONS: usize = 60;
    let scale = p.fy.abs() + p.fa().abs();
    let mut r = residual(p, w);
    for it in 0..MAX_ITERATIONS {
        if norm(r) <= 1e-15 * scale {
            return Ok((w, it));
        }
        let j = jacobian(p, w);
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let dw = [
            (j[1][1] * r[0] - j[0][1] * r[1]) / det,
            (j[0][0] * r[1] - j[1][0] * r[0]) / det,
        ];
        let mut step = 1.0;
        loop {
            let trial = [w[0] - step * dw[0], w[1] - step * dw[1]];
            let rt = residual(p, trial);
            if norm(rt) < norm(r) || step < 1e-6 {
                w = trial;
                r = rt;
                break;
            }
            step *= 0.5;
        }
        if !dw.iter().all(|d| d.is_finite()) {
            break;
        }
        let small = norm(dw) <= 1e-15 * norm(w).max(1e-300);
        if small {
            return Ok((w, it + 1));
        }
    }
    Err(FixedPointError::NoConvergence {
        residual: norm(r),
        iterations: MAX_ITERATIONS,
    })
}

/// The coefficients `(S1, S2) / ro^3 = (fy, fa) / sigma` of the approximation (35).
fn approximation_loads(p: &NormalizedParams) -> (f64, f64) {
    (p.fy / p.sigma(), p.fa() / p.sigma())
}

/// The discriminant (39) of the cubic (37), in the scaled variable.
pub fn discriminant(p: &NormalizedParams) -> f64 {
    let (s1, s2) = approximation_loads(p);
    -6.25e8 * s2 * s2 * ((5.0 * s2 * s2 - 2.2 * s1 * s1).powi(2) + 0.16 * s1.powi(4))
}

/// The approximate fixed point (37)-(38), valid while `|z1 + xc z2| << ro` (34),
/// in normalized coordinates.
pub fn approximate(p: &NormalizedParams) -> [f64; 2] {
    let (s1, s2) = approximation_loads(p);
    // (37): 2000 Y^3 + 200 S1 Y^2 + (125 S2^2 - 35 S1^2) Y + S1^3 = 0. With a negative
    // discriminant it has one real root; at S2 = 0 a spurious double root Y = S1/20
    // appears, so prefer the root of the sign of -S1 (the one that tends to -S1/5).
    let cubic = [
        s1.powi(3),
        125.0 * s2 * s2 - 35.0 * s1 * s1,
        200.0 * s1,
        2000.0,
    ];
    let candidates = real_roots(&cubic);
    let y = candidates
        .iter()
        .copied()
        .min_by(|a, b| (a + s1 / 5.0).abs().total_cmp(&(b + s1 / 5.0).abs()))
        .unwrap_or(-s1 / 5.0);
    let w1 = y.cbrt();
    let w2 = 5.0 * w1 * s2 / (s1 - 20.0 * y);
    [w1 * p.ro, w2 * p.ro]
}

/// Every real solution of (33), normalized coordinates, found exactly: the
/// combination `fa (33a) - fy (33b)` is a homogeneous cubic in `(w1, w2)`, so the
/// ratio `t = w2 / w1` solves `-fy t^3 + 5 fa t^2 - 5 fy t + 5 fa = 0`, and for each
/// real `t` (33a) is the cubic `5 sigma (1 + t^2) w1^3 + fy (1 + xc t) w1 + fy = 0`.
/// (`w1 = 0` forces `w2 = 0`, which is no solution.) At most nine solutions: the
/// ninth-order polynomial of the paper, factored.
pub fn all_equilibria(p: &NormalizedParams) -> Result<Vec<[f64; 2]>, FixedPointError> {
    if p.fy == 0.0 {
        return Err(FixedPointError::Degenerate);
    }
    let (fy, fa, sigma) = (p.fy, p.fa(), p.sigma());
    let mut found: Vec<[f64; 2]> = Vec::new();
    for t in real_roots(&[5.0 * fa, -5.0 * fy, 5.0 * fa, -fy]) {
        let cubic = [fy, fy * (1.0 + p.xc * t), 0.0, 5.0 * sigma * (1.0 + t * t)];
        for w1 in real_roots(&cubic) {
            let Ok((w, _)) = newton(p, [w1, t * w1]) else {
                continue;
            };
            if !found
                .iter()
                .any(|f| norm([f[0] - w[0], f[1] - w[1]]) < 1e-9 * norm(w))
            {
                found.push(w);
            }
        }
    }
    Ok(found
        .into_iter()
        .map(|w| [w[0] * p.ro, w[1] * p.ro])
        .collect())
}

impl FixedPoint {
    /// The exact fixed point by damped Newton from the approximation (37)-(38),
    /// checked to be the only real solution of (33).
    pub fn solve(p: &NormalizedParams) -> Result<Self, FixedPointError> {
        let all = all_equilibria(p)?;
        if all.len() != 1 {
            return Err(FixedPointError::NotUnique { count: all.len() });
        }
        let fp = Self::newton_from_approximation(p)?;
        let other = all[0];
        if norm([other[0] - fp.z[0], other[1] - fp.z[1]]) > 1e-8 * norm(fp.z) {
            // Newton converged to a point the enumeration does not list.
            return Err(FixedPointError::NotUnique { count: 2 });
        }
        Ok(fp)
    }

    /// The fixed point by damped Newton from the approximation, without the
    /// uniqueness check (for inner loops that have made the check once).
    pub fn newton_from_approximation(p: &NormalizedParams) -> Result<Self, FixedPointError> {
        let approx = approximate(p);
        let w0 = [approx[0] / p.ro, approx[1] / p.ro];
        let (w, iterations) = newton(p, w0)?;
        let z = [w[0] * p.ro, w[1] * p.ro];
        Ok(Self {
            z,
            approx,
            approx_error: norm([approx[0] - z[0], approx[1] - z[1]]) / norm(z),
            discriminant: discriminant(p),
            iterations,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference_at(xc: f64) -> NormalizedParams {
        NormalizedParams::reference().with_tool(xc, 2.0)
    }

    #[test]
    fn exact_fixed_point_satisfies_33() {
        for xc in [-1.8, -1.5, -1.45, -1.0, 0.5] {
            let p = reference_at(xc);
            let fp = FixedPoint::solve(&p).unwrap();
            // Residual of (33) itself (not scaled), relative to its largest term.
            let (z1, z2) = (fp.z[0], fp.z[1]);
            let s = p.s();
            let terms1 = [
                p.fy * p.ro,
                p.fy * z1,
                p.fy * p.xc * z2,
                s * 5.0 * z1.powi(3),
            ];
            let r1 = p.fy * (p.ro + z1 + p.xc * z2) + s * (5.0 * z1.powi(3) + 5.0 * z1 * z2 * z2);
            let r2 = p.fa() * (p.ro + z1 + p.xc * z2) + s * (5.0 * z1 * z1 * z2 + z2.powi(3));
            let scale = terms1.iter().fold(0.0_f64, |a, t| a.max(t.abs()));
            assert!(
                r1.abs() < 1e-13 * scale && r2.abs() < 1e-13 * scale,
                "{r1} {r2}"
            );
            assert!(fp.discriminant <= 0.0);
            // docs/model.md section 7: about (-0.26 ro, -0.03 ro) near xc = -1.5.
            assert!(z1 < 0.0 && z1.abs() < 0.5 * p.ro);
        }
    }

    #[test]
    fn approximation_tends_to_exact_as_sigma_grows() {
        let base = reference_at(-1.5);
        let errors: Vec<f64> = [3.4, 34.0, 340.0, 3400.0]
            .iter()
            .map(|&sigma| {
                let p = base.with_sigma(sigma, base.ro);
                FixedPoint::solve(&p).unwrap().approx_error
            })
            .collect();
        for pair in errors.windows(2) {
            assert!(pair[1] < 0.6 * pair[0], "{errors:?}");
        }
        assert!(errors[3] < 0.02, "{errors:?}");
    }

    #[test]
    fn newton_and_enumeration_agree_on_a_grid() {
        for i in 0..41 {
            for j in 0..21 {
                let xc = -3.0 + 0.15 * f64::from(i);
                let yc = -3.0 + 0.3 * f64::from(j);
                let p = NormalizedParams::reference().with_tool(xc, yc);
                let all = all_equilibria(&p).unwrap();
                assert_eq!(all.len(), 1, "xc {xc} yc {yc}: {all:?}");
                let fp = FixedPoint::newton_from_approximation(&p).unwrap();
                let d = norm([all[0][0] - fp.z[0], all[0][1] - fp.z[1]]);
                assert!(d < 1e-10 * norm(fp.z), "xc {xc} yc {yc}");
            }
        }
    }

    #[test]
    fn degenerate_force_ratio_is_an_error() {
        let mut p = reference_at(-1.5);
        p.fy = 0.0;
        assert_eq!(FixedPoint::solve(&p), Err(FixedPointError::Degenerate));
    }
}
