//! What kind of steady motion a forced system performs, decided from the orbit of
//! its stroboscopic (period) map and its largest Lyapunov exponent:
//!
//! - **period k**: the stroboscopic points recur after `k` forcing periods, to a
//!   relative tolerance, over at least one full cycle, and the transient is over
//!   (see [`Settling`]);
//! - **transient**: they recur, but the evidence that the transient is over is
//!   missing: the verdict is "unresolved (transient)", with the numbers;
//! - **quasiperiodic**: no recurrence up to the largest period tried, the points
//!   lie on `c` closed curves that the `c`-th iterate of the map maps onto
//!   themselves preserving their cyclic order (a circle homeomorphism, with a
//!   rotation number), and the largest exponent is zero within its error;
//! - **chaotic**: the largest exponent is positive beyond its error;
//! - **unresolved**: none of these (a transient not yet decayed, a period beyond
//!   the largest tried, a higher-dimensional torus, or an exponent that cannot be
//!   told from zero on a set that is not a curve).

use std::f64::consts::TAU;

use super::{Lyapunov, Section};

/// The kind of steady motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionKind {
    /// Periodic with `period` forcing periods (1: synchronous, 2: period doubled).
    Periodic {
        /// The period in forcing periods.
        period: usize,
    },
    /// On `curves` invariant closed curves of the period map, with the rotation
    /// number of its `curves`-th iterate.
    Quasiperiodic {
        /// The number of curves visited in turn.
        curves: usize,
        /// The rotation number, in `[0, 1)`.
        rotation_number: f64,
    },
    /// A positive largest Lyapunov exponent.
    Chaotic,
    /// Unresolved (transient): a recurrence of `period` forcing periods in points
    /// that have not settled ([`Classification::settling`] says why).
    Transient {
        /// The period of the recurrence.
        period: usize,
    },
    /// Not decided.
    Unresolved,
}

/// How the stroboscopic orbit is read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassifySettings {
    /// The longest period tried, in forcing periods.
    pub max_period: usize,
    /// Recurrence distance (max-norm over components) allowed, relative to the
    /// size of the motion.
    pub recurrence_tolerance: f64,
    /// The most closed curves tried for quasiperiodic motion.
    pub max_curves: usize,
    /// The largest fraction of the orbit whose cyclic order the map may break (by
    /// noise between nearly coincident points) on an invariant curve.
    pub max_order_defects: f64,
    /// The state components spanning the plane in which the points are ordered
    /// around their centroid (for a mechanical system in `(u, u')` with `N`
    /// degrees of freedom, `[0, N]`: the first coordinate and its velocity).
    pub plane: [usize; 2],
    /// An exponent counts as nonzero when it exceeds this many standard errors.
    pub significance: f64,
    /// ... and this floor, per time unit (integration noise on a torus).
    pub zero_exponent: f64,
}

/// The fewest points a curve is recognized from.
const MIN_CURVE_POINTS: usize = 16;

/// The recurrence found in a stroboscopic orbit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Recurrence {
    /// The period in forcing periods.
    pub period: usize,
    /// The largest recurrence distance over the orbit, relative to the size.
    pub distance: f64,
}

/// The rotation on invariant curves found in a stroboscopic orbit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    /// The number of curves visited in turn.
    pub curves: usize,
    /// The rotation number of the `curves`-th iterate, in `[0, 1)`: the mean
    /// clockwise angle step around the centroid, in turns.
    pub number: f64,
    /// The difference of the rotation numbers of the two halves of the orbit (its
    /// convergence).
    pub change: f64,
    /// The fraction of points whose images break the cyclic order.
    pub order_defects: f64,
}

