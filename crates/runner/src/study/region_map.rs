//! One task of a region-map job (issue 11): the 1-D studies of the seed lines
//! (the branch job's study along the map's first parameter, at values of the
//! second given by `continuation::plane::Window::seed_lines`), every boundary
//! curve through their Hopf points and cycle folds traced over the window
//! (`continuation::plane`), and the named regions of the plane: the components
//! of the window cut by the curves, in cells as fine as the narrowest band
//! between curves asks (`continuation::plane::Resolution`), each with the
//! structure of the 1-D regions of the lines that cross it (the seed lines, the
//! check lines, and one more line through each region none of them crosses).

use continuation::plane::{
    trace_boundaries, Atlas, AtlasSettings, Plane, Raster, Resolution, SeedLine, TraceSettings,
    Window,
};
use joint_model::family::{Coordinates, JointFamily2, Parameter};
use joint_model::{FixedPoint, NormalizedParams};
use rayon::prelude::*;

use super::branches::{self, BranchStudy};
use super::listener::{Listener, Prefixed};
use super::{settings, Failure};
use crate::job::resolved::{Continuation, RegionMap};
use crate::regions::{self, Region, Structure};

/// The 1-D study of one line (a seed, check or extra line).
#[derive(Debug, Clone, PartialEq)]
pub struct LineStudy {
    /// The value of the second parameter.
    pub second: f64,
    /// The branches.
    pub study: BranchStudy,
    /// Its regions along the first parameter.
    pub regions: Vec<Region>,
}

/// One region of the plane: a connected component of the window between curves.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneRegion {
    /// 1-based id, the raster's component number plus one (slivers left out).
    pub id: usize,
    /// What coexists there: the structure most of the lines' cells in it
    /// have (`None` when no line crosses it).
    pub structure: Option<Structure>,
    /// The names of the 1-D regions it holds (`II/V` where one region of the
    /// plane is two of a line), or a neutral label.
    pub name: String,
    /// Its cells in the raster.
    pub cells: usize,
    /// The centre `(first, second)` of one of its cells nearest its centroid.
    pub at: (f64, f64),
    /// Whether the lines crossing it disagree on its structure (a sign of a
    /// curve the seeds did not find, or of cycles a line's study missed).
    pub conflicting: bool,
}

/// Everything computed for one task of a region-map job.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionMapStudy {
    /// The line studies: the seed lines in increasing second parameter, the
    /// check lines in their order, then one line through each region none of
    /// them crossed, in region order.
    pub lines: Vec<LineStudy>,
    /// The traced curves and their codimension-two points.
    pub atlas: Atlas,
    /// The raster's cells, and the narrowest band between curves that set
    /// them (or that the cap on cells left unresolved).
    pub resolution: Resolution,
    /// The window cut by the curves.
    pub raster: Raster,
    /// The regions of the plane.
    pub regions: Vec<PlaneRegion>,
    /// What did not complete.
    pub failures: Vec<Failure>,
}

/// Runs one map: the seed and check lines in parallel on the current rayon
/// pool, then the curves from their special points, then the regions.
pub fn run(
    params: NormalizedParams,
    m: &RegionMap,
    c: &Continuation,
    stage: &dyn Listener,
) -> RegionMapStudy {
    let [first, second] = m.plane;
    let window = Window {
        first: m.x_range,
        second: m.y_range,
    };
    let line_continuation = Continuation {
        parameter: first,
        range: m.x_range,
        start: m.x_range[0],
        ..c.clone()
    };
    let mut failures = Vec::new();
    let study_line = |value: f64| {
        let heard = Prefixed::new(stage, format!("line {second} = {value}: "));
        let at = second.set(params, value);
        let start = first.set(at, m.x_range[0]);
        let study = FixedPoint::solve(&start)
            .map_err(|e| {
                Failure::new(
                    "equilibria",
                    format!("no fixed point at {first} = {}: {e}", m.x_range[0]),
                )
            })
            .and_then(|x0| branches::run(at, &x0, &line_continuation, &heard));
        (value, study)
    };
    let mut values = window.seed_lines(m.seed_lines);
    for &line in &m.check_lines {
        if !values.contains(&line) {
            values.push(line);
        }
    }
    let studies: Vec<_> = values.into_par_iter().map(&study_line).collect();
    let mut lines = line_studies(studies, second, m.x_range, &mut failures);
    // The check lines seed curves too, after the seed lines: a point of theirs
    // on no curve traced from a seed line (a closed curve between two seed
    // lines, say) starts one.
    let seeds: Vec<SeedLine> = lines
        .iter()
        .map(|l| {
            let cycles = l.study.cycles.iter().map(|c| (c.harmonics, &c.branch));
            SeedLine::from_branches(l.second, &l.study.equilibrium, cycles)
        })
        .collect();
    let equilibria = JointFamily2 {
        base: params,
        first,
        second,
        coordinates: Coordinates::Absolute,
    };
    let cycles = JointFamily2 {
        coordinates: Coordinates::Relative,
        ..equilibria
    };
    let plane = Plane {
        equilibria: &equilibria,
        cycles: &cycles,
    };
    let atlas_settings = AtlasSettings {
        trace: TraceSettings {
            arclength: settings::arclength(&m.steps),
            max_points: m.steps.max_points,
            lambda_tolerance: c.lambda_tolerance,
            scale: params.ro,
            ..TraceSettings::default()
        },
        check_lines: m.check_lines.clone(),
        ..AtlasSettings::default()
    };
    stage.stage("curves");
    let atlas = trace_boundaries(plane, window, &seeds, &atlas_settings);
    failures.extend(atlas.failures.iter().map(|f| {
        Failure::new(
            format!("{} curve from ({}, {})", f.kind.name(), f.seed.0, f.seed.1),
            f.error.to_string(),
        )
    }));
    stage.stage("regions");
    let resolution = Resolution::of(window, &atlas, m.raster, m.max_cells);
    let raster = Raster::new(window, &atlas, &resolution);
    let mut regions = plane_regions(&raster, &lines);
    // A line through each region no line crossed, at the second parameter of
    // its cell nearest its centroid, to give it its structure.
    let unseen: Vec<f64> = regions
        .iter()
        .filter(|r| r.structure.is_none())
        .map(|r| r.at.1)
        .collect();
    if !unseen.is_empty() {
        stage.stage("lines through unseen regions");
        let studies: Vec<_> = unseen.into_par_iter().map(&study_line).collect();
        lines.extend(line_studies(studies, second, m.x_range, &mut failures));
        regions = plane_regions(&raster, &lines);
    }
    RegionMapStudy {
        lines,
        atlas,
        resolution,
        raster,
        regions,
        failures,
    }
}

