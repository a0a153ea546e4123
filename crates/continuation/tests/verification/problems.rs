//! Test problems with answers known independently of the continuation: closed
//! forms, and direct time integration.

use std::f64::consts::PI;

use continuation::arclength::Settings;
use continuation::family::FamilyError;
use continuation::integrate::{Dopri5, Dopri5Work};
use continuation::periodic::{FloquetMethod, PeriodicSettings, PhaseCondition};
use continuation::polynomial::{Monomial, PolynomialSystem};
use continuation::vector_field::VectorField;
use faer::{c64, Mat};

/// Settings for the test branches: unit amplitude scale, monodromy Floquet.
pub fn settings(harmonics: usize, lambda_min: f64, lambda_max: f64) -> PeriodicSettings {
    PeriodicSettings {
        harmonics,
        scale: 1.0,
        phase: PhaseCondition::FirstSine,
        floquet: FloquetMethod::default(),
        arclength: Settings {
            initial_step: 0.01,
            max_step: 0.05,
            ..Settings::default()
        },
        lambda_min,
        lambda_max,
        max_points: 2000,
        start_amplitude: 0.01,
        lambda_tolerance: 1e-9,
    }
}

fn monomial(equation: usize, coefficient: f64, powers: [u8; 2]) -> Monomial {
    Monomial {
        equation,
        coefficient,
        powers: powers.to_vec(),
    }
}

/// A 2-DOF mode-coupling flutter oscillator with a circulatory (follower-force)
/// stiffness and an isotropic cubic spring,
///
/// ```text
/// u'' + c u' + [[1, kappa], [-kappa, 1]] u + gamma |u|^2 u = 0,
/// ```
///
/// in the parameter `kappa`. In `w = u1 + i u2` it reads
/// `w'' + c w' + (1 - i kappa) w + gamma |w|^2 w = 0`, which is rotationally
/// symmetric, so its cycles are exactly circular, `w = R e^(i omega t)`:
/// `omega = kappa / c`, `gamma R^2 = omega^2 - 1`. The origin loses stability at a
/// Hopf point `kappa = c`, `omega = 1`; the cycle exists for `kappa > c` when
/// `gamma > 0` (supercritical) and for `kappa < c` when `gamma < 0` (subcritical).
#[derive(Debug, Clone, Copy)]
pub struct RotatingFlutter {
    /// Linear damping `c`.
    pub c: f64,
    /// Cubic coefficient `gamma`; its sign decides the criticality.
    pub gamma: f64,
}

impl RotatingFlutter {
    pub fn system(&self, kappa: f64) -> Result<PolynomialSystem, FamilyError> {
        let g = self.gamma;
        PolynomialSystem::autonomous(
            Mat::<f64>::identity(2, 2),
            faer::mat![[self.c, 0.0], [0.0, self.c]],
            faer::mat![[1.0, kappa], [-kappa, 1.0]],
            vec![
                monomial(0, g, [3, 0]),
                monomial(0, g, [1, 2]),
                monomial(1, g, [2, 1]),
                monomial(1, g, [0, 3]),
            ],
        )
        .map_err(|e| FamilyError {
            lambda: kappa,
            message: e.to_string(),
        })
    }

    /// The exact cycle `(R, omega)` at `kappa`, where one exists.
    pub fn cycle(&self, kappa: f64) -> Option<(f64, f64)> {
        let omega = kappa / self.c;
        let r2 = (omega * omega - 1.0) / self.gamma;
        (r2 > 0.0).then(|| (r2.sqrt(), omega))
    }

    /// The exact Floquet multipliers of the cycle at `kappa`.
    ///
    /// In the rotating frame `w = e^(i omega t) (R + x + i y)` the cycle is an
    /// equilibrium; the perturbation obeys
    /// `x'' + c x' - 2 omega y' + 2 gamma R^2 x = 0`, `y'' + c y' + 2 omega x' = 0`,
    /// whose exponents are `s = 0` (the phase) and the roots of
    /// `s^3 + 2c s^2 + (c^2 + a + 4 omega^2) s + a c`, `a = 2 gamma R^2`. The frame
    /// turns once per period, so the multipliers are `exp(s T)`, `T = 2 pi / omega`.
    pub fn multipliers(&self, kappa: f64) -> Option<Vec<c64>> {
        let (r, omega) = self.cycle(kappa)?;
        let (c, a) = (self.c, 2.0 * self.gamma * r * r);
        // Companion matrix of the monic cubic.
        let companion = faer::mat![
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [-a * c, -(c * c + a + 4.0 * omega * omega), -2.0 * c]
        ];
        let period = 2.0 * PI / omega;
        let mut rho: Vec<c64> = companion
            .eigenvalues()
            .expect("the companion matrix has eigenvalues")
            .iter()
            .map(|s| (s * period).exp())
            .collect();
        rho.push(c64::new(1.0, 0.0));
        Some(rho)
    }
}

