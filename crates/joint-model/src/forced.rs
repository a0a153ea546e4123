//! The forced response of Section 5 (docs/model.md section 6): the paper's four cases in
//! SI units, eccentricity `e` [m] and spindle frequency [Hz], and their
//! dimensionless form.
//!
//! With the reference set (docs/model.md section 7) the forcing enters as `eps / ro =
//! e / r`, the eccentricity over the depth of cut (eq. (23)-(25): both are
//! normalized by `L/2`), and the spindle frequency as `Omega / omega0`, the time
//! unit being `1 / omega0`, `omega0 = sqrt(Q/m) = 930 rad/s`.

use continuation::forced::{
    AnalysisSettings, ClassifySettings, LyapunovSettings, MotionKind, RunSettings,
};
use continuation::integrate::Dopri5;

use crate::params::{NormalizedParams, ParamError, PhysicalParams};

/// The response the paper reports for a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PaperResponse {
    /// Period doubled (Figure 8).
    PeriodDoubled,
    /// Quasiperiodic (Figure 9).
    Quasiperiodic,
    /// Synchronous, mode-locked with a long period in forcing periods (Figure 10:
    /// `u1(t) = u1(t + m T)`, `m = 52`).
    ModeLocked {
        /// The period in forcing periods.
        period: usize,
    },
    /// Aperiodic, with a broad-band spectrum (Figure 11).
    Aperiodic,
}

impl PaperResponse {
    /// Whether a computed kind of motion is the paper's.
    pub fn matches(self, kind: MotionKind) -> bool {
        match (self, kind) {
            (PaperResponse::PeriodDoubled, MotionKind::Periodic { period }) => period == 2,
            (PaperResponse::Quasiperiodic, MotionKind::Quasiperiodic { .. }) => true,
            (PaperResponse::ModeLocked { period: m }, MotionKind::Periodic { period }) => {
                period == m
            }
            (PaperResponse::Aperiodic, MotionKind::Chaotic) => true,
            _ => false,
        }
    }
}

/// One forced case: tool point (normalized by `L/2`, `yc = 2`), eccentricity and
/// spindle frequency, and what the paper saw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedCase {
    /// The paper's figure.
    pub figure: u8,
    /// Tool point xc / (L/2).
    pub xc: f64,
    /// Eccentricity e [m].
    pub e: f64,
    /// Spindle frequency [Hz].
    pub spindle_hz: f64,
    /// The paper's response.
    pub paper: PaperResponse,
}

/// The four cases of docs/model.md section 6 (the paper's Figures 8-11).
pub const PAPER_CASES: [ForcedCase; 4] = [
    ForcedCase {
        figure: 8,
        xc: -1.7,
        e: 12e-6,
        spindle_hz: 500.0,
        paper: PaperResponse::PeriodDoubled,
    },
    ForcedCase {
        figure: 9,
        xc: -1.5,
        e: 2e-6,
        spindle_hz: 350.0,
        paper: PaperResponse::Quasiperiodic,
    },
    ForcedCase {
        figure: 10,
        xc: -1.45,
        e: 5e-6,
        // 2000 rad/s.
        spindle_hz: 1000.0 / std::f64::consts::PI,
        paper: PaperResponse::ModeLocked { period: 52 },
    },
    ForcedCase {
        figure: 11,
        xc: -1.45,
        e: 12e-6,
        spindle_hz: 320.0,
        paper: PaperResponse::Aperiodic,
    },
];

impl ForcedCase {
    /// The reference set in SI units with this tool point, eccentricity and spindle
    /// frequency.
    pub fn physical(&self) -> PhysicalParams {
        let reference = PhysicalParams::reference();
        PhysicalParams {
            xc: self.xc * reference.l / 2.0,
            e: self.e,
            spindle_hz: self.spindle_hz,
            ..reference
        }
    }

    /// The dimensionless parameters: `eps / ro = e / r`, `Omega = 2 pi f / omega0`.
    pub fn params(&self) -> Result<NormalizedParams, ParamError> {
        self.physical().dimensionless()
    }
}

/// The forcing period `2 pi / Omega` in the time unit of `p`.
pub fn forcing_period(p: &NormalizedParams) -> f64 {
    std::f64::consts::TAU / p.omega
}

/// The integrator for the joint's forced motion: relative tolerance `rtol`, and
/// the absolute tolerance the same fraction of the depth of cut `ro`, the scale of
/// every coordinate (the fixed point and the cycles are fractions of `ro`, about
/// 1e-5 in normalized units), so that the error control is relative to the motion
/// and not swamped by a fixed `atol`.
pub fn integrator(p: &NormalizedParams, rtol: f64, max_steps: usize) -> Dopri5 {
    Dopri5 {
        rtol,
        atol: rtol * p.ro,
        max_steps,
        ..Dopri5::default()
    }
}

