//! The rows of a region map's tables: the traced curves point by point, their
//! codimension-two points, the seed lines' 1-D regions, and the regions of the
//! plane (`crate::kinds::region_map` names the tables and their columns,
//! documented in `results/README.md`).

use continuation::plane::{BoundaryPoint, Measure};

use super::{int, key, region_cells, structure_cells, text, Cell};
use crate::study::region_map::RegionMapStudy;
use crate::tasks::Task;

/// `x, y, frequency` of a curve point.
fn place(p: &BoundaryPoint) -> [Cell; 3] {
    [
        Cell::Float(p.first),
        Cell::Float(p.second),
        Cell::Float(p.omega),
    ]
}

fn optional(v: Option<f64>) -> Cell {
    v.map_or(Cell::Empty, Cell::Float)
}

/// The rows of `curves.csv`.
pub fn curves(t: &Task, m: &RegionMapStudy) -> Vec<Vec<Cell>> {
    m.atlas
        .curves
        .iter()
        .flat_map(|c| {
            c.points.iter().enumerate().map(move |(i, p)| {
                let mut row = key(t);
                row.extend([int(c.id), text(c.kind.name()), int(i)]);
                row.extend(place(p));
                let values = match p.measure {
                    Measure::Hopf { l1, zero_hopf } => [l1, zero_hopf, None, None, None],
                    Measure::CycleFold { amplitude, cusp } => {
                        [None, None, Some(amplitude), cusp, None]
                    }
                    Measure::Torus { angle, .. } => [None, None, None, None, Some(angle)],
                    Measure::PeriodDoubling => [None; 5],
                };
                row.extend(values.map(optional));
                row.extend([Cell::Float(p.turning[0]), Cell::Float(p.turning[1])]);
                row.push(c.harmonics.map_or(Cell::Empty, int));
                row
            })
        })
        .collect()
}

/// The rows of `codim2_points.csv`.
pub fn codim2_points(t: &Task, m: &RegionMapStudy) -> Vec<Vec<Cell>> {
    m.atlas
        .codim2
        .iter()
        .map(|c| {
            let mut row = key(t);
            row.push(text(c.kind.name()));
            row.extend(place(&c.point));
            row.push(Cell::Float(c.coefficient));
            let ids: Vec<String> = c.curves.iter().map(usize::to_string).collect();
            row.push(Cell::Text(ids.join(";")));
            row
        })
        .collect()
}

/// The rows of `crossings.csv`.
pub fn crossings(t: &Task, m: &RegionMapStudy) -> Vec<Vec<Cell>> {
    let mut rows: Vec<(f64, f64, Vec<Cell>)> = m
        .atlas
        .curves
        .iter()
        .flat_map(|c| {
            c.crossings.iter().map(move |x| {
                let mut row = key(t);
                row.extend([int(c.id), text(c.kind.name())]);
                row.extend([Cell::Float(x.line), Cell::Float(x.first)]);
                (x.line, x.first, row)
            })
        })
        .collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    rows.into_iter().map(|r| r.2).collect()
}

/// The rows of `region_lines.csv`.
pub fn region_lines(t: &Task, m: &RegionMapStudy) -> Vec<Vec<Cell>> {
    m.lines
        .iter()
        .flat_map(|l| {
            l.regions.iter().enumerate().map(move |(i, r)| {
                let mut row = key(t);
                row.push(Cell::Float(l.second));
                row.extend(region_cells(i, r));
                row
            })
        })
        .collect()
}

/// The rows of `plane_regions.csv`.
pub fn plane_regions(t: &Task, m: &RegionMapStudy) -> Vec<Vec<Cell>> {
    m.regions
        .iter()
        .map(|r| {
            let mut row = key(t);
            row.extend([int(r.id), text(&r.name)]);
            row.extend(structure_cells(r.structure));
            row.extend([
                int(r.cells),
                Cell::Float(r.at.0),
                Cell::Float(r.at.1),
                Cell::Bool(r.conflicting),
            ]);
            row
        })
        .collect()
}
