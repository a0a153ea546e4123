//! Parameter sets of the traveling joint: physical (SI), normalized (docs/model.md
//! section 1, the paper's equations (7), (19)-(28)) and dimensionless (m1 = 1, Q = 1).

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A parameter that failed validation, named as in the job files.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamError {
    /// The value is NaN or infinite.
    #[error("parameter `{name}` is not finite ({value})")]
    NotFinite { name: &'static str, value: f64 },
    /// A mass, stiffness, load or depth that must be positive.
    #[error("parameter `{name}` must be positive, got {value}")]
    NotPositive { name: &'static str, value: f64 },
    /// A value outside its admissible open interval.
    #[error("parameter `{name}` must lie in ({lo}, {hi}), got {value}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        lo: f64,
        hi: f64,
    },
}

fn finite(name: &'static str, value: f64) -> Result<(), ParamError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ParamError::NotFinite { name, value })
    }
}

fn positive(name: &'static str, value: f64) -> Result<(), ParamError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ParamError::NotPositive { name, value })
    }
}

fn non_negative(name: &'static str, value: f64) -> Result<(), ParamError> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(ParamError::NotPositive { name, value })
    }
}

/// The checks every parameter set makes: positive magnitudes, non-negative ones,
/// finite signed ones, and a damping ratio in (0, 1).
fn check(
    positives: &[(&'static str, f64)],
    non_negatives: &[(&'static str, f64)],
    signed: &[(&'static str, f64)],
    zeta: f64,
) -> Result<(), ParamError> {
    for &(name, v) in positives {
        positive(name, v)?;
    }
    damping_ratio(zeta)?;
    for &(name, v) in non_negatives {
        non_negative(name, v)?;
    }
    for &(name, v) in signed {
        finite(name, v)?;
    }
    Ok(())
}

fn damping_ratio(value: f64) -> Result<(), ParamError> {
    finite("zeta", value)?;
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(ParamError::OutOfRange {
            name: "zeta",
            value,
            lo: 0.0,
            hi: 1.0,
        })
    }
}

/// The traveling joint in SI units (docs/model.md section 7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalParams {
    /// Support mass m [kg].
    pub m: f64,
    /// Rotational inertia J about the vertical axis [kg m^2].
    pub j: f64,
    /// Joint length L [m].
    pub l: f64,
    /// Width b of each contact surface [m].
    pub b: f64,
    /// Contact-layer coefficient c of the cubic law p = c delta^3 [N/m^5].
    pub c: f64,
    /// Vertical cutting load per unit depth Q, Pz = Q r [N/m].
    pub q: f64,
    /// Depth of cut r [m].
    pub r: f64,
    /// Workpiece eccentricity e [m].
    pub e: f64,
    /// Spindle frequency [Hz]; the forcing is at Omega = 2 pi times this.
    pub spindle_hz: f64,
    /// Modal damping ratio of the joint.
    pub zeta: f64,
    /// Cutting force ratio Px/Pz.
    pub fx: f64,
    /// Cutting force ratio Py/Pz.
    pub fy: f64,
    /// Tool point, longitudinal [m].
    pub xc: f64,
    /// Tool point, lateral [m].
    pub yc: f64,
    /// Lead-screw axis offset [m].
    pub ys: f64,
    /// Lead-screw stiffness [N/m].
    pub cs: f64,
}

/// The normalized parameters of docs/model.md section 1: lengths over L/2, rotation as
/// is, forces and stiffnesses still dimensional.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NormalizedParams {
    /// m1 = m.
    pub m1: f64,
    /// m2 = J/(L/2)^2, eq. (12).
    pub m2: f64,
    /// Joint contact stiffness S = c b L^3 / 20, eq. (28).
    pub stiffness: f64,
    /// Cutting load per unit (normalized) depth Q, eq. (16).
    pub q: f64,
    /// Force ratio Px/Pz.
    pub fx: f64,
    /// Force ratio Py/Pz.
    pub fy: f64,
    /// Tool point xc / (L/2).
    pub xc: f64,
    /// Tool point yc / (L/2).
    pub yc: f64,
    /// Pre-set depth of cut ro = r / (L/2).
    pub ro: f64,
    /// Eccentricity eps = 2 e / L, eq. (25).
    pub eps: f64,
    /// Spindle (forcing) frequency Omega [rad per time unit].
    pub omega: f64,
    /// Modal damping ratio.
    pub zeta: f64,
    /// Screw axis ys / (L/2).
    pub ys: f64,
    /// Lead-screw stiffness cs.
    pub cs: f64,
}

impl PhysicalParams {
    /// The reference set of docs/model.md section 7 at tool point xc = -1.5 (normalized),
    /// yc = 2, with no eccentricity.
    ///
    /// `c = 20 sigma Q / (b L^3 ro^2)` is not a double; of the doubles next to it,
    /// the one whose conversion gives sigma = [`REFERENCE_SIGMA`] exactly is taken,
    /// so that a job in SI units and one in dimensionless keys run the same sigma
    /// bit for bit. J is the slender support's m L^2 / 12, which
    /// [`PhysicalParams::dimensionless`] turns into mu = 1/3 exactly.
    pub fn reference() -> Self {
        let (m, l, b) = (50.0, 0.5, 0.05);
        let omega0: f64 = 930.0;
        let q = m * omega0 * omega0;
        let r = 16e-6;
        let ro = r / (l / 2.0);
        let sigma = REFERENCE_SIGMA;
        let mut p = Self {
            m,
            j: m * l * l / 12.0,
            l,
            b,
            c: 20.0 * sigma * q / (b * l.powi(3) * ro * ro),
            q,
            r,
            e: 0.0,
            spindle_hz: 0.0,
            zeta: 0.05,
            fx: 0.32,
            fy: 0.4,
            xc: -1.5 * l / 2.0,
            yc: 2.0 * l / 2.0,
            ys: 0.0,
            cs: 0.0,
        };
        p.c = nearest_exact(p.c, |c| Self { c, ..p }.dimensionless_sigma() == sigma);
        p
    }

    /// sigma = s ro^2 as the conversion gives it (NaN for an invalid set).
    fn dimensionless_sigma(&self) -> f64 {
        self.dimensionless().map_or(f64::NAN, |d| d.sigma())
    }

    /// The dimensionless set (m1 = 1, Q = 1, docs/model.md section 2) straight from
    /// the SI values: [`NormalizedParams::dimensionless`] of the normalized set, but
    /// with mu = m2/m1 = J / (m (L/2)^2) computed as `(J / (m L^2 / 12)) / 3`, the
    /// inertia relative to a slender uniform bar of the joint's length, over 3.
    ///
    /// Both orders are within a few ulps of the true ratio, but no double J makes
    /// `J / (L/2)^2 / m` (or any other order of the direct quotient) equal the
    /// double 1/3; in this order a support given as a slender bar (`J = m L^2 / 12`
    /// evaluated in doubles, or the shortest decimal of that double, as in the
    /// reference set) has ratio 1 exactly and so mu = 1/3 bit for bit, the same mu
    /// as a job in dimensionless keys.
    pub fn dimensionless(&self) -> Result<NormalizedParams, ParamError> {
        let slender_bar = self.m * self.l * self.l / 12.0;
        Ok(NormalizedParams {
            m2: self.j / slender_bar / 3.0,
            ..self.normalized()?.dimensionless()
        })
    }

    /// Checks every value, naming the first that is not admissible.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(
            &[
                ("m", self.m),
                ("j", self.j),
                ("l", self.l),
                ("b", self.b),
                ("c", self.c),
                ("q", self.q),
                ("r", self.r),
            ],
            &[
                ("e", self.e),
                ("spindle_hz", self.spindle_hz),
                ("cs", self.cs),
            ],
            &[
                ("fx", self.fx),
                ("fy", self.fy),
                ("xc", self.xc),
                ("yc", self.yc),
                ("ys", self.ys),
            ],
            self.zeta,
        )
    }

    /// The normalized set (docs/model.md section 1): lengths over L/2, eq. (7), (19).
    pub fn normalized(&self) -> Result<NormalizedParams, ParamError> {
        self.validate()?;
        let half = self.l / 2.0;
        let p = NormalizedParams {
            m1: self.m,
            m2: self.j / (half * half),
            stiffness: self.c * self.b * self.l.powi(3) / 20.0,
            q: self.q,
            fx: self.fx,
            fy: self.fy,
            xc: self.xc / half,
            yc: self.yc / half,
            ro: self.r / half,
            eps: self.e / half,
            omega: 2.0 * std::f64::consts::PI * self.spindle_hz,
            zeta: self.zeta,
            ys: self.ys / half,
            cs: self.cs,
        };
        p.validate()?;
        Ok(p)
    }
}

/// sigma = s ro^2 of the reference set (docs/model.md section 7).
pub const REFERENCE_SIGMA: f64 = 3.4;

/// The double within 8 ulps of the positive `value`, nearest first, for which
/// `exact` holds; `value` itself if none does.
fn nearest_exact(value: f64, exact: impl Fn(f64) -> bool) -> f64 {
    let bits = value.to_bits();
    (0..=8u64)
        .flat_map(|d| [bits + d, bits - d])
        .map(f64::from_bits)
        .find(|&v| exact(v))
        .unwrap_or(value)
}

impl NormalizedParams {
    /// The reference set of docs/model.md section 7 in dimensionless form, xc = -1.5.
    pub fn reference() -> Self {
        PhysicalParams::reference()
            .dimensionless()
            .expect("the reference set is valid")
    }

    /// Checks every value, naming the first that is not admissible.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(
            &[
                ("m1", self.m1),
                ("m2", self.m2),
                ("stiffness", self.stiffness),
                ("q", self.q),
                ("ro", self.ro),
            ],
            &[("eps", self.eps), ("omega", self.omega), ("cs", self.cs)],
            &[
                ("fx", self.fx),
                ("fy", self.fy),
                ("xc", self.xc),
                ("yc", self.yc),
                ("ys", self.ys),
            ],
            self.zeta,
        )
    }

    /// The reference frequency omega0 = sqrt(Q/m1), the inverse of the time unit of
    /// the dimensionless form.
    pub fn omega0(&self) -> f64 {
        (self.q / self.m1).sqrt()
    }

    /// Moment arm factor fa = fy xc + fx yc, eq. (21).
    pub fn fa(&self) -> f64 {
        self.fy * self.xc + self.fx * self.yc
    }

    /// Dimensionless contact stiffness s = S/Q.
    pub fn s(&self) -> f64 {
        self.stiffness / self.q
    }

    /// sigma = s ro^2, the one combination of s and ro the dynamics of z/ro depend on
    /// (docs/model.md section 2).
    pub fn sigma(&self) -> f64 {
        self.s() * self.ro * self.ro
    }

    /// The dimensionless form: divide by Q and take time in units of 1/omega0, so
    /// m1 = 1, Q = 1, S -> s, m2 -> m2/m1, cs -> cs/Q, Omega -> Omega/omega0.
    pub fn dimensionless(&self) -> Self {
        let omega0 = self.omega0();
        Self {
            m1: 1.0,
            m2: self.m2 / self.m1,
            stiffness: self.s(),
            q: 1.0,
            omega: self.omega / omega0,
            cs: self.cs / self.q,
            ..*self
        }
    }

    /// The same set with another tool point.
    pub fn with_tool(self, xc: f64, yc: f64) -> Self {
        Self { xc, yc, ..self }
    }

    /// The same set with s chosen so that s ro^2 = sigma at the given ro.
    pub fn with_sigma(self, sigma: f64, ro: f64) -> Self {
        Self {
            stiffness: sigma / (ro * ro) * self.q,
            ro,
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_set_matches_model_section_7() {
        let p = NormalizedParams::reference();
        // Exactly the dimensionless reference, not to a rounding.
        assert_eq!(p.sigma(), REFERENCE_SIGMA);
        assert_eq!(p.ro, 6.4e-5);
        assert_eq!(p.m2, 1.0 / 3.0);
        assert_eq!((p.fx, p.fy, p.zeta, p.yc), (0.32, 0.4, 0.05, 2.0));
        // ... and the SI values the nearest doubles to their formulas, within ulps.
        let si = PhysicalParams::reference();
        assert!((si.j / (50.0 * 0.25 / 12.0) - 1.0).abs() < 1e-15);
        assert!(
            (si.c / (20.0 * 3.4 * si.q / (0.05 * 0.125 * 6.4e-5 * 6.4e-5)) - 1.0).abs() < 1e-15
        );
        assert!((p.s() - 8.300_781_25e8).abs() < 1e-3);
        assert!((p.xc + 1.5).abs() < 1e-14 && (p.yc - 2.0).abs() < 1e-14);
        let phys = PhysicalParams::reference();
        assert!((phys.c / 1.1487e20 - 1.0).abs() < 1e-3);
        assert!((phys.normalized().unwrap().omega0() - 930.0).abs() < 1e-9);
    }

    #[test]
    fn si_reference_gives_every_dimensionless_value_bit_for_bit() {
        // The SI reference, and J as a job file writes it (the shortest decimal of
        // 50 * 0.5^2 / 12), converted: every dimensionless value is the reference's
        // double exactly.
        let si = PhysicalParams::reference();
        let written = PhysicalParams {
            j: 1.041_666_666_666_666_7,
            ..si
        };
        assert_eq!(written.j, si.j);
        for p in [si, written] {
            let d = p.dimensionless().unwrap();
            assert_eq!((d.m1, d.q), (1.0, 1.0));
            assert_eq!(d.sigma(), 3.4);
            assert_eq!(d.m2, 1.0 / 3.0);
            assert_eq!(d.ro, 6.4e-5);
            assert_eq!((d.xc, d.yc), (-1.5, 2.0));
            assert_eq!((d.fx, d.fy, d.zeta), (0.32, 0.4, 0.05));
            assert_eq!((d.eps, d.omega, d.ys, d.cs), (0.0, 0.0, 0.0, 0.0));
        }
        // An inertia that is not the slender bar's keeps its own ratio: twice the
        // bar's is mu = 2/3, within an ulp of the direct quotient J / (m (L/2)^2).
        let heavy = PhysicalParams {
            j: 2.0 * si.j,
            ..si
        };
        let d = heavy.dimensionless().unwrap();
        assert_eq!(d.m2, 2.0 / 3.0);
        let direct = heavy.j / (heavy.m * 0.25 * 0.25);
        assert!((d.m2 - direct).abs() <= f64::EPSILON * direct);
        let odd = PhysicalParams {
            j: 0.7,
            m: 13.0,
            l: 0.31,
            ..si
        };
        let direct = odd.j / (odd.m * 0.155 * 0.155);
        let d = odd.dimensionless().unwrap();
        assert!((d.m2 - direct).abs() <= 4.0 * f64::EPSILON * direct);
    }

    #[test]
    fn bad_values_name_the_parameter() {
        let mut phys = PhysicalParams::reference();
        phys.m = -1.0;
        assert_eq!(
            phys.normalized(),
            Err(ParamError::NotPositive {
                name: "m",
                value: -1.0
            })
        );
        let mut p = NormalizedParams::reference();
        p.zeta = 1.5;
        let err = p.validate().unwrap_err();
        assert!(err.to_string().contains("`zeta`"), "{err}");
        p.zeta = 0.05;
        p.xc = f64::NAN;
        assert!(matches!(
            p.validate(),
            Err(ParamError::NotFinite { name: "xc", .. })
        ));
    }

    #[test]
    fn dimensionless_form_keeps_the_dimensionless_groups() {
        let n = PhysicalParams::reference().normalized().unwrap();
        let d = n.dimensionless();
        assert_eq!((d.m1, d.q), (1.0, 1.0));
        assert!((d.sigma() - n.sigma()).abs() < 1e-12);
        assert!((d.m2 - n.m2 / n.m1).abs() < 1e-15);
    }
}
