//! The checks of `[[continuation.fold_start]]`.

use toml::Spanned;

use super::{finite, positive, Checker};
use crate::job::error::JobError;
use joint_model::study::fold_start::FoldStart;

use crate::job::fold_start::{default_tolerance, FoldStartFile};

/// Most fold starts per task.
const FOLDS_LIMIT: usize = 16;

impl Checker<'_> {
    /// The fold starts of `list` in the continuation's `range`.
    pub(super) fn fold_starts(
        &self,
        list: &Spanned<Vec<Spanned<FoldStartFile>>>,
        range: [f64; 2],
    ) -> Result<Vec<FoldStart>, JobError> {
        let key = |k: &str| format!("continuation.fold_start.{k}");
        if list.get_ref().len() > FOLDS_LIMIT {
            return Err(self.error(
                list.span(),
                "continuation.fold_start",
                format!(
                    "at most {FOLDS_LIMIT} fold starts, got {}",
                    list.get_ref().len()
                ),
            ));
        }
        let width = range[1] - range[0];
        list.get_ref()
            .iter()
            .map(|table| {
                let file = table.get_ref();
                if file.at.is_none() {
                    return Err(self.error(
                        table.span(),
                        &key("at"),
                        "a fold start needs `at`, the parameter value of the fold",
                    ));
                }
                let at = self.value(&file.at, &key("at"), f64::NAN, |v| {
                    finite(v)?;
                    if v < range[0] || v > range[1] {
                        Err(format!(
                            "must lie in the range [{}, {}], got {v}",
                            range[0], range[1]
                        ))
                    } else {
                        Ok(())
                    }
                })?;
                let tolerance = self.value(
                    &file.tolerance,
                    &key("tolerance"),
                    default_tolerance(range),
                    |t| {
                        positive(t)?;
                        if t > width {
                            Err(format!(
                                "must be at most the range's width {width}, got {t}"
                            ))
                        } else {
                            Ok(())
                        }
                    },
                )?;
                Ok(FoldStart { at, tolerance })
            })
            .collect()
    }
}
