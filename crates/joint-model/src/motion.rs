//! The equations of motion as polynomial systems for `continuation`:
//! the 2-DOF system (29) in absolute coordinates `z`, the same in relative
//! coordinates `u = z - z~` (32), and the 3-DOF system (27) with the lead screw.
//! Each carries its eccentricity forcing `eps cos(Omega t)` (23)-(25).

use continuation::polynomial::{Monomial, PolynomialSystem};
use faer::Mat;
use nalgebra::{DMatrix, Dim, Matrix, RawStorage};

use crate::damping::modal_damping;
use crate::error::ModelError;
use crate::fixed_point::FixedPoint;
use crate::params::NormalizedParams;
use crate::stability::Linearization;

fn term(equation: usize, coefficient: f64, powers: &[u8]) -> Monomial {
    Monomial {
        equation,
        coefficient,
        powers: powers.to_vec(),
    }
}

/// The model always builds consistent sizes; a failure here is a bug in this file.
fn polynomial_error(e: continuation::polynomial::PolynomialError) -> ModelError {
    unreachable!("inconsistent polynomial system: {e}")
}

/// The model's own (nalgebra) matrix in the form `continuation` takes.
fn dense<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

/// The contact-layer cubic terms `S (5 z1^3 + 5 z1 z2^2)` and
/// `S (5 z1^2 z2 + z2^3)` of (29): equation, coefficient over `S`, powers.
const CONTACT_CUBIC: [(usize, f64, [u8; 2]); 4] = [
    (0, 5.0, [3, 0]),
    (0, 5.0, [1, 2]),
    (1, 5.0, [2, 1]),
    (1, 1.0, [0, 3]),
];

/// [`CONTACT_CUBIC`] at contact stiffness `s`, padded to `dofs` coordinates.
fn contact_cubic(s: f64, dofs: usize) -> Vec<Monomial> {
    let pad = |p: [u8; 2]| {
        let mut v = vec![0; dofs];
        v[..2].copy_from_slice(&p);
        v
    };
    CONTACT_CUBIC
        .into_iter()
        .map(|(eq, c, p)| Monomial {
            equation: eq,
            coefficient: s * c,
            powers: pad(p),
        })
        .collect()
}

/// The 2-DOF system (29) in absolute coordinates `z = (z1, z2)`:
/// linear stiffness K_in, the contact cubic, the load `-Q (fy, fa) ro` and the
/// forcing `-Q (fy, fa) eps cos(Omega t)`. The damping is that of the fixed point.
pub fn absolute(p: &NormalizedParams) -> Result<PolynomialSystem, ModelError> {
    let lin = Linearization::at(p)?;
    let (k_in, load) = absolute_statics_parts(p);
    let f = [p.q * p.fy, p.q * p.fa()];
    PolynomialSystem::new(
        dense(&lin.mass),
        dense(&lin.damping),
        dense2(k_in),
        contact_cubic(p.stiffness, 2),
        load.to_vec(),
        vec![-f[0] * p.eps, -f[1] * p.eps],
        p.omega,
    )
    .map_err(polynomial_error)
}

/// The static system of [`absolute`], `K_in z + N(z) = f0` (the same numbers),
/// without the fixed point its damping needs: for the residuals of an
/// equilibrium corrector (`SystemFamily::statics`). `p` is validated as
/// [`absolute`] does.
pub fn absolute_statics(p: &NormalizedParams) -> Result<PolynomialSystem, ModelError> {
    p.validate()?;
    let (k_in, load) = absolute_statics_parts(p);
    PolynomialSystem::statics(dense2(k_in), contact_cubic(p.stiffness, 2), load.to_vec())
        .map_err(polynomial_error)
}

/// Sets `sys`, a system of [`absolute_statics`] (at other parameters), to
/// `absolute_statics(p)` in place, bit for bit: K_in, the contact cubic's
/// coefficients and the load are all that change. `p` is validated as
/// [`absolute`] does; a system of another shape is built anew.
pub fn set_absolute_statics(
    p: &NormalizedParams,
    sys: &mut PolynomialSystem,
) -> Result<(), ModelError> {
    p.validate()?;
    let (stiffness, load) = absolute_statics_parts(p);
    let coefficients = CONTACT_CUBIC.map(|(_, c, _)| p.stiffness * c);
    if sys.set_statics(&stiffness, &coefficients, &load).is_err() {
        *sys = absolute_statics(p)?;
    }
    Ok(())
}

