//! One figure, drawn twice from the same code: into an RGB buffer encoded as PNG
//! ([`super::glyphs`], [`super::encode`]) and into an SVG string; both written next to the CSV
//! through the same temporary-file-and-rename as the tables.

use std::cell::RefCell;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingAreaErrorKind, DrawingBackend};
use plotters::prelude::{IntoDrawingArea, SVGBackend};

use super::encode;
use super::glyphs::Raster;
use super::style::{self, WHITE};
use super::FigureError;
use crate::write;

/// Why a figure could not be drawn (the backend's message).
#[derive(Debug, Clone, PartialEq)]
pub struct DrawError(pub String);

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for DrawError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        DrawError(e.to_string())
    }
}

/// What the drawing code of a figure returns.
pub type Drawn = Result<(), DrawError>;

/// A figure: its file name (without extension), size and drawing.
pub trait Figure {
    /// The file stem: `fig4_radii` gives `fig4_radii.png` and `fig4_radii.svg`.
    fn name(&self) -> String;
    /// Width and height in pixels.
    fn size(&self) -> (u32, u32);
    /// Draws onto `root`, already white.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Drawn;
}

/// A figure borrowed is drawn as itself.
impl<F: Figure> Figure for &F {
    fn name(&self) -> String {
        (*self).name()
    }
    fn size(&self) -> (u32, u32) {
        (*self).size()
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Drawn {
        (*self).draw(root)
    }
}

/// Draws `figure` on `backend`; `blank` says whether the backend starts white
/// already (a raster), else it is filled white first.
fn draw_on<DB: DrawingBackend>(figure: &impl Figure, backend: DB, blank: bool) -> Drawn {
    let root = backend.into_drawing_area();
    if !blank {
        root.fill(&WHITE)?;
    }
    figure.draw(&root)?;
    root.present()?;
    Ok(())
}

thread_local! {
    /// The RGB buffer figures are drawn into on this thread, kept from one
    /// figure to the next: a fresh 4 MB buffer a figure costs its page faults.
    static RASTER: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
}

/// Draws `figure` as PNG and SVG into `dir`; returns the two file names.
pub fn render(dir: &Path, figure: &impl Figure) -> Result<[String; 2], FigureError> {
    style::fonts()?;
    let name = figure.name();
    let (w, h) = figure.size();
    let failed = |e: DrawError| FigureError::Draw {
        figure: name.clone(),
        message: e.0,
    };
    let png = RASTER.with_borrow_mut(|rgb| {
        rgb.clear();
        rgb.resize(w as usize * h as usize * 3, 255);
        draw_on(figure, Raster::new(rgb, (w, h)), true).map_err(failed)?;
        encode::png(rgb, w, h).map_err(|e| FigureError::Draw {
            figure: name.clone(),
            message: format!("PNG encoding: {e}"),
        })
    })?;
    let mut svg = String::new();
    draw_on(figure, SVGBackend::with_string(&mut svg, (w, h)), false).map_err(failed)?;
    let files = [format!("{name}.png"), format!("{name}.svg")];
    for (file, data) in files.iter().zip([png.as_slice(), svg.as_bytes()]) {
        write::bytes(dir, file, data).map_err(|source| FigureError::Write {
            file: file.clone(),
            source,
        })?;
    }
    Ok(files)
}