/// The joint's standard reading of a forced motion (2-DOF, state `(u1, u2, u1',
/// u2')`): `transient` forcing periods discarded, `periods` recorded at 32 samples
/// per period and as many renormalizations of the largest Lyapunov exponent (one
/// per period, the first 50 discarded, 10 blocks), periods up to 128 recognized to
/// 1e-5 of the size of the motion, invariant curves ordered in the plane `(u1,
/// u1')`, an exponent nonzero beyond 4 standard errors and 1e-5 per time unit.
pub fn analysis_settings(
    p: &NormalizedParams,
    rtol: f64,
    transient: usize,
    periods: usize,
) -> AnalysisSettings {
    let integrator = integrator(p, rtol, usize::MAX);
    AnalysisSettings {
        run: RunSettings {
            integrator,
            transient_periods: transient,
            periods,
            samples_per_period: 32,
        },
        lyapunov: LyapunovSettings {
            integrator,
            exponents: 1,
            interval: forcing_period(p),
            settle: 50,
            renormalizations: periods,
            blocks: 10,
        },
        classify: ClassifySettings {
            max_period: 128,
            recurrence_tolerance: 1e-5,
            max_curves: 8,
            max_order_defects: 0.01,
            plane: [0, 2],
            significance: 4.0,
            zero_exponent: 1e-5,
        },
        extend: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cases_convert_to_the_dimensionless_forcing() {
        let omega0 = 930.0;
        for case in PAPER_CASES {
            let p = case.params().unwrap();
            // eps / ro = e / r with r = 16 micrometres.
            assert!((p.eps / p.ro - case.e / 16e-6).abs() < 1e-12);
            let omega = 2.0 * std::f64::consts::PI * case.spindle_hz / omega0;
            assert!((p.omega - omega).abs() < 1e-12);
            assert!((p.xc - case.xc).abs() < 1e-12 && (p.yc - 2.0).abs() < 1e-12);
            assert!((forcing_period(&p) * p.omega - std::f64::consts::TAU).abs() < 1e-12);
            assert!((p.sigma() - 3.4).abs() < 1e-9);
        }
        let figure10 = PAPER_CASES[2].params().unwrap();
        assert!((figure10.omega * omega0 - 2000.0).abs() < 1e-9);
    }

    /// The steady motion of a case from next to the fixed point, with 1000 forcing
    /// periods of transient and 1000 recorded.
    fn steady(case: &ForcedCase) -> continuation::forced::Analysis {
        let p = case.params().unwrap();
        let field_system = crate::motion::relative(&p).unwrap();
        let field = field_system.first_order().unwrap();
        let settings = analysis_settings(&p, 1e-9, 1000, 1000);
        let x0 = [0.01 * p.ro, 0.0, 0.0, 0.0];
        continuation::forced::analyse(&field, &x0, forcing_period(&p), &settings).unwrap()
    }

    // What the reference set gives in the four cases (the runner's jobs show the
    // convergence): three are the paper's kinds; at 2000 rad/s the response is
    // synchronous with period 1, not the paper's 52.

    #[test]
    fn figure_8_is_period_doubled() {
        let a = steady(&PAPER_CASES[0]);
        assert_eq!(a.classification.kind, MotionKind::Periodic { period: 2 });
        assert!(a.lyapunov.largest() < -0.05, "{:?}", a.lyapunov.exponents);
    }

    #[test]
    fn figure_9_is_quasiperiodic() {
        let a = steady(&PAPER_CASES[1]);
        let kind = a.classification.kind;
        assert!(PAPER_CASES[1].paper.matches(kind), "{:?}", a.classification);
        let l = &a.lyapunov;
        assert!(
            l.largest().abs() < 4.0 * l.largest_error(),
            "{:?}",
            l.exponents
        );
    }

    #[test]
    fn figure_10_is_synchronous() {
        let a = steady(&PAPER_CASES[2]);
        assert_eq!(a.classification.kind, MotionKind::Periodic { period: 1 });
        assert!(a.lyapunov.largest() < -0.01, "{:?}", a.lyapunov.exponents);
    }

    #[test]
    fn figure_11_is_chaotic() {
        let a = steady(&PAPER_CASES[3]);
        assert_eq!(a.classification.kind, MotionKind::Chaotic);
        let l = &a.lyapunov;
        assert!(
            l.largest() > 0.03 && l.largest() > 8.0 * l.largest_error(),
            "{:?}",
            l.exponents
        );
    }

    #[test]
    fn paper_responses_match_their_kinds() {
        use PaperResponse::*;
        assert!(PeriodDoubled.matches(MotionKind::Periodic { period: 2 }));
        assert!(!PeriodDoubled.matches(MotionKind::Periodic { period: 4 }));
        assert!(ModeLocked { period: 52 }.matches(MotionKind::Periodic { period: 52 }));
        assert!(!ModeLocked { period: 52 }.matches(MotionKind::Periodic { period: 1 }));
        assert!(Aperiodic.matches(MotionKind::Chaotic));
        assert!(!Aperiodic.matches(MotionKind::Unresolved));
        assert!(Quasiperiodic.matches(MotionKind::Quasiperiodic {
            curves: 1,
            rotation_number: 0.3
        }));
    }
}