/// The stiffness K_in (row-major) and the load `-Q (fy, fa) ro` of (29).
fn absolute_statics_parts(p: &NormalizedParams) -> ([f64; 4], [f64; 2]) {
    let f = [p.q * p.fy, p.q * p.fa()];
    (
        row_major(&crate::stiffness::cutting(p)),
        [-f[0] * p.ro, -f[1] * p.ro],
    )
}

/// A 2 x 2 matrix's entries row by row, as the in-place setters take them.
fn row_major(m: &nalgebra::Matrix2<f64>) -> [f64; 4] {
    [m[(0, 0)], m[(0, 1)], m[(1, 0)], m[(1, 1)]]
}

/// A row-major 2 x 2 matrix as `continuation` takes it.
fn dense2(k: [f64; 4]) -> Mat<f64> {
    Mat::from_fn(2, 2, |i, j| k[2 * i + j])
}

/// The 2-DOF system (32) in relative coordinates `u = z - z~` about the fixed point:
/// stiffness K of (42), the quadratic terms that the shift creates, the cubic, and
/// the forcing; no constant load (u = 0 is the equilibrium).
pub fn relative(p: &NormalizedParams) -> Result<PolynomialSystem, ModelError> {
    relative_at(p, &Linearization::at(p)?)
}

/// [`relative`] about an already computed linearization of the same parameters.
pub fn relative_at(
    p: &NormalizedParams,
    lin: &Linearization,
) -> Result<PolynomialSystem, ModelError> {
    let shape = SHIFT_QUADRATIC
        .map(|(eq, _, _, powers)| (eq, powers))
        .into_iter()
        .chain(CONTACT_CUBIC.map(|(eq, _, powers)| (eq, powers)));
    let terms = shape
        .zip(relative_coefficients(p, lin))
        .map(|((eq, powers), c)| term(eq, c, &powers))
        .collect();
    PolynomialSystem::new(
        dense(&lin.mass),
        dense(&lin.damping),
        dense(&lin.stiffness),
        terms,
        vec![0.0; 2],
        relative_forcing(p).to_vec(),
        p.omega,
    )
    .map_err(polynomial_error)
}

/// Sets `sys`, a system of [`relative_at`] at other parameters, to
/// `relative_at(p, lin)` in place, bit for bit: the damping, the stiffness,
/// the coefficients of the quadratic terms (the cubic's are constant unless
/// the contact stiffness is the parameter) and the forcing change with the
/// parameters, the mass and the terms' powers do not. A system of another mass
/// (the mass ratio varied) or shape is built anew.
pub fn set_relative_at(
    p: &NormalizedParams,
    lin: &Linearization,
    sys: &mut PolynomialSystem,
) -> Result<(), ModelError> {
    let same_mass = sys.mass().nrows() == 2
        && (0..2).all(|i| (0..2).all(|j| sys.mass()[(i, j)] == lin.mass[(i, j)]));
    if !same_mass || sys.terms().len() != RELATIVE_TERMS || sys.first_order().is_none() {
        *sys = relative_at(p, lin)?;
        return Ok(());
    }
    let coefficients = relative_coefficients(p, lin);
    sys.set_statics(&row_major(&lin.stiffness), &coefficients, &[0.0; 2])
        .and_then(|()| sys.set_dynamics(&row_major(&lin.damping), &relative_forcing(p), p.omega))
        .map_err(polynomial_error)
}

/// The quadratic terms the shift to the fixed point `z~` makes of the cubic:
/// `(equation, factor, k, powers)`, the coefficient `factor s z~_k`.
const SHIFT_QUADRATIC: [(usize, f64, usize, [u8; 2]); 6] = [
    (0, 15.0, 0, [2, 0]),
    (0, 10.0, 1, [1, 1]),
    (0, 5.0, 0, [0, 2]),
    (1, 5.0, 1, [2, 0]),
    (1, 10.0, 0, [1, 1]),
    (1, 3.0, 1, [0, 2]),
];

