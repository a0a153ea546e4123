//! Figure 3 of the paper: the fixed point's stability on the grid of a
//! stability-map job (the cells of `stability_map.csv`), unstable cells shaded,
//! cells where only the conservative criterion (45) fails shaded lightly, and
//! the analytic boundaries (`boundaries.csv`) drawn over them: lines (46) and (49) in the
//! tool-point plane (3a), curve (51) in the (s, ro) plane (3b). Cells of equal
//! class along a grid row are merged into one rectangle, which keeps the SVG
//! small. One figure per task.

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, Rectangle};
use plotters::style::{Color, RGBColor};

use super::axes::{self, Markers, Scale};
use joint_model::family::Parameter;
use joint_model::stability::Stability;
use joint_model::stability_map::MapCell;
use serde::{Deserialize, Serialize};

use super::data::TaskKey;
use super::layout;
use super::legend::{Entry, Swatch};
use super::render::{Drawn, Figure};
use super::style::{Stroke, BLACK, CONSERVATIVE_CELL, UNDEFINED_CELL, UNSTABLE_CELL, WIDTH};
use crate::job::resolved::{MapPlane, TableName};
use crate::job::Job;
use crate::study::map::MapStudy;
use crate::tasks::{combinations, Task};

/// How a cell is shaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
enum Class {
    Stable,
    /// Stable, but the mass-free criterion (45) does not guarantee it.
    Conservative,
    Flutter,
    Static,
    Undefined,
}

impl Class {
    fn of(cell: &MapCell) -> Self {
        match cell.stability {
            Some(Stability::Flutter) => Class::Flutter,
            Some(Stability::Static) => Class::Static,
            Some(Stability::Stable) if cell.conservative_stable => Class::Stable,
            Some(Stability::Stable) => Class::Conservative,
            None => Class::Undefined,
        }
    }

    fn color(self) -> Option<RGBColor> {
        match self {
            Class::Stable => None,
            Class::Conservative => Some(CONSERVATIVE_CELL),
            Class::Flutter => Some(UNSTABLE_CELL),
            Class::Static => Some(STATIC_CELL),
            Class::Undefined => Some(UNDEFINED_CELL),
        }
    }

    fn label(self) -> &'static str {
        match self {
            Class::Stable => "stable",
            Class::Conservative => "stable, (45) violated",
            Class::Flutter => "unstable: flutter (Hopf)",
            Class::Static => "unstable: static (real root > 0)",
            Class::Undefined => "no unique fixed point",
        }
    }
}

const STATIC_CELL: RGBColor = RGBColor(60, 60, 60);

/// A merged run of cells: x from, x to, y, class.
type Run = (f64, f64, f64, Class);

/// Figure 3a or 3b of one task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StabilityMap {
    plane: MapPlane,
    key: TaskKey,
    several: bool,
    runs: Vec<Run>,
    /// Grid spacing and range.
    step: (f64, f64),
    x: (f64, f64),
    y: (f64, f64),
    /// Boundary curves: equation number and points.
    boundaries: Vec<(u32, Vec<(f64, f64)>)>,
    /// The model's own point in the plane (the job's tool point, or its s, ro).
    model: (f64, f64),
    classes: Vec<Class>,
}

