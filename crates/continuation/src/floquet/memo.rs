//! What the Floquet analysis of one point of a branch leaves for the next: the
//! neighbouring points' orbits differ little, so the monodromy integrator's step
//! count (with DOP853's table of stage harmonics) and the Koopman-Hill projection's widened discretization carry over.

use super::stages::StageTable;
use crate::hb::HarmonicBalance;

/// The Floquet analysis' memory along one branch.
#[derive(Debug, Clone, Default)]
pub(crate) struct FloquetMemo {
    /// The step count the equal-step monodromy (DOP853 or collocation) starts
    /// from (0: not yet known).
    pub(crate) steps: usize,
    /// The equal-step DOP853 monodromy's stage phases and harmonics, for the
    /// step count last used.
    pub(crate) stages: Option<StageTable>,
    /// The Koopman-Hill projection's discretization with the Hill matrix's
    /// harmonics, built at the first point.
    pub(crate) wide: Option<HarmonicBalance>,
}