/// The rotating flutter oscillator ([`RotatingFlutter`]) driving a third,
/// damped linear oscillator parametrically:
///
/// ```text
/// u3'' + 2 zeta u3' + (1 + epsilon u1) u3 = 0,
/// ```
///
/// in the parameters `(kappa, epsilon)`. The drive is one way, so `u3 = 0` on
/// the flutter's exactly circular cycle `u1 = R cos(omega t)`, and the cycle's
/// multipliers are the flutter's and those of the damped Mathieu equation
/// `u3'' + 2 zeta u3' + (1 + epsilon R cos(omega t)) u3 = 0`. Near
/// `omega = 2` that equation's principal instability tongue opens: its
/// boundary, where a multiplier is `-1`, is a curve of period doublings of the
/// cycle in the plane (a U with its tip at the threshold `epsilon R ~ 4 zeta`).
#[derive(Debug, Clone, Copy)]
pub struct FlutterMathieu {
    /// The flutter (`c`, `gamma`).
    pub flutter: RotatingFlutter,
    /// The driven oscillator's damping ratio `zeta`.
    pub zeta: f64,
}

impl FlutterMathieu {
    pub fn system(&self, kappa: f64, epsilon: f64) -> Result<PolynomialSystem, FamilyError> {
        let (c, g) = (self.flutter.c, self.flutter.gamma);
        let term = |equation, coefficient, powers: [u8; 3]| Monomial {
            equation,
            coefficient,
            powers: powers.to_vec(),
        };
        PolynomialSystem::autonomous(
            Mat::<f64>::identity(3, 3),
            faer::mat![[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, 2.0 * self.zeta]],
            faer::mat![[1.0, kappa, 0.0], [-kappa, 1.0, 0.0], [0.0, 0.0, 1.0]],
            vec![
                term(0, g, [3, 0, 0]),
                term(0, g, [1, 2, 0]),
                term(1, g, [2, 1, 0]),
                term(1, g, [0, 3, 0]),
                term(2, epsilon, [1, 0, 1]),
            ],
        )
        .map_err(|e| FamilyError {
            lambda: kappa,
            message: e.to_string(),
        })
    }

    /// The multipliers of the damped Mathieu equation along the exact cycle at
    /// `(kappa, epsilon)`, by direct integration of its fundamental matrix over
    /// one period (DOPRI5, rtol 1e-12), independent of harmonic balance.
    pub fn mathieu_multipliers(&self, kappa: f64, epsilon: f64) -> Option<[c64; 2]> {
        let (r, omega) = self.flutter.cycle(kappa)?;
        let field = Mathieu {
            damping: 2.0 * self.zeta,
            depth: epsilon * r,
            omega,
        };
        let solver = Dopri5 {
            rtol: 1e-12,
            atol: 1e-14,
            ..Dopri5::default()
        };
        let mut phi = [1.0, 0.0, 0.0, 1.0];
        solver
            .integrate(
                &field,
                0.0,
                &mut phi,
                2.0 * PI / omega,
                &mut Dopri5Work::new(4),
            )
            .ok()?;
        // Columns (x, v) of the two solutions started at (1, 0) and (0, 1).
        let monodromy = faer::mat![[phi[0], phi[2]], [phi[1], phi[3]]];
        let rho = monodromy.eigenvalues().ok()?;
        Some([rho[0], rho[1]])
    }
}

/// The damped Mathieu equation `x'' + damping x' + (1 + depth cos(omega t)) x = 0`
/// for two solutions at once: `(x_a, v_a, x_b, v_b)`.
struct Mathieu {
    damping: f64,
    depth: f64,
    omega: f64,
}

impl VectorField for Mathieu {
    fn dim(&self) -> usize {
        4
    }

    fn eval(&self, t: f64, z: &[f64], dz: &mut [f64]) {
        let stiffness = 1.0 + self.depth * (self.omega * t).cos();
        for k in [0, 2] {
            dz[k] = z[k + 1];
            dz[k + 1] = -self.damping * z[k + 1] - stiffness * z[k];
        }
    }
}

/// The forced Duffing oscillator `u'' + 2 zeta u' + u + gamma u^3 = F cos(Omega t)`
/// in the parameter `Omega`.
#[derive(Debug, Clone, Copy)]
pub struct Duffing {
    pub zeta: f64,
    pub gamma: f64,
    pub force: f64,
}

impl Duffing {
    pub fn system(&self, omega: f64) -> Result<PolynomialSystem, FamilyError> {
        PolynomialSystem::new(
            Mat::<f64>::identity(1, 1),
            faer::mat![[2.0 * self.zeta]],
            Mat::<f64>::identity(1, 1),
            vec![Monomial {
                equation: 0,
                coefficient: self.gamma,
                powers: vec![3],
            }],
            vec![0.0],
            vec![self.force],
            omega,
        )
        .map_err(|e| FamilyError {
            lambda: omega,
            message: e.to_string(),
        })
    }

