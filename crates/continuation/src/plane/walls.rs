//! The walls of a window: every traced curve as a polyline in the window's unit
//! coordinates ([`Window::unit`]), a closed curve closed back to its first
//! point, and a segment from each fold-of-cycles curve's end on a Hopf curve to
//! the Bautin point it meets there (the few cells between them would otherwise
//! leak). The raster walls the cells they pass through ([`super::Raster`]), and
//! the narrowest channel between them sets its resolution
//! ([`super::Resolution`]), so both see the same lines.

use super::atlas::Atlas;
use super::boundary::{Codim2Kind, CurveEnd};
use super::window::Window;

/// A polyline in unit coordinates, and whether it closes on itself (its last
/// point is then joined to its first).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Wall {
    pub points: Vec<[f64; 2]>,
    pub closed: bool,
}

impl Wall {
    /// Its segments in order, the closing one last.
    pub fn segments(&self) -> impl Iterator<Item = ([f64; 2], [f64; 2])> + '_ {
        let n = self.points.len();
        let count = if self.closed && n > 2 {
            n
        } else {
            n.saturating_sub(1)
        };
        (0..count).map(move |k| (self.points[k], self.points[(k + 1) % n]))
    }
}

/// The walls of `atlas` in `window`: its curves' in their order, then the
/// joins of fold curves to Bautin points.
pub(super) fn walls(window: Window, atlas: &Atlas) -> Vec<Wall> {
    let mut walls: Vec<Wall> = atlas
        .curves
        .iter()
        .map(|curve| Wall {
            points: curve
                .points
                .iter()
                .map(|p| window.unit(p.first, p.second))
                .collect(),
            closed: curve.ends == [CurveEnd::Closed, CurveEnd::Closed],
        })
        .collect();
    for c in atlas
        .codim2
        .iter()
        .filter(|c| c.kind == Codim2Kind::FoldMeetsHopf)
    {
        let bautin = atlas
            .codim2
            .iter()
            .find(|b| b.kind == Codim2Kind::Bautin && c.curves.get(1) == b.curves.first());
        if let Some(b) = bautin {
            walls.push(Wall {
                points: vec![
                    window.unit(c.point.first, c.point.second),
                    window.unit(b.point.first, b.point.second),
                ],
                closed: false,
            });
        }
    }
    walls
}
