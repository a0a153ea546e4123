//! The raster's resolution, chosen so that no region the curves bound is lost
//! between them: a region narrower than a cell has no free cell, and the flood
//! fill would never see it (the band between the two branches of a closed fold
//! curve, say, a few thousandths of the window wide).
//!
//! The width of such a region is measured on the walls ([`super::walls`]) as a
//! *channel*: at each vertex of a wall, the distance to the nearest other wall
//! segment along a chord that is nearly normal to both (a double normal), the
//! wall's own segments counting only beyond three chord lengths along it; a
//! channel is a local maximum of that distance along the wall (the widest
//! point of a band between two near-parallel walls). Where two walls meet (a
//! crossing, a cusp, a fold curve's end on a Hopf curve, the tip of a closed
//! curve) the distance falls to zero monotonically, with no maximum: such a
//! wedge is a region narrower than any cell near its point, but it widens away
//! from it and is resolved there (at its widest, which may be where its walls
//! leave the window). Each channel asks for cells whose extent
//! across it is at most a fifth of its width (a straight band of width `g`
//! holds a whole cell in every row once `w |c| + h |s| <= g / 2`, `(c, s)` the
//! chord's direction, `w x h` the cell), on top of the base raster, within a cap
//! on the cells; a channel the cap cannot resolve is reported.
//!
//! A wedge is resolved where its walls are known best, on the lines the map
//! studied: between each two neighbouring crossings of a seed or check line,
//! the band there (its walls' slopes at the crossings) is a channel too. So
//! every region a line's 1-D study finds holds whole cells where the line
//! crosses it, however near the wedge's point (a band that narrows to a cusp
//! beyond the line, say), and the raster names it there.

use super::atlas::Atlas;
use super::walls::{walls, Wall};
use super::window::Window;

/// A chord counts as a double normal when its direction is within this cosine
/// of the normals of both walls (about 76 degrees from both tangents).
const NORMAL: f64 = 0.25;

/// On its own wall, a chord's ends must lie this many chord lengths apart
/// along the wall (a smooth turn's opposite points are pi/2 chords apart).
const ALONG: f64 = 3.0;

/// A channel's maximum holds over this many vertices each way.
const REACH: usize = 2;

/// The cells across a channel's width, at most: its width over this.
const ACROSS: f64 = 5.0;

/// A narrow band between walls, at its widest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Channel {
    /// Its width, in units of the window's sides (the chord's length in unit
    /// coordinates).
    pub width: f64,
    /// The chord's direction (unit coordinates, unit length).
    pub direction: [f64; 2],
    /// The chord's midpoint, in unit coordinates.
    pub at: [f64; 2],
}

impl Channel {
    /// The cells `[columns, rows]` it asks for.
    fn needs(&self) -> [f64; 2] {
        self.direction.map(|d| ACROSS * d.abs() / self.width)
    }

    /// Whether a raster of `columns x rows` resolves it.
    fn resolved(&self, columns: usize, rows: usize) -> bool {
        let [c, r] = self.needs();
        c <= columns as f64 + 1e-9 && r <= rows as f64 + 1e-9
    }
}

/// The raster chosen for a window's walls.
#[derive(Debug, Clone, PartialEq)]
pub struct Resolution {
    /// Cells along the first parameter.
    pub columns: usize,
    /// Cells along the second parameter.
    pub rows: usize,
    /// The narrowest channel the raster resolves and the base raster did not
    /// (the one that asked for the most cells across it), if any.
    pub narrowest: Option<Channel>,
    /// The narrowest channel the cap on cells leaves unresolved, if any.
    pub unresolved: Option<Channel>,
    /// How many channels the cap leaves unresolved (a band is counted once
    /// on each side it is measured from, and once more where a line crosses
    /// it).
    pub unresolved_count: usize,
}