/// The evidence that a recurrence belongs to a settled orbit, not to points still
/// approaching one. A slowly attracting period-1 orbit whose Floquet multipliers
/// turn by nearly `1/k` of a turn per period is approached on a spiral whose
/// points recur after `k` periods to within any tolerance of the size of the whole
/// motion, while they still move by far more than that: the recurrence alone
/// would call it period `k`. All three numbers must be at most the recurrence
/// tolerance:
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settling {
    /// The largest change of a point of the cycle over the record (point `j`
    /// against the last point `j + m k` of the same phase), relative to the size
    /// of the motion: no drift.
    pub drift: f64,
    /// For `k > 1`, the recurrence distance relative to the spread of the points
    /// themselves (the largest range of a component over the section), their own
    /// scale; 0 for `k = 1`, whose points have no spread of their own.
    pub own_scale: f64,
    /// `exp(lambda1 t)`, `t` the time integrated before the record: the factor by
    /// which the transient has shrunk a start at the distance of the motion's size,
    /// by the largest exponent. 1 when the exponent is not negative; absent
    /// without an exponent.
    pub contraction: Option<f64>,
}

impl Settling {
    /// Whether every number is within `tolerance`.
    pub fn settled(&self, tolerance: f64) -> bool {
        self.drift <= tolerance
            && self.own_scale <= tolerance
            && self.contraction.is_none_or(|c| c <= tolerance)
    }
}

/// What [`classify`] decided, with the evidence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Classification {
    /// The kind.
    pub kind: MotionKind,
    /// The recurrence, if any up to the largest period.
    pub recurrence: Option<Recurrence>,
    /// With a recurrence, the evidence that the points have settled.
    pub settling: Option<Settling>,
    /// The invariant curves, if the orbit lies on some (searched only without a
    /// recurrence).
    pub rotation: Option<Rotation>,
    /// The largest Lyapunov exponent and its standard error, if given.
    pub largest_exponent: Option<(f64, f64)>,
}

/// The smallest `k <= max_period` for which every stroboscopic point recurs after
/// `k` iterations to within `tolerance * size` in every component, over an orbit
/// that holds at least one full cycle beyond the first.
pub fn recurrence_period(
    section: &Section,
    size: f64,
    max_period: usize,
    tolerance: f64,
) -> Option<Recurrence> {
    let n = section.len();
    let limit = tolerance * size;
    (1..=max_period).take_while(|&k| 2 * k <= n).find_map(|k| {
        let mut worst: f64 = 0.0;
        for j in 0..n - k {
            let (a, b) = (section.point(j), section.point(j + k));
            let d = a
                .iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            if d.is_nan() || d > limit {
                return None;
            }
            worst = worst.max(d);
        }
        Some(Recurrence {
            period: k,
            distance: if size > 0.0 { worst / size } else { 0.0 },
        })
    })
}

/// The evidence that the recurrence `r` of `section` (a motion of size `size`,
/// recorded after integrating for `settled_for` time units) is that of a settled
/// orbit, with the largest exponent if computed.
pub fn settling(
    section: &Section,
    size: f64,
    r: &Recurrence,
    lyapunov: Option<&Lyapunov>,
    settled_for: f64,
) -> Settling {
    let (n, k) = (section.len(), r.period);
    let distance = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let relative = |d: f64, scale: f64| if scale > 0.0 { d / scale } else { 0.0 };
    let drift = (0..k.min(n))
        .map(|j| {
            let last = j + (n - 1 - j) / k * k;
            distance(section.point(j), section.point(last))
        })
        .fold(0.0, f64::max);
    let own_scale = if k > 1 {
        let spread = (0..section.dim)
            .map(|c| {
                let values = section.points().map(|p| p[c]);
                let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                });
                hi - lo
            })
            .fold(0.0, f64::max);
        relative(r.distance * size, spread)
    } else {
        0.0
    };
    let contraction = lyapunov.map(|l| (l.largest().min(0.0) * settled_for).exp());
    Settling {
        drift: relative(drift, size),
        own_scale,
        contraction,
    }
}

/// The invariant closed curves of the orbit, tried for `1..=max_curves` curves:
/// the points `0, c, 2c, ...` projected on `plane`, ordered by angle around their
/// centroid, must be mapped (by the `c`-th iterate) in the same cyclic order up to a
/// fraction `max_order_defects`.
pub fn rotation_number(
    section: &Section,
    plane: [usize; 2],
    max_curves: usize,
    max_order_defects: f64,
) -> Option<Rotation> {
    if plane.iter().any(|&c| c >= section.dim) {
        return None;
    }
    (1..=max_curves)
        .take_while(|&c| section.len() / c >= MIN_CURVE_POINTS)
        .find_map(|c| {
            let points: Vec<[f64; 2]> = section
                .points()
                .step_by(c)
                .map(|p| [p[plane[0]], p[plane[1]]])
                .collect();
            let angles = angles_about_centroid(&points);
            let defects = order_defects(&angles);
            if defects > max_order_defects {
                return None;
            }
            let half = angles.len() / 2;
            let (first, second) = (mean_step(&angles[..=half]), mean_step(&angles[half..]));
            let number = mean_step(&angles);
            let change = (first - second).abs();
            Some(Rotation {
                curves: c,
                number,
                change: change.min(1.0 - change),
                order_defects: defects,
            })
        })
}