/// The nonlinear terms of [`relative_at`]: the shift's quadratic ones, then the
/// contact's cubic ones.
const RELATIVE_TERMS: usize = SHIFT_QUADRATIC.len() + CONTACT_CUBIC.len();

/// The coefficients of [`relative_at`]'s nonlinear terms, in their order: the
/// shift's quadratic ones `factor s z~_k`, then the contact's cubic ones.
fn relative_coefficients(p: &NormalizedParams, lin: &Linearization) -> [f64; RELATIVE_TERMS] {
    let (s, z) = (p.stiffness, lin.fixed_point.z);
    let mut coefficients = [0.0; RELATIVE_TERMS];
    let (quadratic, cubic) = coefficients.split_at_mut(SHIFT_QUADRATIC.len());
    for (c, (_, factor, k, _)) in quadratic.iter_mut().zip(SHIFT_QUADRATIC) {
        *c = factor * s * z[k];
    }
    for (c, (_, factor, _)) in cubic.iter_mut().zip(CONTACT_CUBIC) {
        *c = s * factor;
    }
    coefficients
}

/// The forcing amplitudes `-Q (fy, fa) eps` of (32).
fn relative_forcing(p: &NormalizedParams) -> [f64; 2] {
    [-p.q * p.fy * p.eps, -p.q * p.fa() * p.eps]
}

/// The equilibrium `(z1, z2, z3)` of the 3-DOF system (27).
///
/// Eliminating z3 from the third equation at rest, `cs (z3 - ys z2) = fx Q (ro + z1 +
/// xc z2)`, turns the second into (33) with fa replaced by fa - fx ys, that is with
/// yc replaced by yc - ys; the first is unchanged.
pub fn three_dof_equilibrium(p: &NormalizedParams) -> Result<[f64; 3], ModelError> {
    if p.cs <= 0.0 {
        return Err(crate::params::ParamError::NotPositive {
            name: "cs",
            value: p.cs,
        }
        .into());
    }
    let [z1, z2] = FixedPoint::solve(&p.with_tool(p.xc, p.yc - p.ys))?.z;
    let z3 = p.ys * z2 + p.fx * p.q * (p.ro + z1 + p.xc * z2) / p.cs;
    Ok([z1, z2, z3])
}

/// The 3-DOF system (27) in absolute coordinates `(z1, z2, z3)` with the lead screw
/// (ys, cs); M = diag(m1, m2, m1) and a 3x3 modal damping matrix built from the
/// elastic stiffness (contact layer plus screw) at the 3-DOF fixed point.
///
/// The screw must be stiff (`cs > 0`), or the longitudinal motion has no
/// restoring force and no undamped frequency.
pub fn three_dof(p: &NormalizedParams) -> Result<PolynomialSystem, ModelError> {
    let [z1, z2, _] = three_dof_equilibrium(p)?;
    let (q, cs, ys) = (p.q, p.cs, p.ys);
    let k_contact = crate::stiffness::elastic(p, [z1, z2]);
    let mut elastic = DMatrix::zeros(3, 3);
    elastic.view_mut((0, 0), (2, 2)).copy_from(&k_contact);
    elastic[(1, 1)] += cs * ys * ys;
    elastic[(1, 2)] -= cs * ys;
    elastic[(2, 1)] -= cs * ys;
    elastic[(2, 2)] += cs;
    let mass = DMatrix::from_diagonal(&nalgebra::dvector![p.m1, p.m2, p.m1]);
    let damping = modal_damping(&mass, &elastic, p.zeta)?;
    let fa = p.fa();
    let mut stiffness = DMatrix::from_row_slice(
        3,
        3,
        &[
            q * p.fy,
            q * p.fy * p.xc,
            0.0,
            q * fa,
            q * fa * p.xc,
            0.0,
            -q * p.fx,
            -q * p.fx * p.xc,
            0.0,
        ],
    );
    stiffness[(1, 1)] += cs * ys * ys;
    stiffness[(1, 2)] -= cs * ys;
    stiffness[(2, 1)] -= cs * ys;
    stiffness[(2, 2)] += cs;
    let cut = [-q * p.fy, -q * fa, q * p.fx];
    PolynomialSystem::new(
        dense(&mass),
        dense(&damping),
        dense(&stiffness),
        contact_cubic(p.stiffness, 3),
        cut.iter().map(|c| c * p.ro).collect(),
        cut.iter().map(|c| c * p.eps).collect(),
        p.omega,
    )
    .map_err(polynomial_error)
}

