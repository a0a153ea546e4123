//! Figures 8-11 of the paper: one forced response (a task's run from one start)
//! as (a) the time series of the lateral coordinate u1 with the stroboscopic
//! samples on it, (b) the phase plane (u1, u1') with the stroboscopic Poincaré
//! points (period 2 pi / Omega), (c) the power spectrum of u1 on a log scale
//! against the frequency over the forcing frequency, its peaks marked. Drawn
//! from `timeseries`, `poincare`, `spectrum`, `peaks` and `classification`;
//! amplitudes over ro (velocities over ro omega0), time in forcing periods.

use plotters::coord::Shift;
use plotters::prelude::{Circle, DrawingArea, DrawingBackend, IntoLogRange};
use plotters::style::Color;

use super::axes::{self, Markers};
use super::data::{tasks, Row, TaskKey, View};
use super::layout;
use super::legend::{Entry, Swatch};
use super::render::{Drawn, Figure};
use super::style::{self, Stroke, BLACK, WIDTH};
use crate::job::forced::{CycleChoice, Start};
use crate::job::Job;
use crate::tables::Table;

/// The spectral peaks labelled in panel (c).
const LABELLED_PEAKS: i64 = 3;

/// One forced run as drawn.
pub struct ForcedResponse {
    key: TaskKey,
    start: i64,
    /// Whether the job has several tasks, several starts (the file name then
    /// carries them).
    several: (bool, bool),
    /// Where the run starts, e.g. `from the small cycle`.
    from: &'static str,
    /// `periodic, period 2`, ...
    kind: String,
    /// The tool point and forcing, e.g. `xc = -1.7, ε/r₀ = 0.75, Ω/ω₀ = 3.378`.
    case: String,
    /// The forcing period 2 pi / Omega.
    period: f64,
    /// (t, u1, v1) of the recorded stretch.
    series: Vec<(f64, f64, f64)>,
    /// (t, u1, v1) of the stroboscopic section.
    strobe: Vec<(f64, f64, f64)>,
    /// (omega / Omega, psd) of u1.
    spectrum: Vec<(f64, f64)>,
    /// (omega / Omega, rank) of u1's peaks.
    peaks: Vec<(f64, i64)>,
}

/// Whether `r` belongs to run `start` of task `task`.
fn of(r: &Row, task: i64, start: i64) -> bool {
    r.task() == task && r.int("start") == start
}

