//! Axes and marks shared by the figures: ranges from data, a chart with labelled
//! axes, curves clipped to the plot (plotters does not clip), region bands, and
//! labelled special-point markers.

use std::ops::Range;

use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::data::float::FloatPrettyPrinter;
use plotters::element::DashedPathElement;
use plotters::prelude::{
    Cartesian2d, ChartBuilder, ChartContext, Circle, DrawingArea, DrawingBackend, EmptyElement,
    PathElement, Rectangle, Text,
};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, ShapeStyle};

use super::branch_data::Band;
use super::render::{DrawError, Drawn};
use super::style::{self, Stroke, BAND, BLACK, WHITE};

/// A chart in the figures' linear coordinates.
pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Smallest and largest finite value, if any.
pub fn bounds(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |b, v| match b {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// `(lo, hi)` widened by `fraction` of its length at both ends (by a small
/// absolute amount when it is a single value).
pub fn padded((lo, hi): (f64, f64), fraction: f64) -> Range<f64> {
    let pad = if hi > lo {
        fraction * (hi - lo)
    } else {
        fraction * lo.abs().max(1e-12)
    };
    (lo - pad)..(hi + pad)
}

/// A power of ten an axis is shown in, so that tick labels stay short: none
/// for values of order 0.01 to 1000.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    exponent: i32,
}

impl Scale {
    /// The scale for values spanning `(lo, hi)`.
    pub fn of((lo, hi): (f64, f64)) -> Self {
        let largest = lo.abs().max(hi.abs());
        let exponent = if largest.is_finite() && largest > 0.0 {
            largest.log10().floor() as i32
        } else {
            0
        };
        Self {
            exponent: if (-2..=3).contains(&exponent) {
                0
            } else {
                exponent
            },
        }
    }

    /// A value in this scale.
    pub fn apply(self, v: f64) -> f64 {
        v / 10f64.powi(self.exponent)
    }

    /// `label` with the power of ten appended, e.g. `s = S/Q (×10⁹)`.
    pub fn label(self, label: &str) -> String {
        if self.exponent == 0 {
            label.to_string()
        } else {
            format!("{label} (\u{d7}{})", power(self.exponent))
        }
    }
}

/// `10` to the power `exponent` in superscript digits, e.g. `10⁻⁷`.
fn power(exponent: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let sign = if exponent < 0 { "\u{207b}" } else { "" };
    let digits: String = exponent
        .unsigned_abs()
        .to_string()
        .chars()
        .filter_map(|c| c.to_digit(10).map(|d| DIGITS[d as usize]))
        .collect();
    format!("10{sign}{digits}")
}

/// The builder of every chart: margins and room for the tick labels.
fn builder<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(area);
    b.margin(12)
        .margin_right(28)
        .x_label_area_size(62)
        .y_label_area_size(96);
    b
}

/// `area` below `caption` (drawn), or `area` itself without one.
fn below<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
) -> Result<DrawingArea<DB, Shift>, DrawError> {
    if caption.is_empty() {
        Ok(area.clone())
    } else {
        Ok(area.titled(caption, style::text(style::CAPTION))?)
    }
}

/// A chart on `area` with a caption and axis labels; `y` is any plotters range
/// of numbers (linear, or `(a..b).log_scale()`), its tick labels written by
/// `y_ticks` when given.
pub fn chart<'c, DB, Y>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    (x_label, x): (&str, Range<f64>),
    (y_label, y): (&str, Y),
    y_ticks: Option<&dyn Fn(&f64) -> String>,
) -> Result<ChartContext<'c, DB, Cartesian2d<RangedCoordf64, Y::CoordDescType>>, DrawError>
where
    DB: DrawingBackend,
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let area = below(area, caption)?;
    let mut chart = builder(&area).build_cartesian_2d(x, y)?;
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(x_label)
        .y_desc(y_label)
        .axis_desc_style(style::text(style::LABEL))
        .label_style(style::text(style::TICK))
        .x_labels(8)
        .y_labels(7)
        .light_line_style(WHITE)
        .bold_line_style(BAND.stroke_width(1))
        .axis_style(BLACK.stroke_width(2));
    mesh.x_label_formatter(&tick)
        .y_label_formatter(y_ticks.unwrap_or(&tick));
    mesh.draw()?;
    Ok(chart)
}

