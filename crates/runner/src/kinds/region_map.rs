//! `kind = "region_map"`: the boundary curves of a window of two parameters and
//! the named regions between them (issue 11; the numerics in
//! `continuation::plane`, the task in [`crate::study::region_map`]). Its tables
//! are its own: `curves`, `codim2_points`, `crossings`, `region_lines`,
//! `plane_regions`, their columns named after the plane's two parameters.

use continuation::plane::Channel;
use serde::Serialize;

use super::{Outcome, Record, Section, Settings, Study};
use crate::figures::TaskFigures;
use crate::job::resolve::Checker;
use crate::job::resolved::{Job, Model, TableName};
use crate::job::schema::JobFile;
use crate::job::JobError;
use crate::study::listener::Listener;
use crate::study::region_map::{self, RegionMapStudy};
use crate::study::Failure;
use crate::tables::{self, region_map as rows, Cell};
use crate::tasks::Task;

/// The study of a region-map job.
pub struct RegionMap;

/// The traced curves point by point.
pub const CURVES: TableName = TableName::new("curves");
/// The codimension-two points on the curves.
pub const CODIM2_POINTS: TableName = TableName::new("codim2_points");
/// Where the curves cross the seed and check lines.
pub const CROSSINGS: TableName = TableName::new("crossings");
/// The seed lines' 1-D regions.
pub const REGION_LINES: TableName = TableName::new("region_lines");
/// The regions of the plane.
pub const PLANE_REGIONS: TableName = TableName::new("plane_regions");

const TABLES: [TableName; 5] = [
    CURVES,
    CODIM2_POINTS,
    CROSSINGS,
    REGION_LINES,
    PLANE_REGIONS,
];

impl Study for RegionMap {
    fn sections(&self) -> &'static [Section] {
        &[Section::Continuation, Section::RegionMap]
    }

    fn settings(&self, checker: &Checker, file: &JobFile, _: &Model) -> Result<Settings, JobError> {
        let (region_map, continuation) = checker.region_map(file)?;
        Ok(Settings {
            continuation: Some(continuation),
            region_map: Some(region_map),
            ..Settings::default()
        })
    }

    fn tables(&self) -> &'static [TableName] {
        &TABLES
    }

    fn columns(&self, job: &Job, table: TableName) -> Vec<String> {
        let [x, y] = job
            .region_map
            .as_ref()
            .map_or(["first", "second"], |m| m.plane.map(|p| p.name()));
        let columns: Vec<&str> = match table {
            CURVES => vec![
                "curve",
                "kind",
                "point",
                x,
                y,
                "frequency",
                "l1",
                "zero_hopf",
                "amplitude",
                "cusp",
                "angle",
                "tangent_x",
                "tangent_y",
                "harmonics",
            ],
            CODIM2_POINTS => vec!["kind", x, y, "frequency", "coefficient", "curves"],
            CROSSINGS => vec!["curve", "kind", y, x],
            REGION_LINES => {
                let mut c = vec![y.to_string()];
                c.extend(tables::regions_columns());
                return c;
            }
            PLANE_REGIONS => vec![
                "region",
                "name",
                "fixed_point",
                "stable_cycles",
                "unstable_cycles",
                "cells",
                x,
                y,
                "conflicting",
            ],
            _ => return tables::columns(job, table),
        };
        columns.into_iter().map(String::from).collect()
    }

    fn run(&self, job: &Job, task: &Task, observer: &dyn Listener) -> Box<dyn Outcome> {
        let (Some(m), Some(c)) = (&job.region_map, &job.continuation) else {
            return super::no_settings();
        };
        Box::new(region_map::run(task.params, m, c, observer))
    }
}

/// The raster of a map in its task's record (`manifest.json`): its cells, the
/// narrowest band between curves that refined it beyond `raster`, and the
/// narrowest one `max_cells` left unresolved (a region there may be lost).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RasterRecord {
    pub columns: usize,
    pub rows: usize,
    pub narrowest: Option<BandRecord>,
    pub unresolved: Option<BandRecord>,
    /// How many bands the cap left unresolved (see `Resolution`).
    pub unresolved_bands: usize,
    /// How many components of the raster were left out as slivers (no line
    /// crosses them and they hold no 2 x 2 block of cells).
    pub slivers: usize,
}

/// A band between curves at its widest: its width in units of the window's
/// sides and its middle in the plane.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BandRecord {
    pub width: f64,
    pub x: f64,
    pub y: f64,
}