/// The angle of each point around the centroid of all, measured clockwise (from
/// the first axis towards minus the second): in a phase plane `(u, u')` the
/// direction of motion, so that an oscillation of frequency `w` stroboscoped at
/// `Omega` turns by `w / Omega` turns per point.
fn angles_about_centroid(points: &[[f64; 2]]) -> Vec<f64> {
    let m = points.len() as f64;
    let cx = points.iter().map(|p| p[0]).sum::<f64>() / m;
    let cy = points.iter().map(|p| p[1]).sum::<f64>() / m;
    points
        .iter()
        .map(|p| (cy - p[1]).atan2(p[0] - cx))
        .collect()
}

/// The fraction of extra descents in the cyclic sequence of the successors' ranks,
/// read in angular order: zero for a map that preserves the cyclic order (one
/// descent, the wrap), about one half for a scatter.
fn order_defects(angles: &[f64]) -> f64 {
    let m = angles.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| angles[a].total_cmp(&angles[b]));
    let mut rank = vec![0; m];
    for (r, &j) in order.iter().enumerate() {
        rank[j] = r;
    }
    let successors: Vec<usize> = order
        .iter()
        .filter(|&&j| j + 1 < m)
        .map(|&j| rank[j + 1])
        .collect();
    let len = successors.len();
    let descents = (0..len)
        .filter(|&p| successors[(p + 1) % len] < successors[p])
        .count();
    descents.saturating_sub(1) as f64 / len as f64
}

/// The mean angle step of the sequence in turns, in `[0, 1)`: each step is taken
/// within half a turn of the circular mean of the steps.
fn mean_step(angles: &[f64]) -> f64 {
    let steps = angles.windows(2).map(|w| w[1] - w[0]);
    let (s, c) = steps
        .clone()
        .fold((0.0, 0.0), |(s, c), d| (s + d.sin(), c + d.cos()));
    let centre = s.atan2(c);
    let count = (angles.len() - 1) as f64;
    let mean = steps
        .map(|d| {
            centre + (d - centre + std::f64::consts::PI).rem_euclid(TAU) - std::f64::consts::PI
        })
        .sum::<f64>()
        / count;
    (mean / TAU).rem_euclid(1.0)
}