/// A chart of the complex plane around the origin, at least `half` each way,
/// with equal units on both axes (a circle stays round).
pub fn square_chart<'c, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    labels: (&str, &str),
    half: f64,
) -> Result<Chart<'c, DB>, DrawError> {
    let area = below(area, caption)?;
    let probe = builder(&area).build_cartesian_2d(-half..half, -half..half)?;
    let (w, h) = probe.plotting_area().dim_in_pixel();
    let aspect = f64::from(w.max(1)) / f64::from(h.max(1));
    let (x, y) = if aspect > 1.0 {
        (half * aspect, half)
    } else {
        (half, half / aspect)
    };
    chart(&area, "", (labels.0, -x..x), (labels.1, -y..y), None)
}

/// A tick label of a linear axis: plotters' own, without the `-0.0` that a
/// tick a rounding error below zero gets.
pub fn tick(v: &f64) -> String {
    let label = FloatPrettyPrinter {
        allow_scientific: false,
        min_decimal: 1,
        max_decimal: 5,
    }
    .print(*v);
    match label.strip_prefix('-') {
        Some(rest) if rest.parse::<f64>() == Ok(0.0) => rest.to_string(),
        _ => label,
    }
}

/// A tick label of a log axis: the power of ten, e.g. `10⁻⁷`.
pub fn power_of_ten(v: &f64) -> String {
    power(v.log10().round() as i32)
}

/// The parts of a polyline inside `[x] x [y]` (Liang-Barsky on every segment);
/// a non-finite point breaks the line.
pub fn clip(points: &[(f64, f64)], x: &Range<f64>, y: &Range<f64>) -> Vec<Vec<(f64, f64)>> {
    let mut parts: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut open = false;
    for w in points.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if ![x0, y0, x1, y1].iter().all(|v| v.is_finite()) {
            open = false;
            continue;
        }
        let (dx, dy) = (x1 - x0, y1 - y0);
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        let visible = [
            (-dx, x0 - x.start),
            (dx, x.end - x0),
            (-dy, y0 - y.start),
            (dy, y.end - y0),
        ]
        .iter()
        .all(|&(p, q)| {
            if p == 0.0 {
                return q >= 0.0;
            }
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            t0 <= t1
        });
        if !visible {
            open = false;
            continue;
        }
        let a = (x0 + t0 * dx, y0 + t0 * dy);
        let b = (x0 + t1 * dx, y0 + t1 * dy);
        match parts.last_mut() {
            Some(part) if open && t0 == 0.0 => part.push(b),
            _ => parts.push(vec![a, b]),
        }
        open = t1 == 1.0;
    }
    parts
}

/// A chart with a linear x axis and any y axis of numbers (linear or log).
pub type AnyChart<'a, DB, Y> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, Y>>;

/// Draws a polyline in `stroke`, clipped to the chart.
pub fn curve<DB, Y>(chart: &mut AnyChart<DB, Y>, points: &[(f64, f64)], stroke: Stroke) -> Drawn
where
    DB: DrawingBackend,
    Y: Ranged<ValueType = f64>,
{
    let style = ShapeStyle::from(stroke.color).stroke_width(stroke.width);
    for part in clip(points, &chart.x_range(), &chart.y_range()) {
        let part = thinned(chart, part);
        if stroke.dashed {
            chart.draw_series(std::iter::once(DashedPathElement::new(
                part,
                style::DASH.0,
                style::DASH.1,
                style,
            )))?;
        } else {
            // plotters fills a thick path as one polygon, and where the path
            // crosses itself (a record of many loops) the fill cancels; short
            // pieces (sharing their ends) keep it solid.
            let pieces = part
                .windows(PIECE)
                .step_by(PIECE - 1)
                .map(|w| w.to_vec())
                .chain(tail(&part));
            chart.draw_series(pieces.map(|p| PathElement::new(p, style)))?;
        }
    }
    Ok(())
}

