//! The figure of a region map (`kind = "region_map"`, issue 11): the window of
//! the two parameters with its regions shaded by the danger of what coexists
//! there and named in place (I-VI, or a neutral label, as `plane_regions.csv`
//! names them), the traced boundary curves drawn by kind (`curves.csv`), the
//! codimension-two points marked and labelled (`codim2_points.csv`), and in the
//! tool-point plane (xc, yc) the paper's analytic lines (46) and (49) of its
//! Figure 3a over them. The looks are tables in [`super::region_map_style`].
//!
//! The shading is the region raster the map cut its window into: each row of
//! cells merged into runs of one region, the cells a curve walls off (and
//! slivers no seed line crosses) split between the regions beside them, so the
//! curves, drawn over the shading, have no white seam. One figure per task,
//! `region_map_<x>_<y>` (`_task<N>` with several tasks).

use joint_model::criteria;
use joint_model::family::Parameter;
use joint_model::regions::NAMES;
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, Rectangle, Text};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, RGBColor};
use serde::{Deserialize, Serialize};

use super::axes::{self, Chart, Markers, Scale};
use super::data::TaskKey;
use super::layout;
use super::legend::{Entry, Swatch};
use super::region_map_style::{self as looks, Shade};
use super::render::{DrawError, Drawn, Figure};
use super::stability_map::boundary_label;
use super::style::{self, Stroke, WIDTH};
use crate::job::resolved::TableName;
use crate::job::Job;
use crate::kinds::region_map::{CODIM2_POINTS, CURVES, PLANE_REGIONS};
use crate::study::region_map::RegionMapStudy;
use crate::tasks::{combinations, Task};

/// A region as the figure shades and names it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Shaded {
    name: String,
    shade: Shade,
    /// The label point (`plane_regions.csv` `x`, `y`).
    at: (f64, f64),
    cells: usize,
}

/// A run of raster cells of one region: row, first and last column, the
/// region's index in [`RegionMapFigure::regions`].
type Run = (u32, u32, u32, u32);

/// A traced curve: its kind (`curves.csv` `kind`) and points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Curve {
    kind: String,
    points: Vec<(f64, f64)>,
}

/// The region map of one task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegionMapFigure {
    key: TaskKey,
    several: bool,
    plane: [Parameter; 2],
    x: (f64, f64),
    y: (f64, f64),
    /// The raster's columns and rows.
    grid: (u32, u32),
    runs: Vec<Run>,
    regions: Vec<Shaded>,
    curves: Vec<Curve>,
    /// Codimension-two points: kind (`codim2_points.csv` `kind`) and place.
    points: Vec<(String, (f64, f64))>,
    /// The analytic lines: equation number and two points.
    analytic: Vec<(u32, [(f64, f64); 2])>,
}

/// A region is named in place when it holds at least this share of the raster.
const NAMED: f64 = 0.002;

impl RegionMapFigure {
    /// The map of `task` from its study, keyed `key`; the regions when the
    /// job writes `plane_regions`, the curves with `curves`, the points with
    /// `codim2_points` (nothing when it writes none of them).
    pub fn of(
        job: &Job,
        key: TaskKey,
        task: &Task,
        study: &RegionMapStudy,
        wrote: impl Fn(TableName) -> bool,
    ) -> Option<Self> {
        let m = job.region_map.as_ref()?;
        if ![PLANE_REGIONS, CURVES, CODIM2_POINTS]
            .into_iter()
            .any(&wrote)
        {
            return None;
        }
        let (regions, runs) = if wrote(PLANE_REGIONS) {
            shading(study)
        } else {
            (Vec::new(), Vec::new())
        };
        let curves = if wrote(CURVES) {
            study
                .atlas
                .curves
                .iter()
                .map(|c| {
                    let mut points: Vec<(f64, f64)> =
                        c.points.iter().map(|p| (p.first, p.second)).collect();
                    if c.ends[1] == continuation::plane::CurveEnd::Closed {
                        points.extend(points.first().copied());
                    }
                    Curve {
                        kind: c.kind.name().to_string(),
                        points,
                    }
                })
                .collect()
        } else {
            Vec::new()
        };
        let points = if wrote(CODIM2_POINTS) {
            study
                .atlas
                .codim2
                .iter()
                .filter(|c| looks::point(c.kind.name()).is_some())
                .map(|c| {
                    let kind = c.kind.name().to_string();
                    (kind, (c.point.first, c.point.second))
                })
                .collect()
        } else {
            Vec::new()
        };
        let analytic = if m.plane == [Parameter::Xc, Parameter::Yc] {
            let p = &task.params;
            let [a, b] = m.x_range;
            vec![
                (46, [a, b].map(|x| (x, criteria::line_46_yc(p, x)))),
                (49, [a, b].map(|x| (x, criteria::line_49_yc(p, x)))),
            ]
        } else {
            Vec::new()
        };
        Some(Self {
            key,
            several: combinations(job).len() > 1,
            plane: m.plane,
            x: (m.x_range[0], m.x_range[1]),
            y: (m.y_range[0], m.y_range[1]),
            grid: (study.raster.columns as u32, study.raster.rows as u32),
            runs,
            regions,
            curves,
            points,
            analytic,
        })
    }