/// The forced runs of a job's tables, in task and start order.
pub fn read<'a>(job: &Job, tables: &'a [Table]) -> Vec<ForcedResponse> {
    let Some(series) = View::find(tables, "timeseries") else {
        return Vec::new();
    };
    let poincare = View::find(tables, "poincare");
    let spectrum = View::find(tables, "spectrum");
    let peaks = View::find(tables, "peaks");
    let classification = View::find(tables, "classification");
    let mut runs: Vec<(TaskKey, i64)> = Vec::new();
    for key in tasks(job, series) {
        let mut starts: Vec<i64> = series.task(key.id).map(|r| r.int("start")).collect();
        starts.dedup();
        runs.extend(starts.into_iter().map(|s| (key.clone(), s)));
    }
    let tasks_count = runs.iter().map(|r| r.0.id).max().map_or(0, |m| m + 1);
    let starts = job.forced.as_ref().map_or(1, |f| f.start.len());
    let several = (tasks_count > 1, starts > 1);
    runs.into_iter()
        .map(|(key, start)| {
            let (task, ro) = (key.id, key.ro);
            let rows = |v: Option<View<'a>>| -> Vec<Row<'a>> {
                v.into_iter()
                    .flat_map(|v| v.rows())
                    .filter(|r| of(r, task, start))
                    .collect()
            };
            let state = |r: &Row| (r.num("time"), r.num("u1") / ro, r.num("v1") / ro);
            let strobe_rows: Vec<Row> = rows(poincare)
                .into_iter()
                .filter(|r| r.text("section") == "stroboscopic")
                .collect();
            let omega = strobe_rows
                .first()
                .map_or(job.model.omega, |r| r.num("omega"));
            let kind = rows(classification)
                .first()
                .map(|r| match r.int("period") {
                    p if p > 0 => format!("{}, period {p}", r.text("kind")),
                    _ => r.text("kind").to_string(),
                })
                .unwrap_or_default();
            let u1 = |r: &Row| r.text("coordinate") == "u1";
            let eps = strobe_rows.first().map_or(job.model.eps, |r| r.num("eps"));
            let xc = series
                .task(task)
                .next()
                .map(|r| r.num("xc"))
                .filter(|v| v.is_finite())
                .unwrap_or(job.model.xc);
            let case = [
                key.label.clone(),
                format!("xc = {xc}"),
                format!("\u{3b5}/r\u{2080} = {:.3}", eps / ro),
                format!("\u{3a9}/\u{3c9}\u{2080} = {omega:.4}"),
            ];
            let from = match job
                .forced
                .as_ref()
                .and_then(|f| f.start.get(start as usize))
            {
                Some(Start::FixedPoint { .. }) => "from the fixed point",
                Some(Start::Cycle {
                    cycle: CycleChoice::Small,
                    ..
                }) => "from the small cycle",
                Some(Start::Cycle { .. }) => "from the large cycle",
                Some(Start::State { .. }) => "from a given state",
                None => "",
            };
            ForcedResponse {
                from,
                case: case
                    .iter()
                    .filter(|s| !s.is_empty())
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(", "),
                several,
                kind,
                period: std::f64::consts::TAU / omega,
                series: series
                    .task(task)
                    .filter(|r| r.int("start") == start)
                    .map(|r| state(&r))
                    .collect(),
                strobe: strobe_rows.iter().map(state).collect(),
                spectrum: rows(spectrum)
                    .iter()
                    .filter(|r| u1(r))
                    .map(|r| (r.num("ratio"), r.num("psd")))
                    .collect(),
                peaks: rows(peaks)
                    .iter()
                    .filter(|r| u1(r))
                    .map(|r| (r.num("ratio"), r.int("rank")))
                    .collect(),
                key,
                start,
            }
        })
        .collect()
}

const TOP: u32 = 400;
const BOTTOM: u32 = 620;

impl ForcedResponse {
    fn legend(&self) -> Vec<Entry> {
        vec![
            Entry::new(
                "the recorded stretch of the response",
                Swatch::Line(self.line()),
            ),
            Entry::new(
                "stroboscopic Poincar\u{e9} points (every T = 2\u{3c0}/\u{3a9})",
                Swatch::Dot(BLACK),
            ),
            Entry::new("spectral peaks, labelled \u{3c9}/\u{3a9}", Swatch::Marker),
        ]
    }

    fn time_series<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn {
        let t = |v: f64| v / self.period;
        let (t0, t1) = axes::bounds(self.series.iter().map(|s| t(s.0))).unwrap_or((0.0, 1.0));
        let u = axes::bounds(self.series.iter().map(|s| s.1)).unwrap_or((-1.0, 1.0));
        let notes: Vec<&str> = [self.kind.as_str(), self.from]
            .into_iter()
            .filter(|s| !s.is_empty())
            .collect();
        let caption = if notes.is_empty() {
            "(a) time series".to_string()
        } else {
            format!("(a) time series: {}", notes.join(", "))
        };
        let mut chart = axes::chart(
            area,
            &caption,
            ("t / T (forcing periods)", t0..t1),
            ("u\u{2081} / r\u{2080}", axes::padded(u, 0.06)),
            None,
        )?;
        let points: Vec<(f64, f64)> = self.series.iter().map(|s| (t(s.0), s.1)).collect();
        axes::curve(&mut chart, &points, self.line())?;
        let dots = self
            .strobe
            .iter()
            .filter(|s| (t0..=t1).contains(&t(s.0)))
            .map(|s| Circle::new((t(s.0), s.1), 4, BLACK.filled()));
        chart.draw_series(dots)?;
        Ok(())
    }

    fn line(&self) -> Stroke {
        Stroke {
            color: style::task_color(0, 1),
            width: 2,
            dashed: false,
        }
    }

