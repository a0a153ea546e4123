//! The start of a forced run on a self-excited cycle (docs/model.md section 5):
//! a stable cycle of the unforced system (eps = 0) at the run's own parameter
//! value, at a given phase, in the relative coordinates `(u1, u2, u1', u2')` of
//! (32).
//!
//! The cycles at that value are found as a branch task finds them
//! ([`super::line`]): the equilibria along the parameter from the range's lower
//! end, and a cycle branch from each Hopf point that no branch has returned to.
//! Each branch is then solved exactly at the value on every interval that
//! brackets it ([`super::cycles_at`]).

use continuation::forced::cycle_state;
use continuation::periodic::CyclePoint;
use serde::{Deserialize, Serialize};

use super::cycles_at::{cycles_at, same_orbit};
use super::line::{self, LineSettings};
use super::listener::Listener;
use super::Failure;
use crate::family::{Coordinates, JointFamily, Parameter};
use crate::state::DOFS;
use crate::{FixedPoint, NormalizedParams};

/// Which stable self-excited cycle a run starts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CycleChoice {
    /// The stable cycle of smallest amplitude R1.
    Small,
    /// The stable cycle of largest amplitude R1.
    Large,
}

/// The self-excited cycle a run starts on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartCycle {
    /// Its angular frequency.
    pub frequency: f64,
    /// Radii R1, R2 of (54).
    pub radii: Vec<f64>,
    /// Biases B1, B2 of (54).
    pub biases: Vec<f64>,
    /// Moduli of its Floquet multipliers, by decreasing modulus.
    pub multiplier_moduli: Vec<f64>,
    /// How many stable cycles there are at this value (the one chosen among them).
    pub stable_cycles: usize,
}

/// The initial state of a forced run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InitialState {
    /// `(u1, u2, u1', u2')`.
    pub state: Vec<f64>,
    /// The cycle, for a start on a cycle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cycle: Option<StartCycle>,
}

/// The stable cycles of the unforced system of `params` at its own value of
/// `settings.parameter`, by increasing R1. The branches are those of the study
/// `settings` along the parameter; `stage` hears its progress.
pub fn stable_cycles_at(
    params: NormalizedParams,
    settings: &LineSettings,
    stage: &dyn Listener,
) -> Result<Vec<CyclePoint>, Failure> {
    let parameter = settings.parameter;
    let value = parameter.get(&params);
    let base = Parameter::Eps.set(params, 0.0);
    // The branch starts at the study's own start, not at the run's value: its
    // fixed point is solved here.
    let fixed_point = FixedPoint::solve(&parameter.set(base, settings.start)).map_err(|e| {
        Failure::new(
            "equilibria",
            format!("no fixed point at {parameter} = {}: {e}", settings.start),
        )
    })?;
    let study = line::run(base, &fixed_point, settings, stage)?;
    let family = JointFamily {
        base,
        parameter,
        coordinates: Coordinates::Relative,
    };
    stage.stage(&format!("cycles at {parameter}"));
    let mut found: Vec<CyclePoint> = Vec::new();
    for branch in &study.cycles {
        let periodic = settings.periodic(branch.harmonics);
        for point in cycles_at(&family, &branch.branch, value, &periodic) {
            let point = point.map_err(|e| {
                Failure::new(
                    "start",
                    format!("the cycle at {parameter} = {value} did not solve: {e}"),
                )
            })?;
            if !found.iter().any(|p| same_orbit(p, &point)) {
                found.push(point);
            }
        }
    }
    found.retain(|p| p.stable);
    found.sort_by(|a, b| a.radii[0].total_cmp(&b.radii[0]));
    Ok(found)
}

/// The start on the stable cycle `choice` of [`stable_cycles_at`], at `phase`
/// (a fraction of its period, from its b11 = 0 phase).
pub fn on_cycle(
    params: NormalizedParams,
    choice: CycleChoice,
    phase: f64,
    settings: &LineSettings,
    stage: &dyn Listener,
) -> Result<InitialState, Failure> {
    let cycles = stable_cycles_at(params, settings, stage)?;
    let chosen = match choice {
        CycleChoice::Small => cycles.first(),
        CycleChoice::Large => cycles.last(),
    }
    .ok_or_else(|| {
        let parameter = settings.parameter;
        Failure::new(
            "start",
            format!(
                "no stable self-excited cycle at {parameter} = {} (continuation over {parameter} in [{}, {}])",
                parameter.get(&params),
                settings.equilibrium.lambda_min,
                settings.equilibrium.lambda_max
            ),
        )
    })?;
    let t = phase * std::f64::consts::TAU / chosen.omega;
    let state = cycle_state(chosen, DOFS, t).map_err(|e| Failure::new("start", e.to_string()))?;
    Ok(InitialState {
        state,
        cycle: Some(StartCycle {
            frequency: chosen.omega,
            radii: chosen.radii.clone(),
            biases: chosen.biases.clone(),
            multiplier_moduli: chosen.multipliers.values.iter().map(|m| m.norm()).collect(),
            stable_cycles: cycles.len(),
        }),
    })
}
