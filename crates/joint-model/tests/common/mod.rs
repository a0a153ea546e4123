//! What the joint-model tests share: the reference set along xc at yc = 2
//! (docs/model.md section 7, the paper's Section 4 study), the branch settings of
//! that study, and the independent checks the tests compare the continuation
//! against: the Routh-Hurwitz determinant (43) of joint-model's own
//! characteristic polynomial (41), the critical pair of its closed-form
//! linearization, and direct time integration of the equations of motion.

#![allow(dead_code)]

use continuation::arclength::Settings;
use continuation::equilibrium::{
    equilibrium_branch, EquilibriumBranch, EquilibriumSettings, HopfPoint,
};
use continuation::family::SystemFamily;
use continuation::hb::HarmonicBalance;
use continuation::integrate::{Dopri5, Dopri5Work};
use continuation::periodic::{CyclePoint, FloquetMethod, PeriodicSettings, PhaseCondition};
use continuation::vector_field::VectorField;
use joint_model::family::{Coordinates, JointFamily, Parameter};
use joint_model::{FixedPoint, Linearization, NormalizedParams};
use nalgebra::Complex;

/// The line of the reference study.
pub const YC: f64 = 2.0;

/// The xc range of the reference study's equilibrium branch (the paper's
/// Figures 4-7).
pub const XC_RANGE: [f64; 2] = [-1.8, -0.3];

/// The reference set.
pub fn base() -> NormalizedParams {
    NormalizedParams::reference()
}

/// The reference depth of cut, the scale of every amplitude.
pub fn ro() -> f64 {
    base().ro
}

/// The reference set along xc (at yc = 2) in `coordinates`.
pub fn family(coordinates: Coordinates) -> JointFamily {
    JointFamily {
        base: base(),
        parameter: Parameter::Xc,
        coordinates,
    }
}

/// The equilibrium branch of the reference study: [`XC_RANGE`], steps up to
/// 0.02, Hopf points located to `lambda_tolerance`.
pub fn equilibrium_settings(lambda_tolerance: f64) -> EquilibriumSettings {
    EquilibriumSettings {
        arclength: Settings {
            max_step: 0.02,
            ..Settings::default()
        },
        lambda_min: XC_RANGE[0],
        lambda_max: XC_RANGE[1],
        max_points: 1000,
        scale: ro(),
        lambda_tolerance,
    }
}

/// The equilibrium branch along xc at yc = 2 (absolute coordinates) from the
/// range's lower end, with [`equilibrium_settings`].
pub fn equilibria(lambda_tolerance: f64) -> EquilibriumBranch {
    let start = XC_RANGE[0];
    let x0 = FixedPoint::solve(&base().with_tool(start, YC)).unwrap().z;
    let settings = equilibrium_settings(lambda_tolerance);
    equilibrium_branch(&family(Coordinates::Absolute), &x0, start, true, &settings).unwrap()
}

/// A Hopf point of the absolute system in the relative coordinates (32), where
/// the equilibrium is u = 0.
pub fn relative(hopf: &HopfPoint) -> HopfPoint {
    HopfPoint {
        x: vec![0.0; hopf.x.len()],
        ..hopf.clone()
    }
}

/// The cycle branches of the reference study: `harmonics` harmonics, phase
/// b11 = 0, xc in [-1.9, -0.2], arclength steps 0.01 to 0.05, first harmonic
/// 0.01 ro at the trial solve.
pub fn periodic_settings(harmonics: usize, floquet: FloquetMethod) -> PeriodicSettings {
    PeriodicSettings {
        harmonics,
        scale: ro(),
        phase: PhaseCondition::FirstSine,
        floquet,
        arclength: Settings {
            initial_step: 0.01,
            max_step: 0.05,
            ..Settings::default()
        },
        lambda_min: -1.9,
        lambda_max: -0.2,
        max_points: 2000,
        start_amplitude: 0.01,
        lambda_tolerance: 1e-8,
    }
}

/// The Hurwitz determinant `a1 a2 a3 - a0 a3^2 - a1^2` of (43) at `p`, and its
/// scale `a1 a2 a3`; the determinant vanishes on the Hopf boundary of (42).
pub fn hurwitz(p: &NormalizedParams) -> (f64, f64) {
    let [a0, a1, a2, a3] = Linearization::at(p).unwrap().characteristic();
    (a1 * a2 * a3 - a0 * a3 * a3 - a1 * a1, a1 * a2 * a3)
}

/// The zeros of the Hurwitz determinant along xc at `yc` over `range`: a scan
/// at steps of 0.01, each sign change bisected to 1e-13.
pub fn hurwitz_roots(yc: f64, range: [f64; 2]) -> Vec<f64> {
    let h = |xc: f64| hurwitz(&base().with_tool(xc, yc)).0;
    let steps = ((range[1] - range[0]) / 0.01).round() as usize;
    let grid: Vec<f64> = (0..=steps)
        .map(|k| range[0] + (range[1] - range[0]) * k as f64 / steps as f64)
        .collect();
    let mut roots = Vec::new();
    for w in grid.windows(2) {
        let (mut a, mut b) = (w[0], w[1]);
        let fa = h(a);
        if fa * h(b) >= 0.0 {
            continue;
        }
        while b - a > 1e-13 {
            let m = 0.5 * (a + b);
            if h(m) * fa > 0.0 {
                a = m;
            } else {
                b = m;
            }
        }
        roots.push(0.5 * (a + b));
    }
    roots
}