/// Classifies the steady motion whose stroboscopic orbit is `section` and whose
/// size is `size` (the range of the motion, e.g. [`super::Trajectory::size`] of a
/// record sampled within the periods: the stroboscopic points of a synchronous
/// response have no range of their own), recorded after `settled_for` time units
/// of integration, with the largest Lyapunov exponent along it if computed.
/// A recurrence is a period only with the evidence of [`Settling`], else the
/// motion is [`MotionKind::Transient`]. Without an exponent, motion without
/// recurrence is quasiperiodic if it lies on curves, else unresolved, and the
/// contraction is not asked for.
pub fn classify(
    section: &Section,
    size: f64,
    lyapunov: Option<&Lyapunov>,
    settled_for: f64,
    settings: &ClassifySettings,
) -> Classification {
    let largest_exponent = lyapunov.map(|l| (l.largest(), l.largest_error()));
    let recurrence = recurrence_period(
        section,
        size,
        settings.max_period,
        settings.recurrence_tolerance,
    );
    if let Some(r) = recurrence {
        let evidence = settling(section, size, &r, lyapunov, settled_for);
        let period = r.period;
        return Classification {
            kind: if evidence.settled(settings.recurrence_tolerance) {
                MotionKind::Periodic { period }
            } else {
                MotionKind::Transient { period }
            },
            recurrence,
            settling: Some(evidence),
            rotation: None,
            largest_exponent,
        };
    }
    let rotation = rotation_number(
        section,
        settings.plane,
        settings.max_curves,
        settings.max_order_defects,
    );
    // The sign of the exponent: +1, 0 (within its error) or -1.
    let sign = largest_exponent.map(|(value, error)| {
        let threshold = (settings.significance * error).max(settings.zero_exponent);
        if value > threshold {
            1
        } else if value < -threshold {
            -1
        } else {
            0
        }
    });
    let kind = match (sign, rotation) {
        (Some(1), _) => MotionKind::Chaotic,
        (Some(0) | None, Some(r)) => MotionKind::Quasiperiodic {
            curves: r.curves,
            rotation_number: r.number,
        },
        _ => MotionKind::Unresolved,
    };
    Classification {
        kind,
        recurrence,
        settling: None,
        rotation,
        largest_exponent,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forced::test_systems::{duffing, forced_linear, ForcedVanDerPol};
    use crate::forced::{analyse, AnalysisSettings, LyapunovSettings, RunSettings};
    use crate::integrate::Dopri5;
    use crate::vector_field::Jacobian;

    fn integrator() -> Dopri5 {
        Dopri5 {
            rtol: 1e-10,
            atol: 1e-12,
            max_steps: 10_000_000,
            ..Dopri5::default()
        }
    }

    fn settings() -> ClassifySettings {
        ClassifySettings {
            max_period: 128,
            recurrence_tolerance: 1e-5,
            max_curves: 4,
            max_order_defects: 0.01,
            plane: [0, 1],
            significance: 4.0,
            zero_exponent: 1e-3,
        }
    }

    /// The steady motion of `field` forced at `omega` from `x0`: a transient, a
    /// record of `periods` (sampled finely enough to give the size of the motion)
    /// and the largest exponent along it.
    fn steady<F: Jacobian>(field: &F, x0: &[f64], omega: f64, periods: usize) -> Classification {
        let period = std::f64::consts::TAU / omega;
        let settings = AnalysisSettings {
            run: RunSettings {
                integrator: integrator(),
                transient_periods: 300,
                periods,
                samples_per_period: 8,
            },
            lyapunov: LyapunovSettings {
                integrator: integrator(),
                exponents: 1,
                interval: period,
                settle: 20,
                renormalizations: periods,
                blocks: 10,
            },
            classify: settings(),
            extend: None,
        };
        analyse(field, x0, period, &settings)
            .unwrap()
            .classification
    }

    fn section(points: impl Iterator<Item = [f64; 2]>) -> Section {
        let states: Vec<f64> = points.flatten().collect();
        Section {
            dim: 2,
            times: (0..states.len() / 2).map(|k| k as f64).collect(),
            states,
        }
    }

    #[test]
    fn forced_linear_oscillator_is_synchronous() {
        let sys = forced_linear(1.0, 0.1, 1.0, 1.4);
        let c = steady(&sys.first_order().unwrap(), &[0.0, 0.0], 1.4, 300);
        assert_eq!(c.kind, MotionKind::Periodic { period: 1 });
        // Both exponents of the linear flow are -zeta omega.
        let (l, e) = c.largest_exponent.unwrap();
        assert!((l + 0.1).abs() < 5e-3 && e < 1e-2, "{c:?}");
    }

    // The double-well Duffing oscillator x'' + 0.3 x' - x + x^3 = gamma cos 1.2 t from
    // (1, 0): period 1 at gamma = 0.20, 2 at 0.28, 4 at 0.29, 5 at 0.37, chaos at
    // 0.50 (Guckenheimer & Holmes 1983, Section 2.2; Thompson & Stewart 2002).

    #[test]
    fn duffing_period_doubling_cascade() {
        for (gamma, period) in [(0.20, 1), (0.28, 2), (0.29, 4), (0.37, 5)] {
            let sys = duffing(0.3, -1.0, 1.0, gamma, 1.2);
            let c = steady(&sys.first_order().unwrap(), &[1.0, 0.0], 1.2, 300);
            assert_eq!(
                c.kind,
                MotionKind::Periodic { period },
                "gamma {gamma}: {c:?}"
            );
            assert!(c.largest_exponent.unwrap().0 < 0.0);
        }
    }

    #[test]
    fn duffing_chaos_has_a_positive_exponent() {
        let sys = duffing(0.3, -1.0, 1.0, 0.5, 1.2);
        let c = steady(&sys.first_order().unwrap(), &[1.0, 0.0], 1.2, 600);
        assert_eq!(c.kind, MotionKind::Chaotic, "{c:?}");
        assert!(c.recurrence.is_none() && c.rotation.is_none(), "{c:?}");
    }

    #[test]
    fn weakly_forced_van_der_pol_is_quasiperiodic_at_its_free_frequency() {
        // Far from resonance the forced cycle drifts at the free frequency
        // 1 - mu^2 / 16 to O(mu^4) (Van der Pol 1927): rotation number w / Omega.
        let (mu, omega) = (0.2, 1.618);
        let field = ForcedVanDerPol { mu, a: 0.1, omega };
        let c = steady(&field, &[2.0, 0.0], omega, 1000);
        let free = (1.0 - mu * mu / 16.0) / omega;
        match c.kind {
            MotionKind::Quasiperiodic {
                curves: 1,
                rotation_number,
            } => assert!((rotation_number - free).abs() < 2e-3, "{c:?} vs {free}"),
            _ => panic!("{c:?}"),
        }
        let (l, e) = c.largest_exponent.unwrap();
        assert!(l.abs() < 4.0 * e.max(1e-4), "{c:?}");
    }

    #[test]
    fn two_frequency_signal_lies_on_a_curve_with_its_frequency_ratio() {
        // u = 0.3 cos(Omega t) + cos(w t + 0.2) stroboscoped at T = 2 pi / Omega.
        let (omega, w) = (1.0, 2f64.sqrt());
        let at = |k: usize| {
            let t = std::f64::consts::TAU * k as f64 / omega;
            [
                0.3 * (omega * t).cos() + (w * t + 0.2).cos(),
                -0.3 * omega * (omega * t).sin() - w * (w * t + 0.2).sin(),
            ]
        };
        let s = section((0..2000).map(at));
        let c = classify(&s, 2.0, None, 0.0, &settings());
        let expected = (w / omega).fract();
        match c.kind {
            MotionKind::Quasiperiodic {
                curves: 1,
                rotation_number,
                // The mean step of an angle that is a homeomorphism of the rotation's
                // phase converges as 1 / (points).
            } => assert!((rotation_number - expected).abs() < 1e-4, "{c:?}"),
            _ => panic!("{c:?}"),
        }
        assert!(c.rotation.unwrap().change < 1e-4);

        // Every third point of a three-cycle of curves: a torus after period tripling.
        let three = section((0..3000).map(|k| {
            let [x, y] = at(k / 3);
            [x + 5.0 * (k % 3) as f64, y]
        }));
        let c = classify(&three, 12.0, None, 0.0, &settings());
        assert!(
            matches!(c.kind, MotionKind::Quasiperiodic { curves: 3, .. }),
            "{c:?}"
        );
    }

    #[test]
    fn recurrence_and_scatter() {
        // A period-7 orbit is found as 7, not as a multiple; a scatter is no curve.
        let cycle = section((0..300).map(|k| {
            let phase = (k % 7) as f64;
            [phase.cos(), (2.0 * phase).sin()]
        }));
        let r = recurrence_period(&cycle, 2.0, 128, 1e-9).unwrap();
        assert_eq!((r.period, r.distance), (7, 0.0));
        assert_eq!(recurrence_period(&cycle, 2.0, 6, 1e-9), None);
        // Too short an orbit to see a full second cycle of period 7.
        let short = section((0..13).map(|k| [(k % 7) as f64, 0.0]));
        assert_eq!(recurrence_period(&short, 7.0, 128, 1e-9), None);

        let mut state: u64 = 12345;
        let mut uniform = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let scatter = section((0..1000).map(|_| [uniform() - 0.5, uniform() - 0.5]));
        let c = classify(&scatter, 1.0, None, 0.0, &settings());
        assert_eq!(c.kind, MotionKind::Unresolved, "{c:?}");
    }
}