impl Resolution {
    /// The raster for the walls of `atlas` in `window`: `base` `[columns, rows]` at
    /// least, each axis refined as the channels ask, widest channel first, at
    /// most `max_cells` cells in all: a channel that would take the raster past
    /// the cap is left unresolved, and the narrower ones after it are still
    /// resolved where they fit (a band a millionth of the window wide does not
    /// coarsen the rest).
    pub fn of(window: Window, atlas: &Atlas, base: [usize; 2], max_cells: usize) -> Self {
        let walls = walls(window, atlas);
        let mut channels = channels(&walls, base);
        channels.extend(line_gaps(window, atlas, &walls));
        channels.sort_by(|a, b| b.width.total_cmp(&a.width));
        let cap = max_cells.max(base[0] * base[1]);
        let [mut columns, mut rows] = base;
        for c in &channels {
            let [n, m] = c.needs().map(|n| n.ceil() as usize);
            let (n, m) = (columns.max(n), rows.max(m));
            if n.saturating_mul(m) <= cap {
                (columns, rows) = (n, m);
            }
        }
        let narrowest = |keep: &dyn Fn(&Channel) -> bool| {
            channels
                .iter()
                .filter(|c| keep(c))
                .min_by(|a, b| a.width.total_cmp(&b.width))
                .copied()
        };
        Self {
            columns,
            rows,
            narrowest: narrowest(&|c| c.resolved(columns, rows) && !c.resolved(base[0], base[1])),
            unresolved: narrowest(&|c| !c.resolved(columns, rows)),
            unresolved_count: channels
                .iter()
                .filter(|c| !c.resolved(columns, rows))
                .count(),
        }
    }
}

/// The channels of `walls` narrower than the `base` raster could hold: on
/// each side of each wall, the local maxima of the chords' widths along it.
fn channels(walls: &[Wall], base: [usize; 2]) -> Vec<Channel> {
    // Wider than this, a channel is resolved by the base raster in any direction.
    let reach = ACROSS / base[0].min(base[1]).max(1) as f64;
    let grid = Grid::new(walls, reach);
    let mut channels = Vec::new();
    for (w, wall) in walls.iter().enumerate() {
        let n = wall.points.len();
        let arclength = arclength(wall);
        let chords: Vec<[Option<Channel>; 2]> = (0..n)
            .map(|i| chords(walls, &grid, (w, i), &arclength, reach))
            .collect();
        let neighbour = |i: usize, k: isize| -> Option<usize> {
            let j = i as isize + k;
            match wall.closed {
                true => Some(j.rem_euclid(n as isize) as usize),
                false => usize::try_from(j).ok().filter(|&j| j < n),
            }
        };
        for side in [0, 1] {
            for (i, here) in chords.iter().enumerate() {
                let Some(c) = here[side] else { continue };
                // Past an open wall's end (where a band may be widest, at the
                // window's edge) there is nothing to compare with.
                let end = |j: usize| !wall.closed && (j == 0 || j + 1 == n);
                let widest = (1..=REACH as isize).flat_map(|k| [-k, k]).all(|k| {
                    neighbour(i, k).is_none_or(|j| match chords[j][side] {
                        Some(o) => o.width <= c.width,
                        None => end(j),
                    })
                });
                if widest {
                    channels.push(c);
                }
            }
        }
    }
    channels
}

/// The band between each two neighbouring crossings of each line by the
/// curves of `atlas`, as a channel: a straight band of the crossings' gap `g`
/// along the first parameter and the steeper of its walls' slopes `c`
/// (`d first / d second`, unit coordinates) is `g / sqrt(1 + c^2)` wide across
/// `(1, c) / sqrt(1 + c^2)`, so it asks for `ACROSS / g` columns and
/// `ACROSS |c| / g` rows. `walls` are those of `atlas` (its curves' first).
fn line_gaps(window: Window, atlas: &Atlas, walls: &[Wall]) -> Vec<Channel> {
    // Per line: (unit first, unit second, |slope|) of each crossing.
    type Crossings = Vec<(f64, f64, f64)>;
    let mut lines: Vec<(f64, Crossings)> = Vec::new();
    for (curve, wall) in atlas.curves.iter().zip(walls) {
        for c in &curve.crossings {
            let [x, y] = window.unit(c.first, c.line);
            let Some(slope) = slope_at(&wall.points, [x, y]) else {
                continue;
            };
            match lines.iter_mut().find(|(line, _)| *line == c.line) {
                Some((_, xs)) => xs.push((x, y, slope)),
                None => lines.push((c.line, vec![(x, y, slope)])),
            }
        }
    }
    let mut gaps = Vec::new();
    for (_, mut xs) in lines {
        xs.sort_by(|a, b| a.0.total_cmp(&b.0));
        for pair in xs.windows(2) {
            let ((x0, y, c0), (x1, _, c1)) = (pair[0], pair[1]);
            let g = x1 - x0;
            if g <= 0.0 {
                continue;
            }
            let c = c0.max(c1);
            let norm = c.hypot(1.0);
            gaps.push(Channel {
                width: g / norm,
                direction: [1.0 / norm, c / norm],
                at: [0.5 * (x0 + x1), y],
            });
        }
    }
    gaps
}