/// The points of a line at least [`MIN_STEP`] pixels from the point kept
/// before them (and the last): plotters draws a thick line of sub-pixel
/// segments with gaps, and a dense record (a thousand loops of a cycle) has
/// many such segments.
fn thinned<DB, Y>(chart: &AnyChart<DB, Y>, part: Vec<(f64, f64)>) -> Vec<(f64, f64)>
where
    DB: DrawingBackend,
    Y: Ranged<ValueType = f64>,
{
    let Some(&last) = part.last() else {
        return part;
    };
    let mut kept: Vec<(f64, f64)> = Vec::with_capacity(part.len());
    let mut at = (i32::MIN / 2, i32::MIN / 2);
    for p in part {
        let px = chart.backend_coord(&p);
        if (px.0 - at.0).abs().max((px.1 - at.1).abs()) >= MIN_STEP {
            kept.push(p);
            at = px;
        }
    }
    if kept.last() != Some(&last) {
        kept.push(last);
    }
    kept
}

/// The shortest segment of a drawn line, in pixels.
const MIN_STEP: i32 = 2;

/// The points of each piece of a solid line.
const PIECE: usize = 32;

/// The points after the last whole piece of `part` (from the last piece's end).
fn tail(part: &[(f64, f64)]) -> Option<Vec<(f64, f64)>> {
    let whole = if part.len() >= PIECE {
        (part.len() - 1) / (PIECE - 1) * (PIECE - 1)
    } else {
        0
    };
    (part.len() > whole + 1).then(|| part[whole..].to_vec())
}

/// Shades every other region and writes its name at the top of the plot.
pub fn bands<DB, Y>(chart: &mut AnyChart<DB, Y>, regions: &[Band]) -> Drawn
where
    DB: DrawingBackend,
    Y: Ranged<ValueType = f64>,
{
    let (x, y) = (chart.x_range(), chart.y_range());
    for (i, r) in regions.iter().enumerate() {
        let (a, b) = (r.start.max(x.start), r.end.min(x.end));
        if a.is_nan() || b.is_nan() || a >= b {
            continue;
        }
        if i % 2 == 1 {
            chart.draw_series(std::iter::once(Rectangle::new(
                [(a, y.start), (b, y.end)],
                BAND.filled(),
            )))?;
        }
        let name = style::text(style::LABEL).pos(Pos::new(HPos::Center, VPos::Top));
        chart.draw_series(std::iter::once(Text::new(
            r.name.clone(),
            (0.5 * (a + b), y.end),
            name,
        )))?;
    }
    Ok(())
}

/// Labelled special-point markers, drawn after the curves: open circles, and
/// each label on a white patch at the first spot around its circle (above
/// right, above left, below right, below left, above, right, left, then one row
/// further up or down) inside the plot that covers no marker, no segment kept
/// clear and no label placed before it; a label with no free spot is left out (its circle stays).
#[derive(Debug, Default)]
pub struct Markers {
    items: Vec<((f64, f64), String)>,
    /// Segments (data coordinates) no label may cover, e.g. spectral lines.
    clear: Vec<((f64, f64), (f64, f64))>,
}

/// A pixel rectangle: left, top, right, bottom.
type Patch = (i32, i32, i32, i32);

fn overlaps(a: &Patch, b: &Patch) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

impl Markers {
    /// A marker labelled `label` at `at` (data coordinates).
    pub fn push(&mut self, at: (f64, f64), label: impl Into<String>) {
        self.items.push((at, label.into()));
    }

    /// Keeps the segment from `a` to `b` (data coordinates) free of labels.
    pub fn keep_clear(&mut self, a: (f64, f64), b: (f64, f64)) {
        self.clear.push((a, b));
    }

