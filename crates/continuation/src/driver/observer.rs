//! What the driver tells whoever watches a branch being computed (a progress
//! display): one report per accepted point.

/// The state of a branch after an accepted point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Points on the branch so far (the start included).
    pub points: usize,
    /// The point budget.
    pub max_points: usize,
    /// The parameter reached.
    pub lambda: f64,
}

/// Hears the progress of a branch. `()` hears nothing.
pub trait Observer {
    /// A point was accepted and evaluated.
    fn point(&mut self, progress: &Progress);
}

impl Observer for () {
    fn point(&mut self, _: &Progress) {}
}

impl<F: FnMut(&Progress)> Observer for F {
    fn point(&mut self, progress: &Progress) {
        self(progress)
    }
}
