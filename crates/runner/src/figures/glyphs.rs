//! The raster backend of the figures: plotters' bitmap backend with text drawn
//! from glyphs rasterised once. plotters outlines and rasterises every glyph of
//! every label anew (about a fifth of a figure's cost, issue 13), yet it places
//! each glyph at a whole pixel, so a glyph's coverage depends only on the
//! character and the size: here it is computed once per thread and reused. The
//! pixels are plotters' own: the same layout, kerning, rounding and blending
//! (`plotters_backend::DrawingBackend::draw_text` and plotters' `ab_glyph`
//! font, restated for the cache). Text in another font than the embedded one
//! goes to plotters as before. Single pixels (the glyphs' and those of
//! plotters' polygon and circle rasterisers) are blended straight into the
//! buffer by the bitmap backend's own rule, restated: through the backend each
//! pixel cost a call and a colour in `f64` several times over (issue 13).

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, PxScaleFont, ScaleFont};
use plotters::prelude::BitMapBackend;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontStyle,
};

use super::style;

/// A glyph's pixels relative to the pen, with their coverage (none of zero
/// coverage: plotters leaves those pixels as they are).
type Coverage = Vec<(i32, i32, f32)>;

thread_local! {
    /// The glyphs rasterised on this thread, by character and size (its bits).
    static GLYPHS: RefCell<HashMap<(char, u32), Coverage>> = RefCell::new(HashMap::new());
}

/// The embedded font, as plotters reads it.
fn font() -> Option<&'static FontRef<'static>> {
    static FONT: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(dejavu::sans::regular()).ok())
        .as_ref()
}

/// The pixels of character `c` at `size` (plotters' `FontData::draw` for one glyph).
fn rasterise(font: &PxScaleFont<&FontRef>, c: char, size: f32) -> Coverage {
    let Some(q) = font.outline_glyph(font.scaled_glyph(c)) else {
        return Vec::new();
    };
    let y_shift = (size / 2.0 + q.px_bounds().min.y) as i32;
    let mut pixels = Vec::new();
    q.draw(|x, y, a| {
        if a > 0.0 {
            pixels.push((x as i32, y as i32 + y_shift, a));
        }
    });
    pixels
}

/// plotters' bitmap backend with cached glyphs, over an RGB buffer of the
/// figure's size. Single pixels (text, polygon edges, circles) are blended
/// into the buffer here, by plotters' own rule; lines, rectangles and bitmaps
/// go to a [`BitMapBackend`] over the same buffer.
pub struct Raster<'a> {
    rgb: &'a mut [u8],
    size: (u32, u32),
}

/// The error of plotters' bitmap backend.
type BitmapError = <BitMapBackend<'static> as DrawingBackend>::ErrorType;

impl<'a> Raster<'a> {
    /// A raster of `size` pixels drawing into `rgb` (three bytes a pixel; a
    /// buffer too small is reported by the first drawing call).
    pub fn new(rgb: &'a mut [u8], size: (u32, u32)) -> Self {
        Self { rgb, size }
    }

    /// plotters' bitmap backend over the buffer, for one drawing call.
    fn bitmap(&mut self) -> Result<BitMapBackend<'_>, DrawingErrorKind<BitmapError>> {
        BitMapBackend::with_buffer_and_format(self.rgb, self.size)
            .map_err(DrawingErrorKind::DrawingError)
    }

    /// Pixel `(x, y)`, inside the figure, blended towards `rgb` by `alpha`:
    /// plotters' `PixelFormat::draw_pixel` for RGB (opaque from 255/256 on,
    /// else each channel moved by `floor(256 alpha) / 256` of the way).
    fn blend(&mut self, (x, y): BackendCoord, (r, g, b): (u8, u8, u8), alpha: f64) {
        let base = (y as usize * self.size.0 as usize + x as usize) * 3;
        let Some(pixel) = self.rgb.get_mut(base..base + 3) else {
            return;
        };
        if alpha >= 1.0 - 1.0 / 256.0 {
            pixel.copy_from_slice(&[r, g, b]);
        } else if alpha > 0.0 {
            let a = (alpha * 256.0).floor() as u64;
            for (old, new) in pixel.iter_mut().zip([r, g, b]) {
                if new > *old {
                    *old += (u64::from(new - *old) * a / 256) as u8;
                } else {
                    *old -= (u64::from(*old - new) * a / 256) as u8;
                }
            }
        }
    }

    /// Whether `(x, y)` is a pixel of the figure.
    fn inside(&self, (x, y): BackendCoord) -> bool {
        x >= 0 && y >= 0 && (x as u32) < self.size.0 && (y as u32) < self.size.1
    }
}

