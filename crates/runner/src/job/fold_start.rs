//! `[[continuation.fold_start]]`: a cycle branch started from a given fold of
//! cycles, as written (checked in `resolve::fold_start`; resolved, it is
//! [`joint_model::study::fold_start::FoldStart`]).

use serde::Deserialize;

use super::schema::Field;

/// One `[[continuation.fold_start]]` table as written.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FoldStartFile {
    pub at: Field<f64>,
    pub tolerance: Field<f64>,
}

/// The default tolerance on a fold's place: a hundredth of the range.
pub fn default_tolerance(range: [f64; 2]) -> f64 {
    0.01 * (range[1] - range[0])
}
