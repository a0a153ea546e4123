//! First-order systems `x' = f(t, x)`: what the integrators ask of a model
//! ([`VectorField`]), and what linearizations (equilibrium eigenvalues, Lyapunov
//! tangent vectors) ask in addition ([`Jacobian`]).

/// A first-order vector field `x' = f(t, x)`.
///
/// Buffers are the caller's: implementations write into `dx` and never allocate,
/// so an integrator step runs on storage prepared once.
pub trait VectorField {
    /// The dimension of the state `x`.
    fn dim(&self) -> usize;

    /// Writes `f(t, x)` into `dx`.
    fn eval(&self, t: f64, x: &[f64], dx: &mut [f64]);
}

/// A vector field with its Jacobian `df/dx`.
pub trait Jacobian: VectorField {
    /// Writes `df/dx (t, x)` into `jac`, row-major `dim x dim`.
    fn jacobian(&self, t: f64, x: &[f64], jac: &mut [f64]);
}