    /// Draws every marker inside the chart.
    pub fn draw<DB, Y>(&self, chart: &mut AnyChart<DB, Y>) -> Drawn
    where
        DB: DrawingBackend,
        Y: Ranged<ValueType = f64>,
    {
        let (x, y) = (chart.x_range(), chart.y_range());
        let inside: Vec<_> = self
            .items
            .iter()
            .filter(|(at, _)| x.contains(&at.0) && y.contains(&at.1))
            .collect();
        let font = style::text(style::NOTE);
        let (xs, ys) = chart.plotting_area().get_pixel_range();
        let within =
            |p: &Patch| p.0 >= xs.start && p.2 <= xs.end && p.1 >= ys.start && p.3 <= ys.end;
        // Every circle is taken before any label: a label never covers a
        // neighbouring marker (folds of nearby tasks sit close together).
        let mut placed: Vec<Patch> = inside
            .iter()
            .map(|(at, _)| {
                let (px, py) = chart.backend_coord(at);
                (px - 8, py - 8, px + 8, py + 8)
            })
            .collect();
        for (a, b) in &self.clear {
            let ((ax, ay), (bx, by)) = (chart.backend_coord(a), chart.backend_coord(b));
            placed.push((ax.min(bx) - 1, ay.min(by), ax.max(bx) + 1, ay.max(by)));
        }
        for (at, label) in inside.iter().map(|&(at, l)| (*at, l.as_str())) {
            let (w, h) = font.font.box_size(label).unwrap_or((30, style::NOTE));
            let (w, h) = (w as i32 + 4, h as i32 + 4);
            let (px, py) = chart.backend_coord(&at);
            let spots = [
                (9, -10 - h),
                (-9 - w, -10 - h),
                (9, 10),
                (-9 - w, 10),
                (-w / 2, -12 - h),
                (12, -h / 2),
                (-12 - w, -h / 2),
                (9, -12 - 2 * h),
                (9, 12 + h),
            ];
            let free = spots.into_iter().find(|&(dx, dy)| {
                let patch = (px + dx, py + dy, px + dx + w, py + dy + h);
                within(&patch) && !placed.iter().any(|p| overlaps(p, &patch))
            });
            let Some((dx, dy)) = free else {
                continue;
            };
            placed.push((px + dx, py + dy, px + dx + w, py + dy + h));
            let mark = EmptyElement::at(at)
                + Rectangle::new([(dx, dy), (dx + w, dy + h)], WHITE.filled())
                + Text::new(label.to_string(), (dx + 2, dy + 2), font.clone());
            chart.draw_series(std::iter::once(mark))?;
        }
        chart.draw_series(inside.iter().map(|(at, _)| {
            EmptyElement::at(*at)
                + Circle::new((0, 0), 7, WHITE.filled())
                + Circle::new((0, 0), 7, BLACK.stroke_width(2))
        }))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_keeps_the_inside_and_cuts_at_the_edges() {
        let (x, y) = (0.0..1.0, 0.0..1.0);
        // In, out through the top, back in: two parts, cut at y = 1.
        let parts = clip(
            &[(0.1, 0.5), (0.3, 0.5), (0.5, 1.5), (0.7, 0.5), (0.9, 0.5)],
            &x,
            &y,
        );
        assert_eq!(parts.len(), 2);
        assert_eq!(parts[0][..2], [(0.1, 0.5), (0.3, 0.5)]);
        assert!((parts[0][2].0 - 0.4).abs() < 1e-12 && (parts[0][2].1 - 1.0).abs() < 1e-12);
        assert!((parts[1][0].0 - 0.6).abs() < 1e-12 && (parts[1][0].1 - 1.0).abs() < 1e-12);
        assert_eq!(parts[1].last(), Some(&(0.9, 0.5)));
        // Entirely outside, and a NaN break.
        assert!(clip(&[(2.0, 2.0), (3.0, 3.0)], &x, &y).is_empty());
        let broken = clip(
            &[
                (0.1, 0.1),
                (0.2, 0.2),
                (f64::NAN, 0.3),
                (0.4, 0.4),
                (0.5, 0.5),
            ],
            &x,
            &y,
        );
        assert_eq!(broken.len(), 2);
    }

    #[test]
    fn large_and_small_axes_get_a_power_of_ten() {
        let s = Scale::of((1e8, 4e9));
        assert_eq!(s.apply(4e9), 4.0);
        assert_eq!(s.label("s"), "s (×10⁹)");
        let r = Scale::of((1e-6, 2e-4));
        assert!((r.apply(2e-4) - 2.0).abs() < 1e-12);
        assert_eq!(r.label("r"), "r (×10⁻⁴)");
        assert_eq!(Scale::of((-3.0, 3.0)).label("xc"), "xc");
        assert_eq!(power_of_ten(&1e-7), "10⁻⁷");
        assert_eq!(power_of_ten(&100.0), "10²");
        assert_eq!(tick(&-1e-17), "0.0");
        assert_eq!(tick(&-0.25), "-0.25");
    }
}