impl RasterRecord {
    /// The record of `study`'s raster.
    fn of(study: &RegionMapStudy) -> Self {
        let r = &study.resolution;
        let band = |c: &Channel| {
            let (x, y) = study.raster.point(c.at);
            BandRecord {
                width: c.width,
                x,
                y,
            }
        };
        Self {
            columns: r.columns,
            rows: r.rows,
            narrowest: r.narrowest.as_ref().map(band),
            unresolved: r.unresolved.as_ref().map(band),
            unresolved_bands: r.unresolved_count,
            slivers: study.raster.count - study.regions.len(),
        }
    }
}

impl Outcome for RegionMapStudy {
    fn failures(&self) -> Vec<&Failure> {
        self.failures.iter().collect()
    }

    fn summary(&self) -> String {
        let r = &self.resolution;
        let mut summary = format!(
            "{} curve(s), {} codim-2 point(s), {} region(s) in {} x {} cells",
            self.atlas.curves.len(),
            self.atlas.codim2.len(),
            self.regions.len(),
            r.columns,
            r.rows
        );
        let record = RasterRecord::of(self);
        if let Some(band) = record.unresolved {
            summary.push_str(&format!(
                "; warning: {} band(s) between curves narrower than region_map.max_cells resolves, the narrowest {:.2e} of the window wide at ({:.5}, {:.5})",
                record.unresolved_bands, band.width, band.x, band.y
            ));
        }
        summary
    }

    fn record(&self) -> Record<'_> {
        Record {
            raster: Some(RasterRecord::of(self)),
            ..Record::default()
        }
    }

    fn rows(&self, _: &Job, task: &Task, table: TableName) -> Vec<Vec<Cell>> {
        match table {
            CURVES => rows::curves(task, self),
            CODIM2_POINTS => rows::codim2_points(task, self),
            CROSSINGS => rows::crossings(task, self),
            REGION_LINES => rows::region_lines(task, self),
            PLANE_REGIONS => rows::plane_regions(task, self),
            _ => Vec::new(),
        }
    }

    fn figures(&self, job: &Job, task: &Task) -> TaskFigures {
        TaskFigures::region_map(job, task, self)
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::job::resolve::resolve;
    use crate::job::resolved::JobKind;

    /// A region map's job takes `[region_map]` into its settings, writes its own
    /// five tables by default and names their columns after its plane; the seed
    /// lines' continuation runs along the plane's first parameter over x_range.
    #[test]
    fn a_region_map_job_names_its_tables_and_columns_after_its_plane() {
        let text = "name = \"m\"\nkind = \"region_map\"\n[region_map]\nplane = [\"xc\", \"zeta\"]\nx_range = [-3.0, 0.0]\ny_range = [0.02, 0.08]\n";
        let job = resolve(Path::new("m.toml"), text).unwrap();
        assert_eq!(job.output.tables, TABLES.to_vec());
        let c = job.continuation.clone().unwrap();
        assert_eq!(
            (c.parameter.name(), c.range, c.start),
            ("xc", [-3.0, 0.0], -3.0)
        );
        let study = JobKind::RegionMap.study();
        assert_eq!(
            study.columns(&job, CROSSINGS),
            ["curve", "kind", "zeta", "xc"]
        );
        assert_eq!(study.columns(&job, REGION_LINES)[..2], ["zeta", "region"]);
    }

    /// The seed lines search for cycles by default (the continuation's search
    /// at its defaults); `search = false` turns it off, and then a
    /// `[continuation.search]` is refused at its place.
    #[test]
    fn a_region_map_searches_for_cycles_unless_told_not_to() {
        let head = "name = \"m\"\nkind = \"region_map\"\n";
        let job = resolve(Path::new("m.toml"), head).unwrap();
        assert_eq!(job.continuation.unwrap().search, Some(Default::default()));
        let off = format!("{head}[region_map]\nsearch = false\n");
        let job = resolve(Path::new("m.toml"), &off).unwrap();
        assert_eq!(job.continuation.unwrap().search, None);
        let both = format!("{off}[continuation.search]\ncount = 3\n");
        let e = resolve(Path::new("m.toml"), &both).unwrap_err().to_string();
        assert!(
            e.contains("m.toml:5:1") && e.contains("continuation.search"),
            "{e}"
        );
    }

    /// `[region_map]` in a job of another kind is refused at its place.
    #[test]
    fn another_kind_refuses_a_region_map_table() {
        let text = "name = \"b\"\n[region_map]\nseed_lines = 3\n";
        let e = resolve(Path::new("b.toml"), text).unwrap_err().to_string();
        assert!(e.contains("b.toml:2:1") && e.contains("region_map"), "{e}");
    }
}
