//! Second-order polynomial systems: the form in which a mechanical model hands
//! itself to harmonic balance, the integrators and the equilibrium solver.
//!
//! ```text
//! M u'' + C u' + K u + sum_k c_k prod_j u_j^(p_kj) = f0 + F cos(Omega t)
//! ```
//!
//! The traveling joint's equations (29) and (32) of Ravve et al. (1997) have exactly
//! this shape (quadratic and cubic contact terms, a constant cutting load and the
//! eccentricity forcing), but nothing here knows that.

use faer::{Mat, MatRef};

use crate::linear::DenseLu;
use crate::vector_field::{Jacobian, VectorField};

/// One polynomial term `coefficient * prod_j u_j^powers[j]` in equation `equation`.
#[derive(Debug, Clone, PartialEq)]
pub struct Monomial {
    /// The row (equation) the term appears in.
    pub equation: usize,
    /// The coefficient `c_k`.
    pub coefficient: f64,
    /// The power of each coordinate, one per degree of freedom.
    pub powers: Vec<u8>,
}

/// A polynomial system that cannot be built as given.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PolynomialError {
    /// Matrices or vectors of different sizes.
    #[error("`{what}` has size {got}, expected {expected}")]
    Size {
        what: &'static str,
        got: usize,
        expected: usize,
    },
    /// More degrees of freedom than the evaluators hold without allocating.
    #[error("{dofs} degrees of freedom, at most {MAX_DOFS} are supported")]
    TooManyDofs { dofs: usize },
    /// A power above [`MAX_POWER`], or a term naming a missing equation.
    #[error("term {index} is malformed (equation {equation}, powers {powers:?})")]
    Term {
        index: usize,
        equation: usize,
        powers: Vec<u8>,
    },
}

/// The largest number of degrees of freedom evaluated without allocating.
pub const MAX_DOFS: usize = 8;

/// The largest power of one coordinate in a monomial.
pub const MAX_POWER: usize = 5;

/// `u_j^p` for every coordinate and power, computed once per evaluation point so
/// that every monomial is a product of table look-ups.
struct Powers([[f64; MAX_POWER + 1]; MAX_DOFS]);

impl Powers {
    fn new(u: &[f64]) -> Self {
        let mut table = [[1.0; MAX_POWER + 1]; MAX_DOFS];
        for (row, &x) in table.iter_mut().zip(u) {
            for p in 1..=MAX_POWER {
                row[p] = row[p - 1] * x;
            }
        }
        Self(table)
    }
}

/// `u_j^p` of every coordinate and power at a batch of points, each power's
/// values at all the points contiguous: a monomial is then one pass over the
/// points ([`PolynomialSystem::add_nonlinear_forces`]), the same products as
/// [`Powers`] gives at each point.
#[derive(Debug, Clone, Default)]
pub(crate) struct PowerTable {
    points: usize,
    /// `u_d^p` of point `j` at `(d * (MAX_POWER + 1) + p) * points + j`.
    values: Vec<f64>,
    /// A monomial's values at the points, before they are added.
    scratch: Vec<f64>,
}

impl PowerTable {
    /// The powers at `points` points of `dofs` coordinates, coordinate `d` of
    /// point `j` at `coordinates[d * points + j]`.
    pub(crate) fn fill(&mut self, coordinates: &[f64], dofs: usize, points: usize) {
        let rows = MAX_POWER + 1;
        self.points = points;
        if points == 0 {
            return;
        }
        self.values.resize(dofs * rows * points, 0.0);
        self.scratch.resize(points, 0.0);
        for (d, u) in coordinates.chunks_exact(points).take(dofs).enumerate() {
            let table = &mut self.values[d * rows * points..(d + 1) * rows * points];
            let (first, higher) = table.split_at_mut(points);
            first.fill(1.0);
            let mut previous: &[f64] = first;
            for row in higher.chunks_exact_mut(points) {
                for ((v, &below), &x) in row.iter_mut().zip(previous).zip(u) {
                    *v = below * x;
                }
                previous = row;
            }
        }
    }

