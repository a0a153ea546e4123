//! The `runner` binary's library: TOML jobs over the traveling-joint model, run
//! as parallel tasks, written as CSV tables. Data flows one way:
//! job file -> [`job::Job`] -> [`tasks::Task`]s -> [`outcome::TaskOutcome`]s
//! (numerics in [`study`], [`regions`]) -> [`tables::Table`]s -> files ([`write`]).

pub mod cli;
pub mod compare;
pub mod figures;
pub mod forced;
pub mod golden;
pub mod job;
pub mod manifest;
pub mod outcome;
pub mod progress;
pub mod regions;
pub mod report;
pub mod run;
pub mod study;
pub mod tables;
pub mod tasks;
pub mod write;