    /// The response amplitude of the linear oscillator (`gamma = 0`), a guess far
    /// from resonance: `u = a cos + b sin`.
    pub fn linear_guess(&self, omega: f64) -> (f64, f64) {
        let (k, d) = (1.0 - omega * omega, 2.0 * self.zeta * omega);
        let den = k * k + d * d;
        (self.force * k / den, self.force * d / den)
    }
}

/// The multipliers of `a` paired greedily with their nearest in `b`; the largest
/// distance of a pair.
pub fn multiplier_distance(a: &[c64], b: &[c64]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    let mut free: Vec<c64> = b.to_vec();
    let mut worst = 0.0_f64;
    for x in a {
        let (k, d) = free
            .iter()
            .enumerate()
            .map(|(k, y)| (k, (x - y).norm()))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .expect("as many in b as in a");
        worst = worst.max(d);
        free.swap_remove(k);
    }
    worst
}

/// The steady forced response by direct integration: iterates the stroboscopic map
/// `x -> x(t + 2 pi / Omega)` from `x` (at forcing phase 0) until successive
/// points agree to `1e-8` (relative to the state) or `max_periods` pass, leaves the
/// last point in `x`, and returns the radius `(max u - min u) / 2` of the first
/// coordinate over one more period from `resolution` samples of the dense output. A state in the bottleneck just past a fold
/// moves by far more than the tolerance per period, so it is never taken for
/// converged: it iterates until it has jumped (or the budget is used).
pub fn settle(
    field: &(impl VectorField + ?Sized),
    omega: f64,
    x: &mut [f64],
    max_periods: usize,
    resolution: usize,
    work: &mut Dopri5Work,
) -> f64 {
    let solver = Dopri5 {
        rtol: 1e-10,
        atol: 1e-12,
        ..Dopri5::default()
    };
    let period = 2.0 * PI / omega;
    let mut previous = x.to_vec();
    for _ in 0..max_periods {
        solver
            .integrate(field, 0.0, x, period, work)
            .expect("one period");
        let size = x.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        let moved = x
            .iter()
            .zip(&previous)
            .fold(0.0_f64, |a, (p, q)| a.max((p - q).abs()));
        previous.copy_from_slice(x);
        if moved < 1e-7 * size {
            break;
        }
    }
    let samples: Vec<f64> = (0..=resolution)
        .map(|k| period * k as f64 / resolution as f64)
        .collect();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = x.to_vec();
    solver
        .integrate_dense(
            field,
            0.0,
            &mut y,
            period,
            &samples,
            |_, s| {
                lo = lo.min(s[0]);
                hi = hi.max(s[0]);
            },
            work,
        )
        .expect("the last period");
    0.5 * (hi - lo)
}

/// A quasi-static frequency sweep of the Duffing oscillator by direct integration
/// from `from` towards `to` (up or down), each frequency started from the steady
/// state of the one before: coarse steps until the response radius jumps by more
/// than `jump`, then again from two coarse steps back in steps of `fine`. Returns
/// the last frequency before the jump and the first after it.
pub fn sweep_jump(
    model: &Duffing,
    from: f64,
    to: f64,
    coarse: f64,
    fine: f64,
    jump: f64,
) -> (f64, f64) {
    let mut work = Dopri5Work::new(2);
    let direction = (to - from).signum();
    let mut run = |start: f64, x: &mut Vec<f64>, step: f64, count: usize| {
        // Returns the index of the first frequency after a jump, and the states
        // before each frequency.
        let mut states = vec![x.clone()];
        let mut last = None;
        for k in 0..=count {
            let w = start + direction * step * k as f64;
            let sys = model.system(w).expect("Duffing system");
            let field = sys.first_order().expect("unit mass");
            let r = settle(&field, w, x, 5000, 128, &mut work);
            states.push(x.clone());
            if last.is_some_and(|l: f64| (r - l).abs() > jump) {
                return (Some(k), states);
            }
            last = Some(r);
        }
        (None, states)
    };
    let mut x = vec![0.0, 0.0];
    let count = ((to - from).abs() / coarse).round() as usize;
    let (hit, states) = run(from, &mut x, coarse, count);
    let k = hit.expect("the coarse sweep jumps");
    assert!(k >= 2, "the jump is not at the start of the sweep");
    let restart = from + direction * coarse * (k - 2) as f64;
    let mut x = states[k - 1].clone();
    let fine_count = (2.0 * coarse / fine).round() as usize;
    let (hit, _) = run(restart, &mut x, fine, fine_count);
    let j = hit.expect("the fine sweep jumps");
    let at = |i: usize| restart + direction * fine * i as f64;
    (at(j - 1), at(j))
}