impl DrawingBackend for Raster<'_> {
    type ErrorType = BitmapError;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.bitmap()?.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.bitmap()?.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        if self.inside(point) {
            self.blend(point, color.rgb, color.alpha);
        }
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.bitmap()?.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.bitmap()?
            .draw_rect(upper_left, bottom_right, style, fill)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.bitmap()?.blit_bitmap(pos, size, src)
    }

    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let embedded =
            style.family().as_str() == style::FAMILY && matches!(style.style(), FontStyle::Normal);
        let Some(font) = font().filter(|_| embedded) else {
            return self.bitmap()?.draw_text(text, style, pos);
        };
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let ((min_x, min_y), (max_x, max_y)) = style
            .layout_box(text)
            .map_err(|e| DrawingErrorKind::FontError(Box::new(e)))?;
        let dx = match style.anchor().h_pos {
            HPos::Left => 0,
            HPos::Right => -(max_x - min_x),
            HPos::Center => -(max_x - min_x) / 2,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0,
            VPos::Center => -(max_y - min_y) / 2,
            VPos::Bottom => -(max_y - min_y),
        };
        let trans = style.transform();
        let size = style.size() as f32;
        let scaled = font.as_scaled(size);
        GLYPHS.with_borrow_mut(|glyphs| {
            let mut pen = 0f32;
            let mut previous = None;
            for c in text.chars() {
                if let Some(p) = previous {
                    pen += scaled.kern(scaled.glyph_id(p), scaled.glyph_id(c));
                }
                previous = Some(c);
                let pixels = glyphs
                    .entry((c, size.to_bits()))
                    .or_insert_with(|| rasterise(&scaled, c, size));
                let shift = pen as i32;
                for &(x, y, a) in pixels.iter() {
                    let (x, y) = trans.transform(x + shift + dx - min_x, y + dy - min_y);
                    let at = (pos.0 + x, pos.1 + y);
                    if self.inside(at) {
                        self.blend(at, color.rgb, color.alpha * f64::from(a));
                    }
                }
                pen += scaled.h_advance(scaled.glyph_id(c));
            }
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use plotters::prelude::{BitMapBackend, Circle, IntoDrawingArea, PathElement};
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    use plotters::style::{Color, FontTransform, IntoTextStyle, RGBColor};

    use super::*;

    /// Labels as the figures draw them, in every anchor, turned and not, over
    /// a thick curve and circles (pixels of plotters' rasterisers), opaque
    /// and translucent.
    fn draw(area: &plotters::prelude::DrawingArea<impl DrawingBackend, plotters::coord::Shift>) {
        let colour = RGBColor(20, 60, 150);
        let curve = vec![(-20, 10), (300, 200), (480, 20), (520, 90)];
        area.draw(&PathElement::new(curve, Color::stroke_width(&colour, 3)))
            .unwrap();
        area.draw(&Circle::new((250, 130), 12, colour.mix(0.5).filled()))
            .unwrap();
        area.draw(&Circle::new(
            (255, 125),
            20,
            Color::stroke_width(&style::BLACK, 2),
        ))
        .unwrap();
        let anchors = [
            (HPos::Left, VPos::Top),
            (HPos::Center, VPos::Center),
            (HPos::Right, VPos::Bottom),
        ];
        for (i, (h, v)) in anchors.into_iter().enumerate() {
            for (j, size) in [style::TICK, style::TITLE].into_iter().enumerate() {
                let text = style::text(size).pos(Pos::new(h, v)).color(&colour);
                let at = (40 + 150 * i as i32, 30 + 60 * j as i32);
                area.draw_text("AVAWAY -1.25e-3 \u{3c3}\u{2080}", &text, at)
                    .unwrap();
                let turned = style::text(size)
                    .transform(FontTransform::Rotate270)
                    .into_text_style(area);
                area.draw_text("r\u{2080} Tf", &turned, (20 + 90 * i as i32, 190))
                    .unwrap();
            }
        }
    }

    #[test]
    fn text_and_shapes_have_plotters_own_pixels() {
        style::fonts().unwrap();
        let (w, h) = (500u32, 260u32);
        let mut direct = vec![255u8; (w * h * 3) as usize];
        draw(&BitMapBackend::with_buffer(&mut direct, (w, h)).into_drawing_area());
        let mut cached = vec![255u8; (w * h * 3) as usize];
        // Twice: the second time every glyph comes from the cache.
        for _ in 0..2 {
            cached.fill(255);
            draw(&Raster::new(&mut cached, (w, h)).into_drawing_area());
        }
        let ink = direct.iter().filter(|&&b| b != 255).count();
        assert!(ink > 2000, "only {ink} bytes drawn");
        assert!(
            direct == cached,
            "the raster drew other pixels than plotters"
        );
    }
}
