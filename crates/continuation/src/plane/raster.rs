//! The regions of a window between its curves: a raster of the window cut by the
//! traced curves (every cell a curve passes through is a wall), its free cells
//! joined into connected components by a flood fill through shared edges. A
//! component is a region of the plane; what coexists in it is read by the
//! caller from 1-D studies whose lines cross it ([`Raster::component_at`]).
//!
//! A curve's polyline is drawn into the raster in steps of at most a fifth of a
//! cell, and where two successive cells touch only at a corner the cell beside
//! both is walled too, so that no fill leaks through a diagonal gap. A
//! fold-of-cycles curve that ends on a Hopf curve is joined to the point where
//! it ends there (the Bautin point it meets), closing the few cells between,
//! and a closed curve is closed. The cells are as fine as the narrowest band
//! between curves asks ([`Resolution`]), so that no region is lost between
//! them.

use super::atlas::Atlas;
use super::resolution::Resolution;
use super::walls::walls;
use super::window::Window;

/// The window's cells and the component of each.
#[derive(Debug, Clone, PartialEq)]
pub struct Raster {
    window: Window,
    /// Cells along the first parameter.
    pub columns: usize,
    /// Cells along the second parameter.
    pub rows: usize,
    /// Per cell (row by row from the lowest second), its component, or `None`
    /// where a curve passes.
    pub cells: Vec<Option<usize>>,
    /// The number of components (labels `0..count`).
    pub count: usize,
}

impl Raster {
    /// The raster of `window` in the cells of `resolution` cut by the walls of
    /// `atlas` (its curves, see the `walls` module).
    pub fn new(window: Window, atlas: &Atlas, resolution: &Resolution) -> Self {
        let (columns, rows) = (resolution.columns.max(1), resolution.rows.max(1));
        let mut raster = Self {
            window,
            columns,
            rows,
            cells: vec![Some(usize::MAX); columns * rows],
            count: 0,
        };
        for wall in walls(window, atlas) {
            for (p, q) in wall.segments() {
                raster.wall(p, q);
            }
        }
        raster.fill();
        raster
    }

    /// The cell of a point in unit coordinates, if inside.
    fn cell(&self, u: [f64; 2]) -> Option<(usize, usize)> {
        let (i, j) = (u[0] * self.columns as f64, u[1] * self.rows as f64);
        let inside =
            (0.0..=self.columns as f64).contains(&i) && (0.0..=self.rows as f64).contains(&j);
        inside.then(|| {
            (
                (i as usize).min(self.columns - 1),
                (j as usize).min(self.rows - 1),
            )
        })
    }

    /// Walls every cell the segment `[p, q]` (unit coordinates) passes through.
    fn wall(&mut self, p: [f64; 2], q: [f64; 2]) {
        let cells =
            ((q[0] - p[0]).abs() * self.columns as f64).max((q[1] - p[1]).abs() * self.rows as f64);
        let steps = (5.0 * cells).ceil().max(1.0) as usize;
        let mut last: Option<(usize, usize)> = None;
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            let Some((i, j)) = self.cell([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])])
            else {
                last = None;
                continue;
            };
            if let Some((a, b)) = last {
                if a != i && b != j {
                    self.cells[b * self.columns + i] = None;
                }
            }
            self.cells[j * self.columns + i] = None;
            last = Some((i, j));
        }
    }

    /// Labels the free cells by connected component (through shared edges), in
    /// order of their first cell.
    fn fill(&mut self) {
        let (nc, nr) = (self.columns, self.rows);
        let mut stack = Vec::new();
        for start in 0..self.cells.len() {
            if self.cells[start] != Some(usize::MAX) {
                continue;
            }
            let label = self.count;
            self.count += 1;
            self.cells[start] = Some(label);
            stack.push(start);
            while let Some(k) = stack.pop() {
                let (i, j) = (k % nc, k / nc);
                let neighbours = [
                    (i > 0).then(|| k - 1),
                    (i + 1 < nc).then(|| k + 1),
                    (j > 0).then(|| k - nc),
                    (j + 1 < nr).then(|| k + nc),
                ];
                for n in neighbours.into_iter().flatten() {
                    if self.cells[n] == Some(usize::MAX) {
                        self.cells[n] = Some(label);
                        stack.push(n);
                    }
                }
            }
        }
    }

    /// The component of the cell holding `(first, second)`; `None` outside the
    /// window or on a curve.
    pub fn component_at(&self, first: f64, second: f64) -> Option<usize> {
        let (i, j) = self.cell(self.window.unit(first, second))?;
        self.cells[j * self.columns + i]
    }

    /// Per component, whether it is solid: it holds a 2 x 2 block of its own
    /// cells. A component with none is a sliver, nowhere two cells wide: a
    /// piece of a wedge's tip between curves closer than a cell, cut off by the
    /// walls (a resolved band holds such blocks in any direction, see
    /// [`Resolution`]: three free cells a row that shift by one from row to
    /// row, as across a diagonal band, still overlap in two).
    pub fn solid(&self) -> Vec<bool> {
        let mut solid = vec![false; self.count];
        let at = |i: usize, j: usize| self.cells[j * self.columns + i];
        for j in 1..self.rows {
            for i in 1..self.columns {
                let Some(k) = at(i, j) else { continue };
                if !solid[k]
                    && at(i - 1, j) == Some(k)
                    && at(i, j - 1) == Some(k)
                    && at(i - 1, j - 1) == Some(k)
                {
                    solid[k] = true;
                }
            }
        }
        solid
    }

    /// The point `(first, second)` of the window at unit coordinates `u`.
    pub fn point(&self, u: [f64; 2]) -> (f64, f64) {
        let (a, b) = (self.window.first, self.window.second);
        (a[0] + u[0] * (a[1] - a[0]), b[0] + u[1] * (b[1] - b[0]))
    }

    /// The centre `(first, second)` of cell `(column, row)`.
    pub fn centre(&self, column: usize, row: usize) -> (f64, f64) {
        let (a, b) = (self.window.first, self.window.second);
        (
            a[0] + (column as f64 + 0.5) * (a[1] - a[0]) / self.columns as f64,
            b[0] + (row as f64 + 0.5) * (b[1] - b[0]) / self.rows as f64,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plane::fixtures::{curve, UNIT};

    #[test]
    fn a_diagonal_and_a_circle_cut_the_square_into_four() {
        // The diagonal from corner to corner (the worst case for leaks), and a
        // circle about (0.6, 0.4) of radius 0.25 cut by it.
        let circle: Vec<(f64, f64)> = (0..=64)
            .map(|k| {
                let t = std::f64::consts::TAU * f64::from(k) / 64.0;
                (0.6 + 0.25 * t.cos(), 0.4 + 0.25 * t.sin())
            })
            .collect();
        let atlas = Atlas {
            curves: vec![curve(&[(0.0, 0.0), (1.0, 1.0)]), curve(&circle)],
            codim2: Vec::new(),
            failures: Vec::new(),
        };
        let size = Resolution {
            columns: 97,
            rows: 89,
            narrowest: None,
            unresolved: None,
            unresolved_count: 0,
        };
        let r = Raster::new(UNIT, &atlas, &size);
        assert_eq!(r.count, 4);
        let above = r.component_at(0.1, 0.9).unwrap();
        let below = r.component_at(0.9, 0.05).unwrap();
        let inside_low = r.component_at(0.75, 0.35).unwrap();
        let inside_high = r.component_at(0.45, 0.5).unwrap();
        let mut all = vec![above, below, inside_low, inside_high];
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), 4);
        assert_eq!(r.component_at(0.5, 0.5), None);
    }
}