#[cfg(test)]
mod tests {
    use super::*;
    use continuation::vector_field::{Jacobian, VectorField};

    fn reference() -> NormalizedParams {
        let mut p = NormalizedParams::reference();
        p.eps = 0.3 * p.ro;
        p.omega = 1.1;
        p
    }

    fn jacobian_matches_finite_differences(sys: &PolynomialSystem, x: &[f64]) {
        let field = sys.first_order().unwrap();
        let n = field.dim();
        let mut jac = vec![0.0; n * n];
        field.jacobian(0.3, x, &mut jac);
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        for j in 0..n {
            let h = 1e-6 * x[j].abs().max(1e-6);
            let mut xp = x.to_vec();
            let mut xm = x.to_vec();
            xp[j] += h;
            xm[j] -= h;
            field.eval(0.3, &xp, &mut fp);
            field.eval(0.3, &xm, &mut fm);
            for i in 0..n {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let scale = jac.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
                assert!(
                    (fd - jac[i * n + j]).abs() < 1e-6 * scale,
                    "({i},{j}) {fd} {}",
                    jac[i * n + j]
                );
            }
        }
    }

    #[test]
    fn jacobians_match_finite_differences() {
        let p = reference();
        let ro = p.ro;
        jacobian_matches_finite_differences(
            &relative(&p).unwrap(),
            &[0.2 * ro, -0.1 * ro, 0.05 * ro, 0.3 * ro],
        );
        jacobian_matches_finite_differences(
            &absolute(&p).unwrap(),
            &[-0.2 * ro, -0.04 * ro, 0.05 * ro, 0.1 * ro],
        );
        let mut p3 = p;
        p3.cs = 0.7;
        p3.ys = 0.2;
        let x3 = [
            -0.2 * ro,
            -0.04 * ro,
            0.1 * ro,
            0.05 * ro,
            0.1 * ro,
            -0.1 * ro,
        ];
        jacobian_matches_finite_differences(&three_dof(&p3).unwrap(), &x3);
    }

    #[test]
    fn equilibria_are_rest_points_of_the_systems() {
        let p = reference();
        let fp = FixedPoint::solve(&p).unwrap();
        let scale = p.q * p.fy * p.ro;
        let mut r = [0.0; 3];
        absolute(&p).unwrap().static_residual(&fp.z, &mut r[..2]);
        assert!(r[..2].iter().all(|v| v.abs() < 1e-12 * scale), "{r:?}");
        relative(&p)
            .unwrap()
            .static_residual(&[0.0, 0.0], &mut r[..2]);
        assert!(r[..2].iter().all(|v| *v == 0.0));
        let mut p3 = p;
        p3.cs = 0.7;
        p3.ys = 0.2;
        let z = three_dof_equilibrium(&p3).unwrap();
        three_dof(&p3).unwrap().static_residual(&z, &mut r);
        assert!(r.iter().all(|v| v.abs() < 1e-12 * scale), "{r:?}");
        p3.cs = 0.0;
        assert!(three_dof(&p3).is_err());
    }

    /// Each parameter in turn set to `value * scale + offset` for each scale,
    /// from `base`: the system `set` updates in place (from the one before) is,
    /// bit for bit, the one `build` makes anew.
    fn same_in_place(
        base: NormalizedParams,
        scales: [f64; 3],
        offset: f64,
        build: fn(&NormalizedParams) -> Result<PolynomialSystem, ModelError>,
        set: impl Fn(&NormalizedParams, &mut PolynomialSystem) -> Result<(), ModelError>,
    ) {
        use crate::family::Parameter;
        for parameter in Parameter::ALL {
            let mut sys = build(&base).unwrap();
            for scale in scales {
                let p = parameter.set(base, parameter.get(&base) * scale + offset);
                set(&p, &mut sys).unwrap();
                let fresh = build(&p).unwrap();
                assert_eq!(format!("{sys:?}"), format!("{fresh:?}"), "{parameter}");
            }
        }
    }

