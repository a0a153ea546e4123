//! Settling onto an attractor by time integration: a start is integrated window by
//! window until its motion comes to rest, recurs on a Poincaré section (a periodic
//! attractor, with its period), leaves a bound, or the time budget runs out.
//!
//! The section is a coordinate plane crossed in one direction (for a mechanical
//! system in `(u, u')`, `u_1' = 0` decreasing: the maxima of `u_1`), its crossings
//! located by [`plane_crossings`] to 1e-12 of the sample spacing. A cycle that
//! crosses the plane `j` times per period is recognised when the newest crossing
//! returns to the one `j` crossings earlier, and that one to the one before it,
//! both to `tolerance` times the size of the motion: two full periods agree.

use thiserror::Error;

use crate::forced::{plane_crossings, simulate, ForcedError, Plane, RunSettings};
use crate::integrate::{Dopri5, IntegrateError};
use crate::vector_field::VectorField;

/// How a start is integrated and when its motion counts as settled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettleSettings {
    /// The integrator; its `atol` must suit the size of the motion.
    pub integrator: Dopri5,
    /// The Poincaré section whose crossings are compared.
    pub section: Plane,
    /// Time integrated between two looks at the motion.
    pub window: f64,
    /// Samples per window: dense enough that no sample interval holds two
    /// crossings of the section.
    pub samples: usize,
    /// The most time integrated from one start (a multiple of `window` is run).
    pub max_time: f64,
    /// Recurrence distance (max over components) allowed, relative to the size of
    /// the motion over the last window.
    pub tolerance: f64,
    /// Below this size (largest range of a component over a window) the motion is
    /// at rest.
    pub rest: f64,
    /// Beyond this max-norm of the state the motion has escaped.
    pub escape: f64,
    /// The most section crossings per period of a cycle.
    pub max_crossings: usize,
}

/// Settings that cannot describe a search.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("invalid settle settings: {0}")]
pub struct InvalidSettle(pub &'static str);

impl SettleSettings {
    /// Checks that the settings describe a bounded integration.
    pub fn validate(&self) -> Result<(), InvalidSettle> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if !(positive(self.window) && positive(self.max_time) && self.max_time >= self.window) {
            return Err(InvalidSettle(
                "window and max_time must be positive and finite, max_time >= window",
            ));
        }
        if self.samples < 4 || self.max_crossings == 0 {
            return Err(InvalidSettle(
                "at least 4 samples per window and 1 crossing per period",
            ));
        }
        if !(positive(self.tolerance) && positive(self.rest) && positive(self.escape)) {
            return Err(InvalidSettle(
                "tolerance, rest and escape must be positive and finite",
            ));
        }
        if self.max_time / self.window > 1e7 {
            return Err(InvalidSettle("more than 1e7 windows"));
        }
        Ok(())
    }
}

/// Where a start's motion went.
#[derive(Debug, Clone, PartialEq)]
pub enum Settled {
    /// It came to rest (an equilibrium) at `state`.
    Rest {
        /// The state at the end of the window that came to rest.
        state: Vec<f64>,
        /// The time integrated.
        time: f64,
    },
    /// It settled on a cycle of this period through `state` (on the section).
    Cycle {
        /// The period, between the two recurring crossings.
        period: f64,
        /// The newest crossing.
        state: Vec<f64>,
        /// The time integrated.
        time: f64,
    },
    /// The state left the bound `escape` (or became non-finite).
    Escaped {
        /// When.
        time: f64,
    },
    /// None of these within `max_time`.
    Unsettled {
        /// The time integrated.
        time: f64,
    },
}

