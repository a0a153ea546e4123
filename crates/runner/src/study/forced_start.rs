//! The initial state of a forced run, in the relative coordinates `(u1, u2, u1',
//! u2')` of (32): next to the fixed point, given, or on a self-excited cycle of
//! the unforced system at the task's xc, by the machine's recipe
//! ([`joint_model::study::forced_start`]) with the continuation settings of a
//! branch job along xc over the start's range.

use joint_model::study::forced_start;
use joint_model::NormalizedParams;

pub use joint_model::study::forced_start::{InitialState, StartCycle};

use super::listener::Listener;
use super::{settings, Failure};
use crate::job::forced::Start;
use crate::job::resolved::{Continuation, HarmonicsChoice};
use joint_model::family::Parameter;

/// The initial state of `start` for the task's `params`.
pub fn initial_state(
    params: NormalizedParams,
    start: &Start,
    stage: &dyn Listener,
) -> Result<InitialState, Failure> {
    match *start {
        Start::FixedPoint { offset } => Ok(InitialState {
            state: offset.iter().map(|o| o * params.ro).collect(),
            cycle: None,
        }),
        Start::State { state } => Ok(InitialState {
            state: state.to_vec(),
            cycle: None,
        }),
        Start::Cycle {
            cycle,
            phase,
            range,
            harmonics,
        } => {
            let c = Continuation {
                parameter: Parameter::Xc,
                range,
                start: range[0],
                harmonics: HarmonicsChoice::Fixed(harmonics),
                ..Continuation::default()
            };
            forced_start::on_cycle(params, cycle, phase, &settings::line(&c, params.ro), stage)
        }
    }
}
