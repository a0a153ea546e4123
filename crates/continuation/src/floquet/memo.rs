//! What the Floquet analysis of one point of a branch leaves for the next: the
//! neighbouring points' orbits differ little, so the monodromy integrator's step
//! count (with DOP853's table of stage harmonics) and the Koopman-Hill
//! projection's widened discretization carry over.

use super::stages::EqualSteps;
use crate::hb::HarmonicBalance;

/// The Floquet analysis' memory along one branch.
#[derive(Debug, Clone, Default)]
pub(crate) struct FloquetMemo {
    /// The step count the collocated monodromy starts from (0: not yet known).
    pub(crate) steps: usize,
    /// The DOP853 monodromy's step count, table of stage harmonics and buffers.
    pub(crate) equal: EqualSteps,
    /// The Koopman-Hill projection's discretization with the Hill matrix's
    /// harmonics, built at the first point.
    pub(crate) wide: Option<HarmonicBalance>,
}
