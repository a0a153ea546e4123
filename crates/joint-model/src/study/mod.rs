//! The machine's recipes for a study along one parameter (docs/model.md sections
//! 3-5): which branches to follow from where ([`line`]), the harmonic count
//! `auto` ([`harmonics`]), the search for cycles no Hopf point gives birth to
//! ([`search`]), the start of a cycle branch from a given fold ([`fold_start`]),
//! the start of a forced run on a self-excited cycle
//! ([`forced_start`]), a branch's cycles at one parameter value ([`cycles_at`]),
//! and who hears the work ([`listener`]). Settings are plain structs; reading
//! them from a job file is the runner's business.

pub mod cycles_at;
pub mod fold_start;
pub mod forced_start;
pub mod harmonics;
pub mod line;
pub mod listener;
pub mod search;

/// Something that did not complete, and where.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Failure {
    /// The stage: `equilibria`, `cycles from Hopf 2`, `harmonics`, ...
    pub stage: String,
    /// Why.
    pub message: String,
}

impl Failure {
    /// A failure at `stage`.
    pub fn new(stage: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            stage: stage.into(),
            message: message.into(),
        }
    }
}