    /// The statics set in place from a system at other parameters are the
    /// statics built anew, bit for bit, for every parameter varied (sigma moves
    /// the contact cubic's coefficients too); bad parameters are refused.
    #[test]
    fn absolute_statics_set_in_place_are_the_new_ones() {
        let base = reference().with_tool(-1.8, 2.0);
        same_in_place(base, [1.1, 0.7, 1.3], 0.01, absolute_statics, |p, sys| {
            set_absolute_statics(p, sys)
        });
        let mut bad = reference();
        bad.m1 = -1.0;
        let mut sys = absolute_statics(&base).unwrap();
        assert!(set_absolute_statics(&bad, &mut sys).is_err());
    }

    /// The relative system set in place from one at other parameters is the
    /// one built anew, bit for bit, for every parameter varied (the mass ratio
    /// by a new build); a system of another shape is replaced.
    #[test]
    fn the_relative_system_set_in_place_is_the_new_one() {
        let base = reference().with_tool(-1.5, 2.0);
        same_in_place(base, [1.02, 0.97, 1.05], 0.001, relative, |p, sys| {
            set_relative_at(p, &Linearization::at(p)?, sys)
        });
        let mut other = absolute_statics(&base).unwrap();
        let lin = Linearization::at(&base).unwrap();
        set_relative_at(&base, &lin, &mut other).unwrap();
        assert_eq!(
            format!("{other:?}"),
            format!("{:?}", relative(&base).unwrap())
        );
    }

    /// The equilibrium corrector's static system gives the whole system's
    /// residual and tangent stiffness bit for bit, and has no dynamics.
    #[test]
    fn absolute_statics_are_the_absolute_system_s() {
        for (xc, yc) in [(-1.8, 2.0), (-1.2, 1.4), (0.5, -2.0)] {
            let p = reference().with_tool(xc, yc);
            let (whole, statics) = (absolute(&p).unwrap(), absolute_statics(&p).unwrap());
            assert!(statics.first_order().is_none());
            let z = FixedPoint::solve(&p).unwrap().z;
            for u in [z, [0.3 * p.ro, -0.7 * p.ro], [-1.1 * p.ro, 0.02 * p.ro]] {
                let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
                whole.static_residual(&u, &mut a);
                statics.static_residual(&u, &mut b);
                assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
                let (mut ka, mut kb) = ([0.0; 4], [0.0; 4]);
                whole.tangent_stiffness(&u, &mut ka);
                statics.tangent_stiffness(&u, &mut kb);
                assert_eq!(ka.map(f64::to_bits), kb.map(f64::to_bits));
            }
        }
        let mut bad = reference();
        bad.m1 = -1.0;
        assert!(absolute(&bad).is_err() && absolute_statics(&bad).is_err());
    }

    #[test]
    fn relative_system_is_the_absolute_one_shifted() {
        // N_rel(u) + K u = N_abs(z~ + u) + K_in (z~ + u) - N_abs(z~) - K_in z~,
        // an algebraic identity checked at random points.
        let p = reference();
        let abs = absolute(&p).unwrap();
        let rel = relative(&p).unwrap();
        let z = FixedPoint::solve(&p).unwrap().z;
        for k in 0..20 {
            let t = f64::from(k);
            let u = [0.4 * p.ro * t.sin(), 0.3 * p.ro * (1.7 * t).cos()];
            let (mut a, mut a0, mut r) = ([0.0; 2], [0.0; 2], [0.0; 2]);
            abs.static_residual(&[z[0] + u[0], z[1] + u[1]], &mut a);
            abs.static_residual(&z, &mut a0);
            rel.static_residual(&u, &mut r);
            for i in 0..2 {
                assert!((a[i] - a0[i] - r[i]).abs() < 1e-9 * p.q * p.fy * p.ro);
            }
        }
    }
}
