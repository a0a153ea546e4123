//! What the three forced kinds share (docs/model.md section 6): `kind =
//! "forced"`, `"forced_map"` and `"forced_branch"` are one [`Study`],
//! [`ForcedKind`], generic over what is each one's own ([`Forcing`]): the kind,
//! its tables, and what one task computes from `[forced]`.

use std::marker::PhantomData;

use joint_model::NormalizedParams;

use super::{Outcome, Record, Section, Settings, Study};
use crate::forced::ForcedRecord;
use crate::job::forced::Forced;
use crate::job::resolve::Checker;
use crate::job::resolved::{Job, JobKind, Model, TableName};
use crate::job::schema::JobFile;
use crate::job::JobError;
use crate::study::listener::Listener;
use crate::tasks::Task;

/// What one forced kind is on its own.
pub trait Forcing: Sync + 'static {
    /// The kind (the checker reads the parts of `[forced]` that are its own by it).
    const KIND: JobKind;
    /// The tables it can write, in their default order.
    const TABLES: &'static [TableName];
    /// What one task produces.
    type Outcome: Outcome + 'static;

    /// The numerics of one task at `params`; `None` when `forced` lacks the part
    /// the kind needs (a job built by hand, not resolved from a file).
    fn run(
        forced: &Forced,
        params: NormalizedParams,
        observer: &dyn Listener,
    ) -> Option<Self::Outcome>;
}

/// The study of the forced kind `K`: `[forced]`, and no other kind's table.
pub struct ForcedKind<K>(PhantomData<K>);

impl<K> ForcedKind<K> {
    /// The study (the value `kinds!` lists).
    pub const STUDY: Self = ForcedKind(PhantomData);
}

impl<K: Forcing> Study for ForcedKind<K> {
    fn sections(&self) -> &'static [Section] {
        &[Section::Forced]
    }

    fn settings(
        &self,
        checker: &Checker,
        file: &JobFile,
        model: &Model,
    ) -> Result<Settings, JobError> {
        Ok(Settings {
            forced: Some(checker.forced(file, K::KIND, model)?),
            ..Settings::default()
        })
    }

    fn tables(&self) -> &'static [TableName] {
        K::TABLES
    }

    fn run(&self, job: &Job, task: &Task, observer: &dyn Listener) -> Box<dyn Outcome> {
        match job
            .forced
            .as_ref()
            .and_then(|f| K::run(f, task.params, observer))
        {
            Some(outcome) => Box::new(outcome),
            None => super::no_settings(),
        }
    }
}

impl<'a> Record<'a> {
    /// The record of a forced task: its forced runs only.
    pub fn forced(forced: ForcedRecord<'a>) -> Self {
        Record {
            forced: Some(forced),
            ..Record::default()
        }
    }
}