/// The line studies that completed, with their 1-D regions over `range`; the
/// failures of all of them (each named by its line) go into `failures`.
fn line_studies(
    studies: Vec<(f64, Result<BranchStudy, Failure>)>,
    second: Parameter,
    range: [f64; 2],
    failures: &mut Vec<Failure>,
) -> Vec<LineStudy> {
    let mut lines = Vec::new();
    for (value, study) in studies {
        let named =
            |f: &Failure| Failure::new(format!("line {second} = {value}: {}", f.stage), &f.message);
        match study {
            Ok(study) => {
                failures.extend(study.failures.iter().map(named));
                lines.push(LineStudy {
                    second: value,
                    regions: regions::regions(&study, range),
                    study,
                });
            }
            Err(f) => failures.push(named(&f)),
        }
    }
    lines
}

/// The regions of the plane: each component of `raster` with the structures and
/// names of the lines' regions whose cells lie in it.
fn plane_regions(raster: &Raster, lines: &[LineStudy]) -> Vec<PlaneRegion> {
    // Per component, each (structure, name) seen with the number of its cells.
    let mut seen: Vec<Vec<(Structure, String, usize)>> = vec![Vec::new(); raster.count];
    for line in lines {
        for region in &line.regions {
            for column in 0..raster.columns {
                let (first, _) = raster.centre(column, 0);
                if first <= region.start || first >= region.end {
                    continue;
                }
                if let Some(k) = raster.component_at(first, line.second) {
                    let same = |s: &&mut (Structure, String, usize)| {
                        s.0 == region.structure && s.1 == region.name
                    };
                    match seen[k].iter_mut().find(same) {
                        Some(entry) => entry.2 += 1,
                        None => seen[k].push((region.structure, region.name.clone(), 1)),
                    }
                }
            }
        }
    }
    // Components no line crosses are left out when they are slivers (no 2 x 2
    // block of cells: a piece of a wedge's tip, see `Raster::solid`).
    let solid = raster.solid();
    // Per component, its cells.
    let mut cells: Vec<Vec<(usize, usize)>> = vec![Vec::new(); raster.count];
    for (index, cell) in raster.cells.iter().enumerate() {
        if let Some(k) = *cell {
            cells[k].push((index % raster.columns, index / raster.columns));
        }
    }
    (0..raster.count)
        .filter_map(|k| {
            let cells = &cells[k];
            let (ci, cj) = cells
                .iter()
                .fold((0.0, 0.0), |(a, b), &(i, j)| (a + i as f64, b + j as f64));
            let n = cells.len() as f64;
            let nearest = cells
                .iter()
                .min_by(|p, q| {
                    let d = |&&(i, j): &&(usize, usize)| {
                        (i as f64 - ci / n).powi(2) + (j as f64 - cj / n).powi(2)
                    };
                    d(p).total_cmp(&d(q))
                })
                .map_or((0.0, 0.0), |&(i, j)| raster.centre(i, j));
            if seen[k].is_empty() && !solid[k] {
                return None;
            }
            // The structure most of the lines' cells in it have (a line that misses
            // cycles no Hopf point gives birth to reads fewer of them).
            let mut votes: Vec<(Structure, usize)> = Vec::new();
            for (structure, _, n) in &seen[k] {
                match votes.iter_mut().find(|v| v.0 == *structure) {
                    Some(v) => v.1 += n,
                    None => votes.push((*structure, *n)),
                }
            }
            let structure = votes.iter().max_by_key(|v| v.1).map(|v| v.0);
            let conflicting = votes.len() > 1;
            let mut names: Vec<&str> = seen[k]
                .iter()
                .filter(|s| Some(s.0) == structure && !s.1.starts_with('R'))
                .map(|s| s.1.as_str())
                .collect();
            names.sort_by_key(|n| roman(n));
            names.dedup();
            let name = if names.is_empty() {
                neutral(structure)
            } else {
                names.join("/")
            };
            Some(PlaneRegion {
                id: k + 1,
                structure,
                name,
                cells: cells.len(),
                at: nearest,
                conflicting,
            })
        })
        .collect()
}

/// The order of a paper region name (I-VI).
fn roman(name: &str) -> usize {
    ["I", "II", "III", "IV", "V", "VI"]
        .iter()
        .position(|r| *r == name)
        .unwrap_or(usize::MAX)
}

/// A neutral label of a structure: `S` or `U` for the fixed point, then the
/// stable and unstable cycle counts (`S1+1`), or `?` when no line crossed it.
fn neutral(structure: Option<Structure>) -> String {
    match structure {
        Some(s) => format!(
            "{}{}+{}",
            match s.fixed_point_stable {
                Some(true) => "S",
                Some(false) => "U",
                None => "-",
            },
            s.stable_cycles,
            s.unstable_cycles
        ),
        None => "?".into(),
    }
}