    /// The values of `u_d^p` at the points.
    fn row(&self, d: usize, p: u8) -> &[f64] {
        let start = (d * (MAX_POWER + 1) + usize::from(p)) * self.points;
        &self.values[start..start + self.points]
    }

    /// Adds every term of `terms` at every point to `out`, the values of slot
    /// `k` at `out[k * points..]`: per point the products and sums of
    /// [`Term::value`] in the same order.
    fn add(&mut self, terms: &[Term], dofs: usize, out: &mut [f64]) {
        let s = self.points;
        let mut scratch = std::mem::take(&mut self.scratch);
        for t in terms {
            scratch.fill(t.coefficient);
            for (d, &p) in t.powers.iter().enumerate().take(dofs) {
                // A zeroth power multiplies by exactly one.
                if p > 0 {
                    for (v, &x) in scratch.iter_mut().zip(self.row(d, p)) {
                        *v *= x;
                    }
                }
            }
            for (o, &v) in out[t.slot * s..(t.slot + 1) * s].iter_mut().zip(&scratch) {
                *o += v;
            }
        }
        self.scratch = scratch;
    }
}

/// A monomial in evaluation form: where it adds, its coefficient, inline powers.
#[derive(Debug, Clone, PartialEq)]
struct Term {
    /// The output slot: the equation (force) or `equation * N + j` (Jacobian).
    slot: usize,
    coefficient: f64,
    powers: [u8; MAX_DOFS],
}

impl Term {
    fn value(&self, pw: &Powers, dofs: usize) -> f64 {
        let mut v = self.coefficient;
        for (row, &p) in pw.0.iter().zip(&self.powers).take(dofs) {
            v *= row[usize::from(p)];
        }
        v
    }
}

/// `M u'' + C u' + K u + N(u) = f0 + F cos(Omega t)` with polynomial `N`.
///
/// Built once by [`PolynomialSystem::new`], which checks the sizes, compiles the
/// monomials and their derivatives into flat evaluation form, and inverts the mass
/// matrix (the one inversion every first-order and Floquet computation shares).
#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialSystem {
    mass: Mat<f64>,
    damping: Mat<f64>,
    stiffness: Mat<f64>,
    /// `M^-1`, `M^-1 K` and `M^-1 C`; `None` when `M` is singular.
    inverted: Option<Inverted>,
    terms: Vec<Monomial>,
    load: Vec<f64>,
    forcing: Vec<f64>,
    forcing_frequency: f64,
    force_terms: Vec<Term>,
    jacobian_terms: Vec<Term>,
}

impl PolynomialSystem {
    /// The system `M u'' + C u' + K u + N(u) = f0 + F cos(Omega t)`.
    ///
    /// ```
    /// use continuation::polynomial::{Monomial, PolynomialSystem};
    /// // u'' + 0.1 u' + u + u^3 = 0.5 cos(1.2 t)
    /// let duffing = PolynomialSystem::new(
    ///     faer::mat![[1.0]],
    ///     faer::mat![[0.1]],
    ///     faer::mat![[1.0]],
    ///     vec![Monomial { equation: 0, coefficient: 1.0, powers: vec![3] }],
    ///     vec![0.0],
    ///     vec![0.5],
    ///     1.2,
    /// )
    /// .unwrap();
    /// assert_eq!((duffing.dofs(), duffing.degree()), (1, 3));
    /// ```
    pub fn new(
        mass: Mat<f64>,
        damping: Mat<f64>,
        stiffness: Mat<f64>,
        terms: Vec<Monomial>,
        load: Vec<f64>,
        forcing: Vec<f64>,
        forcing_frequency: f64,
    ) -> Result<Self, PolynomialError> {
        let mut sys = Self::compiled(
            mass,
            damping,
            stiffness,
            terms,
            load,
            forcing,
            forcing_frequency,
        )?;
        sys.inverted = Inverted::of(&sys.mass, &sys.damping, &sys.stiffness);
        Ok(sys)
    }