/// `|d first / d second|` of the segment of `path` through `p` (the one
/// nearest it that spans its second parameter), `None` where that segment is
/// level (the line touches the curve at a turn there).
fn slope_at(path: &[[f64; 2]], p: [f64; 2]) -> Option<f64> {
    let spans = |a: &[f64; 2], b: &[f64; 2]| (a[1] - p[1]) * (b[1] - p[1]) <= 0.0;
    let distance = |a: &[f64; 2], b: &[f64; 2]| {
        let t = if a[1] == b[1] {
            0.5
        } else {
            (p[1] - a[1]) / (b[1] - a[1])
        };
        (a[0] + t * (b[0] - a[0]) - p[0]).abs()
    };
    let (a, b) = path
        .windows(2)
        .map(|w| (w[0], w[1]))
        .filter(|(a, b)| spans(a, b))
        .min_by(|(a, b), (c, d)| distance(a, b).total_cmp(&distance(c, d)))?;
    let dy = b[1] - a[1];
    (dy != 0.0).then(|| ((b[0] - a[0]) / dy).abs())
}

/// The cumulative length of `wall` at each vertex, and its whole length.
fn arclength(wall: &Wall) -> (Vec<f64>, f64) {
    let mut s = vec![0.0];
    for (p, q) in wall.segments() {
        let last = s[s.len() - 1];
        s.push(last + (q[0] - p[0]).hypot(q[1] - p[1]));
    }
    let total = s[s.len() - 1];
    s.truncate(wall.points.len().max(1));
    (s, total)
}

/// The shortest double normal from vertex `i` of wall `w` within `reach`, on
/// each side of the wall (left of its direction, then right).
fn chords(
    walls: &[Wall],
    grid: &Grid,
    (w, i): (usize, usize),
    (s, total): &(Vec<f64>, f64),
    reach: f64,
) -> [Option<Channel>; 2] {
    let wall = &walls[w];
    let n = wall.points.len();
    let p = wall.points[i];
    let ends = match (i.checked_sub(1), i + 1 < n, wall.closed) {
        (Some(b), true, _) => Some((b, i + 1)),
        (None, true, true) => Some((n - 1, i + 1)),
        (Some(b), false, true) => Some((b, 0)),
        _ => None,
    };
    let Some(tangent) = ends.and_then(|(b, a)| unit(sub(wall.points[a], wall.points[b]))) else {
        return [None, None];
    };
    let mut best: [Option<Channel>; 2] = [None, None];
    for segment in grid.near(p) {
        let &Segment {
            wall: v,
            index: k,
            from: a,
            to: b,
        } = segment;
        let along = sub(b, a);
        let length = along[0].hypot(along[1]);
        if length == 0.0 {
            continue;
        }
        let t = (dot(sub(p, a), along) / (length * length)).clamp(0.0, 1.0);
        let chord = sub([a[0] + t * along[0], a[1] + t * along[1]], p);
        let width = chord[0].hypot(chord[1]);
        let side = usize::from(tangent[0] * chord[1] - tangent[1] * chord[0] < 0.0);
        if width == 0.0 || width >= reach || best[side].is_some_and(|c| c.width <= width) {
            continue;
        }
        let direction = [chord[0] / width, chord[1] / width];
        let normal = |d: [f64; 2]| dot(direction, d).abs() <= NORMAL;
        if !normal(tangent) || !normal([along[0] / length, along[1] / length]) {
            continue;
        }
        if v == w {
            let apart = (s[k] + t * length - s[i]).abs();
            let apart = if wall.closed {
                apart.min(total - apart)
            } else {
                apart
            };
            if apart < ALONG * width {
                continue;
            }
        }
        best[side] = Some(Channel {
            width,
            direction,
            at: [p[0] + 0.5 * chord[0], p[1] + 0.5 * chord[1]],
        });
    }
    best
}

