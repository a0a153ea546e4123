//! The whole reading of one steady forced motion: a run, its stroboscopic section,
//! the largest Lyapunov exponent along the orbit after the record, and the kind;
//! with an automatic transient, read again block after block until it holds.

use super::{
    classify, lyapunov_exponents, simulate, stroboscopic, Classification, ClassifySettings,
    ForcedError, Lyapunov, LyapunovSettings, MotionKind, RunSettings, Section, Trajectory,
};
use crate::vector_field::Jacobian;

/// The settings of the three steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisSettings {
    /// The run (transient and record; with `extend`, the first block's).
    pub run: RunSettings,
    /// The exponents, integrated on from the end of the record.
    pub lyapunov: LyapunovSettings,
    /// The classification.
    pub classify: ClassifySettings,
    /// The transient chosen by the verdict itself, if set.
    pub extend: Option<Extension>,
}

/// An automatic transient: after the first reading (`run.transient_periods`, the
/// record, the exponents) the motion is integrated on from where the exponents
/// left it and read again, block after block, until two consecutive blocks give
/// the same verdict (the same kind, period or number of curves; never an
/// [`MotionKind::Transient`] one) or the forcing periods integrated before the
/// next record would exceed `max_transient_periods`. Each block's record and
/// exponents are the next one's transient.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Extension {
    /// The most forcing periods integrated before the record.
    pub max_transient_periods: usize,
}

/// A steady forced motion and what kind it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The record.
    pub trajectory: Trajectory,
    /// Its stroboscopic section.
    pub section: Section,
    /// The exponents with their convergence record.
    pub lyapunov: Lyapunov,
    /// The kind, with the evidence.
    pub classification: Classification,
    /// Forcing periods integrated before the record (the whole transient).
    pub transient_periods: usize,
    /// The readings made (1 without an automatic transient).
    pub blocks: usize,
    /// Whether an automatic transient stopped at its cap before the verdict held.
    pub capped: bool,
}

/// Whether two verdicts agree: the same kind with the same period or number of
/// curves (rotation numbers vary with the record), neither a transient.
fn same_verdict(a: MotionKind, b: MotionKind) -> bool {
    match (a, b) {
        (MotionKind::Periodic { period: p }, MotionKind::Periodic { period: q }) => p == q,
        (
            MotionKind::Quasiperiodic { curves: c, .. },
            MotionKind::Quasiperiodic { curves: d, .. },
        ) => c == d,
        (MotionKind::Chaotic, MotionKind::Chaotic)
        | (MotionKind::Unresolved, MotionKind::Unresolved) => true,
        _ => false,
    }
}

/// One block: the record from `x0` at `t0` after `run.transient_periods`, the
/// exponents on from its end, and the verdict, with `before` forcing periods
/// integrated before `t0`.
fn read<F: Jacobian + ?Sized>(
    field: &F,
    x0: &[f64],
    t0: f64,
    before: usize,
    period: f64,
    settings: &AnalysisSettings,
    run: &RunSettings,
) -> Result<Analysis, ForcedError> {
    let trajectory = simulate(field, x0, t0, period, run)?;
    let lyapunov = lyapunov_exponents(
        field,
        trajectory.last_state(),
        trajectory.end(),
        &settings.lyapunov,
    )?;
    let section = stroboscopic(&trajectory);
    let transient_periods = before + run.transient_periods;
    let classification = classify(
        &section,
        trajectory.size(),
        Some(&lyapunov),
        transient_periods as f64 * period,
        &settings.classify,
    );
    Ok(Analysis {
        trajectory,
        section,
        lyapunov,
        classification,
        transient_periods,
        blocks: 1,
        capped: false,
    })
}

