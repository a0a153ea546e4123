//! The checks of `kind = "region_map"` (called by its study,
//! `crate::kinds::region_map`): `[region_map]` (the plane, its window, seed and
//! check lines, raster and its cap, search, curve steps), the `[continuation]` of its seed
//! lines (whose parameter and range the plane sets; the cycle search on by
//! default), and a sweep that leaves the plane alone.

use joint_model::family::Parameter;

use super::{at_least_one, given, parameter_value, Checker, GRID_LIMIT};
use crate::job::error::JobError;
use crate::job::resolved::{Continuation, RegionMap};
use crate::job::schema::{JobFile, RegionMapFile, SweepFile};

/// Most seed lines of one map (each is a full 1-D study).
const SEED_LIMIT: usize = 100;

/// The largest cap on a map's raster (about 40 bytes a cell at its fill: 4 GB;
/// a base raster of the largest `GRID_LIMIT` sides is that many cells).
const CELL_LIMIT: usize = 100_000_000;

impl Checker<'_> {
    /// `[region_map]` of a region-map job, and its seed lines' continuation.
    pub(crate) fn region_map(&self, file: &JobFile) -> Result<(RegionMap, Continuation), JobError> {
        let default = RegionMapFile::default();
        let r = file.region_map.as_ref().map_or(&default, |r| r.get_ref());
        let plane = self.plane(r)?;
        let reference = plane == [Parameter::Xc, Parameter::Yc];
        let range = |field, key: &str, index: usize, default: [f64; 2]| {
            let p = plane[index];
            match (given(field), reference) {
                (None, false) => Err(JobError::file(
                    self.path,
                    format!("[region_map]: `{key}` is needed for the plane's {p} (only (xc, yc) has a default window)"),
                )),
                _ => self.range(field, &format!("region_map.{key}"), default, |v| {
                    parameter_value(p, v)
                }),
            }
        };
        let x_range = range(&r.x_range, "x_range", 0, RegionMap::XC_YC.0)?;
        let y_range = range(&r.y_range, "y_range", 1, RegionMap::XC_YC.1)?;
        let seed_lines = self.value(
            &r.seed_lines,
            "region_map.seed_lines",
            RegionMap::SEED_LINES,
            |n| {
                at_least_one(n)?;
                if n > SEED_LIMIT {
                    return Err(format!("must be at most {SEED_LIMIT}, got {n}"));
                }
                Ok(())
            },
        )?;
        let mut check_lines = Vec::new();
        for v in given(&r.check_lines).map_or(&[][..], |l| l.get_ref()) {
            let value = *v.get_ref();
            if !(value > y_range[0] && value < y_range[1]) {
                return Err(self.error(
                    v.span(),
                    "region_map.check_lines",
                    format!(
                        "must lie inside y_range [{}, {}], got {value}",
                        y_range[0], y_range[1]
                    ),
                ));
            }
            check_lines.push(value);
        }
        let raster = match given(&r.raster) {
            None => RegionMap::RASTER,
            Some(list) => {
                let cells: Vec<usize> = list.get_ref().iter().map(|c| *c.get_ref()).collect();
                match cells[..] {
                    [c, rows]
                        if (2..=GRID_LIMIT).contains(&c) && (2..=GRID_LIMIT).contains(&rows) =>
                    {
                        [c, rows]
                    }
                    _ => {
                        return Err(self.error(
                            list.span(),
                            "region_map.raster",
                            format!("must be [columns, rows], each from 2 to {GRID_LIMIT}"),
                        ))
                    }
                }
            }
        };
        let max_cells = self.value(
            &r.max_cells,
            "region_map.max_cells",
            // Never below the base raster's own cells.
            RegionMap::MAX_CELLS.max(raster[0] * raster[1]),
            |n| {
                let (least, most) = (raster[0] * raster[1], CELL_LIMIT);
                if !(least..=most).contains(&n) {
                    return Err(format!(
                        "must be from the raster's {least} cells to {most}, got {n}"
                    ));
                }
                Ok(())
            },
        )?;
        let steps = self.steps(&r.steps, "region_map.steps", RegionMap::steps())?;
        let c = file.continuation.as_ref().map(|c| c.get_ref());
        let given_c = c.cloned().unwrap_or_default();
        let set_by_plane = [
            ("parameter", given(&given_c.parameter).map(|f| f.span())),
            ("range", given(&given_c.range).map(|f| f.span())),
            ("start", given(&given_c.start).map(|f| f.span())),
        ];
        if let Some((key, Some(span))) = set_by_plane.into_iter().find(|(_, s)| s.is_some()) {
            return Err(self.error(
                span,
                &format!("continuation.{key}"),
                "a region map's seed lines run along its first parameter over x_range: [region_map] sets it",
            ));
        }
        if let Some(list) = &given_c.fold_start {
            return Err(self.error(
                list.span(),
                "continuation.fold_start",
                "a region map starts no branch from a given fold: its seed lines cross the whole plane",
            ));
        }
        let search = self.value(&r.search, "region_map.search", true, |_| Ok(()))?;
        if let (false, Some(s)) = (search, &given_c.search) {
            return Err(self.error(
                s.span(),
                "continuation.search",
                "the seed lines search for cycles only with region_map.search = true",
            ));
        }
        let mut resolved = self.continuation(&given_c)?;
        if search {
            resolved.search.get_or_insert_with(Default::default);
        }
        let continuation = Continuation {
            parameter: plane[0],
            range: x_range,
            start: x_range[0],
            ..resolved
        };
        Ok((
            RegionMap {
                plane,
                x_range,
                y_range,
                seed_lines,
                check_lines,
                raster,
                max_cells,
                search,
                steps,
            },
            continuation,
        ))
    }

    /// The two parameters of the plane, distinct continuation parameters.
    fn plane(&self, r: &RegionMapFile) -> Result<[Parameter; 2], JobError> {
        let Some(list) = given(&r.plane) else {
            return Ok([Parameter::Xc, Parameter::Yc]);
        };
        let names: Vec<Parameter> = list.get_ref().iter().map(|p| *p.get_ref()).collect();
        let plane = match names[..] {
            [a, b] if a != b => [a, b],
            _ => {
                return Err(self.error(
                    list.span(),
                    "region_map.plane",
                    "must be two different parameters, e.g. [\"xc\", \"yc\"]",
                ))
            }
        };
        if let Some(p) = list
            .get_ref()
            .iter()
            .find(|p| matches!(p.get_ref(), Parameter::Eps | Parameter::Omega))
        {
            return Err(self.error(
                p.span(),
                "region_map.plane",
                "eps and omega are forcing parameters; a region map is of the autonomous joint",
            ));
        }
        Ok(plane)
    }

    /// Refuses a sweep of the plane's second parameter (its first is the seed
    /// lines' continuation parameter, refused with the other sweeps).
    pub(super) fn region_sweep(&self, file: &SweepFile, m: &RegionMap) -> Result<(), JobError> {
        match file.entries().into_iter().find(|(p, _)| *p == m.plane[1]) {
            Some((p, list)) => Err(self.error(
                list.span(),
                &format!("sweep.{p}"),
                "cannot be swept: it is a coordinate of the region map's plane",
            )),
            None => Ok(()),
        }
    }
}