    /// The legend: the shades present with the names of their regions, the
    /// kinds of curve, the analytic lines, the kinds of point.
    fn legend(&self) -> Vec<Entry> {
        let mut shades: Vec<Shade> = self.regions.iter().map(|r| r.shade).collect();
        shades.sort_unstable();
        shades.dedup();
        let mut entries: Vec<Entry> = shades
            .into_iter()
            .map(|shade| {
                let mut names: Vec<&str> = Vec::new();
                for r in self.regions.iter().filter(|r| r.shade == shade) {
                    if self.named(r) && !names.contains(&r.name.as_str()) {
                        names.push(&r.name);
                    }
                }
                // I-VI in the paper's order, then the neutral labels.
                let order = |n: &str| NAMES.iter().position(|r| *r == n).unwrap_or(NAMES.len());
                names.sort_by(|a, b| order(a).cmp(&order(b)).then(a.cmp(b)));
                let label = if names.is_empty() {
                    shade.label().to_string()
                } else {
                    format!("{}: {}", shade.label(), names.join(", "))
                };
                Entry::new(label, Swatch::Fill(shade.color()))
            })
            .collect();
        let mut kinds: Vec<&str> = Vec::new();
        for c in &self.curves {
            if !kinds.contains(&c.kind.as_str()) {
                kinds.push(&c.kind);
                let (label, stroke) = looks::curve(&c.kind);
                entries.push(Entry::new(label, Swatch::Line(stroke)));
            }
        }
        for (equation, _) in &self.analytic {
            let label = boundary_label(*equation);
            entries.push(Entry::new(label, Swatch::Line(analytic_stroke(*equation))));
        }
        let mut kinds: Vec<&str> = Vec::new();
        for (kind, _) in &self.points {
            if let Some((_, legend)) = looks::point(kind) {
                if !kinds.contains(&kind.as_str()) {
                    kinds.push(kind);
                    entries.push(Entry::new(legend, Swatch::Marker));
                }
            }
        }
        entries
    }

    /// Whether region `r` is large enough to be named in place.
    fn named(&self, r: &Shaded) -> bool {
        r.cells as f64 >= NAMED * f64::from(self.grid.0) * f64::from(self.grid.1)
    }

    /// The scales of the two axes.
    fn scales(&self) -> (Scale, Scale) {
        (Scale::of(self.x), Scale::of(self.y))
    }

    /// A point of the plane in the chart's coordinates.
    pub(super) fn scaled(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let (xs, ys) = self.scales();
        (xs.apply(x), ys.apply(y))
    }

    /// Draws the page (title, legend) and the axes on `root`; returns the
    /// chart, in which [`RegionMapFigure::scaled`] points are placed.
    pub(super) fn frame<'c, DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<Chart<'c, DB>, DrawError> {
        let [p, q] = self.plane;
        let mut title = format!("Region map over ({}, {})", p.name(), q.name());
        if !self.key.label.is_empty() {
            title = format!("{title}, {}", self.key.label);
        }
        let panels = layout::page(root, &title, (1, 1), &self.legend())?;
        let (xs, ys) = self.scales();
        let (x_label, y_label) = (xs.label(p.axis_label()), ys.label(q.axis_label()));
        let (a, b) = (
            self.scaled((self.x.0, self.y.0)),
            self.scaled((self.x.1, self.y.1)),
        );
        axes::chart(
            &panels[0],
            "",
            (&x_label, a.0..b.0),
            (&y_label, a.1..b.1),
            None,
        )
    }

    /// The corners of raster cells `from..=to` of `row`, in chart coordinates.
    fn cells(&self, row: u32, from: u32, to: u32) -> [(f64, f64); 2] {
        let (w, h) = (
            (self.x.1 - self.x.0) / f64::from(self.grid.0),
            (self.y.1 - self.y.0) / f64::from(self.grid.1),
        );
        let corner = |i: u32, j: u32| {
            self.scaled((self.x.0 + f64::from(i) * w, self.y.0 + f64::from(j) * h))
        };
        [corner(from, row), corner(to + 1, row + 1)]
    }
}