/// Runs `field` (forced with period `period`) from `x0` at time 0, then
/// computes the exponents from the end of the record and classifies the motion;
/// with `settings.extend`, block after block until the verdict holds.
///
/// The blocks after the first need the exponents renormalized once per forcing
/// period (`lyapunov.interval == period`), so that they end on the forcing's phase.
pub fn analyse<F: Jacobian + ?Sized>(
    field: &F,
    x0: &[f64],
    period: f64,
    settings: &AnalysisSettings,
) -> Result<Analysis, ForcedError> {
    let mut analysis = read(field, x0, 0.0, 0, period, settings, &settings.run)?;
    let Some(extend) = settings.extend else {
        return Ok(analysis);
    };
    if settings.lyapunov.interval != period {
        return Err(ForcedError::InvalidInput(
            "an automatic transient renormalizes the exponents once per forcing period",
        ));
    }
    // Each further block integrates the record and the exponents before its own.
    let block =
        settings.run.periods + settings.lyapunov.settle + settings.lyapunov.renormalizations;
    let next = RunSettings {
        transient_periods: 0,
        ..settings.run
    };
    let mut previous: Option<MotionKind> = None;
    loop {
        let kind = analysis.classification.kind;
        if previous.is_some_and(|p| same_verdict(p, kind)) {
            return Ok(analysis);
        }
        let before = analysis.transient_periods + block;
        if before > extend.max_transient_periods {
            analysis.capped = true;
            return Ok(analysis);
        }
        previous = Some(kind);
        let t0 = *analysis
            .lyapunov
            .times
            .last()
            .unwrap_or(&analysis.trajectory.end());
        let blocks = analysis.blocks;
        analysis = read(
            field,
            &analysis.lyapunov.state,
            t0,
            before,
            period,
            settings,
            &next,
        )?;
        analysis.blocks = blocks + 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forced::test_systems::{duffing, forced_linear, linear_response};
    use crate::forced::{recurrence_period, Extension};
    use crate::integrate::Dopri5;
    use std::f64::consts::TAU;

    /// A weakly damped linear oscillator (omega = 1) forced at 6/7 of its damped
    /// frequency: its stroboscopic map turns the free oscillation by 7/6, i.e.
    /// 1/6 of a turn per period, and shrinks it by exp(-zeta T) only. From
    /// `offset` (relative to the amplitude) off the steady response, the points
    /// spiral onto the period-1 point and nearly recur after 6 periods.
    fn spiral(zeta: f64, transient: usize, extend: Option<Extension>) -> Analysis {
        let damped = (1.0 - zeta * zeta).sqrt();
        let omega = 6.0 * damped / 7.0;
        let sys = forced_linear(1.0, zeta, 1.0, omega);
        let field = sys.first_order().unwrap();
        let (a, phi) = linear_response(1.0, zeta, 1.0, omega);
        let x0 = [a * phi.cos() + 1e-3 * a, a * omega * phi.sin()];
        let integrator = Dopri5 {
            rtol: 1e-11,
            atol: 1e-11 * a,
            max_steps: 10_000_000,
            ..Dopri5::default()
        };
        let period = TAU / omega;
        let settings = AnalysisSettings {
            run: RunSettings {
                integrator,
                transient_periods: transient,
                periods: 100,
                samples_per_period: 8,
            },
            lyapunov: LyapunovSettings {
                integrator,
                exponents: 1,
                interval: period,
                settle: 20,
                renormalizations: 100,
                blocks: 10,
            },
            classify: ClassifySettings {
                max_period: 16,
                recurrence_tolerance: 1e-5,
                max_curves: 4,
                max_order_defects: 0.01,
                plane: [0, 1],
                significance: 4.0,
                zero_exponent: 1e-6,
            },
            extend,
        };
        analyse(&field, &x0, period, &settings).unwrap()
    }

    #[test]
    fn a_slowly_attracting_period_1_orbit_is_not_period_6() {
        // zeta = 1e-5: the recurrence test alone finds period 6 (the spiral's
        // points return after 6 periods to 1e-7 of the motion's size while they
        // sit 5e-4 of it from the orbit); the settling evidence refuses it.
        let a = spiral(1e-5, 300, None);
        let size = a.trajectory.size();
        let r = recurrence_period(&a.section, size, 16, 1e-5).unwrap();
        assert_eq!(r.period, 6, "{r:?}");
        assert_eq!(
            a.classification.kind,
            MotionKind::Transient { period: 6 },
            "{:?}",
            a.classification
        );
        let s = a.classification.settling.unwrap();
        // Measured on the points' own scale the recurrence is 6 zeta T = 4.4e-4.
        assert!(s.own_scale > 1e-4 && s.own_scale < 1e-3, "{s:?}");
        // exp(-zeta t) after 300 periods of 7.33: 0.98.
        assert!(s.contraction.unwrap() > 0.9, "{s:?}");
        assert_eq!((a.transient_periods, a.blocks, a.capped), (300, 1, false));
    }

    #[test]
    fn an_automatic_transient_runs_until_the_period_1_orbit_is_reached() {
        // zeta = 2e-3 (the joint's slow stretch): a short fixed transient is no
        // period k > 1; run on in blocks, the verdict becomes period 1 once
        // exp(-zeta t) <= 1e-5 (t >= 5756, 785 periods), and holds for two blocks.
        let short = spiral(2e-3, 100, None);
        assert!(
            !matches!(short.classification.kind, MotionKind::Periodic { period } if period > 1),
            "{:?}",
            short.classification
        );
        let cap = Extension {
            max_transient_periods: 20_000,
        };
        let a = spiral(2e-3, 100, Some(cap));
        assert_eq!(
            a.classification.kind,
            MotionKind::Periodic { period: 1 },
            "{:?}",
            a.classification
        );
        assert!(!a.capped && a.blocks >= 3, "{} blocks", a.blocks);
        // Blocks of 100 recorded + 20 + 100 exponent periods after the first 100.
        assert_eq!((a.transient_periods - 100) % 220, 0);
        assert!(2e-3 * a.transient_periods as f64 * a.trajectory.period > 1e-5f64.ln().abs());
        // A cap below the settling time stops there and says so.
        let capped = spiral(
            2e-3,
            100,
            Some(Extension {
                max_transient_periods: 400,
            }),
        );
        assert!(
            capped.capped && capped.transient_periods == 320,
            "{} {}",
            capped.capped,
            capped.transient_periods
        );
    }

    /// The twin-well Duffing `x'' + 0.25 x' - x + x^3 = 0.264 cos t`, just below
    /// the crisis (near gamma = 0.265) that makes its chaotic set an attractor:
    /// there the set is a chaotic saddle, and a motion wanders chaotically for a
    /// start-dependent time (shown by long integration: tens to hundreds of
    /// forcing periods) before it escapes to a periodic orbit in one well.
    fn transient_chaos(x0: [f64; 2], transient: usize, extend: Option<Extension>) -> Analysis {
        let sys = duffing(0.25, -1.0, 1.0, 0.264, 1.0);
        let field = sys.first_order().unwrap();
        let integrator = Dopri5 {
            rtol: 1e-10,
            atol: 1e-10,
            max_steps: 10_000_000,
            ..Dopri5::default()
        };
        let settings = AnalysisSettings {
            run: RunSettings {
                integrator,
                transient_periods: transient,
                periods: 100,
                samples_per_period: 16,
            },
            lyapunov: LyapunovSettings {
                integrator,
                exponents: 1,
                interval: TAU,
                settle: 20,
                renormalizations: 100,
                blocks: 10,
            },
            classify: ClassifySettings {
                max_period: 16,
                recurrence_tolerance: 1e-6,
                max_curves: 4,
                max_order_defects: 0.01,
                plane: [0, 1],
                significance: 4.0,
                zero_exponent: 1e-3,
            },
            extend,
        };
        analyse(&field, &x0, TAU, &settings).unwrap()
    }

    #[test]
    fn transient_chaos_escapes_and_its_short_verdicts_depend_on_the_start() {
        // 24 starts across both wells. Run long (the automatic transient), every one
        // escapes to the period-1 orbit, at a start-dependent time. With a short
        // fixed transient (20 periods) most are unresolved, but a start still on
        // the chaotic saddle is called chaotic with a significant positive exponent
        // (measured: 0.128 +- 0.016 at (0.3, -0.3), which escapes after 680
        // periods): no single finite run can tell transient chaos from chaos. What
        // does tell is the set of verdicts over the starts, which is not one verdict.
        let cap = Extension {
            max_transient_periods: 5000,
        };
        let starts: Vec<[f64; 2]> = (0..24)
            .map(|k| [-1.5 + 0.6 * (k % 6) as f64, -0.9 + 0.6 * (k / 6) as f64])
            .collect();
        let mut lengths = Vec::new();
        let mut short_kinds: Vec<MotionKind> = Vec::new();
        let mut on_the_saddle = None;
        for &x0 in &starts {
            let long = transient_chaos(x0, 20, Some(cap));
            assert!(
                matches!(long.classification.kind, MotionKind::Periodic { period: 1 })
                    && !long.capped,
                "{x0:?}: {:?} after {}",
                long.classification,
                long.transient_periods
            );
            lengths.push(long.transient_periods);
            let kind = transient_chaos(x0, 20, None).classification.kind;
            if kind == MotionKind::Chaotic {
                // Chaotic through the short run's record and exponents (periods 20
                // to 240), escaped only in a later block.
                assert!(
                    long.transient_periods > 240,
                    "{x0:?}: {}",
                    long.transient_periods
                );
                on_the_saddle.get_or_insert(x0);
            }
            if !short_kinds.contains(&kind) {
                short_kinds.push(kind);
            }
        }
        lengths.sort_unstable();
        assert!(lengths[0] < lengths[lengths.len() - 1], "{lengths:?}");
        // The chaotic saddle is there (a short run on it is chaotic), and the
        // starts disagree among themselves.
        assert!(
            short_kinds.contains(&MotionKind::Chaotic) && short_kinds.len() >= 2,
            "{short_kinds:?} {lengths:?}"
        );
        // Starts 1e-9 apart on the saddle escape after different times: when a
        // run settles is the last digits' business, not the parameters'.
        let x0 = on_the_saddle.unwrap();
        let mut escapes: Vec<usize> = (0..4)
            .map(|j| {
                let nearby = [x0[0] + 1e-9 * j as f64, x0[1]];
                transient_chaos(nearby, 20, Some(cap)).transient_periods
            })
            .collect();
        escapes.sort_unstable();
        escapes.dedup();
        assert!(escapes.len() >= 2, "{escapes:?}");
    }
}
