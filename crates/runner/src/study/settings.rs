//! The resolved job's settings as the continuation crate's and the model's
//! settings types: the one place the runner's job becomes plain settings.

use continuation::arclength::Settings;
use continuation::equilibrium::EquilibriumSettings;
use continuation::integrate::GaussLegendre;
use continuation::periodic::{FloquetMethod, PeriodicSettings, PhaseCondition};
use joint_model::study::fold_start::FoldStarts;
use joint_model::study::line::LineSettings;
use joint_model::study::search::CycleSearch;

use crate::job::resolved::{Continuation, FloquetChoice, HarmonicsChoice, PhaseChoice, Steps};

/// The tracker settings of one kind of branch.
pub fn arclength(s: &Steps) -> Settings {
    Settings {
        initial_step: s.initial_step,
        min_step: s.min_step,
        max_step: s.max_step,
        tolerance: s.tolerance,
        max_iterations: s.max_iterations,
        target_iterations: s.target_iterations,
        max_angle: s.max_angle,
    }
}

/// The equilibrium branch over the continuation range; unknowns scaled by `ro`.
pub fn equilibrium(c: &Continuation, ro: f64) -> EquilibriumSettings {
    EquilibriumSettings {
        arclength: arclength(&c.equilibrium),
        lambda_min: c.range[0],
        lambda_max: c.range[1],
        max_points: c.equilibrium.max_points,
        scale: ro,
        lambda_tolerance: c.lambda_tolerance,
    }
}

/// The Floquet method of a job's `floquet` choice for cycles of `harmonics` harmonics.
pub fn floquet(choice: FloquetChoice, harmonics: usize) -> FloquetMethod {
    match choice {
        // The continuation crate's default: DOP853 at rtol 3e-9, atol 3e-11.
        FloquetChoice::Monodromy => FloquetMethod::default(),
        FloquetChoice::Hill => FloquetMethod::Hill,
        FloquetChoice::KoopmanHill => FloquetMethod::koopman_hill(harmonics),
        FloquetChoice::GaussLegendre => FloquetMethod::Collocation(GaussLegendre::default()),
    }
}

/// A periodic branch with `harmonics` harmonics over the continuation range;
/// amplitudes scaled by `ro`.
pub fn periodic(c: &Continuation, ro: f64, harmonics: usize) -> PeriodicSettings {
    PeriodicSettings {
        harmonics,
        scale: ro,
        phase: match c.phase {
            PhaseChoice::B11 => PhaseCondition::FirstSine,
            PhaseChoice::Integral => PhaseCondition::Integral,
        },
        floquet: floquet(c.floquet, harmonics),
        arclength: arclength(&c.periodic),
        lambda_min: c.range[0],
        lambda_max: c.range[1],
        max_points: c.periodic.max_points,
        // Always set for periodic steps by `resolve`.
        start_amplitude: c.periodic.start_amplitude.unwrap_or(0.01),
        lambda_tolerance: c.lambda_tolerance,
    }
}

/// The study along one parameter of `c`; amplitudes scaled by `ro`.
pub fn line(c: &Continuation, ro: f64) -> LineSettings {
    LineSettings {
        parameter: c.parameter,
        start: c.start,
        equilibrium: equilibrium(c, ro),
        periodic: periodic(c, ro, 0),
        harmonics: match c.harmonics {
            HarmonicsChoice::Fixed(n) => Some(n),
            HarmonicsChoice::Auto => None,
        },
        auto_tolerance: c.auto_tolerance,
        max_harmonics: c.max_harmonics,
        return_tolerance: c.return_tolerance,
        search: c.search.map(|s| search(&s, c.range)),
        fold_starts: (!c.fold_starts.is_empty()).then(|| FoldStarts {
            folds: c.fold_starts.clone(),
            // Settled as the search settles, at its defaults without the table.
            settle: search(&c.search.unwrap_or_default(), c.range),
        }),
    }
}

/// The search of `s` over `range`.
fn search(s: &crate::job::search::CycleSearch, range: [f64; 2]) -> CycleSearch {
    CycleSearch {
        values: s.values(range),
        kick_amplitudes: s.kick_amplitudes(),
        max_time: s.max_time,
        tolerance: s.tolerance,
    }
}