    /// The static system `K u + N(u) = f0` alone: zero mass and damping, no
    /// forcing and so no first-order form ([`PolynomialSystem::first_order`] is
    /// `None`). What an equilibrium corrector evaluates, without the inversion of
    /// the mass matrix [`PolynomialSystem::new`] makes.
    pub fn statics(
        stiffness: Mat<f64>,
        terms: Vec<Monomial>,
        load: Vec<f64>,
    ) -> Result<Self, PolynomialError> {
        let n = stiffness.nrows();
        Self::compiled(
            Mat::zeros(n, n),
            Mat::zeros(n, n),
            stiffness,
            terms,
            load,
            vec![0.0; n],
            0.0,
        )
    }

    /// Sets the static part of this system in place: the stiffness `K`
    /// (row-major `N x N`), the coefficients of its nonlinear terms (in the order
    /// of [`PolynomialSystem::terms`], their powers kept) and the load `f0`. The
    /// result is, bit for bit, the system built anew with these numbers, without
    /// its allocations: what an equilibrium corrector needs at each new parameter
    /// value (see [`crate::family::SystemFamily::update_statics`]). `M^-1 K` is
    /// recomputed when the system has a first-order form.
    ///
    /// Fails, leaving the system as it was, when a size does not match.
    pub fn set_statics(
        &mut self,
        stiffness: &[f64],
        coefficients: &[f64],
        load: &[f64],
    ) -> Result<(), PolynomialError> {
        let n = self.dofs();
        check_sizes([
            ("stiffness", stiffness.len(), n * n),
            ("coefficients", coefficients.len(), self.terms.len()),
            ("load", load.len(), n),
        ])?;
        for (k, &v) in stiffness.iter().enumerate() {
            self.stiffness[(k / n, k % n)] = v;
        }
        self.load.copy_from_slice(load);
        let mut jacobian = self.jacobian_terms.iter_mut();
        for ((m, force), &c) in self
            .terms
            .iter_mut()
            .zip(&mut self.force_terms)
            .zip(coefficients)
        {
            m.coefficient = c;
            force.coefficient = c;
            for &p in m.powers.iter().filter(|&&p| p > 0) {
                if let Some(d) = jacobian.next() {
                    d.coefficient = c * f64::from(p);
                }
            }
        }
        if let Some(inverted) = &mut self.inverted {
            product(&inverted.minv, &self.stiffness, &mut inverted.minv_k);
        }
        Ok(())
    }

    /// Sets the damping `C` (row-major `N x N`), the forcing amplitudes `F` and
    /// frequency `Omega` of this system in place: with [`set_statics`], every
    /// number but the mass, for a model whose mass does not change with the
    /// parameter (see [`crate::family::SystemFamily::update_system`]). The result
    /// is, bit for bit, the system built anew with these numbers; `M^-1 C` is
    /// recomputed when the system has a first-order form.
    ///
    /// Fails, leaving the system as it was, when a size does not match.
    ///
    /// [`set_statics`]: PolynomialSystem::set_statics
    pub fn set_dynamics(
        &mut self,
        damping: &[f64],
        forcing: &[f64],
        forcing_frequency: f64,
    ) -> Result<(), PolynomialError> {
        let n = self.dofs();
        check_sizes([
            ("damping", damping.len(), n * n),
            ("forcing", forcing.len(), n),
        ])?;
        for (k, &v) in damping.iter().enumerate() {
            self.damping[(k / n, k % n)] = v;
        }
        self.forcing.copy_from_slice(forcing);
        self.forcing_frequency = forcing_frequency;
        if let Some(inverted) = &mut self.inverted {
            product(&inverted.minv, &self.damping, &mut inverted.minv_c);
        }
        Ok(())
    }

