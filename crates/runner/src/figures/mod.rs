//! The figures of a run as PNG and SVG next to its tables, the paper's Figures
//! 3-11. They are drawn from each task's typed results, taken when the task
//! finishes and kept in its part ([`TaskFigures`], `figures.cbor`), so a run, a
//! resumed run and a merge of shards draw the same figures and no figure reads
//! a table cell by its column name. A figure shows what the tables named here
//! hold, and only when the job writes them:
//!
//! | file | from | the paper's |
//! |---|---|---|
//! | `fig3a_stability_map`, `fig3b_stability_map` | `stability_map`, `boundaries` | Figure 3a, 3b |
//! | `fig4_radii` | `equilibria`, `cycles`, `special_points`, `regions` | Figure 4 |
//! | `fig5_biases` | the same | Figure 5 |
//! | `fig6_frequency` | the same | Figure 6 |
//! | `fig7_multipliers` | `cycles`, `regions` | Figure 7 |
//! | `fig7_accuracy` | `cycles` (monodromy multipliers only) | Figure 7's accuracy norm |
//! | `forced_response` | `timeseries`, `poincare`, `spectrum`, `peaks`, `classification` | Figures 8-11 |
//! | `region_map_<x>_<y>` | `plane_regions`, `curves`, `codim2_points` | none (Figure 3a's lines (46), (49) drawn over it) |
//!
//! With several tasks the branch figures overlay them with a legend, and the
//! stability and region maps, multiplier and forced figures get one file per
//! task (`_task<N>`), the forced ones also per start (`_start<N>`).

mod accuracy;
mod amplitudes;
mod axes;
mod branch_data;
mod branch_plot;
mod data;
mod encode;
mod forced;
mod frequency;
mod glyphs;
mod layout;
mod legend;
mod multipliers;
mod region_map;
mod region_map_style;
mod render;
mod stability_map;
mod style;
#[cfg(test)]
mod tests;

use std::path::Path;

use crate::job::Job;
use crate::part::Part;
pub use data::{DataError, TaskFigures, FILE};
use rayon::prelude::*;
use render::{render, Figure};

/// Why the figures could not be made.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    #[error("the embedded font could not be loaded")]
    Font,
    #[error("cannot draw {figure}: {message}")]
    Draw { figure: String, message: String },
    #[error("cannot write {file}: {source}")]
    Write {
        file: String,
        source: std::io::Error,
    },
    #[error(transparent)]
    Data(#[from] DataError),
    #[error("cannot read the figure data of task {task}: {source}")]
    Read { task: usize, source: std::io::Error },
}

/// The figure data of `parts` (every task of the folder, in task order).
pub fn read(parts: &[Part]) -> Result<Vec<TaskFigures>, FigureError> {
    parts
        .iter()
        .map(|p| {
            let bytes = p.text(FILE).map_err(|source| FigureError::Read {
                task: p.meta.task,
                source,
            })?;
            Ok(TaskFigures::from_bytes(&bytes)?)
        })
        .collect()
}

/// One figure, ready to be rendered into a folder on any thread.
type Pending<'a> = Box<dyn Fn(&Path) -> Result<[String; 2], FigureError> + Send + Sync + 'a>;

fn pending<'a>(figure: impl Figure + Send + Sync + 'a) -> Pending<'a> {
    Box::new(move |out| render(out, &figure))
}

/// Draws the figures of `tasks` (every task of the job, in task order) into
/// `out`, in parallel on the current rayon pool; returns the files written.
pub fn draw(job: &Job, tasks: &[TaskFigures], out: &Path) -> Result<Vec<String>, FigureError> {
    let mut branches = Vec::new();
    let mut others = Vec::new();
    for t in tasks {
        match t {
            TaskFigures::Branches(b) if !b.equilibria.is_empty() || !b.pieces.is_empty() => {
                branches.push(b.clone());
            }
            TaskFigures::Map(m) => others.push(pending(m)),
            TaskFigures::RegionMap(m) => others.push(pending(m)),
            TaskFigures::Forced(runs) => others.extend(runs.iter().map(pending)),
            _ => {}
        }
    }
    let mut figures = match &job.continuation {
        Some(c) => branch_figures(job, &branches, (c.parameter.axis_label(), c.range)),
        None => Vec::new(),
    };
    figures.extend(others);
    let written = figures
        .par_iter()
        .map(|f| f(out))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(written.into_iter().flatten().collect())
}

/// Figures 4-7 of a branch job's tasks.
fn branch_figures<'a>(
    job: &Job,
    tasks: &'a [branch_data::TaskBranches],
    (x_label, [lo, hi]): (&'static str, [f64; 2]),
) -> Vec<Pending<'a>> {
    if tasks.is_empty() {
        return Vec::new();
    }
    let x = (x_label, lo..hi);
    let mut figures: Vec<Pending<'a>> = Vec::new();
    for amplitude in [amplitudes::Amplitude::Radii, amplitudes::Amplitude::Biases] {
        figures.push(pending(amplitudes::Amplitudes {
            amplitude,
            tasks,
            x: x.clone(),
        }));
    }
    figures.push(pending(frequency::Frequency {
        tasks,
        x: x.clone(),
    }));
    let measured = tasks
        .iter()
        .flat_map(|t| t.pieces.iter().flat_map(|p| &p.points))
        .any(|c| c.accuracy.is_some_and(|a| a > 0.0));
    if measured {
        figures.push(pending(accuracy::Accuracy { tasks, x }));
    }
    let name = job.continuation.as_ref().map_or("", |c| c.parameter.name());
    for t in tasks.iter().filter(|t| !t.pieces.is_empty()) {
        figures.push(pending(multipliers::Multipliers {
            task: t,
            parameter: name,
            several: tasks.len() > 1,
        }));
    }
    figures
}