/// A wall segment: its wall, its index along the wall, its ends.
struct Segment {
    wall: usize,
    index: usize,
    from: [f64; 2],
    to: [f64; 2],
}

/// The walls' segments in square buckets of side `reach`, so that a vertex's
/// chords within `reach` are looked for only among the nine buckets about it.
struct Grid {
    side: f64,
    count: usize,
    segments: Vec<Segment>,
    buckets: Vec<Vec<usize>>,
}

impl Grid {
    fn new(walls: &[Wall], reach: f64) -> Self {
        // Buckets no smaller than `reach` (at most 1024 across the unit
        // square), and a margin for walls on (or just past) its edges.
        let across = ((1.0 / reach) as usize).clamp(1, 1024);
        let count = across + 3;
        let mut grid = Self {
            side: 1.0 / across as f64,
            count,
            segments: Vec::new(),
            buckets: vec![Vec::new(); count * count],
        };
        for (w, wall) in walls.iter().enumerate() {
            for (k, (a, b)) in wall.segments().enumerate() {
                let [i0, j0] = grid.bucket([a[0].min(b[0]), a[1].min(b[1])]);
                let [i1, j1] = grid.bucket([a[0].max(b[0]), a[1].max(b[1])]);
                for j in j0..=j1 {
                    for i in i0..=i1 {
                        grid.buckets[j * count + i].push(grid.segments.len());
                    }
                }
                grid.segments.push(Segment {
                    wall: w,
                    index: k,
                    from: a,
                    to: b,
                });
            }
        }
        grid
    }

    /// The bucket of a point, clamped to the grid (one bucket of margin
    /// below the square).
    fn bucket(&self, p: [f64; 2]) -> [usize; 2] {
        p.map(|x| ((x / self.side + 1.0).max(0.0) as usize).min(self.count - 1))
    }

