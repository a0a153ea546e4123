//! The look shared by every figure: sizes for a 1200 px wide page, the embedded
//! font, and line styles that carry stability by dash (solid stable, dashed
//! unstable) so that the figures survive greyscale printing; colours only tell
//! tasks apart, from a palette ordered dark to light.

use std::sync::OnceLock;

use plotters::style::{register_font, FontStyle, RGBColor, TextStyle};

use super::FigureError;

/// Width of every figure in pixels (the PNG; the SVG has the same size).
pub const WIDTH: u32 = 1200;

/// Font sizes in pixels.
pub const TITLE: u32 = 30;
pub const CAPTION: u32 = 26;
pub const LABEL: u32 = 25;
pub const TICK: u32 = 21;
pub const NOTE: u32 = 21;

/// The font family the embedded font is registered under.
pub const FAMILY: &str = "sans-serif";

/// Registers DejaVu Sans (from the `dejavu` crate) once, so that text needs no
/// system font.
pub fn fonts() -> Result<(), FigureError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular()).is_ok());
    if ok {
        Ok(())
    } else {
        Err(FigureError::Font)
    }
}

/// Text of `size` pixels in black.
pub fn text(size: u32) -> TextStyle<'static> {
    TextStyle::from((FAMILY, size))
}

pub const BLACK: RGBColor = RGBColor(0, 0, 0);
pub const WHITE: RGBColor = RGBColor(255, 255, 255);
/// Background bands of alternate regions.
pub const BAND: RGBColor = RGBColor(232, 232, 232);
/// Unstable cells of a stability map.
pub const UNSTABLE_CELL: RGBColor = RGBColor(120, 120, 120);
/// Cells where only the conservative criterion (45) fails.
pub const CONSERVATIVE_CELL: RGBColor = RGBColor(215, 215, 215);
/// Cells without a unique fixed point.
pub const UNDEFINED_CELL: RGBColor = RGBColor(250, 215, 160);

/// Line width of branches and of the fixed point, in pixels.
pub const BRANCH_WIDTH: u32 = 3;
pub const FIXED_POINT_WIDTH: u32 = 2;
/// Dash and gap of unstable branches, in pixels.
pub const DASH: (u32, u32) = (14, 9);

/// How a curve is stroked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    pub color: RGBColor,
    pub width: u32,
    pub dashed: bool,
}

impl Stroke {
    /// A branch piece of `color`: solid when stable, dashed when not.
    pub fn branch(color: RGBColor, stable: bool) -> Self {
        Self {
            color,
            width: BRANCH_WIDTH,
            dashed: !stable,
        }
    }

    /// The fixed point: thinner, in `color`, solid when stable, dashed when not.
    pub fn fixed_point(color: RGBColor, stable: bool) -> Self {
        Self {
            color,
            width: FIXED_POINT_WIDTH,
            dashed: !stable,
        }
    }
}

/// The colour of task `index` of `count`: a single task in dark blue; several
/// along the viridis scale from dark purple to green (lightness grows
/// monotonically, so the order survives greyscale).
pub fn task_color(index: usize, count: usize) -> RGBColor {
    if count <= 1 {
        return RGBColor(20, 60, 150);
    }
    viridis(0.8 * index as f64 / (count - 1) as f64)
}

/// The viridis colour map at `t` in [0, 1], linear between eight anchors.
pub fn viridis(t: f64) -> RGBColor {
    const ANCHORS: [(u8, u8, u8); 8] = [
        (68, 1, 84),
        (70, 50, 127),
        (54, 92, 141),
        (39, 127, 142),
        (31, 161, 135),
        (74, 194, 109),
        (159, 218, 58),
        (253, 231, 37),
    ];
    let t = t.clamp(0.0, 1.0) * (ANCHORS.len() - 1) as f64;
    let i = (t.floor() as usize).min(ANCHORS.len() - 2);
    let f = t - i as f64;
    let (a, b) = (ANCHORS[i], ANCHORS[i + 1]);
    let mix = |x: u8, y: u8| (f64::from(x) + f * (f64::from(y) - f64::from(x))).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Rec. 601 luma of a colour: its lightness in greyscale (the tests' check
/// that an order of colours survives greyscale printing).
#[cfg(test)]
pub fn luma(c: RGBColor) -> f64 {
    0.299 * f64::from(c.0) + 0.587 * f64::from(c.1) + 0.114 * f64::from(c.2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn task_colours_grow_lighter_so_greyscale_keeps_their_order() {
        let lumas: Vec<f64> = (0..6).map(|i| luma(task_color(i, 6))).collect();
        assert!(lumas.windows(2).all(|w| w[1] > w[0] + 10.0), "{lumas:?}");
    }
}