    /// The system with its sizes checked and its monomials compiled, not yet
    /// inverted.
    fn compiled(
        mass: Mat<f64>,
        damping: Mat<f64>,
        stiffness: Mat<f64>,
        terms: Vec<Monomial>,
        load: Vec<f64>,
        forcing: Vec<f64>,
        forcing_frequency: f64,
    ) -> Result<Self, PolynomialError> {
        let n = mass.nrows();
        if n > MAX_DOFS {
            return Err(PolynomialError::TooManyDofs { dofs: n });
        }
        let sizes = [
            ("mass columns", mass.ncols()),
            ("damping rows", damping.nrows()),
            ("damping columns", damping.ncols()),
            ("stiffness rows", stiffness.nrows()),
            ("stiffness columns", stiffness.ncols()),
            ("load", load.len()),
            ("forcing", forcing.len()),
        ];
        for (what, got) in sizes {
            if got != n {
                return Err(PolynomialError::Size {
                    what,
                    got,
                    expected: n,
                });
            }
        }
        let mut force_terms = Vec::with_capacity(terms.len());
        let mut jacobian_terms = Vec::new();
        for (index, m) in terms.iter().enumerate() {
            let ok = m.equation < n
                && m.powers.len() == n
                && m.powers.iter().all(|&p| usize::from(p) <= MAX_POWER);
            if !ok {
                return Err(PolynomialError::Term {
                    index,
                    equation: m.equation,
                    powers: m.powers.clone(),
                });
            }
            let mut powers = [0u8; MAX_DOFS];
            powers[..n].copy_from_slice(&m.powers);
            force_terms.push(Term {
                slot: m.equation,
                coefficient: m.coefficient,
                powers,
            });
            for j in (0..n).filter(|&j| powers[j] > 0) {
                let mut d = powers;
                d[j] -= 1;
                jacobian_terms.push(Term {
                    slot: m.equation * n + j,
                    coefficient: m.coefficient * f64::from(powers[j]),
                    powers: d,
                });
            }
        }
        Ok(Self {
            mass,
            damping,
            stiffness,
            inverted: None,
            terms,
            load,
            forcing,
            forcing_frequency,
            force_terms,
            jacobian_terms,
        })
    }

    /// An unforced system with no constant load.
    pub fn autonomous(
        mass: Mat<f64>,
        damping: Mat<f64>,
        stiffness: Mat<f64>,
        terms: Vec<Monomial>,
    ) -> Result<Self, PolynomialError> {
        let n = mass.nrows();
        Self::new(
            mass,
            damping,
            stiffness,
            terms,
            vec![0.0; n],
            vec![0.0; n],
            0.0,
        )
    }

    /// Degrees of freedom `N`.
    pub fn dofs(&self) -> usize {
        self.mass.nrows()
    }

    /// Mass matrix `M`.
    pub fn mass(&self) -> &Mat<f64> {
        &self.mass
    }

    /// Damping matrix `C`.
    pub fn damping(&self) -> &Mat<f64> {
        &self.damping
    }

    /// Linear stiffness `K`.
    pub fn stiffness(&self) -> &Mat<f64> {
        &self.stiffness
    }

