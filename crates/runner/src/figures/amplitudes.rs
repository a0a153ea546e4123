//! Figures 4 and 5 of the paper: the limit-cycle radii R1, R2 and biases B1, B2
//! of (54) against the continuation parameter, (a) translation over (b)
//! rotation, relative to the depth of cut ro (amplitudes scale with ro, docs/model.md
//! section 2). The fixed point is the zero line (the cycles are measured from
//! it); with one task the regions are shaded and named.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};

use super::axes::{self, Markers};
use super::branch_data::{CyclePoint, TaskBranches};
use super::branch_plot::{self, Quantity};
use super::layout;
use super::legend::Entry;
use super::render::{Drawn, Figure};
use super::style::WIDTH;

/// Radii (Figure 4) or biases (Figure 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Amplitude {
    Radii,
    Biases,
}

/// Figure 4 or 5 of a branch job.
pub struct Amplitudes<'a> {
    pub amplitude: Amplitude,
    pub tasks: &'a [TaskBranches],
    /// The continuation parameter's axis: label and range.
    pub x: (&'a str, Range<f64>),
}

const PANEL: u32 = 520;

impl Amplitudes<'_> {
    fn legend(&self) -> Vec<Entry> {
        // Overlaid, the fixed point is drawn only where unstable.
        let stable = if self.tasks.len() == 1 {
            "stable fixed point"
        } else {
            ""
        };
        branch_plot::legend(self.tasks, Some([stable, "unstable fixed point"]), true)
    }

    /// The value of panel `i` (0: translation, 1: rotation).
    fn value(&self, i: usize) -> impl Fn(&CyclePoint) -> f64 {
        let amplitude = self.amplitude;
        move |c: &CyclePoint| match amplitude {
            Amplitude::Radii => c.radii[i],
            Amplitude::Biases => c.biases[i],
        }
    }
}

impl Figure for Amplitudes<'_> {
    fn name(&self) -> String {
        match self.amplitude {
            Amplitude::Radii => "fig4_radii",
            Amplitude::Biases => "fig5_biases",
        }
        .into()
    }

    fn size(&self) -> (u32, u32) {
        (WIDTH, layout::height(2, PANEL, &self.legend()))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Drawn {
        let (title, symbol) = match self.amplitude {
            Amplitude::Radii => ("Figure 4. Limit-cycle radii", "R"),
            Amplitude::Biases => ("Figure 5. Limit-cycle biases", "B"),
        };
        let panels = layout::page(root, title, (2, 1), &self.legend())?;
        for (i, (area, what)) in panels.iter().zip(["translation", "rotation"]).enumerate() {
            let value = self.value(i);
            let fixed = |_: &_| 0.0;
            let q = Quantity {
                cycle: &value,
                fixed: Some(&fixed),
                hopf: &|_| 0.0,
                shared_fixed: true,
            };
            let caption = format!("({}) {what}", ["a", "b"][i]);
            let y_label = format!("{symbol}{} / r\u{2080}", ["\u{2081}", "\u{2082}"][i]);
            panel(area, &caption, self, &y_label, &q)?;
        }
        Ok(())
    }
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    figure: &Amplitudes,
    y_label: &str,
    q: &Quantity,
) -> Drawn {
    let (lo, hi) = q.bounds(figure.tasks).unwrap_or((0.0, 1.0));
    // Headroom at the top for the region names.
    let y = axes::padded((lo, hi + 0.1 * (hi - lo)), 0.04);
    let mut chart = axes::chart(
        area,
        caption,
        (figure.x.0, figure.x.1.clone()),
        (y_label, y),
        None,
    )?;
    if let [only] = figure.tasks {
        axes::bands(&mut chart, &only.regions)?;
    }
    let count = figure.tasks.len();
    let mut markers = Markers::default();
    for (i, t) in figure.tasks.iter().enumerate() {
        branch_plot::draw(&mut chart, t, (i, count), q, &mut markers)?;
    }
    markers.draw(&mut chart)
}
