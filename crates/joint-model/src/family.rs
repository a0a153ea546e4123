//! The traveling joint as one-parameter families for `continuation`: any named
//! parameter of the normalized set varied, the others held.

use std::fmt;
use std::str::FromStr;

use continuation::codim2::TwoParameterFamily;
use continuation::family::{FamilyError, SystemFamily};
use continuation::polynomial::PolynomialSystem;
use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::fixed_point::FixedPoint;
use crate::motion;
use crate::params::NormalizedParams;
use crate::stability::Linearization;

/// A parameter of [`NormalizedParams`] that a branch can be followed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parameter {
    /// Tool point xc (normalized by L/2).
    Xc,
    /// Tool point yc (normalized by L/2).
    Yc,
    /// sigma = s ro^2, with ro held (s changes).
    Sigma,
    /// Modal damping ratio.
    Zeta,
    /// Mass ratio mu = m2/m1 (m2 changes).
    Mu,
    /// Force ratio fx.
    Fx,
    /// Force ratio fy.
    Fy,
    /// Depth of cut ro, with s held.
    Ro,
    /// Eccentricity eps.
    Eps,
    /// Forcing frequency Omega.
    Omega,
}

impl Parameter {
    /// Every parameter, in documentation order.
    pub const ALL: [Parameter; 10] = [
        Parameter::Xc,
        Parameter::Yc,
        Parameter::Sigma,
        Parameter::Zeta,
        Parameter::Mu,
        Parameter::Fx,
        Parameter::Fy,
        Parameter::Ro,
        Parameter::Eps,
        Parameter::Omega,
    ];

    /// The name used in job files and tables.
    pub fn name(self) -> &'static str {
        match self {
            Parameter::Xc => "xc",
            Parameter::Yc => "yc",
            Parameter::Sigma => "sigma",
            Parameter::Zeta => "zeta",
            Parameter::Mu => "mu",
            Parameter::Fx => "fx",
            Parameter::Fy => "fy",
            Parameter::Ro => "ro",
            Parameter::Eps => "eps",
            Parameter::Omega => "omega",
        }
    }

    /// The label of an axis in this parameter, with its unit.
    pub fn axis_label(self) -> &'static str {
        match self {
            Parameter::Xc => "xc (tool position over L/2)",
            Parameter::Yc => "yc (tool position over L/2)",
            Parameter::Sigma => "\u{3c3} = s r\u{2080}\u{b2}",
            Parameter::Zeta => "\u{3b6} (damping ratio)",
            Parameter::Mu => "\u{3bc} = m\u{2082} / m\u{2081}",
            Parameter::Fx => "fx = Px / Pz",
            Parameter::Fy => "fy = Py / Pz",
            Parameter::Ro => "r\u{2080} (depth of cut over L/2)",
            Parameter::Eps | Parameter::Omega => self.name(),
        }
    }

    /// The value of this parameter in `p`.
    pub fn get(self, p: &NormalizedParams) -> f64 {
        match self {
            Parameter::Xc => p.xc,
            Parameter::Yc => p.yc,
            Parameter::Sigma => p.sigma(),
            Parameter::Zeta => p.zeta,
            Parameter::Mu => p.m2 / p.m1,
            Parameter::Fx => p.fx,
            Parameter::Fy => p.fy,
            Parameter::Ro => p.ro,
            Parameter::Eps => p.eps,
            Parameter::Omega => p.omega,
        }
    }

    /// `p` with this parameter set to `value`.
    pub fn set(self, p: NormalizedParams, value: f64) -> NormalizedParams {
        match self {
            Parameter::Xc => NormalizedParams { xc: value, ..p },
            Parameter::Yc => NormalizedParams { yc: value, ..p },
            Parameter::Sigma => p.with_sigma(value, p.ro),
            Parameter::Zeta => NormalizedParams { zeta: value, ..p },
            Parameter::Mu => NormalizedParams {
                m2: value * p.m1,
                ..p
            },
            Parameter::Fx => NormalizedParams { fx: value, ..p },
            Parameter::Fy => NormalizedParams { fy: value, ..p },
            Parameter::Ro => NormalizedParams { ro: value, ..p },
            Parameter::Eps => NormalizedParams { eps: value, ..p },
            Parameter::Omega => NormalizedParams { omega: value, ..p },
        }
    }
}

impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown parameter name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown parameter `{0}` (expected one of xc, yc, sigma, zeta, mu, fx, fy, ro, eps, omega)"
)]
pub struct UnknownParameter(pub String);

impl FromStr for Parameter {
    type Err = UnknownParameter;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Parameter::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| UnknownParameter(s.to_string()))
    }
}

/// Which form of the equations of motion a family hands out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinates {
    /// Absolute coordinates z, eq. (29): the equilibrium moves with the parameter.
    Absolute,
    /// Relative coordinates u = z - z~, eq. (32): the equilibrium is u = 0.
    Relative,
}

/// The 2-DOF traveling joint with one parameter varied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointFamily {
    /// The parameters held fixed.
    pub base: NormalizedParams,
    /// The parameter varied.
    pub parameter: Parameter,
    /// The form of the equations.
    pub coordinates: Coordinates,
}

impl JointFamily {
    /// The parameter set at `lambda`.
    pub fn params(&self, lambda: f64) -> NormalizedParams {
        self.parameter.set(self.base, lambda)
    }

    /// A rest point `absolute` of the absolute system (29) in this family's
    /// coordinates: itself, or u = 0 in the relative coordinates (32), whose
    /// equilibrium is the origin at every parameter value.
    pub fn rest_point(&self, absolute: &[f64]) -> Vec<f64> {
        match self.coordinates {
            Coordinates::Absolute => absolute.to_vec(),
            Coordinates::Relative => vec![0.0; absolute.len()],
        }
    }
}