    /// `M^-1`, computed once when the system was built; `None` when `M` is
    /// singular to working precision.
    pub fn inverse_mass(&self) -> Option<MatRef<'_, f64>> {
        let n = self.dofs();
        let inverted = self.inverted.as_ref()?;
        Some(MatRef::from_row_major_slice(&inverted.minv, n, n))
    }

    /// The nonlinear terms as given.
    pub fn terms(&self) -> &[Monomial] {
        &self.terms
    }

    /// Constant load `f0`.
    pub fn load(&self) -> &[f64] {
        &self.load
    }

    /// Forcing amplitudes `F`.
    pub fn forcing(&self) -> &[f64] {
        &self.forcing
    }

    /// Forcing frequency `Omega`.
    pub fn forcing_frequency(&self) -> f64 {
        self.forcing_frequency
    }

    /// The highest total degree of the nonlinear terms (1 when there are none).
    pub fn degree(&self) -> usize {
        self.terms
            .iter()
            .map(|m| m.powers.iter().map(|&p| usize::from(p)).sum())
            .max()
            .unwrap_or(1)
    }

    /// Whether the system carries harmonic forcing.
    pub fn is_forced(&self) -> bool {
        self.forcing.iter().any(|&f| f != 0.0)
    }

    /// Adds `N(u)` to `out` (length `N`).
    pub fn add_nonlinear_force(&self, u: &[f64], out: &mut [f64]) {
        let (pw, n) = (Powers::new(u), self.dofs());
        for t in &self.force_terms {
            out[t.slot] += t.value(&pw, n);
        }
    }

    /// Adds `dN/du` to `jac` (row-major `N x N`).
    pub fn add_nonlinear_jacobian(&self, u: &[f64], jac: &mut [f64]) {
        let (pw, n) = (Powers::new(u), self.dofs());
        for t in &self.jacobian_terms {
            jac[t.slot] += t.value(&pw, n);
        }
    }

    /// [`PolynomialSystem::add_nonlinear_force`] at every point of `powers`:
    /// `N_i` of point `j` added to `out[i * points + j]`, the same number as at
    /// the point alone.
    pub(crate) fn add_nonlinear_forces(&self, powers: &mut PowerTable, out: &mut [f64]) {
        powers.add(&self.force_terms, self.dofs(), out);
    }

    /// [`PolynomialSystem::add_nonlinear_jacobian`] at every point of
    /// `powers`: `dN_i/du_l` of point `j` added to `out[(i * N + l) * points + j]`.
    pub(crate) fn add_nonlinear_jacobians(&self, powers: &mut PowerTable, out: &mut [f64]) {
        powers.add(&self.jacobian_terms, self.dofs(), out);
    }

    /// The static residual `K u + N(u) - f0`, whose zeros are the equilibria.
    pub fn static_residual(&self, u: &[f64], out: &mut [f64]) {
        let n = self.dofs();
        for (i, o) in out.iter_mut().enumerate().take(n) {
            *o = (0..n).map(|j| self.stiffness[(i, j)] * u[j]).sum::<f64>() - self.load[i];
        }
        self.add_nonlinear_force(u, out);
    }

    /// The tangent stiffness `K + dN/du` at `u` (row-major).
    pub fn tangent_stiffness(&self, u: &[f64], out: &mut [f64]) {
        let n = self.dofs();
        for (k, o) in out.iter_mut().enumerate().take(n * n) {
            *o = self.stiffness[(k / n, k % n)];
        }
        self.add_nonlinear_jacobian(u, out);
    }

    /// The first-order form `x = (u, u')` as a vector field (no computation: the
    /// matrices it needs were prepared with the system).
    ///
    /// Fails when `M` is singular.
    pub fn first_order(&self) -> Option<FirstOrder<'_>> {
        let inverted = self.inverted.as_ref()?;
        Some(FirstOrder {
            system: self,
            minv: &inverted.minv,
            minv_k: &inverted.minv_k,
            minv_c: &inverted.minv_c,
        })
    }
}

/// The first `(what, got, expected)` whose length is not the expected one, as
/// an error (the in-place setters check all before they change anything).
fn check_sizes<const N: usize>(
    sizes: [(&'static str, usize, usize); N],
) -> Result<(), PolynomialError> {
    match sizes
        .into_iter()
        .find(|&(_, got, expected)| got != expected)
    {
        Some((what, got, expected)) => Err(PolynomialError::Size {
            what,
            got,
            expected,
        }),
        None => Ok(()),
    }
}

/// `M^-1`, `M^-1 K` and `M^-1 C`, row-major, for the first-order form.
#[derive(Debug, Clone, PartialEq)]
struct Inverted {
    minv: Vec<f64>,
    minv_k: Vec<f64>,
    minv_c: Vec<f64>,
}

impl Inverted {
    /// The inverse of `mass` by faer's partial-pivoting LU (one solve per unit
    /// column) and its products with `stiffness` and `damping`; `None` when a
    /// pivot of `mass` is below `1e-14` of the largest.
    fn of(mass: &Mat<f64>, damping: &Mat<f64>, stiffness: &Mat<f64>) -> Option<Self> {
        let n = mass.nrows();
        let mut lu = DenseLu::new(n);
        lu.matrix().copy_from(mass);
        lu.factor().ok()?;
        let mut minv = vec![0.0; n * n];
        let mut column = vec![0.0; n];
        for j in 0..n {
            column.fill(0.0);
            column[j] = 1.0;
            lu.solve_in_place(&mut column);
            for (i, &v) in column.iter().enumerate() {
                minv[i * n + j] = v;
            }
        }
        let (mut minv_k, mut minv_c) = (vec![0.0; n * n], vec![0.0; n * n]);
        product(&minv, stiffness, &mut minv_k);
        product(&minv, damping, &mut minv_c);
        Some(Self {
            minv,
            minv_k,
            minv_c,
        })
    }
}

/// Writes `M^-1 b` (row-major, `minv` row-major) into `out`: the in-place
/// setters recompute only the product of the matrix they changed.
fn product(minv: &[f64], b: &Mat<f64>, out: &mut [f64]) {
    let n = b.nrows();
    for (k, o) in out.iter_mut().enumerate() {
        let (i, j) = (k / n, k % n);
        *o = (0..n).map(|l| minv[i * n + l] * b[(l, j)]).sum();
    }
}

/// The first-order form `u' = v`, `v' = M^-1 (f0 + F cos Omega t - C v - K u - N(u))`,
/// reading `M^-1`, `M^-1 K` and `M^-1 C` (row-major) from its system.
#[derive(Debug, Clone)]
pub struct FirstOrder<'a> {
    system: &'a PolynomialSystem,
    minv: &'a [f64],
    minv_k: &'a [f64],
    minv_c: &'a [f64],
}

impl FirstOrder<'_> {
    /// The second-order system this field was built from.
    pub fn system(&self) -> &PolynomialSystem {
        self.system
    }
}