    /// The segments in the buckets about `p`.
    fn near(&self, p: [f64; 2]) -> impl Iterator<Item = &Segment> {
        let [i, j] = self.bucket(p);
        let rows = j.saturating_sub(1)..=(j + 1).min(self.count - 1);
        rows.flat_map(move |j| {
            let columns = i.saturating_sub(1)..=(i + 1).min(self.count - 1);
            columns.flat_map(move |i| self.buckets[j * self.count + i].iter())
        })
        .map(|&k| &self.segments[k])
    }
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn unit(a: [f64; 2]) -> Option<[f64; 2]> {
    let n = a[0].hypot(a[1]);
    (n > 0.0).then(|| [a[0] / n, a[1] / n])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plane::fixtures::{open_curve, UNIT};
    use crate::plane::Raster;

    /// A vertical curve at `x` across the unit square, crossing the line 0.5.
    fn vertical(x: f64) -> crate::plane::Boundary {
        let points: Vec<(f64, f64)> = (0..=10).map(|k| (x, f64::from(k) / 10.0)).collect();
        open_curve(&points, &[0.5])
    }

    fn atlas(curves: Vec<crate::plane::Boundary>) -> Atlas {
        Atlas {
            curves,
            codim2: Vec::new(),
            failures: Vec::new(),
        }
    }

    #[test]
    fn a_band_narrower_than_a_cell_refines_the_columns_until_it_holds_whole_cells() {
        let a = atlas(vec![vertical(0.5), vertical(0.503)]);
        let r = Resolution::of(UNIT, &a, [100, 100], 10_000_000);
        // Five cells across its width 0.003; nothing asks for more rows.
        assert!(r.columns >= 1666 && r.columns <= 1668, "{r:?}");
        assert_eq!(r.rows, 100);
        let narrowest = r.narrowest.expect("the band set the resolution");
        assert!((narrowest.width - 0.003).abs() < 1e-9, "{narrowest:?}");
        assert_eq!(r.unresolved, None);
        // The band is a solid region of the raster, apart from both sides.
        let raster = Raster::new(UNIT, &a, &r);
        let band = raster.component_at(0.5015, 0.3).expect("a free cell");
        assert_ne!(raster.component_at(0.4, 0.3), Some(band));
        assert_ne!(raster.component_at(0.6, 0.3), Some(band));
        assert!(raster.solid()[band]);
        // On the base raster there is no such region.
        let base = Resolution {
            columns: 100,
            rows: 100,
            ..r
        };
        let coarse = Raster::new(UNIT, &a, &base);
        assert_eq!(coarse.count, 2);
    }

    #[test]
    fn a_diagonal_band_is_a_solid_region() {
        // Two parallel curves at 45 degrees, 0.003 apart across: each axis is
        // refined for its own component of the width, and the free cells of
        // a row shift by one from row to row.
        let shift = 0.003 * std::f64::consts::SQRT_2;
        let diagonal = |dx: f64| {
            let points: Vec<(f64, f64)> = (0..=20)
                .map(|k| {
                    let t = f64::from(k) / 20.0;
                    (t * (1.0 - shift) + dx, t)
                })
                .collect();
            open_curve(&points, &[0.5])
        };
        let a = atlas(vec![diagonal(0.0), diagonal(shift)]);
        let r = Resolution::of(UNIT, &a, [100, 100], 20_000_000);
        assert_eq!(r.unresolved, None, "{r:?}");
        let raster = Raster::new(UNIT, &a, &r);
        let middle = 0.5 * (1.0 - shift) + 0.5 * shift;
        let band = raster.component_at(middle, 0.5).expect("a free cell");
        assert_ne!(raster.component_at(0.2, 0.8), Some(band));
        assert_ne!(raster.component_at(0.8, 0.2), Some(band));
        assert!(raster.solid()[band]);
    }

    #[test]
    fn a_band_past_the_cap_is_reported_and_leaves_the_wider_one_resolved() {
        let a = atlas(vec![vertical(0.5), vertical(0.503), vertical(0.503_001)]);
        let r = Resolution::of(UNIT, &a, [100, 100], 1_000_000);
        assert!(
            r.columns >= 1666 && r.columns * r.rows <= 1_000_000,
            "{r:?}"
        );
        let unresolved = r.unresolved.expect("the 1e-6 band");
        assert!((unresolved.width - 1e-6).abs() < 1e-9, "{unresolved:?}");
        assert!(r.unresolved_count >= 1);
        assert!((r.narrowest.unwrap().width - 0.003).abs() < 1e-9);
    }

    #[test]
    fn a_wedge_is_resolved_where_a_line_crosses_it() {
        // Two curves from one point at the bottom edge, 0.004 apart at the
        // line 0.5 and 0.008 at the top edge: no double normal has a maximum
        // inside, and the line's gap sets the columns.
        let side = |s: f64| -> crate::plane::Boundary {
            let points: Vec<(f64, f64)> = (0..=20)
                .map(|k| {
                    let y = f64::from(k) / 20.0;
                    (0.5 + s * 0.004 * y, y)
                })
                .collect();
            open_curve(&points, &[0.5])
        };
        let a = atlas(vec![side(-1.0), side(1.0)]);
        let r = Resolution::of(UNIT, &a, [100, 100], 10_000_000);
        assert!(r.columns >= 1250, "{r:?}");
        let raster = Raster::new(UNIT, &a, &r);
        let wedge = raster
            .component_at(0.5, 0.5)
            .expect("a free cell on the line");
        assert_eq!(raster.component_at(0.5, 0.9), Some(wedge));
        assert!(raster.solid()[wedge]);
    }
}