/// Integrates `field` from `x0` at time 0 until its motion settles (see the module
/// documentation). An integrator failure other than a non-finite state is an error.
pub fn settle<F: VectorField + ?Sized>(
    field: &F,
    x0: &[f64],
    settings: &SettleSettings,
) -> Result<Settled, ForcedError> {
    settings
        .validate()
        .map_err(|InvalidSettle(reason)| ForcedError::InvalidInput(reason))?;
    let run = RunSettings {
        integrator: settings.integrator,
        transient_periods: 0,
        periods: 1,
        samples_per_period: settings.samples,
    };
    let keep = 2 * settings.max_crossings + 1;
    let (mut times, mut states): (Vec<f64>, Vec<Vec<f64>>) = (Vec::new(), Vec::new());
    let mut x = x0.to_vec();
    let mut t = 0.0;
    while t < settings.max_time {
        let window = match simulate(field, &x, t, settings.window, &run) {
            Ok(w) => w,
            Err(ForcedError::Integrate(IntegrateError::NonFinite { t })) => {
                return Ok(Settled::Escaped { time: t });
            }
            Err(e) => return Err(e),
        };
        if let Some(j) = (0..window.len()).find(|&j| {
            window
                .state(j)
                .iter()
                .any(|v| !v.is_finite() || v.abs() > settings.escape)
        }) {
            return Ok(Settled::Escaped {
                time: window.time(j),
            });
        }
        let size = window.size();
        let crossings = plane_crossings(field, &window, settings.section, &settings.integrator)?;
        for (time, state) in crossings.times.iter().zip(crossings.points()) {
            times.push(*time);
            states.push(state.to_vec());
        }
        if times.len() > keep {
            let extra = times.len() - keep;
            times.drain(..extra);
            states.drain(..extra);
        }
        x.copy_from_slice(window.last_state());
        t = window.end();
        if size < settings.rest {
            return Ok(Settled::Rest { state: x, time: t });
        }
        if let Some(j) = recurrence(&states, settings.tolerance * size, settings.max_crossings) {
            let k = times.len() - 1;
            return Ok(Settled::Cycle {
                period: times[k] - times[k - j],
                state: states[k].clone(),
                time: t,
            });
        }
    }
    Ok(Settled::Unsettled { time: t })
}

/// The smallest `j <= max_crossings` such that the newest crossing is within
/// `distance` of the one `j` before it, and that one of the one `j` before it.
fn recurrence(states: &[Vec<f64>], distance: f64, max_crossings: usize) -> Option<usize> {
    let k = states.len().checked_sub(1)?;
    let near = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() <= distance);
    (1..=max_crossings)
        .take_while(|j| 2 * j <= k)
        .find(|&j| near(&states[k], &states[k - j]) && near(&states[k - j], &states[k - 2 * j]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::test_fields::Decay;

    /// The Van der Pol oscillator `x'' - mu (1 - x^2) x' + x = 0`.
    struct VanDerPol(f64);

    impl VectorField for VanDerPol {
        fn dim(&self) -> usize {
            2
        }

        fn eval(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
            dx[0] = x[1];
            dx[1] = self.0 * (1.0 - x[0] * x[0]) * x[1] - x[0];
        }
    }

    fn settings() -> SettleSettings {
        SettleSettings {
            integrator: Dopri5 {
                rtol: 1e-10,
                atol: 1e-12,
                ..Dopri5::default()
            },
            section: Plane {
                component: 1,
                level: 0.0,
                decreasing: true,
            },
            window: 20.0,
            samples: 200,
            max_time: 2000.0,
            tolerance: 1e-7,
            rest: 1e-9,
            escape: 1e6,
            max_crossings: 4,
        }
    }

    #[test]
    fn van_der_pol_settles_on_its_cycle_with_the_known_period() {
        // The period of the mu = 1 cycle, 6.663286859323130 (Grasman,
        // *Asymptotic Methods for Relaxation Oscillations*, table of T(mu)),
        // and its amplitude 2.00861986087484.
        for x0 in [[0.1, 0.0], [4.0, -3.0]] {
            match settle(&VanDerPol(1.0), &x0, &settings()).unwrap() {
                Settled::Cycle { period, state, .. } => {
                    assert!((period - 6.663_286_859_323_13).abs() < 1e-6, "{period}");
                    assert!((state[0] - 2.008_619_860_874_84).abs() < 1e-6, "{state:?}");
                    assert!(state[1].abs() < 1e-9);
                }
                other => panic!("{other:?}"),
            }
        }
    }

    #[test]
    fn a_decaying_motion_comes_to_rest_and_budgets_hold() {
        // |x| = e^-t: the window [20, 40] still moves by e^-20 = 2e-9 > rest, the
        // window [40, 60] by 4e-18: at rest after three windows.
        match settle(&Decay, &[1.0, 0.5], &settings()).unwrap() {
            Settled::Rest { state, time } => {
                assert!(
                    state.iter().all(|v| v.abs() < 1e-9) && time == 60.0,
                    "{time}"
                );
            }
            other => panic!("{other:?}"),
        }
        let short = SettleSettings {
            max_time: 20.0,
            ..settings()
        };
        assert!(matches!(
            settle(&VanDerPol(1.0), &[0.1, 0.0], &short).unwrap(),
            Settled::Unsettled { time } if time == 20.0
        ));
        let bounded = SettleSettings {
            escape: 1.5,
            ..settings()
        };
        assert!(matches!(
            settle(&VanDerPol(1.0), &[0.1, 0.0], &bounded).unwrap(),
            Settled::Escaped { .. }
        ));
        let bad = SettleSettings {
            window: 0.0,
            ..settings()
        };
        assert!(settle(&Decay, &[1.0, 0.5], &bad).is_err());
    }
}
