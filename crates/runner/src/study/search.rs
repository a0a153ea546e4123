//! The search for cycles no Hopf point gives birth to, and the start of a cycle
//! branch from a given fold, by the machine's recipes
//! ([`joint_model::study::search`], [`joint_model::study::fold_start`]).

pub use joint_model::study::fold_start::FoldStartReport;
pub use joint_model::study::search::SearchReport;
