//! Vector fields with closed-form or published answers, shared by the tests of
//! the integrators.

use crate::integrate::{Dopri5, Dopri5Work, Stats};
use crate::vector_field::VectorField;

/// The published period of the Van der Pol limit cycle for `mu = 1`.
pub const VAN_DER_POL_PERIOD_MU1: f64 = 6.6632868593231;

/// `u'' + 2 zeta omega u' + omega^2 u = 0` as `x = (u, u')`, underdamped (`zeta < 1`).
pub struct DampedOscillator {
    pub omega: f64,
    pub zeta: f64,
}

impl DampedOscillator {
    /// The system matrix `A`, row-major.
    pub fn matrix(&self) -> [f64; 4] {
        [
            0.0,
            1.0,
            -self.omega * self.omega,
            -2.0 * self.zeta * self.omega,
        ]
    }

    /// `expm(A t)` in closed form, row-major: with `alpha = zeta omega` and
    /// `omega_d = omega sqrt(1 - zeta^2)`, `(A + alpha I)^2 = -omega_d^2 I`, so
    /// `expm(A t) = e^(-alpha t) (cos(omega_d t) I + sin(omega_d t) / omega_d (A + alpha I))`.
    pub fn propagator(&self, t: f64) -> [f64; 4] {
        let alpha = self.zeta * self.omega;
        let omega_d = self.omega * (1.0 - self.zeta * self.zeta).sqrt();
        let decay = (-alpha * t).exp();
        let c = (omega_d * t).cos();
        let s = (omega_d * t).sin() / omega_d;
        let a = self.matrix();
        [
            decay * (c + s * (a[0] + alpha)),
            decay * s * a[1],
            decay * s * a[2],
            decay * (c + s * (a[3] + alpha)),
        ]
    }

    /// The state at `t` from `x0` at time 0.
    pub fn solution(&self, x0: &[f64], t: f64) -> [f64; 2] {
        let p = self.propagator(t);
        [p[0] * x0[0] + p[1] * x0[1], p[2] * x0[0] + p[3] * x0[1]]
    }
}

impl VectorField for DampedOscillator {
    fn dim(&self) -> usize {
        2
    }

    fn eval(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        let a = self.matrix();
        dx[0] = a[0] * x[0] + a[1] * x[1];
        dx[1] = a[2] * x[0] + a[3] * x[1];
    }
}

/// The oscillator `omega = 2`, `zeta = 0.05` from `(1, 0.5)` over `[0, 10]`,
/// integrated by `integrate(oscillator, rtol, atol, x)` at the tolerances `tight` and at
/// `rtol = 1e-5`, `atol = 1e-7`: the tight result is checked against the
/// closed form (to 1e-9), and the two runs' statistics returned, tight first.
pub fn oscillator_at_two_tolerances(
    tight: (f64, f64),
    integrate: impl Fn(&DampedOscillator, f64, f64, &mut [f64]) -> Stats,
) -> (Stats, Stats) {
    let osc = DampedOscillator {
        omega: 2.0,
        zeta: 0.05,
    };
    let x0 = [1.0, 0.5];
    let mut x = x0;
    let stats = integrate(&osc, tight.0, tight.1, &mut x);
    let error = x
        .iter()
        .zip(osc.solution(&x0, 10.0))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(error < 1e-9, "error {error:e}");
    let mut x = x0;
    (stats, integrate(&osc, 1e-5, 1e-7, &mut x))
}

/// `x' = -x` in two components: every start comes to rest at 0.
pub struct Decay;

impl VectorField for Decay {
    fn dim(&self) -> usize {
        2
    }

    fn eval(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = -x[0];
        dx[1] = -x[1];
    }
}

/// `x' = -k (x - cos t)`: relaxation towards a moving target, non-autonomous.
pub struct Relaxation {
    pub k: f64,
}

impl Relaxation {
    /// The periodic particular solution `(k^2 cos t + k sin t) / (k^2 + 1)`.
    fn particular(&self, t: f64) -> f64 {
        let k = self.k;
        (k * k * t.cos() + k * t.sin()) / (k * k + 1.0)
    }

    /// The state at `t` from `x0` at `t0`.
    pub fn solution(&self, x0: f64, t0: f64, t: f64) -> f64 {
        self.particular(t) + (x0 - self.particular(t0)) * (-self.k * (t - t0)).exp()
    }
}

impl VectorField for Relaxation {
    fn dim(&self) -> usize {
        1
    }

    fn eval(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = -self.k * (x[0] - t.cos());
    }
}

/// The Van der Pol oscillator `x' = y`, `y' = mu (1 - x^2) y - x`.
pub struct VanDerPol {
    pub mu: f64,
}

impl VanDerPol {
    /// Times and states of the first `count` crossings of the section `y = 0`,
    /// `y` decreasing, once the orbit from `(2, 0)` has settled on the limit cycle.
    ///
    /// Crossings are bracketed on a dense-output grid and refined by Newton's
    /// method on the flow time, with `dy/dt` from the field.
    pub fn section_crossings(&self, count: usize) -> Vec<(f64, [f64; 2])> {
        let solver = Dopri5 {
            rtol: 1e-13,
            atol: 1e-13,
            ..Dopri5::default()
        };
        let mut work = Dopri5Work::new(2);
        let settle = 40.0;
        let mut x = [2.0, 0.0];
        solver
            .integrate(self, 0.0, &mut x, settle, &mut work)
            .unwrap();

        let dt = 0.01;
        let grid: Vec<f64> = (0..=(8.0 * (count + 1) as f64 / dt) as usize)
            .map(|k| settle + k as f64 * dt)
            .collect();
        let mut samples = Vec::with_capacity(grid.len());
        let end = *grid.last().unwrap();
        solver
            .integrate_dense(
                self,
                settle,
                &mut x,
                end,
                &grid,
                |t, y| samples.push((t, [y[0], y[1]])),
                &mut work,
            )
            .unwrap();

        let mut crossings = Vec::with_capacity(count);
        for pair in samples.windows(2) {
            let ((ta, xa), (_, xb)) = (pair[0], pair[1]);
            if xa[1] > 0.0 && xb[1] <= 0.0 {
                let mut s = 0.0;
                let crossing = (0..30).find_map(|_| {
                    let mut y = xa;
                    solver
                        .integrate(self, ta, &mut y, ta + s, &mut work)
                        .unwrap();
                    if y[1].abs() <= 1e-13 {
                        return Some((ta + s, y));
                    }
                    let mut dy = [0.0; 2];
                    self.eval(ta + s, &y, &mut dy);
                    s -= y[1] / dy[1];
                    None
                });
                crossings.push(crossing.expect("Newton on the section crossing did not converge"));
                if crossings.len() == count {
                    return crossings;
                }
            }
        }
        panic!("fewer than {count} section crossings found");
    }
}

impl VectorField for VanDerPol {
    fn dim(&self) -> usize {
        2
    }

    fn eval(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = self.mu * (1.0 - x[0] * x[0]) * x[1] - x[0];
    }
}