/// The regions of `study` and the runs of raster cells that shade them.
fn shading(study: &RegionMapStudy) -> (Vec<Shaded>, Vec<Run>) {
    let regions: Vec<Shaded> = study
        .regions
        .iter()
        .map(|r| Shaded {
            name: r.name.clone(),
            shade: Shade::of(r.structure),
            at: r.at,
            cells: r.cells,
        })
        .collect();
    // The raster's component k is the region of id k + 1 (if not a sliver).
    let index = |component: Option<usize>| {
        let k = component?;
        study.regions.iter().position(|r| r.id == k + 1)
    };
    let raster = &study.raster;
    let mut runs: Vec<Run> = Vec::new();
    for (j, row) in raster.cells.chunks(raster.columns.max(1)).enumerate() {
        let mut of: Vec<Option<usize>> = row.iter().map(|&c| index(c)).collect();
        fill_walls(&mut of);
        let mut row_runs: Vec<Run> = Vec::new();
        for (i, r) in of.into_iter().enumerate() {
            let Some(r) = r else { continue };
            let (i, r) = (i as u32, r as u32);
            match row_runs.last_mut() {
                Some(run) if run.3 == r => run.2 = i,
                _ => row_runs.push((j as u32, i, i, r)),
            }
        }
        runs.extend(row_runs);
    }
    (regions, runs)
}

/// Gives the cells of a row without a region (walls, slivers) the regions
/// beside them: a run of them between two regions is split in its middle, so
/// the shades meet under the curve; at the row's ends they take the one region
/// beside them (a row of no region stays so).
fn fill_walls(row: &mut [Option<usize>]) {
    let mut i = 0;
    while i < row.len() {
        if row[i].is_some() {
            i += 1;
            continue;
        }
        let end = (i..row.len())
            .find(|&k| row[k].is_some())
            .unwrap_or(row.len());
        let left = i.checked_sub(1).and_then(|k| row[k]);
        let right = row.get(end).copied().flatten();
        let middle = match (left, right) {
            (Some(_), Some(_)) => (i + end).div_ceil(2),
            (Some(_), None) => end,
            _ => i,
        };
        for (k, cell) in row.iter_mut().enumerate().take(end).skip(i) {
            *cell = if k < middle { left } else { right };
        }
        i = end;
    }
}

/// The analytic lines: grey, thinner than the curves; (49) dashed as in Figure 3a.
fn analytic_stroke(equation: u32) -> Stroke {
    Stroke {
        color: RGBColor(100, 100, 100),
        width: 2,
        dashed: equation == 49,
    }
}

const PANEL: u32 = 900;

impl Figure for RegionMapFigure {
    fn name(&self) -> String {
        let [p, q] = self.plane;
        let stem = format!("region_map_{}_{}", p.name(), q.name());
        if self.several {
            format!("{stem}_task{}", self.key.id)
        } else {
            stem
        }
    }

    fn size(&self) -> (u32, u32) {
        (WIDTH, layout::height(1, PANEL, &self.legend()))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Drawn {
        let mut chart = self.frame(root)?;
        chart.draw_series(self.runs.iter().map(|&(row, from, to, r)| {
            let color = self.regions[r as usize].shade.color();
            Rectangle::new(self.cells(row, from, to), color.filled())
        }))?;
        for (equation, ends) in &self.analytic {
            let points = ends.map(|p| self.scaled(p));
            axes::curve(&mut chart, &points, analytic_stroke(*equation))?;
        }
        for c in &self.curves {
            let points: Vec<(f64, f64)> = c.points.iter().map(|&p| self.scaled(p)).collect();
            axes::curve(&mut chart, &points, looks::curve(&c.kind).1)?;
        }
        let font = style::text(style::LABEL).pos(Pos::new(HPos::Center, VPos::Center));
        chart.draw_series(
            self.regions
                .iter()
                .filter(|r| self.named(r))
                .map(|r| Text::new(r.name.clone(), self.scaled(r.at), font.clone())),
        )?;
        let mut markers = Markers::default();
        for (kind, at) in &self.points {
            if let Some((label, _)) = looks::point(kind) {
                markers.push(self.scaled(*at), label);
            }
        }
        markers.draw(&mut chart)
    }
}

#[cfg(test)]
mod tests {
    use super::fill_walls;

    #[test]
    fn walls_are_split_between_the_regions_beside_them() {
        let mut row = [None, Some(0), None, None, None, Some(1), None];
        fill_walls(&mut row);
        assert_eq!(row, [0, 0, 0, 0, 1, 1, 1].map(Some));
        let mut row = [Some(2), None, Some(3)];
        fill_walls(&mut row);
        assert_eq!(row, [Some(2), Some(2), Some(3)]);
        let mut empty = [None::<usize>; 3];
        fill_walls(&mut empty);
        assert_eq!(empty, [None; 3]);
    }
}