/// Distinct values' count, smallest and largest.
fn grid(values: impl Iterator<Item = f64>) -> (usize, f64, f64) {
    let mut v: Vec<f64> = values.filter(|v| v.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    match (v.first(), v.last()) {
        (Some(&lo), Some(&hi)) => (v.len(), lo, hi),
        _ => (0, 0.0, 1.0),
    }
}

impl StabilityMap {
    /// The map of `task` (keyed `key`) from its study, if it has cells on a
    /// grid; the boundaries when the job writes them.
    pub fn of(
        job: &Job,
        key: TaskKey,
        task: &Task,
        map: &MapStudy,
        wrote: impl Fn(TableName) -> bool,
    ) -> Option<Self> {
        let plane = job.map?.plane;
        let cells = &map.cells;
        let (nx, x0, x1) = grid(cells.iter().map(|c| c.x));
        let (ny, y0, y1) = grid(cells.iter().map(|c| c.y));
        if nx < 2 || ny < 2 {
            return None;
        }
        let step = ((x1 - x0) / (nx - 1) as f64, (y1 - y0) / (ny - 1) as f64);
        let mut runs: Vec<Run> = Vec::new();
        let mut classes: Vec<Class> = Vec::new();
        for c in cells {
            let (x, y, class) = (c.x, c.y, Class::of(c));
            if !classes.contains(&class) {
                classes.push(class);
            }
            match runs.last_mut() {
                Some(run) if run.2 == y && run.3 == class => run.1 = x,
                _ => runs.push((x, x, y, class)),
            }
        }
        runs.retain(|run| run.3 != Class::Stable);
        classes.sort_by_key(|c| *c as u8);
        let mut curves: Vec<(u32, Vec<(f64, f64)>)> = Vec::new();
        let boundaries = if wrote(TableName::BOUNDARIES) {
            &map.boundaries[..]
        } else {
            &[]
        };
        for b in boundaries {
            let p = (b.x, b.y);
            match curves.last_mut() {
                Some((e, points)) if *e == b.equation => points.push(p),
                _ => curves.push((b.equation, vec![p])),
            }
        }
        let model = match plane {
            MapPlane::XcYc => (job.model.xc, job.model.yc),
            MapPlane::SRo => {
                // sigma may be swept; ro, a coordinate of the plane, may not.
                let sigma = task
                    .values
                    .iter()
                    .find(|(p, _)| *p == Parameter::Sigma)
                    .map_or(job.model.sigma, |&(_, v)| v);
                (sigma / (job.model.ro * job.model.ro), job.model.ro)
            }
        };
        Some(Self {
            model,
            plane,
            key,
            several: combinations(job).len() > 1,
            runs,
            step,
            x: (x0, x1),
            y: (y0, y1),
            boundaries: curves,
            classes,
        })
    }

    fn legend(&self) -> Vec<Entry> {
        let mut entries: Vec<Entry> = self
            .classes
            .iter()
            .filter_map(|c| {
                c.color()
                    .map(|color| Entry::new(c.label(), Swatch::Fill(color)))
            })
            .collect();
        entries.push(Entry::new("the job's model", Swatch::Marker));
        let mut seen: Vec<u32> = Vec::new();
        for (e, _) in &self.boundaries {
            if !seen.contains(e) {
                seen.push(*e);
                entries.push(Entry::new(
                    boundary_label(*e),
                    Swatch::Line(boundary_stroke(*e)),
                ));
            }
        }
        entries
    }
}

/// The legend label of analytic boundary `equation` (also on the region map).
pub(super) fn boundary_label(equation: u32) -> String {
    match equation {
        46 => "(46) k\u{2082}\u{2081} = 0: fy xc + fx yc = 0".into(),
        49 => "(49) k\u{2081}\u{2082} = 0".into(),
        51 => "(51) s r\u{2080}\u{b2} = \u{2212}(fy xc / fa)\u{b3} fy / 40".into(),
        e => format!("({e})"),
    }
}

fn boundary_stroke(equation: u32) -> Stroke {
    Stroke {
        color: BLACK,
        width: 3,
        dashed: equation == 49,
    }
}

const PANEL: u32 = 980;

impl Figure for StabilityMap {
    fn name(&self) -> String {
        let stem = match self.plane {
            MapPlane::XcYc => "fig3a_stability_map",
            MapPlane::SRo => "fig3b_stability_map",
        };
        if self.several {
            format!("{stem}_task{}", self.key.id)
        } else {
            stem.into()
        }
    }

    fn size(&self) -> (u32, u32) {
        (WIDTH, layout::height(1, PANEL, &self.legend()))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Drawn {
        let (mut title, x_label, y_label) = match self.plane {
            MapPlane::XcYc => (
                "Figure 3a. Fixed-point stability over the tool point".to_string(),
                "xc (over L/2)",
                "yc (over L/2)",
            ),
            MapPlane::SRo => (
                "Figure 3b. Fixed-point stability over s and r\u{2080}".to_string(),
                "s = S/Q",
                "r\u{2080} (depth of cut over L/2)",
            ),
        };
        if !self.key.label.is_empty() {
            title = format!("{title}, {}", self.key.label);
        }
        let panels = layout::page(root, &title, (1, 1), &self.legend())?;
        let (hx, hy) = (0.5 * self.step.0, 0.5 * self.step.1);
        let (xs, ys) = (Scale::of(self.x), Scale::of(self.y));
        let x_range = xs.apply(self.x.0 - hx)..xs.apply(self.x.1 + hx);
        let y_range = ys.apply(self.y.0 - hy)..ys.apply(self.y.1 + hy);
        let (x_label, y_label) = (xs.label(x_label), ys.label(y_label));
        let mut chart = axes::chart(
            &panels[0],
            "",
            (&x_label, x_range),
            (&y_label, y_range),
            None,
        )?;
        chart.draw_series(self.runs.iter().filter_map(|&(a, b, y, class)| {
            let color = class.color()?;
            let corners = [
                (xs.apply(a - hx), ys.apply(y - hy)),
                (xs.apply(b + hx), ys.apply(y + hy)),
            ];
            Some(Rectangle::new(corners, color.filled()))
        }))?;
        for (equation, points) in &self.boundaries {
            let scaled: Vec<(f64, f64)> = points
                .iter()
                .map(|&(x, y)| (xs.apply(x), ys.apply(y)))
                .collect();
            axes::curve(&mut chart, &scaled, boundary_stroke(*equation))?;
        }
        let mut markers = Markers::default();
        markers.push((xs.apply(self.model.0), ys.apply(self.model.1)), "model");
        markers.draw(&mut chart)
    }
}