/// The critical pair of joint-model's closed-form linearization at `p`: of the
/// eigenvalues with positive imaginary part, the one nearest the imaginary axis.
pub fn critical_pair(p: &NormalizedParams) -> Complex<f64> {
    Linearization::at(p)
        .unwrap()
        .eigenvalues()
        .into_iter()
        .filter(|l| l.im > 0.0)
        .min_by(|a, b| a.re.abs().total_cmp(&b.re.abs()))
        .unwrap()
}

/// A tight DOPRI5 for direct integration: `tolerance` relative, `tolerance` ro
/// absolute.
pub fn dopri(tolerance: f64) -> Dopri5 {
    Dopri5 {
        rtol: tolerance,
        atol: tolerance * ro(),
        ..Dopri5::default()
    }
}

/// The first-order state `(z, z')` at t = 0 of the harmonic-balance cycle `p`
/// of a cubic system with `dofs` coordinates and `harmonics` harmonics.
pub fn hb_state(p: &CyclePoint, dofs: usize, harmonics: usize) -> Vec<f64> {
    let ro = ro();
    let hb = HarmonicBalance::new(dofs, harmonics, 3, ro);
    let q: Vec<f64> = p.coefficients.iter().map(|c| c / ro).collect();
    let mut x = vec![0.0; 2 * dofs];
    hb.state_at(&q, p.omega, 0.0, &mut x);
    x
}

/// `|x(T) - x(0)| / |x(0) - rest|`: how far one period `period` of direct
/// integration (DOPRI5 at 1e-12) of `field` from `x0` misses its start, over
/// the size of the motion about the state `rest`.
pub fn return_error<F: VectorField + ?Sized>(
    field: &F,
    x0: &[f64],
    rest: &[f64],
    period: f64,
) -> f64 {
    let mut x = x0.to_vec();
    dopri(1e-12)
        .integrate(field, 0.0, &mut x, period, &mut Dopri5Work::new(x0.len()))
        .unwrap();
    let norm = |v: &mut dyn Iterator<Item = f64>| v.map(|c| c * c).sum::<f64>().sqrt();
    norm(&mut x.iter().zip(x0).map(|(a, b)| a - b))
        / norm(&mut x0.iter().zip(rest).map(|(a, b)| a - b))
}

/// [`return_error`] of the cycle `p` of the reference family in relative
/// coordinates (rest at u = 0), from its harmonic-balance state with
/// `harmonics` harmonics.
pub fn cycle_return_error(p: &CyclePoint, harmonics: usize) -> f64 {
    let sys = family(Coordinates::Relative).system(p.lambda).unwrap();
    let field = sys.first_order().unwrap();
    let x0 = hb_state(p, 2, harmonics);
    return_error(&field, &x0, &[0.0; 4], std::f64::consts::TAU / p.omega)
}

/// Radii and frequency of the motion that direct integration (DOPRI5 at 1e-12)
/// of the reference family at `xc` (relative coordinates) from `x` settles on:
/// 150 periods `period_guess` of transient, then the extent of u1 and u2 and the
/// mean period of u1's upward crossings of its bias over 10 more.
pub fn attractor(xc: f64, x: &mut [f64], period_guess: f64) -> ([f64; 2], f64) {
    let sys = family(Coordinates::Relative).system(xc).unwrap();
    let field = sys.first_order().unwrap();
    let mut work = Dopri5Work::new(4);
    let transient = 150.0 * period_guess;
    dopri(1e-12)
        .integrate(&field, 0.0, x, transient, &mut work)
        .unwrap();
    let span = 10.0 * period_guess;
    let count = 40_000;
    let times: Vec<f64> = (0..=count)
        .map(|k| transient + span * f64::from(k) / f64::from(count))
        .collect();
    let mut samples = Vec::with_capacity(times.len());
    dopri(1e-12)
        .integrate_dense(
            &field,
            transient,
            x,
            transient + span,
            &times,
            |t, s| samples.push((t, s[0], s[1])),
            &mut work,
        )
        .unwrap();
    let extent = |pick: fn(&(f64, f64, f64)) -> f64| {
        let (lo, hi) = samples
            .iter()
            .map(pick)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                (l.min(v), h.max(v))
            });
        (0.5 * (hi - lo), 0.5 * (hi + lo))
    };
    let ((r1, b1), (r2, _)) = (extent(|s| s.1), extent(|s| s.2));
    // Upward crossings of u1 through its bias, by linear interpolation.
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter(|w| w[0].1 < b1 && w[1].1 >= b1)
        .map(|w| w[0].0 + (b1 - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0))
        .collect();
    let periods = (crossings.len() - 1) as f64;
    let omega = std::f64::consts::TAU * periods / (crossings.last().unwrap() - crossings[0]);
    ([r1, r2], omega)
}

/// The largest distance between the multipliers `x` and `y`, each of `x`
/// paired greedily with the nearest of `y` not yet taken.
pub fn paired_distance(x: Vec<Complex<f64>>, mut y: Vec<Complex<f64>>) -> f64 {
    let mut worst = 0.0_f64;
    for m in x {
        let (k, d) = y
            .iter()
            .enumerate()
            .map(|(k, v)| (k, (m - v).norm()))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .unwrap();
        worst = worst.max(d);
        y.swap_remove(k);
    }
    worst
}