    fn phase_plane<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn {
        let all = || self.series.iter().chain(&self.strobe);
        let u = axes::bounds(all().map(|s| s.1)).unwrap_or((-1.0, 1.0));
        let v = axes::bounds(all().map(|s| s.2)).unwrap_or((-1.0, 1.0));
        let mut chart = axes::chart(
            area,
            "(b) phase plane, Poincar\u{e9} points",
            ("u\u{2081} / r\u{2080}", axes::padded(u, 0.06)),
            (
                "u\u{2081}' / (r\u{2080} \u{3c9}\u{2080})",
                axes::padded(v, 0.06),
            ),
            None,
        )?;
        let points: Vec<(f64, f64)> = self.series.iter().map(|s| (s.1, s.2)).collect();
        axes::curve(&mut chart, &points, self.line())?;
        let dots = self
            .strobe
            .iter()
            .map(|s| Circle::new((s.1, s.2), 3, BLACK.filled()));
        chart.draw_series(dots)?;
        Ok(())
    }

    fn power_spectrum<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn {
        let positive = || self.spectrum.iter().filter(|s| s.1 > 0.0);
        let (x0, x1) = axes::bounds(positive().map(|s| s.0)).unwrap_or((0.0, 1.0));
        let (lo, hi) = axes::bounds(positive().map(|s| s.1)).unwrap_or((1e-12, 1.0));
        // Ten decades below the largest peak are enough to see the structure.
        let y = (lo.max(hi * 1e-10)..hi * 30.0).log_scale();
        let mut chart = axes::chart(
            area,
            "(c) power spectrum of u\u{2081}",
            ("\u{3c9} / \u{3a9}", x0..x1),
            ("PSD", y),
            Some(&axes::power_of_ten),
        )?;
        let points: Vec<(f64, f64)> = positive().copied().collect();
        // One pixel wide: a thick line's joins at the spikes of a spectrum
        // would reach far past the samples.
        let line = Stroke {
            width: 1,
            ..self.line()
        };
        axes::curve(&mut chart, &points, line)?;
        // Each labelled peak is marked on the curve, at the sample nearest to it;
        // no label box hides the line of another peak.
        let mut markers = Markers::default();
        let bottom = chart.y_range().start;
        for &(ratio, _) in &self.peaks {
            let nearest = points
                .iter()
                .min_by(|a, b| (a.0 - ratio).abs().total_cmp(&(b.0 - ratio).abs()));
            if let Some(&(x, top)) = nearest {
                markers.keep_clear((x, bottom), (x, top));
            }
        }
        for &(ratio, _) in self.peaks.iter().filter(|p| p.1 <= LABELLED_PEAKS) {
            let nearest = points
                .iter()
                .min_by(|a, b| (a.0 - ratio).abs().total_cmp(&(b.0 - ratio).abs()));
            if let Some(&at) = nearest {
                markers.push(at, peak_label(ratio));
            }
        }
        markers.draw(&mut chart)
    }
}

/// A peak's label: its frequency ratio, e.g. `0.5`.
fn peak_label(ratio: f64) -> String {
    format!("{:.3}", ratio)
        .trim_end_matches('0')
        .trim_end_matches('.')
        .to_string()
}

impl Figure for ForcedResponse {
    fn name(&self) -> String {
        let mut name = "forced_response".to_string();
        if self.several.0 {
            name = format!("{name}_task{}", self.key.id);
        }
        if self.several.1 {
            name = format!("{name}_start{}", self.start);
        }
        name
    }

    fn size(&self) -> (u32, u32) {
        let (w, h) = (WIDTH, layout::TITLE_HEIGHT + TOP + BOTTOM);
        (w, h + super::legend::height(&self.legend(), w))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Drawn {
        let title = format!("Forced response: {}", self.case);
        let panels = layout::page(root, &title, (1, 1), &self.legend())?;
        let (top, bottom) = panels[0].split_vertically(TOP);
        let (left, right) = bottom.split_horizontally(WIDTH / 2);
        self.time_series(&top)?;
        self.phase_plane(&left)?;
        self.power_spectrum(&right)
    }
}