impl SystemFamily for JointFamily {
    fn system(&self, lambda: f64) -> Result<PolynomialSystem, FamilyError> {
        let p = self.params(lambda);
        // The relative form is evaluated many times per branch point (Newton, the
        // parameter derivative); it takes the fixed point by Newton from the
        // approximation alone. Its uniqueness is checked where the equilibrium
        // branch is computed (absolute form, `FixedPoint::solve` at every
        // evaluated point).
        let sys = match self.coordinates {
            Coordinates::Absolute => motion::absolute(&p),
            Coordinates::Relative => {
                relative_linearization(&p).and_then(|lin| motion::relative_at(&p, &lin))
            }
        };
        sys.map_err(|e| FamilyError {
            lambda,
            message: e.to_string(),
        })
    }

    /// The relative system is set in place ([`motion::set_relative_at`]): a
    /// cycle corrector asks for it at two or three parameter values a Newton
    /// step. The absolute system is built anew.
    fn update_system(&self, lambda: f64, sys: &mut PolynomialSystem) -> Result<(), FamilyError> {
        let p = self.params(lambda);
        let updated = match self.coordinates {
            Coordinates::Absolute => motion::absolute(&p).map(|new| *sys = new),
            Coordinates::Relative => {
                relative_linearization(&p).and_then(|lin| motion::set_relative_at(&p, &lin, sys))
            }
        };
        updated.map_err(|e| FamilyError {
            lambda,
            message: e.to_string(),
        })
    }

    /// The absolute system's statics need no fixed point (its damping does):
    /// [`motion::absolute_statics`], the parameters validated as the whole
    /// system's are. The fixed point, its uniqueness and the damping are checked
    /// when the point is evaluated. The relative system's statics are the whole.
    fn statics(&self, lambda: f64) -> Result<PolynomialSystem, FamilyError> {
        let p = self.params(lambda);
        let sys = match self.coordinates {
            Coordinates::Absolute => motion::absolute_statics(&p),
            Coordinates::Relative => return self.system(lambda),
        };
        sys.map_err(|e| FamilyError {
            lambda,
            message: e.to_string(),
        })
    }

    /// The absolute statics set in place ([`motion::set_absolute_statics`]);
    /// the relative system's built anew.
    fn update_statics(&self, lambda: f64, sys: &mut PolynomialSystem) -> Result<(), FamilyError> {
        match self.coordinates {
            Coordinates::Absolute => motion::set_absolute_statics(&self.params(lambda), sys)
                .map_err(|e| FamilyError {
                    lambda,
                    message: e.to_string(),
                }),
            Coordinates::Relative => {
                *sys = self.statics(lambda)?;
                Ok(())
            }
        }
    }
}

/// The linearization the relative form is taken about: the fixed point by Newton
/// from the approximation alone (its uniqueness is checked where the
/// equilibrium branch is computed, in absolute form).
fn relative_linearization(p: &NormalizedParams) -> Result<Linearization, ModelError> {
    FixedPoint::newton_from_approximation(p)
        .map_err(ModelError::from)
        .and_then(|fp| Linearization::around(p, fp))
}

/// The 2-DOF traveling joint with two parameters varied: the plane in which a
/// boundary (a Hopf curve, a fold-of-cycles curve) is followed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointFamily2 {
    /// The parameters held fixed.
    pub base: NormalizedParams,
    /// The first (tracked) parameter.
    pub first: Parameter,
    /// The second parameter.
    pub second: Parameter,
    /// The form of the equations.
    pub coordinates: Coordinates,
}

impl JointFamily2 {
    /// The one-parameter family along `first` with `second` held at `value`.
    pub fn line(&self, value: f64) -> JointFamily {
        JointFamily {
            base: self.second.set(self.base, value),
            parameter: self.first,
            coordinates: self.coordinates,
        }
    }
}

impl TwoParameterFamily for JointFamily2 {
    fn system(&self, first: f64, second: f64) -> Result<PolynomialSystem, FamilyError> {
        self.line(second).system(first)
    }
}

#[cfg(test)]
mod tests {
    use continuation::arclength::Settings;
    use continuation::equilibrium::{equilibrium_branch, EquilibriumSettings};

    use super::*;

    /// The equilibrium branch by the absolute family's cheap statics is the one
    /// the whole system at every residual gives (a closure family, whose statics
    /// are its whole system), bit for bit: points, eigenvalues and Hopf points.
    #[test]
    fn statics_give_the_whole_system_s_equilibrium_branch() {
        let family = JointFamily {
            base: NormalizedParams::reference(),
            parameter: Parameter::Xc,
            coordinates: Coordinates::Absolute,
        };
        let whole = |lambda: f64| family.system(lambda);
        let settings = EquilibriumSettings {
            arclength: Settings {
                max_step: 0.02,
                ..Settings::default()
            },
            lambda_min: -1.8,
            lambda_max: -0.3,
            max_points: 1000,
            scale: family.base.ro,
            lambda_tolerance: 1e-10,
        };
        let x0 = FixedPoint::solve(&family.params(-1.8)).unwrap().z;
        let cheap = equilibrium_branch(&family, &x0, -1.8, true, &settings).unwrap();
        let reference = equilibrium_branch(&whole, &x0, -1.8, true, &settings).unwrap();
        assert_eq!(cheap.hopf.len(), 2);
        assert!(cheap.points.len() > 50);
        // `==` on f64 would let -0.0 pass for 0.0; compare the bits.
        assert_eq!(format!("{cheap:?}"), format!("{reference:?}"));
    }
}