impl VectorField for FirstOrder<'_> {
    fn dim(&self) -> usize {
        2 * self.system.dofs()
    }

    fn eval(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let s = self.system;
        let n = s.dofs();
        let (u, v) = x.split_at(n);
        let mut force = [0.0; MAX_DOFS];
        s.add_nonlinear_force(u, &mut force[..n]);
        let phase = if s.is_forced() {
            (s.forcing_frequency * t).cos()
        } else {
            0.0
        };
        for (i, f) in force.iter_mut().enumerate().take(n) {
            *f = s.load[i] + s.forcing[i] * phase - *f;
        }
        dx[..n].copy_from_slice(v);
        for i in 0..n {
            let row = i * n..(i + 1) * n;
            let (mi, mk, mc) = (
                &self.minv[row.clone()],
                &self.minv_k[row.clone()],
                &self.minv_c[row],
            );
            let mut acc = 0.0;
            for j in 0..n {
                acc += mi[j] * force[j] - mk[j] * u[j] - mc[j] * v[j];
            }
            dx[n + i] = acc;
        }
    }
}

impl Jacobian for FirstOrder<'_> {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        let s = self.system;
        let n = s.dofs();
        let dim = 2 * n;
        let mut dn = [0.0; MAX_DOFS * MAX_DOFS];
        s.add_nonlinear_jacobian(&x[..n], &mut dn[..n * n]);
        jac[..dim * dim].fill(0.0);
        for i in 0..n {
            jac[i * dim + n + i] = 1.0;
            for j in 0..n {
                let mut dk = self.minv_k[i * n + j];
                for l in 0..n {
                    dk += self.minv[i * n + l] * dn[l * n + j];
                }
                jac[(n + i) * dim + j] = -dk;
                jac[(n + i) * dim + n + j] = -self.minv_c[i * n + j];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn duffing_pair(k: f64, c: f64, f0: f64) -> PolynomialSystem {
        PolynomialSystem::new(
            faer::mat![[2.0, 0.1], [0.1, 1.0]],
            faer::mat![[0.1, 0.0], [0.0, 0.2]],
            faer::mat![[k, -0.5], [-0.5, 2.0 * k]],
            vec![
                Monomial {
                    equation: 0,
                    coefficient: c,
                    powers: vec![3, 0],
                },
                Monomial {
                    equation: 1,
                    coefficient: -c,
                    powers: vec![1, 2],
                },
            ],
            vec![f0, -f0],
            vec![0.3, 0.0],
            1.2,
        )
        .unwrap()
    }

    /// The batch evaluation gives each point's force and Jacobian as the
    /// evaluation at the point alone does, bit for bit, for a system with terms
    /// of degree 1 to 5 in three coordinates (zeroth powers among them).
    #[test]
    fn the_batch_gives_each_point_alone_bit_for_bit() {
        let term = |equation, coefficient, powers: [u8; 3]| Monomial {
            equation,
            coefficient,
            powers: powers.to_vec(),
        };
        let eye = || Mat::from_fn(3, 3, |i, j| if i == j { 1.0 } else { 0.0 });
        let sys = PolynomialSystem::new(
            eye(),
            eye(),
            eye(),
            vec![
                term(0, 0.7, [2, 0, 1]),
                term(0, -1.3, [0, 5, 0]),
                term(1, 0.4, [1, 1, 1]),
                term(2, 2.1, [0, 0, 3]),
                term(2, -0.2, [1, 0, 0]),
            ],
            vec![0.0; 3],
            vec![0.0; 3],
            0.0,
        )
        .unwrap();
        let points = 7;
        let u: Vec<f64> = (0..3 * points).map(|k| (k as f64 * 0.61).sin()).collect();
        let mut powers = PowerTable::default();
        powers.fill(&u, 3, points);
        let (mut forces, mut jacobians) = (vec![0.0; 3 * points], vec![0.0; 9 * points]);
        sys.add_nonlinear_forces(&mut powers, &mut forces);
        sys.add_nonlinear_jacobians(&mut powers, &mut jacobians);
        for j in 0..points {
            let at: Vec<f64> = (0..3).map(|d| u[d * points + j]).collect();
            let (mut f, mut jac) = ([0.0; 3], [0.0; 9]);
            sys.add_nonlinear_force(&at, &mut f);
            sys.add_nonlinear_jacobian(&at, &mut jac);
            for (i, v) in f.iter().enumerate() {
                assert_eq!(v.to_bits(), forces[i * points + j].to_bits(), "{j} {i}");
            }
            for (k, v) in jac.iter().enumerate() {
                assert_eq!(v.to_bits(), jacobians[k * points + j].to_bits(), "{j} {k}");
            }
        }
    }

    /// Damping and forcing set in place are the system built anew with those
    /// numbers, `M^-1 C` included; a wrong size changes nothing.
    #[test]
    fn set_dynamics_is_the_system_built_anew() {
        let mut sys = duffing_pair(1.0, 0.5, 0.25);
        let fresh = PolynomialSystem::new(
            sys.mass().clone(),
            faer::mat![[0.4, 0.05], [0.05, 0.8]],
            sys.stiffness().clone(),
            sys.terms().to_vec(),
            vec![0.25, -0.25],
            vec![0.7, -0.7],
            2.5,
        )
        .unwrap();
        sys.set_dynamics(&[0.4, 0.05, 0.05, 0.8], &[0.7, -0.7], 2.5)
            .unwrap();
        assert_eq!(format!("{sys:?}"), format!("{fresh:?}"));
        let before = format!("{sys:?}");
        assert!(sys.set_dynamics(&[1.0; 3], &[0.0; 2], 1.0).is_err());
        assert!(sys.set_dynamics(&[1.0; 4], &[0.0; 3], 1.0).is_err());
        assert_eq!(format!("{sys:?}"), before);
    }

    /// Static parts set in place are the system built anew with those numbers,
    /// compiled terms and `M^-1 K` included; a wrong size changes nothing.
    #[test]
    fn set_statics_is_the_system_built_anew() {
        let mut sys = duffing_pair(1.0, 0.5, 0.25);
        sys.set_statics(&[3.0, -0.5, -0.5, 6.0], &[-0.75, 0.75], &[1.5, -1.5])
            .unwrap();
        assert_eq!(
            format!("{sys:?}"),
            format!("{:?}", duffing_pair(3.0, -0.75, 1.5))
        );
        let before = format!("{sys:?}");
        assert!(sys.set_statics(&[1.0; 4], &[1.0], &[0.0; 2]).is_err());
        assert!(sys.set_statics(&[1.0; 3], &[1.0; 2], &[0.0; 2]).is_err());
        assert_eq!(format!("{sys:?}"), before);
    }
}
